#include "sphflume/wave_analysis.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <stdexcept>

namespace sph {

namespace {

bool inWindow(double t, double t0, double t1) { return t1 <= t0 || (t >= t0 && t <= t1); }

// The samples (tt, z) of a record in the window with a finite value.
void windowSamples(const std::vector<double>& t, const std::vector<double>& level, double t0, double t1, std::vector<double>& tt,
                   std::vector<double>& z) {
  for (size_t i = 0; i < t.size() && i < level.size(); ++i)
    if (inWindow(t[i], t0, t1) && std::isfinite(level[i])) tt.push_back(t[i]), z.push_back(level[i]);
}

// Least-squares fit of c0 + sum_{m=1,2} (a_m cos m w t + b_m sin m w t); returns a_n + i b_n.
std::complex<double> harmonicFit(const std::vector<double>& t, const std::vector<double>& level, double period, int n, double t0,
                                 double t1) {
  const double w = 2.0 * M_PI / period;
  const int harmonics = std::max(2, n);
  std::vector<int> rows;
  for (size_t i = 0; i < t.size(); ++i)
    if (inWindow(t[i], t0, t1) && std::isfinite(level[i])) rows.push_back(int(i));
  const int cols = 1 + 2 * harmonics;
  if (int(rows.size()) < 2 * cols) throw std::invalid_argument("harmonic fit: too few samples in the window");
  Eigen::MatrixXd A(rows.size(), cols);
  Eigen::VectorXd y(rows.size());
  for (size_t r = 0; r < rows.size(); ++r) {
    const double ti = t[size_t(rows[r])];
    A(Eigen::Index(r), 0) = 1.0;
    for (int m = 1; m <= harmonics; ++m) {
      A(Eigen::Index(r), 2 * m - 1) = std::cos(m * w * ti);
      A(Eigen::Index(r), 2 * m) = std::sin(m * w * ti);
    }
    y(Eigen::Index(r)) = level[size_t(rows[r])];
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(y);
  return {c(2 * n - 1), c(2 * n)};
}

}  // namespace

std::vector<IndividualWave> zeroUpCrossingWaves(const std::vector<double>& t, const std::vector<double>& level, double t0,
                                                double t1, double& meanLevel, int& samples) {
  std::vector<double> tt, z;
  windowSamples(t, level, t0, t1, tt, z);
  samples = int(z.size());
  meanLevel = std::numeric_limits<double>::quiet_NaN();
  std::vector<IndividualWave> waves;
  if (z.empty()) return waves;
  meanLevel = 0.0;
  for (double v : z) meanLevel += v;
  meanLevel /= double(z.size());
  double hi = -INFINITY, lo = INFINITY, start = 0.0;
  bool started = false;
  for (size_t i = 1; i < z.size(); ++i) {
    if (z[i - 1] < meanLevel && z[i] >= meanLevel) {
      const double crossing = tt[i - 1] + (tt[i] - tt[i - 1]) * (meanLevel - z[i - 1]) / (z[i] - z[i - 1]);
      if (started) waves.push_back({start, crossing, hi - lo});
      started = true;
      start = crossing;
      hi = -INFINITY, lo = INFINITY;
    }
    hi = std::max(hi, z[i]);
    lo = std::min(lo, z[i]);
  }
  return waves;
}

WaveStatistics waveStatistics(const std::vector<double>& t, const std::vector<double>& level, double t0, double t1) {
  WaveStatistics s;
  const std::vector<IndividualWave> waves = zeroUpCrossingWaves(t, level, t0, t1, s.meanLevel, s.samples);
  s.meanHeight = s.maxHeight = std::numeric_limits<double>::quiet_NaN();
  s.waves = int(waves.size());
  if (waves.empty()) return s;
  double sum = 0.0;
  s.maxHeight = 0.0;
  for (const IndividualWave& w : waves) sum += w.height, s.maxHeight = std::max(s.maxHeight, w.height);
  s.meanHeight = sum / double(waves.size());
  return s;
}

SignificantPeak significantPeak(const std::vector<double>& t, const std::vector<double>& level, double period, double t0,
                                double t1) {
  std::vector<double> tt, f;
  windowSamples(t, level, t0, t1, tt, f);
  SignificantPeak p;
  // Under one period the window holds no whole wave (and the fit would be ill-posed).
  if (tt.empty() || tt.back() - tt.front() < period) return p;
  // a1 cos wt + b1 sin wt = A cos(wt - phi), phi = arg(a1 + i b1), rises through its mean at
  // wt - phi = -pi/2 (mod 2 pi): the first such instant in the window starts the first wave.
  // A force without a component at the paddle frequency (to rounding: a constant one, say) has
  // no up-crossings to start its waves at.
  const std::complex<double> fundamental = harmonicFit(t, level, period, 1, t0, t1);
  double largest = 0.0;
  for (double v : f) largest = std::max(largest, std::fabs(v));
  if (!(std::abs(fundamental) > 1e-9 * largest)) return p;
  const double phase = std::arg(fundamental);
  const double base = (phase - 0.5 * M_PI) / (2.0 * M_PI) * period;
  const double first = base + std::ceil((tt.front() - base) / period) * period;
  p.waves = int(std::floor((tt.back() - first) / period));
  if (p.waves < 3) return p;  // a third of fewer than three waves is no statistic
  std::vector<double> crests(size_t(p.waves), -INFINITY);
  for (size_t i = 0; i < tt.size(); ++i) {
    const double k = std::floor((tt[i] - first) / period);
    if (k >= 0 && k < p.waves) crests[size_t(k)] = std::max(crests[size_t(k)], f[i]);
  }
  const size_t highest = crests.size() / 3;
  std::partial_sort(crests.begin(), crests.begin() + std::ptrdiff_t(highest), crests.end(), std::greater<double>());
  double sum = 0.0;
  for (size_t k = 0; k < highest; ++k) sum += crests[k];
  p.value = sum / double(highest);
  return p;
}

LogLinearFit logLinearFit(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  const double n = double(x.size());
  for (size_t k = 0; k < x.size(); ++k) {
    const double ly = std::log(y[k]);
    sx += x[k], sy += ly, sxx += x[k] * x[k], sxy += x[k] * ly;
  }
  LogLinearFit f;
  f.slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  double residual2 = 0.0;
  for (size_t k = 0; k < x.size(); ++k) {
    const double r = std::log(y[k]) - ((sy - f.slope * sx) / n + f.slope * x[k]);
    residual2 += r * r;
  }
  f.slopeError = std::sqrt(residual2 / std::max(1.0, n - 2.0) / (sxx - sx * sx / n));
  return f;
}

HeightDecay heightDecay(const std::vector<double>& t, const std::vector<double>& level, double t0, double t1) {
  HeightDecay d;
  double mean = 0.0;
  int samples = 0;
  const std::vector<IndividualWave> waves = zeroUpCrossingWaves(t, level, t0, t1, mean, samples);
  d.waves = int(waves.size());
  if (waves.size() < 3) throw std::invalid_argument("height decay: fewer than three whole waves in the window");
  // ln H = a - rate * t over the waves' mid-times.
  std::vector<double> midTimes, heights;
  for (const IndividualWave& w : waves) {
    if (!(w.height > 0.0)) throw std::invalid_argument("height decay: a wave of zero height in the window");
    midTimes.push_back(0.5 * (w.start + w.end));
    heights.push_back(w.height);
  }
  const LogLinearFit fit = logLinearFit(midTimes, heights);
  d.rate = -fit.slope;
  d.rateError = fit.slopeError;
  d.period = (waves.back().end - waves.front().start) / double(waves.size());
  d.lossPerPeriod = 1.0 - std::exp(-d.rate * d.period);
  d.firstHeight = waves.front().height;
  d.lastHeight = waves.back().height;
  return d;
}

double harmonicAmplitude(const std::vector<double>& t, const std::vector<double>& level, double period, int n, double t0,
                         double t1) {
  return std::abs(harmonicFit(t, level, period, n, t0, t1));
}

namespace {

// Complex amplitudes A_j of wave trains exp(i kappa_j x) at the n-th harmonic that best explain
// the gauges' n-th harmonics B_p = sum_j A_j exp(i kappa_j (x_p - x_0)) (least squares).
Eigen::VectorXcd fitWaveTrains(const std::vector<double>& t, const std::vector<std::vector<double>>& levels,
                               const std::vector<double>& x, const std::vector<double>& kappa, double period, int n, double t0,
                               double t1) {
  const Eigen::Index gauges = Eigen::Index(x.size()), trains = Eigen::Index(kappa.size());
  Eigen::MatrixXcd M(gauges, trains);
  Eigen::VectorXcd B(gauges);
  for (Eigen::Index p = 0; p < gauges; ++p) {
    for (Eigen::Index j = 0; j < trains; ++j)
      M(p, j) = std::exp(std::complex<double>(0.0, kappa[size_t(j)] * (x[size_t(p)] - x[0])));
    B(p) = harmonicFit(t, levels[size_t(p)], period, n, t0, t1);
  }
  return M.colPivHouseholderQr().solve(B);
}

}  // namespace

ReflectionAnalysis separateIncidentReflected(const std::vector<double>& t, const std::vector<std::vector<double>>& levels,
                                             const std::vector<double>& x, double k, double period, double t0, double t1) {
  if (levels.size() != 3 || x.size() != 3) throw std::invalid_argument("reflection analysis needs exactly three gauges");
  // eta_p(t) = Re[B_p e^{-i w t}] with B_p = A_I e^{i k x_p} + A_R e^{-i k x_p}.
  const Eigen::VectorXcd A = fitWaveTrains(t, levels, x, {k, -k}, period, 1, t0, t1);
  const double ai = std::abs(A(0)), ar = std::abs(A(1));
  return {ai, ar, ar / ai};
}

SecondHarmonicAnalysis separateBoundFree(const std::vector<double>& t, const std::vector<std::vector<double>>& levels,
                                         const std::vector<double>& x, double k, double kFree, double period, double t0,
                                         double t1) {
  if (levels.size() < 3 || levels.size() != x.size())
    throw std::invalid_argument("bound/free separation needs at least three gauges, each with its position");
  const double spread = *std::max_element(x.begin(), x.end()) - *std::min_element(x.begin(), x.end());
  const double beat = 2.0 * M_PI / std::fabs(2.0 * k - kFree);
  if (spread < 0.25 * beat)
    throw std::invalid_argument("bound/free separation: the gauges span " + std::to_string(spread) +
                                " m, under a quarter of the beat length " + std::to_string(beat) +
                                " m between the two waves; spread them further apart");
  const Eigen::VectorXcd A = fitWaveTrains(t, levels, x, {2.0 * k, kFree}, period, 2, t0, t1);
  return {std::abs(A(0)), std::abs(A(1))};
}

}  // namespace sph
