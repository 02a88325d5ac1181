#include "ssmi_planner/robot_trail.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace roam {

RobotTrail::RobotTrail(double footprint_radius) : radius_(footprint_radius) {
  if (!(radius_ >= 0.0) || !std::isfinite(radius_)) throw std::invalid_argument("footprint_radius must not be negative");
}

void RobotTrail::add(const Eigen::Vector2d& position) {
  if (!position.allFinite()) return;
  if (!points_.empty() && (points_.back() - position).norm() < 0.25 * radius_) return;
  points_.push_back(position);
}

OccupancyGrid2D RobotTrail::applyTo(const OccupancyGrid2D& grid) const {
  OccupancyGrid2D out = grid;
  if (grid.resolution <= 0.0) return out;
  const int r = static_cast<int>(std::ceil(radius_ / grid.resolution));
  for (const Eigen::Vector2d& p : points_) {
    int cx, cy;
    if (!grid.cellOf(p.x(), p.y(), cx, cy)) continue;
    for (int y = std::max(0, cy - r); y <= std::min(grid.height - 1, cy + r); ++y)
      for (int x = std::max(0, cx - r); x <= std::min(grid.width - 1, cx + r); ++x) {
        const Eigen::Vector2d centre(grid.origin_x + (x + 0.5) * grid.resolution,
                                     grid.origin_y + (y + 0.5) * grid.resolution);
        int8_t& cell = out.cells[static_cast<size_t>(y) * grid.width + x];
        if (cell == OccupancyGrid2D::kUnknown && (centre - p).norm() <= radius_) cell = OccupancyGrid2D::kFree;
      }
  }
  return out;
}

OccupancyGrid2D RobotTrail::withObstacles(const OccupancyGrid2D& grid, const std::vector<Eigen::Vector2d>& points) {
  OccupancyGrid2D out = grid;
  for (const Eigen::Vector2d& p : points) {
    int cx, cy;
    if (grid.cellOf(p.x(), p.y(), cx, cy)) out.cells[static_cast<size_t>(cy) * grid.width + cx] = OccupancyGrid2D::kOccupied;
  }
  return out;
}

}  // namespace roam
