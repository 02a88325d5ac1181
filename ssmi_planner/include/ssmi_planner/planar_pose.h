#ifndef SSMI_PLANNER_PLANAR_POSE_H
#define SSMI_PLANNER_PLANAR_POSE_H

#include <Eigen/Geometry>

#include <cmath>

namespace roam {

/// A ground robot's pose in the map plane: position [m] and heading [rad] about z.
struct PlanarPose {
  double x = 0.0, y = 0.0, yaw = 0.0;

  Eigen::Vector2d position() const { return {x, y}; }
};

/// A 3-D pose seen from above: its position in the map plane and the heading of its x
/// axis (the base's forward direction, REP-103) about z.
inline PlanarPose planarPoseOf(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d x_axis = pose.linear().col(0);
  return {pose.translation().x(), pose.translation().y(), std::atan2(x_axis.y(), x_axis.x())};
}

/// The angle in (-pi, pi].
inline double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

}  // namespace roam

#endif
