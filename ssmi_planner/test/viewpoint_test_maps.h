#ifndef SSMI_PLANNER_TEST_VIEWPOINT_TEST_MAPS_H
#define SSMI_PLANNER_TEST_VIEWPOINT_TEST_MAPS_H

// Small semantic maps for the viewpoint optimiser's tests, written voxel by voxel:
// boxes of observed free space, floor and obstacles at 0.2 m, and a random one.

#include <Eigen/Geometry>

#include <random>
#include <vector>

#include "semantic_octomap/grid_projection.h"
#include "semantic_octomap/morton.h"
#include "semantic_octomap/semantic_octree.h"

namespace roam {
namespace test_maps {

enum Class : uint16_t { kFloor = 1, kWall = 2, kObject = 3 };

inline SemanticOcTreeOptions treeOptions() {
  SemanticOcTreeOptions o;
  o.resolution = 0.2;
  o.palette = ClassPalette({{kFloor, "floor", {}}, {kWall, "wall", {}}, {kObject, "object", {}}});
  return o;
}

struct TestMap {
  SemanticOcTree tree{treeOptions()};
  GridProjectionOptions band;
  OccupancyGrid2D grid;

  TestMap() {
    band.min_z = -0.5;
    band.max_z = 2.0;
    band.traversable_classes = {kFloor};
  }

  /// `rounds` observations of class `id` (kFreeClassId: free) for every voxel whose
  /// centre lies in the box.
  void observe(const Eigen::AlignedBox3d& box, uint16_t id, int rounds) {
    std::vector<VoxelObservation> batch;
    const double r = tree.getResolution();
    for (double x = box.min().x() + r / 2; x < box.max().x(); x += r)
      for (double y = box.min().y() + r / 2; y < box.max().y(); y += r)
        for (double z = box.min().z() + r / 2; z < box.max().z(); z += r)
          batch.push_back({mortonCode(tree.coordToKey(x, y, z)), id, false, {}});
    for (int i = 0; i < rounds; ++i) {
      std::vector<VoxelObservation> again = batch;
      tree.integrateObservations(again);
    }
  }

  /// Explored ground [x0, x1] x [y0, y1]: floor below z = 0, free air up to 1.6 m.
  void explore(double x0, double y0, double x1, double y1, int rounds) {
    observe(Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, -0.2), Eigen::Vector3d(x1, y1, 0.0)), kFloor, rounds);
    observe(Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, 0.0), Eigen::Vector3d(x1, y1, 1.6)), kFreeClassId, rounds);
  }

  void project() { grid = projectToGrid(tree, band); }
};

/// Explored ground 12 m x 8 m (unknown beyond) with random boxes of walls and objects
/// and re-observed free patches (each seen a random number of times), so that the
/// viewpoint information varies everywhere.
inline void randomMap(TestMap& map, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto snap = [](double v) { return 0.2 * std::round(v / 0.2); };
  map.explore(-6.0, -4.0, 6.0, 4.0, 2);
  for (int i = 0; i < 6; ++i) {
    const double x = snap(-5.0 + 10.0 * u(rng)), y = snap(-3.5 + 7.0 * u(rng));
    const double w = snap(0.4 + 1.2 * u(rng)), h = snap(0.4 + 1.2 * u(rng));
    map.observe(Eigen::AlignedBox3d(Eigen::Vector3d(x, y, 0.0), Eigen::Vector3d(x + w, y + h, 1.6)),
                i % 2 ? kWall : kObject, 1 + static_cast<int>(3 * u(rng)));
  }
  // Re-observed free patches with other log-odds.
  for (int i = 0; i < 4; ++i) {
    const double x = snap(-5.0 + 10.0 * u(rng)), y = snap(-3.5 + 7.0 * u(rng));
    map.observe(Eigen::AlignedBox3d(Eigen::Vector3d(x, y, 0.0), Eigen::Vector3d(x + 1.0, y + 1.0, 1.6)), kFreeClassId,
                1 + static_cast<int>(4 * u(rng)));
  }
  map.project();
}

}  // namespace test_maps
}  // namespace roam

#endif
