#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <stdexcept>

#include "box_room_world.h"
#include "roam_sim/rgbd_camera.h"

namespace roam {
namespace sim {
namespace {

using namespace test;  // BoxRoomWorld and its classes

constexpr double kPi = 3.14159265358979323846;

// Optical frame looking along world +x, image right = world -y, image down = world -z.
Eigen::Isometry3d facingPlusX(const Eigen::Vector3d& eye) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = Eigen::Vector3d(0, -1, 0);
  T.linear().col(1) = Eigen::Vector3d(0, 0, -1);
  T.linear().col(2) = Eigen::Vector3d(1, 0, 0);
  T.translation() = eye;
  return T;
}

// Where pixel (u, v) with its depth lies in the world: the inverse of the projection.
Eigen::Vector3d backProject(const RgbdFrame& frame, const CameraModel& camera, const Eigen::Isometry3d& world_T_camera,
                            int u, int v) {
  const double z = frame.depthAt(u, v);
  return world_T_camera * Eigen::Vector3d((u - camera.cx()) / camera.fx() * z, (v - camera.cy()) / camera.fy() * z, z);
}

class RgbdCameraTest : public ::testing::Test {
 protected:
  // 10 m x 10 m x 3 m; the camera stands at (1, 0.5, 1.5), 4 m from the x = 5 wall.
  BoxRoomWorld room{Eigen::Vector3d(-5, -5, 0), Eigen::Vector3d(5, 5, 3)};
  Eigen::Isometry3d world_T_camera = facingPlusX(Eigen::Vector3d(1, 0.5, 1.5));
  CameraModel camera;
  Appearance appearance;
  RenderNoise exact{0.0, 0.0};

  void SetUp() override {
    appearance.classes = {{kFloor, {{120, 110, 100}}},  {kCeiling, {{230, 230, 230}}}, {kWallXMin, {{180, 90, 60}}},
                          {kWallXMax, {{60, 90, 180}}}, {kWallYMin, {{90, 180, 60}}},  {kWallYMax, {{180, 180, 60}}},
                          {kBox, {{200, 40, 200}}}};
  }
};

TEST_F(RgbdCameraTest, WithoutNoiseDepthIsTheAnalyticDistance) {
  const RgbdFrame frame = render(room, camera, world_T_camera, {}, appearance, exact, 1);
  ASSERT_EQ(frame.width, 160);
  ASSERT_EQ(frame.height, 120);
  std::map<uint16_t, int> seen;
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const uint16_t label = frame.labelAt(u, v);
      ++seen[label];
      const Eigen::Vector3d p = backProject(frame, camera, world_T_camera, u, v);
      // z-depth to a wall square to the optical axis is the same for every pixel.
      if (label == kWallXMax) EXPECT_FLOAT_EQ(frame.depthAt(u, v), 4.0f) << u << ", " << v;
      else if (label == kFloor) EXPECT_NEAR(p.z(), 0.0, 1e-5) << u << ", " << v;
      else if (label == kCeiling) EXPECT_NEAR(p.z(), 3.0, 1e-5) << u << ", " << v;
      else ADD_FAILURE() << "pixel " << u << ", " << v << " sees class " << label;
    }
  }
  // 87 deg x 71 deg from 1.5 m above the floor: the wall fills the middle, floor and
  // ceiling the top and bottom rows.
  EXPECT_GT(seen[kWallXMax], 10000);
  EXPECT_GT(seen[kFloor], 500);
  EXPECT_GT(seen[kCeiling], 500);
  EXPECT_EQ(frame.labelAt(80, 0), kCeiling);
  EXPECT_EQ(frame.labelAt(80, 119), kFloor);
}

