#include "ssmi_planner/viewpoint_grid.h"

#include <cmath>
#include <stdexcept>

namespace roam {

ViewpointGrid::ViewpointGrid(const OccupancyGrid2D& grid, const FreeDistance& free_distance, int num_orientations)
    : width_(grid.width),
      height_(grid.height),
      origin_x_(grid.origin_x),
      origin_y_(grid.origin_y),
      resolution_(grid.resolution),
      world_x0_(grid.resolution > 0 ? std::llround(grid.origin_x / grid.resolution) : 0),
      world_y0_(grid.resolution > 0 ? std::llround(grid.origin_y / grid.resolution) : 0),
      valid_(static_cast<size_t>(grid.width) * grid.height, 0) {
  if (num_orientations < 1) throw std::invalid_argument("ViewpointGrid: num_orientations must be at least 1");
  for (int r = 0; r < num_orientations; ++r) {
    yaws_.push_back(2.0 * M_PI * r / num_orientations);
    rotations_.push_back(Eigen::AngleAxisd(yaws_.back(), Eigen::Vector3d::UnitZ()).toRotationMatrix());
  }
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x)
      valid_[static_cast<size_t>(y) * width_ + x] =
          grid.at(x, y) == OccupancyGrid2D::kFree && free_distance.at(x, y) > 0.0;
}

Eigen::Isometry3d ViewpointGrid::pose(int x, int y, int r) const {
  Eigen::Isometry3d V = Eigen::Isometry3d::Identity();
  V.linear() = rotations_[r];
  V.translation() = position(x, y);
  return V;
}

bool ViewpointGrid::cellOf(double px, double py, int& x, int& y) const {
  x = static_cast<int>(std::floor((px - origin_x_) / resolution_));
  y = static_cast<int>(std::floor((py - origin_y_) / resolution_));
  return x >= 0 && y >= 0 && x < width_ && y < height_;
}

}  // namespace roam
