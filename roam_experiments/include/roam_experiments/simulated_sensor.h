#ifndef ROAM_EXPERIMENTS_SIMULATED_SENSOR_H
#define ROAM_EXPERIMENTS_SIMULATED_SENSOR_H

// The simulated sensor of the in-process experiments: roam_sim's RGB-D-semantic camera
// rendered into the world, back-projected as roam/SemanticCloud does (projectDepthLabels)
// and moved into the world frame as roam/SemanticMapping does before it integrates.

#include <Eigen/Geometry>

#include <cstdint>

#include "roam_sim/camera_model.h"
#include "roam_sim/rgbd_camera.h"
#include "roam_sim/world.h"
#include "semantic_octomap/labelled_cloud.h"
#include "ssmi_planner/planar_pose.h"
#include "ssmi_planner/sensor_pattern.h"

namespace roam {
namespace experiments {

struct SimulatedSensorOptions {
  sim::CameraModel camera;
  /// base_T_camera (optical frame, see sim::CameraModel); default 0.5 m above the base, level.
  Eigen::Isometry3d base_T_camera = Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.5)) * sim::cameraBodyToOptical();
  sim::RenderNoise noise;
  sim::Appearance appearance;
  /// Every hit becomes class 1: the binary (occupancy only) experiments of Sec. 4.5.1
  /// on a one-class map (ClassPalette()).
  bool binary = false;
};

/// A 2-D LiDAR of Sec. 4.5.1 / 5.5.1 as a camera one pixel high: `beams` rays over
/// `horizontal_fov`, level, each pixel one beam (its noise the camera's range noise).
sim::CameraModel planarFan(int beams, double horizontal_fov, double max_range);

/// The rays of `camera` that the planner values (a `columns` x `rows` subset of its
/// pixels), in the base frame's sensor convention of ExplorationOptions::base_T_sensor:
/// the same optical frame the camera renders in.
SensorPattern plannerPattern(const sim::CameraModel& camera, int columns, int rows);

/// One scan of the world.
struct Scan {
  LabelledCloud cloud;  ///< world frame; label 0: a free ray (no return within range)
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
};

/// Renders a frame from the base pose `base` (z = 0) with its own seed and
/// back-projects it; pixels without a return become free rays to the max range.
Scan simulateScan(const sim::World& world, const SimulatedSensorOptions& options, const PlanarPose& base,
                  uint64_t frame_seed);

}  // namespace experiments
}  // namespace roam

#endif
