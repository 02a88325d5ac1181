#ifndef ROAM_SIM_RECENT_METRICS_RECORDS_H
#define ROAM_SIM_RECENT_METRICS_RECORDS_H

#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "roam_sim/metrics_csv.h"

namespace roam {
namespace sim {

/// The newest evaluations of a run, for writing as CSV on request (roam/GroundTruthMetrics
/// ~write_csv): bounded, because a node scoring three robots every 5 s would otherwise grow
/// by ~0.4 MB an hour for as long as it runs (MetricsCsvLog keeps every evaluation on disk).
class RecentMetricsRecords {
 public:
  /// Keeps at most `capacity` records; throws std::invalid_argument for 0.
  explicit RecentMetricsRecords(std::size_t capacity);

  /// Adds the newest record, dropping the oldest when full.
  void add(MetricsRecord record);
  /// The kept records, oldest first.
  std::vector<MetricsRecord> records() const { return {records_.begin(), records_.end()}; }
  /// How many older records were dropped so far.
  uint64_t dropped() const { return dropped_; }
  std::size_t capacity() const { return capacity_; }

 private:
  std::size_t capacity_;
  std::deque<MetricsRecord> records_;
  uint64_t dropped_ = 0;
};

}  // namespace sim
}  // namespace roam

#endif
