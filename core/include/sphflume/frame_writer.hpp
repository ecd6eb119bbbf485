#pragma once
// Particle frames as legacy-VTK polydata files (binary, big-endian, as the format requires)
// plus a ParaView .pvd collection, so runs of the command line open in ParaView directly.
// Arrays: Velocity (3-vector, y = 0), Pressure, Density, Type, Part.
#include <string>
#include <utility>
#include <vector>

#include "particles.hpp"

namespace sph {

class FrameWriter {
 public:
  using FrameList = std::vector<std::pair<double, std::string>>;  // time, file relative to folder

  // Creates folder/frames; a resumed run passes the frames written before it stopped, which
  // the collection keeps listing and the next frame follows.
  explicit FrameWriter(std::string folder, FrameList written = {});
  // Writes one frame and rewrites folder/particles.pvd to list every frame so far; throws
  // OutputError (run_errors.hpp) when a file cannot be written.
  void write(double time, const ParticleSet<2>& particles, const std::vector<float>& pressure);

  const FrameList& frames() const { return frames_; }

 private:
  void writeCollection() const;

  std::string folder_;
  FrameList frames_;
};

}  // namespace sph
