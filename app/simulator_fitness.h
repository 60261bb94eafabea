#pragma once
// The fitness `swarmbt evolve` gives the GP: the simulator with every robot running the framed
// genome. Rank 0 and the worker ranks of an MPI run (app/mpi_farm.h) build it the same way.
#include <memory>
#include <optional>
#include <string>

#include "bt/diagnostic.h"
#include "gp/evaluation.h"
#include "sim/scenario.h"
#include "xml/behaviour_library.h"

namespace swarmbt::app {

/// F (objective "fitness") or the task objective ("task") of one simulation of the scenario;
/// nullopt, with the problems in `out`, when the library has no usable Exploration behaviour.
std::optional<gp::FitnessFunction> simulatorFitness(const sim::Scenario& scenario,
                                                    std::shared_ptr<const xml::BehaviourLibrary> library,
                                                    const std::string& objective, bt::Diagnostics& out);

}  // namespace swarmbt::app
