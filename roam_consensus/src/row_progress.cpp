#include "roam_consensus/row_progress.h"

#include <cmath>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <unordered_set>
#include <utility>

namespace roam {

namespace {

/// Rays closer to vertical than this have no direction in the plane.
constexpr double kMinHorizontal = 0.2;
/// Projected rays whose azimuths round to the same step are cast once.
constexpr double kAzimuthStep = 0.01;  // [rad]

}  // namespace

void RowProgressOptions::validate() const {
  if (!(range > 0.0)) throw std::invalid_argument("RowProgress: range must be positive");
  if (!(done_fraction >= 0.0 && done_fraction < 1.0))
    throw std::invalid_argument("RowProgress: done_fraction must be in [0, 1)");
}

RowProgress::RowProgress(const SensorPattern& pattern, RowProgressOptions options)
    : directions_(pattern.directions), options_(options) {
  options_.validate();
  if (directions_.empty()) throw std::invalid_argument("RowProgress: the sensor pattern has no rays");
}

void RowProgress::start(const OccupancyGrid2D& grid, const std::vector<Eigen::Isometry3d>& viewpoints) {
  rays_.clear();
  for (const Eigen::Isometry3d& sensor : viewpoints) {
    std::set<long> azimuths;
    for (const Eigen::Vector3d& d : directions_) {
      const Eigen::Vector3d w = sensor.linear() * d;
      const Eigen::Vector2d planar = w.head<2>();
      if (planar.norm() < kMinHorizontal * w.norm()) continue;
      if (!azimuths.insert(std::lround(std::atan2(planar.y(), planar.x()) / kAzimuthStep)).second) continue;
      rays_.push_back({sensor.translation().head<2>(), planar.normalized()});
    }
  }
  initial_ = unknownInView(grid);
}

size_t RowProgress::unknownInView(const OccupancyGrid2D& grid) const {
  if (rays_.empty() || !(grid.resolution > 0.0)) return 0;
  const double step = grid.resolution / 2;
  std::unordered_set<int64_t> unknown;
  for (const PlanarRay& ray : rays_) {
    for (double s = 0.0; s <= options_.range; s += step) {
      const Eigen::Vector2d p = ray.origin + s * ray.direction;
      const int64_t cx = static_cast<int64_t>(std::floor((p.x() - grid.origin_x) / grid.resolution));
      const int64_t cy = static_cast<int64_t>(std::floor((p.y() - grid.origin_y) / grid.resolution));
      const bool inside = cx >= 0 && cy >= 0 && cx < grid.width && cy < grid.height;
      const int8_t cell = inside ? grid.at(static_cast<int>(cx), static_cast<int>(cy)) : OccupancyGrid2D::kUnknown;
      if (cell == OccupancyGrid2D::kOccupied) break;
      if (cell == OccupancyGrid2D::kUnknown) unknown.insert((cx << 32) ^ (cy & 0xffffffff));
    }
  }
  return unknown.size();
}

bool RowProgress::done(const OccupancyGrid2D& grid) const {
  return initial_ == 0 || static_cast<double>(unknownInView(grid)) < options_.done_fraction * initial_;
}

}  // namespace roam
