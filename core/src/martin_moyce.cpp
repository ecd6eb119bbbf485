#include "sphflume/martin_moyce.hpp"

#include <cmath>
#include <iterator>

#include "sphflume/gauges.hpp"

namespace sph {

std::vector<FrontPoint> martinMoyceComparison(Simulation& sim, double a) {
  const double T[] = {0.41, 0.84, 1.19, 1.43, 1.63, 1.82, 1.97, 2.20, 2.32, 2.50, 2.64, 2.82, 2.96};
  const double Z[] = {1.11, 1.23, 1.44, 1.67, 1.89, 2.11, 2.33, 2.56, 2.78, 3.00, 3.22, 3.44, 3.67};
  const double shift = 0.175, g = sim.scene().physics.gravity;
  std::vector<FrontPoint> points;
  for (size_t k = 0; k < std::size(T); ++k) {
    sim.advanceTo((T[k] - shift) * std::sqrt(a / (2 * g)));
    points.push_back({T[k], Z[k], surgeFront(sim.particles(), sim.constants().h) / a});
  }
  return points;
}

double meanRelativeFrontError(const std::vector<FrontPoint>& points) {
  double sum = 0.0;
  for (const FrontPoint& p : points) sum += std::fabs(p.zSimulated - p.zExperiment) / p.zExperiment;
  return sum / double(points.size());
}

}  // namespace sph
