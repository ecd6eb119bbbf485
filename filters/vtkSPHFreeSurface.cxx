#include "vtkSPHFreeSurface.h"

#include "sphParticleData.h"

#include "vtkClipPolyData.h"
#include "vtkContourFilter.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProbeFilter.h"
#include "vtkSPHCubicKernel.h"
#include "vtkSPHInterpolator.h"
#include "vtkSmartPointer.h"
#include "vtkStripper.h"
#include "vtkWendlandQuinticKernel.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
// The regular x-z grid around the fluid, padded by the kernel support and two spacings; its
// points are laid x fastest, then z, as the interpolator's and the output's are.
struct Grid
{
  double X0, Z0, Ds;
  int Nx, Nz;

  // The bilinear interpolation of point array c at (x, z), clamped to the grid.
  double Sample(vtkDataArray* c, double x, double z) const
  {
    const double fi = (x - this->X0) / this->Ds, fj = (z - this->Z0) / this->Ds;
    const int i = std::max(0, std::min(this->Nx - 2, int(std::floor(fi))));
    const int j = std::max(0, std::min(this->Nz - 2, int(std::floor(fj))));
    const double u = std::max(0.0, std::min(1.0, fi - i)), v = std::max(0.0, std::min(1.0, fj - j));
    auto at = [&](int a, int b) { return c->GetComponent(vtkIdType(b) * this->Nx + a, 0); };
    return (1 - u) * (1 - v) * at(i, j) + u * (1 - v) * at(i + 1, j) + (1 - u) * v * at(i, j + 1) + u * v * at(i + 1, j + 1);
  }
};

// The particles in the x-y plane (z -> y), as vtkSPHInterpolator works in 2-D there, with
// Density, Mass and FluidShare (1 fluid, 0 boundary); lo and hi bound the fluid particles.
vtkSmartPointer<vtkPolyData> MakeSource(const sphvtk::ParticleData& p, double lo[2], double hi[2])
{
  const vtkIdType n = vtkIdType(p.Count);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  vtkNew<vtkFloatArray> density, mass, fluid;
  density->SetName("Density");
  density->SetNumberOfTuples(n);
  mass->SetName("Mass");
  mass->SetNumberOfTuples(n);
  fluid->SetName("FluidShare");
  fluid->SetNumberOfTuples(n);
  lo[0] = lo[1] = VTK_DOUBLE_MAX;
  hi[0] = hi[1] = -VTK_DOUBLE_MAX;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const float x = p.X[i * p.Stride], z = p.Z[i * p.Stride];
    points->SetPoint(i, x, z, 0.0);
    density->SetValue(i, p.Density[i]);
    mass->SetValue(i, float(p.Mass));
    fluid->SetValue(i, p.Fluid[i] ? 1.f : 0.f);
    if (p.Fluid[i])
    {
      lo[0] = std::min(lo[0], double(x));
      lo[1] = std::min(lo[1], double(z));
      hi[0] = std::max(hi[0], double(x));
      hi[1] = std::max(hi[1], double(z));
    }
  }
  auto source = vtkSmartPointer<vtkPolyData>::New();
  source->SetPoints(points);
  source->GetPointData()->AddArray(density);
  source->GetPointData()->AddArray(mass);
  source->GetPointData()->AddArray(fluid);
  return source;
}

Grid MakeGrid(const double lo[2], const double hi[2], double h, double spacingFactor)
{
  const double ds = spacingFactor * h, pad = 2.0 * h + 2.0 * ds;
  const int nx = int(std::ceil((hi[0] - lo[0] + 2 * pad) / ds)) + 1;
  const int nz = int(std::ceil((hi[1] - lo[1] + 2 * pad) / ds)) + 1;
  return Grid{ lo[0] - pad, lo[1] - pad, ds, nx, nz };
}

