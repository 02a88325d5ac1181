// roam_peer_sync: makes the peers' topics available on this robot's master (DESIGN.md
// §3 "Peer transport across masters"). Every peer master of the team file is polled
// in its own thread; see PeerMirror for what a poll does.

#include "roam_peer_sync/peer_mirror.h"
#include "roam_peer_sync/ros/peer_status_diagnostics.h"
#include "roam_peer_sync/ros/peer_sync_params.h"
#include "roam_peer_sync/ros/peer_worker.h"
#include "roam_peer_sync/xmlrpc_master_client.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>
#include <xmlrpcpp/XmlRpcUtil.h>

namespace {

using namespace roam::peer_sync;

// XmlRpc++ prints every failed connection to stderr; a peer that is away would print
// one each poll. The workers report each failure themselves, throttled and naming the
// peer, so the library's own messages go to DEBUG.
class DebugXmlRpcErrors : public XmlRpc::XmlRpcErrorHandler {
 public:
  void error(const char* msg) override { ROS_DEBUG_NAMED("xmlrpc", "%s", msg); }
};

std::vector<std::string> teamIds(const std::vector<TeamMember>& team) {
  std::vector<std::string> ids;
  for (const TeamMember& m : team) ids.push_back(m.id);
  return ids;
}

std::vector<std::unique_ptr<PeerWorker>> startWorkers(const PeerSyncOptions& o) {
  const MasterAddress local{ros::master::getHost(), static_cast<int>(ros::master::getPort())};
  const std::string caller_id = ros::this_node::getName();
  const TopicFilter filter(o.topics, teamIds(o.team));
  std::vector<std::unique_ptr<PeerWorker>> workers;
  for (const TeamMember& peer : peersOf(o.team, o.robot_id)) {
    auto mirror = std::make_unique<PeerMirror>(
        peer, caller_id + "/" + peer.id, filter, o.link_timeout,
        std::make_unique<XmlRpcMasterClient>(parseMasterUri(peer.master_uri), caller_id, o.call_timeout),
        std::make_unique<XmlRpcMasterClient>(local, caller_id, o.call_timeout));
    workers.push_back(std::make_unique<PeerWorker>(std::move(mirror), o.poll_period));
  }
  return workers;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "peer_sync");
  ros::NodeHandle nh, pnh("~");
  PeerSyncOptions options;
  try {
    options = peerSyncOptionsFromRos(pnh);
  } catch (const std::invalid_argument& e) {
    ROS_FATAL("%s", e.what());
    return 1;
  }
  // Never deleted: roscpp's XML-RPC server may still report errors while it shuts
  // down after main() returns.
  XmlRpc::XmlRpcErrorHandler::setErrorHandler(new DebugXmlRpcErrors);

  std::vector<std::unique_ptr<PeerWorker>> workers = startWorkers(options);
  std::string patterns;
  for (const std::string& t : options.topics) patterns += (patterns.empty() ? "" : " ") + t;
  ROS_INFO("peer sync for %s: %zu peers, topics %s, poll %.2f s, link timeout %.2f s", options.robot_id.c_str(),
           workers.size(), patterns.c_str(), options.poll_period, options.link_timeout);

  ros::Publisher status_pub = nh.advertise<diagnostic_msgs::DiagnosticArray>("peer_sync/status", 1);
  ros::WallTimer status_timer = nh.createWallTimer(ros::WallDuration(options.status_period), [&](const ros::WallTimerEvent&) {
    std::vector<PeerStatus> peers;
    for (const auto& w : workers) peers.push_back(w->status());
    status_pub.publish(peerDiagnostics(peers, Clock::now(), ros::Time::now()));
  });
  ros::spin();
  // The local master outlives this node: registrations left there would point local
  // subscribers at peers nobody watches any more.
  for (const auto& w : workers) w->stop();
  return 0;
}
