// Free flight (`<Physics free="direct"/>`, sim/free_flight.h, docs/simulator.md "Free
// robots"): the physics stage when robots that touch nothing are moved by the simulator
// rather than stepped by Box2D, one island each.
#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>

#include "sim/box2d_convert.h"
#include "sim/world.h"

namespace swarmbt::sim {
namespace {

// A disc touches another disc (b2CollideCircles) within 2r of its centre and a wall
// (b2CollidePolygonAndCircle) within r + b2_polygonRadius of the wall's face.
constexpr double kRobotContact_m = 2 * kRobotRadius_m;
constexpr double kWallContact_m = kRobotRadius_m + static_cast<double>(b2_polygonRadius);

// How far two robots can close in within one control step: both at the fastest speed any
// robot has or is driven towards, plus 50 % and 2 cm for pushes and Box2D's position
// correction, plus six standard deviations of three steps of motor-force noise.
double closingMargin(double fastest_mps, double forceNoise_N) {
  const double noise_mps = kPhysicsStepsPerControl * kPhysicsStep_s * 6.0 * forceNoise_N / kRobotMass_kg;
  return 2.0 * 1.5 * (fastest_mps + noise_mps) * kControlPeriod_s + 0.02;
}

}  // namespace

b2Vec2 World::bodyVelocity(const Robot& r) const { return r.inFlight ? r.flight.velocity : r.body->GetLinearVelocity(); }

double World::clearance(std::size_t i) const {
  const bt::Vec2 p = positions_[i];
  const Region a = scenario_.arena();
  const double wall = std::min({p.x - a.xmin_m, a.xmax_m - p.x, p.y - a.ymin_m, a.ymax_m - p.y}) - kWallContact_m;
  double nearest2 = kCameraRange_m * kCameraRange_m;  // near_ holds the robots within r_bcam
  for (const std::uint32_t j : near_.of(i)) {
    const bt::Vec2 d = positions_[j] - p;
    nearest2 = std::min(nearest2, d.x * d.x + d.y * d.y);
  }
  return std::min(wall, std::sqrt(nearest2) - kRobotContact_m);
}

// Before the physics of a control step: a robot flies when it carries nothing and nothing can
// reach it within the step. Box2D's state of a robot that lands is its flight's.
void World::chooseFreeRobots() {
  // near_ and positions_ are of the present poses only right after sense().
  const bool sensed = sensedAt_ == steps_;
  double fastest = 0;
  for (const Robot& r : robots_)
    fastest = std::max({fastest, fastLength(fromB2(bodyVelocity(r))), fastLength(r.state.target_mps)});
  const double margin = closingMargin(fastest, scenario_.noise.force_N);
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& r = robots_[i];
    const double gap = sensed ? clearance(i) : 0.0;
    const bool fly = sensed && r.state.carrying < 0 && gap > margin;
    if (r.inFlight && sensed && gap <= 0.0) ++flightCounts_.overlaps;
    if (fly && !r.inFlight) {
      r.flight = {r.body->GetPosition(), r.body->GetLinearVelocity()};
      r.body->SetEnabled(false);  // out of Box2D's islands, broad phase and contacts
      r.inFlight = true;
    } else if (!fly && r.inFlight) {
      r.body->SetEnabled(true);  // its contacts are found at the start of the next Box2D step
      r.body->SetLinearVelocity(r.flight.velocity);
      r.inFlight = false;
    }
  }
}

void World::physicsWithFreeFlight() {
  chooseFreeRobots();
  const float h = static_cast<float>(kPhysicsStep_s);
  // A flying robot touches nothing and draws its own motor noise, so its three steps are done
  // at once, in one pass over the swarm; they are the very steps it would have made between
  // Box2D's (the same forces from the same velocities, the same draws in the same order).
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& r = robots_[i];
    if (!r.inFlight) continue;
    const float invMass = 1.0f / r.body->GetMass();
    for (int sub = 0; sub < kPhysicsStepsPerControl; ++sub) stepFreeBody(r.flight, toB2(motorForce(i)), h, invMass);
    r.body->SetTransform(r.flight.position, r.body->GetAngle());  // for the ray casts (no proxy to move)
    ++flightCounts_.robot_steps;
  }
  for (int sub = 0; sub < kPhysicsStepsPerControl; ++sub) {
    for (std::size_t i = 0; i < robots_.size(); ++i)
      if (!robots_[i].inFlight) robots_[i].body->ApplyForceToCenter(toB2(motorForce(i)), true);
    world_->Step(h, kVelocityIterations, kPositionIterations);
  }
  ++steps_;
  readPoses();
}

}  // namespace swarmbt::sim
