#include "vtkSPHFreeSurface.h"

#include "sphParticleData.h"

#include "vtkClipPolyData.h"
#include "vtkContourFilter.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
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

vtkStandardNewMacro(vtkSPHFreeSurface);

vtkSPHFreeSurface::vtkSPHFreeSurface()
  : GridSpacingFactor(0.25)
  , ContourValue(0.5)
  , MinimumFluidShare(0.5)
  , MaximumAirSideFraction(0.25)
  , DensityArrayName(nullptr)
  , TypeArrayName(nullptr)
  , FluidType(0)
  , SmoothingLength(0.0)
  , ParticleMass(0.0)
  , Kernel(0)
{
  this->SetNumberOfOutputPorts(2);
  this->SetDensityArrayName("Density");
  this->SetTypeArrayName("Type");
}

vtkSPHFreeSurface::~vtkSPHFreeSurface()
{
  this->SetDensityArrayName(nullptr);
  this->SetTypeArrayName(nullptr);
}

int vtkSPHFreeSurface::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkSPHFreeSurface::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkImageData");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

int vtkSPHFreeSurface::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkImageData* gridOut = vtkImageData::GetData(outputVector, 1);

  const sphvtk::ParticleSettings s = sphvtk::CommonSettings(this);
  sphvtk::ParticleData p;
  std::string error;
  if (!p.Load(input, s, false, false, error))
  {
    vtkErrorMacro("Free surface: " << error);
    return 0;
  }

  // The particles in the x-y plane (z -> y), as vtkSPHInterpolator works in 2-D there.
  const vtkIdType n = vtkIdType(p.Count);
  vtkNew<vtkPolyData> source;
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
  double lo[2] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX }, hi[2] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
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
  if (lo[0] > hi[0])
  {
    vtkWarningMacro("Free surface: no fluid particle");
    return 1;
  }
  source->SetPoints(points);
  source->GetPointData()->AddArray(density);
  source->GetPointData()->AddArray(mass);
  source->GetPointData()->AddArray(fluid);

  const double h = p.H, ds = this->GridSpacingFactor * h, pad = 2.0 * h + 2.0 * ds;
  const int nx = int(std::ceil((hi[0] - lo[0] + 2 * pad) / ds)) + 1;
  const int nz = int(std::ceil((hi[1] - lo[1] + 2 * pad) / ds)) + 1;
  vtkNew<vtkImageData> grid;
  grid->SetOrigin(lo[0] - pad, lo[1] - pad, 0.0);
  grid->SetSpacing(ds, ds, ds);
  grid->SetDimensions(nx, nz, 1);

  vtkSmartPointer<vtkSPHKernel> kernel;
  if (p.Kernel == sph::KernelKind::CubicSpline)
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
  vtkNew<vtkImageData> field;
  field->ShallowCopy(interpolator->GetOutput());
  field->GetPointData()->SetActiveScalars("VolumeFraction");

  vtkNew<vtkContourFilter> contour;
  contour->SetInputData(field);
  contour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "VolumeFraction");
  contour->SetValue(0, this->ContourValue);
  vtkNew<vtkProbeFilter> probe;
  probe->SetInputConnection(contour->GetOutputPort());
  probe->SetSourceData(field);
  probe->Update();
  vtkNew<vtkPolyData> probed;
  probed->ShallowCopy(probe->GetOutput());

  // The air side of each contour point: the volume fraction 2h away down its gradient. A
  // real surface has air (about 0) there; the thin gaps SPH leaves between the water and
  // walls or the bed (under 2h wide) have water or solid again.
  vtkDataArray* c = field->GetPointData()->GetArray("VolumeFraction");
  auto sample = [&](double x, double y) {
    const double fi = (x - (lo[0] - pad)) / ds, fj = (y - (lo[1] - pad)) / ds;
    const int i = std::max(0, std::min(nx - 2, int(std::floor(fi))));
    const int j = std::max(0, std::min(nz - 2, int(std::floor(fj))));
    const double u = std::max(0.0, std::min(1.0, fi - i)), v = std::max(0.0, std::min(1.0, fj - j));
    auto at = [&](int a, int b) { return c->GetComponent(vtkIdType(b) * nx + a, 0); };
    return (1 - u) * (1 - v) * at(i, j) + u * (1 - v) * at(i + 1, j) + (1 - u) * v * at(i, j + 1) + u * v * at(i + 1, j + 1);
  };
  vtkNew<vtkFloatArray> airSide;
  airSide->SetName("AirSide");
  airSide->SetNumberOfTuples(probed->GetNumberOfPoints());
  for (vtkIdType k = 0; k < probed->GetNumberOfPoints(); ++k)
  {
    double q[3];
    probed->GetPoint(k, q);
    const double gx = (sample(q[0] + ds, q[1]) - sample(q[0] - ds, q[1])) / (2 * ds);
    const double gy = (sample(q[0], q[1] + ds) - sample(q[0], q[1] - ds)) / (2 * ds);
    const double g = std::hypot(gx, gy);
    airSide->SetValue(k, g > 0 ? float(sample(q[0] - 2 * h * gx / g, q[1] - 2 * h * gy / g)) : 1.f);
  }
  probed->GetPointData()->AddArray(airSide);
  probed->GetPointData()->SetActiveScalars("FluidShare");
  vtkNew<vtkClipPolyData> clip;
  clip->SetInputData(probed);
  clip->SetValue(this->MinimumFluidShare);
  clip->Update();
  vtkNew<vtkPolyData> shared;
  shared->ShallowCopy(clip->GetOutput());
  shared->GetPointData()->SetActiveScalars("AirSide");
  vtkNew<vtkClipPolyData> clipGaps;
  clipGaps->SetInputData(shared);
  clipGaps->SetValue(this->MaximumAirSideFraction);
  clipGaps->InsideOutOn();
  vtkNew<vtkStripper> stripper;
  stripper->SetInputConnection(clipGaps->GetOutputPort());
  stripper->JoinContiguousSegmentsOn();
  stripper->Update();

  // Back to the x-z plane; keep only the geometry and the fluid share.
  vtkPolyData* line = stripper->GetOutput();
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

  // The grid, re-laid in the x-z plane (same point order: x fastest, then z).
  gridOut->SetOrigin(lo[0] - pad, 0.0, lo[1] - pad);
  gridOut->SetSpacing(ds, ds, ds);
  gridOut->SetDimensions(nx, 1, nz);
  for (const char* name : { "VolumeFraction", "FluidShare" })
  {
    if (vtkDataArray* a = field->GetPointData()->GetArray(name))
    {
      gridOut->GetPointData()->AddArray(a);
    }
  }
  gridOut->GetPointData()->SetActiveScalars("VolumeFraction");
  return 1;
}

void vtkSPHFreeSurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GridSpacingFactor: " << this->GridSpacingFactor << "\n";
  os << indent << "ContourValue: " << this->ContourValue << "\n";
  os << indent << "MinimumFluidShare: " << this->MinimumFluidShare << "\n";
  os << indent << "MaximumAirSideFraction: " << this->MaximumAirSideFraction << "\n";
  os << indent << "FluidType: " << this->FluidType << "\n";
  os << indent << "SmoothingLength: " << this->SmoothingLength << "\n";
  os << indent << "ParticleMass: " << this->ParticleMass << "\n";
  os << indent << "Kernel: " << this->Kernel << "\n";
}
