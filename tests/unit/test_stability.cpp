// Issue 6's hard cases at a CI-friendly resolution: a dam break through a screen of thin
// plates, a wave near the breaking limit on plate rows, a high-speed impact on a vertical wall, and a standing wave for 100 periods; and
// the standing wave's period converging to linear theory as dp shrinks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "particle_checks.hpp"
#include "sphflume/gauges.hpp"
#include "sphflume/simulation.hpp"
#include "sphflume/wave_analysis.hpp"
#include "sphflume/wave_theory.hpp"

namespace {

using namespace sph;

constexpr double kG = 9.81, kRho0 = 1000.0;

Scene sceneWith(const std::string& path, const std::vector<std::string>& sets = {}) {
  std::vector<Override> o;
  for (const auto& s : sets) o.push_back(parseOverride(s));
  return readScene(path, o);
}

// ---------------------------------------------------------------------------------------
// Follows every fluid particle past the plate rows of a breakwater: seen inside a plate, or
// changing sides of a row through a plate, through a gap, or over the top. Looked at often
// enough (no particle moves half a plate thickness between two looks), a particle that went
// through a plate is always seen inside it, and a side change is seen at the row.
class PlateWatch {
 public:
  PlateWatch(const Breakwater& bw, double dp, const ParticleSet<2>& start) : bw_(bw), dp_(dp) {
    for (double row : bw.rows) {
      side_.emplace_back(start.size());
      for (size_t i = 0; i < start.size(); ++i)
        side_.back()[i] = start.type[i] != kParticleFluid ? 0 : start.pos[i][0] < row ? -1 : 1;
    }
    zBefore_.resize(start.size());
    for (size_t i = 0; i < start.size(); ++i) zBefore_[i] = start.pos[i][1];
  }
  void look(const ParticleSet<2>& ps) {
    // Inside: past the centres of a plate's outer particle layers (dp/2 in from its faces),
    // not merely pressed into the half spacing in front of them.
    const double core = 0.5 * bw_.thickness - 0.5 * dp_;
    for (size_t i = 0; i < ps.size(); ++i) {
      if (ps.type[i] != kParticleFluid) continue;
      const double x = ps.pos[i][0], z = ps.pos[i][1];
      for (size_t r = 0; r < bw_.rows.size(); ++r) {
        const double xRow = bw_.rows[r];
        if (std::fabs(x - xRow) < core && inPlateBand(z, 0.5 * dp_)) ++insidePlates;
        const int s = x < xRow ? -1 : 1;
        if (s == side_[r][i]) continue;
        const double zCross = 0.5 * (z + zBefore_[i]);
        if (inPlateBand(zCross, 0.0)) {
          ++throughPlates;
        } else if (zCross > bw_.zTop) {
          ++overTheTop;
        } else {
          ++throughGaps;
        }
        side_[r][i] = s;
      }
      zBefore_[i] = float(z);
    }
  }
  long downstreamOfLastRow() const {
    return std::count(side_.back().begin(), side_.back().end(), 1);
  }
  long insidePlates = 0, throughPlates = 0, throughGaps = 0, overTheTop = 0;

