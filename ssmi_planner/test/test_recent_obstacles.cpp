// The follower's obstacle layer: which end points count, for how long, and that a table
// edge the map's grid lost stops a base that would drive into it.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "ssmi_planner/motion_check.h"
#include "ssmi_planner/recent_obstacles.h"
#include "ssmi_planner/robot_trail.h"

namespace roam {
namespace {

const Eigen::Vector3d kSensor(0.0, 0.0, 0.5);

/// Options that count a cell from its first scan, so that one test checks one thing.
RecentObstaclesOptions oneScan() {
  RecentObstaclesOptions o;
  o.min_scans = 1;
  return o;
}

TEST(RecentObstacles, ACellCountsFromItsSecondScanNotFromManyPointsOfOne) {
  RecentObstacles layer;  // min_scans 2
  const std::vector<Eigen::Vector3d> edge = {{1.01, 0.01, 0.72}, {1.02, 0.02, 0.73}, {1.03, 0.04, 0.74}};
  EXPECT_FALSE(layer.insert(edge, kSensor, 0.0, 10.0));
  EXPECT_FALSE(layer.insert(edge, kSensor, 0.0, 10.0));  // the same scan again (same stamp)
  EXPECT_EQ(layer.size(), 0u);
  EXPECT_TRUE(layer.insert(edge, kSensor, 0.0, 10.1));
  ASSERT_EQ(layer.size(), 1u);
  const std::vector<Eigen::Vector2d> cells = layer.obstacles();
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_NEAR(cells[0].x(), 1.025, 1e-9);  // the centre of the 5 cm cell [1.00, 1.05)
  EXPECT_NEAR(cells[0].y(), 0.025, 1e-9);
  EXPECT_FALSE(layer.insert(edge, kSensor, 0.0, 10.2));  // seen again: nothing new
}

TEST(RecentObstacles, CellsOnTheNegativeSideHaveTheirOwnCentres) {
  RecentObstacles layer(oneScan());
  layer.insert({{-0.01, -1.23, 0.5}}, kSensor, 0.0, 1.0);
  const std::vector<Eigen::Vector2d> cells = layer.obstacles();
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_NEAR(cells[0].x(), -0.025, 1e-9);
  EXPECT_NEAR(cells[0].y(), -1.225, 1e-9);
}

TEST(RecentObstacles, OnlyTheBaseHeightBandAboveTheRobotsGroundCounts) {
  RecentObstacles layer(oneScan());  // band (0.25, 1.2] above the ground
  const double ground = 1.0;         // the robot drives on a floor 1 m up
  layer.insert({{1.01, 0.0, 1.10}, {1.51, 0.0, 1.24}, {2.01, 0.0, 1.26}, {2.51, 0.0, 2.19}, {2.91, 0.0, 2.25}},
               Eigen::Vector3d(0.0, 0.0, 1.5), ground, 1.0);
  const std::vector<Eigen::Vector2d> cells = layer.obstacles();
  ASSERT_EQ(cells.size(), 2u);  // 1.26 and 2.19; the floor at 1.10 and 1.24 and 2.25 overhead are not
  for (const Eigen::Vector2d& c : cells) EXPECT_TRUE(std::fabs(c.x() - 2.025) < 1e-9 || std::fabs(c.x() - 2.525) < 1e-9);
}

TEST(RecentObstacles, FloorPointsOutvoteTheOneNoiseLifted) {
  RecentObstacles layer(oneScan());
  std::vector<Eigen::Vector3d> scan = {{1.01, 0.01, 0.02}, {1.02, 0.02, -0.01}, {1.03, 0.03, 0.30},  // 2 floor, 1 up
                                       {2.01, 0.01, 0.01}, {2.02, 0.02, 0.40}, {2.03, 0.03, 0.50}};  // 1 floor, 2 up
  layer.insert(scan, kSensor, 0.0, 1.0);
  ASSERT_EQ(layer.size(), 1u);
  EXPECT_NEAR(layer.obstacles()[0].x(), 2.025, 1e-9);
}

TEST(RecentObstacles, FartherThanTheRangeIsLeftToTheMap) {
  RecentObstacles layer(oneScan());  // 3 m
  const Eigen::Vector3d sensor(10.0, 10.0, 0.5);
  layer.insert({{12.91, 10.0, 0.5}, {10.0, 13.1, 0.5}, {12.2, 12.2, 0.5}}, sensor, 0.0, 1.0);
  ASSERT_EQ(layer.size(), 1u);  // 2.9 m; 3.1 m and 3.11 m (diagonal) are not
  EXPECT_NEAR(layer.obstacles()[0].x(), 12.925, 1e-9);
}

TEST(RecentObstacles, NearerThanTheMinimumRangeIsLeftOut) {
  RecentObstacles layer(oneScan());  // 0.2 m
  // A floor point the noise pulled to 0.07 m before a lens 0.3 m up, one at 0.25 m.
  const Eigen::Vector3d lens(0.18, 0.0, 0.3);
  layer.insert({{0.225, -0.025, 0.25}, {0.43, 0.0, 0.29}}, lens, 0.0, 1.0);
  ASSERT_EQ(layer.size(), 1u);
  EXPECT_NEAR(layer.obstacles()[0].x(), 0.425, 1e-9);
}

TEST(RecentObstacles, VotesFartherApartThanTheWindowDoNotAddUp) {
  RecentObstaclesOptions o;  // min_scans 2, vote_window 1 s
  o.lifetime = 100.0;
  RecentObstacles layer(o);
  const std::vector<Eigen::Vector3d> lifted = {{1.01, 0.01, 0.3}};
  EXPECT_FALSE(layer.insert(lifted, kSensor, 0.0, 0.0));
  EXPECT_FALSE(layer.insert(lifted, kSensor, 0.0, 1.5));  // 1.5 s later: starts afresh
  EXPECT_FALSE(layer.insert(lifted, kSensor, 0.0, 3.0));
  EXPECT_EQ(layer.size(), 0u);
  EXPECT_TRUE(layer.insert(lifted, kSensor, 0.0, 3.9));  // 0.9 s after the last: counts
  EXPECT_EQ(layer.size(), 1u);
  // Once it counts, it is kept for the lifetime, however long it is out of view.
  EXPECT_FALSE(layer.insert({}, kSensor, 0.0, 60.0));
  EXPECT_EQ(layer.size(), 1u);
}

TEST(RecentObstacles, ACellNotSeenForItsLifetimeIsForgottenSeeingItAgainKeepsIt) {
  RecentObstaclesOptions o = oneScan();
  o.lifetime = 5.0;
  RecentObstacles layer(o);
  layer.insert({{1.01, 0.0, 0.5}}, kSensor, 0.0, 0.0);
  layer.insert({{2.01, 0.0, 0.5}}, kSensor, 0.0, 3.0);
  EXPECT_FALSE(layer.expire(4.9));
  EXPECT_EQ(layer.size(), 2u);
  EXPECT_TRUE(layer.expire(5.1));  // the first one, last seen at 0
  ASSERT_EQ(layer.size(), 1u);
  EXPECT_NEAR(layer.obstacles()[0].x(), 2.025, 1e-9);
  layer.insert({{2.01, 0.0, 0.5}}, kSensor, 0.0, 7.0);  // seen again at 7: kept past 8
  EXPECT_FALSE(layer.expire(11.9));
  EXPECT_EQ(layer.size(), 1u);
  EXPECT_TRUE(layer.insert({}, kSensor, 0.0, 12.1));  // a scan expires what is old too
  EXPECT_EQ(layer.size(), 0u);
}

TEST(RecentObstacles, NonFinitePointsAndPosesAreSkipped) {
  RecentObstacles layer(oneScan());
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  layer.insert({{nan, 0.0, 0.5}, {1.0, inf, 0.5}, {1.0, 0.0, nan}, {1e300, 0.0, 0.5}}, kSensor, 0.0, 1.0);
  EXPECT_EQ(layer.size(), 0u);
  layer.insert({{1.0, 0.0, 0.5}}, Eigen::Vector3d(nan, 0.0, 0.5), 0.0, 2.0);
  layer.insert({{1.0, 0.0, 0.5}}, kSensor, nan, 3.0);
  layer.insert({{1.0, 0.0, 0.5}}, kSensor, 0.0, nan);
  EXPECT_EQ(layer.size(), 0u);
  layer.insert({{1.0, 0.0, 0.5}}, kSensor, 0.0, 4.0);
  EXPECT_EQ(layer.size(), 1u);
}

TEST(RecentObstacles, BadOptionsAreRefusedByName) {
  auto message = [](const RecentObstaclesOptions& o) -> std::string {
    try {
      o.validate();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(message(RecentObstaclesOptions()), "");
  const std::vector<std::pair<std::string, std::function<void(RecentObstaclesOptions&)>>> bad = {
      {"min_z", [](RecentObstaclesOptions& o) { o.max_z = o.min_z; }},
      {"max_range", [](RecentObstaclesOptions& o) { o.max_range = 0.0; }},
      {"min_range", [](RecentObstaclesOptions& o) { o.min_range = o.max_range; }},
      {"lifetime", [](RecentObstaclesOptions& o) { o.lifetime = std::numeric_limits<double>::infinity(); }},
      {"min_scans", [](RecentObstaclesOptions& o) { o.min_scans = 0; }},
      {"vote_window", [](RecentObstaclesOptions& o) { o.vote_window = 0.0; }},
      {"cell_size", [](RecentObstaclesOptions& o) { o.cell_size = -0.05; }},
  };
  for (const auto& [name, spoil] : bad) {
    RecentObstaclesOptions o;
    spoil(o);
    EXPECT_EQ(message(o).rfind(name, 0), 0u) << name << ": " << message(o);
    EXPECT_THROW(RecentObstacles{o}, std::invalid_argument) << name;
  }
}

// The office's tables: a 5 cm top at 0.70-0.75 m shares its 0.2 m voxel with the air
// under it, which the rays looking under the table pass through, so the projected grid
// shows the cell free. The camera's end points on the top's edge stop the base.
TEST(RecentObstacles, ATableEdgeTheGridLostStopsTheBase) {
  OccupancyGrid2D grid;
  grid.resolution = 0.2;
  grid.width = grid.height = 20;  // 4 x 4 m, free
  grid.cells.assign(400, OccupancyGrid2D::kFree);
  const PlanarPose base{1.0, 2.0, 0.0};  // facing the table's edge at x = 2.0
  const double footprint = 0.3;
  ASSERT_TRUE(motionIsClear(grid, footprint, 0.0, base, 0.5, 0.0, 1.6));  // to x = 1.8: into the table

  RecentObstacles layer;
  std::vector<Eigen::Vector3d> edge;
  for (double y = 1.5; y <= 2.5; y += 0.02) edge.emplace_back(2.01, y, 0.74);
  layer.insert(edge, Eigen::Vector3d(1.1, 2.0, 0.5), 0.0, 1.0);
  layer.insert(edge, Eigen::Vector3d(1.1, 2.0, 0.5), 0.0, 1.1);
  const OccupancyGrid2D checked = RobotTrail::withObstacles(grid, layer.obstacles());
  EXPECT_FALSE(motionIsClear(checked, footprint, 0.0, base, 0.5, 0.0, 1.6));
  EXPECT_TRUE(motionIsClear(checked, footprint, 0.0, base, 0.5, 0.0, 0.8));  // to x = 1.4: 0.6 m short of it
}

}  // namespace
}  // namespace roam
