#pragma once
// The random draws of the noise model (docs/noise.md): one generator per robot and purpose, so
// that a robot's draws depend only on its own events, and a change of one kind of noise leaves
// the draws of the others as they were.
#include <cmath>
#include <cstdint>
#include <numbers>

#include "bt/random.h"
#include "bt/vec2.h"

namespace swarmbt::sim {

/// A generator with the draws the noise model needs.
class NoiseDraws {
 public:
  NoiseDraws() = default;
  explicit NoiseDraws(std::uint64_t seed) : rng_(seed) {}

  /// A standard normal draw (Box-Muller from two uniform draws; one value per call).
  double normal() {
    const double u = 1.0 - rng_.uniform();  // (0, 1]: the logarithm is finite
    const double v = rng_.uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * v);
  }
  /// N(0, sd²); no draw when sd is 0.
  double normal(double sd) { return sd > 0 ? sd * normal() : 0.0; }
  /// True with probability p; no draw when p is 0.
  bool chance(double p) { return p > 0 && rng_.bernoulli(p); }
  /// Uniform integer in [lo, hi].
  std::int64_t uniformInt(std::int64_t lo, std::int64_t hi) { return rng_.uniformInt(lo, hi); }

 private:
  bt::Rng rng_;
};

/// The streams of one run's noise, derived from its seed: per robot i, sensing 3i, motors
/// 3i + 1, messages 3i + 2; the failures kFailureStream.
inline constexpr std::uint64_t kNoiseStream = 0x4e4f495345303031ULL;  // "NOISE001"
inline constexpr std::uint64_t kFailureStream = 0xFFFFFFFFULL;
inline std::uint64_t noiseSeed(std::uint64_t run_seed, std::uint64_t stream) {
  return bt::Rng::derive(bt::Rng::derive(run_seed, kNoiseStream), stream);
}

}  // namespace swarmbt::sim