TEST_F(RgbdCameraTest, AnyOrientationBackProjectsOntoTheLabelledFace) {
  Eigen::Isometry3d tilted = world_T_camera;
  tilted.linear() = (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX())).toRotationMatrix() * world_T_camera.linear();
  const CameraModel wide = CameraModel::fromHorizontalFov(64, 48, 100.0 * kPi / 180.0);
  const RgbdFrame frame = render(room, wide, tilted, {}, appearance, exact, 1);
  const std::map<uint16_t, std::pair<int, double>> plane = {{kFloor, {2, 0.0}},     {kCeiling, {2, 3.0}},
                                                            {kWallXMin, {0, -5.0}}, {kWallXMax, {0, 5.0}},
                                                            {kWallYMin, {1, -5.0}}, {kWallYMax, {1, 5.0}}};
  for (int v = 0; v < frame.height; ++v)
    for (int u = 0; u < frame.width; ++u) {
      const auto face = plane.at(frame.labelAt(u, v));
      EXPECT_NEAR(backProject(frame, wide, tilted, u, v)[face.first], face.second, 1e-4) << u << ", " << v;
    }
}

TEST_F(RgbdCameraTest, NothingWithinMaxRangeIsNoReturn) {
  const CameraModel short_range = CameraModel::fromHorizontalFov(160, 120, 0.5, 10.0, 3.0);  // wall at 4 m
  const RgbdFrame frame = render(room, short_range, world_T_camera, {}, appearance, exact, 1);
  for (int v = 0; v < frame.height; ++v)
    for (int u = 0; u < frame.width; ++u) {
      ASSERT_EQ(frame.depthAt(u, v), 0.0f);
      ASSERT_EQ(frame.labelAt(u, v), 0);
      ASSERT_EQ(frame.rgbAt(u, v), appearance.background_rgb);
    }
}

TEST_F(RgbdCameraTest, RangeNoiseIsGaussianWithTheSetSigmaAlongTheRay) {
  for (const double sigma : {0.1, 0.3}) {
    const RenderNoise noise{sigma, 0.0};
    const RgbdFrame frame = render(room, camera, world_T_camera, {}, appearance, noise, 99);
    const RgbdFrame truth = render(room, camera, world_T_camera, {}, appearance, exact, 99);
    double sum = 0, sum_sq = 0;
    int n = 0, within_one_sigma = 0;
    for (int v = 0; v < frame.height; ++v)
      for (int u = 0; u < frame.width; ++u) {
        ASSERT_GT(frame.depthAt(u, v), 0.0f);
        const double ray_z = camera.ray(u, v).z();  // depth = range * ray_z
        const double error = (frame.depthAt(u, v) - truth.depthAt(u, v)) / ray_z;
        sum += error;
        sum_sq += error * error;
        within_one_sigma += std::abs(error) < sigma;
        ++n;
      }
    const double mean = sum / n, sd = std::sqrt(sum_sq / n - mean * mean);
    EXPECT_NEAR(sd, sigma, 0.1 * sigma);
    EXPECT_NEAR(mean, 0.0, 4 * sigma / std::sqrt(n));
    EXPECT_NEAR(static_cast<double>(within_one_sigma) / n, 0.6827, 0.02);  // a normal, not any spread
  }
}

TEST_F(RgbdCameraTest, LabelsAreMisclassifiedAtTheSetRateUniformlyIntoOtherClasses) {
  const CameraModel vga = CameraModel::fromHorizontalFov(640, 480, 87.0 * kPi / 180.0);
  const RgbdFrame truth = render(room, vga, world_T_camera, {}, appearance, exact, 5);
  for (const double p : {0.05, 0.2}) {
    const RenderNoise noise{0.0, p};
    const RgbdFrame frame = render(room, vga, world_T_camera, {}, appearance, noise, 5);
    std::map<uint16_t, int> true_count, wrong_as;
    int wrong = 0;
    const int n = vga.width() * vga.height();
    for (int i = 0; i < n; ++i) {
      ASSERT_EQ(frame.depth[i], truth.depth[i]);  // the label noise leaves depth alone
      ++true_count[truth.label[i]];
      if (frame.label[i] == truth.label[i]) continue;
      ++wrong;
      ++wrong_as[frame.label[i]];
    }
    EXPECT_NEAR(static_cast<double>(wrong) / n, p, 0.1 * p);
    // A mistake picks one of the six other classes uniformly, so class c is the wrong
    // answer for p / 6 of the pixels of every other true class.
    const int others = static_cast<int>(appearance.classes.size()) - 1;
    for (const ClassColour& c : appearance.classes) {
      const double expected = (n - true_count[c.id]) * p / others;
      EXPECT_NEAR(wrong_as[c.id], expected, 0.1 * expected) << "class " << c.id;
    }
    EXPECT_EQ(wrong_as.count(0), 0u);  // a hit never turns into free space
  }
}

