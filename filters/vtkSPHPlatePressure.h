/**
 * @class   vtkSPHPlatePressure
 * @brief   pressure over depth on the upstream and downstream faces of plates
 *
 * Selects boundary (non-fluid) particles, by part (PartNames: names from the input's
 * PartNames field array or Part values; a trailing '*' matches a prefix) or by an x-z box
 * (SelectByBox, Box = xmin xmax zmin zmax), and splits them into rows (groups separated in
 * x by more than 1.5 dp) and plates (within a row, groups separated in z by more than
 * 1.5 dp). Each plate has an upstream face (its smallest particle x minus dp/2) and a
 * downstream face (largest x plus dp/2), from its lowest particle z - dp/2 to its highest
 * + dp/2. Along each face the pressure is sampled every SampleSpacing with the core's
 * probe (sph::GaugeIndex::probePressure: Shepard-normalised kernel interpolation) over
 * the fluid particles on that face's side of the row only, so thin plates do not mix the
 * two sides. A face is wet up to the water level on its side (the core's gauge level of
 * that side's fluid, 2h off the face: the run-up); above it the pressure is dry. Shepard
 * interpolation is biased within about 2h of the free surface and of the bed (one-sided
 * kernel); elsewhere it reproduces the particles' pressure.
 *
 * Output 0 (vtkPolyData): one polyline per face at (x_face, 0, z) with point arrays
 * Pressure (Pa; 0 where no fluid is near) and Wet (1 where fluid is near), cell arrays
 * Row, Plate, Face (0 upstream, 1 downstream).
 * Output 1 (vtkTable): the profiles: row, plate, face, x, z, pressure (NaN where dry).
 * Output 2 (vtkTable): per row: row, x_upstream, x_downstream, force_upstream,
 * force_downstream, net_force, level_upstream, level_downstream: the integrals of pressure over the faces' depth (N per
 * metre of width, trapezoidal, dry = 0) and net = upstream - downstream (positive pushes
 * downstream, +x), and the water levels beside the faces (m).
 */

#ifndef vtkSPHPlatePressure_h
#define vtkSPHPlatePressure_h

#include "SPHFlumeFiltersModule.h" // for export macro
#include "vtkSPHParticleFilter.h"

class vtkPolyData;

class SPHFLUMEFILTERS_EXPORT vtkSPHPlatePressure : public vtkSPHParticleFilter
{
public:
  static vtkSPHPlatePressure* New();
  vtkTypeMacro(vtkSPHPlatePressure, vtkSPHParticleFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Parts to use, separated by commas or spaces: names from the PartNames field array or
   * Part values; "plate*" matches every part whose name starts with "plate".
   */
  vtkSetStringMacro(PartNames);
  vtkGetStringMacro(PartNames);
  ///@}

  ///@{
  /**
   * Select by the box instead of by parts. Box: xmin xmax zmin zmax (m).
   */
  vtkSetMacro(SelectByBox, vtkTypeBool);
  vtkGetMacro(SelectByBox, vtkTypeBool);
  vtkBooleanMacro(SelectByBox, vtkTypeBool);
  vtkSetVector4Macro(Box, double);
  vtkGetVector4Macro(Box, double);
  ///@}

  ///@{
  /**
   * Distance between pressure samples along a face (m); 0: dp / 2.
   */
  vtkSetClampMacro(SampleSpacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SampleSpacing, double);
  ///@}

  ///@{
  /**
   * Point arrays: pressure and part. Defaults Pressure, Part.
   */
  vtkSetStringMacro(PressureArrayName);
  vtkGetStringMacro(PressureArrayName);
  vtkSetStringMacro(PartArrayName);
  vtkGetStringMacro(PartArrayName);
  ///@}

  ///@{
  /**
   * Particle spacing dp (m); 0 takes it from the input's field data.
   */
  vtkSetMacro(ParticleSpacing, double);
  vtkGetMacro(ParticleSpacing, double);
  ///@}

  /**
   * Output 0, the face polylines.
   */
  vtkPolyData* GetOutput();

protected:
  vtkSPHPlatePressure();
  ~vtkSPHPlatePressure() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* PartNames;
  vtkTypeBool SelectByBox;
  double Box[4];
  double SampleSpacing;
  char* PressureArrayName;
  char* PartArrayName;
  double ParticleSpacing;

private:
  vtkSPHPlatePressure(const vtkSPHPlatePressure&) = delete;
  void operator=(const vtkSPHPlatePressure&) = delete;
};

#endif
