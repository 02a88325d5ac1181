#include "semantic_octomap/ros/semantic_map_source.h"

#include <cmath>
#include <exception>

#include "semantic_octomap/map_codec.h"
#include "semantic_octomap/ros/map_message.h"

namespace roam {

SemanticMapSource::SemanticMapSource(ros::NodeHandle nh, const std::string& topic, const SemanticOcTreeOptions& options,
                                     InputDiagnostics* diagnostics)
    : nh_(nh), topic_(nh.resolveName(topic)), options_(options), diagnostics_(diagnostics) {
  options_.validate();
  lookUpShared();
  std::lock_guard<std::mutex> lock(mutex_);
  if (!shared_) subscriber_ = nh_.subscribe(topic_, 1, &SemanticMapSource::onMap, this);
}

void SemanticMapSource::lookUpShared() {
  std::shared_ptr<SharedSemanticMap> found = SharedMapDirectory::instance().find(topic_);
  if (!found) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (shared_) return;
  map_ = std::move(found);
  shared_ = true;
  subscriber_.shutdown();
  ROS_INFO("map '%s': reading the mapping nodelet's tree in this process (no copies)", topic_.c_str());
}

std::shared_ptr<const SharedSemanticMap> SemanticMapSource::map() {
  if (!shared()) lookUpShared();
  std::lock_guard<std::mutex> lock(mutex_);
  return map_;
}

bool SemanticMapSource::shared() {
  std::lock_guard<std::mutex> lock(mutex_);
  return shared_;
}

void SemanticMapSource::onMap(const roam::SemanticOctomapConstPtr& msg) {
  try {
    checkMapMessage(*msg, options_);
    const MapCodec::Decoded decoded = MapCodec::decode(msg->data);
    std::lock_guard<std::mutex> lock(mutex_);
    if (shared_) return;
    if (decoded.delta && !map_) throw std::runtime_error("a delta before any full map");
    if (!map_) map_ = std::make_shared<SharedSemanticMap>(std::make_unique<SemanticOcTree>(options_));
    // apply() checks everything before it changes the tree: a bad message leaves the
    // last good copy as it was.
    map_->write([&](SemanticOcTree& tree) { MapCodec::apply(decoded, tree); });
    if (diagnostics_) diagnostics_->accepted("map");
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (diagnostics_) diagnostics_->dropped("map", e.what());
    if (log_throttle_.shouldLog(e.what()))
      ROS_ERROR("map '%s' from '%s' dropped, the last good map stays: %s", topic_.c_str(), msg->robot_id.c_str(),
                e.what());
  }
}

}  // namespace roam
