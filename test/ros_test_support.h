#ifndef ROAM_TEST_ROS_TEST_SUPPORT_H
#define ROAM_TEST_ROS_TEST_SUPPORT_H

// What the rostest nodes share: bounded waiting, a record of /rosout and the input
// counters the nodes report on /diagnostics.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/master.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace roam {
namespace test {

/// Polls `condition` until it holds or `seconds` pass; a broken node fails a test
/// instead of hanging it.
inline bool waitFor(const std::function<bool()>& condition, double seconds) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    if (condition()) return true;
    ros::WallDuration(0.02).sleep();
  }
  return condition();
}

/// Every message on /rosout since construction, for checking that a node named a
/// problem in its log.
class RosoutRecord {
 public:
  explicit RosoutRecord(ros::NodeHandle& nh)
      : sub_(nh.subscribe<rosgraph_msgs::Log>("/rosout", 1000, [this](const rosgraph_msgs::Log::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          log_.push_back(*m);
        })) {}

  size_t size() {
    std::lock_guard<std::mutex> lock(mutex_);
    return log_.size();
  }
  /// The first message (any level) that satisfies `matches`; "" when there is none.
  std::string find(const std::function<bool(const rosgraph_msgs::Log&)>& matches) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const rosgraph_msgs::Log& m : log_)
      if (matches(m)) return m.msg;
    return "";
  }
  /// How many messages (any level) satisfy `matches`.
  size_t count(const std::function<bool(const rosgraph_msgs::Log&)>& matches) {
    std::lock_guard<std::mutex> lock(mutex_);
    size_t n = 0;
    for (const rosgraph_msgs::Log& m : log_) n += matches(m);
    return n;
  }
  /// The messages that satisfy `matches` stamped from `from` to `to` seconds after
  /// `origin`, a line each ("  12.3 s WARN /node: message", the message cut at 200
  /// characters), a message that repeats the one before it of its node left out; at most
  /// `max_lines`, then how many more there were.
  std::string summary(const std::function<bool(const rosgraph_msgs::Log&)>& matches, const ros::Time& origin,
                      double from, double to, size_t max_lines) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::map<std::string, std::string> last_of_node;
    std::string lines;
    size_t shown = 0, more = 0;
    for (const rosgraph_msgs::Log& m : log_) {
      const double t = (m.header.stamp - origin).toSec();
      if (t < from || t > to || !matches(m)) continue;
      std::string& last = last_of_node[m.name];
      if (m.msg == last) continue;
      last = m.msg;
      if (shown == max_lines) {
        ++more;
        continue;
      }
      ++shown;
      char head[48];
      std::snprintf(head, sizeof head, "  %6.1f s %s ", t, levelName(m.level));
      lines += head + m.name + ": " + m.msg.substr(0, 200) + "\n";
    }
    if (more) lines += "  ... " + std::to_string(more) + " more\n";
    return lines;
  }

  /// Waits until every node the master lists as a /rosout publisher is connected to
  /// this record: a message logged before its node connected is not seen (/rosout is
  /// not latched), and a throttled one is not logged again.
  bool waitConnected(double seconds) {
    return waitFor(
        [&] {
          XmlRpc::XmlRpcValue request, response, payload;
          request[0] = ros::this_node::getName();
          if (!ros::master::execute("getSystemState", request, response, payload, false)) return false;
          for (int i = 0; i < payload[0].size(); ++i) {
            if (static_cast<std::string>(payload[0][i][0]) != "/rosout") continue;
            int others = 0;  // this node's own publisher may not count as a connection
            for (int j = 0; j < payload[0][i][1].size(); ++j)
              others += static_cast<std::string>(payload[0][i][1][j]) != ros::this_node::getName();
            return static_cast<int>(sub_.getNumPublishers()) >= others;
          }
          return false;
        },
        seconds);
  }

  /// The first ERROR (or FATAL) message at position `from` or later that satisfies
  /// `matches`, waiting up to `seconds`; "" when none comes.
  std::string waitForError(size_t from, const std::function<bool(const rosgraph_msgs::Log&)>& matches, double seconds) {
    std::string found;
    waitFor(
        [&] {
          std::lock_guard<std::mutex> lock(mutex_);
          for (size_t i = from; i < log_.size(); ++i)
            if (log_[i].level >= rosgraph_msgs::Log::ERROR && matches(log_[i])) {
              found = log_[i].msg;
              return true;
            }
          return false;
        },
        seconds);
    return found;
  }

 private:
  static const char* levelName(uint8_t level) {
    switch (level) {
      case rosgraph_msgs::Log::DEBUG: return "DEBUG";
      case rosgraph_msgs::Log::INFO: return "INFO";
      case rosgraph_msgs::Log::WARN: return "WARN";
      case rosgraph_msgs::Log::ERROR: return "ERROR";
      default: return "FATAL";
    }
  }

  std::mutex mutex_;
  std::vector<rosgraph_msgs::Log> log_;
  ros::Subscriber sub_;
};

