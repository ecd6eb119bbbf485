#include "sphflume/absorbing_piston.hpp"

#include <algorithm>
#include <cmath>

#include "sphflume/stream_function.hpp"

namespace sph {

namespace {

constexpr int kEvanescentModes = 400;  // terms fall as 1 / kappa^3: the sum at the face is converged to 1e-7

double wavenumberAt(double omega, double depth, double gravity) {
  return wavenumber(WaveParameters{0.0, 2.0 * M_PI / omega, depth, gravity});
}

// The target wave's level as cosine amplitudes of its harmonics, crest at phase 0, and the
// wavenumber its phase travels with.
std::vector<double> targetHarmonics(const PistonWave& p, double& k) {
  const WaveParameters& w = p.wave;
  k = wavenumber(w);
  switch (p.theory) {
    case WavemakerTheory::Linear: return {0.5 * w.height};
    case WavemakerTheory::SecondOrder: return {0.5 * w.height, stokesSecondHarmonic(w)};
    case WavemakerTheory::AdHocUnified:
    case WavemakerTheory::StreamFunction: {
      const StreamFunctionWave sf = solveStreamFunction(w);
      k = sf.k;
      return sf.elevation;
    }
  }
  return {};
}

}  // namespace

// eta = Re[T X e^{i w t}], T = (i w^2 / g) sum_j sinh(K_j d) cosh(K_j d) exp(-i K_j x) / (K_j^2 N_j),
// N_j = d/2 + sinh(2 K_j d) / (4 K_j), K_0 = k, K_j = -i kappa_j (wave_theory.hpp's modes).
// The progressive term is i F exp(-i k x); each evanescent one is real.
PaddleTransfer paddleLevelTransfer(double omega, double depth, double gravity, double x) {
  const double k = wavenumberAt(omega, depth, gravity), F = bieselHeightOverStroke(k * depth);
  PaddleTransfer t{F * std::sin(k * x), F * std::cos(k * x)};
  const double nu = omega * omega / gravity;
  for (double kappa : evanescentWavenumbers(nu, depth, kEvanescentModes)) {
    const double N = 0.5 * depth + std::sin(2.0 * kappa * depth) / (4.0 * kappa);
    t.inPhase -= nu * std::sin(kappa * depth) * std::cos(kappa * depth) * std::exp(-kappa * x) / (kappa * kappa * N);
  }
  return t;
}

PistonAbsorber::PistonAbsorber(const PistonWave& wave, double faceAtRest, double gaugeOffset, double leakTime, double sampleInterval)
    : wave_(wave), faceAtRest_(faceAtRest), offset_(gaugeOffset), leakTime_(leakTime), sampleInterval_(sampleInterval) {
  const WaveParameters& w = wave_.wave;
  omega_ = 2.0 * M_PI / w.period;
  periodSamples_ = std::max<size_t>(1, size_t(std::lround(w.period / sampleInterval)));
  const double kLinear = wavenumber(w);
  gain_ = omega_ / (bieselHeightOverStroke(kLinear * w.depth) * 2.0 * std::cos(kLinear * offset_));
  correctionTransfer_ = paddleLevelTransfer(omega_, w.depth, w.gravity, offset_);
  for (size_t n = 1; n <= wave_.harmonics.size(); ++n) {
    const double rate = double(n) * omega_, kn = wavenumberAt(rate, w.depth, w.gravity);
    const PaddleTransfer t = n == 1 ? correctionTransfer_ : paddleLevelTransfer(rate, w.depth, w.gravity, offset_);
    evanescent_.push_back(t.inPhase - bieselHeightOverStroke(kn * w.depth) * std::sin(kn * offset_));
  }
  targetHarmonics_ = targetHarmonics(wave_, k_);
}

double PistonAbsorber::targetWave(double phase) const {
  double eta = 0.0;
  for (size_t j = 0; j < targetHarmonics_.size(); ++j) eta += targetHarmonics_[j] * std::cos(double(j + 1) * phase);
  return eta;
}

double PistonAbsorber::targetLevel(double t) const {
  const double e = wave_.envelope(t);
  if (e == 0.0) return 0.0;
  double nearField = 0.0;
  for (size_t n = 1; n <= evanescent_.size(); ++n) nearField += evanescent_[n - 1] * wave_.harmonicDisplacement(n, t);
  return e * (targetWave(omega_ * t - k_ * offset_) + nearField);
}

// The samples lie sampleInterval apart, the last at t: the least-squares fit of
// m + a cos wt + b sin wt over the window, evaluated at t without m. Exact for a steady wave
// and a constant, whatever the window's length (periodSamples_ x sampleInterval is the period
// only to within half a sample, and a plain Fourier sum over it leaves a trace of the wave at
// DC, which the gain times the leak time, 30 or so, turns into millimetres of drift).
double PistonAbsorber::componentAtOmega(double t) const {
  const std::vector<double>& x = state_.recent;
  const size_t n = x.size();
  double M[3][4] = {};  // normal equations of (1, cos, sin), right-hand side in column 3
  for (size_t i = 0; i < n; ++i) {
    const double phase = omega_ * (t - double(n - 1 - i) * sampleInterval_);
    const double f[3] = {1.0, std::cos(phase), std::sin(phase)};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) M[r][c] += f[r] * f[c];
      M[r][3] += f[r] * x[i];
    }
  }
  for (int p = 0; p < 3; ++p)  // Gauss-Jordan; the matrix is well conditioned over a period
    for (int r = 0; r < 3; ++r) {
      if (r == p) continue;
      const double q = M[r][p] / M[p][p];
      for (int c = p; c < 4; ++c) M[r][c] -= q * M[p][c];
    }
  const double a = M[1][3] / M[1][1], b = M[2][3] / M[2][2];
  return a * std::cos(omega_ * t) + b * std::sin(omega_ * t);
}

void PistonAbsorber::measure(double t, double level) {
  const double xc = correction(t);
  state_.correction = xc;
  state_.lastSample = t;
  if (std::isnan(state_.stillLevel)) {
    state_.stillLevel = level;
    return;
  }
  double u = -xc / leakTime_;  // drift control: the paddle creeps back to its nominal path
  const double own = correctionTransfer_.inPhase * xc + correctionTransfer_.withVelocity / omega_ * state_.velocity;
  std::vector<double>& recent = state_.recent;
  // A dry gauge (NaN) adds nothing to the window but keeps its spacing.
  recent.push_back(std::isfinite(level) ? level - state_.stillLevel - targetLevel(t) - own : 0.0);
  if (recent.size() > periodSamples_) recent.erase(recent.begin());
  if (recent.size() == periodSamples_) u -= gain_ * componentAtOmega(t);
  state_.velocity = u;
}

}  // namespace sph
