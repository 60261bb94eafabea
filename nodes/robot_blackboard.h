#pragma once
#include <cstddef>
#include <memory>
#include <vector>

#include "bt/blackboard.h"

namespace swarmbt::nodes {

/// The entries of SPEC §4 / Table 7.4 (and sg, issue 15), in this order: the schema's entry i is RobotEntry i,
/// so the simulator fills a blackboard by index without looking up a name.
enum RobotEntry : std::size_t {
  kVprox, kVattr, kVrecr, kVhome, kVlift, kSn, kSr, kSp, kSg,
  kPvote, kVvote, kSzero, kVzero, kSscr, kVscr,
  kRobotEntryCount
};

/// The robot blackboard. Initial values are those of a robot that senses nothing (no obstacle,
/// neighbour, marker or load): vprox = (0, 0); vattr, vrecr, vhome, vlift = (1, 0); counts 0.
/// pvote and vvote are reset to 0 / (0, 0) at the start of every tick and form the
/// once-per-tick group.
const std::vector<bt::EntrySpec>& robotBlackboardSchema();
/// The layout of that schema, made once and shared by every robot's tree.
const std::shared_ptr<const bt::BlackboardLayout>& robotBlackboardLayout();

}  // namespace swarmbt::nodes
