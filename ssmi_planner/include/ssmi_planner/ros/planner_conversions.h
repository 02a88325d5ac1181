#ifndef SSMI_PLANNER_ROS_PLANNER_CONVERSIONS_H
#define SSMI_PLANNER_ROS_PLANNER_CONVERSIONS_H

#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "semantic_octomap/grid_projection.h"
#include "ssmi_planner/exploration_planner.h"
#include "ssmi_planner/planar_pose.h"

namespace roam {

/// Planar poses as a nav_msgs/Path (z = 0, orientation about z).
nav_msgs::Path toPathMsg(const std::vector<PlanarPose>& poses, const std::string& frame, const ros::Time& stamp);
/// The planar poses of a path (yaw from each orientation). Throws std::invalid_argument
/// on non-finite positions or orientations that are not unit quaternions.
std::vector<PlanarPose> fromPathMsg(const nav_msgs::Path& path);

/// A nav_msgs/OccupancyGrid (axis-aligned: origin without rotation) as the planner's
/// grid; cells other than -1 / 0 / 100 are read as occupied from 50 on, free below.
/// Throws std::invalid_argument when the sizes disagree or the origin is rotated.
OccupancyGrid2D gridFromMsg(const nav_msgs::OccupancyGrid& msg);

/// A MarkerArray whose first marker (DELETEALL, in `frame` at `stamp`) removes what the
/// topic showed before, so markers of a shorter list do not linger in rviz.
visualization_msgs::MarkerArray replacingMarkerArray(const std::string& frame, const ros::Time& stamp);

/// rviz markers of the scored frontiers of `plan` on `grid`: the cells of each (the
/// chosen one green, others orange, brighter for higher scores) at height z, and its
/// score as text above its centroid.
visualization_msgs::MarkerArray frontierMarkers(const ExplorationPlan& plan, const OccupancyGrid2D& grid,
                                                const std::string& frame, const ros::Time& stamp, double z);

}  // namespace roam

#endif
