// Frontiers, A*, and Alg. 3's choice of the path with the highest score.
#include <gtest/gtest.h>

#include <random>

#include "corridor_map.h"
#include "test_grids.h"
#include "ssmi_planner/exploration_planner.h"

namespace roam {
namespace {

using test::grid;
using test::setRect;

TEST(Frontiers, BoundaryOfFreeSpaceWithUnknown) {
  OccupancyGrid2D g = grid(30, 30, OccupancyGrid2D::kUnknown);
  setRect(g, 10, 10, 20, 20, OccupancyGrid2D::kFree);  // a 10 x 10 explored square
  std::vector<Frontier> f = findFrontiers(g, FrontierOptions());
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].cells.size(), 36u);  // its border ring
  EXPECT_NEAR(f[0].centroid.x(), 3.0, 1e-9);
  // An occupied row along one side removes that side from the frontier, except its
  // two end cells, which still touch unknown space diagonally.
  setRect(g, 10, 9, 20, 10, OccupancyGrid2D::kOccupied);
  f = findFrontiers(g, FrontierOptions());
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].cells.size(), 36u - 8u);
  // Two separate explored squares give two frontiers; a tiny one is filtered out.
  setRect(g, 24, 24, 26, 26, OccupancyGrid2D::kFree);
  FrontierOptions options;
  options.min_cells = 5;
  EXPECT_EQ(findFrontiers(g, options).size(), 1u);
  options.min_cells = 4;
  EXPECT_EQ(findFrontiers(g, options).size(), 2u);
}

TEST(Frontiers, UnknownNearAPointWithinARadiusOrBeyondTheGrid) {
  OccupancyGrid2D g = grid(20, 20, OccupancyGrid2D::kFree);
  setRect(g, 15, 10, 16, 11, OccupancyGrid2D::kUnknown);  // one unknown cell at (3.1, 2.1)
  EXPECT_TRUE(unknownNear(g, {2.1, 2.1}, 1.0));
  EXPECT_FALSE(unknownNear(g, {2.1, 2.1}, 0.9));
  EXPECT_FALSE(unknownNear(g, {1.1, 1.1}, 1.0));
  EXPECT_TRUE(unknownNear(g, {0.1, 1.1}, 0.2));   // the grid's edge is 0.1 m away
  EXPECT_TRUE(unknownNear(g, {-1.0, 1.0}, 0.0));  // outside the grid
}

TEST(GridPathPlanner, ShortestPathsAroundInflatedObstacles) {
  OccupancyGrid2D g = grid(40, 20, OccupancyGrid2D::kFree);
  GridPathOptions options;
  options.robot_radius = 0.3;  // 1.5 cells
  {
    const GridPathPlanner planner(g, options);
    const auto path = planner.plan({2, 10}, {30, 10});
    ASSERT_FALSE(path.empty());
    EXPECT_NEAR(planner.length(path), 28 * 0.2, 1e-9);
    EXPECT_EQ(path.front(), Eigen::Vector2i(2, 10));
    EXPECT_EQ(path.back(), Eigen::Vector2i(30, 10));
  }
  // A wall across the grid with a 4-cell gap (y = 15..18) below an occupied top row.
  setRect(g, 15, 0, 16, 15, OccupancyGrid2D::kOccupied);
  setRect(g, 0, 19, 40, 20, OccupancyGrid2D::kOccupied);
  {
    const GridPathPlanner planner(g, options);
    const auto path = planner.plan({2, 10}, {30, 10});
    ASSERT_FALSE(path.empty());
    for (const auto& c : path) ASSERT_TRUE(planner.traversable(c) || c == path.front() || c == path.back());
    for (const auto& c : path) EXPECT_FALSE(planner.nearObstacle(c));
    EXPECT_TRUE(planner.nearObstacle({16, 5}));   // next to the wall
    EXPECT_TRUE(planner.nearObstacle({15, 5}));   // in it
    EXPECT_FALSE(planner.nearObstacle({18, 5}));  // 3 cells (0.6 m) away
    EXPECT_FALSE(planner.nearObstacle({-1, 5}));
    EXPECT_GT(planner.length(path), 28 * 0.2);
    options.robot_radius = 0.5;  // 2.5 cells: the gap is too narrow now
    const GridPathPlanner fat(g, options);
    EXPECT_TRUE(fat.plan({2, 10}, {30, 10}).empty());
  }
  EXPECT_TRUE(GridPathPlanner(g, options).plan({2, 10}, {15, 5}).empty());  // goal in the wall
}

