// roam/GroundTruthMetrics: scores the robots' maps against the simulator's world. A thin
// adapter around roam::sim::evaluateMap (ground_truth_metrics.h: coverage, per-class
// precision / recall, normalised entropy; Fig. 4.8b, Sec. 6.6.2): builds the world from
// the same ~world* parameters as roam/SimRobot, subscribes <id>/~map_topic (semantic_octomap) for each
// of ~robots, and every ~period evaluates each robot's newest map, publishing
// <id>/ground_truth_metrics and keeping the newest ~max_kept_evaluations for ~write_csv
// (~csv_path logs every one).
//
// The subscriptions only store the newest message (single-threaded queue); decoding and
// evaluating run in a timer on the multi-threaded queue, so a slow evaluation never
// holds up the maps arriving.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <roam/GroundTruthMetrics.h>
#include <roam/SemanticOctomap.h>
#include <roam/WriteCsv.h>
#include <ros/names.h>
#include <ros/ros.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "roam_sim/ground_truth_metrics.h"
#include "roam_sim/metrics_csv.h"
#include "roam_sim/recent_metrics_records.h"
#include "roam_sim/reused_map_tree.h"
#include "roam_sim/ros/world_params.h"
#include "semantic_octomap/map_codec.h"
#include "semantic_octomap/ros/heap_trimmer.h"
#include "semantic_octomap/ros/input_diagnostics.h"
#include "semantic_octomap/ros/mapping_params.h"
#include "semantic_octomap/ros/param_checks.h"
#include "semantic_octomap/ros/reason_throttle.h"

namespace roam {

namespace {

/// ~name as [x, y, z], or nothing when unset.
std::optional<Eigen::Vector3d> pointParam(const ros::NodeHandle& pnh, const std::string& name) {
  XmlRpc::XmlRpcValue value;
  if (!pnh.getParam(name, value)) return std::nullopt;
  if (value.getType() != XmlRpc::XmlRpcValue::TypeArray || value.size() != 3) badParam(name, "expected [x, y, z]");
  Eigen::Vector3d p;
  for (int i = 0; i < 3; ++i) {
    XmlRpc::XmlRpcValue& v = value[i];
    if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) p[i] = static_cast<double>(v);
    else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) p[i] = static_cast<int>(v);
    else badParam(name, "expected [x, y, z] in metres");
  }
  if (!p.allFinite()) badParam(name, "must be finite");
  return p;
}

std::vector<std::string> robotsParam(const ros::NodeHandle& pnh) {
  XmlRpc::XmlRpcValue list;
  if (!pnh.getParam("robots", list) || list.getType() != XmlRpc::XmlRpcValue::TypeArray || list.size() == 0)
    badParam("robots", "expected a non-empty list of robot ids, e.g. [robot1, robot2]");
  std::vector<std::string> robots;
  std::set<std::string> seen;
  for (int i = 0; i < list.size(); ++i) {
    if (list[i].getType() != XmlRpc::XmlRpcValue::TypeString) badParam("robots", "robot ids must be strings");
    const std::string id = static_cast<std::string>(list[i]);
    std::string error;
    if (id.empty() || id.front() == '/' || !ros::names::validate(id, error))
      badParam("robots", "'" + id + "' is not a relative ROS name " + error);
    if (!seen.insert(id).second) badParam("robots", "'" + id + "' is listed twice");
    robots.push_back(id);
  }
  return robots;
}

std::string idList(const std::vector<uint16_t>& ids) {
  std::string text;
  for (uint16_t id : ids) text += (text.empty() ? "" : ", ") + std::to_string(id);
  return "[" + text + "]";
}

/// Why a map message cannot be evaluated; `reason` names the kind of problem (for the
/// log throttle), what() the details.
struct BadMap : std::runtime_error {
  BadMap(std::string reason_, const std::string& what) : std::runtime_error(what), reason(std::move(reason_)) {}
  std::string reason;
};

