#include "roam_sim/recent_metrics_records.h"

#include <stdexcept>
#include <utility>

namespace roam {
namespace sim {

RecentMetricsRecords::RecentMetricsRecords(std::size_t capacity) : capacity_(capacity) {
  if (capacity == 0) throw std::invalid_argument("RecentMetricsRecords: capacity must be at least 1");
}

void RecentMetricsRecords::add(MetricsRecord record) {
  records_.push_back(std::move(record));
  if (records_.size() > capacity_) {
    records_.pop_front();
    ++dropped_;
  }
}

}  // namespace sim
}  // namespace roam
