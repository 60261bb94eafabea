// robot_loop: the robot side of swarmbt without the simulator (SPEC §4, §8). A controller is read
// and checked once; then, ten times a second, the robot's own sensors fill the tree's inputs,
// the tree is ticked once, and the votes drive the robot. Here the "robot" is a point in a
// 5 m x 5 m arena and its sensors are made up from where it is: a wall nearby shows in vprox,
// a load at the origin in vlift, the nest (the east wall) in vhome.
//
//   robot_loop [TREE]   (default: evolved.xml beside this file)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "nodes/robot_io.h"
#include "xml/controller.h"

namespace {

using swarmbt::bt::Vec2;

constexpr double kPeriod_s = 0.1;      // the control period (SPEC §7)
constexpr double kSpeed_mps = 0.2;     // V_max
constexpr double kHalfArena_m = 2.5;

/// A direction given in the global frame, as the tree sees it: relative to the heading.
Vec2 inHeadingFrame(Vec2 global, double heading_rad) { return Vec2::polar(global.length(), global.angle() - heading_rad); }

/// Made-up sensor readings for a robot at `p` moving along `heading_rad`.
swarmbt::nodes::RobotInputs sense(Vec2 p, double heading_rad, int tick) {
  swarmbt::nodes::RobotInputs in;
  // Proximity: the nearest wall, when closer than 0.15 m to the body (radius 0.125 m).
  const double east = kHalfArena_m - p.x, west = p.x + kHalfArena_m, north = kHalfArena_m - p.y,
               south = p.y + kHalfArena_m;
  const struct { double gap; Vec2 direction; } walls[] = {
      {east, {1, 0}}, {west, {-1, 0}}, {north, {0, 1}}, {south, {0, -1}}};
  for (const auto& w : walls) {
    const double gap = w.gap - 0.125;
    if (gap < 0.15) in.vprox = in.vprox + inHeadingFrame((1.0 - std::max(gap, 0.0) / 0.15) * w.direction, heading_rad);
  }
  // The load at the origin: seen by the platform camera within 0.3 m.
  const Vec2 toLoad = Vec2{0, 0} - p;
  if (toLoad.length() < 0.3) in.vlift = inHeadingFrame(toLoad, heading_rad);
  // The nest: the east wall, seen within 1 m.
  if (east < 1.0) in.vhome = inHeadingFrame({east, 0}, heading_rad);
  else in.vhome = inHeadingFrame({1, 0}, heading_rad);
  // Neighbours come and go.
  in.sn = (tick / 25) % 3;
  in.vattr = in.sn > 0 ? Vec2::polar(0.5, 0.3 * in.sn) : Vec2{1, 0};
  return in;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string file = argc > 1 ? argv[1] : ROBOT_LOOP_TREE;

  // Read and check the controller once: every problem of the file at once, FILE:LINE: PATH: message.
  swarmbt::bt::Diagnostics problems;
  const auto controller = swarmbt::xml::Controller::readFile(file, problems);
  for (const auto& d : problems) std::fprintf(stderr, "%s\n", d.format().c_str());
  if (!controller) return 1;

  // One tree for this robot; its random nodes draw from a generator seeded here.
  const auto tree = controller->build(/*seed=*/42);

  Vec2 position{1.5, -0.5};
  double heading_rad = std::numbers::pi;  // facing west, towards the load
  int lifts = 0;
  for (int tick = 0; tick < 300; ++tick) {  // 30 s at 10 Hz
    swarmbt::bt::Status status{};
    const swarmbt::nodes::RobotVotes votes = swarmbt::nodes::tickRobot(*tree, sense(position, heading_rad, tick), &status);
    if (!std::isfinite(votes.pvote) || !std::isfinite(votes.vvote.x) || !std::isfinite(votes.vvote.y)) {
      std::fprintf(stderr, "robot_loop: tick %d: the tree voted a non-finite value\n", tick);
      return 1;
    }
    if (votes.pvote > 0) ++lifts;
    // The motion vote is in the heading frame, its length saturated to 1.
    const double length = std::min(votes.vvote.length(), 1.0);
    const Vec2 velocity = Vec2::polar(length * kSpeed_mps, votes.vvote.angle() + heading_rad);
    position = position + kPeriod_s * velocity;
    position.x = std::clamp(position.x, -kHalfArena_m + 0.125, kHalfArena_m - 0.125);
    position.y = std::clamp(position.y, -kHalfArena_m + 0.125, kHalfArena_m - 0.125);
    if (velocity.length() > 1e-3) heading_rad = velocity.angle();
    if (tick % 50 == 0)
      std::printf("t %5.1f s  %-7s  pvote %5.1f  vvote [%.3f; %+.3f]  at (%+.3f, %+.3f)\n", tick * kPeriod_s,
                  std::string(swarmbt::bt::toString(status)).c_str(), votes.pvote, votes.vvote.length(),
                  votes.vvote.angle(), position.x, position.y);
  }
  std::printf("robot_loop: %s: 300 ticks, %d lift votes, ended at (%.3f, %.3f)\n", file.c_str(), lifts, position.x,
              position.y);
  return 0;
}
