#include "roam_peer_sync/ros/peer_status_diagnostics.h"

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <diagnostic_msgs/KeyValue.h>

namespace roam {
namespace peer_sync {
namespace {

diagnostic_msgs::KeyValue keyValue(const std::string& key, const std::string& value) {
  diagnostic_msgs::KeyValue kv;
  kv.key = key;
  kv.value = value;
  return kv;
}

}  // namespace

diagnostic_msgs::DiagnosticArray peerDiagnostics(const std::vector<PeerStatus>& peers, Clock::time_point now,
                                                 const ros::Time& stamp) {
  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = stamp;
  for (const PeerStatus& p : peers) {
    diagnostic_msgs::DiagnosticStatus s;
    s.name = "peer_sync: " + p.id;
    s.hardware_id = p.master_uri;
    s.level = p.up ? diagnostic_msgs::DiagnosticStatus::OK : diagnostic_msgs::DiagnosticStatus::ERROR;
    s.message = p.up ? "link up" : "link down";
    s.values.push_back(keyValue("link", p.up ? "up" : "down"));
    s.values.push_back(keyValue("topics", std::to_string(p.topics)));
    s.values.push_back(keyValue("registrations", std::to_string(p.registrations)));
    s.values.push_back(keyValue(
        "last_contact_age",
        p.last_contact ? std::to_string(std::chrono::duration<double>(now - *p.last_contact).count()) : "never"));
    if (!p.last_error.empty()) s.values.push_back(keyValue("last_error", p.last_error));
    array.status.push_back(s);
  }
  return array;
}

}  // namespace peer_sync
}  // namespace roam
