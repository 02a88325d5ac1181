// The tag the camera draws must be a real AprilTag to libapriltag: detected at its id,
// and estimate_tag_pose() with the camera's intrinsics must recover the true pose.

#include <apriltag/apriltag.h>
#include <apriltag/apriltag_pose.h>
#include <apriltag/tag36h11.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "box_room_world.h"
#include "roam_sim/rgbd_camera.h"

namespace roam {
namespace sim {
namespace {

using test::BoxRoomWorld;

constexpr double kPi = 3.14159265358979323846;
// [m], black border's outer edge. Not smaller: seen head-on at 2 m, a 0.25 m tag is
// ~70 px wide and libapriltag's own corner fit then tilts the pose by up to ~2.5 deg
// however exactly the tag is drawn (its line fit quantises edge points to half pixels).
constexpr double kTagSize = 0.4;
constexpr int kTagId = 42;

struct Detection {
  int id;
  Eigen::Isometry3d camera_T_tag;
};

// libapriltag on the grey version of the RGB image, as the alignment nodelet will run it.
std::vector<Detection> detect(const RgbdFrame& frame, const CameraModel& camera, double tag_size) {
  apriltag_family_t* family = tag36h11_create();
  apriltag_detector_t* detector = apriltag_detector_create();
  apriltag_detector_add_family(detector, family);
  detector->nthreads = 1;  // otherwise the library defaults, as the alignment nodelet uses them

  // Our own buffer wrapped as an image_u8_t: Debian's libapriltag exports no image
  // or matrix helpers (image_u8_create, matd_destroy), only the detector and the pose.
  std::vector<uint8_t> grey_pixels(static_cast<size_t>(frame.width) * frame.height);
  for (int v = 0; v < frame.height; ++v)
    for (int u = 0; u < frame.width; ++u) {
      const Rgb8 c = frame.rgbAt(u, v);
      grey_pixels[v * frame.width + u] = static_cast<uint8_t>((299 * c[0] + 587 * c[1] + 114 * c[2]) / 1000);
    }
  image_u8_t grey{frame.width, frame.height, frame.width, grey_pixels.data()};

  std::vector<Detection> out;
  zarray_t* detections = apriltag_detector_detect(detector, &grey);
  for (int i = 0; i < zarray_size(detections); ++i) {
    apriltag_detection_t* det;
    zarray_get(detections, i, &det);
    // libapriltag's corners put pixel i's centre at i + 0.5, CameraInfo (and
    // CameraModel) at i: the principal point moves by half a pixel between the two.
    apriltag_detection_info_t info{det, tag_size, camera.fx(), camera.fy(), camera.cx() + 0.5, camera.cy() + 0.5};
    apriltag_pose_t pose;
    estimate_tag_pose(&info, &pose);
    Detection d{det->id, Eigen::Isometry3d::Identity()};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) d.camera_T_tag.linear()(r, c) = MATD_EL(pose.R, r, c);
      d.camera_T_tag.translation()[r] = MATD_EL(pose.t, r, 0);
    }
    free(pose.R);  // what matd_destroy() does; Debian does not export it
    free(pose.t);
    out.push_back(d);
  }
  apriltag_detections_destroy(detections);
  apriltag_detector_destroy(detector);
  tag36h11_destroy(family);
  return out;
}

// Optical frame at `eye` looking at `target`, image "down" as close to world -z as the
// view allows, then rolled about the optical axis.
Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, double roll = 0) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = Eigen::Vector3d(0, 0, -1).cross(z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.linear() = T.linear() * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = eye;
  return T;
}

class TagDetectionTest : public ::testing::Test {
 protected:
  // A 10 m x 10 m x 3 m room; the tag hangs flush on the x = 5 wall, printed face
  // towards -x, upright: its x (right) is world -y, its y (down) world -z.
  BoxRoomWorld world{Eigen::Vector3d(-5, -5, 0), Eigen::Vector3d(5, 5, 3)};
  Eigen::Vector3d tag_centre{5.0, 0.3, 1.2};
  CameraModel camera = CameraModel::fromHorizontalFov(640, 480, 60.0 * kPi / 180.0);
  Appearance appearance;
  RenderNoise noise;

  void SetUp() override {
    appearance.classes = {{test::kFloor, {{120, 110, 100}}},  {test::kCeiling, {{230, 230, 230}}},
                          {test::kWallXMin, {{180, 90, 60}}}, {test::kWallXMax, {{60, 90, 180}}},
                          {test::kWallYMin, {{90, 180, 60}}}, {test::kWallYMax, {{180, 180, 60}}}};
  }

