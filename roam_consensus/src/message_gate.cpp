#include "roam_consensus/message_gate.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace roam {

MessageGate::MessageGate(std::vector<std::string> team, int self) : team_(std::move(team)), self_(self) {
  if (team_.empty()) throw std::invalid_argument("the team has no robots");
  for (size_t i = 0; i < team_.size(); ++i) {
    if (team_[i].empty()) throw std::invalid_argument("robot " + std::to_string(i) + " of the team has an empty id");
    if (std::find(team_.begin(), team_.begin() + i, team_[i]) != team_.begin() + i)
      throw std::invalid_argument("robot id '" + team_[i] + "' appears twice in the team");
  }
  if (self_ < 0 || self_ >= static_cast<int>(team_.size()))
    throw std::invalid_argument("this robot (index " + std::to_string(self_) + ") is not in the team");
}

int MessageGate::indexOf(const std::string& robot_id) const {
  const auto it = std::find(team_.begin(), team_.end(), robot_id);
  return it == team_.end() ? -1 : static_cast<int>(it - team_.begin());
}

std::optional<int> MessageGate::admit(const std::string& topic_robot, const std::string& robot_id, size_t bytes,
                                      size_t limit) {
  const int sender = indexOf(robot_id);
  if (sender < 0) return drop("unknown robot", "robot id '" + robot_id + "' is not in the team");
  if (sender == self_) return drop("own id", "robot id '" + robot_id + "' is this robot's own");
  if (robot_id != topic_robot)
    return drop("wrong topic", "robot id '" + robot_id + "' on the topic of '" + topic_robot + "'");
  if (bytes > limit)
    return drop("oversized", std::to_string(bytes) + " bytes from '" + robot_id + "', limit " + std::to_string(limit));
  return sender;
}

void MessageGate::reject(const std::string& reason) { drop(reason, reason); }

std::optional<int> MessageGate::drop(const std::string& kind, const std::string& detail) {
  ++dropped_;
  ++by_kind_[kind];
  last_reason_ = detail;
  last_kind_ = kind;
  return std::nullopt;
}

}  // namespace roam
