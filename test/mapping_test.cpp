// The mapping pipeline end to end (test/mapping.test: launch/mapping.launch for robot1
// with the office classes). This node plays test/bags/mapping_room.bag itself,
// restamped to now, into roam/SemanticCloud and roam/SemanticMapping, then checks
//  - the map against the scene the bag was rendered from (semantic_octomap/tools/
//    synthetic_scene.h): surfaces the camera saw are occupied with the right class,
//    the air in front of the walls is free;
//  - the projected map: obstacles, driveable floor, unseen space;
//  - save_map -> reset -> load_map gives the same map; bad files leave it alone; a
//    mapper loaded later resumes from ~map_file, autosaves and saves on shutdown;
//  - bad inputs (clouds without fields, NaN only, unknown frame, wrong image encoding
//    or size) are dropped with an error on /rosout, and the nodelet carries on.
// Every wait has a timeout, so a broken nodelet fails the test instead of hanging it.
#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <roam/GetSemanticOctomap.h>
#include <roam/LoadMap.h>
#include <roam/MapStats.h>
#include <nodelet/NodeletLoad.h>
#include <nodelet/NodeletUnload.h>
#include <roam/SaveMap.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Empty.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <unistd.h>

#include "ros_test_support.h"
#include "semantic_octomap/map_codec.h"
#include "semantic_octomap/semantic_octree.h"
#include "tools/synthetic_scene.h"

namespace {

namespace fs = std::filesystem;
namespace synthetic = roam::synthetic;
namespace office = roam::synthetic::office;
using octomap::point3d;

const std::string kNs = "/robot1";
const std::string kMapping = kNs + "/semantic_mapping";
constexpr double kConnectTimeout = 30.0;  // [s] nodelets loading, topics connecting
constexpr double kMapTimeout = 30.0;      // [s] all frames inserted
constexpr double kLogTimeout = 5.0;       // [s] an error reaching /rosout

using roam::test::waitFor;

tf2::Transform toTf(const geometry_msgs::Transform& t) {
  return tf2::Transform(tf2::Quaternion(t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w),
                        tf2::Vector3(t.translation.x, t.translation.y, t.translation.z));
}

/// One frame of the bag: its images, camera_info and transforms, and the camera's
/// pose in the world composed from those transforms.
struct Frame {
  ros::Time stamp;
  tf2_msgs::TFMessage tf;
  sensor_msgs::CameraInfo info;
  sensor_msgs::Image depth, labels, rgb;
  tf2::Transform world_T_camera;
  synthetic::Intrinsics camera;

  synthetic::CameraPose pose() const {
    const tf2::Matrix3x3& R = world_T_camera.getBasis();
    std::array<double, 9> rows{};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) rows[3 * r + c] = R[r][c];
    const tf2::Vector3& t = world_T_camera.getOrigin();
    return synthetic::CameraPose::fromRotation(point3d(t.x(), t.y(), t.z()), rows);
  }
};

/// The bag's messages in order, and its frames.
struct Recording {
  struct Message {  ///< one of tf, info, image
    std::string topic;
    ros::Time time;
    tf2_msgs::TFMessage::ConstPtr tf;
    sensor_msgs::CameraInfo::ConstPtr info;
    sensor_msgs::Image::ConstPtr image;
  };
  std::vector<Message> messages;
  std::vector<Frame> frames;
};

Recording readBag(const std::string& path) {
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  rosbag::View view(bag);
  Recording rec;
  std::map<ros::Time, Frame> frames;
  for (const rosbag::MessageInstance& m : view) {
    Recording::Message message{m.getTopic(), m.getTime(), m.instantiate<tf2_msgs::TFMessage>(),
                               m.instantiate<sensor_msgs::CameraInfo>(), m.instantiate<sensor_msgs::Image>()};
    rec.messages.push_back(message);
    if (auto tf = message.tf) {
      frames[tf->transforms.at(0).header.stamp].tf = *tf;
    } else if (auto info = message.info) {
      frames[info->header.stamp].info = *info;
    } else if (auto image = message.image) {
      Frame& f = frames[image->header.stamp];
      if (m.getTopic() == kNs + "/camera/depth/image") f.depth = *image;
      else if (m.getTopic() == kNs + "/camera/labels/image") f.labels = *image;
      else if (m.getTopic() == kNs + "/camera/rgb/image") f.rgb = *image;
    }
  }
  for (auto& [stamp, f] : frames) {
    f.stamp = stamp;
    std::map<std::string, tf2::Transform> parent_T_child;
    for (const auto& t : f.tf.transforms) parent_T_child[t.child_frame_id] = toTf(t.transform);
    f.world_T_camera = parent_T_child.at("robot1/odom") * parent_T_child.at("robot1/base_link") *
                       parent_T_child.at("robot1/camera");
    f.camera = {static_cast<int>(f.info.width), static_cast<int>(f.info.height), f.info.K[0], f.info.K[4],
                f.info.K[2], f.info.K[5]};
    rec.frames.push_back(f);
  }
  return rec;
}

std::unique_ptr<roam::SemanticOcTree> decodeMap(const roam::SemanticOctomap& msg) {
  roam::SemanticOcTreeOptions options;
  options.resolution = msg.resolution;
  options.num_stored_classes = msg.num_stored_classes;
  options.palette = office::palette();
  auto tree = std::make_unique<roam::SemanticOcTree>(options);
  roam::MapCodec::apply(roam::MapCodec::decode(msg.data), *tree);
  return tree;
}

