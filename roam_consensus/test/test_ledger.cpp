// The planning ledger (Alg. 8 with per-robot entries and timeouts) in a simulated team:
// robots that die, join late, and messages duplicated, reordered and lost.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <random>
#include <set>

#include "roam_consensus/communication_graph.h"
#include "roam_consensus/ledger.h"

namespace roam {
namespace {

/// A team running the ledger on simulated time: every robot publishes every t_p^pub
/// (1 s) to its neighbours, plans for `plan_seconds` when a round starts (k_p
/// iterations) and then executes its plan for `execute_seconds`.
class LedgerSimulation {
 public:
  struct Link {
    double drop = 0.0;           ///< probability a message is lost
    int copies = 1;              ///< each message delivered this many times
    double max_delay = 0.05;     ///< [s] uniform delay of each copy (reorders when > 1 s)
  };

  LedgerSimulation(const CommunicationGraph& graph, Link link, uint32_t seed = 1)
      : graph_(graph), link_(link), rng_(seed), robots_(graph.size()) {}

  /// Robot i boots now (again, with a new epoch, if it ran before).
  void boot(int i) {
    Robot& r = robots_[i];
    r.ledger = std::make_unique<Ledger>(LedgerOptions(), graph_.size(), i, ++epochs_, now_);
    r.alive = true;
    r.state = Robot::kIdle;
    r.next_publish = now_ + 0.1 * i;
  }
  void kill(int i) { robots_[i].alive = false; }

  void run(double seconds) {
    const double end = now_ + seconds;
    for (; now_ < end; now_ += 0.1) {
      deliver();
      for (int i = 0; i < graph_.size(); ++i) step(i);
    }
  }

  /// Rounds robot i started, with their start times.
  const std::map<uint64_t, double>& started(int i) const { return robots_[i].started; }
  const std::map<uint64_t, double>& finished(int i) const { return robots_[i].finished; }
  const Ledger& ledger(int i) const { return *robots_[i].ledger; }
  double now() const { return now_; }

 private:
  struct Robot {
    enum State { kIdle, kPlanning, kExecuting } state = kIdle;
    std::unique_ptr<Ledger> ledger;
    bool alive = false;
    double until = 0.0, next_publish = 0.0;
    uint64_t last_round = 0;
    std::map<uint64_t, double> started, finished;
  };
  struct Message {
    double at;
    int to;
    std::vector<LedgerEntry> ledger;
  };

  void step(int i) {
    Robot& r = robots_[i];
    if (!r.alive) return;
    if (r.state == Robot::kPlanning && now_ >= r.until) {
      r.ledger->finishPlanning();
      r.finished[r.last_round] = now_;
      r.state = Robot::kExecuting;
      r.until = now_ + execute_seconds_;
    }
    if (r.state == Robot::kExecuting && now_ >= r.until) r.state = Robot::kIdle;
    const uint64_t round = r.ledger->update(r.state == Robot::kIdle, now_);
    if (round) {
      EXPECT_GT(round, r.last_round) << "robot " << i << " went back to round " << round;
      r.last_round = round;
      r.started[round] = now_;
      r.state = Robot::kPlanning;
      r.until = now_ + plan_seconds_;
    }
    if (now_ >= r.next_publish) {
      r.next_publish += 1.0;
      const std::vector<LedgerEntry> ledger = r.ledger->publish();
      std::uniform_real_distribution<double> u(0.0, 1.0);
      for (int j : graph_.neighbours(i))
        for (int c = 0; c < link_.copies; ++c)
          if (u(rng_) >= link_.drop) queue_.push_back({now_ + link_.max_delay * u(rng_), j, ledger});
    }
  }

  void deliver() {
    for (size_t k = 0; k < queue_.size();) {
      if (queue_[k].at <= now_) {
        Robot& r = robots_[queue_[k].to];
        if (r.alive) r.ledger->merge(queue_[k].ledger, now_);
        queue_[k] = std::move(queue_.back());  // delivery order is shuffled as well
        queue_.pop_back();
      } else {
        ++k;
      }
    }
  }

