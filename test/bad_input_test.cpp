// Issue 11's bad-input matrix (test/bad_input.test: launch/explore.launch for robot1 with
// the viewpoint optimiser, no simulator): this node feeds each nodelet of the robot bad
// inputs and checks, for every case, that
//  (a) the node counted it: its /diagnostics status ("roam/<Node>: robot1", one
//      KeyValue per counter, InputDiagnostics) shows the counter for that reason up;
//  (b) the node lives on: a good input afterwards is taken (the map changes, the
//      follower takes the path, the optimiser answers the frontier path);
//  (c) the bad input changed nothing: the map (get_map: version and bytes), the path
//      the follower follows, the optimiser's last answer are as before.
// Floods (1 kHz for 1 s) are counted too, logged a few times only, and survived.
// Every wait has a timeout, so a broken node fails the test instead of hanging it.
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <roam/FollowerStatus.h>
#include <roam/GetSemanticOctomap.h>
#include <roam/MapStats.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Trigger.h>
#include <tf2_msgs/TFMessage.h>

#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "ros_test_support.h"

namespace {

using roam::test::waitFor;

const std::string kNs = "/robot1";
const std::string kCloudNode = "roam/SemanticCloud: robot1";
const std::string kMappingNode = "roam/SemanticMapping: robot1";
const std::string kFollowerNode = "roam/PathFollower: robot1";
const std::string kPlannerNode = "roam/SsmiPlanner: robot1";
const std::string kOptimizerNode = "roam/ViewpointOptimizer: robot1";
constexpr double kConnectTimeout = 30.0;  // [s] nodelets loading, topics connecting
constexpr double kCountTimeout = 4.0;     // [s] tf_timeout (0.5 s) + one /diagnostics period (1 s) + slack
constexpr uint16_t kWall = 2;             // config/classes_office.yaml
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

struct Point {
  float x, y, z;
};

/// An unorganised cloud with float32 fields x y z and (when `with_label`) a uint16
/// field label holding `label` for every point, 16 bytes a point.
sensor_msgs::PointCloud2 makeCloud(const std::vector<Point>& points, uint16_t label, const std::string& frame,
                                   const ros::Time& stamp, bool with_label = true) {
  sensor_msgs::PointCloud2 msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  msg.height = 1;
  msg.width = static_cast<uint32_t>(points.size());
  const char* names[] = {"x", "y", "z", "label"};
  for (uint32_t i = 0; i < (with_label ? 4u : 3u); ++i) {
    sensor_msgs::PointField f;
    f.name = names[i];
    f.offset = 4 * i;
    f.datatype = i == 3 ? sensor_msgs::PointField::UINT16 : sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    msg.fields.push_back(f);
  }
  msg.point_step = 16;
  msg.row_step = msg.point_step * msg.width;
  msg.data.assign(msg.row_step, 0);
  for (size_t p = 0; p < points.size(); ++p) {
    uint8_t* at = &msg.data[p * msg.point_step];
    std::memcpy(at, &points[p], 12);
    std::memcpy(at + 12, &label, 2);
  }
  return msg;
}

/// A 2 m x 2 m wall 2 m in front of the camera (camera frame: z forward).
std::vector<Point> wallPoints() {
  std::vector<Point> points;
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j) points.push_back({0.1f * i, 0.1f * j, 2.0f});
  return points;
}

/// The wall's cloud with x declared as an integer field (a layout the readers refuse).
sensor_msgs::PointCloud2 wallCloudWithIntegerX(const ros::Time& stamp) {
  sensor_msgs::PointCloud2 msg = makeCloud(wallPoints(), kWall, "robot1/camera", stamp);
  msg.fields[0].datatype = sensor_msgs::PointField::UINT32;
  return msg;
}

std::vector<Point> filled(float value) { return std::vector<Point>(wallPoints().size(), {value, value, value}); }

/// A path in `frame` through `poses` (x, y), heading along it.
nav_msgs::Path makePath(const std::vector<std::pair<double, double>>& poses, const std::string& frame,
                        const ros::Time& stamp) {
  nav_msgs::Path path;
  path.header.frame_id = frame;
  path.header.stamp = stamp;
  for (const auto& [x, y] : poses) {
    geometry_msgs::PoseStamped p;
    p.header = path.header;
    p.pose.position.x = x;
    p.pose.position.y = y;
    p.pose.orientation.w = 1.0;
    path.poses.push_back(p);
  }
  return path;
}

