#pragma once
// The robot-side loop of SPEC §4 and §8 without the simulator: a robot's own sensors fill its
// tree's blackboard before every tick, and its platform and motion votes are read after it.
#include "bt/status.h"
#include "bt/tree.h"
#include "bt/vec2.h"

namespace swarmbt::nodes {

/// What a robot's sensors give its tree before every tick (SPEC §4, Table 7.4). Vectors are
/// polar quantities held as bt::Vec2 in the robot's heading frame (angle 0 = the direction of
/// motion; make them with bt::Vec2::polar(r, angle)). The defaults are what a robot that
/// senses nothing reads.
struct RobotInputs {
  bt::Vec2 vprox{0, 0};  ///< Σ_j (P_j, ∠q_j): the proximity sensors, each P_j in [0, 1]
  bt::Vec2 vattr{1, 0};  ///< Σ (1/(1+r), ∠b) over the neighbours; (1, 0) when none
  bt::Vec2 vrecr{1, 0};  ///< the same over the recruiting neighbours; (1, 0) when none
  bt::Vec2 vhome{1, 0};  ///< (d_nest, ∠b_h) when a nest marker is seen, else east, (1, ∠(−θ))
  bt::Vec2 vlift{1, 0};  ///< (d_lift, ∠b_c) when the platform camera sees the load, else (1, 0)
  double sn = 0;         ///< neighbours
  double sr = 0;         ///< recruiting neighbours
  double sp = 0;         ///< porters of the robot's group (0 when it is in none)
  double sg = 0;         ///< share of its load's lifting points known to be taken, in [0, 1] (0: no load)
};

/// What the tree voted in one tick.
struct RobotVotes {
  double pvote = 0;  ///< > 0 lift, < 0 lower, 0 leave the platform as it is
  bt::Vec2 vvote;    ///< the wanted velocity, heading frame; the robot saturates |vvote| to 1
};

/// Writes the sensor entries (the read-only entries of Table 7.4) of a robot blackboard
/// (nodes/robot_blackboard.h, the blackboard of every tree xml::buildTree makes).
void setInputs(bt::Blackboard& blackboard, const RobotInputs& inputs);
/// Reads pvote and vvote, after a tick.
RobotVotes readVotes(const bt::Blackboard& blackboard);

/// One control step: setInputs, one tick, readVotes. `status` (optional) gets what the root
/// returned. The simulator steps its robots through this function too. Never throws and never
/// allocates.
RobotVotes tickRobot(bt::Tree& tree, const RobotInputs& inputs, bt::Status* status = nullptr);

}  // namespace swarmbt::nodes
