// The optional model settings of World (sim/model_settings.h, docs/simulator.md "Model
// settings"): the platform wait, the exact group rule. With a setting off each function gives
// exactly SPEC's rule, so a scenario without `<Model>` runs as before, bit for bit.
#include "sim/world.h"

namespace swarmbt::sim {

int World::directGroup(int current, int l, int count, int m) const {
  if (l == 0) return 0;
  if (!model_.exact_group) return count >= m ? l : 0;  // SPEC §8
  // The thesis simulator's rule: a group forms when exactly m robots report l and lasts while
  // at least m do; a surplus robot at a lifting point keeps the others from forming one.
  return (count == m || (current == l && count >= m)) ? l : 0;
}

void World::countPlatformHolds() {
  for (Robot& r : robots_) {
    if (r.state.pgoal == 0.0)
      r.platformHold = 0;
    else if (r.state.group != 0)
      ++r.platformHold;
  }
}

bool World::platformReady(const Robot& r) const { return r.platformHold >= waitSteps_; }

}  // namespace swarmbt::sim
