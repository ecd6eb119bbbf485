// The SPH filters on small hand-made particle sets (no simulation): levels, plate-face
// pressures and forces, the free surface, error handling. Expected values come from the
// configuration (depths, hydrostatics), and the gauge filter must equal the core's
// sph::GaugeIndex on the same arrays exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sphflume/gauges.hpp"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSPHFreeSurface.h"
#include "vtkSPHPlatePressure.h"
#include "vtkSPHWaveGauge.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

namespace {

constexpr double kRho0 = 1000.0, kG = 9.81, kDp = 0.02, kH = 1.5 * kDp, kMass = kRho0 * kDp * kDp;

struct Builder {
  std::vector<double> x, z, p;
  std::vector<int> type;
  void add(double px, double pz, int t, double pressure) {
    x.push_back(px);
    z.push_back(pz);
    type.push_back(t);
    p.push_back(pressure);
  }
  // A lattice of fluid with hydrostatic pressure for a surface at top, in [x0, x1] x [0, top].
  void water(double x0, double x1, double top) {
    for (double px = x0 + kDp / 2; px < x1; px += kDp)
      for (double pz = kDp / 2; pz < top; pz += kDp) add(px, pz, 0, kRho0 * kG * (top - pz));
  }
  void solid(double x0, double x1, double z0, double z1) {
    for (double px = x0 + kDp / 2; px < x1; px += kDp)
      for (double pz = z0 + kDp / 2; pz < z1; pz += kDp) add(px, pz, 1, 0.0);
  }
  vtkSmartPointer<vtkPolyData> polydata(bool doublePoints = false, bool fieldData = true) const {
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> pts;
    pts->SetDataType(doublePoints ? VTK_DOUBLE : VTK_FLOAT);
    vtkNew<vtkFloatArray> rho, pres;
    rho->SetName("Rho");
    pres->SetName("P");
    vtkNew<vtkIntArray> type;
    type->SetName("Kind");
    vtkNew<vtkCellArray> verts;
    for (size_t i = 0; i < x.size(); ++i) {
      pts->InsertNextPoint(x[i], 0.0, z[i]);
      rho->InsertNextValue(float(kRho0));
      pres->InsertNextValue(float(p[i]));
      type->InsertNextValue(type_value(i));
      verts->InsertNextCell(1);
      verts->InsertCellPoint(vtkIdType(i));
    }
    pd->SetPoints(pts);
    pd->SetVerts(verts);
    pd->GetPointData()->AddArray(rho);
    pd->GetPointData()->AddArray(pres);
    pd->GetPointData()->AddArray(type);
    if (fieldData) {
      for (auto [name, v] : {std::pair<const char*, double>{"SmoothingLength", kH}, {"ParticleMass", kMass}, {"ParticleSpacing", kDp}}) {
        vtkNew<vtkDoubleArray> a;
        a->SetName(name);
        a->InsertNextValue(v);
        pd->GetFieldData()->AddArray(a);
      }
    }
    return pd;
  }
  // Fluid is type 7 here, to exercise the FluidType setting (as DualSPHysics' 3).
  int type_value(size_t i) const { return type[i] == 0 ? 7 : 1; }
};

// A time-dependent source of a lattice whose top follows 0.3 + A sin(2 pi t / T) (the top
// rows' particles added or removed): the hydrograph an over-all-time-steps gauge must see.
class WaveLattice : public vtkPolyDataAlgorithm {
 public:
  static WaveLattice* New();
  vtkTypeMacro(WaveLattice, vtkPolyDataAlgorithm);
  static constexpr double kA = 0.06, kT = 1.0;
  std::vector<double> times;
  static double top(double t) { return 0.3 + kA * std::sin(2 * M_PI * t / kT); }

 protected:
  WaveLattice() {
    this->SetNumberOfInputPorts(0);
    for (int k = 0; k <= 40; ++k) times.push_back(0.05 * k);
  }
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override {
    vtkInformation* info = out->GetInformationObject(0);
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), int(times.size()));
    double range[2] = {times.front(), times.back()};
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
    return 1;
  }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override;
};
vtkStandardNewMacro(WaveLattice);

