// roam/AprilTagAligner: one robot's world-frame alignment (Sec. 6.6.3, DESIGN §3). A thin
// adapter around roam::alignment::TagAligner: RGB image + camera_info in, the camera's
// pose in odom from tf at each image's stamp, and once N consistent sightings of the
// configured tag agree, world -> <id>/odom out on /tf (re-sent at ~publish_rate with the
// current time, so the team's world frame never goes stale), `aligned` (latched) and
// the service ~realign. Until aligned nothing goes on /tf: a frame that is not yet
// known must not look known (the consensus node waits on `aligned`).
//
// All callbacks run on the nodelet's single-threaded queue, so the aligner needs no lock.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Bool.h>
#include <std_srvs/Trigger.h>
#include <tf2/exceptions.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "roam_alignment/ros/aligner_params.h"
#include "roam_alignment/ros/camera_conversion.h"
#include "roam_alignment/tag_aligner.h"
#include "semantic_octomap/ros/input_diagnostics.h"
#include "semantic_octomap/ros/param_checks.h"
#include "semantic_octomap/ros/reason_throttle.h"

namespace roam {

namespace {

/// "(x, y, z) m, yaw a rad", the yaw of `heading` (a column of t's rotation).
std::string describe(const Eigen::Isometry3d& t, const Eigen::Vector3d& heading) {
  const Eigen::Vector3d p = t.translation();
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << "(" << p.x() << ", " << p.y() << ", " << p.z() << ") m, yaw " << std::atan2(heading.y(), heading.x())
    << " rad";
  return s.str();
}

std::string describeFrame(const Eigen::Isometry3d& t) { return describe(t, t.linear().col(0)); }
/// A tag's printed face looks along its -z.
std::string describeTag(const Eigen::Isometry3d& t) { return describe(t, -t.linear().col(2)); }

}  // namespace

class AprilTagAlignerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    const std::string ns = namespaceRobotId(nh);
    try {
      params_ = alignerParamsFromRos(pnh, ns);
      aligner_ = std::make_unique<alignment::TagAligner>(params_.aligner);
    } catch (const std::exception& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
    log_throttle_ = ReasonThrottle(params_.log_period);
    diagnostics_ = std::make_unique<InputDiagnostics>(nh, "roam/AprilTagAligner", params_.robot_id, params_.log_period);
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh);