 private:
  // Within a plate's z range, shrunk by inset at both ends.
  bool inPlateBand(double z, double inset) const {
    for (double zb = bw_.zBottom; zb + bw_.plateHeight <= bw_.zTop + 1e-9; zb += bw_.plateHeight + bw_.gap)
      if (z >= zb + inset && z <= zb + bw_.plateHeight - inset) return true;
    return false;
  }
  const Breakwater& bw_;
  double dp_;
  std::vector<std::vector<int>> side_;  // per row, per particle: -1 upstream, +1 downstream, 0 solid
  std::vector<float> zBefore_;
};

// Runs a scene to its end, letting a PlateWatch look every interval.
void runWatched(Simulation& sim, PlateWatch& watch, double interval) {
  const double end = sim.scene().run.endTime;
  for (double t = interval; t < end + 0.5 * interval; t += interval) {
    sim.advanceTo(std::min(t, end));
    watch.look(sim.particles());
  }
}

// A dam break (Martin & Moyce's column) through a screen of 0.02 m plates with 0.03 m gaps
// (2 dp and 3 dp, the thinnest plate and narrowest gap the scene reader accepts) up to
// z = 1 m, twice the column, so that the splash the screen throws up stays in front of it.
struct PlatesOutcome {
  long insidePlates = 0, throughPlates = 0, throughGaps = 0, overTheTop = 0, downstream = 0, fluid = 0, outside = 0;
  FluidReport fluidReport{};
};

PlatesOutcome runPlatesDamBreak(const std::vector<std::string>& sets) {
  const Scene sc = sceneWith(SPHFLUME_SCENES "/dam_break_plates.json", sets);
  Simulation sim(sc, BackendChoice{"cpu", 0});
  PlateWatch watch(sc.breakwaters.at(0), sc.dp, sim.particles());
  // Ritter's front speed 2 sqrt(g 2a) bounds every speed of a dam break.
  runWatched(sim, watch, 0.9 * 0.5 * sc.breakwaters[0].thickness / (2.0 * std::sqrt(kG * 0.5)));
  PlatesOutcome o;
  o.insidePlates = watch.insidePlates, o.throughPlates = watch.throughPlates, o.throughGaps = watch.throughGaps;
  o.overTheTop = watch.overTheTop, o.downstream = watch.downstreamOfLastRow();
  o.fluid = long(sim.fluidCount());
  o.fluidReport = fluidReport(sim);
  o.outside = fluidOutsideTank(sim.particles(), sc);
  return o;
}

void expectNoCrossing(const PlatesOutcome& o) {
  std::printf("crossings: %ld through gaps, %ld over the top, %ld through plates; %ld particle-checks inside a plate\n",
              o.throughGaps, o.overTheTop, o.throughPlates, o.insidePlates);
  EXPECT_EQ(o.throughPlates, 0);
  EXPECT_EQ(o.insidePlates, 0);
  EXPECT_EQ(o.outside, 0);
  expectFluidIntact(o.fluidReport);
}

void expectThroughTheGaps(const PlatesOutcome& o) {
  std::printf("%ld of %ld fluid particles downstream of the screen at the end\n", o.downstream, o.fluid);
  // The screen is 3/7 open below z = 1 m and the surge reaches it at full depth: much of
  // the water (more than a tenth) must pass, and only through the gaps (the surge is lower
  // than the top).
  EXPECT_GT(o.throughGaps, o.fluid / 10);
  EXPECT_GT(o.downstream, o.fluid / 10);
  EXPECT_EQ(o.overTheTop, 0);
}

// The scene as it is: dynamic boundaries, artificial viscosity, dp 0.01 to 1 s.
class PlatesDamBreak : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { outcome_ = runPlatesDamBreak({}); }
  static PlatesOutcome outcome_;
};
PlatesOutcome PlatesDamBreak::outcome_{};

TEST_F(PlatesDamBreak, NoFluidParticleEverCrossesAPlate) { expectNoCrossing(outcome_); }
TEST_F(PlatesDamBreak, TheWaterGoesThroughTheGaps) { expectThroughTheGaps(outcome_); }

// The flume's scheme (mDBC, laminar viscosity, h = 2 dp) at dp 0.005, the plates 4 dp thick,
// to 0.8 s: the surge hits the screen at 3 m/s from 0.2 s on and the far wall at 0.5 s. With the
// ghost node's density alone the jets coasted through the plates and into the bed (stopped at
// 0.34-0.41 s); with a contact stiffness of 1 instead of 4, through the far wall (0.53 s, mdbc.hpp).
class PlatesDamBreakFlumeScheme : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    outcome_ = runPlatesDamBreak({"dp=0.005", "physics.h_over_dp=2", "physics.boundary=mdbc", "physics.viscosity=laminar",
                                  "physics.nu=1e-6", "run.end_time=0.8"});
  }
  static PlatesOutcome outcome_;
};
PlatesOutcome PlatesDamBreakFlumeScheme::outcome_{};

TEST_F(PlatesDamBreakFlumeScheme, NoFluidParticleEverCrossesAPlate) { expectNoCrossing(outcome_); }
TEST_F(PlatesDamBreakFlumeScheme, TheWaterGoesThroughTheGaps) { expectThroughTheGaps(outcome_); }

// The same with the kernel gradient correction of flume_long. Before fluid-wall pairs ignored
// the fluid particle's tension (physics.hpp, wallPairPressureTerm), splash particles at
// rho 930-950 grazing a plate's underside were drawn into it: 6 crossed a plate.
class PlatesDamBreakKernelCorrection : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    outcome_ = runPlatesDamBreak({"dp=0.005", "physics.h_over_dp=2", "physics.boundary=mdbc", "physics.viscosity=laminar",
                                  "physics.nu=1e-6", "physics.kernel_correction=symmetric", "run.end_time=0.8"});
  }
  static PlatesOutcome outcome_;
};
PlatesOutcome PlatesDamBreakKernelCorrection::outcome_{};

