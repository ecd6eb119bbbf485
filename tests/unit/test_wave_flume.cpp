// VALIDATION §3: the piston wavemaker against Biesel and Stokes, and the absorber's
// reflection, in the 60 m test flume (states/scenes/flume_short.json) at dp = 0.15 m
// (H/dp = 10, d/dp = 40).
#include <gtest/gtest.h>

#include <cmath>

#include "particle_checks.hpp"
#include "sphflume/simulation.hpp"
#include "sphflume/wave_analysis.hpp"
#include "sphflume/wave_theory.hpp"

namespace {

using namespace sph;

class WaveFlume : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene(readScene(SPHFLUME_SCENES "/flume_short.json"));
    sim_ = new Simulation(*scene_, BackendChoice{"auto", 0});
    sim_->advanceTo(scene_->run.endTime);
  }
  static void TearDownTestSuite() {
    delete sim_;
    delete scene_;
  }
  static const PistonWave& piston() { return *scene_->solids[1].motion->wave; }
  // Steady waves at the gauges near x = 25-37 m: after the 6 s ramp and the group's travel
  // (c_g = 3.6 m/s), before the first reflection from the absorber comes back past them.
  static constexpr double kFrom = 18.0, kTo = 28.0;
  static Scene* scene_;
  static Simulation* sim_;
};
Scene* WaveFlume::scene_ = nullptr;
Simulation* WaveFlume::sim_ = nullptr;

TEST_F(WaveFlume, GeneratedHeightOneWavelengthFromThePistonMatchesBiesel) {
  const SampleTable& t = sim_->samples();
  const WaveStatistics s = waveStatistics(t.column(0), t.column("L1"), kFrom, kTo);
  ASSERT_GE(s.waves, 2);
  std::printf("H at L1 = %.3f m (target %.3f m), %d waves\n", s.meanHeight, piston().wave.height, s.waves);
  EXPECT_NEAR(s.meanHeight, piston().wave.height, 0.05 * piston().wave.height);
}

// The second harmonic at one gauge is the bound wave plus whatever free second harmonic the
// piston sheds, the two beating over 2 pi / |2k - k_free| = 13.6 m; so the bound wave is split
// off by least squares over the gauges h08-L1 (16.6 m, more than a beat) and compared with
// Stokes. The measured first harmonic is within 5 % of theory (test above) and the bound
// amplitude scales as H^2, so it carries twice that; the split's fit over a 10 s window and
// five gauges, another 10 %.
TEST_F(WaveFlume, SecondHarmonicIsStokesBoundWave) {
  const SampleTable& t = sim_->samples();
  std::vector<std::vector<double>> levels;
  std::vector<double> x;
  for (const char* g : {"h08", "h12", "h16", "h20", "L1"})
    for (const Gauge& gauge : scene_->gauges)
      if (gauge.name == g) levels.push_back(t.column(g)), x.push_back(gauge.x);
  WaveParameters doubled = piston().wave;
  doubled.period *= 0.5;
  const SecondHarmonicAnalysis s =
      separateBoundFree(t.column(0), levels, x, wavenumber(piston().wave), wavenumber(doubled), piston().wave.period, kFrom, kTo);
  const double stokes = stokesSecondHarmonic(piston().wave);
  std::printf("second harmonic at L1 = %.4f m (bound and free together); split over h08-L1: bound %.4f m, free %.4f m; "
              "Stokes second order %.4f m\n",
              harmonicAmplitude(t.column(0), t.column("L1"), piston().wave.period, 2, kFrom, kTo), s.boundAmplitude,
              s.freeAmplitude, stokes);
  EXPECT_NEAR(s.boundAmplitude, stokes, 0.2 * stokes);
}

TEST_F(WaveFlume, AbsorberReflectsUnderTenPercent) {
  const SampleTable& t = sim_->samples();
  const std::vector<std::vector<double>> levels{t.column("mf1"), t.column("mf2"), t.column("mf3")};
  std::vector<double> x;
  for (const char* g : {"mf1", "mf2", "mf3"})
    for (const Gauge& gauge : scene_->gauges)
      if (gauge.name == g) x.push_back(gauge.x);
  const ReflectionAnalysis r = separateIncidentReflected(t.column(0), levels, x, wavenumber(piston().wave), piston().wave.period, kFrom, kTo);
  std::printf("incident %.3f m, reflected %.3f m, Kr %.3f\n", r.incidentAmplitude, r.reflectedAmplitude, r.coefficient);
  EXPECT_LE(r.coefficient, 0.10);
}

TEST_F(WaveFlume, EveryParticleKeptAndNoWaterBehindThePiston) {
  expectFluidIntact(fluidReport(*sim_));
  const ParticleSet<2>& ps = sim_->particles();
  const double back = scene_->solids[1].shape.min[0];  // the piston's back face at rest
  for (size_t i = 0; i < ps.size(); ++i)
    if (ps.type[i] == kParticleFluid) ASSERT_GT(ps.pos[i][0], back) << "fluid particle " << i << " got behind the piston";
}

}  // namespace
