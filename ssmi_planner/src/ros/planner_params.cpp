#include "ssmi_planner/ros/planner_params.h"

#include <stdexcept>
#include <string>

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

}  // namespace roam
