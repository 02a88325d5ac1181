// roam/SsmiPlanner: single-robot exploration by Alg. 3 (frontiers, A*, SSMI along each
// path, the highest information per metre). A thin adapter around roam_ssmi_planner's
// ExplorationSupervisor: it reads the robot's map (the mapping nodelet's tree itself
// when both run in one nodelet manager, else a copy from the map topic) and pose (tf),
// and plans on ~plan, when the follower reports the goal reached or the path blocked,
// and when the goal it drives to has been seen on the way.
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <roam/FollowerStatus.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_srvs/Trigger.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "semantic_octomap/ros/input_diagnostics.h"
#include "semantic_octomap/ros/mapping_params.h"
#include "semantic_octomap/ros/semantic_map_source.h"
#include "ssmi_planner/exploration_supervisor.h"
#include "ssmi_planner/planar_pose.h"
#include "ssmi_planner/ros/planner_conversions.h"
#include "ssmi_planner/ros/planner_params.h"
#include "semantic_octomap/ros/param_checks.h"

namespace roam {

/// [m] frontier markers are drawn just above the ground (z = 0 of a ground robot's world).
constexpr double kMarkerHeight = 0.05;

class SsmiPlannerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    MapperDescription mapper;
    try {
      readParams(pnh);
      mapper = mapperDescriptionFromRos(nh, pnh);
      projection_ = mapper.projection;
    } catch (const std::invalid_argument& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh);
    diagnostics_ = std::make_unique<InputDiagnostics>(nh, "roam/SsmiPlanner", robot_id_, 5.0);
    map_source_ = std::make_unique<SemanticMapSource>(nh, mapper.map_topic, mapper.map_options, diagnostics_.get());

