#pragma once
#include <array>

#include "bt/vec2.h"
#include "sim/constants.h"

namespace swarmbt::sim {

/// What one robot senses at the start of a control step, and the blackboard values made from
/// it (SPEC §4, §7). Blackboard vectors are in the heading frame; the rest is raw.
struct Percept {
  std::array<double, kProxSensors> proximity{};  ///< P_j in [0, 1], sensor j at ∠q_j = πj/8

  bt::Vec2 vprox;  ///< Σ_j (P_j, ∠q_j), heading frame
  bt::Vec2 vattr;  ///< Σ (1/(1+r), ∠b) over neighbours, or (1, 0)
  bt::Vec2 vrecr;  ///< the same over recruiting neighbours, or (1, 0)
  bt::Vec2 vhome;  ///< (d_nest, ∠b_h), or east
  bt::Vec2 vlift;  ///< (d_lift, ∠b_c), or (1, 0)
  int neighbours = 0;  ///< sn: robots within r_bcam
  int recruiters = 0;  ///< sr
  int porters = 0;     ///< sp
  double group_share = 0;  ///< sg: the load's lifting points known to be taken / m (1 while carrying)

  bool nest_seen = false;     ///< H
  double nest_range_m = 0;    ///< r_h, centre to the nearest nest marker
  bool load_seen = false;     ///< C: the platform camera sees a load
  int load_id = 0;            ///< l: the id of the load whose lifting-point marker is seen, else 0
  int multiplicity = 0;       ///< m of that load, else 0
  int seen_load = -1;         ///< index of the load the camera sees (marker or guiding markers), else −1
  int lifting_point = -1;     ///< index of the lifting-point marker seen, else −1
  double lift_range_m = 0;    ///< r_c, centre to the (nearest) lifting point
};

}  // namespace swarmbt::sim
