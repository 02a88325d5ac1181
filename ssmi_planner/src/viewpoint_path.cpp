#include "ssmi_planner/viewpoint_path.h"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "ssmi_planner/frontiers.h"

namespace roam {

namespace {

/// The cell holding `p` when the robot reaches it, else the reachable cell whose centre
/// is nearest p, within max_shift.
std::optional<Eigen::Vector2i> nearestReachable(const OccupancyGrid2D& grid, const std::vector<uint8_t>& reachable,
                                                const Eigen::Vector2d& p, double max_shift) {
  int cx, cy;
  if (grid.cellOf(p.x(), p.y(), cx, cy) && reachable[static_cast<size_t>(cy) * grid.width + cx])
    return Eigen::Vector2i(cx, cy);
  const int px = static_cast<int>(std::floor((p.x() - grid.origin_x) / grid.resolution));
  const int py = static_cast<int>(std::floor((p.y() - grid.origin_y) / grid.resolution));
  const int window = static_cast<int>(std::ceil(max_shift / grid.resolution)) + 1;
  std::optional<Eigen::Vector2i> best;
  double nearest = max_shift;
  for (int y = std::max(0, py - window); y <= std::min(grid.height - 1, py + window); ++y)
    for (int x = std::max(0, px - window); x <= std::min(grid.width - 1, px + window); ++x) {
      if (!reachable[static_cast<size_t>(y) * grid.width + x]) continue;
      const double d = (cellCentre(grid, {x, y}) - p).norm();
      if (d <= nearest) {
        nearest = d;
        best = Eigen::Vector2i(x, y);
      }
    }
  return best;
}

}  // namespace

void ViewpointPathOptions::validate() const {
  if (!(max_shift >= 0.0) || !std::isfinite(max_shift))
    throw std::invalid_argument("ViewpointPathOptions: max_shift must be finite and not negative");
}

ViewpointPath pathThroughViewpoints(const OccupancyGrid2D& grid, const PlanarPose& start,
                                    const std::vector<Eigen::Isometry3d>& viewpoints,
                                    const ViewpointPathOptions& options) {
  options.validate();
  ViewpointPath out;
  Eigen::Vector2i current;
  if (!grid.cellOf(start.x, start.y, current.x(), current.y())) return out;
  const GridPathPlanner planner(grid, options.path);
  const std::vector<uint8_t> reachable = planner.reachableFrom(current);
  out.poses.push_back(start);
  for (size_t k = 0; k < viewpoints.size(); ++k) {
    const Eigen::Vector2d p = viewpoints[k].translation().head<2>();
    const std::optional<Eigen::Vector2i> target = nearestReachable(grid, reachable, p, options.max_shift);
    if (!target) continue;
    const double yaw = planarPoseOf(viewpoints[k]).yaw;
    if (*target != current) {
      // The target is reachable, so A* finds a way to it.
      const std::vector<Eigen::Vector2i> cells = planner.plan(current, *target);
      for (size_t i = 1; i < cells.size(); ++i) {
        const Eigen::Vector2d c = cellCentre(grid, cells[i]), previous = cellCentre(grid, cells[i - 1]);
        out.poses.push_back({c.x(), c.y(), std::atan2(c.y() - previous.y(), c.x() - previous.x())});
      }
      int vx, vy;
      if (grid.cellOf(p.x(), p.y(), vx, vy) && Eigen::Vector2i(vx, vy) == *target) {
        out.poses.back().x = p.x();
        out.poses.back().y = p.y();
      }
      current = *target;
    }
    out.poses.back().yaw = yaw;
    out.visited.push_back(static_cast<int>(k));
    out.stops.push_back(static_cast<int>(out.poses.size()) - 1);
  }
  if (out.poses.size() < 2) out = ViewpointPath();  // nowhere to go from the start
  return out;
}

OccupancyGrid2D gridWithPlannerKnowledge(const OccupancyGrid2D& projected, const RobotTrail& trail,
                                         const std::vector<PlanarPose>& frontier_path) {
  OccupancyGrid2D grid = trail.applyTo(projected);
  for (const PlanarPose& p : frontier_path) {
    int x, y;
    if (!grid.cellOf(p.x, p.y, x, y)) continue;
    int8_t& cell = grid.cells[static_cast<size_t>(y) * grid.width + x];
    if (cell == OccupancyGrid2D::kUnknown) cell = OccupancyGrid2D::kFree;
  }
  return grid;
}

double pathLength(const std::vector<PlanarPose>& path) {
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i) length += (path[i].position() - path[i - 1].position()).norm();
  return length;
}

}  // namespace roam
