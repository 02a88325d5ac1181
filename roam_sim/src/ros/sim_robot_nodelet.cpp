// roam/SimRobot: one simulated robot (namespace = robot id). A thin adapter around the
// ROS-free roam_sim core: a labelled voxel world (village / office / OctoMap file, from the
// ~world* parameters as in roam/GroundTruthMetrics: roam_sim/ros/world_params.h), a
// roam::sim::DiffDrive base driven by cmd_vel, and the RGB-D-semantic camera
// (roam::sim::render). Publishes odom, tf (world -> <id>/odom unless
// ~publish_world_to_odom is false, <id>/odom -> <id>/base_link -> <id>/camera), the
// ground-truth pose and depth / label / RGB images with camera_info.
//
// The kinematics run on the nodelet's single-threaded queue at ~rate; rendering runs on
// the multi-threaded queue at ~camera_rate, so a slow frame never delays the base.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <Eigen/Geometry>

#include <atomic>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "roam_alignment/world_alignment.h"
#include "roam_sim/april_tag.h"
#include "roam_sim/camera_model.h"
#include "roam_sim/diff_drive.h"
#include "roam_sim/rgbd_camera.h"
#include "roam_sim/ros/world_params.h"
#include "semantic_octomap/ros/mapping_params.h"
#include "semantic_octomap/ros/input_diagnostics.h"
#include "semantic_octomap/ros/reason_throttle.h"
#include "semantic_octomap/ros/param_checks.h"

