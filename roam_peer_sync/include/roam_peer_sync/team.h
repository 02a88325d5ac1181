#ifndef ROAM_PEER_SYNC_TEAM_H
#define ROAM_PEER_SYNC_TEAM_H

#include <string>
#include <vector>

namespace roam {
namespace peer_sync {

/// One robot of the team file (config/team_*.yaml): its id, which is also its
/// namespace, and the URI of its own ROS master.
struct TeamMember {
  std::string id;
  std::string master_uri;
};

/// The robots other than `self_id`, in team order. Throws std::invalid_argument when
/// the team is unusable: `self_id` not in it, an id that is not a plain ROS name, an
/// id or master URI given twice, or a malformed master URI.
std::vector<TeamMember> peersOf(const std::vector<TeamMember>& team, const std::string& self_id);

}  // namespace peer_sync
}  // namespace roam

#endif
