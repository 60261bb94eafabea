#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gp/evaluation.h"

namespace swarmbt::gp {

/// Somewhere else to run the simulations of evaluatePopulation than this process's threads:
/// an MPI evaluation farm (app/mpi_farm.h). The GP hands it every distinct framed controller
/// as compact XML text and the seeds; each (controller, seed) is one independent task whose
/// result depends on nothing else, so where and in which order they run changes nothing.
class SimulationFarm {
 public:
  virtual ~SimulationFarm() = default;
  /// The fitness of every controller on every seed: result c · seeds.size() + k is controller
  /// c on seed k. Throws std::runtime_error when the simulations cannot be completed.
  virtual std::vector<FitnessResult> evaluate(std::span<const std::string> controllers,
                                              std::span<const std::uint64_t> seeds) = 0;
};

}  // namespace swarmbt::gp
