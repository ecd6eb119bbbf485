// CUDA backend against the CPU backend (issue 3). Every GPU test skips when no usable GPU is
// present (CI); the availability test runs everywhere.
//
// Tolerances (float32). Both backends sum the same terms over the same neighbours (the GPU's
// cells are shaped differently, so the order within a stencil row can differ), so they differ
// only by rounding: summation order, fused multiply-adds placed differently by gcc and nvcc,
// and the GPU's 2-ulp division and square root (core/cuda/CMakeLists.txt). One evaluation
// gathers ~25 neighbours, so a rate differs by ~25 x 6e-8 ~ 1.5e-6 relative to its largest
// term (pressure gradient ~ g, continuity ~ rho0 |v| / h). The weakly compressible system is
// stable, so such differences grow roughly linearly over n steps instead of exponentially
// over a few hundred steps: after 300 steps ~ 300 x 1.5e-6 ~ 5e-4 relative in the rates,
// i.e. well under 1e-3 dp in position, 1e-3 of the velocity scale sqrt(g d) and 1e-4 rho0
// in density. The limits below take those bounds; the measured differences (printed) are
// one to three orders of magnitude smaller.
// Per-step maxima: the largest |a| is not a stable figure to compare (the stiff acoustic
// system turns a 1e-5 dp position difference into ~0.1 m/s^2 at the particle holding the
// maximum), so the test compares what the maxima are for, the time step each backend would
// take (1e-3 relative), and the largest speed against sqrt(g d).
// Neighbour-pair counts: on the initial lattice many pairs sit exactly at r = 2h (h = sqrt(2)
// dp: the (2, 2) diagonal; h = 1.5 dp: the (3, 0) neighbour), where F = 0, and rounding puts
// them on either side of the cut; they contribute nothing. Allowed: 1 % of the pairs.
// The GPU sorts only when a particle nears the edge of its cell; the SortEveryStep tests
// force a sort on every step, to cover that path too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "../unit/particle_checks.hpp"
#include "sphflume/cuda_backend.hpp"
#include "sphflume/gauges.hpp"
#include "sphflume/simulation.hpp"