/// Connections to the nodelets and what they sent back.
class Harness {
 public:
  Harness() {
    tf_pub_ = nh_.advertise<tf2_msgs::TFMessage>("/tf", 100);
    cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>(kNs + "/semantic_cloud", 1000);
    depth_pub_ = nh_.advertise<sensor_msgs::Image>(kNs + "/camera/depth/image", 10);
    labels_pub_ = nh_.advertise<sensor_msgs::Image>(kNs + "/camera/labels/image", 10);
    info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>(kNs + "/camera/depth/camera_info", 10);
    path_pub_ = nh_.advertise<nav_msgs::Path>(kNs + "/planned_path", 1000);
    frontier_pub_ = nh_.advertise<nav_msgs::Path>(kNs + "/frontier_path", 10);
    grid_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>(kNs + "/projected_map", 10);
    status_pub_ = nh_.advertise<roam::FollowerStatus>(kNs + "/follower_status", 10);
    follower_sub_ = nh_.subscribe<roam::FollowerStatus>(
        kNs + "/follower_status", 10, [this](const roam::FollowerStatus::ConstPtr& m) {
          // This test's own follower_status messages (the planner's cases) carry contacts;
          // the follower's have none here (without a pose it never stalls).
          if (m->header.frame_id != "world" || m->contacts.size() > 0) return;
          std::lock_guard<std::mutex> lock(mutex_);
          follower_ = m;
        });
    optimizer_sub_ = nh_.subscribe<diagnostic_msgs::DiagnosticArray>(
        kNs + "/viewpoint_diagnostics", 10, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          optimizer_answer_ = m->header.stamp;
        });
    diagnostics_ = std::make_unique<roam::test::DiagnosticsRecord>(nh_);
    rosout_ = std::make_unique<roam::test::RosoutRecord>(nh_);
  }

  ::testing::AssertionResult connect() {
    if (!ros::service::waitForService(kNs + "/semantic_mapping/get_map", ros::Duration(kConnectTimeout)))
      return ::testing::AssertionFailure() << "get_map not advertised";
    const bool connected = waitFor(
        [&] {
          return tf_pub_.getNumSubscribers() > 0 && cloud_pub_.getNumSubscribers() > 0 &&
                 depth_pub_.getNumSubscribers() > 0 && labels_pub_.getNumSubscribers() > 0 &&
                 info_pub_.getNumSubscribers() > 0 && path_pub_.getNumSubscribers() > 0 &&
                 frontier_pub_.getNumSubscribers() > 0 && grid_pub_.getNumSubscribers() > 0 &&
                 status_pub_.getNumSubscribers() > 0 && follower_sub_.getNumPublishers() > 0 &&
                 diagnostics_->has(kCloudNode) && diagnostics_->has(kMappingNode) &&
                 diagnostics_->has(kFollowerNode) && diagnostics_->has(kPlannerNode) &&
                 diagnostics_->has(kOptimizerNode);
        },
        kConnectTimeout);
    if (!connected)
      return ::testing::AssertionFailure() << "the nodelets did not connect or report on /diagnostics within "
                                           << kConnectTimeout << " s";
    return ::testing::AssertionSuccess();
  }

  /// world -> robot1/camera at `stamp`: the camera 1 m above the world's origin.
  void publishTf(const ros::Time& stamp) {
    tf2_msgs::TFMessage tf;
    geometry_msgs::TransformStamped t;
    t.header.stamp = stamp;
    t.header.frame_id = "world";
    t.child_frame_id = "robot1/camera";
    t.transform.translation.z = 1.0;
    t.transform.rotation.w = 1.0;
    tf.transforms.push_back(t);
    tf_pub_.publish(tf);
  }

  /// A cloud at a new stamp with its transform published first; returns the stamp.
  ros::Time publishCloudWithTf(const std::function<sensor_msgs::PointCloud2(const ros::Time&)>& make) {
    const ros::Time stamp = ros::Time::now();
    publishTf(stamp);
    ros::WallDuration(0.05).sleep();
    cloud_pub_.publish(make(stamp));
    return stamp;
  }

  /// The map as get_map gives it: version and bytes; "" when get_map does not answer.
  std::string mapState() {
    roam::GetSemanticOctomap srv;
    if (!ros::service::call(kNs + "/semantic_mapping/get_map", srv)) return "";
    return std::to_string(srv.response.map.map_version) + ":" +
           std::string(srv.response.map.data.begin(), srv.response.map.data.end());
  }
  uint64_t mapVersion() {
    roam::GetSemanticOctomap srv;
    return ros::service::call(kNs + "/semantic_mapping/get_map", srv) ? srv.response.map.map_version : 0;
  }

  roam::FollowerStatus::ConstPtr follower() {
    std::lock_guard<std::mutex> lock(mutex_);
    return follower_;
  }
  /// The stamp of the path the follower follows now.
  std::string followerState() {
    const auto f = follower();
    return f ? std::to_string(f->path_stamp.toNSec()) + " " + std::to_string(f->state) : "none";
  }
  ros::Time optimizerAnswer() {
    std::lock_guard<std::mutex> lock(mutex_);
    return optimizer_answer_;
  }

  ros::NodeHandle nh_;
  ros::Publisher tf_pub_, cloud_pub_, depth_pub_, labels_pub_, info_pub_, path_pub_, frontier_pub_, grid_pub_,
      status_pub_;
  std::unique_ptr<roam::test::DiagnosticsRecord> diagnostics_;
  std::unique_ptr<roam::test::RosoutRecord> rosout_;

 private:
  ros::Subscriber follower_sub_, optimizer_sub_;
  std::mutex mutex_;
  roam::FollowerStatus::ConstPtr follower_;
  ros::Time optimizer_answer_;
};

