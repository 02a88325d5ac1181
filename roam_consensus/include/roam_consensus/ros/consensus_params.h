#ifndef ROAM_CONSENSUS_ROS_CONSENSUS_PARAMS_H
#define ROAM_CONSENSUS_ROS_CONSENSUS_PARAMS_H

#include <ros/node_handle.h>

#include <cstddef>
#include <string>
#include <vector>

#include "roam_consensus/communication_graph.h"
#include "roam_consensus/ledger.h"
#include "roam_consensus/map_consensus.h"
#include "roam_consensus/map_rounds.h"
#include "roam_consensus/map_sender.h"
#include "roam_consensus/planning_mode.h"
#include "roam_consensus/row_progress.h"
#include "roam_consensus/team_plan_consensus.h"

namespace roam {

/// Everything roam/Consensus reads from its private parameters (config/team_*.yaml);
/// defaults are Table 6.1's (the library's option structs) and the node's own below.
struct ConsensusNodeOptions {
  std::vector<std::string> robots;  ///< ~robots, else the ids of ~team (a team file): the team, in team order
  std::string robot_id;             ///< ~robot_id (default: the namespace)
  int self = 0;                     ///< index of robot_id in robots
  Topology topology = Topology::kFull;
  PlanningMode mode = PlanningMode::kCollaborative;
  MapConsensusOptions map;
  MapSenderOptions sender;
  /// ~map_predicted_deltas: on the complete graph with eps_m = 1 every map message after
  /// a round that held every robot's map is a delta against the team's mean map of that
  /// round (TeamMeanMap), which leaves out the neighbours' news the consensus step relays;
  /// on other graphs, or eps_m < 1, the deltas are against the last message as before.
  /// Only what this robot sends: it keeps the round means for its neighbours either way.
  bool predicted_deltas = true;
  TeamPlanOptions plan;  ///< with the mode applied
  LedgerOptions ledger;
  int horizon = 5;                     ///< T
  double map_publish_period = 5.0;     ///< [s] t_m^pub = t_m^int: one round (MapRounds)
  double map_integrate_delay = 2.5;    ///< [s] after a round's start its maps are integrated (default t_m^pub / 2)
  double plan_publish_period = 1.0;    ///< [s] t_p^pub: ledger and pose
  double plan_iteration_period = 0.2;  ///< [s] between Alg. 7 iterations (each one's plan is broadcast)
  double plan_timeout = 30.0;          ///< [s] a plan still executing after this counts as finished
  /// [m] line 1 serves the robots in team order, each its best frontier this far from
  /// those taken before (frontierTeamPlan); 0: every robot its own best, as printed.
  double frontier_separation = 3.0;
  /// When the own row has done its job: the robot is ready for the next round while
  /// it still drives (~row_view_range, ~row_done_fraction).
  RowProgressOptions row;
  /// [m] the robot is also ready once its row has less than this left to drive, so that
  /// the next round's k_p iterations (~plan_iterations x ~plan_iteration_period, 4 s by
  /// default: 2 m at 0.5 m/s) run while it drives the end of this one instead of while it
  /// stands at the row's end; 0: ready when the row is reached (Alg. 8 as printed).
  double row_ready_remaining = 0.0;
  size_t max_map_bytes = 8u << 20;     ///< larger map messages are dropped
  /// Map messages whose payload would decompress to more are dropped before anything
  /// is inflated (no decompression bombs; the demo's 50 m village team maps
  /// were 7.9-8.1 MB as .ot files).
  size_t max_map_decoded_bytes = 64u << 20;
  size_t max_message_bytes = 64u << 10;  ///< larger plan, ledger and pose messages are dropped
  std::string peer_prefix = "/";       ///< peer j's topics are <peer_prefix><j>/roam/...
  std::string world_frame = "world";
  std::string base_frame;    ///< default <robot_id>/base_link
  std::string camera_frame;  ///< default <robot_id>/camera
  /// Until ~alignment_topic (std_msgs/Bool of roam/AprilTagAligner) says true, maps,
  /// plans and poses would be in the wrong frame: nothing is sent, every peer message is
  /// dropped and no round starts. Off for a simulated team, which shares one world frame.
  bool wait_for_alignment = false;
  std::string alignment_topic = "aligned";
};

/// Reads and checks ~robots (or ~team), ~robot_id, ~topology, ~mode, ~map_local_step,
/// ~map_consensus_step, ~map_gradient_step, ~map_min_change, ~map_full_period, ~map_log_odds_step,
/// ~map_predicted_deltas,
/// ~plan_consensus_step, ~plan_gradient_step, ~overlap_weight, ~overlap_distance,
/// ~gamma, ~plan_iterations, ~plan_max_step, ~horizon, ~ready_fraction,
/// ~silence_timeout, ~map_publish_period, ~map_integrate_delay, ~plan_publish_period,
/// ~plan_iteration_period, ~plan_timeout, ~frontier_separation, ~row_view_range, ~row_done_fraction, ~row_ready_remaining, ~max_map_bytes, ~max_map_decoded_bytes, ~max_message_bytes,
/// ~peer_prefix, ~world_frame, ~base_frame, ~camera_frame, ~wait_for_alignment,
/// ~alignment_topic. Throws
/// std::invalid_argument naming the parameter. `ns_robot_id`: the default robot id.
ConsensusNodeOptions consensusOptionsFromRos(const ros::NodeHandle& private_nh, const std::string& ns_robot_id);

}  // namespace roam

#endif
