#ifndef SSMI_PLANNER_ROS_VIEWPOINT_MESSAGES_H
#define SSMI_PLANNER_ROS_VIEWPOINT_MESSAGES_H

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <geometry_msgs/PoseArray.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "ssmi_planner/viewpoint_optimizer.h"

namespace roam {

/// Base poses (map frame) as a geometry_msgs/PoseArray.
geometry_msgs::PoseArray toPoseArray(const std::vector<Eigen::Isometry3d>& poses, const std::string& frame,
                                     const ros::Time& stamp);

/// rviz markers of an Alg. 4 result: per pose i an arrow (ns "viewpoint_poses", id i)
/// with its interpolated information I~ (5.4) as text ("viewpoint_information"), and its
/// neighbourhood G(X) as cubes on the viewpoint cells at height z ("viewpoint_weights"),
/// each shaded by the weights alpha_V (5.13) of its orientations summed, relative to the
/// pose's heaviest cell. weights[i] are pose i's (ViewpointWeights::weights); a DELETEALL
/// first clears the previous plan.
visualization_msgs::MarkerArray viewpointMarkers(const std::vector<Eigen::Isometry3d>& poses,
                                                 const std::vector<std::vector<WeightedViewpoint>>& weights,
                                                 const TrajectoryEvaluation& evaluation, const ViewpointGrid& grid,
                                                 const std::string& frame, const ros::Time& stamp, double z);

/// What one Alg. 4 run did, as the values of a diagnostic status: `iterations`,
/// `objective` (f after 0 .. iterations accepted steps, space separated), and
/// `objective_initial`, `objective_final`, `information`, `collision`, `overlap` (the
/// terms of (5.12) at the result), `optimize_ms`. The caller names the status.
diagnostic_msgs::DiagnosticStatus optimizationStatus(const ViewpointOptimization& result, double optimize_ms);

}  // namespace roam

#endif
