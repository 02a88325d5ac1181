// The follower's safety check: arcs that would bring the footprint onto an obstacle.
#include <gtest/gtest.h>

#include "ssmi_planner/motion_check.h"

namespace roam {
namespace {

struct Hall {
  // 0.1 m cells, a wall along y = 2.0 .. 2.1 (row 20) in a free 4 x 4 m square.
  OccupancyGrid2D grid;
  std::unique_ptr<GridPathPlanner> footprint;
  Hall() {
    grid.resolution = 0.1;
    grid.width = grid.height = 40;
    grid.cells.assign(1600, OccupancyGrid2D::kFree);
    for (int x = 0; x < 40; ++x) grid.cells[20 * 40 + x] = OccupancyGrid2D::kOccupied;
    GridPathOptions o;
    o.robot_radius = 0.3 + 0.05;  // a 0.3 m base, plus half a cell
    footprint = std::make_unique<GridPathPlanner>(grid, o);
  }
};

TEST(MotionCheck, StraightAtAWallIsBlockedAlongItIsClear) {
  Hall h;
  const PlanarPose facing_wall{2.0, 1.0, M_PI / 2};  // 1 m below the wall
  EXPECT_TRUE(motionIsClear(*h.footprint, h.grid, facing_wall, 0.5, 0.0, 0.6));   // 0.3 m: stays 0.7 m off
  EXPECT_FALSE(motionIsClear(*h.footprint, h.grid, facing_wall, 0.5, 0.0, 1.6));  // 0.8 m: into it
  const PlanarPose along{0.5, 1.5, 0.0};  // 0.5 m below the wall, driving along it
  EXPECT_TRUE(motionIsClear(*h.footprint, h.grid, along, 0.5, 0.0, 4.0));
  // Curving towards the wall is not, curving away is.
  EXPECT_FALSE(motionIsClear(*h.footprint, h.grid, along, 0.5, 1.0, 1.5));
  EXPECT_TRUE(motionIsClear(*h.footprint, h.grid, along, 0.5, -1.0, 1.5));
  // Turning on the spot and standing still are always clear.
  EXPECT_TRUE(motionIsClear(*h.footprint, h.grid, {2.0, 1.75, 0.0}, 0.0, 1.0, 2.0));
}

TEST(MotionCheck, ABaseAlreadyTouchingMayMove) {
  Hall h;
  const PlanarPose touching{2.0, 1.8, -M_PI / 2};
  int cx, cy;
  ASSERT_TRUE(h.grid.cellOf(touching.x, touching.y, cx, cy));
  ASSERT_TRUE(h.footprint->nearObstacle({cx, cy}));
  EXPECT_TRUE(motionIsClear(*h.footprint, h.grid, touching, 0.3, 0.0, 1.0));
}

}  // namespace
}  // namespace roam
