#ifndef ROAM_PEER_SYNC_XMLRPC_MASTER_CLIENT_H
#define ROAM_PEER_SYNC_XMLRPC_MASTER_CLIENT_H

#include "roam_peer_sync/master_client.h"
#include "roam_peer_sync/timed_xmlrpc_call.h"

namespace roam {
namespace peer_sync {

/// MasterClient over XML-RPC with a timeout per call; `caller_id` is the name the
/// queries are made under (registrations carry their own).
class XmlRpcMasterClient : public MasterClient {
 public:
  XmlRpcMasterClient(const MasterAddress& address, std::string caller_id, double timeout_s);

  TopicPublishers publishers() override;
  TopicTypes topicTypes() override;
  std::string lookupNode(const std::string& node) override;
  void registerPublisher(const Registration& r) override;
  void unregisterPublisher(const Registration& r) override;

 private:
  XmlRpc::XmlRpcValue value(const std::string& method, const XmlRpc::XmlRpcValue& params);

  std::string caller_id_;
  TimedXmlRpcCall call_;
};

}  // namespace peer_sync
}  // namespace roam

#endif
