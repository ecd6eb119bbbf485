#pragma once
// Runs and checkpoints: taking one of a simulation, and a simulation continuing from one
// (the command line's resume and the ParaView source's CheckpointFile).
#include <memory>
#include <vector>

#include "checkpoint.hpp"
#include "scene.hpp"
#include "simulation.hpp"

namespace sph {

// A checkpoint of the simulation now (its scene, backend, code version and state); the
// command line's run options are the caller's to fill in.
Checkpoint checkpointOf(Simulation& sim);

// The checkpoint's scene with overrides (e.g. a later run.end_time), and a warning when
// another build wrote it (a resumed run is then not bit for bit the uninterrupted one).
Scene checkpointScene(const Checkpoint& checkpoint, const std::vector<Override>& overrides = {});

// Throws CheckpointError naming the first field in which scene differs from the checkpoint's,
// beyond run.end_time and run.output_interval (a resumed run may go further or show more frames).
void requireSameScene(const Checkpoint& checkpoint, const Scene& scene);

// A simulation continuing from the checkpoint, with scene (checkpointScene's, or one that
// passes requireSameScene) on the chosen backend. Throws CheckpointError when the scene
// differs, ends before the checkpoint, or the checkpoint's particles are not the scene's.
std::unique_ptr<Simulation> resumeSimulation(const Checkpoint& checkpoint, const Scene& scene, const BackendChoice& choice);

}  // namespace sph
