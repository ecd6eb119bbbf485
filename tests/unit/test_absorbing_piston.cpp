// The absorbing piston (absorbing_piston.hpp): its transfer function against the volume the
// paddle displaces, the controller in a linear flume of its own, the scene's checks, and the
// closed lab flume (states/scenes/closed_flume.json) with absorption on and off: a wave train
// ramped on and off in a tank closed by a wall, whose energy must leave through the paddle.
#include <gtest/gtest.h>

#include <cmath>

#include "particle_checks.hpp"
#include "sphflume/absorbing_piston.hpp"
#include "sphflume/resume.hpp"
#include "sphflume/simulation.hpp"
#include "sphflume/wave_analysis.hpp"

namespace {

using namespace sph;

const WaveParameters kLabWave{0.06, 1.454, 0.4, 9.81};  // closed_flume.json's wave, kd 1.0

// Incompressibility: the level's in-phase part holds the volume the piston pushes, X d, at
// every instant: integral_0^inf T(x) dx = F / k (the progressive wave, Abel-summed) + sum_j
// T_j / kappa_j (the evanescent modes) = d. A wrong sign or normalisation of the near field
// breaks it by its own size (the near field at the face is 4 % of F here).
TEST(AbsorbingPiston, NearFieldHoldsTheVolumeThePistonDisplaces) {
  for (const double kd : {0.3, 1.0, 1.63, 3.0}) {
    const double d = 0.4, g = 9.81, k = kd / d, omega = std::sqrt(g * k * std::tanh(kd));
    const double F = bieselHeightOverStroke(kd), nu = omega * omega / g;
    double volume = F / k;
    for (double kappa : evanescentWavenumbers(nu, d, 400)) {
      const double N = 0.5 * d + std::sin(2.0 * kappa * d) / (4.0 * kappa);
      volume -= nu * std::sin(kappa * d) * std::cos(kappa * d) / (kappa * kappa * kappa * N);
    }
    EXPECT_NEAR(volume, d, 1e-5 * d) << "kd " << kd;
    // paddleLevelTransfer carries the same modes: at the face its velocity part is Biesel's F.
    const PaddleTransfer atFace = paddleLevelTransfer(omega, d, g, 0.0);
    EXPECT_NEAR(atFace.withVelocity, F, 1e-12);
    const PaddleTransfer far = paddleLevelTransfer(omega, d, g, 3.0 * d);  // the near field has died out
    EXPECT_NEAR(far.inPhase, F * std::sin(k * 3.0 * d), 1e-3 * F) << "kd " << kd;
  }
}

// A linear flume for the controller alone: the paddle's level at the gauge is the target wave,
// plus the arriving wave eta_R with its re-reflection at the face (2 eta_R cos k x_g), plus the
// correction's own wave, plus a bias of 5 mm (a gauge beside a moving face reads one). The
// controller must answer with the velocity that makes -eta_R (u = -(omega / F) eta_R) and
// must not wander on the bias.
TEST(AbsorbingPiston, ControllerSwallowsTheArrivingWaveAndIgnoresABias) {
  const PistonWave wave(kLabWave, 2.0 * kLabWave.period, WavemakerTheory::Linear);
  const double offset = 0.03, dt = 0.01, omega = 2.0 * M_PI / kLabWave.period, bias = 0.005;
  PistonAbsorber absorber(wave, 0.3, offset, 10.0 * kLabWave.period, dt);
  const double k = wavenumber(kLabWave), F = bieselHeightOverStroke(k * kLabWave.depth);
  const PaddleTransfer own = paddleLevelTransfer(omega, kLabWave.depth, kLabWave.gravity, offset);
  const auto arriving = [&](double t) { return 0.01 * std::cos(omega * t + 0.7); };
  double worst = 0.0, largestCorrection = 0.0;
  for (int n = 0; n <= 6000; ++n) {
    const double t = n * dt, xc = absorber.correction(t);
    const double level = kLabWave.depth + (n > 0 ? bias : 0.0) + absorber.targetLevel(t) + 2.0 * std::cos(k * offset) * arriving(t) +
                         own.inPhase * xc + own.withVelocity / omega * absorber.velocity();
    absorber.measure(t, level);
    if (t > 45.0) {  // three leak times: the correction's offset from its start has died out
      worst = std::max(worst, std::fabs(absorber.velocity() + omega / F * arriving(t)));
      largestCorrection = std::max(largestCorrection, std::fabs(absorber.correction(t)));
    }
  }
  const double amplitude = omega / F * 0.01;
  std::printf("velocity error %.2f %% of the absorbing velocity's amplitude; largest correction %.4f m (the arriving wave's "
              "stroke %.4f m)\n", 100 * worst / amplitude, largestCorrection, 0.01 / F);
  // The leak's pull X_c / tau is 1 / (omega tau) = 1.6 % of the velocity; the bias is not at
  // omega, so the projection over the last period leaves it out.
  EXPECT_LT(worst, 0.03 * amplitude);
  EXPECT_LT(largestCorrection, 1.1 * 0.01 / F);
}

TEST(AbsorbingPiston, TrainOfFiniteDurationEndsAtRest) {
  const PistonWave wave(kLabWave, 2.0, WavemakerTheory::Linear, 1.0, 5.0);
  EXPECT_EQ(wave.envelope(3.0), 1.0);
  EXPECT_NEAR(wave.envelope(6.0), 0.5, 1e-12);
  EXPECT_EQ(wave.displacement(7.0), 0.0);
  EXPECT_EQ(wave.displacement(100.0), 0.0);
  EXPECT_GT(wave.reach(), 0.99 * 0.5 * wave.stroke());  // the stroke does not depend on the envelope
}

std::string sceneError(const std::vector<std::string>& sets) {
  std::vector<Override> o;
  for (const auto& s : sets) o.push_back(parseOverride(s));
  try {
    readScene(SPHFLUME_SCENES "/closed_flume.json", o);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(AbsorbingPiston, SceneChecksNameTheField) {
  EXPECT_EQ(sceneError({}), "(no error)");
  EXPECT_NE(sceneError({"solids.1.motion.wave.absorption=1"}).find("'solids.1.motion.wave.absorption' must be true or false"),
            std::string::npos);
  EXPECT_NE(sceneError({"solids.1.motion.wave.duration=1"}).find("'solids.1.motion.wave.duration' = 1 s must be at least the ramp"),
            std::string::npos);
  EXPECT_NE(sceneError({"gauges.0.name=piston_level"}).find("records the column 'piston_level'"), std::string::npos);
  // Height 0 is a paddle that only absorbs; without absorption it makes nothing and is refused.
  EXPECT_EQ(sceneError({"solids.1.motion.wave.height=0"}), "(no error)");
  EXPECT_NE(sceneError({"solids.1.motion.wave.height=0", "solids.1.motion.wave.absorption=false"}).find("must be positive, got 0"),
            std::string::npos);
  try {
    readScene(SPHFLUME_SOURCE "/tests/unit/scenes/absorber_reflection.json", {parseOverride("solids.1.motion.wave.theory=stream_function")});
    ADD_FAILURE() << "a stream-function paddle of height 0 was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("needs theory 'biesel'"), std::string::npos) << e.what();
  }
  // Room for a correction as large as the wave: 2 x 0.0306 m behind the piston.
  EXPECT_NE(sceneError({"solids.1.box.min=[0.05, 0]", "solids.1.box.max=[0.3, 0.6]", "domain.min=[0.0, 0.0]",
                        "solids.1.motion.wave.height=0.1"}).find("absorption may need as much again"),
            std::string::npos);
}

// Resume stays digit for digit: the controller's state (its correction, velocity and the last
// period of the arriving wave) travels in the checkpoint.
TEST(AbsorbingPiston, ResumedRunRepeatsTheUninterruptedOne) {
  const Scene sc = readScene(SPHFLUME_SCENES "/closed_flume.json", {parseOverride("run.end_time=2")});
  const BackendChoice one{"cpu", 1};
  Simulation sim(sc, one);
  Checkpoint midway;
  bool taken = false;
  sim.advanceTo(sc.run.endTime, {}, [&] {
    if (!taken && sim.time() > 1.5) midway = checkpointOf(sim), taken = true;
  });
  ASSERT_TRUE(taken);
  EXPECT_FALSE(midway.state.absorber.recent.empty());
  auto resumed = resumeSimulation(midway, checkpointScene(midway), one);
  resumed->advanceTo(sc.run.endTime);
  EXPECT_EQ(resumed->samples().rows, sim.samples().rows);
  EXPECT_NE(sim.absorber()->correction(sim.time()), 0.0);
}

// The energy left in a tank, as the mean variance of the level over the closed flume's five gauges.
double tankEnergy(const Simulation& sim, double t0, double t1) {
  const SampleTable& s = sim.samples();
  double sum = 0.0;
  for (const char* g : {"g1", "g2", "g3", "g4", "g5"}) {
    const std::vector<double>& t = s.column(0);
    const std::vector<double> level = s.column(g);
    double mean = 0.0, square = 0.0;
    int n = 0;
    for (size_t i = 0; i < t.size(); ++i)
      if (t[i] >= t0 && t[i] <= t1) mean += level[i], square += level[i] * level[i], ++n;
    mean /= n;
    sum += square / n - mean * mean;
  }
  return sum / 5.0;
}

std::vector<Override> withoutAbsorption(std::vector<Override> sets) {
  sets.push_back(parseOverride("solids.1.motion.wave.absorption=false"));
  return sets;
}

// The closed flume run absorbing and not, with the same overrides.
struct AbsorbingAndNot {
  explicit AbsorbingAndNot(const std::vector<Override>& sets)
      : scene(readScene(SPHFLUME_SCENES "/closed_flume.json", sets)),
        on(scene, BackendChoice{"auto", 0}),
        off(readScene(SPHFLUME_SCENES "/closed_flume.json", withoutAbsorption(sets)), BackendChoice{"auto", 0}) {
    on.advanceTo(scene.run.endTime);
    off.advanceTo(scene.run.endTime);
  }
  Scene scene;
  Simulation on, off;
};

// The closed flume, absorbing and not. Times: the train runs 5.8 s and ramps down by 8.7 s;
// the wave needs 2 x 3.0 m / c_g (1.34 m/s) = 4.5 s for a round trip from the face to the wall
// and back.
class ClosedFlume : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { runs_ = new AbsorbingAndNot({}); }
  static void TearDownTestSuite() { delete runs_; }
  static AbsorbingAndNot* runs_;
  static constexpr double kRoundTrip = 4.5, kStopped = 8.7;  // s
};
AbsorbingAndNot* ClosedFlume::runs_ = nullptr;

TEST_F(ClosedFlume, EnergyLeftAfterThePaddleStopsFallsTenfold) {
  const double t0 = kStopped + kRoundTrip, t1 = runs_->scene.run.endTime;
  const double kept = tankEnergy(runs_->off, t0, t1), left = tankEnergy(runs_->on, t0, t1);
  std::printf("level variance over %.1f-%.1f s: %.3g m^2 without absorption, %.3g m^2 with (%.0f x less); while the train "
              "ran (2-8 s): %.3g and %.3g m^2\n", t0, t1, kept, left, kept / left, tankEnergy(runs_->off, 2, 8),
              tankEnergy(runs_->on, 2, 8));
  EXPECT_GE(kept / left, 10.0);
}

// A steep wave (H/L 0.052, order 2, H/dp 6.5), where a linear controller is known to struggle:
// its bound harmonics are not in the linear transfer, and the fit at omega leaves them out.
TEST(ClosedFlumeSteep, EnergyLeftAfterThePaddleStopsFallsTenfold) {
  AbsorbingAndNot runs({parseOverride("solids.1.motion.wave.height=0.13"), parseOverride("solids.1.motion.wave.order=2")});
  const double t0 = 8.7 + 4.5, t1 = runs.scene.run.endTime;
  const double kept = tankEnergy(runs.off, t0, t1), left = tankEnergy(runs.on, t0, t1);
  std::printf("H/L 0.052: level variance over %.1f-%.1f s: %.3g m^2 without absorption, %.3g m^2 with (%.1f x less)\n", t0, t1, kept,
              left, kept / left);
  EXPECT_GE(kept / left, 10.0);
  expectFluidIntact(fluidReport(runs.on));
}

// Before the wall's reflection comes back to g1 (x 0.9 m: 5.4 m of travel, 4.0 s), the two runs
// make the same wave but for the controller's answer to the theory's mismatch at the face.
TEST_F(ClosedFlume, GeneratedWaveBarelyChangesBeforeTheReflectionReturns) {
  const SampleTable &a = runs_->on.samples(), &b = runs_->off.samples();
  const std::vector<double> t = a.column(0), la = a.column("g1"), lb = b.column("g1");
  double worst = 0.0;
  for (size_t i = 0; i < t.size() && t[i] < 3.5; ++i) worst = std::max(worst, std::fabs(la[i] - lb[i]));
  std::printf("g1 before the reflection: largest difference %.2f mm on a wave of %.0f mm\n", 1e3 * worst, 1e3 * kLabWave.height);
  // The SPH wave at the face lags linear theory by about 7 degrees at this H/dp 3 (the
  // correction answers that mismatch as if it were arriving): 3.6 % of H measured; a controller
  // with a wrong sign or gain changes the wave by its own size.
  EXPECT_LT(worst, 0.05 * kLabWave.height);
}

TEST_F(ClosedFlume, EveryParticleKeptAndNoWaterBehindThePiston) {
  expectFluidIntact(fluidReport(runs_->on));
  const ParticleSet<2>& ps = runs_->on.particles();
  const double back = runs_->scene.solids[1].shape.min[0];
  for (size_t i = 0; i < ps.size(); ++i)
    if (ps.type[i] == kParticleFluid) ASSERT_GT(ps.pos[i][0], back) << "fluid particle " << i << " got behind the piston";
}

}  // namespace

namespace {

// A wave made elsewhere: a paddle at the far end of a 3 m tank (a formula motion, H 0.04 m at
// the absorber's period) sends it towards a piston that only absorbs (height 0). In the steady
// state two waves cross the gauges, the paddle's towards the absorber and what the absorber
// re-reflects; Mansard & Funke separate them (x mirrored: the "incident" wave is the one going
// towards the absorber, at smaller x). The same tank with a fixed wall instead of the absorber
// reads 1.24 (a resonant tank, not a stationary pair of waves; 2026-12-25), with it 0.084.
TEST(AbsorberReflection, ReReflectsUnderTenPercentAtItsFrequency) {
  const Scene sc = readScene(SPHFLUME_SOURCE "/tests/unit/scenes/absorber_reflection.json");
  Simulation sim(sc, BackendChoice{"auto", 0});
  sim.advanceTo(sc.run.endTime);
  const SampleTable& t = sim.samples();
  std::vector<std::vector<double>> levels;
  std::vector<double> x;
  for (const char* g : {"m3", "m2", "m1"})
    for (const Gauge& gauge : sc.gauges)
      if (gauge.name == g) levels.push_back(t.column(g)), x.push_back(-gauge.x);
  const WaveParameters& w = sc.solids[1].motion->wave->wave;
  const ReflectionAnalysis r = separateIncidentReflected(t.column(0), levels, x, wavenumber(w), w.period, 8.0, sc.run.endTime);
  std::printf("towards the absorber %.4f m, back from it %.4f m: R %.3f\n", 2 * r.incidentAmplitude, 2 * r.reflectedAmplitude,
              r.coefficient);
  EXPECT_GT(r.incidentAmplitude, 0.01);  // the paddle's wave arrives (H 0.04 m)
  EXPECT_LT(r.coefficient, 0.10);
  expectFluidIntact(fluidReport(sim));
}

}  // namespace
