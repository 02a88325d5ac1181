// VoxelWorld ray casting against analytic distances and against brute force.
#include "roam_sim/voxel_world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>
#include <vector>

namespace roam {
namespace sim {
namespace {

// A closed box room: interior (-4.8, 4.8) x (-3.8, 3.8) x (0, 2.8), every wall 0.2 m
// thick with its own class (floor slab 0.4 m, ceiling slab 0.4 m).
constexpr double kIn[3][2] = {{-4.8, 4.8}, {-3.8, 3.8}, {0.0, 2.8}};
constexpr uint16_t kFloor = 1, kCeiling = 2, kWallMinusX = 3, kWallPlusX = 4, kWallMinusY = 5, kWallPlusY = 6;

VoxelWorld boxRoom() {
  VoxelWorld w(Eigen::Vector3d(-5, -4, -0.4), Eigen::Vector3d(5, 4, 3.2), 0.05);
  w.fillBox(Eigen::Vector3d(-5, -4, -0.4), Eigen::Vector3d(5, 4, 0), kFloor);
  w.fillBox(Eigen::Vector3d(-5, -4, 2.8), Eigen::Vector3d(5, 4, 3.2), kCeiling);
  w.fillBox(Eigen::Vector3d(-5, -4, 0), Eigen::Vector3d(-4.8, 4, 2.8), kWallMinusX);
  w.fillBox(Eigen::Vector3d(4.8, -4, 0), Eigen::Vector3d(5, 4, 2.8), kWallPlusX);
  w.fillBox(Eigen::Vector3d(-4.8, -4, 0), Eigen::Vector3d(4.8, -3.8, 2.8), kWallMinusY);
  w.fillBox(Eigen::Vector3d(-4.8, 3.8, 0), Eigen::Vector3d(4.8, 4, 2.8), kWallPlusY);
  return w;
}

/// Distance from an interior point to the room's surface along d, the axis hit and its class.
double analytic(const Eigen::Vector3d& o, const Eigen::Vector3d& d, int* axis) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0) continue;
    const double t = ((d[i] > 0 ? kIn[i][1] : kIn[i][0]) - o[i]) / d[i];
    if (t < best) {
      best = t;
      *axis = i;
    }
  }
  return best;
}

uint16_t classOfFace(int axis, double sign) {
  if (axis == 0) return sign > 0 ? kWallPlusX : kWallMinusX;
  if (axis == 1) return sign > 0 ? kWallPlusY : kWallMinusY;
  return sign > 0 ? kCeiling : kFloor;
}

TEST(VoxelWorld, BoundsRoundOutToBricksAndCountVoxels) {
  const VoxelWorld w = boxRoom();
  EXPECT_EQ(w.size(), Eigen::Vector3i(200, 160, 72));
  EXPECT_TRUE(w.maxCorner().isApprox(Eigen::Vector3d(5, 4, 3.2)));
  const std::size_t slabs = 2 * 200 * 160 * 8;
  const std::size_t walls = 2 * (4 * 160 * 56) + 2 * (192 * 4 * 56);
  EXPECT_EQ(w.solidVoxelCount(), slabs + walls);
  const auto counts = w.classCounts();
  EXPECT_EQ(counts.at(kFloor), slabs / 2);
  EXPECT_EQ(counts.at(kWallPlusY), 192u * 4 * 56);
  VoxelWorld odd(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1.01, 0.1, 0.1), 0.05);
  EXPECT_EQ(odd.size(), Eigen::Vector3i(24, 8, 8));
}

