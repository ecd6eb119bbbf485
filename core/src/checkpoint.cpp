#include "sphflume/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "sphflume/code_version.hpp"

namespace sph {

namespace {

constexpr char kMagic[8] = {'S', 'P', 'H', 'F', 'C', 'K', 'P', 'T'};
constexpr size_t kHeaderBytes = sizeof(kMagic) + sizeof(uint32_t) + sizeof(uint64_t);

uint64_t fnv1a(const std::string& bytes) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

// The payload, field by field in a fixed order; numbers as their bytes.
class Writer {
 public:
  template <class T>
  void put(T v) {
    static_assert(std::is_trivially_copyable<T>::value, "plain values only");
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void put(const std::string& s) {
    put(uint64_t(s.size()));
    out_ += s;
  }
  template <class T>
  void put(const std::vector<T>& v) {
    put(uint64_t(v.size()));
    out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void put(const std::vector<std::string>& v) {
    put(uint64_t(v.size()));
    for (const std::string& s : v) put(s);
  }
  const std::string& bytes() const { return out_; }

 private:
  std::string out_;
};

// Reads what Writer wrote; a length past the end is a corrupt file (the hash matched, so
// it was written wrong or forged).
class Reader {
 public:
  Reader(const std::string& bytes, const std::string& path) : in_(bytes), path_(path) {}
  template <class T>
  void get(T& v) {
    take(&v, sizeof v);
  }
  void get(std::string& s) {
    s.resize(count(1));
    take(s.data(), s.size());
  }
  template <class T>
  void get(std::vector<T>& v) {
    v.resize(count(sizeof(T)));
    take(v.data(), v.size() * sizeof(T));
  }
  void get(std::vector<std::string>& v) {
    v.resize(count(sizeof(uint64_t)));
    for (std::string& s : v) get(s);
  }
  void finish() const {
    if (at_ != in_.size()) throw CheckpointError("checkpoint " + path_ + " is corrupt: unread bytes after its last field");
  }

 private:
  size_t count(size_t itemBytes) {
    uint64_t n = 0;
    get(n);
    if (n > (in_.size() - at_) / itemBytes) throw CheckpointError("checkpoint " + path_ + " is corrupt: a field runs past its end");
    return size_t(n);
  }
  void take(void* to, size_t n) {
    if (n > in_.size() - at_) throw CheckpointError("checkpoint " + path_ + " is corrupt: a field runs past its end");
    if (n) std::memcpy(to, in_.data() + at_, n);
    at_ += n;
  }
  const std::string& in_;
  std::string path_;
  size_t at_ = 0;
};

// payload() and fromPayload() list the same fields in the same order.
std::string payload(const Checkpoint& c) {
  Writer w;
  const RunState& s = c.state;
  w.put(c.codeVersion), w.put(c.sceneText), w.put(c.sceneSource), w.put(c.backend);
  w.put(c.checkpointEvery), w.put(uint8_t(c.frames));
  w.put(uint64_t(c.frameFiles.size()));
  for (const auto& [t, file] : c.frameFiles) w.put(t), w.put(file);
  w.put(s.time), w.put(s.lastDt), w.put(int64_t(s.steps)), w.put(s.nextSample), w.put(s.wallSeconds), w.put(s.sampleSeconds);
  w.put(s.samples.columns);
  w.put(uint64_t(s.samples.rows.size()));
  for (const std::vector<double>& row : s.samples.rows) w.put(row);
  const ParticleSet<2>& p = s.particles.set;
  w.put(p.partNames), w.put(p.pos), w.put(p.posLow), w.put(p.vel), w.put(p.rho), w.put(p.type), w.put(p.part), w.put(s.particles.ids), w.put(s.particles.sortCells);
  const AbsorberState& a = s.absorber;
  w.put(a.stillLevel), w.put(a.correction), w.put(a.velocity), w.put(a.lastSample), w.put(a.recent);
  return w.bytes();
}

Checkpoint fromPayload(const std::string& bytes, const std::string& path) {
  Reader r(bytes, path);
  Checkpoint c;
  RunState& s = c.state;
  uint8_t frames = 0;
  uint64_t count = 0;
  r.get(c.codeVersion), r.get(c.sceneText), r.get(c.sceneSource), r.get(c.backend);
  r.get(c.checkpointEvery), r.get(frames);
  c.frames = frames != 0;
  r.get(count);
  for (uint64_t k = 0; k < count; ++k) {
    std::pair<double, std::string> f;
    r.get(f.first), r.get(f.second);
    c.frameFiles.push_back(std::move(f));
  }
  int64_t steps = 0;
  r.get(s.time), r.get(s.lastDt), r.get(steps), r.get(s.nextSample), r.get(s.wallSeconds), r.get(s.sampleSeconds);
  s.steps = long(steps);
  r.get(s.samples.columns);
  r.get(count);
  for (uint64_t k = 0; k < count; ++k) {
    std::vector<double> row;
    r.get(row);
    s.samples.rows.push_back(std::move(row));
  }
  ParticleSet<2>& p = s.particles.set;
  r.get(p.partNames), r.get(p.pos), r.get(p.posLow), r.get(p.vel), r.get(p.rho), r.get(p.type), r.get(p.part), r.get(s.particles.ids), r.get(s.particles.sortCells);
  AbsorberState& a = s.absorber;
  r.get(a.stillLevel), r.get(a.correction), r.get(a.velocity), r.get(a.lastSample), r.get(a.recent);
  r.finish();
  return c;
}

// Data on the disk before the rename, so the new name never points at a half-written file.
void syncFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    if (fd >= 0) ::close(fd);
    throw CheckpointError("cannot write checkpoint " + path + " to disk");
  }
  ::close(fd);
}

}  // namespace

void writeCheckpoint(const Checkpoint& c, const std::string& path) {
  const std::string body = payload(c);
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    const uint32_t version = kCheckpointFormatVersion;
    const uint64_t bytes = body.size(), hash = fnv1a(body);
    out.write(kMagic, sizeof kMagic);
    out.write(reinterpret_cast<const char*>(&version), sizeof version);
    out.write(reinterpret_cast<const char*>(&bytes), sizeof bytes);
    out.write(body.data(), std::streamsize(body.size()));
    out.write(reinterpret_cast<const char*>(&hash), sizeof hash);
    out.close();
    if (!out) throw CheckpointError("cannot write checkpoint " + temporary);
  }
  syncFile(temporary);
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) throw CheckpointError("cannot rename " + temporary + " to " + path + ": " + ec.message());
}

