#pragma once
// Particle frames as legacy-VTK polydata files (binary, big-endian, as the format requires)
// plus a ParaView .pvd collection, so runs of the command line open in ParaView directly.
// Arrays: Velocity (3-vector, y = 0), Pressure, Density, Type, Part.
#include <string>
#include <vector>

#include "particles.hpp"

namespace sph {

class FrameWriter {
 public:
  explicit FrameWriter(std::string folder);  // creates folder/frames
  // Writes one frame and rewrites folder/particles.pvd to list every frame so far; throws
  // OutputError (run_errors.hpp) when a file cannot be written.
  void write(double time, const ParticleSet<2>& particles, const std::vector<float>& pressure);

 private:
  void writeCollection() const;

  std::string folder_;
  std::vector<std::pair<double, std::string>> frames_;
};

}  // namespace sph
