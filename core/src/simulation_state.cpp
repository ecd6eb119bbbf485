// Taking a run's state and continuing from one (Simulation::state, Simulation::restore).
#include <sstream>

#include "sphflume/simulation.hpp"

namespace sph {

RunState Simulation::state() {
  RunState s;
  s.time = time_;
  s.lastDt = lastDt_;
  s.steps = steps_;
  s.nextSample = nextSample_;
  s.wallSeconds = wall_;
  s.sampleSeconds = sampleWall_;
  s.samples = samples_;
  s.particles.set = particles_;
  s.particles.set.ghost.clear();  // mDBC's ghost offsets follow from the scene (restore)
  backend_->downloadOrdered(s.particles);
  if (absorber_) s.absorber = absorber_->state();
  return s;
}

namespace {

// Why the state's particles are not the ones this scene generated (empty when they are):
// the same count and parts, and each particle of the type and part of its generation index.
std::string particleMismatch(const ParticleSet<2>& generated, const RunState& s) {
  const ParticleSet<2>& ps = s.particles.set;
  const std::vector<unsigned>& ids = s.particles.ids;
  const size_t n = generated.size();
  std::ostringstream why;
  if (ps.size() != n || ps.vel.size() != n || ps.rho.size() != n || ps.type.size() != n || ps.part.size() != n || ids.size() != n ||
      (!s.particles.sortCells.empty() && s.particles.sortCells.size() != n)) {
    why << "it holds " << ps.size() << " particles, the scene makes " << n;
    return why.str();
  }
  if (ps.partNames != generated.partNames) return "its parts (fluid regions and solids) are not the scene's";
  std::vector<bool> seen(n, false);
  for (size_t k = 0; k < n; ++k) {
    const unsigned i = ids[k];
    if (i >= n || seen[i]) return "its particle order is not a permutation of the particles";
    seen[i] = true;
    if (ps.type[k] != generated.type[i] || ps.part[k] != generated.part[i]) {
      why << "its particle " << i << " is not of the type and part the scene gives it ('" << generated.partNames[generated.part[i]] << "')";
      return why.str();
    }
  }
  return {};
}

}  // namespace

void Simulation::restore(const RunState& s) {
  std::string why = particleMismatch(particles_, s);
  if (why.empty() && s.samples.columns != samples_.columns) why = "its gauge and probe columns are not the scene's";
  if (!why.empty()) throw CheckpointError("the checkpoint does not match the scene '" + scene_.name + "': " + why);
  OrderedParticles<2> ordered = s.particles;
  ordered.set.ghost.clear();  // mDBC: each particle's ghost offset, from the scene's generation, in the stored order
  if (!particles_.ghost.empty())
    for (unsigned i : ordered.ids) ordered.set.ghost.push_back(particles_.ghost[i]);
  backend_->uploadOrdered(ordered);
  particlesCurrent_ = false;
  time_ = s.time;
  lastDt_ = s.lastDt;
  steps_ = s.steps;
  nextSample_ = s.nextSample;
  wall_ = s.wallSeconds;
  sampleWall_ = s.sampleSeconds;
  samples_ = s.samples;
  if (absorber_) absorber_->restore(s.absorber);
}

}  // namespace sph
