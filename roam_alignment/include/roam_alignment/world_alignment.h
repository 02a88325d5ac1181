#ifndef ROAM_ALIGNMENT_WORLD_ALIGNMENT_H
#define ROAM_ALIGNMENT_WORLD_ALIGNMENT_H

// From a tag seen by a robot's camera to the robot's world -> odom transform
// (Sec. 6.6.3: the tag defines the team's shared world frame; REP-105 frames world,
// <id>/odom, <id>/base_link, <id>/camera).

#include <Eigen/Geometry>

namespace roam {
namespace alignment {

/// world_T_tag of an upright tag (its pattern's "down" along world -z) centred at
/// (x, y, z) whose printed face looks along `yaw` (face normal (cos yaw, sin yaw, 0)),
/// in libapriltag's tag frame (x right, y down, z into the tag). All zeros: the tag
/// at the world origin facing +x, so the world is the tag's frame with z up.
Eigen::Isometry3d uprightTagPose(double x, double y, double z, double yaw);

/// world_T_odom = world_T_tag * (camera_T_tag)^-1 * (odom_T_camera)^-1, with
/// odom_T_camera = odom_T_base * base_T_camera taken at the image's stamp, so a robot
/// that moved between two images still gives the same world_T_odom.
Eigen::Isometry3d worldTOdom(const Eigen::Isometry3d& world_T_tag, const Eigen::Isometry3d& camera_T_tag,
                             const Eigen::Isometry3d& odom_T_camera);

}  // namespace alignment
}  // namespace roam

#endif
