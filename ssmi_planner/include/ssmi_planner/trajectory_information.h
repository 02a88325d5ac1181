#ifndef SSMI_PLANNER_TRAJECTORY_INFORMATION_H
#define SSMI_PLANNER_TRAJECTORY_INFORMATION_H

#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "semantic_octomap/morton_hash_index.h"
#include "ssmi_planner/semantic_information.h"
#include "ssmi_planner/sensor_pattern.h"

namespace roam {

/// What one ray is worth: semantic (SSMI, Prop. 3) or binary occupancy (FSMI-style)
/// mutual information. Parsed from "ssmi" / "fsmi"; throws std::invalid_argument.
enum class RayObjective { kSsmi, kFsmi };
RayObjective rayObjectiveFromString(const std::string& name);

struct TrajectoryInformationOptions {
  RayObjective objective = RayObjective::kSsmi;
  /// [m] Rays of one sensor pattern necessarily share the voxels next to the sensor;
  /// overlaps closer than this to a ray's origin do not count against (4.5).
  double shared_near_range = 1.0;
};

/// The information of a trajectory (eq. 4.6 / Cor. 1): the sum over a subset of
/// non-overlapping rays (4.5) of the sensor pattern at every pose. Rays are taken in
/// order; one that meets a voxel an earlier ray already counted (beyond the shared
/// near range) is skipped.
class TrajectoryInformation {
 public:
  /// Rays stop once they get farther with a probability below e^-25: the rest of a
  /// ray adds less than 1e-10 of its information (and counts no voxels against 4.5).
  static constexpr double kLogFreeLimit = -25.0;

  TrajectoryInformation(const SemanticOcTree& tree, SensorPattern pattern, TrajectoryInformationOptions options = {});

  /// Information [nats] of observing from every pose (world_T_sensor) in turn.
  double evaluate(const std::vector<Eigen::Isometry3d>& poses);
  size_t raysUsed() const { return rays_used_; }
  size_t raysSkipped() const { return rays_skipped_; }

 private:
  double rayValue(const SrleRay& ray) const;

  const SemanticOcTree& tree_;
  SensorPattern pattern_;
  TrajectoryInformationOptions options_;
  SrleRayCaster caster_;
  MortonHashIndex counted_;
  std::vector<octomap::OcTreeKey> keys_;
  size_t rays_used_ = 0, rays_skipped_ = 0;
};

}  // namespace roam

#endif
