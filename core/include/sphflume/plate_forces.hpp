#pragma once
// Horizontal forces on the plates of a breakwater row, per metre of flume width, from the
// face probes that a scene's breakwater puts half a dp off each face (scene.hpp,
// Breakwater::faceProbeSpacing): the pressure between two probes is taken as linear and
// integrated over the plates' own heights only (a gap carries no force).
#include <string>
#include <utility>
#include <vector>

#include "sample_table.hpp"
#include "scene.hpp"

namespace sph {

// The z range [from, to] of each plate of a breakwater row, from the bottom up.
std::vector<std::pair<double, double>> plateSpans(const Breakwater& bw);

// The heights of a row's face probes, and the name a probe gets in the gauges table.
std::vector<double> faceProbeHeights(const Breakwater& bw);
std::string faceProbeName(const Breakwater& bw, size_t row, bool upstream, double z);

// The integral over the spans of the linear interpolant through (z[k], pressure[k]) (z
// ascending), held constant beyond the first and last probe. A dry probe (NaN) counts as
// zero gauge pressure: air pushes on neither face.
double faceForce(const std::vector<double>& z, const std::vector<double>& pressure,
                 const std::vector<std::pair<double, double>>& spans);

// One row's forces at each time of the table (N/m). Positive upstream pushes downstream
// (towards +x); net = upstream - downstream, as the ParaView plate filter reports it.
struct RowForces {
  std::string name;  // "<breakwater>_row<r>"
  std::vector<double> upstream, downstream, net;
};

// Every row of every breakwater of the scene. Throws std::invalid_argument when the scene has
// no breakwater with face probes, or the table lacks a probe the scene defines (it names it).
std::vector<RowForces> plateForces(const Scene& sc, const SampleTable& table);

}  // namespace sph
