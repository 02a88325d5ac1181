// roam/SemanticMapping: labelled clouds + tf -> semantic octree; publishes the map,
// rviz markers, a 2-D traversability grid and statistics; serves reset / save /
// load / clear_bbx / get_map. A thin adapter: the mapping is roam_semantic_octomap's.
// The tree is offered in the process's SharedMapDirectory under the resolved name of
// the map topic, so the planner nodelets of the same manager read it without copies.
#include <nav_msgs/OccupancyGrid.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <roam/BoundingBoxQuery.h>
#include <roam/GetSemanticOctomap.h>
#include <roam/LoadMap.h>
#include <roam/MapStats.h>
#include <roam/SaveMap.h>
#include <roam/SemanticOctomap.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Empty.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <cstdio>
#include <deque>
#include <fstream>
#include <memory>
#include <mutex>

#include "semantic_octomap/keyframe_gate.h"
#include "semantic_octomap/map_codec.h"
#include "semantic_octomap/map_file.h"
#include "semantic_octomap/ros/heap_trimmer.h"
#include "semantic_octomap/ros/map_message.h"
#include "semantic_octomap/ros/save_map_answer.h"
#include "semantic_octomap/map_statistics.h"
#include "semantic_octomap/occupied_cells.h"
#include "semantic_octomap/shared_semantic_map.h"
#include "semantic_octomap/ros/cloud_conversion.h"
#include "semantic_octomap/ros/input_diagnostics.h"
#include "semantic_octomap/ros/mapping_params.h"

namespace roam {

class SemanticMappingNodelet : public nodelet::Nodelet {
 public:
  ~SemanticMappingNodelet() override {
    if (!map_) return;
    if (params_.save_on_shutdown) saveToMapFile("on shutdown");
    SharedMapDirectory::instance().withdraw(map_name_, map_.get());
  }

 private:
  /// A cloud waiting for its transform (what tf2_ros::MessageFilter does, plus a
  /// timeout: a cloud whose transform has not come within ~tf_timeout is dropped
  /// with an error instead of waiting for the queue to overflow).
  struct PendingCloud {
    sensor_msgs::PointCloud2ConstPtr msg;
    LabelledCloud cloud;
    ros::WallTime arrival;
  };

  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try {
      params_ = MappingParams::fromRos(pnh);
    } catch (const std::invalid_argument& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
    map_ = std::make_shared<SharedSemanticMap>(std::make_unique<SemanticOcTree>(params_.map));
    integrator_ = std::make_unique<LabelledCloudIntegrator>(params_.insertion);
    keyframes_ = KeyframeGate(params_.keyframes);
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh);
    diagnostics_ = std::make_unique<InputDiagnostics>(nh, "roam/SemanticMapping", params_.robot_id);

