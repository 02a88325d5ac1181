#include "semantic_octomap/ros/param_checks.h"

#include <stdexcept>

namespace roam {

std::string namespaceRobotId(const ros::NodeHandle& nh) {
  std::string ns = nh.getNamespace();
  while (!ns.empty() && ns.front() == '/') ns.erase(ns.begin());
  return ns;
}

void badParam(const std::string& name, const std::string& why) {
  throw std::invalid_argument("parameter ~" + name + ": " + why);
}

double positiveParam(const ros::NodeHandle& nh, const std::string& name, double value) {
  nh.param(name, value, value);
  if (!(value > 0.0)) badParam(name, "must be positive");
  return value;
}

double nonNegativeParam(const ros::NodeHandle& nh, const std::string& name, double value) {
  nh.param(name, value, value);
  if (!(value >= 0.0)) badParam(name, "must not be negative");
  return value;
}

int intParamAtLeast(const ros::NodeHandle& nh, const std::string& name, int value, int min) {
  nh.param(name, value, value);
  if (value < min) badParam(name, "must be at least " + std::to_string(min));
  return value;
}

}  // namespace roam
