// roam/ViewpointOptimizer on its own (test/viewpoint_optimizer.test). This node plays
// the mapper and the planner: it sends a synthetic semantic map on robot1/semantic_octomap
// (two explored rooms of 4 m x 4 m with unknown space around them, a 1.4 m door between
// them and a cabinet) and frontier paths on robot1/frontier_path, then checks
//  - before any map, a frontier path goes to the follower as it is, with a warning;
//  - with the map: T optimised viewpoints; f per iteration never decreases (Alg. 4);
//    the follower's planned_path keeps the frontier path's stamp, starts at the robot,
//    steps from cell to neighbouring cell on cells of the projected map the robot fits
//    on, and ends at the last viewpoint with its heading; markers of every pose;
//  - a second optimiser in Exp-3D passes paths on until the test publishes its sensor
//    mount on tf, then optimises them the same way;
//  - paths in another frame or with NaN are dropped with an error, and the next good
//    path is optimised; empty paths and turns on the spot are passed on.
// The tests share one node graph and run in order (the map is sent once, by the first
// test that needs it).
// Every wait has a timeout, so a broken nodelet fails the test instead of hanging it.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseArray.h>
#include <gtest/gtest.h>
#include <nav_msgs/Path.h>
#include <roam/SemanticOctomap.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "ros_test_support.h"
#include "semantic_octomap/map_codec.h"
#include "semantic_octomap/morton.h"
#include "semantic_octomap/ros/mapping_params.h"
#include "ssmi_planner/grid_path_planner.h"
#include "ssmi_planner/ros/planner_conversions.h"

