#pragma once
#include <array>

#include "bt/vec2.h"
#include "sim/rotation.h"

namespace swarmbt::sim {

/// Linear wheel speeds (m/s) of eq 6.2 for a body-frame velocity (v, v_n) (m/s) and angular
/// velocity ω (rad/s; always 0 for swarmbt's robots).
std::array<double, 3> wheelSpeeds(bt::Vec2 body_mps, double omega_radps = 0.0);

/// The inverse of eq 6.2: the body-frame velocity (v, v_n) that gives these wheel speeds.
bt::Vec2 bodyVelocity(const std::array<double, 3>& wheels_mps);

/// SPEC §7 actuation: the body-frame velocity through eq 6.2, scaled down uniformly when a
/// wheel would exceed v_max = 0.17 m/s, and back through the inverse.
bt::Vec2 limitByWheels(bt::Vec2 body_mps);

/// The whole actuation chain for a goal vector in the global frame: |v_goal| saturated to 1,
/// times V_max, into the body frame of compass orientation θ, limited by the wheels, back to
/// the global frame (m/s).
bt::Vec2 targetVelocity(bt::Vec2 goal_global, double theta_rad);
/// The same with the rotation into the body frame (by −θ) given.
bt::Vec2 targetVelocity(bt::Vec2 goal_global, const Rotation& to_body);

}  // namespace swarmbt::sim
