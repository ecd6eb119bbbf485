#include "vtkSPHPlatePressure.h"

#include "sphParticleData.h"
#include "sphPlateOutputs.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <algorithm>
#include <limits>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace
{
bool matches(const std::string& pattern, const std::string& name)
{
  if (!pattern.empty() && pattern.back() == '*')
  {
    return name.compare(0, pattern.size() - 1, pattern, 0, pattern.size() - 1) == 0;
  }
  return pattern == name;
}

// Fluid particles on one side of a plate row, in arrays of their own.
struct Side
{
  std::vector<float> x, z, density, pressure;
  double ZMin = 1e300, ZMax = -1e300;
  void Add(double px, double pz, float rho, float p)
  {
    x.push_back(float(px));
    z.push_back(float(pz));
    density.push_back(rho);
    pressure.push_back(p);
    ZMin = std::min(ZMin, pz);
    ZMax = std::max(ZMax, pz);
  }
  bool Empty() const { return x.empty(); }
  sph::ParticleView View(double mass) const
  {
    return sph::ParticleView{ x.size(), x.data(), z.data(), 1, density.data(), pressure.data(), nullptr, 1, float(mass) };
  }
};

// Splits sorted values into groups where consecutive values are more than gap apart.
template <class Key>
std::vector<std::vector<size_t>> split(std::vector<size_t> ids, Key key, double gap)
{
  std::sort(ids.begin(), ids.end(), [&](size_t a, size_t b) { return key(a) < key(b); });
  std::vector<std::vector<size_t>> groups;
  for (size_t k = 0; k < ids.size(); ++k)
  {
    if (k == 0 || key(ids[k]) - key(ids[k - 1]) > gap)
    {
      groups.emplace_back();
    }
    groups.back().push_back(ids[k]);
  }
  return groups;
}

// The particles with pressures, types and (selecting by part) parts, and a known spacing.
bool Load(vtkSPHPlatePressure* filter, vtkPointSet* input, sphvtk::ParticleData& p, std::string& error)
{
  sphvtk::ParticleSettings s = sphvtk::CommonSettings(filter);
  s.pressureArray = filter->GetPressureArrayName() ? filter->GetPressureArrayName() : "";
  s.partArray = filter->GetPartArrayName() ? filter->GetPartArrayName() : "";
  s.spacing = filter->GetParticleSpacing();
  if (!p.Load(input, s, true, !filter->GetSelectByBox(), error))
  {
    return false;
  }
  if (!p.HasType)
  {
    error = "no point array '" + s.typeArray + "' telling fluid from boundary particles";
    return false;
  }
  if (!(p.Spacing > 0))
  {
    error = "the particle spacing is unknown: set ParticleSpacing";
    return false;
  }
  return true;
}

// The boundary particles inside box (xmin xmax zmin zmax).
std::vector<size_t> SelectInBox(const sphvtk::ParticleData& p, const double box[4])
{
  std::vector<size_t> selected;
  for (size_t i = 0; i < p.Count; ++i)
  {
    const double x = p.X[i * p.Stride], z = p.Z[i * p.Stride];
    if (!p.Fluid[i] && x >= box[0] && x <= box[1] && z >= box[2] && z <= box[3])
    {
      selected.push_back(i);
    }
  }
  return selected;
}

// The boundary particles of the parts whose name or number matches one of the patterns.
std::vector<size_t> SelectParts(const sphvtk::ParticleData& p, const std::vector<std::string>& patterns)
{
  auto wanted = [&](long part) {
    const std::string number = std::to_string(part);
    const std::string name = part >= 0 && size_t(part) < p.PartNames.size() ? p.PartNames[size_t(part)] : number;
    for (const std::string& pat : patterns)
    {
      if (matches(pat, name) || matches(pat, number))
      {
        return true;
      }
    }
    return false;
  };
  std::vector<size_t> selected;
  for (size_t i = 0; i < p.Count; ++i)
  {
    if (!p.Fluid[i] && wanted(p.Part[i]))
    {
      selected.push_back(i);
    }
  }
  return selected;
}

// The words of PartNames, separated by commas or spaces.
std::vector<std::string> Patterns(const char* partNames)
{
  std::string names = partNames ? partNames : "";
  std::replace(names.begin(), names.end(), ',', ' ');
  std::istringstream words(names);
  std::vector<std::string> patterns;
  for (std::string w; words >> w;)
  {
    patterns.push_back(w);
  }
  return patterns;
}

bool Select(vtkSPHPlatePressure* filter, const sphvtk::ParticleData& p, std::vector<size_t>& selected, std::string& error)
{
  if (filter->GetSelectByBox())
  {
    selected = SelectInBox(p, filter->GetBox());
  }
  else
  {
    const std::vector<std::string> patterns = Patterns(filter->GetPartNames());
    if (patterns.empty())
    {
      error = "no parts named: set PartNames (or SelectByBox and Box)";
      return false;
    }
    selected = SelectParts(p, patterns);
  }
  if (selected.empty())
  {
    error = "the selection holds no boundary particle";
    return false;
  }
  return true;
}

// Row r of plates (their particles): the faces of each plate sampled every ds up the plate
// over the fluid on the face's side only, and the row's forces and levels.
void SampleRow(const sphvtk::ParticleData& p, int r, const std::vector<size_t>& row, double ds, sphvtk::PlateOutputs& out)
{
  const double dp = p.Spacing;
  auto X = [&](size_t i) { return double(p.X[i * p.Stride]); };
  auto Z = [&](size_t i) { return double(p.Z[i * p.Stride]); };
  const double rxMin = X(row.front()), rxMax = X(row.back());
  const double xc = 0.5 * (rxMin + rxMax);
  // The fluid on each side of the row, as its own particle set: the probes and the
  // water level at a face see only the water touching that face.
  Side sides[2];
  for (size_t i = 0; i < p.Count; ++i)
  {
    if (p.Fluid[i])
    {
      sides[X(i) < xc ? 0 : 1].Add(X(i), Z(i), p.Density[i], p.Pressure[i]);
    }
  }
  std::unique_ptr<sph::GaugeIndex> index[2];
  double level[2];
  const double faceX[2] = { rxMin - 0.5 * dp, rxMax + 0.5 * dp };
  for (int f = 0; f < 2; ++f)
  {
    index[f] = std::make_unique<sph::GaugeIndex>(sides[f].View(p.Mass), p.Kernel, p.H);
    // The water level 2h off the face (where the kernel no longer reaches the plate).
    const double xl = faceX[f] + (f == 0 ? -2.0 : 2.0) * p.H;
    level[f] = sides[f].Empty() ? std::numeric_limits<double>::quiet_NaN()
                                : index[f]->waterLevel(xl, sides[f].ZMin - 2.0 * p.H, sides[f].ZMax + 2.0 * p.H);
  }
  double force[2] = { 0.0, 0.0 };

  const auto plates = split(row, Z, 1.5 * dp);
  for (size_t k = 0; k < plates.size(); ++k)
  {
    double xMin = X(plates[k].front()), xMax = xMin;
    for (size_t i : plates[k])
    {
      xMin = std::min(xMin, X(i));
      xMax = std::max(xMax, X(i));
    }
    const double z0 = Z(plates[k].front()) - 0.5 * dp, z1 = Z(plates[k].back()) + 0.5 * dp;
    const int n = std::max(2, int(std::ceil((z1 - z0) / ds - 1e-9)) + 1);
    for (int face = 0; face < 2; ++face)
    {
      const double xf = face == 0 ? xMin - 0.5 * dp : xMax + 0.5 * dp;
      out.BeginFace(r, int(k), face, n);
      double prevZ = 0.0, prevP = 0.0;
      for (int m = 0; m < n; ++m)
      {
        const double z = z0 + (z1 - z0) * m / (n - 1);
        // Wet: below the water level beside the face and with fluid within reach.
        const double pr = z <= level[face] ? index[face]->probePressure(xf, z) : std::numeric_limits<double>::quiet_NaN();
        const double pv = std::isfinite(pr) ? pr : 0.0;
        out.Sample(r, int(k), face, xf, z, pr);
        if (m > 0)
        {
          force[face] += 0.5 * (pv + prevP) * (z - prevZ);
        }
        prevZ = z;
        prevP = pv;
      }
    }
  }
  out.Row(r, faceX, force, level);
}
} // namespace

