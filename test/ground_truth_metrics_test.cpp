// roam/GroundTruthMetrics end to end on recorded simulator data
// (test/ground_truth_metrics.test: launch/mapping.launch for robot1 and
// launch/ground_truth_metrics.launch in the 20 m office, ~period 1 s). This node plays
// test/bags/office_square.bag (written by scripts/record_bag, see the README) restamped
// to now into the mapping nodelets, then checks
//  - coverage is positive and grows as the bag plays (one evaluation per map version);
//  - the evaluation of the final map is exactly roam::sim::evaluateMap of that map
//    against the same world (the nodelet only translates);
//  - floor and wall voxels are predicted with high precision, the coverage is what the
//    drive can have seen;
//  - write_csv writes the documented header and a row per evaluation and class, the
//    same rows ~csv_path has been appended;
//  - a truncated map and a map of other classes are logged and dropped, the previous
//    results stand, and the next good map is evaluated.
// Every wait has a timeout, so a broken nodelet fails the test instead of hanging it.
#include <gtest/gtest.h>
#include <roam/GetSemanticOctomap.h>
#include <roam/GroundTruthMetrics.h>
#include <roam/MapStats.h>
#include <roam/SemanticOctomap.h>
#include <roam/WriteCsv.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "roam_sim/ground_truth_metrics.h"
#include "roam_sim/sim_classes.h"
#include "roam_sim/world_loader.h"
#include "ros_test_support.h"
#include "semantic_octomap/map_codec.h"
#include "semantic_octomap/ros/mapping_params.h"

namespace {

namespace fs = std::filesystem;
namespace office = roam::sim::office;

const std::string kNs = "/robot1";
const std::string kMetricsNode = "/ground_truth_metrics";
constexpr double kConnectTimeout = 30.0;  // [s] nodelets loading, worlds built, topics connecting
constexpr double kMapTimeout = 30.0;      // [s] every frame inserted, the final map evaluated
constexpr double kLogTimeout = 5.0;       // [s] an error reaching /rosout

using roam::test::waitFor;

const std::string kCsvHeader =
    "stamp,robot_id,map_version,resolution,volume_coverage,ground_coverage,normalised_entropy,"
    "observable_voxels,known_voxels,surface_voxels,ground_columns,covered_columns,evaluation_ms,"
    "class_id,class_name,true_positives,predicted,actual,precision,recall,recalled";

std::vector<std::string> lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> result;
  for (std::string line; std::getline(in, line);) result.push_back(line);
  return result;
}

