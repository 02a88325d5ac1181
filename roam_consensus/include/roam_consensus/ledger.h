#ifndef ROAM_CONSENSUS_LEDGER_H
#define ROAM_CONSENSUS_LEDGER_H

#include <cstdint>
#include <vector>

namespace roam {

/// Where a robot stands with respect to planning rounds.
enum class LedgerStatus : uint8_t {
  kBusy = 0,      ///< executing its last plan (or not started): not ready
  kReady = 1,     ///< finished its last plan, waiting for a round
  kPlanning = 2,  ///< running Alg. 7 for its round
};

/// One robot's entry of the ledger. Only that robot writes it; the others relay it.
struct LedgerEntry {
  /// The writer's incarnation (its start time, say): a restarted robot's entries win
  /// over those of its earlier life, whatever their sequence.
  uint64_t epoch = 0;
  /// Increases with every change and every publication of the writer.
  uint64_t sequence = 0;
  /// The round the robot is ready for, is planning, or last planned (busy).
  uint64_t round = 0;
  LedgerStatus status = LedgerStatus::kBusy;

  bool newerThan(const LedgerEntry& other) const {
    return epoch > other.epoch || (epoch == other.epoch && sequence > other.sequence);
  }
  bool operator==(const LedgerEntry& o) const {
    return epoch == o.epoch && sequence == o.sequence && round == o.round && status == o.status;
  }
};

/// Table 6.1 and the timeout of DESIGN §3.
struct LedgerOptions {
  double ready_fraction = 0.4;  ///< thresh_p: the share of live robots ready before a round starts
  /// [s] A robot not heard of (directly or relayed) for longer is not ready and not
  /// counted: 5 x t_p^pub.
  double silence_timeout = 5.0;

  /// Throws std::invalid_argument unless 0 < ready_fraction <= 1 and the timeout is positive.
  void validate() const;
};

/// Distributed ledger synchronisation (Alg. 8) without last-writer-wins. Alg. 8
/// line 1 replaces the whole ledger by the incoming one, so a stale or reordered
/// message can undo what a robot said about itself. Here each robot's entry carries its
/// writer's (epoch, sequence) and a planning round; merge() keeps, per robot, the newer
/// entry (idempotent and order-free: duplicated, reordered and relayed ledgers give the
/// same result). A robot heard of within silence_timeout is live; the others are
/// treated as not ready and left out of MEAN (line 4), so a dead robot never holds up a
/// round and a team whose other robots all died plans alone.
///
/// Rounds: a robot that finished its plan (CHECKREADY) becomes ready for the team's
/// next round -- one after its own last round, or the round a live robot is already
/// ready for or planning if that is later (a late joiner catches up) -- and starts
/// planning it (STARTPLANNING) once ready_fraction of the live robots are ready for or
/// planning that round (a planning robot keeps counting, line 7).
class Ledger {
 public:
  /// Every robot counts as heard at `now` (so the first round waits up to the timeout
  /// for robots not heard yet). Throws std::invalid_argument for bad options or a robot
  /// outside the team.
  Ledger(const LedgerOptions& options, int team_size, int self, uint64_t epoch, double now);

  /// Alg. 8 line 1: an incoming ledger (one entry per robot, team order), entry by
  /// entry. This robot's own entry is never taken from others. Throws
  /// std::invalid_argument for a ledger of another team size.
  void merge(const std::vector<LedgerEntry>& incoming, double now);

  /// Alg. 8 lines 2-7. `finished_previous_plan`: CHECKREADY's condition (the robot has
  /// executed its last plan). Returns the round to start planning (STARTPLANNING), or 0.
  uint64_t update(bool finished_previous_plan, double now);
  /// The round's k_p iterations are done: the robot executes its plan (busy).
  void finishPlanning();

  /// The ledger to send every t_p^pub (counts as a heartbeat: the own sequence grows).
  std::vector<LedgerEntry> publish();

  bool live(int robot, double now) const;
  /// The live robots ready for or planning this robot's round (whose plans it may
  /// expect), this robot included when it is.
  std::vector<int> participants(double now) const;

  const std::vector<LedgerEntry>& entries() const { return entries_; }
  bool planning() const { return entries_[self_].status == LedgerStatus::kPlanning; }
  uint64_t round() const { return entries_[self_].round; }

 private:
  void set(uint64_t round, LedgerStatus status);

  LedgerOptions options_;
  int self_;
  std::vector<LedgerEntry> entries_;
  std::vector<double> heard_;  ///< when each robot's entry last advanced
};

}  // namespace roam

#endif