TEST_F(PlatesDamBreakKernelCorrection, NoFluidParticleEverCrossesAPlate) { expectNoCrossing(outcome_); }
TEST_F(PlatesDamBreakKernelCorrection, TheWaterGoesThroughTheGaps) { expectThroughTheGaps(outcome_); }

// ---------------------------------------------------------------------------------------
// A wave at 92 % of Miche's breaking limit (H = 2.8 m, T = 4 s, d = 6 m) on two rows of
// variant B's plates, at dp = 0.2 m (states/scenes/breakwater_near_breaking.json).
TEST(NearBreakingWaveOnPlates, RunsThroughWithEveryParticleAndNoFluidThroughAPlate) {
  const Scene sc = sceneWith(SPHFLUME_SCENES "/breakwater_near_breaking.json");
  const PistonWave& wave = *sc.solids.at(1).motion->wave;
  ASSERT_GT(wave.wave.height, 0.9 * micheLimitHeight(wave.wave)) << "the case must be near breaking";
  Simulation sim(sc, BackendChoice{"cpu", 0});
  PlateWatch watch(sc.breakwaters.at(0), sc.dp, sim.particles());
  // Orbital speeds are at most about pi H / T = 2.2 m/s; splashes at the plates stay under
  // twice the wave celerity, 2 L / T = 11 m/s.
  ASSERT_NO_THROW(runWatched(sim, watch, 0.9 * 0.5 * sc.breakwaters[0].thickness / 11.0));
  const WaveStatistics s = waveStatistics(sim.samples().column(0), sim.samples().column("input"), 10.0, sc.run.endTime);
  std::printf("H at the input gauge %.2f m (Miche limit %.2f m); crossings: %ld through gaps, %ld over the top, "
              "%ld through plates; %ld particle-looks inside a plate\n",
              s.meanHeight, micheLimitHeight(wave.wave), watch.throughGaps, watch.overTheTop, watch.throughPlates,
              watch.insidePlates);
  EXPECT_EQ(watch.throughPlates, 0);
  EXPECT_EQ(watch.insidePlates, 0);
  EXPECT_GT(watch.throughGaps, 0) << "the wave must drive water through the gaps";
  expectFluidIntact(fluidReport(sim));
}

// ---------------------------------------------------------------------------------------
// A 1 m column released 0.8 m from a vertical wall: the surge hits it at about 4-5 m/s and
// throws a thin jet up the wall (the tank is 3 m high for it).
double fluidEnergy(Simulation& sim) {  // kinetic + potential, J per metre of width
  const ParticleSet<2>& ps = sim.particles();
  const double m = sim.constants().mass;
  double e = 0.0;
  for (size_t i = 0; i < ps.size(); ++i)
    if (ps.type[i] == kParticleFluid) e += m * (kG * ps.pos[i][1] + 0.5 * dot(ps.vel[i], ps.vel[i]));
  return e;
}

