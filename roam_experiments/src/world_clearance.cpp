#include "roam_experiments/world_clearance.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <random>
#include <stdexcept>

namespace roam {
namespace experiments {

WorldClearance::WorldClearance(const sim::VoxelWorld& world, const ClearanceOptions& options)
    : origin_(world.minCorner().head<2>()), resolution_(options.resolution) {
  if (!(options.resolution > 0.0)) throw std::invalid_argument("WorldClearance: resolution must be positive");
  if (!(options.max_z >= options.min_z)) throw std::invalid_argument("WorldClearance: max_z < min_z");
  const Eigen::Vector3d extent = world.maxCorner() - world.minCorner();
  width_ = static_cast<int>(std::floor(extent.x() / resolution_));
  height_ = static_cast<int>(std::floor(extent.y() / resolution_));
  // Free columns 255, obstacle columns 0: distanceTransform measures to the nearest 0.
  cv::Mat free(height_, width_, CV_8UC1, cv::Scalar(255));
  const double dz = std::min(world.resolution(), options.max_z - options.min_z + 1e-9);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const double px = origin_.x() + (x + 0.5) * resolution_, py = origin_.y() + (y + 0.5) * resolution_;
      for (double z = options.min_z; z <= options.max_z; z += dz)
        if (world.classAt(Eigen::Vector3d(px, py, z)) != 0) {
          free.at<uint8_t>(y, x) = 0;
          break;
        }
    }
  cv::Mat distance;
  cv::distanceTransform(free, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  distance_.assign(distance.begin<float>(), distance.end<float>());
  for (float& d : distance_) d = static_cast<float>(d * resolution_);
}

double WorldClearance::at(const Eigen::Vector2d& p) const {
  const int x = static_cast<int>(std::floor((p.x() - origin_.x()) / resolution_));
  const int y = static_cast<int>(std::floor((p.y() - origin_.y()) / resolution_));
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return 0.0;
  return distance_[static_cast<size_t>(y) * width_ + x];
}

std::vector<PlanarPose> WorldClearance::randomFreePoses(int count, double min_clearance, uint64_t seed) const {
  std::vector<size_t> candidates;
  for (size_t i = 0; i < distance_.size(); ++i)
    if (distance_[i] >= min_clearance) candidates.push_back(i);
  if (candidates.empty())
    throw std::runtime_error("WorldClearance: no point of the world is " + std::to_string(min_clearance) +
                             " m from every obstacle");
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<size_t> pick(0, candidates.size() - 1);
  std::uniform_real_distribution<double> heading(-M_PI, M_PI);
  std::vector<PlanarPose> poses;
  for (int i = 0; i < count; ++i) {
    const size_t c = candidates[pick(rng)];
    const int x = static_cast<int>(c % width_), y = static_cast<int>(c / width_);
    poses.push_back({origin_.x() + (x + 0.5) * resolution_, origin_.y() + (y + 0.5) * resolution_, heading(rng)});
  }
  return poses;
}

}  // namespace experiments
}  // namespace roam
