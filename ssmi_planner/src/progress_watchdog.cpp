#include "ssmi_planner/progress_watchdog.h"

#include <cmath>
#include <stdexcept>

namespace roam {

ProgressWatchdog::ProgressWatchdog(double distance, double timeout) : distance_(distance), timeout_(timeout) {
  if (!(distance > 0.0) || !std::isfinite(distance) || !(timeout > 0.0) || !std::isfinite(timeout))
    throw std::invalid_argument("ProgressWatchdog: distance and timeout must be positive");
}

bool ProgressWatchdog::stuck(const Eigen::Vector2d& position, double now, bool watched) {
  if (!watched || !origin_ || (position - *origin_).norm() > distance_) {
    origin_ = watched ? std::optional<Eigen::Vector2d>(position) : std::nullopt;
    since_ = now;
    return false;
  }
  return now - since_ >= timeout_;
}

}  // namespace roam
