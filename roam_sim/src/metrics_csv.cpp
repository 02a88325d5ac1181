#include "roam_sim/metrics_csv.h"

#include <cstdio>
#include <stdexcept>

namespace roam {
namespace sim {

namespace {

std::string number(double value, const char* format = "%.9g") {
  char text[48];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

/// RFC 4180: a field with a comma, quote or line break is quoted, its quotes doubled.
std::string field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

std::string metricsCsvHeader() {
  return "stamp,robot_id,map_version,resolution,volume_coverage,ground_coverage,normalised_entropy,"
         "observable_voxels,known_voxels,surface_voxels,ground_columns,covered_columns,evaluation_ms,"
         "class_id,class_name,true_positives,predicted,actual,precision,recall,recalled\n";
}

std::string metricsCsvRows(const MetricsRecord& r, const ClassPalette& palette) {
  const MapMetrics& m = r.metrics;
  const std::string map_fields = number(r.stamp, "%.6f") + "," + field(r.robot_id) + "," +
                                 std::to_string(r.map_version) + "," + number(r.resolution) + "," +
                                 number(m.volume_coverage) + "," + number(m.ground_coverage) + "," +
                                 number(m.normalised_entropy) + "," + std::to_string(m.observable_voxels) + "," +
                                 std::to_string(m.known_voxels) + "," + std::to_string(m.surface_voxels) + "," +
                                 std::to_string(m.ground_columns) + "," + std::to_string(m.covered_columns) + "," +
                                 number(r.evaluation_ms, "%.3f") + ",";
  if (m.classes.empty()) return map_fields + ",,,,,,,\n";
  std::string rows;
  for (const ClassScores& c : m.classes) {
    const int index = palette.indexOf(c.class_id);
    rows += map_fields + std::to_string(c.class_id) + "," + (index >= 0 ? field(palette.at(index).name) : "") + "," +
            std::to_string(c.true_positives) + "," + std::to_string(c.predicted) + "," + std::to_string(c.actual) +
            "," + number(c.precision()) + "," + number(c.recall()) + "," + std::to_string(c.recalled) + "\n";
  }
  return rows;
}

void writeMetricsCsv(const std::string& path, const std::vector<MetricsRecord>& records, const ClassPalette& palette) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    file << metricsCsvHeader();
    for (const MetricsRecord& r : records) file << metricsCsvRows(r, palette);
    if (!file.flush()) {
      std::remove(temporary.c_str());
      throw std::runtime_error("cannot write '" + temporary + "'");
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot rename '" + temporary + "' to '" + path + "'");
  }
}

MetricsCsvLog::MetricsCsvLog(const std::string& path, ClassPalette palette) : path_(path), palette_(std::move(palette)) {
  const std::string header = metricsCsvHeader();
  bool empty = true;
  {
    std::ifstream existing(path);
    if (existing && existing.peek() != std::ifstream::traits_type::eof()) {
      empty = false;
      std::string first_line;
      std::getline(existing, first_line);
      if (first_line + "\n" != header)
        throw std::runtime_error("'" + path + "' holds other columns than a metrics CSV; choose another file");
    }
  }
  file_.open(path, std::ios::binary | std::ios::app);
  if (!file_) throw std::runtime_error("cannot open '" + path + "' for appending");
  if (empty && !(file_ << header << std::flush)) throw std::runtime_error("cannot write '" + path + "'");
}

void MetricsCsvLog::append(const MetricsRecord& record) {
  if (!(file_ << metricsCsvRows(record, palette_) << std::flush))
    throw std::runtime_error("cannot write '" + path_ + "'");
}

}  // namespace sim
}  // namespace roam
