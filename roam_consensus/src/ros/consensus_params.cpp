#include "roam_consensus/ros/consensus_params.h"

#include <algorithm>
#include <stdexcept>

#include <ros/console.h>

#include "semantic_octomap/ros/param_checks.h"

namespace roam {

namespace {

/// A parameter that a library parser checks: its std::invalid_argument names the parameter.
template <class T, class Parse>
T parsedParam(const ros::NodeHandle& nh, const std::string& name, const std::string& value, Parse&& parse) {
  std::string text;
  nh.param(name, text, value);
  try {
    return parse(text);
  } catch (const std::invalid_argument& e) {
    badParam(name, e.what());
  }
}

/// Runs a library options struct's validate(); its std::invalid_argument names `param`.
template <class Options>
void validated(const Options& options, const std::string& param) {
  try {
    options.validate();
  } catch (const std::invalid_argument& e) {
    badParam(param, e.what());
  }
}

size_t bytesParam(const ros::NodeHandle& nh, const std::string& name, size_t value) {
  return static_cast<size_t>(positiveParam(nh, name, static_cast<double>(value)));
}

/// The robot ids of ~team, the list of {id, master_uri} of a team file (roam_peer_sync's,
/// config/team_two_masters.yaml), so that a real team is named in one file only.
std::vector<std::string> teamFileIds(const ros::NodeHandle& nh) {
  XmlRpc::XmlRpcValue team;
  nh.getParam("team", team);
  if (team.getType() != XmlRpc::XmlRpcValue::TypeArray) badParam("team", "expected a list of {id, master_uri}");
  std::vector<std::string> ids;
  for (int i = 0; i < team.size(); ++i) {
    if (team[i].getType() != XmlRpc::XmlRpcValue::TypeStruct || !team[i].hasMember("id") ||
        team[i]["id"].getType() != XmlRpc::XmlRpcValue::TypeString)
      badParam("team", "entry " + std::to_string(i) + " has no string 'id'");
    ids.push_back(static_cast<std::string>(team[i]["id"]));
  }
  return ids;
}

void readTeam(const ros::NodeHandle& nh, const std::string& ns_robot_id, ConsensusNodeOptions& o) {
  if (nh.hasParam("robots") && nh.hasParam("team")) badParam("robots", "set either ~robots or ~team, not both");
  if (nh.hasParam("team"))
    o.robots = teamFileIds(nh);
  else
    nh.getParam("robots", o.robots);
  if (o.robots.empty())
    badParam("robots", "must list the team's robot ids (or ~team, a team file: config/team_two_masters.yaml)");
  nh.param("robot_id", o.robot_id, ns_robot_id);
  const auto it = std::find(o.robots.begin(), o.robots.end(), o.robot_id);
  if (it == o.robots.end()) badParam("robots", "does not hold this robot's id '" + o.robot_id + "'");
  o.self = static_cast<int>(it - o.robots.begin());
  o.topology = parsedParam<Topology>(nh, "topology", "full", topologyFromString);
  o.mode = parsedParam<PlanningMode>(nh, "mode", "collaborative", planningModeFromString);
}

void readMapConsensus(const ros::NodeHandle& nh, ConsensusNodeOptions& o) {
  o.map.local_step = parsedParam<MapLocalStep>(nh, "map_local_step", "evidence", mapLocalStepFromString);
  o.map.consensus_step = nonNegativeParam(nh, "map_consensus_step", o.map.consensus_step);
  o.map.gradient_step = nonNegativeParam(nh, "map_gradient_step", o.map.gradient_step);
  validated(o.map, "map_consensus_step");
  o.sender.delta.min_change =
      static_cast<float>(nonNegativeParam(nh, "map_min_change", o.sender.delta.min_change));
  o.sender.full_period = intParamAtLeast(nh, "map_full_period", o.sender.full_period, 0);
  o.sender.encode.log_odds_step =
      static_cast<float>(nonNegativeParam(nh, "map_log_odds_step", o.sender.encode.log_odds_step));
  validated(o.sender, "map_log_odds_step");
  o.map.log_odds_step = o.sender.encode.log_odds_step;
  nh.param("map_predicted_deltas", o.predicted_deltas, o.predicted_deltas);
}

void readPlanning(const ros::NodeHandle& nh, ConsensusNodeOptions& o) {
  TeamPlanOptions& p = o.plan;
  p.consensus_step = nonNegativeParam(nh, "plan_consensus_step", p.consensus_step);
  p.gradient_step = nonNegativeParam(nh, "plan_gradient_step", p.gradient_step);
  p.overlap_weight = nonNegativeParam(nh, "overlap_weight", p.overlap_weight);
  p.overlap_distance = positiveParam(nh, "overlap_distance", p.overlap_distance);
  std::vector<double> gamma(p.gamma.data(), p.gamma.data() + 6);
  nh.param("gamma", gamma, gamma);
  if (gamma.size() != 6) badParam("gamma", "must hold 6 values, diag(Gamma) on [rho; theta]");
  p.gamma = Eigen::Map<const se3::Vector6d>(gamma.data());
  p.iterations = intParamAtLeast(nh, "plan_iterations", p.iterations, 0);
  p.max_step = positiveParam(nh, "plan_max_step", p.max_step);
  p = withPlanningMode(p, o.mode);
  validated(p, "plan_consensus_step");
  o.horizon = intParamAtLeast(nh, "horizon", o.horizon, 1);
  o.ledger.ready_fraction = positiveParam(nh, "ready_fraction", o.ledger.ready_fraction);
  o.ledger.silence_timeout = positiveParam(nh, "silence_timeout", o.ledger.silence_timeout);
  validated(o.ledger, "ready_fraction");
}

}  // namespace

ConsensusNodeOptions consensusOptionsFromRos(const ros::NodeHandle& nh, const std::string& ns_robot_id) {
  ConsensusNodeOptions o;
  readTeam(nh, ns_robot_id, o);
  readMapConsensus(nh, o);
  readPlanning(nh, o);
  o.map_publish_period = positiveParam(nh, "map_publish_period", o.map_publish_period);
  o.map_integrate_delay = positiveParam(nh, "map_integrate_delay", 0.5 * o.map_publish_period);
  try {
    MapRounds(o.map_publish_period, o.map_integrate_delay);
  } catch (const std::invalid_argument&) {
    badParam("map_integrate_delay", "must be shorter than ~map_publish_period");
  }
  if (nh.hasParam("map_integrate_period"))
    ROS_WARN("~map_integrate_period is ignored: maps are integrated once per round of ~map_publish_period, "
             "~map_integrate_delay after its start");
  o.plan_publish_period = positiveParam(nh, "plan_publish_period", o.plan_publish_period);
  o.plan_iteration_period = positiveParam(nh, "plan_iteration_period", o.plan_iteration_period);
  o.plan_timeout = positiveParam(nh, "plan_timeout", o.plan_timeout);
  o.frontier_separation = nonNegativeParam(nh, "frontier_separation", o.frontier_separation);
  o.row.range = positiveParam(nh, "row_view_range", o.row.range);
  o.row.done_fraction = nonNegativeParam(nh, "row_done_fraction", o.row.done_fraction);
  if (o.row.done_fraction >= 1.0) badParam("row_done_fraction", "must be below 1");
  o.row_ready_remaining = nonNegativeParam(nh, "row_ready_remaining", o.row_ready_remaining);
  o.max_map_bytes = bytesParam(nh, "max_map_bytes", o.max_map_bytes);
  o.max_map_decoded_bytes = bytesParam(nh, "max_map_decoded_bytes", o.max_map_decoded_bytes);
  o.max_message_bytes = bytesParam(nh, "max_message_bytes", o.max_message_bytes);
  nh.param("peer_prefix", o.peer_prefix, o.peer_prefix);
  nh.param("world_frame", o.world_frame, o.world_frame);
  nh.param("base_frame", o.base_frame, o.robot_id + "/base_link");
  nh.param("camera_frame", o.camera_frame, o.robot_id + "/camera");
  nh.param("wait_for_alignment", o.wait_for_alignment, o.wait_for_alignment);
  nh.param("alignment_topic", o.alignment_topic, o.alignment_topic);
  if (o.alignment_topic.empty()) badParam("alignment_topic", "must not be empty");
  return o;
}

}  // namespace roam