TEST(VoxelWorld, SetVoxelClassAtAndUniformBricks) {
  VoxelWorld w(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1.6, 1.6, 1.6), 0.1);
  w.fillBox(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1.6, 1.6, 0.8), 7);  // 4 whole bricks
  EXPECT_EQ(w.solidVoxelCount(), 16u * 16 * 8);
  EXPECT_EQ(w.denseBrickCount(), 0u);
  EXPECT_EQ(w.classAt(Eigen::Vector3d(0.05, 1.55, 0.75)), 7);
  EXPECT_EQ(w.classAt(Eigen::Vector3d(0.05, 1.55, 0.85)), 0);
  EXPECT_EQ(w.classAt(Eigen::Vector3d(-0.01, 0.5, 0.5)), 0);  // outside the bounds
  w.setVoxel(Eigen::Vector3d(0.33, 0.33, 0.33), 9);
  EXPECT_EQ(w.classAt(Eigen::Vector3d(0.31, 0.39, 0.31)), 9);
  EXPECT_EQ(w.classAt(Eigen::Vector3d(0.41, 0.39, 0.31)), 7);
  EXPECT_EQ(w.denseBrickCount(), 1u);
  EXPECT_EQ(w.solidVoxelCount(), 16u * 16 * 8);
  w.setVoxel(Eigen::Vector3d(0.33, 0.33, 0.33), 0);
  EXPECT_EQ(w.solidVoxelCount(), 16u * 16 * 8 - 1);
  w.setVoxel(Eigen::Vector3d(0.33, 0.33, 0.33), 7);
  w.compact();
  EXPECT_EQ(w.denseBrickCount(), 0u);
  w.setVoxel(Eigen::Vector3d(1.55, 1.55, 1.55), 3);
  w.setVoxel(Eigen::Vector3d(1.55, 1.55, 1.55), 0);
  EXPECT_EQ(w.denseBrickCount(), 0u);  // emptied bricks are released
  EXPECT_EQ(w.solidVoxelCount(), 16u * 16 * 8);
  w.setVoxel(Eigen::Vector3d(5, 5, 5), 3);  // outside: ignored
  EXPECT_EQ(w.solidVoxelCount(), 16u * 16 * 8);
  // fillBox takes the voxels whose centres are inside, across brick boundaries.
  w.fillBox(Eigen::Vector3d(0.7, 0.7, 0.9), Eigen::Vector3d(0.9, 1.0, 1.0), 2);
  EXPECT_EQ(w.solidVoxelCount(), 16u * 16 * 8 + 2 * 3 * 1);
}

TEST(VoxelWorld, AxisAlignedRaysFromInsideHitEachWall) {
  const VoxelWorld w = boxRoom();
  const Eigen::Vector3d o(0.3, -0.7, 1.1);
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {-1.0, 1.0}) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      d[axis] = sign;
      const RayHit hit = w.castRay(o, d, 20);
      const double expected = (sign > 0 ? kIn[axis][1] : kIn[axis][0]) - o[axis];
      EXPECT_NEAR(hit.range, std::abs(expected), 1e-9) << axis << " " << sign;
      EXPECT_EQ(hit.class_id, classOfFace(axis, sign));
      EXPECT_TRUE(hit.normal.isApprox(-d));
    }
}

TEST(VoxelWorld, RandomObliqueRaysFromInsideMatchAnalyticDistance) {
  const VoxelWorld w = boxRoom();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d o(4.7 * u(rng), 3.7 * u(rng), 1.4 + 1.3 * u(rng));
    const Eigen::Vector3d d = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    int axis = -1;
    const double expected = analytic(o, d, &axis);
    const RayHit hit = w.castRay(o, d, 20);
    ASSERT_NEAR(hit.range, expected, 1e-9) << o.transpose() << " / " << d.transpose();
    ASSERT_EQ(hit.class_id, classOfFace(axis, d[axis]));
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[axis] = d[axis] > 0 ? -1 : 1;
    ASSERT_TRUE(hit.normal.isApprox(n));
  }
}

TEST(VoxelWorld, RaysIntoCornersAndAlongEdges) {
  const VoxelWorld w = boxRoom();
  const Eigen::Vector3d o(0.3, -0.7, 1.1);
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0})
      for (double sz : {-1.0, 1.0}) {
        const Eigen::Vector3d corner(sx > 0 ? kIn[0][1] : kIn[0][0], sy > 0 ? kIn[1][1] : kIn[1][0],
                                     sz > 0 ? kIn[2][1] : kIn[2][0]);
        const Eigen::Vector3d d = (corner - o).normalized();
        const RayHit hit = w.castRay(o, d, 20);
        EXPECT_NEAR(hit.range, (corner - o).norm(), 1e-9);
        EXPECT_TRUE(hit.hit());
      }
  // Along the floor-wall edge, just above the floor: the wall is hit, not the floor.
  const RayHit along = w.castRay(Eigen::Vector3d(0, 0, 0.01), Eigen::Vector3d(1, 0, 0), 20);
  EXPECT_NEAR(along.range, 4.8, 1e-9);
  EXPECT_EQ(along.class_id, kWallPlusX);
}

