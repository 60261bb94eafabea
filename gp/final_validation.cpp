#include "gp/final_validation.h"

#include <algorithm>
#include <string>

namespace swarmbt::gp {
namespace {
constexpr std::uint64_t kFinalStream = 0x66696e61;  // "fina"
}  // namespace

std::vector<std::uint64_t> finalSeeds(std::uint64_t master_seed, int count) {
  return seedStream(master_seed, kFinalStream, count);
}

void admitLeader(std::vector<Leader>& leaders, Leader candidate, int top, const xml::BehaviourLibrary& library) {
  const std::string text = candidate.individual.genome.text(library);
  for (const Leader& l : leaders)
    if (l.individual.genome.text(library) == text) return;
  if (candidate.pinned) {
    leaders.push_back(std::move(candidate));
    return;
  }
  // Unpinned leaders, best first: the candidate goes after every one at least as good.
  auto unpinned = [](const Leader& l) { return !l.pinned; };
  const auto count = std::count_if(leaders.begin(), leaders.end(), unpinned);
  auto at = leaders.begin();
  for (; at != leaders.end(); ++at)
    if (!at->pinned && at->validation.fitness < candidate.validation.fitness) break;
  if (at == leaders.end() && count >= top) return;
  leaders.insert(at, std::move(candidate));
  if (count + 1 > top) {
    // Drop the last unpinned leader.
    for (auto it = leaders.end(); it != leaders.begin();) {
      --it;
      if (!it->pinned) {
        leaders.erase(it);
        break;
      }
    }
  }
}

std::uint64_t validateFinalists(const std::vector<Leader>& leaders, ValidationRecord& record,
                                const FitnessFunction& fitness, std::span<const std::uint64_t> seeds, int threads,
                                const xml::BehaviourLibrary& library, SimulationFarm* farm) {
  std::vector<Individual> finalists;
  std::vector<std::size_t> all;
  for (const Leader& l : leaders) {
    all.push_back(finalists.size());
    finalists.push_back(l.individual);
  }
  return validate(finalists, all, record, fitness, seeds, threads, library, farm);
}

double pooledFitness(const Validated& validation, const Validated& final_runs) {
  const double nv = static_cast<double>(validation.runs.size()), nf = static_cast<double>(final_runs.runs.size());
  if (nv + nf == 0) return final_runs.fitness;
  return (validation.fitness * nv + final_runs.fitness * nf) / (nv + nf);
}

std::optional<std::size_t> finalChoice(const std::vector<Leader>& leaders, const ValidationRecord& record,
                                       const xml::BehaviourLibrary& library) {
  std::optional<std::size_t> best;
  double bestValue = 0;
  for (std::size_t i = 0; i < leaders.size(); ++i) {
    const double v = pooledFitness(leaders[i].validation, record.at(leaders[i].individual.genome.text(library)));
    if (!best || v > bestValue) best = i, bestValue = v;
  }
  return best;
}

}  // namespace swarmbt::gp
