#include "roam_alignment/world_alignment.h"

#include <cmath>

namespace roam {
namespace alignment {

Eigen::Isometry3d uprightTagPose(double x, double y, double z, double yaw) {
  // Tag z points into the tag (against the face normal), y down (world -z), x = y x z
  // to a viewer's right.
  const Eigen::Vector3d z_axis(-std::cos(yaw), -std::sin(yaw), 0.0), y_axis(0.0, 0.0, -1.0);
  Eigen::Isometry3d world_T_tag = Eigen::Isometry3d::Identity();
  world_T_tag.linear().col(0) = y_axis.cross(z_axis);
  world_T_tag.linear().col(1) = y_axis;
  world_T_tag.linear().col(2) = z_axis;
  world_T_tag.translation() = Eigen::Vector3d(x, y, z);
  return world_T_tag;
}

Eigen::Isometry3d worldTOdom(const Eigen::Isometry3d& world_T_tag, const Eigen::Isometry3d& camera_T_tag,
                             const Eigen::Isometry3d& odom_T_camera) {
  return world_T_tag * camera_T_tag.inverse() * odom_T_camera.inverse();
}

}  // namespace alignment
}  // namespace roam