namespace {

using namespace sph;

#define SKIP_WITHOUT_GPU()                                  \
  do {                                                      \
    std::string why;                                        \
    if (!cudaUsable(why)) GTEST_SKIP() << "no usable GPU: " << why; \
  } while (0)

Scene loadScene(const char* name, const std::vector<Override>& more = {}) {
  return readScene(std::string(SPHFLUME_SCENES) + "/" + name + ".json", more);
}


struct Diff {
  double pos = 0, vel = 0, rho = 0;
};

Diff maxDiff(const ParticleSet<2>& a, const ParticleSet<2>& b) {
  Diff d;
  for (size_t i = 0; i < a.size(); ++i) {
    for (int k = 0; k < 2; ++k) {
      d.pos = std::max(d.pos, double(std::fabs(a.pos[i][k] - b.pos[i][k])));
      d.vel = std::max(d.vel, double(std::fabs(a.vel[i][k] - b.vel[i][k])));
    }
    d.rho = std::max(d.rho, double(std::fabs(a.rho[i] - b.rho[i])));
  }
  return d;
}

double relDiff(double a, double b) { return std::fabs(a - b) / std::max({std::fabs(a), std::fabs(b), 1e-30}); }

// Steps CPU and GPU backends side by side with the same dt (from the CPU's maxima, as
// Simulation computes it), optionally moving the solids (part index >= first solid part)
// sideways with x(t) = A sin(w t). Checks every step's maxima and pair count, and the state.
void stepSideBySide(const Scene& sc, int steps, double amplitude, bool sortEveryStep = false) {
  GeneratedScene g = generateParticles(sc);
  BackendConfig<2> cfg = backendConfig(sc, g.constants, g.particles);
  cfg.cuda.sortEveryStep = sortEveryStep;
  auto cpu = makeCpuBackend<2>(cfg, 0);
  auto gpu = makeCudaBackend(cfg);
  cpu->upload(g.particles);
  gpu->upload(g.particles);
  const double h = g.constants.h, c0 = g.constants.c0, cfl = sc.physics.cfl, w = 2 * kPi * 2.0;
  const size_t parts = g.particles.partNames.size();
  auto motion = [&](double t0, double t1) {
    std::vector<PartMotion<2>> m(parts, PartMotion<2>{zeroVec<2>(), zeroVec<2>()});
    for (size_t p = sc.fluids.size(); p < parts; ++p) {
      m[p].delta = {float(amplitude * (std::sin(w * t1) - std::sin(w * t0))), 0.f};
      m[p].vel = {float(amplitude * w * std::cos(w * t1)), 0.f};
    }
    return m;
  };
  double t = 0.0, worstAcc = 0, worstVisc = 0, worstSpeed = 0, worstPairs = 0, worstDt = 0, pairsAtWorst = 1;
  const double vScale = std::sqrt(sc.physics.gravity * g.constants.depth);
  auto dtFrom = [&](const StepMaxima& m) { return courantTimeStep(m, h, c0, cfl); };
  for (int s = 0; s < steps; ++s) {
    const StepMaxima mc = cpu->beginStep();
    const StepMaxima mg = gpu->beginStep();
    ASSERT_EQ(mc.fault, Fault::None);
    ASSERT_EQ(mg.fault, Fault::None) << "step " << s << " particle " << mg.faultParticle;
    worstAcc = std::max(worstAcc, relDiff(mc.maxAcc, mg.maxAcc));
    worstVisc = std::max(worstVisc, relDiff(mc.maxViscTerm, mg.maxViscTerm));
    worstSpeed = std::max(worstSpeed, std::fabs(double(mc.maxSpeed) - mg.maxSpeed) / vScale);
    const double dt = dtFrom(mc);
    worstDt = std::max(worstDt, relDiff(dt, dtFrom(mg)));
    const auto half = motion(t, t + 0.5 * dt), end = motion(t, t + dt);
    cpu->finishStep(float(dt), half, end);
    gpu->finishStep(float(dt), half, end);
    t += dt;
    const double pc = cpu->lastInteractions(), pg = gpu->lastInteractions();
    ASSERT_GT(pc, 0.0);
    if (std::fabs(pc - pg) / pc > worstPairs / pairsAtWorst) worstPairs = std::fabs(pc - pg), pairsAtWorst = pc;
  }
  ParticleSet<2> a = g.particles, b = g.particles;
  cpu->download(a);
  gpu->download(b);
  const Diff d = maxDiff(a, b);
  const double dp = sc.dp, rho0 = sc.physics.rho0;
  std::printf("%s%s, %d steps to t = %.4f s, %zu particles: max |dx| = %.3g dp, |dv| = %.3g sqrt(gd), |drho| = %.3g rho0; "
              "dt rel. diff %.3g; maxima: acc rel. %.3g, visc rel. %.3g, speed %.3g sqrt(gd); pairs differ by <= %.0f of %.0f\n",
              sc.name.c_str(), sortEveryStep ? " (GPU sorts every step)" : "", steps, t, a.size(), d.pos / dp, d.vel / vScale,
              d.rho / rho0, worstDt, worstAcc, worstVisc, worstSpeed, worstPairs, pairsAtWorst);
  EXPECT_LT(d.pos, 1e-3 * dp);
  EXPECT_LT(d.vel, 1e-3 * vScale);
  EXPECT_LT(d.rho, 1e-4 * rho0);
  EXPECT_LT(worstDt, 1e-3);
  EXPECT_LT(worstSpeed, 1e-3);
  EXPECT_LE(worstPairs, 0.01 * pairsAtWorst);
  // And the state stays on the GPU: a second download gives the same bits.
  ParticleSet<2> c = g.particles;
  gpu->download(c);
  const Diff same = maxDiff(b, c);
  EXPECT_EQ(same.pos, 0.0);
}

TEST(GpuAvailability, UnusableGpuIsAClearErrorAndAutoFallsBack) {
  std::string why;
  const bool usable = cudaUsable(why);
  EXPECT_FALSE(why.empty());
  std::printf("cudaUsable: %s (%s)\n", usable ? "yes" : "no", why.c_str());
  const Scene sc = loadScene("still_tank");
  GeneratedScene g = generateParticles(sc);
  const BackendConfig<2> cfg = backendConfig(sc, g.constants, g.particles);
  std::string reason;
  auto b = makeBackend(BackendChoice{"auto", 1}, cfg, reason);
  if (usable) {
    EXPECT_EQ(b->name(), "cuda") << reason;
  } else {
    EXPECT_EQ(b->name(), "cpu");
    EXPECT_NE(reason.find("auto picked cpu"), std::string::npos) << reason;
    try {
      makeCudaBackend(cfg);
      ADD_FAILURE() << "makeCudaBackend did not throw without a usable GPU";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("--backend cpu"), std::string::npos) << e.what();
    }
  }
}

