// JSON scene -> validated Scene. Every field is read through FieldReader, which knows its
// path ("physics.kernel"), rejects wrong types and out-of-range values, and reports unknown
// keys with the nearest known name, so a typo never becomes a silent default.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "sphflume/scene.hpp"
#include "sphflume/plate_forces.hpp"

namespace sph {

using nlohmann::json;

namespace {

// Stokes waves hold while the Ursell number H L^2 / d^3 is below 8 pi^2 / 3 (about 26); beyond
// it the waves are cnoidal, and a Biesel (linear or second-order) piston motion no longer fits them.
constexpr double kSecondOrderUrsellLimit = 8.0 * M_PI * M_PI / 3.0;

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string typeName(const json& j) {
  if (j.is_number()) return "a number";
  if (j.is_string()) {  // quoted: --set dp=NaN or dp=1e999 arrive as the strings "NaN", "1e999"
    const std::string s = j.get<std::string>();
    return "the string \"" + (s.size() > 40 ? s.substr(0, 37) + "..." : s) + "\"";
  }
  if (j.is_boolean()) return "true/false";
  if (j.is_array()) return "a list";
  if (j.is_object()) return "an object";
  return "null";
}

class FieldReader {
 public:
  FieldReader(const json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) fail("", "must be an object {...}, got " + typeName(j_));
  }
  ~FieldReader() noexcept(false) {
    if (std::uncaught_exceptions() == 0) rejectUnknownKeys();
  }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw SceneError("scene field '" + at(key) + "' " + what);
  }
  std::string at(const std::string& key) const {
    if (key.empty()) return path_.empty() ? "(top level)" : path_;
    return path_.empty() ? key : path_ + "." + key;
  }
  bool has(const std::string& key) {
    known_.insert(key);
    return j_.contains(key);
  }
  const json& raw(const std::string& key) {
    known_.insert(key);
    if (!j_.contains(key)) fail(key, "is missing");
    return j_.at(key);
  }

  double number(const std::string& key) {
    const json& v = raw(key);
    if (!v.is_number()) fail(key, "must be a number, got " + typeName(v));
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(key, "must be finite");
    return d;
  }
  double number(const std::string& key, double fallback) { return has(key) ? number(key) : fallback; }
  double positive(const std::string& key, double fallback) {
    const double d = number(key, fallback);
    if (!(d > 0.0)) fail(key, "must be positive, got " + fmt(d));
    return d;
  }
  double positive(const std::string& key) {
    const double d = number(key);
    if (!(d > 0.0)) fail(key, "must be positive, got " + fmt(d));
    return d;
  }
  double inRange(const std::string& key, double fallback, double lo, double hi, const std::string& why) {
    const double d = number(key, fallback);
    if (d < lo || d > hi) fail(key, "= " + fmt(d) + " is outside [" + fmt(lo) + ", " + fmt(hi) + "]: " + why);
    return d;
  }
  bool boolean(const std::string& key, bool fallback) {
    if (!has(key)) return fallback;
    const json& v = raw(key);
    if (!v.is_boolean()) fail(key, "must be true or false, got " + typeName(v));
    return v.get<bool>();
  }
  std::string string(const std::string& key) {
    const json& v = raw(key);
    if (!v.is_string()) fail(key, "must be a string, got " + typeName(v));
    return v.get<std::string>();
  }
  std::string string(const std::string& key, const std::string& fallback) { return has(key) ? string(key) : fallback; }
  std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed) {
    const std::string s = string(key, fallback);
    if (std::find(allowed.begin(), allowed.end(), s) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : "|") + a;
      fail(key, "must be one of " + list + ", got \"" + s + "\"");
    }
    return s;
  }
  Point2 point(const std::string& key) { return pointOf(raw(key), at(key)); }
  static Point2 pointOf(const json& v, const std::string& where) {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      throw SceneError("scene field '" + where + "' must be a point [x, z] of two numbers, got " + v.dump());
    Point2 p{v[0].get<double>(), v[1].get<double>()};
    if (!std::isfinite(p[0]) || !std::isfinite(p[1])) throw SceneError("scene field '" + where + "' must be finite");
    return p;
  }
  const json& list(const std::string& key) {
    const json& v = raw(key);
    if (!v.is_array()) fail(key, "must be a list [...], got " + typeName(v));
    return v;
  }
  const json& listOrEmpty(const std::string& key) {
    static const json empty = json::array();
    return has(key) ? list(key) : empty;
  }

 private:
  void rejectUnknownKeys() const {
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (known_.count(it.key())) continue;
      std::string best;
      size_t bestD = 3;
      for (const auto& k : known_) {
        const size_t d = editDistance(it.key(), k);
        if (d < bestD) bestD = d, best = k;
      }
      std::string hint = best.empty() ? "; remove it" : "; did you mean '" + best + "'?";
      std::string knownList;
      for (const auto& k : known_) knownList += (knownList.empty() ? "" : ", ") + k;
      throw SceneError("scene field '" + at(it.key()) + "' is not a known key" + hint + " (known here: " + knownList + ")");
    }
  }

  const json& j_;
  std::string path_;
  std::set<std::string> known_;
};

