#include "roam_alignment/ros/aligner_params.h"

#include <stdexcept>

#include "roam_alignment/world_alignment.h"
#include "semantic_octomap/ros/param_checks.h"

namespace roam {

AprilTagAlignerParams alignerParamsFromRos(const ros::NodeHandle& pnh, const std::string& default_robot_id) {
  AprilTagAlignerParams p;
  pnh.param("robot_id", p.robot_id, default_robot_id);
  if (p.robot_id.empty()) badParam("robot_id", "must not be empty (default: the namespace)");
  pnh.param("world_frame", p.world_frame, std::string("world"));
  pnh.param("odom_frame", p.odom_frame, p.robot_id + "/odom");
  if (p.world_frame.empty() || p.odom_frame.empty()) badParam("world_frame / ~odom_frame", "must not be empty");
  if (p.world_frame == p.odom_frame) badParam("odom_frame", "must differ from ~world_frame");

  alignment::TagAlignerOptions& a = p.aligner;
  pnh.param("tag_family", a.detector.family, a.detector.family);
  pnh.param("max_hamming", a.detector.max_hamming, a.detector.max_hamming);
  pnh.param("quad_decimate", a.detector.quad_decimate, a.detector.quad_decimate);
  a.detector.threads = intParamAtLeast(pnh, "detector_threads", a.detector.threads, 1);
  a.tag_id = intParamAtLeast(pnh, "tag_id", a.tag_id, 0);
  a.tag_size = positiveParam(pnh, "tag_size", a.tag_size);
  double x = 0.0, y = 0.0, z = 0.0, yaw = 0.0;
  pnh.param("tag_x", x, x);
  pnh.param("tag_y", y, y);
  pnh.param("tag_z", z, z);
  pnh.param("tag_yaw", yaw, yaw);
  // All zeros: the world is the tag's own frame turned z up (uprightTagPose).
  a.world_T_tag = alignment::uprightTagPose(x, y, z, yaw);
  a.averaging.num_samples = intParamAtLeast(pnh, "num_detections", a.averaging.num_samples, 1);
  a.averaging.max_position_deviation = positiveParam(pnh, "max_position_deviation", a.averaging.max_position_deviation);
  a.averaging.max_angle_deviation = positiveParam(pnh, "max_angle_deviation", a.averaging.max_angle_deviation);
  try {
    a.validate();
  } catch (const std::invalid_argument& e) {
    badParam("tag_* / ~max_* / ~quad_decimate", e.what());
  }

  p.publish_rate = positiveParam(pnh, "publish_rate", p.publish_rate);
  p.tf_timeout = nonNegativeParam(pnh, "tf_timeout", p.tf_timeout);
  p.log_period = positiveParam(pnh, "log_period", p.log_period);
  return p;
}

}  // namespace roam