Harness* harness = nullptr;

/// One bad input: who must count it, under which counter (every part in the key), how
/// it is sent, and what it must leave unchanged.
struct BadInput {
  std::string what;
  std::string node;
  std::vector<std::string> counter;
  std::function<void()> publish;
  std::function<std::string()> state;
};

void expectCountedAndHarmless(const BadInput& input) {
  SCOPED_TRACE(input.what);
  roam::test::DiagnosticsRecord& diagnostics = *harness->diagnostics_;
  const uint64_t before = diagnostics.countWith(input.node, input.counter);
  const std::string state = input.state();
  ASSERT_NE(state, "") << "no state to compare before " << input.what;
  input.publish();
  EXPECT_TRUE(waitFor([&] { return diagnostics.countWith(input.node, input.counter) > before; }, kCountTimeout))
      << input.node << " did not count it on /diagnostics (counter with '" << input.counter.front() << "', still "
      << before << ")";
  EXPECT_EQ(diagnostics.level(input.node), diagnostic_msgs::DiagnosticStatus::WARN)
      << input.node << " is not WARN right after a drop";
  EXPECT_TRUE(input.state() == state) << "the bad input changed what it must not";
}

/// A label image of 16x12 pixels of class `label`, a 32FC1 depth image of 2 m and their
/// camera_info, all at `stamp` in robot1/camera.
struct Images {
  sensor_msgs::Image depth, labels;
  sensor_msgs::CameraInfo info;
};

Images makeImages(const ros::Time& stamp) {
  Images im;
  const uint32_t w = 16, h = 12;
  im.info.header.stamp = im.depth.header.stamp = im.labels.header.stamp = stamp;
  im.info.header.frame_id = im.depth.header.frame_id = im.labels.header.frame_id = "robot1/camera";
  im.info.width = w;
  im.info.height = h;
  im.info.K = {10.0, 0.0, 8.0, 0.0, 10.0, 6.0, 0.0, 0.0, 1.0};
  im.depth.width = im.labels.width = w;
  im.depth.height = im.labels.height = h;
  im.depth.encoding = "32FC1";
  im.depth.step = 4 * w;
  const float two = 2.0f;
  for (uint32_t i = 0; i < w * h; ++i)
    im.depth.data.insert(im.depth.data.end(), reinterpret_cast<const uint8_t*>(&two),
                         reinterpret_cast<const uint8_t*>(&two) + 4);
  im.labels.encoding = "mono8";
  im.labels.step = w;
  im.labels.data.assign(w * h, kWall);
  return im;
}

void publishImages(const std::function<void(Images&)>& alter) {
  const ros::Time stamp = ros::Time::now();
  Images im = makeImages(stamp);
  alter(im);
  harness->publishTf(stamp);
  ros::WallDuration(0.05).sleep();
  harness->info_pub_.publish(im.info);
  harness->labels_pub_.publish(im.labels);
  harness->depth_pub_.publish(im.depth);
}