TEST(GpuParity, StillTank300Steps) {
  SKIP_WITHOUT_GPU();
  stepSideBySide(loadScene("still_tank"), 300, 0.0);
}

TEST(GpuParity, StillTankCubicSplineNoDelta300Steps) {
  SKIP_WITHOUT_GPU();
  stepSideBySide(loadScene("still_tank", {parseOverride("physics.kernel=cubic"), parseOverride("physics.delta_sph.enabled=false")}), 300,
                 0.0);
}

TEST(GpuParity, DamBreak300Steps) {
  SKIP_WITHOUT_GPU();
  stepSideBySide(loadScene("dam_break"), 300, 0.0);
}

// The wave options (issue 10) together: laminar viscosity, renormalised delta-SPH and particle
// shifting, each a code path of its own on both backends.
TEST(GpuParity, DamBreakLaminarRenormalizedShifting300Steps) {
  SKIP_WITHOUT_GPU();
  stepSideBySide(loadScene("dam_break", {parseOverride("physics.viscosity=laminar"), parseOverride("physics.nu=1e-4"),
                                         parseOverride("physics.delta_sph.correction=renormalized"),
                                         parseOverride("physics.shifting={\"enabled\": true}")}),
                 300, 0.0);
}

// The Riemann solver's pair pressure (physics.viscosity riemann) with mDBC walls: the third
// viscosity model of the force kernels' dispatch.
TEST(GpuParity, DamBreakRiemannModifiedBoundary300Steps) {
  SKIP_WITHOUT_GPU();
  stepSideBySide(loadScene("dam_break", {parseOverride("physics.viscosity=riemann"), parseOverride("physics.boundary=mdbc")}), 300, 0.0);
}

// The kernel gradient correction of the pressure force (physics.kernel_correction) with the
// flume scheme: a fourth axis of the force kernels' dispatch and one more pass.
TEST(GpuParity, DamBreakKernelCorrectionModifiedBoundary300Steps) {
  SKIP_WITHOUT_GPU();
  stepSideBySide(loadScene("dam_break", {parseOverride("physics.viscosity=laminar"), parseOverride("physics.h_over_dp=2"),
                                         parseOverride("physics.boundary=mdbc"), parseOverride("physics.kernel_correction=symmetric")}),
                 300, 0.0);
}

// mDBC walls (the larger of the ghost node's density and the integrated one), with the tank shaken so the
// ghost nodes move with their walls.
TEST(GpuParity, DamBreakModifiedBoundaryShakenTank300Steps) {
  SKIP_WITHOUT_GPU();
  stepSideBySide(loadScene("dam_break", {parseOverride("physics.boundary=mdbc")}), 300, 0.002);
}

TEST(GpuParity, DamBreakShakenTank300Steps) {
  SKIP_WITHOUT_GPU();
  // The tank moves sideways 2 mm at 2 Hz: the moving-boundary path of predictor and corrector.
  stepSideBySide(loadScene("dam_break"), 300, 0.002);
}

TEST(GpuParity, DamBreakShakenTankSortEveryStep300Steps) {
  SKIP_WITHOUT_GPU();
  stepSideBySide(loadScene("dam_break"), 300, 0.002, true);
}

TEST(GpuParity, StillTankSortEveryStep300Steps) {
  SKIP_WITHOUT_GPU();
  stepSideBySide(loadScene("still_tank"), 300, 0.0, true);
}

