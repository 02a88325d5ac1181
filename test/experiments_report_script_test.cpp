// scripts/experiments_report.py (scripts/experiments' aggregation) on the committed
// fixtures test/fixtures/experiments/: exploration/samples.csv (Frontier, SSMI and the
// gradient optimiser, 2 runs each; SSMI reaches the entropy target 0.6 after 4 m,
// Frontier after 8 m; gradient clearance 0.91 m vs Frontier's 0.71 m) and team/ (full /
// collaborative covers more than ring / egocentric). The verdicts must follow the
// numbers: with the methods' rows swapped they turn, and a broken CSV exits 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "temp_dir_test.h"  // semantic_octomap/test

namespace {

const std::string kRepo = ROAM_REPOSITORY_DIR;
const std::string kFixtures = kRepo + "/test/fixtures/experiments";

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class ExperimentsReportTest : public roam::test::TempDirTest {
 protected:
  /// Exit status of experiments_report.py KIND DIR; its output in dir_/out.txt.
  int report(const std::string& kind, const std::string& dir) const {
    const int status = std::system(("/usr/bin/python3 '" + kRepo + "/scripts/experiments_report.py' " + kind + " '" +
                                    dir + "' >'" + dir_ + "/out.txt' 2>&1")
                                       .c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string output() const { return readAll(dir_ + "/out.txt"); }
  std::string copy(const std::string& fixture, const std::string& name) const {
    const std::string to = dir_ + "/" + name;
    EXPECT_EQ(std::system(("mkdir -p '" + to + "' && cp -r '" + kFixtures + "/" + fixture + "/.' '" + to + "/'").c_str()), 0);
    return to;
  }
  static void expectPng(const std::string& path) {
    const std::string bytes = readAll(path);
    EXPECT_GT(bytes.size(), 5000u) << path;
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << path;
  }
};

TEST_F(ExperimentsReportTest, VerdictsFollowTheFixturesNumbers) {
  const std::string run = copy("exploration", "gradient");
  ASSERT_EQ(report("gradient2d", run), 0) << output();
  EXPECT_NE(output().find("verdict ssmi_vs_frontier_multi: holds"), std::string::npos) << output();
  EXPECT_NE(output().find("verdict gradient_clearance: holds"), std::string::npos) << output();
  const std::string md = readAll(run + "/REPORT.md");
  EXPECT_NE(md.find("box entropy target 0.600"), std::string::npos) << md;
  EXPECT_NE(md.find("D_ssmi = 4.00 ± 0.00 m (2/2 runs)"), std::string::npos) << md;
  EXPECT_NE(md.find("D_frontier = 8.00 ± 0.00 m (2/2 runs"), std::string::npos) << md;
  EXPECT_NE(md.find("0.91 ± 0.01 m (gradient, 2 runs) vs 0.71 ± 0.01 m (Frontier, 2 runs)"), std::string::npos) << md;
  EXPECT_EQ(md.find("does not hold"), std::string::npos) << md;
  expectPng(run + "/entropy_vs_distance_multi.png");
  expectPng(run + "/coverage_vs_distance_multi.png");
  EXPECT_NE(readAll(run + "/summary.csv").find("multi,ssmi,4.00,entropy,0.60000,0.00000,2"), std::string::npos);
}

TEST_F(ExperimentsReportTest, SwappedMethodsTurnTheVerdicts) {
  const std::string run = copy("exploration", "swapped");
  // Frontier's rows become SSMI's and the other way round; gradient's become Frontier's.
  ASSERT_EQ(std::system(("sed -i 's/,frontier,/,A,/; s/,ssmi,/,frontier,/; s/,A,/,ssmi,/' '" + run +
                         "/samples.csv' && sed -i 's/,gradient,/,B,/; s/,frontier,/,gradient,/; s/,B,/,frontier,/' '" +
                         run + "/samples.csv'")
                            .c_str()),
            0);
  ASSERT_EQ(report("gradient2d", run), 0) << output();
  EXPECT_NE(output().find("verdict ssmi_vs_frontier_multi: does not hold"), std::string::npos) << output();
  EXPECT_NE(output().find("verdict gradient_clearance: does not hold"), std::string::npos) << output();
  EXPECT_NE(readAll(run + "/REPORT.md").find("Likely reason"), std::string::npos);
}

TEST_F(ExperimentsReportTest, TeamVerdictsAndPlots) {
  const std::string run = copy("team", "team");
  ASSERT_EQ(report("team", run), 0) << output();
  EXPECT_NE(output().find("verdict collaborative_vs_egocentric: holds"), std::string::npos) << output();
  EXPECT_NE(output().find("verdict full_vs_ring: holds"), std::string::npos) << output();
  for (const char* png : {"team_ground_coverage_vs_time.png", "team_normalised_entropy_vs_time.png",
                          "team_phi_map_vs_time.png", "team_bytes_sent_per_s_vs_time.png"})
    expectPng(run + "/" + png);
  // Ring / egocentric made the better one: both verdicts turn.
  ASSERT_EQ(std::system(("printf 'topology,mode,seed,csv\\nring,egocentric,0,runs/full_collaborative_seed0.csv\\n"
                         "full,collaborative,0,runs/ring_egocentric_seed0.csv\\n' > '" + run + "/runs.csv'")
                            .c_str()),
            0);
  ASSERT_EQ(report("team", run), 0) << output();
  EXPECT_NE(output().find("verdict collaborative_vs_egocentric: does not hold"), std::string::npos) << output();
  EXPECT_NE(output().find("verdict full_vs_ring: does not hold"), std::string::npos) << output();
  // The reason names what the robots drove (the fixture's distance_m at the last line).
  EXPECT_NE(readAll(run + "/REPORT.md").find("Likely reason: in 30 s a robot drove"), std::string::npos)
      << readAll(run + "/REPORT.md");
}

TEST_F(ExperimentsReportTest, MissingOrMalformedInputExitsTwo) {
  EXPECT_EQ(report("ssmi2d", dir_ + "/none"), 2) << output();
  EXPECT_NE(output().find("no such file"), std::string::npos) << output();
  const std::string run = copy("exploration", "broken");
  ASSERT_EQ(std::system(("sed -i '3s/,0.90000,/,high,/' '" + run + "/samples.csv'").c_str()), 0);
  EXPECT_EQ(report("ssmi2d", run), 2) << output();
  EXPECT_NE(output().find("box_entropy is not a number"), std::string::npos) << output();
  EXPECT_EQ(report("nonsense", run), 2) << output();
}

}  // namespace
