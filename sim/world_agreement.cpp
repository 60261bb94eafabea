// The flooded group agreement of World (docs/simulator.md, "Flooded agreement"): group ids,
// p_goal and v_goal of the robots whose load agrees by flooding.
#include "sim/world.h"

#include <algorithm>

namespace swarmbt::sim {

bool World::agreesByFlooding(std::size_t i) const {
  const Robot& r = robots_[i];
  if (r.state.platform_up)
    return r.state.carrying >= 0 &&
           scenario_.floods(loads_[static_cast<std::size_t>(r.state.carrying)].state.geometry.porters);
  return r.state.load_seen != 0 && scenario_.floods(r.multiplicity);
}

double World::groupShare(std::size_t i) const {
  const Robot& r = robots_[i];
  const RobotState& s = r.state;
  if (s.platform_up) return 1.0;  // carrying: the whole group is under the load
  const int l = s.load_seen;
  if (l == 0) return 0.0;
  const int m = r.multiplicity;
  int known = 0;
  if (scenario_.floods(m)) {
    known = agreement_.pointsKnown(i, l, r.percept.lifting_point);
  } else if (imperfectMessages_) {  // the same from what arrived (world_noise.cpp)
    known = 1;
    for (const MessageChannel::Received& m : channel_.inbox(i))
      if (m.message.load == l) ++known;
  } else {  // itself and the robots whose previous message reported l
    known = 1;
    for (const std::uint32_t j : heardFrom(i))
      if (robots_[j].messageLoad == l) ++known;
  }
  return static_cast<double>(std::min(known, m)) / m;
}

void World::agreeByFlooding(const std::vector<unsigned char>& flooded, const FloodedAgreement::Hearing& hears) {
  const std::size_t n = robots_.size();
  std::vector<FloodedAgreement::Porter> porters(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!flooded[i]) continue;
    Robot& r = robots_[i];
    const RobotState& s = r.state;
    if (!s.platform_up) {
      r.point = r.percept.lifting_point;  // under a marker: l != 0
      porters[i] = {s.load_seen, r.multiplicity, r.point, s.pvote, s.vvote};
    } else {
      const LoadState& l = loads_[static_cast<std::size_t>(s.carrying)].state;
      porters[i] = {l.id, l.geometry.porters, r.point, s.pvote, s.vvote};
    }
  }
  std::vector<FloodedAgreement::Decision> decisions(n);
  agreement_.step(steps_, porters, hears, decisions);
  for (std::size_t i = 0; i < n; ++i) {
    if (!flooded[i]) continue;
    RobotState& s = robots_[i].state;
    const FloodedAgreement::Decision& d = decisions[i];
    // Platform down: the group is formed exactly while the decided round is complete. With
    // the platform up it is kept (SPEC §8).
    if (!s.platform_up) s.group = d.complete ? s.load_seen : 0;
    if (s.group != 0 && d.complete) {
      s.pgoal = d.pgoal;
      s.vgoal = d.pgoal != 0.0 ? bt::Vec2{} : d.vgoal;
    } else if (s.group != 0) {  // carrying, and a round is missing: everyone holds still
      s.pgoal = 0.0;
      s.vgoal = {};
    } else {
      s.pgoal = s.pvote;
      s.vgoal = s.pvote != 0.0 ? bt::Vec2{} : s.vvote;
    }
  }
}

}  // namespace swarmbt::sim