/// Everything the tests share: connections to the nodelets and what came back.
class Harness {
 public:
  Harness() : nh_() {
    ros::NodeHandle pnh("~");
    pnh.param("bag", bag_path_, std::string(ROAM_REPOSITORY_DIR "/test/bags/mapping_room.bag"));
    tf_pub_ = nh_.advertise<tf2_msgs::TFMessage>("/tf", 100);
    depth_pub_ = nh_.advertise<sensor_msgs::Image>(kNs + "/camera/depth/image", 20);
    labels_pub_ = nh_.advertise<sensor_msgs::Image>(kNs + "/camera/labels/image", 20);
    rgb_pub_ = nh_.advertise<sensor_msgs::Image>(kNs + "/camera/rgb/image", 20);
    info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>(kNs + "/camera/depth/camera_info", 20);
    cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>(kNs + "/semantic_cloud", 5);
    stats_sub_ = nh_.subscribe<roam::MapStats>(kNs + "/map_stats", 10, [this](const roam::MapStats::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      stats_ = m;
    });
    grid_sub_ = nh_.subscribe<nav_msgs::OccupancyGrid>(kNs + "/projected_map", 2,
                                                       [this](const nav_msgs::OccupancyGrid::ConstPtr& m) {
                                                         std::lock_guard<std::mutex> lock(mutex_);
                                                         grid_ = m;
                                                       });
    rosout_ = std::make_unique<roam::test::RosoutRecord>(nh_);
  }

  const Recording& recording() const { return recording_; }
  size_t frames() const { return recording_.frames.size(); }

  /// Plays the bag once (later calls return the first outcome) and waits until the
  /// mapping nodelet reports every frame inserted.
  ::testing::AssertionResult ensurePlayed() {
    if (!played_) {
      played_ = true;
      play_result_ = play();
    }
    return play_result_;
  }

  roam::MapStats::ConstPtr stats() {
    std::lock_guard<std::mutex> lock(mutex_);
    return stats_;
  }
  nav_msgs::OccupancyGrid::ConstPtr grid() {
    std::lock_guard<std::mutex> lock(mutex_);
    return grid_;
  }
  size_t logSize() { return rosout_->size(); }
  /// An ERROR (or FATAL) on /rosout since log position `from` whose text matches
  /// every pattern; waits up to kLogTimeout. Returns the message or "".
  std::string waitForError(size_t from, const std::vector<std::regex>& patterns) {
    return rosout_->waitForError(
        from,
        [&](const rosgraph_msgs::Log& m) {
          return std::all_of(patterns.begin(), patterns.end(),
                             [&](const std::regex& r) { return std::regex_search(m.msg, r); });
        },
        kLogTimeout);
  }

  /// get_map; an assertion failure (and false) when the service does not answer.
  bool getMap(roam::SemanticOctomap& map) {
    roam::GetSemanticOctomap srv;
    if (!ros::service::call(kMapping + "/get_map", srv)) return false;
    map = srv.response.map;
    return true;
  }

  /// The last frame's transforms at `stamp` (so that clouds in robot1/camera at that
  /// stamp can be transformed into the world).
  void publishTf(const ros::Time& stamp) {
    tf2_msgs::TFMessage tf = recording_.frames.back().tf;
    for (auto& t : tf.transforms) t.header.stamp = stamp;
    tf_pub_.publish(tf);
  }

  ros::NodeHandle nh_;
  ros::Publisher tf_pub_, depth_pub_, labels_pub_, rgb_pub_, info_pub_, cloud_pub_;

 private:
  ::testing::AssertionResult play() {
    try {
      recording_ = readBag(bag_path_);
    } catch (const std::exception& e) {
      return ::testing::AssertionFailure() << "cannot read the bag " << bag_path_ << ": " << e.what();
    }
    if (recording_.frames.empty()) return ::testing::AssertionFailure() << "no frames in " << bag_path_;
    for (const Frame& f : recording_.frames)
      if (f.depth.data.empty() || f.labels.data.empty() || f.info.K[0] <= 0.0 || f.tf.transforms.size() != 3)
        return ::testing::AssertionFailure() << "frame at " << f.stamp << " of the bag is incomplete";

    if (!ros::service::waitForService(kMapping + "/get_map", ros::Duration(kConnectTimeout)))
      return ::testing::AssertionFailure() << kMapping << "/get_map not advertised within " << kConnectTimeout << " s";
    const bool connected = waitFor(
        [&] {
          return depth_pub_.getNumSubscribers() > 0 && labels_pub_.getNumSubscribers() > 0 &&
                 info_pub_.getNumSubscribers() > 0 && tf_pub_.getNumSubscribers() > 0 &&
                 cloud_pub_.getNumSubscribers() > 0 && stats_sub_.getNumPublishers() > 0 &&
                 grid_sub_.getNumPublishers() > 0;
        },
        kConnectTimeout);
    if (!connected)
      return ::testing::AssertionFailure() << "the nodelets did not connect to the camera, tf, cloud, stats and grid "
                                              "topics within "
                                           << kConnectTimeout << " s";

    // The bag's timing, shifted to now (all stamps of a frame stay equal).
    const ros::Duration shift = (ros::Time::now() + ros::Duration(0.3)) - recording_.messages.front().time;
    for (const auto& m : recording_.messages) {
      const ros::Time when = m.time + shift;
      while (ros::ok() && ros::Time::now() < when) ros::WallDuration(0.002).sleep();
      if (m.tf) {
        tf2_msgs::TFMessage tf = *m.tf;
        for (auto& t : tf.transforms) t.header.stamp += shift;
        tf_pub_.publish(tf);
      } else if (m.info) {
        sensor_msgs::CameraInfo info = *m.info;
        info.header.stamp += shift;
        info_pub_.publish(info);
      } else if (m.image) {
        sensor_msgs::Image image = *m.image;
        image.header.stamp += shift;
        if (m.topic == kNs + "/camera/depth/image") depth_pub_.publish(image);
        else if (m.topic == kNs + "/camera/labels/image") labels_pub_.publish(image);
        else if (m.topic == kNs + "/camera/rgb/image") rgb_pub_.publish(image);
      }
    }

    const bool all_in = waitFor(
        [&] {
          auto s = stats();
          return s && s->clouds_inserted >= frames();
        },
        kMapTimeout);
    auto s = stats();
    if (!all_in)
      return ::testing::AssertionFailure() << "map_stats did not report " << frames() << " clouds inserted within "
                                           << kMapTimeout << " s (last: "
                                           << (s ? std::to_string(s->clouds_inserted) + " inserted, " +
                                                       std::to_string(s->clouds_dropped) + " dropped"
                                                 : std::string("no map_stats"))
                                           << ")";
    if (s->clouds_inserted != frames() || s->clouds_dropped != 0)
      return ::testing::AssertionFailure() << "map_stats: " << s->clouds_inserted << " clouds inserted, "
                                           << s->clouds_dropped << " dropped, expected " << frames() << " and 0";
    return ::testing::AssertionSuccess();
  }

