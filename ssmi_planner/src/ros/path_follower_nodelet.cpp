// roam/PathFollower: drives a differential-drive base along planned_path with pure
// pursuit (cmd_vel), checks the path against every new projected_map and what the
// depth sensor saw in the base's height band lately (obstacle_cloud), re-plans around
// newly seen obstacles with A*, stops when nothing is reachable or the pose is lost,
// stands while paused (~pause), and reports progress on follower_status. A thin adapter around roam_ssmi_planner's
// PurePursuit, GridPathPlanner, RobotTrail and RecentObstacles.
#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <roam/FollowerStatus.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/SetBool.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "semantic_octomap/ros/cloud_conversion.h"
#include "semantic_octomap/ros/input_diagnostics.h"
#include "semantic_octomap/ros/param_checks.h"
#include "semantic_octomap/ros/reason_throttle.h"
#include "ssmi_planner/follower_contacts.h"
#include "ssmi_planner/grid_path_planner.h"
#include "ssmi_planner/motion_check.h"
#include "ssmi_planner/path_blockage.h"
#include "ssmi_planner/planar_pose.h"
#include "ssmi_planner/progress_watchdog.h"
#include "ssmi_planner/pure_pursuit.h"
#include "ssmi_planner/recent_obstacles.h"
#include "ssmi_planner/robot_trail.h"
#include "ssmi_planner/ros/planner_conversions.h"
#include "ssmi_planner/ros/planner_params.h"

