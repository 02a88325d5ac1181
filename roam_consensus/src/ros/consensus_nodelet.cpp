// roam/Consensus: the robot's network edge and its team behaviour (Ch. 6). A thin
// adapter around roam_consensus: it sends this robot's exchanged map, plan, ledger and
// pose on roam/{map,plan,ledger,pose}_out, receives its neighbours' (the topology of the
// team configuration) through a MessageGate, runs map consensus (Alg. 6) in rounds of
// t_m^pub on the wall clock (MapRounds: the robots' clocks must be synchronised),
// and the ledger (Alg. 8) and team planning rounds (Alg. 7), whose own row it sends to
// roam/PathFollower as planned_path. With ~wait_for_alignment it stays silent, drops
// what the peers send and starts no round until the robot knows the world frame.
//
// The mapper's tree stays this robot's own observations: MapConsensus needs exactly
// that as its input (the evidence step would count neighbours' evidence again if the
// team map were written back into it), and the mapper keeps integrating clouds without
// ever waiting for consensus. The consensus result, the team map, is a second tree that
// this nodelet writes under its own write lock and offers in the SharedMapDirectory as
// "<ns>/team_octomap" (also published on team_octomap): planners and metrics read it.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <roam/FollowerStatus.h>
#include <roam/LedgerMessage.h>
#include <roam/RobotPoseMessage.h>
#include <roam/SaveMap.h>
#include <roam/SemanticOctomap.h>
#include <roam/TeamPlanMessage.h>
#include <ros/ros.h>
#include <ros/serialization.h>
#include <std_msgs/Bool.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "roam_consensus/bandwidth_meter.h"
#include "roam_consensus/frontier_team_plan.h"
#include "roam_consensus/map_consensus.h"
#include "roam_consensus/message_gate.h"
#include "roam_consensus/neighbour_map_buffer.h"
#include "roam_consensus/ros/consensus_messages.h"
#include "roam_consensus/ros/consensus_params.h"
#include "roam_consensus/team_mean_map.h"
#include "roam_consensus/viewpoint_gradient.h"
#include "semantic_octomap/grid_projection.h"
#include "semantic_octomap/map_codec.h"
#include "semantic_octomap/map_file.h"
#include "semantic_octomap/ros/input_diagnostics.h"
#include "semantic_octomap/ros/mapping_params.h"
#include "semantic_octomap/ros/param_checks.h"
#include "semantic_octomap/ros/reason_throttle.h"
#include "semantic_octomap/ros/save_map_answer.h"
#include "semantic_octomap/ros/semantic_map_source.h"
#include "ssmi_planner/robot_trail.h"
#include "ssmi_planner/ros/planner_conversions.h"
#include "ssmi_planner/ros/planner_params.h"
#include "ssmi_planner/viewpoint_path.h"

namespace roam {

namespace {

template <class M>
size_t wireBytes(const M& msg) {
  return ros::serialization::serializationLength(msg);
}

}  // namespace

class ConsensusNodelet : public nodelet::Nodelet {
 public:
  ~ConsensusNodelet() override {
    if (team_map_) SharedMapDirectory::instance().withdraw(team_map_name_, team_map_.get());
  }

 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    const std::string ns = namespaceRobotId(nh);
    try {
      options_ = consensusOptionsFromRos(pnh, ns);
      const MapperDescription mapper = mapperDescriptionFromRos(nh, pnh);
      map_topic_ = mapper.map_topic;
      map_options_ = mapper.map_options;
      projection_ = mapper.projection;
      exploration_ = supervisorOptionsFromRos(pnh);
      pattern_ = sensorPatternFromRos(pnh);
      path_options_ = viewpointPathOptionsFromRos(pnh);
    } catch (const std::invalid_argument& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
    const int team_size = static_cast<int>(options_.robots.size());
    const CommunicationGraph graph = CommunicationGraph::make(options_.topology, team_size);
    gate_ = std::make_unique<MessageGate>(options_.robots, options_.self);
    consensus_ = std::make_unique<MapConsensus>(options_.map, map_options_, graph, options_.self);
    sender_ = std::make_unique<MapSender>(map_options_, options_.sender);
    bool complete = true;
    for (int i = 0; i < team_size; ++i)
      for (int j = i + 1; j < team_size; ++j) complete = complete && graph.adjacent(i, j);
    // TeamMeanMap is line 4's result only there (Metropolis A_ij = 1/|V| for all j). The
    // mean is kept whenever a neighbour may send deltas against it, whatever this robot's
    // own ~map_predicted_deltas says.
    keep_round_means_ = complete && options_.map.consensus_step == 1.0;
    predict_ = keep_round_means_ && options_.predicted_deltas;
    rounds_ = std::make_unique<MapRounds>(options_.map_publish_period, options_.map_integrate_delay);
    MapDecodeLimits decode_limits;
    decode_limits.max_body_bytes = options_.max_map_decoded_bytes;
    received_ = std::make_unique<NeighbourMapBuffer>(map_options_, decode_limits);
    exchanged_ = std::make_unique<SemanticOcTree>(map_options_);
    planner_ = std::make_unique<TeamPlanConsensus>(options_.plan, graph, options_.self, options_.horizon);
    const double now = clock();
    const auto epoch = std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::system_clock::now().time_since_epoch());
    ledger_ = std::make_unique<Ledger>(options_.ledger, team_size, options_.self, epoch.count(), now);
    meter_ = std::make_unique<BandwidthMeter>(now);
    ViewpointOptimizerOptions viewpoints = teamViewpointOptions();
    viewpoints.information.band = projection_;
    optimizer_ = std::make_unique<ViewpointOptimizer>(viewpoints);
    trail_ = std::make_unique<RobotTrail>(exploration_.footprint_radius);
    row_progress_ = std::make_unique<RowProgress>(pattern_, options_.row);
    team_poses_.resize(team_size);
    phi_.assign(team_size, std::nullopt);
    neighbour_mean_round_.assign(team_size, 0);

