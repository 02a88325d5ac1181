#include "roam_experiments/simulated_sensor.h"

#include <vector>

#include "semantic_octomap/depth_projection.h"

namespace roam {
namespace experiments {

sim::CameraModel planarFan(int beams, double horizontal_fov, double max_range) {
  return sim::CameraModel::fromHorizontalFov(beams, 1, horizontal_fov, 10.0, max_range);
}

SensorPattern plannerPattern(const sim::CameraModel& camera, int columns, int rows) {
  return SensorPattern::pinhole(camera.width(), camera.height(), camera.fx(), camera.fy(), camera.cx(), camera.cy(), columns, rows, camera.maxRange());
}

Scan simulateScan(const sim::World& world, const SimulatedSensorOptions& options, const PlanarPose& base,
                  uint64_t frame_seed) {
  const Eigen::Isometry3d world_T_base(Eigen::Translation3d(base.x, base.y, 0.0) *
                                       Eigen::AngleAxisd(base.yaw, Eigen::Vector3d::UnitZ()));
  const Eigen::Isometry3d world_T_camera = world_T_base * options.base_T_camera;
  const sim::CameraModel& c = options.camera;
  const sim::RgbdFrame frame =
      sim::render(world, c, world_T_camera, {}, options.appearance, options.noise, frame_seed);

  // As roam/SemanticCloud: 32FC1 depth and mono16 labels back-projected in the optical frame.
  PinholeCamera camera{c.width(), c.height(), c.fx(), c.fy(), c.cx(), c.cy()};
  const auto view = [&](const void* data, size_t bytes_per_pixel) {
    ImageView v;
    v.data = static_cast<const uint8_t*>(data);
    v.width = c.width();
    v.height = c.height();
    v.step = c.width() * bytes_per_pixel;
    v.size = v.step * c.height();
    return v;
  };
  DepthProjectionOptions projection;
  projection.max_range = c.maxRange();
  projection.missing_depth = MissingDepth::kFreeRay;
  Scan scan;
  scan.cloud = projectDepthLabels(camera, view(frame.depth.data(), sizeof(float)), DepthEncoding::kMetres32,
                                  view(frame.label.data(), sizeof(uint16_t)), LabelEncoding::kMono16, nullptr,
                                  ColourEncoding::kRgb8, projection);
  // As roam/SemanticMapping: the cloud in the world frame, the camera's origin the sensor's.
  const Eigen::Isometry3f T = world_T_camera.cast<float>();
  for (size_t i = 0; i < scan.cloud.points.size(); ++i) {
    octomap::point3d& p = scan.cloud.points[i];
    const Eigen::Vector3f w = T * Eigen::Vector3f(p.x(), p.y(), p.z());
    p = octomap::point3d(w.x(), w.y(), w.z());
    if (options.binary && scan.cloud.labels[i] != kFreeClassId) scan.cloud.labels[i] = 1;
  }
  scan.origin = world_T_camera.translation();
  return scan;
}

}  // namespace experiments
}  // namespace roam
