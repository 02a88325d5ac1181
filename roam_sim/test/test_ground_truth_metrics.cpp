#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "box_room_world.h"
#include "roam_sim/ground_truth_metrics.h"
#include "semantic_octomap/map_statistics.h"
#include "semantic_octomap/morton.h"

namespace roam {
namespace sim {
namespace {

using namespace test;  // BoxRoomWorld and its classes

constexpr double kRes = 0.2;

// One voxel of the evaluated grid, classified by brute force (independently of the
// implementation's layered sweep).
struct GridVoxel {
  octomap::OcTreeKey key;
  Eigen::Vector3d centre;
  uint16_t world_class;
  bool surface;
  bool observable;
};

SemanticOcTreeOptions mapOptions() {
  std::vector<SemanticClass> classes;
  for (uint16_t id = kFloor; id <= kBox; ++id) classes.push_back({id, "c" + std::to_string(id), {0, 0, 0}});
  SemanticOcTreeOptions o;
  o.resolution = kRes;
  o.num_stored_classes = 3;
  o.palette = ClassPalette(classes);
  return o;
}

// A room [0, 2] x [0, 2] x [0, 1.2] carved in solid (floor below z = 0, ceiling above
// z = 1.2, four walls), with a solid box [0.6, 1.4]^2 x [0, 0.8] standing on the floor.
// The map's voxel centres are odd multiples of 0.1, never on a face. The evaluated box
// (-0.4 .. 2.4, -0.4 .. 1.6) holds 14 x 14 x 10 centres. By hand:
//   free: 10 x 10 x 6 - 4^3 (box) = 536
//   surface: floor 100 - 16 (under the box) = 84, ceiling 100, walls 4 x 60, box 64 - 12
//   (its 2 x 2 x 3 interior; the bottom layer rests on the floor) = 52; total 476.
class GroundTruthMetricsTest : public ::testing::Test {
 protected:
  GroundTruthMetricsTest() : map(mapOptions()) {
    options.min_corner = Eigen::Vector3d(-0.4, -0.4, -0.4);
    options.max_corner = Eigen::Vector3d(2.4, 2.4, 1.6);
    options.ground_max_z = 0.3;  // band: centres z = -0.3 and -0.1
    options.class_tolerance = 0;  // the strict definitions; ClassToleranceOfOneVoxel checks 1
    for (int k = 0; k < 10; ++k)
      for (int j = 0; j < 14; ++j)
        for (int i = 0; i < 14; ++i) {
          GridVoxel v;
          v.centre = Eigen::Vector3d(-0.3 + kRes * i, -0.3 + kRes * j, -0.3 + kRes * k);
          v.key = map.coordToKey(v.centre.x(), v.centre.y(), v.centre.z());
          v.world_class = room.classAt(v.centre);
          bool free_neighbour = false;
          for (int a = 0; a < 3; ++a)
            for (double s : {-kRes, kRes}) {
              Eigen::Vector3d n = v.centre;
              n[a] += s;
              free_neighbour |= room.classAt(n) == 0;
            }
          v.surface = v.world_class != 0 && free_neighbour;
          v.observable = v.world_class == 0 || v.surface;
          grid.push_back(v);
        }
  }

  // Integrates one observation for every voxel `label` maps to a value >= 0: 0 is a
  // miss, a class id a hit of that class; -1 leaves the voxel unknown.
  void observe(const std::function<int(const GridVoxel&)>& label) {
    std::vector<VoxelObservation> batch;
    for (const GridVoxel& v : grid) {
      const int l = label(v);
      if (l < 0) continue;
      batch.push_back({mortonCode(v.key), static_cast<uint16_t>(l), false, {}});
    }
    map.integrateObservations(batch);
  }
  // Misses for free voxels, hits of the world's class for solid ones.
  static int truth(const GridVoxel& v) { return v.world_class; }

  MapMetrics evaluate() const { return evaluateMap(map, room, options); }

  std::size_t countIf(const std::function<bool(const GridVoxel&)>& pred) const {
    std::size_t n = 0;
    for (const GridVoxel& v : grid) n += pred(v);
    return n;
  }

