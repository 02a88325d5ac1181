#ifndef ROAM_SIM_WORLD_LOADER_H
#define ROAM_SIM_WORLD_LOADER_H

// One way to name and build a simulated world, so that every robot and the ground-truth
// metrics of a run build the same one from the same parameters.

#include <cstdint>
#include <string>

#include "roam_sim/voxel_world.h"

namespace roam {
namespace sim {

/// Which world to build.
struct WorldSpec {
  /// "office", "village" or the path of an OctoMap file ending in .bt or .ot.
  std::string world = "office";
  /// Seed and edge [m] of a procedural world; size 0: 30 m (office), 100 m (village).
  uint32_t seed = 0;
  double size = 0.0;
  /// [m] voxel edge; 0: 0.05 for a procedural world, the file's own for an OctoMap file.
  double resolution = 0.0;
  /// [m] door openings of the office (OfficeOptions::door_width).
  double door_width = 0.9;
  /// Height rule file (HeightClassRules) labelling an OctoMap file; empty: the defaults
  /// (floor / wall / ceiling). Ignored by procedural worlds.
  std::string class_rules;
};

struct LoadedWorld {
  VoxelWorld world;
  /// For logs, e.g. "office (seed 0, 30 m): 0.050 m voxels, 2786304 solid", or the
  /// file's path (and rule file) with the same voxel size and count.
  std::string description;
};

/// Builds the world of `spec` (makeOffice, makeVillage or loadOctomapWorld). Throws
/// std::invalid_argument when the spec is malformed (unknown world name, negative size
/// or resolution, a procedural world too small for its generator) and
/// std::runtime_error when a file cannot be read or labelled.
LoadedWorld loadWorld(const WorldSpec& spec);

}  // namespace sim
}  // namespace roam

#endif
