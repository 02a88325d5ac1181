// roam/SemanticCloud: depth image + label image (+ RGB) + camera_info -> labelled
// sensor_msgs/PointCloud2 in the camera frame. A thin adapter around
// roam::projectDepthLabels (depth_projection.h).
#include <message_filters/subscriber.h>
#include <message_filters/sync_policies/approximate_time.h>
#include <message_filters/synchronizer.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>

#include <algorithm>
#include <array>
#include <memory>

#include "semantic_octomap/depth_projection.h"
#include "semantic_octomap/ros/cloud_conversion.h"
#include "semantic_octomap/ros/input_diagnostics.h"
#include "semantic_octomap/ros/param_checks.h"

namespace roam {

class SemanticCloudNodelet : public nodelet::Nodelet {
 private:
  using Image = sensor_msgs::Image;
  using CameraInfo = sensor_msgs::CameraInfo;
  using DepthLabelsPolicy = message_filters::sync_policies::ApproximateTime<Image, Image, CameraInfo>;
  using DepthLabelsRgbPolicy = message_filters::sync_policies::ApproximateTime<Image, Image, CameraInfo, Image>;

  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    std::string missing_depth;
    int queue_size = 10;
    bool use_rgb = false;
    pnh.param("decimation", options_.decimation, options_.decimation);
    pnh.param("max_range", options_.max_range, options_.max_range);
    pnh.param("missing_depth", missing_depth, std::string("skip"));
    pnh.param("use_rgb", use_rgb, use_rgb);
    pnh.param("camera_frame", camera_frame_, camera_frame_);
    pnh.param("queue_size", queue_size, queue_size);
    try {
      options_.missing_depth = missingDepthFromString(missing_depth);
      options_.validate();
      if (queue_size < 1) throw std::invalid_argument("~queue_size must be at least 1");
    } catch (const std::invalid_argument& e) {
      NODELET_FATAL("parameters: %s", e.what());
      throw;
    }

    diagnostics_ = std::make_unique<InputDiagnostics>(nh, "roam/SemanticCloud", namespaceRobotId(nh));
    cloud_pub_ = nh.advertise<sensor_msgs::PointCloud2>("semantic_cloud", 5);
    depth_sub_.subscribe(nh, "depth/image", queue_size);
    labels_sub_.subscribe(nh, "labels/image", queue_size);
    info_sub_.subscribe(nh, "depth/camera_info", queue_size);
    if (use_rgb) {
      rgb_sub_.subscribe(nh, "rgb/image", queue_size);
      rgb_sync_ = std::make_unique<message_filters::Synchronizer<DepthLabelsRgbPolicy>>(
          DepthLabelsRgbPolicy(queue_size), depth_sub_, labels_sub_, info_sub_, rgb_sub_);
      rgb_sync_->registerCallback(&SemanticCloudNodelet::onImages, this);
    } else {
      sync_ = std::make_unique<message_filters::Synchronizer<DepthLabelsPolicy>>(DepthLabelsPolicy(queue_size),
                                                                                 depth_sub_, labels_sub_, info_sub_);
      sync_->registerCallback(&SemanticCloudNodelet::onDepthAndLabels, this);
    }
  }

  static ImageView view(const Image& image) {
    return {image.data.data(), static_cast<int>(image.width), static_cast<int>(image.height), image.step,
            image.is_bigendian != 0, image.data.size()};
  }

  void onDepthAndLabels(const sensor_msgs::ImageConstPtr& depth, const sensor_msgs::ImageConstPtr& labels,
                        const sensor_msgs::CameraInfoConstPtr& info) {
    onImages(depth, labels, info, nullptr);
  }

  void onImages(const sensor_msgs::ImageConstPtr& depth, const sensor_msgs::ImageConstPtr& labels,
                const sensor_msgs::CameraInfoConstPtr& info, const sensor_msgs::ImageConstPtr& rgb) {
    try {
      // P holds the rectified image's intrinsics; drivers that leave it empty have only K.
      const int width = static_cast<int>(info->width), height = static_cast<int>(info->height);
      std::array<double, 12> p;
      std::array<double, 9> k;
      std::copy(info->P.begin(), info->P.end(), p.begin());
      std::copy(info->K.begin(), info->K.end(), k.begin());
      const PinholeCamera camera = p[0] > 0.0 ? PinholeCamera::fromP(width, height, p) : PinholeCamera::fromK(width, height, k);
      const ImageView rgb_view = rgb ? view(*rgb) : ImageView();
      ProjectionReport report;
      const LabelledCloud cloud = projectDepthLabels(
          camera, view(*depth), depthEncodingFromString(depth->encoding), view(*labels),
          labelEncodingFromString(labels->encoding), rgb ? &rgb_view : nullptr,
          rgb ? colourEncodingFromString(rgb->encoding) : ColourEncoding::kRgb8, options_, &report);
      std_msgs::Header header = depth->header;
      if (!camera_frame_.empty()) header.frame_id = camera_frame_;
      cloud_pub_.publish(toPointCloud2(cloud, header));
      diagnostics_->accepted("images");
    } catch (const std::invalid_argument& e) {
      if (diagnostics_->dropped("images", e.what()))
        NODELET_ERROR("images at t = %.3f dropped: %s (depth '%s' %ux%u, labels '%s' %ux%u)",
                      depth->header.stamp.toSec(), e.what(), depth->encoding.c_str(), depth->width, depth->height,
                      labels->encoding.c_str(), labels->width, labels->height);
    }
  }

  DepthProjectionOptions options_;
  std::unique_ptr<InputDiagnostics> diagnostics_;
  std::string camera_frame_;
  ros::Publisher cloud_pub_;
  message_filters::Subscriber<Image> depth_sub_, labels_sub_, rgb_sub_;
  message_filters::Subscriber<CameraInfo> info_sub_;
  std::unique_ptr<message_filters::Synchronizer<DepthLabelsPolicy>> sync_;
  std::unique_ptr<message_filters::Synchronizer<DepthLabelsRgbPolicy>> rgb_sync_;
};

}  // namespace roam

PLUGINLIB_EXPORT_CLASS(roam::SemanticCloudNodelet, nodelet::Nodelet)
