#ifndef ROAM_TEST_ROS_TEST_SUPPORT_H
#define ROAM_TEST_ROS_TEST_SUPPORT_H

// What the rostest nodes share: bounded waiting and a record of /rosout.
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>

#include <functional>
#include <mutex>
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
  std::mutex mutex_;
  std::vector<rosgraph_msgs::Log> log_;
  ros::Subscriber sub_;
};

}  // namespace test
}  // namespace roam

#endif
