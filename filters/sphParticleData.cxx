#include "sphParticleData.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSPHParticleFilter.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>

namespace sphvtk
{

double FieldNumber(vtkFieldData* fd, const char* name, double fallback)
{
  if (!fd)
  {
    return fallback;
  }
  vtkDataArray* a = fd->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? a->GetComponent(0, 0) : fallback;
}

std::string FieldString(vtkFieldData* fd, const char* name, const std::string& fallback)
{
  if (!fd)
  {
    return fallback;
  }
  auto* a = vtkStringArray::SafeDownCast(fd->GetAbstractArray(name));
  return a && a->GetNumberOfValues() > 0 ? a->GetValue(0) : fallback;
}

double DataTime(vtkDataObject* data, double fallback, bool* has)
{
  const bool here = data && data->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP());
  if (has)
  {
    *has = here;
  }
  return here ? data->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()) : fallback;
}

ParticleSettings CommonSettings(vtkSPHParticleFilter* filter)
{
  ParticleSettings s;
  s.densityArray = filter->GetDensityArrayName() ? filter->GetDensityArrayName() : "";
  s.typeArray = filter->GetTypeArrayName() ? filter->GetTypeArrayName() : "";
  s.fluidType = filter->GetFluidType();
  s.h = filter->GetSmoothingLength();
  s.mass = filter->GetParticleMass();
  s.kernel = filter->GetKernel();
  return s;
}