TEST(VoxelWorld, RaysFromOutsideEnterThroughTheBounds) {
  const VoxelWorld w = boxRoom();
  RayHit hit = w.castRay(Eigen::Vector3d(-10, 0.3, 1.0), Eigen::Vector3d(1, 0, 0), 20);
  EXPECT_NEAR(hit.range, 5.0, 1e-9);
  EXPECT_EQ(hit.class_id, kWallMinusX);
  EXPECT_TRUE(hit.normal.isApprox(Eigen::Vector3d(-1, 0, 0)));
  // Looking down at 45 degrees onto the ceiling's top face.
  const Eigen::Vector3d d = Eigen::Vector3d(1, 0, -1).normalized();
  hit = w.castRay(Eigen::Vector3d(-2, 1, 10), d, 20);
  EXPECT_NEAR(hit.range, (10 - 3.2) * std::sqrt(2.0), 1e-9);
  EXPECT_EQ(hit.class_id, kCeiling);
  EXPECT_TRUE(hit.normal.isApprox(Eigen::Vector3d(0, 0, 1)));
  // Passing beside the world, and pointing away from it.
  hit = w.castRay(Eigen::Vector3d(-10, 0, 10), Eigen::Vector3d(1, 0, 0), 100);
  EXPECT_FALSE(hit.hit());
  EXPECT_TRUE(std::isinf(hit.range));
  EXPECT_FALSE(w.castRay(Eigen::Vector3d(-10, 0, 1), Eigen::Vector3d(-1, 0, 0), 100).hit());
  // Parallel to a face, outside the slab.
  EXPECT_FALSE(w.castRay(Eigen::Vector3d(-10, 4.0, 1), Eigen::Vector3d(1, 0, 0), 100).hit());
}

TEST(VoxelWorld, MaxRangeIsRespected) {
  const VoxelWorld w = boxRoom();
  const Eigen::Vector3d o(0, 0, 1), d(1, 0, 0);
  EXPECT_FALSE(w.castRay(o, d, 4.79).hit());
  EXPECT_NEAR(w.castRay(o, d, 4.81).range, 4.8, 1e-9);
  EXPECT_FALSE(w.castRay(Eigen::Vector3d(-10, 0.3, 1.0), d, 4.99).hit());
  EXPECT_FALSE(w.castRay(o, d, 0).hit());
}

TEST(VoxelWorld, RayStartingInsideASolidHitsAtZero) {
  const VoxelWorld w = boxRoom();
  const Eigen::Vector3d d(0, 0, 1);
  const RayHit hit = w.castRay(Eigen::Vector3d(0, 0, -0.2), d, 5);
  EXPECT_EQ(hit.range, 0.0);
  EXPECT_EQ(hit.class_id, kFloor);
  EXPECT_TRUE(hit.normal.isApprox(-d));
}

TEST(VoxelWorld, SingleVoxelFoundAcrossManyBricks) {
  VoxelWorld w(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(6.4, 6.4, 6.4), 0.05);  // 16^3 bricks
  w.setVoxel(Eigen::Vector3d(5.01, 4.02, 3.03), 5);                                // voxel (100, 80, 60)
  const Eigen::Vector3d target(5.025, 4.025, 3.025);
  const Eigen::Vector3d o(0.13, 0.21, 0.37);
  const Eigen::Vector3d d = (target - o).normalized();
  const RayHit hit = w.castRay(o, d, 20);
  ASSERT_TRUE(hit.hit());
  EXPECT_EQ(hit.class_id, 5);
  // It enters through the face whose plane is crossed last.
  const Eigen::Vector3d lo(5.0, 4.0, 3.0);
  const double expected = ((lo - o).array() / d.array()).maxCoeff();
  EXPECT_NEAR(hit.range, expected, 1e-9);
  EXPECT_FALSE(w.castRay(o, (target + Eigen::Vector3d(0, 0.1, -0.1) - o).normalized(), 20).hit());
}

/// Exact first hit by testing the ray against every solid voxel's box.
RayHit bruteForce(const VoxelWorld& w, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_range) {
  RayHit best;
  const Eigen::Vector3i n = w.size();
  for (int z = 0; z < n.z(); ++z)
    for (int y = 0; y < n.y(); ++y)
      for (int x = 0; x < n.x(); ++x) {
        const uint16_t c = w.classAtIndex(Eigen::Vector3i(x, y, z));
        if (!c) continue;
        const Eigen::Vector3d lo = w.minCorner() + w.resolution() * Eigen::Vector3d(x, y, z);
        const Eigen::Vector3d hi = lo + Eigen::Vector3d::Constant(w.resolution());
        double t0 = 0, t1 = max_range;
        for (int i = 0; i < 3 && t0 <= t1; ++i) {
          if (d[i] == 0) {
            if (o[i] < lo[i] || o[i] >= hi[i]) t0 = t1 + 1;
            continue;
          }
          double a = (lo[i] - o[i]) / d[i], b = (hi[i] - o[i]) / d[i];
          if (a > b) std::swap(a, b);
          t0 = std::max(t0, a);
          t1 = std::min(t1, b);
        }
        if (t0 <= t1 && t0 < best.range) {
          best.range = t0;
          best.class_id = c;
        }
      }
  return best;
}

