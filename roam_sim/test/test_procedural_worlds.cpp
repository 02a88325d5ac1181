// The village and office generators: deterministic, complete, free where robots start.
#include "roam_sim/office_world.h"
#include "roam_sim/sim_classes.h"
#include "roam_sim/village_world.h"

#include <gtest/gtest.h>

#include <random>

namespace roam {
namespace sim {
namespace {

/// Classes of many random points and ranges of many random rays: a fingerprint of a world.
std::vector<double> probe(const VoxelWorld& w) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  const Eigen::Vector3d lo = w.minCorner(), ext = w.maxCorner() - lo;
  std::vector<double> out;
  for (int i = 0; i < 20000; ++i)
    out.push_back(w.classAt(lo + Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(ext)));
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector3d o = lo + Eigen::Vector3d(u(rng), u(rng), 0.5 * u(rng)).cwiseProduct(ext);
    const Eigen::Vector3d d = Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.6).normalized();
    const RayHit h = w.castRay(o, d, 30);
    out.push_back(h.hit() ? h.range : -1);
    out.push_back(h.class_id);
  }
  return out;
}

/// No solid voxel with its centre in [lo, hi].
bool isFree(const VoxelWorld& w, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::Vector3i a = w.voxelIndex(lo), b = w.voxelIndex(hi);
  for (int z = a.z(); z <= b.z(); ++z)
    for (int y = a.y(); y <= b.y(); ++y)
      for (int x = a.x(); x <= b.x(); ++x)
        if (w.classAtIndex(Eigen::Vector3i(x, y, z))) return false;
  return true;
}

TEST(Village, SameSeedSameWorldOtherSeedOtherWorld) {
  const VoxelWorld a = makeVillage(7, 60), b = makeVillage(7, 60), c = makeVillage(8, 60);
  EXPECT_EQ(a.solidVoxelCount(), b.solidVoxelCount());
  EXPECT_EQ(a.classCounts(), b.classCounts());
  EXPECT_EQ(probe(a), probe(b));
  EXPECT_NE(a.classCounts(), c.classCounts());
  EXPECT_NE(probe(a), probe(c));
}

TEST(Village, HasEveryClassAndFreeRoadsAtTheStart) {
  const VoxelWorld w = makeVillage(3, 60);
  EXPECT_TRUE(w.minCorner().isApprox(Eigen::Vector3d(-30, -30, -0.4)));
  const auto counts = w.classCounts();
  for (uint16_t c = village::kAsphalt; c <= village::kBleachers; ++c) EXPECT_GT(counts.count(c), 0u) << "class " << c;
  EXPECT_EQ(counts.size(), 9u);
  // Free above the crossing at the origin and along both asphalt roads below the lamp arms.
  EXPECT_TRUE(isFree(w, Eigen::Vector3d(-2.9, -2.9, 0.01), Eigen::Vector3d(2.9, 2.9, 11.9)));
  EXPECT_TRUE(isFree(w, Eigen::Vector3d(-29.9, -2.9, 0.01), Eigen::Vector3d(29.9, 2.9, 4.5)));
  EXPECT_TRUE(isFree(w, Eigen::Vector3d(-2.9, -29.9, 0.01), Eigen::Vector3d(2.9, 29.9, 4.5)));
  EXPECT_EQ(w.classAt(Eigen::Vector3d(0, 0, -0.01)), village::kAsphalt);
  const RayHit down = w.castRay(Eigen::Vector3d(0.5, 0.2, 1.5), Eigen::Vector3d(0, 0, -1), 10);
  EXPECT_NEAR(down.range, 1.5, 1e-9);
  EXPECT_EQ(down.class_id, village::kAsphalt);
  // Memory stays small: most bricks are empty or uniform.
  EXPECT_LT(w.denseBrickCount(), 60000u);
}

TEST(Village, HillsRiseAboveTheGroundOnlyWhenAskedFor) {
  VillageOptions flat;
  flat.hills = false;
  const VoxelWorld hilly = makeVillage(3, 60), plain = makeVillage(3, 60, flat);
  EXPECT_GT(hilly.classCounts().at(village::kGrass), plain.classCounts().at(village::kGrass));
  // Flat: a grass voxel above the ground slab exists only with hills.
  auto grassAbove = [](const VoxelWorld& w) {
    const Eigen::Vector3i n = w.size();
    const int z = w.voxelIndex(Eigen::Vector3d(0, 0, 0.025)).z();
    for (int y = 0; y < n.y(); ++y)
      for (int x = 0; x < n.x(); ++x)
        if (w.classAtIndex(Eigen::Vector3i(x, y, z)) == village::kGrass) return true;
    return false;
  };
  EXPECT_TRUE(grassAbove(hilly));
  EXPECT_FALSE(grassAbove(plain));
}

