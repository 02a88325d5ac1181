#include "roam_peer_sync/team.h"

#include "roam_peer_sync/master_address.h"

#include <cctype>
#include <set>
#include <stdexcept>

namespace roam {
namespace peer_sync {
namespace {

// An id is a namespace (/<id>/roam/...): one ROS name segment.
bool isPlainName(const std::string& id) {
  if (id.empty() || !std::isalpha(static_cast<unsigned char>(id[0]))) return false;
  for (char c : id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

}  // namespace

std::vector<TeamMember> peersOf(const std::vector<TeamMember>& team, const std::string& self_id) {
  std::set<std::string> ids, uris;
  bool self_found = false;
  std::vector<TeamMember> peers;
  for (const TeamMember& m : team) {
    if (!isPlainName(m.id)) throw std::invalid_argument("robot id '" + m.id + "' is not a plain ROS name");
    if (!ids.insert(m.id).second) throw std::invalid_argument("robot id '" + m.id + "' is listed twice");
    try {
      parseMasterUri(m.master_uri);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("robot '" + m.id + "': " + e.what());
    }
    // Two robots on one master would mirror a master onto itself.
    if (!uris.insert(m.master_uri).second)
      throw std::invalid_argument("robot '" + m.id + "': master URI " + m.master_uri + " is listed twice");
    if (m.id == self_id)
      self_found = true;
    else
      peers.push_back(m);
  }
  if (!self_found) throw std::invalid_argument("own robot id '" + self_id + "' is not in the team");
  return peers;
}

}  // namespace peer_sync
}  // namespace roam
