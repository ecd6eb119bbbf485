#include "vtkSPHFlumeSource.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include "sphflume/resume.hpp"
#include "sphflume/physics.hpp"
#include "sphflume/scene.hpp"
#include "sphflume/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
// Thrown from the progress callback to stop advanceTo() between two steps.
struct Aborted
{
};

std::string exact(double v)
{
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

const char* backendName(int b)
{
  switch (b)
  {
    case vtkSPHFlumeSource::BACKEND_CPU:
      return "cpu";
    case vtkSPHFlumeSource::BACKEND_CUDA:
      return "cuda";
    default:
      return "auto";
  }
}

// The scene's output times. When the output interval is a whole number of gauge
// intervals, the output times are computed exactly as the core computes its sampling
// times (m * gauge_interval), so that stopping at an output time adds no extra event to
// the run and a run driven frame by frame is step for step the CLI's run.
std::vector<double> outputTimes(const sph::Scene& sc)
{
  const double end = sc.run.endTime, dtOut = sc.run.outputInterval, gi = sc.run.gaugeInterval;
  const double ratio = dtOut / gi;
  const bool onGaugeGrid = gi > 0 && std::fabs(ratio - std::round(ratio)) < 1e-9 && std::round(ratio) >= 1;
  std::vector<double> t{ 0.0 };
  for (long k = 1;; ++k)
  {
    const double tk = onGaugeGrid ? double(k * long(std::round(ratio))) * gi : double(k) * dtOut;
    if (tk >= end - 1e-9 * dtOut)
    {
      break;
    }
    t.push_back(tk);
  }
  t.push_back(end);
  return t;
}

void addScalar(vtkFieldData* fd, const char* name, double v)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(v);
  fd->AddArray(a);
}

void addString(vtkFieldData* fd, const char* name, const std::string& v)
{
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  a->InsertNextValue(v);
  fd->AddArray(a);
}
} // namespace

struct vtkSPHFlumeSource::Internals
{
  struct Frame
  {
    vtkSmartPointer<vtkPolyData> Data;
    double KiB = 0.0;
    unsigned long LastUse = 0;
  };

  std::vector<std::string> Overrides;

  std::string Key; // the configuration the current run (and its frames) came from
  sph::Scene Scene;
  std::vector<double> Times;

  std::unique_ptr<sph::Simulation> Sim;
  size_t NextIndex = 0; // first output time the run has not reached yet
  double GaugeZMin = 0.0;
  int RunStarts = 0;
  double RunStartTime = 0.0;

  // The CheckpointFile's contents, read and checked against the scene when it was set.
  std::unique_ptr<sph::Checkpoint> Checkpoint;

  std::map<size_t, Frame> Frames;
  unsigned long Clock = 0;

  // The longest sample table seen in this configuration (a rerun repeats the same rows).
  sph::SampleTable Samples;

  // The last frame produced, kept outside the budget: the output after a failure.
  vtkSmartPointer<vtkPolyData> LastGood;
  size_t LastGoodIndex = 0;

  // Set when the run stopped as unstable: output times from FailIndex on cannot be reached.
  std::string Failure;
  size_t FailIndex = std::numeric_limits<size_t>::max();

  void Reset()
  {
    this->Sim.reset();
    this->Checkpoint.reset();
    this->RunStartTime = 0.0;
    this->NextIndex = 0;
    this->Frames.clear();
    this->Samples = sph::SampleTable{};
    this->LastGood = nullptr;
    this->LastGoodIndex = 0;
    this->Failure.clear();
    this->FailIndex = std::numeric_limits<size_t>::max();
  }

  double KeptKiB() const
  {
    double s = 0.0;
    for (const auto& f : this->Frames)
    {
      s += f.second.KiB;
    }
    return s;
  }

  void Keep(size_t index, vtkPolyData* frame, double budgetMB)
  {
    Frame f;
    f.Data = frame;
    f.KiB = double(frame->GetActualMemorySize());
    f.LastUse = ++this->Clock;
    this->Frames[index] = f;
    this->Trim(budgetMB, index);
  }

  // Drops the least recently used frames until the rest fit (never the one just used).
  void Trim(double budgetMB, size_t protect)
  {
    while (this->Frames.size() > 1 && this->KeptKiB() > budgetMB * 1024.0)
    {
      auto victim = this->Frames.end();
      for (auto it = this->Frames.begin(); it != this->Frames.end(); ++it)
      {
        if (it->first != protect && (victim == this->Frames.end() || it->second.LastUse < victim->second.LastUse))
        {
          victim = it;
        }
      }
      if (victim == this->Frames.end())
      {
        break;
      }
      this->Frames.erase(victim);
    }
  }

