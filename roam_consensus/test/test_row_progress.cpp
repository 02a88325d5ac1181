// RowProgress: when the own row of a team plan has done its job (the unknown ground its
// viewpoints would see on the projected team map, against the count when it began).
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "roam_consensus/row_progress.h"

namespace roam {
namespace {

/// 10 x 10 m at 0.2 m, all unknown but for an obstacle wall along x = 4 m.
OccupancyGrid2D walledGrid() {
  OccupancyGrid2D g;
  g.resolution = 0.2;
  g.width = g.height = 50;
  g.cells.assign(50 * 50, OccupancyGrid2D::kUnknown);
  for (int y = 0; y < 50; ++y) g.cells[y * 50 + 20] = OccupancyGrid2D::kOccupied;
  return g;
}

/// Marks free the cells whose centres satisfy `where`.
template <class F>
void markFree(OccupancyGrid2D& g, F&& where) {
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x)
      if (g.cells[y * g.width + x] == OccupancyGrid2D::kUnknown && where(0.2 * x + 0.1, 0.2 * y + 0.1))
        g.cells[y * g.width + x] = OccupancyGrid2D::kFree;
}

/// A camera (optical frame: z forward, x right, y down) at (x, y, 0.5) looking along yaw.
Eigen::Isometry3d cameraAt(double x, double y, double yaw) {
  Eigen::Matrix3d base_R_optical;
  base_R_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(x, y, 0.5));
  t.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * base_R_optical);
  return t;
}

SensorPattern camera() { return SensorPattern::pinhole(160, 120, 80.0, 80.0, 79.5, 59.5, 32, 24, 10.0); }

TEST(RowProgress, DoneOnceMostOfTheGroundInViewIsKnownBehindWallsNeverCounts) {
  OccupancyGrid2D team = walledGrid();
  RowProgress row(camera(), {});
  row.start(team, {cameraAt(1.0, 5.0, 0.0), cameraAt(2.0, 5.0, 0.0)});
  // 90 degrees wide, up to the wall 2-3 m ahead: a few hundred cells.
  ASSERT_GT(row.initialUnknown(), 100u);
  EXPECT_EQ(row.unknownInView(team), row.initialUnknown());
  EXPECT_FALSE(row.done(team));

  // A teammate maps the left half of the view: about half is still unknown.
  markFree(team, [](double, double y) { return y > 5.0; });
  EXPECT_GT(row.unknownInView(team), 0.3 * row.initialUnknown());
  EXPECT_LT(row.unknownInView(team), 0.7 * row.initialUnknown());
  EXPECT_FALSE(row.done(team));

  // The robot's own camera sees the rest up to the wall; beyond it stays unknown.
  markFree(team, [](double x, double) { return x < 4.0; });
  EXPECT_EQ(row.unknownInView(team), 0u);
  EXPECT_TRUE(row.done(team));
}

TEST(RowProgress, RangeLimitsTheViewAndOutsideTheGridIsUnknown) {
  OccupancyGrid2D team = walledGrid();
  markFree(team, [](double, double) { return true; });
  RowProgressOptions near;
  near.range = 2.0;
  RowProgress row(camera(), near);
  // Looking out of the grid at its lower edge: what lies beyond is unknown.
  row.start(team, {cameraAt(5.0, 0.5, -M_PI / 2)});
  EXPECT_GT(row.initialUnknown(), 0u);
  // Looking at free cells within range only: nothing unknown.
  row.start(team, {cameraAt(1.0, 5.0, 0.0)});
  EXPECT_EQ(row.initialUnknown(), 0u);
  EXPECT_TRUE(row.done(team));
}

TEST(RowProgress, NoRowIsDoneAndBadOptionsThrow) {
  const OccupancyGrid2D team = walledGrid();
  RowProgress row(camera(), {});
  EXPECT_TRUE(row.done(team));  // no row yet
  row.start(team, {});
  EXPECT_TRUE(row.done(team));

  RowProgressOptions bad;
  bad.done_fraction = 1.0;
  EXPECT_THROW(RowProgress(camera(), bad), std::invalid_argument);
  bad.done_fraction = 0.2;
  bad.range = 0.0;
  EXPECT_THROW(RowProgress(camera(), bad), std::invalid_argument);
  EXPECT_THROW(RowProgress(SensorPattern{}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace roam