namespace roam {

/// Re-joining a blocked path tries at most this many of its poses (A* each).
constexpr size_t kMaxRejoinTries = 12;
/// [m] driving forward, the robot must get this far within ~stall_timeout.
constexpr double kStallDistance = 0.05;
/// The newest contacts (stalls against unmapped obstacles, obstacles a standing base could
/// not pass) that are remembered (FollowerContacts).
constexpr size_t kMaxContacts = 300;
/// [m] a contact marks three points across the heading, this far to either side.
constexpr double kContactHalfWidth = 0.15;
/// After a stall the robot backs off at kBackOffSpeed [m/s] for kBackOffSeconds [s], as long
/// as the way back is clear.
constexpr double kBackOffSpeed = 0.15;
constexpr double kBackOffSeconds = 1.5;

class PathFollowerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try {
      readParams(pnh);
    } catch (const std::invalid_argument& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh);
    diagnostics_ = std::make_unique<InputDiagnostics>(nh, "roam/PathFollower", namespaceRobotId(nh), 5.0);
    cmd_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 1);
    status_pub_ = nh.advertise<roam::FollowerStatus>("follower_status", 5);
    path_sub_ = nh.subscribe("planned_path", 1, &PathFollowerNodelet::onPath, this);
    grid_sub_ = nh.subscribe("projected_map", 1, &PathFollowerNodelet::onGrid, this);
    cloud_sub_ = nh.subscribe("obstacle_cloud", 2, &PathFollowerNodelet::onCloud, this);
    pause_srv_ = pnh.advertiseService("pause", &PathFollowerNodelet::onPause, this);
    timer_ = nh.createWallTimer(ros::WallDuration(1.0 / rate_), &PathFollowerNodelet::onControl, this);
    const RecentObstaclesOptions& o = recent_obstacles_.options();
    NODELET_INFO("path follower in '%s': lookahead %.2f m, up to %.2f m/s and %.2f rad/s, robot radius %.2f m; "
                 "obstacles from '%s' %.2f..%.2f m above the base, no nearer than %.1f m to the sensor and within "
                 "%.1f m of it horizontally, counted after %d scans within %.1f s of each other, kept %.0f s",
                 world_frame_.c_str(), pursuit_options_.lookahead, pursuit_options_.max_linear_speed,
                 pursuit_options_.max_angular_speed, grid_options_.robot_radius, cloud_sub_.getTopic().c_str(), o.min_z,
                 o.max_z, o.min_range, o.max_range, o.min_scans, o.vote_window, o.lifetime);
  }

  void readParams(ros::NodeHandle& pnh) {
    const std::string ns = namespaceRobotId(getNodeHandle());
    pnh.param("world_frame", world_frame_, std::string("world"));
    pnh.param("base_frame", base_frame_, ns + "/base_link");
    rate_ = positiveParam(pnh, "rate", rate_);
    pose_timeout_ = positiveParam(pnh, "pose_timeout", pose_timeout_);
    grid_options_.robot_radius = nonNegativeParam(pnh, "robot_radius", grid_options_.robot_radius);
    grid_options_.squeeze_radius = squeezeRadiusFromRos(pnh, grid_options_.robot_radius);
    footprint_radius_ =
        nonNegativeParam(pnh, "footprint_radius", std::max(0.0, grid_options_.robot_radius - 0.1));
    trail_ = RobotTrail(footprint_radius_);
    footprint_padding_ = nonNegativeParam(pnh, "footprint_padding", footprint_padding_);
    safety_horizon_ = nonNegativeParam(pnh, "safety_horizon", safety_horizon_);
    pnh.param("check_distance", check_distance_, check_distance_);
    stall_timeout_ = positiveParam(pnh, "stall_timeout", stall_timeout_);
    stall_watch_ = ProgressWatchdog(kStallDistance, stall_timeout_);
    const double oscillation_timeout = nonNegativeParam(pnh, "oscillation_timeout", 5.0);
    const double oscillation_distance = positiveParam(pnh, "oscillation_distance", 0.2);
    if (oscillation_timeout > 0.0) oscillation_watch_.emplace(oscillation_distance, oscillation_timeout);
    pursuit_options_ = purePursuitOptionsFromRos(pnh);
    pursuit_ = PurePursuit(pursuit_options_);
    recent_obstacles_ = RecentObstacles(recentObstaclesOptionsFromRos(pnh));
  }

  // --- inputs ------------------------------------------------------------------------

  /// ~pause (std_srvs/SetBool): true stops the base where it is and keeps it standing,
  /// false drives on along the newest path. Paths, maps and obstacles are still taken
  /// while paused (the planner goes on planning); the watchdogs start afresh on resuming,
  /// so the time stood does not count as a stall.
  bool onPause(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
    if (req.data == paused_) {
      res.message = paused_ ? "already paused" : "not paused";
    } else {
      paused_ = req.data;
      stop();
      res.message = paused_ ? "paused: the base stands" : "resumed";
      NODELET_INFO("%s", paused_ ? "paused (~pause): the base stands until resumed"
                                 : "resumed (~pause): following the newest path");
    }
    res.success = true;
    return true;
  }

  void onPath(const nav_msgs::PathConstPtr& msg) {
    if (!msg->poses.empty() && msg->header.frame_id != world_frame_) {
      if (diagnostics_->dropped("planned_path", "frame not ~world_frame"))
        NODELET_ERROR("planned_path dropped: it is in frame '%s', the follower drives in '%s'",
                      msg->header.frame_id.c_str(), world_frame_.c_str());
      return;
    }
    std::vector<PlanarPose> poses;
    try {
      poses = fromPathMsg(*msg);
    } catch (const std::invalid_argument& e) {
      if (diagnostics_->dropped("planned_path", e.what())) NODELET_ERROR("planned_path dropped: %s", e.what());
      return;
    }
    diagnostics_->accepted("planned_path");
    path_stamp_ = msg->header.stamp;
    replans_ = 0;
    if (oscillation_watch_) oscillation_watch_->reset();
    pursuit_.setPath(std::move(poses));
    state_ = pursuit_.path().empty() ? roam::FollowerStatus::IDLE : roam::FollowerStatus::FOLLOWING;
    if (state_ == roam::FollowerStatus::IDLE) stop();
    else if (!pursuit_.turningOnTheSpot() && pose_) avoidNewObstacles(*pose_);
  }

  void onGrid(const nav_msgs::OccupancyGridConstPtr& msg) {
    if (msg->header.frame_id != world_frame_) {
      if (diagnostics_->dropped("projected_map", "frame not ~world_frame"))
        NODELET_ERROR("projected_map dropped: frame '%s', expected '%s'", msg->header.frame_id.c_str(),
                      world_frame_.c_str());
      return;
    }
    try {
      grid_ = gridFromMsg(*msg);
    } catch (const std::invalid_argument& e) {
      if (diagnostics_->dropped("projected_map", e.what())) NODELET_ERROR("projected_map dropped: %s", e.what());
      return;
    }
    diagnostics_->accepted("projected_map");
    recent_obstacles_.expire(ros::Time::now().toSec());
    contacts_.expire(ros::Time::now().toSec());
    updateCheckedGrid();
    if (state_ == roam::FollowerStatus::FOLLOWING && !pursuit_.turningOnTheSpot() && pose_) avoidNewObstacles(*pose_);
  }

  /// The sensor's end points in the base's height band, for the motion checks: thin
  /// things the map's voxels lose (RecentObstacles). Transformed at the cloud's stamp; a
  /// cloud without that transform is dropped (the next one comes a frame later).
  void onCloud(const sensor_msgs::PointCloud2ConstPtr& msg) {
    std::vector<octomap::point3d> surface;
    try {
      surface = surfacePointsFromPointCloud2(*msg);
    } catch (const std::invalid_argument& e) {
      if (diagnostics_->dropped("obstacle_cloud", "malformed")) NODELET_ERROR("obstacle_cloud dropped: %s", e.what());
      return;
    }
    Eigen::Isometry3d world_T_sensor, world_T_base;
    try {
      world_T_sensor = tf2::transformToEigen(tf_buffer_.lookupTransform(world_frame_, msg->header.frame_id,
                                                                         msg->header.stamp));
      world_T_base = tf2::transformToEigen(tf_buffer_.lookupTransform(world_frame_, base_frame_, msg->header.stamp));
    } catch (const tf2::TransformException& e) {
      if (diagnostics_->dropped("obstacle_cloud", "no transform at its stamp"))
        NODELET_WARN("obstacle_cloud dropped: %s", e.what());
      return;
    }
    diagnostics_->accepted("obstacle_cloud");
    std::vector<Eigen::Vector3d> points;
    points.reserve(surface.size());
    for (const octomap::point3d& p : surface) points.push_back(world_T_sensor * Eigen::Vector3d(p.x(), p.y(), p.z()));
    if (!recent_obstacles_.insert(points, world_T_sensor.translation(), world_T_base.translation().z(),
                                  msg->header.stamp.toSec()) ||
        grid_.cells.empty())
      return;
    updateCheckedGrid();
    if (state_ == roam::FollowerStatus::FOLLOWING && !pursuit_.turningOnTheSpot() && pose_) avoidNewObstacles(*pose_);
  }

  // --- control -----------------------------------------------------------------------

  std::optional<PlanarPose> lookUpPose() {
    try {
      const geometry_msgs::TransformStamped t = tf_buffer_.lookupTransform(world_frame_, base_frame_, ros::Time(0));
      if ((ros::Time::now() - t.header.stamp).toSec() > pose_timeout_) {
        if (log_throttle_.shouldLog("stale pose"))
          NODELET_WARN("the pose of '%s' is %.2f s old (> ~pose_timeout %.2f s): standing still", base_frame_.c_str(),
                       (ros::Time::now() - t.header.stamp).toSec(), pose_timeout_);
        return std::nullopt;
      }
      return planarPoseOf(tf2::transformToEigen(t));
    } catch (const tf2::TransformException& e) {
      if (log_throttle_.shouldLog("pose"))
        NODELET_WARN("no pose of '%s' in '%s': %s; standing still", base_frame_.c_str(), world_frame_.c_str(), e.what());
      return std::nullopt;
    }
  }

  void onControl(const ros::WallTimerEvent&) {
    const std::optional<PlanarPose> pose = lookUpPose();
    if (pose) {
      if (pose_) travelled_ += std::hypot(pose->x - pose_->x, pose->y - pose_->y);
      trail_.add(pose->position());
    }
    pose_ = pose;
    // Paused, the base stands and the path left is what it was when it stopped.
    if (!paused_) remaining_ = 0.0;
    const bool following = !paused_ && state_ == roam::FollowerStatus::FOLLOWING;
    if (following && !backing_off_until_.isZero()) {
      // Backing off is checked as every command is: what lies behind the base counts too.
      PurePursuitCommand back;
      back.linear = -kBackOffSpeed;
      if (ros::WallTime::now() < backing_off_until_ && pose && clearAhead(*pose, back)) {
        geometry_msgs::Twist twist;
        twist.linear.x = back.linear;
        cmd_pub_.publish(twist);
      } else {
        backing_off_until_ = ros::WallTime();
        state_ = roam::FollowerStatus::BLOCKED;
        stop();
      }
    } else if (following) {
      if (!pose) {
        stop();
      } else {
        // Where the lookahead would cut a corner into an obstacle, track the path cell by
        // cell for a few poses: its cells keep the planner's clearance, the shortcut does not.
        const PurePursuitCommand command = pursuit_.stepKeepingClear(
            *pose, [&](const PurePursuitCommand& c) { return clearAhead(*pose, c); }, grid_.resolution);
        remaining_ = command.remaining;
        if (command.reached) {
          state_ = roam::FollowerStatus::REACHED;
          stop();
          NODELET_DEBUG("goal reached");
        } else if (notGettingAnywhere(*pose)) {
          // Standing still counts too: the clear commands leave the base standing where the
          // path comes closer to an obstacle than the footprint may.
          state_ = roam::FollowerStatus::BLOCKED;
          stop();
          NODELET_WARN("no progress along the path: the robot stayed within %.2f m for %.1f s (turning back and forth "
                       "or standing in front of an obstacle?); stopped, the path is blocked",
                       oscillation_watch_->distance(), oscillation_watch_->timeout());
          reportObstaclesNear(*pose);
        } else if (stalled(*pose, command)) {
          // A bumper would have said so: an obstacle the map does not show lies just ahead
          // (a thin door leaf seen edge-on). Remember it, back off, and let the planner
          // plan around it.
          stop();
          const Eigen::Vector2d heading(std::cos(pose->yaw), std::sin(pose->yaw));
          const Eigen::Vector2d side(-heading.y(), heading.x());
          const Eigen::Vector2d ahead = pose->position() + (footprint_radius_ + 0.5 * grid_.resolution) * heading;
          for (double s : {-kContactHalfWidth, 0.0, kContactHalfWidth}) contacts_.addPermanent(ahead + s * side);
          updateCheckedGrid();
          NODELET_WARN("the robot does not move although driven for %.1f s: an obstacle the map does not show at "
                       "(%.2f, %.2f); backing off, the path is blocked",
                       stall_timeout_, ahead.x(), ahead.y());
          backing_off_until_ = ros::WallTime::now() + ros::WallDuration(kBackOffSeconds);
        } else {
          geometry_msgs::Twist twist;
          twist.linear.x = command.linear;
          twist.angular.z = command.angular;
          cmd_pub_.publish(twist);
        }
      }
    }
    roam::FollowerStatus status;
    status.header.stamp = ros::Time::now();
    status.header.frame_id = world_frame_;
    status.state = state_;
    status.paused = paused_;
    status.path_stamp = path_stamp_;
    status.remaining_m = remaining_;
    status.travelled_m = travelled_;
    status.replans = replans_;
    for (const Eigen::Vector2d& c : contacts_.points()) {
      geometry_msgs::Point p;
      p.x = c.x();
      p.y = c.y();
      status.contacts.push_back(p);
    }
    status_pub_.publish(status);
  }

  /// The obstacles that keep the base from driving on, as temporary contacts: the occupied
  /// cells of the follower's grid within its padded footprint (and a cell) of `point`,
  /// where it stands or where its path is blocked. What the follower sees there (its
  /// obstacle layer) the planner's map may not hold, and its next path led past it again
  /// (an explore run stood 80 s at 0.33 m from such cells, every new path passing closer
  /// than the footprint may). They are forgotten after the obstacle layer's lifetime: the
  /// map and the layer report them again while they are there.
  void reportObstaclesNear(const PlanarPose& point) {
    if (!checked_grid_) return;
    const double reach = footprint_radius_ + footprint_padding_ + checked_grid_->resolution;
    const double now = ros::Time::now().toSec(), lifetime = recent_obstacles_.options().lifetime;
    bool added = false;
    for (const Eigen::Vector2d& cell : occupiedCellsWithin(*checked_grid_, point.x, point.y, reach))
      added = contacts_.addTemporary(cell, now, lifetime) || added;
    if (added) updateCheckedGrid();
  }

  void updateCheckedGrid() {
    std::vector<Eigen::Vector2d> obstacles = recent_obstacles_.obstacles();
    const std::vector<Eigen::Vector2d> contacts = contacts_.points();
    obstacles.insert(obstacles.end(), contacts.begin(), contacts.end());
    checked_grid_ = std::make_unique<OccupancyGrid2D>(RobotTrail::withObstacles(trail_.applyTo(grid_), obstacles));
  }

  /// Checks the path ahead against the newest grid (and the contacts) with
  /// firstBlockedPose; re-plans around what blocks it (detourFrom), or stops, reports
  /// BLOCKED and adds the obstacles there to the contacts when no way is left.
  void avoidNewObstacles(const PlanarPose& robot) {
    if (!checked_grid_ || !backing_off_until_.isZero()) return;
    const GridPathPlanner planner(*checked_grid_, grid_options_);
    const std::optional<size_t> blocked = firstBlockedPose(planner, pursuit_.path(), pursuit_.progress(), robot,
                                                           grid_options_.robot_radius, check_distance_);
    if (!blocked) return;
    const PlanarPose where = pursuit_.path()[*blocked];
    if (!detourFrom(planner, robot, *blocked)) {
      state_ = roam::FollowerStatus::BLOCKED;
      stop();
      NODELET_WARN("the path is blocked by a newly mapped obstacle at (%.2f, %.2f) and no way around it exists: "
                   "stopped",
                   where.x, where.y);
      reportObstaclesNear(where);
      return;
    }
    NODELET_INFO("re-planned around a newly mapped obstacle (%u on this path)", replans_);
  }

  /// Replaces the path ahead by A* on the checked grid from `robot` around what blocks
  /// it (the pose `blocked`), to the farthest pose of the path the robot can still reach
  /// (the goal itself may have become unreachable while the rest of the way is fine).
  /// Where that pose lies before the block, the path ends there: kept, its blocked tail
  /// made every cloud re-plan the same detour (in explore runs up to 45 times on one path,
  /// the base standing meanwhile). False when no pose ahead is reachable. `planner` plans
  /// on the checked grid.
  bool detourFrom(const GridPathPlanner& planner, const PlanarPose& robot, size_t blocked) {
    const OccupancyGrid2D& grid = planner.grid();
    const std::vector<PlanarPose>& path = pursuit_.path();
    int sx, sy;
    std::vector<Eigen::Vector2i> cells;
    size_t rejoin = 0;
    if (grid.cellOf(robot.x, robot.y, sx, sy)) {
      const size_t ahead_poses = path.size() - pursuit_.progress();
      const size_t stride = std::max<size_t>(1, ahead_poses / kMaxRejoinTries);
      for (size_t k = 0; k * stride < ahead_poses && cells.empty(); ++k) {
        rejoin = path.size() - 1 - k * stride;
        int gx, gy;
        if (grid.cellOf(path[rejoin].x, path[rejoin].y, gx, gy) && planner.traversable({gx, gy}))
          cells = planner.plan({sx, sy}, {gx, gy});
      }
    }
    const bool around = rejoin > blocked;
    if (cells.empty() || (!around && cells.size() < 2)) return false;
    std::vector<PlanarPose> detour;
    detour.push_back(robot);
    for (size_t i = 1; i < cells.size(); ++i) {
      const Eigen::Vector2d c = cellCentre(grid, cells[i]), previous = cellCentre(grid, cells[i - 1]);
      detour.push_back({c.x(), c.y(), std::atan2(c.y() - previous.y(), c.x() - previous.x())});
    }
    if (around) detour.insert(detour.end(), path.begin() + static_cast<std::ptrdiff_t>(rejoin) + 1, path.end());
    pursuit_.setPath(std::move(detour));
    ++replans_;
    return true;
  }

  /// Whether the command keeps the footprint, padded by ~footprint_padding, clear of the
  /// obstacles in the newest grid for ~safety_horizon seconds.
  bool clearAhead(const PlanarPose& pose, const PurePursuitCommand& command) const {
    return !checked_grid_ || motionIsClear(*checked_grid_, footprint_radius_, footprint_padding_, pose, command.linear,
                                           command.angular, safety_horizon_);
  }

  /// Whether forward commands have not moved the robot for ~stall_timeout: it pushes
  /// against something (a bumper would say so on a real base).
  bool stalled(const PlanarPose& pose, const PurePursuitCommand& command) {
    const bool pushing = command.linear > 0.5 * pursuit_options_.min_linear_speed;
    return stall_watch_.stuck(pose.position(), ros::WallTime::now().toSec(), pushing);
  }

  /// Whether the robot has followed the path for ~oscillation_timeout without getting
  /// ~oscillation_distance anywhere, whatever it was commanded: a rotation on the spot
  /// whose direction keeps flipping pushes nothing, so the stall check never fires, and
  /// the robot would stand until its planner gives up (30 s in a team round).
  bool notGettingAnywhere(const PlanarPose& pose) {
    return oscillation_watch_ &&
           oscillation_watch_->stuck(pose.position(), ros::WallTime::now().toSec(), !pursuit_.turningOnTheSpot());
  }

  void stop() {
    stall_watch_.reset();
    if (oscillation_watch_) oscillation_watch_->reset();
    cmd_pub_.publish(geometry_msgs::Twist());
  }

  // parameters
  std::string world_frame_, base_frame_;
  double rate_ = 20.0, pose_timeout_ = 0.5, check_distance_ = 3.0, stall_timeout_ = 2.0;
  double footprint_radius_ = 0.4, safety_horizon_ = 0.6;
  /// [m] ~footprint_padding (costmap_2d's name): with none, the check let the base drive
  /// tangent to a door leaf at 0 mm, and the simulator counted the graze as a collision.
  double footprint_padding_ = 0.05;
  GridPathOptions grid_options_;
  PurePursuitOptions pursuit_options_;

  // state (all callbacks run on the nodelet's single-threaded queue)
  PurePursuit pursuit_;
  RobotTrail trail_{0.5};
  OccupancyGrid2D grid_;
  std::unique_ptr<OccupancyGrid2D> checked_grid_;  ///< grid_ with the trail and obstacles: what commands are checked on
  RecentObstacles recent_obstacles_;
  uint8_t state_ = roam::FollowerStatus::IDLE;
  bool paused_ = false;  ///< ~pause: the base stands whatever the state
  double remaining_ = 0.0;  ///< [m] of the path left at the last command
  ros::Time path_stamp_;
  uint32_t replans_ = 0;
  double travelled_ = 0.0;
  std::optional<PlanarPose> pose_;
  FollowerContacts contacts_{kMaxContacts};  ///< where the base stalled or stood off (reportObstaclesNear)
  ProgressWatchdog stall_watch_{kStallDistance, stall_timeout_};  ///< forward commands that do not move the base
  /// A path followed without getting anywhere (~oscillation_distance in ~oscillation_timeout; unset: off).
  std::optional<ProgressWatchdog> oscillation_watch_;
  ros::WallTime backing_off_until_;  ///< zero unless backing off after a stall
  ReasonThrottle log_throttle_{5.0};
  std::unique_ptr<InputDiagnostics> diagnostics_;

  // ROS
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher cmd_pub_, status_pub_;
  ros::Subscriber path_sub_, grid_sub_, cloud_sub_;
  ros::ServiceServer pause_srv_;
  ros::WallTimer timer_;
};

}  // namespace roam

PLUGINLIB_EXPORT_CLASS(roam::PathFollowerNodelet, nodelet::Nodelet)
