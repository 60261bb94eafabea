#pragma once
#include <memory>

#include "bt/tree_outline.h"
#include "sim/tree_log.h"

namespace swarmbt::sim {

/// Groot 1's log of one robot (bt/groot1_log.h): the outline (Groot 1 names), then each
/// transition stamped with the step's simulated time since the run's start.
std::unique_ptr<TreeLogWriter> makeGroot1TreeLog(const bt::TreeOutline& outline);

/// Groot 2's log of one robot (bt/groot2_log.h): the outline's XML (Groot 2 names, with
/// `xml` filled), start time 0, then each transition at the step's simulated time.
std::unique_ptr<TreeLogWriter> makeGroot2TreeLog(const bt::TreeOutline& outline);

}  // namespace swarmbt::sim
