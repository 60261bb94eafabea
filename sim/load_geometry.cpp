#include "sim/load_geometry.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "sim/constants.h"

namespace swarmbt::sim {

LoadGeometry loadGeometry(int porters) {
  LoadGeometry g;
  g.porters = porters;
  const int n = porters;
  g.mass_kg = 2.0 * n - 1.0;
  g.area_m2 = g.mass_kg / kLoadDensity_kgpm2;
  const double pi = std::numbers::pi;
  const double pointRadius = kLiftingPointSpacing_m / (2.0 * std::sin(pi / n));
  for (int k = 0; k < n; ++k)
    g.lifting_points.push_back(bt::Vec2::polar(pointRadius, pi / n + 2.0 * pi * k / n));
  if (n == 2) {
    const double length = kLiftingPointSpacing_m + 2.0 * kRobotRadius_m;
    const double width = g.area_m2 / length;
    const double hx = width / 2, hy = length / 2;
    g.outline = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
    g.lifting_points = {{0.0, -pointRadius}, {0.0, pointRadius}};  // exact zeros in x
  } else if (n < kFramePorters) {
    // Area of a regular n-gon of circumradius r: (n/2) r² sin(2π/n).
    const double r = std::sqrt(2.0 * g.area_m2 / (n * std::sin(2.0 * pi / n)));
    for (int k = 0; k < n; ++k) g.outline.push_back(bt::Vec2::polar(r, pi / n + 2.0 * pi * k / n));
  } else {
    // Frame between circumradii r_p ± δ: area (n/2) sin(2π/n) ((r_p + δ)² − (r_p − δ)²)
    // = 2 n sin(2π/n) r_p δ.
    const double delta = g.area_m2 / (2.0 * n * std::sin(2.0 * pi / n) * pointRadius);
    for (int k = 0; k < n; ++k) {
      g.outline.push_back(bt::Vec2::polar(pointRadius + delta, pi / n + 2.0 * pi * k / n));
      g.hole.push_back(bt::Vec2::polar(pointRadius - delta, pi / n + 2.0 * pi * k / n));
    }
    for (int k = 0; k < n; ++k) {
      const int next = (k + 1) % n;
      g.parts.push_back({g.hole[k], g.outline[k], g.outline[next], g.hole[next]});  // counter-clockwise
    }
  }
  if (g.parts.empty()) g.parts.push_back(g.outline);
  for (const bt::Vec2& v : g.outline) g.circumradius_m = std::max(g.circumradius_m, v.length());
  return g;
}

bt::Vec2 toGlobal(bt::Vec2 local, bt::Vec2 position, double angle_rad) {
  return position + local.rotated(angle_rad);
}

namespace {
// Whether some edge normal of `a` separates the two polygons.
bool separatedByEdgeOf(std::span<const bt::Vec2> a, std::span<const bt::Vec2> b) {
  const std::size_t n = a.size();
  for (std::size_t i = 0; i < n; ++i) {
    const bt::Vec2 p = a[i], q = a[(i + 1) % n];
    const bt::Vec2 normal{q.y - p.y, p.x - q.x};  // outward for counter-clockwise order
    double minB = std::numeric_limits<double>::infinity();
    for (const bt::Vec2& v : b) minB = std::min(minB, normal.x * (v.x - p.x) + normal.y * (v.y - p.y));
    if (minB > 0) return true;
  }
  return false;
}
}  // namespace

bool convexOverlap(std::span<const bt::Vec2> a, std::span<const bt::Vec2> b) {
  return !separatedByEdgeOf(a, b) && !separatedByEdgeOf(b, a);
}

}  // namespace swarmbt::sim