  void UpdateSamples()
  {
    if (this->Sim && this->Sim->samples().rows.size() > this->Samples.rows.size())
    {
      this->Samples = this->Sim->samples();
    }
  }

  vtkSmartPointer<vtkPolyData> MakeFrame(const std::string& status)
  {
    sph::Simulation& sim = *this->Sim;
    const sph::ParticleSet<2>& ps = sim.particles();
    const std::vector<float> pressure = sim.pressures();
    const vtkIdType n = vtkIdType(ps.size());

    auto pd = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(n);
    float* xyz = static_cast<vtkFloatArray*>(points->GetData())->GetPointer(0);
    vtkNew<vtkFloatArray> vel, pres, dens;
    vel->SetName("Velocity");
    vel->SetNumberOfComponents(3);
    vel->SetNumberOfTuples(n);
    pres->SetName("Pressure");
    pres->SetNumberOfTuples(n);
    dens->SetName("Density");
    dens->SetNumberOfTuples(n);
    vtkNew<vtkIntArray> type, part;
    type->SetName("Type");
    type->SetNumberOfTuples(n);
    part->SetName("Part");
    part->SetNumberOfTuples(n);
    vtkNew<vtkIdTypeArray> offsets, connectivity;
    offsets->SetNumberOfTuples(n + 1);
    connectivity->SetNumberOfTuples(n);
    float* v = vel->GetPointer(0);
    for (vtkIdType i = 0; i < n; ++i)
    {
      xyz[3 * i] = ps.pos[i][0];
      xyz[3 * i + 1] = 0.f;
      xyz[3 * i + 2] = ps.pos[i][1];
      v[3 * i] = ps.vel[i][0];
      v[3 * i + 1] = 0.f;
      v[3 * i + 2] = ps.vel[i][1];
      pres->SetValue(i, pressure[i]);
      dens->SetValue(i, ps.rho[i]);
      type->SetValue(i, ps.type[i]);
      part->SetValue(i, ps.part[i]);
      offsets->SetValue(i, i);
      connectivity->SetValue(i, i);
    }
    offsets->SetValue(n, n);
    vtkNew<vtkCellArray> verts;
    verts->SetData(offsets, connectivity);
    pd->SetPoints(points);
    pd->SetVerts(verts);
    vtkPointData* out = pd->GetPointData();
    out->AddArray(vel);
    out->AddArray(pres);
    out->AddArray(dens);
    out->AddArray(type);
    out->AddArray(part);
    out->SetActiveScalars("Pressure");
    out->SetActiveVectors("Velocity");

    vtkFieldData* fd = pd->GetFieldData();
    const sph::RunConstants& k = sim.constants();
    const sph::Scene& sc = sim.scene();
    addScalar(fd, "SimulationTime", sim.time());
    addScalar(fd, "Steps", double(sim.steps()));
    addScalar(fd, "SmoothingLength", k.h);
    addScalar(fd, "ParticleMass", k.mass);
    addScalar(fd, "ParticleSpacing", sc.dp);
    addScalar(fd, "SoundSpeed", k.c0);
    addScalar(fd, "StillWaterDepth", k.depth);
    addScalar(fd, "Rho0", sc.physics.rho0);
    addScalar(fd, "Gravity", sc.physics.gravity);
    addScalar(fd, "GaugeZMin", this->GaugeZMin);
    addScalar(fd, "GaugeZMax", sc.domainMax[1]);
    addString(fd, "Kernel", sph::kernelName(sc.physics.kernel));
    addString(fd, "Scheme", sph::schemeDescription(sc.physics));
    addString(fd, "Backend", sim.backend().name());
    addString(fd, "RunStatus", status);
    vtkNew<vtkStringArray> partNames, gaugeNames, probeNames;
    partNames->SetName("PartNames");
    for (const std::string& p : ps.partNames)
    {
      partNames->InsertNextValue(p);
    }
    fd->AddArray(partNames);
    vtkNew<vtkDoubleArray> gaugeX, probeX, probeZ;
    gaugeNames->SetName("GaugeNames");
    gaugeX->SetName("GaugeX");
    for (const sph::Gauge& g : sc.gauges)
    {
      gaugeNames->InsertNextValue(g.name);
      gaugeX->InsertNextValue(g.x);
    }
    fd->AddArray(gaugeNames);
    fd->AddArray(gaugeX);
    probeNames->SetName("ProbeNames");
    probeX->SetName("ProbeX");
    probeZ->SetName("ProbeZ");
    for (const sph::Probe& p : sc.probes)
    {
      probeNames->InsertNextValue(p.name);
      probeX->InsertNextValue(p.point[0]);
      probeZ->InsertNextValue(p.point[1]);
    }
    fd->AddArray(probeNames);
    fd->AddArray(probeX);
    fd->AddArray(probeZ);
    return pd;
  }

