#pragma once
// The weakly compressible SPH equations (MISSION.md, seed typos corrected), each written
// once for both backends. Pair terms use r_ij = r_i - r_j and grad_i W_ij = F(r) r_ij.
#include <cmath>

#include "hostdevice.hpp"
#include "vec.hpp"

namespace sph {

constexpr int kParticleFluid = 0;
constexpr int kParticleFixed = 1;
constexpr int kParticleMoving = 2;

// How momentum diffuses between particles. Artificial: Monaghan's Pi_ij between every pair
// (alpha), the seed's scheme. Laminar: a physical kinematic viscosity nu between fluid
// particles (Lo & Shao 2002, as DualSPHysics' laminar term), walls free-slip: a wave's real bed
// layer is millimetres thick, far below any dp a flume can afford. Riemann: the pair pressure
// from a linearised Riemann problem with a low-dissipation limiter (Zhang, Hu & Adams 2017),
// which dissipates only where particles approach, plus the laminar nu; no artificial viscosity.
enum class ViscosityModel { Artificial, Laminar, Riemann };

// Dynamic: the seed's boundary (continuity integrated on the wall particles). Modified: mDBC
// (mdbc.hpp), wall densities from ghost nodes in the water.
enum class BoundaryModel { Dynamic, Modified };

// Constants of one run, precomputed so the inner loops only multiply.
template <int D>
struct PhysicsParams {
  float rho0;
  float B;           // Tait stiffness c0^2 rho0 / gamma
  float c0;
  float h;
  float eta2;        // 0.01 h^2, keeps mu_ij finite
  float mass;        // rho0 dp^D, the same for every particle
  float alpha;       // artificial viscosity coefficient; used only by ViscosityModel::Artificial
  float nu4;         // 4 nu (kinematic viscosity, m^2/s); used only by ViscosityModel::Laminar
  float deltaHC0x2;  // 2 delta h c0 (delta-SPH prefactor); used only when delta-SPH is on
  float shiftAH;     // A h, the shifting coefficient times h; used only when shifting is on
  float shiftSurfaceDivergence;  // div r below which a particle is at the free surface (shifting)
  Vec<D> gravity;
  Vec<D> hydroDensityGradient;  // -rho0 g / c0^2: linearised hydrostatic density change per metre
};

constexpr float kGamma = 7.f;

// Tait equation of state P = B [(rho/rho0)^7 - 1].
SPH_HD float pressureFromDensity(float rho, float rho0, float B) {
  const float x = rho / rho0;
  const float x2 = x * x;
  const float x4 = x2 * x2;
  return B * (x4 * x2 * x - 1.f);
}

// Its inverse, used to start from the hydrostatic profile (host only, double precision).
inline double densityFromPressure(double p, double rho0, double B) {
  return rho0 * std::pow(1.0 + p / B, 1.0 / double(kGamma));
}

// Per-particle quantity the momentum sum needs for every neighbour: P / rho^2.
SPH_HD float pressureTerm(float rho, const float rho0, const float B) {
  return pressureFromDensity(rho, rho0, B) / (rho * rho);
}

// What one particle gathers from its neighbours in one force evaluation.
template <int D>
struct Rates {
  Vec<D> acc;
  float drho;
  float maxViscTerm;  // max_j |v_ij . r_ij / (r_ij^2 + eta^2)|, for the viscous time-step limit
};

template <int D>
SPH_HD Rates<D> zeroRates() {
  return {zeroVec<D>(), 0.f, 0.f};
}

// Monaghan artificial viscosity Pi_ij (zero for separating particles).
template <int D>
SPH_HD float artificialViscosity(const PhysicsParams<D>& p, float vr, float r2, float rhoMean) {
  if (vr >= 0.f) return 0.f;
  const float mu = p.h * vr / (r2 + p.eta2);
  return -p.alpha * p.c0 * mu / rhoMean;
}

// Laminar viscous acceleration of fluid particle i from fluid neighbour j (Lo & Shao 2002):
// sum_j m_j 4 nu (r_ij . grad_i W_ij) / ((rho_i + rho_j)(r_ij^2 + eta^2)) v_ij, which for a
// linear velocity field on a lattice is nu times its Laplacian (Morris et al. 1997).
template <int D>
SPH_HD Vec<D> laminarViscosity(const PhysicsParams<D>& p, float r2, float F, const Vec<D>& vij, float rhoI, float rhoJ) {
  return (p.mass * p.nu4 * F * r2 / ((rhoI + rhoJ) * (r2 + p.eta2))) * vij;
}

// The low-dissipation Riemann solver's pressure between i and j (Zhang, Hu & Adams 2017). Along
// e = r_ji/|r|, the left state is i and the right j, so U_L - U_R = -v_ij . r_ij / |r|; the
// interface pressure P* = (P_i + P_j)/2 + rho_mean beta (U_L - U_R)/2 with beta = min(3 max(U_L - U_R,
// 0), c0) dissipates only where particles approach. Momentum: -2 m P*/(rho_i rho_j) grad_i W.
// The continuity keeps the plain term and the scene's delta-SPH, as SPHinXsys' free-surface
// flows do: the solver's own density diffusion dP/(rho c0) lost 7 % of a standing wave's height
// per period at dp 0.04 against 4.5 % this way (tests/bench/NOTES_WAVES.md).
template <int D>
SPH_HD float riemannPressureTerm(const PhysicsParams<D>& p, float r2, float vr, float rhoI, float rhoJ, float pTermI, float pTermJ) {
  const float pI = pTermI * rhoI * rhoI, pJ = pTermJ * rhoJ * rhoJ;
  const float r = sqrtf(r2);
  const float approach = r > 0.f ? -vr / r : 0.f;  // U_L - U_R
  const float limited = approach > 0.f ? 3.f * approach : 0.f;
  const float beta = limited < p.c0 ? limited : p.c0;
  const float pStar = 0.5f * (pI + pJ) + 0.25f * (rhoI + rhoJ) * beta * approach;
  return 2.f * pStar / (rhoI * rhoJ);
}

// The renormalisation matrix of particle i, M = sum_j V_j (r_j - r_i) (x) grad_i W_ij
// (symmetric, the identity in a full neighbourhood on a lattice): M^-1 times a kernel-gradient
// sum is exact for a linear field, whatever the neighbourhood's shape.
struct RenormalisationMatrix {
  float m00 = 0.f, m01 = 0.f, m11 = 0.f;
  // vF = V_j |F_ij| (> 0), so that V_j (r_j - r_i) (x) grad_i W_ij = vF r_ij (x) r_ij.
  SPH_HD void add(float vF, const Vec<2>& rij) {
    m00 += vF * rij[0] * rij[0];
    m01 += vF * rij[0] * rij[1];
    m11 += vF * rij[1] * rij[1];
  }
  SPH_HD float determinant() const { return m00 * m11 - m01 * m01; }
  // det(M) M^-1 (g0, g1).
  SPH_HD Vec<2> adjugateTimes(float g0, float g1) const { return Vec<2>{{m11 * g0 - m01 * g1, m00 * g1 - m01 * g0}}; }
};

// Below this determinant of M (1 in a full neighbourhood, about 0.5 at a flat free surface) a
// particle has too few neighbours on too few sides (spray) for M^-1.
constexpr float kMinRenormalisationDeterminant = 0.05f;

// Kernel gradient correction of the pressure force (Bonet & Lok 1999). Each fluid particle's
// L = M^-1, with M summed over every neighbour (walls included), turns the kernel gradient sum
// exact for a linear field however the neighbours are arranged; at a fixed h/dp the plain sum's
// error over disordered particles does not shrink with dp. Pair ij uses (L_i + L_j)/2 grad_i W_ij,
// so its forces stay equal and opposite; a wall neighbour takes the fluid particle's own L.
// Weighting P_i/rho_i^2 by L_j and P_j/rho_j^2 by L_i instead (Zhang, Adams & Hu 2024) lost
// more wave height in flume_long at dp 0.2 and as much at dp 0.05 (tests/bench/NOTES_WAVES.md).
enum class GradientCorrection { Off, Symmetric };

struct KernelCorrection {
  float l00 = 1.f, l01 = 0.f, l11 = 1.f;  // symmetric: M is, for a radial kernel
  SPH_HD Vec<2> times(const Vec<2>& g) const { return Vec<2>{{l00 * g[0] + l01 * g[1], l01 * g[0] + l11 * g[1]}}; }
};

SPH_HD void addKernelCorrectionPair(const PhysicsParams<2>& p, const Vec<2>& rij, float F, float rhoJ, RenormalisationMatrix& m) {
  m.add(-F * p.mass / rhoJ, rij);
}

// Only a nearly full neighbourhood is corrected. Where the free surface cuts the kernel
// (det M about 0.5) M^-1 doubles the normal part of a one-sided sum, and the particle noise it
// amplifies there broke up the standing wave's surface (tests/bench/NOTES_WAVES.md 2026-12-22 (2)),
// so surface particles, spray and particles next to it keep the plain gradient.
constexpr float kMinCorrectedDeterminant = 0.9f;

SPH_HD KernelCorrection kernelCorrection(const RenormalisationMatrix& m) {
  const float det = m.determinant();
  if (!(det > kMinCorrectedDeterminant)) return KernelCorrection{};
  const float inv = 1.f / det;
  return KernelCorrection{m.m11 * inv, -m.m01 * inv, m.m00 * inv};
}

// The pair's pressure acceleration -m (A_i + A_j + S) grad_i W_ij, grad_i W_ij = F r_ij,
// A = P/rho^2 and S a symmetric term (artificial viscosity Pi_ij), under the run's gradient
// correction.
template <int D, GradientCorrection G>
SPH_HD Vec<D> pressureAcceleration(const PhysicsParams<D>& p, const Vec<D>& rij, float F, float termI, float termJ, float shared,
                                   const KernelCorrection& Li, const KernelCorrection& Lj) {
  if constexpr (G == GradientCorrection::Off) {
    return (-p.mass * (termI + termJ + shared) * F) * rij;
  } else {
    const Vec<2> g = F * rij;
    return (-0.5f * p.mass * (termI + termJ + shared)) * (Li.times(g) + Lj.times(g));
  }
}

// Continuity + momentum contribution of neighbour j to fluid particle i.
template <int D, ViscosityModel V, GradientCorrection G>
SPH_HD void addFluidPair(const PhysicsParams<D>& p, bool fluidJ, const Vec<D>& rij, float r2, float F, const Vec<D>& vij,
                         float rhoI, float rhoJ, float pTermI, float pTermJ, const KernelCorrection& Li,
                         const KernelCorrection& Lj, Rates<D>& out) {
  const float vr = dot(vij, rij);
  out.drho += p.mass * vr * F;
  if (V == ViscosityModel::Artificial) {
    const float pi = artificialViscosity(p, vr, r2, 0.5f * (rhoI + rhoJ));
    out.acc += pressureAcceleration<D, G>(p, rij, F, pTermI, pTermJ, pi, Li, Lj);
  } else {
    if (V == ViscosityModel::Riemann) {
      out.acc += pressureAcceleration<D, G>(p, rij, F, 0.f, 0.f, riemannPressureTerm(p, r2, vr, rhoI, rhoJ, pTermI, pTermJ), Li, Lj);
    } else {
      out.acc += pressureAcceleration<D, G>(p, rij, F, pTermI, pTermJ, 0.f, Li, Lj);
    }
    if (fluidJ) out.acc += laminarViscosity(p, r2, F, vij, rhoI, rhoJ);
  }
  const float visc = vr / (r2 + p.eta2);
  const float absVisc = visc < 0.f ? -visc : visc;
  out.maxViscTerm = out.maxViscTerm > absVisc ? out.maxViscTerm : absVisc;
}

// Which density diffusion (delta-SPH) a run uses. Hydrostatic: Molteni & Colagrossi (2009)
// with the hydrostatic part removed (Fourtakas et al. 2019), as DualSPHysics. Renormalized:
// the linear part of the density field removed through each particle's renormalised density
// gradient (Antuono et al. 2010, 2012), so the term vanishes for any linear field, also where
// the kernel is cut by the free surface. Measured on the standing wave it changes the loss of
// wave height little (tests/bench/NOTES_WAVES.md).
enum class DensityDiffusion { Off, Hydrostatic, Renormalized };

// Sums over fluid neighbours for the renormalised density gradient of particle i: M and
// g = sum_j (rho_j - rho_i) grad_i W_ij V_j, so that G_i = M^-1 g.
struct DensityGradientSums {
  RenormalisationMatrix m;
  float g0 = 0.f, g1 = 0.f;
};

SPH_HD void addDensityGradientPair(const PhysicsParams<2>& p, const Vec<2>& rij, float F, float rhoI, float rhoJ,
                                   DensityGradientSums& s) {
  const float vF = -F * p.mass / rhoJ;  // V_j |F| > 0
  s.m.add(vF, rij);
  const float d = -(rhoJ - rhoI) * vF;
  s.g0 += d * rij[0];
  s.g1 += d * rij[1];
}

// Spray (M not invertible) falls back to the hydrostatic gradient, the Hydrostatic scheme's assumption.
SPH_HD Vec<2> renormalisedDensityGradient(const PhysicsParams<2>& p, const DensityGradientSums& s) {
  const float det = s.m.determinant();
  if (!(det > kMinRenormalisationDeterminant)) return -1.f * p.hydroDensityGradient;
  return (1.f / det) * s.m.adjugateTimes(s.g0, s.g1);
}

// Delta-SPH density diffusion between two fluid particles: 2 delta h c0 sum_j psi_ij
// (r_ji . grad_i W_ij) / (r_ij^2 + eta^2) V_j, psi_ij = rho_j - rho_i minus the part a linear
// field explains. Hydrostatic: the hydrostatic difference rho_j^H - rho_i^H =
// rho0 [(1 + rho0 g z_ij / B)^(1/7) - 1] linearised to rho0 g z_ij / c0^2 (over |z_ij| <= 2h the
// neglected term is ~1e-6 of rho0). Renormalized: (G_i + G_j) / 2 . (r_j - r_i).
template <int D, DensityDiffusion M>
SPH_HD float densityDiffusion(const PhysicsParams<D>& p, const Vec<D>& rij, float r2, float F, float rhoI, float rhoJ,
                              const Vec<D>& gradI, const Vec<D>& gradJ) {
  const float linear = M == DensityDiffusion::Renormalized ? -0.5f * dot(gradI + gradJ, rij) : dot(p.hydroDensityGradient, rij);
  const float psi = rhoJ - rhoI - linear;
  return -p.deltaHC0x2 * psi * F * r2 / (r2 + p.eta2) * (p.mass / rhoJ);
}

// Continuity contribution of fluid neighbour j to boundary particle i (dynamic boundary).
template <int D>
SPH_HD float boundaryDensityRate(const PhysicsParams<D>& p, const Vec<D>& rij, float F, const Vec<D>& vij) {
  return p.mass * dot(vij, rij) * F;
}

// A wall must not pull water into itself either (clampBoundaryDensity): in a fluid-wall pair the
// fluid particle's tension (P_i < 0: spray and jets at the free surface) counts as zero. A splash
// particle at rho 930-950 grazing a plate's underside in dam_break_plates (dp 0.005) was drawn by
// its tension towards the sixteen wall particles within 2h, which outweighed the contact push of
// the one or two within 0.95 dp, and went into the plate (NOTES_WAVES 2026-12-22 (3)). Water
// beside a wall below the surface is under positive pressure, where this changes nothing.
SPH_HD float wallPairPressureTerm(float pTermI) { return pTermI > 0.f ? pTermI : 0.f; }

// Everything neighbour j (within 2h, not both boundary) adds to particle i's rates: the one pair
// body that both backends run, so the CPU and the GPU cannot drift apart. gradI and gradJ are
// the renormalised density gradients (read only by DensityDiffusion::Renormalized), Li and Lj
// the kernel corrections (read only with a GradientCorrection).
template <int D, DensityDiffusion M, ViscosityModel V, GradientCorrection G>
SPH_HD void addPair(const PhysicsParams<D>& p, bool fluidI, bool fluidJ, const Vec<D>& rij, float r2, float F, const Vec<D>& vij,
                    float rhoI, float rhoJ, float pTermI, float pTermJ, const Vec<D>& gradI, const Vec<D>& gradJ,
                    const KernelCorrection& Li, const KernelCorrection& Lj, Rates<D>& out) {
  if (!fluidI) {
    out.drho += boundaryDensityRate(p, rij, F, vij);
    return;
  }
  addFluidPair<D, V, G>(p, fluidJ, rij, r2, F, vij, rhoI, rhoJ, fluidJ ? pTermI : wallPairPressureTerm(pTermI), pTermJ, Li,
                        fluidJ ? Lj : Li, out);
  if (M != DensityDiffusion::Off && fluidJ) out.drho += densityDiffusion<D, M>(p, rij, r2, F, rhoI, rhoJ, gradI, gradJ);
}

// Predictor-corrector (Monaghan 1989): half step to the predicted state ...
template <int D>
SPH_HD void predictFluid(float dt, const Vec<D>& r, const Vec<D>& v, float rho, const Vec<D>& a, float drho,
                         Vec<D>& rStar, Vec<D>& vStar, float& rhoStar) {
  const float half = 0.5f * dt;
  rStar = r + half * v;
  vStar = v + half * a;
  rhoStar = rho + half * drho;
}

// Positions are floats: at x = 84 m their spacing is 7.6e-6 m, 3e-4 dp at dp 0.025, and a slow
// particle's move in one step (dt v) is smaller than half of it and rounds away, so that near
// the far end wall the water creeps into the wall (flume_empty at dp 0.025, NOTES_WAVES
// 2026-12-19 (4)). rLow carries the part of each move that the float could not hold into the
// next one (Kahan's compensated sum): the position stays within one float spacing of the exact
// sum of its moves, however far from the origin, and r + rLow holds that sum to the rounding of
// rLow. Needs IEEE arithmetic (no fast-math reassociation).
template <int D>
SPH_HD void addCompensated(Vec<D>& r, Vec<D>& rLow, const Vec<D>& move) {
  for (int d = 0; d < D; ++d) {
    const float y = move[d] + rLow[d];
    const float t = r[d] + y;
    rLow[d] = y - (t - r[d]);
    r[d] = t;
  }
}

// ... and the corrector: phi^{n+1/2} = phi^n + dt/2 * rate(*), phi^{n+1} = 2 phi^{n+1/2} - phi^n.
template <int D>
SPH_HD void correctFluid(float dt, Vec<D>& r, Vec<D>& rLow, Vec<D>& v, float& rho, const Vec<D>& vStar, const Vec<D>& aStar,
                         float drhoStar) {
  addCompensated(r, rLow, dt * vStar);
  v = v + dt * aStar;
  rho = rho + dt * drhoStar;
}

// Damping zone: velocity factor exp(-beta dt), beta = strength * xi^2 rising from 0 at the
// zone's start to strength at its end (xi = (x - xStart) / (xEnd - xStart), clamped to [0, 1]).
SPH_HD float dampingFactor(float x, float xStart, float invLength, float strength, float dt) {
  float xi = (x - xStart) * invLength;
  if (xi <= 0.f) return 1.f;
  xi = xi > 1.f ? 1.f : xi;
  return expf(-strength * xi * xi * dt);
}

// Particle shifting (Lind et al. 2012, Fick's law as in DualSPHysics): after each step a fluid
// particle moves by dr = -A h |v| dt grad C down the gradient of the particle concentration
// C = sum_j V_j W_ij (every neighbour, walls included), which keeps the particles evenly spread
// instead of letting them cluster along streamlines; that disorder turns wave energy into
// particle-scale noise that the viscosity then removes. Where the kernel is cut by the free
// surface (div r = -sum_j V_j r_ij . grad_i W_ij below a threshold, 2 in a full 2-D
// neighbourhood) grad C points into the water, so only the part of dr along the surface is kept;
// the surface's normal comes from the renormalised concentration gradient M^-1 grad C.
// Measured on the standing wave, shifting adds to the loss of wave height instead of removing
// it (tests/bench/NOTES_WAVES.md); it is off by default.
struct ConcentrationSums {
  float gx = 0.f, gz = 0.f;  // grad C
  RenormalisationMatrix m;
  float divergence = 0.f;    // div r
};

SPH_HD void addConcentrationPair(const PhysicsParams<2>& p, const Vec<2>& rij, float r2, float F, float rhoJ, ConcentrationSums& s) {
  const float v = p.mass / rhoJ;
  s.gx += v * F * rij[0];
  s.gz += v * F * rij[1];
  const float vF = -F * v;
  s.m.add(vF, rij);
  s.divergence += vF * r2;
}

SPH_HD Vec<2> particleShift(const PhysicsParams<2>& p, const ConcentrationSums& s, float speed, float dt) {
  const float d = -p.shiftAH * speed * dt;
  const Vec<2> shift{{d * s.gx, d * s.gz}};
  if (s.divergence >= p.shiftSurfaceDivergence) return shift;
  Vec<2> n{{s.gx, s.gz}};  // into the water (the direction of M^-1 grad C where M can be inverted)
  if (s.m.determinant() > kMinRenormalisationDeterminant) n = s.m.adjugateTimes(s.gx, s.gz);
  const float n2 = dot(n, n);
  if (!(n2 > 0.f)) return zeroVec<2>();  // no neighbour: spray stays where it is
  return shift - (dot(shift, n) / n2) * n;
}

// Boundary density never drops below rho0: a wall must not suck fluid into itself.
SPH_HD float clampBoundaryDensity(float rho, float rho0) { return rho < rho0 ? rho0 : rho; }

// Boundary particles follow their part's prescribed motion (delta from the pose at the start
// of the step, velocity at the new pose); their density integrates the continuity rate.
// Predictor: to t + dt/2 ...
template <int D>
SPH_HD void predictBoundary(float dt, const Vec<D>& r, float rho, float drho, const Vec<D>& delta, const Vec<D>& vel,
                            float rho0, Vec<D>& rStar, Vec<D>& vStar, float& rhoStar) {
  rStar = r + delta;
  vStar = vel;
  rhoStar = clampBoundaryDensity(rho + 0.5f * dt * drho, rho0);
}

// ... corrector: to t + dt with the rate of the predicted state.
template <int D>
SPH_HD void correctBoundary(float dt, Vec<D>& r, Vec<D>& v, float& rho, float drhoStar, const Vec<D>& delta,
                            const Vec<D>& vel, float rho0) {
  r = r + delta;
  v = vel;
  rho = clampBoundaryDensity(rho + dt * drhoStar, rho0);
}

}  // namespace sph
