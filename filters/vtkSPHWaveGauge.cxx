#include "vtkSPHWaveGauge.h"

#include "sphParticleData.h"

#include "sphflume/wave_analysis.hpp"

#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <array>
#include <initializer_list>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

struct vtkSPHWaveGauge::Internals
{
  std::vector<double> Positions;
  std::vector<std::array<double, 2>> Probes;
  // Walking the time steps.
  std::vector<double> InputTimes;
  size_t Current = 0;
  std::vector<std::string> Names, ProbeNames;
  std::vector<double> X, ProbeX, ProbeZ;
  std::vector<std::vector<double>> Rows;

  // Starts an update (or a walk) with no rows and its gauges and probes: the scene's (when
  // used), then the added ones.
  void Collect(const sphvtk::ParticleData& p, bool sceneGauges, bool sceneProbes);
  // Time, each gauge's level, each probe's pressure.
  std::vector<double> Sample(const sphvtk::ParticleData& p, double time, double zMin, double zMax) const;
  void WriteLevels(vtkTable* levels) const;
  void WriteStatistics(vtkTable* stats, double windowStart, double windowEnd) const;
};

void vtkSPHWaveGauge::Internals::Collect(const sphvtk::ParticleData& p, bool sceneGauges, bool sceneProbes)
{
  this->Names.clear();
  this->X.clear();
  this->ProbeNames.clear();
  this->ProbeX.clear();
  this->ProbeZ.clear();
  this->Rows.clear();
  if (sceneGauges)
  {
    this->Names = p.GaugeNames;
    this->X = p.GaugeX;
  }
  if (sceneProbes)
  {
    this->ProbeNames = p.ProbeNames;
    this->ProbeX = p.ProbeX;
    this->ProbeZ = p.ProbeZ;
  }
  for (const auto& q : this->Probes)
  {
    std::ostringstream name;
    name << "p(" << q[0] << "," << q[1] << ")";
    this->ProbeNames.push_back(name.str());
    this->ProbeX.push_back(q[0]);
    this->ProbeZ.push_back(q[1]);
  }
  for (double x : this->Positions)
  {
    std::ostringstream name;
    name << "x=" << x;
    this->Names.push_back(name.str());
    this->X.push_back(x);
  }
}

std::vector<double> vtkSPHWaveGauge::Internals::Sample(
  const sphvtk::ParticleData& p, double time, double zMin, double zMax) const
{
  std::vector<double> columns(this->X);
  columns.insert(columns.end(), this->ProbeX.begin(), this->ProbeX.end());
  const sph::GaugeIndex index(p.View(), p.Kernel, p.H, columns);
  std::vector<double> row{ time };
  for (double x : this->X)
  {
    row.push_back(index.waterLevel(x, zMin, zMax));
  }
  for (size_t q = 0; q < this->ProbeX.size(); ++q)
  {
    row.push_back(index.probePressure(this->ProbeX[q], this->ProbeZ[q]));
  }
  return row;
}

void vtkSPHWaveGauge::Internals::WriteLevels(vtkTable* levels) const
{
  std::vector<vtkNew<vtkDoubleArray>> cols(this->X.size() + this->ProbeX.size() + 1);
  cols[0]->SetName("time");
  for (size_t g = 0; g < this->X.size(); ++g)
  {
    cols[g + 1]->SetName(this->Names[g].c_str());
  }
  for (size_t q = 0; q < this->ProbeX.size(); ++q)
  {
    cols[this->X.size() + q + 1]->SetName(this->ProbeNames[q].c_str());
  }
  for (const auto& r : this->Rows)
  {
    for (size_t c = 0; c < cols.size(); ++c)
    {
      cols[c]->InsertNextValue(r[c]);
    }
  }
  for (auto& c : cols)
  {
    levels->AddColumn(c);
  }
}

void vtkSPHWaveGauge::Internals::WriteStatistics(vtkTable* stats, double windowStart, double windowEnd) const
{
  vtkNew<vtkStringArray> gauge;
  gauge->SetName("gauge");
  vtkNew<vtkDoubleArray> x, meanLevel, meanHeight, maxHeight;
  x->SetName("x");
  meanLevel->SetName("mean_level");
  meanHeight->SetName("mean_height");
  maxHeight->SetName("max_height");
  vtkNew<vtkIntArray> waves, samples;
  waves->SetName("waves");
  samples->SetName("samples");
  std::vector<double> t;
  for (const auto& r : this->Rows)
  {
    t.push_back(r[0]);
  }
  for (size_t g = 0; g < this->X.size(); ++g)
  {
    std::vector<double> level;
    for (const auto& r : this->Rows)
    {
      level.push_back(r[g + 1]);
    }
    const sph::WaveStatistics w = sph::waveStatistics(t, level, windowStart, windowEnd);
    gauge->InsertNextValue(this->Names[g]);
    x->InsertNextValue(this->X[g]);
    meanLevel->InsertNextValue(w.meanLevel);
    meanHeight->InsertNextValue(w.meanHeight);
    maxHeight->InsertNextValue(w.maxHeight);
    waves->InsertNextValue(w.waves);
    samples->InsertNextValue(w.samples);
  }
  for (vtkAbstractArray* c : std::initializer_list<vtkAbstractArray*>{ gauge, x, meanLevel, meanHeight, maxHeight, waves, samples })
  {
    stats->AddColumn(c);
  }
}

