#pragma once
// Active absorption at a piston wavemaker (Schaffer & Klopman 2000, linear, tuned to the wave's
// frequency): the paddle measures the level just in front of its face and adds a velocity that
// swallows the wave arriving from the flume, so that what a structure reflects leaves the flume
// as it would leave a river instead of coming back.
//
// With the paddle at x = 0 and the water at x > 0, a wave eta_R arriving at a fixed paddle
// leaves again whole; the paddle cancels that by making -eta_R itself, i.e. by moving with
// u_c = -(omega / F(kd)) eta_R (a piston's wave is (F / omega) times its velocity, F Biesel's
// H/S). The gauge sees eta_R and its re-reflection, 2 eta_R cos(k x_g), on top of what the
// paddle's own motion makes there: the target wave with the nominal motion's evanescent near
// field, and the correction's own wave with its near field. Both are subtracted, so the loop
// has no gain of its own at the sampling rate; only the theory's mismatch is fed back.
// The controller answers the arriving wave's component at omega alone: its fit by a constant
// and cos and sin omega t over the last period (unit gain and no phase shift at omega, nothing
// of the mean, and nearly nothing of the harmonics). What it leaves out is what a
// linear controller tuned to omega gets wrong: the level's set-up and a gauge's bias beside the
// moving face (which would drive the paddle away at the gain's full DC value), the steep wave's
// bound harmonics that linear transfer does not predict, and short waves, for which the gain
// omega / F and the own wave's transfer are both wrong (broadband, the loop fed them back until
// they grew: flume_empty at dp 0.05 after 44 s, NOTES_WAVES 2026-12-25 (2)).
#include <limits>
#include <vector>

#include "wave_theory.hpp"

namespace sph {

// The level that a piston motion at angular frequency omega makes at a distance x in front of
// the paddle: eta = inPhase X(t) + (withVelocity / omega) dX/dt. The progressive wave gives
// F sin kx and F cos kx, the evanescent modes (real: in phase with the displacement) add to
// inPhase and die out as exp(-kappa_j x). x = 0 is the face itself.
struct PaddleTransfer {
  double inPhase = 0.0, withVelocity = 0.0;
};
PaddleTransfer paddleLevelTransfer(double omega, double depth, double gravity, double x);

// What the controller carries from one sample to the next: a checkpoint keeps it, so that a
// resumed run moves the paddle exactly as the uninterrupted one.
struct AbsorberState {
  double stillLevel = std::numeric_limits<double>::quiet_NaN();  // the gauge's level at the first sample (water at rest)
  double correction = 0.0;  // X_c at lastSample, m
  double velocity = 0.0;    // dX_c/dt until the next sample, m/s
  double lastSample = 0.0;  // s
  std::vector<double> recent;  // the arriving signal over the last period, oldest first (m), the last at lastSample
};

// The scene's absorbing piston reads the level 2h in front of its face: the nearest line whose
// kernel sum holds water only, where the wave lags the face by just k 2h (2 degrees in the
// seed's flume). Its drift control acts over ten periods: slower than any wave, faster than
// the mean level's creep. (Simulation sets the piston up with these; `sphflume check` says so.)
inline double absorberGaugeOffset(double h) { return 2.0 * h; }
inline double absorberLeakTime(double period) { return 10.0 * period; }

class PistonAbsorber {
 public:
  // faceAtRest: x of the paddle's wet face at rest; gaugeOffset: how far in front of the face
  // the level is read (it moves with the face); leakTime: the drift control's time constant.
  // sampleInterval: the time between two measure() calls.
  PistonAbsorber(const PistonWave& wave, double faceAtRest, double gaugeOffset, double leakTime, double sampleInterval);

  // Where the level is read at time t: the face as it stands then, plus the offset.
  double gaugeX(double t) const { return faceAtRest_ + wave_.displacement(t) + correction(t) + offset_; }
  // The correction's displacement X_c(t) and velocity between two samples (linear in t).
  double correction(double t) const { return state_.correction + state_.velocity * (t - state_.lastSample); }
  double velocity() const { return state_.velocity; }
  // The level the paddle's own nominal motion makes at the gauge (from still water), m.
  double targetLevel(double t) const;
  // A sample of the gauge's level (m, as GaugeIndex reads it; NaN where it found no water):
  // the first one sets the still level, every later one the velocity until the next.
  void measure(double t, double level);

  const AbsorberState& state() const { return state_; }
  void restore(const AbsorberState& s) { state_ = s; }

 private:
  double targetWave(double phase) const;  // the target wave's level at phase omega t - k x
  double componentAtOmega(double t) const;  // of the arriving signal over the last period, at t

  PistonWave wave_;
  double faceAtRest_, offset_, leakTime_;
  double omega_, k_, gain_;             // gain_: omega / (F 2 cos k x_g)
  size_t periodSamples_;                // samples in one period
  double sampleInterval_;
  std::vector<double> evanescent_;      // per paddle harmonic: its near field at the gauge (inPhase minus the progressive part)
  PaddleTransfer correctionTransfer_;   // the correction's own level at the gauge, at omega
  std::vector<double> targetHarmonics_;  // the target wave's level: cosine amplitudes of its harmonics, crest at phase 0
  AbsorberState state_;
};

}  // namespace sph
