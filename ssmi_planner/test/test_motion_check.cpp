// The follower's safety check: arcs that would bring the footprint onto an obstacle.
#include <gtest/gtest.h>

#include "ssmi_planner/motion_check.h"

namespace roam {
namespace {

/// 0.1 m cells, a wall filling y in [2.0, 2.1] (row 20) of a free 4 x 4 m square.
OccupancyGrid2D hall() {
  OccupancyGrid2D grid;
  grid.resolution = 0.1;
  grid.width = grid.height = 40;
  grid.cells.assign(1600, OccupancyGrid2D::kFree);
  for (int x = 0; x < 40; ++x) grid.cells[20 * 40 + x] = OccupancyGrid2D::kOccupied;
  return grid;
}

TEST(MotionCheck, DistancesAreToTheCellsSquares) {
  const OccupancyGrid2D g = hall();
  EXPECT_NEAR(distanceToOccupied(g, 2.05, 1.5, 1.0), 0.5, 1e-12);
  EXPECT_NEAR(distanceToOccupied(g, 2.0, 2.4, 1.0), 0.3, 1e-12);  // above the wall
  EXPECT_NEAR(distanceToOccupied(g, 2.0, 2.05, 1.0), 0.0, 1e-12);  // inside it
  EXPECT_EQ(distanceToOccupied(g, 2.0, 0.5, 0.6), 0.6);            // farther than searched
}

TEST(MotionCheck, StraightAtAWallIsBlockedAlongItIsClear) {
  const OccupancyGrid2D g = hall();
  const double base = 0.3;
  const PlanarPose facing_wall{2.0, 1.0, M_PI / 2};  // 1 m below the wall
  EXPECT_TRUE(motionIsClear(g, base, facing_wall, 0.5, 0.0, 1.3));   // to y = 1.65: 0.35 m off
  EXPECT_FALSE(motionIsClear(g, base, facing_wall, 0.5, 0.0, 1.5));  // to y = 1.75: 0.25 m
  const PlanarPose along{0.5, 1.6, 0.0};  // 0.4 m below the wall, driving along it
  EXPECT_TRUE(motionIsClear(g, base, along, 0.5, 0.0, 4.0));
  // Curving towards the wall is not clear, curving away is.
  EXPECT_FALSE(motionIsClear(g, base, along, 0.5, 1.0, 1.5));
  EXPECT_TRUE(motionIsClear(g, base, along, 0.5, -1.0, 1.5));
  // Turning on the spot and standing still are always clear.
  EXPECT_TRUE(motionIsClear(g, base, {2.0, 1.8, 0.0}, 0.0, 1.0, 2.0));
}

TEST(MotionCheck, ABaseAlreadyTooCloseMayMoveAwayButNotCloser) {
  const OccupancyGrid2D g = hall();
  EXPECT_TRUE(motionIsClear(g, 0.3, {2.0, 1.8, -M_PI / 2}, 0.3, 0.0, 1.0));  // away from the wall
  EXPECT_TRUE(motionIsClear(g, 0.3, {0.5, 1.8, 0.0}, 0.3, 0.0, 1.0));        // along it, no closer
  EXPECT_FALSE(motionIsClear(g, 0.3, {2.0, 1.8, M_PI / 2}, 0.3, 0.0, 0.5));  // closer
}

}  // namespace
}  // namespace roam
