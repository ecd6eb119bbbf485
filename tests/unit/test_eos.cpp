// Tait equation of state: B = c0^2 rho0 / 7, round trip, sound speed.
#include <gtest/gtest.h>

#include <random>

#include "sphflume/physics.hpp"

namespace {

using namespace sph;

TEST(EquationOfState, ZeroPressureAtReferenceDensity) { EXPECT_FLOAT_EQ(pressureFromDensity(1000.f, 1000.f, 1e5f), 0.f); }

TEST(EquationOfState, RoundTripPressureDensityPressure) {
  const double rho0 = 1000.0, c0 = 30.0, B = c0 * c0 * rho0 / 7.0;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pressure(-0.5 * B, 3.0 * B);
  for (int k = 0; k < 1000; ++k) {
    const double p = pressure(rng);
    const double rho = densityFromPressure(p, rho0, B);
    // float32 density carries ~6e-8 relative error, amplified 7x by the exponent.
    EXPECT_NEAR(pressureFromDensity(float(rho), float(rho0), float(B)), p, 1e-6 * 7 * (B + std::fabs(p)));
  }
}

TEST(EquationOfState, SoundSpeedIsC0AtReferenceDensity) {
  // dP/drho at rho0 = 7 B / rho0 = c0^2: the stiffness is B = c0^2 rho0 / 7 (not c0 rho0 / 7).
  const float rho0 = 1000.f, c0 = 25.f, B = c0 * c0 * rho0 / 7.f, e = 0.5f;
  const float slope = (pressureFromDensity(rho0 + e, rho0, B) - pressureFromDensity(rho0 - e, rho0, B)) / (2 * e);
  EXPECT_NEAR(slope, c0 * c0, 1e-3 * c0 * c0);
}

}  // namespace
