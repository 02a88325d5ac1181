#ifndef ROAM_PEER_SYNC_MASTER_ANSWERS_H
#define ROAM_PEER_SYNC_MASTER_ANSWERS_H

// Reading the answers of the ROS Master API (getSystemState, getTopicTypes,
// lookupNode, ...) without trusting them: a peer may be another ROS version, a
// half-started master or something else listening on that port.

#include <xmlrpcpp/XmlRpcValue.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace roam {
namespace peer_sync {

/// A master call that failed: no answer in time, a fault, an error code or an answer
/// of the wrong shape. what() names the method and the reason.
class MasterApiError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Topic name -> names of the nodes that publish it.
using TopicPublishers = std::map<std::string, std::vector<std::string>>;
/// Topic name -> message type ("std_msgs/String").
using TopicTypes = std::map<std::string, std::string>;

/// The value of an answer (code, statusMessage, value); throws MasterApiError unless
/// it has that shape and code is 1 (success).
const XmlRpc::XmlRpcValue& answerValue(const XmlRpc::XmlRpcValue& answer, const std::string& method);

/// The publishers part of getSystemState's value [publishers, subscribers, services].
TopicPublishers parsePublishers(const XmlRpc::XmlRpcValue& system_state);
/// getTopicTypes' value [[topic, type], ...].
TopicTypes parseTopicTypes(const XmlRpc::XmlRpcValue& topic_types);
/// A value that must be a string (lookupNode's URI), `what` naming it in the error.
std::string parseString(const XmlRpc::XmlRpcValue& value, const std::string& what);

}  // namespace peer_sync
}  // namespace roam

#endif
