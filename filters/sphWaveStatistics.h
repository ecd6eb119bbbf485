// Wave heights from a level time series by the zero up-crossing method. Private to the filters.
#ifndef sphWaveStatistics_h
#define sphWaveStatistics_h

#include <vector>

namespace sphvtk
{

struct WaveStatistics
{
  double meanLevel;   // mean of the samples in the window (m)
  double meanHeight;  // mean crest-to-trough height of the whole waves in the window (m); NaN: none
  double maxHeight;   // largest of those heights (m); NaN: none
  int waves;          // whole waves (up-crossing to up-crossing) in the window
  int samples;        // finite samples in the window
};

// The samples with t0 <= t <= t1 (all when t1 <= t0) and finite level are used. A wave runs
// from one up-crossing of the mean level to the next; its height is its highest minus its
// lowest sample.
WaveStatistics ComputeWaveStatistics(const std::vector<double>& t, const std::vector<double>& level, double t0, double t1);

} // namespace sphvtk

#endif