/// The map of a message, in `tree` at the message's own resolution and K_s (a map is
/// evaluated at its resolution) and the node's palette, which the map's must equal.
const SemanticOcTree& mapFromMessage(const roam::SemanticOctomap& msg, const ClassPalette& palette,
                                     sim::ReusedMapTree& tree) {
  if (msg.codec != MapCodec::kName)
    throw BadMap("unknown codec", "codec '" + msg.codec + "' is not " + MapCodec::kName);
  if (msg.is_delta) throw BadMap("a delta", "it is a delta; only full maps can be evaluated");
  MapCodec::Decoded decoded;
  try {
    decoded = MapCodec::decode(msg.data);
  } catch (const std::runtime_error& e) {
    throw BadMap("undecodable", std::string("undecodable: ") + e.what());
  }
  if (decoded.delta) throw BadMap("a delta", "its payload is a delta; only full maps can be evaluated");
  if (decoded.resolution != msg.resolution || decoded.num_stored_classes != msg.num_stored_classes)
    throw BadMap("header not its payload's",
                 "the message's resolution / K_s (" + std::to_string(msg.resolution) + " m, " +
                     std::to_string(msg.num_stored_classes) + ") are not its payload's (" +
                     std::to_string(decoded.resolution) + " m, " + std::to_string(decoded.num_stored_classes) + ")");
  std::vector<uint16_t> ids;
  for (const SemanticClass& c : palette.classes()) ids.push_back(c.id);
  if (decoded.class_ids != ids)
    throw BadMap("other class ids",
                 "its class ids " + idList(decoded.class_ids) + " are not those of ~classes " + idList(ids));
  try {
    return tree.load(decoded);
  } catch (const std::exception& e) {
    throw BadMap("undecodable", std::string("unusable: ") + e.what());
  }
}

roam::GroundTruthMetrics toMessage(const sim::MetricsRecord& r, const std_msgs::Header& header) {
  roam::GroundTruthMetrics msg;
  msg.header = header;
  msg.robot_id = r.robot_id;
  msg.map_version = r.map_version;
  msg.resolution = r.resolution;
  const sim::MapMetrics& m = r.metrics;
  msg.volume_coverage = m.volume_coverage;
  msg.ground_coverage = m.ground_coverage;
  msg.normalised_entropy = m.normalised_entropy;
  msg.observable_voxels = m.observable_voxels;
  msg.known_voxels = m.known_voxels;
  msg.surface_voxels = m.surface_voxels;
  msg.ground_columns = m.ground_columns;
  msg.covered_columns = m.covered_columns;
  msg.evaluation_ms = r.evaluation_ms;
  for (const sim::ClassScores& c : m.classes) {
    msg.class_ids.push_back(c.class_id);
    msg.precision.push_back(c.precision());
    msg.recall.push_back(c.recall());
    msg.true_positives.push_back(c.true_positives);
    msg.predicted.push_back(c.predicted);
    msg.actual.push_back(c.actual);
    msg.recalled.push_back(c.recalled);
  }
  return msg;
}

}  // namespace

class GroundTruthMetricsNodelet : public nodelet::Nodelet {
 private:
  struct Robot {
    std::string id;
    ros::Subscriber map_sub;
    ros::Publisher metrics_pub;
    roam::SemanticOctomapConstPtr newest;  ///< not yet evaluated; guarded by maps_mutex_
    // Touched only while evaluating_ is held:
    uint64_t evaluations = 0;
    std::optional<uint64_t> last_version;  ///< of the last map evaluated
  };

  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try {
      const ros::WallTime start = ros::WallTime::now();
      sim::LoadedWorld loaded = sim::loadWorldFromParams(pnh);
      world_ = std::make_unique<sim::VoxelWorld>(std::move(loaded.world));
      NODELET_INFO("world %s, built in %.2f s", loaded.description.c_str(), (ros::WallTime::now() - start).toSec());
      readParams(pnh);
    } catch (const std::exception& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }

