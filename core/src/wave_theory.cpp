#include "sphflume/wave_theory.hpp"

#include <cmath>

namespace sph {

double wavenumber(const WaveParameters& w) {
  const double omega = 2.0 * M_PI / w.period;
  // Start from the deep-water value and solve g k tanh(kd) - omega^2 = 0.
  double k = omega * omega / w.gravity;
  k = std::max(k, omega / std::sqrt(w.gravity * w.depth));
  for (int i = 0; i < 100; ++i) {
    const double t = std::tanh(k * w.depth);
    const double f = w.gravity * k * t - omega * omega;
    const double df = w.gravity * (t + k * w.depth * (1.0 - t * t));
    const double next = k - f / df;
    if (std::fabs(next - k) < 1e-15 * k) return next;
    k = next;
  }
  return k;
}

double wavelength(const WaveParameters& w) { return 2.0 * M_PI / wavenumber(w); }

double bieselHeightOverStroke(double kd) { return 2.0 * (std::cosh(2 * kd) - 1.0) / (std::sinh(2 * kd) + 2 * kd); }

double stokesSecondHarmonic(const WaveParameters& w) {
  const double k = wavenumber(w), kd = k * w.depth, s = std::sinh(kd);
  return w.height * w.height * k / 16.0 * std::cosh(kd) * (2.0 + std::cosh(2 * kd)) / (s * s * s);
}

double micheLimitHeight(const WaveParameters& w) { return 0.142 * std::tanh(wavenumber(w) * w.depth) * wavelength(w); }
double mccowanLimitHeight(const WaveParameters& w) { return 0.78 * w.depth; }

double PistonWave::stroke() const { return wave.height / bieselHeightOverStroke(wavenumber(wave) * wave.depth); }

double PistonWave::secondOrderAmplitude() const {
  if (order < 2) return 0.0;
  const double kd = wavenumber(wave) * wave.depth, s = std::sinh(kd);
  const double m1 = bieselHeightOverStroke(kd);
  return wave.height * wave.height / (32.0 * wave.depth) * (3.0 * std::cosh(kd) / (s * s * s) - 2.0 / m1);
}

double PistonWave::displacement(double t) const {
  if (t <= 0.0) return 0.0;
  const double omega = 2.0 * M_PI / wave.period;
  const double ramp = t < rampTime ? 0.5 * (1.0 - std::cos(M_PI * t / rampTime)) : 1.0;
  return ramp * (0.5 * stroke() * std::sin(omega * t) + secondOrderAmplitude() * std::sin(2.0 * omega * t));
}

}  // namespace sph
