#pragma once
// The task objective: how well a run did the job a user wants done (loads delivered, and
// delivered soon), with enough intermediate credit (covering lifting points, lifting, carrying
// towards the nest) that evolution from random trees has a gradient to climb. It stands beside
// the thesis fitness F (SPEC §10), which cannot tell a delivered load from one carried near the
// nest. The formula and its reasoning: docs/evolution.md, "The task objective".

#include "bt/vec2.h"
#include "sim/scenario.h"

namespace swarmbt::sim {

struct LoadResult;

/// The task objective's bands (each load's value lies in one of them, in this order).
inline constexpr double kTaskLiftedBase = 0.25;     ///< a lifted load scores at least this
inline constexpr double kTaskCarriedTop = 0.5;      ///< a lifted, undelivered load scores at most this
inline constexpr double kTaskDeliveredBase = 0.6;   ///< a delivered load scores at least this

/// How far a point is from being delivered: its distance to the nearest nest marker beyond
/// the nest radius r_nest (0 inside the nest zone; 0 too when the scenario has no marker).
double nestGap_m(const Scenario& scenario, bt::Vec2 point_m);

/// One load's share of the task objective, in [0, 1], from its SPEC §10 record:
///   delivered:            0.6 + 0.4 · (1 − t_delivery / t_sim)       in [0.6, 1]
///   lifted, not delivered: 0.25 + 0.25 · progress                     in [0.25, 0.5]
///   never lifted:          0.25 · min(f3, 1)                          in [0, 0.25]
/// progress = 1 − gap_final / gap_initial clipped to [0, 1] (gaps: nestGap_m of the load's
/// centre at the start of the scoring and now; progress 1 when it started in the nest zone).
/// t_sim is the scenario's controller time (not the time simulated so far).
double loadTaskScore(const LoadResult& load, double t_sim_s);

}  // namespace swarmbt::sim