    diagnostics_ = std::make_unique<InputDiagnostics>(nh, "roam/Consensus", options_.robot_id, 5.0);
    own_map_ = std::make_unique<SemanticMapSource>(nh, map_topic_, map_options_, diagnostics_.get());
    team_map_ = std::make_shared<SharedSemanticMap>(std::make_unique<SemanticOcTree>(map_options_));
    team_map_name_ = nh.resolveName("team_octomap");
    SharedMapDirectory::instance().offer(team_map_name_, team_map_);
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh);

    map_pub_ = nh.advertise<roam::SemanticOctomap>(
        "roam/map_out", 2, [this](const ros::SingleSubscriberPublisher& peer) { onMapSubscriber(peer); });
    plan_pub_ = nh.advertise<roam::TeamPlanMessage>("roam/plan_out", 5);
    ledger_pub_ = nh.advertise<roam::LedgerMessage>("roam/ledger_out", 5);
    pose_pub_ = nh.advertise<roam::RobotPoseMessage>("roam/pose_out", 5);
    team_map_pub_ = nh.advertise<roam::SemanticOctomap>("team_octomap", 1, true);
    path_pub_ = nh.advertise<nav_msgs::Path>("planned_path", 1, true);
    stats_pub_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("consensus_stats", 1, true);
    subscribeNeighbours(nh, graph);
    status_sub_ = nh.subscribe("follower_status", 5, &ConsensusNodelet::onFollowerStatus, this);
    save_team_map_srv_ = getPrivateNodeHandle().advertiseService("save_team_map", &ConsensusNodelet::onSaveTeamMap, this);
    aligned_ = !options_.wait_for_alignment;
    if (options_.wait_for_alignment) {
      alignment_sub_ = nh.subscribe(options_.alignment_topic, 1, &ConsensusNodelet::onAligned, this);
      NODELET_INFO("waiting for '%s' before sending or accepting maps and plans",
                   alignment_sub_.getTopic().c_str());
    }

