#ifndef SEMANTIC_OCTOMAP_ROS_SEMANTIC_MAP_SOURCE_H
#define SEMANTIC_OCTOMAP_ROS_SEMANTIC_MAP_SOURCE_H

#include <ros/ros.h>
#include <roam/SemanticOctomap.h>

#include <memory>
#include <mutex>
#include <string>

#include "semantic_octomap/ros/input_diagnostics.h"
#include "semantic_octomap/ros/reason_throttle.h"
#include "semantic_octomap/shared_semantic_map.h"

namespace roam {

/// How a consumer (planner, follower, consensus) reaches its robot's semantic map.
///
/// In the mapping nodelet's own process (one nodelet manager) it reads the mapper's
/// SharedSemanticMap directly: no copy, no serialisation, always current. Elsewhere it
/// subscribes the map topic and keeps a decoded copy, replaced by every valid message;
/// corrupt or mismatching messages are logged and dropped and the last good copy stays.
/// Should the mapper appear in the process later (nodelets load in any order), the
/// source switches to it and unsubscribes.
class SemanticMapSource {
 public:
  /// `topic` is resolved in `nh` (e.g. "semantic_octomap" -> "/robot1/semantic_octomap");
  /// `options` (from mapOptionsFromRos of the mapper's parameters) builds the copy.
  /// Dropped map messages are counted in `diagnostics` (input "map") when given; it
  /// must outlive the source.
  SemanticMapSource(ros::NodeHandle nh, const std::string& topic, const SemanticOcTreeOptions& options,
                    InputDiagnostics* diagnostics = nullptr);

  /// The map, or nullptr while none has arrived.
  std::shared_ptr<const SharedSemanticMap> map();
  /// Whether map() is the mapper's own tree (same process).
  bool shared();
  const std::string& topic() const { return topic_; }

 private:
  void lookUpShared();
  void onMap(const roam::SemanticOctomapConstPtr& msg);

  ros::NodeHandle nh_;
  std::string topic_;
  SemanticOcTreeOptions options_;
  std::mutex mutex_;
  std::shared_ptr<SharedSemanticMap> map_;
  bool shared_ = false;
  ros::Subscriber subscriber_;
  ReasonThrottle log_throttle_{5.0};
  InputDiagnostics* diagnostics_;
};

}  // namespace roam

#endif
