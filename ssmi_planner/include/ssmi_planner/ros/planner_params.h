#ifndef SSMI_PLANNER_ROS_PLANNER_PARAMS_H
#define SSMI_PLANNER_ROS_PLANNER_PARAMS_H

#include <ros/node_handle.h>

#include "ssmi_planner/exploration_supervisor.h"
#include "ssmi_planner/pure_pursuit.h"
#include "ssmi_planner/recent_obstacles.h"
#include "ssmi_planner/sensor_pattern.h"
#include "ssmi_planner/viewpoint_optimizer.h"
#include "ssmi_planner/viewpoint_path.h"

namespace roam {

// Readers of the planner nodelets' private parameters; each throws
// std::invalid_argument naming the parameter when one is malformed or out of range.

/// ~squeeze_radius (default 0: off; at most `robot_radius`): GridPathOptions::squeeze_radius.
double squeezeRadiusFromRos(const ros::NodeHandle& private_nh, double robot_radius);

/// ~objective ("ssmi" | "fsmi" | "frontier"), ~frontier_min_cells, ~robot_radius,
/// ~squeeze_radius, ~pose_spacing, ~terminal_cost, ~min_goal_distance, ~shared_near_range,
/// ~max_approach_distance, ~footprint_radius (default: ~robot_radius),
/// ~look_around_spacing, ~look_around_steps, ~give_up_after.
ExplorationSupervisorOptions supervisorOptionsFromRos(const ros::NodeHandle& private_nh);

/// The rays a candidate viewpoint observes (in the camera's optical frame):
/// ~sensor_type "pinhole" (~camera_width, ~camera_height, ~camera_fov [rad, horizontal],
/// ~pattern_columns, ~pattern_rows) or "lidar" (~lidar_beams, ~lidar_fov, ~lidar_rings,
/// ~lidar_min_elevation, ~lidar_max_elevation), both with ~sensor_max_range.
SensorPattern sensorPatternFromRos(const ros::NodeHandle& private_nh);

/// ~lookahead, ~max_linear_speed, ~max_angular_speed, ~rotate_in_place_angle,
/// ~angular_gain, ~slow_down_distance, ~min_linear_speed, ~goal_tolerance, ~yaw_tolerance.
PurePursuitOptions purePursuitOptionsFromRos(const ros::NodeHandle& private_nh);

/// The follower's obstacle layer: ~obstacle_min_z, ~obstacle_max_z, ~obstacle_max_range,
/// ~obstacle_min_range, ~obstacle_lifetime, ~obstacle_min_scans, ~obstacle_vote_window
/// (RecentObstaclesOptions without the prefix).
RecentObstaclesOptions recentObstaclesOptionsFromRos(const ros::NodeHandle& private_nh);

/// Alg. 4: ~mode ("exp2d" | "exp3d"), ~information_objective ("ssmi" | "fsmi"),
/// ~num_orientations, Exp-2D's fan ~planar_rays, ~planar_fov, ~planar_range; for Exp-3D
/// the rays of sensorPatternFromRos (the mount, base_T_sensor, is the caller's); the
/// objective ~xi_max, ~gamma (6 values, [rho; theta]), ~collision_weight,
/// ~overlap_weight, ~fov_diameter; the ascent ~max_iterations, ~step_size,
/// ~min_improvement, ~max_step, ~max_halvings. Defaults: Sec. 5.5 (the library's).
ViewpointOptimizerOptions viewpointOptimizerOptionsFromRos(const ros::NodeHandle& private_nh);

/// ~robot_radius, ~squeeze_radius, ~max_shift: the follower's path through the optimised viewpoints.
ViewpointPathOptions viewpointPathOptionsFromRos(const ros::NodeHandle& private_nh);

}  // namespace roam

#endif
