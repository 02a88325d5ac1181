#ifndef SSMI_PLANNER_PROGRESS_WATCHDOG_H
#define SSMI_PLANNER_PROGRESS_WATCHDOG_H

#include <optional>

#include <Eigen/Core>

namespace roam {

/// Whether a robot that should be moving stays where it is: watched, it has not got
/// `distance` away from where it stood when the watch began (or when it last got that
/// far) for `timeout` seconds. roam/PathFollower keeps two: forward commands that do not
/// move the base (a contact: 0.05 m in ~stall_timeout), and a path followed without
/// getting anywhere, e.g. turning back and forth in front of an obstacle
/// (~oscillation_distance in ~oscillation_timeout, after move_base's parameters).
class ProgressWatchdog {
 public:
  /// Throws std::invalid_argument unless distance [m] and timeout [s] are positive and finite.
  ProgressWatchdog(double distance, double timeout);

  /// The robot at `position` at time `now` [s]; `watched`: whether it should be moving
  /// now (unwatched, the watch starts again). True once it has stayed within `distance`
  /// for `timeout` while watched.
  bool stuck(const Eigen::Vector2d& position, double now, bool watched);
  /// Forgets where the watch began: the next watched position starts it again.
  void reset() { origin_.reset(); }
  double distance() const { return distance_; }
  double timeout() const { return timeout_; }

 private:
  double distance_, timeout_;
  std::optional<Eigen::Vector2d> origin_;
  double since_ = 0.0;
};

}  // namespace roam

#endif