// The corners of a box or a tank: min and max, max above and to the right of min.
void readCorners(FieldReader& b, Shape& s) {
  s.min = b.point("min");
  s.max = b.point("max");
  if (!(s.max[0] > s.min[0] && s.max[1] > s.min[1])) b.fail("max", "must be above and to the right of min");
}

Shape readShape(FieldReader& r, const std::string& where) {
  Shape s;
  int kinds = 0;
  if (r.has("box")) {
    ++kinds;
    FieldReader b(r.raw("box"), r.at("box"));
    s.kind = Shape::Kind::Box;
    readCorners(b, s);
  }
  if (r.has("tank")) {
    ++kinds;
    FieldReader b(r.raw("tank"), r.at("tank"));
    s.kind = Shape::Kind::Tank;
    readCorners(b, s);
    s.thickness = b.has("thickness") ? b.positive("thickness") : 0.0;
  }
  if (r.has("polygon")) {
    ++kinds;
    const json& pts = r.list("polygon");
    s.kind = Shape::Kind::Polygon;
    for (size_t i = 0; i < pts.size(); ++i) s.polygon.push_back(FieldReader::pointOf(pts[i], r.at("polygon") + "." + std::to_string(i)));
    if (s.polygon.size() < 3) r.fail("polygon", "needs at least 3 points [x, z]");
    double area2 = 0.0;
    for (size_t i = 0; i < s.polygon.size(); ++i) {
      const Point2& a = s.polygon[i];
      const Point2& b = s.polygon[(i + 1) % s.polygon.size()];
      area2 += a[0] * b[1] - b[0] * a[1];
    }
    if (std::fabs(area2) < 1e-12) r.fail("polygon", "has zero area");
  }
  if (r.has("plate")) {
    ++kinds;
    FieldReader b(r.raw("plate"), r.at("plate"));
    s.kind = Shape::Kind::Plate;
    s.from = b.point("from");
    s.to = b.point("to");
    s.thickness = b.positive("thickness");
    if (s.from == s.to) b.fail("to", "must differ from 'from'");
  }
  if (kinds != 1) throw SceneError("scene field '" + where + "' needs exactly one shape: box, polygon, plate or tank");
  return s;
}

void requireInside(const Shape& s, const Scene& sc, const std::string& where) {
  const Point2 lo = s.boundsMin(), hi = s.boundsMax();
  const double eps = 1e-9;
  if (lo[0] < sc.domainMin[0] - eps || lo[1] < sc.domainMin[1] - eps || hi[0] > sc.domainMax[0] + eps ||
      hi[1] > sc.domainMax[1] + eps)
    throw SceneError("scene field '" + where + "' spans x " + fmt(lo[0]) + ".." + fmt(hi[0]) + ", z " + fmt(lo[1]) + ".." +
                     fmt(hi[1]) + " but the domain is x " + fmt(sc.domainMin[0]) + ".." + fmt(sc.domainMax[0]) + ", z " +
                     fmt(sc.domainMin[1]) + ".." + fmt(sc.domainMax[1]) + "; enlarge 'domain' or move the region inside it");
}

