#include "gp/evaluation.h"

#include <atomic>
#include <cmath>
#include <exception>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "bt/parallel.h"
#include "bt/random.h"
#include "gp/frame.h"
#include "gp/simulation_farm.h"

namespace swarmbt::gp {

namespace {
constexpr std::uint64_t kEvaluationStream = 0x65766131;  // "eva1"
}  // namespace

std::vector<std::uint64_t> evaluationSeeds(std::uint64_t master_seed, int generation, int evals) {
  const std::uint64_t base = bt::Rng::derive(bt::Rng::derive(master_seed, kEvaluationStream),
                                             static_cast<std::uint64_t>(generation));
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < evals; ++k) seeds.push_back(bt::Rng::derive(base, static_cast<std::uint64_t>(k)));
  return seeds;
}

std::uint64_t evaluatePopulation(std::vector<Individual>& population, const FitnessFunction& fitness,
                                 std::span<const std::uint64_t> seeds, int threads,
                                 const xml::BehaviourLibrary& library, std::vector<std::vector<double>>* per_seed,
                                 SimulationFarm* farm) {
  // Distinct genomes, each framed in a document of its own that lives through the evaluation.
  std::map<std::string, std::size_t> byText;
  std::vector<std::size_t> unique_of(population.size());
  std::vector<std::unique_ptr<tinyxml2::XMLDocument>> framed;
  for (std::size_t i = 0; i < population.size(); ++i) {
    const auto [it, added] = byText.emplace(population[i].genome.text(library), framed.size());
    if (added) {
      framed.push_back(std::make_unique<tinyxml2::XMLDocument>());
      appendFramed(population[i].genome.top(), *framed.back());
    }
    unique_of[i] = it->second;
  }
  const std::size_t tasks = framed.size() * seeds.size();
  std::vector<FitnessResult> results(tasks);
  if (farm) {
    std::vector<std::string> texts;
    for (const auto& doc : framed) {
      tinyxml2::XMLPrinter printer(nullptr, true);
      doc->Print(&printer);
      texts.emplace_back(printer.CStr());
    }
    results = farm->evaluate(texts, seeds);
    if (results.size() != tasks) throw std::runtime_error("the simulation farm returned a wrong number of results");
    for (const FitnessResult& r : results)
      if (!std::isfinite(r.fitness) || !std::isfinite(r.normalised))
        throw std::runtime_error("the fitness function returned a non-finite value");
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  std::atomic<bool> failed{false};
  auto work = [&] {
    for (;;) {
      const std::size_t t = next.fetch_add(1);
      if (t >= tasks || failed.load()) return;
      try {
        results[t] = fitness(*framed[t / seeds.size()]->RootElement(), seeds[t % seeds.size()]);
        if (!std::isfinite(results[t].fitness) || !std::isfinite(results[t].normalised))
          throw std::runtime_error("the fitness function returned a non-finite value");
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        failed = true;
        return;
      }
    }
  };
  unsigned count = threads > 0 ? static_cast<unsigned>(threads) : std::max(1u, std::thread::hardware_concurrency());
  count = static_cast<unsigned>(std::min<std::size_t>(count, std::max<std::size_t>(tasks, 1)));
  if (farm) {
    // Done above.
  } else {
    bt::runInParallel(count, work);  // fewer threads if the system has no more: the same results
  }
  if (failure) std::rethrow_exception(failure);

  if (per_seed) per_seed->clear();
  for (std::size_t i = 0; i < population.size(); ++i) {
    Individual& ind = population[i];
    double f = 0, n = 0, d = 0;
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      f += results[unique_of[i] * seeds.size() + k].fitness;
      n += results[unique_of[i] * seeds.size() + k].normalised;
      d += results[unique_of[i] * seeds.size() + k].delivered;
    }
    ind.fitness = f / static_cast<double>(seeds.size());
    ind.normalised = n / static_cast<double>(seeds.size());
    ind.delivered = d / static_cast<double>(seeds.size());
    if (per_seed) {
      per_seed->emplace_back();
      for (std::size_t k = 0; k < seeds.size(); ++k) per_seed->back().push_back(results[unique_of[i] * seeds.size() + k].fitness);
    }
    ind.size = ind.genome.size();
    ind.depth = ind.genome.depth();
  }
  return tasks;
}

}  // namespace swarmbt::gp
