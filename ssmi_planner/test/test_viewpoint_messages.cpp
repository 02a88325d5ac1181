// Messages of roam/ViewpointOptimizer (no roscore needed): poses, the markers of the
// viewpoint weights, the diagnostic values of an Alg. 4 run.
#include <gtest/gtest.h>

#include <map>

#include "ssmi_planner/planar_pose.h"
#include "ssmi_planner/ros/viewpoint_messages.h"

namespace roam {
namespace {

Eigen::Isometry3d pose(double x, double y, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, 0.0);
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

TEST(ViewpointMessages, PoseArrayKeepsThePoses) {
  const geometry_msgs::PoseArray msg = toPoseArray({pose(1.0, -2.0, 0.7), pose(0.5, 0.25, -3.0)}, "world", ros::Time(3));
  EXPECT_EQ(msg.header.frame_id, "world");
  EXPECT_EQ(msg.header.stamp, ros::Time(3));
  ASSERT_EQ(msg.poses.size(), 2u);
  EXPECT_DOUBLE_EQ(msg.poses[0].position.x, 1.0);
  EXPECT_DOUBLE_EQ(msg.poses[0].position.y, -2.0);
  const geometry_msgs::Quaternion& q = msg.poses[1].orientation;
  EXPECT_NEAR(wrapAngle(2.0 * std::atan2(q.z, q.w) + 3.0), 0.0, 1e-12);
  EXPECT_NEAR(q.x * q.x + q.y * q.y, 0.0, 1e-24);
}

TEST(ViewpointMessages, MarkersShadeTheCellsByTheirWeights) {
  // 4 m x 4 m of free cells.
  OccupancyGrid2D grid;
  grid.resolution = 0.2;
  grid.width = grid.height = 20;
  grid.cells.assign(400, OccupancyGrid2D::kFree);
  const FreeDistance distance = FreeDistance::planar(grid);
  const ViewpointGrid viewpoints(grid, distance, 8);
  ViewpointWeights weights{ViewpointWeightOptions()};
  const std::vector<Eigen::Isometry3d> poses = {pose(2.05, 1.95, 0.3), pose(2.9, 1.1, 0.0)};
  std::vector<std::vector<WeightedViewpoint>> alphas;
  for (const Eigen::Isometry3d& X : poses) alphas.push_back(weights.weights(X, viewpoints));
  TrajectoryEvaluation evaluation;
  evaluation.poses.resize(2);
  evaluation.poses[0].information = 12.5;
  evaluation.poses[1].information = 3.25;

  const visualization_msgs::MarkerArray msg =
      viewpointMarkers(poses, alphas, evaluation, viewpoints, "world", ros::Time(2), 0.05);
  ASSERT_EQ(msg.markers.size(), 1u + 3u * poses.size());
  EXPECT_EQ(msg.markers[0].action, visualization_msgs::Marker::DELETEALL);
  std::map<std::string, int> per_ns;
  for (const visualization_msgs::Marker& m : msg.markers) ++per_ns[m.ns];
  EXPECT_EQ(per_ns["viewpoint_poses"], 2);
  EXPECT_EQ(per_ns["viewpoint_information"], 2);
  EXPECT_EQ(per_ns["viewpoint_weights"], 2);
  for (const visualization_msgs::Marker& m : msg.markers) {
    if (m.ns == "viewpoint_information" && m.id == 0) {
      EXPECT_EQ(m.text, "1: 12.5 nats");
    }
    if (m.ns == "viewpoint_poses" && m.id == 1) {
      EXPECT_DOUBLE_EQ(m.pose.position.x, 2.9);
    }
    if (m.ns != "viewpoint_weights") continue;
    // One cube per cell of G(X), the heaviest at full opacity, all in the grid.
    std::map<std::pair<int, int>, double> cells;
    for (const WeightedViewpoint& w : alphas[m.id]) cells[{w.x, w.y}] += w.alpha;
    ASSERT_EQ(m.points.size(), cells.size());
    ASSERT_EQ(m.colors.size(), cells.size());
    double top = 0.0, sum = 0.0;
    for (const auto& [cell, alpha] : cells) top = std::max(top, alpha), sum += alpha;
    EXPECT_NEAR(sum, 1.0, 1e-9);  // alpha is a convex combination (5.13)
    float brightest = 0.0f;
    for (const std_msgs::ColorRGBA& c : m.colors) brightest = std::max(brightest, c.a);
    EXPECT_FLOAT_EQ(brightest, 1.0f);
    // The cell under the pose carries the most weight (delta = 0 there for its heading).
    int px, py;
    ASSERT_TRUE(viewpoints.cellOf(poses[m.id].translation().x(), poses[m.id].translation().y(), px, py));
    EXPECT_DOUBLE_EQ(cells[std::make_pair(px, py)], top);
    for (const geometry_msgs::Point& p : m.points) EXPECT_DOUBLE_EQ(p.z, 0.05);
  }
}

TEST(ViewpointMessages, DiagnosticsListTheObjectivePerIteration) {
  ViewpointOptimization r;
  r.objective = {10.0, 11.5, 11.75};
  r.iterations = 2;
  r.evaluation.information = 12.0;
  r.evaluation.collision = -0.01;
  r.evaluation.overlap = 0.24;
  const diagnostic_msgs::DiagnosticStatus status = optimizationStatus(r, 42.0);
  std::map<std::string, std::string> values;
  for (const diagnostic_msgs::KeyValue& kv : status.values) values[kv.key] = kv.value;
  EXPECT_EQ(values["iterations"], "2");
  EXPECT_EQ(values["objective"], "10 11.5 11.75");
  EXPECT_EQ(values["objective_initial"], "10");
  EXPECT_EQ(values["objective_final"], "11.75");
  EXPECT_EQ(values["information"], "12");
  EXPECT_EQ(values["collision"], "-0.01");
  EXPECT_EQ(values["overlap"], "0.24");
  EXPECT_EQ(values["optimize_ms"], "42");
}

}  // namespace
}  // namespace roam
