// Differential-drive kinematics: exact arcs, limits, stopping at a wall.
#include <gtest/gtest.h>

#include <cmath>

#include "roam_sim/diff_drive.h"

namespace roam {
namespace sim {
namespace {

/// A world with one solid: the half space x >= wall_x (0.5 m high and above).
class WallWorld : public World {
 public:
  explicit WallWorld(double wall_x) : wall_x_(wall_x) {}
  RayHit castRay(const Eigen::Vector3d&, const Eigen::Vector3d&, double) const override { return RayHit(); }
  uint16_t classAt(const Eigen::Vector3d& p) const override { return p.x() >= wall_x_ ? 2 : 0; }

 private:
  double wall_x_;
};

DiffDriveOptions unlimited() {
  DiffDriveOptions o;
  o.max_linear_acceleration = o.max_angular_acceleration = 1e9;
  return o;
}

TEST(DiffDrive, StraightLineAndQuarterCircle) {
  DiffDrive robot(unlimited());
  for (int i = 0; i < 100; ++i) robot.step(0.5, 0.0, 0.02, nullptr);  // 2 s at 0.5 m/s
  EXPECT_NEAR(robot.pose().x, 1.0, 1e-9);
  EXPECT_NEAR(robot.pose().y, 0.0, 1e-9);
  // A quarter circle of radius v / w = 1 m to the left: (1, 0) -> (2, 1), yaw pi/2.
  const double w = 0.5, seconds = (M_PI / 2) / w;
  const int steps = 1000;
  for (int i = 0; i < steps; ++i) robot.step(0.5, w, seconds / steps, nullptr);
  EXPECT_NEAR(robot.pose().x, 2.0, 1e-6);
  EXPECT_NEAR(robot.pose().y, 1.0, 1e-6);
  EXPECT_NEAR(robot.pose().yaw, M_PI / 2, 1e-9);
}

TEST(DiffDrive, ArcIsExactForAnyStepSize) {
  const Pose2D start{1.0, -2.0, 0.3};
  const Pose2D one = DiffDrive::integrate(start, 0.8, -0.4, 2.0);
  Pose2D many = start;
  for (int i = 0; i < 400; ++i) many = DiffDrive::integrate(many, 0.8, -0.4, 2.0 / 400);
  EXPECT_NEAR(one.x, many.x, 1e-9);
  EXPECT_NEAR(one.y, many.y, 1e-9);
  EXPECT_NEAR(one.yaw, many.yaw, 1e-9);
  // Turning on the spot moves nothing but the heading.
  const Pose2D spin = DiffDrive::integrate(start, 0.0, 1.0, 1.0);
  EXPECT_DOUBLE_EQ(spin.x, start.x);
  EXPECT_DOUBLE_EQ(spin.y, start.y);
  EXPECT_NEAR(spin.yaw, 1.3, 1e-12);
}

TEST(DiffDrive, SpeedAndAccelerationLimits) {
  DiffDriveOptions o;
  o.max_linear_speed = 1.0;
  o.max_linear_acceleration = 0.5;
  DiffDrive robot(o);
  robot.step(5.0, 0.0, 1.0, nullptr);
  EXPECT_DOUBLE_EQ(robot.linearVelocity(), 0.5);  // one second of 0.5 m/s^2
  EXPECT_NEAR(robot.pose().x, 0.5, 1e-12);
  robot.step(5.0, 9.0, 1.0, nullptr);
  EXPECT_DOUBLE_EQ(robot.linearVelocity(), 1.0);  // the speed limit
  EXPECT_DOUBLE_EQ(robot.angularVelocity(), o.max_angular_speed);
  EXPECT_TRUE(robot.step(std::nan(""), 0.0, 0.1, nullptr));  // ignored, nothing moves
  EXPECT_DOUBLE_EQ(robot.linearVelocity(), 1.0);
}

TEST(DiffDrive, StopsAtAWall) {
  const WallWorld world(3.0);
  DiffDrive robot(unlimited());
  int collisions = 0;
  for (int i = 0; i < 1000; ++i) collisions += !robot.step(1.0, 0.0, 0.01, &world);  // would reach x = 10
  EXPECT_GT(collisions, 0);
  // The footprint (0.5 m) stops short of the wall, within one step of it.
  EXPECT_LT(robot.pose().x, 2.5);
  EXPECT_GT(robot.pose().x, 2.5 - 0.011);
  EXPECT_DOUBLE_EQ(robot.linearVelocity(), 0.0);
  // It may turn away and leave.
  for (int i = 0; i < 100; ++i) robot.step(0.0, 1.5, 0.02, &world);
  EXPECT_TRUE(robot.step(1.0, 0.0, 0.01, &world));
}

TEST(DiffDrive, RejectsBadOptions) {
  DiffDriveOptions o;
  o.footprint_radius = 0.0;
  EXPECT_THROW(DiffDrive{o}, std::invalid_argument);
  o = DiffDriveOptions();
  o.body_max_z = 0.0;
  EXPECT_THROW(DiffDrive{o}, std::invalid_argument);
}

}  // namespace
}  // namespace sim
}  // namespace roam