void readPhysics(FieldReader& r, Scene& sc) {
  PhysicsSettings& p = sc.physics;
  p.kernel = r.choice("kernel", "wendland", {"cubic", "wendland"}) == "cubic" ? KernelKind::CubicSpline : KernelKind::WendlandC2;
  p.hOverDp = r.inRange("h_over_dp", p.hOverDp, 1.0, 2.5, "h/dp below 1 leaves too few neighbours, above 2.5 wastes work; 1.2-2.1 is usual");
  if (r.has("c0") && r.has("c0_coefficient")) r.fail("c0", "and 'c0_coefficient' are both given; keep one");
  if (r.has("c0")) {
    p.c0 = r.positive("c0");
  } else {
    p.c0Coefficient = r.positive("c0_coefficient", p.c0Coefficient);
  }
  const std::string viscosity = r.choice("viscosity", "artificial", {"artificial", "laminar", "riemann"});
  p.viscosity = viscosity == "laminar" ? ViscosityModel::Laminar : viscosity == "riemann" ? ViscosityModel::Riemann : ViscosityModel::Artificial;
  if (p.viscosity != ViscosityModel::Artificial && r.has("alpha"))
    sc.warnings.push_back(r.at("alpha") + " is not used: physics.viscosity is '" + viscosity + "' (it takes physics.nu)");
  if (p.viscosity == ViscosityModel::Artificial && r.has("nu"))
    sc.warnings.push_back(r.at("nu") + " is not used: physics.viscosity is 'artificial' (it takes physics.alpha)");
  p.alpha = r.inRange("alpha", p.alpha, 0.0, 1.0, "artificial viscosity is usually 0.01-0.1");
  p.nu = r.inRange("nu", p.nu, 0.0, 1.0, "the kinematic viscosity in m^2/s; water is 1e-6");
  if (r.has("delta_sph")) {
    FieldReader d(r.raw("delta_sph"), r.at("delta_sph"));
    const bool enabled = d.boolean("enabled", true);
    const bool renormalized = d.choice("correction", "hydrostatic", {"hydrostatic", "renormalized"}) == "renormalized";
    p.densityDiffusion = !enabled ? DensityDiffusion::Off : renormalized ? DensityDiffusion::Renormalized : DensityDiffusion::Hydrostatic;
    p.deltaCoefficient = d.inRange("coefficient", p.deltaCoefficient, 0.0, 1.0, "delta-SPH uses 0.1 in most work");
  }
  p.gradientCorrection =
      r.choice("kernel_correction", "off", {"off", "symmetric"}) == "symmetric" ? GradientCorrection::Symmetric : GradientCorrection::Off;
  p.cfl = r.inRange("cfl", p.cfl, 1e-3, 1.0, "the time step is CFL * h / c; 0.1-0.3 is usual");
  if (r.has("shifting")) {
    FieldReader sh(r.raw("shifting"), r.at("shifting"));
    p.shifting = sh.boolean("enabled", true);
    p.shiftingCoefficient = sh.inRange("coefficient", p.shiftingCoefficient, 0.0, 10.0, "Lind et al. and DualSPHysics use 2");
    p.shiftingSurfaceDivergence =
        sh.inRange("surface_divergence", p.shiftingSurfaceDivergence, 0.0, 2.0, "div r is 2 in a full 2-D neighbourhood; 1.5 is usual");
  }
  p.boundary = r.choice("boundary", "dbc", {"dbc", "mdbc"}) == "mdbc" ? BoundaryModel::Modified : BoundaryModel::Dynamic;
  p.gravity = r.inRange("gravity", p.gravity, 0.0, 100.0, "gravity in m/s^2 along -z");
  p.rho0 = r.positive("rho0", p.rho0);
}

void readRun(FieldReader& r, Scene& sc) {
  RunSettings& run = sc.run;
  run.endTime = r.positive("end_time", run.endTime);
  run.outputInterval = r.positive("output_interval", run.outputInterval);
  run.gaugeInterval = r.positive("gauge_interval", run.gaugeInterval);
}

void checkResolution(const Scene& sc) {
  const double h = sc.h();
  const double layers = std::ceil(2.0 * h / sc.dp - 1e-9);
  for (size_t i = 0; i < sc.solids.size(); ++i) {
    const Solid& s = sc.solids[i];
    const std::string where = "solids." + std::to_string(i) + " '" + s.name + "'";
    if (s.shape.kind == Shape::Kind::Tank && s.shape.thickness > 0.0 && s.shape.thickness < 2.0 * h - 1e-9)
      throw SceneError("scene field '" + where + ".tank.thickness' = " + fmt(s.shape.thickness) +
                       " is thinner than the kernel support 2h = " + fmt(2 * h) + "; fluid would feel through the wall. Omit it (" +
                       fmt(layers) + " layers of dp are used) or make it >= 2h");
    if (s.shape.kind == Shape::Kind::Plate && s.shape.thickness < 2.0 * sc.dp - 1e-9)
      throw SceneError("scene field '" + where + ".plate.thickness' = " + fmt(s.shape.thickness) + " is less than 2 dp = " +
                       fmt(2 * sc.dp) + ": the particle lattice cannot make it watertight. Use a smaller dp or a thicker plate");
    if (s.shape.kind == Shape::Kind::Plate && s.shape.thickness < 2.0 * h - sc.dp - 1e-9)
      throw SceneError("scene field '" + where + ".plate.thickness' = " + fmt(s.shape.thickness) + " is less than 2h - dp = " +
                       fmt(2 * h - sc.dp) + ": the water on its two faces would interact through it. Use a thicker plate or a "
                       "smaller physics.h_over_dp (now " + fmt(sc.physics.hOverDp) + ")");
    if (s.motion) {
      const Point2 lo = s.shape.boundsMin(), hi = s.shape.boundsMax();
      if (std::min(hi[0] - lo[0], hi[1] - lo[1]) < 2.0 * h - 1e-9)
        throw SceneError("scene field '" + where + "' moves but is thinner than the kernel support 2h = " + fmt(2 * h) +
                         "; make it at least 2h thick so no fluid feels through it");
    }
  }
  for (size_t i = 0; i < sc.fluids.size(); ++i) {
    const Point2 lo = sc.fluids[i].shape.boundsMin(), hi = sc.fluids[i].shape.boundsMax();
    if (std::min(hi[0] - lo[0], hi[1] - lo[1]) < 2.0 * sc.dp)
      throw SceneError("scene field 'fluid." + std::to_string(i) + "' '" + sc.fluids[i].name + "' is less than 2 dp = " +
                       fmt(2 * sc.dp) + " across: too coarse to hold particles. Refine dp or enlarge it");
  }
}

