#include "vtkSPHWaveGauge.h"

#include "sphParticleData.h"

#include "sphflume/wave_analysis.hpp"

#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <array>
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
};

vtkStandardNewMacro(vtkSPHWaveGauge);

vtkSPHWaveGauge::vtkSPHWaveGauge()
  : UseSceneGauges(1)
  , UseSceneProbes(1)
  , ComputeOverAllTimeSteps(0)
  , WindowStart(0.0)
  , WindowEnd(0.0)
  , LevelZMin(0.0)
  , LevelZMax(0.0)
  , DensityArrayName(nullptr)
  , TypeArrayName(nullptr)
  , PressureArrayName(nullptr)
  , FluidType(0)
  , SmoothingLength(0.0)
  , ParticleMass(0.0)
  , Kernel(0)
  , Internal(new Internals)
{
  this->SetNumberOfOutputPorts(2);
  this->SetDensityArrayName("Density");
  this->SetTypeArrayName("Type");
  this->SetPressureArrayName("Pressure");
}

vtkSPHWaveGauge::~vtkSPHWaveGauge()
{
  this->SetDensityArrayName(nullptr);
  this->SetTypeArrayName(nullptr);
  this->SetPressureArrayName(nullptr);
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

int vtkSPHWaveGauge::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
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

int vtkSPHWaveGauge::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  Internals& in = *this->Internal;
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkTable* levels = vtkTable::GetData(outputVector, 0);
  vtkTable* stats = vtkTable::GetData(outputVector, 1);
  const bool walking = this->ComputeOverAllTimeSteps && !in.InputTimes.empty();
  if (walking && in.Current != 0 && !request->Has(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING()))
  {
    // A new update while an earlier walk was cut short (an upstream error): start over.
    in.Current = 0;
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return 1;
  }

  const sphvtk::ParticleSettings s = sphvtk::CommonSettings(this);
  sphvtk::ParticleData p;
  std::string error;
  if (!p.Load(input, s, false, false, error))
  {
    vtkErrorMacro("Wave gauge: " << error);
    in.Current = 0;
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    return 0;
  }

  if (!walking || in.Current == 0)
  {
    in.Names.clear();
    in.X.clear();
    in.ProbeNames.clear();
    in.ProbeX.clear();
    in.ProbeZ.clear();
    in.Rows.clear();
    if (this->UseSceneGauges)
    {
      in.Names = p.GaugeNames;
      in.X = p.GaugeX;
    }
    if (this->UseSceneProbes)
    {
      in.ProbeNames = p.ProbeNames;
      in.ProbeX = p.ProbeX;
      in.ProbeZ = p.ProbeZ;
    }
    for (const auto& q : in.Probes)
    {
      std::ostringstream name;
      name << "p(" << q[0] << "," << q[1] << ")";
      in.ProbeNames.push_back(name.str());
      in.ProbeX.push_back(q[0]);
      in.ProbeZ.push_back(q[1]);
    }
    for (double x : in.Positions)
    {
      std::ostringstream name;
      name << "x=" << x;
      in.Names.push_back(name.str());
      in.X.push_back(x);
    }
  }
  if (!in.ProbeX.empty() && !p.LoadPressure(input, this->PressureArrayName ? this->PressureArrayName : "", error))
  {
    vtkErrorMacro("Wave gauge: " << error);
    in.Current = 0;
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    return 0;
  }
  if (in.X.empty() && in.ProbeX.empty())
  {
    vtkErrorMacro("Wave gauge: no gauges: add gauge positions (the input names no scene gauges)");
    in.Current = 0;
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    return 0;
  }

  double zMin = this->LevelZMin, zMax = this->LevelZMax;
  if (!(zMax > zMin))
  {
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
  std::vector<double> columns(in.X);
  columns.insert(columns.end(), in.ProbeX.begin(), in.ProbeX.end());
  const sph::GaugeIndex index(p.View(), p.Kernel, p.H, columns);
  std::vector<double> row{ walking ? sphvtk::DataTime(input, in.InputTimes[in.Current]) : p.Time };
  for (double x : in.X)
  {
    row.push_back(index.waterLevel(x, zMin, zMax));
  }
  for (size_t q = 0; q < in.ProbeX.size(); ++q)
  {
    row.push_back(index.probePressure(in.ProbeX[q], in.ProbeZ[q]));
  }
  in.Rows.push_back(row);

  if (walking)
  {
    this->UpdateProgress(double(in.Current + 1) / double(in.InputTimes.size()));
    if (++in.Current < in.InputTimes.size())
    {
      request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
      return 1;
    }
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    in.Current = 0;
  }

  // Output 0: the levels.
  std::vector<vtkNew<vtkDoubleArray>> cols(in.X.size() + in.ProbeX.size() + 1);
  cols[0]->SetName("time");
  for (size_t g = 0; g < in.X.size(); ++g)
  {
    cols[g + 1]->SetName(in.Names[g].c_str());
  }
  for (size_t q = 0; q < in.ProbeX.size(); ++q)
  {
    cols[in.X.size() + q + 1]->SetName(in.ProbeNames[q].c_str());
  }
  for (const auto& r : in.Rows)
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

  // Output 1: the statistics per gauge.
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
  for (const auto& r : in.Rows)
  {
    t.push_back(r[0]);
  }
  for (size_t g = 0; g < in.X.size(); ++g)
  {
    std::vector<double> level;
    for (const auto& r : in.Rows)
    {
      level.push_back(r[g + 1]);
    }
    const sph::WaveStatistics w = sph::waveStatistics(t, level, this->WindowStart, this->WindowEnd);
    gauge->InsertNextValue(in.Names[g]);
    x->InsertNextValue(in.X[g]);
    meanLevel->InsertNextValue(w.meanLevel);
    meanHeight->InsertNextValue(w.meanHeight);
    maxHeight->InsertNextValue(w.maxHeight);
    waves->InsertNextValue(w.waves);
    samples->InsertNextValue(w.samples);
  }
  stats->AddColumn(gauge);
  stats->AddColumn(x);
  stats->AddColumn(meanLevel);
  stats->AddColumn(meanHeight);
  stats->AddColumn(maxHeight);
  stats->AddColumn(waves);
  stats->AddColumn(samples);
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
  os << indent << "DensityArrayName: " << (this->DensityArrayName ? this->DensityArrayName : "") << "\n";
  os << indent << "TypeArrayName: " << (this->TypeArrayName ? this->TypeArrayName : "") << "\n";
  os << indent << "FluidType: " << this->FluidType << "\n";
  os << indent << "SmoothingLength: " << this->SmoothingLength << "\n";
  os << indent << "ParticleMass: " << this->ParticleMass << "\n";
  os << indent << "Kernel: " << this->Kernel << "\n";
}
