// scripts/report.py (the demo report) on the committed fixture test/fixtures/report/
// (3 robots, 20 samples each, leading nans): every plot a real PNG, REPORT.md holding
// each robot's final values exactly as the fixture's last rows write them, the
// parameters of run.json and the side-by-side images; a missing or malformed CSV exits 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "temp_dir_test.h"  // semantic_octomap/test

namespace {

const std::string kRepo = ROAM_REPOSITORY_DIR;
const std::string kFixture = kRepo + "/test/fixtures/report";

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
  return fields;
}

class ReportScriptTest : public roam::test::TempDirTest {
 protected:
  /// Exit status of report.py on `dir`, its output in dir_/out.txt.
  int report(const std::string& dir) const {
    const int status = std::system(("/usr/bin/python3 '" + kRepo + "/scripts/report.py' '" + dir + "' >'" + dir_ +
                                    "/out.txt' 2>&1")
                                       .c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string output() const { return readAll(dir_ + "/out.txt"); }
  void copyFixture(const std::string& to) const {
    ASSERT_EQ(std::system(("mkdir -p '" + to + "' && cp '" + kFixture + "/metrics.csv' '" + kFixture + "/run.json' '" +
                           to + "/'")
                              .c_str()),
              0);
  }
};

TEST_F(ReportScriptTest, PlotsAndReportOfTheFixture) {
  const std::string run = dir_ + "/run";
  copyFixture(run);
  // Images and a map file the report must find and show.
  ASSERT_EQ(std::system(("touch '" + run + "/ground_truth.png' '" +
                         run + "/robot2_map.png' '" + run + "/robot10_map.png' && mkdir -p '" + run +
                         "/maps' && printf 'x' > '" + run + "/maps/robot1.ot'")
                            .c_str()),
            0);
  ASSERT_EQ(report(run), 0) << output();

  for (const char* png : {"coverage_vs_time.png", "entropy_vs_time.png", "coverage_vs_distance.png",
                          "entropy_vs_distance.png", "phi_vs_time.png", "bandwidth_vs_coverage.png"}) {
    const std::string bytes = readAll(run + "/" + png);
    EXPECT_GT(bytes.size(), 10000u) << png;
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << png;
  }

  const std::string md = readAll(run + "/REPORT.md");
  ASSERT_FALSE(md.empty());
  // The last row of every robot, column by column, exactly as written in the CSV.
  std::ifstream csv(kFixture + "/metrics.csv");
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> header = split(line);
  std::map<std::string, std::vector<std::string>> last;
  while (std::getline(csv, line))
    if (!line.empty()) last[split(line)[1]] = split(line);
  ASSERT_EQ(last.size(), 3u);
  const auto column = [&](const std::vector<std::string>& row, const std::string& name) {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return row.at(i);
    ADD_FAILURE() << "no column " << name;
    return std::string();
  };
  for (const auto& [robot, row] : last) {
    for (const std::string& value : row) ASSERT_NE(value, "nan") << "the fixture's last rows hold every value";
    const std::string expected = "| " + robot + " | " + column(row, "t_s") + " | " + column(row, "ground_coverage") +
                                 " | " + column(row, "volume_coverage") + " | " + column(row, "normalised_entropy") +
                                 " | " + column(row, "distance_m") + " | " + column(row, "phi_map") + " | ";
    const size_t at = md.find(expected);
    ASSERT_NE(at, std::string::npos) << expected << "\n" << md;
    const std::string table_row = md.substr(at, md.find('\n', at) - at);
    const std::string round = " | " + column(row, "round") + " |";
    EXPECT_EQ(table_row.substr(table_row.size() - round.size()), round) << table_row;
  }
  EXPECT_NE(md.find("| world | office |"), std::string::npos) << md;
  EXPECT_NE(md.find("| topology | full |"), std::string::npos) << md;
  for (const char* png : {"coverage_vs_time.png", "phi_vs_time.png", "bandwidth_vs_coverage.png"})
    EXPECT_NE(md.find(std::string("](") + png + ")"), std::string::npos) << png;
  // Ground truth first, then the robots in number order.
  EXPECT_NE(md.find("| ![ground_truth](ground_truth.png) | ![robot2_map](robot2_map.png) | "
                    "![robot10_map](robot10_map.png) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("maps/robot1.ot"), std::string::npos) << md;
}

TEST_F(ReportScriptTest, MissingOrMalformedCsvExitsTwo) {
  EXPECT_EQ(report(dir_ + "/none"), 2) << output();
  EXPECT_NE(output().find("no such file"), std::string::npos) << output();

  const std::string csv = readAll(kFixture + "/metrics.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  const auto writeCsv = [&](const std::string& name, const std::string& text) {
    const std::string d = dir_ + "/" + name;
    EXPECT_EQ(std::system(("mkdir -p '" + d + "'").c_str()), 0);
    std::ofstream(d + "/metrics.csv") << text;
    return d;
  };
  EXPECT_EQ(report(writeCsv("empty", "")), 2) << output();
  // A column left out of the header.
  const std::string no_phi = header.substr(0, header.find(",phi_map")) + header.substr(header.find(",bytes_sent"));
  EXPECT_EQ(report(writeCsv("no_phi", no_phi + "\n")), 2) << output();
  EXPECT_NE(output().find("missing: phi_map"), std::string::npos) << output();
  // A word where a number belongs, and a short row.
  EXPECT_EQ(report(writeCsv("word", header + "\n1.0,robot1,high,0,0,0,0,0,0,0,0,0,1\n")), 2) << output();
  EXPECT_NE(output().find("line 2: ground_coverage is not a number"), std::string::npos) << output();
  EXPECT_EQ(report(writeCsv("short", header + "\n1.0,robot1,0.5\n")), 2) << output();
  EXPECT_EQ(report(writeCsv("no_rows", header + "\n")), 2) << output();
}

}  // namespace
