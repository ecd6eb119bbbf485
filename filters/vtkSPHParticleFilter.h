/**
 * @class   vtkSPHParticleFilter
 * @brief   base of the SPH filters: reads particles with settable array names and constants
 *
 * The settings every SPH filter shares: the point arrays that hold the density and the
 * particle type, the Type value of fluid particles and the SPH constants (smoothing length,
 * particle mass, kernel); constants left at 0 come from the input's field data (the SPH
 * Flume source writes them), so other codes' particles work too (DualSPHysics: Rhop, Type
 * with fluid = 3, SmoothingLength and ParticleMass given).
 *
 * The input is one vtkPointSet. Subclasses say what their outputs are
 * (FillOutputPortInformation) and compute them in RequestData; RequestInformation and
 * RequestUpdateExtent are there to override.
 */

#ifndef vtkSPHParticleFilter_h
#define vtkSPHParticleFilter_h

#include "SPHFlumeFiltersModule.h" // for export macro
#include "vtkAlgorithm.h"

class SPHFLUMEFILTERS_EXPORT vtkSPHParticleFilter : public vtkAlgorithm
{
public:
  vtkAbstractTypeMacro(vtkSPHParticleFilter, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The particles, without a pipeline connection.
   */
  void SetInputData(vtkDataObject* input);

  ///@{
  /**
   * Point arrays: density (kg/m^3) and particle type. Defaults Density, Type.
   */
  vtkSetStringMacro(DensityArrayName);
  vtkGetStringMacro(DensityArrayName);
  vtkSetStringMacro(TypeArrayName);
  vtkGetStringMacro(TypeArrayName);
  ///@}

  ///@{
  /**
   * The Type value of fluid particles (sph-flume 0, DualSPHysics PartVTK 3).
   */
  vtkSetMacro(FluidType, int);
  vtkGetMacro(FluidType, int);
  ///@}

  ///@{
  /**
   * SPH constants; 0 takes them from the input's field data. Kernel: 0 from the data
   * (else Wendland C2), 1 Wendland C2, 2 cubic spline.
   */
  vtkSetMacro(SmoothingLength, double);
  vtkGetMacro(SmoothingLength, double);
  vtkSetMacro(ParticleMass, double);
  vtkGetMacro(ParticleMass, double);
  vtkSetClampMacro(Kernel, int, 0, 2);
  vtkGetMacro(Kernel, int);
  ///@}

  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

protected:
  vtkSPHParticleFilter();
  ~vtkSPHParticleFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  virtual int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  virtual int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  virtual int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) = 0;

  char* DensityArrayName;
  char* TypeArrayName;
  int FluidType;
  double SmoothingLength;
  double ParticleMass;
  int Kernel;

private:
  vtkSPHParticleFilter(const vtkSPHParticleFilter&) = delete;
  void operator=(const vtkSPHParticleFilter&) = delete;
};

#endif
