#include "ssmi_planner/ros/planner_params.h"
#include "semantic_octomap/ros/param_checks.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace roam {

double squeezeRadiusFromRos(const ros::NodeHandle& nh, double robot_radius) {
  const double squeeze = nonNegativeParam(nh, "squeeze_radius", 0.0);
  if (squeeze > robot_radius) badParam("squeeze_radius", "must not exceed ~robot_radius");
  return squeeze;
}

ExplorationSupervisorOptions supervisorOptionsFromRos(const ros::NodeHandle& nh) {
  ExplorationSupervisorOptions o;
  ExplorationOptions& e = o.exploration;
  std::string objective;
  nh.param("objective", objective, std::string("ssmi"));
  try {
    e.objective = explorationObjectiveFromString(objective);
  } catch (const std::invalid_argument& error) {
    badParam("objective", error.what());
  }
  e.frontiers.min_cells = intParamAtLeast(nh, "frontier_min_cells", e.frontiers.min_cells, 1);
  e.path.robot_radius = nonNegativeParam(nh, "robot_radius", e.path.robot_radius);
  e.path.squeeze_radius = squeezeRadiusFromRos(nh, e.path.robot_radius);
  e.pose_spacing = positiveParam(nh, "pose_spacing", e.pose_spacing);
  nh.param("terminal_cost", e.terminal_cost, e.terminal_cost);
  if (!(e.terminal_cost > 0.0)) badParam("terminal_cost", "must be positive (it keeps the score finite)");
  e.min_goal_distance = 0.8;
  e.min_goal_distance = nonNegativeParam(nh, "min_goal_distance", e.min_goal_distance);
  e.shared_near_range = nonNegativeParam(nh, "shared_near_range", e.shared_near_range);
  o.footprint_radius = e.path.robot_radius;
  o.footprint_radius = nonNegativeParam(nh, "footprint_radius", o.footprint_radius);
  o.look_around_spacing = positiveParam(nh, "look_around_spacing", o.look_around_spacing);
  o.look_around_steps = intParamAtLeast(nh, "look_around_steps", o.look_around_steps, 1);
  o.give_up_after = nonNegativeParam(nh, "give_up_after", o.give_up_after);
  e.max_approach_distance = nonNegativeParam(nh, "max_approach_distance", e.max_approach_distance);
  return o;
}

SensorPattern sensorPatternFromRos(const ros::NodeHandle& nh) {
  std::string type;
  double max_range = 10.0;
  nh.param("sensor_type", type, std::string("pinhole"));
  nh.param("sensor_max_range", max_range, max_range);
  try {
    if (type == "pinhole") {
      int width = 160, height = 120, columns = 32, rows = 24;
      double fov = 1.5184;  // 87 degrees, the simulated camera's
      nh.param("camera_width", width, width);
      nh.param("camera_height", height, height);
      nh.param("camera_fov", fov, fov);
      nh.param("pattern_columns", columns, columns);
      nh.param("pattern_rows", rows, rows);
      if (!(fov > 0.0 && fov < M_PI)) badParam("camera_fov", "must be in (0, pi)");
      const double f = 0.5 * width / std::tan(0.5 * fov);
      return SensorPattern::pinhole(width, height, f, f, 0.5 * width, 0.5 * height, columns, rows, max_range);
    }
    if (type == "lidar") {
      int beams = 360, rings = 1;
      double fov = 2 * M_PI, min_elevation = 0.0, max_elevation = 0.0;
      nh.param("lidar_beams", beams, beams);
      nh.param("lidar_fov", fov, fov);
      nh.param("lidar_rings", rings, rings);
      nh.param("lidar_min_elevation", min_elevation, min_elevation);
      nh.param("lidar_max_elevation", max_elevation, max_elevation);
      return SensorPattern::lidar(beams, fov, rings, min_elevation, max_elevation, max_range);
    }
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).rfind("parameter ~", 0) == 0) throw;
    badParam("sensor_*", e.what());
  }
  badParam("sensor_type", "'pinhole' or 'lidar', got '" + type + "'");
}

PurePursuitOptions purePursuitOptionsFromRos(const ros::NodeHandle& nh) {
  PurePursuitOptions o;
  nh.param("lookahead", o.lookahead, o.lookahead);
  nh.param("max_linear_speed", o.max_linear_speed, o.max_linear_speed);
  nh.param("max_angular_speed", o.max_angular_speed, o.max_angular_speed);
  nh.param("rotate_in_place_angle", o.rotate_in_place_angle, o.rotate_in_place_angle);
  nh.param("angular_gain", o.angular_gain, o.angular_gain);
  nh.param("slow_down_distance", o.slow_down_distance, o.slow_down_distance);
  nh.param("min_linear_speed", o.min_linear_speed, o.min_linear_speed);
  nh.param("goal_tolerance", o.goal_tolerance, o.goal_tolerance);
  nh.param("yaw_tolerance", o.yaw_tolerance, o.yaw_tolerance);
  nh.param("close_tracking_poses", o.close_tracking_poses, o.close_tracking_poses);
  validateAsParams(o, "");
  return o;
}

