#ifndef SSMI_PLANNER_TEST_CORRIDOR_MAP_H
#define SSMI_PLANNER_TEST_CORRIDOR_MAP_H

#include <cmath>
#include <cstdlib>
#include <vector>

#include "semantic_octomap/grid_projection.h"
#include "semantic_octomap/morton.h"
#include "semantic_octomap/semantic_octree.h"

namespace roam {
namespace test {

/// A corridor along x, explored free; beyond its west end one unknown cell and then a
/// known wall, beyond its east end open unknown space. Both ends are frontiers at
/// equal distance from the robot in the middle, but only the east one leads anywhere.
/// Observed often, with clamps that allow near certainty, so that what is known
/// carries (almost) no information.
struct Corridor {
  SemanticOcTree tree;
  OccupancyGrid2D projected;
  Corridor() : tree(options()) {
    std::vector<VoxelObservation> obs;
    for (int i = -20; i < 20; ++i)
      for (int j = -3; j <= 3; ++j)
        for (int k = 0; k < 5; ++k) {
          const double x = 0.1 + 0.2 * i, y = 0.1 + 0.2 * j, z = 0.1 + 0.2 * k;
          const bool wall = std::abs(j) == 3;
          obs.push_back({mortonCode(tree.coordToKey(x, y, z)), wall ? uint16_t(2) : kFreeClassId, false, {}});
        }
    for (int j = -3; j <= 3; ++j)
      for (int k = 0; k < 5; ++k)
        obs.push_back({mortonCode(tree.coordToKey(-4.3, 0.1 + 0.2 * j, 0.1 + 0.2 * k)), uint16_t(2), false, {}});
    for (int round = 0; round < 12; ++round) {
      std::vector<VoxelObservation> again = obs;
      tree.integrateObservations(again);
    }
    GridProjectionOptions projection;
    projection.min_z = 0.0;
    projection.max_z = 1.0;
    projected = projectToGrid(tree, projection);
  }
  static SemanticOcTreeOptions options() {
    SemanticOcTreeOptions o;
    o.resolution = 0.2;
    o.palette = ClassPalette({{1, "floor", {}}, {2, "wall", {}}});
    o.sensor_model.clamp_min = logit(0.001);
    o.sensor_model.clamp_max = logit(0.999);
    return o;
  }
};

}  // namespace test
}  // namespace roam

#endif
