#include "vtkSPHPlatePressure.h"

#include "sphParticleData.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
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
} // namespace

vtkStandardNewMacro(vtkSPHPlatePressure);

vtkSPHPlatePressure::vtkSPHPlatePressure()
  : PartNames(nullptr)
  , SelectByBox(0)
  , Box{ 0, 0, 0, 0 }
  , SampleSpacing(0.0)
  , DensityArrayName(nullptr)
  , PressureArrayName(nullptr)
  , TypeArrayName(nullptr)
  , PartArrayName(nullptr)
  , FluidType(0)
  , SmoothingLength(0.0)
  , ParticleMass(0.0)
  , ParticleSpacing(0.0)
  , Kernel(0)
{
  this->SetNumberOfOutputPorts(3);
  this->SetDensityArrayName("Density");
  this->SetPressureArrayName("Pressure");
  this->SetTypeArrayName("Type");
  this->SetPartArrayName("Part");
}

vtkSPHPlatePressure::~vtkSPHPlatePressure()
{
  this->SetPartNames(nullptr);
  this->SetDensityArrayName(nullptr);
  this->SetPressureArrayName(nullptr);
  this->SetTypeArrayName(nullptr);
  this->SetPartArrayName(nullptr);
}

int vtkSPHPlatePressure::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkSPHPlatePressure::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port > 0)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

