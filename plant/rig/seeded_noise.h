#pragma once
// Reproducible Gaussian noise for the simulated sensors: xoshiro256** seeded through splitmix64,
// Box-Muller for the normal deviates. Written out rather than taken from <random> because
// std::normal_distribution's output is implementation-defined: a fixed seed must give the same
// log.csv on every standard library. Allocation-free.
#include <cmath>
#include <cstdint>
#include <numbers>

namespace moth::plant {

class SeededNoise {
 public:
  explicit SeededNoise(std::uint64_t seed = 1) noexcept { reseed(seed); }

  void reseed(std::uint64_t seed) noexcept {
    for (std::uint64_t& s : s_) {  // splitmix64: spreads any seed (also 0) over the state
      seed += 0x9E3779B97F4A7C15ull;
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
      s = z ^ (z >> 31);
    }
    has_spare_ = false;
  }

  // Uniform in (0, 1): 53 random bits, never 0 (Box-Muller takes its log).
  double uniform() noexcept { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }

  // Standard normal deviate.
  double normal() noexcept {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double r = std::sqrt(-2.0 * std::log(uniform()));
    const double a = 2.0 * std::numbers::pi * uniform();
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) noexcept { return (x << k) | (x >> (64 - k)); }
  std::uint64_t next() noexcept {  // xoshiro256** (Blackman, Vigna)
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  std::uint64_t s_[4]{};
  double spare_{};
  bool has_spare_{};
};

}  // namespace moth::plant
