#pragma once
#include "bt/blackboard.h"
#include "bt/node.h"
#include "bt/random.h"

namespace swarmbt::nodes {

// The conditions of Table 7.5 / SPEC §5. They never return RUNNING.

/// Ifprob: SUCCESS with probability 1/(1+e^{k(l−s1)}); one draw from the tree's generator per tick.
class Ifprob final : public bt::Node {
 public:
  Ifprob(bt::ScalarIn s1, double k, double l, bt::Rng& rng) : s1_(s1), k_(k), l_(l), rng_(&rng) {}
  /// The probability of SUCCESS for a given s1.
  double probability(double s1) const;

 protected:
  bt::Status onTick() override;

 private:
  bt::ScalarIn s1_;
  double k_, l_;
  bt::Rng* rng_;
};

/// Ifsect: with c = π·i/128 and w = |π·j/256|, SUCCESS iff |wrap(∠s1 − c)| < w and |s1| ≥ 0.1;
/// for j = 0, SUCCESS iff |s1| < 0.1.
class Ifsect final : public bt::Node {
 public:
  Ifsect(bt::VectorIn s1, double i, double j);

 protected:
  bt::Status onTick() override;

 private:
  bt::VectorIn s1_;
  double centre_, halfWidth_;
  bool nearZero_;
};

/// AlwaysSuccess / AlwaysFailure.
class Constant final : public bt::Node {
 public:
  explicit Constant(bt::Status status) : status_(status) {}

 protected:
  bt::Status onTick() override { return status_; }

 private:
  bt::Status status_;
};

}  // namespace swarmbt::nodes