namespace {

const std::string kNs = "/robot1";
constexpr uint16_t kFloor = 1, kWall = 2, kCabinet = 7;  // config/classes_office.yaml

/// What one optimiser published, by the stamp of the frontier path it answers.
struct Outputs {
  std::map<ros::Time, nav_msgs::Path> paths;
  std::map<ros::Time, geometry_msgs::PoseArray> viewpoints;
  std::map<ros::Time, diagnostic_msgs::DiagnosticStatus> diagnostics;
  std::map<ros::Time, visualization_msgs::MarkerArray> markers;
};

/// Two rooms: floor below z = 0 and free air up to 1.6 m over [-4, 4] x [-2, 2] m, seen
/// twice; seen four times, a wall at x in [0, 0.2] m with a door y in [-0.8, 0.6] m and a
/// cabinet [-2.2, -1.6] x [0.6, 1.2] x [0, 1.2] m; unknown around.
std::unique_ptr<roam::SemanticOcTree> room(const roam::SemanticOcTreeOptions& options) {
  auto tree = std::make_unique<roam::SemanticOcTree>(options);
  const double r = tree->getResolution();
  auto observe = [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, uint16_t id, int rounds) {
    std::vector<roam::VoxelObservation> batch;
    for (double x = lo.x() + r / 2; x < hi.x(); x += r)
      for (double y = lo.y() + r / 2; y < hi.y(); y += r)
        for (double z = lo.z() + r / 2; z < hi.z(); z += r)
          batch.push_back({roam::mortonCode(tree->coordToKey(x, y, z)), id, false, {}});
    for (int i = 0; i < rounds; ++i) {
      std::vector<roam::VoxelObservation> again = batch;
      tree->integrateObservations(again);
    }
  };
  observe({-4.0, -2.0, -0.2}, {4.0, 2.0, 0.0}, kFloor, 2);
  observe({-4.0, -2.0, 0.0}, {4.0, 2.0, 1.6}, roam::kFreeClassId, 2);
  observe({0.0, -2.0, 0.0}, {0.2, -0.8, 1.6}, kWall, 4);
  observe({0.0, 0.6, 0.0}, {0.2, 2.0, 1.6}, kWall, 4);
  observe({-2.2, 0.6, 0.0}, {-1.6, 1.2, 1.2}, kCabinet, 4);
  return tree;
}

class ViewpointOptimizerNode : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    nh_ = std::make_unique<ros::NodeHandle>();
    log_ = std::make_unique<roam::test::RosoutRecord>(*nh_);
    out_ = std::make_unique<Outputs>();
    out3d_ = std::make_unique<Outputs>();
    frontier_pub_ = nh_->advertise<nav_msgs::Path>(kNs + "/frontier_path", 10);
    map_pub_ = nh_->advertise<roam::SemanticOctomap>(kNs + "/semantic_octomap", 1, true);
    record(out_.get(), "");
    record(out3d_.get(), "_3d");
    spinner_ = std::make_unique<ros::AsyncSpinner>(2);
    spinner_->start();
  }

  /// Records the outputs of the optimiser whose topics end in `suffix`.
  static void record(Outputs* out, const std::string& suffix) {
    subs_.push_back(nh_->subscribe<nav_msgs::Path>(kNs + "/planned_path" + suffix, 20,
                                                   [out](const nav_msgs::Path::ConstPtr& m) {
                                                     std::lock_guard<std::mutex> lock(mutex_);
                                                     out->paths[m->header.stamp] = *m;
                                                   }));
    subs_.push_back(nh_->subscribe<geometry_msgs::PoseArray>(
        kNs + "/optimized_viewpoints" + suffix, 20, [out](const geometry_msgs::PoseArray::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          out->viewpoints[m->header.stamp] = *m;
        }));
    subs_.push_back(nh_->subscribe<diagnostic_msgs::DiagnosticArray>(
        kNs + "/viewpoint_diagnostics" + suffix, 20, [out](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          if (!m->status.empty()) out->diagnostics[m->header.stamp] = m->status.front();
        }));
    subs_.push_back(nh_->subscribe<visualization_msgs::MarkerArray>(
        kNs + "/viewpoint_markers" + suffix, 20, [out](const visualization_msgs::MarkerArray::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          if (!m->markers.empty()) out->markers[m->markers.front().header.stamp] = *m;
        }));
  }

  static void TearDownTestSuite() {
    spinner_->stop();
    subs_.clear();
    frontier_pub_.shutdown();
    map_pub_.shutdown();
    tf_.reset();
    tree_.reset();
    log_.reset();
    nh_.reset();
  }

  /// Sends a path with a stamp of its own; returns the stamp.
  static ros::Time send(nav_msgs::Path path) {
    static uint32_t count = 0;
    path.header.stamp = ros::Time(1000 + ++count, 0);
    for (geometry_msgs::PoseStamped& p : path.poses) p.header = path.header;
    frontier_pub_.publish(path);
    return path.header.stamp;
  }

  template <class T>
  static bool has(const std::map<ros::Time, T>& m, const ros::Time& stamp) {
    std::lock_guard<std::mutex> lock(mutex_);
    return m.count(stamp) > 0;
  }
  template <class T>
  static T get(const std::map<ros::Time, T>& m, const ros::Time& stamp) {
    std::lock_guard<std::mutex> lock(mutex_);
    return m.at(stamp);
  }

  static std::map<std::string, std::string> values(const diagnostic_msgs::DiagnosticStatus& s) {
    std::map<std::string, std::string> v;
    for (const diagnostic_msgs::KeyValue& kv : s.values) v[kv.key] = kv.value;
    return v;
  }

  /// A frontier path along y = -0.1 m through the door, from the robot at x = -3.1 m to
  /// x = 3.1 m, on cell centres as the planner's, heading along +x.
  static nav_msgs::Path frontierPath() {
    std::vector<roam::PlanarPose> poses;
    for (int k = 0; k <= 31; ++k) poses.push_back({-3.1 + 0.2 * k, -0.1, 0.0});
    return roam::toPathMsg(poses, "world", ros::Time(0));
  }

  static bool waitForOptimizers() {
    return roam::test::waitFor([] { return frontier_pub_.getNumSubscribers() >= 2; }, 60.0);
  }

  /// The synthetic map on the map topic, as the mapper would send it (once).
  static void publishMap() {
    if (tree_) return;
    const roam::SemanticOcTreeOptions map_options = roam::mapOptionsFromRos(ros::NodeHandle(kNs + "/semantic_mapping"));
    tree_ = room(map_options);
    roam::SemanticOctomap map;
    map.header.frame_id = "world";
    map.header.stamp = ros::Time::now();
    map.robot_id = "robot1";
    map.map_version = 1;
    map.resolution = tree_->getResolution();
    map.num_stored_classes = static_cast<uint8_t>(map_options.num_stored_classes);
    map.codec = roam::MapCodec::kName;
    map.data = roam::MapCodec::encode(*tree_, roam::MapEncodeOptions());
    map.uncompressed_size = roam::MapCodec::declaredBodySize(map.data);
    map_pub_.publish(map);
  }

  /// Sends the frontier path until `out`'s diagnostic for it satisfies `done` (an
  /// optimiser passes paths on while it lacks the map or its mount); returns its stamp,
  /// zero after `seconds`.
  static ros::Time sendUntil(Outputs& out, const std::function<bool(const diagnostic_msgs::DiagnosticStatus&)>& done,
                             double seconds) {
    ros::Time stamp;
    const bool answered = roam::test::waitFor(
        [&] {
          if (!stamp.isZero() && !has(out.diagnostics, stamp)) return false;  // not answered yet
          if (!stamp.isZero() && done(get(out.diagnostics, stamp))) return true;
          stamp = send(frontierPath());
          return false;
        },
        seconds);
    return answered ? stamp : ros::Time();
  }

  /// The answer of the optimiser `node` (outputs `out`) to the frontier path of `stamp`:
  /// T viewpoints, f never decreasing over at least one step (Alg. 4), and the follower's
  /// path from the robot over cells the robot fits on (the projected map of the same
  /// tree, inflated by the node's radius), cell by cell, to the last viewpoint with its
  /// heading; every optimised pose on a free cell (Alg. 4 never steps off the grid).
  static void expectOptimised(Outputs& out, const std::string& node, const ros::Time& stamp) {
    ASSERT_TRUE(roam::test::waitFor([&] { return has(out.paths, stamp) && has(out.viewpoints, stamp); }, 10.0));
    const ros::NodeHandle optimizer(kNs + "/" + node), mapper(kNs + "/semantic_mapping");
    int T = 0, max_iterations = 0;
    ASSERT_TRUE(optimizer.getParam("num_poses", T));
    ASSERT_TRUE(optimizer.getParam("max_iterations", max_iterations));
    const geometry_msgs::PoseArray viewpoints = get(out.viewpoints, stamp);
    ASSERT_EQ(static_cast<int>(viewpoints.poses.size()), T);
    EXPECT_EQ(viewpoints.header.frame_id, "world");
    const std::map<std::string, std::string> v = values(get(out.diagnostics, stamp));
    const int iterations = std::stoi(v.at("iterations"));
    EXPECT_GE(iterations, 1) << "the unknown space around the rooms leaves something to climb";
    EXPECT_LE(iterations, max_iterations);
    std::istringstream objective(v.at("objective"));
    std::vector<double> f;
    for (double value; objective >> value;) f.push_back(value);
    ASSERT_EQ(static_cast<int>(f.size()), iterations + 1) << v.at("objective");
    for (size_t k = 1; k < f.size(); ++k) EXPECT_GT(f[k], f[k - 1]) << "iteration " << k;
    EXPECT_DOUBLE_EQ(std::stod(v.at("objective_final")), f.back());
    EXPECT_GT(std::stod(v.at("information")), 0.0);

    const nav_msgs::Path path = get(out.paths, stamp);
    EXPECT_EQ(path.header.frame_id, "world");
    const std::vector<roam::PlanarPose> poses = roam::fromPathMsg(path);
    ASSERT_GE(poses.size(), 2u);
    EXPECT_NEAR(poses.front().x, -3.1, 1e-9);
    EXPECT_NEAR(poses.front().y, -0.1, 1e-9);
    double length = 0.0;
    for (size_t i = 1; i < poses.size(); ++i)
      length += std::hypot(poses[i].x - poses[i - 1].x, poses[i].y - poses[i - 1].y);
    EXPECT_NEAR(std::stod(v.at("path_length_m")), length, 1e-3);
    EXPECT_NEAR(std::stod(v.at("frontier_length_m")), 6.2, 1e-3);
    const roam::OccupancyGrid2D grid =
        roam::projectToGrid(*tree_, roam::projectionFromRos(mapper, roam::mapOptionsFromRos(mapper).palette));
    roam::GridPathOptions grid_options;
    double max_shift = 0.0;
    ASSERT_TRUE(optimizer.getParam("robot_radius", grid_options.robot_radius));
    ASSERT_TRUE(optimizer.getParam("max_shift", max_shift));
    const roam::GridPathPlanner planner(grid, grid_options);
    for (size_t i = 1; i < poses.size(); ++i) {
      int x, y;
      ASSERT_TRUE(grid.cellOf(poses[i].x, poses[i].y, x, y)) << i;
      EXPECT_TRUE(planner.traversable({x, y})) << "pose " << i << " at (" << poses[i].x << ", " << poses[i].y << ")";
      EXPECT_LE(std::hypot(poses[i].x - poses[i - 1].x, poses[i].y - poses[i - 1].y),
                grid.resolution * (std::sqrt(2.0) + 0.75))
          << "pose " << i;
    }
    const geometry_msgs::Pose& last = viewpoints.poses.back();
    int lx, ly;
    ASSERT_TRUE(grid.cellOf(last.position.x, last.position.y, lx, ly));
    const double miss = std::hypot(poses.back().x - last.position.x, poses.back().y - last.position.y);
    if (planner.traversable({lx, ly}))
      EXPECT_NEAR(miss, 0.0, 1e-6);
    else
      EXPECT_LE(miss, max_shift + grid.resolution);
    const double last_yaw = 2.0 * std::atan2(last.orientation.z, last.orientation.w);
    EXPECT_NEAR(roam::wrapAngle(poses.back().yaw - last_yaw), 0.0, 1e-6);
    for (const geometry_msgs::Pose& p : viewpoints.poses) {
      int x, y;
      ASSERT_TRUE(grid.cellOf(p.position.x, p.position.y, x, y));
      EXPECT_EQ(grid.at(x, y), roam::OccupancyGrid2D::kFree) << "(" << p.position.x << ", " << p.position.y << ")";
    }

    // Markers: an arrow and a weight shading per pose.
    ASSERT_TRUE(roam::test::waitFor([&] { return has(out.markers, stamp); }, 10.0));
    std::map<std::string, int> per_ns;
    for (const visualization_msgs::Marker& m : get(out.markers, stamp).markers) ++per_ns[m.ns];
    EXPECT_EQ(per_ns["viewpoint_poses"], T);
    EXPECT_EQ(per_ns["viewpoint_weights"], T);
  }

  static std::unique_ptr<ros::NodeHandle> nh_;
  static std::unique_ptr<roam::test::RosoutRecord> log_;
  static std::mutex mutex_;  ///< guards both outputs
  static std::unique_ptr<Outputs> out_, out3d_;  ///< of viewpoint_optimizer, viewpoint_optimizer_3d
  static std::unique_ptr<roam::SemanticOcTree> tree_;  ///< the map sent
  static std::unique_ptr<tf2_ros::StaticTransformBroadcaster> tf_;
  static ros::Publisher frontier_pub_, map_pub_;
  static std::vector<ros::Subscriber> subs_;
  static std::unique_ptr<ros::AsyncSpinner> spinner_;
};