/// Sends `publish` at 1 kHz for one second.
void flood(const std::function<void()>& publish) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(1.0);
  ros::WallTime next = ros::WallTime::now();
  while (ros::WallTime::now() < end) {
    publish();
    next += ros::WallDuration(0.001);
    ros::WallTime::sleepUntil(next);
  }
}

/// How many /rosout lines since `from` hold `text`.
size_t logLines(size_t from, const std::string& text) {
  size_t i = 0;
  return harness->rosout_->count([&](const rosgraph_msgs::Log& m) {
    return i++ >= from && m.msg.find(text) != std::string::npos;
  });
}

/// `input` sent at 1 kHz for a second: most of ~1000 are counted (the rest shed by the
/// subscriber's queue), the log names the problem (`log_text`) a few times only, and the
/// flood changes nothing.
void expectFloodCountedAndHarmless(const BadInput& input, const std::string& log_text) {
  SCOPED_TRACE(input.what);
  roam::test::DiagnosticsRecord& diagnostics = *harness->diagnostics_;
  const uint64_t before = diagnostics.countWith(input.node, input.counter);
  const std::string state = input.state();
  ASSERT_NE(state, "") << "no state to compare before " << input.what;
  const size_t log_from = harness->rosout_->size();
  flood(input.publish);
  EXPECT_TRUE(waitFor([&] { return diagnostics.countWith(input.node, input.counter) > before + 100; }, kCountTimeout))
      << "fewer than 100 of ~1000 were counted (" << diagnostics.countWith(input.node, input.counter) << " - "
      << before << ")";
  EXPECT_LE(logLines(log_from, log_text), 4u) << "the drops are not throttled in the log";
  EXPECT_TRUE(input.state() == state) << "the flood changed what it must not";
}

// --- roam/SemanticCloud and roam/SemanticMapping ---------------------------------------

/// The stamp of the last cloud goodCloudIsMapped() sent.
ros::Time last_good_cloud;

/// A good cloud changes the map (so that unchanged maps below mean something).
::testing::AssertionResult goodCloudIsMapped() {
  const uint64_t version = harness->mapVersion();
  last_good_cloud = harness->publishCloudWithTf(
      [](const ros::Time& stamp) { return makeCloud(wallPoints(), kWall, "robot1/camera", stamp); });
  if (!waitFor([&] { return harness->mapVersion() > version; }, 5.0))
    return ::testing::AssertionFailure() << "a good cloud was not mapped (map version stays " << version << ")";
  return ::testing::AssertionSuccess();
}

