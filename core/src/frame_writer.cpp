#include "sphflume/frame_writer.hpp"

#include "sphflume/run_errors.hpp"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace sph {

namespace {

// Legacy VTK binary data is big-endian.
template <class T>
void putBigEndian(std::ostream& out, T value) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  for (size_t i = 0; i < sizeof(T); ++i) out.put(char(bytes[sizeof(T) - 1 - i]));
}

}  // namespace

FrameWriter::FrameWriter(std::string folder, FrameList written) : folder_(std::move(folder)), frames_(std::move(written)) {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(folder_) / "frames", ec);
  if (ec) throw OutputError("cannot create the frames folder in '" + folder_ + "': " + ec.message());
}

void FrameWriter::write(double time, const ParticleSet<2>& ps, const std::vector<float>& pressure) {
  std::ostringstream name;
  name << "frames/particles_" << std::setw(5) << std::setfill('0') << frames_.size() << ".vtk";
  const std::string path = (std::filesystem::path(folder_) / name.str()).string();
  std::ofstream out(path, std::ios::binary);
  const size_t n = ps.size();
  out << "# vtk DataFile Version 3.0\nsph-flume particles t=" << time << "\nBINARY\nDATASET POLYDATA\n";
  out << "POINTS " << n << " float\n";
  for (size_t i = 0; i < n; ++i) putBigEndian(out, ps.pos[i][0]), putBigEndian(out, 0.f), putBigEndian(out, ps.pos[i][1]);
  out << "\nVERTICES " << n << " " << 2 * n << "\n";
  for (size_t i = 0; i < n; ++i) putBigEndian(out, int32_t(1)), putBigEndian(out, int32_t(i));
  out << "\nPOINT_DATA " << n << "\nVECTORS Velocity float\n";
  for (size_t i = 0; i < n; ++i) putBigEndian(out, ps.vel[i][0]), putBigEndian(out, 0.f), putBigEndian(out, ps.vel[i][1]);
  out << "\nSCALARS Pressure float 1\nLOOKUP_TABLE default\n";
  for (size_t i = 0; i < n; ++i) putBigEndian(out, pressure[i]);
  out << "\nSCALARS Density float 1\nLOOKUP_TABLE default\n";
  for (size_t i = 0; i < n; ++i) putBigEndian(out, ps.rho[i]);
  out << "\nSCALARS Type int 1\nLOOKUP_TABLE default\n";
  for (size_t i = 0; i < n; ++i) putBigEndian(out, int32_t(ps.type[i]));
  out << "\nSCALARS Part int 1\nLOOKUP_TABLE default\n";
  for (size_t i = 0; i < n; ++i) putBigEndian(out, int32_t(ps.part[i]));
  out << "\n";
  if (!out) throw OutputError("cannot write frame '" + path + "'");
  frames_.emplace_back(time, name.str());
  writeCollection();
}

void FrameWriter::writeCollection() const {
  std::ofstream pvd(std::filesystem::path(folder_) / "particles.pvd");
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (const auto& [t, file] : frames_) pvd << "    <DataSet timestep=\"" << std::setprecision(9) << t << "\" file=\"" << file << "\"/>\n";
  pvd << "  </Collection>\n</VTKFile>\n";
  if (!pvd) throw OutputError("cannot write '" + (std::filesystem::path(folder_) / "particles.pvd").string() + "'");
}

}  // namespace sph