std::unique_ptr<ros::NodeHandle> ViewpointOptimizerNode::nh_;
std::unique_ptr<roam::test::RosoutRecord> ViewpointOptimizerNode::log_;
std::mutex ViewpointOptimizerNode::mutex_;
std::unique_ptr<Outputs> ViewpointOptimizerNode::out_, ViewpointOptimizerNode::out3d_;
std::unique_ptr<roam::SemanticOcTree> ViewpointOptimizerNode::tree_;
std::unique_ptr<tf2_ros::StaticTransformBroadcaster> ViewpointOptimizerNode::tf_;
ros::Publisher ViewpointOptimizerNode::frontier_pub_, ViewpointOptimizerNode::map_pub_;
std::vector<ros::Subscriber> ViewpointOptimizerNode::subs_;
std::unique_ptr<ros::AsyncSpinner> ViewpointOptimizerNode::spinner_;

TEST_F(ViewpointOptimizerNode, WithoutAMapTheFrontierPathIsPassedOn) {
  ASSERT_TRUE(waitForOptimizers());
  ASSERT_TRUE(log_->waitConnected(10.0)) << "not every node's /rosout is connected";  // the WARN comes once
  const nav_msgs::Path sent = frontierPath();
  const ros::Time stamp = send(sent);
  ASSERT_TRUE(roam::test::waitFor([&] { return has(out_->diagnostics, stamp) && has(out_->paths, stamp); }, 20.0));
  const diagnostic_msgs::DiagnosticStatus status = get(out_->diagnostics, stamp);
  EXPECT_EQ(status.level, diagnostic_msgs::DiagnosticStatus::WARN);
  EXPECT_NE(status.message.find("no map"), std::string::npos) << status.message;
  const nav_msgs::Path path = get(out_->paths, stamp);
  ASSERT_EQ(path.poses.size(), sent.poses.size());
  for (size_t i = 0; i < sent.poses.size(); ++i) EXPECT_EQ(path.poses[i].pose, sent.poses[i].pose) << i;
  EXPECT_FALSE(has(out_->viewpoints, stamp));
  EXPECT_TRUE(roam::test::waitFor(
      [] { return !log_->find([](const rosgraph_msgs::Log& m) { return m.msg.find("no map on") != std::string::npos; }).empty(); },
      10.0));
}