  CommunicationGraph graph_;
  Link link_;
  std::mt19937 rng_;
  std::vector<Robot> robots_;
  std::vector<Message> queue_;
  double now_ = 0.0;
  uint64_t epochs_ = 0;
  const double plan_seconds_ = 2.0, execute_seconds_ = 6.0;
};

/// Rounds started in [from, to) by robot i.
std::vector<uint64_t> roundsBetween(const LedgerSimulation& sim, int i, double from, double to) {
  std::vector<uint64_t> rounds;
  for (const auto& [round, at] : sim.started(i))
    if (at >= from && at < to) rounds.push_back(round);
  return rounds;
}

TEST(Ledger, ATeamStartsAndFinishesTheSameRounds) {
  LedgerSimulation sim(CommunicationGraph::make(Topology::kFull, 3), {});
  for (int i = 0; i < 3; ++i) sim.boot(i);
  sim.run(100.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GE(sim.started(i).size(), 8u) << "robot " << i;
    EXPECT_GE(sim.finished(i).size(), sim.started(i).size() - 1);
  }
  // Every robot plans every round, within a second or two of the others.
  EXPECT_EQ(sim.started(0).size(), sim.started(1).size());
  for (const auto& [round, at] : sim.started(0))
    for (int i = 1; i < 3; ++i) {
      ASSERT_EQ(sim.started(i).count(round), 1u) << "round " << round;
      EXPECT_NEAR(sim.started(i).at(round), at, 2.0);
    }
}

TEST(Ledger, DeadRobotsNeverHoldUpARound) {
  // Two of three robots die: the survivor (1/3 < thresh_p of the whole team) plans alone
  // once the timeout has passed.
  LedgerSimulation sim(CommunicationGraph::make(Topology::kFull, 3), {});
  for (int i = 0; i < 3; ++i) sim.boot(i);
  sim.run(30.0);
  sim.kill(1);
  sim.kill(2);
  const uint64_t before = sim.ledger(0).round();
  sim.run(60.0);
  const std::vector<uint64_t> later = roundsBetween(sim, 0, 40.0, 90.0);
  EXPECT_GE(later.size(), 4u);
  EXPECT_GT(sim.ledger(0).round(), before + 3);
  EXPECT_FALSE(sim.ledger(0).live(1, sim.now()));
  EXPECT_FALSE(sim.ledger(0).live(2, sim.now()));
}

TEST(Ledger, ARobotThatJoinsLateCatchesUpWithTheTeamsRounds) {
  LedgerSimulation sim(CommunicationGraph::make(Topology::kRing, 4), {});
  for (int i = 0; i < 3; ++i) sim.boot(i);  // robot 3 is not there yet
  sim.run(40.0);
  EXPECT_GE(sim.started(0).size(), 3u);  // the three started without it
  sim.boot(3);
  sim.run(60.0);
  // Robot 3 skips the rounds it missed and plans the team's rounds with it.
  const std::vector<uint64_t> joined = roundsBetween(sim, 3, 0.0, 100.0);
  ASSERT_GE(joined.size(), 4u);
  EXPECT_GT(joined.front(), 2u);
  for (uint64_t round : roundsBetween(sim, 3, 60.0, 100.0)) {
    ASSERT_EQ(sim.started(0).count(round), 1u) << "round " << round;
    EXPECT_NEAR(sim.started(0).at(round), sim.started(3).at(round), 3.0);
  }
}

TEST(Ledger, DuplicatedReorderedAndLostMessagesStillStartAndFinishRounds) {
  LedgerSimulation::Link bad;
  bad.drop = 0.2;
  bad.copies = 2;
  bad.max_delay = 2.5;  // older ledgers regularly arrive after newer ones
  LedgerSimulation sim(CommunicationGraph::make(Topology::kLine, 4), bad, 9);
  for (int i = 0; i < 4; ++i) sim.boot(i);
  sim.run(150.0);  // (rounds never go back: checked at every start)
  for (int i = 0; i < 4; ++i) {
    EXPECT_GE(sim.started(i).size(), 8u) << "robot " << i;
    EXPECT_GE(sim.finished(i).size(), sim.started(i).size() - 1);
  }
  // Most rounds are planned by the whole team.
  size_t shared = 0;
  for (const auto& [round, at] : sim.started(0)) {
    bool all = true;
    for (int i = 1; i < 4; ++i) all = all && sim.started(i).count(round);
    shared += all;
  }
  EXPECT_GE(shared, sim.started(0).size() / 2);
}

TEST(Ledger, MergeKeepsTheNewerEntryPerRobot) {
  Ledger a(LedgerOptions(), 3, 0, 10, 0.0), b(LedgerOptions(), 3, 1, 20, 0.0);
  b.update(true, 0.0);
  const std::vector<LedgerEntry> newer = b.publish();
  const std::vector<LedgerEntry> older = [&] {
    std::vector<LedgerEntry> l = newer;
    l[1].sequence -= 1;
    l[1].status = LedgerStatus::kBusy;
    return l;
  }();
  a.merge(newer, 1.0);
  a.merge(older, 1.5);  // late and stale
  a.merge(newer, 2.0);  // duplicate
  EXPECT_EQ(a.entries()[1], newer[1]);
  // Others' word about robot 0 never overrides robot 0's own entry.
  std::vector<LedgerEntry> forged = newer;
  forged[0] = {10, 99, 7, LedgerStatus::kPlanning};
  a.merge(forged, 2.0);
  EXPECT_EQ(a.entries()[0].sequence, 0u);
  // A restarted robot (new epoch) wins over its earlier life's higher sequence.
  Ledger b2(LedgerOptions(), 3, 1, 21, 3.0);
  a.merge(b2.publish(), 3.0);
  EXPECT_EQ(a.entries()[1].epoch, 21u);
  // Silence: robot 1 was last heard at 3 s, robot 2 never (counted from construction).
  EXPECT_TRUE(a.live(1, 7.9));
  EXPECT_FALSE(a.live(1, 8.1));
  EXPECT_FALSE(a.live(2, 5.1));
  EXPECT_TRUE(a.live(0, 1e9));
  EXPECT_THROW(a.merge(std::vector<LedgerEntry>(2), 0.0), std::invalid_argument);
  LedgerOptions bad;
  bad.ready_fraction = 0.0;
  EXPECT_THROW(Ledger(bad, 3, 0, 1, 0.0), std::invalid_argument);
}

TEST(Ledger, StartsOnlyWhenEnoughLiveRobotsAreReady) {
  // thresh_p = 0.4 of three live robots: one ready robot waits, two start.
  Ledger a(LedgerOptions(), 3, 0, 1, 0.0), b(LedgerOptions(), 3, 1, 2, 0.0), c(LedgerOptions(), 3, 2, 3, 0.0);
  c.update(false, 0.0);
  a.merge(c.publish(), 0.5);
  EXPECT_EQ(a.update(true, 1.0), 0u);
  EXPECT_EQ(a.entries()[0].status, LedgerStatus::kReady);
  b.merge(a.publish(), 1.0);
  EXPECT_EQ(b.update(true, 1.0), 1u);  // a and b ready for round 1: 2/3 >= 0.4
  EXPECT_TRUE(b.planning());
  a.merge(b.publish(), 1.2);
  EXPECT_EQ(a.update(true, 1.2), 1u);
  EXPECT_EQ(a.participants(1.2), (std::vector<int>{0, 1}));
  EXPECT_EQ(a.update(true, 1.3), 0u);  // already planning
  a.finishPlanning();
  EXPECT_EQ(a.update(false, 5.0), 0u);
  EXPECT_EQ(a.round(), 1u);
}

}  // namespace
}  // namespace roam
