#include "sphflume/wave_theory.hpp"

#include <cmath>
#include <complex>
#include <vector>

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

PistonWave::PistonWave(const WaveParameters& w, double ramp, int ord)
    : wave(w),
      rampTime(ramp),
      order(ord),
      second(ord >= 2 ? secondOrderPistonMotion(w) : SecondOrderMotion{}),
      stroke_(w.height / bieselHeightOverStroke(wavenumber(w) * w.depth)) {}

double PistonWave::secondOrderReach() const { return std::hypot(second.cos2, second.sin2); }

double PistonWave::displacement(double t) const {
  if (t <= 0.0) return 0.0;
  const double omega = 2.0 * M_PI / wave.period;
  const double ramp = t < rampTime ? 0.5 * (1.0 - std::cos(M_PI * t / rampTime)) : 1.0;
  return ramp * (0.5 * stroke() * std::sin(omega * t) + second.cos2 * std::cos(2.0 * omega * t) +
                 second.sin2 * std::sin(2.0 * omega * t));
}

namespace {

using Complex = std::complex<double>;

// The first J evanescent wavenumbers kappa_j of w^2 = -g kappa tan(kappa d), one in each
// ((j - 1/2) pi, j pi) / d, by bisection of kappa sin(kappa d) + nu cos(kappa d) (no poles).
std::vector<double> evanescentWavenumbers(double nu, double d, int J) {
  std::vector<double> kappa(static_cast<size_t>(J));
  for (int j = 1; j <= J; ++j) {
    double lo = (j - 0.5) * M_PI / d, hi = j * M_PI / d;
    const auto f = [&](double q) { return q * std::sin(q * d) + nu * std::cos(q * d); };
    const bool fLoPositive = f(lo) > 0.0;
    for (int it = 0; it < 100 && hi - lo > 1e-15 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      ((f(mid) > 0.0) == fLoPositive ? lo : hi) = mid;
    }
    kappa[size_t(j - 1)] = 0.5 * (lo + hi);
  }
  return kappa;
}

// X2 (the complex amplitude of e^{2 i w t}) with J evanescent modes, for X1 = -i S/2.
Complex secondOrderAmplitude(const WaveParameters& w, int J) {
  const double g = w.gravity, d = w.depth;
  const double omega = 2.0 * M_PI / w.period, nu = omega * omega / g;
  const double k = wavenumber(w);
  const double k2 = wavenumber(WaveParameters{w.height, 0.5 * w.period, d, g});
  const Complex X1(0.0, -0.5 * w.height / bieselHeightOverStroke(k * d));
  std::vector<Complex> K(size_t(J) + 1);
  K[0] = k;
  const std::vector<double> kappa = evanescentWavenumbers(nu, d, J);
  for (int j = 1; j <= J; ++j) K[size_t(j)] = Complex(0.0, -kappa[size_t(j - 1)]);
  std::vector<Complex> cC(K.size());  // c_j cosh(K_j d)
  Complex paddle = 0.0;
  for (size_t j = 0; j < K.size(); ++j) {
    const Complex Kd = K[j] * d;
    const Complex N = 0.5 * d + std::sinh(2.0 * Kd) / (4.0 * K[j]);
    cC[j] = -omega * X1 * std::sinh(Kd) / (K[j] * K[j] * N) * std::cosh(Kd);
    paddle += -K[j] * K[j] * cC[j] / (k2 * k2 - K[j] * K[j]);
  }
  Complex surface = 0.0;
  const Complex iw(0.0, omega);
  for (size_t j = 0; j < K.size(); ++j) {
    Complex row = 0.0;
    for (size_t l = 0; l < K.size(); ++l) {
      const Complex Kjl = K[j] + K[l];
      const Complex r = iw * (K[j] * K[l] - nu * nu + 0.25 * (K[j] * K[j] + K[l] * K[l] - 2.0 * nu * nu));
      row += Kjl * cC[l] * r / (Kjl * Kjl - k2 * k2);
    }
    surface += cC[j] * row;
  }
  const Complex bracket = 1.5 * nu * X1 * paddle - Complex(0.0, 1.0 / g) * surface;
  return k2 / std::tanh(k2 * d) / (2.0 * iw) * bracket;
}

}  // namespace

SecondOrderMotion secondOrderPistonMotion(const WaveParameters& w) {
  constexpr int kModes = 100;
  const Complex X2 = 2.0 * secondOrderAmplitude(w, 2 * kModes) - secondOrderAmplitude(w, kModes);
  // Re[X2 e^{2 i w t}] = Re X2 cos 2wt - Im X2 sin 2wt.
  return SecondOrderMotion{X2.real(), -X2.imag()};
}

}  // namespace sph
