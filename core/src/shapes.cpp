// Point-in-shape tests and bounds for the scene's regions.
#include <algorithm>
#include <cmath>

#include "sphflume/scene.hpp"

namespace sph {

namespace {

bool insidePolygon(const std::vector<Point2>& poly, const Point2& p) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Point2& a = poly[i];
    const Point2& b = poly[j];
    if ((a[1] > p[1]) != (b[1] > p[1]) && p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0]) in = !in;
  }
  return in;
}

bool insideBox(const Point2& lo, const Point2& hi, const Point2& p) {
  return p[0] >= lo[0] && p[0] <= hi[0] && p[1] >= lo[1] && p[1] <= hi[1];
}

// The closest point to p on each edge of the polyline through corners (closed: back to the first corner).
std::vector<Point2> nearestOnEdges(const std::vector<Point2>& corners, bool closed, const Point2& p) {
  std::vector<Point2> out;
  const size_t edges = closed ? corners.size() : corners.size() - 1;
  for (size_t e = 0; e < edges; ++e) {
    const Point2& a = corners[e];
    const Point2& b = corners[(e + 1) % corners.size()];
    const double ex = b[0] - a[0], ez = b[1] - a[1];
    const double len2 = ex * ex + ez * ez;
    const double t = len2 > 0.0 ? std::clamp(((p[0] - a[0]) * ex + (p[1] - a[1]) * ez) / len2, 0.0, 1.0) : 0.0;
    out.push_back({a[0] + t * ex, a[1] + t * ez});
  }
  return out;
}

}  // namespace

bool Shape::contains(const Point2& p) const {
  switch (kind) {
    case Kind::Box:
      return insideBox(min, max, p);
    case Kind::Polygon:
      return insidePolygon(polygon, p);
    case Kind::Plate: {
      const double dx = to[0] - from[0], dz = to[1] - from[1];
      const double len = std::hypot(dx, dz);
      const double along = ((p[0] - from[0]) * dx + (p[1] - from[1]) * dz) / len;
      const double across = ((p[0] - from[0]) * -dz + (p[1] - from[1]) * dx) / len;
      return along >= 0.0 && along <= len && std::fabs(across) <= 0.5 * thickness;
    }
    case Kind::Tank: {
      // Walls and bed of the given thickness around the open-topped inner box.
      const Point2 lo{min[0] - thickness, min[1] - thickness}, hi{max[0] + thickness, max[1]};
      const bool wetted = p[0] > min[0] && p[0] < max[0] && p[1] > min[1];
      return insideBox(lo, hi, p) && !wetted;
    }
  }
  return false;
}

double Shape::area() const {
  switch (kind) {
    case Kind::Box:
      return (max[0] - min[0]) * (max[1] - min[1]);
    case Kind::Polygon: {
      double twice = 0.0;
      for (size_t i = 0; i < polygon.size(); ++i) {
        const Point2& a = polygon[i];
        const Point2& b = polygon[(i + 1) % polygon.size()];
        twice += a[0] * b[1] - b[0] * a[1];
      }
      return 0.5 * std::fabs(twice);
    }
    case Kind::Plate:
      return std::hypot(to[0] - from[0], to[1] - from[1]) * thickness;
    case Kind::Tank:
      return (max[0] - min[0] + 2.0 * thickness) * (max[1] - min[1] + thickness) - (max[0] - min[0]) * (max[1] - min[1]);
  }
  return 0.0;
}

Point2 Shape::boundsMin() const {
  switch (kind) {
    case Kind::Polygon: {
      Point2 lo = polygon.front();
      for (const Point2& q : polygon) lo = {std::min(lo[0], q[0]), std::min(lo[1], q[1])};
      return lo;
    }
    case Kind::Plate: {
      const double r = 0.5 * thickness;
      return {std::min(from[0], to[0]) - r, std::min(from[1], to[1]) - r};
    }
    case Kind::Tank:
      return {min[0] - thickness, min[1] - thickness};
    case Kind::Box:
      break;
  }
  return min;
}

Point2 Shape::boundsMax() const {
  switch (kind) {
    case Kind::Polygon: {
      Point2 hi = polygon.front();
      for (const Point2& q : polygon) hi = {std::max(hi[0], q[0]), std::max(hi[1], q[1])};
      return hi;
    }
    case Kind::Plate: {
      const double r = 0.5 * thickness;
      return {std::max(from[0], to[0]) + r, std::max(from[1], to[1]) + r};
    }
    case Kind::Tank:
      return {max[0] + thickness, max[1]};
    case Kind::Box:
      break;
  }
  return max;
}

std::vector<Point2> Shape::nearestSurfacePoints(const Point2& p) const {
  switch (kind) {
    case Kind::Box:
      return nearestOnEdges({min, {max[0], min[1]}, max, {min[0], max[1]}}, true, p);
    case Kind::Polygon:
      return nearestOnEdges(polygon, true, p);
    case Kind::Plate: {
      const double dx = to[0] - from[0], dz = to[1] - from[1];
      const double len = std::hypot(dx, dz);
      const double nx = -dz / len * 0.5 * thickness, nz = dx / len * 0.5 * thickness;
      return nearestOnEdges({{from[0] + nx, from[1] + nz}, {to[0] + nx, to[1] + nz}, {to[0] - nx, to[1] - nz}, {from[0] - nx, from[1] - nz}},
                            true, p);
    }
    case Kind::Tank:
      return nearestOnEdges({{min[0], max[1]}, min, {max[0], min[1]}, max}, false, p);
  }
  return {};
}

}  // namespace sph