std::vector<std::string> fields(const std::string& row) {
  std::vector<std::string> result;
  std::stringstream in(row);
  for (std::string f; std::getline(in, f, ',');) result.push_back(f);
  if (!row.empty() && row.back() == ',') result.push_back("");
  return result;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Index of a class in a metrics message, or -1.
int classIndex(const roam::GroundTruthMetrics& m, uint16_t id) {
  const auto it = std::find(m.class_ids.begin(), m.class_ids.end(), id);
  return it == m.class_ids.end() ? -1 : static_cast<int>(it - m.class_ids.begin());
}

/// The bag's messages, played in order, and its frames: the stamps with depth, labels
/// and camera_info (the recorder may have caught a frame's first or last message only).
struct Recording {
  std::vector<rosbag::MessageInstance> messages;
  std::vector<tf2_msgs::TFMessage> tf_static;
  size_t frames = 0;
};

class Harness {
 public:
  Harness() {
    ros::NodeHandle pnh("~");
    pnh.param("bag", bag_path_, std::string());
    pnh.param("csv_path", csv_path_, std::string());
    pnh.param("speed", speed_, 2.0);
    tf_pub_ = nh_.advertise<tf2_msgs::TFMessage>("/tf", 100);
    tf_static_pub_ = nh_.advertise<tf2_msgs::TFMessage>("/tf_static", 1, true);
    depth_pub_ = nh_.advertise<sensor_msgs::Image>(kNs + "/camera/depth/image", 20);
    labels_pub_ = nh_.advertise<sensor_msgs::Image>(kNs + "/camera/labels/image", 20);
    info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>(kNs + "/camera/depth/camera_info", 20);
    map_pub_ = nh_.advertise<roam::SemanticOctomap>(kNs + "/semantic_octomap", 1);
    stats_sub_ = nh_.subscribe<roam::MapStats>(kNs + "/map_stats", 10, [this](const roam::MapStats::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      stats_ = m;
    });
    metrics_sub_ = nh_.subscribe<roam::GroundTruthMetrics>(
        kNs + "/ground_truth_metrics", 100, [this](const roam::GroundTruthMetrics::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          metrics_.push_back(m);
        });
    rosout_ = std::make_unique<roam::test::RosoutRecord>(nh_);
    diagnostics_ = std::make_unique<roam::test::DiagnosticsRecord>(nh_);
  }
  ~Harness() {
    if (!csv_path_.empty()) std::remove(csv_path_.c_str());
  }

  /// Plays the bag once (later calls return the first outcome), waits until every frame
  /// is in the map and the final map is evaluated.
  ::testing::AssertionResult ensurePlayed() {
    if (!played_) {
      played_ = true;
      play_result_ = play();
    }
    return play_result_;
  }

  std::vector<roam::GroundTruthMetrics::ConstPtr> metrics() {
    std::lock_guard<std::mutex> lock(mutex_);
    return metrics_;
  }
  /// The evaluation of map version `version`, or nullptr.
  roam::GroundTruthMetrics::ConstPtr metricsOf(uint64_t version) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& m : metrics_)
      if (m->map_version == version) return m;
    return nullptr;
  }
  roam::MapStats::ConstPtr stats() {
    std::lock_guard<std::mutex> lock(mutex_);
    return stats_;
  }
  const roam::SemanticOctomap& finalMap() const { return final_map_; }
  const std::string& csvPath() const { return csv_path_; }
  size_t logSize() { return rosout_->size(); }
  roam::test::DiagnosticsRecord& diagnostics() { return *diagnostics_; }
  /// An ERROR since log position `from` holding every text.
  std::string waitForError(size_t from, const std::vector<std::string>& texts) {
    return rosout_->waitForError(
        from,
        [&](const rosgraph_msgs::Log& m) {
          return std::all_of(texts.begin(), texts.end(),
                             [&](const std::string& t) { return m.msg.find(t) != std::string::npos; });
        },
        kLogTimeout);
  }
  /// Publishes a map on robot1's topic as if robot1's mapping had.
  bool publishMap(const roam::SemanticOctomap& map) {
    if (!waitFor([&] { return map_pub_.getNumSubscribers() > 0; }, kConnectTimeout)) return false;
    map_pub_.publish(map);
    return true;
  }

 private:
  ::testing::AssertionResult play() {
    Recording rec;
    try {
      bag_ = std::make_unique<rosbag::Bag>(bag_path_, rosbag::bagmode::Read);
      view_ = std::make_unique<rosbag::View>(*bag_);
      std::map<ros::Time, int> parts;  // per stamp: depth, labels, camera_info received
      for (const rosbag::MessageInstance& m : *view_) {
        if (m.getTopic() == "/tf_static") rec.tf_static.push_back(*m.instantiate<tf2_msgs::TFMessage>());
        else rec.messages.push_back(m);
        if (auto image = m.instantiate<sensor_msgs::Image>()) ++parts[image->header.stamp];
        if (auto info = m.instantiate<sensor_msgs::CameraInfo>()) ++parts[info->header.stamp];
      }
      for (const auto& [stamp, n] : parts) rec.frames += n == 3;
    } catch (const std::exception& e) {
      return ::testing::AssertionFailure() << "cannot read the bag '" << bag_path_ << "': " << e.what();
    }
    if (rec.frames < 20 || rec.tf_static.empty())
      return ::testing::AssertionFailure() << bag_path_ << " holds " << rec.frames << " frames and "
                                           << rec.tf_static.size() << " tf_static messages";

    if (!ros::service::waitForService(kNs + "/semantic_mapping/get_map", ros::Duration(kConnectTimeout)) ||
        !ros::service::waitForService(kMetricsNode + "/write_csv", ros::Duration(kConnectTimeout)))
      return ::testing::AssertionFailure() << "get_map / write_csv not advertised within " << kConnectTimeout << " s";
    const bool connected = waitFor(
        [&] {
          return depth_pub_.getNumSubscribers() > 0 && labels_pub_.getNumSubscribers() > 0 &&
                 info_pub_.getNumSubscribers() > 0 && tf_pub_.getNumSubscribers() > 0 &&
                 tf_static_pub_.getNumSubscribers() > 0 && stats_sub_.getNumPublishers() > 0 &&
                 metrics_sub_.getNumPublishers() > 0 && map_pub_.getNumSubscribers() > 0;
        },
        kConnectTimeout);
    if (!connected)
      return ::testing::AssertionFailure() << "the nodelets did not connect within " << kConnectTimeout << " s";

    for (const tf2_msgs::TFMessage& tf : rec.tf_static) tf_static_pub_.publish(tf);
    // The bag's timing at `speed_`, shifted to now (all stamps of a frame stay equal).
    const ros::Time bag_start = rec.messages.front().getTime();
    const ros::Time play_start = ros::Time::now() + ros::Duration(0.3);
    for (const rosbag::MessageInstance& m : rec.messages) {
      const ros::Time when = play_start + ros::Duration((m.getTime() - bag_start).toSec() / speed_);
      while (ros::ok() && ros::Time::now() < when) ros::WallDuration(0.002).sleep();
      const ros::Duration shift = when - m.getTime();
      if (auto tf = m.instantiate<tf2_msgs::TFMessage>()) {
        for (auto& t : tf->transforms) t.header.stamp += shift;
        tf_pub_.publish(tf);
      } else if (auto info = m.instantiate<sensor_msgs::CameraInfo>()) {
        info->header.stamp += shift;
        info_pub_.publish(info);
      } else if (auto image = m.instantiate<sensor_msgs::Image>()) {
        image->header.stamp += shift;
        (m.getTopic() == kNs + "/camera/depth/image" ? depth_pub_ : labels_pub_).publish(image);
      }
    }

    // roam/SemanticCloud's ApproximateTime synchroniser emits a frame once the next one
    // shows it is the best match, so the bag's last frame stays in it.
    const bool all_in = waitFor(
        [&] {
          auto s = stats();
          return s && s->clouds_inserted + s->clouds_dropped + 1 >= rec.frames;
        },
        kMapTimeout);
    auto s = stats();
    if (!all_in || s->clouds_dropped > 0)
      return ::testing::AssertionFailure() << "map_stats: " << (s ? s->clouds_inserted : 0) << " clouds inserted, "
                                           << (s ? s->clouds_dropped : 0) << " dropped of " << rec.frames;
    roam::GetSemanticOctomap get;
    if (!ros::service::call(kNs + "/semantic_mapping/get_map", get))
      return ::testing::AssertionFailure() << "get_map failed";
    final_map_ = get.response.map;
    if (!waitFor([&] { return metricsOf(final_map_.map_version) != nullptr; }, kMapTimeout))
      return ::testing::AssertionFailure() << "map version " << final_map_.map_version << " not evaluated within "
                                           << kMapTimeout << " s";
    return ::testing::AssertionSuccess();
  }

  ros::NodeHandle nh_;
  std::string bag_path_, csv_path_;
  double speed_ = 2.0;
  std::unique_ptr<rosbag::Bag> bag_;
  std::unique_ptr<rosbag::View> view_;
  ros::Publisher tf_pub_, tf_static_pub_, depth_pub_, labels_pub_, info_pub_, map_pub_;
  ros::Subscriber stats_sub_, metrics_sub_;
  std::unique_ptr<roam::test::RosoutRecord> rosout_;
  std::unique_ptr<roam::test::DiagnosticsRecord> diagnostics_;
  std::mutex mutex_;
  roam::MapStats::ConstPtr stats_;
  std::vector<roam::GroundTruthMetrics::ConstPtr> metrics_;
  roam::SemanticOctomap final_map_;
  bool played_ = false;
  ::testing::AssertionResult play_result_ = ::testing::AssertionFailure() << "not played";
};