TEST_F(ViewpointOptimizerNode, OptimisesIntoACollisionFreePathThroughTheViewpoints) {
  ASSERT_TRUE(waitForOptimizers());
  publishMap();
  // The optimiser decodes the map when it arrives: send the path until it is optimised.
  const ros::Time stamp = sendUntil(
      *out_, [](const diagnostic_msgs::DiagnosticStatus& s) { return s.level == diagnostic_msgs::DiagnosticStatus::OK; },
      45.0);
  ASSERT_FALSE(stamp.isZero()) << "no path was optimised";
  expectOptimised(*out_, "viewpoint_optimizer", stamp);
}

TEST_F(ViewpointOptimizerNode, Exp3dWaitsForTheSensorMountFromTf) {
  ASSERT_TRUE(waitForOptimizers());
  publishMap();
  // With the map but no mount, paths are passed on with a warning.
  const ros::Time unmounted = sendUntil(
      *out3d_, [](const diagnostic_msgs::DiagnosticStatus& s) { return s.message.find("sensor mount") != std::string::npos; },
      45.0);
  ASSERT_FALSE(unmounted.isZero()) << "no path was passed on for want of the sensor mount";
  EXPECT_EQ(get(out3d_->diagnostics, unmounted).level, diagnostic_msgs::DiagnosticStatus::WARN);
  ASSERT_TRUE(roam::test::waitFor([&] { return has(out3d_->paths, unmounted); }, 10.0));
  EXPECT_EQ(get(out3d_->paths, unmounted).poses.size(), frontierPath().poses.size());
  EXPECT_FALSE(has(out3d_->viewpoints, unmounted));

  // The simulated robot's camera: 0.2 m ahead and 0.5 m above the base, optical frame
  // (z forward, x right, y down).
  geometry_msgs::TransformStamped mount;
  mount.header.stamp = ros::Time::now();
  mount.header.frame_id = "robot1/base_link";
  mount.child_frame_id = "robot1/camera";
  mount.transform.translation.x = 0.2;
  mount.transform.translation.z = 0.5;
  mount.transform.rotation.x = -0.5;
  mount.transform.rotation.y = 0.5;
  mount.transform.rotation.z = -0.5;
  mount.transform.rotation.w = 0.5;
  tf_ = std::make_unique<tf2_ros::StaticTransformBroadcaster>();
  tf_->sendTransform(mount);
  const ros::Time stamp = sendUntil(
      *out3d_, [](const diagnostic_msgs::DiagnosticStatus& s) { return s.level == diagnostic_msgs::DiagnosticStatus::OK; },
      60.0);
  ASSERT_FALSE(stamp.isZero()) << "no path was optimised in Exp-3D";
  expectOptimised(*out3d_, "viewpoint_optimizer_3d", stamp);
}

