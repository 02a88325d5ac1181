// Path, grid and marker conversions of the planner nodelets (no roscore needed).
#include <gtest/gtest.h>

#include "ssmi_planner/ros/planner_conversions.h"

namespace roam {
namespace {

TEST(PlannerConversions, PathsRoundTrip) {
  const std::vector<PlanarPose> poses = {{0.0, 0.0, 0.0}, {1.0, -2.0, 3.0}, {2.5, 0.5, -1.2}, {0, 0, M_PI}};
  const nav_msgs::Path msg = toPathMsg(poses, "world", ros::Time(12.5));
  EXPECT_EQ(msg.header.frame_id, "world");
  ASSERT_EQ(msg.poses.size(), poses.size());
  const std::vector<PlanarPose> back = fromPathMsg(msg);
  for (size_t i = 0; i < poses.size(); ++i) {
    EXPECT_NEAR(back[i].x, poses[i].x, 1e-12);
    EXPECT_NEAR(back[i].y, poses[i].y, 1e-12);
    EXPECT_NEAR(wrapAngle(back[i].yaw - poses[i].yaw), 0.0, 1e-9);
  }
}

TEST(PlannerConversions, BadPathsAreRejected) {
  nav_msgs::Path msg = toPathMsg({{0, 0, 0}, {1, 0, 0}}, "world", ros::Time(1));
  msg.poses[1].pose.position.x = std::nan("");
  EXPECT_THROW(fromPathMsg(msg), std::invalid_argument);
  msg = toPathMsg({{0, 0, 0}}, "world", ros::Time(1));
  msg.poses[0].pose.orientation.w = 0.0;  // all-zero quaternion
  EXPECT_THROW(fromPathMsg(msg), std::invalid_argument);
}

TEST(PlannerConversions, GridsKeepTheirCellsAndRejectBadSizes) {
  nav_msgs::OccupancyGrid msg;
  msg.info.resolution = 0.2f;
  msg.info.width = 3;
  msg.info.height = 2;
  msg.info.origin.position.x = -1.0;
  msg.info.origin.position.y = 2.0;
  msg.info.origin.orientation.w = 1.0;
  msg.data = {-1, 0, 100, 30, 70, 0};
  const OccupancyGrid2D g = gridFromMsg(msg);
  EXPECT_EQ(g.width, 3);
  EXPECT_EQ(g.at(0, 0), OccupancyGrid2D::kUnknown);
  EXPECT_EQ(g.at(2, 0), OccupancyGrid2D::kOccupied);
  EXPECT_EQ(g.at(0, 1), OccupancyGrid2D::kFree);      // 30: below 50
  EXPECT_EQ(g.at(1, 1), OccupancyGrid2D::kOccupied);  // 70
  int cx, cy;
  ASSERT_TRUE(g.cellOf(-0.5, 2.3, cx, cy));
  EXPECT_EQ(cx, 2);
  EXPECT_EQ(cy, 1);
  msg.data.pop_back();
  EXPECT_THROW(gridFromMsg(msg), std::invalid_argument);
  msg.data.push_back(0);
  msg.info.origin.orientation.z = 0.3;
  EXPECT_THROW(gridFromMsg(msg), std::invalid_argument);
  msg.info.origin.orientation.z = 0.0;
  msg.info.resolution = 0.0f;
  EXPECT_THROW(gridFromMsg(msg), std::invalid_argument);
}

TEST(PlannerConversions, FrontierMarkersShowEveryCandidate) {
  OccupancyGrid2D grid;
  grid.resolution = 0.5;
  grid.width = grid.height = 10;
  grid.cells.assign(100, OccupancyGrid2D::kFree);
  ExplorationPlan plan;
  for (int i = 0; i < 2; ++i) {
    ExplorationCandidate c;
    c.frontier.cells = {{i, 0}, {i, 1}, {i, 2}};
    c.frontier.centroid = Eigen::Vector2d(0.25 + 0.5 * i, 0.75);
    c.frontier.goal = Eigen::Vector2i(i, 1);
    c.score = 1.0 + i;
    plan.candidates.push_back(c);
  }
  plan.best = 1;
  const visualization_msgs::MarkerArray m = frontierMarkers(plan, grid, "world", ros::Time(1), 0.05);
  ASSERT_EQ(m.markers.size(), 1u + 2u * 2u);  // DELETEALL, then cells and score per frontier
  EXPECT_EQ(m.markers[0].action, visualization_msgs::Marker::DELETEALL);
  EXPECT_EQ(m.markers[1].points.size(), 3u);
  EXPECT_NEAR(m.markers[1].points[2].y, 1.25, 1e-12);  // centre of cell (0, 2)
  EXPECT_EQ(m.markers[4].text, "2");
  EXPECT_GT(m.markers[3].color.g, 0.9f);  // the chosen frontier is green
}

}  // namespace
}  // namespace roam