bool ParticleData::Load(vtkPointSet* input, const ParticleSettings& s, bool needPressure, bool needPart,
  std::string& error)
{
  if (!input || !input->GetPoints())
  {
    error = "the input has no points";
    return false;
  }
  vtkFieldData* fd = input->GetFieldData();
  vtkPointData* pd = input->GetPointData();
  this->Count = size_t(input->GetNumberOfPoints());
  input->GetBounds(this->Bounds);
  this->Time = DataTime(input, 0.0, &this->HasTime);

  // Positions: the points' x and z, in place when they are floats (the SPH Flume source's
  // are), so that the arithmetic sees exactly the floats the core used.
  vtkDataArray* pts = input->GetPoints()->GetData();
  if (auto* f = vtkFloatArray::SafeDownCast(pts))
  {
    this->X = f->GetPointer(0);
    this->Z = this->X + 2;
    this->Stride = 3;
  }
  else
  {
    this->XZCopy.resize(2 * this->Count);
    for (size_t i = 0; i < this->Count; ++i)
    {
      double p[3];
      pts->GetTuple(vtkIdType(i), p);
      this->XZCopy[2 * i] = float(p[0]);
      this->XZCopy[2 * i + 1] = float(p[2]);
    }
    this->X = this->XZCopy.data();
    this->Z = this->X + 1;
    this->Stride = 2;
  }

  auto floats = [&](const std::string& name, std::vector<float>& out, const char* what) {
    vtkDataArray* a = pd->GetArray(name.c_str());
    if (!a || a->GetNumberOfComponents() != 1)
    {
      error = std::string("no one-component point array '") + name + "' for the " + what +
        " (set the filter's " + what + " array name)";
      return false;
    }
    out.resize(this->Count);
    for (size_t i = 0; i < this->Count; ++i)
    {
      out[i] = float(a->GetComponent(vtkIdType(i), 0));
    }
    return true;
  };
  if (!floats(s.densityArray, this->Density, "density"))
  {
    return false;
  }
  if (needPressure && !floats(s.pressureArray, this->Pressure, "pressure"))
  {
    return false;
  }
  this->Fluid.assign(this->Count, 1);
  this->Type.assign(this->Count, s.fluidType);
  vtkDataArray* type = s.typeArray.empty() ? nullptr : pd->GetArray(s.typeArray.c_str());
  this->HasType = type != nullptr;
  if (type)
  {
    for (size_t i = 0; i < this->Count; ++i)
    {
      this->Type[i] = std::lround(type->GetComponent(vtkIdType(i), 0));
      this->Fluid[i] = this->Type[i] == s.fluidType;
    }
  }
  if (needPart)
  {
    vtkDataArray* part = pd->GetArray(s.partArray.c_str());
    if (!part)
    {
      error = "no point array '" + s.partArray + "' naming the parts (set the part array name)";
      return false;
    }
    this->Part.resize(this->Count);
    for (size_t i = 0; i < this->Count; ++i)
    {
      this->Part[i] = std::lround(part->GetComponent(vtkIdType(i), 0));
    }
  }

  this->H = s.h > 0 ? s.h : FieldNumber(fd, "SmoothingLength", 0.0);
  if (!(this->H > 0))
  {
    error = "the smoothing length is unknown: set SmoothingLength (the input has no SmoothingLength field)";
    return false;
  }
  this->Mass = s.mass > 0 ? s.mass : FieldNumber(fd, "ParticleMass", 0.0);
  if (!(this->Mass > 0))
  {
    error = "the particle mass is unknown: set ParticleMass (rho0 dp^2 in 2-D; the input has no ParticleMass field)";
    return false;
  }
  this->Spacing = s.spacing > 0 ? s.spacing : FieldNumber(fd, "ParticleSpacing", 0.0);
  std::string kernel = FieldString(fd, "Kernel", "wendland");
  if (s.kernel == 1)
  {
    kernel = "wendland";
  }
  else if (s.kernel == 2)
  {
    kernel = "cubic";
  }
  this->Kernel = kernel == "cubic" ? sph::KernelKind::CubicSpline : sph::KernelKind::WendlandC2;

  this->HasGaugeRange = fd && fd->GetArray("GaugeZMin") && fd->GetArray("GaugeZMax");
  this->GaugeZMin = FieldNumber(fd, "GaugeZMin", 0.0);
  this->GaugeZMax = FieldNumber(fd, "GaugeZMax", 0.0);
  this->GaugeNames.clear();
  this->GaugeX.clear();
  this->PartNames.clear();
  this->ProbeNames.clear();
  this->ProbeX.clear();
  this->ProbeZ.clear();
  if (fd)
  {
    auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray("GaugeNames"));
    vtkDataArray* xs = fd->GetArray("GaugeX");
    if (names && xs && names->GetNumberOfValues() == xs->GetNumberOfTuples())
    {
      for (vtkIdType i = 0; i < names->GetNumberOfValues(); ++i)
      {
        this->GaugeNames.push_back(names->GetValue(i));
        this->GaugeX.push_back(xs->GetComponent(i, 0));
      }
    }
    auto* pnames = vtkStringArray::SafeDownCast(fd->GetAbstractArray("ProbeNames"));
    vtkDataArray* px = fd->GetArray("ProbeX");
    vtkDataArray* pz = fd->GetArray("ProbeZ");
    if (pnames && px && pz && pnames->GetNumberOfValues() == px->GetNumberOfTuples() &&
      px->GetNumberOfTuples() == pz->GetNumberOfTuples())
    {
      for (vtkIdType i = 0; i < pnames->GetNumberOfValues(); ++i)
      {
        this->ProbeNames.push_back(pnames->GetValue(i));
        this->ProbeX.push_back(px->GetComponent(i, 0));
        this->ProbeZ.push_back(pz->GetComponent(i, 0));
      }
    }
    if (auto* parts = vtkStringArray::SafeDownCast(fd->GetAbstractArray("PartNames")))
    {
      for (vtkIdType i = 0; i < parts->GetNumberOfValues(); ++i)
      {
        this->PartNames.push_back(parts->GetValue(i));
      }
    }
  }
  return true;
}

bool ParticleData::LoadPressure(vtkPointSet* input, const std::string& name, std::string& error)
{
  vtkDataArray* a = input->GetPointData()->GetArray(name.c_str());
  if (!a || a->GetNumberOfComponents() != 1)
  {
    error = "no one-component point array '" + name + "' for the pressure (set the filter's pressure array name)";
    return false;
  }
  this->Pressure.resize(this->Count);
  for (size_t i = 0; i < this->Count; ++i)
  {
    this->Pressure[i] = float(a->GetComponent(vtkIdType(i), 0));
  }
  return true;
}

sph::ParticleView ParticleData::View() const
{
  return this->View(this->Fluid);
}

sph::ParticleView ParticleData::View(const std::vector<uint8_t>& mask) const
{
  return sph::ParticleView{ this->Count, this->X, this->Z, this->Stride, this->Density.data(),
    this->Pressure.empty() ? nullptr : this->Pressure.data(), mask.data(), 1, float(this->Mass) };
}

} // namespace sphvtk
