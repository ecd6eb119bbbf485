#include "sphWaveStatistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sphvtk
{

WaveStatistics ComputeWaveStatistics(const std::vector<double>& t, const std::vector<double>& level, double t0, double t1)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  WaveStatistics s{ nan, nan, nan, 0, 0 };
  std::vector<double> eta;
  for (size_t i = 0; i < t.size() && i < level.size(); ++i)
  {
    if ((t1 > t0 && (t[i] < t0 || t[i] > t1)) || !std::isfinite(level[i]))
    {
      continue;
    }
    eta.push_back(level[i]);
  }
  s.samples = int(eta.size());
  if (eta.empty())
  {
    return s;
  }
  double sum = 0.0;
  for (double e : eta)
  {
    sum += e;
  }
  s.meanLevel = sum / double(eta.size());
  std::vector<size_t> up;
  for (size_t i = 1; i < eta.size(); ++i)
  {
    if (eta[i - 1] < s.meanLevel && eta[i] >= s.meanLevel)
    {
      up.push_back(i);
    }
  }
  double total = 0.0, most = 0.0;
  for (size_t w = 1; w < up.size(); ++w)
  {
    const auto first = eta.begin() + long(up[w - 1]), last = eta.begin() + long(up[w]);
    const auto mm = std::minmax_element(first, last);
    const double H = *mm.second - *mm.first;
    total += H;
    most = std::max(most, H);
    ++s.waves;
  }
  if (s.waves > 0)
  {
    s.meanHeight = total / s.waves;
    s.maxHeight = most;
  }
  return s;
}

} // namespace sphvtk