  std::string bag_path_;
  Recording recording_;
  bool played_ = false;
  ::testing::AssertionResult play_result_ = ::testing::AssertionFailure() << "not played";
  ros::Subscriber stats_sub_, grid_sub_;
  std::unique_ptr<roam::test::RosoutRecord> rosout_;
  std::mutex mutex_;
  roam::MapStats::ConstPtr stats_;
  nav_msgs::OccupancyGrid::ConstPtr grid_;
};

Harness* harness = nullptr;

// --- What the camera saw, from the scene's geometry -----------------------------------

bool voxelTouchesABox(const synthetic::Scene& scene, const point3d& centre, double half) {
  for (const synthetic::Box& b : scene.boxes) {
    bool overlap = true;
    for (int a = 0; a < 3; ++a) overlap = overlap && centre(a) + half > b.lo(a) && centre(a) - half < b.hi(a);
    if (overlap) return true;
  }
  return false;
}

struct KeyLess {
  bool operator()(const octomap::OcTreeKey& a, const octomap::OcTreeKey& b) const {
    return std::lexicographical_compare(&a[0], &a[0] + 3, &b[0], &b[0] + 3);
  }
};

/// From noise-free rays of every frame: the voxel just inside each surface hit of
/// the floor, the walls and the table top (their faces lie on the voxel grid, so that
/// voxel lies inside the box; the table top fills most of its voxel layer), and voxels
/// of air well in front of the walls that touch no box. A surface voxel counts when at
/// least kMinRays rays end in it: at the rim of what the camera saw, one grazing ray
/// that noise takes below the surface can rightly outweigh a single hit.
struct SceneTruth {
  std::map<octomap::OcTreeKey, uint16_t, KeyLess> surfaces;  ///< seen by at least kMinRays rays
  std::set<octomap::OcTreeKey, KeyLess> air;
  std::set<octomap::OcTreeKey, KeyLess> conflicting;
};

constexpr int kMinRays = 8;

SceneTruth sceneTruth(const Recording& rec, const roam::SemanticOcTree& tree) {
  const synthetic::Scene scene = office::makeScene();
  const double res = tree.getResolution();
  SceneTruth truth;
  std::map<octomap::OcTreeKey, int, KeyLess> rays;
  for (const Frame& f : rec.frames) {
    const synthetic::CameraPose pose = f.pose();
    for (int v = 0; v < f.camera.height; ++v)
      for (int u = 0; u < f.camera.width; ++u) {
        const point3d dir = pose.pixelRay(f.camera, u, v);
        const synthetic::Hit hit = scene.castRay(pose.position, dir);
        if (!hit.hit() || hit.range > 10.0 || hit.axis < 0) continue;
        const point3d p = pose.position + dir * static_cast<float>(hit.range);
        point3d inside = p;
        inside(hit.axis) += static_cast<float>((dir(hit.axis) > 0 ? 0.25 : -0.25) * res);
        const bool table_top = hit.class_id == office::kTable && inside.z() >= office::kTableLo.z() &&
                               inside.z() <= office::kTableHi.z();
        if (hit.class_id == office::kFloor || hit.class_id == office::kWall || table_top) {
          octomap::OcTreeKey key;
          if (scene.classAt(inside) == hit.class_id && tree.coordToKeyChecked(inside, key)) {
            auto [it, inserted] = truth.surfaces.emplace(key, hit.class_id);
            if (!inserted && it->second != hit.class_id) truth.conflicting.insert(key);
            ++rays[key];
          }
        }
        // Air: along rays to the walls, from 0.3 m after the camera to 0.45 m before the wall.
        if (hit.class_id == office::kWall && (u + v) % 3 == 0) {
          for (double d = 0.3; d < hit.range - 0.45; d += 0.5 * res) {
            octomap::OcTreeKey key;
            if (!tree.coordToKeyChecked(pose.position + dir * static_cast<float>(d), key)) continue;
            if (!voxelTouchesABox(scene, tree.keyToCoord(key), 0.5 * res + 0.02)) truth.air.insert(key);
          }
        }
      }
  }
  for (const auto& key : truth.conflicting) truth.surfaces.erase(key);
  for (const auto& [key, count] : rays)
    if (count < kMinRays) truth.surfaces.erase(key);
  return truth;
}

// --- Tests -------------------------------------------------------------------------------

TEST(Mapping, ClassPaletteParameterIsTheScenes) {
  XmlRpc::XmlRpcValue classes;
  ASSERT_TRUE(waitFor([&] { return ros::param::get(kMapping + "/classes", classes); }, kConnectTimeout))
      << kMapping << "/classes is not set (config/classes_office.yaml)";
  ASSERT_EQ(classes.getType(), XmlRpc::XmlRpcValue::TypeArray);
  const roam::ClassPalette scene = office::palette();
  ASSERT_EQ(classes.size(), scene.size());
  for (int i = 0; i < classes.size(); ++i) {
    EXPECT_EQ(static_cast<int>(classes[i]["id"]), scene.at(i).id);
    EXPECT_EQ(static_cast<std::string>(classes[i]["name"]), scene.at(i).name);
  }
  std::vector<int> traversable;
  ASSERT_TRUE(ros::param::get(kMapping + "/traversable_classes", traversable));
  EXPECT_EQ(traversable, std::vector<int>{office::kFloor});
}