vtkStandardNewMacro(vtkSPHPlatePressure);

vtkSPHPlatePressure::vtkSPHPlatePressure()
  : PartNames(nullptr)
  , SelectByBox(0)
  , Box{ 0, 0, 0, 0 }
  , SampleSpacing(0.0)
  , PressureArrayName(nullptr)
  , PartArrayName(nullptr)
  , ParticleSpacing(0.0)
{
  this->SetNumberOfOutputPorts(3);
  this->SetPressureArrayName("Pressure");
  this->SetPartArrayName("Part");
}

vtkSPHPlatePressure::~vtkSPHPlatePressure()
{
  this->SetPartNames(nullptr);
  this->SetPressureArrayName(nullptr);
  this->SetPartArrayName(nullptr);
}

vtkPolyData* vtkSPHPlatePressure::GetOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(0));
}

int vtkSPHPlatePressure::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port > 0 ? "vtkTable" : "vtkPolyData");
  return 1;
}

int vtkSPHPlatePressure::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  sphvtk::ParticleData p;
  std::vector<size_t> selected;
  std::string error;
  if (!Load(this, vtkPointSet::GetData(inputVector[0], 0), p, error) || !Select(this, p, selected, error))
  {
    vtkErrorMacro("Plate pressure: " << error);
    return 0;
  }
  const double ds = this->SampleSpacing > 0 ? this->SampleSpacing : 0.5 * p.Spacing;
  sphvtk::PlateOutputs out;
  const auto rows = split(selected, [&](size_t i) { return double(p.X[i * p.Stride]); }, 1.5 * p.Spacing);
  for (size_t r = 0; r < rows.size(); ++r)
  {
    SampleRow(p, int(r), rows[r], ds, out);
  }
  out.WriteTo(vtkPolyData::GetData(outputVector, 0), vtkTable::GetData(outputVector, 1), vtkTable::GetData(outputVector, 2));
  return 1;
}

void vtkSPHPlatePressure::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PartNames: " << (this->PartNames ? this->PartNames : "") << "\n";
  os << indent << "SelectByBox: " << this->SelectByBox << "\n";
  os << indent << "Box: " << this->Box[0] << " " << this->Box[1] << " " << this->Box[2] << " " << this->Box[3] << "\n";
  os << indent << "SampleSpacing: " << this->SampleSpacing << "\n";
  os << indent << "PressureArrayName: " << (this->PressureArrayName ? this->PressureArrayName : "") << "\n";
  os << indent << "PartArrayName: " << (this->PartArrayName ? this->PartArrayName : "") << "\n";
  os << indent << "ParticleSpacing: " << this->ParticleSpacing << "\n";
}
