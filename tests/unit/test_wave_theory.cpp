// Wave theory and the wave analysis tools, against closed forms and synthetic records.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "sphflume/scene.hpp"
#include "sphflume/stream_function.hpp"
#include "sphflume/wave_analysis.hpp"
#include "sphflume/wave_theory.hpp"

namespace {

using namespace sph;

TEST(WaveTheory, DispersionRelationForTheSeedWave) {
  const WaveParameters w{1.5, 4.0, 6.0, 9.81};
  const double k = wavenumber(w), omega = 2 * M_PI / w.period;
  EXPECT_NEAR(omega * omega, w.gravity * k * std::tanh(k * w.depth), 1e-12);
  EXPECT_NEAR(wavelength(w), 23.1, 0.05);  // MISSION.md: L ~ 23.1 m, kd ~ 1.63
  EXPECT_NEAR(k * w.depth, 1.63, 0.01);
}

TEST(WaveTheory, BieselTransferFunctionLimits) {
  EXPECT_NEAR(bieselHeightOverStroke(20.0), 2.0, 1e-9);        // deep water: H/S -> 2
  EXPECT_NEAR(bieselHeightOverStroke(1e-3) / 1e-3, 1.0, 1e-3);  // shallow water: H/S -> kd
}

TEST(WaveTheory, PistonRampsInAndMovesWithTheStroke) {
  const PistonWave p({1.5, 4.0, 6.0, 9.81}, 6.0, WavemakerTheory::Linear);
  EXPECT_EQ(p.displacement(0.0), 0.0);
  EXPECT_NEAR(p.displacement(7.0), 0.5 * p.stroke() * std::sin(2 * M_PI * 7.0 / 4.0), 1e-12);
  EXPECT_NEAR(p.stroke(), 1.5 / bieselHeightOverStroke(wavenumber(p.wave) * 6.0), 1e-12);
  EXPECT_NEAR(p.reach(), 0.5 * p.stroke(), 1e-4 * p.stroke());  // sampled every half degree
  const PistonWave second({1.5, 4.0, 6.0, 9.81}, 6.0, WavemakerTheory::SecondOrder);
  const SecondOrderMotion m = secondOrderPistonMotion(second.wave);
  const double w2t = 2.0 * 2 * M_PI * 7.0 / 4.0;
  EXPECT_NEAR(second.displacement(7.0) - p.displacement(7.0), m.cos2 * std::cos(w2t) + m.sin2 * std::sin(w2t), 1e-12);
}

// A wave of the given kd in water 1 m deep (H = 0.01 m: the motion scales with H^2).
WaveParameters waveOfKd(double kd) {
  const double g = 9.81, omega = std::sqrt(g * kd * std::tanh(kd));
  return WaveParameters{0.01, 2.0 * M_PI / omega, 1.0, g};
}

// Madsen (1971), derived for long waves: X2 sin(2 w t) with X2 = H^2 / (32 d) (3 cosh kd /
// sinh^3 kd - 2 / m1), m1 = H/S (Biesel).
double madsenAmplitude(const WaveParameters& w) {
  const double kd = wavenumber(w) * w.depth, s = std::sinh(kd);
  return w.height * w.height / (32.0 * w.depth) * (3.0 * std::cosh(kd) / (s * s * s) - 2.0 / bieselHeightOverStroke(kd));
}

// The full theory's long-wave limit is Madsen's term: at kd 0.1 and 0.2 the sin(2 w t) part
// is his within 1 % (the first neglected terms are O(kd^2), 1-4 %, and partly cancel), and
// the cos(2 w t) part, from the evanescent modes, is small beside it.
TEST(WaveTheory, SecondOrderPistonIsMadsenForLongWaves) {
  for (double kd : {0.1, 0.2}) {
    const WaveParameters w = waveOfKd(kd);
    const SecondOrderMotion m = secondOrderPistonMotion(w);
    std::printf("kd %.2f: sin2 %.6e cos2 %.6e, Madsen %.6e m\n", kd, m.sin2, m.cos2, madsenAmplitude(w));
    EXPECT_NEAR(m.sin2 / madsenAmplitude(w), 1.0, 0.01) << "kd " << kd;
    EXPECT_LT(std::fabs(m.cos2), 0.05 * std::fabs(m.sin2)) << "kd " << kd;
  }
}

// At the flume scenes' kd (1.63) Madsen's long-wave term points the wrong way: it made the
// free second harmonic a third larger (0.052 against 0.039 m at dp 0.1, NOTES_WAVES 2026-12-20
// (2)). The cancelling motion found from those runs was about +0.026 sin 2wt +- 0.008 cos 2wt
// (m, H 1.5 m, d 6 m); the theory's sin part must have that sign, opposite to Madsen's.
TEST(WaveTheory, SecondOrderPistonBeyondLongWavesOpposesMadsen) {
  const WaveParameters w{1.5, 4.0, 6.0, 9.81};
  const SecondOrderMotion m = secondOrderPistonMotion(w);
  std::printf("flume wave: sin2 %.5f cos2 %.5f m, Madsen %.5f m\n", m.sin2, m.cos2, madsenAmplitude(w));
  EXPECT_LT(madsenAmplitude(w), 0.0);
  EXPECT_GT(m.sin2, 0.0);
}

TEST(WaveTheory, BreakingLimits) {
  const WaveParameters w{1.5, 4.0, 6.0, 9.81};
  EXPECT_NEAR(micheLimitHeight(w), 0.142 * std::tanh(wavenumber(w) * 6.0) * wavelength(w), 1e-12);
  EXPECT_DOUBLE_EQ(mccowanLimitHeight(w), 0.78 * 6.0);
}

// A low wave is Stokes': the linear wavenumber, a1 = H/2 and Stokes' bound second harmonic, each
// to O(eps^2) (eps = kH/2 = 0.0027 here, so 1e-4 and 1 % are loose by orders).
TEST(StreamFunction, LowWaveIsStokes) {
  const WaveParameters w{0.02, 4.0, 6.0, 9.81};
  const StreamFunctionWave sf = solveStreamFunction(w);
  EXPECT_NEAR(sf.k / wavenumber(w), 1.0, 1e-4);
  EXPECT_NEAR(sf.firstHarmonic() / (0.5 * w.height), 1.0, 1e-4);
  EXPECT_NEAR(sf.elevation[1] / stokesSecondHarmonic(w), 1.0, 0.01);
}

// Amplitude dispersion: relative to the Eulerian mean current, c sqrt(k/g) = C0 + eps^2 C2 with
// C0 = sqrt(tanh kd), C2 / C0 = (2 + 7 S^2) / (4 (1 - S)^2), S = sech 2kd (Fenton 1985), eps =
// kH/2 = 0.068 at H 0.5 m; the next term is O(eps^4), 2 % of the eps^2 one.
TEST(StreamFunction, CelerityHasStokesAmplitudeDispersion) {
  const WaveParameters w{0.5, 4.0, 6.0, 9.81};
  const StreamFunctionWave sf = solveStreamFunction(w);
  const double kd = sf.k * w.depth, S = 1.0 / std::cosh(2.0 * kd), eps = 0.5 * sf.k * w.height;
  const double c0 = std::sqrt(w.gravity * std::tanh(kd) / sf.k);
  const double expected = eps * eps * (2.0 + 7.0 * S * S) / (4.0 * (1.0 - S) * (1.0 - S));
  std::printf("(c - u1) / c0 - 1 = %.6e, Stokes' third order %.6e, u1 %.4e m/s\n", (sf.celerity - sf.eulerianCurrent) / c0 - 1.0,
              expected, sf.eulerianCurrent);
  EXPECT_NEAR((sf.celerity - sf.eulerianCurrent) / c0 - 1.0, expected, 0.05 * expected);
  EXPECT_LT(sf.eulerianCurrent, 0.0);  // the return flow of a closed flume
}

// The flume's wave (H 1.5 m, H/L 0.065) converges in the number of Fourier modes.
TEST(StreamFunction, SteepWaveConvergesInModes) {
  const WaveParameters w{1.5, 4.0, 6.0, 9.81};
  const StreamFunctionWave coarse = solveStreamFunction(w, 16), fine = solveStreamFunction(w, 24);
  EXPECT_NEAR(coarse.celerity / fine.celerity, 1.0, 1e-9);
  EXPECT_NEAR(coarse.firstHarmonic() / fine.firstHarmonic(), 1.0, 1e-8);
  EXPECT_LT(fine.k, wavenumber(w));  // steeper waves are longer at a given period
}

// Up to its breaking limit the wave is made (95 % of Miche's 3.04 m), beyond it refused. Near
// breaking the crest is sharp and high (a Stokes wave's crest rises above 0.6 H, the linear
// wave's 0.5 H, and the 1.5 m wave's 0.57 H) and the wave is faster than a lower one.
TEST(StreamFunction, WaveBeyondBreakingIsRefused) {
  const StreamFunctionWave steep = solveStreamFunction({2.9, 4.0, 6.0, 9.81}), lower = solveStreamFunction({1.5, 4.0, 6.0, 9.81});
  std::printf("crest / H: %.3f at 2.9 m, %.3f at 1.5 m; c %.4f and %.4f m/s\n", steep.eta(0.0) / 2.9, lower.eta(0.0) / 1.5,
              steep.celerity, lower.celerity);
  EXPECT_GT(steep.eta(0.0) / 2.9, 0.6);
  EXPECT_GT(steep.eta(0.0) / 2.9, lower.eta(0.0) / 1.5);
  EXPECT_GT(steep.celerity, lower.celerity);
  EXPECT_THROW(solveStreamFunction({3.5, 4.0, 6.0, 9.81}), std::runtime_error);
}

// Ad-hoc unified generation of a low wave is Biesel's stroke in phase with order 1, and in
// shallow water its second harmonic is Madsen's (1971) long-wave term (H 1e-4 m: Ursell 0.4).
TEST(StreamFunction, AdHocUnifiedPistonIsBieselThenMadsen) {
  const PistonWave low({0.02, 4.0, 6.0, 9.81}, 6.0, WavemakerTheory::AdHocUnified);
  const PistonWave biesel({0.02, 4.0, 6.0, 9.81}, 6.0, WavemakerTheory::Linear);
  EXPECT_NEAR(low.harmonics[0].sin / biesel.harmonics[0].sin, 1.0, 1e-3);
  WaveParameters shallow = waveOfKd(0.1);
  shallow.height = 1e-4;
  const PistonWave sw(shallow, 0.0, WavemakerTheory::AdHocUnified);
  std::printf("kd 0.1: ad-hoc unified sin2 %.6e cos2 %.6e, Madsen %.6e m\n", sw.harmonics[1].sin, sw.harmonics[1].cos,
              madsenAmplitude(shallow));
  EXPECT_NEAR(sw.harmonics[1].sin / madsenAmplitude(shallow), 1.0, 0.03);
}

// The flume's wave: the ad-hoc stroke is Biesel's for the stream-function wave's first harmonic
// (2 a1 = 0.972 H), lengthened by its amplitude dispersion (k_linear / k = 1.019), within the
// 1 % that eta / (d + eta) and the paddle's own excursion add; the default theory keeps that
// first harmonic and takes the 2 omega motion of second-order wavemaker theory.
TEST(StreamFunction, SteepWavePistonFollowsItsMassFlux) {
  const WaveParameters w{1.5, 4.0, 6.0, 9.81};
  const PistonWave adHoc(w, 6.0, WavemakerTheory::AdHocUnified), hybrid(w, 6.0, WavemakerTheory::StreamFunction);
  const PistonWave second(w, 6.0, WavemakerTheory::SecondOrder);
  const StreamFunctionWave sf = solveStreamFunction(w);
  const double kLinear = wavenumber(w), massFlux = 2.0 * sf.firstHarmonic() / bieselHeightOverStroke(kLinear * w.depth) * kLinear / sf.k;
  std::printf("H 1.5 m: stroke %.4f m, mass-flux estimate %.4f, Biesel %.4f; 2 a1 / H %.4f, k_linear / k %.4f; 2 omega: ad-hoc "
              "cos %.4f sin %.4f, wavemaker theory cos %.4f sin %.4f; 3 omega sin %.4f m\n",
              adHoc.stroke(), massFlux, second.stroke(), 2 * sf.firstHarmonic() / w.height, kLinear / sf.k, adHoc.harmonics[1].cos,
              adHoc.harmonics[1].sin, second.harmonics[1].cos, second.harmonics[1].sin, adHoc.harmonics[2].sin);
  EXPECT_NEAR(adHoc.stroke() / massFlux, 1.0, 0.01);
  EXPECT_EQ(hybrid.harmonics[0].sin, adHoc.harmonics[0].sin);
  EXPECT_EQ(hybrid.harmonics[1].cos, second.harmonics[1].cos);
  EXPECT_EQ(hybrid.harmonics[1].sin, second.harmonics[1].sin);
  EXPECT_EQ(hybrid.harmonics[2].sin, adHoc.harmonics[2].sin);
}

// A calibrated piston moves as the theory's for the calibrated height, and keeps its target.
TEST(WaveTheory, HeightGainMakesTheTheorysMotionForTheScaledHeight) {
  for (WavemakerTheory t : {WavemakerTheory::SecondOrder, WavemakerTheory::StreamFunction}) {
    const PistonWave calibrated({1.5, 4.0, 6.0, 9.81}, 6.0, t, 1.04), plain({1.56, 4.0, 6.0, 9.81}, 6.0, t);
    EXPECT_EQ(calibrated.wave.height, 1.5);
    EXPECT_DOUBLE_EQ(calibrated.generated().height, 1.56);
    for (double time : {3.0, 7.3, 11.9}) EXPECT_NEAR(calibrated.displacement(time), plain.displacement(time), 1e-12);
  }
}

std::vector<double> times(double dt, double t1) {
  std::vector<double> t;
  for (double x = 0; x <= t1; x += dt) t.push_back(x);
  return t;
}

TEST(WaveAnalysis, ZeroUpCrossingHeightsOfASine) {
  const auto t = times(0.01, 40.0);
  std::vector<double> z;
  for (double x : t) z.push_back(6.0 + 0.7 * std::sin(2 * M_PI * x / 4.0) + 0.05 * std::cos(4 * M_PI * x / 4.0));
  const WaveStatistics s = waveStatistics(t, z, 8.0, 36.0);
  EXPECT_EQ(s.waves, 6);
  EXPECT_NEAR(s.meanLevel, 6.0, 0.01);
  // Crest minus trough of 0.7 sin + 0.05 cos 2x: the cos term lowers crest and trough alike
  // (both sit where cos 2x = -1), so the height stays 1.4 up to the sampling step.
  EXPECT_NEAR(s.meanHeight, 1.4, 2e-3);
  EXPECT_NEAR(s.maxHeight, 1.4, 2e-3);
  EXPECT_NEAR(harmonicAmplitude(t, z, 4.0, 1, 8.0, 36.0), 0.7, 1e-9);
  EXPECT_NEAR(harmonicAmplitude(t, z, 4.0, 2, 8.0, 36.0), 0.05, 1e-9);
}

// A force of period 4 s on a mean of 2.5 whose periods t in [4k, 4k + 4) k = 0..8 carry the
// amplitudes 1..9 out of order, and the periods k = -1 and 9 on either side amplitude 20, with
// a fast oscillation of amplitude 0.3 and period 0.15 s riding on it all (the pressure ringing
// of SPH plate forces). Sampled every 0.01 s over [-3, 39] s: the ends sit on the crests of the
// outer waves, which no window inside [-3, 39] holds whole.
constexpr double kForcePeriod = 4.0, kForceMean = 2.5, kForceDt = 0.01, kWiggle = 0.3, kWigglePeriod = 0.15;
void ninePeaks(std::vector<double>& t, std::vector<double>& f) {
  const double amplitude[] = {3, 9, 1, 7, 5, 2, 8, 4, 6};
  for (int i = 0; i <= 4200; ++i) {
    const double x = -3.0 + kForceDt * i;
    const int k = int(std::floor(x / kForcePeriod));
    t.push_back(x);
    f.push_back(kForceMean + (k >= 0 && k < 9 ? amplitude[k] : 20.0) * std::sin(2 * M_PI * x / kForcePeriod) +
                kWiggle * std::sin(2 * M_PI * x / kWigglePeriod));
  }
}

// Bounds on the mean crest of waves whose amplitudes average A. The fitted sinusoid's
// up-crossings lie within 0.03 s of t = 4k in the windows below, so each period holds its own
// slow crest, and the few samples of a neighbour it takes in sit near that one's zero. A
// period's largest sample is then at most A + 0.3. The wiggle peaks (+0.3) every 0.15 s, so
// one of its peaks lies within 0.075 s of the slow crest, and the sample within dt/2 of that
// peak holds at least A cos(2 pi (0.075 + dt/2) / T) + 0.3 cos(2 pi (dt/2) / 0.15), linear in
// A: at dt = 0.01 s, A - 0.0079 A + 0.3 - 0.0066. So F_1/3 lies in [A + 0.3 - 0.0079 A -
// 0.0066, A + 0.3], a band of 0.07 at A = 8, well inside the gap of 1 between the ranks.
double crestLow(double meanAmplitude) {
  return meanAmplitude * std::cos(2 * M_PI * (0.5 * kWigglePeriod + 0.5 * kForceDt) / kForcePeriod) +
         kWiggle * std::cos(M_PI * kForceDt / kWigglePeriod);
}
void expectCrest(const SignificantPeak& p, double meanAmplitude) {
  EXPECT_GE(p.value, kForceMean + crestLow(meanAmplitude)) << "mean amplitude " << meanAmplitude;
  EXPECT_LE(p.value, kForceMean + meanAmplitude + kWiggle) << "mean amplitude " << meanAmplitude;
}

TEST(WaveAnalysis, SignificantPeakIsTheMeanOfTheHighestThirdOfThePaddlePeriodsCrests) {
  std::vector<double> t, f;
  ninePeaks(t, f);
  const SignificantPeak p = significantPeak(t, f, kForcePeriod, -3.0, 39.0);
  EXPECT_EQ(p.waves, 9);  // one a paddle period, however often the wiggle crosses the mean
  expectCrest(p, 8.0);    // mean(7, 8, 9)
  // The raw force's own zero up-crossings, which the ringing multiplies where the slow wave is
  // low, make twice as many waves (18): averaging the highest third of those, six crests, gave
  // about 6.5 + 0.3 over the mean instead of 8 + 0.3.
  EXPECT_GE(waveStatistics(t, f, -3.0, 39.0).waves, 2 * 9);
  // The window's largest samples, 22.5 and more, are the crests of the two waves it cuts, which F_1/3 leaves out.
  EXPECT_GT(*std::max_element(f.begin(), f.end()), kForceMean + 19.9);
  // Three whole periods (amplitudes 9, 1, 7 over 4-16 s): the highest one alone.
  const SignificantPeak three = significantPeak(t, f, kForcePeriod, 0.5, 17.0);
  EXPECT_EQ(three.waves, 3);
  expectCrest(three, 9.0);
}

TEST(WaveAnalysis, SignificantPeakLeavesOutThePeriodsTheWindowCuts) {
  std::vector<double> t, f;
  ninePeaks(t, f);
  // From t = 2 s, half-way through the period of amplitude 3, to 39 s, a quarter into the
  // outer one of 20: eight whole periods, of which the highest two (9 and 8) make the third.
  const SignificantPeak p = significantPeak(t, f, kForcePeriod, 2.0, 39.0);
  EXPECT_EQ(p.waves, 8);
  expectCrest(p, 8.5);
  // A window two periods long (8 s, as analyze's 21.6-29.6 s on the flume) holds fewer than
  // three whole periods: none. Off the crossings it holds one (4-8 s), on them at most two.
  const SignificantPeak two = significantPeak(t, f, kForcePeriod, 2.0, 10.0);
  EXPECT_EQ(two.waves, 1);
  EXPECT_TRUE(std::isnan(two.value));
  const SignificantPeak twoWhole = significantPeak(t, f, kForcePeriod, 3.9, 12.1);
  EXPECT_EQ(twoWhole.waves, 2);
  EXPECT_TRUE(std::isnan(twoWhole.value));
  const SignificantPeak none = significantPeak(t, f, kForcePeriod, 0.5, 3.0);  // under one period
  EXPECT_EQ(none.waves, 0);
  EXPECT_TRUE(std::isnan(none.value));
  // A constant force (a row the water does not reach) has no first harmonic to cross: no waves.
  for (const double level : {0.0, kForceMean}) {
    const SignificantPeak flat = significantPeak(t, std::vector<double>(t.size(), level), kForcePeriod, -3.0, 39.0);
    EXPECT_EQ(flat.waves, 0) << level;
    EXPECT_TRUE(std::isnan(flat.value)) << level;
  }
}

TEST(WaveAnalysis, LogLinearFitOfAnExponential) {
  // An exact exponential: the slope to rounding, no residual.
  const std::vector<double> x{0.98, 1.98, 2.97, 3.97};
  std::vector<double> y;
  for (double v : x) y.push_back(1.4 * std::exp(-0.012 * v));
  const LogLinearFit exact = logLinearFit(x, y);
  EXPECT_NEAR(exact.slope, -0.012, 1e-12);
  EXPECT_NEAR(exact.slopeError, 0.0, 1e-9);
  // ln y = 0, 1, 0 at x = 0, 1, 2: slope 0; residuals -1/3, 2/3, -1/3, so the slope's standard
  // error is sqrt((2/3) / (3 - 2) / 2) = sqrt(1/3).
  const LogLinearFit bent = logLinearFit({0.0, 1.0, 2.0}, {1.0, std::exp(1.0), 1.0});
  EXPECT_NEAR(bent.slope, 0.0, 1e-12);
  EXPECT_NEAR(bent.slopeError, std::sqrt(1.0 / 3.0), 1e-12);
}

TEST(WaveAnalysis, MansardFunkeRecoversIncidentAndReflectedWaves) {
  const double k = 2 * M_PI / 23.1, T = 4.0, w = 2 * M_PI / T, ai = 0.75, ar = 0.12;
  const std::vector<double> x{30.0, 32.3, 36.9};
  const auto t = times(0.02, 60.0);
  std::vector<std::vector<double>> levels(3);
  for (size_t p = 0; p < 3; ++p)
    for (double s : t) levels[p].push_back(ai * std::cos(k * x[p] - w * s) + ar * std::cos(-k * x[p] - w * s + 0.4));
  const ReflectionAnalysis r = separateIncidentReflected(t, levels, x, k, T, 10.0, 50.0);
  EXPECT_NEAR(r.incidentAmplitude, ai, 1e-9);
  EXPECT_NEAR(r.reflectedAmplitude, ar, 1e-9);
  EXPECT_NEAR(r.coefficient, ar / ai, 1e-9);
}

TEST(WaveAnalysis, BoundAndFreeSecondHarmonicsAreSeparated) {
  // The seed's wave in 6 m of water: bound harmonic at 2k, free one at k2 of frequency 2w.
  const WaveParameters first{1.5, 4.0, 6.0}, second{0.1, 2.0, 6.0};
  const double k = wavenumber(first), k2 = wavenumber(second), w = 2 * M_PI / first.period;
  const double bound = 0.10, free = 0.03;
  const std::vector<double> x{8.0, 12.0, 16.0, 20.0, 24.6};
  const auto t = times(0.02, 60.0);
  std::vector<std::vector<double>> levels(x.size());
  for (size_t p = 0; p < x.size(); ++p)
    for (double s : t)
      levels[p].push_back(0.75 * std::cos(k * x[p] - w * s) + bound * std::cos(2 * (k * x[p] - w * s)) +
                          free * std::cos(k2 * x[p] - 2 * w * s + 1.1));
  const SecondHarmonicAnalysis r = separateBoundFree(t, levels, x, k, k2, first.period, 10.0, 50.0);
  EXPECT_NEAR(r.boundAmplitude, bound, 1e-9);
  EXPECT_NEAR(r.freeAmplitude, free, 1e-9);
  // Gauges too close together to tell the two waves apart are an error, not a guess.
  EXPECT_THROW(separateBoundFree(t, {levels[0], levels[0], levels[0]}, {8.0, 8.5, 9.0}, k, k2, first.period, 10.0, 50.0),
               std::invalid_argument);
}

}  // namespace
