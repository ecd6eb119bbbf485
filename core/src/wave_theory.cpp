#include "sphflume/wave_theory.hpp"
#include "sphflume/stream_function.hpp"

#include <algorithm>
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

const char* wavemakerTheoryName(WavemakerTheory t) {
  switch (t) {
    case WavemakerTheory::Linear: return "order 1 (Biesel)";
    case WavemakerTheory::SecondOrder: return "order 2 (Biesel and second-order wavemaker theory)";
    case WavemakerTheory::AdHocUnified: return "stream_function (ad-hoc unified generation)";
    case WavemakerTheory::StreamFunction: return "stream_function (ad-hoc unified generation, second harmonic from wavemaker theory)";
  }
  return "?";
}

namespace {

// Zhang & Schaffer's ad-hoc unified paddle signal for the stream-function wave. With
// phi = omega t - k X the paddle's phase, dphi/dt = omega - k U(phi) and dX/dphi = U / (omega -
// k U), U = c eta / (d + eta): integrated over one cycle of phi, the drift (a third-order
// residue: zero mass flux cancels it to second order) is taken out and the cycle's time
// stretched to T, then each harmonic is projected out and scaled to full depth with k_n of the
// linear dispersion relation at n omega: the transfer function of the paddle's frequency, as a
// laboratory applies it to any signal (not the nonlinear wave's bound wavenumber n k).
std::vector<PistonWave::Harmonic> adHocUnifiedHarmonics(const WaveParameters& w) {
  constexpr int kSamples = 4096;
  constexpr int kHarmonics = 6;  // the seventh is below 1e-4 of the stroke for the flume's wave
  const StreamFunctionWave sf = solveStreamFunction(w);
  const double omega = 2.0 * M_PI / w.period, dphi = 2.0 * M_PI / kSamples;
  std::vector<double> t(kSamples + 1, 0.0), X(kSamples + 1, 0.0), rate(kSamples + 1);
  std::vector<double> U(kSamples + 1);
  for (int i = 0; i <= kSamples; ++i) {
    const double eta = sf.eta(i * dphi);  // eta is even in theta: eta(-phi) = eta(phi)
    U[size_t(i)] = sf.celerity * eta / (w.depth + eta);
    rate[size_t(i)] = 1.0 / (omega - sf.k * U[size_t(i)]);  // dt/dphi
  }
  for (size_t i = 1; i <= kSamples; ++i) {
    t[i] = t[i - 1] + 0.5 * dphi * (rate[i - 1] + rate[i]);
    X[i] = X[i - 1] + 0.5 * dphi * (U[i - 1] * rate[i - 1] + U[i] * rate[i]);
  }
  const double cycle = t[kSamples], drift = X[kSamples];
  std::vector<PistonWave::Harmonic> h(kHarmonics);
  for (int n = 1; n <= kHarmonics; ++n) {
    double a = 0.0, b = 0.0;
    for (size_t i = 0; i < kSamples; ++i) {  // periodic integrands: the trapezoidal rule is spectral
      const double x = X[i] - drift * double(i) / kSamples, arg = 2.0 * M_PI * n * t[i] / cycle;
      a += x * std::cos(arg) * rate[i];
      b += x * std::sin(arg) * rate[i];
    }
    const double kd = wavenumber(WaveParameters{w.height, w.period / n, w.depth, w.gravity}) * w.depth;
    const double fullDepth = kd / bieselHeightOverStroke(kd);
    h[size_t(n - 1)] = {fullDepth * 2.0 / cycle * a * dphi, fullDepth * 2.0 / cycle * b * dphi};
  }
  return h;
}

std::vector<PistonWave::Harmonic> pistonHarmonics(const WaveParameters& w, WavemakerTheory theory) {
  const bool streamFunction = theory == WavemakerTheory::AdHocUnified || theory == WavemakerTheory::StreamFunction;
  std::vector<PistonWave::Harmonic> h = streamFunction ? adHocUnifiedHarmonics(w)
                                                       : std::vector<PistonWave::Harmonic>{
                                                             {0.0, 0.5 * w.height / bieselHeightOverStroke(wavenumber(w) * w.depth)}};
  // For StreamFunction the second-order motion is that of Biesel's first harmonic, 0.7 % longer
  // than the ad-hoc one at H/L 0.065: 1.4 % of the 2 omega term.
  if (theory == WavemakerTheory::SecondOrder || theory == WavemakerTheory::StreamFunction) {
    const SecondOrderMotion m = secondOrderPistonMotion(w);
    h.resize(std::max<size_t>(h.size(), 2));
    h[1] = {m.cos2, m.sin2};
  }
  return h;
}

}  // namespace

PistonWave::PistonWave(const WaveParameters& w, double ramp, WavemakerTheory t, double gain, double length)
    : wave(w), rampTime(ramp), duration(length), theory(t), heightGain(gain), harmonics(pistonHarmonics(generated(), t)) {}

WaveParameters PistonWave::generated() const {
  WaveParameters g = wave;
  g.height *= heightGain;
  return g;
}

double PistonWave::stroke() const { return 2.0 * std::hypot(harmonics[0].cos, harmonics[0].sin); }

double PistonWave::reach() const {
  double largest = 0.0;
  for (int i = 0; i < 720; ++i) largest = std::max(largest, std::fabs(steady(wave.period * i / 720.0)));
  return largest;
}

double PistonWave::envelope(double t) const {
  if (t <= 0.0) return 0.0;
  const auto rise = [this](double s) { return s < rampTime ? 0.5 * (1.0 - std::cos(M_PI * s / rampTime)) : 1.0; };
  return t <= duration ? rise(t) : rise(t) * (1.0 - rise(t - duration));
}

double PistonWave::harmonicDisplacement(size_t n, double t) const {
  const double arg = double(n) * 2.0 * M_PI / wave.period * t;
  return harmonics[n - 1].cos * std::cos(arg) + harmonics[n - 1].sin * std::sin(arg);
}

double PistonWave::steady(double t) const {
  double x = 0.0;
  for (size_t n = 1; n <= harmonics.size(); ++n) x += harmonicDisplacement(n, t);
  return x;
}

double PistonWave::displacement(double t) const {
  const double e = envelope(t);
  return e == 0.0 ? 0.0 : e * steady(t);
}

namespace {

using Complex = std::complex<double>;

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

// One root in each ((j - 1/2) pi, j pi) / d, by bisection of kappa sin(kappa d) + nu cos(kappa d) (no poles).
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

SecondOrderMotion secondOrderPistonMotion(const WaveParameters& w) {
  constexpr int kModes = 100;
  const Complex X2 = 2.0 * secondOrderAmplitude(w, 2 * kModes) - secondOrderAmplitude(w, kModes);
  // Re[X2 e^{2 i w t}] = Re X2 cos 2wt - Im X2 sin 2wt.
  return SecondOrderMotion{X2.real(), -X2.imag()};
}

}  // namespace sph
