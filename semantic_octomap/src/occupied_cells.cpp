#include "semantic_octomap/occupied_cells.h"

#include <algorithm>
#include <cmath>

namespace roam {

std::vector<std::vector<OccupiedCell>> occupiedCellsByDepth(const SemanticOcTree& tree) {
  std::vector<std::vector<OccupiedCell>> cells(tree.getTreeDepth() + 1);
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
    if (tree.isNodeOccupied(*it)) cells[it.getDepth()].push_back({it.getCoordinate(), it->semantics().mostLikelyClass()});
  return cells;
}

Rgb heightColour(double z, double min_z, double max_z) {
  const double t = max_z > min_z ? std::clamp((z - min_z) / (max_z - min_z), 0.0, 1.0) : 0.5;
  // Hue from 240 deg (blue) down to 0 deg (red), full saturation and value.
  const double h = (1.0 - t) * 4.0;  // sector 0..4 of the six hue sectors
  const int sector = std::min(3, static_cast<int>(h));
  const double f = h - sector;
  const uint8_t up = static_cast<uint8_t>(std::lround(255 * f)), down = static_cast<uint8_t>(std::lround(255 * (1 - f)));
  switch (sector) {
    case 0: return {255, up, 0};    // red -> yellow
    case 1: return {down, 255, 0};  // yellow -> green
    case 2: return {0, 255, up};    // green -> cyan
    default: return {0, down, 255};  // cyan -> blue
  }
}

}  // namespace roam
