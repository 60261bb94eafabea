#include "sim/task_objective.h"

#include <algorithm>
#include <limits>

#include "sim/evaluation.h"

namespace swarmbt::sim {

double nestGap_m(const Scenario& scenario, bt::Vec2 point_m) {
  if (scenario.nest_markers.empty()) return 0.0;
  double nearest = std::numeric_limits<double>::infinity();
  for (const bt::Vec2& m : scenario.nest_markers) nearest = std::min(nearest, (point_m - m).length());
  return std::max(nearest - scenario.nest_radius_m, 0.0);
}

double loadTaskScore(const LoadResult& load, double t_sim_s) {
  if (load.delivered) {
    const double early = t_sim_s > 0 ? std::clamp(1.0 - load.delivered_at_s / t_sim_s, 0.0, 1.0) : 0.0;
    return kTaskDeliveredBase + (1.0 - kTaskDeliveredBase) * early;
  }
  if (load.lifted) return kTaskLiftedBase + (kTaskCarriedTop - kTaskLiftedBase) * std::clamp(load.progress, 0.0, 1.0);
  return kTaskLiftedBase * std::clamp(load.f3, 0.0, 1.0);
}

}  // namespace swarmbt::sim
