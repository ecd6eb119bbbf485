/**
 * @class   vtkSPHFlumeSource
 * @brief   time-dependent source that runs an sph-flume scene (2-D WCSPH)
 *
 * vtkSPHFlumeSource wraps sph::Simulation, the sph-flume core engine, as a VTK source.
 * It reads a scene file (JSON, see states/scenes/), applies the overrides (the same
 * "key=value" strings as the CLI's --set) and runs the scene on demand:
 *
 * - TIME_STEPS are the scene's output times 0, dt_out, 2 dt_out, ..., end time.
 * - A request for a later time advances the run to it; every output time passed on the
 *   way is kept as a frame, as long as the kept frames fit in FrameMemoryBudget (MB;
 *   the least recently used frames go first). A kept frame is returned as it was.
 *   An earlier time that is no longer kept is recomputed by running the scene again
 *   from t = 0 (the run is deterministic), never interpolated or faked.
 * - Changing a property (or the scene file on disk) resets the run.
 * - With a CheckpointFile (written by `sphflume run --checkpoint-every` or on a signal), a
 *   run starts from the checkpoint instead of t = 0 whenever the time asked is not before
 *   it: a long run goes on in the GUI or pvbatch. The scene must be the checkpoint's (same
 *   file and overrides; EndTime and OutputInterval may differ), else it is an error naming
 *   the first field that differs. Earlier times are computed from t = 0.
 *
 * Output 0 (vtkPolyData): the particles in the x-z plane (points (x, 0, z), metres),
 * one vertex cell each, with point arrays Velocity (3 components, m/s), Pressure (Pa),
 * Density (kg/m^3), Type (0 fluid, 1 fixed boundary, 2 moving boundary) and Part (index
 * into the field array PartNames). Field data also carries what the SPH filters need to
 * reproduce the core's gauge and probe arithmetic: SmoothingLength, ParticleMass,
 * ParticleSpacing, Kernel, Rho0, Gravity, GaugeZMin, GaugeZMax, GaugeNames, GaugeX,
 * ProbeNames, ProbeX, ProbeZ, plus SimulationTime, Steps and RunStatus ("ok" or the
 * message of the error that stopped the run).
 *
 * Output 1 (vtkTable): the gauge levels (m) and probe pressures (Pa) the run sampled
 * (every run.gauge_interval) up to the output time, in columns "time", gauges, probes.
 *
 * Errors (bad scene, unstable run, unavailable backend) are reported with vtkErrorMacro
 * and the core's message. After an unstable run the last good frame stays the output.
 * Long runs report progress and stop at the next step when AbortExecute is set.
 */

#ifndef vtkSPHFlumeSource_h
#define vtkSPHFlumeSource_h

#include "SPHFlumeSourceModule.h"  // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory>  // for std::unique_ptr

class SPHFLUMESOURCE_EXPORT vtkSPHFlumeSource : public vtkPolyDataAlgorithm
{
public:
  static vtkSPHFlumeSource* New();
  vtkTypeMacro(vtkSPHFlumeSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum BackendKind
  {
    BACKEND_AUTO = 0,
    BACKEND_CPU = 1,
    BACKEND_CUDA = 2
  };

  ///@{
  /**
   * The scene file (JSON).
   */
  vtkSetStringMacro(SceneFile);
  vtkGetStringMacro(SceneFile);
  ///@}

  ///@{
  /**
   * A checkpoint of a run of this scene to start from (empty: always start at t = 0).
   */
  vtkSetStringMacro(CheckpointFile);
  vtkGetStringMacro(CheckpointFile);
  ///@}

  ///@{
  /**
   * Particle spacing dp (m); 0 keeps the scene's.
   */
  vtkSetClampMacro(Dp, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Dp, double);
  ///@}

  ///@{
  /**
   * End time of the run (s); 0 keeps the scene's run.end_time.
   */
  vtkSetClampMacro(EndTime, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(EndTime, double);
  ///@}

  ///@{
  /**
   * Interval between output times (s); 0 keeps the scene's run.output_interval.
   */
  vtkSetClampMacro(OutputInterval, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(OutputInterval, double);
  ///@}

  ///@{
  /**
   * Backend: BACKEND_AUTO (CUDA when a usable GPU is present, else CPU), BACKEND_CPU or
   * BACKEND_CUDA (an error when no GPU is usable).
   */
  vtkSetClampMacro(Backend, int, BACKEND_AUTO, BACKEND_CUDA);
  vtkGetMacro(Backend, int);
  ///@}

  ///@{
  /**
   * The piston wavemaker: ABSORBING_AS_SCENE (the scene's motion.wave.absorption),
   * ABSORBING_ON (it absorbs the waves that come back to it) or ABSORBING_OFF (it re-reflects
   * them, the seed's protocol). Applied after Overrides, to every piston wavemaker.
   */
  enum AbsorbingPistonMode
  {
    ABSORBING_AS_SCENE = 0,
    ABSORBING_ON = 1,
    ABSORBING_OFF = 2
  };
  vtkSetClampMacro(AbsorbingPiston, int, ABSORBING_AS_SCENE, ABSORBING_OFF);
  vtkGetMacro(AbsorbingPiston, int);
  ///@}

  ///@{
  /**
   * CPU threads for the CPU backend; 0 uses all.
   */
  vtkSetClampMacro(Threads, int, 0, VTK_INT_MAX);
  vtkGetMacro(Threads, int);
  ///@}

  ///@{
  /**
   * Memory the kept frames may use (MB). 0 keeps only the frame last produced.
   */
  vtkSetClampMacro(FrameMemoryBudget, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(FrameMemoryBudget, double);
  ///@}

  ///@{
  /**
   * Scene overrides in the CLI's --set form, "key.path=value" (the value is JSON when it
   * parses as JSON, else a string), applied in order after Dp, EndTime, OutputInterval.
   */
  void AddOverride(const char* keyEqualsValue);
  void RemoveAllOverrides();
  int GetNumberOfOverrides();
  const char* GetOverride(int i);
  ///@}

  /**
   * How many frames are kept now, and how many times the run was started from t = 0
   * (for tests and the curious: a rerun means a frame had to be recomputed).
   */
  int GetNumberOfKeptFrames();
  int GetNumberOfRunStarts();

  /**
   * The simulated time the run has reached (s); 0 before the first run.
   */
  double GetSimulationTime();

  /**
   * The time the current run started from (s): 0, or the checkpoint's time.
   */
  double GetRunStartTime();

protected:
  vtkSPHFlumeSource();
  ~vtkSPHFlumeSource() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* SceneFile;
  char* CheckpointFile;
  double Dp;
  double EndTime;
  double OutputInterval;
  int Backend;
  int AbsorbingPiston;
  int Threads;
  double FrameMemoryBudget;

private:
  vtkSPHFlumeSource(const vtkSPHFlumeSource&) = delete;
  void operator=(const vtkSPHFlumeSource&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