TEST(BadInput, MappingCountsDropsKeepsTheMapAndMapsOn) {
  ASSERT_TRUE(harness->connect());
  ASSERT_TRUE(goodCloudIsMapped());
  const auto map = [] { return harness->mapState(); };
  auto cloud = [](std::vector<Point> points, uint16_t label, std::string frame = "robot1/camera") {
    return [=] {
      harness->publishCloudWithTf([&](const ros::Time& stamp) { return makeCloud(points, label, frame, stamp); });
    };
  };
  const std::vector<BadInput> inputs = {
      {"a cloud of NaN points", kMappingNode, {"dropped semantic_cloud points: non-finite"}, cloud(filled(kNaN), kWall), map},
      {"a cloud of NaN points, as a whole", kMappingNode, {"dropped semantic_cloud: no usable point"},
       cloud(filled(kNaN), kWall), map},
      {"a cloud of infinite points", kMappingNode, {"dropped semantic_cloud points: non-finite"},
       cloud(filled(kInf), kWall), map},
      {"a cloud of huge coordinates (1e7 m)", kMappingNode, {"dropped semantic_cloud points: out of the map's bounds"},
       cloud(filled(1e7f), kWall), map},
      {"labels beyond the palette", kMappingNode, {"dropped semantic_cloud points: class not in ~classes"},
       cloud(wallPoints(), 999), map},
      {"an empty cloud", kMappingNode, {"dropped semantic_cloud: empty"}, cloud({}, kWall), map},
      {"a cloud without a label field", kMappingNode, {"dropped semantic_cloud: the cloud has no 'label' field"},
       [] {
         harness->publishCloudWithTf([](const ros::Time& stamp) {
           return makeCloud(wallPoints(), kWall, "robot1/camera", stamp, false);
         });
       },
       map},
      {"a cloud whose x is an integer", kMappingNode, {"dropped semantic_cloud: field 'x' has datatype"},
       [] { harness->publishCloudWithTf(wallCloudWithIntegerX); },
       map},
      {"a cloud with fewer bytes than its size says", kMappingNode, {"dropped semantic_cloud: data holds"},
       [] {
         harness->publishCloudWithTf([](const ros::Time& stamp) {
           sensor_msgs::PointCloud2 msg = makeCloud(wallPoints(), kWall, "robot1/camera", stamp);
           msg.data.resize(msg.data.size() / 2);
           return msg;
         });
       },
       map},
      {"a cloud in an unknown frame", kMappingNode, {"dropped semantic_cloud: unknown frame"},
       cloud(wallPoints(), kWall, "nowhere"), map},
      {"a cloud after tf went stale (no transform for 1.5 s)", kMappingNode,
       {"dropped semantic_cloud: no transform at its stamp"},
       [] {
         ros::WallDuration(1.5).sleep();
         harness->cloud_pub_.publish(makeCloud(wallPoints(), kWall, "robot1/camera", ros::Time::now()));
       },
       map},
      {"a cloud stamped before the last one (clock jumped back)", kMappingNode,
       {"dropped semantic_cloud: stamp older than the last cloud"},
       [] {
         // Just before the last good cloud, with a transform at its stamp: only being
         // late keeps it out of the map.
         const ros::Time old = last_good_cloud - ros::Duration(0.01);
         harness->publishTf(old);
         harness->cloud_pub_.publish(makeCloud(wallPoints(), kWall, "robot1/camera", old));
       },
       map},
      {"a label image of another size than camera_info", kCloudNode, {"dropped images:", "label image"},
       [] {
         publishImages([](Images& im) {
           im.labels.width /= 2;
           im.labels.step /= 2;
           im.labels.data.resize(im.labels.step * im.labels.height);
         });
       },
       map},
      {"a depth image in bgr8", kCloudNode, {"dropped images:", "encoding"},
       [] {
         publishImages([](Images& im) {
           im.depth.encoding = "bgr8";
           im.depth.step = 3 * im.depth.width;
           im.depth.data.assign(im.depth.step * im.depth.height, 0);
         });
       },
       map},
      {"a camera_info without intrinsics", kCloudNode, {"dropped images:", "PinholeCamera"},
       [] { publishImages([](Images& im) { im.info.K.fill(0.0); }); }, map},
  };
  for (const BadInput& input : inputs) expectCountedAndHarmless(input);

  // Still mapping, from clouds and from images.
  EXPECT_TRUE(goodCloudIsMapped());
  const uint64_t images = harness->diagnostics_->count(kCloudNode, "accepted images");
  const uint64_t version = harness->mapVersion();
  publishImages([](Images&) {});
  EXPECT_TRUE(harness->diagnostics_->waitAbove(kCloudNode, "accepted images", images, kCountTimeout))
      << "roam/SemanticCloud takes no good images after the bad ones";
  EXPECT_TRUE(waitFor([&] { return harness->mapVersion() > version; }, 5.0)) << "the good images were not mapped";
}

TEST(BadInput, MappingSurvivesAFloodOfBadClouds) {
  ASSERT_TRUE(harness->connect());
  const sensor_msgs::PointCloud2 bad = makeCloud(wallPoints(), kWall, "robot1/camera", ros::Time::now(), false);
  expectFloodCountedAndHarmless({"clouds without labels", kMappingNode,
                                 {"dropped semantic_cloud: the cloud has no 'label' field"},
                                 [&] { harness->cloud_pub_.publish(bad); }, [] { return harness->mapState(); }},
                                "has no 'label' field");
  EXPECT_TRUE(goodCloudIsMapped()) << "after the flood";
}

TEST(BadInput, SemanticCloudSurvivesAFloodOfBadImages) {
  ASSERT_TRUE(harness->connect());
  // A synchronised triple whose depth image is bgr8: every one reaches the converter.
  const ros::Time stamp = ros::Time::now();
  Images bad = makeImages(stamp);
  bad.depth.encoding = "bgr8";
  bad.depth.step = 3 * bad.depth.width;
  bad.depth.data.assign(bad.depth.step * bad.depth.height, 0);
  harness->publishTf(stamp);
  expectFloodCountedAndHarmless({"depth images in bgr8", kCloudNode, {"dropped images:", "encoding"},
                                 [&] {
                                   bad.info.header.stamp = bad.labels.header.stamp = bad.depth.header.stamp +=
                                       ros::Duration(0.001);
                                   harness->info_pub_.publish(bad.info);
                                   harness->labels_pub_.publish(bad.labels);
                                   harness->depth_pub_.publish(bad.depth);
                                 },
                                 [] { return harness->mapState(); }},
                                "encoding");
  const uint64_t version = harness->mapVersion();
  publishImages([](Images&) {});
  EXPECT_TRUE(waitFor([&] { return harness->mapVersion() > version; }, 5.0)) << "good images after the flood";
}

