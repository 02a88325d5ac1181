// The publisher of test/peer_sync.test, run on robot 2's master: its PID on a topic
// peer sync must mirror, and on two it must not (not matched by the pattern; in the
// other robot's namespace), so the test can tell which process a message came from.
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <unistd.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "talker");
  ros::NodeHandle nh;
  std::vector<ros::Publisher> pubs = {nh.advertise<std_msgs::String>("/robot2/roam/map_out", 10),
                                      nh.advertise<std_msgs::String>("/robot2/roam/map_debug", 10),
                                      nh.advertise<std_msgs::String>("/robot1/roam/plan_out", 10)};
  std_msgs::String msg;
  msg.data = std::to_string(getpid());
  ros::WallRate rate(20.0);
  while (ros::ok()) {
    for (ros::Publisher& p : pubs) p.publish(msg);
    rate.sleep();
  }
  return 0;
}
