#pragma once
#include <cmath>
#include <numbers>

namespace swarmbt::bt {

/// Wraps an angle in radians to [-π, π).
inline double wrapAngle(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (a >= -std::numbers::pi && a < std::numbers::pi) return a;
  double w = std::fmod(a + std::numbers::pi, kTwoPi);
  if (w < 0) w += kTwoPi;
  w -= std::numbers::pi;
  return w >= std::numbers::pi ? w - kTwoPi : w;
}

/// A blackboard vector. Stored in Cartesian form so that the sums of SPEC §1 need no
/// conversion; the polar view (r, ∠a) is derived on demand.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  /// (r, ∠a) -> Cartesian. r may be negative (a scaled vector).
  static Vec2 polar(double r, double angle) { return {r * std::cos(angle), r * std::sin(angle)}; }

  double length() const { return std::hypot(x, y); }
  /// Angle in [-π, π); a zero vector has angle 0 (SPEC §1).
  double angle() const { return (x == 0.0 && y == 0.0) ? 0.0 : wrapAngle(std::atan2(y, x)); }
  /// R(v, ∠b) of eq 7.10: the same length, the angle increased by b.
  Vec2 rotated(double b) const {
    const double c = std::cos(b), s = std::sin(b);
    return {c * x - s * y, s * x + c * y};
  }

  friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend Vec2 operator*(double f, Vec2 v) { return {f * v.x, f * v.y}; }
  friend bool operator==(Vec2 a, Vec2 b) = default;
};

/// Whether v.length() < r (r > 0 and normal), decided exactly as std::hypot would decide it
/// but mostly without calling it: x² + y² (relative error under 3e-16, lengths far from the
/// range of under- or overflow aside, which fall on the same side either way) settles every
/// case outside a band of a billionth around r²; only inside it, or for a NaN, is hypot asked.
inline bool shorterThan(Vec2 v, double r) {
  const double squared = v.x * v.x + v.y * v.y, r2 = r * r;
  if (squared < r2 * (1.0 - 1e-9)) return true;
  if (squared > r2 * (1.0 + 1e-9)) return false;
  return v.length() < r;
}

}  // namespace swarmbt::bt
