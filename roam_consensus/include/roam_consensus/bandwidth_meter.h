#ifndef ROAM_CONSENSUS_BANDWIDTH_METER_H
#define ROAM_CONSENSUS_BANDWIDTH_METER_H

#include <cstddef>
#include <cstdint>

namespace roam {

/// Bytes a robot sends and receives (the bandwidth metric, Sec. 6.6.2), as
/// totals and as mean rates since the meter started.
class BandwidthMeter {
 public:
  /// `start`: [s] any monotonic clock, the same for the queries.
  explicit BandwidthMeter(double start) : start_(start) {}

  void sent(size_t bytes) { sent_ += bytes; }
  void received(size_t bytes) { received_ += bytes; }
  uint64_t sentBytes() const { return sent_; }
  uint64_t receivedBytes() const { return received_; }
  /// [B/s] mean since the start; 0 before any time passed.
  double sentPerSecond(double now) const { return rate(sent_, now); }
  double receivedPerSecond(double now) const { return rate(received_, now); }

 private:
  double rate(uint64_t bytes, double now) const { return now > start_ ? bytes / (now - start_) : 0.0; }

  double start_;
  uint64_t sent_ = 0, received_ = 0;
};

}  // namespace roam

#endif
