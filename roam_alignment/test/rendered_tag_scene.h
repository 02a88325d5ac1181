#ifndef ROAM_ALIGNMENT_TEST_RENDERED_TAG_SCENE_H
#define ROAM_ALIGNMENT_TEST_RENDERED_TAG_SCENE_H

// Images of a tag rendered by the simulator's own camera (roam_sim::render, the one
// roam/SimRobot publishes), with the true poses they were rendered from: the tests'
// reference values.

#include <Eigen/Geometry>

#include <cmath>
#include <vector>

#include "box_room_world.h"
#include "roam_alignment/grey_image.h"
#include "roam_alignment/tag_detector.h"
#include "roam_alignment/world_alignment.h"
#include "roam_sim/april_tag.h"
#include "roam_sim/camera_model.h"
#include "roam_sim/rgbd_camera.h"

namespace roam {
namespace alignment {
namespace test {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

/// Angle [rad] between two rotations.
inline double angleBetween(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

/// Optical frame at `eye` looking at `target`, image "down" as close to world -z as
/// the view allows.
inline Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = Eigen::Vector3d(0, 0, -1).cross(z).normalized();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = z.cross(x);
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

/// A 10 m room; tag `id` of edge `size` flush on the x = 5 wall, facing -x (yaw pi).
struct TagScene {
  sim::test::BoxRoomWorld world{Eigen::Vector3d(-5, -5, 0), Eigen::Vector3d(5, 5, 3)};
  Eigen::Vector3d tag_centre{5.0, 0.3, 1.0};
  int id = 7;
  double size = 0.4;
  sim::CameraModel camera = sim::CameraModel::fromHorizontalFov(640, 480, 87.0 * kDeg);
  sim::Appearance appearance;
  sim::RenderNoise noise;

  TagScene() {
    using namespace sim::test;
    appearance.classes = {{kFloor, {{120, 110, 100}}},  {kCeiling, {{230, 230, 230}}}, {kWallXMin, {{180, 90, 60}}},
                          {kWallXMax, {{60, 90, 180}}}, {kWallYMin, {{90, 180, 60}}},  {kWallYMax, {{180, 180, 60}}}};
  }

  Eigen::Isometry3d worldTTag() const {
    return uprightTagPose(tag_centre.x(), tag_centre.y(), tag_centre.z(), kPi);
  }

  PinholeIntrinsics intrinsics() const { return {camera.fx(), camera.fy(), camera.cx(), camera.cy()}; }

  /// The rendered RGB image from world_T_camera, as grey; `copy_offset` (world
  /// frame, non-zero) prints a second copy of the tag beside the first.
  GreyImage greyFrom(const Eigen::Isometry3d& world_T_camera, uint64_t seed = 3,
                     const Eigen::Vector3d& copy_offset = Eigen::Vector3d::Zero()) const {
    std::vector<sim::AprilTagPlacement> tags{sim::AprilTagPlacement(id, size, worldTTag(), sim::test::kWallXMax)};
    if (!copy_offset.isZero()) {
      Eigen::Isometry3d copy = worldTTag();
      copy.translation() += copy_offset;
      tags.emplace_back(id, size, copy, sim::test::kWallXMax);
    }
    const sim::RgbdFrame frame = sim::render(world, camera, world_T_camera, tags, appearance, noise, seed);
    return toGrey(frame.rgb.data(), frame.rgb.size(), frame.width, frame.height, 3 * frame.width,
                  PixelFormat::kRgb8);
  }

  /// A camera `distance` m in front of the tag, `yaw` to its side, looking at it.
  Eigen::Isometry3d viewFrom(double distance, double yaw) const {
    return lookAt(tag_centre + distance * Eigen::Vector3d(-std::cos(yaw), std::sin(yaw), -0.1), tag_centre);
  }
};

}  // namespace test
}  // namespace alignment
}  // namespace roam

#endif