TEST(Mapping, SeenSurfacesAreOccupiedWithTheirClassAndAirIsFree) {
  ASSERT_TRUE(harness->ensurePlayed());
  roam::SemanticOctomap msg;
  ASSERT_TRUE(harness->getMap(msg)) << "get_map failed";
  EXPECT_EQ(msg.robot_id, "robot1");
  EXPECT_EQ(msg.header.frame_id, "world");
  EXPECT_EQ(msg.codec, roam::MapCodec::kName);
  EXPECT_FALSE(msg.is_delta);
  EXPECT_DOUBLE_EQ(msg.resolution, 0.2);
  std::unique_ptr<roam::SemanticOcTree> tree;
  ASSERT_NO_THROW(tree = decodeMap(msg));
  ASSERT_GT(tree->getNumLeafNodes(), 0u);

  const SceneTruth truth = sceneTruth(harness->recording(), *tree);
  std::map<uint16_t, size_t> checked, right, unknown, wrong_class;
  std::map<uint16_t, std::string> examples;  // some of the voxels that are not right
  for (const auto& [key, class_id] : truth.surfaces) {
    ++checked[class_id];
    const roam::SemanticOcTreeNode* node = tree->search(key);
    if (!node) {
      ++unknown[class_id];
    } else if (node->getLogOdds() > 0 && node->semantics().mostLikelyClass() == class_id) {
      ++right[class_id];
    } else if (node->getLogOdds() > 0) {
      ++wrong_class[class_id];
    }
    const bool ok = node && node->getLogOdds() > 0 && node->semantics().mostLikelyClass() == class_id;
    if (!ok && examples[class_id].size() < 600) {
      const point3d c = tree->keyToCoord(key);
      char line[160];
      std::snprintf(line, sizeof(line), "\n  (%.1f, %.1f, %.1f): %s", c.x(), c.y(), c.z(),
                    node ? ("log-odds " + std::to_string(node->getLogOdds()) + ", class " +
                            std::to_string(node->semantics().mostLikelyClass())).c_str()
                         : "unknown");
      examples[class_id] += line;
    }
  }
  const roam::ClassPalette palette = office::palette();
  size_t all = 0, all_right = 0;
  for (uint16_t c : {office::kFloor, office::kWall, office::kTable}) {
    const std::string name = palette.at(palette.indexOf(c)).name;
    ASSERT_GE(checked[c], 10u) << "the bag's camera saw too few " << name << " voxels";
    const double share = static_cast<double>(right[c]) / checked[c];
    EXPECT_GE(share, 0.9) << name << ": " << right[c] << " of " << checked[c]
                          << " seen voxels are occupied with that class (" << unknown[c] << " unknown, "
                          << wrong_class[c] << " occupied with another class), e.g." << examples[c];
    all += checked[c];
    all_right += right[c];
    std::printf("%s: %zu of %zu seen voxels right\n", name.c_str(), right[c], checked[c]);
  }
  EXPECT_GE(static_cast<double>(all_right) / all, 0.95);

  size_t free = 0, unknown_air = 0;
  for (const auto& key : truth.air) {
    const roam::SemanticOcTreeNode* node = tree->search(key);
    if (!node) ++unknown_air;
    else if (node->getLogOdds() < 0) ++free;
  }
  ASSERT_GE(truth.air.size(), 100u);
  EXPECT_GE(static_cast<double>(free) / truth.air.size(), 0.95)
      << free << " of " << truth.air.size() << " air voxels in front of the walls are free (" << unknown_air
      << " unknown)";
  std::printf("air: %zu of %zu voxels free\n", free, truth.air.size());
}