TEST(GridPathPlanner, ARobotInsideTheInflationCanLeaveIt) {
  // A wall along y = 0; the robot (0.5 m = 2.5 cells) stands next to it, so its cell
  // and the next ones out are inside the inflation.
  OccupancyGrid2D g = grid(40, 20, OccupancyGrid2D::kFree);
  setRect(g, 0, 0, 40, 1, OccupancyGrid2D::kOccupied);
  GridPathOptions options;
  options.robot_radius = 0.5;
  const GridPathPlanner planner(g, options);
  ASSERT_FALSE(planner.traversable({5, 1}));
  ASSERT_FALSE(planner.traversable({5, 2}));
  ASSERT_TRUE(planner.traversable({5, 3}));
  const auto path = planner.plan({5, 1}, {30, 10});
  ASSERT_FALSE(path.empty());
  // Out of the inflation first, then never back in.
  size_t first_clear = 0;
  while (first_clear < path.size() && !planner.traversable(path[first_clear])) ++first_clear;
  ASSERT_LT(first_clear, path.size());
  EXPECT_LE(first_clear, 2u);  // straight out: y = 1 -> 2 -> 3 (3 cells from the wall)
  for (size_t i = first_clear; i < path.size(); ++i) EXPECT_TRUE(planner.traversable(path[i])) << i;
  const std::vector<uint8_t> reachable = planner.reachableFrom({5, 1});
  EXPECT_TRUE(reachable[10 * 40 + 30]);
  EXPECT_FALSE(reachable[0 * 40 + 30]);  // the wall
  // From clear space, the inflation is never entered: a goal inside it is reachable only
  // as the last step.
  const auto in = planner.plan({20, 10}, {20, 2});
  ASSERT_FALSE(in.empty());
  for (size_t i = 0; i + 1 < in.size(); ++i) EXPECT_TRUE(planner.traversable(in[i])) << i;
}

TEST(GridPathPlanner, LeavesTheInflationWithoutComingCloserToAnObstacle) {
  // Random blocks; from every free cell inside the inflation, to a far goal: the way out
  // never steps closer to an occupied cell (the follower would not drive it, and the
  // base stood before the obstacle until the planner gave up on the path).
  std::mt19937 rng(4);
  GridPathOptions options;
  options.robot_radius = 0.45;
  int escapes = 0;
  for (int scene = 0; scene < 20; ++scene) {
    const OccupancyGrid2D g = test::randomBlocks(rng);
    const GridPathPlanner planner(g, options);
    const Eigen::Vector2i goal(39, 39);
    if (!planner.traversable(goal)) continue;
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 40; ++x) {
        if (g.at(x, y) != OccupancyGrid2D::kFree || planner.traversable({x, y})) continue;
        const auto path = planner.plan({x, y}, goal);
        if (path.empty()) continue;
        ++escapes;
        for (size_t i = 1; i < path.size() && !planner.traversable(path[i]); ++i)
          ASSERT_GE(planner.clearance(path[i]), planner.clearance(path[i - 1]))
              << "from (" << x << ", " << y << "), step " << i << " of scene " << scene;
      }
  }
  EXPECT_GT(escapes, 500);
}

TEST(GridPathPlanner, SqueezesThroughAGapOnlyWhenNoRoomierWayExists) {
  // A wall across the grid at x = 20 with a 5-cell (1 m) gap at y = 8..12: its middle
  // cell is 0.6 m from the wall, less than the 0.7 m robot radius.
  OccupancyGrid2D g = grid(40, 21, OccupancyGrid2D::kFree);
  setRect(g, 20, 0, 21, 8, OccupancyGrid2D::kOccupied);
  setRect(g, 20, 13, 21, 21, OccupancyGrid2D::kOccupied);
  GridPathOptions options;
  options.robot_radius = 0.7;
  options.clearance_margin = 0.0;
  EXPECT_TRUE(GridPathPlanner(g, options).plan({5, 10}, {35, 10}).empty());
  options.squeeze_radius = 0.45;  // a 0.35 m base with a margin
  const GridPathPlanner squeezing(g, options);
  const auto path = squeezing.plan({5, 10}, {35, 10});
  ASSERT_FALSE(path.empty());
  int tight_cells = 0;
  for (const auto& c : path) {
    EXPECT_FALSE(squeezing.nearObstacle(c)) << c.transpose();
    tight_cells += squeezing.tight(c);
  }
  EXPECT_GT(tight_cells, 0);
  EXPECT_TRUE(squeezing.tight({20, 10}));
  EXPECT_FALSE(squeezing.traversable({20, 10}));
  EXPECT_TRUE(squeezing.nearObstacle({20, 8}));  // 0.4 m from the wall's end
  EXPECT_TRUE(squeezing.reachableFrom({5, 10})[10 * 40 + 35]);
  // A gap narrower than the squeeze radius stays closed.
  options.squeeze_radius = 0.65;
  EXPECT_TRUE(GridPathPlanner(g, options).plan({5, 10}, {35, 10}).empty());

  // With a roomy way around (the wall ends at y = 16, 4 cells short of the top) the
  // path takes it, as long as the detour costs less than ten times the squeeze.
  setRect(g, 20, 16, 21, 21, OccupancyGrid2D::kFree);
  options.squeeze_radius = 0.45;
  const GridPathPlanner around(g, options);
  const auto detour = around.plan({5, 10}, {35, 10});
  ASSERT_FALSE(detour.empty());
  for (const auto& c : detour) EXPECT_TRUE(around.traversable(c)) << c.transpose();
  options.squeeze_radius = 0.8;
  EXPECT_THROW(GridPathPlanner(g, options), std::invalid_argument);
}

