#ifndef ROAM_SIM_WORLD_TOP_DOWN_H
#define ROAM_SIM_WORLD_TOP_DOWN_H

#include "roam_sim/voxel_world.h"
#include "semantic_octomap/top_down_class_image.h"

namespace roam {
namespace sim {

/// The ground truth seen from above exactly as renderTopDown(map) sees a map: per
/// column the class of the highest solid voxel whose centre is at most
/// options.max_height (the office's ceiling slab lies above the default 2 m), free
/// where a column holds none. Every column of the world is known; pixels outside the
/// world's box stay unknown. Throws std::invalid_argument for bad options.
TopDownClassImage renderTopDown(const VoxelWorld& world, const TopDownOptions& options);

}  // namespace sim
}  // namespace roam

#endif
