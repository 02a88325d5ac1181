#include "ssmi_planner/motion_check.h"

#include <algorithm>
#include <cmath>

namespace roam {

namespace {

/// Distance from (x, y) to the square [x0, x0 + r] x [y0, y0 + r] of cell (i, j).
double distanceToCell(const OccupancyGrid2D& grid, int i, int j, double x, double y) {
  const double r = grid.resolution, x0 = grid.origin_x + i * r, y0 = grid.origin_y + j * r;
  return std::hypot(std::max({x0 - x, 0.0, x - (x0 + r)}), std::max({y0 - y, 0.0, y - (y0 + r)}));
}

/// Calls visit(distance, centre) for every occupied cell of `grid` whose square lies within
/// max_distance of (x, y).
template <class Visit>
void forEachOccupiedWithin(const OccupancyGrid2D& grid, double x, double y, double max_distance, Visit&& visit) {
  if (grid.resolution <= 0.0) return;
  const double r = grid.resolution;
  const int reach = static_cast<int>(std::ceil(max_distance / r)) + 1;
  const int cx = static_cast<int>(std::floor((x - grid.origin_x) / r));
  const int cy = static_cast<int>(std::floor((y - grid.origin_y) / r));
  for (int j = std::max(0, cy - reach); j <= std::min(grid.height - 1, cy + reach); ++j)
    for (int i = std::max(0, cx - reach); i <= std::min(grid.width - 1, cx + reach); ++i) {
      if (grid.at(i, j) != OccupancyGrid2D::kOccupied) continue;
      const double d = distanceToCell(grid, i, j, x, y);
      if (d <= max_distance)
        visit(d, Eigen::Vector2d(grid.origin_x + (i + 0.5) * r, grid.origin_y + (j + 0.5) * r));
    }
}

}  // namespace

double distanceToOccupied(const OccupancyGrid2D& grid, double x, double y, double max_distance) {
  double best = max_distance;
  forEachOccupiedWithin(grid, x, y, max_distance, [&](double d, const Eigen::Vector2d&) { best = std::min(best, d); });
  return best;
}

std::vector<Eigen::Vector2d> occupiedCellsWithin(const OccupancyGrid2D& grid, double x, double y, double max_distance) {
  std::vector<Eigen::Vector2d> cells;
  forEachOccupiedWithin(grid, x, y, max_distance, [&](double, const Eigen::Vector2d& c) { cells.push_back(c); });
  return cells;
}

double signedDistanceToOccupied(const OccupancyGrid2D& grid, double x, double y, double max_distance) {
  const double r = grid.resolution;
  const int cx = r > 0.0 ? static_cast<int>(std::floor((x - grid.origin_x) / r)) : -1;
  const int cy = r > 0.0 ? static_cast<int>(std::floor((y - grid.origin_y) / r)) : -1;
  if (cx < 0 || cy < 0 || cx >= grid.width || cy >= grid.height || grid.at(cx, cy) != OccupancyGrid2D::kOccupied)
    return distanceToOccupied(grid, x, y, max_distance);
  // Inside an occupied cell: the way out is to the nearest square that is not occupied
  // (cells outside the grid count as not occupied, as distanceToOccupied has it).
  const int reach = static_cast<int>(std::ceil(max_distance / r)) + 1;
  double best = max_distance;
  for (int j = cy - reach; j <= cy + reach; ++j)
    for (int i = cx - reach; i <= cx + reach; ++i) {
      const bool inside = i >= 0 && j >= 0 && i < grid.width && j < grid.height;
      if (inside && grid.at(i, j) == OccupancyGrid2D::kOccupied) continue;
      best = std::min(best, distanceToCell(grid, i, j, x, y));
    }
  return -best;
}

bool motionIsClear(const OccupancyGrid2D& grid, double footprint_radius, double padding, const PlanarPose& start,
                   double linear, double angular, double horizon_s, double step_m) {
  if (linear == 0.0 || horizon_s <= 0.0) return true;
  // What counts as too close: the padded footprint; for a base inside the padding, the
  // footprint; for a base already closer, where it is.
  const double padded = footprint_radius + padding;
  const double at_start = signedDistanceToOccupied(grid, start.x, start.y, padded);
  const double allowed = at_start >= padded ? padded : std::min(footprint_radius, at_start);
  const double distance = std::fabs(linear) * horizon_s, turn = std::fabs(angular) * horizon_s;
  const int samples = std::max(1, static_cast<int>(std::ceil(std::max(distance / step_m, turn / 0.1))));
  for (int i = 1; i <= samples; ++i) {
    const double t = horizon_s * i / samples;
    double x, y;  // the exact unicycle arc (a straight line when angular is 0)
    if (std::fabs(angular) < 1e-9) {
      x = start.x + linear * t * std::cos(start.yaw);
      y = start.y + linear * t * std::sin(start.yaw);
    } else {
      const double radius = linear / angular, yaw = start.yaw + angular * t;
      x = start.x + radius * (std::sin(yaw) - std::sin(start.yaw));
      y = start.y - radius * (std::cos(yaw) - std::cos(start.yaw));
    }
    if (signedDistanceToOccupied(grid, x, y, padded) < allowed - 1e-9) return false;
  }
  return true;
}

}  // namespace roam
