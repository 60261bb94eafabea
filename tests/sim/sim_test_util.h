#pragma once
// Helpers of the simulator tests: small placed worlds and scripted steps.
#include <cmath>
#include <numbers>
#include <vector>

#include "sim/scenario.h"
#include "sim/world.h"

namespace swarmbt::sim::testing {

inline constexpr double kPi = std::numbers::pi;

/// The thesis arena and nest with the given loads (ids 1, 2, ... in order).
inline Scenario arenaWith(std::vector<LoadSpec> loads) {
  Scenario s = thesisScenario();
  s.loads = std::move(loads);
  return s;
}

/// A robot's vote in a scripted step: the velocity in the global frame.
struct Vote {
  double pvote = 0;
  bt::Vec2 velocity;  // global frame; converted to the heading frame after sensing
};
/// The votes of all robots after sense(): what a tree would write (heading frame).
inline void setVotes(World& world, const std::vector<Vote>& votes) {
  for (std::size_t i = 0; i < world.robotCount(); ++i) {
    const Vote v = i < votes.size() ? votes[i] : Vote{};
    world.setVote(i, v.pvote, v.velocity.rotated(-world.robot(i).heading_rad));
  }
}
/// One scripted control step: sense, the given votes, communicate, act, physics.
inline void scriptedStep(World& world, const std::vector<Vote>& votes) {
  world.sense();
  setVotes(world, votes);
  world.communicate();
  world.act();
  world.physics();
}

}  // namespace swarmbt::sim::testing