template <class F>
void useNames(F* f) {
  f->SetDensityArrayName("Rho");
  f->SetTypeArrayName("Kind");
  f->SetFluidType(7);
}

int WaveLattice::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) {
  vtkInformation* info = out->GetInformationObject(0);
  const double t = info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()) ? info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()) : 0.0;
  Builder b;
  b.water(0.0, 1.0, 0.3 + kA);  // the tallest lattice, cut at the level below
  Builder cut;
  for (size_t i = 0; i < b.x.size(); ++i)
    if (b.z[i] < top(t)) cut.add(b.x[i], b.z[i], 0, 0.0);
  cut.solid(0.0, 1.0, -3 * kDp, 0.0);
  vtkPolyData* pd = vtkPolyData::GetData(out, 0);
  pd->ShallowCopy(cut.polydata());
  pd->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
  return 1;
}

}  // namespace

TEST(WaveGauge, OverAllTimeStepsGivesTheHydrographAndWaveHeights) {
  vtkNew<WaveLattice> waves;
  vtkNew<vtkSPHWaveGauge> gauge;
  useNames(gauge.Get());
  gauge->SetInputConnection(waves->GetOutputPort());
  gauge->AddGaugePosition(0.5);
  gauge->SetLevelZMin(-0.2);
  gauge->SetLevelZMax(0.6);
  gauge->ComputeOverAllTimeStepsOn();
  gauge->SetWindowStart(0.0);
  gauge->SetWindowEnd(2.0);
  gauge->Update();
  vtkTable* h = gauge->GetOutput(0);
  ASSERT_EQ(h->GetNumberOfRows(), 41);
  for (vtkIdType r = 0; r < h->GetNumberOfRows(); ++r) {
    const double t = h->GetValue(r, 0).ToDouble();
    EXPECT_NEAR(t, 0.05 * r, 1e-12);
    // The lattice top is quantised to dp: the level is within dp of the prescribed one.
    EXPECT_NEAR(h->GetValue(r, 1).ToDouble(), WaveLattice::top(t), kDp) << "t " << t;
  }
  vtkTable* stats = gauge->GetOutput(1);
  ASSERT_EQ(stats->GetNumberOfRows(), 1);
  EXPECT_GE(stats->GetValueByName(0, "waves").ToInt(), 1);  // two periods: one or two whole up-crossing waves
  EXPECT_NEAR(stats->GetValueByName(0, "mean_height").ToDouble(), 2 * WaveLattice::kA, 2 * kDp);
  EXPECT_NEAR(stats->GetValueByName(0, "mean_level").ToDouble(), 0.3, kDp);
  // The walk leaves the output time-independent and can run again.
  gauge->Modified();
  gauge->Update();
  EXPECT_EQ(gauge->GetOutput(0)->GetNumberOfRows(), 41);
}

TEST(WaveGauge, LevelOfALatticeIsItsTopAndEqualsTheCore) {
  Builder b;
  b.water(0.0, 1.0, 0.3);
  b.solid(0.0, 1.0, -3 * kDp, 0.0);
  auto pd = b.polydata();
  vtkNew<vtkSPHWaveGauge> gauge;
  useNames(gauge.Get());
  gauge->SetInputData(pd);
  gauge->AddGaugePosition(0.3);
  gauge->AddGaugePosition(0.5);
  gauge->SetLevelZMin(-0.2);
  gauge->SetLevelZMax(0.6);
  gauge->Update();
  vtkTable* t = gauge->GetOutput();
  ASSERT_EQ(t->GetNumberOfColumns(), 3);
  EXPECT_STREQ(t->GetColumnName(0), "time");
  EXPECT_STREQ(t->GetColumnName(2), "x=0.5");
  const double level = t->GetValue(0, 2).ToDouble();
  EXPECT_NEAR(level, 0.3, kDp / 4);

  // The same arithmetic through the core directly.
  auto* pts = vtkFloatArray::SafeDownCast(pd->GetPoints()->GetData());
  std::vector<float> rho(b.x.size(), float(kRho0));
  std::vector<uint8_t> fluid(b.x.size());
  for (size_t i = 0; i < fluid.size(); ++i) fluid[i] = b.type[i] == 0;
  const sph::ParticleView view{b.x.size(), pts->GetPointer(0), pts->GetPointer(0) + 2, 3, rho.data(), nullptr, fluid.data(), 1, float(kMass)};
  const sph::GaugeIndex index(view, sph::KernelKind::WendlandC2, kH);
  EXPECT_EQ(level, index.waterLevel(0.5, -0.2, 0.6));
}

