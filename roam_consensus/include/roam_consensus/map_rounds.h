#ifndef ROAM_CONSENSUS_MAP_ROUNDS_H
#define ROAM_CONSENSUS_MAP_ROUNDS_H

#include <cstdint>
#include <optional>

namespace roam {

/// The rounds of map consensus on the robots' clocks. The consensus step of Alg. 6
/// (line 4) keeps the team's sum of evidence only when both ends of an edge take the
/// same pair of maps: robot i adds eps A_ij (h^j - h^i) and robot j eps A_ij (h^i - h^j).
/// With free-running timers every robot pairs its current state with whatever its
/// neighbours sent last, and each integration changes the sum: two robots alternating
/// with eps_m = 1 end with a third of one robot's evidence lost (bench_consensus).
/// So every robot sends its map at the start of round r (time r t_m^pub, stamped with
/// it) and integrates, integrate_delay later, the round-r maps of its neighbours with
/// the round-r map it sent itself. The robots' clocks must agree to well within
/// integrate_delay (chrony or NTP, as tf between robots needs anyway).
class MapRounds {
 public:
  /// t_m^pub and the delay of the integration after a round's start, in
  /// (0, period); throws std::invalid_argument.
  MapRounds(double period, double integrate_delay);

  double period() const { return period_; }
  double integrateDelay() const { return integrate_delay_; }
  /// The round running at time t [s].
  int64_t roundAt(double t) const;
  /// When round r starts: its maps' stamp.
  double start(int64_t round) const { return static_cast<double>(round) * period_; }
  /// The round whose start `stamp` is (to within 1 ms), or nothing: the sender's
  /// t_m^pub differs, or it does not send in rounds.
  std::optional<int64_t> roundOfStamp(double stamp) const;

 private:
  double period_, integrate_delay_;
};

}  // namespace roam

#endif
