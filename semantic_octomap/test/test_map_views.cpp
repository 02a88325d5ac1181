// What the mapping nodelet shows and edits: the 2-D projection, marker cells, clear_bbx.
#include <gtest/gtest.h>

#include "semantic_octomap/grid_projection.h"
#include "semantic_octomap/morton.h"
#include "semantic_octomap/occupied_cells.h"
#include "test_helpers.h"

namespace roam {
namespace {

using octomap::point3d;
constexpr uint16_t kFloor = 1, kTable = 2;

// A 2 m x 2 m floor (z in [0, 0.2)) seen twice from above, with a table voxel column
// at x, y in [1.0, 1.2) and free air above the floor.
std::unique_ptr<SemanticOcTree> room() {
  auto tree = std::make_unique<SemanticOcTree>(test::makeOptions(3, 3, 0.2));
  std::vector<VoxelObservation> obs;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      const double x = 0.1 + 0.2 * i, y = 0.1 + 0.2 * j;
      const bool table = i == 5 && j == 5;
      obs.push_back({mortonCode(tree->coordToKey(x, y, 0.1)), kFloor, false, {}});
      obs.push_back({mortonCode(tree->coordToKey(x, y, 0.5)), table ? kTable : kFreeClassId, false, {}});
    }
  tree->integrateObservations(obs);
  tree->integrateObservations(obs);
  return tree;
}

TEST(GridProjection, ObstaclesFreeFloorAndUnknown) {
  const auto tree = room();
  GridProjectionOptions options;
  options.traversable_classes = {kFloor};
  const OccupancyGrid2D grid = projectToGrid(*tree, options);
  EXPECT_DOUBLE_EQ(grid.resolution, 0.2);
  EXPECT_EQ(grid.width, 10);
  EXPECT_EQ(grid.height, 10);
  int cx, cy;
  ASSERT_TRUE(grid.cellOf(1.1, 1.1, cx, cy));
  EXPECT_EQ(grid.at(cx, cy), OccupancyGrid2D::kOccupied);
  ASSERT_TRUE(grid.cellOf(0.3, 1.7, cx, cy));
  EXPECT_EQ(grid.at(cx, cy), OccupancyGrid2D::kFree);
  EXPECT_FALSE(grid.cellOf(2.5, 0.5, cx, cy));
  int occupied = 0;
  for (int8_t c : grid.cells) occupied += c == OccupancyGrid2D::kOccupied;
  EXPECT_EQ(occupied, 1);

  // Without floor in the traversable list every floor cell is an obstacle.
  const OccupancyGrid2D blocked = projectToGrid(*tree, GridProjectionOptions());
  for (int8_t c : blocked.cells) EXPECT_EQ(c, OccupancyGrid2D::kOccupied);
  // A band above the floor sees only the table and the free air.
  options.min_z = 0.3;
  const OccupancyGrid2D band = projectToGrid(*tree, options);
  ASSERT_TRUE(band.cellOf(0.3, 1.7, cx, cy));
  EXPECT_EQ(band.at(cx, cy), OccupancyGrid2D::kFree);
}

TEST(GridProjection, OneHitOrAVoxelUnderTheGroundIsNoObstacle) {
  SemanticOcTree tree(test::makeOptions(3, 3, 0.2));
  constexpr uint16_t kWall = 2;
  const auto hit = [&](double x, double z, int times) {
    for (int k = 0; k < times; ++k) tree.integrateHit(tree.coordToKey(x, 0.1, z), kWall);
  };
  hit(0.1, 0.1, 1);   // one noisy return: occupancy 0.7
  hit(0.3, 0.1, 2);   // confirmed: 0.84
  hit(0.5, -0.1, 5);  // under the floor (z in [-0.2, 0)), however often
  hit(0.7, 0.5, 2);   // above the band's bottom
  GridProjectionOptions options;
  const OccupancyGrid2D grid = projectToGrid(tree, options);
  const auto cell = [&](double x) {
    int cx, cy;
    EXPECT_TRUE(grid.cellOf(x, 0.1, cx, cy));
    return grid.at(cx, cy);
  };
  EXPECT_EQ(cell(0.1), OccupancyGrid2D::kFree);
  EXPECT_EQ(cell(0.3), OccupancyGrid2D::kOccupied);
  EXPECT_EQ(cell(0.5), OccupancyGrid2D::kFree);
  EXPECT_EQ(cell(0.7), OccupancyGrid2D::kOccupied);

  // The plain most likely map: every occupied voxel in the band counts.
  options.obstacle_occupancy = 0.5;
  options.ground_z = options.min_z;
  const OccupancyGrid2D plain = projectToGrid(tree, options);
  ASSERT_EQ(plain.cells.size(), 4u);
  for (int8_t c : plain.cells) EXPECT_EQ(c, OccupancyGrid2D::kOccupied);
  options.obstacle_occupancy = 1.0;
  EXPECT_THROW(projectToGrid(tree, options), std::invalid_argument);
}

TEST(GridProjection, UnseenCellsAreUnknown) {
  SemanticOcTree tree(test::makeOptions(2, 2, 0.2));
  tree.integrateHit(tree.coordToKey(0.1, 0.1, 0.1), 1);
  tree.integrateMiss(tree.coordToKey(1.1, 0.9, 0.1));
  const OccupancyGrid2D grid = projectToGrid(tree, GridProjectionOptions());
  int cx, cy;
  ASSERT_TRUE(grid.cellOf(0.5, 0.5, cx, cy));
  EXPECT_EQ(grid.at(cx, cy), OccupancyGrid2D::kUnknown);
  ASSERT_TRUE(grid.cellOf(1.1, 0.9, cx, cy));
  EXPECT_EQ(grid.at(cx, cy), OccupancyGrid2D::kFree);
}

TEST(OccupiedCells, OneEntryPerOccupiedLeafAtItsDepth) {
  const auto tree = room();
  const auto cells = occupiedCellsByDepth(*tree);
  ASSERT_EQ(cells.size(), 17u);
  size_t total = 0, tables = 0;
  for (const auto& depth : cells)
    for (const OccupiedCell& c : depth) {
      ++total;
      tables += c.class_id == kTable;
    }
  size_t occupied = 0;
  for (auto it = tree->begin_leafs(); it != tree->end_leafs(); ++it) occupied += tree->isNodeOccupied(*it);
  EXPECT_EQ(total, occupied);
  EXPECT_EQ(tables, 1u);
  EXPECT_EQ(cells[16].size(), 101u);  // 100 floor voxels and the table
}

TEST(OccupiedCells, HeightColourRunsBlueToRed) {
  EXPECT_EQ(heightColour(0.0, 0.0, 2.0), (Rgb{0, 0, 255}));
  EXPECT_EQ(heightColour(2.0, 0.0, 2.0), (Rgb{255, 0, 0}));
  EXPECT_EQ(heightColour(9.0, 0.0, 2.0), (Rgb{255, 0, 0}));
  EXPECT_EQ(heightColour(1.0, 0.0, 2.0), (Rgb{0, 255, 0}));
}

TEST(ClearToFree, ClearsKnownVoxelsInTheBoxOnly) {
  const auto tree = room();
  tree->clearToFree(point3d(0.95f, 0.95f, 0.0f), point3d(1.25f, 1.25f, 1.0f));
  const SemanticOcTreeNode* table = tree->search(1.1, 1.1, 0.5);
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(table->getLogOdds(), tree->options().sensor_model.clamp_min);
  EXPECT_EQ(table->semantics().size(), 0);
  EXPECT_FALSE(tree->isNodeOccupied(tree->search(1.1, 1.1, 0.1)));  // floor inside the box
  EXPECT_TRUE(tree->isNodeOccupied(tree->search(0.7, 1.1, 0.1)));   // floor outside it
  EXPECT_TRUE(tree->isNodeOccupied(tree->search(1.3, 1.1, 0.1)));    // centre 1.3 > 1.25
  EXPECT_EQ(tree->search(1.1, 1.1, 0.9), nullptr);                   // unknown stays unknown
  // Inner nodes are consistent afterwards.
  for (auto it = tree->begin_tree(); it != tree->end_tree(); ++it) {
    if (it.isLeaf()) continue;
    float max_value = -1e9f;
    for (unsigned i = 0; i < 8; ++i)
      if (tree->nodeChildExists(&*it, i)) max_value = std::max(max_value, tree->getNodeChild(&*it, i)->getLogOdds());
    ASSERT_EQ(it->getLogOdds(), max_value);
  }
}

}  // namespace
}  // namespace roam
