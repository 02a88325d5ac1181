#ifndef ROAM_SIM_VILLAGE_WORLD_H
#define ROAM_SIM_VILLAGE_WORLD_H

#include "roam_sim/voxel_world.h"

#include <cstdint>

namespace roam {
namespace sim {

struct VillageOptions {
  double resolution = 0.05;  ///< [m] voxel edge
  bool hills = true;         ///< gentle grass hills (up to 1.5 m, slopes below ~20 degrees) away from the roads
};

/// A procedural outdoor village of size_m x size_m (size_m >= 40), deterministic in
/// (seed, size_m, options), labelled with the classes of config/classes_village.yaml.
/// Throws std::runtime_error when not every kind of object finds room: at 40 m seed 0
/// does (seed 1 does not); 45, 50 and 60 m had room for both.
///
/// Frame: x, y in [-size_m/2, size_m/2], ground surface at z = 0 (a 0.4 m slab of
/// asphalt / dirt road / grass below it), free air up to z = 12 m.
/// Layout: two asphalt roads 6 m wide cross at the origin (|y| <= 3 along x, |x| <= 3
/// along y), dirt roads 3 m wide branch off them; buildings, trees, parked cars, fences
/// and bleachers stand off the roads, street lights line the main road's shoulders.
/// Free space for robots to start: the road surfaces are kept clear from z = 0 to
/// z = 4.5 m (only street-light arms reach over the main road, at 5 m), in particular
/// the crossing |x|, |y| <= 3 around the origin.
VoxelWorld makeVillage(uint32_t seed, double size_m, const VillageOptions& options = VillageOptions());

}  // namespace sim
}  // namespace roam

#endif
