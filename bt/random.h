#pragma once
#include <cstdint>

namespace swarmbt::bt {

/// A small, fast, fully specified generator (xoshiro256** seeded by SplitMix64), so that a
/// seed gives the same draws with every compiler and standard library. Each tree owns one.
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) { reseed(seed); }

  void reseed(std::uint64_t seed) {
    for (auto& word : state_) word = splitMix(seed);
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [lo, hi] (inclusive); hi >= lo.
  std::int64_t uniformInt(std::int64_t lo, std::int64_t hi) {
    // Unsigned arithmetic: hi - lo overflows std::int64_t for wide ranges (same bits, no UB).
    const std::uint64_t span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo) + 1;
    if (span == 0) return static_cast<std::int64_t>(next());  // the full 64-bit range
    // Lemire's multiply-shift with rejection: unbiased.
    std::uint64_t x = next();
    __uint128_t m = static_cast<__uint128_t>(x) * span;
    std::uint64_t low = static_cast<std::uint64_t>(m);
    if (low < span) {
      const std::uint64_t threshold = -span % span;
      while (low < threshold) {
        x = next();
        m = static_cast<__uint128_t>(x) * span;
        low = static_cast<std::uint64_t>(m);
      }
    }
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + static_cast<std::uint64_t>(m >> 64));
  }
  /// True with probability p.
  bool bernoulli(double p) { return uniform() < p; }

  /// A seed derived from a base seed and a stream index (robot index, run index, ...), so
  /// that independent streams do not overlap in practice.
  static std::uint64_t derive(std::uint64_t base, std::uint64_t stream) {
    std::uint64_t s = base ^ (0x9E3779B97F4A7C15ULL * (stream + 1));
    return splitMix(s);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitMix(std::uint64_t& s) {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::uint64_t state_[4]{};
};

}  // namespace swarmbt::bt