TEST(Mapping, ProjectedMapHasObstaclesFloorAndUnknown) {
  ASSERT_TRUE(harness->ensurePlayed());
  // The grid of the final map comes with (just before) the map_stats that counted
  // every frame; give it a moment to arrive.
  ASSERT_TRUE(waitFor([&] { return harness->grid() != nullptr; }, 5.0)) << "no projected_map received";
  ros::WallDuration(0.5).sleep();
  const nav_msgs::OccupancyGrid::ConstPtr grid = harness->grid();
  EXPECT_EQ(grid->header.frame_id, "world");
  ASSERT_NEAR(grid->info.resolution, 0.2, 1e-6);
  ASSERT_EQ(grid->data.size(), static_cast<size_t>(grid->info.width) * grid->info.height);
  const double res = grid->info.resolution;
  auto cell = [&](double x, double y) -> int {
    const int i = static_cast<int>(std::floor((x - grid->info.origin.position.x) / res));
    const int j = static_cast<int>(std::floor((y - grid->info.origin.position.y) / res));
    if (i < 0 || j < 0 || i >= static_cast<int>(grid->info.width) || j >= static_cast<int>(grid->info.height))
      return -2;  // outside the grid
    return grid->data[static_cast<size_t>(j) * grid->info.width + i];
  };

  roam::SemanticOctomap msg;
  ASSERT_TRUE(harness->getMap(msg));
  std::unique_ptr<roam::SemanticOcTree> tree;
  ASSERT_NO_THROW(tree = decodeMap(msg));
  const SceneTruth truth = sceneTruth(harness->recording(), *tree);
  const synthetic::Scene scene = office::makeScene();

  // Columns of cells, by what the scene puts there.
  std::set<std::pair<int, int>> obstacle_cells, floor_cells;
  auto column = [&](const octomap::OcTreeKey& k) { return std::make_pair(int(k[0]), int(k[1])); };
  for (const auto& [key, class_id] : truth.surfaces)
    (class_id == office::kFloor ? floor_cells : obstacle_cells).insert(column(key));  // walls, table top
  // Floor cells at least 0.4 m (in x, y) from any obstacle: nothing above them but air.
  auto clearOfObstacles = [&](double x, double y) {
    for (const synthetic::Box& b : scene.boxes) {
      if (b.class_id == office::kFloor || b.class_id == office::kCeiling) continue;
      if (x > b.lo.x() - 0.4 && x < b.hi.x() + 0.4 && y > b.lo.y() - 0.4 && y < b.hi.y() + 0.4) return false;
    }
    return true;
  };
  size_t walls = 0, walls_ok = 0, floors = 0, floors_ok = 0;
  for (const auto& c : obstacle_cells) {
    octomap::OcTreeKey k(c.first, c.second, 32768);
    const point3d p = tree->keyToCoord(k);
    ++walls;
    walls_ok += cell(p.x(), p.y()) == 100;
  }
  for (const auto& c : floor_cells) {
    octomap::OcTreeKey k(c.first, c.second, 32768);
    const point3d p = tree->keyToCoord(k);
    if (!clearOfObstacles(p.x(), p.y())) continue;
    ++floors;
    floors_ok += cell(p.x(), p.y()) == 0;
  }
  ASSERT_GE(walls, 20u);
  ASSERT_GE(floors, 20u);
  EXPECT_GE(static_cast<double>(walls_ok) / walls, 0.9) << walls_ok << " of " << walls << " wall and table cells are 100";
  EXPECT_GE(static_cast<double>(floors_ok) / floors, 0.9)
      << floors_ok << " of " << floors << " seen floor cells away from obstacles are 0";

  // Under the table top (inset by a cell from its edges): an obstacle.
  size_t table = 0, table_ok = 0;
  for (double x = office::kTableLo.x() + 0.3; x < office::kTableHi.x() - 0.2; x += res)
    for (double y = office::kTableLo.y() + 0.3; y < office::kTableHi.y() - 0.2; y += res) {
      ++table;
      table_ok += cell(x, y) == 100;
    }
  ASSERT_GT(table, 0u);
  EXPECT_GE(static_cast<double>(table_ok) / table, 0.9) << table_ok << " of " << table << " cells under the table are 100";

  // Behind the cabinet (between it and the +x wall) no ray of the bag reaches.
  size_t hidden = 0, hidden_ok = 0;
  for (double x = office::kCabinetHi.x() + 0.1; x < office::kHalfX; x += res)
    for (double y = -0.7; y < -0.05; y += res) {
      ++hidden;
      hidden_ok += cell(x, y) == -1 || cell(x, y) == -2;
    }
  EXPECT_EQ(hidden_ok, hidden) << "cells behind the cabinet (never seen) must be -1";
  std::printf("grid %ux%u: walls %zu/%zu, floor %zu/%zu, table %zu/%zu, hidden %zu/%zu\n", grid->info.width,
              grid->info.height, walls_ok, walls, floors_ok, floors, table_ok, table, hidden_ok, hidden);
  // The grid must cover the room and have some unknown cells inside it.
  EXPECT_NE(cell(0.0, 0.0), -2);
  EXPECT_EQ(cell(office::kCabinetHi.x() + 0.2, -0.4), -1) << "the hidden strip lies inside the grid";
}

