#ifndef ROAM_SIM_OCTOMAP_WORLD_H
#define ROAM_SIM_OCTOMAP_WORLD_H

#include "roam_sim/height_class_rules.h"
#include "roam_sim/voxel_world.h"

#include <string>

namespace roam {
namespace sim {

/// Loads an OctoMap file as a labelled world: `.bt` (binary OcTree) or `.ot` (OcTree,
/// ColorOcTree or OcTreeStamped). Every occupied leaf becomes solid: at the file's
/// resolution (resolution <= 0, the default) each leaf maps to exactly its voxels; at
/// another resolution a voxel is solid if its centre lies in an occupied leaf, and the
/// voxel containing each leaf's centre is solid too, so no leaf vanishes when coarsening.
/// Solid voxels get the class `rules` assigns to their centre's height, with bottom /
/// top the lowest / highest face of the occupied leaves. The world's box is the occupied
/// leaves' bounding box (rounded out to whole bricks). Throws std::runtime_error when the
/// file cannot be read, holds another tree type, or has no occupied leaf.
VoxelWorld loadOctomapWorld(const std::string& path, const HeightClassRules& rules = HeightClassRules::defaults(),
                            double resolution = 0.0);

}  // namespace sim
}  // namespace roam

#endif
