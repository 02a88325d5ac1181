#ifndef ROAM_SIM_OFFICE_WORLD_H
#define ROAM_SIM_OFFICE_WORLD_H

#include "roam_sim/voxel_world.h"

#include <cstdint>

namespace roam {
namespace sim {

struct OfficeOptions {
  double resolution = 0.05;  ///< [m] voxel edge
  bool ceiling = true;       ///< a ceiling slab over everything (off: look in from above)
  /// [m] opening of every room's door (0.5..2.0). A standard 0.9 m door is too narrow
  /// for a robot planned as a 0.5 m disc (Husky class); 1.6 m lets it in.
  double door_width = 0.9;
};

/// A procedural office floor of size_m x size_m (size_m >= 12), deterministic in
/// (seed, size_m, options), labelled with the classes of config/classes_office.yaml.
///
/// Frame: x, y in [-size_m/2, size_m/2], floor surface at z = 0 (a 0.4 m floor slab below
/// it), walls 0.2 m thick and 2.8 m high, the ceiling slab from 2.8 m to 3.2 m.
/// Layout: corridors 2.4 m wide run along x at y = 0 (and every 14.4 m further out on
/// large floors) and along y at x = 0; the blocks between them hold rows of rooms, each
/// with an open door (options.door_width, a 0.9 m leaf swung into the room) onto its corridor and a table
/// with chairs and cabinets inside.
/// Free space for robots to start: the corridors, |y| <= 1.2 and |x| <= 1.2, are clear
/// from z = 0 to 2.8 m, in particular around the origin.
VoxelWorld makeOffice(uint32_t seed, double size_m, const OfficeOptions& options = OfficeOptions());

}  // namespace sim
}  // namespace roam

#endif
