#pragma once
// Checkpoint files: everything `sphflume resume` and the ParaView source need to continue a
// run exactly where it stopped. Binary, floats stored bit for bit:
//   "SPHFCKPT", u32 format version, u64 payload bytes, payload, u64 FNV-1a hash of the payload
// (little-endian). Written to a temporary file renamed into place, so a crash mid-write
// leaves the previous checkpoint.
#include <string>
#include <utility>
#include <vector>

#include "run_state.hpp"

namespace sph {

constexpr unsigned kCheckpointFormatVersion = 3;  // 2: the positions' compensation (posLow); 3: the absorbing piston's state

struct Checkpoint {
  std::string codeVersion;  // the sph-flume build that wrote it (codeVersion())
  std::string sceneText;    // the scene as resolved: JSON with every override applied
  std::string sceneSource;  // the file it was read from (for messages)
  std::string backend;      // the backend that computed it ("cpu", "cuda")
  // How the command line ran it, so that `resume` goes on alike.
  double checkpointEvery = 0.0;  // simulated seconds between checkpoints (0: on a signal only)
  bool frames = false;
  std::vector<std::pair<double, std::string>> frameFiles;  // frames written so far (FrameWriter)
  RunState state;
};

// Throws CheckpointError naming the file when it cannot be written.
void writeCheckpoint(const Checkpoint& checkpoint, const std::string& path);
// Throws CheckpointError naming the file and the problem: missing, not a checkpoint, another
// format version, truncated, corrupt.
Checkpoint readCheckpoint(const std::string& path);

// This build's version, e.g. "0.1 (46a2187)", the git revision at build time.
std::string codeVersion();

}  // namespace sph
