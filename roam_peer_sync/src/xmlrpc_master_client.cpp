#include "roam_peer_sync/xmlrpc_master_client.h"

namespace roam {
namespace peer_sync {

using XmlRpc::XmlRpcValue;

namespace {

// Every Master API argument peer sync sends is a string.
XmlRpcValue params(std::initializer_list<std::string> args) {
  XmlRpcValue p;
  p.setSize(0);
  for (const std::string& a : args) p[p.size()] = a;
  return p;
}

}  // namespace

XmlRpcMasterClient::XmlRpcMasterClient(const MasterAddress& address, std::string caller_id, double timeout_s)
    : caller_id_(std::move(caller_id)), call_(address, timeout_s) {}

XmlRpcValue XmlRpcMasterClient::value(const std::string& method, const XmlRpcValue& params) {
  return answerValue(call_(method, params), method);
}

TopicPublishers XmlRpcMasterClient::publishers() {
  return parsePublishers(value("getSystemState", params({caller_id_})));
}

TopicTypes XmlRpcMasterClient::topicTypes() { return parseTopicTypes(value("getTopicTypes", params({caller_id_}))); }

std::string XmlRpcMasterClient::lookupNode(const std::string& node) {
  return parseString(value("lookupNode", params({caller_id_, node})), "lookupNode " + node);
}

void XmlRpcMasterClient::registerPublisher(const Registration& r) {
  value("registerPublisher", params({r.caller_id, r.topic, r.type, r.caller_api}));
}

void XmlRpcMasterClient::unregisterPublisher(const Registration& r) {
  value("unregisterPublisher", params({r.caller_id, r.topic, r.caller_api}));
}

}  // namespace peer_sync
}  // namespace roam
