// roam/ViewpointOptimizer: refines the planner's frontier path by gradient ascent on
// SE(3) (Alg. 4, Sec. 5.5: the frontier path is the initial trajectory) and hands the
// follower a path through the optimised viewpoints (A* from each to the next, Sec. 6.6.1).
// A thin adapter around roam_viewpoint_optimizer's ViewpointOptimizer and
// pathThroughViewpoints: it reads the robot's map like roam/SsmiPlanner (the mapping
// nodelet's tree itself in one nodelet manager, else a copy from the map topic), under
// the read lock only while Alg. 4 runs.
//
// The follower's path carries the stamp of the frontier path it came from, so that the
// follower's status (REACHED / BLOCKED of that stamp) still answers the planner. When
// nothing can be optimised (no map yet, a turn on the spot, no reachable viewpoint) the
// frontier path goes to the follower as it is: the planner's decision is never lost.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseArray.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include "semantic_octomap/ros/input_diagnostics.h"
#include "semantic_octomap/ros/mapping_params.h"
#include "semantic_octomap/ros/semantic_map_source.h"
#include "ssmi_planner/robot_trail.h"
#include "ssmi_planner/ros/planner_conversions.h"
#include "ssmi_planner/ros/planner_params.h"
#include "ssmi_planner/ros/viewpoint_messages.h"
#include "ssmi_planner/viewpoint_optimizer.h"
#include "ssmi_planner/viewpoint_path.h"
#include "semantic_octomap/ros/param_checks.h"

namespace roam {

/// [m] viewpoint markers are drawn just above the ground (z = 0 of a ground robot's world).
constexpr double kMarkerHeight = 0.05;

class ViewpointOptimizerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    MapperDescription mapper;
    try {
      readParams(pnh);
      mapper = mapperDescriptionFromRos(nh, pnh);
      projection_ = mapper.projection;
      options_.information.band = projection_;
      optimizer_ = std::make_unique<ViewpointOptimizer>(options_);
      weights_ = ViewpointWeights(options_.objective.weights);
    } catch (const std::invalid_argument& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
    // Exp-2D neglects the sensor's offset on the base (viewpoint_information.h); Exp-3D
    // casts from the sensor, so it waits for its mount from tf.
    if (options_.information.mode == ViewpointMode::kExp3d)
      tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh);
    input_diagnostics_ = std::make_unique<InputDiagnostics>(nh, "roam/ViewpointOptimizer", robot_id_, 5.0);
    map_source_ = std::make_unique<SemanticMapSource>(nh, mapper.map_topic, mapper.map_options, input_diagnostics_.get());

