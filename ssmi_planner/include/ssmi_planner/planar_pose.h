#ifndef SSMI_PLANNER_PLANAR_POSE_H
#define SSMI_PLANNER_PLANAR_POSE_H

#include <Eigen/Core>

#include <cmath>

namespace roam {

/// A ground robot's pose in the map plane: position [m] and heading [rad] about z.
struct PlanarPose {
  double x = 0.0, y = 0.0, yaw = 0.0;

  Eigen::Vector2d position() const { return {x, y}; }
};

/// The angle in (-pi, pi].
inline double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

}  // namespace roam

#endif