std::shared_ptr<Motion> readMotion(FieldReader& solid, Scene& sc, const Solid& s) {
  FieldReader m(solid.raw("motion"), solid.at("motion"));
  auto motion = std::make_shared<Motion>();
  if (m.has("wave")) {
    if (m.has("x") || m.has("z")) m.fail("wave", "and formulas x/z are both given; keep one");
    FieldReader w(m.raw("wave"), m.at("wave"));
    WaveParameters wave;
    motion->absorbing = w.boolean("absorption", false);
    // Height 0 is a paddle that only absorbs (the wave period tunes it).
    wave.height = motion->absorbing ? w.number("height") : w.positive("height");
    if (wave.height < 0.0) w.fail("height", "must not be negative, got " + fmt(wave.height));
    wave.period = w.positive("period");
    wave.depth = w.positive("depth");
    wave.gravity = sc.physics.gravity;
    const double rampTime = w.number("ramp", 2.0 * wave.period);
    if (rampTime < 0.0) w.fail("ramp", "must not be negative");
    const bool streamFunction = w.choice("theory", "biesel", {"biesel", "stream_function"}) == "stream_function";
    if (streamFunction && w.has("order")) w.fail("order", "applies to theory 'biesel' only; stream_function is nonlinear to all orders");
    if (!streamFunction && w.has("second_harmonic")) w.fail("second_harmonic", "applies to theory 'stream_function' only");
    if (streamFunction && wave.height == 0.0)
      w.fail("height", "= 0 (a paddle that only absorbs) needs theory 'biesel': there is no stream-function wave of height 0");
    const int order =
        int(w.inRange("order", 1, 1, 2, "1: linear (Biesel), 2: with the second-order motion that cancels the free second harmonic"));
    const bool adHocSecond = w.choice("second_harmonic", "wavemaker_theory", {"wavemaker_theory", "ad_hoc"}) == "ad_hoc";
    if (!(sc.physics.gravity > 0.0)) w.fail("", "needs gravity > 0");
    const WavemakerTheory theory = streamFunction ? (adHocSecond ? WavemakerTheory::AdHocUnified : WavemakerTheory::StreamFunction)
                                   : order == 2   ? WavemakerTheory::SecondOrder
                                                  : WavemakerTheory::Linear;
    const double gain = w.inRange("height_gain", 1.0, 0.8, 1.25,
                                  "the piston makes the wave for height x height_gain; a calibration moves it by a few per cent "
                                  "(states/calibrate_wavemaker.py)");
    const double duration = w.number("duration", std::numeric_limits<double>::infinity());
    if (!(duration >= rampTime))
      w.fail("duration", "= " + fmt(duration) + " s must be at least the ramp (" + fmt(rampTime) +
                             " s): the train runs for duration, then ramps down over the ramp; omit it for a train without end");
    if (motion->absorbing && s.shape.kind != Shape::Kind::Box)
      w.fail("absorption", "needs a piston that is a box (its face at box.max[0], the water in front of it)");
    const PistonWave pw = [&] {
      try {
        return PistonWave(wave, rampTime, theory, gain, duration);
      } catch (const std::runtime_error& e) {
        w.fail(gain != 1.0 ? "height_gain" : "height", std::string("cannot be made: ") + e.what());
      }
    }();
    const WaveParameters made = pw.generated();
    const double L = wavelength(made), madeHeight = made.height;
    const std::string what = w.at("height") + (gain != 1.0 ? " x height_gain = " : " = ") + fmt(madeHeight) + " m";
    if (madeHeight > micheLimitHeight(made))
      sc.warnings.push_back(what + " exceeds Miche's breaking limit " + fmt(micheLimitHeight(made)) +
                            " m (H/L <= 0.142 tanh kd, L = " + fmt(L) + " m): the wave will break");
    if (madeHeight > mccowanLimitHeight(made))
      sc.warnings.push_back(what + " exceeds McCowan's limit 0.78 d = " + fmt(mccowanLimitHeight(made)) + " m: the wave will break");
    const double ursell = madeHeight * L * L / (made.depth * made.depth * made.depth);
    if (theory != WavemakerTheory::AdHocUnified && ursell > kSecondOrderUrsellLimit)
      sc.warnings.push_back(w.at("") + ": the Ursell number H L^2 / d^3 = " + fmt(ursell) + " is beyond Stokes theory's range (" +
                            fmt(kSecondOrderUrsellLimit) + "), where a linear or second-order piston motion sheds spurious " +
                            "harmonics. Set theory \"stream_function\" with second_harmonic \"ad_hoc\" (Zhang & Schaffer's " +
                            "shallow-water generation)");
    // An absorbing piston may have to swallow a wave as high as its own (a wall at the far
    // end reflects it all): its correction can reach as far again.
    const double reach = (motion->absorbing ? 2.0 : 1.0) * pw.reach();
    const double behind = s.shape.boundsMin()[0] - sc.domainMin[0];
    if (reach > behind + 1e-9)
      w.fail("height", "needs a piston stroke S = " + fmt(pw.stroke()) + " m, so the piston swings " + fmt(reach) + " m back" +
                           (motion->absorbing ? " (twice its reach: absorption may need as much again)" : "") + ", but there are only " +
                           fmt(behind) + " m behind it inside the domain; move the piston (and the water) " +
                           "downstream by " + fmt(reach - behind) + " m or lower the wave");
    motion->x = [pw](double t) { return pw.displacement(t); };
    motion->wave = pw;
    return motion;
  }
  for (const char* axis : {"x", "z"}) {
    if (!m.has(axis)) continue;
    try {
      Expression e = Expression::parse(m.string(axis));
      (axis[0] == 'x' ? motion->x : motion->z) = [e](double t) { return e(t); };
    } catch (const std::invalid_argument& e) {
      m.fail(axis, std::string("is not a valid formula of t: ") + e.what());
    }
  }
  return motion;
}