TEST(WallImpact, FinitePressurePeakNoBlowUpNothingThroughTheWall) {
  const Scene sc = sceneWith(SPHFLUME_SCENES "/wall_impact.json");
  const double length = tankOf(sc).max[0];  // the wall the column runs into
  Simulation sim(sc, BackendChoice{"cpu", 0});
  const double h = sim.constants().h, c0 = sim.constants().c0;
  // The energy the run may ever have: the column's potential energy plus the elastic energy
  // of its initial hydrostatic compression, sum m p^2 / (2 rho0^2 c0^2) (linearised EOS).
  double budget = fluidEnergy(sim);
  const std::vector<float> p0 = sim.pressures();
  for (size_t i = 0; i < p0.size(); ++i)
    if (sim.particles().type[i] == kParticleFluid) budget += sim.constants().mass * p0[i] * p0[i] / (2 * kRho0 * kRho0 * c0 * c0);
  // Front speed just before it reaches the wall, from the front position every 10 ms.
  double front = 0.0, frontSpeed = 0.0, tImpact = -1.0;
  const double every = 0.01;
  for (double t = every; tImpact < 0.0 && t < sc.run.endTime; t += every) {
    sim.advanceTo(t);
    const double f = surgeFront(sim.particles(), h);
    if (f >= length - 2.0 * h) {
      tImpact = t;
    } else {
      frontSpeed = (f - front) / every;
    }
    front = f;
  }
  ASSERT_GT(tImpact, 0.0) << "the surge never reached the wall";
  double maxEnergy = 0.0;
  for (double t = tImpact; t < sc.run.endTime - 1e-9;) {
    t = std::min(t + 0.02, sc.run.endTime);
    sim.advanceTo(t);
    maxEnergy = std::max(maxEnergy, fluidEnergy(sim));
  }
  double peak = 0.0;
  for (const auto& row : sim.samples().rows)
    for (size_t c = 1 + sc.gauges.size(); c < row.size(); ++c) peak = std::max(peak, row[c]);
  const double ritter = 2.0 * std::sqrt(kG * 1.0);  // the fastest front a 1 m column can have
  std::printf("front %.2f m/s at t = %.3f s; peak wall pressure %.0f Pa (stagnation %.0f Pa, water hammer %.0f Pa); "
              "energy after impact at most %.2f of the initial budget\n",
              frontSpeed, tImpact, peak, 0.5 * kRho0 * frontSpeed * frontSpeed, kRho0 * c0 * ritter, maxEnergy / budget);
  ASSERT_TRUE(std::isfinite(peak));
  // The arriving flow is stopped at the wall, so the peak is at least its stagnation pressure;
  // in a fluid of sound speed c0 no impact exceeds the water-hammer pressure rho0 c0 U.
  EXPECT_GT(peak, 0.5 * kRho0 * frontSpeed * frontSpeed);
  EXPECT_LT(peak, kRho0 * c0 * ritter);
  // No blow-up: a dissipative flow released from rest never gains energy.
  EXPECT_LE(maxEnergy, budget);
  EXPECT_EQ(fluidOutsideTank(sim.particles(), sc), 0);
  expectFluidIntact(fluidReport(sim));
}

// ---------------------------------------------------------------------------------------
// The first sloshing mode of a 1 m tank with 0.5 m of water (tests/pvbatch/scenes/sloshing.json,
// a 0.03 m cosine) for 100 periods, at dp = 0.025 m and c0 = 10 sqrt(g d) to keep CI short.
constexpr double kSloshDepth = 0.5, kSloshLength = 1.0;
double linearPeriod() {  // first mode, k = pi / L, w^2 = g k tanh(k d)
  const double k = M_PI / kSloshLength;
  return 2.0 * M_PI / std::sqrt(kG * k * std::tanh(k * kSloshDepth));
}

class LongSloshing : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene(sceneWith(SPHFLUME_SOURCE "/tests/pvbatch/scenes/sloshing.json",
                                 {"dp=0.025", "physics.c0_coefficient=10", "run.end_time=" + std::to_string(100 * linearPeriod()),
                                  "run.gauge_interval=0.01"}));
    sim_ = new Simulation(*scene_, BackendChoice{"cpu", 0});
    sim_->advanceTo(10 * linearPeriod());
    noiseEarly_ = particlePressureNoise(*sim_);
    sim_->advanceTo(scene_->run.endTime);
    noiseLate_ = particlePressureNoise(*sim_);
  }
  static void TearDownTestSuite() {
    delete sim_;
    delete scene_;
  }
  // Mean over [from, to) periods of a column.
  static double meanOver(const std::string& column, double from, double to) {
    const std::vector<double> t = sim_->samples().column(0), v = sim_->samples().column(column);
    double s = 0.0;
    int n = 0;
    for (size_t k = 0; k < t.size(); ++k)
      if (t[k] >= from * linearPeriod() && t[k] < to * linearPeriod()) s += v[k], ++n;
    return s / n;
  }
  // RMS, over the fluid particles at least 2h from the walls, the bed and the wavy surface,
  // of each particle's pressure about the kernel average of its neighbourhood (what a probe
  // there reads): SPH's particle-scale pressure noise.
  static double particlePressureNoise(Simulation& sim) {
    const ParticleSet<2>& ps = sim.particles();
    const std::vector<float> p = sim.pressures();
    const ParticleSetView view(ps, p, float(sim.constants().mass));
    const double h = sim.constants().h;
    const GaugeIndex index(view.view(), sim.scene().physics.kernel, h);
    double s = 0.0;
    int n = 0;
    for (size_t i = 0; i < ps.size(); ++i) {
      const double x = ps.pos[i][0], z = ps.pos[i][1];
      if (ps.type[i] != kParticleFluid || x < 2 * h || x > kSloshLength - 2 * h || z < 2 * h || z > kSloshDepth - 0.03 - 2 * h) continue;
      const double d = p[i] - index.probePressure(x, z);
      s += d * d, ++n;
    }
    return std::sqrt(s / n);
  }
  static Scene* scene_;
  static Simulation* sim_;
  static double noiseEarly_, noiseLate_;
};
Scene* LongSloshing::scene_ = nullptr;
Simulation* LongSloshing::sim_ = nullptr;
double LongSloshing::noiseEarly_ = 0.0, LongSloshing::noiseLate_ = 0.0;

