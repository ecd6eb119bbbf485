#include "sphflume/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "sphflume/cuda_backend.hpp"
#include "sphflume/gauges.hpp"

namespace sph {

BackendConfig<2> backendConfig(const Scene& sc, const RunConstants& k, const ParticleSet<2>& ps) {
  BackendConfig<2> c{};
  PhysicsParams<2>& p = c.physics;
  p.rho0 = float(sc.physics.rho0);
  p.B = float(k.B);
  p.c0 = float(k.c0);
  p.h = float(k.h);
  p.eta2 = float(0.01 * k.h * k.h);
  p.mass = float(k.mass);
  p.alpha = float(sc.physics.alpha);
  p.nu4 = float(4.0 * sc.physics.nu);
  p.deltaHC0x2 = float(2.0 * sc.physics.deltaCoefficient * k.h * k.c0);
  p.shiftAH = float(sc.physics.shiftingCoefficient * k.h);
  p.shiftSurfaceDivergence = float(sc.physics.shiftingSurfaceDivergence);
  p.gravity = {0.f, float(-sc.physics.gravity)};
  p.hydroDensityGradient = {0.f, float(sc.physics.rho0 * sc.physics.gravity / (k.c0 * k.c0))};
  c.kernel = sc.physics.kernel;
  c.diffusion = sc.physics.densityDiffusion;
  c.viscosity = sc.physics.viscosity;
  c.correction = sc.physics.gradientCorrection;
  c.shifting = sc.physics.shifting;
  c.boundary = sc.physics.boundary;
  // Fluid may come as close to a wall as its first layer of boundary particles, dp/2 outside
  // the domain; beyond that it has gone through the wall.
  const double margin = 0.5 * sc.dp;
  c.domainMin = {float(sc.domainMin[0] - margin), float(sc.domainMin[1] - margin)};
  c.domainMax = {float(sc.domainMax[0] + margin), float(sc.domainMax[1] + margin)};
  c.rhoMin = float(0.5 * sc.physics.rho0);
  c.rhoMax = float(1.5 * sc.physics.rho0);

  // The grid covers the domain and every solid, with one spare cell around.
  double lo[2] = {sc.domainMin[0], sc.domainMin[1]}, hi[2] = {sc.domainMax[0], sc.domainMax[1]};
  for (size_t i = 0; i < ps.size(); ++i)
    for (int d = 0; d < 2; ++d) lo[d] = std::min(lo[d], double(ps.pos[i][d])), hi[d] = std::max(hi[d], double(ps.pos[i][d]));
  const double cell = skinRadius(k.h);
  c.grid.invCell = float(1.0 / cell);
  for (int d = 0; d < 2; ++d) {
    c.grid.origin[d] = float(lo[d] - cell);
    c.grid.dims[d] = int(std::ceil((hi[d] - lo[d]) / cell)) + 3;
  }
  return c;
}

namespace {

std::string where(const Vec<2>& r) {
  std::ostringstream s;
  s << "(x " << r[0] << ", z " << r[1] << ")";
  return s.str();
}

}  // namespace

std::unique_ptr<Backend<2>> makeBackend(const BackendChoice& choice, const BackendConfig<2>& config, std::string& reason) {
  std::string why;
  if (choice.request == "cuda") {
    reason = "cuda: requested";
    return makeCudaBackend(config);
  }
  if (choice.request == "auto") {
    if (cudaUsable(why)) {
      try {
        reason = "auto picked cuda: a usable GPU was found";
        return makeCudaBackend(config);
      } catch (const std::exception& e) {
        why = e.what();
      }
    }
    reason = "auto picked cpu: " + why;
    return makeCpuBackend<2>(config, choice.threads);
  }
  if (choice.request != "cpu") throw std::invalid_argument("--backend must be cpu, cuda or auto, got '" + choice.request + "'");
  reason = "cpu: requested";
  return makeCpuBackend<2>(config, choice.threads);
}

double courantTimeStep(const StepMaxima& m, double h, double c0, double cfl) {
  double dt = cfl * std::min(std::sqrt(h / std::max(m.maxAcc, 1e-20f)), h / (c0 + h * m.maxViscTerm));
  if (m.maxSpeed > 0.f) dt = std::min(dt, double(kNeighbourSkin) * 2.0 * h / m.maxSpeed);
  return dt;
}

Simulation::Simulation(const Scene& scene, const BackendChoice& choice) : scene_(scene) {
  GeneratedScene g = generateParticles(scene_);
  particles_ = std::move(g.particles);
  constants_ = g.constants;
  fluidCount_ = particles_.countOfType(kParticleFluid);
  initialVolume_ = fluidVolume();
  config_ = backendConfig(scene_, constants_, particles_);
  config_.cuda = choice.cuda;
  backend_ = makeBackend(choice, config_, backendReason_);
  backend_->upload(particles_);
  samples_.columns.push_back("time");
  for (const Gauge& g : scene_.gauges) samples_.columns.push_back(g.name);
  for (const Probe& p : scene_.probes) samples_.columns.push_back(p.name);
  for (const Gauge& g : scene_.gauges) samplePoints_.gaugeX.push_back(g.x);
  samplePoints_.zMin = config_.grid.origin[1];
  samplePoints_.zMax = scene_.domainMax[1];
  for (const Probe& p : scene_.probes) samplePoints_.probeX.push_back(p.point[0]), samplePoints_.probeZ.push_back(p.point[1]);
  setUpAbsorber();
  sample();
}

// The scene's absorbing piston (at most one), and its columns after the probes.
void Simulation::setUpAbsorber() {
  for (size_t s = 0; s < scene_.solids.size(); ++s) {
    const Solid& piston = scene_.solids[s];
    if (!piston.motion || !piston.motion->absorbing) continue;
    const PistonWave& wave = *piston.motion->wave;
    absorber_.emplace(wave, piston.shape.max[0], absorberGaugeOffset(constants_.h), absorberLeakTime(wave.wave.period),
                      scene_.run.gaugeInterval);
    absorberSolid_ = s;
    for (const std::string& c : absorbingPistonColumns(piston.name)) samples_.columns.push_back(c);
  }
}

std::vector<PartMotion<2>> Simulation::motionBetween(double t0, double t1) const {
  std::vector<PartMotion<2>> m(particles_.partNames.size(), PartMotion<2>{zeroVec<2>(), zeroVec<2>()});
  const double eps = 1e-6;
  for (size_t s = 0; s < scene_.solids.size(); ++s) {
    const Motion* mo = scene_.solids[s].motion.get();
    if (!mo) continue;
    PartMotion<2>& pm = m[scene_.fluids.size() + s];
    pm.delta = {float(mo->x(t1) - mo->x(t0)), float(mo->z(t1) - mo->z(t0))};
    pm.vel = {float((mo->x(t1 + eps) - mo->x(t1 - eps)) / (2 * eps)), float((mo->z(t1 + eps) - mo->z(t1 - eps)) / (2 * eps))};
  }
  if (absorber_) {  // steps land on the samples, so the correction is linear over the step
    PartMotion<2>& pm = m[scene_.fluids.size() + absorberSolid_];
    pm.delta[0] += float(absorber_->correction(t1) - absorber_->correction(t0));
    pm.vel[0] += float(absorber_->velocity());
  }
  return m;
}

// The remedy names the field the scene sets: a user who follows "raise physics.c0" in a scene
// with c0_coefficient would only get the error that both are given.
std::string Simulation::raiseSoundSpeed() const {
  std::ostringstream s;
  if (scene_.physics.c0 > 0.0)
    s << "raise physics.c0 (now " << constants_.c0 << " m/s)";
  else
    s << "raise physics.c0_coefficient (now " << scene_.physics.c0Coefficient << ", so c0 = " << constants_.c0 << " m/s)";
  return s.str();
}

void Simulation::fail(const StepMaxima& m) {
  std::ostringstream s;
  s << "run stopped at t = " << time_ << " s (step " << steps_ << "): ";
  if (m.faultParticle < 0 || size_t(m.faultParticle) >= particles_.size()) {
    s << "the backend reported a fault without a valid particle (" << m.faultParticle << "); this is a bug, please report it";
    throw RunError(s.str());
  }
  const ParticleSet<2>& ps = particles();
  const size_t i = size_t(m.faultParticle);
  const std::string kind = ps.type[i] == kParticleFluid ? "fluid" : "boundary";
  const std::string part = ps.partNames[ps.part[i]];
  switch (m.fault) {
    case Fault::NotFinite:
      s << kind << " particle " << i << " of '" << part << "' has a non-finite position or velocity: the run went unstable. "
        << "Lower physics.cfl or " << raiseSoundSpeed();
      break;
    case Fault::LeftDomain:
      s << "fluid particle " << i << " of '" << part << "' left the domain at " << where(ps.pos[i])
        << ". Enlarge 'domain' if water really goes there; otherwise the run went unstable (lower physics.cfl, " << raiseSoundSpeed() << ")";
      break;
    case Fault::DensityOutOfRange:
      s << kind << " particle " << i << " of '" << part << "' at " << where(ps.pos[i]) << " has density " << ps.rho[i]
        << " kg/m^3, outside [" << config_.rhoMin << ", " << config_.rhoMax << "]: the flow is far more compressed or stretched "
        << "than weakly compressible SPH allows: " << raiseSoundSpeed() << " or lower physics.cfl";
      break;
    case Fault::None:
      s << "no fault";  // fail() is called only with one
  }
  throw RunError(s.str());
}

void Simulation::step(double target) {
  const double h = constants_.h, c0 = constants_.c0, cfl = scene_.physics.cfl;
  const StepMaxima m = backend_->beginStep();
  if (m.fault != Fault::None) fail(m);
  double dt = courantTimeStep(m, h, c0, cfl);
  if (scene_.physics.viscosity != ViscosityModel::Artificial && scene_.physics.nu > 0.0)
    dt = std::min(dt, 0.125 * h * h / scene_.physics.nu);  // explicit diffusion limit (Morris et al. 1997)
  const double left = std::min(target, nextSample_) - time_;
  if (left <= dt) {
    dt = left;
  } else if (left < 2.0 * dt) {
    dt = 0.5 * left;  // two even steps instead of a sliver
  }
  if (!(dt > 1e-12 * std::max(1.0, h / c0))) {
    std::ostringstream s;  // no particle to name: the step itself is gone
    s << "run stopped at t = " << time_ << " s (step " << steps_ << "): the time step collapsed to " << dt
      << " s (largest acceleration " << m.maxAcc << " m/s^2, speed " << m.maxSpeed << " m/s). Lower physics.cfl or " << raiseSoundSpeed();
    throw RunError(s.str());
  }
  backend_->finishStep(float(dt), motionBetween(time_, time_ + 0.5 * dt), motionBetween(time_, time_ + dt));
  if (!scene_.damping.empty()) {
    const auto start = std::chrono::steady_clock::now();
    for (const DampingZone& z : scene_.damping) backend_->damp(float(z.xStart), float(z.xEnd), float(z.strength), float(dt));
    if (profiling_) dampWall_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  time_ += dt;
  lastDt_ = dt;
  ++steps_;
  particlesCurrent_ = false;
  if (time_ >= nextSample_ - 1e-12) sample();
}

void Simulation::advanceTo(double target, const std::function<void(const Progress&)>& progress,
                           const std::function<void()>& afterStep) {
  auto last = std::chrono::steady_clock::now();
  if (lastReport_ == std::chrono::steady_clock::time_point{}) lastReport_ = last;
  // wall_ grows after every step, before afterStep: a checkpoint written there (state()) holds
  // the time spent so far, not the time before this call (a resumed run's speed was that of its
  // last segment). What afterStep spends writing is not advancing and does not count.
  auto addWall = [&] {
    const auto now = std::chrono::steady_clock::now();
    wall_ += std::chrono::duration<double>(now - last).count();
    last = now;
  };
  try {
    while (time_ < target - 1e-12) {
      step(target);
      addWall();
      if (afterStep) afterStep();
      if (progress && last - lastReport_ > std::chrono::seconds(1)) {
        lastReport_ = last;
        progress({time_, target, wall_, steps_});
      }
      last = std::chrono::steady_clock::now();
    }
  } catch (...) {
    addWall();  // the time spent until the stop still counts
    throw;
  }
}

void Simulation::setProfiling(bool on) {
  backend_->setPhaseTiming(on);
  profiling_ = on;
  dampWall_ = 0.0;
  sampleWallAtProfileStart_ = sampleWall_;
}

bool Simulation::profile(RunProfile& out) const {
  if (!profiling_ || !backend_->phaseTimes(out.phases)) return false;
  out.dampingSeconds = dampWall_;
  out.samplingSeconds = sampleWall_ - sampleWallAtProfileStart_;
  return true;
}

void Simulation::advanceSteps(long n) {
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < n && time_ < scene_.run.endTime - 1e-12; ++k) step(scene_.run.endTime);
  wall_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

const ParticleSet<2>& Simulation::particles() {
  if (!particlesCurrent_) {
    backend_->download(particles_);
    particlesCurrent_ = true;
  }
  return particles_;
}

std::vector<float> Simulation::pressures() {
  const ParticleSet<2>& ps = particles();
  std::vector<float> p(ps.size());
  for (size_t i = 0; i < ps.size(); ++i) p[i] = pressureFromDensity(ps.rho[i], config_.physics.rho0, config_.physics.B);
  return p;
}

double Simulation::fluidVolume() {
  const ParticleSet<2>& ps = particles();
  double v = 0.0;
  for (size_t i = 0; i < ps.size(); ++i)
    if (ps.type[i] == kParticleFluid) v += constants_.mass / double(ps.rho[i]);
  return v;
}

ParticleSet<2> Simulation::freshParticles() {
  ParticleSet<2> ps = particles_;
  std::fill(ps.pos.begin(), ps.pos.end(), Vec<2>{{NAN, NAN}});
  backend_->download(ps);
  return ps;
}

std::vector<Point2> Simulation::solidDisplacements() const {
  std::vector<Point2> d(scene_.solids.size(), Point2{0.0, 0.0});
  for (size_t s = 0; s < scene_.solids.size(); ++s)
    if (const Motion* mo = scene_.solids[s].motion.get()) d[s] = {mo->x(time_) - mo->x(0.0), mo->z(time_) - mo->z(0.0)};
  if (absorber_) d[absorberSolid_][0] += absorber_->correction(time_);
  return d;
}

void Simulation::sample() {
  const auto start = std::chrono::steady_clock::now();
  std::vector<double> row{time_};
  nextSample_ = (std::floor(time_ / scene_.run.gaugeInterval + 1e-9) + 1.0) * scene_.run.gaugeInterval;
  std::vector<double> levels, pressures;
  // The absorbing piston's gauge is sampled with the others, as one more gauge at the end.
  std::optional<SamplePoints> withPaddle;
  if (absorber_) withPaddle = samplePoints_, withPaddle->gaugeX.push_back(absorber_->gaugeX(time_));
  const SamplePoints& points = withPaddle ? *withPaddle : samplePoints_;
  const bool any = !points.gaugeX.empty() || !points.probeX.empty();
  if (any && !backend_->sample(points, levels, pressures)) {
    const ParticleSet<2>& ps = particles();
    const std::vector<float> p = this->pressures();
    const ParticleSetView view(ps, p, float(constants_.mass));
    std::vector<double> columns = points.gaugeX;
    columns.insert(columns.end(), points.probeX.begin(), points.probeX.end());
    const GaugeIndex index(view.view(), scene_.physics.kernel, constants_.h, columns);
    for (double x : points.gaugeX) levels.push_back(index.waterLevel(x, points.zMin, points.zMax));
    for (size_t k = 0; k < points.probeX.size(); ++k) pressures.push_back(index.probePressure(points.probeX[k], points.probeZ[k]));
  }
  double paddleLevel = 0.0;
  if (absorber_) {
    paddleLevel = levels.back();
    absorber_->measure(time_, paddleLevel);
    levels.pop_back();
  }
  row.insert(row.end(), levels.begin(), levels.end());
  row.insert(row.end(), pressures.begin(), pressures.end());
  if (absorber_) row.push_back(paddleLevel), row.push_back(absorber_->correction(time_));
  samples_.rows.push_back(std::move(row));
  sampleWall_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (absorber_) guardPistonStroke();
}

// The correction must not carry the piston out of the domain (the scene check leaves room for
// a correction as large as the wave itself); a flume that needs more has a wave the piston
// cannot swallow. The samples so far are kept.
void Simulation::guardPistonStroke() const {
  const Solid& piston = scene_.solids[absorberSolid_];
  const double back = piston.shape.min[0] + solidDisplacements()[absorberSolid_][0];
  if (back >= scene_.domainMin[0]) return;
  std::ostringstream s;
  s << "run stopped at t = " << time_ << " s: the absorbing piston '" << piston.name << "' would leave the domain (its back at x "
    << back << " m): its correction reached " << absorber_->correction(time_) << " m. More wave comes back than it can swallow; "
    << "give it more room behind (move the piston and the water downstream) or switch motion.wave.absorption off";
  throw RunError(s.str());
}

}  // namespace sph
