#include "roam_consensus/ledger.h"

#include <algorithm>
#include <stdexcept>

namespace roam {

void LedgerOptions::validate() const {
  if (!(ready_fraction > 0.0 && ready_fraction <= 1.0))
    throw std::invalid_argument("LedgerOptions: ready_fraction (thresh_p) must be in (0, 1]");
  if (!(silence_timeout > 0.0)) throw std::invalid_argument("LedgerOptions: silence_timeout must be positive");
}

Ledger::Ledger(const LedgerOptions& options, int team_size, int self, uint64_t epoch, double now)
    : options_(options), self_(self), entries_(team_size > 0 ? team_size : 0), heard_(entries_.size(), now) {
  options.validate();
  if (self < 0 || self >= team_size) throw std::invalid_argument("Ledger: robot outside the team");
  entries_[self].epoch = epoch;
}

void Ledger::merge(const std::vector<LedgerEntry>& incoming, double now) {
  if (incoming.size() != entries_.size()) throw std::invalid_argument("Ledger::merge: a ledger of another team");
  for (size_t j = 0; j < entries_.size(); ++j)
    if (static_cast<int>(j) != self_ && incoming[j].newerThan(entries_[j])) {
      entries_[j] = incoming[j];
      heard_[j] = now;
    }
}

void Ledger::set(uint64_t round, LedgerStatus status) {
  LedgerEntry& me = entries_[self_];
  if (me.round == round && me.status == status) return;
  me.round = round;
  me.status = status;
  ++me.sequence;
}

bool Ledger::live(int robot, double now) const {
  return robot == self_ || now - heard_.at(robot) <= options_.silence_timeout;
}

uint64_t Ledger::update(bool finished_previous_plan, double now) {
  const LedgerEntry& me = entries_[self_];
  if (me.status == LedgerStatus::kPlanning) return 0;  // line 7: ISPLANNING() stays 1
  if (!finished_previous_plan) {
    set(me.round, LedgerStatus::kBusy);
    return 0;
  }
  // Line 3, ready for the team's next round.
  uint64_t next = me.status == LedgerStatus::kBusy ? me.round + 1 : me.round;
  for (size_t j = 0; j < entries_.size(); ++j) {
    const LedgerEntry& e = entries_[j];
    if (static_cast<int>(j) == self_ || !live(static_cast<int>(j), now)) continue;
    next = std::max(next, e.status == LedgerStatus::kBusy ? e.round + 1 : e.round);
  }
  set(next, LedgerStatus::kReady);
  // Line 4: MEAN over the live robots.
  int live_robots = 0, ready = 0;
  for (size_t j = 0; j < entries_.size(); ++j) {
    if (!live(static_cast<int>(j), now)) continue;
    ++live_robots;
    const LedgerEntry& e = entries_[j];
    if (e.round == next && e.status != LedgerStatus::kBusy) ++ready;
  }
  if (ready < options_.ready_fraction * live_robots) return 0;
  set(next, LedgerStatus::kPlanning);  // line 5
  return next;
}

void Ledger::finishPlanning() { set(entries_[self_].round, LedgerStatus::kBusy); }

std::vector<LedgerEntry> Ledger::publish() {
  ++entries_[self_].sequence;
  return entries_;
}

std::vector<int> Ledger::participants(double now) const {
  std::vector<int> out;
  const uint64_t round = entries_[self_].round;
  for (size_t j = 0; j < entries_.size(); ++j) {
    const LedgerEntry& e = entries_[j];
    if (live(static_cast<int>(j), now) && e.round == round && e.status != LedgerStatus::kBusy)
      out.push_back(static_cast<int>(j));
  }
  return out;
}

}  // namespace roam
