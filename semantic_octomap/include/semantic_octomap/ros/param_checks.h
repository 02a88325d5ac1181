#ifndef SEMANTIC_OCTOMAP_ROS_PARAM_CHECKS_H
#define SEMANTIC_OCTOMAP_ROS_PARAM_CHECKS_H

// How every ROAM node reads and checks its private parameters: a bad value is a
// std::invalid_argument naming the parameter, which the nodelet logs as FATAL.

#include <ros/node_handle.h>

#include <stdexcept>
#include <string>

namespace roam {

/// `nh`'s namespace without its leading '/': the robot id a node defaults to (a
/// robot's nodes run in /<robot_id>).
std::string namespaceRobotId(const ros::NodeHandle& nh);

/// Throws std::invalid_argument("parameter ~name: why").
[[noreturn]] void badParam(const std::string& name, const std::string& why);

/// options.validate(), whose std::invalid_argument names the bad option first, as
/// badParam of the parameter `prefix` + that name.
template <class Options>
void validateAsParams(const Options& options, const std::string& prefix) {
  try {
    options.validate();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    badParam(prefix + what.substr(0, what.find(' ')), what);
  }
}

/// ~name (default `value`), which must be positive (and not NaN).
double positiveParam(const ros::NodeHandle& private_nh, const std::string& name, double value);
/// ~name (default `value`), which must not be negative (nor NaN).
double nonNegativeParam(const ros::NodeHandle& private_nh, const std::string& name, double value);
/// ~name (default `value`), which must be at least `min`.
int intParamAtLeast(const ros::NodeHandle& private_nh, const std::string& name, int value, int min);

}  // namespace roam

#endif