    path_pub_ = nh.advertise<nav_msgs::Path>("planned_path", 1, true);
    goal_pub_ = nh.advertise<geometry_msgs::PoseStamped>("goal", 1, true);
    frontiers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("frontiers", 1, true);
    done_pub_ = nh.advertise<std_msgs::Bool>("exploration_done", 1, true);
    status_sub_ = nh.subscribe("follower_status", 5, &SsmiPlannerNodelet::onFollowerStatus, this);
    plan_srv_ = pnh.advertiseService("plan", &SsmiPlannerNodelet::onPlanService, this);
    check_timer_ = nh.createWallTimer(ros::WallDuration(check_period_), &SsmiPlannerNodelet::onCheck, this);
    NODELET_INFO("SSMI planner of '%s': objective %s, map '%s', robot radius %.2f m, %zu rays per viewpoint%s",
                 robot_id_.c_str(), objective_name_.c_str(), map_source_->topic().c_str(),
                 supervisor_options_.exploration.path.robot_radius, pattern_.directions.size(),
                 auto_start_ ? ", starts by itself" : ", waits for ~plan");
  }

  void readParams(ros::NodeHandle& pnh) {
    const std::string ns = namespaceRobotId(getNodeHandle());
    pnh.param("robot_id", robot_id_, ns);
    pnh.param("world_frame", world_frame_, std::string("world"));
    pnh.param("base_frame", base_frame_, robot_id_ + "/base_link");
    pnh.param("camera_frame", camera_frame_, robot_id_ + "/camera");
    pnh.param("auto_start", auto_start_, true);
    pnh.param("check_period", check_period_, 1.0);
    if (!(check_period_ > 0.0)) badParam("check_period", "must be positive");
    supervisor_options_ = supervisorOptionsFromRos(pnh);
    pnh.param("objective", objective_name_, std::string("ssmi"));
    pattern_ = sensorPatternFromRos(pnh);
  }


  // --- triggers ----------------------------------------------------------------------

  bool onPlanService(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    res.message = plan("requested on ~plan");
    res.success = res.message.rfind("no plan", 0) != 0;
    return true;
  }

  void onFollowerStatus(const roam::FollowerStatusConstPtr& status) {
    // Bad contacts are dropped, the state they came with still counts.
    const bool finite = std::all_of(status->contacts.begin(), status->contacts.end(),
                                    [](const geometry_msgs::Point& p) { return std::isfinite(p.x) && std::isfinite(p.y); });
    if (status->header.frame_id != world_frame_) {
      if (diagnostics_->dropped("follower_status contacts", "frame not ~world_frame"))
        NODELET_ERROR("follower_status contacts dropped: frame '%s', the planner plans in '%s'",
                      status->header.frame_id.c_str(), world_frame_.c_str());
    } else if (!finite) {
      if (diagnostics_->dropped("follower_status contacts", "not finite"))
        NODELET_ERROR("follower_status contacts dropped: a contact point is not finite");
    } else {
      diagnostics_->accepted("follower_status");
      contacts_.clear();
      for (const geometry_msgs::Point& p : status->contacts) contacts_.emplace_back(p.x, p.y);
    }
    if (!last_path_stamp_ || status->path_stamp != *last_path_stamp_) return;  // about an older plan
    if (status->state == roam::FollowerStatus::REACHED) {
      last_path_stamp_.reset();
      plan("the follower reached the goal");
    } else if (status->state == roam::FollowerStatus::BLOCKED) {
      last_path_stamp_.reset();
      // A path blocked right after it was planned is planned again by the check timer,
      // after the map has had time to change: no plan-block loop at the status rate.
      if ((ros::WallTime::now() - last_plan_time_).toSec() < check_period_)
        replan_pending_ = true;
      else
        plan("the follower reports the path blocked");
    }
  }

  void onCheck(const ros::WallTimerEvent&) {
    if (!sensorMount()) return;
    if (const std::optional<PlanarPose> robot = robotPose()) supervisor_.trail().add(robot->position());
    if (done_) return;
    if (!started_) {
      if (auto_start_) plan("start");
      return;
    }
    if (waiting_ || replan_pending_) {
      plan(waiting_ ? "waiting for a reachable frontier" : "the follower reported the path blocked");
      return;
    }
    if (!supervisor_.goal() || !last_path_stamp_) return;
    const std::shared_ptr<const SharedSemanticMap> map = map_source_->map();
    if (!map) return;
    const OccupancyGrid2D grid = map->read([&](const SemanticOcTree& tree) { return projectToGrid(tree, projection_); });
    if (supervisor_.goalExplored(supervisor_.trail().applyTo(grid))) plan("the goal has been seen on the way");
  }

  // --- planning ----------------------------------------------------------------------

  std::optional<PlanarPose> robotPose() {
    try {
      return planarPoseOf(tf2::transformToEigen(tf_buffer_.lookupTransform(world_frame_, base_frame_, ros::Time(0))));
    } catch (const tf2::TransformException& e) {
      if (log_throttle_.shouldLog("pose"))
        NODELET_WARN("no pose of '%s' in '%s' yet: %s", base_frame_.c_str(), world_frame_.c_str(), e.what());
      return std::nullopt;
    }
  }

  /// Plans and publishes; returns what happened, "no plan: ..." when nothing was planned.
  std::string plan(const std::string& why) {
    const std::shared_ptr<const SharedSemanticMap> map = map_source_->map();
    if (!map) {
      if (log_throttle_.shouldLog("map")) NODELET_WARN("no map on '%s' yet", map_source_->topic().c_str());
      return "no plan: no map yet";
    }
    const std::optional<PlanarPose> robot = robotPose();
    if (!robot) return "no plan: no robot pose";
    if (!sensorMount()) return "no plan: no transform from the base to the camera";

    const ros::WallTime start = ros::WallTime::now();
    last_plan_time_ = start;
    replan_pending_ = false;
    OccupancyGrid2D grid;
    const ExplorationDecision decision = map->read([&](const SemanticOcTree& tree) {
      grid = RobotTrail::withObstacles(projectToGrid(tree, projection_), contacts_);
      return supervisor_.decide(tree, grid, *robot, pattern_, ros::WallTime::now().toSec());
    });
    const double plan_ms = (ros::WallTime::now() - start).toSec() * 1e3;
    started_ = true;
    waiting_ = decision.kind == ExplorationDecision::Kind::kWait;
    frontiers_pub_.publish(frontierMarkers(decision.plan, grid, world_frame_, ros::Time::now(), kMarkerHeight));
    std::string outcome;
    if (decision.kind == ExplorationDecision::Kind::kDone) {
      done_ = true;
      publishPath({});
      outcome = "no plan: no reachable frontier is left; exploration done";
      NODELET_INFO("%s (%s)", outcome.c_str(), why.c_str());
    } else if (waiting_) {
      publishPath({});
      outcome = "no plan: nothing reachable yet, waiting for the map";
      if (log_throttle_.shouldLog("waiting")) NODELET_INFO("%s (%s)", outcome.c_str(), why.c_str());
    } else {
      publishPath(decision.path);
      if (decision.kind == ExplorationDecision::Kind::kLookAround) {
        outcome = "looking around: nothing reachable yet";
      } else {
        const ExplorationCandidate& best = decision.plan.candidates[decision.plan.best];
        char text[200];
        std::snprintf(text, sizeof(text), "path of %.1f m %s the frontier at (%.1f, %.1f), %s %.3g, score %.3g (best of %zu)",
                      best.length, best.approach ? "towards" : "to", best.frontier.centroid.x(), best.frontier.centroid.y(),
                      objective_name_ == "frontier" ? "cells" : "nats", best.value, best.score,
                      decision.plan.candidates.size());
        outcome = text;
      }
      NODELET_INFO("%s; planned in %.0f ms (%s)", outcome.c_str(), plan_ms, why.c_str());
    }
    std_msgs::Bool done;
    done.data = done_;
    done_pub_.publish(done);
    return outcome;
  }

  /// The camera's pose on the base from tf, once (a fixed mount).
  bool sensorMount() {
    if (mount_known_) return true;
    try {
      supervisor_options_.exploration.base_T_sensor =
          tf2::transformToEigen(tf_buffer_.lookupTransform(base_frame_, camera_frame_, ros::Time(0)));
    } catch (const tf2::TransformException& e) {
      if (log_throttle_.shouldLog("mount"))
        NODELET_WARN("no transform from '%s' to the camera '%s': %s", base_frame_.c_str(), camera_frame_.c_str(),
                     e.what());
      return false;
    }
    supervisor_ = ExplorationSupervisor(supervisor_options_);  // before any trail is recorded
    mount_known_ = true;
    return true;
  }

  void publishPath(const std::vector<PlanarPose>& poses) {
    nav_msgs::Path path = toPathMsg(poses, world_frame_, ros::Time::now());
    last_path_stamp_ = path.header.stamp;
    path_pub_.publish(path);
    if (!poses.empty()) {
      geometry_msgs::PoseStamped goal;
      goal.header = path.header;
      goal.pose = path.poses.back().pose;
      goal_pub_.publish(goal);
    }
  }

  // parameters
  std::string robot_id_, world_frame_, base_frame_, camera_frame_, objective_name_;
  bool auto_start_ = true;
  double check_period_ = 1.0;
  GridProjectionOptions projection_;
  ExplorationSupervisorOptions supervisor_options_;
  SensorPattern pattern_;

  // state (all callbacks run on the nodelet's single-threaded queue)
  ExplorationSupervisor supervisor_{ExplorationSupervisorOptions()};
  bool mount_known_ = false, started_ = false, waiting_ = false, replan_pending_ = false, done_ = false;
  ros::WallTime last_plan_time_;
  std::optional<ros::Time> last_path_stamp_;
  std::vector<Eigen::Vector2d> contacts_;  ///< the follower's stalls against unmapped obstacles
  ReasonThrottle log_throttle_{5.0};
  std::unique_ptr<InputDiagnostics> diagnostics_;

  // ROS
  std::unique_ptr<SemanticMapSource> map_source_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher path_pub_, goal_pub_, frontiers_pub_, done_pub_;
  ros::Subscriber status_sub_;
  ros::ServiceServer plan_srv_;
  ros::WallTimer check_timer_;
};

}  // namespace roam

PLUGINLIB_EXPORT_CLASS(roam::SsmiPlannerNodelet, nodelet::Nodelet)
