#ifndef SSMI_PLANNER_TEST_TEST_GRIDS_H
#define SSMI_PLANNER_TEST_TEST_GRIDS_H

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <random>

#include "semantic_octomap/grid_projection.h"

namespace roam {
namespace test {

/// A grid of `w` x `h` cells (0.2 m) filled with `fill`, origin (0, 0).
inline OccupancyGrid2D grid(int w, int h, int8_t fill) {
  OccupancyGrid2D g;
  g.resolution = 0.2;
  g.width = w;
  g.height = h;
  g.cells.assign(static_cast<std::size_t>(w) * h, fill);
  return g;
}

/// Sets the cells [x0, x1) x [y0, y1) to `v`.
inline void setRect(OccupancyGrid2D& g, int x0, int y0, int x1, int y1, int8_t v) {
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) g.cells[static_cast<std::size_t>(y) * g.width + x] = v;
}

/// A free 40 x 40 grid (0.2 m cells) with six random blocks of 1-4 x 1-4 cells.
inline OccupancyGrid2D randomBlocks(std::mt19937& rng) {
  std::uniform_int_distribution<int> cell(0, 39);
  OccupancyGrid2D g = grid(40, 40, OccupancyGrid2D::kFree);
  for (int b = 0; b < 6; ++b) {
    const int x = cell(rng), y = cell(rng);
    setRect(g, x, y, std::min(40, x + 1 + cell(rng) % 4), std::min(40, y + 1 + cell(rng) % 4),
            OccupancyGrid2D::kOccupied);
  }
  return g;
}

}  // namespace test
}  // namespace roam

#endif  // SSMI_PLANNER_TEST_TEST_GRIDS_H