TEST(WaveGauge, DoublePointsAndPropertiesInsteadOfFieldData) {
  Builder b;
  b.water(0.0, 1.0, 0.2);
  b.solid(0.0, 1.0, -3 * kDp, 0.0);
  vtkNew<vtkSPHWaveGauge> gauge;
  useNames(gauge.Get());
  gauge->SetInputData(b.polydata(true, false));
  gauge->SetSmoothingLength(kH);
  gauge->SetParticleMass(kMass);
  gauge->SetKernel(2);  // cubic spline
  gauge->AddGaugePosition(0.5);
  gauge->Update();
  EXPECT_NEAR(gauge->GetOutput()->GetValue(0, 1).ToDouble(), 0.2, kDp / 4);
}

TEST(WaveGauge, MissingInputsAreErrorsNotCrashes) {
  vtkObject::GlobalWarningDisplayOff();
  Builder b;
  b.water(0.0, 1.0, 0.2);
  vtkNew<vtkSPHWaveGauge> gauge;
  gauge->SetInputData(b.polydata(false, false));  // no Density array, no constants
  gauge->AddGaugePosition(0.5);
  EXPECT_EQ(gauge->GetExecutive()->Update(), 0);
  useNames(gauge.Get());
  EXPECT_EQ(gauge->GetExecutive()->Update(), 0);  // still no smoothing length
  gauge->SetSmoothingLength(kH);
  gauge->SetParticleMass(kMass);
  gauge->RemoveAllGaugePositions();
  EXPECT_EQ(gauge->GetExecutive()->Update(), 0);  // no gauges
  gauge->AddGaugePosition(0.5);
  EXPECT_EQ(gauge->GetExecutive()->Update(), 1);
  vtkObject::GlobalWarningDisplayOn();
}

TEST(PlatePressure, HydrostaticFacesAndNetForceOfAWallBetweenTwoDepths) {
  // Water 0.3 m deep left of a wall at x in [0.5, 0.56], 0.2 m deep right of it.
  Builder b;
  b.water(0.0, 0.5, 0.3);
  b.water(0.56, 1.06, 0.2);
  b.solid(0.5, 0.56, 0.0, 0.4);
  b.solid(0.0, 1.06, -3 * kDp, 0.0);
  vtkNew<vtkSPHPlatePressure> plate;
  useNames(plate.Get());
  plate->SetPressureArrayName("P");
  plate->SetInputData(b.polydata());
  plate->SelectByBoxOn();
  plate->SetBox(0.49, 0.57, 0.0, 1.0);
  plate->Update();
  auto* prof = vtkTable::SafeDownCast(plate->GetOutputDataObject(1));
  auto* forces = vtkTable::SafeDownCast(plate->GetOutputDataObject(2));
  ASSERT_NE(prof, nullptr);
  ASSERT_EQ(forces->GetNumberOfRows(), 1);
  EXPECT_NEAR(forces->GetValueByName(0, "x_upstream").ToDouble(), 0.5, 1e-6);
  EXPECT_NEAR(forces->GetValueByName(0, "x_downstream").ToDouble(), 0.56, 1e-6);
  const double up = forces->GetValueByName(0, "force_upstream").ToDouble();
  const double down = forces->GetValueByName(0, "force_downstream").ToDouble();
  EXPECT_NEAR(up, 0.5 * kRho0 * kG * 0.09, 0.03 * 0.5 * kRho0 * kG * 0.09);
  EXPECT_NEAR(down, 0.5 * kRho0 * kG * 0.04, 0.03 * 0.5 * kRho0 * kG * 0.04);
  EXPECT_DOUBLE_EQ(forces->GetValueByName(0, "net_force").ToDouble(), up - down);
  EXPECT_NEAR(forces->GetValueByName(0, "level_upstream").ToDouble(), 0.3, kDp / 4);
  EXPECT_NEAR(forces->GetValueByName(0, "level_downstream").ToDouble(), 0.2, kDp / 4);
  // Mid-depth samples: the one-sided probes see only their own side's water.
  for (vtkIdType r = 0; r < prof->GetNumberOfRows(); ++r) {
    const double z = prof->GetValueByName(r, "z").ToDouble(), p = prof->GetValueByName(r, "pressure").ToDouble();
    const int face = prof->GetValueByName(r, "face").ToInt();
    const double top = face == 0 ? 0.3 : 0.2;
    if (z > kH && z < top - 2 * kH) EXPECT_NEAR(p, kRho0 * kG * (top - z), 0.01 * kRho0 * kG * (top - z)) << "z " << z;
    if (z > top + kDp) EXPECT_TRUE(std::isnan(p)) << "dry above the water, z " << z;
  }
  auto* lines = vtkPolyData::SafeDownCast(plate->GetOutputDataObject(0));
  EXPECT_EQ(lines->GetNumberOfLines(), 2);  // one plate, two faces
}

