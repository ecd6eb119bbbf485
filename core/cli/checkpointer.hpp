#pragma once
// The command line's checkpoints: DIR/checkpoint every so many simulated seconds (at the end
// of the first step past each multiple, so that checkpointing never changes the run), on a
// signal and at the end of a run that checkpoints.
#include <string>

#include "sphflume/frame_writer.hpp"
#include "sphflume/simulation.hpp"

class Checkpointer {
 public:
  // every <= 0: only when write() is called.
  Checkpointer(std::string dir, double every, double startTime);

  double every() const { return every_; }
  std::string path() const;
  // After each step: writes when the run has passed the next multiple of every.
  void afterStep(sph::Simulation& sim, const sph::FrameWriter* frames);
  // Throws sph::CheckpointError when the file cannot be written.
  void write(sph::Simulation& sim, const sph::FrameWriter* frames) const;

 private:
  void scheduleAfter(double t);

  std::string dir_;
  double every_ = 0.0, next_ = 0.0;
};