    // The map views are built only while someone listens; a new listener gets the
    // current map at the next publication even if the map has not changed.
    const ros::SubscriberStatusCallback on_connect = [this](const ros::SingleSubscriberPublisher&) {
      std::lock_guard<std::mutex> lock(mutex_);
      republish_ = true;
    };
    map_pub_ = nh.advertise<roam::SemanticOctomap>("semantic_octomap", 1, on_connect, {}, {}, true);
    map_name_ = map_pub_.getTopic();
    SharedMapDirectory::instance().offer(map_name_, map_);
    markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("occupied_cells_vis_array", 1, on_connect, {}, {}, true);
    grid_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("projected_map", 1, on_connect, {}, {}, true);
    stats_pub_ = nh.advertise<roam::MapStats>("map_stats", 1, true);
    cloud_sub_ = nh.subscribe("semantic_cloud", params_.queue_size, &SemanticMappingNodelet::onCloud, this);
    services_ = {pnh.advertiseService("reset", &SemanticMappingNodelet::onReset, this),
                 pnh.advertiseService("save_map", &SemanticMappingNodelet::onSave, this),
                 pnh.advertiseService("load_map", &SemanticMappingNodelet::onLoad, this),
                 pnh.advertiseService("clear_bbx", &SemanticMappingNodelet::onClearBox, this),
                 pnh.advertiseService("get_map", &SemanticMappingNodelet::onGetMap, this)};
    tf_timer_ = nh.createWallTimer(ros::WallDuration(0.02), [this](const ros::WallTimerEvent&) {
      std::lock_guard<std::mutex> lock(mutex_);
      processPending();
    });
    publish_timer_ = nh.createWallTimer(ros::WallDuration(1.0 / params_.publish_rate),
                                        [this](const ros::WallTimerEvent&) { publishIfChanged(); });
    if (params_.load_on_start) loadMapFileOnStart();
    if (params_.autosave_period > 0.0)
      autosave_timer_ = nh.createWallTimer(ros::WallDuration(params_.autosave_period), [this](const ros::WallTimerEvent&) {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          if (stats_.map_version == saved_version_) return;
        }
        saveToMapFile("autosave");
      });
    if (params_.trim_heap_period > 0.0) heap_trimmer_ = std::make_unique<HeapTrimmer>(nh, params_.trim_heap_period);
    NODELET_INFO("semantic mapping of '%s' in frame '%s': %.2f m voxels, %d classes, K_s = %d, %s insertion",
                 params_.robot_id.c_str(), params_.world_frame.c_str(), params_.map.resolution,
                 params_.map.palette.size(), params_.map.num_stored_classes,
                 params_.insertion.mode == InsertionMode::kFast ? "fast" : "exact");
    if (params_.keyframes.enabled())
      NODELET_INFO("integrating keyframes only: clouds from %.2f m or %.2f rad from the last one integrated",
                   params_.keyframes.min_translation, params_.keyframes.min_rotation);
  }

  /// ~load_on_start: resume from ~map_file. A missing file is a first start; an
  /// unreadable one is reported and left alone for a person to look at.
  void loadMapFileOnStart() {
    if (!std::ifstream(params_.map_file).good()) {
      NODELET_INFO("no map in '%s' yet: starting with an empty map", params_.map_file.c_str());
      return;
    }
    try {
      NODELET_INFO("resumed %zu leaves from '%s'", load(params_.map_file), params_.map_file.c_str());
    } catch (const std::runtime_error& e) {
      NODELET_ERROR("cannot resume from '%s', starting with an empty map and leaving the file as it is: %s",
                    params_.map_file.c_str(), e.what());
    }
  }

  /// Saves to ~map_file, logging the outcome (`why`: autosave, on shutdown).
  void saveToMapFile(const char* why) {
    try {
      const size_t leaves = save(params_.map_file);
      NODELET_INFO("%s: saved %zu leaves to '%s'", why, leaves, params_.map_file.c_str());
    } catch (const std::runtime_error& e) {
      NODELET_ERROR("%s to '%s' failed, the map stays in memory: %s", why, params_.map_file.c_str(), e.what());
    }
  }

  void onCloud(const sensor_msgs::PointCloud2ConstPtr& msg) {
    PendingCloud pending{msg, {}, ros::WallTime::now()};
    try {
      pending.cloud = fromPointCloud2(*msg);
    } catch (const std::invalid_argument& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      drop(e.what(), "cloud dropped: %s (frame '%s')", e.what(), msg->header.frame_id.c_str());
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (pending.cloud.size() == 0) {
      // Not an error (a camera facing open space sends these), but counted: a sensor
      // that sends only empty clouds maps nothing.
      if (diagnostics_->dropped("semantic_cloud", "empty"))
        NODELET_WARN("empty cloud in '%s' ignored: nothing to map", msg->header.frame_id.c_str());
      return;
    }
    if (!last_stamp_.isZero() && msg->header.stamp < last_stamp_) {
      if (ros::Time::now() >= last_stamp_) {
        drop("stamp older than the last cloud", "cloud dropped: stamped t = %.3f, before the last cloud at t = %.3f",
             msg->header.stamp.toSec(), last_stamp_.toSec());
        return;
      }
      // The clock itself went back (a bag played in a loop, a simulator restarted):
      // a new recording starts, which is not a late message.
      NODELET_WARN("the clock jumped back from t = %.3f to %.3f: taking clouds from the new time on",
                   last_stamp_.toSec(), ros::Time::now().toSec());
      last_stamp_ = ros::Time();
    }
    if (pending_.size() >= static_cast<size_t>(params_.queue_size)) {
      drop("queue full", "cloud dropped: %zu clouds already wait for transforms into '%s'", pending_.size(),
           params_.world_frame.c_str());
      pending_.pop_front();
    }
    pending_.push_back(std::move(pending));
    processPending();
  }

  /// Inserts the waiting clouds, in order, as their transforms become available.
  void processPending() {
    while (!pending_.empty()) {
      PendingCloud& front = pending_.front();
      const std_msgs::Header& header = front.msg->header;
      std::string error;
      if (tf_buffer_.canTransform(params_.world_frame, header.frame_id, header.stamp, &error)) {
        try {
          insert(front);
        } catch (const tf2::TransformException& e) {
          drop("transform failed", "cloud dropped: transform from '%s' to '%s' failed: %s",
               header.frame_id.c_str(), params_.world_frame.c_str(), e.what());
        }
      } else if ((ros::WallTime::now() - front.arrival).toSec() >= params_.tf_timeout) {
        // A frame tf has never heard of is a wrong frame_id; a known frame without a
        // transform at the stamp is stale (or future) tf.
        drop(tf_buffer_._frameExists(header.frame_id) ? "no transform at its stamp" : "unknown frame",
             "cloud dropped: no transform from '%s' to '%s' at t = %.3f within %.2f s: %s", header.frame_id.c_str(),
             params_.world_frame.c_str(), header.stamp.toSec(), params_.tf_timeout, error.c_str());
      } else {
        return;  // keep the order: later clouds wait behind this one
      }
      pending_.pop_front();
    }
  }

  void insert(PendingCloud& pending) {
    const std_msgs::Header& header = pending.msg->header;
    const Eigen::Isometry3d sensor_to_world =
        tf2::transformToEigen(tf_buffer_.lookupTransform(params_.world_frame, header.frame_id, header.stamp));
    if (!keyframes_.accept(sensor_to_world)) {
      ++stats_.clouds_not_keyframes;
      last_stamp_ = std::max(last_stamp_, header.stamp);
      diagnostics_->accepted("semantic_cloud");
      return;
    }
    for (octomap::point3d& p : pending.cloud.points) {
      const Eigen::Vector3d w = sensor_to_world * Eigen::Vector3d(p.x(), p.y(), p.z());
      p = octomap::point3d(static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z()));
    }
    const Eigen::Vector3d origin = sensor_to_world.translation();
    const ros::WallTime start = ros::WallTime::now();
    const InsertionReport report = map_->write([&](SemanticOcTree& tree) {
      return integrator_->integrate(tree, pending.cloud,
                                    octomap::point3d(static_cast<float>(origin.x()), static_cast<float>(origin.y()),
                                                     static_cast<float>(origin.z())));
    });
    const double insert_ms = (ros::WallTime::now() - start).toSec() * 1e3;
    countSkippedPoints(report);
    if (!report.sensor_origin_valid) {
      keyframes_.reset();
      drop("sensor origin outside the map", "cloud dropped: sensor origin (%.1f, %.1f, %.1f) is outside the map", origin.x(), origin.y(), origin.z());
      return;
    }
    // Clipped points cast free rays up to max_range: they change the map too.
    if (report.inserted + report.free_rays + report.clipped == 0) {
      keyframes_.reset();
      drop("no usable point", "cloud dropped: none of its %zu points in '%s' is usable (%zu non-finite, %zu out of "
           "bounds, %zu with a class not in ~classes)", report.points, header.frame_id.c_str(), report.skipped_nonfinite,
           report.skipped_out_of_bounds, report.skipped_unknown_class);
      return;
    }
    if (report.skipped() > 0)
      NODELET_WARN_THROTTLE(5.0, "cloud in '%s': skipped %zu non-finite, %zu out-of-bounds points and %zu with a class "
                                 "not in ~classes (of %zu)",
                            header.frame_id.c_str(), report.skipped_nonfinite, report.skipped_out_of_bounds,
                            report.skipped_unknown_class, report.points);
    ++stats_.clouds_inserted;
    last_stamp_ = std::max(last_stamp_, header.stamp);
    diagnostics_->accepted("semantic_cloud");
    stats_.points_skipped += report.skipped();
    stats_.last_insert_ms = insert_ms;
    total_insert_ms_ += insert_ms;
    total_latency_ms_ += (ros::Time::now() - header.stamp).toSec() * 1e3;
    stats_.header.stamp = header.stamp;
    mapChanged();
  }

  /// Counts a dropped cloud and logs why, at most once a second for each reason, so
  /// one flood of bad clouds cannot hide another problem. The caller holds mutex_.
  template <class... Args>
  void drop(const std::string& reason, const char* format, Args... args) {
    ++stats_.clouds_dropped;
    if (diagnostics_->dropped("semantic_cloud", reason)) NODELET_ERROR(format, args...);
  }

  /// The points of a cloud that the integrator left out, by why (the rest is mapped).
  void countSkippedPoints(const InsertionReport& report) {
    const std::pair<const char*, size_t> skipped[] = {{"non-finite", report.skipped_nonfinite},
                                                      {"out of the map's bounds", report.skipped_out_of_bounds},
                                                      {"class not in ~classes", report.skipped_unknown_class}};
    for (const auto& [reason, n] : skipped)
      if (n > 0) diagnostics_->dropped("semantic_cloud points", reason, n);
  }

  void mapChanged() { ++stats_.map_version; }

  // --- Publishing ------------------------------------------------------------------

  void publishIfChanged() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stats_.map_version == published_version_ && published_once_ && !republish_) return;
    published_version_ = stats_.map_version;
    published_once_ = true;
    republish_ = false;
    const ros::Time now = ros::Time::now();
    map_->read([&](const SemanticOcTree& tree) {
      if (map_pub_.getNumSubscribers() > 0) map_pub_.publish(mapMessage(tree, now));
      if (markers_pub_.getNumSubscribers() > 0) markers_pub_.publish(markers(tree, now));
      if (grid_pub_.getNumSubscribers() > 0) grid_pub_.publish(grid(tree, now));
      stats_pub_.publish(statistics(tree, now));
    });
  }

  roam::SemanticOctomap mapMessage(const SemanticOcTree& tree, const ros::Time& stamp) const {
    MapEncodeOptions options;
    options.compress = params_.compress_map;
    roam::SemanticOctomap msg =
        roam::mapMessage(MapCodec::encode(tree, options), tree.options(), params_.robot_id, stats_.map_version);
    msg.header.stamp = stamp;
    msg.header.frame_id = params_.world_frame;
    return msg;
  }

  visualization_msgs::MarkerArray markers(const SemanticOcTree& tree, const ros::Time& stamp) const {
    const auto cells = occupiedCellsByDepth(tree);
    double min_z = 0.0, max_z = 1.0, x, y;
    if (tree.size() > 0) {
      tree.getMetricMin(x, y, min_z);
      tree.getMetricMax(x, y, max_z);
    }
    visualization_msgs::MarkerArray array;
    for (size_t depth = 0; depth < cells.size(); ++depth) {
      visualization_msgs::Marker m;
      m.header.frame_id = params_.world_frame;
      m.header.stamp = stamp;
      m.ns = "occupied_cells";
      m.id = static_cast<int>(depth);
      m.type = visualization_msgs::Marker::CUBE_LIST;
      m.action = cells[depth].empty() ? visualization_msgs::Marker::DELETE : visualization_msgs::Marker::ADD;
      m.pose.orientation.w = 1.0;
      m.scale.x = m.scale.y = m.scale.z = tree.getNodeSize(static_cast<unsigned>(depth));
      m.color.a = 1.0f;
      for (const OccupiedCell& c : cells[depth]) {
        geometry_msgs::Point p;
        p.x = c.centre.x();
        p.y = c.centre.y();
        p.z = c.centre.z();
        m.points.push_back(p);
        const Rgb rgb = params_.colour_by_height ? heightColour(p.z, min_z, max_z) : tree.palette().colourOf(c.class_id);
        std_msgs::ColorRGBA colour;
        colour.r = rgb.r / 255.0f;
        colour.g = rgb.g / 255.0f;
        colour.b = rgb.b / 255.0f;
        colour.a = 1.0f;
        m.colors.push_back(colour);
      }
      array.markers.push_back(std::move(m));
    }
    return array;
  }

  nav_msgs::OccupancyGrid grid(const SemanticOcTree& tree, const ros::Time& stamp) const {
    const OccupancyGrid2D g = projectToGrid(tree, params_.projection);
    nav_msgs::OccupancyGrid msg;
    msg.header.stamp = stamp;
    msg.header.frame_id = params_.world_frame;
    msg.info.map_load_time = stamp;
    msg.info.resolution = static_cast<float>(g.resolution);
    msg.info.width = static_cast<uint32_t>(g.width);
    msg.info.height = static_cast<uint32_t>(g.height);
    msg.info.origin.position.x = g.origin_x;
    msg.info.origin.position.y = g.origin_y;
    msg.info.origin.orientation.w = 1.0;
    msg.data = g.cells;
    return msg;
  }

  roam::MapStats statistics(const SemanticOcTree& tree, const ros::Time& stamp) const {
    const MapStatistics s = computeStatistics(tree);
    roam::MapStats msg = stats_;
    if (msg.header.stamp.isZero()) msg.header.stamp = stamp;
    msg.header.frame_id = params_.world_frame;
    msg.robot_id = params_.robot_id;
    msg.leaves = static_cast<uint32_t>(s.leaves);
    msg.inner_nodes = static_cast<uint32_t>(s.inner_nodes);
    msg.memory_bytes = s.memory_bytes;
    msg.normalised_entropy = s.normalised_entropy;
    if (msg.clouds_inserted > 0) {
      msg.mean_insert_ms = total_insert_ms_ / msg.clouds_inserted;
      msg.mean_latency_ms = total_latency_ms_ / msg.clouds_inserted;
    }
    return msg;
  }

  // --- Services --------------------------------------------------------------------

  bool onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
    std::lock_guard<std::mutex> lock(mutex_);
    map_->write([](SemanticOcTree& tree) { tree.clear(); });
    keyframes_.reset();
    mapChanged();
    NODELET_INFO("map reset");
    return true;
  }

  bool onSave(roam::SaveMap::Request& req, roam::SaveMap::Response& res) {
    return answerSaveMap(getName(), "save_map", "", req.path, [this](const std::string& path) { return save(path); },
                         res);
  }

  /// Saves the map atomically (writeFileAtomically), mapping on while the file is
  /// written; returns its leaves. Throws std::runtime_error.
  size_t save(const std::string& path) {
    std::string bytes;
    size_t leaves = 0;
    uint64_t version = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      bytes = map_->read([&](const SemanticOcTree& tree) {
        leaves = tree.getNumLeafNodes();
        return mapFileBytes(tree);
      });
      version = stats_.map_version;
    }
    writeFileAtomically(path, bytes);
    std::lock_guard<std::mutex> lock(mutex_);
    if (path == params_.map_file) saved_version_ = version;
    return leaves;
  }

  bool onLoad(roam::LoadMap::Request& req, roam::LoadMap::Response& res) {
    try {
      const size_t leaves = load(req.path);
      res.success = true;
      res.message = "loaded " + std::to_string(leaves) + " leaves from '" + req.path + "'";
      NODELET_INFO("load_map: %s", res.message.c_str());
    } catch (const std::runtime_error& e) {
      res.success = false;
      res.message = std::string("map kept, load failed: ") + e.what();
      NODELET_ERROR("load_map '%s': %s", req.path.c_str(), res.message.c_str());
    }
    return true;
  }

  /// Replaces the map by a file's; returns its leaves. Throws std::runtime_error (the
  /// map is then unchanged).
  size_t load(const std::string& path) {
    const std::unique_ptr<SemanticOcTree> loaded = loadMatchingMapFile(path, params_.map);
    std::lock_guard<std::mutex> lock(mutex_);
    // The node's sensor model stays in force for what is inserted from now on.
    std::vector<uint8_t> bytes = MapCodec::encode(*loaded, MapEncodeOptions{false, 0, false});
    const size_t leaves = map_->write([&](SemanticOcTree& tree) {
      tree.clear();
      MapCodec::apply(MapCodec::decode(bytes), tree);
      return tree.getNumLeafNodes();
    });
    keyframes_.reset();
    mapChanged();
    if (path == params_.map_file) saved_version_ = stats_.map_version;
    return leaves;
  }

  bool onClearBox(roam::BoundingBoxQuery::Request& req, roam::BoundingBoxQuery::Response& res) {
    const octomap::point3d min(req.min.x, req.min.y, req.min.z), max(req.max.x, req.max.y, req.max.z);
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(min(a)) || !std::isfinite(max(a)) || !(min(a) < max(a))) {
        res.success = false;
        res.message = "min must be below max on every axis, and both finite";
        return true;
      }
    std::lock_guard<std::mutex> lock(mutex_);
    const size_t cleared = map_->write([&](SemanticOcTree& tree) { return tree.clearToFree(min, max); });
    mapChanged();
    res.success = true;
    res.message = "set " + std::to_string(cleared) + " nodes free";
    return true;
  }

  bool onGetMap(roam::GetSemanticOctomap::Request&, roam::GetSemanticOctomap::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    res.map = map_->read([this](const SemanticOcTree& tree) { return mapMessage(tree, ros::Time::now()); });
    return true;
  }

  MappingParams params_;
  std::mutex mutex_;  ///< the pending clouds and the statistics; taken before map_'s lock
  std::shared_ptr<SharedSemanticMap> map_;
  std::string map_name_;  ///< under which map_ is in the SharedMapDirectory
  std::unique_ptr<LabelledCloudIntegrator> integrator_;
  KeyframeGate keyframes_;  ///< guarded by mutex_
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::deque<PendingCloud> pending_;
  ros::Subscriber cloud_sub_;
  ros::Publisher map_pub_, markers_pub_, grid_pub_, stats_pub_;
  std::vector<ros::ServiceServer> services_;
  ros::WallTimer tf_timer_, publish_timer_, autosave_timer_;
  std::unique_ptr<HeapTrimmer> heap_trimmer_;
  roam::MapStats stats_;
  std::unique_ptr<InputDiagnostics> diagnostics_;
  ros::Time last_stamp_;  ///< of the newest cloud inserted: older ones are late, or the clock went back
  double total_insert_ms_ = 0.0, total_latency_ms_ = 0.0;
  uint64_t published_version_ = 0;
  uint64_t saved_version_ = 0;  ///< map_version when ~map_file last held the map
  bool published_once_ = false;
  bool republish_ = false;  ///< a listener connected since the last publication
};

}  // namespace roam

PLUGINLIB_EXPORT_CLASS(roam::SemanticMappingNodelet, nodelet::Nodelet)
