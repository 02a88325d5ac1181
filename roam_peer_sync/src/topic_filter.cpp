#include "roam_peer_sync/topic_filter.h"

#include <algorithm>

namespace roam {
namespace peer_sync {
namespace {

const std::string kPeerPlaceholder = "<peer>";

bool isInfrastructure(const std::string& topic) {
  static const std::vector<std::string> never = {"/rosout", "/rosout_agg", "/tf", "/tf_static"};
  const std::string bond = "/bond";
  if (std::find(never.begin(), never.end(), topic) != never.end()) return true;
  return topic.size() >= bond.size() && topic.compare(topic.size() - bond.size(), bond.size(), bond) == 0;
}

bool inNamespace(const std::string& id, const std::string& topic) {
  const std::string prefix = "/" + id + "/";
  return topic.compare(0, prefix.size(), prefix) == 0;
}

std::string substitutePeer(std::string pattern, const std::string& peer_id) {
  for (size_t at = pattern.find(kPeerPlaceholder); at != std::string::npos;
       at = pattern.find(kPeerPlaceholder, at + peer_id.size()))
    pattern.replace(at, kPeerPlaceholder.size(), peer_id);
  return pattern;
}

}  // namespace

std::vector<std::string> defaultTopicPatterns() { return {"/" + kPeerPlaceholder + "/roam/*_out"}; }

bool globMatch(const std::string& pattern, const std::string& name) {
  // Backtracking over the last '*' only: linear for the short names of a ROS graph.
  size_t p = 0, n = 0, star = std::string::npos, star_n = 0;
  while (n < name.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      star_n = n;
    } else if (p < pattern.size() && pattern[p] == name[n]) {
      ++p;
      ++n;
    } else if (star != std::string::npos && name[star_n] != '/') {
      p = star + 1;
      n = ++star_n;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

TopicFilter::TopicFilter(std::vector<std::string> patterns, std::vector<std::string> team_ids)
    : patterns_(std::move(patterns)), team_ids_(std::move(team_ids)) {}

bool TopicFilter::accepts(const std::string& peer_id, const std::string& topic) const {
  if (isInfrastructure(topic)) return false;
  for (const std::string& id : team_ids_)
    if (id != peer_id && inNamespace(id, topic)) return false;
  return std::any_of(patterns_.begin(), patterns_.end(),
                     [&](const std::string& p) { return globMatch(substitutePeer(p, peer_id), topic); });
}

}  // namespace peer_sync
}  // namespace roam