TEST(Mapping, SaveResetLoadGivesTheSameMap) {
  ASSERT_TRUE(harness->ensurePlayed());
  roam::SemanticOctomap before;
  ASSERT_TRUE(harness->getMap(before));
  std::unique_ptr<roam::SemanticOcTree> tree_before = decodeMap(before);
  ASSERT_GT(tree_before->getNumLeafNodes(), 0u);

  const fs::path dir = fs::temp_directory_path() / ("roam_mapping_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "room.ot").string();

  roam::SaveMap save;
  save.request.path = path;
  ASSERT_TRUE(ros::service::call(kMapping + "/save_map", save));
  ASSERT_TRUE(save.response.success) << save.response.message;
  ASSERT_TRUE(fs::is_regular_file(path));
  EXPECT_GT(fs::file_size(path), 0u);
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().string(), path) << "a temporary file was left behind";

  std_srvs::Empty reset;
  ASSERT_TRUE(ros::service::call(kMapping + "/reset", reset));
  roam::SemanticOctomap empty;
  ASSERT_TRUE(harness->getMap(empty));
  EXPECT_TRUE(roam::MapCodec::decode(empty.data).leaves.empty()) << "the map is not empty after reset";
  EXPECT_GT(empty.map_version, before.map_version);

  roam::LoadMap load;
  load.request.path = path;
  ASSERT_TRUE(ros::service::call(kMapping + "/load_map", load));
  ASSERT_TRUE(load.response.success) << load.response.message;
  roam::SemanticOctomap after;
  ASSERT_TRUE(harness->getMap(after));
  std::unique_ptr<roam::SemanticOcTree> tree_after = decodeMap(after);
  EXPECT_EQ(tree_after->getNumLeafNodes(), tree_before->getNumLeafNodes());
  EXPECT_TRUE(*tree_after == *tree_before) << "the loaded map differs from the saved one";
  const roam::MapEncodeOptions raw{false, 0, false};
  EXPECT_TRUE(roam::MapCodec::encode(*tree_after, raw) == roam::MapCodec::encode(*tree_before, raw));

  // Files that are not maps: the call fails with a reason, the map stays as it was.
  const std::string garbage = (dir / "garbage.ot").string(), truncated = (dir / "truncated.ot").string();
  {
    std::mt19937 rng(7);
    std::ofstream out(garbage, std::ios::binary);
    for (int i = 0; i < 4096; ++i) out.put(static_cast<char>(rng()));
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  for (const std::string& bad : {(dir / "missing.ot").string(), garbage, truncated}) {
    SCOPED_TRACE("load_map " + bad);
    roam::LoadMap fail;
    fail.request.path = bad;
    ASSERT_TRUE(ros::service::call(kMapping + "/load_map", fail)) << "load_map did not answer";
    EXPECT_FALSE(fail.response.success);
    EXPECT_FALSE(fail.response.message.empty());
    roam::SemanticOctomap now;
    ASSERT_TRUE(harness->getMap(now));
    EXPECT_EQ(now.map_version, after.map_version);
    EXPECT_TRUE(*decodeMap(now) == *tree_before);
  }
  fs::remove_all(dir);
}

/// Loads another roam/SemanticMapping, named `name` (in a namespace of its own, so its
/// topics and shared map stay apart from robot1's), into robot1's manager with robot1's
/// mapping parameters plus `extra` (~map_file etc.).
bool loadMapper(const std::string& name, const std::map<std::string, XmlRpc::XmlRpcValue>& extra) {
  XmlRpc::XmlRpcValue params;
  if (!ros::param::get(kMapping, params)) return false;
  for (const auto& [key, value] : extra) params[key] = value;
  ros::param::set(name, params);
  nodelet::NodeletLoad load;
  load.request.name = name;
  load.request.type = "roam/SemanticMapping";
  return ros::service::call(kNs + "/mapping_manager/load_nodelet", load) && load.response.success;
}

bool unloadMapper(const std::string& name) {
  nodelet::NodeletUnload unload;
  unload.request.name = name;
  return ros::service::call(kNs + "/mapping_manager/unload_nodelet", unload) && unload.response.success;
}

std::unique_ptr<roam::SemanticOcTree> mapOf(const std::string& mapper) {
  roam::GetSemanticOctomap srv;
  if (!ros::service::waitForService(mapper + "/get_map", ros::Duration(kConnectTimeout)) ||
      !ros::service::call(mapper + "/get_map", srv))
    return nullptr;
  return decodeMap(srv.response.map);
}

/// The same leaves and semantics (load_map brings a file in without its colours).
bool sameLeaves(const roam::SemanticOcTree& a, const roam::SemanticOcTree& b) {
  const roam::MapEncodeOptions raw{false, 0, false};
  return roam::MapCodec::encode(a, raw) == roam::MapCodec::encode(b, raw);
}

std::unique_ptr<roam::SemanticOcTree> mapInFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return in ? roam::SemanticOcTree::read(in) : nullptr;
}

