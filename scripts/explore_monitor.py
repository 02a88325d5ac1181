#!/usr/bin/env python3
"""Progress and result of one robot's exploration run (scripts/explore).

Prints a progress line every --every seconds from the robot's ground-truth metrics
(roam/GroundTruthMetrics), its ground-truth pose (distance driven) and the planner's
exploration_done, and at the end (after --seconds, or a last evaluation after the
planner said it is done) the three result lines:
    coverage: X            ground coverage of the office / village floor
    distance_m: Y          driven by the simulated base (ground truth)
    normalised_entropy: Z  of the robot's map (Sec. 6.6.2)
Exits 1 when no metrics arrived at all.
"""
import argparse
import math
import sys
import time

import rospy
from geometry_msgs.msg import PoseStamped
from roam.msg import GroundTruthMetrics
from std_msgs.msg import Bool


class Monitor:
    def __init__(self, robot_id):
        self.metrics = None
        self.done = False
        self.distance = 0.0
        self._last = None
        rospy.Subscriber(f"/{robot_id}/ground_truth_metrics", GroundTruthMetrics, self._on_metrics)
        rospy.Subscriber(f"/{robot_id}/ground_truth_pose", PoseStamped, self._on_pose)
        rospy.Subscriber(f"/{robot_id}/exploration_done", Bool, self._on_done)

    def _on_metrics(self, msg):
        self.metrics = msg

    def _on_done(self, msg):
        self.done = self.done or msg.data

    def _on_pose(self, msg):
        p = (msg.pose.position.x, msg.pose.position.y)
        if self._last is not None:
            self.distance += math.hypot(p[0] - self._last[0], p[1] - self._last[1])
        self._last = p

    def line(self, elapsed):
        m = self.metrics
        if m is None:
            return f"t = {elapsed:5.0f} s  driven {self.distance:6.1f} m  (no map evaluated yet)"
        return (f"t = {elapsed:5.0f} s  ground coverage {m.ground_coverage:.3f}  volume coverage "
                f"{m.volume_coverage:.3f}  normalised entropy {m.normalised_entropy:.3f}  driven {self.distance:6.1f} m")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot-id", default="robot1")
    parser.add_argument("--seconds", type=float, required=True)
    parser.add_argument("--every", type=float, default=10.0)
    parser.add_argument("--settle", type=float, default=6.0,
                        help="seconds to wait for a last evaluation once the planner is done")
    args = parser.parse_args(rospy.myargv()[1:])
    rospy.init_node("explore_monitor", disable_signals=True)
    monitor = Monitor(args.robot_id)
    start = time.monotonic()
    next_line = args.every
    done_at = None
    while not rospy.is_shutdown():
        elapsed = time.monotonic() - start
        if elapsed >= args.seconds:
            break
        if monitor.done and done_at is None:
            done_at = elapsed
            print(f"t = {elapsed:5.0f} s  the planner reports the exploration done", flush=True)
        if done_at is not None and elapsed >= done_at + args.settle:
            break
        if elapsed >= next_line:
            print(monitor.line(elapsed), flush=True)
            next_line += args.every
        time.sleep(0.2)
    m = monitor.metrics
    print(monitor.line(time.monotonic() - start), flush=True)
    if m is None:
        print("explore: no ground-truth metrics arrived", file=sys.stderr)
        return 1
    print(f"coverage: {m.ground_coverage:.4f}")
    print(f"distance_m: {monitor.distance:.2f}")
    print(f"normalised_entropy: {m.normalised_entropy:.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
