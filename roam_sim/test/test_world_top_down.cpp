// The simulated world seen from above (render_topdown --world): a small room with
// known classes gives exact pixels, north up, the ceiling cut away, outside unknown.
#include "roam_sim/world_top_down.h"

#include <gtest/gtest.h>

#include <limits>

#include "roam_sim/office_world.h"
#include "roam_sim/sim_classes.h"

namespace roam {
namespace sim {
namespace {

using office::kCeiling;
using office::kFloor;
using office::kTable;
using office::kWall;

/// 2 m x 2 m at 0.25 m (8 x 8 columns, centres -0.875 .. 0.875), z from -0.5 to 3.5:
/// a floor slab (z < 0), a ceiling slab (2.8 .. 3.2 m), a wall along x = -0.875 up to
/// 2.5 m, a table column at (0.875, 0.875) up to 0.7 m and a hole through the floor at
/// (0.125, -0.875).
VoxelWorld room() {
  VoxelWorld w(Eigen::Vector3d(-1, -1, -0.5), Eigen::Vector3d(1, 1, 3.5), 0.25);
  w.fillBox(Eigen::Vector3d(-1, -1, -0.5), Eigen::Vector3d(1, 1, 0), kFloor);
  w.fillBox(Eigen::Vector3d(-1, -1, 2.8), Eigen::Vector3d(1, 1, 3.2), kCeiling);
  w.fillBox(Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(-0.75, 1, 2.5), kWall);
  w.fillBox(Eigen::Vector3d(0.75, 0.75, 0), Eigen::Vector3d(1, 1, 0.7), kTable);
  w.setVoxel(Eigen::Vector3d(0.125, -0.875, -0.125), 0);
  w.setVoxel(Eigen::Vector3d(0.125, -0.875, -0.375), 0);
  return w;
}

TEST(WorldTopDown, HighestSolidBelowTheCutNorthUp) {
  const VoxelWorld world = room();
  const TopDownClassImage image = renderTopDown(world, TopDownOptions());  // 2 m cut
  ASSERT_EQ(image.width(), 8);
  ASSERT_EQ(image.height(), 8);
  EXPECT_DOUBLE_EQ(image.pixel(), 0.25);
  for (int row = 0; row < 8; ++row)
    for (int col = 0; col < 8; ++col) {
      const TopDownCell& cell = image.at(col, row);
      if (col == 4 && row == 7) {  // (0.125, -0.875): the hole, bottom row
        EXPECT_EQ(cell.state, TopDownCell::State::kFree);
        continue;
      }
      ASSERT_EQ(cell.state, TopDownCell::State::kOccupied) << col << ", " << row;
      const uint16_t expected = col == 0 ? kWall : (col == 7 && row == 0) ? kTable : kFloor;  // table top right
      EXPECT_EQ(cell.class_id, expected) << col << ", " << row;
    }
  EXPECT_NEAR(image.at(7, 0).top_z, 0.625, 1e-9);
  EXPECT_NEAR(image.at(0, 4).top_z, 1.875, 1e-9);  // the wall's highest voxel under 2 m
  EXPECT_NEAR(image.at(3, 3).top_z, -0.125, 1e-9);
}

TEST(WorldTopDown, NoCutShowsTheCeiling) {
  TopDownOptions all;
  all.max_height = std::numeric_limits<double>::infinity();
  const TopDownClassImage image = renderTopDown(room(), all);
  for (int row = 0; row < 8; ++row)
    for (int col = 0; col < 8; ++col) EXPECT_EQ(image.at(col, row).class_id, kCeiling);
}

TEST(WorldTopDown, RegionBeyondTheWorldIsUnknownAndCoarsePixelsTakeTheHighest) {
  TopDownOptions wide;
  wide.min_x = -1.5;
  wide.min_y = -1;
  wide.max_x = 1;
  wide.max_y = 1;
  const TopDownClassImage image = renderTopDown(room(), wide);
  ASSERT_EQ(image.width(), 10);
  for (int row = 0; row < 8; ++row) {
    EXPECT_EQ(image.at(0, row).state, TopDownCell::State::kUnknown);
    EXPECT_EQ(image.at(1, row).state, TopDownCell::State::kUnknown);
    EXPECT_EQ(image.at(2, row).class_id, kWall);
  }
  TopDownOptions coarse;
  coarse.pixel = 0.5;
  const TopDownClassImage big = renderTopDown(room(), coarse);
  ASSERT_EQ(big.width(), 4);
  EXPECT_EQ(big.at(3, 0).class_id, kTable);
  EXPECT_EQ(big.at(2, 3).class_id, kFloor);  // the hole's neighbours are floor
  EXPECT_EQ(big.at(0, 2).class_id, kWall);
}

TEST(WorldTopDown, OfficeFromAboveShowsRoomsNotTheCeiling) {
  const VoxelWorld office = makeOffice(0, 12);
  TopDownOptions options;
  options.pixel = 0.2;
  const TopDownClassImage image = renderTopDown(office, options);
  size_t ceiling = 0, floor = 0, wall = 0;
  for (int row = 0; row < image.height(); ++row)
    for (int col = 0; col < image.width(); ++col) {
      const uint16_t c = image.at(col, row).class_id;
      ceiling += c == kCeiling;
      floor += c == kFloor;
      wall += c == kWall;
    }
  EXPECT_EQ(ceiling, 0u);
  EXPECT_GT(floor, 0.5 * image.width() * image.height());
  EXPECT_GT(wall, 0u);
  EXPECT_EQ(image.at(image.width() / 2, image.height() / 2).class_id, kFloor);  // the corridor crossing
}

}  // namespace
}  // namespace sim
}  // namespace roam
