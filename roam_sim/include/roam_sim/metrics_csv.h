#ifndef ROAM_SIM_METRICS_CSV_H
#define ROAM_SIM_METRICS_CSV_H

// Ground-truth evaluations as CSV, one row per evaluated map and class, so a run's
// coverage and per-class precision / recall over time load straight into a table
// (pandas, a spreadsheet) for the plots of the dissertation (Fig. 4.8b, Sec. 6.6.2).

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "roam_sim/ground_truth_metrics.h"
#include "semantic_octomap/class_palette.h"

namespace roam {
namespace sim {

/// One evaluation of one robot's map.
struct MetricsRecord {
  double stamp = 0.0;  ///< [s] the map's stamp
  std::string robot_id;
  uint64_t map_version = 0;
  double resolution = 0.0;     ///< [m] of the map
  double evaluation_ms = 0.0;  ///< wall time of decoding and evaluating it
  MapMetrics metrics;
};

/// The header line, ending in '\n'. Columns:
///   stamp, robot_id, map_version, resolution, volume_coverage, ground_coverage,
///   normalised_entropy, observable_voxels, known_voxels, surface_voxels,
///   ground_columns, covered_columns, evaluation_ms   (the map's; repeated on its rows)
///   class_id, class_name, true_positives, predicted, actual, precision, recall, recalled
std::string metricsCsvHeader();

/// The rows of one record: one per entry of metrics.classes, class_name from `palette`
/// (empty for an id it lacks); a record without classes gets one row with the class
/// columns empty. Every row ends in '\n'; a field holding a comma or a quote is quoted.
std::string metricsCsvRows(const MetricsRecord& record, const ClassPalette& palette);

/// Writes the header and the rows of `records` to `path` (via `<path>.tmp`, renamed, so
/// that a reader never sees half a file). Throws std::runtime_error when it cannot.
void writeMetricsCsv(const std::string& path, const std::vector<MetricsRecord>& records, const ClassPalette& palette);

/// A CSV file that grows by one record at a time and is flushed after each, so a run
/// that is killed keeps every evaluation made so far.
class MetricsCsvLog {
 public:
  /// Opens `path` for appending. A new or empty file gets the header; an existing file
  /// must start with the same header. Throws std::runtime_error otherwise or when the
  /// file cannot be opened.
  MetricsCsvLog(const std::string& path, ClassPalette palette);
  /// Throws std::runtime_error when the rows cannot be written.
  void append(const MetricsRecord& record);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  ClassPalette palette_;
  std::ofstream file_;
};

}  // namespace sim
}  // namespace roam

#endif
