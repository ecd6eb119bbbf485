#pragma once
// Analysis of water-level (and force) time series: wave heights (zero up-crossing), the
// significant peak of a force (waves at the paddle's period), harmonic amplitudes,
// incident/reflected separation with three gauges (Mansard & Funke 1980), and the second
// harmonic split into its bound and free waves.
#include <limits>
#include <vector>

namespace sph {

struct WaveStatistics {
  double meanLevel = 0.0;   // mean of the samples in the window (m)
  double meanHeight = 0.0;  // mean crest-to-trough height of the whole waves in the window (m); NaN: none
  double maxHeight = 0.0;   // largest of those heights (m); NaN: none
  int waves = 0;            // whole waves (up-crossing to up-crossing) in the window
  int samples = 0;          // finite samples in the window
};

// Samples with t0 <= t <= t1 (all when t1 <= t0) and a finite level are used. A wave runs
// from one up-crossing of the mean level to the next; its height is its highest minus its
// lowest sample.
WaveStatistics waveStatistics(const std::vector<double>& t, const std::vector<double>& level, double t0, double t1);

// One wave of a record, from a zero up-crossing of the window's mean level to the next
// (crossing times interpolated between samples), and its crest-to-trough height.
struct IndividualWave {
  double start, end, height;
};
std::vector<IndividualWave> zeroUpCrossingWaves(const std::vector<double>& t, const std::vector<double>& level, double t0,
                                                double t1, double& meanLevel, int& samples);

// The statistical peak of a force driven by a regular wave of the given period, which
// converges where its single largest sample does not: the mean crest of the highest third
// (floor(waves / 3)) of its waves, the crest's analogue of H_1/3. The waves are the record's
// component at the paddle frequency, not its own zero up-crossings, which every fast pressure
// oscillation adds to: each whole period between consecutive up-crossings of the fitted
// mean + a1 cos(w t - phi) (harmonicAmplitude's fit) within the window's samples is one wave,
// its crest the largest sample in it, so impulsive peaks count. Periods that the window cuts
// are left out; a record without a first harmonic (a constant) has no waves. Samples as
// waveStatistics.
struct SignificantPeak {
  double value = std::numeric_limits<double>::quiet_NaN();  // NaN: fewer than three whole waves in the window
  int waves = 0;  // whole periods in the window, the highest third of whose crests value averages
};
SignificantPeak significantPeak(const std::vector<double>& t, const std::vector<double>& level, double period, double t0,
                                double t1);

// Least squares of ln y = a + slope x (every y > 0): the slope and its standard error. An
// exponential decay's rate, in time (heightDecay) or along a flume.
struct LogLinearFit {
  double slope = 0.0, slopeError = 0.0;
};
LogLinearFit logLinearFit(const std::vector<double>& x, const std::vector<double>& y);

// How fast the waves of a record lose height: H(t) ~ exp(-rate t), fitted to ln H of each
// whole wave at its mid-time (a standing wave's decay, or a gauge's record of a train that dies
// out). rateError is the fit's standard error; lossPerPeriod = 1 - exp(-rate * period).
struct HeightDecay {
  double rate = 0.0, rateError = 0.0;  // 1/s
  double period = 0.0;                 // mean duration of the waves (s)
  double lossPerPeriod = 0.0;
  double firstHeight = 0.0, lastHeight = 0.0;
  int waves = 0;
};
HeightDecay heightDecay(const std::vector<double>& t, const std::vector<double>& level, double t0, double t1);

// Amplitude of the component at frequency n/period (n = 1, 2, ...) by a least-squares fit
// of mean + cos + sin at the first and second harmonics over [t0, t1].
double harmonicAmplitude(const std::vector<double>& t, const std::vector<double>& level, double period, int n, double t0,
                         double t1);

struct ReflectionAnalysis {
  double incidentAmplitude, reflectedAmplitude, coefficient;  // at the fundamental frequency
};

// Mansard & Funke least squares: three gauges at x[0..2] (m, increasing towards the
// absorber), wavenumber k, their level series sampled at the same times t, window [t0, t1].
ReflectionAnalysis separateIncidentReflected(const std::vector<double>& t, const std::vector<std::vector<double>>& levels,
                                             const std::vector<double>& x, double k, double period, double t0, double t1);

struct SecondHarmonicAnalysis {
  double boundAmplitude;  // locked to the first harmonic: wavenumber 2k (Stokes' cos 2 theta term)
  double freeAmplitude;   // shed by the wavemaker: wavenumber kFree of frequency 2 w (dispersion)
};

// The second harmonic at N >= 3 gauges x (m) split into the bound and the free wave, both
// travelling towards +x, by least squares. The gauges must span a good part of the beat
// length 2 pi / |2k - kFree| over which the two drift in and out of phase.
SecondHarmonicAnalysis separateBoundFree(const std::vector<double>& t, const std::vector<std::vector<double>>& levels,
                                         const std::vector<double>& x, double k, double kFree, double period, double t0,
                                         double t1);

}  // namespace sph
