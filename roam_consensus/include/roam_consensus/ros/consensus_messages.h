#ifndef ROAM_CONSENSUS_ROS_CONSENSUS_MESSAGES_H
#define ROAM_CONSENSUS_ROS_CONSENSUS_MESSAGES_H

// Conversions between roam_consensus's plain types and the messages of the robot's
// network edge (roam/TeamPlanMessage, roam/LedgerMessage, roam/RobotPoseMessage,
// roam/SemanticOctomap). The *FromMsg readers check everything a peer could get wrong
// and throw std::runtime_error naming the problem; nothing is taken on trust.

#include <geometry_msgs/Pose.h>
#include <roam/LedgerMessage.h>
#include <roam/SemanticOctomap.h>
#include <roam/TeamPlanMessage.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "roam_consensus/ledger.h"
#include "roam_consensus/map_rounds.h"
#include "roam_consensus/map_sender.h"
#include "roam_consensus/team_plan.h"
#include "semantic_octomap/ros/map_message.h"
#include "semantic_octomap/semantic_octree.h"

namespace roam {

/// A base pose on the wire.
geometry_msgs::Pose poseToMsg(const Eigen::Isometry3d& pose);
/// Throws std::runtime_error for non-finite values or a quaternion far from unit
/// length (|q| outside 0.9..1.1); a nearly unit one is normalised.
Eigen::Isometry3d poseFromMsg(const geometry_msgs::Pose& msg);

roam::TeamPlanMessage planToMsg(const TeamPlan& plan, const std::string& robot_id, uint64_t round, int iteration);
/// Throws std::runtime_error unless the message holds robots x horizon valid poses.
TeamPlan planFromMsg(const roam::TeamPlanMessage& msg, int robots, int horizon);

roam::LedgerMessage ledgerToMsg(const std::vector<LedgerEntry>& entries, const std::string& robot_id);
/// Throws std::runtime_error unless the message has one entry per robot with a known status.
std::vector<LedgerEntry> ledgerFromMsg(const roam::LedgerMessage& msg, int robots);

/// A MapSender message of a `tree`-shaped map as roam/SemanticOctomap.
roam::SemanticOctomap mapToMsg(const MapMessage& map, const SemanticOcTreeOptions& options,
                               const std::string& robot_id);
/// A map for the neighbours, sent for `round`: stamped with the round's start.
roam::SemanticOctomap mapToMsg(const MapMessage& map, const SemanticOcTreeOptions& options,
                               const std::string& robot_id, const MapRounds& rounds, int64_t round);
/// The round a neighbour's map was sent for; throws std::runtime_error when its stamp
/// starts no round of ours (another t_m^pub, or a sender that does not send in rounds).
int64_t mapRoundFromMsg(const roam::SemanticOctomap& msg, const MapRounds& rounds);

}  // namespace roam

#endif
