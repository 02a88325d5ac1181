#ifndef ROAM_PEER_SYNC_PEER_SYNC_OPTIONS_H
#define ROAM_PEER_SYNC_PEER_SYNC_OPTIONS_H

#include "roam_peer_sync/team.h"
#include "roam_peer_sync/topic_filter.h"

#include <string>
#include <vector>

namespace roam {
namespace peer_sync {

/// Everything the roam_peer_sync node is configured with (its private parameters).
struct PeerSyncOptions {
  std::string robot_id;                                 ///< ~robot_id: the own robot (required)
  std::vector<TeamMember> team;                         ///< ~team: every robot and its master (required)
  std::vector<std::string> topics = defaultTopicPatterns();  ///< ~topics: patterns of mirrored topics
  double poll_period = 0.5;   ///< [s] ~poll_period: between two reads of a peer master
  double link_timeout = 3.0;  ///< [s] ~link_timeout: silence after which a peer's topics are removed
  double call_timeout = 1.0;  ///< [s] ~call_timeout: one XML-RPC call to a master
  double status_period = 1.0; ///< [s] ~status_period: peer_sync/status
};

}  // namespace peer_sync
}  // namespace roam

#endif
