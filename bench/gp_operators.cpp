// The GP operators on DOM subtrees and the per-offspring bookkeeping (canonical text), on
// genomes of the thesis' sizes: ramped half-and-half depth [1, 5], the thesis primitive set.
#include <benchmark/benchmark.h>

#include <vector>

#include "bt/random.h"
#include "gp/config.h"
#include "gp/crossover.h"
#include "gp/initialisation.h"
#include "gp/mutation.h"
#include "gp/primitive_set.h"

namespace {

using namespace swarmbt;

const xml::BehaviourLibrary& library() {
  static const xml::BehaviourLibrary lib = xml::BehaviourLibrary::shipped();
  return lib;
}
const gp::PrimitiveSet& thesisSet() {
  static const gp::PrimitiveSet set = [] {
    bt::Diagnostics out;
    return *gp::PrimitiveSet::make(gp::thesisConfig().primitives, library(), out);
  }();
  return set;
}
std::vector<gp::Genome> pool() {
  bt::Rng rng(1);
  return gp::rampedHalfAndHalf(thesisSet(), 20, 1, 5, rng);
}

void BM_RampedHalfAndHalf20(benchmark::State& state) {
  bt::Rng rng(2);
  for (auto _ : state) benchmark::DoNotOptimize(gp::rampedHalfAndHalf(thesisSet(), 20, 1, 5, rng));
}
BENCHMARK(BM_RampedHalfAndHalf20);

void BM_Crossover(benchmark::State& state) {
  const auto p = pool();
  bt::Rng rng(3);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(gp::crossover(p[i % 20], p[(i + 7) % 20], 0.9, 10, rng));
    ++i;
  }
}
BENCHMARK(BM_Crossover);

void BM_PointMutation(benchmark::State& state) {
  const auto p = pool();
  bt::Rng rng(4);
  std::size_t i = 0;
  for (auto _ : state) {
    gp::Genome g = p[i++ % 20];
    benchmark::DoNotOptimize(gp::mutatePoint(g, thesisSet(), rng));
  }
}
BENCHMARK(BM_PointMutation);

void BM_SubtreeMutation(benchmark::State& state) {
  const auto p = pool();
  bt::Rng rng(5);
  std::size_t i = 0;
  for (auto _ : state) {
    gp::Genome g = p[i++ % 20];
    gp::mutateSubtree(g, thesisSet(), 2, 10, rng);
    benchmark::DoNotOptimize(g);
  }
}
BENCHMARK(BM_SubtreeMutation);

void BM_ParameterMutation(benchmark::State& state) {
  const auto p = pool();
  bt::Rng rng(6);
  std::size_t i = 0;
  for (auto _ : state) {
    gp::Genome g = p[i++ % 20];
    benchmark::DoNotOptimize(gp::mutateParameters(g, thesisSet(), rng));
  }
}
BENCHMARK(BM_ParameterMutation);

void BM_Canonicalise(benchmark::State& state) {
  const auto p = pool();
  std::size_t i = 0;
  for (auto _ : state) {
    gp::Genome g = p[i++ % 20];
    g.canonicalise(library());
    benchmark::DoNotOptimize(g);
  }
}
BENCHMARK(BM_Canonicalise);

}  // namespace
