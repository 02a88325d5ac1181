#ifndef SEMANTIC_OCTOMAP_OCCUPIED_CELLS_H
#define SEMANTIC_OCTOMAP_OCCUPIED_CELLS_H

#include <octomap/octomap_types.h>

#include <vector>

#include "semantic_octomap/semantic_octree.h"

namespace roam {

struct OccupiedCell {
  octomap::point3d centre;
  uint16_t class_id;  ///< most likely class
};

/// The occupied leaves grouped by octree depth (index 0..16): what rviz shows as one
/// CUBE_LIST marker per depth, each with that depth's cube size.
std::vector<std::vector<OccupiedCell>> occupiedCellsByDepth(const SemanticOcTree& tree);

/// A colour for a height in [min_z, max_z] along the hue circle (blue low, red high).
Rgb heightColour(double z, double min_z, double max_z);

}  // namespace roam

#endif
