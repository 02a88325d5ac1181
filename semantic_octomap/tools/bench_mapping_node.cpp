// bench_mapping_node: the mapping pipeline of one robot (roam/SemanticCloud and
// roam/SemanticMapping, loaded in this process as in a nodelet manager) fed with
// synthetic 640x480 depth + label frames as fast as it accepts them. Prints
// `clouds_per_s` and `mean_latency_ms` (cloud stamp -> map updated, from map_stats).
//
//   roslaunch roam bench_mapping.launch        (starts a master; or rosrun with one)
//
// Frames are rendered before timing starts; at most two are in flight, so the
// pipeline never idles and never drops a frame.
#include <nodelet/loader.h>
#include <ros/ros.h>
#include <roam/MapStats.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/transform_broadcaster.h>

#include <Eigen/Geometry>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <random>

#include "tools/synthetic_scene.h"

namespace {

using namespace roam::synthetic;

constexpr int kFrames = 40;
constexpr double kResolution = 0.2;
const char* kCameraFrame = "bench_camera";

struct Frame {
  CameraPose pose;
  sensor_msgs::ImagePtr depth, labels;
};

XmlRpc::XmlRpcValue paletteParam(const roam::ClassPalette& palette) {
  XmlRpc::XmlRpcValue list;
  list.setSize(palette.size());
  for (int i = 0; i < palette.size(); ++i) {
    const roam::SemanticClass& c = palette.at(i);
    list[i]["id"] = static_cast<int>(c.id);
    list[i]["name"] = c.name;
    list[i]["colour"].setSize(3);
    list[i]["colour"][0] = static_cast<int>(c.colour.r);
    list[i]["colour"][1] = static_cast<int>(c.colour.g);
    list[i]["colour"][2] = static_cast<int>(c.colour.b);
  }
  return list;
}

template <class T>
sensor_msgs::ImagePtr image(const Intrinsics& camera, const std::vector<T>& pixels, const std::string& encoding) {
  auto msg = boost::make_shared<sensor_msgs::Image>();
  msg->header.frame_id = kCameraFrame;
  msg->width = camera.width;
  msg->height = camera.height;
  msg->encoding = encoding;
  msg->step = camera.width * sizeof(T);
  msg->data.resize(pixels.size() * sizeof(T));
  std::memcpy(msg->data.data(), pixels.data(), msg->data.size());
  return msg;
}

std::vector<Frame> renderFrames(const Intrinsics& camera) {
  const Scene scene = street::makeScene();
  RenderOptions options;
  options.max_range = 12.0;
  options.noise.range_sigma = 0.1;
  options.noise.mislabel_rate = 0.05;
  options.noise.classes = street::classIds();
  std::mt19937 rng(7);
  std::vector<Frame> frames;
  for (int i = 0; i < kFrames; ++i) {
    // Down the street, looking ahead and slightly to both sides.
    const CameraPose pose = CameraPose::fromYawPitch(point3d(0.25f * i, 0.0f, 1.2f), 0.3 * std::sin(0.4 * i), 0.05);
    const Rendering r = render(scene, camera, pose, options, rng);
    frames.push_back({pose, image(camera, r.depth, "32FC1"), image(camera, r.labels, "mono16")});
  }
  return frames;
}

geometry_msgs::TransformStamped cameraTransform(const CameraPose& pose, const ros::Time& stamp) {
  // Rotation matrix columns: right, down, forward (world_R_optical) -> quaternion.
  const double m[3][3] = {{pose.right.x(), pose.down.x(), pose.forward.x()},
                          {pose.right.y(), pose.down.y(), pose.forward.y()},
                          {pose.right.z(), pose.down.z(), pose.forward.z()}};
  const Eigen::Matrix3d rotation = (Eigen::Matrix3d() << m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0],
                                    m[2][1], m[2][2]).finished();
  const Eigen::Quaterniond q(rotation);
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = "world";
  t.child_frame_id = kCameraFrame;
  t.transform.translation.x = pose.position.x();
  t.transform.translation.y = pose.position.y();
  t.transform.translation.z = pose.position.z();
  t.transform.rotation.w = q.w();
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "bench_mapping_node");
  ros::NodeHandle nh;
  const Intrinsics camera = street::camera();
  std::printf("rendering %d frames of %dx%d...\n", kFrames, camera.width, camera.height);
  const std::vector<Frame> frames = renderFrames(camera);

  const std::string ns = ros::this_node::getName();
  ros::param::set(ns + "/semantic_mapping/resolution", kResolution);
  ros::param::set(ns + "/semantic_mapping/classes", paletteParam(street::palette()));
  // map_stats tells when a cloud is in; faster would cost the pipeline its statistics.
  ros::param::set(ns + "/semantic_mapping/publish_rate", 20.0);
  ros::param::set(ns + "/semantic_mapping/max_range", 10.0);
  ros::param::set(ns + "/semantic_mapping/queue_size", 4);
  ros::param::set(ns + "/semantic_cloud/max_range", 10.0);
  const std::string depth = ns + "/depth/image", labels = ns + "/labels/image", info = ns + "/depth/camera_info",
                    cloud = ns + "/semantic_cloud", stats = ns + "/map_stats";
  nodelet::Loader loader;
  const nodelet::M_string cloud_remap{{"depth/image", depth}, {"labels/image", labels},
                                      {"depth/camera_info", info}, {"semantic_cloud", cloud}};
  const nodelet::M_string mapping_remap{{"semantic_cloud", cloud}, {"map_stats", stats}};
  if (!loader.load(ns + "/semantic_cloud", "roam/SemanticCloud", cloud_remap, {}) ||
      !loader.load(ns + "/semantic_mapping", "roam/SemanticMapping", mapping_remap, {})) {
    std::fprintf(stderr, "bench_mapping_node: cannot load the roam nodelets (is the workspace sourced?)\n");
    return 1;
  }

  std::atomic<uint64_t> inserted{0};
  roam::MapStats last;
  std::mutex last_mutex;
  ros::Subscriber stats_sub = nh.subscribe<roam::MapStats>(stats, 10, [&](const roam::MapStatsConstPtr& m) {
    std::lock_guard<std::mutex> lock(last_mutex);
    last = *m;
    inserted = m->clouds_inserted;
  });
  ros::Publisher depth_pub = nh.advertise<sensor_msgs::Image>(depth, 4);
  ros::Publisher labels_pub = nh.advertise<sensor_msgs::Image>(labels, 4);
  ros::Publisher info_pub = nh.advertise<sensor_msgs::CameraInfo>(info, 4);
  tf2_ros::TransformBroadcaster tf;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::Duration(1.0).sleep();  // connections

  sensor_msgs::CameraInfo info_msg;
  info_msg.header.frame_id = kCameraFrame;
  info_msg.width = camera.width;
  info_msg.height = camera.height;
  info_msg.K = {camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1};
  info_msg.P = {camera.fx, 0, camera.cx, 0, 0, camera.fy, camera.cy, 0, 0, 0, 1, 0};

  const ros::WallTime start = ros::WallTime::now();
  for (int i = 0; i < kFrames && ros::ok(); ++i) {
    const ros::WallTime wait_start = ros::WallTime::now();
    while (static_cast<int>(inserted) + 2 <= i && ros::ok()) {
      if ((ros::WallTime::now() - wait_start).toSec() > 10.0) {
        std::fprintf(stderr, "bench_mapping_node: frame %d not inserted within 10 s\n", i - 2);
        return 1;
      }
      ros::WallDuration(0.0005).sleep();
    }
    const ros::Time stamp = ros::Time::now();
    tf.sendTransform(cameraTransform(frames[i].pose, stamp));
    frames[i].depth->header.stamp = frames[i].labels->header.stamp = info_msg.header.stamp = stamp;
    info_pub.publish(info_msg);
    labels_pub.publish(frames[i].labels);
    depth_pub.publish(frames[i].depth);
  }
  while (static_cast<int>(inserted) < kFrames && ros::ok()) {
    if ((ros::WallTime::now() - start).toSec() > 120.0) {
      std::fprintf(stderr, "bench_mapping_node: only %lu of %d clouds inserted\n", static_cast<unsigned long>(inserted.load()), kFrames);
      return 1;
    }
    ros::WallDuration(0.0005).sleep();
  }
  const double elapsed = (ros::WallTime::now() - start).toSec();
  std::lock_guard<std::mutex> lock(last_mutex);
  std::printf("frames: %d\nresolution: %.2f\nimage: %dx%d\n", kFrames, kResolution, camera.width, camera.height);
  std::printf("clouds_per_s: %.2f\nmean_latency_ms: %.2f\nmean_insert_ms: %.2f\nclouds_dropped: %lu\nleaves: %u\n",
              kFrames / elapsed, last.mean_latency_ms, last.mean_insert_ms,
              static_cast<unsigned long>(last.clouds_dropped), last.leaves);
  std::printf("target clouds_per_s >= 15: %s\n", kFrames / elapsed >= 15.0 ? "met" : "missed");
  return 0;
}
