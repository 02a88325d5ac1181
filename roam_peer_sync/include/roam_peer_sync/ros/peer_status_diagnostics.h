#ifndef ROAM_PEER_SYNC_ROS_PEER_STATUS_DIAGNOSTICS_H
#define ROAM_PEER_SYNC_ROS_PEER_STATUS_DIAGNOSTICS_H

#include "roam_peer_sync/peer_mirror.h"

#include <diagnostic_msgs/DiagnosticArray.h>

#include <vector>

namespace roam {
namespace peer_sync {

/// One DiagnosticStatus per peer, named "peer_sync: <id>", hardware_id its master URI:
/// OK while the link is up, ERROR while it is down; values `link` (up/down),
/// `topics`, `registrations`, `last_contact_age` [s] ("never" before the first answer)
/// and, while the peer is not answering, `last_error`.
diagnostic_msgs::DiagnosticArray peerDiagnostics(const std::vector<PeerStatus>& peers, Clock::time_point now,
                                                 const ros::Time& stamp);

}  // namespace peer_sync
}  // namespace roam

#endif