void addFaceProbes(Scene& sc, const Breakwater& bw, size_t row) {
  for (const bool upstream : {true, false}) {
    const double x = bw.rows[row] + (upstream ? -1.0 : 1.0) * (0.5 * bw.thickness + 0.5 * sc.dp);
    for (const double z : faceProbeHeights(bw)) sc.probes.push_back({faceProbeName(bw, row, upstream, z), {x, z}});
  }
}

void readBreakwaters(FieldReader& r, Scene& sc) {
  const json& list = r.listOrEmpty("breakwaters");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string where = "breakwaters." + std::to_string(i);
    FieldReader b(list[i], where);
    Breakwater bw;
    bw.name = b.string("name", "breakwater" + std::to_string(i + 1));
    const json& rows = b.list("rows");
    for (size_t k = 0; k < rows.size(); ++k) {
      if (!rows[k].is_number()) b.fail("rows", "must be a list of x positions (m)");
      bw.rows.push_back(rows[k].get<double>());
    }
    if (bw.rows.empty()) b.fail("rows", "is empty: give the x of each row");
    bw.plateHeight = b.positive("plate_height");
    bw.gap = b.positive("gap");
    bw.thickness = b.positive("thickness");
    bw.zBottom = b.number("z_bottom");
    bw.zTop = b.number("z_top");
    bw.runupGauges = b.boolean("runup_gauges", true);
    bw.faceProbeSpacing = b.number("face_probe_spacing", 0.0);
    if (bw.faceProbeSpacing < 0.0 || (bw.faceProbeSpacing > 0.0 && bw.faceProbeSpacing < sc.dp))
      b.fail("face_probe_spacing", "must be 0 (no face probes) or at least dp = " + fmt(sc.dp));
    if (bw.zTop < bw.zBottom + bw.plateHeight) b.fail("z_top", "leaves no room for one plate above z_bottom");
    // Checked before the plates are laid out: a z range far beyond the domain would ask for
    // millions of them.
    if (bw.zBottom < sc.domainMin[1] - 1e-9 || bw.zTop > sc.domainMax[1] + 1e-9)
      b.fail(bw.zTop > sc.domainMax[1] + 1e-9 ? "z_top" : "z_bottom",
             "puts the plates at z " + fmt(bw.zBottom) + ".." + fmt(bw.zTop) + " but the domain is z " + fmt(sc.domainMin[1]) + ".." +
                 fmt(sc.domainMax[1]) + "; enlarge 'domain' or lower the plates");
    if (bw.gap < 3.0 * sc.dp - 1e-9)
      b.fail("gap", "= " + fmt(bw.gap) + " m is narrower than 3 dp = " + fmt(3 * sc.dp) +
                        " m: the flow through it cannot be resolved. Use dp <= " + fmt(bw.gap / 3.0));
    if (bw.thickness < 2.0 * sc.dp - 1e-9)
      b.fail("thickness", "= " + fmt(bw.thickness) + " m is less than 2 dp = " + fmt(2 * sc.dp) +
                              " m: the particle lattice cannot make the plates watertight. Use a smaller dp or thicker plates");
    if (bw.plateHeight < 2.0 * sc.dp - 1e-9)
      b.fail("plate_height", "= " + fmt(bw.plateHeight) + " m is less than 2 dp: refine dp to at most " + fmt(bw.plateHeight / 2.0));
    // The fluid particles on the two faces of a plate sit thickness + dp apart: closer than the
    // kernel's reach 2h they would push on each other through the steel.
    const double reach = 2.0 * sc.h() - sc.dp;
    if (bw.thickness < reach - 1e-9)
      b.fail("thickness", "= " + fmt(bw.thickness) + " m is less than 2h - dp = " + fmt(reach) +
                              " m: the water on the plates' two faces would interact through them. Use thicker plates or a smaller "
                              "physics.h_over_dp (now " + fmt(sc.physics.hOverDp) + ")");
    if (bw.plateHeight < reach - 1e-9)
      b.fail("plate_height", "= " + fmt(bw.plateHeight) + " m is less than 2h - dp = " + fmt(reach) +
                                 " m: the water above and below each plate would interact through it. Use a smaller physics.h_over_dp "
                                 "(now " + fmt(sc.physics.hOverDp) + ") or a smaller dp");
    const auto spans = plateSpans(bw);
    for (size_t k = 0; k < bw.rows.size(); ++k) {
      int plate = 0;
      for (const auto& [from, to] : spans) {
        Solid s;
        s.name = bw.name + "_row" + std::to_string(k + 1) + "_plate" + std::to_string(++plate);
        s.shape.kind = Shape::Kind::Plate;
        s.shape.from = {bw.rows[k], from};
        s.shape.to = {bw.rows[k], to};
        s.shape.thickness = bw.thickness;
        requireInside(s.shape, sc, where + " plate '" + s.name + "'");
        sc.solids.push_back(std::move(s));
      }
      if (bw.faceProbeSpacing > 0.0) addFaceProbes(sc, bw, k);
      if (bw.runupGauges) sc.gauges.push_back({"runup_" + bw.name + "_row" + std::to_string(k + 1), bw.rows[k] - 0.5 * bw.thickness - 2.0 * sc.h()});
    }
    sc.breakwaters.push_back(std::move(bw));
  }
}

