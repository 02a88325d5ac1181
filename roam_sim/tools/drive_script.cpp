// Drives a robot along a scripted path: publishes cmd_vel (geometry_msgs/Twist) from a
// roam::sim::DriveScript, then a stop. scripts/record_bag runs it next to roam/SimRobot.
//
//   rosrun roam drive_script SCRIPT [--seconds S] [--rate HZ] [--wait S]   (cmd_vel:=/robot1/cmd_vel)
//
// SCRIPT: a built-in name (turn_in_place, square) or a file of "linear angular seconds"
// lines. --seconds: drive this long, repeating the script (default: the script once).
// --rate: publishing rate (default 20 Hz, well within SimRobot's 0.5 s ~cmd_timeout).
// --wait: how long to wait for a subscriber of cmd_vel (default 30 s; exit 1 without one).
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "roam_sim/drive_script.h"

namespace {

int usage(const char* why) {
  std::fprintf(stderr,
               "drive_script: %s\nusage: drive_script SCRIPT [--seconds S] [--rate HZ] [--wait S]\n"
               "  SCRIPT: turn_in_place, square, or a file of 'linear angular seconds' lines\n",
               why);
  return 2;
}

std::optional<double> positive(const char* text) {
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(value > 0.0)) return std::nullopt;
  return value;
}

geometry_msgs::Twist twist(double linear, double angular) {
  geometry_msgs::Twist t;
  t.linear.x = linear;
  t.angular.z = angular;
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "drive_script");  // removes the ROS remapping arguments
  std::string script_name;
  std::optional<double> seconds;
  double rate = 20.0, wait = 30.0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--seconds" || arg == "--rate" || arg == "--wait") {
      if (i + 1 >= argc) return usage((arg + " needs a value").c_str());
      const std::optional<double> value = positive(argv[++i]);
      if (!value) return usage((arg + " needs a positive number").c_str());
      if (arg == "--seconds") seconds = *value;
      else if (arg == "--rate") rate = *value;
      else wait = *value;
    } else if (script_name.empty()) {
      script_name = arg;
    } else {
      return usage(("unexpected argument '" + arg + "'").c_str());
    }
  }
  if (script_name.empty()) return usage("no script given");

  std::optional<roam::sim::DriveScript> script;
  try {
    script = roam::sim::DriveScript::named(script_name);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "drive_script: %s\n", e.what());
    return 1;
  }
  const double duration = seconds.value_or(script->duration());

  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  const ros::WallTime wait_end = ros::WallTime::now() + ros::WallDuration(wait);
  while (ros::ok() && pub.getNumSubscribers() == 0 && ros::WallTime::now() < wait_end) ros::WallDuration(0.05).sleep();
  if (pub.getNumSubscribers() == 0) {
    std::fprintf(stderr, "drive_script: nobody subscribes %s within %.0f s\n", pub.getTopic().c_str(), wait);
    return 1;
  }
  ROS_INFO("driving '%s' (%zu segments, %.1f s) on %s for %.1f s", script_name.c_str(), script->segments().size(),
           script->duration(), pub.getTopic().c_str(), duration);

  const ros::WallTime start = ros::WallTime::now();
  ros::WallRate loop(rate);
  while (ros::ok()) {
    const double t = (ros::WallTime::now() - start).toSec();
    if (t >= duration) break;
    const roam::sim::DriveCommand c = script->at(t);
    pub.publish(twist(c.linear, c.angular));
    loop.sleep();
  }
  // A few stops, so the base halts now rather than at SimRobot's ~cmd_timeout.
  for (int i = 0; i < 5 && ros::ok(); ++i) {
    pub.publish(twist(0.0, 0.0));
    ros::WallDuration(0.05).sleep();
  }
  return 0;
}
