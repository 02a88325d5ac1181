// Frontiers, A*, and Alg. 3's choice of the path with the highest score.
#include <gtest/gtest.h>

#include "semantic_octomap/morton.h"
#include "ssmi_planner/exploration_planner.h"

namespace roam {
namespace {

/// A grid of `w` x `h` cells (0.2 m) filled with `fill`, origin (0, 0).
OccupancyGrid2D grid(int w, int h, int8_t fill) {
  OccupancyGrid2D g;
  g.resolution = 0.2;
  g.width = w;
  g.height = h;
  g.cells.assign(static_cast<size_t>(w) * h, fill);
  return g;
}

void setRect(OccupancyGrid2D& g, int x0, int y0, int x1, int y1, int8_t v) {
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) g.cells[static_cast<size_t>(y) * g.width + x] = v;
}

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
    EXPECT_GT(planner.length(path), 28 * 0.2);
    options.robot_radius = 0.5;  // 2.5 cells: the gap is too narrow now
    const GridPathPlanner fat(g, options);
    EXPECT_TRUE(fat.plan({2, 10}, {30, 10}).empty());
  }
  EXPECT_TRUE(GridPathPlanner(g, options).plan({2, 10}, {15, 5}).empty());  // goal in the wall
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

/// A corridor along x, explored free; beyond its west end one unknown cell and then a
/// known wall, beyond its east end open unknown space. Both ends are frontiers at
/// equal distance from the robot in the middle, but only the east one leads anywhere.
/// Observed often, with clamps that allow near certainty, so that what is known
/// carries (almost) no information.
struct Corridor {
  SemanticOcTree tree;
  OccupancyGrid2D projected;
  Corridor() : tree(options()) {
    std::vector<VoxelObservation> obs;
    for (int i = -20; i < 20; ++i)
      for (int j = -3; j <= 3; ++j)
        for (int k = 0; k < 5; ++k) {
          const double x = 0.1 + 0.2 * i, y = 0.1 + 0.2 * j, z = 0.1 + 0.2 * k;
          const bool wall = std::abs(j) == 3;
          obs.push_back({mortonCode(tree.coordToKey(x, y, z)), wall ? uint16_t(2) : kFreeClassId, false, {}});
        }
    for (int j = -3; j <= 3; ++j)
      for (int k = 0; k < 5; ++k)
        obs.push_back({mortonCode(tree.coordToKey(-4.3, 0.1 + 0.2 * j, 0.1 + 0.2 * k)), uint16_t(2), false, {}});
    for (int round = 0; round < 12; ++round) {
      std::vector<VoxelObservation> again = obs;
      tree.integrateObservations(again);
    }
    GridProjectionOptions projection;
    projection.min_z = 0.0;
    projection.max_z = 1.0;
    projected = projectToGrid(tree, projection);
  }
  static SemanticOcTreeOptions options() {
    SemanticOcTreeOptions o;
    o.resolution = 0.2;
    o.palette = ClassPalette({{1, "floor", {}}, {2, "wall", {}}});
    o.sensor_model.clamp_min = logit(0.001);
    o.sensor_model.clamp_max = logit(0.999);
    return o;
  }
};

TEST(ExplorationPlanner, ChoosesTheHighestScore) {
  Corridor c;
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
