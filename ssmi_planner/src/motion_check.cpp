#include "ssmi_planner/motion_check.h"

#include <algorithm>
#include <cmath>

namespace roam {

namespace {

bool touches(const GridPathPlanner& footprint, const OccupancyGrid2D& grid, double x, double y) {
  int cx, cy;
  return grid.cellOf(x, y, cx, cy) && footprint.nearObstacle({cx, cy});
}

}  // namespace

bool motionIsClear(const GridPathPlanner& footprint, const OccupancyGrid2D& grid, const PlanarPose& start,
                   double linear, double angular, double horizon_s, double step_m) {
  if (linear == 0.0 || horizon_s <= 0.0) return true;
  if (touches(footprint, grid, start.x, start.y)) return true;
  const double distance = std::fabs(linear) * horizon_s, turn = std::fabs(angular) * horizon_s;
  const int samples = std::max(1, static_cast<int>(std::ceil(std::max(distance / step_m, turn / 0.1))));
  for (int i = 1; i <= samples; ++i) {
    const double t = horizon_s * i / samples;
    // The exact unicycle arc (a straight line when angular is 0).
    double x, y;
    if (std::fabs(angular) < 1e-9) {
      x = start.x + linear * t * std::cos(start.yaw);
      y = start.y + linear * t * std::sin(start.yaw);
    } else {
      const double r = linear / angular, yaw = start.yaw + angular * t;
      x = start.x + r * (std::sin(yaw) - std::sin(start.yaw));
      y = start.y - r * (std::cos(yaw) - std::cos(start.yaw));
    }
    if (touches(footprint, grid, x, y)) return false;
  }
  return true;
}

}  // namespace roam
