#ifndef ROAM_CONSENSUS_BANDWIDTH_METER_H
#define ROAM_CONSENSUS_BANDWIDTH_METER_H

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

namespace roam {

/// Bytes a robot sends and receives (the bandwidth metric, Sec. 6.6.2), as
/// totals and as mean rates since the meter started, in all and per kind of message
/// ("map", "plan", "ledger", "pose": what the link's budget goes to).
class BandwidthMeter {
 public:
  /// `start`: [s] any monotonic clock, the same for the queries.
  explicit BandwidthMeter(double start) : start_(start) {}

  void sent(size_t bytes, const std::string& kind) {
    sent_ += bytes;
    sent_by_kind_[kind] += bytes;
  }
  void received(size_t bytes, const std::string& kind) {
    received_ += bytes;
    received_by_kind_[kind] += bytes;
  }
  uint64_t sentBytes() const { return sent_; }
  uint64_t receivedBytes() const { return received_; }
  /// [B/s] mean since the start; 0 before any time passed.
  double sentPerSecond(double now) const { return rate(sent_, now); }
  double receivedPerSecond(double now) const { return rate(received_, now); }
  /// [B/s] of one kind, 0 for a kind never counted.
  double sentPerSecond(const std::string& kind, double now) const { return rate(of(sent_by_kind_, kind), now); }
  double receivedPerSecond(const std::string& kind, double now) const {
    return rate(of(received_by_kind_, kind), now);
  }
  /// The kinds counted so far, sent or received, in order.
  const std::map<std::string, uint64_t>& sentByKind() const { return sent_by_kind_; }
  const std::map<std::string, uint64_t>& receivedByKind() const { return received_by_kind_; }

 private:
  double rate(uint64_t bytes, double now) const { return now > start_ ? bytes / (now - start_) : 0.0; }
  static uint64_t of(const std::map<std::string, uint64_t>& counts, const std::string& kind) {
    const auto it = counts.find(kind);
    return it == counts.end() ? 0 : it->second;
  }

  double start_;
  uint64_t sent_ = 0, received_ = 0;
  std::map<std::string, uint64_t> sent_by_kind_, received_by_kind_;
};

}  // namespace roam

#endif