TEST_F(ViewpointOptimizerNode, BadPathsAreDroppedAndTheNodeCarriesOn) {
  ASSERT_TRUE(waitForOptimizers());
  size_t from = log_->size();
  nav_msgs::Path odom = frontierPath();
  odom.header.frame_id = "robot1/odom";
  const ros::Time wrong_frame = send(odom);
  EXPECT_NE(log_->waitForError(from, [](const rosgraph_msgs::Log& m) {
    return m.msg.find("dropped") != std::string::npos && m.msg.find("'robot1/odom'") != std::string::npos;
  }, 20.0), "");

  from = log_->size();
  nav_msgs::Path nan = frontierPath();
  nan.poses[3].pose.position.y = std::nan("");
  const ros::Time not_finite = send(nan);
  EXPECT_NE(log_->waitForError(from, [](const rosgraph_msgs::Log& m) {
    return m.msg.find("frontier path dropped") != std::string::npos && m.msg.find("non-finite") != std::string::npos;
  }, 20.0), "");

  // Callbacks run in order: once the next good path is answered, the bad ones were not.
  const ros::Time good = send(frontierPath());
  ASSERT_TRUE(roam::test::waitFor([&] { return has(out_->diagnostics, good) && has(out_->paths, good); }, 30.0));
  EXPECT_EQ(get(out_->diagnostics, good).level, diagnostic_msgs::DiagnosticStatus::OK);
  for (const ros::Time& bad : {wrong_frame, not_finite}) {
    EXPECT_FALSE(has(out_->paths, bad));
    EXPECT_FALSE(has(out_->viewpoints, bad));
    EXPECT_FALSE(has(out_->diagnostics, bad));
  }
}