Checkpoint readCheckpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError("no checkpoint " + path + " (a run writes one with --checkpoint-every, or when interrupted)");
  std::stringstream all;
  all << in.rdbuf();
  const std::string file = all.str();
  if (file.size() < sizeof kMagic || std::memcmp(file.data(), kMagic, sizeof kMagic) != 0)
    throw CheckpointError(path + " is not an sph-flume checkpoint (it does not start with SPHFCKPT)");
  if (file.size() < kHeaderBytes) throw CheckpointError("checkpoint " + path + " is truncated: it ends inside its header");
  uint32_t version = 0;
  uint64_t bytes = 0, hash = 0;
  std::memcpy(&version, file.data() + sizeof kMagic, sizeof version);
  std::memcpy(&bytes, file.data() + sizeof kMagic + sizeof version, sizeof bytes);
  if (version != kCheckpointFormatVersion)
    throw CheckpointError("checkpoint " + path + " has format version " + std::to_string(version) + "; this sph-flume (" + codeVersion() +
                          ") reads version " + std::to_string(kCheckpointFormatVersion) + ": resume it with the build that wrote it");
  // Contents and checksum after the header; no sum of the header's length, which may be damaged.
  const uint64_t held = file.size() - kHeaderBytes, needed = sizeof hash;
  if (held < needed || bytes > held - needed)
    throw CheckpointError("checkpoint " + path + " is truncated: its header announces " + std::to_string(bytes) + " bytes of contents, " +
                          std::to_string(held < needed ? 0 : held - needed) + " are there");
  if (bytes < held - needed)
    throw CheckpointError("checkpoint " + path + " is corrupt: " + std::to_string(held - needed - bytes) + " bytes after its end");
  const std::string body = file.substr(kHeaderBytes, bytes);
  std::memcpy(&hash, file.data() + kHeaderBytes + bytes, sizeof hash);
  if (fnv1a(body) != hash) throw CheckpointError("checkpoint " + path + " is corrupt: its checksum does not match its contents");
  return fromPayload(body, path);
}

std::string codeVersion() { return SPHFLUME_CODE_VERSION; }

}  // namespace sph
