#pragma once
#include <span>
#include <vector>

#include "bt/vec2.h"

namespace swarmbt::sim {

/// Porter counts a load may have (SPEC §9; 5..8 since issue 15).
inline constexpr int kMinPorters = 2;
inline constexpr int kMaxPorters = 8;
/// From this porter count on, a load is a frame (below).
inline constexpr int kFramePorters = 5;

/// The shape of an n-porter load (SPEC §9) in the load's own frame (metres, origin at the
/// load's centre). Lifting point k sits at angle π/n + 2πk/n on a circle of radius
/// r_p = d_lp / (2 sin(π/n)), so neighbouring points are d_lp = 0.65 m apart.
///  - n = 2: the points are (0, ±0.325); the body is a rectangle 0.9 m long (the segment plus
///    a robot radius at each end) along the load's y axis and 1/(3·0.9) m wide, mass 3 kg.
///  - n = 3, 4: the body is a regular n-gon with its vertices in the directions of the
///    lifting points, sized so that its area is (2n − 1)/σ (mass 2n − 1 kg).
///  - n = 5..8: a solid n-gon of mass 2n − 1 kg would leave the points outside (n ≥ 7) or
///    0.04 m inside (n = 6), so the body is a regular n-gon *frame*: the region between two
///    concentric n-gons whose vertices (in the directions of the points) lie at r_p ± δ, with
///    δ chosen for the area (2n − 1)/σ (0.17..0.19 m). It is made of n convex quadrilaterals.
struct LoadGeometry {
  int porters = 0;
  std::vector<bt::Vec2> outline;         ///< outer boundary, convex polygon, counter-clockwise
  std::vector<bt::Vec2> hole;            ///< inner boundary of a frame, counter-clockwise (empty: solid)
  std::vector<std::vector<bt::Vec2>> parts;  ///< convex pieces covering the body exactly (solid: {outline})
  std::vector<bt::Vec2> lifting_points;  ///< one per porter
  double area_m2 = 0;
  double mass_kg = 0;                    ///< 2n − 1
  double circumradius_m = 0;             ///< largest distance of an outline vertex from the centre
};

/// The geometry for n porters, n in kMinPorters..kMaxPorters (the caller checks the range).
LoadGeometry loadGeometry(int porters);

/// An outline or point moved into the global frame by a pose (x, y, angle).
bt::Vec2 toGlobal(bt::Vec2 local, bt::Vec2 position, double angle_rad);

/// Whether two convex polygons (counter-clockwise, global frame) overlap (separating axes;
/// touching counts as overlap).
bool convexOverlap(std::span<const bt::Vec2> a, std::span<const bt::Vec2> b);

}  // namespace swarmbt::sim
