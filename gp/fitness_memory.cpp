#include "gp/fitness_memory.h"

namespace swarmbt::gp {

void applyLifetimeFitness(std::vector<Individual>& population, FitnessMemory& memory, int evals,
                          const xml::BehaviourLibrary& library) {
  FitnessMemory next;
  const auto e = static_cast<double>(evals);
  for (Individual& ind : population) {
    const std::string text = ind.genome.text(library);
    auto [it, added] = next.emplace(text, Lifetime{});
    Lifetime& life = it->second;
    if (added) {
      if (const auto before = memory.find(text); before != memory.end()) life = before->second;
      life.fitness += ind.fitness * e;
      life.normalised += ind.normalised * e;
      life.delivered += ind.delivered * e;
      life.runs += static_cast<std::uint64_t>(evals);
    }
    const auto n = static_cast<double>(life.runs);
    ind.fitness = life.fitness / n;
    ind.normalised = life.normalised / n;
    ind.delivered = life.delivered / n;
  }
  memory = std::move(next);
}

}  // namespace swarmbt::gp
