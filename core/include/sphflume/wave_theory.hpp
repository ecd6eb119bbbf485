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

// The piston's second-order motion for a regular wave: the 2 omega terms of X(t) that cancel
// the free second harmonic a first-order piston sheds beside Stokes' bound one. Full
// second-order wavemaker theory for a piston (the problem Schaffer 1996 solves): the paddle
// condition and the free-surface condition Taylor-expanded to second order, the first-order
// field with its evanescent modes, and the amplitude of the free 2 omega wave (k2: (2 omega)^2
// = g k2 tanh k2 d), found by projecting the paddle condition on cosh k2 (z + d), set to zero.
// With phi1 = Re[psi e^{i w t}], psi = sum_j c_j cosh K_j (z + d) e^{-i K_j x} (K_0 = k, K_j =
// -i kappa_j with w^2 = -g kappa_j tan kappa_j d), c_j = -w X1 sinh K_j d / (K_j^2 N_j),
// N_j = d/2 + sinh(2 K_j d) / (4 K_j), and X(t) = Re[X1 e^{i w t} + X2 e^{2 i w t}]:
//   X2 = k2 coth(k2 d) / (2 i w) [ (3 nu / 2) X1 sum_j (-K_j^2) c_j C_j / (k2^2 - K_j^2)
//        - (i / g) sum_j sum_l K_jl c_j c_l C_j C_l r_jl / (K_jl^2 - k2^2) ],
// nu = w^2 / g, C_j = cosh K_j d, K_jl = K_j + K_l, r_jl = i w [K_j K_l - nu^2 + (K_j^2 + K_l^2
// - 2 nu^2) / 4]. The first sum is the paddle's own displacement (X1 psi_xx), the double sum the
// free surface's quadratic forcing. The evanescent sums converge as 1/J (the piston's corner),
// so J = 100 and 200 are extrapolated (Richardson; within 1e-5 of J = 800 and 1600, and cheap
// enough for every scene read). For kd -> 0 this is Madsen's (1971)
// long-wave term (test WaveTheory.SecondOrderPistonIsMadsenForLongWaves); at the flume's
// kd = 1.63 the evanescent modes dominate and Madsen's term has the wrong sign.
struct SecondOrderMotion {
  double cos2 = 0.0, sin2 = 0.0;  // m, the amplitudes of cos(2 w t) and sin(2 w t) in X(t)
};
SecondOrderMotion secondOrderPistonMotion(const WaveParameters& w);

// Piston displacement X(t) for a regular wave: (S/2) sin(omega t), plus for order 2 the
// second-order motion above, times a cosine ramp over rampTime.
struct PistonWave {
  PistonWave(const WaveParameters& w, double ramp, int order);
  WaveParameters wave;
  double rampTime;
  int order;
  SecondOrderMotion second;  // zero for order 1

  double stroke() const { return stroke_; }  // S, m
  double secondOrderReach() const;  // the largest |2 omega part of X|, m (0 for order 1)
  double displacement(double t) const;

 private:
  double stroke_;  // from the dispersion relation, solved once: displacement() runs every step
};

}  // namespace sph
