#pragma once
// The scene model: everything a run needs, already validated. Built from JSON by readScene().
#include <array>
#include <functional>
#include <optional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "expression.hpp"
#include "kernels.hpp"
#include "mdbc.hpp"
#include "physics.hpp"
#include "wave_theory.hpp"

namespace sph {

// A scene that cannot be run; the message names the field and the fix.
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Point2 = std::array<double, 2>;  // (x, z), metres

// A region of the x-z plane.
struct Shape {
  enum class Kind { Box, Polygon, Plate, Tank };
  Kind kind = Kind::Box;
  Point2 min{}, max{};          // Box; Tank (the inner, wetted box)
  std::vector<Point2> polygon;  // Polygon
  Point2 from{}, to{};          // Plate: centre line
  double thickness = 0.0;       // Plate; Tank walls (set from h when not given)
  bool contains(const Point2& p) const;
  double area() const;  // m^2 (a polygon's by the shoelace formula, so a self-crossing one is undercounted)
  Point2 boundsMin() const;
  Point2 boundsMax() const;
  // For p inside the shape, the closest point of each edge of the surface water can reach (the
  // outline; a tank's bed and inner walls): mDBC mirrors a boundary particle across the nearest
  // of them that faces water (generate.cpp).
  std::vector<Point2> nearestSurfacePoints(const Point2& p) const;
};

// Prescribed motion of a solid: displacement from its initial position as functions of t,
// from formulas in the scene or from a piston wave.
struct Motion {
  std::function<double(double)> x = [](double) { return 0.0; };
  std::function<double(double)> z = [](double) { return 0.0; };
  std::optional<PistonWave> wave;  // set when the motion is a piston wavemaker
  // The piston absorbs the waves that come back to it (absorbing_piston.hpp); wave only.
  bool absorbing = false;
};

// The columns an absorbing piston adds to gauges.csv after the probes: the level at its gauge
// ("<name>_level", m) and its correction X_c ("<name>_correction", m), a laboratory's record of
// what the paddle absorbed.
std::vector<std::string> absorbingPistonColumns(const std::string& solidName);

struct FluidRegion {
  std::string name;
  Shape shape;
};

struct Solid {
  std::string name;
  Shape shape;
  std::shared_ptr<const Motion> motion;  // null for a fixed solid
};

struct Gauge {
  std::string name;
  double x = 0.0;
};

struct Probe {
  std::string name;
  Point2 point{};
};

// Fluid velocities relax towards zero across [xStart, xEnd]: the rate grows as the square of
// the distance into the zone, up to strength (1/s) at xEnd and beyond.
struct DampingZone {
  std::string name;
  double xStart = 0.0, xEnd = 0.0, strength = 0.0;
};

// Rows of vertically stacked plates (each plateHeight tall, gap apart, thickness across the
// flow) between zBottom and zTop, one row at each x (the row's centre line). Every plate is a
// solid of its own, named "<name>_row<r>_plate<p>" (r, p from 1; p from the bottom).
struct Breakwater {
  std::string name;
  std::vector<double> rows;
  double plateHeight = 0.0, gap = 0.0, thickness = 0.0, zBottom = 0.0, zTop = 0.0;
  bool runupGauges = true;  // adds "runup_<name>_row<r>" gauges 2h upstream of each row
  // Adds probes "<name>_row<r>_<up|down>_z<z>" every faceProbeSpacing metres over
  // zBottom..zTop, half a dp outside each face (the first fluid lattice column); 0: none.
  double faceProbeSpacing = 0.0;
};

struct PhysicsSettings {
  KernelKind kernel = KernelKind::WendlandC2;
  // h/dp 1.5 and c0 = 20 sqrt(g d): the kernel's gradient sum on a square lattice is within
  // 0.3 % of exact and hydrostatic compression stays near 0.5 %, which keeps still-water
  // pressures within 1 % (README, "Choosing h and c0").
  double hOverDp = 1.5;
  double c0 = 0.0;                     // explicit speed of sound, or 0 to use the coefficient
  double c0Coefficient = 20.0;         // c0 = coefficient * sqrt(g * depth)
  ViscosityModel viscosity = ViscosityModel::Artificial;
  double alpha = 0.01;  // artificial viscosity
  double nu = 1e-6;     // laminar viscosity (m^2/s), water at 20 C
  DensityDiffusion densityDiffusion = DensityDiffusion::Hydrostatic;  // delta-SPH
  GradientCorrection gradientCorrection = GradientCorrection::Off;  // of the pressure force (physics.hpp)
  double deltaCoefficient = 0.1;
  double cfl = 0.2;
  // Particle shifting (physics.hpp, particleShift): off by default, as in the seed's scheme.
  bool shifting = false;
  double shiftingCoefficient = 2.0;        // A of dr = -A h |v| dt grad C (Lind et al. 2012; DualSPHysics uses 2)
  double shiftingSurfaceDivergence = 1.5;  // div r below which a particle counts as free surface (2 inside, 2-D)
  double gravity = 9.81;  // acting along -z
  double rho0 = 1000.0;
  BoundaryModel boundary = BoundaryModel::Dynamic;  // the seed's dynamic boundary, or mDBC (mdbc.hpp)
};

struct RunSettings {
  double endTime = 1.0;
  double outputInterval = 0.1;
  double gaugeInterval = 0.01;
};

struct Scene {
  std::string name;
  std::string sourcePath;
  std::string resolvedText;  // the JSON with the overrides applied; readSceneText of it gives this scene
  double dp = 0.0;
  Point2 domainMin{}, domainMax{};
  std::vector<FluidRegion> fluids;
  std::vector<Solid> solids;
  std::vector<Gauge> gauges;
  std::vector<Probe> probes;
  std::vector<DampingZone> damping;
  std::vector<Breakwater> breakwaters;
  std::vector<std::string> warnings;  // physically doubtful but runnable (e.g. breaking waves)
  PhysicsSettings physics;
  RunSettings run;

  double h() const { return physics.hOverDp * dp; }
};

// The scheme's switches in words, for check, summary.json and the plugin, e.g.
// "artificial viscosity alpha 0.01, delta-SPH 0.1 (hydrostatic), no shifting".
std::string schemeDescription(const PhysicsSettings& physics);

// "a.b.0.c=value": the value is parsed as JSON when it is valid JSON, else taken as a string.
struct Override {
  std::string path;
  std::string value;
};
Override parseOverride(const std::string& keyEqualsValue);

// Reads, overrides and validates; throws SceneError with the field's path and the fix.
Scene readScene(const std::string& path, const std::vector<Override>& overrides = {});
Scene readSceneText(const std::string& jsonText, const std::vector<Override>& overrides = {},
                    const std::string& sourceName = "<text>");

}  // namespace sph