TEST(Office, SameSeedSameWorldOtherSeedOtherWorld) {
  const VoxelWorld a = makeOffice(7, 30), b = makeOffice(7, 30), c = makeOffice(8, 30);
  EXPECT_EQ(a.classCounts(), b.classCounts());
  EXPECT_EQ(probe(a), probe(b));
  EXPECT_NE(a.classCounts(), c.classCounts());
  EXPECT_NE(probe(a), probe(c));
}

TEST(Office, HasEveryClassAndFreeCorridorsAtTheStart) {
  for (double size : {12.0, 30.0, 40.0}) {
    const VoxelWorld w = makeOffice(5, size);
    const auto counts = w.classCounts();
    for (uint16_t c = office::kFloor; c <= office::kCabinet; ++c) EXPECT_GT(counts.count(c), 0u) << "class " << c;
    EXPECT_EQ(counts.size(), 7u);
    const double h = size / 2 - 0.25;
    EXPECT_TRUE(isFree(w, Eigen::Vector3d(-h, -1.15, 0.01), Eigen::Vector3d(h, 1.15, 2.79))) << size;
    EXPECT_TRUE(isFree(w, Eigen::Vector3d(-1.15, -h, 0.01), Eigen::Vector3d(1.15, h, 2.79))) << size;
    // Corridor walls, floor and ceiling seen from the origin.
    const Eigen::Vector3d o(0.1, 0.05, 1.0);
    EXPECT_NEAR(w.castRay(o, Eigen::Vector3d(0, 0, -1), 10).range, 1.0, 1e-9);
    EXPECT_EQ(w.castRay(o, Eigen::Vector3d(0, 0, -1), 10).class_id, office::kFloor);
    EXPECT_EQ(w.castRay(o, Eigen::Vector3d(0, 0, 1), 10).class_id, office::kCeiling);
    EXPECT_NEAR(w.castRay(o, Eigen::Vector3d(0, 0, 1), 10).range, 1.8, 1e-9);
  }
  OfficeOptions open;
  open.ceiling = false;
  EXPECT_EQ(makeOffice(5, 12, open).classCounts().count(office::kCeiling), 0u);
}

TEST(Office, RoomsAreEnclosedExceptForTheirDoors) {
  // From inside the corridor, a horizontal ray sideways hits a wall or passes a door into a room.
  const VoxelWorld w = makeOffice(9, 30);
  int walls = 0, doors = 0;
  for (double x = -13; x <= 13; x += 0.25) {
    if (std::abs(x) < 1.5) continue;
    const RayHit h = w.castRay(Eigen::Vector3d(x, 0, 1.0), Eigen::Vector3d(0, 1, 0), 20);
    ASSERT_TRUE(h.hit());
    if (std::abs(h.range - 1.2) < 1e-9 && h.class_id == office::kWall) ++walls;
    if (h.range > 1.4) ++doors;
  }
  EXPECT_GT(walls, 60);
  EXPECT_GT(doors, 4);
}

/// The widest run of door openings along the corridor wall y = 1.3 (rays from the corridor).
double widestDoor(const VoxelWorld& w) {
  double widest = 0.0, run = 0.0;
  for (double x = -5.5; x <= 5.5; x += 0.05) {
    const bool open = std::abs(x) > 1.5 && w.castRay(Eigen::Vector3d(x, 0, 1.0), Eigen::Vector3d(0, 1, 0), 20).range > 1.5;
    run = open ? run + 0.05 : 0.0;
    widest = std::max(widest, run);
  }
  return widest;
}

TEST(Office, DoorWidthIsConfigurable) {
  OfficeOptions wide;
  wide.door_width = 1.6;
  EXPECT_NEAR(widestDoor(makeOffice(3, 12)), 0.9, 0.11);
  EXPECT_NEAR(widestDoor(makeOffice(3, 12, wide)), 1.6, 0.11);
  wide.door_width = 0.2;
  EXPECT_THROW(makeOffice(3, 12, wide), std::invalid_argument);
}

}  // namespace
}  // namespace sim
}  // namespace roam
