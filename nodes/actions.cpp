#include "nodes/actions.h"

#include <cmath>

#include "nodes/arg_types.h"

namespace swarmbt::nodes {
namespace {
bt::Status written(bool ok) { return ok ? bt::Status::Success : bt::Status::Running; }
}  // namespace

bt::Status Movcs::onTick() { return written(d_.write(i_)); }

Movcv::Movcv(bt::VectorOut d, double i) : d_(d), value_(bt::Vec2::polar(1.0, angle8ToRadians(i))) {}

bt::Status Movcv::onTick() { return written(d_.write(value_)); }

Movpv::Movpv(bt::VectorOut d, bt::VectorIn s1, double i, bt::Rng& rng)
    : d_(d), s1_(s1), halfWidth_(std::abs(angle8ToRadians(i))), rng_(&rng) {}

bt::Status Movpv::onTick() {
  if (d_.refused()) return bt::Status::Running;
  const double u = rng_->uniform(-halfWidth_, halfWidth_);
  return written(d_.write(bt::Vec2::polar(1.0, s1_.get().angle() + u)));
}

bt::Status Mulas::onTick() { return written(d_.write(s1_.get() + f_ * s2_.get())); }

bt::Status Mulav::onTick() { return written(d_.write(s1_.get() + f_ * s2_.get())); }

Rotav::Rotav(bt::VectorOut d, bt::VectorIn s1, double i, bt::VectorIn s2)
    : d_(d), s1_(s1), cos_(std::cos(angle8ToRadians(i))), sin_(std::sin(angle8ToRadians(i))), s2_(s2) {}

bt::Status Rotav::onTick() {
  const bt::Vec2 v = s2_.get();
  return written(d_.write(s1_.get() + bt::Vec2{cos_ * v.x - sin_ * v.y, sin_ * v.x + cos_ * v.y}));
}

}  // namespace swarmbt::nodes