    path_pub_ = nh.advertise<nav_msgs::Path>("planned_path", 1, true);
    viewpoints_pub_ = nh.advertise<geometry_msgs::PoseArray>("optimized_viewpoints", 1, true);
    diagnostics_pub_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("viewpoint_diagnostics", 5, true);
    markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("viewpoint_markers", 1, true);
    frontier_sub_ = nh.subscribe("frontier_path", 1, &ViewpointOptimizerNodelet::onFrontierPath, this);
    NODELET_INFO("viewpoint optimiser of '%s': %s, T = %d, xi_max %.2f, gamma_c %.3g, gamma_q %.3g, map '%s'; "
                 "optimises '%s' into '%s'",
                 robot_id_.c_str(), options_.information.mode == ViewpointMode::kExp2d ? "exp2d" : "exp3d",
                 num_poses_, options_.objective.weights.xi_max, options_.objective.collision_weight,
                 options_.objective.overlap_weight, map_source_->topic().c_str(),
                 frontier_sub_.getTopic().c_str(), path_pub_.getTopic().c_str());
  }

  void readParams(ros::NodeHandle& pnh) {
    const std::string ns = namespaceRobotId(getNodeHandle());
    pnh.param("robot_id", robot_id_, ns);
    pnh.param("world_frame", world_frame_, std::string("world"));
    pnh.param("base_frame", base_frame_, robot_id_ + "/base_link");
    pnh.param("sensor_frame", sensor_frame_, robot_id_ + "/camera");
    num_poses_ = intParamAtLeast(pnh, "num_poses", num_poses_, 1);
    min_path_length_ = nonNegativeParam(pnh, "min_path_length", min_path_length_);
    options_ = viewpointOptimizerOptionsFromRos(pnh);
    path_options_ = viewpointPathOptionsFromRos(pnh);
    double footprint = path_options_.path.robot_radius;
    footprint = nonNegativeParam(pnh, "footprint_radius", footprint);
    trail_ = RobotTrail(footprint);
  }


  // --- the frontier path -------------------------------------------------------------

  void onFrontierPath(const nav_msgs::PathConstPtr& msg) {
    if (msg->poses.empty()) {
      // The planner stops the robot (exploration done, or waiting for the map).
      if (log_throttle_.shouldLog("empty"))
        NODELET_INFO("empty frontier path: nothing to optimise, passed on so the follower stops");
      passOn(*msg, "empty frontier path", diagnostic_msgs::DiagnosticStatus::OK);
      return;
    }
    if (msg->header.frame_id != world_frame_) {
      if (input_diagnostics_->dropped("frontier_path", "frame not ~world_frame"))
        NODELET_ERROR("frontier path dropped: it is in frame '%s', the map is in '%s'", msg->header.frame_id.c_str(),
                      world_frame_.c_str());
      return;
    }
    std::vector<PlanarPose> frontier;
    try {
      frontier = fromPathMsg(*msg);
    } catch (const std::invalid_argument& e) {
      if (input_diagnostics_->dropped("frontier_path", e.what())) NODELET_ERROR("frontier path dropped: %s", e.what());
      return;
    }
    input_diagnostics_->accepted("frontier_path");
    // The planner's path starts at the robot (ExplorationSupervisor::decide): the ground
    // under its footprint is free, though a camera looking ahead may not have seen it.
    trail_.add(frontier.front().position());
    std::vector<Eigen::Vector2d> positions;
    double length = 0.0;
    for (const PlanarPose& p : frontier) {
      if (!positions.empty()) length += (p.position() - positions.back()).norm();
      positions.push_back(p.position());
    }
    if (length < min_path_length_) {
      passOn(*msg, "a turn on the spot (path shorter than ~min_path_length)", diagnostic_msgs::DiagnosticStatus::OK);
      return;
    }
    const std::shared_ptr<const SharedSemanticMap> map = map_source_->map();
    if (!map) {
      if (log_throttle_.shouldLog("map"))
        NODELET_WARN("no map on '%s' yet: the frontier path goes to the follower unoptimised",
                     map_source_->topic().c_str());
      passOn(*msg, "no map yet", diagnostic_msgs::DiagnosticStatus::WARN);
      return;
    }
    if (!sensorMount()) {
      passOn(*msg, "no sensor mount from tf yet (Exp-3D)", diagnostic_msgs::DiagnosticStatus::WARN);
      return;
    }
    optimize(*msg, frontier, positions, length, map);
  }

  void optimize(const nav_msgs::Path& msg, const std::vector<PlanarPose>& frontier,
                const std::vector<Eigen::Vector2d>& positions, double frontier_length,
                const std::shared_ptr<const SharedSemanticMap>& map) {
    const ros::WallTime start = ros::WallTime::now();
    OccupancyGrid2D grid;
    ViewpointOptimization result;
    try {
      // INITPATH (Alg. 4 line 4): T poses along the frontier path.
      const std::vector<Eigen::Isometry3d> initial = resamplePath(positions, num_poses_);
      result = map->read([&](const SemanticOcTree& tree) {
        // The cached I(V) stay valid only while the map is unchanged: SharedSemanticMap's
        // version is all a reader learns of the mapper's writes (a new cloud, a reset, a
        // loaded map), so any change drops the whole cache.
        if (map_version_ != map->version() || last_map_.lock() != map) optimizer_->invalidateAll();
        map_version_ = map->version();
        last_map_ = map;
        grid = gridWithPlannerKnowledge(projectToGrid(tree, projection_), trail_, frontier);
        return optimizer_->optimize(tree, grid, initial);
      });
    } catch (const std::exception& e) {
      if (log_throttle_.shouldLog("optimize")) NODELET_ERROR("Alg. 4 failed: %s; the frontier path is passed on", e.what());
      passOn(msg, std::string("Alg. 4 failed: ") + e.what(), diagnostic_msgs::DiagnosticStatus::ERROR);
      return;
    }
    const double optimize_ms = (ros::WallTime::now() - start).toSec() * 1e3;

    const ViewpointPath path = pathThroughViewpoints(grid, frontier.front(), result.poses, path_options_);
    const double path_length = pathLength(path.poses);
    diagnostic_msgs::DiagnosticStatus status = optimizationStatus(result, optimize_ms);
    status.values.push_back(keyValue("viewpoints_visited", std::to_string(path.visited.size())));
    status.values.push_back(keyValue("frontier_length_m", std::to_string(frontier_length)));
    status.values.push_back(keyValue("path_length_m", std::to_string(path_length)));
    viewpoints_pub_.publish(toPoseArray(result.poses, world_frame_, msg.header.stamp));
    publishMarkers(result, msg.header.stamp);
    if (path.poses.empty()) {
      if (log_throttle_.shouldLog("unreachable"))
        NODELET_WARN("none of the %zu optimised viewpoints is reachable: the frontier path goes to the follower",
                     result.poses.size());
      status.level = diagnostic_msgs::DiagnosticStatus::WARN;
      status.message = "no optimised viewpoint is reachable; frontier path passed on";
      publishDiagnostics(status, msg.header.stamp);
      path_pub_.publish(msg);
      return;
    }
    path_pub_.publish(toPathMsg(path.poses, world_frame_, msg.header.stamp));
    status.level = diagnostic_msgs::DiagnosticStatus::OK;
    char text[200];
    std::snprintf(text, sizeof(text),
                  "%zu viewpoints after %d iterations, f %.4g -> %.4g, path of %.1f m through %zu of them (frontier "
                  "path %.1f m)",
                  result.poses.size(), result.iterations, result.objective.front(), result.objective.back(), path_length,
                  path.visited.size(), frontier_length);
    status.message = text;
    publishDiagnostics(status, msg.header.stamp);
    NODELET_INFO("%s (%.0f ms, information %.3g nats)", text, optimize_ms, result.evaluation.information);
  }

  /// Exp-3D: the sensor's pose on the base from tf, once (a fixed mount); the optimiser
  /// is rebuilt with it (its rays are precomputed for the mount).
  bool sensorMount() {
    if (options_.information.mode != ViewpointMode::kExp3d || mount_known_) return true;
    try {
      options_.information.base_T_sensor =
          tf2::transformToEigen(tf_buffer_.lookupTransform(base_frame_, sensor_frame_, ros::Time(0)));
    } catch (const tf2::TransformException& e) {
      if (log_throttle_.shouldLog("mount"))
        NODELET_WARN("no transform from '%s' to the sensor '%s': %s; the frontier path goes to the follower unoptimised",
                     base_frame_.c_str(), sensor_frame_.c_str(), e.what());
      return false;
    }
    optimizer_ = std::make_unique<ViewpointOptimizer>(options_);
    mount_known_ = true;
    return true;
  }

  /// The frontier path to the follower as it is, with a diagnostic saying why.
  void passOn(const nav_msgs::Path& msg, const std::string& why, uint8_t level) {
    path_pub_.publish(msg);
    diagnostic_msgs::DiagnosticStatus status;
    status.level = level;
    status.message = "not optimised: " + why;
    status.values.push_back(keyValue("iterations", "0"));
    publishDiagnostics(status, msg.header.stamp);
  }

  static diagnostic_msgs::KeyValue keyValue(const std::string& key, const std::string& value) {
    diagnostic_msgs::KeyValue kv;
    kv.key = key;
    kv.value = value;
    return kv;
  }

  void publishDiagnostics(diagnostic_msgs::DiagnosticStatus status, const ros::Time& path_stamp) {
    status.name = getName();
    status.hardware_id = robot_id_;
    diagnostic_msgs::DiagnosticArray array;
    array.header.stamp = path_stamp;  // the frontier path's: which plan the status is about
    array.status.push_back(status);
    diagnostics_pub_.publish(array);
  }

  void publishMarkers(const ViewpointOptimization& result, const ros::Time& stamp) {
    // The weights need only the step's viewpoint grid, not the tree (no lock).
    const ViewpointGrid& grid = optimizer_->viewpoints();
    std::vector<std::vector<WeightedViewpoint>> weights;
    for (const Eigen::Isometry3d& X : result.poses) weights.push_back(weights_.weights(X, grid));
    markers_pub_.publish(viewpointMarkers(result.poses, weights, result.evaluation, grid, world_frame_, stamp,
                                          kMarkerHeight));
  }

  // parameters
  std::string robot_id_, world_frame_, base_frame_, sensor_frame_;
  int num_poses_ = 5;  ///< T (Sec. 5.5, DESIGN §4)
  double min_path_length_ = 0.5;
  GridProjectionOptions projection_;
  ViewpointOptimizerOptions options_;
  ViewpointPathOptions path_options_;

  // state (all callbacks run on the nodelet's single-threaded queue)
  std::unique_ptr<ViewpointOptimizer> optimizer_;
  ViewpointWeights weights_{ViewpointWeightOptions()};
  RobotTrail trail_{0.5};
  bool mount_known_ = false;
  std::weak_ptr<const SharedSemanticMap> last_map_;  ///< the map the cache was computed on
  uint64_t map_version_ = 0;
  ReasonThrottle log_throttle_{5.0};
  std::unique_ptr<InputDiagnostics> input_diagnostics_;  ///< on /diagnostics (diagnostics_pub_ reports Alg. 4)

  // ROS
  std::unique_ptr<SemanticMapSource> map_source_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher path_pub_, viewpoints_pub_, diagnostics_pub_, markers_pub_;
  ros::Subscriber frontier_sub_;
};

}  // namespace roam

PLUGINLIB_EXPORT_CLASS(roam::ViewpointOptimizerNodelet, nodelet::Nodelet)
