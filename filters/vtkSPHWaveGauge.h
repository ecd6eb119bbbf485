/**
 * @class   vtkSPHWaveGauge
 * @brief   water level at gauge positions from SPH particles, now or over all time steps
 *
 * The level at a gauge x is the core's sph::GaugeIndex::waterLevel: going up the vertical
 * line x, the kernel-interpolated volume fraction of all particles first rises to 1/2
 * (bed or water) and then drops below 1/2 for at least 2h (a thinner dry gap under a lifted
 * flow stays in the column); that height is the level. The SPH Flume
 * source's own gauge samples use the same function, so both agree to the last digit on
 * the same particles.
 *
 * Gauges: the scene's (field arrays GaugeNames/GaugeX, when UseSceneGauges is on) and
 * the x positions added with AddGaugePosition. Probes: the scene's (ProbeNames, ProbeX,
 * ProbeZ, when UseSceneProbes is on) and the points added with AddProbe; their pressure
 * is the core's sph::GaugeIndex::probePressure (Shepard-normalised over fluid particles).
 *
 * Output 0 (vtkTable): column "time", then one level column per gauge (m), then one
 * pressure column per probe (Pa): for the SPH Flume source, the columns of its own sample
 * table (output 1), with the same values at its output times. One row for
 * the input's current time; with ComputeOverAllTimeSteps, one row per input time step
 * (the hydrograph), gathered by walking the time steps (RequestUpdateExtent and
 * CONTINUE_EXECUTING) in one update.
 *
 * Output 1 (vtkTable): per gauge the mean level and the wave heights by zero up-crossing
 * of the mean level over [WindowStart, WindowEnd] (all rows when WindowEnd <= WindowStart):
 * columns gauge, x, mean_level, mean_height (mean crest-to-trough height), max_height,
 * waves, samples.
 *
 * Array names, the fluid Type value and the SPH constants: vtkSPHParticleFilter.
 */

#ifndef vtkSPHWaveGauge_h
#define vtkSPHWaveGauge_h

#include "SPHFlumeFiltersModule.h" // for export macro
#include "vtkSPHParticleFilter.h"

#include <memory> // for std::unique_ptr

class vtkTable;

class SPHFLUMEFILTERS_EXPORT vtkSPHWaveGauge : public vtkSPHParticleFilter
{
public:
  static vtkSPHWaveGauge* New();
  vtkTypeMacro(vtkSPHWaveGauge, vtkSPHParticleFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Gauge x positions (m), in addition to the scene's gauges.
   */
  void AddGaugePosition(double x);
  void RemoveAllGaugePositions();
  ///@}

  ///@{
  /**
   * Use the gauges the input's field data names (GaugeNames, GaugeX). Default on.
   */
  vtkSetMacro(UseSceneGauges, vtkTypeBool);
  vtkGetMacro(UseSceneGauges, vtkTypeBool);
  vtkBooleanMacro(UseSceneGauges, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Probe points (x, z in m) for pressures, in addition to the scene's probes.
   */
  void AddProbe(double x, double z);
  void RemoveAllProbes();
  ///@}

  ///@{
  /**
   * Use the probes the input's field data names (ProbeNames, ProbeX, ProbeZ). Default on.
   */
  vtkSetMacro(UseSceneProbes, vtkTypeBool);
  vtkGetMacro(UseSceneProbes, vtkTypeBool);
  vtkBooleanMacro(UseSceneProbes, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Walk all input time steps and output the hydrograph. Default off.
   */
  vtkSetMacro(ComputeOverAllTimeSteps, vtkTypeBool);
  vtkGetMacro(ComputeOverAllTimeSteps, vtkTypeBool);
  vtkBooleanMacro(ComputeOverAllTimeSteps, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Time window (s) of the wave statistics; WindowEnd <= WindowStart uses all rows.
   */
  vtkSetMacro(WindowStart, double);
  vtkGetMacro(WindowStart, double);
  vtkSetMacro(WindowEnd, double);
  vtkGetMacro(WindowEnd, double);
  ///@}

  ///@{
  /**
   * Vertical range of the level scan (m). When LevelZMax <= LevelZMin: the input's
   * GaugeZMin/GaugeZMax field data (the core's range), else its z bounds widened by 2h.
   */
  vtkSetMacro(LevelZMin, double);
  vtkGetMacro(LevelZMin, double);
  vtkSetMacro(LevelZMax, double);
  vtkGetMacro(LevelZMax, double);
  ///@}

  ///@{
  /**
   * Point array with the pressure (Pa), for probes only. Default Pressure.
   */
  vtkSetStringMacro(PressureArrayName);
  vtkGetStringMacro(PressureArrayName);
  ///@}

  ///@{
  /**
   * Output 0, the levels, or 1, the wave statistics.
   */
  vtkTable* GetOutput() { return this->GetOutput(0); }
  vtkTable* GetOutput(int port);
  ///@}

protected:
  vtkSPHWaveGauge();
  ~vtkSPHWaveGauge() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkTypeBool UseSceneGauges;
  vtkTypeBool UseSceneProbes;
  vtkTypeBool ComputeOverAllTimeSteps;
  double WindowStart;
  double WindowEnd;
  double LevelZMin;
  double LevelZMax;
  char* PressureArrayName;

private:
  vtkSPHWaveGauge(const vtkSPHWaveGauge&) = delete;
  void operator=(const vtkSPHWaveGauge&) = delete;

  // Ends a walk over the time steps, finished or failed.
  void StopWalk(vtkInformation* request);

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
