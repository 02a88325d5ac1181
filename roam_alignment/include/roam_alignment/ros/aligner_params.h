#ifndef ROAM_ALIGNMENT_ROS_ALIGNER_PARAMS_H
#define ROAM_ALIGNMENT_ROS_ALIGNER_PARAMS_H

// roam/AprilTagAligner's private parameters, read once into its options (defaults in
// the structs; README "roam/AprilTagAligner" lists them).

#include <ros/node_handle.h>

#include <string>

#include "roam_alignment/tag_aligner.h"

namespace roam {

struct AprilTagAlignerParams {
  alignment::TagAlignerOptions aligner;
  std::string robot_id;     ///< default: the namespace
  std::string world_frame;  ///< "world"
  std::string odom_frame;   ///< "<robot_id>/odom"
  double publish_rate = 20.0;  ///< [Hz] world -> odom on /tf once aligned
  double tf_timeout = 0.2;     ///< [s] waiting for odom -> camera at an image's stamp
  double log_period = 5.0;     ///< [s] between two logs of the same problem
};

/// Throws std::invalid_argument (badParam) naming the first bad parameter.
AprilTagAlignerParams alignerParamsFromRos(const ros::NodeHandle& private_nh, const std::string& default_robot_id);

}  // namespace roam

#endif
