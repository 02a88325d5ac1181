#include "ssmi_planner/trajectory_information.h"

#include <stdexcept>

#include "semantic_octomap/morton.h"

namespace roam {

RayObjective rayObjectiveFromString(const std::string& name) {
  if (name == "ssmi") return RayObjective::kSsmi;
  if (name == "fsmi") return RayObjective::kFsmi;
  throw std::invalid_argument("ray objective must be 'ssmi' or 'fsmi', got '" + name + "'");
}

TrajectoryInformation::TrajectoryInformation(const SemanticOcTree& tree, SensorPattern pattern,
                                             TrajectoryInformationOptions options)
    : tree_(tree), pattern_(std::move(pattern)), options_(options), caster_(tree) {
  caster_.setLogFreeLimit(kLogFreeLimit);
}

double TrajectoryInformation::rayValue(const SrleRay& ray) const {
  return options_.objective == RayObjective::kSsmi ? rayInformation(ray, tree_.model())
                                                   : binaryRayInformation(ray, tree_.options().sensor_model);
}

double TrajectoryInformation::evaluate(const std::vector<Eigen::Isometry3d>& poses) {
  counted_.clear();
  rays_used_ = rays_skipped_ = 0;
  const double near_squared = options_.shared_near_range * options_.shared_near_range;
  double total = 0.0;
  for (const Eigen::Isometry3d& pose : poses) {
    const Eigen::Vector3d p = pose.translation();
    const octomap::point3d origin(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
    for (const Eigen::Vector3d& d : pattern_.worldDirections(pose)) {
      const SrleRay ray = caster_.cast(origin,
                                       octomap::point3d(static_cast<float>(d.x()), static_cast<float>(d.y()),
                                                        static_cast<float>(d.z())),
                                       pattern_.max_range, &keys_);
      if (ray.elements == 0) continue;
      // The elements beyond the shared near range must be new to this trajectory.
      size_t first_far = 0;
      while (first_far < keys_.size() && (tree_.keyToCoord(keys_[first_far]) - origin).norm_sq() < near_squared)
        ++first_far;
      bool overlaps = false;
      for (size_t i = first_far; i < keys_.size() && !overlaps; ++i)
        overlaps = counted_.find(mortonCode(keys_[i])) != MortonHashIndex::kAbsent;
      if (overlaps) {
        ++rays_skipped_;
        continue;
      }
      bool inserted;
      for (size_t i = first_far; i < keys_.size(); ++i) counted_.insert(mortonCode(keys_[i]), inserted);
      total += rayValue(ray);
      ++rays_used_;
    }
  }
  return total;
}

}  // namespace roam
