#include "roam_experiments/experiment_options.h"

#include <algorithm>
#include <cmath>

namespace roam {
namespace experiments {

ExplorationLoopOptions experimentOptions(const ExperimentSetup& setup, const ClassPalette& palette,
                                         const sim::VoxelWorld& world) {
  ExplorationLoopOptions o;
  o.budget = setup.budget;
  o.record_every = setup.record_every;
  for (const SemanticClass& c : palette.classes())
    o.sensor.appearance.classes.push_back({c.id, {{c.colour.r, c.colour.g, c.colour.b}}});
  o.sensor.binary = setup.binary;
  o.map.palette = setup.binary ? ClassPalette() : palette;
  // scripts/explore's base: 0.3 m footprint, paths planned 0.45 m off obstacles.
  o.supervisor.exploration.path.robot_radius = 0.45;
  o.supervisor.footprint_radius = 0.3;
  o.supervisor.exploration.min_goal_distance = 0.8;  // config/exploration.yaml
  o.viewpoint_path.path = o.supervisor.exploration.path;
  o.metrics.min_corner = world.minCorner();
  o.metrics.max_corner = world.maxCorner();
  if (setup.sensor == ExperimentSetup::Sensor::kPlanarFan) {
    o.sensor.camera = planarFan(64, M_PI / 2, 10.0);
    o.planner_pattern = plannerPattern(o.sensor.camera, 32, 1);
    o.metrics.min_corner.z() = 0.4;
    o.metrics.max_corner.z() = 0.6;
    o.metrics.ground_max_z = 0.2;  // the layer's columns are the explored fraction
    return o;
  }
  o.sensor.camera = sim::CameraModel::fromHorizontalFov(setup.camera_width, setup.camera_height, 87.0 * M_PI / 180.0);
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.translation() = Eigen::Vector3d(0.2, 0.0, 0.5);
  body.linear() = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()).toRotationMatrix();  // > 0: looks down
  o.sensor.base_T_camera = body * sim::cameraBodyToOptical();
  // config/exploration.yaml's 32 x 24 rays (fewer on a smaller image).
  o.planner_pattern =
      plannerPattern(o.sensor.camera, std::min(32, setup.camera_width), std::min(24, setup.camera_height));
  if (!setup.binary) o.projection.traversable_classes = setup.traversable_classes;
  o.metrics.ground_max_z = std::max(0.3, 0.3 - o.metrics.min_corner.z());  // as roam/GroundTruthMetrics
  return o;
}

}  // namespace experiments
}  // namespace roam
