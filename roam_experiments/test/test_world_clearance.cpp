#include <gtest/gtest.h>

#include <stdexcept>

#include "roam_experiments/world_clearance.h"

namespace roam {
namespace experiments {
namespace {

// A 4 m x 4 m world with one wall x in [1.0, 1.2] across it, 1 m high, and a ceiling
// slab at 2 m (above the band: not an obstacle).
sim::VoxelWorld wallWorld() {
  sim::VoxelWorld world(Eigen::Vector3d(-2, -2, 0), Eigen::Vector3d(2, 2, 2.4));
  world.fillBox(Eigen::Vector3d(1.0, -2, 0), Eigen::Vector3d(1.2, 2, 1.0), 2);
  world.fillBox(Eigen::Vector3d(-2, -2, 2.0), Eigen::Vector3d(2, 2, 2.4), 3);
  return world;
}

TEST(WorldClearance, DistanceToTheNearestObstacleColumn) {
  const WorldClearance clearance(wallWorld(), ClearanceOptions());
  EXPECT_NEAR(clearance.at({0.0, 0.0}), 1.0, 0.06);
  EXPECT_NEAR(clearance.at({-1.0, 1.0}), 2.0, 0.06);
  EXPECT_NEAR(clearance.at({1.7, 0.0}), 0.5, 0.06);
  EXPECT_EQ(clearance.at({1.1, 0.0}), 0.0);  // in the wall
  EXPECT_EQ(clearance.at({5.0, 0.0}), 0.0);  // outside the world
}

TEST(WorldClearance, RandomFreePosesKeepTheirClearanceAndRepeat) {
  const WorldClearance clearance(wallWorld(), ClearanceOptions());
  const std::vector<PlanarPose> a = clearance.randomFreePoses(20, 0.8, 7), b = clearance.randomFreePoses(20, 0.8, 7);
  ASSERT_EQ(a.size(), 20u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_GE(clearance.at(a[i].position()), 0.8);
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].yaw, b[i].yaw);
  }
  EXPECT_NE(clearance.randomFreePoses(1, 0.8, 8)[0].x, a[0].x);
  EXPECT_THROW(clearance.randomFreePoses(1, 5.0, 7), std::runtime_error);
}

TEST(WorldClearance, RejectsBadOptions) {
  ClearanceOptions o;
  o.resolution = 0.0;
  EXPECT_THROW(WorldClearance(wallWorld(), o), std::invalid_argument);
}

}  // namespace
}  // namespace experiments
}  // namespace roam
