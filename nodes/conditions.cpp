#include "nodes/conditions.h"

#include <cmath>
#include <numbers>

#include "nodes/arg_types.h"

namespace swarmbt::nodes {

double Ifprob::probability(double s1) const { return 1.0 / (1.0 + std::exp(k_ * (l_ - s1))); }

bt::Status Ifprob::onTick() {
  return rng_->uniform() < probability(s1_.get()) ? bt::Status::Success : bt::Status::Failure;
}

Ifsect::Ifsect(bt::VectorIn s1, double i, double j)
    : s1_(s1), centre_(angle8ToRadians(i)), halfWidth_(std::abs(std::numbers::pi * j / 256.0)), nearZero_(j == 0) {}

bt::Status Ifsect::onTick() {
  const bt::Vec2 v = s1_.get();
  const bool short_ = bt::shorterThan(v, 0.1);
  bool ok;
  if (nearZero_)
    ok = short_;
  else
    ok = !short_ && std::abs(bt::wrapAngle(v.angle() - centre_)) < halfWidth_;
  return ok ? bt::Status::Success : bt::Status::Failure;
}

}  // namespace swarmbt::nodes
