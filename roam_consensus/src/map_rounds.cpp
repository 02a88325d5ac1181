#include "roam_consensus/map_rounds.h"

#include <cmath>
#include <stdexcept>

namespace roam {

MapRounds::MapRounds(double period, double integrate_delay) : period_(period), integrate_delay_(integrate_delay) {
  if (!(period > 0.0) || !std::isfinite(period)) throw std::invalid_argument("MapRounds: the period must be positive");
  if (!(integrate_delay > 0.0 && integrate_delay < period))
    throw std::invalid_argument("MapRounds: the integration delay must lie within the round (0, period)");
}

int64_t MapRounds::roundAt(double t) const { return static_cast<int64_t>(std::floor(t / period_)); }

std::optional<int64_t> MapRounds::roundOfStamp(double stamp) const {
  if (!std::isfinite(stamp)) return std::nullopt;
  const double r = std::round(stamp / period_);
  if (std::abs(r) > 9e15 || std::abs(stamp - r * period_) > 1e-3) return std::nullopt;
  return static_cast<int64_t>(r);
}

}  // namespace roam
