// Fluid-wall pairs (physics.hpp, addPair and wallPairPressureTerm): a wall pushes on compressed
// water as a fluid neighbour at the same density would, and does not pull on water in tension.
#include <gtest/gtest.h>

#include "pair_test_params.hpp"
#include "sphflume/physics.hpp"

namespace {

using namespace sph;

// Fluid particle i at rest beside neighbour j at rho0 (P = 0), wall or water.
template <ViscosityModel V>
Vec<2> accelerationBeside(bool fluidJ, float rhoI) {
  const PhysicsParams<2> p = test::pairTestParams();
  const Vec<2> rij{{0.f, 0.9f * test::kPairDp}};  // i above j
  const float F = -3.0e4f;                         // grad_i W = F r_ij, F < 0
  Rates<2> out = zeroRates<2>();
  addPair<2, DensityDiffusion::Off, V, GradientCorrection::Off>(
      p, true, fluidJ, rij, dot(rij, rij), F, zeroVec<2>(), rhoI, p.rho0, pressureTerm(rhoI, p.rho0, p.B),
      pressureTerm(p.rho0, p.rho0, p.B), zeroVec<2>(), zeroVec<2>(), KernelCorrection{}, KernelCorrection{}, out);
  return out.acc;
}

template <ViscosityModel V>
void expectNoPullButThePush() {
  // Tension (rho 950): the water neighbour pulls i down towards it, the wall does not.
  EXPECT_LT(accelerationBeside<V>(true, 950.f)[1], 0.f);
  EXPECT_EQ(accelerationBeside<V>(false, 950.f)[1], 0.f);
  EXPECT_EQ(accelerationBeside<V>(false, 950.f)[0], 0.f);
  // Compression (rho 1010): the wall pushes i up exactly as the water would.
  const float push = accelerationBeside<V>(true, 1010.f)[1];
  EXPECT_GT(push, 0.f);
  EXPECT_EQ(accelerationBeside<V>(false, 1010.f)[1], push);
}

TEST(WallPairs, ArtificialViscosityScheme) { expectNoPullButThePush<ViscosityModel::Artificial>(); }
TEST(WallPairs, LaminarViscosityScheme) { expectNoPullButThePush<ViscosityModel::Laminar>(); }
TEST(WallPairs, RiemannScheme) { expectNoPullButThePush<ViscosityModel::Riemann>(); }

}  // namespace
