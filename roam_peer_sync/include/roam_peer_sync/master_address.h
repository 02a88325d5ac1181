#ifndef ROAM_PEER_SYNC_MASTER_ADDRESS_H
#define ROAM_PEER_SYNC_MASTER_ADDRESS_H

#include <string>

namespace roam {
namespace peer_sync {

/// Where a ROS master's XML-RPC server listens.
struct MasterAddress {
  std::string host;
  int port = 0;
};

/// Parses "http://host:port[/]" (the form of ROS_MASTER_URI); throws
/// std::invalid_argument naming what is wrong, so a typo in a team file is a clear
/// error at start-up instead of a peer that silently never answers.
MasterAddress parseMasterUri(const std::string& uri);

}  // namespace peer_sync
}  // namespace roam

#endif
