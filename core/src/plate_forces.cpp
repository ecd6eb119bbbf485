#include "sphflume/plate_forces.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace sph {

std::vector<std::pair<double, double>> plateSpans(const Breakwater& bw) {
  std::vector<std::pair<double, double>> spans;
  for (double z = bw.zBottom; z + bw.plateHeight <= bw.zTop + 1e-9; z += bw.plateHeight + bw.gap) spans.push_back({z, z + bw.plateHeight});
  return spans;
}

std::vector<double> faceProbeHeights(const Breakwater& bw) {
  std::vector<double> z;
  if (bw.faceProbeSpacing <= 0.0) return z;
  const int count = int(std::floor((bw.zTop - bw.zBottom) / bw.faceProbeSpacing + 1e-9)) + 1;
  for (int k = 0; k < count; ++k) z.push_back(bw.zBottom + k * bw.faceProbeSpacing);
  return z;
}

std::string faceProbeName(const Breakwater& bw, size_t row, bool upstream, double z) {
  std::ostringstream name;
  name << bw.name << "_row" << row + 1 << (upstream ? "_up_z" : "_down_z") << std::fixed << std::setprecision(3) << z;
  return name.str();
}

namespace {

// The interpolant's integral from a to b (a <= b) over one linear piece, or the constant end
// value outside the probes.
double pieceIntegral(double za, double pa, double zb, double pb, double a, double b) {
  if (b <= a) return 0.0;
  auto at = [&](double z) { return zb > za ? pa + (pb - pa) * (z - za) / (zb - za) : pa; };
  return 0.5 * (at(a) + at(b)) * (b - a);
}

}  // namespace

double faceForce(const std::vector<double>& z, const std::vector<double>& pressure,
                 const std::vector<std::pair<double, double>>& spans) {
  if (z.empty()) return 0.0;
  std::vector<double> p(pressure.size());
  for (size_t k = 0; k < p.size(); ++k) p[k] = std::isfinite(pressure[k]) ? pressure[k] : 0.0;
  double force = 0.0;
  for (const auto& [from, to] : spans) {
    // Below the first probe and above the last, the end probe's pressure.
    force += p.front() * std::max(0.0, std::min(to, z.front()) - from);
    force += p.back() * std::max(0.0, to - std::max(from, z.back()));
    for (size_t k = 0; k + 1 < z.size(); ++k)
      force += pieceIntegral(z[k], p[k], z[k + 1], p[k + 1], std::max(from, z[k]), std::min(to, z[k + 1]));
  }
  return force;
}

std::vector<RowForces> plateForces(const Scene& sc, const SampleTable& table) {
  std::vector<RowForces> out;
  for (const Breakwater& bw : sc.breakwaters) {
    const std::vector<double> heights = faceProbeHeights(bw);
    if (heights.empty()) continue;
    const auto spans = plateSpans(bw);
    for (size_t r = 0; r < bw.rows.size(); ++r) {
      std::vector<size_t> up, down;
      auto column = [&](bool upstream, double z) {
        const std::string name = faceProbeName(bw, r, upstream, z);
        if (const auto c = table.findColumn(name)) return *c;
        // Not columnIndex's error: it would list the hundreds of columns a breakwater run has.
        throw std::invalid_argument("the samples have no column for the face probe " + name + " of scene " + sc.name +
                                    ": were they written by a run of this scene, with its face probes?");
      };
      for (double z : heights) {
        up.push_back(column(true, z));
        down.push_back(column(false, z));
      }
      RowForces f{bw.name + "_row" + std::to_string(r + 1), {}, {}, {}};
      std::vector<double> pu(heights.size()), pd(heights.size());
      for (const std::vector<double>& sample : table.rows) {
        for (size_t k = 0; k < heights.size(); ++k) pu[k] = sample[up[k]], pd[k] = sample[down[k]];
        f.upstream.push_back(faceForce(heights, pu, spans));
        f.downstream.push_back(faceForce(heights, pd, spans));
        f.net.push_back(f.upstream.back() - f.downstream.back());
      }
      out.push_back(std::move(f));
    }
  }
  if (out.empty()) throw std::invalid_argument("the scene " + sc.name + " has no breakwater with face probes (breakwaters.N.face_probe_spacing)");
  return out;
}

}  // namespace sph
