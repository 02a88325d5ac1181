#ifndef ROAM_SIM_COUNTER_RNG_H
#define ROAM_SIM_COUNTER_RNG_H

#include <cmath>
#include <cstdint>

namespace roam {
namespace sim {

/// Random numbers as a pure function of (seed, counter, stream): pixel k's noise is
/// the same whichever order, thread or subset the pixels are rendered in, so a frame
/// is reproducible from its seed alone. Each value hashes its key with SplitMix64's
/// finaliser, whose avalanche makes neighbouring counters independent in practice.
class CounterRng {
 public:
  explicit CounterRng(uint64_t seed) : key_(mix(seed ^ 0x9e3779b97f4a7c15ull)) {}

  /// Uniform in (0, 1): never 0, so log() in gaussian() is finite.
  double uniform(uint64_t counter, uint32_t stream) const {
    const uint64_t bits = mix(key_ ^ mix(counter * 0x100000001b3ull + stream));
    return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53;
  }

  /// Standard normal by Box-Muller from streams `stream` and `stream + 1`.
  double gaussian(uint64_t counter, uint32_t stream) const {
    const double u1 = uniform(counter, stream), u2 = uniform(counter, stream + 1);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  static uint64_t mix(uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }

  uint64_t key_;
};

}  // namespace sim
}  // namespace roam

#endif