  BoxRoomWorld room{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 2, 1.2),
                    {SolidBox{Eigen::Vector3d(0.6, 0.6, 0), Eigen::Vector3d(1.4, 1.4, 0.8), kBox}}};
  SemanticOcTree map;
  MetricsOptions options;
  std::vector<GridVoxel> grid;
};

TEST_F(GroundTruthMetricsTest, BruteForceGridMatchesTheHandCount) {
  // Guards the fixture itself: the expectations below rely on these counts.
  EXPECT_EQ(grid.size(), 14u * 14u * 10u);
  EXPECT_EQ(countIf([](const GridVoxel& v) { return v.world_class == 0; }), 536u);
  EXPECT_EQ(countIf([](const GridVoxel& v) { return v.surface; }), 476u);
  EXPECT_EQ(countIf([](const GridVoxel& v) { return v.observable; }), 1012u);
}

TEST_F(GroundTruthMetricsTest, EmptyMapHasNoCoverage) {
  const MapMetrics m = evaluate();
  EXPECT_EQ(m.observable_voxels, 1012u);
  EXPECT_EQ(m.surface_voxels, 476u);
  EXPECT_EQ(m.known_voxels, 0u);
  EXPECT_EQ(m.volume_coverage, 0.0);
  EXPECT_EQ(m.ground_coverage, 0.0);
  EXPECT_EQ(m.ground_columns, 84u);  // the floor outside the box's footprint
  EXPECT_EQ(m.covered_columns, 0u);
  // Every class is actual, none predicted.
  const std::map<uint16_t, std::size_t> actual = {{kFloor, 84},    {kCeiling, 100}, {kWallXMin, 60}, {kWallXMax, 60},
                                                  {kWallYMin, 60}, {kWallYMax, 60}, {kBox, 52}};
  ASSERT_EQ(m.classes.size(), actual.size());
  for (const ClassScores& s : m.classes) {
    ASSERT_TRUE(actual.count(s.class_id)) << s.class_id;
    EXPECT_EQ(s.actual, actual.at(s.class_id)) << s.class_id;
    EXPECT_EQ(s.predicted, 0u);
    EXPECT_EQ(s.true_positives, 0u);
    EXPECT_EQ(s.precision(), 0.0);
    EXPECT_EQ(s.recall(), 0.0);
  }
}

TEST_F(GroundTruthMetricsTest, HalfTheObservableVoxelsGiveHalfCoverage) {
  // Every second observable voxel, in grid order, plus no unobservable one.
  std::size_t n = 0;
  observe([&n](const GridVoxel& v) { return v.observable && n++ % 2 == 0 ? truth(v) : -1; });
  const std::size_t observable = countIf([](const GridVoxel& v) { return v.observable; });
  const MapMetrics m = evaluate();
  EXPECT_EQ(m.observable_voxels, observable);
  EXPECT_EQ(m.known_voxels, (observable + 1) / 2);
  EXPECT_DOUBLE_EQ(m.volume_coverage, 0.5);
}

TEST_F(GroundTruthMetricsTest, BoxEntropyIsTheMeanCellEntropyOverThePriors) {
  EXPECT_NEAR(evaluate().box_entropy, 1.0, 1e-12);  // nothing known: every voxel at h_0
  // Every second observable voxel observed once: the known ones at their own entropy.
  std::size_t n = 0;
  observe([&n](const GridVoxel& v) { return v.observable && n++ % 2 == 0 ? truth(v) : -1; });
  const int K = map.model().num_classes;
  const double prior = cellEntropy(map.prior(), K);
  double sum = 0.0;
  for (const GridVoxel& v : grid) {
    if (!v.observable) continue;
    const SemanticOcTreeNode* node = map.search(v.key);
    sum += node ? cellEntropy(node->semantics(), K) : prior;
  }
  const MapMetrics m = evaluate();
  EXPECT_NEAR(m.box_entropy, sum / (1012.0 * prior), 1e-12);
  EXPECT_LT(m.box_entropy, 1.0);
  EXPECT_GT(m.box_entropy, 0.0);
}

TEST_F(GroundTruthMetricsTest, FullyMappedRoomHasFullCoverageDespitePruning) {
  // Misses over the whole free room prune into coarse leaves; they still count per voxel.
  observe([](const GridVoxel& v) { return v.observable ? truth(v) : -1; });
  const MapMetrics m = evaluate();
  EXPECT_EQ(m.known_voxels, 1012u);
  EXPECT_DOUBLE_EQ(m.volume_coverage, 1.0);
  EXPECT_DOUBLE_EQ(m.ground_coverage, 1.0);
  for (const ClassScores& s : m.classes) {
    EXPECT_DOUBLE_EQ(s.precision(), 1.0) << s.class_id;
    EXPECT_DOUBLE_EQ(s.recall(), 1.0) << s.class_id;
  }
}

TEST_F(GroundTruthMetricsTest, InteriorSolidVoxelsAreNotObservable) {
  // The box's interior, e.g. its centre, is solid with solid neighbours.
  EXPECT_EQ(room.classAt(Eigen::Vector3d(0.9, 0.9, 0.3)), kBox);
  const std::size_t interior_box =
      countIf([](const GridVoxel& v) { return v.world_class == kBox && !v.observable; });
  EXPECT_EQ(interior_box, 12u);
  // A map that knows (occupied, right class) only unobservable voxels above the ground band.
  observe([](const GridVoxel& v) { return !v.observable && v.centre.z() > 0 ? truth(v) : -1; });
  ASSERT_NE(map.search(map.coordToKey(0.9, 0.9, 0.3)), nullptr);
  const MapMetrics m = evaluate();
  EXPECT_EQ(m.observable_voxels, 1012u);
  EXPECT_EQ(m.known_voxels, 0u);
  EXPECT_EQ(m.volume_coverage, 0.0);
  EXPECT_EQ(m.ground_coverage, 0.0);
  for (const ClassScores& s : m.classes) {
    EXPECT_EQ(s.predicted, 0u) << s.class_id;
    EXPECT_EQ(s.true_positives, 0u) << s.class_id;
  }
}

TEST_F(GroundTruthMetricsTest, RightClassesGivePrecisionOneAndRecallOfTheMappedFraction) {
  // All free space, and the surface voxels with x < 1 labelled with their true class.
  const auto mapped = [](const GridVoxel& v) { return v.surface && v.centre.x() < 1.0; };
  observe([&](const GridVoxel& v) { return v.world_class == 0 || mapped(v) ? truth(v) : -1; });
  const MapMetrics m = evaluate();
  EXPECT_EQ(m.known_voxels, 536u + countIf(mapped));
  ASSERT_EQ(m.classes.size(), 7u);
  for (const ClassScores& s : m.classes) {
    const std::size_t actual = countIf([&](const GridVoxel& v) { return v.surface && v.world_class == s.class_id; });
    const std::size_t hit = countIf([&](const GridVoxel& v) { return mapped(v) && v.world_class == s.class_id; });
    EXPECT_EQ(s.actual, actual) << s.class_id;
    EXPECT_EQ(s.predicted, hit) << s.class_id;
    EXPECT_EQ(s.true_positives, hit) << s.class_id;
    EXPECT_DOUBLE_EQ(s.recall(), static_cast<double>(hit) / actual) << s.class_id;
    if (s.class_id != kWallXMax) {
      EXPECT_DOUBLE_EQ(s.precision(), 1.0) << s.class_id;
    }
  }
  // By hand: half of the floor and y walls, all of the x = 0 wall, none of the x = 2 wall.
  EXPECT_DOUBLE_EQ(m.scoresOf(kFloor)->recall(), 0.5);
  EXPECT_DOUBLE_EQ(m.scoresOf(kWallYMin)->recall(), 0.5);
  EXPECT_DOUBLE_EQ(m.scoresOf(kWallXMin)->recall(), 1.0);
  EXPECT_EQ(m.scoresOf(kWallXMax)->recall(), 0.0);
  EXPECT_EQ(m.scoresOf(kWallXMax)->precision(), 0.0);  // nothing predicted
}

TEST_F(GroundTruthMetricsTest, VoxelsTheMapHoldsFreeAreNotPredicted) {
  // The x = 0 wall is hit once with its class, then missed until the map holds it free
  // (it keeps the class among its stored entries, but is not occupied).
  const auto wall = [](const GridVoxel& v) { return v.surface && v.world_class == kWallXMin; };
  observe([&](const GridVoxel& v) { return wall(v) ? truth(v) : -1; });
  for (int i = 0; i < 5; ++i) observe([&](const GridVoxel& v) { return wall(v) ? 0 : -1; });
  const SemanticOcTreeNode* node = map.search(map.coordToKey(-0.1, 1.1, 0.5));
  ASSERT_NE(node, nullptr);
  ASSERT_FALSE(map.isNodeOccupied(node));
  ASSERT_EQ(node->semantics().mostLikelyClass(), kWallXMin);
  const MapMetrics m = evaluate();
  EXPECT_EQ(m.known_voxels, 60u);
  EXPECT_EQ(m.scoresOf(kWallXMin)->predicted, 0u);
  EXPECT_EQ(m.scoresOf(kWallXMin)->recall(), 0.0);
}

TEST_F(GroundTruthMetricsTest, GridHoldsTheVoxelCentresInsideTheBox) {
  // Borders between centres: only the room's inside (free space and the box's surface).
  options.min_corner = Eigen::Vector3d(-0.05, -0.05, -0.05);
  options.max_corner = Eigen::Vector3d(2.05, 2.05, 1.25);
  MapMetrics m = evaluate();
  EXPECT_EQ(m.observable_voxels, 536u + 52u);
  EXPECT_EQ(m.surface_voxels, 52u);
  EXPECT_EQ(m.scoresOf(kWallXMin), nullptr);
  ASSERT_NE(m.scoresOf(kBox), nullptr);
  EXPECT_EQ(m.scoresOf(kBox)->actual, 52u);
  // Borders on the centres of the room's faces: those centres are in.
  options.min_corner = Eigen::Vector3d(-0.1, -0.1, -0.1);
  options.max_corner = Eigen::Vector3d(2.1, 2.1, 1.3);
  m = evaluate();
  EXPECT_EQ(m.observable_voxels, 1012u);
  EXPECT_EQ(m.surface_voxels, 476u);
}

TEST_F(GroundTruthMetricsTest, WrongClassesLowerPrecision) {
  // Everything observable is mapped, but the floor with y < 1 is labelled as the box and
  // one free voxel in the middle of the room is mapped as an occupied box voxel.
  const Eigen::Vector3d phantom(1.9, 1.9, 1.1);
  ASSERT_EQ(room.classAt(phantom), 0);
  const auto relabelled = [](const GridVoxel& v) { return v.surface && v.world_class == kFloor && v.centre.y() < 1.0; };
  observe([&](const GridVoxel& v) {
    if (!v.observable) return -1;
    if (relabelled(v) || (v.centre - phantom).norm() < 1e-6) return static_cast<int>(kBox);
    return truth(v);
  });
  ASSERT_EQ(countIf(relabelled), 42u);
  const MapMetrics m = evaluate();
  EXPECT_DOUBLE_EQ(m.volume_coverage, 1.0);
  const ClassScores* floor = m.scoresOf(kFloor);
  const ClassScores* box = m.scoresOf(kBox);
  ASSERT_TRUE(floor && box);
  EXPECT_EQ(floor->predicted, 42u);
  EXPECT_DOUBLE_EQ(floor->precision(), 1.0);
  EXPECT_DOUBLE_EQ(floor->recall(), 0.5);
  EXPECT_EQ(box->true_positives, 52u);
  EXPECT_EQ(box->predicted, 52u + 42u + 1u);
  EXPECT_DOUBLE_EQ(box->precision(), 52.0 / 95.0);
  EXPECT_DOUBLE_EQ(box->recall(), 1.0);
  EXPECT_DOUBLE_EQ(m.scoresOf(kCeiling)->precision(), 1.0);
}

TEST_F(GroundTruthMetricsTest, ClassToleranceOfOneVoxel) {
  // The floor is mapped one voxel too high (in the free voxels above its surface), the
  // box correctly, and one free voxel in the middle of the room as an occupied box voxel.
  const Eigen::Vector3d phantom(0.1, 1.9, 1.1);
  ASSERT_EQ(room.classAt(phantom), 0);
  const auto floor_surface = [](const GridVoxel& v) { return v.surface && v.world_class == kFloor; };
  std::vector<VoxelObservation> raised;
  for (const GridVoxel& v : grid)
    if (floor_surface(v) && room.classAt(v.centre + Eigen::Vector3d(0, 0, kRes)) == 0)
      raised.push_back({mortonCode(map.coordToKey(v.centre.x(), v.centre.y(), v.centre.z() + kRes)), kFloor, false, {}});
  map.integrateObservations(raised);
  observe([&](const GridVoxel& v) {
    if (v.surface && v.world_class == kBox) return static_cast<int>(kBox);
    return (v.centre - phantom).norm() < 1e-6 ? static_cast<int>(kBox) : -1;
  });
  const std::size_t box_surface = countIf([](const GridVoxel& v) { return v.surface && v.world_class == kBox; });
  const MapMetrics strict = evaluate();
  EXPECT_EQ(strict.scoresOf(kFloor)->true_positives, 0u);
  EXPECT_EQ(strict.scoresOf(kFloor)->recalled, 0u);
  EXPECT_EQ(strict.scoresOf(kBox)->true_positives, box_surface);
  EXPECT_EQ(strict.scoresOf(kBox)->recalled, box_surface);

  options.class_tolerance = 1;
  const MapMetrics tolerant = evaluate();
  const ClassScores* floor = tolerant.scoresOf(kFloor);
  const ClassScores* box = tolerant.scoresOf(kBox);
  ASSERT_TRUE(floor && box);
  EXPECT_EQ(floor->predicted, raised.size());
  EXPECT_EQ(floor->true_positives, raised.size());  // every raised voxel sits on the floor
  EXPECT_DOUBLE_EQ(floor->precision(), 1.0);
  // Floor voxels under the box are not surface; every other floor voxel has its raised twin.
  EXPECT_EQ(floor->recalled, raised.size());
  EXPECT_EQ(floor->actual, raised.size());
  // The phantom is farther than a voxel from any box: still wrong.
  EXPECT_EQ(box->predicted, box_surface + 1);
  EXPECT_EQ(box->true_positives, box_surface);
  options.class_tolerance = 2;
  EXPECT_THROW(evaluate(), std::invalid_argument);
}

TEST_F(GroundTruthMetricsTest, KnowingTheFloorOfHalfTheRoomGivesHalfGroundCoverage) {
  observe([](const GridVoxel& v) { return v.world_class == kFloor && v.surface && v.centre.x() < 1.0 ? truth(v) : -1; });
  const MapMetrics m = evaluate();
  EXPECT_EQ(m.ground_columns, 84u);
  EXPECT_EQ(m.covered_columns, 42u);
  EXPECT_DOUBLE_EQ(m.ground_coverage, 0.5);
  EXPECT_DOUBLE_EQ(m.volume_coverage, 42.0 / 1012.0);
}

TEST_F(GroundTruthMetricsTest, AnyKnownVoxelOfTheBandCoversItsColumn) {
  // Only the floor's unobservable lower layer (z = -0.3) under half of the room.
  observe([](const GridVoxel& v) {
    const bool under_half = v.centre.x() > 0 && v.centre.x() < 1 && v.centre.y() > 0 && v.centre.y() < 2;
    return std::abs(v.centre.z() + 0.3) < 1e-6 && under_half ? truth(v) : -1;
  });
  const MapMetrics m = evaluate();
  EXPECT_EQ(m.known_voxels, 0u);
  EXPECT_EQ(m.covered_columns, 42u);
  EXPECT_DOUBLE_EQ(m.ground_coverage, 0.5);
}

TEST_F(GroundTruthMetricsTest, GroundCoverageIgnoresWhatLiesAboveTheBand) {
  // The ceiling and the free air just above the floor (z = 0.1, outside the band).
  observe([](const GridVoxel& v) {
    return v.observable && (v.world_class == kCeiling || std::abs(v.centre.z() - 0.1) < 1e-6) ? truth(v) : -1;
  });
  const MapMetrics m = evaluate();
  EXPECT_GT(m.volume_coverage, 0.0);
  EXPECT_EQ(m.ground_coverage, 0.0);
  // A higher band reaches the air above the floor: every floor column is covered then.
  options.ground_max_z = 0.5;
  EXPECT_DOUBLE_EQ(evaluate().ground_coverage, 1.0);
}

TEST_F(GroundTruthMetricsTest, NormalisedEntropyIsTheMapStatistic) {
  observe([](const GridVoxel& v) { return v.observable && v.centre.y() < 1.0 ? truth(v) : -1; });
  const MapMetrics m = evaluate();
  EXPECT_GT(m.normalised_entropy, 0.0);
  EXPECT_DOUBLE_EQ(m.normalised_entropy, computeStatistics(map).normalised_entropy);
}

TEST_F(GroundTruthMetricsTest, RejectsBadOptions) {
  MetricsOptions bad = options;
  bad.min_corner.x() = 3.0;
  EXPECT_THROW(evaluateMap(map, room, bad), std::invalid_argument);
  bad = options;
  bad.ground_max_z = -0.1;
  EXPECT_THROW(evaluateMap(map, room, bad), std::invalid_argument);
  bad = options;
  bad.max_corner.z() = 1e9;  // beyond the octree's key range
  EXPECT_THROW(evaluateMap(map, room, bad), std::invalid_argument);
}

}  // namespace
}  // namespace sim
}  // namespace roam