/// The newest status of every node on /diagnostics (InputDiagnostics: one status per
/// node, one KeyValue per counter), for checking that a bad input was counted.
class DiagnosticsRecord {
 public:
  explicit DiagnosticsRecord(ros::NodeHandle& nh)
      : sub_(nh.subscribe<diagnostic_msgs::DiagnosticArray>(
            "/diagnostics", 100, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
              std::lock_guard<std::mutex> lock(mutex_);
              for (const diagnostic_msgs::DiagnosticStatus& s : m->status) newest_[s.name] = s;
            })) {}

  /// Whether a status named `name` has come.
  bool has(const std::string& name) {
    std::lock_guard<std::mutex> lock(mutex_);
    return newest_.count(name) > 0;
  }
  /// The counter `key` of status `name` in its newest report; 0 when not (yet) there.
  uint64_t count(const std::string& name, const std::string& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = newest_.find(name);
    if (it == newest_.end()) return 0;
    for (const diagnostic_msgs::KeyValue& kv : it->second.values)
      if (kv.key == key) return std::strtoull(kv.value.c_str(), nullptr, 10);
    return 0;
  }
  /// The sum of the counters of status `name` whose key holds every one of `parts`
  /// (a reason that names sizes or offsets, which InputCounters writes as '#').
  uint64_t countWith(const std::string& name, const std::vector<std::string>& parts) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = newest_.find(name);
    if (it == newest_.end()) return 0;
    uint64_t sum = 0;
    for (const diagnostic_msgs::KeyValue& kv : it->second.values) {
      bool all = true;
      for (const std::string& part : parts) all = all && kv.key.find(part) != std::string::npos;
      if (all) sum += std::strtoull(kv.value.c_str(), nullptr, 10);
    }
    return sum;
  }
  /// The level of status `name` in its newest report (-1 when none came).
  int level(const std::string& name) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = newest_.find(name);
    return it == newest_.end() ? -1 : it->second.level;
  }
  /// Waits up to `seconds` for counter `key` of `name` to exceed `above`.
  bool waitAbove(const std::string& name, const std::string& key, uint64_t above, double seconds) {
    return waitFor([&] { return count(name, key) > above; }, seconds);
  }

 private:
  std::mutex mutex_;
  std::map<std::string, diagnostic_msgs::DiagnosticStatus> newest_;
  ros::Subscriber sub_;
};

/// A rostest node's main: GTest and ROS initialised, callbacks spinning on two threads
/// while the tests wait, `harness` pointing at a Harness (made after ros::init: it
/// subscribes) for as long as the tests run.
template <class Harness>
int runTests(int argc, char** argv, const std::string& node, Harness*& harness) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, node);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  int result = 1;
  {
    Harness h;
    harness = &h;
    result = RUN_ALL_TESTS();
    harness = nullptr;
  }
  spinner.stop();
  ros::shutdown();
  return result;
}

}  // namespace test
}  // namespace roam

#endif
