#pragma once
// A simulation's outcome as bytes, exactly (every double bit for bit), for the MPI farm of
// `swarmbt simulate` (docs/cluster.md).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/evaluation.h"

namespace swarmbt::app {

std::string packEvaluation(const sim::Evaluation& e);
/// nullopt when the bytes are not a packed evaluation.
std::optional<sim::Evaluation> unpackEvaluation(std::string_view bytes);
/// The results of an MPI job of simulations, in order; throws std::runtime_error when one is
/// not a packed evaluation (a rank could not run it).
std::vector<sim::Evaluation> unpackEvaluations(const std::vector<std::string>& results);

}  // namespace swarmbt::app
