#ifndef SEMANTIC_OCTOMAP_ROS_REASON_THROTTLE_H
#define SEMANTIC_OCTOMAP_ROS_REASON_THROTTLE_H

#include <chrono>
#include <map>
#include <string>

namespace roam {

/// Throttles log messages per reason instead of per call site (ROS_*_THROTTLE), so
/// that a flood of one bad input cannot hide a different problem.
class ReasonThrottle {
 public:
  explicit ReasonThrottle(double period_s = 1.0) : period_(period_s) {}
  /// True when `reason` was not logged within the period (and records it).
  bool shouldLog(const std::string& reason) {
    const auto now = std::chrono::steady_clock::now();
    auto it = last_.find(reason);
    if (it != last_.end() && std::chrono::duration<double>(now - it->second).count() < period_) return false;
    last_[reason] = now;
    return true;
  }

 private:
  double period_;
  std::map<std::string, std::chrono::steady_clock::time_point> last_;
};

}  // namespace roam

#endif
