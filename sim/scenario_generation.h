#pragma once
// Scenario elements that stand for many markers or loads (docs/simulator.md, "Large
// scenarios"): nest markers along a wall, loads on a grid, loads scattered at random free
// places. scenario.cpp reads them; these functions make the markers and loads. Everything
// random takes an explicit seed.
#include <cstdint>
#include <vector>

#include "bt/vec2.h"
#include "sim/scenario.h"

namespace swarmbt::sim {

enum class WallSide { West, East, South, North };

/// `<Nest><Wall side=".." spacing=".." from=".." to=".."/></Nest>`: markers on one wall of the
/// arena, `spacing_m` apart and centred on the segment [from, to] of the wall (coordinates along
/// it: y for east and west, x for south and north): floor(length / spacing) of them, so each is
/// at least spacing/2 inside the segment's ends. The whole east wall of a 5 m arena at spacing 1
/// gives the five default markers.
struct NestWallSpec {
  WallSide side = WallSide::East;
  double spacing_m = 1.0;
  double from_m = 0, to_m = 0;  ///< the segment; the caller sets it (default: the whole wall)
};
std::vector<bt::Vec2> wallMarkers(const Scenario& arena, const NestWallSpec& wall);

/// `<LoadGrid>`: one load at the centre of each of columns x rows equal cells of a region,
/// row by row from the south (ymin), west to east within a row; load k gets porters[k mod size].
struct LoadGridSpec {
  std::vector<int> porters{2};
  int columns = 1, rows = 1;
  Region region;
  double angle_rad = 0;
};
std::vector<LoadSpec> gridLoads(const LoadGridSpec& grid);

/// `<LoadScatter>`: `count` loads with centres drawn uniformly in a region, one after another;
/// a draw is kept when the whole load is inside the arena and its circumscribed circle is at
/// least `gap_m` from the circumscribed circle of every load already in `loads` (so no two
/// loads overlap). Load k gets porters[k mod size] and the angle, or an angle uniform in
/// [−π, π) drawn after its centre. Draws come from Rng(derive(seed, kLoadScatterStream + ordinal)),
/// ordinal = how many <LoadScatter> came before it.
struct LoadScatterSpec {
  std::vector<int> porters{2};
  int count = 1;
  Region region;
  double angle_rad = 0;
  bool random_angle = false;
  double gap_m = 0.1;
  std::uint64_t seed = 1;
  std::uint64_t ordinal = 0;
};
inline constexpr std::uint64_t kLoadScatterStream = 0x4c4f414453434154ULL;  // "LOADSCAT"
inline constexpr int kScatterDraws = 10000;  ///< draws per load before giving up
/// Appends the scattered loads to `loads`; returns how many it placed: fewer than `count` when
/// kScatterDraws draws in a row found no free place (the caller reports it).
int scatterLoads(const LoadScatterSpec& scatter, const Scenario& arena, std::vector<LoadSpec>& loads);

}  // namespace swarmbt::sim
