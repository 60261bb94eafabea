// Deliveries, and the continuous task (Scenario::loads_return, docs/simulator.md "The
// continuous task"): a delivered load is counted and either removed (the thesis' task) or put
// back at once at its start pose, resting, with no porters. The fitness record of a load is of
// its first life: delivered_at and X_final are those of its first delivery, and the coverage
// stops then (world_sensing.cpp).
#include <box2d/box2d.h>

#include "sim/world.h"

namespace swarmbt::sim {

void World::deliver(std::size_t k) {
  Load& l = loads_[k];
  if (l.state.deliveries++ == 0) {
    // Delivered in this step: at its end.
    l.state.delivered_at_s = scoring_ ? static_cast<double>(steps_ + 1 - scoreStart_) / kControlRate_hz : 0.0;
    l.state.position_delivered_m = l.state.position_m;
  }
  if (scenario_.loads_return) {
    respawn(k);
    return;
  }
  world_->DestroyBody(l.body);
  l.body = nullptr;
  l.state.status = LoadStatus::Delivered;
}

void World::respawn(std::size_t k) {
  // Loads collide with walls only, so robots at the start pose are no obstacle: the load
  // reappears over them as it rested there at the start of the run.
  Load& l = loads_[k];
  const LoadSpec& spec = scenario_.loads[k];
  l.state.position_m = {spec.x_m, spec.y_m};
  l.state.angle_rad = startAngle(spec);
  l.state.status = LoadStatus::Resting;
  l.state.porters.clear();
  l.body->SetType(b2_staticBody);  // also zeroes its velocity
  l.body->SetTransform(b2Vec2(static_cast<float>(spec.x_m), static_cast<float>(spec.y_m)),
                       static_cast<float>(startAngle(spec)));
  updateLoadShape(l);
}

}  // namespace swarmbt::sim
