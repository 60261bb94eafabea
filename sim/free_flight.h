#pragma once
// Free flight (`<Physics free="direct"/>`, docs/simulator.md "Free robots"): a robot that
// carries nothing and is clear of every other robot and wall touches nothing during the next
// control step, so Box2D 2.4 would solve it as an island of one body. Such a robot is
// disabled in Box2D (no island, proxy or contact) and moved here instead, with Box2D's own
// float arithmetic for that island (b2Island::Solve: no gravity, damping or rotation, no
// constraint), so its motion is Box2D's bit for bit. What changes is Box2D's bookkeeping: a
// robot's proxy and contacts are made anew when it lands, which alters when contacts are
// created and so the order in which a pile of several bodies is solved.
#include <box2d/b2_common.h>
#include <box2d/b2_math.h>

namespace swarmbt::sim {

/// A robot's centre and velocity as Box2D holds them.
struct FreeBody {
  b2Vec2 position;
  b2Vec2 velocity;
};

/// What free flight did in a run (tests and benchmarks read it).
struct FreeFlightCounts {
  long robot_steps = 0;  ///< control steps spent in flight, summed over the robots
  /// Control steps that ended with a robot in flight touching another robot or a wall: a
  /// contact the clearance did not foresee, which Box2D, not seeing the robot, did not
  /// resolve (it does from the next step on). 0 on every shipped scenario.
  long overlaps = 0;
};

/// One Box2D step of `h` seconds of a lone body of inverse mass `invMass` under `force`
/// (what ApplyForceToCenter adds to the body's cleared force), as b2Island::Solve computes it.
inline void stepFreeBody(FreeBody& b, b2Vec2 force, float h, float invMass) {
  const b2Vec2 accumulated(0.0f + force.x, 0.0f + force.y);  // m_force after ClearForces and one ApplyForce
  const b2Vec2 total(0.0f + accumulated.x, 0.0f + accumulated.y);  // + gravityScale * mass * (0, 0)
  const float scale = h * invMass;
  b.velocity.x = (b.velocity.x + scale * total.x) * 1.0f;  // * 1 / (1 + h * linearDamping), damping 0
  b.velocity.y = (b.velocity.y + scale * total.y) * 1.0f;
  const b2Vec2 translation(h * b.velocity.x, h * b.velocity.y);
  if (b2Dot(translation, translation) > b2_maxTranslationSquared) {  // Box2D's cap: 2 m a step
    const float ratio = b2_maxTranslation / translation.Length();
    b.velocity.x *= ratio;
    b.velocity.y *= ratio;
  }
  b.position.x = b.position.x + h * b.velocity.x;
  b.position.y = b.position.y + h * b.velocity.y;
}

}  // namespace swarmbt::sim
