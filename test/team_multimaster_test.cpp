// A team on a multi-master network, as issue 9 asks, through the user's own command:
//   scripts/team --multimaster --netns --robots 3 --cut-link robot1:robot2:30:30
//                --kill-robot robot3:70 --seconds 130
// three robots, each with its own roscore in its own network namespace and roam_peer_sync
// between them. The link robot1 - robot2 is down from 30 s to 60 s (nftables drops every
// packet between their hosts), robot3 is killed (SIGKILL to all its processes) at 70 s.
// Checked from the script's output: no node of robot1 or robot2 died; both kept driving
// during the cut (exploration continues on both sides); neither stayed in one planning
// round longer than the plan timeout allows (the ledger does not deadlock: a robot
// driving one long row, e.g. through the whole cut, is ready again after
// ~plan_timeout); after the link returned, phi between
// them (6.2) fell below its value before the cut within 60 s, on both; after robot3's
// death both entered new rounds (robot3 is dropped after the ledger's silence timeout).
// Needs root (network namespaces): skipped otherwise.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "child_process.h"

namespace {

constexpr double kCutStart = 30.0, kCutEnd = 60.0, kKillTime = 70.0, kSeconds = 130.0;
constexpr double kSilenceTimeout = 5.0;  // config/team_sim.yaml
constexpr double kPlanTimeout = 30.0;    // config/team_sim.yaml
// Beyond ~plan_timeout: the wait for thresh_p of the team and k_p = 20 iterations of
// the next round (4 s unloaded, several times that on a loaded machine).
constexpr double kLongestRound = kPlanTimeout + 20.0;
constexpr double kAgreementWithin = 60.0;

/// One progress line of explore_monitor.py: "t = 40 s  robot1 ground coverage ... driven 6.4 m ... round 3".
struct Progress {
  double t;
  double driven;
  int round;
};

struct TeamRun {
  std::map<std::string, std::vector<Progress>> progress;       // per robot, in time order
  std::map<std::string, std::map<std::string, std::string>> results;  // per robot: "key: value" lines
  std::string output;
};

TeamRun parse(const std::string& path) {
  TeamRun run;
  std::ifstream in(path);
  const std::regex progress(R"(^t = +([0-9.]+) s  (robot[0-9]) ground coverage .* driven +([0-9.]+) m .* round ([0-9]+)$)");
  const std::regex result(R"(^(robot[0-9]) ([a-z_0-9]+): (\S+)$)");
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    run.output += line + "\n";
    if (std::regex_match(line, m, progress))
      run.progress[m[2]].push_back({std::stod(m[1]), std::stod(m[3]), std::stoi(m[4])});
    else if (std::regex_match(line, m, result))
      run.results[m[1]][m[2]] = m[3];
  }
  return run;
}

/// The last progress line at or before t, and the first at or after t.
/// What robot `id` logged (its master's rosout.log, kept by ROAM_KEEP_LOGS=logs_dir) from
/// t_from to t_to seconds after its first line, WARN and above plus the INFO lines of its
/// consensus and follower, a repeated message once: put first in a failure message, since
/// CI shows only the beginning of a long one.
std::string logSummary(const std::string& logs_dir, const std::string& id, double t_from, double t_to) {
  const std::regex line_re(R"(^([0-9]+\.[0-9]+) (INFO|WARN|ERROR|FATAL) (\S+) \[[^\]]*\] \[topics: [^\]]*\] (.*)$)");
  const std::string dir = logs_dir + "/ros" + id.substr(std::string("robot").size());
  std::string summary;
  std::error_code error;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir, error)) {
    if (entry.path().filename() != "rosout.log" || entry.path().parent_path().filename() == "latest") continue;
    std::ifstream in(entry.path());
    std::string line, last_message;
    std::optional<double> first;
    std::smatch m;
    while (std::getline(in, line)) {
      if (!std::regex_match(line, m, line_re)) continue;
      const double stamp = std::stod(m[1]);
      if (!first) first = stamp;
      const double t = stamp - *first;
      const std::string node = m[3], message = m[4];
      const bool wanted = m[2] != "INFO" || node.find("follower") != std::string::npos ||
                          message.find("round") != std::string::npos;
      if (t < t_from || t > t_to || !wanted || message == last_message) continue;
      last_message = message;
      char head[64];
      std::snprintf(head, sizeof head, "%6.1f s %s ", t, m[2].str().c_str());
      summary += head + node + ": " + message.substr(0, 200) + "\n";
    }
  }
  return summary.empty() ? "(no log lines of " + id + " in " + dir + ")\n" : summary;
}

