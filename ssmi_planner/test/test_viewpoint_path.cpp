// The follower's path through optimised viewpoints (Sec. 6.6.1): A* from viewpoint to
// viewpoint, viewpoints the robot cannot stand on shifted or skipped.
#include <gtest/gtest.h>

#include "ssmi_planner/frontiers.h"
#include "ssmi_planner/viewpoint_path.h"

namespace roam {
namespace {

Eigen::Isometry3d viewpoint(double x, double y, double yaw) {
  Eigen::Isometry3d V = Eigen::Isometry3d::Identity();
  V.translation() = Eigen::Vector3d(x, y, 0.0);
  V.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return V;
}

/// 8 m x 4 m of free cells (0.2 m, origin (0, 0)) inside an occupied border; a wall at
/// x = 4 m from y = 0 to 3 m leaves a 1 m passage at the top; a walled-off pocket
/// x in [6.4, 7.6], y in [0.4, 1.6] that nothing outside reaches.
OccupancyGrid2D room() {
  OccupancyGrid2D g;
  g.resolution = 0.2;
  g.width = 40;
  g.height = 20;
  g.cells.assign(800, OccupancyGrid2D::kFree);
  auto set = [&](int x, int y, int8_t v) { g.cells[static_cast<size_t>(y) * g.width + x] = v; };
  for (int x = 0; x < 40; ++x) set(x, 0, OccupancyGrid2D::kOccupied), set(x, 19, OccupancyGrid2D::kOccupied);
  for (int y = 0; y < 20; ++y) set(0, y, OccupancyGrid2D::kOccupied), set(39, y, OccupancyGrid2D::kOccupied);
  for (int y = 0; y < 15; ++y) set(20, y, OccupancyGrid2D::kOccupied);
  for (int x = 31; x <= 38; ++x) set(x, 9, OccupancyGrid2D::kOccupied);
  for (int y = 0; y < 9; ++y) set(31, y, OccupancyGrid2D::kOccupied);
  return g;
}

ViewpointPathOptions options() {
  ViewpointPathOptions o;
  o.path.robot_radius = 0.3;
  o.max_shift = 0.8;
  return o;
}

/// Every pose after the start stands on a cell the robot fits on, and consecutive poses
/// are neighbouring cells.
void expectDriveable(const OccupancyGrid2D& grid, const ViewpointPath& path, const ViewpointPathOptions& o) {
  const GridPathPlanner planner(grid, o.path);
  for (size_t i = 1; i < path.poses.size(); ++i) {
    int x, y;
    ASSERT_TRUE(grid.cellOf(path.poses[i].x, path.poses[i].y, x, y)) << "pose " << i;
    EXPECT_TRUE(planner.traversable({x, y})) << "pose " << i << " at (" << path.poses[i].x << ", " << path.poses[i].y << ")";
    const double step = std::hypot(path.poses[i].x - path.poses[i - 1].x, path.poses[i].y - path.poses[i - 1].y);
    EXPECT_LE(step, grid.resolution * (std::sqrt(2.0) + 0.75)) << "pose " << i;  // a cell step + an exact viewpoint
  }
}

TEST(ViewpointPath, ThroughEveryReachableViewpointWithItsHeading) {
  const OccupancyGrid2D grid = room();
  const ViewpointPathOptions o = options();
  const PlanarPose start{1.0, 1.0, 0.3};
  // Free and clear; behind the wall (through the passage); against the wall (shifted);
  // inside the wall and the pocket (skipped); back near the start.
  const std::vector<Eigen::Isometry3d> viewpoints = {
      viewpoint(2.03, 1.51, 0.5),  viewpoint(5.01, 1.02, -1.0), viewpoint(3.95, 2.04, 2.0),
      viewpoint(6.9, 1.0, 0.0),    viewpoint(1.5, 1.0, M_PI)};
  const ViewpointPath path = pathThroughViewpoints(grid, start, viewpoints, o);
  ASSERT_EQ(path.visited, (std::vector<int>{0, 1, 2, 4}));
  ASSERT_EQ(path.stops.size(), 4u);
  EXPECT_DOUBLE_EQ(path.poses.front().x, 1.0);
  EXPECT_DOUBLE_EQ(path.poses.front().y, 1.0);
  expectDriveable(grid, path, o);
  // Reachable viewpoints are reached exactly, with their headings.
  for (int k : {0, 1, 3}) {
    const PlanarPose& stop = path.poses[path.stops[k]];
    const Eigen::Isometry3d& V = viewpoints[path.visited[k]];
    EXPECT_NEAR(stop.x, V.translation().x(), 1e-12) << k;
    EXPECT_NEAR(stop.y, V.translation().y(), 1e-12) << k;
    EXPECT_NEAR(wrapAngle(stop.yaw - std::atan2(V.linear()(1, 0), V.linear()(0, 0))), 0.0, 1e-12) << k;
  }
  // The one against the wall (x = 3.95, the wall's cells span 4.0..4.2) moved to the
  // nearest cell the 0.3 m robot fits on: two cells west of the wall, on its side.
  const PlanarPose& shifted = path.poses[path.stops[2]];
  EXPECT_NEAR(shifted.x, 3.7, 1e-9);
  EXPECT_NEAR(shifted.y, 2.1, 1e-9);
  EXPECT_NEAR(shifted.yaw, 2.0, 1e-12);
  // Getting behind the wall means the passage at the top (y >= 3 m).
  double top = 0.0;
  for (int i = path.stops[0]; i <= path.stops[1]; ++i) top = std::max(top, path.poses[i].y);
  EXPECT_GE(top, 3.0);
  EXPECT_EQ(path.stops.back(), static_cast<int>(path.poses.size()) - 1);
}

TEST(ViewpointPath, NothingReachableGivesNoPath) {
  const OccupancyGrid2D grid = room();
  const ViewpointPathOptions o = options();
  // Only the pocket and a viewpoint on the start's own cell.
  const ViewpointPath path =
      pathThroughViewpoints(grid, {1.0, 1.0, 0.0}, {viewpoint(6.9, 1.0, 0.0), viewpoint(1.05, 1.05, 1.0)}, o);
  EXPECT_TRUE(path.poses.empty());
  EXPECT_TRUE(path.visited.empty());
  EXPECT_TRUE(path.stops.empty());
  // A start outside the grid has no path either.
  EXPECT_TRUE(pathThroughViewpoints(grid, {-5.0, 1.0, 0.0}, {viewpoint(2.0, 1.5, 0.0)}, o).poses.empty());
  ViewpointPathOptions bad = o;
  bad.max_shift = -1.0;
  EXPECT_THROW(pathThroughViewpoints(grid, {1.0, 1.0, 0.0}, {}, bad), std::invalid_argument);
}

TEST(ViewpointPath, ViewpointsOnOneCellTurnOnThatCell) {
  const OccupancyGrid2D grid = room();
  const ViewpointPathOptions o = options();
  const ViewpointPath path =
      pathThroughViewpoints(grid, {1.0, 1.0, 0.0}, {viewpoint(2.01, 1.01, 0.0), viewpoint(2.05, 1.05, 1.5)}, o);
  ASSERT_EQ(path.visited, (std::vector<int>{0, 1}));
  EXPECT_EQ(path.stops[0], path.stops[1]);
  EXPECT_NEAR(path.poses.back().yaw, 1.5, 1e-12);
  EXPECT_NEAR(path.poses.back().x, 2.01, 1e-12);
}

}  // namespace
}  // namespace roam