TEST(Mapping, ResumesFromItsFileAutosavesAndSavesOnShutdown) {
  ASSERT_TRUE(harness->ensurePlayed());
  const fs::path dir = fs::temp_directory_path() / ("roam_mapping_persist_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string seen = (dir / "seen.ot").string(), resumed = (dir / "resumed.ot").string(),
                    autosaved = (dir / "autosaved.ot").string();
  roam::SaveMap save;
  save.request.path = seen;
  ASSERT_TRUE(ros::service::call(kMapping + "/save_map", save));
  ASSERT_TRUE(save.response.success) << save.response.message;
  const std::unique_ptr<roam::SemanticOcTree> room = mapInFile(seen);
  ASSERT_TRUE(room && room->getNumLeafNodes() > 0);
  fs::copy_file(seen, resumed);

  // A restarted mapper resumes from ~map_file ...
  const std::string restarted = "/restarted/semantic_mapping";
  ASSERT_TRUE(loadMapper(restarted, {{"map_file", resumed}, {"load_on_start", true}, {"save_on_shutdown", true}}));
  std::unique_ptr<roam::SemanticOcTree> map = mapOf(restarted);
  ASSERT_TRUE(map);
  EXPECT_TRUE(sameLeaves(*map, *room)) << "the restarted mapper did not resume from its file";
  // ... and writes what it holds when it is unloaded (here: emptied by reset).
  std_srvs::Empty reset;
  ASSERT_TRUE(ros::service::call(restarted + "/reset", reset));
  ASSERT_TRUE(unloadMapper(restarted));
  map = mapInFile(resumed);
  ASSERT_TRUE(map);
  EXPECT_EQ(map->getNumLeafNodes(), 0u) << "the map was not saved on shutdown";

  // Autosave: a changed map reaches the file within a period; no temporary remains.
  const std::string saving = "/autosaving/semantic_mapping";
  ASSERT_TRUE(loadMapper(saving, {{"map_file", autosaved}, {"autosave_period", 0.5}}));
  ASSERT_TRUE(mapOf(saving));
  roam::LoadMap load;
  load.request.path = seen;
  ASSERT_TRUE(ros::service::call(saving + "/load_map", load));
  ASSERT_TRUE(load.response.success) << load.response.message;
  EXPECT_TRUE(waitFor(
      [&] {
        const std::unique_ptr<roam::SemanticOcTree> file = fs::exists(autosaved) ? mapInFile(autosaved) : nullptr;
        return file && sameLeaves(*file, *room);
      },
      5.0))
      << "no autosave within 5 s";
  ASSERT_TRUE(unloadMapper(saving));
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path() << " was left behind";
  fs::remove_all(dir);
}

// --- Bad inputs ----------------------------------------------------------------------

/// A cloud with the given fields (float32 x y z rgb, uint16 label, 4 bytes each) of
/// points in the camera frame; label goes into a "label" field when there is one.
sensor_msgs::PointCloud2 makeCloud(const std::vector<std::string>& names, const std::vector<point3d>& points,
                                   const std::vector<uint16_t>& labels, const std::string& frame,
                                   const ros::Time& stamp) {
  sensor_msgs::PointCloud2 msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  msg.height = 1;
  msg.width = static_cast<uint32_t>(points.size());
  for (size_t i = 0; i < names.size(); ++i) {
    sensor_msgs::PointField f;
    f.name = names[i];
    f.offset = static_cast<uint32_t>(4 * i);
    f.datatype = names[i] == "label" ? sensor_msgs::PointField::UINT16 : sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    msg.fields.push_back(f);
  }
  msg.point_step = static_cast<uint32_t>(4 * names.size());
  msg.row_step = msg.point_step * msg.width;
  msg.is_dense = false;
  msg.data.assign(msg.row_step, 0);
  for (size_t p = 0; p < points.size(); ++p)
    for (size_t i = 0; i < names.size(); ++i) {
      uint8_t* at = &msg.data[p * msg.point_step + 4 * i];
      if (names[i] == "label") {
        std::memcpy(at, &labels[p], 2);
      } else {
        const float v = names[i] == "x" ? points[p].x() : names[i] == "y" ? points[p].y()
                      : names[i] == "z" ? points[p].z() : 0.0f;
        std::memcpy(at, &v, 4);
      }
    }
  return msg;
}

/// Points on the surfaces the last frame's camera sees, in the camera frame, with their classes.
void surfacePoints(std::vector<point3d>& points, std::vector<uint16_t>& labels) {
  const Frame& f = harness->recording().frames.back();
  const synthetic::Scene scene = office::makeScene();
  const synthetic::CameraPose pose = f.pose();
  for (int v = 0; v < f.camera.height; v += 6)
    for (int u = 0; u < f.camera.width; u += 6) {
      const synthetic::Hit hit = scene.castRay(pose.position, pose.pixelRay(f.camera, u, v));
      if (!hit.hit()) continue;
      const double x = (u - f.camera.cx) / f.camera.fx, y = (v - f.camera.cy) / f.camera.fy;
      const double depth = hit.range / std::sqrt(x * x + y * y + 1.0);
      points.emplace_back(x * depth, y * depth, depth);
      labels.push_back(hit.class_id);
    }
}

TEST(Mapping, CloudWithSomeNaNPointsIsInsertedWithoutThem) {
  ASSERT_TRUE(harness->ensurePlayed());
  roam::SemanticOctomap before;
  ASSERT_TRUE(harness->getMap(before));
  auto stats = harness->stats();
  ASSERT_TRUE(stats);
  const uint64_t inserted = stats->clouds_inserted;

  std::vector<point3d> points;
  std::vector<uint16_t> labels;
  surfacePoints(points, labels);
  ASSERT_GT(points.size(), 100u);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (size_t i = 0; i < points.size(); i += 5) points[i] = point3d(nan, nan, nan);
  const ros::Time stamp = ros::Time::now();
  harness->publishTf(stamp);
  ros::WallDuration(0.05).sleep();
  harness->cloud_pub_.publish(makeCloud({"x", "y", "z", "rgb", "label"}, points, labels, "robot1/camera", stamp));

  ASSERT_TRUE(waitFor(
      [&] {
        auto s = harness->stats();
        return s && s->clouds_inserted > inserted;
      },
      10.0))
      << "a cloud with some NaN points among good ones was not inserted";
  stats = harness->stats();
  EXPECT_EQ(stats->clouds_inserted, inserted + 1);
  EXPECT_GE(stats->points_skipped, (points.size() + 4) / 5) << "the NaN points must be skipped (and counted)";
  roam::SemanticOctomap after;
  ASSERT_TRUE(harness->getMap(after));
  EXPECT_GT(after.map_version, before.map_version);
}

/// A transform world -> `child` at `stamp`: the camera `x` m along the world's x axis.
tf2_msgs::TFMessage cameraAt(const std::string& child, double x, const ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = "world";
  t.header.stamp = stamp;
  t.child_frame_id = child;
  t.transform.translation.x = x;
  t.transform.translation.z = 0.5;
  t.transform.rotation.w = 1.0;
  tf2_msgs::TFMessage tf;
  tf.transforms.push_back(t);
  return tf;
}

TEST(Mapping, KeyframesOnlyLeavesOutCloudsFromTheSamePose) {
  ASSERT_TRUE(harness->ensurePlayed());
  const std::string ns = "/keyframes", mapper = ns + "/semantic_mapping", frame = "keyframes/camera";
  ASSERT_TRUE(loadMapper(mapper, {{"keyframe_min_translation", 0.1}, {"keyframe_min_rotation", 0.1}}));
  ros::Publisher cloud_pub = harness->nh_.advertise<sensor_msgs::PointCloud2>(ns + "/semantic_cloud", 10);
  std::mutex mutex;
  roam::MapStats::ConstPtr stats;
  ros::Subscriber stats_sub = harness->nh_.subscribe<roam::MapStats>(
      ns + "/map_stats", 10, [&](const roam::MapStats::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        stats = m;
      });
  auto latest = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return stats;
  };
  ASSERT_TRUE(waitFor([&] { return cloud_pub.getNumSubscribers() > 0 && stats_sub.getNumPublishers() > 0; },
                      kConnectTimeout));
  std::vector<point3d> points;
  std::vector<uint16_t> labels;
  surfacePoints(points, labels);
  auto publishFrom = [&](double x) {
    const ros::Time stamp = ros::Time::now();
    harness->tf_pub_.publish(cameraAt(frame, x, stamp));
    ros::WallDuration(0.05).sleep();
    cloud_pub.publish(makeCloud({"x", "y", "z", "rgb", "label"}, points, labels, frame, stamp));
    ros::WallDuration(0.1).sleep();
  };
  // A sensor standing still: the first cloud is a keyframe, the four after it repeat it
  // (map_stats comes when the map changes: with the sixth, 0.2 m on, a keyframe again).
  for (int i = 0; i < 5; ++i) publishFrom(2.0 + 0.01 * i);
  publishFrom(2.2);
  ASSERT_TRUE(waitFor(
      [&] {
        const roam::MapStats::ConstPtr s = latest();
        return s && s->clouds_inserted >= 2;
      },
      10.0))
      << "the mapper did not insert the first and the last cloud";
  const roam::MapStats::ConstPtr s = latest();
  EXPECT_EQ(s->clouds_inserted, 2u);
  EXPECT_EQ(s->clouds_not_keyframes, 4u);
  EXPECT_EQ(s->clouds_dropped, 0u);
  EXPECT_EQ(s->map_version, 2u) << "a cloud that is not a keyframe changed the map";
  ASSERT_TRUE(unloadMapper(mapper));
}