const Progress& lastBefore(const std::vector<Progress>& p, double t) {
  const Progress* found = &p.front();
  for (const Progress& x : p)
    if (x.t <= t) found = &x;
  return *found;
}
const Progress& firstAfter(const std::vector<Progress>& p, double t) {
  for (const Progress& x : p)
    if (x.t >= t) return x;
  return p.back();
}

TEST(TeamMultimaster, SurvivesALinkCutAndAKilledRobot) {
  if (geteuid() != 0) GTEST_SKIP() << "scripts/team --netns needs root (network namespaces, nftables)";
  const std::string out = std::string(ROAM_TEST_OUTPUT_DIR) + "/team_multimaster_output.txt";
  const std::string logs = std::string(ROAM_TEST_OUTPUT_DIR) + "/team_multimaster_logs";
  std::filesystem::remove_all(logs);
  const std::string command = "ROAM_KEEP_LOGS=" + logs + " bash " ROAM_REPOSITORY_DIR "/scripts/team --multimaster --netns --no-setup --robots 3"
                              " --cut-link robot1:robot2:30:30 --kill-robot robot3:70 --seconds 130 > " + out + " 2>&1";
  roam::test::ChildProcess team({"bash", "-c", command});
  const std::optional<int> status = team.wait(kSeconds + 300.0);
  TeamRun run = parse(out);
  ASSERT_TRUE(status.has_value()) << "scripts/team did not end within " << kSeconds + 300.0 << " s:\n" << run.output;
  ASSERT_EQ(*status, 0) << run.output;

  for (const std::string id : {"robot1", "robot2"}) {
    const std::string peer = id == std::string("robot1") ? "robot2" : "robot1";
    SCOPED_TRACE(id);
    const std::vector<Progress>& p = run.progress[id];
    ASSERT_GE(p.size(), 10u) << run.output;
    auto& r = run.results[id];
    EXPECT_EQ(r["nodes_died"], "0") << run.output;

    const Progress& before_cut = lastBefore(p, kCutStart);
    const Progress& after_cut = firstAfter(p, kCutEnd);
    std::string progress;
    for (const Progress& x : p)
      progress += "t " + std::to_string(static_cast<int>(x.t)) + " driven " + std::to_string(x.driven).substr(0, 5) +
                  " round " + std::to_string(x.round) + "; ";
    // The master starts a few seconds before the script's t = 0: the window is widened by 10 s.
    EXPECT_GT(after_cut.driven - before_cut.driven, 1.0)
        << "stopped exploring while the link was down\n" << progress << "\n"
        << logSummary(logs, id, kCutStart - 5.0, kCutEnd + 10.0) << run.output;
    double longest = 0.0;
    for (size_t first = 0, k = 1; k < p.size(); ++k) {
      if (p[k].round != p[first].round) first = k;
      longest = std::max(longest, p[k].t - p[first].t);
    }
    EXPECT_LT(longest, kLongestRound) << "stayed in one planning round for " << longest << " s\n" << run.output;

    ASSERT_TRUE(r.count("link_restore_to_agreement_s")) << run.output;
    const double agreement = std::stod(r["link_restore_to_agreement_s"]);
    EXPECT_TRUE(std::isfinite(agreement) && agreement <= kAgreementWithin)
        << "phi_" << peer << " not below its median before the cut, " << r["phi_" + peer + "_before_cut"] << ", within "
        << kAgreementWithin
        << " s of the link's return\n" << run.output;

    const Progress& after_kill = firstAfter(p, kKillTime + 2 * kSilenceTimeout);
    EXPECT_GT(std::stoi(r["round"]), after_kill.round) << "no new planning round after robot3 was killed\n" << run.output;
  }
  EXPECT_EQ(run.results.count("robot3"), 0u) << "robot3 was killed, yet reported results\n" << run.output;
}

}  // namespace
