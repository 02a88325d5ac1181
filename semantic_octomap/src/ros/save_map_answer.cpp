#include "semantic_octomap/ros/save_map_answer.h"

#include <ros/console.h>

#include <stdexcept>

namespace roam {

bool answerSaveMap(const std::string& logger, const std::string& service, const std::string& what,
                   const std::string& path, const std::function<size_t(const std::string&)>& save,
                   roam::SaveMap::Response& res) {
  try {
    const size_t leaves = save(path);
    res.success = true;
    res.message = "saved " + std::to_string(leaves) + " leaves" + (what.empty() ? "" : " " + what) + " to '" +
                  path + "'";
    ROS_INFO_NAMED(logger, "%s: %s", service.c_str(), res.message.c_str());
  } catch (const std::runtime_error& e) {
    res.success = false;
    res.message = e.what();
    ROS_ERROR_NAMED(logger, "%s: %s", service.c_str(), res.message.c_str());
  }
  return true;
}

}  // namespace roam
