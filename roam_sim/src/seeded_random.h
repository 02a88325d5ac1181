#ifndef ROAM_SIM_SEEDED_RANDOM_H
#define ROAM_SIM_SEEDED_RANDOM_H

#include <cstdint>
#include <random>

namespace roam {
namespace sim {

/// Random numbers for the procedural worlds. std::mt19937's sequence is fixed by the
/// standard but the std distributions are not, so the values are derived here to make
/// a (seed, size) world identical across standard libraries.
class SeededRandom {
 public:
  explicit SeededRandom(uint32_t seed) : engine_(seed) {}
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * (engine_() / 4294967296.0); }
  /// Uniform integer in [lo, hi].
  int integer(int lo, int hi) { return lo + static_cast<int>(engine_() % static_cast<uint32_t>(hi - lo + 1)); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }

 private:
  std::mt19937 engine_;
};

}  // namespace sim
}  // namespace roam

#endif
