#pragma once
#include <cstdint>
#include <vector>

#include "sim/scenario.h"
#include "sim/world.h"

namespace swarmbt::sim {

/// Random stream of the robot placement, derived from the run seed (docs/simulator.md).
inline constexpr std::uint64_t kPlacementStream = 0x5053494d504c4143ULL;  // "PSIMPLAC"

/// The scenario's robots placed one after another at uniformly drawn free places of its start
/// region (at least 2R + 0.02 m from those placed before; 10,000 draws at most, then the first
/// free cell of a scan), then θ uniform in [−π, π); drawn from the placement stream of `seed`.
/// The free-place test looks only at the robots near the draw (a grid), so placing N robots
/// costs O(N), with the same draws and results as testing every robot placed before.
std::vector<RobotPlacement> randomPlacement(const Scenario& scenario, std::uint64_t seed);

}  // namespace swarmbt::sim
