#include "ssmi_planner/ros/viewpoint_messages.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <utility>

#include "ssmi_planner/ros/planner_conversions.h"

namespace roam {

namespace {

geometry_msgs::Pose toPoseMsg(const Eigen::Isometry3d& X) {
  geometry_msgs::Pose pose;
  pose.position.x = X.translation().x();
  pose.position.y = X.translation().y();
  pose.position.z = X.translation().z();
  const Eigen::Quaterniond q(X.linear());
  pose.orientation.x = q.x();
  pose.orientation.y = q.y();
  pose.orientation.z = q.z();
  pose.orientation.w = q.w();
  return pose;
}

diagnostic_msgs::KeyValue keyValue(const std::string& key, double value) {
  diagnostic_msgs::KeyValue kv;
  kv.key = key;
  char text[32];
  std::snprintf(text, sizeof(text), "%.9g", value);
  kv.value = text;
  return kv;
}

}  // namespace

geometry_msgs::PoseArray toPoseArray(const std::vector<Eigen::Isometry3d>& poses, const std::string& frame,
                                     const ros::Time& stamp) {
  geometry_msgs::PoseArray array;
  array.header.frame_id = frame;
  array.header.stamp = stamp;
  for (const Eigen::Isometry3d& X : poses) array.poses.push_back(toPoseMsg(X));
  return array;
}

visualization_msgs::MarkerArray viewpointMarkers(const std::vector<Eigen::Isometry3d>& poses,
                                                 const std::vector<std::vector<WeightedViewpoint>>& weights,
                                                 const TrajectoryEvaluation& evaluation, const ViewpointGrid& grid,
                                                 const std::string& frame, const ros::Time& stamp, double z) {
  visualization_msgs::MarkerArray array = replacingMarkerArray(frame, stamp);
  const std_msgs::Header header = array.markers.front().header;  // a copy: the array grows
  for (size_t i = 0; i < poses.size(); ++i) {
    visualization_msgs::Marker arrow;
    arrow.header = header;
    arrow.ns = "viewpoint_poses";
    arrow.id = static_cast<int>(i);
    arrow.type = visualization_msgs::Marker::ARROW;
    arrow.action = visualization_msgs::Marker::ADD;
    arrow.pose = toPoseMsg(poses[i]);
    arrow.pose.position.z += z;
    arrow.scale.x = 0.6;
    arrow.scale.y = arrow.scale.z = 0.1;
    arrow.color.r = 0.9f;
    arrow.color.g = 0.1f;
    arrow.color.b = 0.9f;
    arrow.color.a = 1.0f;
    array.markers.push_back(arrow);

    visualization_msgs::Marker text = arrow;
    text.ns = "viewpoint_information";
    text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    text.pose.orientation = geometry_msgs::Quaternion();
    text.pose.orientation.w = 1.0;
    text.pose.position.z += 0.4;
    text.scale.x = text.scale.y = 0.0;
    text.scale.z = 0.3;
    char label[48];
    std::snprintf(label, sizeof(label), "%zu: %.3g nats", i + 1,
                  i < evaluation.poses.size() ? evaluation.poses[i].information : 0.0);
    text.text = label;
    array.markers.push_back(text);

    if (i >= weights.size()) continue;
    // alpha per cell, summed over the cell's orientations.
    std::map<std::pair<int, int>, double> cells;
    for (const WeightedViewpoint& w : weights[i]) cells[{w.x, w.y}] += w.alpha;
    double top = 0.0;
    for (const auto& [cell, alpha] : cells) top = std::max(top, alpha);
    visualization_msgs::Marker cubes;
    cubes.header = header;
    cubes.ns = "viewpoint_weights";
    cubes.id = static_cast<int>(i);
    cubes.type = visualization_msgs::Marker::CUBE_LIST;
    cubes.action = visualization_msgs::Marker::ADD;
    cubes.pose.orientation.w = 1.0;
    cubes.scale.x = cubes.scale.y = grid.resolution();
    cubes.scale.z = 0.02;
    for (const auto& [cell, alpha] : cells) {
      const Eigen::Vector3d p = grid.position(cell.first, cell.second);
      geometry_msgs::Point point;
      point.x = p.x();
      point.y = p.y();
      point.z = z;
      cubes.points.push_back(point);
      const float share = top > 0.0 ? static_cast<float>(alpha / top) : 0.0f;
      std_msgs::ColorRGBA colour;
      colour.r = share;
      colour.g = 0.2f + 0.6f * share;
      colour.b = 1.0f - share;
      colour.a = 0.3f + 0.7f * share;
      cubes.colors.push_back(colour);
    }
    array.markers.push_back(cubes);
  }
  return array;
}

diagnostic_msgs::DiagnosticStatus optimizationStatus(const ViewpointOptimization& result, double optimize_ms) {
  diagnostic_msgs::DiagnosticStatus status;
  diagnostic_msgs::KeyValue iterations;
  iterations.key = "iterations";
  iterations.value = std::to_string(result.iterations);
  status.values.push_back(iterations);
  diagnostic_msgs::KeyValue objective;
  objective.key = "objective";
  for (double f : result.objective) objective.value += (objective.value.empty() ? "" : " ") + keyValue("", f).value;
  status.values.push_back(objective);
  if (!result.objective.empty()) {
    status.values.push_back(keyValue("objective_initial", result.objective.front()));
    status.values.push_back(keyValue("objective_final", result.objective.back()));
  }
  status.values.push_back(keyValue("information", result.evaluation.information));
  status.values.push_back(keyValue("collision", result.evaluation.collision));
  status.values.push_back(keyValue("overlap", result.evaluation.overlap));
  status.values.push_back(keyValue("optimize_ms", optimize_ms));
  return status;
}

}  // namespace roam
