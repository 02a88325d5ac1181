#include "ssmi_planner/motion_check.h"

#include <algorithm>
#include <cmath>

namespace roam {

double distanceToOccupied(const OccupancyGrid2D& grid, double x, double y, double max_distance) {
  if (grid.resolution <= 0.0) return max_distance;
  const double r = grid.resolution;
  const int reach = static_cast<int>(std::ceil(max_distance / r)) + 1;
  const int cx = static_cast<int>(std::floor((x - grid.origin_x) / r));
  const int cy = static_cast<int>(std::floor((y - grid.origin_y) / r));
  double best = max_distance;
  for (int j = std::max(0, cy - reach); j <= std::min(grid.height - 1, cy + reach); ++j)
    for (int i = std::max(0, cx - reach); i <= std::min(grid.width - 1, cx + reach); ++i) {
      if (grid.at(i, j) != OccupancyGrid2D::kOccupied) continue;
      // Distance to the cell's square [x0, x0 + r] x [y0, y0 + r].
      const double x0 = grid.origin_x + i * r, y0 = grid.origin_y + j * r;
      const double dx = std::max({x0 - x, 0.0, x - (x0 + r)}), dy = std::max({y0 - y, 0.0, y - (y0 + r)});
      best = std::min(best, std::hypot(dx, dy));
    }
  return best;
}

bool motionIsClear(const OccupancyGrid2D& grid, double footprint_radius, const PlanarPose& start, double linear,
                   double angular, double horizon_s, double step_m) {
  if (linear == 0.0 || horizon_s <= 0.0) return true;
  // What counts as too close: the footprint, or for a base already closer, where it is.
  const double allowed = std::min(footprint_radius, distanceToOccupied(grid, start.x, start.y, footprint_radius));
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
    if (distanceToOccupied(grid, x, y, footprint_radius) < allowed - 1e-9) return false;
  }
  return true;
}

}  // namespace roam