    // One node for the whole team (it scores every robot's map): "simulator" stands
    // where a robot's nodes name their robot.
    diagnostics_ = std::make_unique<InputDiagnostics>(nh, "roam/GroundTruthMetrics", "simulator");
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      Robot& r = robots_[i];
      r.metrics_pub = nh.advertise<roam::GroundTruthMetrics>(r.id + "/ground_truth_metrics", 5, true);
      r.map_sub = nh.subscribe<roam::SemanticOctomap>(
          r.id + "/" + map_topic_, 1, [this, i](const roam::SemanticOctomapConstPtr& msg) {
            std::lock_guard<std::mutex> lock(maps_mutex_);
            robots_[i].newest = msg;
          });
    }
    if (trim_heap_period_ > 0.0) heap_trimmer_ = std::make_unique<HeapTrimmer>(nh, trim_heap_period_);
    write_csv_ = pnh.advertiseService("write_csv", &GroundTruthMetricsNodelet::onWriteCsv, this);
    timer_ = getMTNodeHandle().createWallTimer(ros::WallDuration(period_), &GroundTruthMetricsNodelet::onTimer, this);
    const Eigen::Vector3d& lo = options_.min_corner;
    const Eigen::Vector3d& hi = options_.max_corner;
    NODELET_INFO("ground-truth metrics of %zu robots every %.1f s in the box (%.2f, %.2f, %.2f) .. (%.2f, %.2f, %.2f), "
                 "ground band %.2f m%s%s",
                 robots_.size(), period_, lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z(), options_.ground_max_z,
                 csv_log_ ? ", appending to " : "", csv_log_ ? csv_log_->path().c_str() : "");
  }

  void readParams(const ros::NodeHandle& pnh) {
    if (!pnh.hasParam("classes"))
      badParam("classes", "missing: load the palette of the world (config/classes_office.yaml or classes_village.yaml)");
    palette_ = paletteFromParam(pnh, "classes");
    map_tree_ = std::make_unique<sim::ReusedMapTree>(palette_);
    for (const std::string& id : robotsParam(pnh)) {
      robots_.emplace_back();
      robots_.back().id = id;
    }
    period_ = positiveParam(pnh, "period", period_);
    trim_heap_period_ = nonNegativeParam(pnh, "trim_heap_period", trim_heap_period_);
    int max_kept = static_cast<int>(records_.capacity());
    pnh.param("max_kept_evaluations", max_kept, max_kept);
    if (max_kept < 1) badParam("max_kept_evaluations", "must be at least 1");
    records_ = sim::RecentMetricsRecords(static_cast<size_t>(max_kept));
    // A team scores its robots' team maps (roam/Consensus: team_octomap).
    pnh.param("map_topic", map_topic_, map_topic_);

    options_.min_corner = pointParam(pnh, "min_corner").value_or(world_->minCorner());
    options_.max_corner = pointParam(pnh, "max_corner").value_or(world_->maxCorner());
    if ((options_.min_corner.array() > options_.max_corner.array()).any())
      badParam("min_corner", "must not exceed ~max_corner on any axis");
    // The procedural worlds have their ground surface at z = 0 over a slab below it: by
    // default the ground band reaches 0.3 m above z = 0.
    options_.ground_max_z = std::max(0.3, 0.3 - options_.min_corner.z());
    options_.ground_max_z = nonNegativeParam(pnh, "ground_max_z", options_.ground_max_z);
    pnh.param("class_tolerance", options_.class_tolerance, options_.class_tolerance);
    if (options_.class_tolerance != 0 && options_.class_tolerance != 1) badParam("class_tolerance", "must be 0 or 1 [voxels]");

    std::string csv_path;
    pnh.param("csv_path", csv_path, csv_path);
    if (!csv_path.empty()) {
      try {
        csv_log_ = std::make_unique<sim::MetricsCsvLog>(csv_path, palette_);
      } catch (const std::runtime_error& e) {
        badParam("csv_path", e.what());
      }
    }
  }

  // --- evaluation ----------------------------------------------------------------------

  void onTimer(const ros::WallTimerEvent&) {
    bool expected = false;
    if (!evaluating_.compare_exchange_strong(expected, true)) return;  // the previous round still runs
    bool evaluated = false;
    for (Robot& robot : robots_) {
      roam::SemanticOctomapConstPtr msg;
      {
        std::lock_guard<std::mutex> lock(maps_mutex_);
        msg.swap(robot.newest);
      }
      // A latched map sent again (to a new subscriber) is no new map.
      if (msg && msg->map_version != robot.last_version) {
        evaluate(robot, *msg);
        evaluated = true;
      }
    }
    // The decoded leaves were the process's peak beside the map tree, which is kept
    // (ReusedMapTree): their pages go back now, not up to ~trim_heap_period later.
    if (evaluated && heap_trimmer_) HeapTrimmer::trimNow();
    evaluating_ = false;
  }

  /// Scores one map and publishes and keeps the result; a bad map is logged and dropped,
  /// the results so far stay as they are.
  void evaluate(Robot& robot, const roam::SemanticOctomap& msg) {
    const ros::WallTime start = ros::WallTime::now();
    sim::MetricsRecord record;
    try {
      const SemanticOcTree& map = mapFromMessage(msg, palette_, *map_tree_);
      record.metrics = sim::evaluateMap(map, *world_, options_);
    } catch (const BadMap& e) {
      if (diagnostics_->dropped(robot.id + " map", e.reason))
        NODELET_ERROR("map dropped: %s/%s version %llu: %s; the previous metrics stand",
                      robot.id.c_str(), map_topic_.c_str(), static_cast<unsigned long long>(msg.map_version), e.what());
      return;
    } catch (const std::invalid_argument& e) {
      if (diagnostics_->dropped(robot.id + " map", "not evaluable in the box"))
        NODELET_ERROR("map dropped: %s/%s version %llu cannot be evaluated in the box: %s",
                      robot.id.c_str(), map_topic_.c_str(), static_cast<unsigned long long>(msg.map_version), e.what());
      return;
    }
    record.stamp = msg.header.stamp.toSec();
    record.robot_id = robot.id;
    record.map_version = msg.map_version;
    record.resolution = msg.resolution;
    record.evaluation_ms = (ros::WallTime::now() - start).toSec() * 1e3;
    robot.metrics_pub.publish(toMessage(record, msg.header));
    robot.last_version = msg.map_version;
    diagnostics_->accepted(robot.id + " map");
    ++robot.evaluations;
    if (robot.evaluations == 1 || robot.evaluations % 100 == 0)
      NODELET_INFO("%s map version %llu evaluated in %.0f ms: volume coverage %.3f, ground coverage %.3f",
                   robot.id.c_str(), static_cast<unsigned long long>(record.map_version), record.evaluation_ms,
                   record.metrics.volume_coverage, record.metrics.ground_coverage);

    std::lock_guard<std::mutex> lock(records_mutex_);
    records_.add(record);
    if (records_.dropped() == 1)
      NODELET_WARN("more than %zu evaluations: ~write_csv writes only the newest %zu from now on "
                   "(~max_kept_evaluations)%s",
                   records_.capacity(), records_.capacity(),
                   csv_log_ ? "; ~csv_path has every one" : "; set ~csv_path to log every one");
    if (csv_log_) {
      try {
        csv_log_->append(record);
      } catch (const std::runtime_error& e) {
        if (log_throttle_.shouldLog("csv")) NODELET_ERROR("~csv_path: %s", e.what());
      }
    }
  }

  bool onWriteCsv(roam::WriteCsv::Request& req, roam::WriteCsv::Response& res) {
    std::vector<sim::MetricsRecord> records;
    uint64_t dropped = 0;
    {
      std::lock_guard<std::mutex> lock(records_mutex_);
      records = records_.records();
      dropped = records_.dropped();
    }
    if (req.path.empty()) {
      res.success = false;
      res.message = "path is empty";
      return true;
    }
    try {
      sim::writeMetricsCsv(req.path, records, palette_);
    } catch (const std::runtime_error& e) {
      res.success = false;
      res.message = e.what();
      NODELET_ERROR("write_csv: %s", e.what());
      return true;
    }
    res.success = true;
    res.message = "wrote " + std::to_string(records.size()) + " evaluations to '" + req.path + "'" +
                  (dropped ? " (the newest; " + std::to_string(dropped) + " older ones are not kept)" : "");
    return true;
  }

  // parameters
  ClassPalette palette_;
  double period_ = 5.0;  ///< [s]
  double trim_heap_period_ = 5.0;  ///< [s] ~trim_heap_period (HeapTrimmer; 0: glibc's defaults)
  std::string map_topic_ = "semantic_octomap";  ///< each robot's map, relative to <id>/
  sim::MetricsOptions options_;
  std::unique_ptr<const sim::VoxelWorld> world_;

  // state
  std::vector<Robot> robots_;  ///< from ~robots; never resized after onInit
  std::mutex maps_mutex_;
  std::atomic<bool> evaluating_{false};
  std::unique_ptr<sim::ReusedMapTree> map_tree_;  ///< used only while evaluating_ is held
  std::mutex records_mutex_;  ///< records_ and csv_log_
  /// ~max_kept_evaluations (~600 B each): 10000 are 4.6 h of three robots every 5 s.
  sim::RecentMetricsRecords records_{10000};
  std::unique_ptr<sim::MetricsCsvLog> csv_log_;
  ReasonThrottle log_throttle_;  ///< used only while evaluating_ is held
  std::unique_ptr<InputDiagnostics> diagnostics_;

  // ROS
  ros::ServiceServer write_csv_;
  ros::WallTimer timer_;
  std::unique_ptr<HeapTrimmer> heap_trimmer_;
};

}  // namespace roam

PLUGINLIB_EXPORT_CLASS(roam::GroundTruthMetricsNodelet, nodelet::Nodelet)
