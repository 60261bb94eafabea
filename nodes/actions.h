#pragma once
#include "bt/blackboard.h"
#include "bt/node.h"
#include "bt/random.h"

namespace swarmbt::nodes {

// The actions of Table 7.5 / SPEC §5. Each writes one entry and returns SUCCESS; when the
// write is refused by the one-write-per-tick rule (SPEC §4) it leaves the entry alone and
// returns RUNNING, and simply writes on a later tick.

/// Movcs: d ← i.
class Movcs final : public bt::Node {
 public:
  Movcs(bt::ScalarOut d, double i) : d_(d), i_(i) {}

 protected:
  bt::Status onTick() override;

 private:
  bt::ScalarOut d_;
  double i_;
};

/// Movcv: d ← (1, π·i/128).
class Movcv final : public bt::Node {
 public:
  Movcv(bt::VectorOut d, double i);

 protected:
  bt::Status onTick() override;

 private:
  bt::VectorOut d_;
  bt::Vec2 value_;
};

/// Movpv: d ← (1, ∠s1 + u), u uniform in [−w, w], w = |π·i/128|. A refused write draws nothing.
class Movpv final : public bt::Node {
 public:
  Movpv(bt::VectorOut d, bt::VectorIn s1, double i, bt::Rng& rng);

 protected:
  bt::Status onTick() override;

 private:
  bt::VectorOut d_;
  bt::VectorIn s1_;
  double halfWidth_;
  bt::Rng* rng_;
};

/// Mulas: d ← s1 + f·s2.
class Mulas final : public bt::Node {
 public:
  Mulas(bt::ScalarOut d, bt::ScalarIn s1, double f, bt::ScalarIn s2) : d_(d), s1_(s1), f_(f), s2_(s2) {}

 protected:
  bt::Status onTick() override;

 private:
  bt::ScalarOut d_;
  bt::ScalarIn s1_;
  double f_;
  bt::ScalarIn s2_;
};

/// Mulav: d ← s1 + f·s2, a vector sum.
class Mulav final : public bt::Node {
 public:
  Mulav(bt::VectorOut d, bt::VectorIn s1, double f, bt::VectorIn s2) : d_(d), s1_(s1), f_(f), s2_(s2) {}

 protected:
  bt::Status onTick() override;

 private:
  bt::VectorOut d_;
  bt::VectorIn s1_;
  double f_;
  bt::VectorIn s2_;
};

/// Rotav: d ← s1 + R(s2, π·i/128).
class Rotav final : public bt::Node {
 public:
  Rotav(bt::VectorOut d, bt::VectorIn s1, double i, bt::VectorIn s2);

 protected:
  bt::Status onTick() override;

 private:
  bt::VectorOut d_;
  bt::VectorIn s1_;
  double cos_, sin_;
  bt::VectorIn s2_;
};

}  // namespace swarmbt::nodes
