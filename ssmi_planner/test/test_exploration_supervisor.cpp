// The exploration run around Alg. 3: look around where nothing is reachable, follow the
// best frontier, notice when its goal has been seen, stop when nothing is left.
#include <gtest/gtest.h>

#include "corridor_map.h"
#include "ssmi_planner/exploration_supervisor.h"

namespace roam {
namespace {

const SensorPattern kFan = SensorPattern::lidar(16, 2 * M_PI, 1, 0.0, 0.0, 4.0);

ExplorationSupervisorOptions options() {
  ExplorationSupervisorOptions o;
  o.exploration.path.robot_radius = 0.2;
  o.exploration.frontiers.min_cells = 3;
  o.footprint_radius = 0.3;
  return o;
}

TEST(ExplorationSupervisor, LooksAroundOncePerPlaceThenIsDone) {
  SemanticOcTree empty(test::Corridor::options());
  const OccupancyGrid2D nothing = projectToGrid(empty, GridProjectionOptions());
  ExplorationSupervisor supervisor(options());
  const PlanarPose robot{1.0, 2.0, 0.5};
  ExplorationDecision d = supervisor.decide(empty, nothing, robot, kFan, 0.0);
  ASSERT_EQ(d.kind, ExplorationDecision::Kind::kLookAround);
  ASSERT_EQ(d.path.size(), 3u);
  for (const PlanarPose& p : d.path) {
    EXPECT_EQ(p.x, robot.x);
    EXPECT_EQ(p.y, robot.y);
  }
  EXPECT_NEAR(wrapAngle(d.path.back().yaw - robot.yaw), 0.0, 1e-12);  // a full turn
  EXPECT_NEAR(wrapAngle(d.path.front().yaw - robot.yaw), 2 * M_PI / 3, 1e-12);
  // Still nothing after looking around at the same place: wait for the map, then give up.
  EXPECT_EQ(supervisor.decide(empty, nothing, robot, kFan, 1.0).kind, ExplorationDecision::Kind::kWait);
  EXPECT_EQ(supervisor.decide(empty, nothing, robot, kFan, 10.9).kind, ExplorationDecision::Kind::kWait);
  EXPECT_EQ(supervisor.decide(empty, nothing, robot, kFan, 11.0).kind, ExplorationDecision::Kind::kDone);
  // Somewhere else, it is worth looking around again.
  EXPECT_EQ(supervisor.decide(empty, nothing, {3.0, 2.0, 0.0}, kFan, 12.0).kind, ExplorationDecision::Kind::kLookAround);
}

TEST(ExplorationSupervisor, FollowsTheBestFrontierUntilItsGoalIsSeen) {
  test::Corridor c;
  ExplorationSupervisor supervisor(options());
  const PlanarPose robot{0.1, 0.1, M_PI};
  const ExplorationDecision d = supervisor.decide(c.tree, c.projected, robot, kFan, 0.0);
  ASSERT_EQ(d.kind, ExplorationDecision::Kind::kFollowPath);
  ASSERT_GE(d.plan.best, 0);
  ASSERT_GE(d.path.size(), 2u);
  EXPECT_EQ(d.path.front().x, robot.x);
  EXPECT_EQ(d.path.front().y, robot.y);
  EXPECT_GT(d.path.back().x, 3.0);                 // east, into the unknown (Alg. 3's argmax)
  EXPECT_NEAR(d.path[1].yaw, 0.0, 0.8);            // headings point along the path
  ASSERT_TRUE(supervisor.goal().has_value());
  EXPECT_FALSE(supervisor.goalExplored(c.projected));
  // The space around the goal becomes known: the goal is explored.
  // The grid grows by a free border (the map saw beyond the corridor's end).
  OccupancyGrid2D seen;
  seen.resolution = c.projected.resolution;
  seen.origin_x = c.projected.origin_x - seen.resolution;
  seen.origin_y = c.projected.origin_y - seen.resolution;
  seen.width = c.projected.width + 2;
  seen.height = c.projected.height + 2;
  seen.cells.assign(static_cast<size_t>(seen.width) * seen.height, OccupancyGrid2D::kFree);
  for (int y = 0; y < c.projected.height; ++y)
    for (int x = 0; x < c.projected.width; ++x)
      if (c.projected.at(x, y) != OccupancyGrid2D::kUnknown)
        seen.cells[static_cast<size_t>(y + 1) * seen.width + x + 1] = c.projected.at(x, y);
  EXPECT_TRUE(supervisor.goalExplored(seen));
  seen.cells.assign(seen.cells.size(), OccupancyGrid2D::kOccupied);  // or the goal turns out to be a wall
  EXPECT_TRUE(supervisor.goalExplored(seen));
}

TEST(ExplorationSupervisor, IgnoresFrontiersNearTheRobot) {
  test::Corridor c;
  ExplorationSupervisorOptions o = options();
  o.exploration.min_goal_distance = 10.0;  // both corridor ends are nearer
  ExplorationSupervisor supervisor(o);
  EXPECT_EQ(supervisor.decide(c.tree, c.projected, {0.1, 0.1, 0.0}, kFan, 0.0).kind,
            ExplorationDecision::Kind::kLookAround);
}

TEST(RobotTrail, FreesUnknownCellsUnderTheFootprintOnly) {
  OccupancyGrid2D g;
  g.resolution = 0.1;
  g.width = g.height = 20;
  g.cells.assign(400, OccupancyGrid2D::kUnknown);
  g.cells[10 * 20 + 11] = OccupancyGrid2D::kOccupied;
  RobotTrail trail(0.3);
  trail.add({1.0, 1.0});
  trail.add({1.05, 1.0});  // within a quarter footprint: nothing new
  EXPECT_EQ(trail.size(), 1u);
  const OccupancyGrid2D t = trail.applyTo(g);
  EXPECT_EQ(t.at(10, 10), OccupancyGrid2D::kFree);
  EXPECT_EQ(t.at(11, 10), OccupancyGrid2D::kOccupied);  // what was observed stays
  EXPECT_EQ(t.at(12, 10), OccupancyGrid2D::kFree);       // centre (1.25, 1.05): 0.255 m away
  EXPECT_EQ(t.at(12, 12), OccupancyGrid2D::kUnknown);    // (1.25, 1.25): 0.354 m, outside
  EXPECT_EQ(t.at(13, 10), OccupancyGrid2D::kUnknown);    // (1.35, 1.05): 0.354 m
  EXPECT_EQ(g.at(10, 10), OccupancyGrid2D::kUnknown);    // the input is not changed
  EXPECT_THROW(RobotTrail(-1.0), std::invalid_argument);
}

}  // namespace
}  // namespace roam
