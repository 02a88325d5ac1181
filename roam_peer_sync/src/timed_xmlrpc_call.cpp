#include "roam_peer_sync/timed_xmlrpc_call.h"

#include "roam_peer_sync/master_answers.h"

#include <algorithm>
#include <chrono>

namespace roam {
namespace peer_sync {

TimedXmlRpcCall::TimedXmlRpcCall(const MasterAddress& address, double timeout_s)
    : address_(address), timeout_s_(timeout_s), client_(address.host.c_str(), address.port) {}

XmlRpc::XmlRpcValue TimedXmlRpcCall::operator()(const std::string& method, const XmlRpc::XmlRpcValue& params) {
  const std::string where = method + " at " + address_.host + ":" + std::to_string(address_.port);
  if (!client_.executeNonBlock(method.c_str(), params)) {
    client_.close();
    throw MasterApiError(where + ": cannot connect");
  }
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                        std::chrono::duration<double>(timeout_s_));
  XmlRpc::XmlRpcValue answer;
  while (!client_.executeCheckDone(answer)) {
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0.0) {
      // Drop the half-done exchange, or the next call would read this one's answer.
      client_.close();
      throw MasterApiError(where + ": no answer within " + std::to_string(timeout_s_) + " s");
    }
    // work() returns once the answer is complete or the connection fails, else after
    // its timeout plus one more wait of that length: short slices keep to the deadline.
    client_._disp.work(std::min(left, 0.02));
  }
  if (!answer.valid()) {
    client_.close();
    throw MasterApiError(where + ": connection refused or lost, or an unreadable answer");
  }
  if (client_.isFault()) throw MasterApiError(where + ": XML-RPC fault " + answer.toXml());
  return answer;
}

}  // namespace peer_sync
}  // namespace roam
