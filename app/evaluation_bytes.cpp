#include "app/evaluation_bytes.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace swarmbt::app {
namespace {

class Writer {
 public:
  template <class T>
  void put(T v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  std::string out;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  template <class T>
  bool get(T& v) {
    if (in_.size() - at_ < sizeof v) return false;
    std::memcpy(&v, in_.data() + at_, sizeof v);
    at_ += sizeof v;
    return true;
  }
  bool done() const { return at_ == in_.size(); }

 private:
  std::string_view in_;
  std::size_t at_ = 0;
};

}  // namespace

std::string packEvaluation(const sim::Evaluation& e) {
  Writer w;
  w.put(e.seed);
  w.put(e.fitness);
  w.put(e.normalised);
  w.put(static_cast<std::int32_t>(e.lifted));
  w.put(static_cast<std::int32_t>(e.delivered));
  w.put(static_cast<std::int32_t>(e.deliveries));
  w.put(static_cast<std::uint8_t>(e.continuous ? 1 : 0));
  w.put(e.task);
  w.put(static_cast<std::uint64_t>(e.loads.size()));
  for (const sim::LoadResult& l : e.loads) {
    w.put(static_cast<std::int32_t>(l.id));
    w.put(static_cast<std::int32_t>(l.porters));
    w.put(static_cast<std::uint8_t>((l.lifted ? 1 : 0) | (l.delivered ? 2 : 0)));
    w.put(static_cast<std::int32_t>(l.deliveries));
    for (double v : {l.f1, l.f2, l.f3, l.delivered_at_s, l.t_life_s, l.t_cover_s, l.x_initial_m, l.x_final_m,
                     l.nest_gap_initial_m, l.nest_gap_final_m, l.progress, l.task})
      w.put(v);
  }
  return w.out;
}

std::optional<sim::Evaluation> unpackEvaluation(std::string_view bytes) {
  Reader r(bytes);
  sim::Evaluation e;
  std::int32_t lifted = 0, delivered = 0, deliveries = 0;
  std::uint8_t continuous = 0;
  std::uint64_t loads = 0;
  if (!r.get(e.seed) || !r.get(e.fitness) || !r.get(e.normalised) || !r.get(lifted) || !r.get(delivered) ||
      !r.get(deliveries) || !r.get(continuous) || !r.get(e.task) || !r.get(loads) || loads > bytes.size())
    return std::nullopt;
  e.lifted = lifted;
  e.delivered = delivered;
  e.deliveries = deliveries;
  e.continuous = continuous != 0;
  for (std::uint64_t k = 0; k < loads; ++k) {
    sim::LoadResult l;
    std::int32_t id = 0, porters = 0, loadDeliveries = 0;
    std::uint8_t flags = 0;
    if (!r.get(id) || !r.get(porters) || !r.get(flags) || !r.get(loadDeliveries)) return std::nullopt;
    l.id = id;
    l.porters = porters;
    l.deliveries = loadDeliveries;
    l.lifted = (flags & 1) != 0;
    l.delivered = (flags & 2) != 0;
    for (double* v : {&l.f1, &l.f2, &l.f3, &l.delivered_at_s, &l.t_life_s, &l.t_cover_s, &l.x_initial_m, &l.x_final_m,
                      &l.nest_gap_initial_m, &l.nest_gap_final_m, &l.progress, &l.task})
      if (!r.get(*v)) return std::nullopt;
    e.loads.push_back(l);
  }
  if (!r.done()) return std::nullopt;
  return e;
}

std::vector<sim::Evaluation> unpackEvaluations(const std::vector<std::string>& results) {
  std::vector<sim::Evaluation> runs;
  runs.reserve(results.size());
  for (const std::string& bytes : results) {
    auto e = unpackEvaluation(bytes);
    if (!e) throw std::runtime_error("an MPI rank could not run a simulation");
    runs.push_back(std::move(*e));
  }
  return runs;
}

}  // namespace swarmbt::app
