#ifndef ROAM_EXPERIMENTS_WORLD_CLEARANCE_H
#define ROAM_EXPERIMENTS_WORLD_CLEARANCE_H

// Ground truth of where a ground robot may stand: the distance from a point of the
// floor to the nearest solid of the world within the robot's height (Table 5.1's
// clearance), and random free start poses.

#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "roam_sim/voxel_world.h"
#include "ssmi_planner/planar_pose.h"

namespace roam {
namespace experiments {

struct ClearanceOptions {
  double resolution = 0.05;  ///< [m] of the distance grid
  /// [m] the z band whose solids are obstacles: above the floor, up to the robot's height.
  double min_z = 0.05;
  double max_z = 1.2;
};

class WorldClearance {
 public:
  /// Samples the world's columns on a grid over its box; throws std::invalid_argument
  /// for a non-positive resolution or an empty band.
  WorldClearance(const sim::VoxelWorld& world, const ClearanceOptions& options);

  /// [m] distance from p to the nearest obstacle column (0 inside one or outside the box).
  double at(const Eigen::Vector2d& p) const;

  /// `count` poses on points at least `min_clearance` from every obstacle, with random
  /// headings, drawn with `seed` (the same seed, the same poses). Throws
  /// std::runtime_error when no such point exists.
  std::vector<PlanarPose> randomFreePoses(int count, double min_clearance, uint64_t seed) const;

 private:
  Eigen::Vector2d origin_;
  double resolution_;
  int width_ = 0, height_ = 0;
  std::vector<float> distance_;  ///< row-major, rows along y
};

}  // namespace experiments
}  // namespace roam

#endif
