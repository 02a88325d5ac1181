// OctoMap files as worlds (a real building scan), and the height rules labelling them.
#include "roam_sim/octomap_world.h"
#include "roam_sim/sim_classes.h"

#include <octomap/OcTree.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>

namespace roam {
namespace sim {
namespace {

const std::string kBuilding = ROAM_SHARED_DIR "/data/octomap_geb079.bt";

TEST(HeightClassRules, DefaultsAreFloorWallCeiling) {
  const HeightClassRules r = HeightClassRules::defaults();
  EXPECT_EQ(r.classify(-0.3, -0.32, 2.8), office::kFloor);
  EXPECT_EQ(r.classify(-0.03, -0.32, 2.8), office::kFloor);
  EXPECT_EQ(r.classify(-0.01, -0.32, 2.8), office::kWall);
  EXPECT_EQ(r.classify(2.49, -0.32, 2.8), office::kWall);
  EXPECT_EQ(r.classify(2.51, -0.32, 2.8), office::kCeiling);
  EXPECT_EQ(r.classify(2.79, -0.32, 2.8), office::kCeiling);
}

TEST(HeightClassRules, ParsesBandsAbsoluteHeightsAndComments) {
  const HeightClassRules r = HeightClassRules::parse(
      "# grass below 0.1 m, trees from 1.5 m up to 2 m under the top\n"
      "band 3 bottom 0.1\n"
      "\n"
      "band 5 1.5 top-2   # crowns\n"
      "band 4 -10 100\n"
      "default 9\n");
  EXPECT_EQ(r.classify(-1.0, -2, 10), 3);
  EXPECT_EQ(r.classify(0.5, -2, 10), 4);
  EXPECT_EQ(r.classify(1.5, -2, 10), 5);
  EXPECT_EQ(r.classify(8.5, -2, 10), 4);
  EXPECT_EQ(r.classify(200, -2, 10), 9);
  EXPECT_THROW(HeightClassRules::parse("band 1 bottom\ndefault 2\n"), std::runtime_error);
  EXPECT_THROW(HeightClassRules::parse("band 1 middle 2\ndefault 2\n"), std::runtime_error);
  EXPECT_THROW(HeightClassRules::parse("band 0 0 1\ndefault 2\n"), std::runtime_error);
  EXPECT_THROW(HeightClassRules::parse("band 1 top*2 3\ndefault 2\n"), std::runtime_error);
  EXPECT_THROW(HeightClassRules::parse("band 1 0 1\n"), std::runtime_error);
  EXPECT_THROW(HeightClassRules::fromFile("/nonexistent/rules.txt"), std::runtime_error);
}

/// Free points inside the building: free, with floor below and ceiling above within 3 m.
std::vector<Eigen::Vector3d> interiorPoints(const VoxelWorld& w, int n) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0, 1);
  const Eigen::Vector3d lo = w.minCorner(), ext = w.maxCorner() - lo;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 100000 && static_cast<int>(points.size()) < n; ++i) {
    const Eigen::Vector3d p = lo + Eigen::Vector3d(u(rng), u(rng), 0).cwiseProduct(ext) + Eigen::Vector3d(0, 0, 1.2 - lo.z());
    if (w.classAt(p) || w.castRay(p, Eigen::Vector3d(0, 0, -1), 3).class_id != office::kFloor ||
        w.castRay(p, Eigen::Vector3d(0, 0, 1), 3).class_id != office::kCeiling)
      continue;
    points.push_back(p);
  }
  return points;
}

TEST(OctomapWorld, BuildingLoadsAndRaysHitItsOccupiedVoxels) {
  const VoxelWorld w = loadOctomapWorld(kBuilding);
  octomap::OcTree tree(0.1);
  ASSERT_TRUE(tree.readBinary(kBuilding));
  EXPECT_DOUBLE_EQ(w.resolution(), 0.08);
  EXPECT_GE(w.solidVoxelCount(), 143729u);  // occupied leaves, some of them pruned larger
  EXPECT_NEAR(w.minCorner().z(), -0.32, 1e-9);
  const auto counts = w.classCounts();
  EXPECT_EQ(counts.size(), 3u);
  for (uint16_t c : {office::kFloor, office::kWall, office::kCeiling}) EXPECT_GT(counts.count(c), 0u);

  const std::vector<Eigen::Vector3d> inside = interiorPoints(w, 50);
  ASSERT_GE(inside.size(), 50u);
  const HeightClassRules rules = HeightClassRules::defaults();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  int hits = 0;
  for (const Eigen::Vector3d& o : inside)
    for (int i = 0; i < 200; ++i) {
      const Eigen::Vector3d d = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
      const RayHit h = w.castRay(o, d, 20);
      if (!h.hit()) continue;
      ++hits;
      const Eigen::Vector3d p = o + (h.range + 1e-6) * d;  // just inside the entered voxel
      const octomap::OcTreeNode* node = tree.search(p.x(), p.y(), p.z());
      ASSERT_TRUE(node && tree.isNodeOccupied(node)) << p.transpose();
      const double z = w.voxelCentre(w.voxelIndex(p)).z();
      ASSERT_EQ(h.class_id, rules.classify(z, -0.32, 2.8)) << z;
      // Everything before the hit is free in the map.
      const Eigen::Vector3d before = o + std::max(0.0, h.range - 0.01) * d;
      const octomap::OcTreeNode* free = tree.search(before.x(), before.y(), before.z());
      ASSERT_TRUE(!free || !tree.isNodeOccupied(free));
    }
  EXPECT_GT(hits, 9000);  // the building is closed: nearly every ray hits
}

TEST(OctomapWorld, ResamplesAndTakesARuleFile) {
  const std::string path = "/tmp/roam_sim_test_rules.txt";
  std::ofstream(path) << "band 7 bottom 1.0\ndefault 4\n";
  const VoxelWorld w = loadOctomapWorld(kBuilding, HeightClassRules::fromFile(path), 0.05);
  std::remove(path.c_str());
  EXPECT_DOUBLE_EQ(w.resolution(), 0.05);
  const auto counts = w.classCounts();
  ASSERT_EQ(counts.size(), 2u);
  // The 0.08 m leaves cover (0.08 / 0.05)^3 = 4.1 voxels each on average.
  EXPECT_GT(counts.at(7) + counts.at(4), 3 * 143729u);
  octomap::OcTree tree(0.1);
  ASSERT_TRUE(tree.readBinary(kBuilding));
  const Eigen::Vector3d o(w.minCorner() + 0.5 * (w.maxCorner() - w.minCorner()));
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const RayHit h = w.castRay(o, d, 30);
    if (!h.hit()) continue;
    // A 0.05 m voxel is solid because its centre lies in an occupied 0.08 m leaf.
    const Eigen::Vector3d c = w.voxelCentre(w.voxelIndex(o + (h.range + 1e-6) * d));
    const octomap::OcTreeNode* node = tree.search(c.x(), c.y(), c.z());
    ASSERT_TRUE(node && tree.isNodeOccupied(node));
    ASSERT_EQ(h.class_id, c.z() < 1.0 ? 7 : 4);
  }
}

TEST(OctomapWorld, UnreadableFilesThrow) {
  EXPECT_THROW(loadOctomapWorld("/nonexistent/map.bt"), std::runtime_error);
  EXPECT_THROW(loadOctomapWorld("/nonexistent/map.ot"), std::runtime_error);
}

}  // namespace
}  // namespace sim
}  // namespace roam