// --- roam/PathFollower --------------------------------------------------------------------

const std::vector<std::pair<double, double>> kStraight = {{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}};

/// A good path is taken: the follower reports it (its stamp) as the path it follows.
::testing::AssertionResult followerTakes(const nav_msgs::Path& path, uint8_t state) {
  harness->path_pub_.publish(path);
  if (!waitFor(
          [&] {
            const auto f = harness->follower();
            return f && f->path_stamp == path.header.stamp && f->state == state;
          },
          3.0))
    return ::testing::AssertionFailure() << "the follower did not take the path stamped " << path.header.stamp
                                         << " (it reports " << harness->followerState() << ")";
  return ::testing::AssertionSuccess();
}

TEST(BadInput, FollowerCountsBadPathsAndGridsAndFollowsOn) {
  ASSERT_TRUE(harness->connect());
  ASSERT_TRUE(followerTakes(makePath(kStraight, "world", ros::Time::now()), roam::FollowerStatus::FOLLOWING));
  const auto follows = [] { return harness->followerState(); };
  auto path = [](nav_msgs::Path p) { return [p] { harness->path_pub_.publish(p); }; };
  nav_msgs::Path nan_pose = makePath(kStraight, "world", ros::Time::now() + ros::Duration(1.0));
  nan_pose.poses[1].pose.position.y = std::numeric_limits<double>::quiet_NaN();
  nav_msgs::Path bad_orientation = makePath(kStraight, "world", ros::Time::now() + ros::Duration(2.0));
  bad_orientation.poses[2].pose.orientation.w = 0.0;
  nav_msgs::OccupancyGrid short_grid;
  short_grid.header.frame_id = "world";
  short_grid.info.resolution = 0.2f;
  short_grid.info.width = 10;
  short_grid.info.height = 10;
  short_grid.info.origin.orientation.w = 1.0;
  short_grid.data.assign(50, 0);
  nav_msgs::OccupancyGrid nowhere_grid = short_grid;
  nowhere_grid.header.frame_id = "nowhere";
  nowhere_grid.data.assign(100, 0);
  const std::vector<BadInput> inputs = {
      {"a path in an unknown frame", kFollowerNode, {"dropped planned_path: frame not ~world_frame"},
       path(makePath(kStraight, "nowhere", ros::Time::now() + ros::Duration(3.0))), follows},
      {"a path with a NaN pose", kFollowerNode, {"dropped planned_path:", "non-finite position"}, path(nan_pose),
       follows},
      {"a path with a zero orientation", kFollowerNode, {"dropped planned_path:", "non-unit orientation"},
       path(bad_orientation), follows},
      {"a grid with fewer cells than its size", kFollowerNode, {"dropped projected_map: the grid holds"},
       [short_grid] { harness->grid_pub_.publish(short_grid); }, follows},
      {"a grid in an unknown frame", kFollowerNode, {"dropped projected_map: frame not ~world_frame"},
       [nowhere_grid] { harness->grid_pub_.publish(nowhere_grid); }, follows},
      // obstacle_cloud is the mapper's semantic_cloud (explore.launch).
      {"an obstacle cloud whose x is an integer", kFollowerNode, {"dropped obstacle_cloud: malformed"},
       [] { harness->publishCloudWithTf(wallCloudWithIntegerX); },
       follows},
      {"an obstacle cloud in an unknown frame", kFollowerNode, {"dropped obstacle_cloud: no transform at its stamp"},
       [] {
         harness->publishCloudWithTf(
             [](const ros::Time& stamp) { return makeCloud(wallPoints(), kWall, "nowhere", stamp); });
       },
       follows},
  };
  for (const BadInput& input : inputs) expectCountedAndHarmless(input);

  // An empty path is no bad input: it stops the follower.
  const uint64_t accepted = harness->diagnostics_->count(kFollowerNode, "accepted planned_path");
  EXPECT_TRUE(followerTakes(makePath({}, "", ros::Time::now() + ros::Duration(4.0)), roam::FollowerStatus::IDLE));
  EXPECT_TRUE(harness->diagnostics_->waitAbove(kFollowerNode, "accepted planned_path", accepted, kCountTimeout));
  EXPECT_TRUE(followerTakes(makePath(kStraight, "world", ros::Time::now() + ros::Duration(5.0)),
                            roam::FollowerStatus::FOLLOWING))
      << "after the bad inputs";
}

