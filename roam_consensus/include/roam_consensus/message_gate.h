#ifndef ROAM_CONSENSUS_MESSAGE_GATE_H
#define ROAM_CONSENSUS_MESSAGE_GATE_H

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace roam {

/// The robot's network edge (DESIGN §3, roam_consensus node): whatever arrives from a
/// peer passes here first. A message is admitted when its sender is a robot of the
/// configured team other than this one, the topic it came on belongs to that robot
/// (one robot cannot speak for another), and it is no larger than its limit. Rejected
/// messages are counted per reason; the caller logs the reason and drops the message.
class MessageGate {
 public:
  /// `team`: robot ids in team order; `self`: this robot's index. Throws
  /// std::invalid_argument for an empty or repeated id or `self` outside the team.
  MessageGate(std::vector<std::string> team, int self);

  /// The sender's team index, or nullopt (reason in lastReason(), counted) when
  /// `robot_id` is unknown or this robot, differs from `topic_robot` (the robot whose
  /// topic carried it), or `bytes` exceeds `limit`.
  std::optional<int> admit(const std::string& topic_robot, const std::string& robot_id, size_t bytes, size_t limit);
  /// Counts a message rejected by the caller, after admission (e.g. an undecodable
  /// payload) or instead of it (before the robot is aligned to the world frame).
  void reject(const std::string& reason);

  /// The team index of `robot_id`, or -1.
  int indexOf(const std::string& robot_id) const;
  const std::vector<std::string>& team() const { return team_; }
  int self() const { return self_; }

  const std::string& lastReason() const { return last_reason_; }
  /// The kind of the last rejection (a key of droppedByKind()).
  const std::string& lastKind() const { return last_kind_; }
  uint64_t dropped() const { return dropped_; }
  /// Rejections per reason kind ("unknown robot", "own id", "wrong topic", "oversized",
  /// or what reject() was given).
  const std::map<std::string, uint64_t>& droppedByKind() const { return by_kind_; }

 private:
  std::optional<int> drop(const std::string& kind, const std::string& detail);

  std::vector<std::string> team_;
  int self_;
  std::string last_reason_, last_kind_;
  uint64_t dropped_ = 0;
  std::map<std::string, uint64_t> by_kind_;
};

}  // namespace roam

#endif
