#ifndef SEMANTIC_OCTOMAP_ROS_INPUT_DIAGNOSTICS_H
#define SEMANTIC_OCTOMAP_ROS_INPUT_DIAGNOSTICS_H

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <ros/ros.h>

#include <mutex>
#include <string>

#include "semantic_octomap/input_counters.h"
#include "semantic_octomap/ros/reason_throttle.h"

namespace roam {

/// A node's InputCounters on the global /diagnostics topic: every `period_s` (wall
/// time, so a paused or looping bag clock does not stop it) one DiagnosticStatus named
/// "<node>: <robot_id>" (e.g. "roam/SemanticMapping: robot1") with hardware_id the
/// robot id, WARN while drops are recent, one KeyValue per counter. Thread-safe.
class InputDiagnostics {
 public:
  InputDiagnostics(ros::NodeHandle nh, const std::string& node, const std::string& robot_id,
                   double log_period_s = 1.0, double period_s = 1.0);

  void accepted(const std::string& input, uint64_t n = 1);
  /// Counts the drop; true when the caller should log it: at most once per
  /// `log_period_s` for each (input, reason), so one flood cannot hide another problem.
  bool dropped(const std::string& input, const std::string& reason, uint64_t n = 1);

  diagnostic_msgs::DiagnosticStatus status();

 private:
  std::string name_, hardware_id_;
  std::mutex mutex_;
  InputCounters counters_;
  ReasonThrottle throttle_;
  ros::Publisher publisher_;
  ros::WallTimer timer_;
};

}  // namespace roam

#endif
