#pragma once
#include <memory>
#include <string>

#include "bt/tree_outline.h"
#include "sim/tree_log.h"

namespace swarmbt::sim {

/// swarmbt's own tree log (docs/tree-logs.md), JSON Lines: a "tree" line (the run, the logged
/// robots and the outline's nodes), then a "step" line per control step and logged robot that
/// had transitions, with the blackboard's sensed entries, the votes and the transitions.
/// Numbers are rounded to 4 decimals, as in the trace. `view` names the outline's view.
std::unique_ptr<TreeLogWriter> makeJsonTreeLog(const bt::TreeOutline& outline, std::string view);

}  // namespace swarmbt::sim