// VolumeFraction (the Shepard sum of m/rho W) and the Shepard-normalised FluidShare on the
// grid, in the x-y plane.
vtkSmartPointer<vtkImageData> Interpolate(vtkPolyData* source, const Grid& g, sph::KernelKind kind, double h)
{
  vtkNew<vtkImageData> grid;
  grid->SetOrigin(g.X0, g.Z0, 0.0);
  grid->SetSpacing(g.Ds, g.Ds, g.Ds);
  grid->SetDimensions(g.Nx, g.Nz, 1);

  vtkSmartPointer<vtkSPHKernel> kernel;
  if (kind == sph::KernelKind::CubicSpline)
  {
    kernel = vtkSmartPointer<vtkSPHCubicKernel>::New();
  }
  else
  {
    kernel = vtkSmartPointer<vtkWendlandQuinticKernel>::New();
  }
  kernel->SetDimension(2);
  kernel->SetSpatialStep(h);

  vtkNew<vtkSPHInterpolator> interpolator;
  interpolator->SetInputData(grid);
  interpolator->SetSourceData(source);
  interpolator->SetKernel(kernel);
  interpolator->SetDensityArrayName("Density");
  interpolator->SetMassArrayName("Mass");
  interpolator->ComputeShepardSumOn();
  interpolator->SetShepardSumArrayName("VolumeFraction");
  interpolator->ShepardNormalizationOn();
  interpolator->SetNullPointsStrategyToNullValue();
  interpolator->SetNullValue(0.0);
  interpolator->Update();
  auto field = vtkSmartPointer<vtkImageData>::New();
  field->ShallowCopy(interpolator->GetOutput());
  field->GetPointData()->SetActiveScalars("VolumeFraction");
  return field;
}

// The contour VolumeFraction = value, with the field's arrays at its points.
vtkSmartPointer<vtkPolyData> Contour(vtkImageData* field, double value)
{
  vtkNew<vtkContourFilter> contour;
  contour->SetInputData(field);
  contour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "VolumeFraction");
  contour->SetValue(0, value);
  vtkNew<vtkProbeFilter> probe;
  probe->SetInputConnection(contour->GetOutputPort());
  probe->SetSourceData(field);
  probe->Update();
  auto probed = vtkSmartPointer<vtkPolyData>::New();
  probed->ShallowCopy(probe->GetOutput());
  return probed;
}

// AirSide: the volume fraction 2h away from each contour point down its gradient. A real
// surface has air (about 0) there; the thin gaps SPH leaves between the water and walls or
// the bed (under 2h wide) have water or solid again.
void AddAirSide(vtkPolyData* contour, vtkImageData* field, const Grid& g, double h)
{
  vtkDataArray* c = field->GetPointData()->GetArray("VolumeFraction");
  const double ds = g.Ds;
  vtkNew<vtkFloatArray> airSide;
  airSide->SetName("AirSide");
  airSide->SetNumberOfTuples(contour->GetNumberOfPoints());
  for (vtkIdType k = 0; k < contour->GetNumberOfPoints(); ++k)
  {
    double q[3];
    contour->GetPoint(k, q);
    const double gx = (g.Sample(c, q[0] + ds, q[1]) - g.Sample(c, q[0] - ds, q[1])) / (2 * ds);
    const double gy = (g.Sample(c, q[0], q[1] + ds) - g.Sample(c, q[0], q[1] - ds)) / (2 * ds);
    const double grad = std::hypot(gx, gy);
    airSide->SetValue(k, grad > 0 ? float(g.Sample(c, q[0] - 2 * h * gx / grad, q[1] - 2 * h * gy / grad)) : 1.f);
  }
  contour->GetPointData()->AddArray(airSide);
}

// The contour where FluidShare >= minShare and AirSide <= maxAirSide, joined into polylines.
vtkSmartPointer<vtkPolyData> KeepSurface(vtkPolyData* contour, double minShare, double maxAirSide)
{
  contour->GetPointData()->SetActiveScalars("FluidShare");
  vtkNew<vtkClipPolyData> clip;
  clip->SetInputData(contour);
  clip->SetValue(minShare);
  clip->Update();
  vtkNew<vtkPolyData> shared;
  shared->ShallowCopy(clip->GetOutput());
  shared->GetPointData()->SetActiveScalars("AirSide");
  vtkNew<vtkClipPolyData> clipGaps;
  clipGaps->SetInputData(shared);
  clipGaps->SetValue(maxAirSide);
  clipGaps->InsideOutOn();
  vtkNew<vtkStripper> stripper;
  stripper->SetInputConnection(clipGaps->GetOutputPort());
  stripper->JoinContiguousSegmentsOn();
  stripper->Update();
  return stripper->GetOutput();
}

