#pragma once
#include <span>
#include <vector>

#include "bt/vec2.h"

namespace swarmbt::sim {

/// The shape of an n-porter load (SPEC §9) in the load's own frame (metres, origin at the
/// load's centre). Lifting point k sits at angle π/n + 2πk/n on a circle of radius
/// d_lp / (2 sin(π/n)), so neighbouring points are d_lp = 0.65 m apart.
///  - n = 2: the points are (0, ±0.325); the body is a rectangle 0.9 m long (the segment plus
///    a robot radius at each end) along the load's y axis and 1/(3·0.9) m wide, mass 3 kg.
///  - n = 3, 4: the body is a regular n-gon with its vertices in the directions of the
///    lifting points, sized so that its area is (2n − 1)/σ (mass 2n − 1 kg).
struct LoadGeometry {
  int porters = 0;
  std::vector<bt::Vec2> outline;         ///< convex polygon, counter-clockwise
  std::vector<bt::Vec2> lifting_points;  ///< one per porter
  double area_m2 = 0;
  double mass_kg = 0;                    ///< 2n − 1
  double circumradius_m = 0;             ///< largest distance of an outline vertex from the centre
};

/// The geometry for n porters, n in 2..4 (the caller checks the range).
LoadGeometry loadGeometry(int porters);

/// An outline or point moved into the global frame by a pose (x, y, angle).
bt::Vec2 toGlobal(bt::Vec2 local, bt::Vec2 position, double angle_rad);

/// Whether two convex polygons (counter-clockwise, global frame) overlap (separating axes;
/// touching counts as overlap).
bool convexOverlap(std::span<const bt::Vec2> a, std::span<const bt::Vec2> b);

}  // namespace swarmbt::sim