void readDamping(FieldReader& r, Scene& sc) {
  const json& list = r.listOrEmpty("damping");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string where = "damping." + std::to_string(i);
    FieldReader d(list[i], where);
    DampingZone z{d.string("name", "damping" + std::to_string(i + 1)), d.number("x_start"), d.number("x_end"), d.positive("strength")};
    if (z.xEnd <= z.xStart) d.fail("x_end", "must be greater than x_start");
    if (z.xStart < sc.domainMin[0] || z.xEnd > sc.domainMax[0]) d.fail("x_start", "the zone must lie inside the domain");
    sc.damping.push_back(z);
  }
}

// Gauge and probe names are the columns of gauges.csv. The scene's own come first (listed
// gauges and probes), then those its breakwaters add, named after the breakwater.
void checkUniqueColumns(const Scene& sc, size_t listedGauges, size_t listedProbes) {
  std::set<std::string> columns{"time"};
  auto fieldOf = [&](const std::string& list, size_t i, size_t listed, const std::string& name) {
    if (i < listed) return list + "." + std::to_string(i) + ".name";
    for (size_t b = 0; b < sc.breakwaters.size(); ++b)
      if (name.find(sc.breakwaters[b].name + "_row") != std::string::npos) return "breakwaters." + std::to_string(b) + ".name";
    return std::string("breakwaters");
  };
  auto add = [&](const std::string& list, size_t i, size_t listed, const std::string& name) {
    if (!columns.insert(name).second)
      throw SceneError("scene field '" + fieldOf(list, i, listed, name) + "' makes the column '" + name +
                       "' a second time (or names it 'time'): give every gauge, probe and breakwater its own name");
  };
  for (size_t i = 0; i < sc.gauges.size(); ++i) add("gauges", i, listedGauges, sc.gauges[i].name);
  for (size_t i = 0; i < sc.probes.size(); ++i) add("probes", i, listedProbes, sc.probes[i].name);
  for (size_t i = 0; i < sc.solids.size(); ++i)
    if (sc.solids[i].motion && sc.solids[i].motion->absorbing)
      for (const std::string& name : absorbingPistonColumns(sc.solids[i].name))
        if (!columns.insert(name).second)
          throw SceneError("scene field 'solids." + std::to_string(i) + ".name': its absorbing piston records the column '" + name +
                           "', which a gauge or probe already has: rename one of them");
}

}  // namespace

