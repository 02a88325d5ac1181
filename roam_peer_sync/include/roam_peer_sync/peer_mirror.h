#ifndef ROAM_PEER_SYNC_PEER_MIRROR_H
#define ROAM_PEER_SYNC_PEER_MIRROR_H

#include "roam_peer_sync/master_client.h"
#include "roam_peer_sync/peer_link.h"
#include "roam_peer_sync/team.h"
#include "roam_peer_sync/topic_filter.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace roam {
namespace peer_sync {

/// What one poll of a peer did, for the log.
struct PeerPoll {
  PeerLink::Change change = PeerLink::Change::none;
  size_t registered = 0;
  size_t unregistered = 0;
  std::string unreachable;            ///< why the peer master gave no usable answer; "" when it did
  std::vector<std::string> failures;  ///< local master calls that failed (retried on the next poll)
};

/// The state of one peer as the status topic shows it.
struct PeerStatus {
  std::string id;
  std::string master_uri;
  bool up = false;
  size_t topics = 0;         ///< distinct topics mirrored
  size_t registrations = 0;  ///< publisher registrations held on the local master
  std::optional<Clock::time_point> last_contact;
  std::string last_error;    ///< the peer's last failure while it is not answering
};

/// Mirrors one peer master's publishers onto the local master. Each poll reads the
/// peer's graph (getSystemState, getTopicTypes, lookupNode of every publisher of a
/// mirrored topic), derives the registrations the local master must hold and applies
/// the difference; while the link is down the local master holds none. Registrations
/// are made under `caller_prefix` + the peer node's name, never the name itself: a
/// local node of the same name would otherwise be told by the master to shut down.
class PeerMirror {
 public:
  PeerMirror(TeamMember peer, std::string caller_prefix, TopicFilter filter, double link_timeout_s,
             std::unique_ptr<MasterClient> peer_master, std::unique_ptr<MasterClient> local_master);

  PeerPoll poll(Clock::time_point now);
  /// Removes every registration from the local master (on shutdown).
  PeerPoll clear();
  PeerStatus status() const;

 private:
  RegistrationSet wantedRegistrations();
  void apply(const RegistrationDiff& diff, PeerPoll& poll);

  TeamMember peer_;
  std::string caller_prefix_;
  TopicFilter filter_;
  PeerLink link_;
  std::unique_ptr<MasterClient> peer_master_;
  std::unique_ptr<MasterClient> local_master_;
  RegistrationSet mirrored_;
  std::string last_error_;
};

}  // namespace peer_sync
}  // namespace roam

#endif