RecentObstaclesOptions recentObstaclesOptionsFromRos(const ros::NodeHandle& nh) {
  RecentObstaclesOptions o;
  nh.param("obstacle_min_z", o.min_z, o.min_z);
  nh.param("obstacle_max_z", o.max_z, o.max_z);
  nh.param("obstacle_max_range", o.max_range, o.max_range);
  nh.param("obstacle_min_range", o.min_range, o.min_range);
  nh.param("obstacle_lifetime", o.lifetime, o.lifetime);
  nh.param("obstacle_min_scans", o.min_scans, o.min_scans);
  nh.param("obstacle_vote_window", o.vote_window, o.vote_window);
  validateAsParams(o, "obstacle_");
  return o;
}

ViewpointOptimizerOptions viewpointOptimizerOptionsFromRos(const ros::NodeHandle& nh) {
  ViewpointOptimizerOptions o;
  ViewpointInformationOptions& info = o.information;
  std::string mode, objective;
  nh.param("mode", mode, std::string("exp2d"));
  nh.param("information_objective", objective, std::string("ssmi"));
  try {
    info.mode = viewpointModeFromString(mode);
  } catch (const std::invalid_argument& error) {
    badParam("mode", error.what());
  }
  try {
    info.objective = rayObjectiveFromString(objective);
  } catch (const std::invalid_argument& error) {
    badParam("information_objective", error.what());
  }
  info.num_orientations = intParamAtLeast(nh, "num_orientations", info.num_orientations, 1);
  info.planar_rays = intParamAtLeast(nh, "planar_rays", info.planar_rays, 1);
  nh.param("planar_fov", info.planar_fov, info.planar_fov);
  if (!(info.planar_fov > 0.0 && info.planar_fov <= 2.0 * M_PI)) badParam("planar_fov", "must lie in (0, 2 pi]");
  nh.param("planar_range", info.planar_range, info.planar_range);
  if (!(info.planar_range > 0.0) || !std::isfinite(info.planar_range)) badParam("planar_range", "must be positive");
  if (info.mode == ViewpointMode::kExp3d) info.pattern = sensorPatternFromRos(nh);

  ViewpointObjectiveOptions& f = o.objective;
  nh.param("xi_max", f.weights.xi_max, f.weights.xi_max);
  if (!(f.weights.xi_max > 0.0) || !std::isfinite(f.weights.xi_max)) badParam("xi_max", "must be positive");
  std::vector<double> gamma(f.weights.gamma.data(), f.weights.gamma.data() + 6);
  nh.param("gamma", gamma, gamma);
  if (gamma.size() != 6) badParam("gamma", "must hold 6 values, diag(Gamma) on [rho_x, rho_y, rho_z, theta_x, theta_y, theta_z]");
  f.weights.gamma = Eigen::Map<const se3::Vector6d>(gamma.data());
  if (!(f.weights.gamma.minCoeff() > 0.0) || !f.weights.gamma.allFinite()) badParam("gamma", "must be positive");
  f.collision_weight = nonNegativeParam(nh, "collision_weight", f.collision_weight);
  f.overlap_weight = nonNegativeParam(nh, "overlap_weight", f.overlap_weight);
  f.fov_diameter = nonNegativeParam(nh, "fov_diameter", f.fov_diameter);

  o.max_iterations = intParamAtLeast(nh, "max_iterations", o.max_iterations, 0);
  o.step_size = positiveParam(nh, "step_size", o.step_size);
  o.min_improvement = nonNegativeParam(nh, "min_improvement", o.min_improvement);
  o.max_step = positiveParam(nh, "max_step", o.max_step);
  o.max_halvings = intParamAtLeast(nh, "max_halvings", o.max_halvings, 0);
  return o;
}

ViewpointPathOptions viewpointPathOptionsFromRos(const ros::NodeHandle& nh) {
  ViewpointPathOptions o;
  o.path.robot_radius = nonNegativeParam(nh, "robot_radius", o.path.robot_radius);
  o.path.squeeze_radius = squeezeRadiusFromRos(nh, o.path.robot_radius);
  nh.param("max_shift", o.max_shift, o.max_shift);
  if (!(o.max_shift >= 0.0) || !std::isfinite(o.max_shift)) badParam("max_shift", "must be finite and not negative");
  return o;
}

}  // namespace roam