Harness* harness = nullptr;

/// The palette the metrics node was given (config/classes_office.yaml).
roam::ClassPalette nodePalette() { return roam::paletteFromParam(ros::NodeHandle(kMetricsNode), "classes"); }

TEST(GroundTruthMetrics, CoverageIsPositiveAndGrowsAsTheBagPlays) {
  ASSERT_TRUE(harness->ensurePlayed());
  const auto all = harness->metrics();
  for (size_t i = 1; i < all.size(); ++i) {
    EXPECT_GT(all[i]->map_version, all[i - 1]->map_version) << "one evaluation per new map version, in order";
    EXPECT_GE(all[i]->known_voxels, all[i - 1]->known_voxels) << "a voxel once known stays known";
    EXPECT_GE(all[i]->volume_coverage, all[i - 1]->volume_coverage);
    EXPECT_GE(all[i]->ground_coverage, all[i - 1]->ground_coverage);
  }
  // Version 0 is the empty map the mapping nodelet publishes before the first cloud.
  std::vector<roam::GroundTruthMetrics::ConstPtr> played;
  std::copy_if(all.begin(), all.end(), std::back_inserter(played), [](const auto& m) { return m->map_version > 0; });
  ASSERT_GE(played.size(), 4u) << "evaluations while the bag played";
  const auto& first = *played.front();
  const auto& last = *played.back();
  std::printf("%zu evaluations of versions %llu .. %llu: volume coverage %.4f -> %.4f, ground coverage %.4f -> %.4f\n", played.size(),
              static_cast<unsigned long long>(first.map_version), static_cast<unsigned long long>(last.map_version),
              first.volume_coverage, last.volume_coverage, first.ground_coverage, last.ground_coverage);
  EXPECT_GT(first.volume_coverage, 0.0);
  EXPECT_GT(first.ground_coverage, 0.0);
  EXPECT_GT(last.volume_coverage, 1.5 * first.volume_coverage) << "the drive sees more than its first frames";
  EXPECT_GT(last.ground_coverage, 1.5 * first.ground_coverage);
  for (const auto& m : all) {
    EXPECT_EQ(m->robot_id, "robot1");
    EXPECT_EQ(m->header.frame_id, "world");
    EXPECT_DOUBLE_EQ(m->resolution, 0.2);
    EXPECT_GT(m->evaluation_ms, 0.0);
  }
}