int vtkSPHPlatePressure::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkPolyData* lines = vtkPolyData::GetData(outputVector, 0);
  vtkTable* profiles = vtkTable::GetData(outputVector, 1);
  vtkTable* forces = vtkTable::GetData(outputVector, 2);

  sphvtk::ParticleSettings s = sphvtk::CommonSettings(this);
  s.pressureArray = this->PressureArrayName ? this->PressureArrayName : "";
  s.partArray = this->PartArrayName ? this->PartArrayName : "";
  s.spacing = this->ParticleSpacing;
  sphvtk::ParticleData p;
  std::string error;
  if (!p.Load(input, s, true, !this->SelectByBox, error))
  {
    vtkErrorMacro("Plate pressure: " << error);
    return 0;
  }
  if (!p.HasType)
  {
    vtkErrorMacro("Plate pressure: no point array '" << s.typeArray << "' telling fluid from boundary particles");
    return 0;
  }
  const double dp = p.Spacing;
  if (!(dp > 0))
  {
    vtkErrorMacro("Plate pressure: the particle spacing is unknown: set ParticleSpacing");
    return 0;
  }

  // The selected boundary particles.
  std::vector<size_t> selected;
  if (this->SelectByBox)
  {
    for (size_t i = 0; i < p.Count; ++i)
    {
      const double x = p.X[i * p.Stride], z = p.Z[i * p.Stride];
      if (!p.Fluid[i] && x >= this->Box[0] && x <= this->Box[1] && z >= this->Box[2] && z <= this->Box[3])
      {
        selected.push_back(i);
      }
    }
  }
  else
  {
    std::vector<std::string> patterns;
    std::string names = this->PartNames ? this->PartNames : "";
    std::replace(names.begin(), names.end(), ',', ' ');
    std::istringstream words(names);
    for (std::string w; words >> w;)
    {
      patterns.push_back(w);
    }
    if (patterns.empty())
    {
      vtkErrorMacro("Plate pressure: no parts named: set PartNames (or SelectByBox and Box)");
      return 0;
    }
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
    for (size_t i = 0; i < p.Count; ++i)
    {
      if (!p.Fluid[i] && wanted(p.Part[i]))
      {
        selected.push_back(i);
      }
    }
  }
  if (selected.empty())
  {
    vtkErrorMacro("Plate pressure: the selection holds no boundary particle");
    return 0;
  }

  const double ds = this->SampleSpacing > 0 ? this->SampleSpacing : 0.5 * dp;
  auto X = [&](size_t i) { return double(p.X[i * p.Stride]); };
  auto Z = [&](size_t i) { return double(p.Z[i * p.Stride]); };

  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkDoubleArray> pressure, wet;
  pressure->SetName("Pressure");
  wet->SetName("Wet");
  vtkNew<vtkIntArray> cellRow, cellPlate, cellFace;
  cellRow->SetName("Row");
  cellPlate->SetName("Plate");
  cellFace->SetName("Face");
  vtkNew<vtkIntArray> tRow, tPlate, tFace;
  tRow->SetName("row");
  tPlate->SetName("plate");
  tFace->SetName("face");
  vtkNew<vtkDoubleArray> tX, tZ, tP;
  tX->SetName("x");
  tZ->SetName("z");
  tP->SetName("pressure");
  vtkNew<vtkIntArray> fRow;
  fRow->SetName("row");
  vtkNew<vtkDoubleArray> fXu, fXd, fUp, fDown, fNet;
  fXu->SetName("x_upstream");
  fXd->SetName("x_downstream");
  fUp->SetName("force_upstream");
  fDown->SetName("force_downstream");
  fNet->SetName("net_force");
  vtkNew<vtkDoubleArray> fLu, fLd;
  fLu->SetName("level_upstream");
  fLd->SetName("level_downstream");

  const auto rows = split(selected, X, 1.5 * dp);
  for (size_t r = 0; r < rows.size(); ++r)
  {
    double rxMin = X(rows[r].front()), rxMax = X(rows[r].back());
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

    const auto plates = split(rows[r], Z, 1.5 * dp);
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
        const sph::GaugeIndex& probe = *index[face];
        cells->InsertNextCell(n);
        double prevZ = 0.0, prevP = 0.0;
        for (int m = 0; m < n; ++m)
        {
          const double z = z0 + (z1 - z0) * m / (n - 1);
          // Wet: below the water level beside the face and with fluid within reach.
          const double pr = z <= level[face] ? probe.probePressure(xf, z) : std::numeric_limits<double>::quiet_NaN();
          const bool isWet = std::isfinite(pr);
          const double pv = isWet ? pr : 0.0;
          cells->InsertCellPoint(points->InsertNextPoint(xf, 0.0, z));
          pressure->InsertNextValue(pv);
          wet->InsertNextValue(isWet ? 1.0 : 0.0);
          tRow->InsertNextValue(int(r));
          tPlate->InsertNextValue(int(k));
          tFace->InsertNextValue(face);
          tX->InsertNextValue(xf);
          tZ->InsertNextValue(z);
          tP->InsertNextValue(pr);
          if (m > 0)
          {
            force[face] += 0.5 * (pv + prevP) * (z - prevZ);
          }
          prevZ = z;
          prevP = pv;
        }
        cellRow->InsertNextValue(int(r));
        cellPlate->InsertNextValue(int(k));
        cellFace->InsertNextValue(face);
      }
    }
    fRow->InsertNextValue(int(r));
    fXu->InsertNextValue(faceX[0]);
    fXd->InsertNextValue(faceX[1]);
    fUp->InsertNextValue(force[0]);
    fDown->InsertNextValue(force[1]);
    fNet->InsertNextValue(force[0] - force[1]);
    fLu->InsertNextValue(level[0]);
    fLd->InsertNextValue(level[1]);
  }

  lines->SetPoints(points);
  lines->SetLines(cells);
  lines->GetPointData()->AddArray(pressure);
  lines->GetPointData()->AddArray(wet);
  lines->GetPointData()->SetActiveScalars("Pressure");
  lines->GetCellData()->AddArray(cellRow);
  lines->GetCellData()->AddArray(cellPlate);
  lines->GetCellData()->AddArray(cellFace);
  profiles->AddColumn(tRow);
  profiles->AddColumn(tPlate);
  profiles->AddColumn(tFace);
  profiles->AddColumn(tX);
  profiles->AddColumn(tZ);
  profiles->AddColumn(tP);
  forces->AddColumn(fRow);
  forces->AddColumn(fXu);
  forces->AddColumn(fXd);
  forces->AddColumn(fUp);
  forces->AddColumn(fDown);
  forces->AddColumn(fNet);
  forces->AddColumn(fLu);
  forces->AddColumn(fLd);
  return 1;
}

void vtkSPHPlatePressure::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PartNames: " << (this->PartNames ? this->PartNames : "") << "\n";
  os << indent << "SelectByBox: " << this->SelectByBox << "\n";
  os << indent << "Box: " << this->Box[0] << " " << this->Box[1] << " " << this->Box[2] << " " << this->Box[3] << "\n";
  os << indent << "SampleSpacing: " << this->SampleSpacing << "\n";
  os << indent << "FluidType: " << this->FluidType << "\n";
  os << indent << "SmoothingLength: " << this->SmoothingLength << "\n";
  os << indent << "ParticleMass: " << this->ParticleMass << "\n";
  os << indent << "ParticleSpacing: " << this->ParticleSpacing << "\n";
  os << indent << "Kernel: " << this->Kernel << "\n";
}
