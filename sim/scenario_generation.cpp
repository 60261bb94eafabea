#include "sim/scenario_generation.h"

#include <cmath>
#include <numbers>

#include "bt/random.h"
#include "sim/load_geometry.h"

namespace swarmbt::sim {

std::vector<bt::Vec2> wallMarkers(const Scenario& s, const NestWallSpec& wall) {
  const Region a = s.arena();
  std::vector<bt::Vec2> out;
  if (!(wall.spacing_m > 0)) return out;
  const double centre = (wall.from_m + wall.to_m) / 2;
  const int count = static_cast<int>(std::floor((wall.to_m - wall.from_m) / wall.spacing_m + 1e-9));
  for (int i = 0; i < count; ++i) {
    const double along = centre + (i - (count - 1) / 2.0) * wall.spacing_m;
    switch (wall.side) {
      case WallSide::West: out.push_back({a.xmin_m, along}); break;
      case WallSide::East: out.push_back({a.xmax_m, along}); break;
      case WallSide::South: out.push_back({along, a.ymin_m}); break;
      case WallSide::North: out.push_back({along, a.ymax_m}); break;
    }
  }
  return out;
}

std::vector<LoadSpec> gridLoads(const LoadGridSpec& g) {
  std::vector<LoadSpec> out;
  const double w = (g.region.xmax_m - g.region.xmin_m) / g.columns, h = (g.region.ymax_m - g.region.ymin_m) / g.rows;
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.columns; ++c) {
      LoadSpec l;
      l.porters = g.porters[out.size() % g.porters.size()];
      l.x_m = g.region.xmin_m + (c + 0.5) * w;
      l.y_m = g.region.ymin_m + (r + 0.5) * h;
      l.angle_rad = g.angle_rad;
      out.push_back(l);
    }
  return out;
}

int scatterLoads(const LoadScatterSpec& sc, const Scenario& s, std::vector<LoadSpec>& loads) {
  bt::Rng rng(bt::Rng::derive(sc.seed, kLoadScatterStream + sc.ordinal));
  const Region a = s.arena();
  // One geometry per porter count the scenario reader accepts (2..8), frames included; a
  // count outside it (never passed by the reader) places nothing.
  std::vector<LoadGeometry> geometry;
  for (int n = kMinPorters; n <= kMaxPorters; ++n) geometry.push_back(loadGeometry(n));
  auto geometryOf = [&](int porters) -> const LoadGeometry* {
    return porters >= kMinPorters && porters <= kMaxPorters ? &geometry[static_cast<std::size_t>(porters - kMinPorters)]
                                                            : nullptr;
  };
  std::vector<double> radii;  // of the loads already there, whatever their porter count
  for (const LoadSpec& l : loads) radii.push_back(geometryOf(l.porters) ? geometryOf(l.porters)->circumradius_m : 0.0);
  for (int k = 0; k < sc.count; ++k) {
    LoadSpec l;
    l.porters = sc.porters[static_cast<std::size_t>(k) % sc.porters.size()];
    const LoadGeometry* known = geometryOf(l.porters);
    if (known == nullptr) return k;
    const LoadGeometry& g = *known;
    bool placed = false;
    for (int draw = 0; draw < kScatterDraws && !placed; ++draw) {
      l.x_m = rng.uniform(sc.region.xmin_m, sc.region.xmax_m);
      l.y_m = rng.uniform(sc.region.ymin_m, sc.region.ymax_m);
      l.angle_rad = sc.random_angle ? rng.uniform(-std::numbers::pi, std::numbers::pi) : sc.angle_rad;
      placed = true;
      for (const bt::Vec2& v : g.outline) {
        const bt::Vec2 p = toGlobal(v, {l.x_m, l.y_m}, l.angle_rad);
        placed = placed && p.x > a.xmin_m && p.x < a.xmax_m && p.y > a.ymin_m && p.y < a.ymax_m;
      }
      for (std::size_t j = 0; j < loads.size() && placed; ++j) {
        const double dx = loads[j].x_m - l.x_m, dy = loads[j].y_m - l.y_m;
        const double apart = radii[j] + g.circumradius_m + sc.gap_m;
        placed = dx * dx + dy * dy >= apart * apart;
      }
    }
    if (!placed) return k;
    loads.push_back(l);
    radii.push_back(g.circumradius_m);
  }
  return sc.count;
}

}  // namespace swarmbt::sim