TEST(GroundTruthMetrics, FinalEvaluationIsEvaluateMapOfTheFinalMapInTheSameWorld) {
  ASSERT_TRUE(harness->ensurePlayed());
  const roam::SemanticOctomap& msg = harness->finalMap();
  const auto published = harness->metricsOf(msg.map_version);
  ASSERT_TRUE(published);

  roam::SemanticOcTreeOptions options;
  options.resolution = msg.resolution;
  options.num_stored_classes = msg.num_stored_classes;
  options.palette = nodePalette();
  roam::SemanticOcTree map(options);
  ASSERT_NO_THROW(roam::MapCodec::apply(roam::MapCodec::decode(msg.data), map));

  roam::sim::WorldSpec spec;  // test/ground_truth_metrics.test: the 20 m office, seed 0
  spec.size = 20.0;
  const roam::sim::LoadedWorld world = roam::sim::loadWorld(spec);
  roam::sim::MetricsOptions box;  // the node's defaults: the world's bounds, ground up to z = 0.3 m
  box.min_corner = world.world.minCorner();
  box.max_corner = world.world.maxCorner();
  box.ground_max_z = std::max(0.3, 0.3 - box.min_corner.z());
  const roam::sim::MapMetrics expected = roam::sim::evaluateMap(map, world.world, box);

  const roam::GroundTruthMetrics& m = *published;
  EXPECT_EQ(m.observable_voxels, expected.observable_voxels);
  EXPECT_EQ(m.known_voxels, expected.known_voxels);
  EXPECT_EQ(m.surface_voxels, expected.surface_voxels);
  EXPECT_EQ(m.ground_columns, expected.ground_columns);
  EXPECT_EQ(m.covered_columns, expected.covered_columns);
  EXPECT_DOUBLE_EQ(m.volume_coverage, expected.volume_coverage);
  EXPECT_DOUBLE_EQ(m.ground_coverage, expected.ground_coverage);
  EXPECT_DOUBLE_EQ(m.normalised_entropy, expected.normalised_entropy);
  ASSERT_EQ(m.class_ids.size(), expected.classes.size());
  for (const auto* array_size : {&m.precision, &m.recall}) EXPECT_EQ(array_size->size(), m.class_ids.size());
  for (const auto* array_size : {&m.true_positives, &m.predicted, &m.actual, &m.recalled})
    EXPECT_EQ(array_size->size(), m.class_ids.size());
  for (size_t i = 0; i < expected.classes.size() && i < m.actual.size(); ++i) {
    const roam::sim::ClassScores& c = expected.classes[i];
    EXPECT_EQ(m.class_ids[i], c.class_id);
    EXPECT_EQ(m.true_positives[i], c.true_positives) << "class " << c.class_id;
    EXPECT_EQ(m.predicted[i], c.predicted) << "class " << c.class_id;
    EXPECT_EQ(m.actual[i], c.actual) << "class " << c.class_id;
    EXPECT_EQ(m.recalled[i], c.recalled) << "class " << c.class_id;
    EXPECT_DOUBLE_EQ(m.precision[i], c.precision()) << "class " << c.class_id;
    EXPECT_DOUBLE_EQ(m.recall[i], c.recall()) << "class " << c.class_id;
  }
}