std::vector<std::string> absorbingPistonColumns(const std::string& solidName) {
  return {solidName + "_level", solidName + "_correction"};
}

namespace {

const json kEmptyObject = json::object();

Scene buildScene(const json& root, const std::string& source) {
  Scene sc;
  sc.sourcePath = source;
  FieldReader r(root, "");
  sc.name = r.string("name", "scene");
  sc.dp = r.positive("dp");
  {
    FieldReader d(r.raw("domain"), "domain");
    sc.domainMin = d.point("min");
    sc.domainMax = d.point("max");
    if (!(sc.domainMax[0] > sc.domainMin[0] && sc.domainMax[1] > sc.domainMin[1])) d.fail("max", "must be above and to the right of min");
    const double small = std::min(sc.domainMax[0] - sc.domainMin[0], sc.domainMax[1] - sc.domainMin[1]);
    if (sc.dp > small / 4.0)
      r.fail("dp", "= " + fmt(sc.dp) + " is too coarse for a domain " + fmt(small) + " m across; use dp <= " + fmt(small / 4.0));
  }
  {
    FieldReader p(r.has("physics") ? r.raw("physics") : kEmptyObject, "physics");
    readPhysics(p, sc);
  }
  {
    FieldReader p(r.has("run") ? r.raw("run") : kEmptyObject, "run");
    readRun(p, sc);
  }
  const json& fluids = r.list("fluid");
  if (fluids.empty()) r.fail("fluid", "is empty: a scene needs at least one fluid region");
  for (size_t i = 0; i < fluids.size(); ++i) {
    const std::string where = "fluid." + std::to_string(i);
    FieldReader f(fluids[i], where);
    FluidRegion fr;
    fr.name = f.string("name", "fluid_" + std::to_string(i));
    fr.shape = readShape(f, where);
    if (fr.shape.kind == Shape::Kind::Tank || fr.shape.kind == Shape::Kind::Plate) f.fail("", "must be a box or a polygon");
    requireInside(fr.shape, sc, where + " '" + fr.name + "'");
    sc.fluids.push_back(std::move(fr));
  }
  const json& solids = r.listOrEmpty("solids");
  for (size_t i = 0; i < solids.size(); ++i) {
    const std::string where = "solids." + std::to_string(i);
    FieldReader f(solids[i], where);
    Solid s;
    s.name = f.string("name", "solid_" + std::to_string(i));
    s.shape = readShape(f, where);
    if (s.shape.kind == Shape::Kind::Tank && s.shape.thickness == 0.0)
      s.shape.thickness = std::ceil(2.0 * sc.h() / sc.dp - 1e-9) * sc.dp;  // walls as thick as the kernel support
    if (f.has("motion")) s.motion = readMotion(f, sc, s);
    if (s.motion && s.motion->absorbing)
      for (const Solid& other : sc.solids)
        if (other.motion && other.motion->absorbing)
          throw SceneError("scene field '" + where + ".motion.wave.absorption': '" + other.name +
                           "' absorbs already; one absorbing piston per flume");
    sc.solids.push_back(std::move(s));
  }
  const json& gauges = r.listOrEmpty("gauges");
  for (size_t i = 0; i < gauges.size(); ++i) {
    const std::string where = "gauges." + std::to_string(i);
    FieldReader g(gauges[i], where);
    Gauge gauge{g.string("name"), g.number("x")};
    if (gauge.x < sc.domainMin[0] || gauge.x > sc.domainMax[0])
      g.fail("x", "= " + fmt(gauge.x) + " is outside the domain (x " + fmt(sc.domainMin[0]) + ".." + fmt(sc.domainMax[0]) + ")");
    sc.gauges.push_back(gauge);
  }
  const json& probes = r.listOrEmpty("probes");
  for (size_t i = 0; i < probes.size(); ++i) {
    const std::string where = "probes." + std::to_string(i);
    FieldReader g(probes[i], where);
    Probe probe{g.string("name"), g.point("point")};
    if (probe.point[0] < sc.domainMin[0] || probe.point[0] > sc.domainMax[0] || probe.point[1] < sc.domainMin[1] ||
        probe.point[1] > sc.domainMax[1])
      g.fail("point", "[" + fmt(probe.point[0]) + ", " + fmt(probe.point[1]) + "] is outside the domain");
    sc.probes.push_back(probe);
  }
  const size_t listedGauges = sc.gauges.size(), listedProbes = sc.probes.size();
  readBreakwaters(r, sc);
  readDamping(r, sc);
  checkUniqueColumns(sc, listedGauges, listedProbes);
  checkResolution(sc);
  return sc;
}

void applyOverride(json& root, const Override& o) {
  json* node = &root;
  std::stringstream path(o.path);
  std::string part, walked;
  std::vector<std::string> parts;
  while (std::getline(path, part, '.')) parts.push_back(part);
  if (parts.empty() || o.path.empty()) throw SceneError("--set needs key=value with a key such as physics.c0");
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::string& p = parts[i];
    walked += (walked.empty() ? "" : ".") + p;
    const bool last = i + 1 == parts.size();
    if (node->is_array()) {
      char* end = nullptr;
      const long idx = std::strtol(p.c_str(), &end, 10);
      if (*end != '\0' || idx < 0 || size_t(idx) >= node->size())
        throw SceneError("--set " + o.path + ": '" + walked + "' needs an index 0.." + std::to_string(int(node->size()) - 1));
      node = &(*node)[size_t(idx)];
    } else if (node->is_object() || node->is_null()) {
      if (!last && !node->contains(p)) (*node)[p] = json::object();
      node = &(*node)[p];
    } else {
      throw SceneError("--set " + o.path + ": '" + walked + "' is inside a value that is not an object or list");
    }
  }
  json value = json::parse(o.value, nullptr, false);
  *node = value.is_discarded() ? json(o.value) : value;
}

}  // namespace