    startRoundTimer(nh, 0.0, &ConsensusNodelet::onMapPublish, map_publish_timer_);
    startRoundTimer(nh, options_.map_integrate_delay, &ConsensusNodelet::onMapIntegrate, map_integrate_timer_);
    ledger_timer_ = nh.createWallTimer(ros::WallDuration(options_.plan_publish_period),
                                       &ConsensusNodelet::onLedger, this);
    iteration_timer_ = nh.createWallTimer(ros::WallDuration(options_.plan_iteration_period),
                                          &ConsensusNodelet::onPlanIteration, this);
    stats_timer_ = nh.createWallTimer(ros::WallDuration(1.0), &ConsensusNodelet::onStats, this);
    NODELET_INFO("consensus of '%s' (robot %d of %d, %zu neighbours): mode %s, eps_m %.3g, eps_p %.3g, "
                 "gamma_q %.3g, k_p %d, T %d; team map '%s'; map deltas against %s",
                 options_.robot_id.c_str(), options_.self, team_size, graph.neighbours(options_.self).size(),
                 modeName().c_str(), options_.map.consensus_step, options_.plan.consensus_step,
                 options_.plan.overlap_weight, options_.plan.iterations, options_.horizon, team_map_name_.c_str(),
                 predict_ ? "the team's mean map of the round before (~map_predicted_deltas)"
                 : options_.predicted_deltas ? "the last message (the team mean predicts the step only on the full "
                                               "graph with eps_m = 1)"
                                             : "the last message (~map_predicted_deltas false)");
  }

  std::string modeName() const {
    switch (options_.mode) {
      case PlanningMode::kCollaborative: return "collaborative";
      case PlanningMode::kEgocentric: return "egocentric";
      case PlanningMode::kFrontier: return "frontier";
    }
    return "";
  }

  static double clock() { return ros::WallTime::now().toSec(); }

  /// Calls work(round) at `offset` into every round (MapRounds) from the next one on: a
  /// one-shot timer armed again for the next round each time, so that the calls stay on
  /// the rounds of the wall clock however late one of them ran.
  void startRoundTimer(ros::NodeHandle& nh, double offset, void (ConsensusNodelet::*work)(int64_t),
                       ros::WallTimer& timer) {
    const auto untilNext = [this, offset] {
      const double now = clock();
      return ros::WallDuration(rounds_->start(rounds_->roundAt(now - offset) + 1) + offset - now);
    };
    timer = nh.createWallTimer(
        untilNext(),
        [this, offset, work, untilNext, &timer](const ros::WallTimerEvent& e) {
          (this->*work)(rounds_->roundAt(e.current_expected.toSec() - offset + 1e-3));
          timer.stop();
          timer.setPeriod(untilNext());
          timer.start();
        },
        true);
  }

  int teamSize() const { return static_cast<int>(options_.robots.size()); }

  /// Peer j's topics, <peer_prefix><j>/roam/*: on one master its namespace, across
  /// masters what roam_peer_sync or fkie master_sync make of them.
  void subscribeNeighbours(ros::NodeHandle& nh, const CommunicationGraph& graph) {
    for (const int j : graph.neighbours(options_.self)) {
      const std::string id = options_.robots[j];
      const std::string prefix = options_.peer_prefix + id + "/roam/";
      peer_subs_.push_back(nh.subscribe<roam::SemanticOctomap>(
          prefix + "map_out", 2, [this, id](const roam::SemanticOctomapConstPtr& m) { onPeerMap(id, *m); }));
      peer_subs_.push_back(nh.subscribe<roam::TeamPlanMessage>(
          prefix + "plan_out", 5, [this, id](const roam::TeamPlanMessageConstPtr& m) { onPeerPlan(id, *m); }));
      peer_subs_.push_back(nh.subscribe<roam::LedgerMessage>(
          prefix + "ledger_out", 5, [this, id](const roam::LedgerMessageConstPtr& m) { onPeerLedger(id, *m); }));
      peer_subs_.push_back(nh.subscribe<roam::RobotPoseMessage>(
          prefix + "pose_out", 5, [this, id](const roam::RobotPoseMessageConstPtr& m) { onPeerPose(id, *m); }));
    }
  }

  /// roam/AprilTagAligner's latched verdict; false again after a ~realign.
  void onAligned(const std_msgs::BoolConstPtr& msg) {
    if (msg->data == aligned_) return;
    aligned_ = msg->data;
    NODELET_INFO("%s", aligned_ ? "aligned to the world frame: sending and accepting maps and plans"
                                : "not aligned any more: sending and accepting nothing until aligned again");
  }

  // --- what the neighbours send ---------------------------------------------------------

  /// The sender's team index when the gate admits the message, counting its bytes.
  /// Before alignment every message is dropped: it is in a frame this robot cannot place.
  template <class M>
  std::optional<int> admit(const char* kind, const std::string& topic_robot, const M& msg, size_t limit) {
    const size_t bytes = wireBytes(msg);
    meter_->received(bytes, kind);
    if (!aligned_) {
      gate_->reject("not aligned");
      warnDropped(kind, topic_robot);
      return std::nullopt;
    }
    const std::optional<int> sender = gate_->admit(topic_robot, msg.robot_id, bytes, limit);
    if (!sender) warnDropped(kind, topic_robot);
    return sender;
  }

  /// Every drop is counted twice: in the gate (consensus_stats) and on /diagnostics per
  /// input "<kind> from <robot>", which also throttles the log per reason.
  void warnDropped(const char* kind, const std::string& topic_robot) {
    if (diagnostics_->dropped(std::string(kind) + " from " + topic_robot, gate_->lastKind()))
      NODELET_WARN("%s message on the topic of '%s' dropped: %s (%llu messages dropped so far)", kind,
                   topic_robot.c_str(), gate_->lastReason().c_str(),
                   static_cast<unsigned long long>(gate_->dropped()));
  }

  void rejectAdmitted(const char* kind, const std::string& topic_robot, const std::string& why) {
    gate_->reject(std::string("bad ") + kind);
    if (diagnostics_->dropped(std::string(kind) + " from " + topic_robot, why))
      NODELET_WARN("%s message from '%s' dropped: %s (%llu messages dropped so far)", kind, topic_robot.c_str(),
                   why.c_str(), static_cast<unsigned long long>(gate_->dropped()));
  }

  /// Plans and poses are in the shared world frame (Sec. 6.6.3); throws std::runtime_error.
  void checkFrame(const char* kind, const std_msgs::Header& header) const {
    if (header.frame_id != options_.world_frame)
      throw std::runtime_error(std::string("a ") + kind + " in frame '" + header.frame_id + "', expected '" +
                               options_.world_frame + "'");
  }

  /// Admits a peer message, then hands its sender to `use`, which throws
  /// std::exception for bad content: the message is then dropped and counted.
  template <class M, class F>
  void receive(const char* kind, const std::string& topic_robot, const M& msg, size_t limit, F&& use) {
    const std::optional<int> sender = admit(kind, topic_robot, msg, limit);
    if (!sender) return;
    try {
      use(*sender);
      diagnostics_->accepted(std::string(kind) + " from " + topic_robot);
    } catch (const std::exception& e) {
      rejectAdmitted(kind, topic_robot, e.what());
    }
  }

  void onPeerMap(const std::string& topic_robot, const roam::SemanticOctomap& msg) {
    receive("map", topic_robot, msg, options_.max_map_bytes, [&](int j) {
      checkMapMessage(msg, map_options_);
      const int64_t round = mapRoundFromMsg(msg, *rounds_);
      received_->receive(j, msg.map_version, round, msg.data.data(), msg.data.size(), msg.is_predicted);
    });
  }

  void onPeerPlan(const std::string& topic_robot, const roam::TeamPlanMessage& msg) {
    receive("plan", topic_robot, msg, options_.max_message_bytes, [&](int j) {
      checkFrame("plan", msg.header);
      planner_->receive(j, msg.round, planFromMsg(msg, teamSize(), options_.horizon));
    });
  }

  void onPeerLedger(const std::string& topic_robot, const roam::LedgerMessage& msg) {
    receive("ledger", topic_robot, msg, options_.max_message_bytes, [&](int j) {
      ledger_->merge(ledgerFromMsg(msg, teamSize()), clock());
      neighbour_mean_round_[j] = msg.team_mean_round;
      const auto& from = msg.full_map_from;
      if (std::find(from.begin(), from.end(), options_.robot_id) != from.end()) onFullMapRequest(topic_robot);
    });
  }

  /// A neighbour could not apply our last delta (it lost a message or restarted without
  /// resubscribing): the next map is full for everyone, as periodic full maps were.
  void onFullMapRequest(const std::string& robot) {
    if (clock() < full_map_requests_ignored_until_) return;
    ++full_map_requests_;
    if (log_throttle_.shouldLog("full map request " + robot))
      NODELET_INFO("'%s' asks for a full map (it missed one of our deltas): the next one is full", robot.c_str());
    sender_->restart();
  }

  void onPeerPose(const std::string& topic_robot, const roam::RobotPoseMessage& msg) {
    receive("pose", topic_robot, msg, options_.max_message_bytes, [&](int j) {
      checkFrame("pose", msg.header);
      team_poses_[j] = poseFromMsg(msg.pose);
      // The ground a teammate drove over is free (its camera looks ahead, not down).
      trail_->add(team_poses_[j]->translation().head<2>());
    });
  }

  // --- map consensus (Alg. 6) -----------------------------------------------------------

  /// At the start of every round: the exchanged map to the neighbours, as a delta of
  /// what they hold, stamped with the round.
  void onMapPublish(int64_t round) {
    const std::shared_ptr<const SharedSemanticMap> own = own_map_->map();
    if (!own || !aligned_) return;
    own->read([&](const SemanticOcTree& tree) { consensus_->exchangedMap(tree, *exchanged_); });
    const bool predicted = predict_ && round_mean_ && round_mean_->round() + 1 == round && everyoneHolds(*round_mean_);
    const MapMessage encoded = sender_->encode(*exchanged_, predicted ? round_mean_.get() : nullptr);
    predicted_maps_sent_ += encoded.predicted;
    roam::SemanticOctomap msg = mapToMsg(encoded, map_options_, options_.robot_id, *rounds_, round);
    msg.header.frame_id = options_.world_frame;
    meter_->sent(wireBytes(msg), "map");
    map_pub_.publish(msg);
    sent_round_ = round;
    // Ledgers sent before this full map arrived still ask for one: not again this round.
    if (!encoded.delta) full_map_requests_ignored_until_ = rounds_->start(round) + rounds_->integrateDelay();
  }

  /// ~map_integrate_delay into every round: the neighbours' maps of the round into the
  /// team map, paired with the one this robot sent for it (its neighbours pair theirs
  /// with that one; a robot that sent none this round takes none). The own tree is read
  /// under the mapper's read lock (the mapper waits for the integration, ~tens of ms on
  /// an office), the team map written under its write lock.
  void onMapIntegrate(int64_t round) {
    const std::shared_ptr<const SharedSemanticMap> own = own_map_->map();
    if (!own) return;
    NeighbourMapBuffer::RoundMaps maps = received_->takeRound(round);
    for (const auto& [j, other] : maps.other_round) {
      ++maps_of_other_rounds_;
      if (log_throttle_.shouldLog("round " + options_.robots[j]))
        NODELET_WARN("the map of '%s' for round %lld is left out of round %lld: it came after the round's "
                     "integration, or its clock is off (maps are paired by round; synchronise the robots' clocks)",
                     options_.robots[j].c_str(), static_cast<long long>(other), static_cast<long long>(round));
    }
    if (sent_round_ != round) maps.maps.clear();
    try {
      const ros::WallTime start = ros::WallTime::now();
      const MapIntegration result = own->read([&](const SemanticOcTree& tree) {
        MapIntegration r = consensus_->integrate(tree, sender_->receiversCopy(), maps.maps);
        team_map_->write([&](SemanticOcTree& team) { consensus_->teamMap(tree, team); });
        ++team_map_writes_;
        return r;
      });
      integrate_ms_ = (ros::WallTime::now() - start).toSec() * 1e3;
      for (const auto& [j, phi] : result.discrepancy) phi_[j] = Discrepancy{phi, clock()};
      updateRoundMean(round, maps.maps);
    } catch (const std::invalid_argument& e) {
      NODELET_ERROR("map integration failed, the team map stays: %s", e.what());
      round_mean_.reset();
      received_->setRoundMean(nullptr);
      return;
    }
    if (team_map_pub_.getNumSubscribers() == 0) return;
    roam::SemanticOctomap msg = team_map_->read([&](const SemanticOcTree& team) {
      MapMessage full;
      full.version = ++team_map_version_;
      full.payload = MapCodec::encode(team, MapEncodeOptions());
      return mapToMsg(full, map_options_, options_.robot_id);
    });
    msg.header.stamp = ros::Time::now();
    msg.header.frame_id = options_.world_frame;
    team_map_pub_.publish(msg);
  }

  /// Whether every other robot's last ledger said it holds this round's mean: one that
  /// missed a map of the round (a link to a third robot was down) could not read a delta
  /// against it and would ask for a full map every round the link stays down.
  bool everyoneHolds(const TeamMeanMap& mean) const {
    for (int j = 0; j < teamSize(); ++j)
      if (j != options_.self && neighbour_mean_round_[j] != static_cast<uint64_t>(mean.round())) return false;
    return true;
  }

  /// The base of the next round's predicted deltas, ours and our neighbours': the mean
  /// of every robot's map of this round, when this robot holds them all.
  void updateRoundMean(int64_t round, const std::vector<NeighbourMap>& maps) {
    round_mean_.reset();
    if (keep_round_means_ && sent_round_ == round && static_cast<int>(maps.size()) == teamSize() - 1) {
      const ros::WallTime start = ros::WallTime::now();
      std::vector<const SemanticOcTree*> team(teamSize(), nullptr);
      team[options_.self] = &sender_->receiversCopy();
      for (const NeighbourMap& m : maps) team[m.robot] = m.map;
      round_mean_ = std::make_shared<const TeamMeanMap>(round, team, map_options_);
      mean_ms_ = (ros::WallTime::now() - start).toSec() * 1e3;
    }
    received_->setRoundMean(round_mean_);
  }

  // --- ledger and planning rounds (Alg. 8, Alg. 7) --------------------------------------

  std::optional<Eigen::Isometry3d> lookUp(const std::string& target, const std::string& source) {
    try {
      return tf2::transformToEigen(tf_buffer_.lookupTransform(target, source, ros::Time(0)));
    } catch (const tf2::TransformException& e) {
      if (log_throttle_.shouldLog("tf " + source))
        NODELET_WARN("no transform from '%s' to '%s' yet: %s", source.c_str(), target.c_str(), e.what());
      return std::nullopt;
    }
  }

  /// Every t_p^pub: pose and ledger out (a heartbeat), then Alg. 8 lines 2-7; before
  /// alignment only the camera mount is looked up (the robot takes no part in rounds).
  void onLedger(const ros::WallTimerEvent&) {
    if (!mount_known_) {
      if (const std::optional<Eigen::Isometry3d> mount = lookUp(options_.base_frame, options_.camera_frame)) {
        exploration_.exploration.base_T_sensor = *mount;
        mount_known_ = true;
      }
    }
    if (!aligned_) return;
    const std::optional<Eigen::Isometry3d> pose = lookUp(options_.world_frame, options_.base_frame);
    if (pose) {
      team_poses_[options_.self] = *pose;
      trail_->add(pose->translation().head<2>());
      roam::RobotPoseMessage msg;
      msg.header.stamp = ros::Time::now();
      msg.header.frame_id = options_.world_frame;
      msg.robot_id = options_.robot_id;
      msg.pose = poseToMsg(*pose);
      meter_->sent(wireBytes(msg), "pose");
      pose_pub_.publish(msg);
    }
    roam::LedgerMessage ledger = ledgerToMsg(ledger_->publish(), options_.robot_id);
    for (int j : received_->awaitingFullMap()) ledger.full_map_from.push_back(options_.robots[j]);
    ledger.team_mean_round = round_mean_ && round_mean_->round() > 0 ? static_cast<uint64_t>(round_mean_->round()) : 0;
    ledger.header.stamp = ros::Time::now();
    meter_->sent(wireBytes(ledger), "ledger");
    ledger_pub_.publish(ledger);

    const double now = clock();
    if (!plan_finished_ && now - plan_sent_ > options_.plan_timeout) {
      NODELET_INFO("plan of round %llu not finished after %.0f s: ready for the next round",
                   static_cast<unsigned long long>(ledger_->round()), options_.plan_timeout);
      plan_finished_ = true;
    }
    if (!plan_finished_ && row_tracked_ && rowDone()) {
      NODELET_INFO("round %llu: most of what the own row would see has been seen: ready for the next round while "
                   "driving", static_cast<unsigned long long>(ledger_->round()));
      plan_finished_ = true;
    }
    // CHECKREADY (line 2) needs the robot's pose and sensor to plan from.
    const bool ready = plan_finished_ && pose && mount_known_ && own_map_->map();
    if (const uint64_t round = ledger_->update(ready, now)) startRound(round);
  }

  /// Whether the projected team map shows most of the ground the own row would see.
  bool rowDone() {
    return team_map_->read([&](const SemanticOcTree& team) {
      return row_progress_->done(trail_->applyTo(projectToGrid(team, projection_)));
    });
  }

  /// Alg. 7 line 1 on the team map.
  void startRound(uint64_t round) {
    std::vector<Eigen::Isometry3d> poses;
    for (const std::optional<Eigen::Isometry3d>& p : team_poses_)
      poses.push_back(p ? *p : *team_poses_[options_.self]);  // an unheard robot's row starts at ours
    const ros::WallTime start = ros::WallTime::now();
    const TeamPlan initial = team_map_->read([&](const SemanticOcTree& team) {
      prepareOn(team);
      return frontierTeamPlan(team, grid_, poses, pattern_, exploration_.exploration, options_.horizon,
                              options_.frontier_separation);
    });
    planner_->start(round, initial);
    NODELET_INFO("round %llu: initial team plan in %.0f ms, with %zu robots planning",
                 static_cast<unsigned long long>(round), (ros::WallTime::now() - start).toSec() * 1e3,
                 ledger_->participants(clock()).size());
    publishPlan();
    if (planner_->finished()) finishRound();
  }

  /// The round's grid (the projected team map plus the ground the team drove over) and
  /// the viewpoint objective on it, prepared on the team map as it is now.
  void prepareOn(const SemanticOcTree& team) {
    grid_ = trail_->applyTo(projectToGrid(team, projection_));
    if (options_.plan.iterations > 0) optimizer_->prepare(team, grid_);
    prepared_at_write_ = team_map_writes_;
  }

  /// Alg. 7 lines 3-19, one iteration per period; each plan goes out (line 20).
  void onPlanIteration(const ros::WallTimerEvent&) {
    // A round that alignment was lost in (~realign) waits, its plans unsent.
    if (!ledger_->planning() || !aligned_) return;
    if (!planner_->finished()) {
      const PlanIteration it = team_map_->read([&](const SemanticOcTree& team) {
        // The prepared objective holds pointers into the team map (PlanarSemanticMap;
        // Exp-3D casts its rays through the tree): after an integration rewrote the
        // map, during the k_p iterations of a round, they would point at freed nodes.
        if (prepared_at_write_ != team_map_writes_) prepareOn(team);
        return planner_->iterate(viewpointGradient(*optimizer_));
      });
      plan_disagreement_ = it.disagreement;
      publishPlan();
    }
    if (planner_->finished()) finishRound();
  }

  void publishPlan() {
    roam::TeamPlanMessage msg = planToMsg(planner_->plan(), options_.robot_id, planner_->round(), planner_->iteration());
    msg.header.stamp = ros::Time::now();
    msg.header.frame_id = options_.world_frame;
    meter_->sent(wireBytes(msg), "plan");
    plan_pub_.publish(msg);
  }

  /// k_p iterations done: the robot executes its own row (Sec. 6.6.1, A* between the
  /// viewpoints); where none leads anywhere it looks around on the spot.
  void finishRound() {
    ledger_->finishPlanning();
    const PlanarPose start = planarPoseOf(*team_poses_[options_.self]);
    std::vector<PlanarPose> poses = pathThroughViewpoints(grid_, start, planner_->ownTrajectory(), path_options_).poses;
    bool moves = false;
    for (const PlanarPose& p : poses) moves = moves || (p.position() - start.position()).norm() > map_options_.resolution;
    if (!moves) {
      poses.clear();
      for (int k = 1; k <= exploration_.look_around_steps; ++k)
        poses.push_back({start.x, start.y, wrapAngle(start.yaw + 2.0 * M_PI * k / exploration_.look_around_steps)});
    }
    const nav_msgs::Path path = toPathMsg(poses, options_.world_frame, ros::Time::now());
    last_path_stamp_ = path.header.stamp;
    row_tracked_ = moves;
    if (moves) {
      std::vector<Eigen::Isometry3d> cameras;
      for (const Eigen::Isometry3d& base : planner_->ownTrajectory()) cameras.push_back(base * exploration_.exploration.base_T_sensor);
      row_progress_->start(grid_, cameras);
    }
    plan_sent_ = clock();
    plan_finished_ = false;
    path_pub_.publish(path);
    NODELET_INFO("round %llu done: %s with %zu poses (%zu unknown ground cells in view)",
                 static_cast<unsigned long long>(planner_->round()),
                 moves ? "following the own row" : "nowhere to go, looking around", poses.size(),
                 moves ? row_progress_->initialUnknown() : size_t(0));
  }

  /// ~save_team_map: the team map (.ot, written atomically), as the mapper's save_map
  /// writes the robot's own.
  bool onSaveTeamMap(roam::SaveMap::Request& req, roam::SaveMap::Response& res) {
    const auto save = [this](const std::string& path) {
      size_t leaves = 0;
      const std::string bytes = team_map_->read([&](const SemanticOcTree& team) {
        leaves = team.getNumLeafNodes();
        return mapFileBytes(team);
      });
      writeFileAtomically(path, bytes);
      return leaves;
    };
    return answerSaveMap(getName(), "save_team_map", "of the team map", req.path, save, res);
  }

  /// A subscriber that (re)connects holds no copy of our map: a robot that joined or
  /// restarted, or one whose link came back after a cut (roam_peer_sync re-registered
  /// us on its master). The next map is full, so it need not ask for one (it refuses
  /// deltas after a gap).
  void onMapSubscriber(const ros::SingleSubscriberPublisher& peer) {
    NODELET_INFO("%s subscribed to our map: the next one is full", peer.getSubscriberName().c_str());
    sender_->restart();
  }

  void onFollowerStatus(const roam::FollowerStatusConstPtr& status) {
    if (!last_path_stamp_ || status->path_stamp != *last_path_stamp_) return;
    if (status->state == roam::FollowerStatus::REACHED || status->state == roam::FollowerStatus::BLOCKED) {
      plan_finished_ = true;
      last_path_stamp_.reset();
    } else if (status->state == roam::FollowerStatus::FOLLOWING && row_tracked_ && !plan_finished_ &&
               status->remaining_m > 0.0 && status->remaining_m < options_.row_ready_remaining) {
      // The next row is planned while this one's end is driven (the follower reports 0
      // left before it has a pose or while it backs off: that is no row's end).
      plan_finished_ = true;
      NODELET_INFO("round %llu: %.1f m of the own row left: ready for the next round while driving",
                   static_cast<unsigned long long>(ledger_->round()), status->remaining_m);
    }
  }

  // --- statistics -----------------------------------------------------------------------

  void onStats(const ros::WallTimerEvent&) {
    const double now = clock();
    diagnostic_msgs::DiagnosticStatus status;
    status.name = "roam_consensus: " + options_.robot_id;
    status.hardware_id = options_.robot_id;
    status.level = diagnostic_msgs::DiagnosticStatus::OK;
    status.message = !aligned_ ? "waiting for alignment"
                               : (ledger_->planning() ? "planning" : (plan_finished_ ? "ready" : "executing"));
    auto add = [&status](const std::string& key, const std::string& value) {
      diagnostic_msgs::KeyValue kv;
      kv.key = key;
      kv.value = value;
      status.values.push_back(kv);
    };
    // phi of (6.2): A_ij sum |h^j - h^i|^2 per neighbour at the last integration of its
    // map, when that was (a link that is down leaves it as it was), and their sum.
    double phi_map = 0.0;
    for (size_t j = 0; j < phi_.size(); ++j) {
      if (!phi_[j]) continue;
      add("phi_" + options_.robots[j], std::to_string(phi_[j]->phi));
      add("phi_" + options_.robots[j] + " stamp", std::to_string(phi_[j]->at));
      phi_map += phi_[j]->phi;
    }
    add("phi_map", std::to_string(phi_map));
    add("aligned", aligned_ ? "true" : "false");
    add("map_integrations", std::to_string(consensus_->iterations()));
    add("map_integrate_ms", std::to_string(integrate_ms_));
    add("maps_of_other_rounds", std::to_string(maps_of_other_rounds_));
    add("full_map_requests", std::to_string(full_map_requests_));
    add("map_messages_predicted", std::to_string(predicted_maps_sent_));
    add("map_mean_ms", std::to_string(mean_ms_));
    add("bytes_sent", std::to_string(meter_->sentBytes()));
    add("bytes_received", std::to_string(meter_->receivedBytes()));
    add("bytes_sent_per_s", std::to_string(meter_->sentPerSecond(now)));
    add("bytes_received_per_s", std::to_string(meter_->receivedPerSecond(now)));
    for (const auto& [kind, bytes] : meter_->sentByKind())
      add("bytes_sent_per_s " + kind, std::to_string(meter_->sentPerSecond(kind, now)));
    for (const auto& [kind, bytes] : meter_->receivedByKind())
      add("bytes_received_per_s " + kind, std::to_string(meter_->receivedPerSecond(kind, now)));
    add("messages_dropped", std::to_string(gate_->dropped()));
    for (const auto& [kind, count] : gate_->droppedByKind()) add("dropped " + kind, std::to_string(count));
    add("round", std::to_string(ledger_->round()));
    add("plan_iteration", std::to_string(planner_->iteration()));
    add("plan_disagreement", std::to_string(plan_disagreement_));
    diagnostic_msgs::DiagnosticArray array;
    array.header.stamp = ros::Time::now();
    array.status.push_back(status);
    stats_pub_.publish(array);
  }

  // parameters
  ConsensusNodeOptions options_;
  std::string map_topic_;  ///< the mapper's (its own observations)
  SemanticOcTreeOptions map_options_;
  GridProjectionOptions projection_;
  ExplorationSupervisorOptions exploration_;
  SensorPattern pattern_;
  ViewpointPathOptions path_options_;

  // the library (all callbacks run on the nodelet's single-threaded queue)
  std::unique_ptr<MessageGate> gate_;
  std::unique_ptr<MapConsensus> consensus_;
  std::unique_ptr<MapSender> sender_;
  std::unique_ptr<MapRounds> rounds_;
  std::unique_ptr<NeighbourMapBuffer> received_;
  std::unique_ptr<SemanticOcTree> exchanged_;
  std::unique_ptr<TeamPlanConsensus> planner_;
  std::unique_ptr<Ledger> ledger_;
  std::unique_ptr<BandwidthMeter> meter_;
  std::unique_ptr<ViewpointOptimizer> optimizer_;
  std::unique_ptr<RobotTrail> trail_;

  // state
  std::shared_ptr<SharedSemanticMap> team_map_;
  std::string team_map_name_;
  uint64_t team_map_version_ = 0;
  std::vector<std::optional<Eigen::Isometry3d>> team_poses_;  ///< last known, team order
  struct Discrepancy {
    double phi;
    double at;  ///< [s] wall time of the integration
  };
  std::vector<std::optional<Discrepancy>> phi_;  ///< per neighbour, at the last integration of its map
  OccupancyGrid2D grid_;                                      ///< the round's projected team map
  bool mount_known_ = false;
  bool plan_finished_ = true;  ///< not started counts as finished: ready for the first round
  double plan_sent_ = 0.0;
  double plan_disagreement_ = 0.0;
  double integrate_ms_ = 0.0;  ///< the last integration and team map, under the mapper's read lock
  std::optional<int64_t> sent_round_;   ///< the last round this robot sent its map for
  uint64_t maps_of_other_rounds_ = 0;  ///< neighbour maps left out: they missed their round
  uint64_t full_map_requests_ = 0;     ///< neighbours' requests for a full map honoured
  uint64_t predicted_maps_sent_ = 0;   ///< map messages sent as deltas against the round's team mean
  bool keep_round_means_ = false;      ///< the complete graph with eps_m = 1: neighbours may predict
  bool predict_ = false;               ///< and ~map_predicted_deltas: this robot does
  /// The team's mean map of the last round that held every robot's map (TeamMeanMap).
  std::shared_ptr<const TeamMeanMap> round_mean_;
  std::vector<uint64_t> neighbour_mean_round_;  ///< per robot: the team mean its last ledger said it holds
  double mean_ms_ = 0.0;               ///< computing the last round's mean
  double full_map_requests_ignored_until_ = 0.0;  ///< [s, clock()] the round of our last full map is integrated
  std::optional<ros::Time> last_path_stamp_;
  std::unique_ptr<RowProgress> row_progress_;
  bool row_tracked_ = false;  ///< a row is being driven (not looking around)
  bool aligned_ = true;       ///< the world frame is known (always, without ~wait_for_alignment)
  ReasonThrottle log_throttle_{5.0};
  std::unique_ptr<InputDiagnostics> diagnostics_;

  // ROS
  std::unique_ptr<SemanticMapSource> own_map_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher map_pub_, plan_pub_, ledger_pub_, pose_pub_, team_map_pub_, path_pub_, stats_pub_;
  std::vector<ros::Subscriber> peer_subs_;
  ros::Subscriber status_sub_, alignment_sub_;
  ros::ServiceServer save_team_map_srv_;
  uint64_t team_map_writes_ = 0;    ///< integrations written into the team map
  uint64_t prepared_at_write_ = 0;  ///< team_map_writes_ when optimizer_ and grid_ were prepared
  ros::WallTimer map_publish_timer_, map_integrate_timer_, ledger_timer_, iteration_timer_, stats_timer_;
};

}  // namespace roam

PLUGINLIB_EXPORT_CLASS(roam::ConsensusNodelet, nodelet::Nodelet)