TEST(BadInput, FollowerSurvivesAFloodOfBadPaths) {
  ASSERT_TRUE(harness->connect());
  const nav_msgs::Path bad = makePath(kStraight, "nowhere", ros::Time::now() + ros::Duration(10.0));
  expectFloodCountedAndHarmless({"paths in an unknown frame", kFollowerNode,
                                 {"dropped planned_path: frame not ~world_frame"},
                                 [&] { harness->path_pub_.publish(bad); }, [] { return harness->followerState(); }},
                                "planned_path dropped");
  EXPECT_TRUE(followerTakes(makePath(kStraight, "world", ros::Time::now() + ros::Duration(11.0)),
                            roam::FollowerStatus::FOLLOWING))
      << "after the flood";
}

// --- roam/SsmiPlanner ---------------------------------------------------------------------

TEST(BadInput, PlannerCountsBadFollowerContactsAndAnswers) {
  ASSERT_TRUE(harness->connect());
  auto status = [](const std::string& frame, double x) {
    return [=] {
      roam::FollowerStatus s;
      s.header.stamp = ros::Time::now();
      s.header.frame_id = frame;
      geometry_msgs::Point p;
      p.x = x;
      s.contacts.push_back(p);
      harness->status_pub_.publish(s);
    };
  };
  // The planner shows nothing of its contacts: that it answers ~plan is what can be seen.
  const auto answers = [] {
    std_srvs::Trigger plan;
    return ros::service::call(kNs + "/ssmi_planner/plan", plan) ? std::string("answers") : std::string("");
  };
  const std::vector<BadInput> inputs = {
      {"contacts in an unknown frame", kPlannerNode, {"dropped follower_status contacts: frame not ~world_frame"},
       status("nowhere", 1.0), answers},
      {"a NaN contact", kPlannerNode, {"dropped follower_status contacts: not finite"},
       status("world", std::numeric_limits<double>::quiet_NaN()), answers},
  };
  for (const BadInput& input : inputs) expectCountedAndHarmless(input);
  expectFloodCountedAndHarmless(inputs[1], "not finite");
}

// --- roam/ViewpointOptimizer --------------------------------------------------------------

TEST(BadInput, OptimizerCountsBadFrontierPathsAndAnswersGoodOnes) {
  ASSERT_TRUE(harness->connect());
  const auto answer = [] { return std::to_string(harness->optimizerAnswer().toNSec()); };
  nav_msgs::Path nan_pose = makePath(kStraight, "world", ros::Time::now() + ros::Duration(21.0));
  nan_pose.poses[0].pose.position.x = std::numeric_limits<double>::infinity();
  const std::vector<BadInput> inputs = {
      {"a frontier path in an unknown frame", kOptimizerNode, {"dropped frontier_path: frame not ~world_frame"},
       [] { harness->frontier_pub_.publish(makePath(kStraight, "nowhere", ros::Time::now() + ros::Duration(20.0))); },
       answer},
      {"a frontier path with an infinite pose", kOptimizerNode, {"dropped frontier_path:", "non-finite position"},
       [nan_pose] { harness->frontier_pub_.publish(nan_pose); }, answer},
  };
  for (const BadInput& input : inputs) expectCountedAndHarmless(input);
  expectFloodCountedAndHarmless(inputs[0], "frontier path dropped");
  const nav_msgs::Path good = makePath(kStraight, "world", ros::Time::now() + ros::Duration(22.0));
  harness->frontier_pub_.publish(good);
  EXPECT_TRUE(waitFor([&] { return harness->optimizerAnswer() == good.header.stamp; }, 10.0))
      << "the optimiser did not answer a good frontier path after the bad ones";
}

}  // namespace

int main(int argc, char** argv) { return roam::test::runTests(argc, argv, "roam_bad_input_test", harness); }
