// The optional model settings of World (sim/model_settings.h, docs/simulator.md "Model
// settings"): the platform wait, the exact group rule, the platform camera's size, the loads'
// turn, the heading from the command. With a setting off each gives exactly SPEC's rule, so a scenario without `<Model>`
// runs as before, bit for bit.
#include "sim/world.h"

#include <cmath>
#include <numbers>

namespace swarmbt::sim {

int World::directGroup(int current, int l, int count, int m) const {
  if (l == 0) return 0;
  if (!model_.exact_group) return count >= m ? l : 0;  // SPEC §8
  // The thesis simulator's rule: a group forms when exactly m robots report l and lasts while
  // at least m do; a surplus robot at a lifting point keeps the others from forming one.
  return (count == m || (current == l && count >= m)) ? l : 0;
}

void World::countPlatformHolds() {
  for (Robot& r : robots_) {
    if (r.state.pgoal == 0.0)
      r.platformHold = 0;
    else if (r.state.group != 0)
      ++r.platformHold;
  }
}

void World::setUpPlatformCamera() {
  const bool spec = model_.camera_length_m == 0 && model_.camera_width_m == 0;
  cameraHalfX_ = model_.camera_length_m > 0 ? model_.camera_length_m / 2 : kPlatformCameraHalf_m;
  cameraHalfY_ = model_.camera_width_m > 0 ? model_.camera_width_m / 2 : kPlatformCameraHalf_m;
  cameraReach_ = spec ? kPlatformCameraHalf_m * std::numbers::sqrt2 : std::hypot(cameraHalfX_, cameraHalfY_);
}

double World::startAngle(const LoadSpec& spec) const {
  return model_.load_turn_rad != 0 ? spec.angle_rad + model_.load_turn_rad : spec.angle_rad;
}

void World::headFromCommand(Robot& r) {
  RobotState& s = r.state;
  // vgoal is the command of the last act stage; none yet, or a zero one, leaves the wheels
  // still, and the thesis simulator then takes the body's orientation for the heading.
  const bt::Vec2 c = s.vgoal;
  const double heading = (c.x != 0 || c.y != 0) ? c.angle() : bt::wrapAngle(s.theta_rad);
  if (r.headingKnown && heading == s.heading_rad) return;
  s.heading_rad = heading;
  r.fromHeading = Rotation(heading);
  r.headingKnown = true;
}

bool World::platformReady(const Robot& r) const { return r.platformHold >= waitSteps_; }

}  // namespace swarmbt::sim
