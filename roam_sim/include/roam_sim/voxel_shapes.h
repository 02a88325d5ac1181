#ifndef ROAM_SIM_VOXEL_SHAPES_H
#define ROAM_SIM_VOXEL_SHAPES_H

#include "roam_sim/voxel_world.h"

#include <Eigen/Core>

#include <cstdint>

namespace roam {
namespace sim {

// Round solids for the procedural worlds (boxes are VoxelWorld::fillBox). Like fillBox,
// each sets the voxels whose centres lie inside the solid.

/// Vertical cylinder of the given radius around (centre_xy) from z_lo to z_hi.
void fillCylinderZ(VoxelWorld& world, const Eigen::Vector2d& centre_xy, double radius, double z_lo, double z_hi,
                   uint16_t class_id);
/// Ball of the given radius.
void fillSphere(VoxelWorld& world, const Eigen::Vector3d& centre, double radius, uint16_t class_id);

}  // namespace sim
}  // namespace roam

#endif
