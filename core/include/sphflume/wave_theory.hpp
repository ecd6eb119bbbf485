#pragma once
// Linear and second-order wave theory for the piston wavemaker (VALIDATION §3).
namespace sph {

struct WaveParameters {
  double height, period, depth, gravity = 9.81;
};

// Wavenumber k from the dispersion relation omega^2 = g k tanh(k d) (Newton, double).
double wavenumber(const WaveParameters& w);
double wavelength(const WaveParameters& w);
// Biesel's transfer function H/S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd) for a piston.
double bieselHeightOverStroke(double kd);
// Amplitude of the second-order Stokes harmonic (the cos 2 theta term of eta), m.
double stokesSecondHarmonic(const WaveParameters& w);
// Miche's breaking limit H/L <= 0.142 tanh kd, and McCowan's H/d <= 0.78.
double micheLimitHeight(const WaveParameters& w);
double mccowanLimitHeight(const WaveParameters& w);

// Piston displacement X(t) for a regular wave: (S/2) sin(omega t) times a cosine ramp over
// rampTime, plus, for order 2, Madsen's (1971) sin(2 omega t) term meant to cancel the free
// second harmonic: [H^2 / (32 d)] (3 cosh kd / sinh^3 kd - 2 / m1), m1 = H/S (Biesel).
// Madsen derived it for long waves. In the flume scenes' wave (kd = 1.63) it made the free
// second harmonic a third larger instead of cancelling it (0.052 against 0.039 m at dp 0.1,
// tests/bench/NOTES_WAVES.md 2026-12-20 (2)), so those scenes use order 1, and a scene asking
// for order 2 above kd = 1 (tanh kd 0.76: no longer a long wave) gets a warning.
constexpr double kMadsenMaxKd = 1.0;
struct PistonWave {
  WaveParameters wave;
  double rampTime = 0.0;
  int order = 1;

  double stroke() const;               // S, m
  double secondOrderAmplitude() const;  // of the sin(2 omega t) term, m (0 for order 1)
  double displacement(double t) const;
};

}  // namespace sph
