#include "ssmi_planner/ros/planner_params.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace roam {

namespace {

[[noreturn]] void bad(const std::string& param, const std::string& why) {
  throw std::invalid_argument("parameter ~" + param + ": " + why);
}

}  // namespace

ExplorationSupervisorOptions supervisorOptionsFromRos(const ros::NodeHandle& nh) {
  ExplorationSupervisorOptions o;
  ExplorationOptions& e = o.exploration;
  std::string objective;
  nh.param("objective", objective, std::string("ssmi"));
  try {
    e.objective = explorationObjectiveFromString(objective);
  } catch (const std::invalid_argument& error) {
    bad("objective", error.what());
  }
  nh.param("frontier_min_cells", e.frontiers.min_cells, e.frontiers.min_cells);
  if (e.frontiers.min_cells < 1) bad("frontier_min_cells", "must be at least 1");
  nh.param("robot_radius", e.path.robot_radius, e.path.robot_radius);
  if (!(e.path.robot_radius >= 0.0)) bad("robot_radius", "must not be negative");
  nh.param("pose_spacing", e.pose_spacing, e.pose_spacing);
  if (!(e.pose_spacing > 0.0)) bad("pose_spacing", "must be positive");
  nh.param("terminal_cost", e.terminal_cost, e.terminal_cost);
  if (!(e.terminal_cost > 0.0)) bad("terminal_cost", "must be positive (it keeps the score finite)");
  e.min_goal_distance = 0.8;
  nh.param("min_goal_distance", e.min_goal_distance, e.min_goal_distance);
  if (!(e.min_goal_distance >= 0.0)) bad("min_goal_distance", "must not be negative");
  nh.param("shared_near_range", e.shared_near_range, e.shared_near_range);
  if (!(e.shared_near_range >= 0.0)) bad("shared_near_range", "must not be negative");
  o.footprint_radius = e.path.robot_radius;
  nh.param("footprint_radius", o.footprint_radius, o.footprint_radius);
  if (!(o.footprint_radius >= 0.0)) bad("footprint_radius", "must not be negative");
  nh.param("look_around_spacing", o.look_around_spacing, o.look_around_spacing);
  if (!(o.look_around_spacing > 0.0)) bad("look_around_spacing", "must be positive");
  nh.param("look_around_steps", o.look_around_steps, o.look_around_steps);
  if (o.look_around_steps < 1) bad("look_around_steps", "must be at least 1");
  nh.param("give_up_after", o.give_up_after, o.give_up_after);
  if (!(o.give_up_after >= 0.0)) bad("give_up_after", "must not be negative");
  nh.param("max_approach_distance", e.max_approach_distance, e.max_approach_distance);
  if (!(e.max_approach_distance >= 0.0)) bad("max_approach_distance", "must not be negative");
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
      if (!(fov > 0.0 && fov < M_PI)) bad("camera_fov", "must be in (0, pi)");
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
    bad("sensor_*", e.what());
  }
  bad("sensor_type", "'pinhole' or 'lidar', got '" + type + "'");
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
  try {
    o.validate();
  } catch (const std::invalid_argument& e) {
    bad(std::string(e.what()).substr(0, std::string(e.what()).find(' ')), e.what());
  }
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
    bad("mode", error.what());
  }
  try {
    info.objective = rayObjectiveFromString(objective);
  } catch (const std::invalid_argument& error) {
    bad("information_objective", error.what());
  }
  nh.param("num_orientations", info.num_orientations, info.num_orientations);
  if (info.num_orientations < 1) bad("num_orientations", "must be at least 1");
  nh.param("planar_rays", info.planar_rays, info.planar_rays);
  if (info.planar_rays < 1) bad("planar_rays", "must be at least 1");
  nh.param("planar_fov", info.planar_fov, info.planar_fov);
  if (!(info.planar_fov > 0.0 && info.planar_fov <= 2.0 * M_PI)) bad("planar_fov", "must lie in (0, 2 pi]");
  nh.param("planar_range", info.planar_range, info.planar_range);
  if (!(info.planar_range > 0.0) || !std::isfinite(info.planar_range)) bad("planar_range", "must be positive");
  if (info.mode == ViewpointMode::kExp3d) info.pattern = sensorPatternFromRos(nh);

  ViewpointObjectiveOptions& f = o.objective;
  nh.param("xi_max", f.weights.xi_max, f.weights.xi_max);
  if (!(f.weights.xi_max > 0.0) || !std::isfinite(f.weights.xi_max)) bad("xi_max", "must be positive");
  std::vector<double> gamma(f.weights.gamma.data(), f.weights.gamma.data() + 6);
  nh.param("gamma", gamma, gamma);
  if (gamma.size() != 6) bad("gamma", "must hold 6 values, diag(Gamma) on [rho_x, rho_y, rho_z, theta_x, theta_y, theta_z]");
  f.weights.gamma = Eigen::Map<const se3::Vector6d>(gamma.data());
  if (!(f.weights.gamma.minCoeff() > 0.0) || !f.weights.gamma.allFinite()) bad("gamma", "must be positive");
  nh.param("collision_weight", f.collision_weight, f.collision_weight);
  if (!(f.collision_weight >= 0.0)) bad("collision_weight", "must not be negative");
  nh.param("overlap_weight", f.overlap_weight, f.overlap_weight);
  if (!(f.overlap_weight >= 0.0)) bad("overlap_weight", "must not be negative");
  nh.param("fov_diameter", f.fov_diameter, f.fov_diameter);
  if (!(f.fov_diameter >= 0.0)) bad("fov_diameter", "must not be negative");

  nh.param("max_iterations", o.max_iterations, o.max_iterations);
  if (o.max_iterations < 0) bad("max_iterations", "must not be negative");
  nh.param("step_size", o.step_size, o.step_size);
  if (!(o.step_size > 0.0)) bad("step_size", "must be positive");
  nh.param("min_improvement", o.min_improvement, o.min_improvement);
  if (!(o.min_improvement >= 0.0)) bad("min_improvement", "must not be negative");
  nh.param("max_step", o.max_step, o.max_step);
  if (!(o.max_step > 0.0)) bad("max_step", "must be positive");
  nh.param("max_halvings", o.max_halvings, o.max_halvings);
  if (o.max_halvings < 0) bad("max_halvings", "must not be negative");
  return o;
}

ViewpointPathOptions viewpointPathOptionsFromRos(const ros::NodeHandle& nh) {
  ViewpointPathOptions o;
  nh.param("robot_radius", o.path.robot_radius, o.path.robot_radius);
  if (!(o.path.robot_radius >= 0.0)) bad("robot_radius", "must not be negative");
  nh.param("max_shift", o.max_shift, o.max_shift);
  if (!(o.max_shift >= 0.0) || !std::isfinite(o.max_shift)) bad("max_shift", "must be finite and not negative");
  return o;
}

}  // namespace roam