TEST(GridPathPlanner, KeepsClearOfObstaclesWhereItCan) {
  // A 4 m wide hall (y = 1..20) along a wall at y = 0; start and goal 0.4 m from the wall.
  OccupancyGrid2D g = grid(60, 22, OccupancyGrid2D::kFree);
  setRect(g, 0, 0, 60, 1, OccupancyGrid2D::kOccupied);
  GridPathOptions options;
  options.robot_radius = 0.3;
  options.clearance_margin = 0.6;
  auto farthest = [&](const std::vector<Eigen::Vector2i>& path) {
    int y = 0;
    for (const auto& c : path) y = std::max(y, c.y());
    return y;
  };
  options.clearance_weight = 0.0;
  const GridPathPlanner shortest(g, options);
  const auto straight = shortest.plan({2, 2}, {57, 2});
  ASSERT_FALSE(straight.empty());
  EXPECT_EQ(farthest(straight), 2);  // hugs the wall
  options.clearance_weight = 2.0;
  const GridPathPlanner careful(g, options);
  const auto clear = careful.plan({2, 2}, {57, 2});
  ASSERT_FALSE(clear.empty());
  EXPECT_GE(farthest(clear), 4);  // moves out to the full clearance of 0.9 m (4.5 cells from the wall)
  EXPECT_LT(careful.length(clear), shortest.length(straight) + 2.0);
  options.clearance_weight = -1.0;
  EXPECT_THROW(GridPathPlanner(g, options), std::invalid_argument);
}

TEST(ExplorationPlanner, GoalsAreFrontierCellsTheRobotFitsOn) {
  // A free hall of 30 x 9 cells, walled on three sides, unknown beyond its top row: one
  // frontier along y = 8. A pillar just below the frontier's middle makes its centre
  // cells too close to an obstacle to stand on.
  OccupancyGrid2D g = grid(32, 11, OccupancyGrid2D::kOccupied);
  setRect(g, 1, 1, 31, 10, OccupancyGrid2D::kFree);
  setRect(g, 0, 10, 32, 11, OccupancyGrid2D::kUnknown);
  setRect(g, 14, 8, 18, 9, OccupancyGrid2D::kOccupied);
  ExplorationOptions options;
  options.objective = ExplorationObjective::kFrontier;
  options.path.robot_radius = 0.3;
  const std::vector<Frontier> frontiers = findFrontiers(g, options.frontiers);
  ASSERT_EQ(frontiers.size(), 1u);
  const GridPathPlanner planner(g, options.path);
  ASSERT_FALSE(planner.traversable(frontiers[0].goal));  // the centroid's nearest cell is at the pillar
  SemanticOcTree tree(test::Corridor::options());
  const SensorPattern fan = SensorPattern::lidar(16, 2 * M_PI, 1, 0.0, 0.0, 4.0);
  const ExplorationPlan plan = planExploration(tree, g, Eigen::Vector2d(1.1, 0.5), fan, options);
  ASSERT_EQ(plan.candidates.size(), 1u);
  const ExplorationCandidate& c = plan.candidates[0];
  EXPECT_TRUE(planner.traversable(c.frontier.goal));
  EXPECT_EQ(c.frontier.goal.y(), 9);
  // The nearest cell that fits: just beside the pillar's inflation.
  EXPECT_NEAR(std::abs(c.frontier.goal.x() + 0.5 - 16.0), 3.5, 1e-9);
  int gx, gy;
  ASSERT_TRUE(g.cellOf(c.path.back().x(), c.path.back().y(), gx, gy));
  EXPECT_EQ(Eigen::Vector2i(gx, gy), c.frontier.goal);
}

