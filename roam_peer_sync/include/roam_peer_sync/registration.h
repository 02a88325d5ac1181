#ifndef ROAM_PEER_SYNC_REGISTRATION_H
#define ROAM_PEER_SYNC_REGISTRATION_H

#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace roam {
namespace peer_sync {

/// One publisher registration the local master holds for a peer: a local subscriber of
/// `topic` is told `caller_api` (the peer node's own XML-RPC URI) and connects TCPROS
/// straight to that node.
struct Registration {
  std::string topic;
  std::string type;
  std::string caller_id;
  std::string caller_api;

  bool operator<(const Registration& o) const {
    return std::tie(topic, type, caller_id, caller_api) < std::tie(o.topic, o.type, o.caller_id, o.caller_api);
  }
  bool operator==(const Registration& o) const {
    return std::tie(topic, type, caller_id, caller_api) == std::tie(o.topic, o.type, o.caller_id, o.caller_api);
  }
};

using RegistrationSet = std::set<Registration>;

/// What turns the registrations a master holds into the wanted ones. Removals go
/// first: a peer node that restarted keeps its name and gets a new URI, and the master
/// answers a registration of a known name with another URI by telling the old URI to
/// shut down; with the old registrations gone, the name is free again.
struct RegistrationDiff {
  std::vector<Registration> removed;
  std::vector<Registration> added;
};

RegistrationDiff diffRegistrations(const RegistrationSet& current, const RegistrationSet& wanted);

}  // namespace peer_sync
}  // namespace roam

#endif
