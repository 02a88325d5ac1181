#ifndef ROAM_PEER_SYNC_MASTER_CLIENT_H
#define ROAM_PEER_SYNC_MASTER_CLIENT_H

#include "roam_peer_sync/master_answers.h"
#include "roam_peer_sync/registration.h"

#include <string>

namespace roam {
namespace peer_sync {

/// The part of the ROS Master API peer sync uses. Every call throws MasterApiError
/// when the master does not answer in time or answers with an error.
class MasterClient {
 public:
  virtual ~MasterClient() = default;
  /// getSystemState: the publishers of every topic.
  virtual TopicPublishers publishers() = 0;
  /// getTopicTypes.
  virtual TopicTypes topicTypes() = 0;
  /// lookupNode: a node's XML-RPC URI.
  virtual std::string lookupNode(const std::string& node) = 0;
  /// registerPublisher(r.caller_id, r.topic, r.type, r.caller_api).
  virtual void registerPublisher(const Registration& r) = 0;
  /// unregisterPublisher(r.caller_id, r.topic, r.caller_api).
  virtual void unregisterPublisher(const Registration& r) = 0;
};

}  // namespace peer_sync
}  // namespace roam

#endif