TEST(ExplorationPlanner, ApproachesFrontiersBehindNarrowGaps) {
  // A hall (x 1..14) closed by a wall at x = 15 with a 2-cell gap that a 0.3 m robot does
  // not fit through; behind it free space up to x = 20, then unknown.
  OccupancyGrid2D g = grid(24, 20, OccupancyGrid2D::kOccupied);
  setRect(g, 1, 1, 21, 19, OccupancyGrid2D::kFree);
  setRect(g, 21, 0, 24, 20, OccupancyGrid2D::kUnknown);
  setRect(g, 15, 0, 16, 20, OccupancyGrid2D::kOccupied);
  setRect(g, 15, 9, 16, 11, OccupancyGrid2D::kFree);
  ExplorationOptions options;
  options.objective = ExplorationObjective::kFrontier;
  options.path.robot_radius = 0.3;
  SemanticOcTree tree(test::Corridor::options());
  const SensorPattern fan = SensorPattern::lidar(16, 2 * M_PI, 1, 0.0, 0.0, 4.0);
  const Eigen::Vector2d robot(0.5, 2.0);
  ExplorationPlan plan = planExploration(tree, g, robot, fan, options);
  ASSERT_EQ(plan.candidates.size(), 1u);
  const ExplorationCandidate& c = plan.candidates[0];
  EXPECT_TRUE(c.approach);
  // The path ends in the hall at the cell nearest to the frontier (x = 20), before the gap.
  EXPECT_LT(c.path.back().x(), 15 * 0.2);
  EXPECT_GT(c.path.back().x(), 12 * 0.2);
  EXPECT_NEAR(c.path.back().y(), 2.0, 0.3);
  options.max_approach_distance = 0.0;  // off: the frontier is out of reach
  EXPECT_TRUE(planExploration(tree, g, robot, fan, options).candidates.empty());
  options.max_approach_distance = 1.0;  // the hall's nearest cell is farther than that
  EXPECT_TRUE(planExploration(tree, g, robot, fan, options).candidates.empty());
}

TEST(ViewpointsAlong, EverySpacingAndTheEnd) {
  std::vector<Eigen::Vector2d> path;
  for (int i = 0; i <= 25; ++i) path.emplace_back(0.2 * i, 0.0);  // 5 m along x
  const auto poses = viewpointsAlong(path, 1.0, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.5)));
  ASSERT_EQ(poses.size(), 6u);
  EXPECT_NEAR(poses[1].translation().x(), 1.0, 1e-9);
  EXPECT_NEAR(poses.back().translation().x(), 5.0, 1e-9);
  EXPECT_NEAR(poses.back().translation().z(), 0.5, 1e-12);
}

TEST(ExplorationPlanner, ChoosesTheHighestScore) {
  test::Corridor c;
  ExplorationOptions options;
  options.path.robot_radius = 0.2;
  options.frontiers.min_cells = 3;
  const SensorPattern fan = SensorPattern::lidar(16, 2 * M_PI, 1, 0.0, 0.0, 4.0);
  const ExplorationPlan plan = planExploration(c.tree, c.projected, Eigen::Vector2d(0.1, 0.1), fan, options);
  ASSERT_GE(plan.candidates.size(), 2u);
  ASSERT_GE(plan.best, 0);
  for (const ExplorationCandidate& candidate : plan.candidates) {
    EXPECT_LE(candidate.score, plan.candidates[plan.best].score);
    EXPECT_GT(candidate.length, 0.0);
    EXPECT_NEAR(candidate.score, candidate.value / (candidate.length + options.terminal_cost), 1e-12);
  }
  // SSMI heads east, into the unknown, not west towards the wall.
  EXPECT_GT(plan.candidates[plan.best].frontier.centroid.x(), 0.0);

  options.objective = explorationObjectiveFromString("frontier");
  const ExplorationPlan by_size = planExploration(c.tree, c.projected, Eigen::Vector2d(0.1, 0.1), fan, options);
  ASSERT_GE(by_size.best, 0);
  EXPECT_THROW(explorationObjectiveFromString("random"), std::invalid_argument);
  // Outside the grid: nothing to plan.
  EXPECT_EQ(planExploration(c.tree, c.projected, Eigen::Vector2d(100, 100), fan, options).best, -1);
}

}  // namespace
}  // namespace roam
