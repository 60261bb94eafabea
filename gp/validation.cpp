#include "gp/validation.h"

#include <algorithm>
#include <numeric>
#include <set>

#include "bt/random.h"

namespace swarmbt::gp {
namespace {
constexpr std::uint64_t kValidationStream = 0x76616c69;  // "vali"
}  // namespace

std::vector<std::uint64_t> validationSeeds(std::uint64_t master_seed, int count) {
  const std::uint64_t base = bt::Rng::derive(master_seed, kValidationStream);
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < count; ++k) seeds.push_back(bt::Rng::derive(base, static_cast<std::uint64_t>(k)));
  return seeds;
}

bool overlaps(std::span<const std::uint64_t> seeds, std::span<const std::uint64_t> validation) {
  const std::set<std::uint64_t> v(validation.begin(), validation.end());
  return std::any_of(seeds.begin(), seeds.end(), [&](std::uint64_t s) { return v.count(s) > 0; });
}

std::vector<std::size_t> validationCandidates(const std::vector<Individual>& evaluated, int top,
                                              std::span<const std::size_t> always,
                                              const xml::BehaviourLibrary& library) {
  std::vector<std::size_t> order(evaluated.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return evaluated[a].fitness > evaluated[b].fitness; });
  std::vector<std::size_t> chosen;
  std::set<std::string> texts;
  for (std::size_t i : order) {
    if (static_cast<int>(chosen.size()) >= top) break;
    if (texts.insert(evaluated[i].genome.text(library)).second) chosen.push_back(i);
  }
  for (std::size_t i : always)
    if (i < evaluated.size() && std::find(chosen.begin(), chosen.end(), i) == chosen.end()) chosen.push_back(i);
  return chosen;
}

std::uint64_t validate(const std::vector<Individual>& evaluated, std::span<const std::size_t> candidates,
                       ValidationRecord& record, const FitnessFunction& fitness,
                       std::span<const std::uint64_t> seeds, int threads, const xml::BehaviourLibrary& library) {
  std::vector<Individual> pending;
  std::set<std::string> queued;
  for (std::size_t i : candidates) {
    const std::string text = evaluated[i].genome.text(library);
    if (!record.count(text) && queued.insert(text).second) pending.push_back(evaluated[i]);
  }
  if (pending.empty()) return 0;
  const std::uint64_t runs = evaluatePopulation(pending, fitness, seeds, threads, library);
  for (const Individual& ind : pending)
    record.emplace(ind.genome.text(library), Validated{ind.fitness, ind.normalised, ind.delivered});
  return runs;
}

}  // namespace swarmbt::gp
