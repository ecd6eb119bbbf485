// The standing-wave diagnostic of wave-height loss (issue 10): the first sloshing mode of a
// 1 m tank with 0.5 m of water (states/scenes/standing_wave.json, a 0.03 m cosine released
// from rest), at dp = 0.02 m and c0 = 10 sqrt(g d) as the flume scenes, over 16 periods (six
// where a large viscosity damps it fast). The waves' heights at x = 0.1 m (near the antinode)
// are fitted to H ~ exp(-rate t) (sph::heightDecay). tests/bench/standing_wave.py sweeps the options.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sphflume/scene.hpp"
#include "sphflume/simulation.hpp"
#include "sphflume/wave_analysis.hpp"

namespace {

using namespace sph;

constexpr double kG = 9.81, kLength = 1.0, kDepth = 0.5;
const double kWavenumber = M_PI / kLength;
const double kPeriod = 2.0 * M_PI / std::sqrt(kG * kWavenumber * std::tanh(kWavenumber * kDepth));

HeightDecay standingWaveDecay(const std::vector<std::string>& options, int periods = 16) {
  std::vector<Override> o;
  o.push_back(parseOverride("run.end_time=" + std::to_string(periods * kPeriod)));
  for (const std::string& s : options) o.push_back(parseOverride(s));
  const Scene sc = readScene(SPHFLUME_SCENES "/standing_wave.json", o);
  Simulation sim(sc, BackendChoice{"cpu", 0});
  sim.advanceTo(sc.run.endTime);
  const HeightDecay d = heightDecay(sim.samples().column(0), sim.samples().column("left"), 1.0, sc.run.endTime);
  std::string label;
  for (const std::string& s : options) label += (label.empty() ? "" : " ") + s;
  std::printf("%-60s rate %.4f +- %.4f 1/s, %.1f %% per period (H %.4f -> %.4f m over %d waves)\n",
              options.empty() ? "(scene as it is)" : label.c_str(), d.rate, d.rateError, 100 * d.lossPerPeriod,
              d.firstHeight, d.lastHeight, d.waves);
  return d;
}

// A physical viscosity adds Lamb's decay 2 nu k^2 to what the scheme itself loses (walls
// free-slip in the laminar model, so no boundary layer adds). In a potential flow nu lap(v) is
// zero: the whole of Lamb's decay comes from the viscous stress at the free surface, which the
// Morris operator sees only through its support cut by the surface. Measured at nu = 0.02 m^2/s
// (Lamb's part 0.39 1/s, 4-9 times the scheme's own loss over six periods, so the two runs'
// numerical losses move the difference by a tenth of it at most): the laminar model adds 0.55,
// 0.68 (0.70 in this test's fit) and 0.62 of Lamb's decay at dp 0.04, 0.02 and 0.01 (`sphflume
// analyze`, h = 1.5 dp; 0.45 with mDBC walls and h = 2 dp at dp 0.02; NOTES_WAVES 2026-12-22
// (3)), a shortfall that does not shrink with dp at a fixed h/dp. The bounds ask for more than
// half of Lamb's decay (the model acts, at the right magnitude) and no more than 1.1 of it (it
// never over-damps). Until 2026-12-22 this test asked for Lamb's decay within 20 % at nu = 5e-3
// over 16 periods; there the numerical losses were half of Lamb's part, and the difference (1.09
// of Lamb's) came out near it only because they made up for the shortfall; once the wall pairs
// stopped pulling on water in tension it was 1.24.
TEST(StandingWave, LaminarViscosityAddsMostOfLambsDecay) {
  const double nu = 0.02, lamb = 2.0 * nu * kWavenumber * kWavenumber;
  const HeightDecay inviscid = standingWaveDecay({"physics.viscosity=laminar", "physics.nu=0"}, 6);
  const HeightDecay viscous = standingWaveDecay({"physics.viscosity=laminar", "physics.nu=" + std::to_string(nu)}, 6);
  const double added = (viscous.rate - inviscid.rate) / lamb;
  std::printf("viscous minus inviscid %.4f 1/s = %.2f of Lamb's 2 nu k^2 = %.4f 1/s\n", viscous.rate - inviscid.rate, added, lamb);
  EXPECT_GT(added, 0.5);
  EXPECT_LT(added, 1.1);
}

// The scheme's own loss depends on how many neighbours a particle has (Colagrossi et al.
// 2013): with artificial viscosity off it must fall clearly when h/dp goes from 1.5 to 2.
// Measured: 0.069 and 0.036 1/s (7.4 and 4.0 % per period); the bound asks for a quarter less.
TEST(StandingWave, NumericalLossFallsWithMoreNeighbours) {
  const HeightDecay narrow = standingWaveDecay({"physics.alpha=0"});
  const HeightDecay wide = standingWaveDecay({"physics.alpha=0", "physics.h_over_dp=2"});
  EXPECT_GT(narrow.rate, 0.0);
  EXPECT_LT(wide.rate, 0.75 * narrow.rate);
}

// The flume scenes' scheme (mDBC walls, laminar nu 1e-6, h/dp 2) against the seed's (DBC, alpha
// 0.01, h/dp 1.5), both at dp 0.02: measured 2.3 and 9.7 % per period (rates 0.0202 and 0.091
// 1/s; 1.9 % before the mDBC contact term, 1.8-2.8 % with its radius from 0.9 to 1 dp, mdbc.hpp).
// The flume scheme's loss is numerical (Lamb's part is 2e-5 1/s), so it must fall with dp, as it
// does from 0.04 (0.0315 +- 0.0036 1/s) to 0.02 (tests/bench/NOTES_WAVES.md): a loss that grew or
// stalled as dp shrinks is the flume's old failure (issue 10). The one-third bound leaves room
// for 1.5 times the measured rate.
TEST(StandingWave, FlumeSchemeLosesUnderAThirdOfTheSeedsAndLessAtFinerDp) {
  const std::vector<std::string> flume = {"physics.viscosity=laminar", "physics.nu=1e-6", "physics.h_over_dp=2", "physics.boundary=mdbc"};
  auto at = [](std::vector<std::string> options, double dp) {
    options.insert(options.begin(), "dp=" + std::to_string(dp));
    return options;
  };
  const HeightDecay seed = standingWaveDecay(at({}, 0.02));
  const HeightDecay coarse = standingWaveDecay(at(flume, 0.04));
  const HeightDecay fine = standingWaveDecay(at(flume, 0.02));
  EXPECT_GT(fine.rate, 0.0);
  EXPECT_LT(fine.rate, seed.rate / 3.0);
  EXPECT_LT(fine.rate, coarse.rate);
}

}  // namespace
