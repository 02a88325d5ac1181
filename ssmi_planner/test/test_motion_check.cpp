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

TEST(MotionCheck, TheOccupiedCellsWithinADistanceAreThoseOfTheWallThatNear) {
  const OccupancyGrid2D g = hall();  // the wall's cells: centres at y = 2.05
  const std::vector<Eigen::Vector2d> cells = occupiedCellsWithin(g, 2.05, 1.7, 0.35);
  // The wall's squares within 0.35 m of (2.05, 1.7): |dx| up to sqrt(0.35^2 - 0.3^2) = 0.18.
  ASSERT_EQ(cells.size(), 5u);
  for (const Eigen::Vector2d& c : cells) {
    EXPECT_NEAR(c.y(), 2.05, 1e-12);
    EXPECT_LE(std::fabs(c.x() - 2.05), 0.2 + 1e-9);
  }
  EXPECT_TRUE(occupiedCellsWithin(g, 2.0, 0.5, 0.6).empty());  // farther than searched
}

TEST(MotionCheck, StraightAtAWallIsBlockedAlongItIsClear) {
  const OccupancyGrid2D g = hall();
  const double base = 0.3;
  const PlanarPose facing_wall{2.0, 1.0, M_PI / 2};  // 1 m below the wall
  EXPECT_TRUE(motionIsClear(g, base, 0.0, facing_wall, 0.5, 0.0, 1.3));   // to y = 1.65: 0.35 m off
  EXPECT_FALSE(motionIsClear(g, base, 0.0, facing_wall, 0.5, 0.0, 1.5));  // to y = 1.75: 0.25 m
  const PlanarPose along{0.5, 1.6, 0.0};  // 0.4 m below the wall, driving along it
  EXPECT_TRUE(motionIsClear(g, base, 0.0, along, 0.5, 0.0, 4.0));
  // Curving towards the wall is not clear, curving away is.
  EXPECT_FALSE(motionIsClear(g, base, 0.0, along, 0.5, 1.0, 1.5));
  EXPECT_TRUE(motionIsClear(g, base, 0.0, along, 0.5, -1.0, 1.5));
  // Turning on the spot and standing still are always clear.
  EXPECT_TRUE(motionIsClear(g, base, 0.0, {2.0, 1.8, 0.0}, 0.0, 1.0, 2.0));
}

TEST(MotionCheck, ABaseAlreadyTooCloseMayMoveAwayButNotCloser) {
  const OccupancyGrid2D g = hall();
  EXPECT_TRUE(motionIsClear(g, 0.3, 0.0, {2.0, 1.8, -M_PI / 2}, 0.3, 0.0, 1.0));  // away from the wall
  EXPECT_TRUE(motionIsClear(g, 0.3, 0.0, {0.5, 1.8, 0.0}, 0.3, 0.0, 1.0));        // along it, no closer
  EXPECT_FALSE(motionIsClear(g, 0.3, 0.0, {2.0, 1.8, M_PI / 2}, 0.3, 0.0, 0.5));  // closer
}

TEST(MotionCheck, ThePaddingIsNotEnteredFromOutsideButABaseInsideMayMoveWithinIt) {
  const OccupancyGrid2D g = hall();  // the wall's lower face at y = 2.0
  const double base = 0.3, padding = 0.05;
  // From 0.5 m off, towards the wall: to 0.36 m is clear, to 0.32 m (in the padding) not.
  EXPECT_TRUE(motionIsClear(g, base, padding, {2.0, 1.5, M_PI / 2}, 0.5, 0.0, 0.28));
  EXPECT_FALSE(motionIsClear(g, base, padding, {2.0, 1.5, M_PI / 2}, 0.5, 0.0, 0.36));
  // From 0.34 m off (inside the padding): to 0.31 m is clear, to 0.29 m (onto the
  // footprint) not; along the wall at 0.34 m, as well.
  EXPECT_TRUE(motionIsClear(g, base, padding, {2.0, 1.66, M_PI / 2}, 0.5, 0.0, 0.06));
  EXPECT_FALSE(motionIsClear(g, base, padding, {2.0, 1.66, M_PI / 2}, 0.5, 0.0, 0.10));
  EXPECT_TRUE(motionIsClear(g, base, padding, {0.5, 1.66, 0.0}, 0.5, 0.0, 2.0));
}

TEST(MotionCheck, SignedDistancesAreNegativeInsideAnObstacle) {
  OccupancyGrid2D g = hall();
  EXPECT_NEAR(signedDistanceToOccupied(g, 2.0, 2.4, 1.0), 0.3, 1e-12);    // outside: as distanceToOccupied
  EXPECT_NEAR(signedDistanceToOccupied(g, 2.0, 2.03, 1.0), -0.03, 1e-12);  // 3 cm into the wall from below
  EXPECT_NEAR(signedDistanceToOccupied(g, 2.0, 2.08, 1.0), -0.02, 1e-12);  // 2 cm from its top
  // A wall three cells thick: its middle lies a cell deep, whichever cell it is in.
  for (int x = 0; x < 40; ++x) g.cells[21 * 40 + x] = g.cells[22 * 40 + x] = OccupancyGrid2D::kOccupied;
  EXPECT_NEAR(signedDistanceToOccupied(g, 2.0, 2.15, 1.0), -0.15, 1e-12);
  EXPECT_NEAR(signedDistanceToOccupied(g, 2.0, 2.15, 0.1), -0.1, 1e-12);  // deeper than searched
}

TEST(MotionCheck, ABaseStandingOnAnObstacleMayNotDriveDeeperIntoIt) {
  // An obstacle mapped late (a door leaf seen edge-on) can lie under the base's centre:
  // every distance to the cells' squares is 0 there, and "not closer" held for any
  // motion, so the follower drove on into the leaf.
  const OccupancyGrid2D g = hall();
  const PlanarPose on_the_wall{2.0, 2.02, M_PI / 2};
  EXPECT_FALSE(motionIsClear(g, 0.3, 0.0, on_the_wall, 0.3, 0.0, 0.2));                  // deeper in
  EXPECT_FALSE(motionIsClear(g, 0.3, 0.0, on_the_wall, 0.3, 0.0, 0.5));                  // through it
  EXPECT_TRUE(motionIsClear(g, 0.3, 0.0, on_the_wall, -0.3, 0.0, 1.0));                  // back out
  EXPECT_TRUE(motionIsClear(g, 0.3, 0.0, {0.5, 2.02, 0.0}, 0.3, 0.0, 1.0));               // along it, no deeper
  EXPECT_FALSE(motionIsClear(g, 0.3, 0.0, {0.5, 2.02, 0.0}, 0.3, 0.5, 1.0));              // curving in
}

}  // namespace
}  // namespace roam
