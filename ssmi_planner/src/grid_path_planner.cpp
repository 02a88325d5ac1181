#include "ssmi_planner/grid_path_planner.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

namespace roam {

GridPathPlanner::GridPathPlanner(const OccupancyGrid2D& grid, const GridPathOptions& options)
    : grid_(grid),
      clear_(static_cast<size_t>(grid.width) * grid.height, 0),
      tight_(clear_.size(), 0),
      near_(clear_.size(), 0),
      penalty_(clear_.size(), 0.0f),
      distance_(clear_.size(), 0.0f) {
  if (!(options.robot_radius >= 0.0) || !(options.clearance_margin >= 0.0) || !(options.clearance_weight >= 0.0))
    throw std::invalid_argument("GridPathOptions: robot_radius, clearance_margin and clearance_weight must not be negative");
  if (!(options.squeeze_radius >= 0.0 && options.squeeze_radius <= options.robot_radius))
    throw std::invalid_argument("GridPathOptions: squeeze_radius must be in [0, robot_radius]");
  if (grid.width == 0 || grid.height == 0) return;
  // Distance of every cell to the nearest occupied cell. Unknown cells are not
  // entered but not inflated either, so paths can reach the frontiers next to them.
  cv::Mat not_occupied(grid.height, grid.width, CV_8U);
  for (int y = 0; y < grid.height; ++y)
    for (int x = 0; x < grid.width; ++x)
      not_occupied.at<uint8_t>(y, x) = grid.at(x, y) == OccupancyGrid2D::kOccupied ? 0 : 255;
  cv::Mat distance;
  cv::distanceTransform(not_occupied, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  // distanceTransform measures to the nearest occupied cell centre, in cells.
  const float needed = static_cast<float>(options.robot_radius / grid.resolution);
  const float hard = options.squeeze_radius > 0.0 ? static_cast<float>(options.squeeze_radius / grid.resolution) : needed;
  const float margin = static_cast<float>(options.clearance_margin / grid.resolution);
  for (int y = 0; y < grid.height; ++y)
    for (int x = 0; x < grid.width; ++x) {
      const size_t i = static_cast<size_t>(y) * grid.width + x;
      const float d = distance.at<float>(y, x);
      distance_[i] = d;
      const bool free = grid.at(x, y) == OccupancyGrid2D::kFree;
      near_[i] = d <= hard;
      clear_[i] = free && d > needed;
      tight_[i] = free && !clear_[i] && !near_[i];
      if (margin > 0.0f && d < needed + margin)
        penalty_[i] = static_cast<float>(options.clearance_weight) * std::min(1.0f, (needed + margin - d) / margin);
    }
}

bool GridPathPlanner::nearObstacle(const Eigen::Vector2i& c) const {
  return c.x() >= 0 && c.y() >= 0 && c.x() < grid_.width && c.y() < grid_.height &&
         near_[static_cast<size_t>(c.y()) * grid_.width + c.x()];
}

std::vector<uint8_t> GridPathPlanner::reachableFrom(const Eigen::Vector2i& start) const {
  const int w = grid_.width, h = grid_.height;
  if (start.x() < 0 || start.y() < 0 || start.x() >= w || start.y() >= h) return {};
  std::vector<uint8_t> reached(static_cast<size_t>(w) * h, 0);
  std::vector<Eigen::Vector2i> stack = {start};
  reached[static_cast<size_t>(start.y()) * w + start.x()] = 1;
  while (!stack.empty()) {
    const Eigen::Vector2i c = stack.back();
    stack.pop_back();
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const Eigen::Vector2i n(c.x() + dx, c.y() + dy);
        if (!mayStep(c, n)) continue;
        uint8_t& r = reached[static_cast<size_t>(n.y()) * w + n.x()];
        if (!r) {
          r = 1;
          stack.push_back(n);
        }
      }
  }
  return reached;
}

bool GridPathPlanner::mayStep(const Eigen::Vector2i& from, const Eigen::Vector2i& to) const {
  if (traversable(to) || tight(to)) return true;
  const bool inside = to.x() >= 0 && to.y() >= 0 && to.x() < grid_.width && to.y() < grid_.height;
  // Leaving the inflation goes away from the obstacles or along them, never closer: the
  // follower does not drive a base that is too close any closer, so such a step would
  // leave it standing where it is.
  return inside && !traversable(from) && !tight(from) && grid_.at(to.x(), to.y()) == OccupancyGrid2D::kFree &&
         distanceInCells(to) >= distanceInCells(from);
}

float GridPathPlanner::distanceInCells(const Eigen::Vector2i& c) const {
  return distance_[static_cast<size_t>(c.y()) * grid_.width + c.x()];
}

double GridPathPlanner::clearance(const Eigen::Vector2i& c) const {
  const bool inside = c.x() >= 0 && c.y() >= 0 && c.x() < grid_.width && c.y() < grid_.height;
  return inside ? distanceInCells(c) * grid_.resolution : 0.0;
}

bool GridPathPlanner::tight(const Eigen::Vector2i& c) const {
  return c.x() >= 0 && c.y() >= 0 && c.x() < grid_.width && c.y() < grid_.height &&
         tight_[static_cast<size_t>(c.y()) * grid_.width + c.x()];
}

bool GridPathPlanner::traversable(const Eigen::Vector2i& c) const {
  return c.x() >= 0 && c.y() >= 0 && c.x() < grid_.width && c.y() < grid_.height &&
         clear_[static_cast<size_t>(c.y()) * grid_.width + c.x()];
}

double GridPathPlanner::length(const std::vector<Eigen::Vector2i>& path) const {
  double cells = 0.0;
  for (size_t i = 1; i < path.size(); ++i) cells += (path[i] - path[i - 1]).cast<double>().norm();
  return cells * grid_.resolution;
}

std::vector<Eigen::Vector2i> GridPathPlanner::plan(const Eigen::Vector2i& start, const Eigen::Vector2i& goal) const {
  const int w = grid_.width, h = grid_.height;
  auto inside = [&](const Eigen::Vector2i& c) { return c.x() >= 0 && c.y() >= 0 && c.x() < w && c.y() < h; };
  if (!inside(start) || !inside(goal) || grid_.at(goal.x(), goal.y()) != OccupancyGrid2D::kFree) return {};
  auto index = [&](const Eigen::Vector2i& c) { return static_cast<size_t>(c.y()) * w + c.x(); };
  // Octile distance: exact for 8-connected moves, so A* stays optimal.
  auto heuristic = [&](const Eigen::Vector2i& c) {
    const double dx = std::abs(c.x() - goal.x()), dy = std::abs(c.y() - goal.y());
    return std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy);
  };
  std::vector<double> cost(static_cast<size_t>(w) * h, std::numeric_limits<double>::infinity());
  std::vector<int64_t> parent(cost.size(), -1);
  using Entry = std::pair<double, size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  cost[index(start)] = 0.0;
  open.push({heuristic(start), index(start)});
  const size_t target = index(goal);
  while (!open.empty()) {
    const auto [priority, current] = open.top();
    open.pop();
    if (current == target) break;
    const Eigen::Vector2i c(static_cast<int>(current % w), static_cast<int>(current / w));
    if (priority > cost[current] + heuristic(c) + 1e-9) continue;  // stale entry
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        const Eigen::Vector2i n(c.x() + dx, c.y() + dy);
        if (!inside(n) || (!mayStep(c, n) && index(n) != target)) continue;
        // Never below the step's length, so the octile heuristic stays admissible.
        const double factor = traversable(n) || index(n) == target ? 1.0
                              : tight(n)                          ? kSqueezeCostFactor
                                                                  : kEscapeCostFactor;
        const double step = ((dx && dy) ? std::sqrt(2.0) : 1.0) * (1.0 + penalty_[index(n)]) * factor;
        if (cost[current] + step < cost[index(n)]) {
          cost[index(n)] = cost[current] + step;
          parent[index(n)] = static_cast<int64_t>(current);
          open.push({cost[index(n)] + heuristic(n), index(n)});
        }
      }
  }
  if (!std::isfinite(cost[target])) return {};
  std::vector<Eigen::Vector2i> path;
  for (int64_t i = static_cast<int64_t>(target); i >= 0; i = parent[i])
    path.emplace_back(static_cast<int>(i % w), static_cast<int>(i / w));
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace roam
