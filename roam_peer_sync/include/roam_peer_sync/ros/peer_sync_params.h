#ifndef ROAM_PEER_SYNC_ROS_PEER_SYNC_PARAMS_H
#define ROAM_PEER_SYNC_ROS_PEER_SYNC_PARAMS_H

#include "roam_peer_sync/peer_sync_options.h"

#include <ros/node_handle.h>

namespace roam {
namespace peer_sync {

/// The node's private parameters (defaults in PeerSyncOptions; ~robot_id defaults to
/// the node's namespace). Throws std::invalid_argument naming the bad parameter.
PeerSyncOptions peerSyncOptionsFromRos(const ros::NodeHandle& private_nh);

}  // namespace peer_sync
}  // namespace roam

#endif
