#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "roam_sim/camera_model.h"

namespace roam {
namespace sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(CameraModel, DefaultsAre160x120At10HzAnd10m) {
  const CameraModel camera;
  EXPECT_EQ(camera.width(), 160);
  EXPECT_EQ(camera.height(), 120);
  EXPECT_DOUBLE_EQ(camera.rateHz(), 10.0);
  EXPECT_DOUBLE_EQ(camera.maxRange(), 10.0);
  EXPECT_NEAR(camera.horizontalFov(), 87.0 * kPi / 180.0, 1e-12);
}

TEST(CameraModel, FieldOfViewSpansTheOuterPixelEdges) {
  const CameraModel camera = CameraModel::fromHorizontalFov(640, 480, kPi / 2);
  EXPECT_DOUBLE_EQ(camera.fx(), 320.0);  // tan(45 deg) = 1: half the width
  EXPECT_DOUBLE_EQ(camera.fy(), camera.fx());
  EXPECT_DOUBLE_EQ(camera.cx(), 319.5);
  EXPECT_DOUBLE_EQ(camera.cy(), 239.5);
  // The left edge of pixel 0 and the right edge of pixel 639 lie 45 deg off axis.
  const Eigen::Vector3d left = camera.ray(-0.5, camera.cy()), right = camera.ray(639.5, camera.cy());
  EXPECT_NEAR(std::atan2(-left.x(), left.z()), kPi / 4, 1e-12);
  EXPECT_NEAR(std::atan2(right.x(), right.z()), kPi / 4, 1e-12);
}

TEST(CameraModel, RaysFollowTheOpticalFrame) {
  const CameraModel camera = CameraModel::fromIntrinsics(100, 80, 50, 60, 40, 30);
  const Eigen::Vector3d centre = camera.ray(40, 30);
  EXPECT_NEAR((centre - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-15);
  // Right of the principal point is +x, below it +y, and the ray projects back to its pixel.
  const Eigen::Vector3d r = camera.ray(90, 70);
  EXPECT_NEAR(r.norm(), 1.0, 1e-15);
  EXPECT_GT(r.x(), 0);
  EXPECT_GT(r.y(), 0);
  EXPECT_NEAR(camera.fx() * r.x() / r.z() + camera.cx(), 90, 1e-12);
  EXPECT_NEAR(camera.fy() * r.y() / r.z() + camera.cy(), 70, 1e-12);
  const Eigen::Matrix3d K = camera.K();
  EXPECT_EQ(K(0, 0), 50);
  EXPECT_EQ(K(1, 1), 60);
  EXPECT_EQ(K(0, 2), 40);
  EXPECT_EQ(K(1, 2), 30);
  EXPECT_EQ(K(2, 2), 1);
}

TEST(CameraModel, OpticalAxesSeenFromARep103Body) {
  const Eigen::Isometry3d body_T_optical = cameraBodyToOptical();
  // Optical z is the body's forward x, optical x its right (-y), optical y its down (-z).
  EXPECT_TRUE(body_T_optical.linear().col(2).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(body_T_optical.linear().col(0).isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(body_T_optical.linear().col(1).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(body_T_optical.linear().determinant(), 1.0, 1e-15);
  EXPECT_TRUE(body_T_optical.translation().isZero());
}

TEST(CameraModel, RejectsImpossibleModels) {
  EXPECT_THROW(CameraModel::fromHorizontalFov(0, 120, 1.0), std::invalid_argument);
  EXPECT_THROW(CameraModel::fromHorizontalFov(160, 120, 0.0), std::invalid_argument);
  EXPECT_THROW(CameraModel::fromHorizontalFov(160, 120, kPi), std::invalid_argument);
  EXPECT_THROW(CameraModel::fromHorizontalFov(160, 120, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(CameraModel::fromHorizontalFov(160, 120, 1.0, 10.0, -1.0), std::invalid_argument);
  EXPECT_THROW(CameraModel::fromIntrinsics(160, 120, 0, 100, 80, 60), std::invalid_argument);
  EXPECT_THROW(CameraModel::fromIntrinsics(160, 120, 100, 100, NAN, 60), std::invalid_argument);
}

}  // namespace
}  // namespace sim
}  // namespace roam