// Faults: the same kind and the same original particle index as the CPU backend.
TEST(GpuParity, FaultsNameTheSameParticleAsTheCpu) {
  SKIP_WITHOUT_GPU();
  const Scene sc = loadScene("still_tank");
  const GeneratedScene g0 = generateParticles(sc);
  const BackendConfig<2> cfg = backendConfig(sc, g0.constants, g0.particles);
  size_t fluidA = 0, fluidB = 0;
  for (size_t i = 0; i < g0.particles.size(); ++i)
    if (g0.particles.type[i] == kParticleFluid) fluidA = fluidA ? fluidA : i, fluidB = i;
  ASSERT_GT(fluidB, fluidA);
  struct Case {
    const char* what;
    Fault fault;
    std::function<void(ParticleSet<2>&)> spoil;
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Case cases[] = {
      {"NaN velocity", Fault::NotFinite, [&](ParticleSet<2>& ps) { ps.vel[fluidB][1] = nan; }},
      {"two NaN positions", Fault::NotFinite, [&](ParticleSet<2>& ps) { ps.pos[fluidB][0] = nan, ps.pos[fluidA][1] = nan; }},
      {"fluid above the domain", Fault::LeftDomain, [&](ParticleSet<2>& ps) { ps.pos[fluidB][1] = 5.f; }},
      {"density too high", Fault::DensityOutOfRange, [&](ParticleSet<2>& ps) { ps.rho[fluidB] = 2000.f; }},
      {"two densities too low", Fault::DensityOutOfRange, [&](ParticleSet<2>& ps) { ps.rho[fluidB] = 100.f, ps.rho[fluidA + 7] = 100.f; }},
  };
  for (const Case& c : cases) {
    ParticleSet<2> ps = g0.particles;
    c.spoil(ps);
    auto cpu = makeCpuBackend<2>(cfg, 0);
    auto gpu = makeCudaBackend(cfg);
    cpu->upload(ps);
    gpu->upload(ps);
    const StepMaxima mc = cpu->beginStep(), mg = gpu->beginStep();
    EXPECT_EQ(mc.fault, c.fault) << c.what;
    EXPECT_EQ(mg.fault, mc.fault) << c.what;
    EXPECT_EQ(mg.faultParticle, mc.faultParticle) << c.what;
  }
}

// Whole runs through Simulation (variable dt from each backend's own maxima).

TEST(GpuSimulation, StillTankStaysHydrostaticLikeTheCpu) {
  SKIP_WITHOUT_GPU();
  const Scene sc = loadScene("still_tank");
  Simulation cpu(sc, BackendChoice{"cpu", 0}), gpu(sc, BackendChoice{"cuda", 0});
  EXPECT_EQ(gpu.backend().name(), "cuda");
  cpu.advanceTo(sc.run.endTime);
  gpu.advanceTo(sc.run.endTime);
  const double rho0g = sc.physics.rho0 * sc.physics.gravity, d = 0.5;
  const auto& rc = cpu.samples().rows;
  const auto& rg = gpu.samples().rows;
  ASSERT_EQ(rc.size(), rg.size());
  // Probe means over the last second against rho0 g (d - z) (VALIDATION §1, 1 % of the bed
  // pressure) and against the CPU (0.2 % of the bed pressure: the runs differ by rounding
  // only, but over ~7000 steps of a sloshing-free but acoustically noisy tank).
  const size_t g0 = 1 + sc.gauges.size();
  for (size_t p = 0; p < sc.probes.size(); ++p) {
    double mc = 0, mg = 0;
    int n = 0;
    for (size_t r = 0; r < rc.size(); ++r) {
      if (rc[r][0] < sc.run.endTime - 1.0) continue;
      mc += rc[r][g0 + p], mg += rg[r][g0 + p], ++n;
    }
    mc /= n, mg /= n;
    const double z = sc.probes[p].point[1];
    std::printf("%s: cpu %.1f Pa, gpu %.1f Pa, rho0 g (d - z) = %.1f Pa\n", sc.probes[p].name.c_str(), mc, mg, rho0g * (d - z));
    EXPECT_NEAR(mg, rho0g * (d - z), 0.01 * rho0g * d) << sc.probes[p].name;
    EXPECT_NEAR(mg, mc, 0.002 * rho0g * d) << sc.probes[p].name;
  }
  for (size_t k = 1; k < g0; ++k) EXPECT_NEAR(rg.back()[k], d, 0.1 * sc.dp) << sc.gauges[k - 1].name;
  expectFluidIntact(fluidReport(gpu));
  std::printf("steps: cpu %ld, gpu %ld\n", cpu.steps(), gpu.steps());
}

TEST(GpuSimulation, DamBreakFrontFollowsMartinAndMoyceLikeTheCpu) {
  SKIP_WITHOUT_GPU();
  const Scene sc = loadScene("dam_break");
  const double a = 0.25, g = 9.81;
  Simulation cpu(sc, BackendChoice{"cpu", 0}), gpu(sc, BackendChoice{"cuda", 0});
  const double T[] = {0.41, 0.84, 1.19, 1.43, 1.63, 1.82, 1.97, 2.20, 2.32, 2.50, 2.64, 2.82, 2.96};
  const double Z[] = {1.11, 1.23, 1.44, 1.67, 1.89, 2.11, 2.33, 2.56, 2.78, 3.00, 3.22, 3.44, 3.67};
  const double shift = 0.175;
  double sumRel = 0.0, worstVsCpu = 0.0;
  for (size_t k = 0; k < std::size(T); ++k) {
    const double t = (T[k] - shift) * std::sqrt(a / (2 * g));
    cpu.advanceTo(t);
    gpu.advanceTo(t);
    const double zc = surgeFront(cpu.particles(), cpu.constants().h) / a;
    const double zg = surgeFront(gpu.particles(), gpu.constants().h) / a;
    sumRel += std::fabs(zg - Z[k]) / Z[k];
    worstVsCpu = std::max(worstVsCpu, std::fabs(zg - zc));
    std::printf("T %.2f  Z_exp %.2f  Z_cpu %.3f  Z_gpu %.3f\n", T[k], Z[k], zc, zg);
  }
  EXPECT_LE(sumRel / std::size(T), 0.05);
  // The front is the x of one particle, so rounding differences that grow over ~3000 steps
  // of a violent flow can move it by a particle spacing or two: allow 3 dp.
  EXPECT_LE(worstVsCpu * a, 3 * sc.dp);
  expectFluidIntact(fluidReport(gpu));
}

// The absorbing piston (absorbing_piston.hpp) on both backends: the controller runs on the host
// from the level each backend samples, so the two must move the piston alike. Rounding grows
// about linearly over the 13 000 steps (the header's argument), far below the bounds: 1 % of
// the stroke for the correction, 0.1 dp for the levels. A backend that sampled the paddle's
// gauge elsewhere, or moved the piston without its correction, differs by the correction itself
// (2 to 14 mm here, a third to a quarter of the stroke).
TEST(GpuSimulation, AbsorbingPistonMovesLikeTheCpu) {
  SKIP_WITHOUT_GPU();
  Scene sc = loadScene("closed_flume");
  sc.run.endTime = 4.0;
  Simulation cpu(sc, BackendChoice{"cpu", 0}), gpu(sc, BackendChoice{"cuda", 0});
  cpu.advanceTo(sc.run.endTime);
  gpu.advanceTo(sc.run.endTime);
  const SampleTable &c = cpu.samples(), &g = gpu.samples();
  ASSERT_EQ(c.rows.size(), g.rows.size());
  const std::vector<double> cc = c.column("piston_correction"), gc = g.column("piston_correction");
  double worstCorrection = 0.0, worstLevel = 0.0, largest = 0.0;
  for (size_t r = 0; r < cc.size(); ++r) {
    worstCorrection = std::max(worstCorrection, std::fabs(cc[r] - gc[r]));
    largest = std::max(largest, std::fabs(cc[r]));
    for (size_t k = 1; k <= sc.gauges.size(); ++k) worstLevel = std::max(worstLevel, std::fabs(c.rows[r][k] - g.rows[r][k]));
  }
  const double stroke = sc.solids[1].motion->wave->stroke();
  std::printf("absorbing piston to t = %.1f s: largest correction %.4f m, largest cpu/gpu difference %.3g m (correction), %.3g dp (levels)\n",
              sc.run.endTime, largest, worstCorrection, worstLevel / sc.dp);
  EXPECT_GT(largest, 0.01 * stroke);  // the controller did act
  EXPECT_LT(worstCorrection, 0.01 * stroke);
  EXPECT_LT(worstLevel, 0.1 * sc.dp);
  expectFluidIntact(fluidReport(gpu));
}

// Gauges and probes on the GPU (CudaBackend::sample) against GaugeIndex on the same state,
// downloaded. Both sum the same kernel-weighted terms over the same particles; they differ by
// the order of the sums, the GPU's 2-ulp division in V = m / rho (~2e-7 of the volume
// fraction, so ~1e-7 h in the level) and FMA contraction in B ((rho/rho0)^7 - 1), which
// moves a pressure by ~0.1 Pa (B ~ 1e6 Pa times 1e-7). Allowed: 1e-3 dp and 1e-4 rho0 g d
// (0.6 Pa at d = 6 m); the CPU-side test of the same sums (test_device_sampling.cpp) is tighter.
void expectSamplesMatchHostIndex(Simulation& sim) {
  const Scene& sc = sim.scene();
  const std::vector<double>& row = sim.samples().rows.back();
  ASSERT_NEAR(row[0], sim.time(), 1e-9);
  const ParticleSet<2>& ps = sim.particles();
  const std::vector<float> p = sim.pressures();
  const ParticleSetView view(ps, p, float(sim.constants().mass));
  const GaugeIndex index(view.view(), sc.physics.kernel, sim.constants().h);
  const SamplePoints& pts = sim.samplePoints();
  ASSERT_EQ(row.size(), 1 + pts.gaugeX.size() + pts.probeX.size());
  const double pScale = 1e-4 * sc.physics.rho0 * sc.physics.gravity * sim.constants().depth;
  double worstLevel = 0, worstP = 0;
  for (size_t g = 0; g < pts.gaugeX.size(); ++g) {
    const double host = index.waterLevel(pts.gaugeX[g], pts.zMin, pts.zMax), gpu = row[1 + g];
    ASSERT_EQ(std::isnan(host), std::isnan(gpu)) << sc.gauges[g].name;
    if (std::isnan(host)) continue;
    EXPECT_NEAR(gpu, host, 1e-3 * sc.dp) << sc.gauges[g].name;
    worstLevel = std::max(worstLevel, std::fabs(gpu - host));
  }
  size_t wet = 0;
  for (size_t k = 0; k < pts.probeX.size(); ++k) {
    const double host = index.probePressure(pts.probeX[k], pts.probeZ[k]), gpu = row[1 + pts.gaugeX.size() + k];
    ASSERT_EQ(std::isnan(host), std::isnan(gpu)) << sc.probes[k].name;
    if (std::isnan(host)) continue;
    ++wet;
    EXPECT_NEAR(gpu, host, pScale) << sc.probes[k].name;
    worstP = std::max(worstP, std::fabs(gpu - host));
  }
  std::printf("t = %.3f s: %zu gauges, largest level difference %.3g dp; %zu of %zu probes wet, largest pressure difference %.3g Pa\n",
              sim.time(), pts.gaugeX.size(), worstLevel / sc.dp, wet, pts.probeX.size(), worstP);
  EXPECT_GT(wet, 0u);
}

TEST(GpuSampling, GaugesAndProbesMatchTheHostIndexOnTheSameState) {
  SKIP_WITHOUT_GPU();
  const Scene sc = loadScene("breakwater_B_quick");
  ASSERT_FALSE(sc.gauges.empty());
  ASSERT_FALSE(sc.probes.empty());
  Simulation gpu(sc, BackendChoice{"cuda", 0});
  expectSamplesMatchHostIndex(gpu);  // before the first step (the backend sorts for it)
  gpu.advanceTo(8.0);                // the wave has left the piston; sorts have happened
  expectSamplesMatchHostIndex(gpu);
}

}  // namespace