std::string schemeDescription(const PhysicsSettings& p) {
  std::ostringstream s;
  if (p.viscosity == ViscosityModel::Laminar) {
    s << "laminar viscosity nu " << p.nu << " m^2/s";
  } else if (p.viscosity == ViscosityModel::Riemann) {
    s << "Riemann solver (low-dissipation limiter), laminar viscosity nu " << p.nu << " m^2/s";
  } else {
    s << "artificial viscosity alpha " << p.alpha;
  }
  if (p.densityDiffusion == DensityDiffusion::Off) {
    s << ", no delta-SPH";
  } else {
    s << ", delta-SPH " << p.deltaCoefficient << (p.densityDiffusion == DensityDiffusion::Renormalized ? " (renormalized)" : " (hydrostatic)");
  }
  if (p.gradientCorrection == GradientCorrection::Symmetric) s << ", kernel gradient correction (symmetric)";
  if (p.shifting) {
    s << ", shifting A " << p.shiftingCoefficient << " (free surface below div r " << p.shiftingSurfaceDivergence << ")";
  } else {
    s << ", no shifting";
  }
  s << (p.boundary == BoundaryModel::Modified ? ", mDBC walls" : ", dynamic-boundary walls");
  return s.str();
}

Override parseOverride(const std::string& s) {
  const size_t eq = s.find('=');
  if (eq == std::string::npos || eq == 0) throw SceneError("--set '" + s + "' must have the form key.path=value, e.g. physics.c0=30");
  return {s.substr(0, eq), s.substr(eq + 1)};
}

Scene readSceneText(const std::string& text, const std::vector<Override>& overrides, const std::string& source) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    throw SceneError("scene " + source + " is not valid JSON: " + e.what());
  } catch (const json::out_of_range& e) {  // a number beyond a double, e.g. 1e999: say where it is
    const std::string what = e.what();
    const size_t open = what.find('\''), close = what.rfind('\'');
    const size_t at = open < close ? text.find(what.substr(open + 1, close - open - 1)) : std::string::npos;
    const size_t line = 1 + size_t(std::count(text.begin(), text.begin() + long(std::min(at, text.size())), '\n'));
    const size_t column = at == std::string::npos ? 0 : at - (at == 0 ? 0 : text.rfind('\n', at - 1) + 1) + 1;
    throw SceneError("scene " + source + " is not valid JSON: " + what + " at line " + std::to_string(line) + ", column " +
                     std::to_string(column) + ": a number beyond the range of a double");
  }
  for (const Override& o : overrides) applyOverride(root, o);
  Scene sc = buildScene(root, source);
  sc.resolvedText = root.dump();
  return sc;
}

Scene readScene(const std::string& path, const std::vector<Override>& overrides) {
  std::ifstream in(path);
  if (!in) throw SceneError("scene file '" + path + "' cannot be opened; check the path");
  std::stringstream ss;
  ss << in.rdbuf();
  return readSceneText(ss.str(), overrides, path);
}

}  // namespace sph
