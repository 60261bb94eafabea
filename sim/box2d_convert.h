#pragma once
// Between the simulator's double vectors and Box2D's float ones (the world files share these).
#include <box2d/b2_math.h>

#include "bt/vec2.h"

namespace swarmbt::sim {

inline b2Vec2 toB2(bt::Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }
inline bt::Vec2 fromB2(b2Vec2 v) { return {static_cast<double>(v.x), static_cast<double>(v.y)}; }

}  // namespace swarmbt::sim
