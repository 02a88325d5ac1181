// libFuzzer target: a labelled cloud as roam/SemanticMapping takes it in (onCloud),
// and the points alone as roam/PathFollower takes them (obstacle_cloud), from the bytes
// of a serialized sensor_msgs/PointCloud2. fromPointCloud2 and surfacePointsFromPointCloud2
// either return the points or throw std::invalid_argument, without a crash or a
// sanitizer report. Built and run by scripts/fuzz.
#include <sensor_msgs/PointCloud2.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "ros_bytes.h"
#include "semantic_octomap/ros/cloud_conversion.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sensor_msgs::PointCloud2 msg;
  if (!roam::fuzz::fromBytes(data, size, msg)) return 0;
  try {
    roam::fromPointCloud2(msg);
  } catch (const std::invalid_argument&) {
  }
  try {
    roam::surfacePointsFromPointCloud2(msg);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
