#include "nodes/robot_io.h"

#include "nodes/robot_blackboard.h"

namespace swarmbt::nodes {

void setInputs(bt::Blackboard& bb, const RobotInputs& in) {
  bb.vector(kVprox) = in.vprox;
  bb.vector(kVattr) = in.vattr;
  bb.vector(kVrecr) = in.vrecr;
  bb.vector(kVhome) = in.vhome;
  bb.vector(kVlift) = in.vlift;
  bb.scalar(kSn) = in.sn;
  bb.scalar(kSr) = in.sr;
  bb.scalar(kSp) = in.sp;
  bb.scalar(kSg) = in.sg;
}

RobotVotes readVotes(const bt::Blackboard& bb) { return {bb.scalar(kPvote), bb.vector(kVvote)}; }

RobotVotes tickRobot(bt::Tree& tree, const RobotInputs& inputs, bt::Status* status) {
  setInputs(tree.blackboard(), inputs);
  const bt::Status s = tree.tick();
  if (status) *status = s;
  return readVotes(tree.blackboard());
}

}  // namespace swarmbt::nodes