TEST_F(RgbdCameraTest, AClassOutsideThePaletteIsGreyAndMisclassifiedIntoAnyPaletteClass) {
  appearance.classes = {{kFloor, {{120, 110, 100}}}, {kCeiling, {{230, 230, 230}}}};
  const RgbdFrame frame = render(room, camera, world_T_camera, {}, appearance, RenderNoise{0.0, 0.5}, 3);
  const RgbdFrame truth = render(room, camera, world_T_camera, {}, appearance, exact, 3);
  std::map<uint16_t, int> wall_labels;
  for (size_t i = 0; i < frame.label.size(); ++i)
    if (truth.label[i] == kWallXMax) ++wall_labels[frame.label[i]];
  EXPECT_EQ(wall_labels.size(), 3u);  // the true wall class, floor and ceiling
  EXPECT_NEAR(wall_labels[kFloor], wall_labels[kCeiling], 0.1 * wall_labels[kFloor]);
  const Rgb8 grey = appearance.unknown_class_rgb;
  const double ambient = appearance.ambient;  // the x = 5 wall faces away from the light
  const auto shaded = static_cast<uint8_t>(std::lround(grey[0] * ambient));
  EXPECT_EQ(frame.rgbAt(80, 60), (Rgb8{{shaded, shaded, shaded}}));
}

TEST_F(RgbdCameraTest, ColourIsTheClassColourShadedByTheLight) {
  const RgbdFrame frame = render(room, camera, world_T_camera, {}, appearance, exact, 1);
  const double a = appearance.ambient;
  const Eigen::Vector3d light = appearance.light_direction.normalized();
  auto expected = [&](const Rgb8& albedo, double lambert) {
    Rgb8 out;
    for (int c = 0; c < 3; ++c) out[c] = static_cast<uint8_t>(std::lround(albedo[c] * (a + (1 - a) * lambert)));
    return out;
  };
  EXPECT_EQ(frame.rgbAt(80, 119), expected(appearance.classes[0].rgb, light.z()));  // floor faces up, lit
  EXPECT_EQ(frame.rgbAt(80, 0), expected(appearance.classes[1].rgb, 0.0));         // ceiling faces down
  EXPECT_EQ(frame.rgbAt(80, 60), expected(appearance.classes[3].rgb, 0.0));        // x = 5 wall faces -x
  const RgbdFrame back = render(room, camera, facingPlusX(Eigen::Vector3d(1, 0.5, 1.5)) *
                                                  Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitY()),
                                {}, appearance, exact, 1);
  EXPECT_EQ(back.labelAt(80, 60), kWallXMin);
  EXPECT_EQ(back.rgbAt(80, 60), expected(appearance.classes[2].rgb, light.x()));  // x = -5 wall faces +x
}

// A 1 m tag facing -x with its centre at (x, 0.5, 1.5), straight ahead of the camera.
AprilTagPlacement tagAhead(double x, uint16_t class_id) {
  return AprilTagPlacement(3, 1.0, facingPlusX(Eigen::Vector3d(x, 0.5, 1.5)), class_id);
}

