#include "semantic_octomap/ros/input_diagnostics.h"

#include <diagnostic_msgs/DiagnosticArray.h>

namespace roam {

InputDiagnostics::InputDiagnostics(ros::NodeHandle nh, const std::string& node, const std::string& robot_id,
                                   double log_period_s, double period_s)
    : name_(node + ": " + robot_id), hardware_id_(robot_id), throttle_(log_period_s) {
  publisher_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
  timer_ = nh.createWallTimer(ros::WallDuration(period_s), [this](const ros::WallTimerEvent&) {
    diagnostic_msgs::DiagnosticArray array;
    array.header.stamp = ros::Time::now();
    array.status.push_back(status());
    publisher_.publish(array);
  });
}

void InputDiagnostics::accepted(const std::string& input, uint64_t n) {
  std::lock_guard<std::mutex> lock(mutex_);
  counters_.accepted(input, n);
}

bool InputDiagnostics::dropped(const std::string& input, const std::string& reason, uint64_t n) {
  std::lock_guard<std::mutex> lock(mutex_);
  counters_.dropped(input, reason, ros::WallTime::now().toSec(), n);
  return throttle_.shouldLog(input + ": " + reason);
}

diagnostic_msgs::DiagnosticStatus InputDiagnostics::status() {
  InputStatus s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s = counters_.status(ros::WallTime::now().toSec());
  }
  diagnostic_msgs::DiagnosticStatus msg;
  msg.name = name_;
  msg.hardware_id = hardware_id_;
  msg.level = s.warn ? diagnostic_msgs::DiagnosticStatus::WARN : diagnostic_msgs::DiagnosticStatus::OK;
  msg.message = s.message;
  for (const auto& [key, count] : s.values) {
    diagnostic_msgs::KeyValue kv;
    kv.key = key;
    kv.value = std::to_string(count);
    msg.values.push_back(kv);
  }
  return msg;
}

}  // namespace roam