  // A run from t = 0, or from the checkpoint when target is not before it; NextIndex is the
  // first output time the new run has not passed.
  void StartRun(double target, const sph::BackendChoice& choice)
  {
    this->Sim.reset();
    const bool resume = this->Checkpoint && this->Checkpoint->state.time <= target + 1e-12;
    this->Sim = resume ? sph::resumeSimulation(*this->Checkpoint, this->Scene, choice)
                       : std::make_unique<sph::Simulation>(this->Scene, choice);
    this->RunStartTime = this->Sim->time();
    this->NextIndex = 0;
    while (this->NextIndex < this->Times.size() && this->Times[this->NextIndex] < this->RunStartTime - 1e-12)
    {
      ++this->NextIndex;
    }
    ++this->RunStarts;
    // The bottom of the core's gauge scan, for the filters.
    this->GaugeZMin = this->Sim->samplePoints().zMin;
  }
};

vtkStandardNewMacro(vtkSPHFlumeSource);

vtkSPHFlumeSource::vtkSPHFlumeSource()
  : SceneFile(nullptr)
  , CheckpointFile(nullptr)
  , Dp(0.0)
  , EndTime(0.0)
  , OutputInterval(0.0)
  , Backend(BACKEND_AUTO)
  , AbsorbingPiston(ABSORBING_AS_SCENE)
  , Threads(0)
  , FrameMemoryBudget(1024.0)
  , Internal(new Internals)
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

vtkSPHFlumeSource::~vtkSPHFlumeSource()
{
  this->SetSceneFile(nullptr);
  this->SetCheckpointFile(nullptr);
}

void vtkSPHFlumeSource::AddOverride(const char* keyEqualsValue)
{
  if (keyEqualsValue && *keyEqualsValue)
  {
    this->Internal->Overrides.emplace_back(keyEqualsValue);
    this->Modified();
  }
}

void vtkSPHFlumeSource::RemoveAllOverrides()
{
  if (!this->Internal->Overrides.empty())
  {
    this->Internal->Overrides.clear();
    this->Modified();
  }
}

int vtkSPHFlumeSource::GetNumberOfOverrides()
{
  return int(this->Internal->Overrides.size());
}

const char* vtkSPHFlumeSource::GetOverride(int i)
{
  return i >= 0 && i < this->GetNumberOfOverrides() ? this->Internal->Overrides[i].c_str() : nullptr;
}

int vtkSPHFlumeSource::GetNumberOfKeptFrames()
{
  return int(this->Internal->Frames.size());
}

int vtkSPHFlumeSource::GetNumberOfRunStarts()
{
  return this->Internal->RunStarts;
}

double vtkSPHFlumeSource::GetSimulationTime()
{
  return this->Internal->Sim ? this->Internal->Sim->time() : 0.0;
}

double vtkSPHFlumeSource::GetRunStartTime()
{
  return this->Internal->RunStartTime;
}

int vtkSPHFlumeSource::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

int vtkSPHFlumeSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  Internals& in = *this->Internal;
  if (!this->SceneFile || !*this->SceneFile)
  {
    vtkErrorMacro("No scene file: set SceneFile to a scene (JSON), e.g. states/scenes/still_tank.json");
    return 0;
  }
  std::vector<sph::Override> overrides;
  std::ostringstream key;
  key << this->SceneFile << '\n';
  std::error_code ec;
  const auto stamp = std::filesystem::last_write_time(this->SceneFile, ec);
  if (!ec)
  {
    key << stamp.time_since_epoch().count() << '\n';
  }
  const bool fromCheckpoint = this->CheckpointFile && *this->CheckpointFile;
  if (fromCheckpoint)
  {
    const auto written = std::filesystem::last_write_time(this->CheckpointFile, ec);
    key << "checkpoint " << this->CheckpointFile << ' ' << (ec ? 0 : written.time_since_epoch().count()) << '\n';
  }
  if (this->Dp > 0)
  {
    overrides.push_back({ "dp", exact(this->Dp) });
  }
  if (this->EndTime > 0)
  {
    overrides.push_back({ "run.end_time", exact(this->EndTime) });
  }
  if (this->OutputInterval > 0)
  {
    overrides.push_back({ "run.output_interval", exact(this->OutputInterval) });
  }
  sph::Scene scene;
  try
  {
    for (const std::string& o : in.Overrides)
    {
      overrides.push_back(sph::parseOverride(o));
    }
    for (const sph::Override& o : overrides)
    {
      key << o.path << '=' << o.value << '\n';
    }
    scene = sph::readScene(this->SceneFile, overrides);
    if (this->AbsorbingPiston != ABSORBING_AS_SCENE)
    {
      // The pistons are known only once the scene is read: switch each, then read it again.
      const char* on = this->AbsorbingPiston == ABSORBING_ON ? "true" : "false";
      for (size_t s = 0; s < scene.solids.size(); ++s)
      {
        if (scene.solids[s].motion && scene.solids[s].motion->wave)
        {
          overrides.push_back({ "solids." + std::to_string(s) + ".motion.wave.absorption", on });
          key << overrides.back().path << '=' << on << '\n';
        }
      }
      scene = sph::readScene(this->SceneFile, overrides);
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Scene " << this->SceneFile << ": " << e.what());
    in.Key.clear();
    in.Reset();
    return 0;
  }
  key << backendName(this->Backend) << ' ' << this->Threads;
  if (key.str() != in.Key)
  {
    in.Reset();
    if (fromCheckpoint)
    {
      try
      {
        in.Checkpoint = std::make_unique<sph::Checkpoint>(sph::readCheckpoint(this->CheckpointFile));
        sph::requireSameScene(*in.Checkpoint, scene);
      }
      catch (const std::exception& e)
      {
        vtkErrorMacro("SPH Flume: cannot start from " << this->CheckpointFile << ": " << e.what());
        in.Key.clear();
        in.Reset();
        return 0;
      }
    }
    in.Key = key.str();
    in.Scene = scene;
    in.Times = outputTimes(scene);
    for (const std::string& w : scene.warnings)
    {
      vtkWarningMacro("Scene " << scene.name << ": " << w);
    }
  }

  for (int port = 0; port < 2; ++port)
  {
    vtkInformation* info = outputVector->GetInformationObject(port);
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), in.Times.data(), int(in.Times.size()));
    double range[2] = { in.Times.front(), in.Times.back() };
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  return 1;
}