TEST_F(RgbdCameraTest, ATagIsTheNearestSurfaceWhereItIsSeen) {
  // Pixel (80, 60) looks at the tag centre; u_border at the middle of the black border
  // ring, 3.5 cells (of 1/8 m) left of it, where one pixel (~0.05 m at 4 m) lies wholly
  // inside the ring; u_past 0.2 m beyond the pattern's right edge, at the wall.
  const double cell = 1.0 / 8;
  const double border_u = camera.cx() - camera.fx() * (4 * cell - 0.5 * cell) / 4.0;
  const int u_border = static_cast<int>(std::lround(border_u));
  const int u_past = static_cast<int>(std::lround(camera.cx() + camera.fx() * (6 * cell + 0.2) / 4.0));

  // Flush on the x = 5 wall: the tag wins the tie with the wall.
  const RgbdFrame flush = render(room, camera, world_T_camera, {tagAhead(5.0, kBox)}, appearance, exact, 1);
  EXPECT_FLOAT_EQ(flush.depthAt(80, 60), 4.0f);
  EXPECT_EQ(flush.labelAt(80, 60), kBox);
  EXPECT_EQ(flush.labelAt(u_border, 60), kBox);
  EXPECT_EQ(flush.rgbAt(u_border, 60), (Rgb8{{0, 0, 0}}));  // black border, fully covered pixel
  EXPECT_EQ(flush.labelAt(u_past, 60), kWallXMax);
  const Rgb8 centre = flush.rgbAt(80, 60);
  EXPECT_TRUE(centre[0] == centre[1] && centre[1] == centre[2]);  // black and white only

  // Standing 1 m in front of the wall.
  const RgbdFrame standing = render(room, camera, world_T_camera, {tagAhead(4.0, kBox)}, appearance, exact, 1);
  EXPECT_FLOAT_EQ(standing.depthAt(80, 60), 3.0f);
  EXPECT_FLOAT_EQ(standing.depthAt(u_past, 60), 4.0f);

  // Behind a box, it is hidden.
  const BoxRoomWorld cluttered(Eigen::Vector3d(-5, -5, 0), Eigen::Vector3d(5, 5, 3),
                               {{Eigen::Vector3d(2.9, 0.0, 1.0), Eigen::Vector3d(3.0, 1.0, 2.0), kBox}});
  const RgbdFrame hidden = render(cluttered, camera, world_T_camera, {tagAhead(5.0, kCeiling)}, appearance, exact, 1);
  EXPECT_FLOAT_EQ(hidden.depthAt(80, 60), 1.9f);
  EXPECT_EQ(hidden.labelAt(80, 60), kBox);

  // Seen from behind (its face turned to the wall), it is not drawn.
  const AprilTagPlacement turned(3, 1.0, facingPlusX(Eigen::Vector3d(4.0, 0.5, 1.5)) *
                                              Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitY()), kBox);
  const RgbdFrame back = render(room, camera, world_T_camera, {turned}, appearance, exact, 1);
  EXPECT_FLOAT_EQ(back.depthAt(80, 60), 4.0f);
  EXPECT_EQ(back.labelAt(80, 60), kWallXMax);
}

TEST_F(RgbdCameraTest, RejectsBadNoiseAndPalettes) {
  EXPECT_THROW(render(room, camera, world_T_camera, {}, appearance, RenderNoise{-0.1, 0.05}, 1), std::invalid_argument);
  EXPECT_THROW(render(room, camera, world_T_camera, {}, appearance, RenderNoise{0.1, 1.5}, 1), std::invalid_argument);
  Appearance repeated = appearance;
  repeated.classes.push_back({kFloor, {{1, 2, 3}}});
  EXPECT_THROW(render(room, camera, world_T_camera, {}, repeated, exact, 1), std::invalid_argument);
  Appearance free_class = appearance;
  free_class.classes.push_back({0, {{1, 2, 3}}});
  EXPECT_THROW(render(room, camera, world_T_camera, {}, free_class, exact, 1), std::invalid_argument);
}

TEST_F(RgbdCameraTest, SameSeedSameFrameOtherSeedOtherNoise) {
  const RenderNoise noise;  // the defaults: 0.1 m, 5 %
  EXPECT_DOUBLE_EQ(noise.range_sigma, 0.1);
  EXPECT_DOUBLE_EQ(noise.misclassification_probability, 0.05);
  const RgbdFrame a = render(room, camera, world_T_camera, {}, appearance, noise, 1234);
  const RgbdFrame b = render(room, camera, world_T_camera, {}, appearance, noise, 1234);
  const RgbdFrame c = render(room, camera, world_T_camera, {}, appearance, noise, 1235);
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_EQ(a.label, b.label);
  EXPECT_EQ(a.rgb, b.rgb);
  int depth_differs = 0, label_differs = 0;
  for (size_t i = 0; i < a.depth.size(); ++i) {
    depth_differs += a.depth[i] != c.depth[i];
    label_differs += a.label[i] != c.label[i];
  }
  EXPECT_GT(depth_differs, static_cast<int>(0.99 * a.depth.size()));
  EXPECT_GT(label_differs, static_cast<int>(0.05 * a.depth.size()));  // ~2 x 5 % of pixels
}

}  // namespace
}  // namespace sim
}  // namespace roam