namespace
{
// The vertical range of the level scan: the filter's when set, else the run's own
// (GaugeZMin/GaugeZMax), else the particles' z bounds widened by 2h.
void ScanRange(const sphvtk::ParticleData& p, double& zMin, double& zMax)
{
  if (zMax > zMin)
  {
    return;
  }
  if (p.HasGaugeRange)
  {
    zMin = p.GaugeZMin;
    zMax = p.GaugeZMax;
  }
  else
  {
    zMin = p.Bounds[4] - 2.0 * p.H;
    zMax = p.Bounds[5] + 2.0 * p.H;
  }
}
} // namespace

vtkStandardNewMacro(vtkSPHWaveGauge);

vtkSPHWaveGauge::vtkSPHWaveGauge()
  : UseSceneGauges(1)
  , UseSceneProbes(1)
  , ComputeOverAllTimeSteps(0)
  , WindowStart(0.0)
  , WindowEnd(0.0)
  , LevelZMin(0.0)
  , LevelZMax(0.0)
  , PressureArrayName(nullptr)
  , Internal(new Internals)
{
  this->SetNumberOfOutputPorts(2);
  this->SetPressureArrayName("Pressure");
}

vtkSPHWaveGauge::~vtkSPHWaveGauge()
{
  this->SetPressureArrayName(nullptr);
}

vtkTable* vtkSPHWaveGauge::GetOutput(int port)
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(port));
}

void vtkSPHWaveGauge::AddProbe(double x, double z)
{
  this->Internal->Probes.push_back({ x, z });
  this->Modified();
}

void vtkSPHWaveGauge::RemoveAllProbes()
{
  if (!this->Internal->Probes.empty())
  {
    this->Internal->Probes.clear();
    this->Modified();
  }
}

void vtkSPHWaveGauge::AddGaugePosition(double x)
{
  this->Internal->Positions.push_back(x);
  this->Modified();
}

void vtkSPHWaveGauge::RemoveAllGaugePositions()
{
  if (!this->Internal->Positions.empty())
  {
    this->Internal->Positions.clear();
    this->Modified();
  }
}

int vtkSPHWaveGauge::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
  return 1;
}

int vtkSPHWaveGauge::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  Internals& in = *this->Internal;
  in.InputTimes.clear();
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    const int n = inInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    const double* t = inInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    in.InputTimes.assign(t, t + n);
  }
  if (this->ComputeOverAllTimeSteps)
  {
    // The hydrograph covers all times: the output does not depend on the time asked.
    for (int port = 0; port < 2; ++port)
    {
      vtkInformation* outInfo = outputVector->GetInformationObject(port);
      outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
      outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
    }
  }
  return 1;
}

int vtkSPHWaveGauge::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  Internals& in = *this->Internal;
  if (this->ComputeOverAllTimeSteps && !in.InputTimes.empty())
  {
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), in.InputTimes[in.Current]);
  }
  return 1;
}

void vtkSPHWaveGauge::StopWalk(vtkInformation* request)
{
  this->Internal->Current = 0;
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
}

int vtkSPHWaveGauge::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  Internals& in = *this->Internal;
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  const bool walking = this->ComputeOverAllTimeSteps && !in.InputTimes.empty();
  if (walking && in.Current != 0 && !request->Has(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING()))
  {
    // A new update while an earlier walk was cut short (an upstream error): start over.
    in.Current = 0;
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return 1;
  }

  sphvtk::ParticleData p;
  std::string error;
  if (!p.Load(input, sphvtk::CommonSettings(this), false, false, error))
  {
    vtkErrorMacro("Wave gauge: " << error);
    this->StopWalk(request);
    return 0;
  }
  if (!walking || in.Current == 0)
  {
    in.Collect(p, this->UseSceneGauges, this->UseSceneProbes);
  }
  if (!in.ProbeX.empty() && !p.LoadPressure(input, this->PressureArrayName ? this->PressureArrayName : "", error))
  {
    vtkErrorMacro("Wave gauge: " << error);
    this->StopWalk(request);
    return 0;
  }
  if (in.X.empty() && in.ProbeX.empty())
  {
    vtkErrorMacro("Wave gauge: no gauges: add gauge positions (the input names no scene gauges)");
    this->StopWalk(request);
    return 0;
  }

  double zMin = this->LevelZMin, zMax = this->LevelZMax;
  ScanRange(p, zMin, zMax);
  in.Rows.push_back(in.Sample(p, walking ? sphvtk::DataTime(input, in.InputTimes[in.Current]) : p.Time, zMin, zMax));
  if (walking)
  {
    this->UpdateProgress(double(in.Current + 1) / double(in.InputTimes.size()));
    if (++in.Current < in.InputTimes.size())
    {
      request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
      return 1;
    }
    this->StopWalk(request);
  }
  in.WriteLevels(vtkTable::GetData(outputVector, 0));
  in.WriteStatistics(vtkTable::GetData(outputVector, 1), this->WindowStart, this->WindowEnd);
  return 1;
}

void vtkSPHWaveGauge::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UseSceneGauges: " << this->UseSceneGauges << "\n";
  os << indent << "UseSceneProbes: " << this->UseSceneProbes << "\n";
  os << indent << "Probes: " << this->Internal->Probes.size() << "\n";
  os << indent << "GaugePositions:";
  for (double x : this->Internal->Positions)
  {
    os << " " << x;
  }
  os << "\n" << indent << "ComputeOverAllTimeSteps: " << this->ComputeOverAllTimeSteps << "\n";
  os << indent << "Window: " << this->WindowStart << " " << this->WindowEnd << "\n";
  os << indent << "LevelZ: " << this->LevelZMin << " " << this->LevelZMax << "\n";
  os << indent << "PressureArrayName: " << (this->PressureArrayName ? this->PressureArrayName : "") << "\n";
}
