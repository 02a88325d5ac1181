#include "roam_peer_sync/ros/peer_sync_params.h"

#include "semantic_octomap/ros/param_checks.h"

namespace roam {
namespace peer_sync {
namespace {

using XmlRpc::XmlRpcValue;

std::string stringMember(XmlRpcValue& entry, const std::string& key, const std::string& where) {
  if (!entry.hasMember(key) || entry[key].getType() != XmlRpcValue::TypeString)
    badParam(where, "needs a string '" + key + "'");
  return static_cast<std::string>(entry[key]);
}

std::vector<TeamMember> teamFromParam(const ros::NodeHandle& nh) {
  XmlRpcValue list;
  if (!nh.getParam("team", list)) badParam("team", "required: a list of {id, master_uri} (config/team_*.yaml)");
  if (list.getType() != XmlRpcValue::TypeArray || list.size() == 0)
    badParam("team", "expected a non-empty list of {id, master_uri}");
  std::vector<TeamMember> team;
  for (int i = 0; i < list.size(); ++i) {
    const std::string where = "team[" + std::to_string(i) + "]";
    if (list[i].getType() != XmlRpcValue::TypeStruct) badParam(where, "expected {id, master_uri}");
    team.push_back({stringMember(list[i], "id", where), stringMember(list[i], "master_uri", where)});
  }
  return team;
}

std::vector<std::string> topicsFromParam(const ros::NodeHandle& nh, std::vector<std::string> topics) {
  if (nh.hasParam("topics") && !nh.getParam("topics", topics)) badParam("topics", "expected a list of strings");
  if (topics.empty()) badParam("topics", "must not be empty");
  for (const std::string& t : topics)
    if (t.empty() || t.front() != '/') badParam("topics", "pattern '" + t + "' is not a global name");
  return topics;
}

std::string defaultRobotId(const ros::NodeHandle& nh) {
  std::string ns = nh.getNamespace();
  while (!ns.empty() && ns.front() == '/') ns.erase(ns.begin());
  // The private handle's namespace is /<robot>/<node>: the robot is the parent.
  const size_t slash = ns.rfind('/');
  return slash == std::string::npos ? std::string() : ns.substr(0, slash);
}

}  // namespace

PeerSyncOptions peerSyncOptionsFromRos(const ros::NodeHandle& nh) {
  PeerSyncOptions o;
  nh.param("robot_id", o.robot_id, defaultRobotId(nh));
  if (o.robot_id.empty()) badParam("robot_id", "must not be empty (default: the node's namespace)");
  o.team = teamFromParam(nh);
  o.topics = topicsFromParam(nh, o.topics);
  o.poll_period = positiveParam(nh, "poll_period", o.poll_period);
  o.link_timeout = positiveParam(nh, "link_timeout", o.link_timeout);
  o.call_timeout = positiveParam(nh, "call_timeout", o.call_timeout);
  o.status_period = positiveParam(nh, "status_period", o.status_period);
  try {
    peersOf(o.team, o.robot_id);
  } catch (const std::invalid_argument& e) {
    badParam("team", e.what());
  }
  return o;
}

}  // namespace peer_sync
}  // namespace roam