TEST_F(LongSloshing, EveryParticleKeptAndNothingThroughAWall) {
  expectFluidIntact(fluidReport(*sim_));
  EXPECT_EQ(fluidOutsideTank(sim_->particles(), *scene_), 0);
}

TEST_F(LongSloshing, MeanWaterLevelDoesNotDrift) {
  // The node of the first mode (middle) and the mean of the two antinodes (the mode cancels)
  // both show the mean level; over whole periods the wave averages out.
  const double early = 0.5 * (meanOver("middle", 5, 15) + 0.5 * (meanOver("left", 5, 15) + meanOver("right", 5, 15)));
  const double late = 0.5 * (meanOver("middle", 90, 100) + 0.5 * (meanOver("left", 90, 100) + meanOver("right", 90, 100)));
  std::printf("mean level over periods 5-15: %.4f m, over 90-100: %.4f m\n", early, late);
  // A drift would be a mass-conserving change of density: allow a tenth of a particle layer.
  EXPECT_NEAR(late, early, 0.1 * scene_->dp);
}

TEST_F(LongSloshing, PressureNoiseDoesNotGrow) {
  const double rhoGD = kRho0 * kG * kSloshDepth;
  std::printf("particle pressure noise: %.1f Pa after 10 periods, %.1f Pa after 100 (rho g d = %.0f Pa)\n", noiseEarly_,
              noiseLate_, rhoGD);
  EXPECT_LE(noiseLate_, 1.25 * noiseEarly_);
  EXPECT_LT(noiseLate_, 0.01 * rhoGD);
}

// ---------------------------------------------------------------------------------------
// The sloshing period at dp = 0.04 and 0.02 m over 8 s (about 7 periods): short of linear
// theory by a resolution error (the dynamic boundary's wall layer) that shrinks with dp.
double sloshingPeriod(double dp) {
  const Scene sc = sceneWith(SPHFLUME_SOURCE "/tests/pvbatch/scenes/sloshing.json",
                             {"dp=" + std::to_string(dp), "run.end_time=8", "run.gauge_interval=0.005"});
  Simulation sim(sc, BackendChoice{"cpu", 0});
  sim.advanceTo(sc.run.endTime);
  const std::vector<double> t = sim.samples().column(0), left = sim.samples().column("left");
  const double mean = std::accumulate(left.begin(), left.end(), 0.0) / double(left.size());
  std::vector<double> crossings;
  for (size_t k = 1; k < t.size(); ++k) {
    const double a = left[k - 1] - mean, b = left[k] - mean;
    if ((a > 0.0) != (b > 0.0)) crossings.push_back(t[k - 1] + (t[k] - t[k - 1]) * a / (a - b));
  }
  EXPECT_GE(crossings.size(), 10u) << "dp " << dp;
  return 2.0 * (crossings.back() - crossings.front()) / double(crossings.size() - 1);
}

TEST(SloshingPeriod, ConvergesToLinearTheoryAsDpShrinks) {
  const double theory = linearPeriod();
  const double coarse = sloshingPeriod(0.04), fine = sloshingPeriod(0.02);
  const double extrapolated = 2.0 * fine - coarse;  // first order in dp
  std::printf("period %.4f s at dp 0.04, %.4f s at dp 0.02, extrapolated %.4f s; linear theory %.4f s\n", coarse, fine,
              extrapolated, theory);
  EXPECT_LT(std::fabs(fine - theory), std::fabs(coarse - theory)) << "the period must converge";
  // What a first-order extrapolation leaves: the spread of the crossing times over 7 periods
  // (about 1 %) and the weakly nonlinear shift of a ka = 0.09 standing wave (about 1 %).
  EXPECT_NEAR(extrapolated, theory, 0.03 * theory);
}

}  // namespace