namespace roam {

namespace {

Eigen::Isometry3d planarPose(double x, double y, double yaw, double z = 0.0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

/// A 64-bit mix (splitmix64) of the robot's seed and the frame number: every frame its own seed.
uint64_t frameSeed(uint64_t seed, uint64_t frame) {
  uint64_t z = seed * 0x9E3779B97F4A7C15ull + frame + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

geometry_msgs::TransformStamped transformMsg(const Eigen::Isometry3d& t, const ros::Time& stamp,
                                             const std::string& parent, const std::string& child) {
  geometry_msgs::TransformStamped msg = tf2::eigenToTransform(t);
  msg.header.stamp = stamp;
  msg.header.frame_id = parent;
  msg.child_frame_id = child;
  return msg;
}

template <class T>
void fillImage(sensor_msgs::Image& image, const std_msgs::Header& header, int width, int height,
               const std::string& encoding, int channels, const std::vector<T>& data) {
  image.header = header;
  image.width = static_cast<uint32_t>(width);
  image.height = static_cast<uint32_t>(height);
  image.encoding = encoding;
  image.is_bigendian = 0;  // the host's order (x86 / ARM: little endian)
  image.step = static_cast<uint32_t>(width * channels * sizeof(T));
  image.data.resize(data.size() * sizeof(T));
  std::memcpy(image.data.data(), data.data(), image.data.size());
}

}  // namespace

class SimRobotNodelet : public nodelet::Nodelet {
 private:
  /// The base's state at the last kinematics step, with the stamp of its tf.
  struct Snapshot {
    sim::Pose2D pose;
    ros::Time stamp;
    bool valid = false;
  };

  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try {
      readParams(pnh);
    } catch (const std::exception& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
    odom_frame_ = robot_id_ + "/odom";
    base_frame_ = robot_id_ + "/base_link";
    camera_frame_ = robot_id_ + "/camera";

    odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", 10);
    truth_pub_ = nh.advertise<geometry_msgs::PoseStamped>("ground_truth_pose", 10);
    depth_pub_ = nh.advertise<sensor_msgs::Image>("camera/depth/image", 2);
    labels_pub_ = nh.advertise<sensor_msgs::Image>("camera/labels/image", 2);
    rgb_pub_ = nh.advertise<sensor_msgs::Image>("camera/rgb/image", 2);
    info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("camera/depth/camera_info", 2);
    // The RGB image is registered to the depth image: the same intrinsics, beside it
    // as image_transport expects (camera/rgb/image + camera/rgb/camera_info).
    rgb_info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("camera/rgb/camera_info", 2);
    diagnostics_ = std::make_unique<InputDiagnostics>(nh, "roam/SimRobot", robot_id_);
    cmd_sub_ = nh.subscribe("cmd_vel", 10, &SimRobotNodelet::onCmdVel, this);

    // The fixed transforms, latched on /tf_static.
    const ros::Time now = ros::Time::now();
    std::vector<geometry_msgs::TransformStamped> fixed;
    if (publish_camera_mount_) fixed.push_back(transformMsg(base_T_camera_, now, base_frame_, camera_frame_));
    if (publish_world_to_odom_) fixed.push_back(transformMsg(world_T_odom_, now, world_frame_, odom_frame_));
    if (!fixed.empty()) static_tf_.sendTransform(fixed);

    const ros::WallTime start = ros::WallTime::now();
    last_step_ = start;
    step_timer_ = nh.createWallTimer(ros::WallDuration(1.0 / rate_), &SimRobotNodelet::onStep, this);
    ros::NodeHandle& mt = getMTNodeHandle();
    camera_timer_ = mt.createWallTimer(ros::WallDuration(1.0 / camera_.rateHz()), &SimRobotNodelet::onCamera, this);
    NODELET_INFO("simulated robot '%s': start (%.2f, %.2f, %.2f rad), base at %.0f Hz, camera %dx%d at %.1f Hz, "
                 "%zu classes%s",
                 robot_id_.c_str(), drive_->pose().x, drive_->pose().y, drive_->pose().yaw, rate_,
                 camera_.width(), camera_.height(), camera_.rateHz(), appearance_.classes.size(),
                 tags_.empty() ? "" : (", AprilTag " + std::to_string(tags_.front().id())).c_str());
  }

  // --- parameters ------------------------------------------------------------------

  void readParams(ros::NodeHandle& pnh) {
    const std::string ns = namespaceRobotId(getNodeHandle());
    pnh.param("robot_id", robot_id_, ns);
    if (robot_id_.empty()) badParam("robot_id", "must not be empty (default: the namespace)");
    pnh.param("world_frame", world_frame_, std::string("world"));
    if (world_frame_.empty()) badParam("world_frame", "must not be empty");

    loadWorld(pnh);

    double start_x = 0.0, start_y = 0.0, start_yaw = 0.0;
    pnh.param("start_x", start_x, start_x);
    pnh.param("start_y", start_y, start_y);
    pnh.param("start_yaw", start_yaw, start_yaw);
    sim::DiffDriveOptions drive;
    pnh.param("max_linear_speed", drive.max_linear_speed, drive.max_linear_speed);
    pnh.param("max_angular_speed", drive.max_angular_speed, drive.max_angular_speed);
    pnh.param("max_linear_acceleration", drive.max_linear_acceleration, drive.max_linear_acceleration);
    pnh.param("max_angular_acceleration", drive.max_angular_acceleration, drive.max_angular_acceleration);
    pnh.param("footprint_radius", drive.footprint_radius, drive.footprint_radius);
    drive.validate();
    sim::Pose2D start{start_x, start_y, start_yaw};
    drive_ = std::make_unique<sim::DiffDrive>(drive, start);
    if (drive_->collides(start, *world_))
      NODELET_ERROR("start pose (%.2f, %.2f) of '%s' touches a solid of the world: the base cannot move forward into it",
                    start_x, start_y, robot_id_.c_str());
    snapshot_.pose = start;

    rate_ = positiveParam(pnh, "rate", rate_);
    cmd_timeout_ = positiveParam(pnh, "cmd_timeout", cmd_timeout_);

    double ox = 0.0, oy = 0.0, oyaw = 0.0;
    pnh.param("odom_offset_x", ox, ox);
    pnh.param("odom_offset_y", oy, oy);
    pnh.param("odom_offset_yaw", oyaw, oyaw);
    world_T_odom_ = planarPose(ox, oy, oyaw);
    // false: the robot does not know where its odom frame lies in the world, and
    // roam/AprilTagAligner has to find out (the offset still places the odom frame).
    pnh.param("publish_world_to_odom", publish_world_to_odom_, publish_world_to_odom_);

    double cam_x = 0.2, cam_z = 0.5, cam_pitch = 0.1;
    pnh.param("camera_x", cam_x, cam_x);
    pnh.param("camera_z", cam_z, cam_z);
    pnh.param("camera_pitch", cam_pitch, cam_pitch);
    // false: the camera still sits there, but a robot's own launch publishes its mount
    // (launch/robot.launch from the platform file), as on the real base.
    pnh.param("publish_camera_mount", publish_camera_mount_, publish_camera_mount_);
    Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
    body.translation() = Eigen::Vector3d(cam_x, 0.0, cam_z);
    body.linear() = Eigen::AngleAxisd(cam_pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();  // > 0: looks down
    base_T_camera_ = body * sim::cameraBodyToOptical();

    const sim::CameraModel defaults;
    int width = defaults.width(), height = defaults.height();
    double fov = defaults.horizontalFov(), camera_rate = defaults.rateHz(), max_range = defaults.maxRange();
    pnh.param("camera_width", width, width);
    pnh.param("camera_height", height, height);
    pnh.param("camera_fov", fov, fov);
    pnh.param("camera_rate", camera_rate, camera_rate);
    pnh.param("camera_max_range", max_range, max_range);
    if (!(camera_rate > 0.0)) badParam("camera_rate", "must be positive");
    try {
      camera_ = sim::CameraModel::fromHorizontalFov(width, height, fov, camera_rate, max_range);
    } catch (const std::invalid_argument& e) {
      badParam("camera_*", e.what());
    }

    pnh.param("range_sigma", noise_.range_sigma, noise_.range_sigma);
    pnh.param("mislabel_rate", noise_.misclassification_probability, noise_.misclassification_probability);
    try {
      noise_.validate();
    } catch (const std::invalid_argument& e) {
      badParam("range_sigma / ~mislabel_rate", e.what());
    }
    int seed = 0;
    pnh.param("seed", seed, seed);
    seed_ = static_cast<uint64_t>(static_cast<uint32_t>(seed));

    if (!pnh.hasParam("classes"))
      badParam("classes", "missing: load the palette of the world (config/classes_office.yaml or classes_village.yaml)");
    const ClassPalette palette = paletteFromParam(pnh, "classes");
    for (const SemanticClass& c : palette.classes())
      appearance_.classes.push_back({c.id, {{c.colour.r, c.colour.g, c.colour.b}}});
    appearance_.validate();

    int tag_id = -1;
    pnh.param("tag_id", tag_id, tag_id);
    if (tag_id >= 0) {
      double size = 0.3, x = 0.0, y = 0.0, z = 0.5, yaw = 0.0;
      int tag_class = 2;
      pnh.param("tag_size", size, size);
      pnh.param("tag_x", x, x);
      pnh.param("tag_y", y, y);
      pnh.param("tag_z", z, z);
      pnh.param("tag_yaw", yaw, yaw);
      pnh.param("tag_class", tag_class, tag_class);
      if (tag_class < 1 || tag_class > 65535) badParam("tag_class", "class ids are 1..65535");
      const Eigen::Isometry3d world_T_tag = alignment::uprightTagPose(x, y, z, yaw);
      try {
        tags_.emplace_back(tag_id, size, world_T_tag, static_cast<uint16_t>(tag_class));
      } catch (const std::invalid_argument& e) {
        badParam("tag_id / ~tag_size", e.what());
      }
    }
  }

  void loadWorld(const ros::NodeHandle& pnh) {
    const ros::WallTime start = ros::WallTime::now();
    sim::LoadedWorld loaded = sim::loadWorldFromParams(pnh);
    world_ = std::make_shared<sim::VoxelWorld>(std::move(loaded.world));
    NODELET_INFO("world %s, built in %.2f s", loaded.description.c_str(), (ros::WallTime::now() - start).toSec());
  }

  // --- base --------------------------------------------------------------------------

  void onCmdVel(const geometry_msgs::TwistConstPtr& msg) {
    const double v = msg->linear.x, w = msg->angular.z;
    if (!std::isfinite(v) || !std::isfinite(w)) {
      if (diagnostics_->dropped("cmd_vel", "not finite"))
        NODELET_ERROR("cmd_vel dropped: linear.x = %f, angular.z = %f is not finite; the last valid command stands",
                      v, w);
      return;
    }
    if (msg->linear.y != 0.0 || msg->linear.z != 0.0 || msg->angular.x != 0.0 || msg->angular.y != 0.0) {
      if (log_throttle_.shouldLog("cmd_vel holonomic"))
        NODELET_WARN("cmd_vel: a differential drive uses only linear.x and angular.z; the other components are ignored");
    }
    // DiffDrive clamps; counted because a planner asking for more than the base can
    // do is worth a look.
    const sim::DiffDriveOptions& limits = drive_->options();
    if ((std::fabs(v) > limits.max_linear_speed || std::fabs(w) > limits.max_angular_speed) &&
        diagnostics_->dropped("cmd_vel", "beyond the speed limits, clamped"))
      NODELET_WARN("cmd_vel (%g m/s, %g rad/s) beyond ~max_linear_speed %g / ~max_angular_speed %g: clamped", v, w,
                   limits.max_linear_speed, limits.max_angular_speed);
    diagnostics_->accepted("cmd_vel");
    std::lock_guard<std::mutex> lock(cmd_mutex_);
    cmd_v_ = v;
    cmd_w_ = w;
    cmd_time_ = ros::WallTime::now();
    has_cmd_ = true;
  }

  void onStep(const ros::WallTimerEvent&) {
    const ros::WallTime now_wall = ros::WallTime::now();
    double dt = (now_wall - last_step_).toSec();
    last_step_ = now_wall;
    dt = std::min(std::max(dt, 0.0), 0.2);  // a stalled timer must not teleport the base
    double v = 0.0, w = 0.0;
    {
      std::lock_guard<std::mutex> lock(cmd_mutex_);
      if (has_cmd_ && (now_wall - cmd_time_).toSec() <= cmd_timeout_) {
        v = cmd_v_;
        w = cmd_w_;
      }
    }
    if (dt > 0.0 && !drive_->step(v, w, dt, world_.get())) {
      NODELET_WARN_THROTTLE(2.0, "'%s' collided with the world at (%.2f, %.2f, %.2f rad): stopped", robot_id_.c_str(),
                            drive_->pose().x, drive_->pose().y, drive_->pose().yaw);
    }
    const sim::Pose2D& pose = drive_->pose();
    const ros::Time stamp = ros::Time::now();
    {
      std::lock_guard<std::mutex> lock(snapshot_mutex_);
      snapshot_ = {pose, stamp, true};
    }

    const Eigen::Isometry3d world_T_base = planarPose(pose.x, pose.y, pose.yaw);
    const Eigen::Isometry3d odom_T_base = world_T_odom_.inverse() * world_T_base;
    tf_.sendTransform(transformMsg(odom_T_base, stamp, odom_frame_, base_frame_));

    nav_msgs::Odometry odom;
    odom.header.stamp = stamp;
    odom.header.frame_id = odom_frame_;
    odom.child_frame_id = base_frame_;
    odom.pose.pose = tf2::toMsg(odom_T_base);
    odom.twist.twist.linear.x = drive_->linearVelocity();
    odom.twist.twist.angular.z = drive_->angularVelocity();
    odom_pub_.publish(odom);

    geometry_msgs::PoseStamped truth;
    truth.header.stamp = stamp;
    truth.header.frame_id = world_frame_;
    truth.pose = tf2::toMsg(world_T_base);
    truth_pub_.publish(truth);
  }

  // --- camera ------------------------------------------------------------------------

  void onCamera(const ros::WallTimerEvent&) {
    if (depth_pub_.getNumSubscribers() + labels_pub_.getNumSubscribers() + rgb_pub_.getNumSubscribers() +
            info_pub_.getNumSubscribers() + rgb_info_pub_.getNumSubscribers() ==
        0)
      return;
    bool expected = false;
    if (!rendering_.compare_exchange_strong(expected, true)) return;  // the previous frame is still rendering
    Snapshot snap;
    {
      std::lock_guard<std::mutex> lock(snapshot_mutex_);
      snap = snapshot_;
    }
    if (!snap.valid) {
      rendering_ = false;
      return;
    }
    const Eigen::Isometry3d world_T_camera = planarPose(snap.pose.x, snap.pose.y, snap.pose.yaw) * base_T_camera_;
    const ros::WallTime start = ros::WallTime::now();
    sim::RgbdFrame frame;
    try {
      frame = sim::render(*world_, camera_, world_T_camera, tags_, appearance_, noise_, frameSeed(seed_, frames_));
    } catch (const std::exception& e) {
      NODELET_ERROR_THROTTLE(5.0, "camera frame not rendered: %s", e.what());
      rendering_ = false;
      return;
    }
    const double render_ms = (ros::WallTime::now() - start).toSec() * 1e3;
    ++frames_;
    render_ms_sum_ += render_ms;
    NODELET_DEBUG("camera frame %llu rendered in %.2f ms", static_cast<unsigned long long>(frames_), render_ms);
    if (frames_ == 10 || frames_ % 600 == 0)
      NODELET_INFO("camera %dx%d: %.2f ms per frame on average over %llu frames (last %.2f ms)", camera_.width(),
                   camera_.height(), render_ms_sum_ / frames_, static_cast<unsigned long long>(frames_), render_ms);

    std_msgs::Header header;
    header.stamp = snap.stamp;
    header.frame_id = camera_frame_;
    sensor_msgs::ImagePtr depth(new sensor_msgs::Image), labels(new sensor_msgs::Image), rgb(new sensor_msgs::Image);
    fillImage(*depth, header, frame.width, frame.height, "32FC1", 1, frame.depth);
    fillImage(*labels, header, frame.width, frame.height, "mono16", 1, frame.label);
    fillImage(*rgb, header, frame.width, frame.height, "rgb8", 3, frame.rgb);
    depth_pub_.publish(depth);
    labels_pub_.publish(labels);
    rgb_pub_.publish(rgb);
    const sensor_msgs::CameraInfoPtr info = cameraInfo(header);
    info_pub_.publish(info);
    rgb_info_pub_.publish(info);
    rendering_ = false;
  }

  sensor_msgs::CameraInfoPtr cameraInfo(const std_msgs::Header& header) const {
    sensor_msgs::CameraInfoPtr info(new sensor_msgs::CameraInfo);
    info->header = header;
    info->width = static_cast<uint32_t>(camera_.width());
    info->height = static_cast<uint32_t>(camera_.height());
    info->distortion_model = "plumb_bob";
    info->D.assign(5, 0.0);
    info->K = {camera_.fx(), 0.0, camera_.cx(), 0.0, camera_.fy(), camera_.cy(), 0.0, 0.0, 1.0};
    info->R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
    info->P = {camera_.fx(), 0.0, camera_.cx(), 0.0, 0.0, camera_.fy(), camera_.cy(), 0.0, 0.0, 0.0, 1.0, 0.0};
    return info;
  }

  // parameters
  std::string robot_id_, world_frame_, odom_frame_, base_frame_, camera_frame_;
  double rate_ = 50.0, cmd_timeout_ = 0.5;
  Eigen::Isometry3d world_T_odom_ = Eigen::Isometry3d::Identity();
  bool publish_world_to_odom_ = true;
  bool publish_camera_mount_ = true;
  Eigen::Isometry3d base_T_camera_ = Eigen::Isometry3d::Identity();
  sim::CameraModel camera_;
  sim::RenderNoise noise_;
  sim::Appearance appearance_;
  std::vector<sim::AprilTagPlacement> tags_;
  uint64_t seed_ = 0;

  // simulation state
  std::shared_ptr<const sim::VoxelWorld> world_;
  std::unique_ptr<sim::DiffDrive> drive_;  // touched only by onStep (single-threaded queue) after onInit
  ros::WallTime last_step_;
  std::mutex cmd_mutex_;
  double cmd_v_ = 0.0, cmd_w_ = 0.0;
  ros::WallTime cmd_time_;
  bool has_cmd_ = false;
  std::mutex snapshot_mutex_;
  Snapshot snapshot_;
  std::atomic<bool> rendering_{false};
  uint64_t frames_ = 0;  // touched only while rendering_ is held
  double render_ms_sum_ = 0.0;
  ReasonThrottle log_throttle_;
  std::unique_ptr<InputDiagnostics> diagnostics_;

  // ROS
  ros::Publisher odom_pub_, truth_pub_, depth_pub_, labels_pub_, rgb_pub_, info_pub_, rgb_info_pub_;
  ros::Subscriber cmd_sub_;
  ros::WallTimer step_timer_, camera_timer_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
};

}  // namespace roam

PLUGINLIB_EXPORT_CLASS(roam::SimRobotNodelet, nodelet::Nodelet)
