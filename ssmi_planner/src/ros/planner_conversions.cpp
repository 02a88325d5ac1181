#include "ssmi_planner/ros/planner_conversions.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "ssmi_planner/frontiers.h"

namespace roam {

nav_msgs::Path toPathMsg(const std::vector<PlanarPose>& poses, const std::string& frame, const ros::Time& stamp) {
  nav_msgs::Path path;
  path.header.frame_id = frame;
  path.header.stamp = stamp;
  for (const PlanarPose& p : poses) {
    geometry_msgs::PoseStamped pose;
    pose.header = path.header;
    pose.pose.position.x = p.x;
    pose.pose.position.y = p.y;
    pose.pose.orientation.z = std::sin(0.5 * p.yaw);
    pose.pose.orientation.w = std::cos(0.5 * p.yaw);
    path.poses.push_back(pose);
  }
  return path;
}

std::vector<PlanarPose> fromPathMsg(const nav_msgs::Path& path) {
  std::vector<PlanarPose> poses;
  poses.reserve(path.poses.size());
  for (size_t i = 0; i < path.poses.size(); ++i) {
    const geometry_msgs::Pose& p = path.poses[i].pose;
    const geometry_msgs::Quaternion& q = p.orientation;
    const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y) || !(std::fabs(norm - 1.0) < 1e-3))
      throw std::invalid_argument("pose " + std::to_string(i) + " has a non-finite position or a non-unit orientation");
    // Heading of the pose's x axis projected on the plane.
    const double yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
    poses.push_back({p.position.x, p.position.y, yaw});
  }
  return poses;
}

OccupancyGrid2D gridFromMsg(const nav_msgs::OccupancyGrid& msg) {
  const geometry_msgs::Quaternion& q = msg.info.origin.orientation;
  if (std::fabs(q.x) > 1e-6 || std::fabs(q.y) > 1e-6 || std::fabs(q.z) > 1e-6)
    throw std::invalid_argument("rotated grid origins are not supported");
  if (!(msg.info.resolution > 0.0f) || !std::isfinite(msg.info.origin.position.x) ||
      !std::isfinite(msg.info.origin.position.y))
    throw std::invalid_argument("the grid's resolution or origin is not valid");
  if (msg.data.size() != static_cast<size_t>(msg.info.width) * msg.info.height)
    throw std::invalid_argument("the grid holds " + std::to_string(msg.data.size()) + " cells, its size says " +
                                std::to_string(msg.info.width) + " x " + std::to_string(msg.info.height));
  OccupancyGrid2D grid;
  grid.origin_x = msg.info.origin.position.x;
  grid.origin_y = msg.info.origin.position.y;
  grid.resolution = msg.info.resolution;
  grid.width = static_cast<int>(msg.info.width);
  grid.height = static_cast<int>(msg.info.height);
  grid.cells.resize(msg.data.size());
  std::transform(msg.data.begin(), msg.data.end(), grid.cells.begin(), [](int8_t v) {
    if (v < 0) return OccupancyGrid2D::kUnknown;
    return v >= 50 ? OccupancyGrid2D::kOccupied : OccupancyGrid2D::kFree;
  });
  return grid;
}

visualization_msgs::MarkerArray replacingMarkerArray(const std::string& frame, const ros::Time& stamp) {
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear;
  clear.header.frame_id = frame;
  clear.header.stamp = stamp;
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);
  return array;
}

visualization_msgs::MarkerArray frontierMarkers(const ExplorationPlan& plan, const OccupancyGrid2D& grid,
                                                const std::string& frame, const ros::Time& stamp, double z) {
  visualization_msgs::MarkerArray array = replacingMarkerArray(frame, stamp);
  const std_msgs::Header header = array.markers.front().header;  // a copy: the array grows
  double top = 0.0;
  for (const ExplorationCandidate& c : plan.candidates) top = std::max(top, c.score);
  for (size_t i = 0; i < plan.candidates.size(); ++i) {
    const ExplorationCandidate& c = plan.candidates[i];
    const bool best = static_cast<int>(i) == plan.best;
    const float brightness = top > 0.0 ? static_cast<float>(0.4 + 0.6 * c.score / top) : 0.4f;
    visualization_msgs::Marker cells;
    cells.header = header;
    cells.ns = "frontier_cells";
    cells.id = static_cast<int>(i);
    cells.type = visualization_msgs::Marker::CUBE_LIST;
    cells.action = visualization_msgs::Marker::ADD;
    cells.pose.orientation.w = 1.0;
    cells.scale.x = cells.scale.y = grid.resolution;
    cells.scale.z = 0.05;
    cells.color.r = best ? 0.1f : brightness;
    cells.color.g = best ? 1.0f : 0.5f * brightness;
    cells.color.b = 0.1f;
    cells.color.a = 1.0f;
    for (const Eigen::Vector2i& cell : c.frontier.cells) {
      const Eigen::Vector2d centre = cellCentre(grid, cell);
      geometry_msgs::Point p;
      p.x = centre.x();
      p.y = centre.y();
      p.z = z;
      cells.points.push_back(p);
    }
    array.markers.push_back(cells);

    visualization_msgs::Marker score = cells;
    score.ns = "frontier_scores";
    score.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    score.points.clear();
    score.pose.position.x = c.frontier.centroid.x();
    score.pose.position.y = c.frontier.centroid.y();
    score.pose.position.z = z + 0.4;
    score.scale.z = 0.3;
    char text[32];
    std::snprintf(text, sizeof(text), "%.3g", c.score);
    score.text = text;
    array.markers.push_back(score);
  }
  return array;
}

}  // namespace roam
