#ifndef ROAM_EXPERIMENTS_EXPERIMENT_OPTIONS_H
#define ROAM_EXPERIMENTS_EXPERIMENT_OPTIONS_H

// The exploration loop's options for the dissertation's experiments: the nodelets'
// defaults (config/*.yaml) with scripts/explore's Jackal-sized base, and one of two
// sensors with the box the map is scored in.

#include <cstdint>
#include <vector>

#include "roam_experiments/exploration_loop.h"
#include "roam_sim/voxel_world.h"
#include "semantic_octomap/class_palette.h"

namespace roam {
namespace experiments {

struct ExperimentSetup {
  /// kPlanarFan: a level 90° 10 m fan of 64 beams at 0.5 m (Sec. 4.5.1, 5.5.1), the map
  /// scored in the fan's voxel layer (z centre 0.5 m); kCamera: the simulated RGB-D camera
  /// (87°, roam/SimRobot's mount: 0.2 m ahead, 0.5 m up, pitched 0.1 rad down), the map
  /// scored in the whole world as roam/GroundTruthMetrics does.
  enum class Sensor { kPlanarFan, kCamera };
  Sensor sensor = Sensor::kPlanarFan;
  /// A one-class map (ClassPalette()) and every hit labelled 1 (Sec. 4.5.1).
  bool binary = false;
  int camera_width = 80, camera_height = 60;
  /// Driveable classes of the world (config/classes_*.yaml traversable_classes); only
  /// the camera sees the ground, and a binary map has no classes to tell it by.
  std::vector<uint16_t> traversable_classes;
  double budget = 40.0;       ///< [m]
  double record_every = 0.5;  ///< [m]
};

/// Throws std::invalid_argument as the camera model does for a bad size.
ExplorationLoopOptions experimentOptions(const ExperimentSetup& setup, const ClassPalette& palette,
                                         const sim::VoxelWorld& world);

}  // namespace experiments
}  // namespace roam

#endif
