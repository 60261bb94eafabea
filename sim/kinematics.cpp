#include "sim/kinematics.h"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "sim/constants.h"

namespace swarmbt::sim {
namespace {

// eq 6.2: [v1 v2 v3]ᵀ = A [v v_n ω]ᵀ.
const Eigen::Matrix3d& wheelMatrix() {
  static const Eigen::Matrix3d a = [] {
    const double s = std::sin(std::numbers::pi / 3), c = std::cos(std::numbers::pi / 3);
    const double d = kWheelDistance_m;
    Eigen::Matrix3d m;
    m << -s, c, d,  //
        0.0, -1.0, d,  //
        s, c, d;
    return m;
  }();
  return a;
}

const Eigen::Matrix3d& wheelMatrixInverse() {
  static const Eigen::Matrix3d inv = wheelMatrix().inverse();
  return inv;
}

}  // namespace

std::array<double, 3> wheelSpeeds(bt::Vec2 body_mps, double omega_radps) {
  const Eigen::Vector3d w = wheelMatrix() * Eigen::Vector3d(body_mps.x, body_mps.y, omega_radps);
  return {w[0], w[1], w[2]};
}

bt::Vec2 bodyVelocity(const std::array<double, 3>& wheels_mps) {
  const Eigen::Vector3d v = wheelMatrixInverse() * Eigen::Vector3d(wheels_mps[0], wheels_mps[1], wheels_mps[2]);
  return {v[0], v[1]};
}

bt::Vec2 limitByWheels(bt::Vec2 body_mps) {
  std::array<double, 3> w = wheelSpeeds(body_mps);
  const double largest = std::max({std::abs(w[0]), std::abs(w[1]), std::abs(w[2])});
  if (largest <= kWheelSpeedMax_mps) return body_mps;
  const double scale = kWheelSpeedMax_mps / largest;
  for (double& x : w) x *= scale;
  return bodyVelocity(w);
}

bt::Vec2 targetVelocity(bt::Vec2 goal_global, double theta_rad) {
  return targetVelocity(goal_global, Rotation(-theta_rad));
}

bt::Vec2 targetVelocity(bt::Vec2 goal_global, const Rotation& to_body) {
  const double r = fastLength(goal_global);
  if (r == 0.0) return {};
  const bt::Vec2 unitOrLess = r > 1.0 ? (1.0 / r) * goal_global : goal_global;
  const bt::Vec2 body = to_body(kRobotSpeedMax_mps * unitOrLess);
  return to_body.inverse()(limitByWheels(body));
}

}  // namespace swarmbt::sim