TEST(GroundTruthMetrics, FloorAndWallsArePredictedWithHighPrecision) {
  ASSERT_TRUE(harness->ensurePlayed());
  const auto m = harness->metricsOf(harness->finalMap().map_version);
  ASSERT_TRUE(m);
  for (size_t i = 0; i < m->class_ids.size(); ++i)
    std::printf("class %u: precision %.3f, recall %.3f (tp %llu, predicted %llu, actual %llu)\n", m->class_ids[i],
                m->precision[i], m->recall[i], static_cast<unsigned long long>(m->true_positives[i]),
                static_cast<unsigned long long>(m->predicted[i]), static_cast<unsigned long long>(m->actual[i]));
  std::printf("volume coverage %.4f (%llu of %llu), ground coverage %.4f (%llu of %llu), entropy %.4f, %.1f ms\n",
              m->volume_coverage, static_cast<unsigned long long>(m->known_voxels),
              static_cast<unsigned long long>(m->observable_voxels), m->ground_coverage,
              static_cast<unsigned long long>(m->covered_columns), static_cast<unsigned long long>(m->ground_columns),
              m->normalised_entropy, m->evaluation_ms);
  RecordProperty("evaluation_ms", std::to_string(m->evaluation_ms));
  // Measured on this bag (class tolerance 1 voxel, the node's default): floor precision
  // 0.997, wall 0.972 (recall 0.210, 0.470); volume coverage 0.214, ground coverage
  // 0.272. A wrong pose or label gives close to 0.
  const int floor = classIndex(*m, office::kFloor), wall = classIndex(*m, office::kWall);
  ASSERT_GE(floor, 0);
  ASSERT_GE(wall, 0);
  EXPECT_GE(m->precision[floor], 0.9);
  EXPECT_GE(m->precision[wall], 0.9);
  EXPECT_GE(m->recall[floor], 0.15);
  EXPECT_GE(m->recall[wall], 0.35);
  // The drive (a 1 m square at the corridor crossing of a 20 m office) sees the
  // corridors, not the rooms: about a fifth of the observable volume.
  EXPECT_GT(m->volume_coverage, 0.15);
  EXPECT_LT(m->volume_coverage, 0.3);
  EXPECT_GT(m->ground_coverage, 0.2);
  EXPECT_LT(m->ground_coverage, 0.35);
  // Labels are 5% uniformly wrong, and the corridors hold no furniture: fused over the
  // frames, hardly any voxel ends up with a class the corridors lack (doors and furniture
  // are only glimpsed through open doors).
  uint64_t predicted = 0, furniture = 0;
  for (size_t i = 0; i < m->class_ids.size(); ++i) {
    predicted += m->predicted[i];
    if (m->class_ids[i] >= office::kDoor) furniture += m->predicted[i];
  }
  EXPECT_LT(static_cast<double>(furniture), 0.02 * predicted)
      << furniture << " of " << predicted << " occupied voxels are doors or furniture";
}