struct BadInput {
  std::string what;
  std::vector<std::regex> error;  ///< patterns the /rosout error must match
  std::function<void()> publish;
};

std::regex icase(const std::string& pattern) { return std::regex(pattern, std::regex::icase); }

TEST(Mapping, BadInputsAreDroppedWithAnErrorAndSurvived) {
  ASSERT_TRUE(harness->ensurePlayed());
  std::vector<point3d> points;
  std::vector<uint16_t> labels;
  surfacePoints(points, labels);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<point3d> nan_points(points.size(), point3d(nan, nan, nan));

  // A cloud in robot1/camera with the transform for its stamp available.
  auto cloud = [&](const std::vector<std::string>& fields, const std::vector<point3d>& pts, const std::string& frame) {
    return [=] {
      const ros::Time stamp = ros::Time::now();
      harness->publishTf(stamp);
      ros::WallDuration(0.05).sleep();
      harness->cloud_pub_.publish(makeCloud(fields, pts, labels, frame, stamp));
    };
  };
  // Images of the last frame, altered, all at one stamp.
  auto images = [&](const std::function<void(sensor_msgs::Image& depth, sensor_msgs::Image& labels)>& alter) {
    return [=] {
      const Frame& f = harness->recording().frames.back();
      sensor_msgs::Image depth = f.depth, label_image = f.labels;
      sensor_msgs::CameraInfo info = f.info;
      alter(depth, label_image);
      const ros::Time stamp = ros::Time::now();
      depth.header.stamp = label_image.header.stamp = info.header.stamp = stamp;
      harness->publishTf(stamp);
      ros::WallDuration(0.05).sleep();
      harness->info_pub_.publish(info);
      harness->labels_pub_.publish(label_image);
      harness->depth_pub_.publish(depth);
    };
  };

  const std::vector<BadInput> inputs = {
      {"a cloud without a label field", {icase("label")}, cloud({"x", "y", "z", "rgb"}, points, "robot1/camera")},
      {"a cloud without an x field", {icase("'x'|\"x\"|\\bx\\b")}, cloud({"y", "z", "label"}, points, "robot1/camera")},
      {"a cloud of NaN points only",
       {icase("nan|non-finite|finite|no valid|no usable")},
       cloud({"x", "y", "z", "label"}, nan_points, "robot1/camera")},
      {"a cloud in a frame without a transform", {icase("nowhere")}, cloud({"x", "y", "z", "label"}, points, "nowhere")},
      {"a depth image in bgr8", {icase("encoding|bgr8")},
       images([](sensor_msgs::Image& depth, sensor_msgs::Image&) {
         depth.encoding = "bgr8";
         depth.step = depth.width * 3;
         depth.data.assign(static_cast<size_t>(depth.step) * depth.height, 128);
       })},
      {"a label image of another size than the depth image", {icase("label"), icase("size|differ|80 ?x ?60")},
       images([](sensor_msgs::Image&, sensor_msgs::Image& labels) {
         labels.width /= 2;
         labels.height /= 2;
         labels.step = labels.width * 2;
         labels.data.assign(static_cast<size_t>(labels.step) * labels.height, 0);
         for (size_t i = 0; i + 1 < labels.data.size(); i += 2) labels.data[i] = office::kWall;
       })},
  };

  for (const BadInput& input : inputs) {
    SCOPED_TRACE(input.what);
    roam::SemanticOctomap before;
    ASSERT_TRUE(harness->getMap(before)) << "get_map does not answer before " << input.what;
    const size_t log_from = harness->logSize();
    input.publish();
    const std::string error = harness->waitForError(log_from, input.error);
    EXPECT_FALSE(error.empty()) << "no ROS error naming the problem on /rosout within " << kLogTimeout << " s";
    if (!error.empty()) std::printf("%s -> \"%s\"\n", input.what.c_str(), error.c_str());
    ros::WallDuration(0.8).sleep();  // anything it would wrongly insert is in by now
    roam::SemanticOctomap after;
    ASSERT_TRUE(harness->getMap(after)) << "get_map does not answer after " << input.what;
    EXPECT_EQ(after.map_version, before.map_version) << "the map changed";
    EXPECT_TRUE(after.data == before.data) << "the map changed";
    // The nodelets throttle their errors (1 s): let the next one through.
    ros::WallDuration(0.5).sleep();
  }

  // Still mapping: a good cloud goes in.
  auto stats = harness->stats();
  ASSERT_TRUE(stats);
  const uint64_t inserted = stats->clouds_inserted;
  cloud({"x", "y", "z", "rgb", "label"}, points, "robot1/camera")();
  EXPECT_TRUE(waitFor(
      [&] {
        auto s = harness->stats();
        return s && s->clouds_inserted > inserted;
      },
      10.0))
      << "no cloud is inserted after the bad inputs";
}

}  // namespace

int main(int argc, char** argv) { return roam::test::runTests(argc, argv, "roam_mapping_test", harness); }
