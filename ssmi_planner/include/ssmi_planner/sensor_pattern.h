#ifndef SSMI_PLANNER_SENSOR_PATTERN_H
#define SSMI_PLANNER_SENSOR_PATTERN_H

#include <Eigen/Geometry>

#include <vector>

namespace roam {

/// The rays {eta_b} of a sensor (Def. 1) as unit directions in its frame, with their
/// maximum range: what a candidate pose would observe.
struct SensorPattern {
  std::vector<Eigen::Vector3d> directions;
  double max_range = 10.0;

  /// A pinhole camera (optical frame: x right, y down, z forward) seen through
  /// `columns` x `rows` evenly spread pixels of a width x height image with focal
  /// lengths fx, fy and principal point (cx, cy). Throws std::invalid_argument.
  static SensorPattern pinhole(int width, int height, double fx, double fy, double cx, double cy, int columns, int rows,
                               double max_range);
  /// A LiDAR in its frame (x forward, z up): `beams` azimuths over the horizontal
  /// field of view `horizontal_fov` centred on x, at each of `rings` elevations evenly
  /// spread over [min_elevation, max_elevation] (one ring at elevation 0: a planar
  /// fan). Throws std::invalid_argument.
  static SensorPattern lidar(int beams, double horizontal_fov, int rings, double min_elevation, double max_elevation,
                             double max_range);

  /// Directions rotated into the world by the sensor's orientation.
  std::vector<Eigen::Vector3d> worldDirections(const Eigen::Isometry3d& world_T_sensor) const;
};

}  // namespace roam

#endif