// Back to the x-z plane; only the geometry and the fluid share.
void WriteSurface(vtkPolyData* line, vtkPolyData* output)
{
  vtkNew<vtkPoints> xz;
  xz->SetNumberOfPoints(line->GetNumberOfPoints());
  for (vtkIdType i = 0; i < line->GetNumberOfPoints(); ++i)
  {
    double q[3];
    line->GetPoint(i, q);
    xz->SetPoint(i, q[0], 0.0, q[1]);
  }
  output->SetPoints(xz);
  output->SetLines(line->GetLines());
  if (vtkDataArray* share = line->GetPointData()->GetArray("FluidShare"))
  {
    output->GetPointData()->AddArray(share);
  }
}

// The grid, re-laid in the x-z plane (same point order: x fastest, then z).
void WriteGrid(vtkImageData* field, const Grid& g, vtkImageData* gridOut)
{
  gridOut->SetOrigin(g.X0, 0.0, g.Z0);
  gridOut->SetSpacing(g.Ds, g.Ds, g.Ds);
  gridOut->SetDimensions(g.Nx, 1, g.Nz);
  for (const char* name : { "VolumeFraction", "FluidShare" })
  {
    if (vtkDataArray* a = field->GetPointData()->GetArray(name))
    {
      gridOut->GetPointData()->AddArray(a);
    }
  }
  gridOut->GetPointData()->SetActiveScalars("VolumeFraction");
}
} // namespace

vtkStandardNewMacro(vtkSPHFreeSurface);

vtkSPHFreeSurface::vtkSPHFreeSurface()
  : GridSpacingFactor(0.25)
  , ContourValue(0.5)
  , MinimumFluidShare(0.5)
  , MaximumAirSideFraction(0.25)
{
  this->SetNumberOfOutputPorts(2);
}

vtkSPHFreeSurface::~vtkSPHFreeSurface() = default;

vtkPolyData* vtkSPHFreeSurface::GetOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(0));
}

int vtkSPHFreeSurface::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 1 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

int vtkSPHFreeSurface::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  sphvtk::ParticleData p;
  std::string error;
  if (!p.Load(input, sphvtk::CommonSettings(this), false, false, error))
  {
    vtkErrorMacro("Free surface: " << error);
    return 0;
  }
  double lo[2], hi[2];
  vtkSmartPointer<vtkPolyData> source = MakeSource(p, lo, hi);
  if (lo[0] > hi[0])
  {
    vtkWarningMacro("Free surface: no fluid particle");
    return 1;
  }
  const Grid grid = MakeGrid(lo, hi, p.H, this->GridSpacingFactor);
  vtkSmartPointer<vtkImageData> field = Interpolate(source, grid, p.Kernel, p.H);
  vtkSmartPointer<vtkPolyData> contour = Contour(field, this->ContourValue);
  AddAirSide(contour, field, grid, p.H);
  WriteSurface(KeepSurface(contour, this->MinimumFluidShare, this->MaximumAirSideFraction),
    vtkPolyData::GetData(outputVector, 0));
  WriteGrid(field, grid, vtkImageData::GetData(outputVector, 1));
  return 1;
}

void vtkSPHFreeSurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GridSpacingFactor: " << this->GridSpacingFactor << "\n";
  os << indent << "ContourValue: " << this->ContourValue << "\n";
  os << indent << "MinimumFluidShare: " << this->MinimumFluidShare << "\n";
  os << indent << "MaximumAirSideFraction: " << this->MaximumAirSideFraction << "\n";
}
