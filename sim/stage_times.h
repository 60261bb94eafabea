#pragma once

namespace swarmbt::sim {

/// Wall-clock time spent in each stage of the control loop, accumulated over the steps of a
/// World (or an evaluation) when timing is on. Seconds.
struct StageTimes {
  double sense_s = 0;      ///< ray casts, cameras, neighbours, nest, blackboard values
  double control_s = 0;    ///< filling the blackboards and ticking the trees
  double messaging_s = 0;  ///< broadcast, group ids, negotiation
  double act_s = 0;        ///< platforms, joints, velocity targets
  double physics_s = 0;    ///< forces and Box2D steps
  long steps = 0;          ///< control steps timed

  double total_s() const { return sense_s + control_s + messaging_s + act_s + physics_s; }
  StageTimes& operator+=(const StageTimes& o) {
    sense_s += o.sense_s;
    control_s += o.control_s;
    messaging_s += o.messaging_s;
    act_s += o.act_s;
    physics_s += o.physics_s;
    steps += o.steps;
    return *this;
  }
};

}  // namespace swarmbt::sim