    aligned_pub_ = nh.advertise<std_msgs::Bool>("aligned", 1, true);
    realign_srv_ = pnh.advertiseService("realign", &AprilTagAlignerNodelet::onRealign, this);
    info_sub_ = nh.subscribe("camera/rgb/camera_info", 1, &AprilTagAlignerNodelet::onCameraInfo, this);
    tf_timer_ = nh.createTimer(ros::Duration(1.0 / params_.publish_rate), &AprilTagAlignerNodelet::onTfTimer, this);
    startCollecting();
    NODELET_INFO("aligning '%s' to %s: %s id %d (%.3f m) at %s (its face's yaw) in %s, %d consistent sightings within %.3f m / %.2f deg",
                 params_.odom_frame.c_str(), params_.world_frame.c_str(), params_.aligner.detector.family.c_str(),
                 params_.aligner.tag_id, params_.aligner.tag_size, describeTag(params_.aligner.world_T_tag).c_str(),
                 params_.world_frame.c_str(), params_.aligner.averaging.num_samples,
                 params_.aligner.averaging.max_position_deviation,
                 params_.aligner.averaging.max_angle_deviation * 180.0 / M_PI);
  }

  /// Forget the estimate, say so on `aligned`, and take images again.
  void startCollecting() {
    aligner_->reset();
    publishAligned(false);
    collect_start_ = ros::WallTime::now();
    image_sub_ = getNodeHandle().subscribe("camera/rgb/image", 1, &AprilTagAlignerNodelet::onImage, this);
  }

  void publishAligned(bool aligned) {
    std_msgs::Bool msg;
    msg.data = aligned;
    aligned_pub_.publish(msg);
  }

  bool onRealign(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    startCollecting();
    res.success = true;
    res.message = "estimate discarded; collecting " + std::to_string(params_.aligner.averaging.num_samples) +
                  " new sightings of tag " + std::to_string(params_.aligner.tag_id);
    NODELET_INFO("realign: %s", res.message.c_str());
    return true;
  }

  void onCameraInfo(const sensor_msgs::CameraInfoConstPtr& msg) { info_ = msg; }

  void onImage(const sensor_msgs::ImageConstPtr& msg) {
    if (aligner_->worldTOdom()) return;  // a frame queued before the subscription ended
    if (!info_) {
      drop("no camera_info yet", "image dropped: no camera_info received yet on " + info_sub_.getTopic());
      return;
    }
    alignment::GreyImage grey;
    alignment::PinholeIntrinsics intrinsics;
    try {
      if (info_->width != msg->width || info_->height != msg->height)
        throw std::invalid_argument("image is " + std::to_string(msg->width) + "x" + std::to_string(msg->height) +
                                    ", camera_info " + std::to_string(info_->width) + "x" +
                                    std::to_string(info_->height));
      intrinsics = intrinsicsFromCameraInfo(*info_);
      grey = greyFromImage(*msg);
    } catch (const std::invalid_argument& e) {
      if (diagnostics_->dropped("image", e.what())) NODELET_ERROR("image dropped: %s", e.what());
      return;
    }
    diagnostics_->accepted("image");
    if (hasDistortion(*info_) && log_throttle_.shouldLog("distortion"))
      NODELET_WARN("camera_info has distortion coefficients, which the tag pose ignores: subscribe a rectified image");

    alignment::AlignmentStep step = aligner_->find(grey, intrinsics);
    if (!step.detection) {
      warn("no tag", noTagReason(step));
      return;
    }
    Eigen::Isometry3d odom_T_camera;
    try {
      odom_T_camera = tf2::transformToEigen(tf_buffer_.lookupTransform(
          params_.odom_frame, msg->header.frame_id, msg->header.stamp, ros::Duration(params_.tf_timeout)));
    } catch (const tf2::TransformException& e) {
      drop("tag seen, no tf at the image's stamp", "tag seen but not used: no tf " + params_.odom_frame + " -> '" +
                                                       msg->header.frame_id + "' at the image's stamp: " + e.what());
      return;
    }
    aligner_->add(step, odom_T_camera);
    report(step);
  }

  std::string noTagReason(const alignment::AlignmentStep& step) const {
    const alignment::TagAlignerOptions& o = params_.aligner;
    std::string why = "not aligned, nothing published: " + o.detector.family + " id " + std::to_string(o.tag_id);
    if (step.copies > 1) return why + " seen " + std::to_string(step.copies) + " times in one image (copies of the tag?)";
    why += " not in view";
    if (!step.other_ids.empty()) {
      why += " (seen other ids:";
      for (const int id : step.other_ids) why += " " + std::to_string(id);
      why += ")";
    }
    return why;
  }

  void report(const alignment::AlignmentStep& step) {
    const alignment::PoseAveragerOptions& a = params_.aligner.averaging;
    switch (step.outcome) {
      case alignment::AlignmentStep::kCollecting:
        NODELET_DEBUG("sighting %zu of %d", step.samples, a.num_samples);
        break;
      case alignment::AlignmentStep::kInconsistent: {
        std::ostringstream s;
        s.precision(3);
        s << "not aligned: the last " << step.samples << " sightings disagree by up to " << step.spread.position
          << " m / " << step.spread.angle * 180.0 / M_PI << " deg from their mean (limits " << a.max_position_deviation
          << " m / " << a.max_angle_deviation * 180.0 / M_PI << " deg); is the tag or the robot moving?";
        warn("inconsistent", s.str());
        break;
      }
      case alignment::AlignmentStep::kAligned:
        image_sub_.shutdown();  // nothing more to learn until ~realign
        publishAligned(true);
        publishTf();
        NODELET_INFO("aligned in %.2f s: %s -> %s %s (%zu sightings within %.3f m / %.2f deg)",
                     (ros::WallTime::now() - collect_start_).toSec(), params_.world_frame.c_str(),
                     params_.odom_frame.c_str(), describeFrame(*aligner_->worldTOdom()).c_str(), step.samples,
                     step.spread.position, step.spread.angle * 180.0 / M_PI);
        break;
      case alignment::AlignmentStep::kNoTag:
        break;
    }
  }

  void warn(const std::string& reason, const std::string& text) {
    if (log_throttle_.shouldLog(reason)) NODELET_WARN("%s", text.c_str());
  }

  /// An image not used: counted on /diagnostics, logged at most once per ~log_period.
  void drop(const std::string& reason, const std::string& text) {
    if (diagnostics_->dropped("image", reason)) NODELET_WARN("%s", text.c_str());
  }

  void onTfTimer(const ros::TimerEvent&) { publishTf(); }

  void publishTf() {
    if (!aligner_->worldTOdom()) return;
    geometry_msgs::TransformStamped msg = tf2::eigenToTransform(*aligner_->worldTOdom());
    msg.header.stamp = ros::Time::now();
    msg.header.frame_id = params_.world_frame;
    msg.child_frame_id = params_.odom_frame;
    tf_broadcaster_.sendTransform(msg);
  }

  AprilTagAlignerParams params_;
  std::unique_ptr<alignment::TagAligner> aligner_;
  sensor_msgs::CameraInfoConstPtr info_;
  ros::WallTime collect_start_;
  ReasonThrottle log_throttle_;  ///< for what is not a dropped input (no tag in view, inconsistent sightings)
  std::unique_ptr<InputDiagnostics> diagnostics_;

  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  ros::Publisher aligned_pub_;
  ros::ServiceServer realign_srv_;
  ros::Subscriber image_sub_, info_sub_;
  ros::Timer tf_timer_;
};

}  // namespace roam

PLUGINLIB_EXPORT_CLASS(roam::AprilTagAlignerNodelet, nodelet::Nodelet)
