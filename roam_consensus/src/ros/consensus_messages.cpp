#include "roam_consensus/ros/consensus_messages.h"

#include <tf2_eigen/tf2_eigen.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "semantic_octomap/map_codec.h"

namespace roam {

namespace {

/// A pose from a message's position and quaternion; throws std::runtime_error unless
/// both are finite and the quaternion is of unit length to within 10 %.
Eigen::Isometry3d checkedPose(const Eigen::Vector3d& p, Eigen::Quaterniond q) {
  if (!p.allFinite() || !q.coeffs().allFinite()) throw std::runtime_error("a pose is not finite");
  const double norm = q.norm();
  if (!(norm > 0.9 && norm < 1.1))
    throw std::runtime_error("a pose's quaternion has length " + std::to_string(norm) + ", not 1");
  q.normalize();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = q.toRotationMatrix();
  pose.translation() = p;
  return pose;
}

constexpr size_t kPlanPoseValues = 7;  ///< x, y, z, qx, qy, qz, qw per pose of a TeamPlanMessage

}  // namespace

geometry_msgs::Pose poseToMsg(const Eigen::Isometry3d& pose) { return tf2::toMsg(pose); }

Eigen::Isometry3d poseFromMsg(const geometry_msgs::Pose& msg) {
  return checkedPose(Eigen::Vector3d(msg.position.x, msg.position.y, msg.position.z),
                     Eigen::Quaterniond(msg.orientation.w, msg.orientation.x, msg.orientation.y, msg.orientation.z));
}

roam::TeamPlanMessage planToMsg(const TeamPlan& plan, const std::string& robot_id, uint64_t round, int iteration) {
  roam::TeamPlanMessage msg;
  msg.robot_id = robot_id;
  msg.round = round;
  msg.iteration = static_cast<uint32_t>(iteration);
  msg.robots = static_cast<uint32_t>(plan.robots());
  msg.horizon = static_cast<uint32_t>(plan.horizon());
  msg.poses.reserve(plan.poses().size() * kPlanPoseValues);
  for (const Eigen::Isometry3d& pose : plan.poses()) {
    const Eigen::Quaterniond q(pose.linear());
    for (const double v : {pose.translation().x(), pose.translation().y(), pose.translation().z(), q.x(), q.y(), q.z(),
                           q.w()})
      msg.poses.push_back(static_cast<float>(v));
  }
  return msg;
}

TeamPlan planFromMsg(const roam::TeamPlanMessage& msg, int robots, int horizon) {
  if (msg.robots != static_cast<uint32_t>(robots) || msg.horizon != static_cast<uint32_t>(horizon))
    throw std::runtime_error("a plan of " + std::to_string(msg.robots) + " x " + std::to_string(msg.horizon) +
                             " poses, expected " + std::to_string(robots) + " x " + std::to_string(horizon));
  if (msg.poses.size() != static_cast<size_t>(robots) * horizon * kPlanPoseValues)
    throw std::runtime_error(
        "a plan declares " + std::to_string(robots) + " x " + std::to_string(horizon) + " poses but holds " +
        std::to_string(msg.poses.size() / kPlanPoseValues) + " (" + std::to_string(msg.poses.size()) + " values, " +
        std::to_string(kPlanPoseValues) + " a pose)");
  if (msg.round == 0) throw std::runtime_error("a plan of round 0 (rounds start at 1)");
  TeamPlan plan(robots, horizon);
  for (size_t i = 0; i < plan.poses().size(); ++i) {
    const float* v = msg.poses.data() + i * kPlanPoseValues;
    plan.poses()[i] = checkedPose(Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Quaterniond(v[6], v[3], v[4], v[5]));
  }
  return plan;
}

roam::LedgerMessage ledgerToMsg(const std::vector<LedgerEntry>& entries, const std::string& robot_id) {
  roam::LedgerMessage msg;
  msg.robot_id = robot_id;
  msg.entries.resize(entries.size());
  for (size_t i = 0; i < entries.size(); ++i) {
    msg.entries[i].epoch = entries[i].epoch;
    msg.entries[i].sequence = entries[i].sequence;
    msg.entries[i].round = entries[i].round;
    msg.entries[i].status = static_cast<uint8_t>(entries[i].status);
  }
  return msg;
}

std::vector<LedgerEntry> ledgerFromMsg(const roam::LedgerMessage& msg, int robots) {
  if (msg.entries.size() != static_cast<size_t>(robots))
    throw std::runtime_error("a ledger of " + std::to_string(msg.entries.size()) + " entries, expected " +
                             std::to_string(robots));
  std::vector<LedgerEntry> entries(msg.entries.size());
  for (size_t i = 0; i < entries.size(); ++i) {
    const roam::LedgerEntryMessage& m = msg.entries[i];
    if (m.status > roam::LedgerEntryMessage::PLANNING)
      throw std::runtime_error("a ledger entry with status " + std::to_string(m.status));
    entries[i].epoch = m.epoch;
    entries[i].sequence = m.sequence;
    entries[i].round = m.round;
    entries[i].status = static_cast<LedgerStatus>(m.status);
  }
  return entries;
}

roam::SemanticOctomap mapToMsg(const MapMessage& map, const SemanticOcTreeOptions& options,
                               const std::string& robot_id) {
  roam::SemanticOctomap msg = mapMessage(map.payload, options, robot_id, map.version);
  msg.is_predicted = map.predicted;
  return msg;
}

roam::SemanticOctomap mapToMsg(const MapMessage& map, const SemanticOcTreeOptions& options,
                               const std::string& robot_id, const MapRounds& rounds, int64_t round) {
  roam::SemanticOctomap msg = mapToMsg(map, options, robot_id);
  msg.header.stamp = ros::Time(rounds.start(round));
  return msg;
}

int64_t mapRoundFromMsg(const roam::SemanticOctomap& msg, const MapRounds& rounds) {
  const std::optional<int64_t> round = rounds.roundOfStamp(msg.header.stamp.toSec());
  if (!round) {
    char text[160];
    std::snprintf(text, sizeof text, "stamped %.3f s, which starts no round of t_m^pub = %g s (another "
                  "~map_publish_period?)", msg.header.stamp.toSec(), rounds.period());
    throw std::runtime_error(text);
  }
  return *round;
}

}  // namespace roam
