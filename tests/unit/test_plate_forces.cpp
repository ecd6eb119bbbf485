// Plate forces from face probes: exact on pressure profiles whose integral is known, the
// gaps carrying nothing, a dry probe nothing either, and a missing probe named.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>

#include "sphflume/plate_forces.hpp"
#include "sphflume/scene.hpp"

namespace {

using namespace sph;

const double kRhoG = 1000.0 * 9.81;

// breakwater_A: two rows of ten 0.25 m plates with 0.25 m gaps from z = 3 to 8, probes every 0.1 m.
Scene seedScene() { return readScene(std::string(SPHFLUME_SCENES) + "/breakwater_A.json"); }

// One sample of every probe of the scene at t = 0: pressure(upstream, z) at each face probe.
SampleTable oneSample(const Scene& sc, const std::function<double(bool, double)>& pressure) {
  SampleTable t;
  t.columns.push_back("time");
  std::vector<double> row{0.0};
  for (const Breakwater& bw : sc.breakwaters)
    for (size_t r = 0; r < bw.rows.size(); ++r)
      for (bool up : {true, false})
        for (double z : faceProbeHeights(bw)) {
          t.columns.push_back(faceProbeName(bw, r, up, z));
          row.push_back(pressure(up, z));
        }
  t.rows.push_back(row);
  return t;
}

// rho g times the integral of (d - z) over the plates' wet parts: still water of depth d.
double hydrostaticForce(const Breakwater& bw, double d) {
  double f = 0.0;
  for (const auto& [a, b] : plateSpans(bw)) {
    const double top = std::min(b, d);
    if (top > a) f += kRhoG * (d * (top - a) - 0.5 * (top * top - a * a));
  }
  return f;
}

double stillWater(double d, double z) { return z <= d + 1e-12 ? kRhoG * (d - z) : NAN; }

TEST(PlateForces, StillWaterGivesTheHydrostaticIntegralOverThePlatesOnly) {
  const Scene sc = seedScene();
  const Breakwater& bw = sc.breakwaters.at(0);
  ASSERT_EQ(plateSpans(bw).size(), 10u);
  // Upstream 6 m of water, downstream 5.5 m: the surfaces fall on probes, so the linear
  // interpolant is the profile itself and the integral exact to rounding.
  const SampleTable t = oneSample(sc, [](bool up, double z) { return stillWater(up ? 6.0 : 5.5, z); });
  const std::vector<RowForces> f = plateForces(sc, t);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].name, "A_row1");
  const double up = hydrostaticForce(bw, 6.0), down = hydrostaticForce(bw, 5.5);
  // Plates 3-3.25 ... 5.5-5.75 wet upstream: rho g 0.25 m (9.75 m of depth below their middles) = 23 912 N/m.
  EXPECT_NEAR(up, kRhoG * 0.25 * ((6 - 3.125) + (6 - 3.625) + (6 - 4.125) + (6 - 4.625) + (6 - 5.125) + (6 - 5.625)), 1e-9);
  for (const RowForces& r : f) {
    EXPECT_NEAR(r.upstream[0], up, 1e-9 * up);
    EXPECT_NEAR(r.downstream[0], down, 1e-9 * up);
    EXPECT_NEAR(r.net[0], up - down, 1e-9 * up);
  }
}

TEST(PlateForces, GapsCarryNoForceAndDryProbesPushNothing) {
  const Scene sc = seedScene();
  // A uniform 1 kPa on the upstream faces acts on ten plates of 0.25 m: 2.5 kN/m, not the
  // 5 m of the row's height; the downstream faces are dry.
  const SampleTable t = oneSample(sc, [](bool up, double) { return up ? 1000.0 : NAN; });
  const RowForces f = plateForces(sc, t).at(0);
  EXPECT_NEAR(f.upstream[0], 2500.0, 1e-9);
  EXPECT_EQ(f.downstream[0], 0.0);
}

TEST(PlateForces, BeyondTheProbesTheEndProbeHolds) {
  // Probes at 0, 0.1, 0.2; a plate over [-0.05, 0.25] sees p(0) below and p(0.2) above.
  const std::vector<double> z{0.0, 0.1, 0.2}, p{100.0, 200.0, 300.0};
  EXPECT_NEAR(faceForce(z, p, {{-0.05, 0.25}}), 100.0 * 0.05 + 0.5 * (100 + 300) * 0.2 + 300.0 * 0.05, 1e-12);
  EXPECT_NEAR(faceForce(z, p, {{0.05, 0.15}}), 200.0 * 0.1, 1e-12);
}

TEST(PlateForces, AMissingProbeIsNamedAndAPlainSceneRefused) {
  const Scene sc = seedScene();
  SampleTable t = oneSample(sc, [](bool, double) { return 0.0; });
  t.columns[5] = "renamed";
  try {
    plateForces(sc, t);
    FAIL() << "a table without one of the scene's face probes was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("A_row1_up_z3.400"), std::string::npos) << e.what();
  }
  const Scene plain = readScene(std::string(SPHFLUME_SCENES) + "/flume_empty.json");
  EXPECT_THROW(plateForces(plain, t), std::invalid_argument);
}

// pvbatch's gauges.csv came with CRLF line ends (Python's csv module): its last probe's name
// carried the '\r' and the row's forces could not be formed.
TEST(PlateForces, SamplesWithCrlfLineEndsReadAsWithLf) {
  const Scene sc = seedScene();
  const SampleTable t = oneSample(sc, [](bool up, double z) { return stillWater(up ? 6.0 : 5.5, z); });
  const std::string path = ::testing::TempDir() + "crlf_gauges.csv";
  {
    std::ofstream f(path, std::ios::binary);
    for (size_t c = 0; c < t.columns.size(); ++c) f << (c ? "," : "") << t.columns[c];
    f << "\r\n";
    for (size_t c = 0; c < t.rows[0].size(); ++c) f << (c ? "," : "") << std::setprecision(17) << t.rows[0][c];
    f << "\r\n";
  }
  const SampleTable read = readSampleTable(path);
  EXPECT_EQ(read.columns, t.columns);
  EXPECT_NEAR(plateForces(sc, read).at(1).net[0], plateForces(sc, t).at(1).net[0], 1e-9);
}

}  // namespace