TEST_F(ViewpointOptimizerNode, EmptyPathsAndTurnsOnTheSpotArePassedOn) {
  ASSERT_TRUE(waitForOptimizers());
  // One at a time: the optimiser keeps only the newest frontier path waiting.
  const ros::Time empty = send(roam::toPathMsg({}, "world", ros::Time(0)));
  ASSERT_TRUE(roam::test::waitFor([&] { return has(out_->paths, empty); }, 20.0));
  EXPECT_TRUE(get(out_->paths, empty).poses.empty());
  const nav_msgs::Path turn = roam::toPathMsg({{-1.5, -0.1, 0.0}, {-1.5, -0.1, 2.1}, {-1.5, -0.1, -2.1}}, "world", ros::Time(0));
  const ros::Time turning = send(turn);
  ASSERT_TRUE(roam::test::waitFor([&] { return has(out_->paths, turning); }, 20.0));
  const nav_msgs::Path passed = get(out_->paths, turning);
  ASSERT_EQ(passed.poses.size(), turn.poses.size());
  for (size_t i = 0; i < turn.poses.size(); ++i) EXPECT_EQ(passed.poses[i].pose, turn.poses[i].pose) << i;
  ASSERT_TRUE(roam::test::waitFor([&] { return has(out_->diagnostics, turning); }, 10.0));
  EXPECT_NE(get(out_->diagnostics, turning).message.find("not optimised"), std::string::npos);
  EXPECT_FALSE(has(out_->viewpoints, empty));
  EXPECT_FALSE(has(out_->viewpoints, turning));
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "viewpoint_optimizer_test");
  return RUN_ALL_TESTS();
}