  AprilTagPlacement tag() const {
    Eigen::Isometry3d world_T_tag = Eigen::Isometry3d::Identity();
    world_T_tag.linear().col(0) = Eigen::Vector3d(0, -1, 0);
    world_T_tag.linear().col(1) = Eigen::Vector3d(0, 0, -1);
    world_T_tag.linear().col(2) = Eigen::Vector3d(1, 0, 0);
    world_T_tag.translation() = tag_centre;
    return AprilTagPlacement(kTagId, kTagSize, world_T_tag, test::kWallXMax);
  }

  // Renders from world_T_camera, detects, and checks id and pose against the truth.
  void expectDetectedAtTruePose(const Eigen::Isometry3d& world_T_camera) {
    const AprilTagPlacement placement = tag();
    const RgbdFrame frame = render(world, camera, world_T_camera, {placement}, appearance, noise, 7);
    const std::vector<Detection> detections = detect(frame, camera, kTagSize);
    ASSERT_EQ(detections.size(), 1u);
    EXPECT_EQ(detections[0].id, kTagId);
    const Eigen::Isometry3d truth = world_T_camera.inverse() * placement.worldTTag();
    const double position_error = (detections[0].camera_T_tag.translation() - truth.translation()).norm();
    const double angle_error =
        Eigen::AngleAxisd(detections[0].camera_T_tag.linear().transpose() * truth.linear()).angle();
    EXPECT_LT(position_error, 0.02) << "true position " << truth.translation().transpose() << ", detected "
                                    << detections[0].camera_T_tag.translation().transpose();
    EXPECT_LT(angle_error, 2.0 * kPi / 180.0) << "angle error " << angle_error * 180 / kPi << " deg";
  }
};

TEST_F(TagDetectionTest, FrontalTagAtOneAndAHalfMetresIsDetectedAtItsPose) {
  expectDetectedAtTruePose(lookAt(tag_centre - Eigen::Vector3d(1.5, 0, 0), tag_centre));
}

TEST_F(TagDetectionTest, TagOffCentreAtTwoMetresIsDetectedAtItsPose) {
  // The camera looks past the tag, so it sits away from the principal point.
  expectDetectedAtTruePose(lookAt(tag_centre - Eigen::Vector3d(2.0, 0, 0), tag_centre + Eigen::Vector3d(0, 0.5, 0.3)));
}

TEST_F(TagDetectionTest, ViewsFromOneToTwoMetresFrontalToObliqueAreDetectedAtTheirPoses) {
  // Up to 35 deg to the side and 15 deg from above; rolled cameras, including upside
  // down, where the tag must decode with the rotation carried into the pose.
  for (const double distance : {1.0, 2.0})
    for (const double yaw_deg : {0.0, 20.0, 35.0})
      for (const double pitch_deg : {0.0, 15.0})
        for (const double roll_deg : {0.0, 10.0, 180.0}) {
          SCOPED_TRACE(::testing::Message() << distance << " m, yaw " << yaw_deg << ", pitch " << pitch_deg
                                            << ", roll " << roll_deg << " deg");
          const double yaw = yaw_deg * kPi / 180.0, pitch = pitch_deg * kPi / 180.0;
          const Eigen::Vector3d eye =
              tag_centre + distance * Eigen::Vector3d(-std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                                                      std::sin(pitch));
          expectDetectedAtTruePose(lookAt(eye, tag_centre, roll_deg * kPi / 180.0));
        }
}

TEST_F(TagDetectionTest, TagOutOfViewIsNotDetected) {
  const Eigen::Vector3d eye = tag_centre - Eigen::Vector3d(1.5, 0, 0);
  const Eigen::Isometry3d looking_away = lookAt(eye, eye - Eigen::Vector3d(1, 0, 0));
  const RgbdFrame frame = render(world, camera, looking_away, {tag()}, appearance, noise, 7);
  EXPECT_TRUE(detect(frame, camera, kTagSize).empty());
}

TEST_F(TagDetectionTest, TagHiddenBehindABoxIsNotDetected) {
  const BoxRoomWorld cluttered(Eigen::Vector3d(-5, -5, 0), Eigen::Vector3d(5, 5, 3),
                               {{Eigen::Vector3d(4.0, -0.5, 0.0), Eigen::Vector3d(4.3, 1.1, 2.0), test::kBox}});
  const Eigen::Isometry3d world_T_camera = lookAt(tag_centre - Eigen::Vector3d(1.5, 0, 0), tag_centre);
  const RgbdFrame frame = render(cluttered, camera, world_T_camera, {tag()}, appearance, noise, 7);
  EXPECT_TRUE(detect(frame, camera, kTagSize).empty());
  // ... while the same view without the box does see it.
  const RgbdFrame clear = render(world, camera, world_T_camera, {tag()}, appearance, noise, 7);
  EXPECT_EQ(detect(clear, camera, kTagSize).size(), 1u);
}

}  // namespace
}  // namespace sim
}  // namespace roam
