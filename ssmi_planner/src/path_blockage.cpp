#include "ssmi_planner/path_blockage.h"

#include <cmath>

namespace roam {

std::optional<std::size_t> firstBlockedPose(const GridPathPlanner& planner, const std::vector<PlanarPose>& path,
                                            std::size_t from, const PlanarPose& robot, double robot_radius,
                                            double check_distance) {
  const OccupancyGrid2D& grid = planner.grid();
  // Where the path comes from: the pose before `from`, else the robot's cell (the robot
  // between two poses may stand in a roomier cell beside them).
  const PlanarPose& behind = from > 0 && from <= path.size() ? path[from - 1] : robot;
  int bx, by;
  double previous_clearance = grid.cellOf(behind.x, behind.y, bx, by) ? planner.clearance({bx, by}) : 0.0;
  bool clear_yet = false;
  double ahead = 0.0;
  for (std::size_t i = from; i < path.size(); ++i) {
    if (i > from) ahead += std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
    if (ahead > check_distance) break;
    int cx, cy;
    const bool near = grid.cellOf(path[i].x, path[i].y, cx, cy) && planner.nearObstacle({cx, cy});
    if (near) {
      const double clearance = planner.clearance({cx, cy});
      if (clear_yet || clearance < previous_clearance - 1e-9) return i;
      previous_clearance = clearance;
    }
    clear_yet |= !near && std::hypot(path[i].x - robot.x, path[i].y - robot.y) > robot_radius;
  }
  return std::nullopt;
}

}  // namespace roam
