#ifndef ROAM_PEER_SYNC_TOPIC_FILTER_H
#define ROAM_PEER_SYNC_TOPIC_FILTER_H

#include <string>
#include <vector>

namespace roam {
namespace peer_sync {

/// The patterns mirrored when ~topics is not set: the consensus node's outputs.
std::vector<std::string> defaultTopicPatterns();

/// `*` matches any run of characters within one name segment (never '/').
bool globMatch(const std::string& pattern, const std::string& name);

/// Which of a peer master's topics the local master mirrors. A pattern may hold
/// `<peer>`, replaced by the id of the peer whose master is read.
class TopicFilter {
 public:
  /// `team_ids`: every robot of the team, the own robot among them.
  TopicFilter(std::vector<std::string> patterns, std::vector<std::string> team_ids);

  /// True when `topic`, read from peer `peer_id`'s master, is to be mirrored. Never:
  /// the ROS infrastructure topics every master has (/rosout, /rosout_agg, /tf,
  /// /tf_static, nodelet bond topics), which would cross-connect the robots' logs,
  /// transforms and nodelet managers; topics in the own robot's namespace (the peer
  /// holds them as a mirror of ours); topics in another robot's namespace (the peer's
  /// mirror of a third robot, whose publisher is reached from its own master).
  bool accepts(const std::string& peer_id, const std::string& topic) const;

 private:
  std::vector<std::string> patterns_;
  std::vector<std::string> team_ids_;
};

}  // namespace peer_sync
}  // namespace roam

#endif