VoxelWorld randomWorld(uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const Eigen::Vector3d lo(-1.33, -2.07, 0.21);
  VoxelWorld w(lo, lo + Eigen::Vector3d(3.2, 2.4, 2.4), 0.1);
  for (int i = 0; i < 12; ++i) {  // boxes, some large enough to make uniform bricks
    const Eigen::Vector3d a = lo + Eigen::Vector3d(3.2 * u(rng), 2.4 * u(rng), 2.4 * u(rng));
    const Eigen::Vector3d s = Eigen::Vector3d(u(rng), u(rng), u(rng)) * (i < 3 ? 1.5 : 0.6);
    w.fillBox(a, a + s, static_cast<uint16_t>(1 + i % 5));
  }
  for (int i = 0; i < 300; ++i)  // scattered voxels
    w.setVoxel(lo + Eigen::Vector3d(3.2 * u(rng), 2.4 * u(rng), 2.4 * u(rng)), static_cast<uint16_t>(1 + i % 7));
  w.compact();
  return w;
}

TEST(VoxelWorld, MatchesBruteForceOnRandomRays) {
  const VoxelWorld w = randomWorld(11);
  ASSERT_GT(w.solidVoxelCount(), 500u);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Vector3d centre = w.minCorner() + 0.5 * (w.maxCorner() - w.minCorner());
  int hits = 0;
  for (int i = 0; i < 4000; ++i) {
    // Origins inside and around the world; some rays axis-aligned.
    const Eigen::Vector3d o = centre + Eigen::Vector3d(2.5 * u(rng), 2 * u(rng), 2 * u(rng));
    Eigen::Vector3d d(u(rng), u(rng), u(rng));
    if (i % 10 == 0) d[i % 3] = 0;
    d.normalize();
    const double max_range = 1 + 4 * (u(rng) + 1);
    const RayHit fast = w.castRay(o, d, max_range);
    const RayHit slow = bruteForce(w, o, d, max_range);
    ASSERT_EQ(fast.hit(), slow.hit()) << i;
    if (!slow.hit()) continue;
    ++hits;
    ASSERT_NEAR(fast.range, slow.range, 1e-9) << i;
    // The entered voxel (just past the hit point) has the reported class.
    if (fast.range > 0) {
      ASSERT_EQ(fast.class_id, w.classAt(o + (fast.range + 1e-7) * d)) << i;
    }
  }
  EXPECT_GT(hits, 500);
}

TEST(VoxelWorld, AgreesWithATinyStepMarch) {
  const VoxelWorld w = randomWorld(12);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Vector3d centre = w.minCorner() + 0.5 * (w.maxCorner() - w.minCorner());
  const double step = 1e-3;
  int agree = 0;
  const int n = 1000;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d o = centre + Eigen::Vector3d(1.5 * u(rng), 1.1 * u(rng), 1.1 * u(rng));
    const Eigen::Vector3d d = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const RayHit fast = w.castRay(o, d, 5);
    double t = 0;
    uint16_t c = 0;
    for (; t <= 5 && !(c = w.classAt(o + t * d)); t += step) {
    }
    // A sample inside a solid before the cast's hit means the cast skipped a voxel.
    if (c) {
      ASSERT_GE(t, fast.range - 1e-9) << i;
    }
    // Otherwise they agree unless the march stepped over a grazed voxel corner.
    if ((c != 0) == fast.hit() && (!c || (c == fast.class_id && t - fast.range <= step + 1e-9))) ++agree;
  }
  EXPECT_GE(agree, n * 99 / 100);
}

TEST(VoxelWorld, ConcurrentReadsGiveTheSameAnswers) {
  const VoxelWorld w = randomWorld(13);
  std::vector<Eigen::Vector3d> dirs;
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 2000; ++i) dirs.push_back(Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized());
  const Eigen::Vector3d o = w.minCorner() + 0.5 * (w.maxCorner() - w.minCorner());
  std::vector<double> serial;
  for (const auto& d : dirs) serial.push_back(w.castRay(o, d, 5).range);
  std::vector<std::vector<double>> results(4);
  std::vector<std::thread> threads;
  for (auto& r : results)
    threads.emplace_back([&] {
      for (const auto& d : dirs) r.push_back(w.castRay(o, d, 5).range);
    });
  for (auto& t : threads) t.join();
  for (const auto& r : results) EXPECT_EQ(r, serial);
}

}  // namespace
}  // namespace sim
}  // namespace roam
