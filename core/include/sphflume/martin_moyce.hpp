#pragma once
// The dam-break front against Martin & Moyce (1952), VALIDATION §2: the experiment's table
// and a run's front at its times.
#include <vector>

#include "simulation.hpp"

namespace sph {

struct FrontPoint {
  double T;            // non-dimensional time t sqrt(2g/a) of the experiment
  double zExperiment;  // front x / a measured
  double zSimulated;   // the run's front (sph::surgeFront) / a
};

// Advances sim, a dam break of a column a wide and 2a high against x = 0, to each of the
// table's times and takes the front there. The experiment's gate took a finite time to lift:
// experiment time T is compared with simulated time T - 0.175 (VALIDATION §2's usual shift).
std::vector<FrontPoint> martinMoyceComparison(Simulation& sim, double a);

// Mean of |Z_sim - Z_exp| / Z_exp over the points.
double meanRelativeFrontError(const std::vector<FrontPoint>& points);

}  // namespace sph
