// The viewpoint grid's ingredients (Sec. 5.4): rays cast once and translated, the
// planar map of Exp-2D, I(m; z | V) with its cache and invalidation, and the free
// distance (5.9) in 2-D and 3-D.
#include <gtest/gtest.h>

#include <cmath>

#include "ssmi_planner/viewpoint_information.h"
#include "viewpoint_test_maps.h"

namespace roam {
namespace {

using test_maps::TestMap;

void expectSameRuns(const SrleRay& a, const SrleRay& b) {
  ASSERT_EQ(a.elements, b.elements);
  ASSERT_EQ(a.numRuns(), b.numRuns());
  for (int q = 0; q < a.numRuns(); ++q) {
    EXPECT_EQ(a.runs[q].width, b.runs[q].width);
    EXPECT_TRUE(*a.runs[q].log_odds == *b.runs[q].log_odds);
  }
}

TEST(SrleRayCaster, TranslatedRaysAreTheRaysFromTheTranslatedOrigin) {
  TestMap map;
  std::mt19937 rng(1);
  test_maps::randomMap(map, rng);
  SrleRayCaster caster(map.tree);
  caster.setLogFreeLimit(-25.0);
  const octomap::point3d reference(0.13f, -0.07f, 0.5f);
  int compared = 0;
  for (int a = 0; a < 24; ++a) {
    const octomap::point3d d(std::cos(a * 0.26f), std::sin(a * 0.26f), 0.15f * std::sin(a * 0.5f));
    const RayKeyOffsets offsets = caster.keyOffsets(reference, d, 7.0);
    ASSERT_FALSE(offsets.offsets.empty());
    EXPECT_EQ(offsets.offsets.front(), (std::array<int32_t, 3>{0, 0, 0}));
    for (int shift = -12; shift <= 12; shift += 4) {
      // The same position inside another voxel: `shift` voxels along x, -shift/2 along y.
      const octomap::point3d origin = reference + octomap::point3d(0.2f * shift, -0.1f * shift, 0.0f);
      octomap::OcTreeKey key = map.tree.coordToKey(reference);
      key.k[0] = static_cast<octomap::key_type>(key.k[0] + shift);
      key.k[1] = static_cast<octomap::key_type>(key.k[1] - shift / 2);
      ASSERT_EQ(map.tree.coordToKey(origin), key);
      expectSameRuns(caster.cast(key, offsets), caster.cast(origin, d, 7.0));
      ++compared;
    }
  }
  EXPECT_EQ(compared, 24 * 7);
  EXPECT_TRUE(caster.keyOffsets(reference, octomap::point3d(0, 0, 0), 7.0).offsets.empty());
}

TEST(PlanarRay, CellsAlongTheRay) {
  const PlanarRay east = PlanarRay::cast(0.0, 5.0);
  ASSERT_EQ(east.offsets.size(), 6u);  // its own cell, then 5 more (the 5th border at 4.5 cells)
  for (int i = 0; i < 6; ++i) EXPECT_EQ(east.offsets[i], Eigen::Vector2i(i, 0));
  const PlanarRay north_west = PlanarRay::cast(0.75 * M_PI, 10.0);
  EXPECT_EQ(north_west.offsets.front(), Eigen::Vector2i(0, 0));
  for (size_t i = 1; i < north_west.offsets.size(); ++i) {
    const Eigen::Vector2i step = north_west.offsets[i] - north_west.offsets[i - 1];
    EXPECT_EQ(step.cwiseAbs().sum(), 1);  // 4-connected
    EXPECT_LE(step.x(), 0);
    EXPECT_GE(step.y(), 0);
  }
  EXPECT_LE((north_west.offsets.back().cast<double>() - 10.0 * Eigen::Vector2d(-M_SQRT1_2, M_SQRT1_2)).norm(), 1.5);
}

TEST(PlanarSemanticMap, ColumnsTakeTheirMostOccupiedVoxelAboveTheGround) {
  TestMap map;
  map.explore(0.0, 0.0, 4.0, 2.0, 3);
  // A low object at x in [2, 2.4]: its column is occupied in the plane.
  map.observe(Eigen::AlignedBox3d(Eigen::Vector3d(2.0, 0.0, 0.0), Eigen::Vector3d(2.4, 2.0, 0.4)), test_maps::kObject, 3);
  map.project();
  const PlanarSemanticMap planar(map.tree, map.grid, map.band);
  int x, y;
  ASSERT_TRUE(map.grid.cellOf(2.1, 1.1, x, y));
  EXPECT_EQ(planar.at(x, y).mostLikelyClass(), test_maps::kObject);
  ASSERT_TRUE(map.grid.cellOf(0.5, 1.1, x, y));
  EXPECT_EQ(planar.at(x, y).mostLikelyClass(), kFreeClassId);  // air, not the floor below it
  EXPECT_LT(planar.at(x, y).occupancyLogOdds(), 0.0f);
  // A ray east from x = 0.5: free runs, the object, then the free space behind it up to
  // the grid's edge at x = 4 and the prior beyond.
  const SrleRay ray = planar.cast(x, y, PlanarRay::cast(0.0, 25.0), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(ray.elements, 26);
  ASSERT_GE(ray.numRuns(), 3);
  EXPECT_TRUE(*ray.runs.back().log_odds == map.tree.prior());
  EXPECT_EQ(ray.runs.back().width, 26 - (map.grid.width - x));
  int before_object = 0;
  while (ray.runs[before_object].log_odds->mostLikelyClass() != test_maps::kObject) ++before_object;
  int cells = 0;
  for (int q = 0; q < before_object; ++q) cells += ray.runs[q].width;
  EXPECT_EQ(cells, 8);  // x = 0.5 .. 2.0
  EXPECT_EQ(ray.runs[before_object].width, 2);
  // With a stop, the ray ends inside the certain object.
  const SrleRay stopped = planar.cast(x, y, PlanarRay::cast(0.0, 25.0), -3.0);
  EXPECT_LE(stopped.elements, 10);
}

TEST(FreeDistance, PlanarToTheBoundaryOfFreeSpaceOrToObstacles) {
  OccupancyGrid2D g;
  g.resolution = 0.2;
  g.width = 9;
  g.height = 7;
  g.cells.assign(63, OccupancyGrid2D::kFree);
  g.cells[3 * 9 + 4] = OccupancyGrid2D::kOccupied;  // centre
  g.cells[0] = OccupancyGrid2D::kUnknown;           // a corner
  const FreeDistance d = FreeDistance::planar(g);
  EXPECT_EQ(d.at(4, 3), 0.0);
  EXPECT_NEAR(d.at(4, 1), 0.4, 1e-6);
  EXPECT_NEAR(d.at(0, 3), 0.2, 1e-6);                  // beyond the grid's edge: unknown
  EXPECT_NEAR(d.at(1, 1), 0.2 * std::sqrt(2.0), 1e-6);  // the unknown corner
  EXPECT_NEAR(d.at(2, 2), 0.2 * std::sqrt(5.0), 1e-6);  // edge 3 cells, corner sqrt(8), centre sqrt(5)
  EXPECT_EQ(d.at(0, 0), 0.0);
  EXPECT_EQ(d.at(-1, 2), 0.0);
  const FreeDistance obstacle = FreeDistance::planar(g, DistanceTo::kOccupied);
  EXPECT_NEAR(obstacle.at(0, 0), 0.2 * std::sqrt(16.0 + 9.0), 1e-6);
  EXPECT_NEAR(obstacle.at(8, 3), 0.8, 1e-6);
  EXPECT_NEAR(obstacle.at(6, 5), 0.2 * std::sqrt(8.0), 1e-6);
}

TEST(FreeDistance, VolumetricIsTheExactDistanceToVoxelsOutsideFreeSpace) {
  TestMap map;
  map.explore(0.0, 0.0, 4.0, 4.0, 3);
  // A shelf hanging at z in [1.2, 1.4] over [1.6, 2.4]^2: no obstacle in the projected
  // map below 1.2 m, but 3-D distances see it.
  map.observe(Eigen::AlignedBox3d(Eigen::Vector3d(1.6, 1.6, 1.2), Eigen::Vector3d(2.4, 2.4, 1.4)), test_maps::kObject, 3);
  map.project();
  const double z = 0.5;
  const FreeDistance d = FreeDistance::volumetric(map.tree, map.grid, map.band, z);
  // Brute force: voxel centres in the band above the ground that are not free.
  const double r = 0.2;
  auto notFree = [&](double x, double y, double zc) {
    if (x < 0 || y < 0 || x > 4 || y > 4 || zc > 1.6) return true;  // unknown
    return x > 1.6 && x < 2.4 && y > 1.6 && y < 2.4 && zc > 1.2 && zc < 1.4;
  };
  for (int cy = 0; cy < map.grid.height; cy += 3)
    for (int cx = 0; cx < map.grid.width; cx += 3) {
      const double px = map.grid.origin_x + (cx + 0.5) * r, py = map.grid.origin_y + (cy + 0.5) * r;
      double best = 1e9;
      for (double x = -1.1; x < 5.2; x += r)
        for (double y = -1.1; y < 5.2; y += r)
          for (double zc = 0.1; zc < 2.0; zc += r)
            if (notFree(x, y, zc)) best = std::min(best, std::hypot(x - px, y - py, zc - z));
      EXPECT_NEAR(d.at(cx, cy), best, 1e-5) << cx << " " << cy;
    }
}

ViewpointInformationOptions planarOptions() {
  ViewpointInformationOptions o;
  o.band.traversable_classes = {test_maps::kFloor};
  o.planar_range = 6.0;
  return o;
}

TEST(ViewpointInformation, PlanarFanIsTheSumOfItsRays) {
  TestMap map;
  std::mt19937 rng(2);
  test_maps::randomMap(map, rng);
  const ViewpointInformationOptions o = planarOptions();
  ViewpointInformation info(o);
  const FreeDistance d = FreeDistance::planar(map.grid);
  const ViewpointGrid viewpoints(map.grid, d, o.num_orientations);
  info.beginStep(map.tree, map.grid, viewpoints);
  const PlanarSemanticMap planar(map.tree, map.grid, map.band);
  int checked = 0;
  for (int y = 2; y < map.grid.height; y += 7)
    for (int x = 3; x < map.grid.width; x += 9) {
      if (!viewpoints.valid(x, y)) continue;
      for (int r = 0; r < o.num_orientations; ++r) {
        // The 32 directions 11.25 degrees apart within +-45 degrees: nine of them.
        double expected = 0.0;
        for (int k = -4; k <= 4; ++k) {
          const int j = (4 * r + k + o.planar_rays) % o.planar_rays;
          const PlanarRay ray = PlanarRay::cast(2.0 * M_PI * j / o.planar_rays, 30.0);
          expected += rayInformation(planar.cast(x, y, ray, -25.0), map.tree.model());
        }
        EXPECT_NEAR(info.information(x, y, r), expected, 1e-4 * expected);
        EXPECT_GT(expected, 0.0);
        ++checked;
      }
    }
  EXPECT_GT(checked, 40);
}

TEST(ViewpointInformation, VolumetricRaysAreTheSensorsRaysFromTheViewpoint) {
  TestMap map;
  std::mt19937 rng(3);
  test_maps::randomMap(map, rng);
  ViewpointInformationOptions o = planarOptions();
  o.mode = viewpointModeFromString("exp3d");
  o.pattern = SensorPattern::lidar(12, M_PI / 2, 3, -0.3, 0.3, 6.0);
  o.base_T_sensor = Eigen::Translation3d(0.27, 0.13, 0.55) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY());
  ViewpointInformation info(o);
  const FreeDistance d = FreeDistance::planar(map.grid);
  const ViewpointGrid viewpoints(map.grid, d, o.num_orientations);
  info.beginStep(map.tree, map.grid, viewpoints);
  SrleRayCaster caster(map.tree);
  caster.setLogFreeLimit(TrajectoryInformation::kLogFreeLimit);
  int checked = 0;
  for (int y = 5; y < map.grid.height; y += 11)
    for (int x = 4; x < map.grid.width; x += 13)
      for (int r = 0; r < o.num_orientations; r += 3) {
        if (!viewpoints.valid(x, y)) continue;
        const Eigen::Isometry3d sensor = viewpoints.pose(x, y, r) * o.base_T_sensor;
        const Eigen::Vector3d p = sensor.translation();
        double expected = 0.0;
        for (const Eigen::Vector3d& w : o.pattern.worldDirections(sensor))
          expected += rayInformation(
              caster.cast(octomap::point3d(p.x(), p.y(), p.z()), octomap::point3d(w.x(), w.y(), w.z()), 6.0),
              map.tree.model());
        EXPECT_NEAR(info.information(x, y, r), expected, 1e-4 * expected);
        ++checked;
      }
  EXPECT_GT(checked, 20);
  EXPECT_THROW(viewpointModeFromString("exp4d"), std::invalid_argument);
}

TEST(ViewpointInformation, CachedUntilTheMapChangesWithinReach) {
  TestMap map;
  map.explore(-8.0, -3.0, 12.0, 3.0, 5);
  map.project();
  const ViewpointInformationOptions o = planarOptions();  // reach 6 m
  ViewpointInformation info(o);
  auto step = [&](ViewpointGrid& viewpoints) { info.beginStep(map.tree, map.grid, viewpoints); };
  FreeDistance d = FreeDistance::planar(map.grid);
  ViewpointGrid viewpoints(map.grid, d, o.num_orientations);
  step(viewpoints);
  int near_x, near_y, far_x, far_y;
  ASSERT_TRUE(map.grid.cellOf(-5.9, 0.1, near_x, near_y));
  ASSERT_TRUE(map.grid.cellOf(10.1, 0.1, far_x, far_y));
  const double near_before = info.information(near_x, near_y, 0), far_before = info.information(far_x, far_y, 4);
  EXPECT_EQ(info.computedViewpoints(), 16u);  // two cells, all eight orientations of each
  EXPECT_EQ(info.information(near_x, near_y, 3), info.information(near_x, near_y, 3));
  EXPECT_EQ(info.computedViewpoints(), 16u);
  // A new step on the unchanged map computes nothing.
  step(viewpoints);
  EXPECT_EQ(info.information(near_x, near_y, 0), near_before);
  EXPECT_EQ(info.computedViewpoints(), 16u);

  // The map changes around x = -5: a wall 1 m east of the near cell, 15 m from the far one.
  const Eigen::AlignedBox3d changed(Eigen::Vector3d(-5.0, -3.0, 0.0), Eigen::Vector3d(-4.8, 3.0, 1.6));
  map.observe(changed, test_maps::kWall, 10);  // certain: it blocks
  map.project();
  info.invalidate(changed);
  EXPECT_THROW(info.information(near_x, near_y, 0), std::logic_error);  // the step ended
  EXPECT_EQ(info.cachedViewpoints(), 8u);
  d = FreeDistance::planar(map.grid);
  ViewpointGrid changed_viewpoints(map.grid, d, o.num_orientations);
  step(changed_viewpoints);
  ASSERT_TRUE(map.grid.cellOf(-5.9, 0.1, near_x, near_y));
  ASSERT_TRUE(map.grid.cellOf(10.1, 0.1, far_x, far_y));
  EXPECT_LT(info.information(near_x, near_y, 0), 0.9 * near_before);  // the wall blocks the view east
  EXPECT_EQ(info.information(far_x, far_y, 4), far_before);
  EXPECT_EQ(info.computedViewpoints(), 24u);
  info.invalidateAll();
  EXPECT_EQ(info.cachedViewpoints(), 0u);

  ViewpointGrid other(map.grid, d, 4);
  EXPECT_THROW(info.beginStep(map.tree, map.grid, other), std::invalid_argument);
  ViewpointInformationOptions bad = o;
  bad.planar_fov = 0.0;
  EXPECT_THROW(ViewpointInformation{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace roam