TEST(PlatePressure, SelectionByPartNamesAndPrefix) {
  Builder b;
  b.water(0.0, 0.5, 0.3);
  b.solid(0.5, 0.54, 0.0, 0.1);
  b.solid(0.5, 0.54, 0.16, 0.26);
  auto pd = b.polydata();
  vtkNew<vtkIntArray> part;
  part->SetName("Part");
  for (size_t i = 0; i < b.x.size(); ++i) part->InsertNextValue(b.type[i] == 0 ? 0 : (b.z[i] < 0.13 ? 1 : 2));
  pd->GetPointData()->AddArray(part);
  vtkNew<vtkStringArray> names;
  names->SetName("PartNames");
  for (const char* n : {"water", "bw_row1_plate1", "bw_row1_plate2"}) names->InsertNextValue(n);
  pd->GetFieldData()->AddArray(names);
  vtkNew<vtkSPHPlatePressure> plate;
  useNames(plate.Get());
  plate->SetPressureArrayName("P");
  plate->SetInputData(pd);
  plate->SetPartNames("bw_row1*");
  plate->Update();
  auto* lines = vtkPolyData::SafeDownCast(plate->GetOutputDataObject(0));
  EXPECT_EQ(lines->GetNumberOfLines(), 4);  // two stacked plates in one row
  auto* forces = vtkTable::SafeDownCast(plate->GetOutputDataObject(2));
  EXPECT_EQ(forces->GetNumberOfRows(), 1);
  plate->SetPartNames("bw_row1_plate2");
  plate->Update();
  EXPECT_EQ(vtkPolyData::SafeDownCast(plate->GetOutputDataObject(0))->GetNumberOfLines(), 2);
}

TEST(FreeSurface, FlatLatticeGivesAFlatLineAtItsTop) {
  Builder b;
  b.water(0.0, 1.0, 0.3);
  b.solid(-3 * kDp, 0.0, -3 * kDp, 0.5);
  b.solid(1.0, 1.0 + 3 * kDp, -3 * kDp, 0.5);
  b.solid(0.0, 1.0, -3 * kDp, 0.0);
  for (int kernel : {1, 2}) {
    vtkNew<vtkSPHFreeSurface> surface;
    useNames(surface.Get());
    surface->SetKernel(kernel);
    surface->SetInputData(b.polydata());
    surface->Update();
    vtkPolyData* line = surface->GetOutput();
    ASSERT_GT(line->GetNumberOfPoints(), 20) << "kernel " << kernel;
    double xmin = 1e9, xmax = -1e9;
    for (vtkIdType i = 0; i < line->GetNumberOfPoints(); ++i) {
      double q[3];
      line->GetPoint(i, q);
      EXPECT_EQ(q[1], 0.0);
      if (q[0] > 2 * kH && q[0] < 1.0 - 2 * kH) EXPECT_NEAR(q[2], 0.3, kDp / 4) << "x " << q[0] << " kernel " << kernel;
      xmin = std::min(xmin, q[0]);
      xmax = std::max(xmax, q[0]);
    }
    EXPECT_LT(xmin, 0.1);
    EXPECT_GT(xmax, 0.9);
    EXPECT_EQ(line->GetNumberOfLines(), 1) << "one line, no wall edges or gaps, kernel " << kernel;
  }
}
