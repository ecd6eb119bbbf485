#pragma once
// Modified dynamic boundary conditions (mDBC, English et al. 2021): a boundary particle takes
// its density from the water at its ghost node, its mirror image across the wall's wetted
// surface, instead of integrating the continuity equation. The dynamic boundary's particles
// only feel the water within their own support, so their density lags and rings; mirroring
// gives the wall the pressure the water has next to it, extrapolated along the density
// gradient, and a smoother, better-balanced wall force.
#include "hostdevice.hpp"
#include "physics.hpp"
#include "vec.hpp"

namespace sph {

// The first-order corrected interpolation of density at the ghost node g (Liu & Liu 2006):
// rho_j = rho_g + (r_j - r_g) . grad rho, tested with W and h grad W over the fluid within 2h,
// gives A (rho_g, h grad rho) = b. Entries are made dimensionless with h, so det(A) is about 1
// with a full support and about 0.5 with half of one.
struct GhostSums {
  float a[3][3] = {{0.f, 0.f, 0.f}, {0.f, 0.f, 0.f}, {0.f, 0.f, 0.f}};
  float b[3] = {0.f, 0.f, 0.f};
};

// Fluid neighbour j of the ghost node: rgj = r_g - r_j, W and F = W'/r at |rgj|.
SPH_HD void addGhostPair(const PhysicsParams<2>& p, const Vec<2>& rgj, float W, float F, float rhoJ, GhostSums& s) {
  const float v = p.mass / rhoJ;
  const float invH = 1.f / p.h;
  const float column[3] = {1.f, -rgj[0] * invH, -rgj[1] * invH};  // 1, (r_j - r_g) / h
  const float test[3] = {W, F * rgj[0] * p.h, F * rgj[1] * p.h};  // W, h grad_g W
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) s.a[r][c] += v * test[r] * column[c];
    s.b[r] += p.mass * test[r];
  }
}

// Below this kernel sum the ghost node is in air (fewer than a tenth of a support of water):
// the wall there is dry and unloaded (rho0).
constexpr float kMinGhostShepard = 0.1f;

SPH_HD bool ghostIsWet(const GhostSums& s) { return s.a[0][0] > kMinGhostShepard; }

// A wall particle without a ghost node (offset zero) stays a dynamic boundary particle: its
// density is its integrated continuity rate alone. generateParticles gives that to moving
// solids (pistons), whose wave is kinematic anyway; every fixed wall has a ghost node.
SPH_HD bool hasGhost(const Vec<2>& toGhost) { return toGhost[0] != 0.f || toGhost[1] != 0.f; }

// Below this det(A) the neighbourhood is too one-sided for the gradient (a thin film, spray):
// the Shepard mean with the hydrostatic gradient takes over.
constexpr float kMinGhostDeterminant = 0.01f;

SPH_HD float determinant3(const float a[3][3]) {
  return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
         a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}

// The boundary particle's density from its ghost node's sums; toGhost = r_g - r_b. Never
// below rho0, as on the dynamic boundary (a wall must not suck water into itself).
SPH_HD float ghostBoundaryDensity(const PhysicsParams<2>& p, const GhostSums& s, const Vec<2>& toGhost) {
  if (!ghostIsWet(s)) return p.rho0;
  const float det = determinant3(s.a);
  float rho;
  if (det > kMinGhostDeterminant) {
    // Cramer's rule for (rho_g, h d rho/dx, h d rho/dz).
    float m[3][3];
    float x[3];
    for (int k = 0; k < 3; ++k) {
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m[r][c] = c == k ? s.b[r] : s.a[r][c];
      x[k] = determinant3(m) / det;
    }
    rho = x[0] - (toGhost[0] * x[1] + toGhost[1] * x[2]) / p.h;
  } else {
    // hydroDensityGradient is minus the hydrostatic gradient: the wall below the ghost is denser.
    rho = s.b[0] / s.a[0][0] + dot(toGhost, p.hydroDensityGradient);
  }
  return clampBoundaryDensity(rho, p.rho0);
}

// Contact: the ghost node samples water a few dp out, which has not felt a jet aimed at the
// wall, and a wall at rho0 does not push back on water at rho0 or in tension, so with the ghost
// alone jets at 3 m/s coasted through 4-dp plates and into the bed (dam_break_plates at dp
// 0.005, stopped at 0.41 s). So each fluid particle closer to a wall particle than
// kContactRadius dp adds kContactStiffness m (W(r) - W(kContactRadius dp)) to the wall's density:
// nothing while the water keeps its spacing, a steep rise as it closes in. The radius sits under
// dp because water at rest is compressed by up to g d / c0^2 = 1 % at the bed (c0 = 10 sqrt(g d)),
// which brings its first row a little closer than dp: with the radius at dp the resting bed and
// walls were always in contact, and the standing wave lost 2.7-2.8 % per period (stiffness 4 or
// 8; ghost alone 1.9 %). At 0.9 dp (1.8 %) the term acts too late for a jet through a plate's
// slots: stiffness 4 let one particle through a plate in the CTest, and with 8 breakwater_B at
// dp 0.033 put one 1 dp into a plate at t = 20.05 s (stiffness 16 stopped it, but its wall density
// passed 1500 kg/m^3). At 0.95 dp, stiffness 8, that run resumed from its checkpoint at 20 s
// holds past the moment (to 20.08 s), the CTest's plates hold and the standing wave loses 2.2 %
// (NOTES_WAVES 2026-12-21). It depends on positions only, so it stores no energy from one step
// to the next: keeping the larger of the ghost's density and a dynamic boundary's integrated
// one instead held the plates too, but its ratchet raised the standing wave's loss to 4.6 % per
// period, and a relaxed version (a damper) to 8 % (tests/bench/NOTES_WAVES.md, 2026-12-20 (3)
// and (4)).
constexpr float kContactStiffness = 8.f;
constexpr float kContactRadius = 0.95f;  // in dp: 5 % under it, several times the resting compression

SPH_HD float contactRadius2(const PhysicsParams<2>& p) {  // mass = rho0 dp^2
  return kContactRadius * kContactRadius * p.mass / p.rho0;
}

// Fluid neighbour j at W(r_bj), r_bj < kContactRadius dp; wAtContact = W(kContactRadius dp).
SPH_HD float contactDensity(const PhysicsParams<2>& p, float W, float wAtContact) {
  return kContactStiffness * p.mass * (W - wAtContact);
}

}  // namespace sph
