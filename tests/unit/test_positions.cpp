// Positions far from the origin (physics.hpp, addCompensated): a float at x = 84 m has a spacing
// of 7.6e-6 m, and a slow particle's move in one step is smaller than half of it. The plain sum
// loses every such move; the compensated one keeps the position within one spacing of the exact
// sum of the moves.
#include <gtest/gtest.h>

#include <cmath>

#include "sphflume/physics.hpp"

namespace {

using namespace sph;

// 1 mm/s for 10 000 steps of 1e-4 s: 1 mm in moves of 1e-7 m, each under a 76th of the spacing.
constexpr float kStart = 84.0f, kMove = 1e-7f;
constexpr int kSteps = 10000;
const double kExact = double(kStart) + double(kMove) * kSteps;
const double kSpacing = std::nextafter(kStart, 100.0f) - kStart;

TEST(CompensatedPositions, APlainFloatSumLosesEveryMoveFarFromTheOrigin) {
  float x = kStart;
  for (int k = 0; k < kSteps; ++k) x += kMove;
  EXPECT_EQ(x, kStart);  // the failure the compensation exists for: 1 mm lost
}

TEST(CompensatedPositions, TheCompensatedSumStaysWithinOneSpacingOfTheExactOne) {
  Vec<2> r{{kStart, 2.0f}}, low = zeroVec<2>();
  const Vec<2> move{{kMove, -kMove}};
  for (int k = 0; k < kSteps; ++k) addCompensated(r, low, move);
  EXPECT_LE(std::fabs(double(r[0]) - kExact), kSpacing);  // within one spacing: the rounding of the sum
  EXPECT_NEAR(double(r[0]) + double(low[0]), kExact, 1e-9);      // and the residual holds the rest
  EXPECT_NEAR(double(r[1]), 2.0 - double(kMove) * kSteps, 1e-6);  // near the origin as well
}

TEST(CompensatedPositions, TheCorrectorMovesASlowParticleFarFromTheOrigin) {
  Vec<2> r{{kStart, 1.0f}}, low = zeroVec<2>(), v = zeroVec<2>();
  const Vec<2> vStar{{1e-3f, 0.f}}, aStar = zeroVec<2>();
  float rho = 1000.f;
  for (int k = 0; k < kSteps; ++k) correctFluid(1e-4f, r, low, v, rho, vStar, aStar, 0.f);
  EXPECT_LE(std::fabs(double(r[0]) - kExact), kSpacing);
}

}  // namespace
