#include "sphflume/wave_analysis.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

namespace sph {

namespace {

bool inWindow(double t, double t0, double t1) { return t1 <= t0 || (t >= t0 && t <= t1); }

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

WaveStatistics waveStatistics(const std::vector<double>& t, const std::vector<double>& level, double t0, double t1) {
  WaveStatistics s;
  std::vector<double> tt, z;
  for (size_t i = 0; i < t.size() && i < level.size(); ++i)
    if (inWindow(t[i], t0, t1) && std::isfinite(level[i])) tt.push_back(t[i]), z.push_back(level[i]);
  s.samples = int(z.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.meanHeight = s.maxHeight = nan;
  if (z.empty()) {
    s.meanLevel = nan;
    return s;
  }
  for (double v : z) s.meanLevel += v;
  s.meanLevel /= double(z.size());
  double sum = 0.0, hi = -INFINITY, lo = INFINITY;
  bool started = false;
  for (size_t i = 1; i < z.size(); ++i) {
    const bool upCrossing = z[i - 1] < s.meanLevel && z[i] >= s.meanLevel;
    if (upCrossing) {
      if (started) {
        const double H = hi - lo;
        sum += H;
        s.maxHeight = s.waves == 0 ? H : std::max(s.maxHeight, H);
        ++s.waves;
      }
      started = true;
      hi = -INFINITY, lo = INFINITY;
    }
    hi = std::max(hi, z[i]);
    lo = std::min(lo, z[i]);
  }
  if (s.waves > 0) s.meanHeight = sum / s.waves;
  return s;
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