int vtkSPHFlumeSource::RequestData(
  vtkInformation* request, vtkInformationVector**, vtkInformationVector* outputVector)
{
  Internals& in = *this->Internal;
  // The time asked on the port that asked (a spreadsheet may show only the samples).
  int port = request->Has(vtkDemandDrivenPipeline::FROM_OUTPUT_PORT())
    ? request->Get(vtkDemandDrivenPipeline::FROM_OUTPUT_PORT())
    : 0;
  port = port == 1 ? 1 : 0;
  vtkInformation* info0 = outputVector->GetInformationObject(port);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  if (in.Key.empty() || in.Times.empty())
  {
    vtkErrorMacro("No scene is loaded; see the error above");
    return 0;
  }

  // The output time nearest to the request.
  double asked = in.Times.front();
  if (info0->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    asked = info0->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  size_t index = 0;
  for (size_t i = 1; i < in.Times.size(); ++i)
  {
    if (std::fabs(in.Times[i] - asked) < std::fabs(in.Times[index] - asked))
    {
      index = i;
    }
  }

  vtkSmartPointer<vtkPolyData> frame;
  std::string error;
  auto kept = in.Frames.find(index);
  if (kept != in.Frames.end())
  {
    kept->second.LastUse = ++in.Clock;
    frame = kept->second.Data;
  }
  else if (index >= in.FailIndex)
  {
    error = in.Failure;
  }
  else
  {
    try
    {
      const double target = in.Times[index];
      if (!in.Sim || in.Sim->time() > target + 1e-12)
      {
        // Not kept and behind the run: recompute from the start (or the checkpoint).
        sph::BackendChoice choice;
        choice.request = backendName(this->Backend);
        choice.threads = this->Threads;
        in.StartRun(target, choice);
      }
      const double t0 = in.Sim->time();
      this->SetProgressText("SPH Flume: running the scene");
      this->UpdateProgress(0.0);
      auto progress = [&](const sph::Progress& p) {
        this->UpdateProgress(std::min(0.999, (p.simTime - t0) / std::max(target - t0, 1e-30)));
        if (this->GetAbortExecute())
        {
          throw Aborted{};
        }
      };
      while (in.NextIndex <= index)
      {
        const size_t j = in.NextIndex;
        in.Sim->advanceTo(in.Times[j], progress);
        in.NextIndex = j + 1;
        in.UpdateSamples();
        vtkSmartPointer<vtkPolyData> f = in.MakeFrame("ok");
        in.Keep(j, f, this->FrameMemoryBudget);
        in.LastGood = f;
        in.LastGoodIndex = j;
        frame = f;
        this->UpdateProgress(std::min(0.999, (in.Sim->time() - t0) / std::max(target - t0, 1e-30)));
        if (j < index && this->GetAbortExecute())
        {
          throw Aborted{};
        }
      }
      this->UpdateProgress(1.0);
    }
    catch (const Aborted&)
    {
      // Honoured: clear the request (without Modified(), which would restart the pipeline)
      // so that asking again resumes the run.
      this->AbortExecute = 0;
      in.UpdateSamples();
      vtkWarningMacro("SPH Flume: aborted at t = " << in.Sim->time() << " s; requesting the time again resumes the run");
      frame = nullptr;
      error = "aborted";
    }
    catch (const sph::RunError& e)
    {
      in.UpdateSamples();
      in.Failure = e.what();
      in.FailIndex = in.NextIndex;
      error = in.Failure;
      frame = nullptr;
    }
    catch (const std::exception& e)
    {
      // Backend unavailable (e.g. cuda without a usable GPU) or a bad scene.
      vtkErrorMacro("SPH Flume: cannot run " << in.Scene.name << " with backend " << backendName(this->Backend) << ": "
                                             << e.what());
      in.Sim.reset();
      in.NextIndex = 0;
      return 0;
    }
  }

  double tableTime = in.Times[index];
  if (!frame)
  {
    if (!in.LastGood)
    {
      if (!error.empty() && error != "aborted")
      {
        vtkErrorMacro("SPH Flume: " << error);
      }
      return error == "aborted" ? 1 : 0;
    }
    if (error != "aborted")
    {
      vtkErrorMacro("SPH Flume: " << error << " (showing the last good frame, t = " << in.Times[in.LastGoodIndex]
                                  << " s)");
    }
    output->ShallowCopy(in.LastGood);
    vtkNew<vtkFieldData> fd;
    fd->ShallowCopy(in.LastGood->GetFieldData());
    addString(fd, "RunStatus", error);
    output->SetFieldData(fd);
    tableTime = error == "aborted" ? in.Times[in.LastGoodIndex] : in.Sim ? in.Sim->time() : tableTime;
  }
  else
  {
    output->ShallowCopy(frame);
  }
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), in.Times[index]);

  // Output 1: the samples up to this frame's time.
  const sph::SampleTable& s = in.Samples;
  for (size_t c = 0; c < s.columns.size(); ++c)
  {
    vtkNew<vtkDoubleArray> col;
    col->SetName(s.columns[c].c_str());
    for (const auto& row : s.rows)
    {
      if (row[0] <= tableTime + 1e-9)
      {
        col->InsertNextValue(row[c]);
      }
    }
    table->AddColumn(col);
  }
  table->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), in.Times[index]);
  this->Internal->Trim(this->FrameMemoryBudget, index);
  return 1;
}

void vtkSPHFlumeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SceneFile: " << (this->SceneFile ? this->SceneFile : "(none)") << "\n";
  os << indent << "CheckpointFile: " << (this->CheckpointFile ? this->CheckpointFile : "(none)") << "\n";
  os << indent << "Dp: " << this->Dp << "\n";
  os << indent << "EndTime: " << this->EndTime << "\n";
  os << indent << "OutputInterval: " << this->OutputInterval << "\n";
  os << indent << "Backend: " << backendName(this->Backend) << "\n";
  os << indent << "AbsorbingPiston: " << this->AbsorbingPiston << "\n";
  os << indent << "Threads: " << this->Threads << "\n";
  os << indent << "FrameMemoryBudget: " << this->FrameMemoryBudget << " MB\n";
  for (const std::string& o : this->Internal->Overrides)
  {
    os << indent << "Override: " << o << "\n";
  }
  os << indent << "KeptFrames: " << this->Internal->Frames.size() << "\n";
  os << indent << "RunStarts: " << this->Internal->RunStarts << "\n";
}
