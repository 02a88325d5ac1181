// The follower's check of the path ahead against a newer grid (firstBlockedPose).
#include <gtest/gtest.h>

#include <random>

#include "ssmi_planner/path_blockage.h"
#include "test_grids.h"

namespace roam {
namespace {

using test::grid;
using test::setRect;

constexpr double kRobotRadius = 0.45;

GridPathOptions options() {
  GridPathOptions o;
  o.robot_radius = kRobotRadius;
  return o;
}

/// Poses at the centres of the cells (x, y) of `cells` (0.2 m cells).
std::vector<PlanarPose> posesAt(const std::vector<Eigen::Vector2i>& cells) {
  std::vector<PlanarPose> poses;
  for (const Eigen::Vector2i& c : cells) poses.push_back({0.2 * c.x() + 0.1, 0.2 * c.y() + 0.1, 0.0});
  return poses;
}

/// A free 8 x 8 m room with a wall along y in [4.0, 4.2] (row 20), x in [2.0, 6.0).
OccupancyGrid2D roomWithWall() {
  OccupancyGrid2D g = grid(40, 40, OccupancyGrid2D::kFree);
  setRect(g, 10, 20, 30, 21, OccupancyGrid2D::kOccupied);
  return g;
}

TEST(PathBlockage, APathInTheClearIsNotBlocked) {
  const OccupancyGrid2D g = roomWithWall();
  const GridPathPlanner planner(g, options());
  const std::vector<PlanarPose> path = posesAt({{5, 5}, {6, 5}, {7, 5}, {8, 5}, {9, 5}, {10, 5}});
  EXPECT_FALSE(firstBlockedPose(planner, path, 0, path[0], kRobotRadius, 10.0));
}

TEST(PathBlockage, APathInTheClearThatRunsIntoTheWallIsBlockedWhereItComesNear) {
  const OccupancyGrid2D g = roomWithWall();
  const GridPathPlanner planner(g, options());
  // North from (3.1, 2.1) towards the wall at y = 4.0: cells within 0.45 m of the wall's
  // centres (y = 4.1) from row 18 (centre 3.7 m, 0.4 m away) on.
  const std::vector<PlanarPose> path = posesAt({{15, 10}, {15, 12}, {15, 14}, {15, 16}, {15, 17}, {15, 18}, {15, 19}});
  const std::optional<std::size_t> blocked = firstBlockedPose(planner, path, 0, path[0], kRobotRadius, 10.0);
  ASSERT_TRUE(blocked);
  EXPECT_EQ(*blocked, 5u);
  // Not looked at beyond the check distance (1.6 m from the first pose to the fifth).
  EXPECT_FALSE(firstBlockedPose(planner, path, 0, path[0], kRobotRadius, 1.5));
  // Nor before `from`.
  EXPECT_EQ(*firstBlockedPose(planner, path, 5, path[0], kRobotRadius, 10.0), 5u);
}

TEST(PathBlockage, LeavingTheInflationAwayFromTheWallOrAlongItIsNotBlocked) {
  const OccupancyGrid2D g = roomWithWall();
  const GridPathPlanner planner(g, options());
  // The robot brushed the wall: it stands in row 18, 0.4 m from the wall's centres.
  const std::vector<PlanarPose> away = posesAt({{15, 18}, {15, 17}, {15, 16}, {15, 15}});
  EXPECT_FALSE(firstBlockedPose(planner, away, 0, away[0], kRobotRadius, 10.0));
  const std::vector<PlanarPose> along = posesAt({{15, 18}, {16, 18}, {17, 18}, {18, 17}, {18, 16}, {18, 15}});
  EXPECT_FALSE(firstBlockedPose(planner, along, 0, along[0], kRobotRadius, 10.0));
}

TEST(PathBlockage, LeavingTheInflationThroughTheWallIsBlockedWhereItComesCloser) {
  // The explore run's case: the robot stands 0.4 m from a wall its planner does not
  // know (the follower's obstacle layer saw it), and the path leads through it.
  const OccupancyGrid2D g = roomWithWall();
  const GridPathPlanner planner(g, options());
  const std::vector<PlanarPose> path = posesAt({{15, 18}, {15, 19}, {15, 20}, {15, 21}, {15, 22}, {15, 25}});
  const std::optional<std::size_t> blocked = firstBlockedPose(planner, path, 0, path[0], kRobotRadius, 10.0);
  ASSERT_TRUE(blocked);
  EXPECT_EQ(*blocked, 1u);
  // The pose before the first one looked at is its reference.
  EXPECT_EQ(*firstBlockedPose(planner, path, 1, path[0], kRobotRadius, 10.0), 1u);
}

TEST(PathBlockage, ARobotBesideItsPathInARoomierCellDoesNotBlockIt) {
  const OccupancyGrid2D g = roomWithWall();
  const GridPathPlanner planner(g, options());
  // Along the wall in row 18 (0.4 m from it); the robot, between the first two poses, has
  // drifted into row 17 (0.6 m from it).
  const std::vector<PlanarPose> path = posesAt({{15, 18}, {16, 18}, {17, 18}, {18, 18}});
  const PlanarPose robot{3.3, 3.5, 0.0};
  EXPECT_FALSE(firstBlockedPose(planner, path, 1, robot, kRobotRadius, 10.0));
  // With no pose behind, the robot's cell is the reference, and the path comes closer.
  EXPECT_TRUE(firstBlockedPose(planner, path, 0, robot, kRobotRadius, 10.0));
}

TEST(PathBlockage, NoPathThePlannerPlansOnTheSameGridIsBlocked) {
  // The follower re-plans with GridPathPlanner when the path is blocked: its detours must
  // pass the check, or it would re-plan again at once, at every cloud.
  std::mt19937 rng(7);
  int paths = 0, from_inflation = 0;
  for (int scene = 0; scene < 20; ++scene) {
    const OccupancyGrid2D g = test::randomBlocks(rng);
    const GridPathPlanner planner(g, options());
    const Eigen::Vector2i goal(39, 39);
    if (!planner.traversable(goal)) continue;
    for (int y = 0; y < 40; y += 2)
      for (int x = 0; x < 40; ++x) {
        if (g.at(x, y) != OccupancyGrid2D::kFree) continue;
        const std::vector<Eigen::Vector2i> cells = planner.plan({x, y}, goal);
        if (cells.empty()) continue;
        ++paths;
        from_inflation += !planner.traversable({x, y});
        const std::vector<PlanarPose> path = posesAt(cells);
        const std::optional<std::size_t> blocked = firstBlockedPose(planner, path, 0, path[0], kRobotRadius, 100.0);
        ASSERT_FALSE(blocked) << "from (" << x << ", " << y << ") of scene " << scene << ": pose " << *blocked;
      }
  }
  EXPECT_GT(paths, 5000);
  EXPECT_GT(from_inflation, 300);
}

}  // namespace
}  // namespace roam
