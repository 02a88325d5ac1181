// The metrics CSV: exact header and rows, quoting, whole-file writes and the append log;
// the bounded list of recent records that ~write_csv writes.
#include "roam_sim/metrics_csv.h"
#include "roam_sim/recent_metrics_records.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace roam {
namespace sim {
namespace {

ClassPalette palette() { return ClassPalette({{1, "floor", {}}, {2, "wall, painted", {}}, {5, "table", {}}}); }

MetricsRecord record(uint64_t version) {
  MetricsRecord r;
  r.stamp = 12.5;
  r.robot_id = "robot1";
  r.map_version = version;
  r.resolution = 0.2;
  r.evaluation_ms = 41.25;
  r.metrics.volume_coverage = 0.25;
  r.metrics.ground_coverage = 0.5;
  r.metrics.normalised_entropy = 0.125;
  r.metrics.observable_voxels = 400;
  r.metrics.known_voxels = 100;
  r.metrics.surface_voxels = 80;
  r.metrics.ground_columns = 40;
  r.metrics.covered_columns = 20;
  ClassScores floor;
  floor.class_id = 1;
  floor.true_positives = 3;
  floor.predicted = 4;
  floor.actual = 6;
  floor.recalled = 3;
  ClassScores unknown;  // an id the palette lacks
  unknown.class_id = 9;
  unknown.predicted = 2;
  r.metrics.classes = {floor, unknown};
  return r;
}

const std::string kMapFields = "12.500000,robot1,7,0.2,0.25,0.5,0.125,400,100,80,40,20,41.250,";

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "metrics_csv_" + std::to_string(::getpid()) + "_" + name;
}

TEST(MetricsCsv, HeaderNamesTheColumns) {
  EXPECT_EQ(metricsCsvHeader(),
            "stamp,robot_id,map_version,resolution,volume_coverage,ground_coverage,normalised_entropy,"
            "observable_voxels,known_voxels,surface_voxels,ground_columns,covered_columns,evaluation_ms,"
            "class_id,class_name,true_positives,predicted,actual,precision,recall,recalled\n");
}

TEST(MetricsCsv, OneRowPerClassWithTheMapsFieldsRepeated) {
  EXPECT_EQ(metricsCsvRows(record(7), palette()),
            kMapFields + "1,floor,3,4,6,0.75,0.5,3\n" + kMapFields + "9,,0,2,0,0,0,0\n");
  MetricsRecord none = record(7);
  none.metrics.classes.clear();
  EXPECT_EQ(metricsCsvRows(none, palette()), kMapFields + ",,,,,,,\n");
}

TEST(MetricsCsv, FieldsWithCommasOrQuotesAreQuoted) {
  MetricsRecord r = record(7);
  r.metrics.classes.resize(1);
  r.metrics.classes[0].class_id = 2;
  EXPECT_EQ(metricsCsvRows(r, palette()), kMapFields + "2,\"wall, painted\",3,4,6,0.75,0.5,3\n");
  r.robot_id = "say \"hi\"";
  EXPECT_NE(metricsCsvRows(r, palette()).find(",\"say \"\"hi\"\"\","), std::string::npos);
}

TEST(MetricsCsv, WritesTheWholeTableAndLeavesNoTemporaryFile) {
  const std::string path = tempPath("all.csv");
  writeMetricsCsv(path, {record(1), record(2)}, palette());
  EXPECT_EQ(readFile(path),
            metricsCsvHeader() + metricsCsvRows(record(1), palette()) + metricsCsvRows(record(2), palette()));
  EXPECT_FALSE(std::ifstream(path + ".tmp").good());
  writeMetricsCsv(path, {}, palette());
  EXPECT_EQ(readFile(path), metricsCsvHeader()) << "the file is replaced";
  std::remove(path.c_str());
  EXPECT_THROW(writeMetricsCsv("/nonexistent/dir/all.csv", {record(1)}, palette()), std::runtime_error);
}

TEST(MetricsCsv, LogAppendsRecordsAndKeepsOneHeader) {
  const std::string path = tempPath("log.csv");
  std::remove(path.c_str());
  {
    MetricsCsvLog log(path, palette());
    EXPECT_EQ(readFile(path), metricsCsvHeader()) << "the header is there before any record";
    log.append(record(1));
    EXPECT_EQ(readFile(path), metricsCsvHeader() + metricsCsvRows(record(1), palette())) << "flushed at once";
  }
  {
    MetricsCsvLog again(path, palette());
    again.append(record(2));
  }
  EXPECT_EQ(readFile(path),
            metricsCsvHeader() + metricsCsvRows(record(1), palette()) + metricsCsvRows(record(2), palette()));

  std::ofstream(path) << "time,something else\n1,2\n";
  EXPECT_THROW(MetricsCsvLog(path, palette()), std::runtime_error);
  EXPECT_EQ(readFile(path), "time,something else\n1,2\n") << "a foreign file is left alone";
  std::remove(path.c_str());
  EXPECT_THROW(MetricsCsvLog("/nonexistent/dir/log.csv", palette()), std::runtime_error);
}

TEST(RecentMetricsRecords, KeepsTheNewestInOrderAndCountsTheDropped) {
  RecentMetricsRecords recent(3);
  for (uint64_t v = 1; v <= 2; ++v) recent.add(record(v));
  ASSERT_EQ(recent.records().size(), 2u);
  EXPECT_EQ(recent.dropped(), 0u);
  for (uint64_t v = 3; v <= 7; ++v) recent.add(record(v));
  const std::vector<MetricsRecord> kept = recent.records();
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept[0].map_version, 5u);
  EXPECT_EQ(kept[1].map_version, 6u);
  EXPECT_EQ(kept[2].map_version, 7u);
  EXPECT_EQ(recent.dropped(), 4u);
  EXPECT_EQ(metricsCsvRows(kept[2], palette()), metricsCsvRows(record(7), palette())) << "kept whole";

  RecentMetricsRecords one(1);
  one.add(record(1));
  one.add(record(2));
  ASSERT_EQ(one.records().size(), 1u);
  EXPECT_EQ(one.records()[0].map_version, 2u);
  EXPECT_THROW(RecentMetricsRecords(0), std::invalid_argument);
}

}  // namespace
}  // namespace sim
}  // namespace roam
