// Writes the seed corpora of the fuzz targets (test/fuzz/<target>/): small valid maps
// as message payloads (full, compressed, delta) and as .ot files; robot 1's map
// messages (full, then a delta), plan and ledger to robot 0 (fixtures.h); labelled
// clouds with and without colour. Run by `scripts/fuzz --make-seeds`; the seeds are
// committed.
#include <algorithm>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "fixtures.h"
#include "roam_consensus/ledger.h"
#include "roam_consensus/map_sender.h"
#include "roam_consensus/ros/consensus_messages.h"
#include "roam_consensus/team_mean_map.h"
#include "ros_bytes.h"
#include "semantic_octomap/map_codec.h"
#include "semantic_octomap/ros/cloud_conversion.h"
#include "semantic_octomap/semantic_octree.h"

namespace {

using roam::fuzz::makeTree;

void write(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

/// team_messages' input: the tag byte, then the message.
template <class M>
std::vector<uint8_t> tagged(uint8_t tag, const M& msg) {
  std::vector<uint8_t> bytes{tag};
  const std::vector<uint8_t> body = roam::fuzz::toBytes(msg);
  bytes.insert(bytes.end(), body.begin(), body.end());
  return bytes;
}

void writeMapSeeds(const std::string& dir) {
  const auto small = makeTree(3, 2, 0.2, 6), wide = makeTree(5, 5, 0.1, 20);
  write(dir + "/map_codec/raw.bin", roam::MapCodec::encode(*small, roam::MapEncodeOptions{false, 0, false}));
  write(dir + "/map_codec/zstd.bin", roam::MapCodec::encode(*wide, roam::MapEncodeOptions{true, 3, false}));
  roam::SemanticOcTree reference(small->options());
  reference.integrateHit(reference.coordToKey(0.0, 0.0, 0.0), 1);
  write(dir + "/map_codec/delta.bin",
        roam::MapCodec::encodeDelta(*makeTree(3, 2, 0.2, 9), reference, roam::MapDeltaOptions(),
                                    roam::MapEncodeOptions{false, 0, true}));
  std::ofstream small_file(dir + "/ot_reader/small.ot", std::ios::binary);
  small->write(small_file);
  std::ofstream wide_file(dir + "/ot_reader/wide.ot", std::ios::binary);
  wide->write(wide_file);
}

void writeTeamSeeds(const std::string& dir) {
  const roam::ConsensusNodeOptions& node = roam::fuzz::teamNode();
  const std::string& peer = node.robots[roam::fuzz::kPeer];
  const auto map = roam::fuzz::peerMap(), later = makeTree(3, 2, 0.2, 12);
  roam::MapSender sender(map->options(), node.sender);
  const roam::MapMessage full = sender.encode(*map);  // version 1, as the fuzzer's robot 0 holds it
  write(dir + "/map_delta/full.bin", roam::fuzz::toBytes(roam::mapToMsg(full, map->options(), peer)));
  // The peer mapped on: version 2 is a delta of the leaves that changed; uncompressed
  // too, whose leaves the fuzzer mutates directly.
  write(dir + "/map_delta/delta.bin", roam::fuzz::toBytes(roam::mapToMsg(sender.encode(*later), map->options(), peer)));
  roam::MapSenderOptions raw = node.sender;
  raw.encode.compress = false;
  roam::MapSender raw_sender(map->options(), raw);
  raw_sender.encode(*map);
  write(dir + "/map_delta/delta_raw.bin",
        roam::fuzz::toBytes(roam::mapToMsg(raw_sender.encode(*later), map->options(), peer)));
  // Version 2 against a team's mean map of the round before (on the full graph).
  roam::MapSender predicting(map->options(), node.sender);
  predicting.encode(*map);
  const roam::TeamMeanMap mean(-1, {&predicting.receiversCopy(), later.get()}, map->options());
  write(dir + "/map_delta/delta_predicted.bin",
        roam::fuzz::toBytes(roam::mapToMsg(predicting.encode(*later, &mean), map->options(), peer)));

  roam::TeamPlan plan = roam::fuzz::initialPlan();
  plan.pose(roam::fuzz::kPeer, 0).translation().x() += 0.5;  // the peer's first iteration moved a pose
  roam::TeamPlanMessage plan_msg = roam::planToMsg(plan, peer, roam::fuzz::kRound, 1);
  plan_msg.header.frame_id = node.world_frame;
  write(dir + "/team_messages/plan.bin", tagged(roam::fuzz::kPlanTag, plan_msg));
  roam::Ledger ledger(node.ledger, static_cast<int>(node.robots.size()), roam::fuzz::kPeer, 2, 0.0);
  ledger.update(true, 0.5);  // the peer is ready for round 1
  roam::LedgerMessage ledger_msg = roam::ledgerToMsg(ledger.publish(), peer);
  ledger_msg.full_map_from = {node.robots.front()};  // the peer missed one of our deltas
  write(dir + "/team_messages/ledger.bin", tagged(roam::fuzz::kLedgerTag, ledger_msg));
}

void writeCloudSeeds(const std::string& dir) {
  roam::LabelledCloud cloud;
  for (int i = 0; i < 8; ++i)
    cloud.push_back({0.5f * i, 0.1f * i, 1.0f}, static_cast<uint16_t>(i % 3), {static_cast<uint8_t>(30 * i), 0, 255});
  std_msgs::Header header;
  header.frame_id = "camera";
  sensor_msgs::PointCloud2 msg = roam::toPointCloud2(cloud, header);
  write(dir + "/cloud_conversion/rgb.bin", roam::fuzz::toBytes(msg));
  // x y z label: the same points without their colour field.
  msg.fields.erase(std::find_if(msg.fields.begin(), msg.fields.end(), [](const auto& f) { return f.name == "rgb"; }));
  write(dir + "/cloud_conversion/xyz_label.bin", roam::fuzz::toBytes(msg));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const std::string dir = argv[1];
  writeMapSeeds(dir);
  writeTeamSeeds(dir);
  writeCloudSeeds(dir);
  return 0;
}
