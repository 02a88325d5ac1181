#ifndef ROAM_PEER_SYNC_TIMED_XMLRPC_CALL_H
#define ROAM_PEER_SYNC_TIMED_XMLRPC_CALL_H

#include "roam_peer_sync/master_address.h"

#include <xmlrpcpp/XmlRpcClient.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <string>

namespace roam {
namespace peer_sync {

/// An XML-RPC client that gives up after a timeout. XmlRpcClient::execute() waits
/// forever for a peer that accepted the connection and never answers (a hung or
/// half-dead master over a lossy Wi-Fi link), which would stop the whole sync; this
/// drives the client's non-blocking calls against a deadline instead.
/// Not thread-safe: one per thread, as XmlRpcClient itself.
class TimedXmlRpcCall {
 public:
  TimedXmlRpcCall(const MasterAddress& address, double timeout_s);

  /// The answer of `method(params)`; throws MasterApiError on no connection, timeout,
  /// an unparsable answer or an XML-RPC fault.
  XmlRpc::XmlRpcValue operator()(const std::string& method, const XmlRpc::XmlRpcValue& params);

  const MasterAddress& address() const { return address_; }

 private:
  MasterAddress address_;
  double timeout_s_;
  XmlRpc::XmlRpcClient client_;
};

}  // namespace peer_sync
}  // namespace roam

#endif
