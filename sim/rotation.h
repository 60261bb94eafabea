#pragma once
#include <cmath>

#include "bt/vec2.h"

namespace swarmbt::sim {

/// A rotation by a fixed angle with its cosine and sine computed once: applying it gives
/// exactly bt::Vec2::rotated(angle).
struct Rotation {
  double c = 1.0, s = 0.0;

  Rotation() = default;
  explicit Rotation(double angle_rad) : c(std::cos(angle_rad)), s(std::sin(angle_rad)) {}
  bt::Vec2 operator()(bt::Vec2 v) const { return {c * v.x - s * v.y, s * v.x + c * v.y}; }
  /// The rotation by the opposite angle.
  Rotation inverse() const {
    Rotation r;
    r.c = c;
    r.s = -s;
    return r;
  }
};

/// |v| without std::hypot's overflow guards (the simulator's lengths are metres).
inline double fastLength(bt::Vec2 v) { return std::sqrt(v.x * v.x + v.y * v.y); }

}  // namespace swarmbt::sim