TEST(GroundTruthMetrics, WriteCsvHasTheHeaderAndARowPerEvaluationAndClass) {
  ASSERT_TRUE(harness->ensurePlayed());
  const fs::path dir = fs::temp_directory_path() / ("roam_ground_truth_metrics_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "metrics.csv").string();
  roam::WriteCsv srv;
  srv.request.path = path;
  ASSERT_TRUE(ros::service::call(kMetricsNode + "/write_csv", srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;

  const auto all = harness->metrics();
  const std::vector<std::string> rows = lines(path);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.front(), kCsvHeader);
  size_t expected_rows = 0;
  for (const auto& m : all) expected_rows += std::max<size_t>(1, m->class_ids.size());
  EXPECT_EQ(rows.size(), 1 + expected_rows) << "a row per evaluation and class";

  // The final evaluation's rows carry the message's numbers.
  const auto final_metrics = harness->metricsOf(harness->finalMap().map_version);
  ASSERT_TRUE(final_metrics);
  const roam::ClassPalette palette = nodePalette();
  size_t matched = 0;
  for (size_t r = 1; r < rows.size(); ++r) {
    const std::vector<std::string> f = fields(rows[r]);
    ASSERT_EQ(f.size(), 21u) << rows[r];
    EXPECT_EQ(f[1], "robot1");
    if (std::stoull(f[2]) != final_metrics->map_version) continue;
    const int i = classIndex(*final_metrics, static_cast<uint16_t>(std::stoi(f[13])));
    ASSERT_GE(i, 0) << rows[r];
    EXPECT_EQ(std::stoull(f[8]), final_metrics->known_voxels);
    EXPECT_EQ(f[14], palette.at(palette.indexOf(final_metrics->class_ids[i])).name);
    EXPECT_EQ(std::stoull(f[15]), final_metrics->true_positives[i]);
    EXPECT_EQ(std::stoull(f[16]), final_metrics->predicted[i]);
    EXPECT_EQ(std::stoull(f[17]), final_metrics->actual[i]);
    EXPECT_EQ(std::stoull(f[20]), final_metrics->recalled[i]);
    EXPECT_NEAR(std::stod(f[18]), final_metrics->precision[i], 1e-8);
    ++matched;
  }
  EXPECT_EQ(matched, final_metrics->class_ids.size());

  // ~csv_path was appended the same rows, one evaluation at a time.
  ASSERT_FALSE(harness->csvPath().empty());
  EXPECT_EQ(slurp(harness->csvPath()), slurp(path));

  srv.request.path = (dir / "missing" / "metrics.csv").string();
  ASSERT_TRUE(ros::service::call(kMetricsNode + "/write_csv", srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_FALSE(srv.response.message.empty());
  fs::remove_all(dir);
}

TEST(GroundTruthMetrics, BadMapsAreLoggedAndDroppedAndTheNodeCarriesOn) {
  ASSERT_TRUE(harness->ensurePlayed());
  const roam::SemanticOctomap good = harness->finalMap();
  const size_t evaluations = harness->metrics().size();

  struct BadMap {
    std::string what;
    roam::SemanticOctomap msg;
    std::vector<std::string> error;
    std::string counter;  ///< on /diagnostics
  };
  std::vector<BadMap> bad;
  {
    BadMap truncated{"a truncated payload", good, {"robot1", "undecodable"}, "dropped robot1 map: undecodable"};
    truncated.msg.data.resize(good.data.size() / 2);
    truncated.msg.map_version = good.map_version + 1;
    bad.push_back(truncated);
  }
  {
    // A map of other classes: the office palette with a class 99 added.
    std::vector<roam::SemanticClass> classes = nodePalette().classes();
    classes.push_back({99, "statue", {}});
    roam::SemanticOcTreeOptions options;
    options.resolution = good.resolution;
    options.num_stored_classes = good.num_stored_classes;
    options.palette = roam::ClassPalette(classes);
    const roam::SemanticOcTree other(options);
    BadMap foreign{"a map of other classes", good, {"robot1", "class ids"}, "dropped robot1 map: other class ids"};
    foreign.msg.data = roam::MapCodec::encode(other, roam::MapEncodeOptions());
    foreign.msg.uncompressed_size = roam::MapCodec::declaredBodySize(foreign.msg.data);
    foreign.msg.map_version = good.map_version + 2;
    bad.push_back(foreign);
  }
  {
    BadMap resolution{"a header whose resolution is not its payload's", good, {"robot1", "resolution"},
                      "dropped robot1 map: header not its payload's"};
    resolution.msg.resolution = 2 * good.resolution;
    resolution.msg.map_version = good.map_version + 3;
    bad.push_back(resolution);
  }
  {
    BadMap codec{"an unknown codec", good, {"robot1", "codec"}, "dropped robot1 map: unknown codec"};
    codec.msg.codec = "zip";
    codec.msg.map_version = good.map_version + 4;
    bad.push_back(codec);
  }
  const std::string node = "roam/GroundTruthMetrics: simulator";
  ASSERT_TRUE(waitFor([&] { return harness->diagnostics().has(node); }, kLogTimeout)) << "no " << node << " on /diagnostics";
  for (const BadMap& b : bad) {
    SCOPED_TRACE(b.what);
    const size_t log_from = harness->logSize();
    const uint64_t dropped = harness->diagnostics().count(node, b.counter);
    ASSERT_TRUE(harness->publishMap(b.msg)) << "the metrics node does not subscribe robot1's maps";
    const std::string error = harness->waitForError(log_from, b.error);
    EXPECT_FALSE(error.empty()) << "no ROS error naming the problem on /rosout within " << kLogTimeout << " s";
    if (!error.empty()) std::printf("%s -> \"%s\"\n", b.what.c_str(), error.c_str());
    EXPECT_TRUE(harness->diagnostics().waitAbove(node, b.counter, dropped, kLogTimeout))
        << "'" << b.counter << "' did not go up on /diagnostics";
  }
  EXPECT_EQ(harness->metrics().size(), evaluations) << "a bad map was evaluated";

  roam::WriteCsv srv;
  srv.request.path = (fs::temp_directory_path() / ("roam_gtm_after_" + std::to_string(::getpid()) + ".csv")).string();
  ASSERT_TRUE(ros::service::call(kMetricsNode + "/write_csv", srv)) << "write_csv does not answer";
  EXPECT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_EQ(slurp(srv.request.path), slurp(harness->csvPath())) << "the results so far stand";
  std::remove(srv.request.path.c_str());

  // Still evaluating: the good map again, as a new version, scores as before.
  roam::SemanticOctomap again = good;
  again.map_version = good.map_version + 5;
  ASSERT_TRUE(harness->publishMap(again));
  ASSERT_TRUE(waitFor([&] { return harness->metricsOf(again.map_version) != nullptr; }, kMapTimeout))
      << "the good map published after the bad ones is not evaluated";
  const auto before = harness->metricsOf(good.map_version), after = harness->metricsOf(again.map_version);
  EXPECT_EQ(after->known_voxels, before->known_voxels);
  EXPECT_EQ(after->true_positives, before->true_positives);
}

}  // namespace

int main(int argc, char** argv) { return roam::test::runTests(argc, argv, "roam_ground_truth_metrics_test", harness); }
