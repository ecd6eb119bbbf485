#include "checkpointer.hpp"

#include <cmath>
#include <filesystem>

#include "sphflume/resume.hpp"

Checkpointer::Checkpointer(std::string dir, double every, double startTime) : dir_(std::move(dir)), every_(every) {
  scheduleAfter(startTime);
}

std::string Checkpointer::path() const { return (std::filesystem::path(dir_) / "checkpoint").string(); }

void Checkpointer::scheduleAfter(double t) {
  if (every_ > 0) next_ = (std::floor(t / every_ + 1e-9) + 1.0) * every_;
}

void Checkpointer::afterStep(sph::Simulation& sim, const sph::FrameWriter* frames) {
  if (every_ <= 0 || sim.time() < next_ - 1e-12) return;
  write(sim, frames);
  scheduleAfter(sim.time());
}

void Checkpointer::write(sph::Simulation& sim, const sph::FrameWriter* frames) const {
  sph::Checkpoint c = sph::checkpointOf(sim);
  c.checkpointEvery = every_;
  c.frames = frames != nullptr;
  if (frames) c.frameFiles = frames->frames();
  sph::writeCheckpoint(c, path());
}
