#pragma once
#include <cstddef>
#include <limits>
#include <vector>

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
// The first J evanescent wavenumbers kappa_j of omega^2 = -g kappa tan(kappa d), nu = omega^2 / g:
// the near field of a wavemaker, decaying as exp(-kappa_j x).
std::vector<double> evanescentWavenumbers(double nu, double d, int J);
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

// How the piston's motion is made from the target wave.
enum class WavemakerTheory {
  Linear,        // Biesel: X = (S/2) sin(omega t)
  SecondOrder,   // Biesel plus the second-order motion above
  // Zhang & Schaffer's (2007) ad-hoc unified generation from the stream-function wave (Eldrup &
  // Andersen 2019: the one method that made steep regular waves acceptably): the paddle moves
  // with the wave's depth-averaged velocity at its face, dX/dt = c eta / (d + eta) (exact for a
  // wave with no mean mass flux), and each harmonic n omega of that shallow-water signal is
  // scaled by k_n d / F(k_n d), Biesel's full-depth transfer over its shallow-water limit.
  AdHocUnified,
  // The same, with its 2 omega term replaced by the second-order motion above: at intermediate
  // depth the ad-hoc term misses the evanescent near field (at the flume's kd 1.63 it has no
  // cos 2wt part where the full theory has 0.011 m), so it sheds a free second harmonic.
  StreamFunction,
};
const char* wavemakerTheoryName(WavemakerTheory t);

// Piston displacement X(t) for a regular wave: a sum of harmonics of omega from the theory,
// times an envelope: a cosine ramp up over rampTime and, for a train of finite duration, the
// same ramp down from duration on (the paddle then stands still at X = 0). heightGain is a laboratory's calibration: the motion is the
// theory's for the height H x heightGain, so that the flume delivers H where the theory falls
// short (states/calibrate_wavemaker.py measures it); wave keeps the target H.
struct PistonWave {
  struct Harmonic {
    double cos = 0.0, sin = 0.0;  // m, the amplitudes of cos(n w t) and sin(n w t) in X(t)
  };
  PistonWave(const WaveParameters& w, double ramp, WavemakerTheory theory, double heightGain = 1.0,
             double duration = std::numeric_limits<double>::infinity());
  WaveParameters wave;
  double rampTime;
  double duration;  // s from the start to the beginning of the ramp down; infinite: no end
  WavemakerTheory theory;
  double heightGain;
  std::vector<Harmonic> harmonics;  // [n - 1]: the n omega terms, computed once

  WaveParameters generated() const;  // the wave the theory is asked for: H x heightGain

  double stroke() const;  // S = 2 |first harmonic| (Biesel's H / F(kd) for the Biesel theories), m
  double reach() const;   // the largest |X(t)| once ramped in, m
  double envelope(double t) const;  // 0 .. 1, the ramps
  double displacement(double t) const;  // envelope(t) x steady(t)
  double steady(double t) const;        // X(t) once ramped in: the sum of the harmonics, no envelope
  // X(t) of the n-th harmonic alone (n from 1), without the envelope.
  double harmonicDisplacement(size_t n, double t) const;
};

}  // namespace sph
