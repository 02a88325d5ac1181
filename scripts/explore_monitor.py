#!/usr/bin/env python3
"""Progress and result of an exploration run (scripts/explore, scripts/team).

Prints a progress line per robot every --every seconds from its ground-truth metrics
(roam/GroundTruthMetrics), its ground-truth pose (distance driven) and, with
--consensus, its roam/Consensus statistics (consensus_stats); at the end (after
--seconds, or a last evaluation after every planner said it is done) the result lines
per robot (prefixed by the robot id when there are several):
    coverage: X            ground coverage of the office / village floor
    distance_m: Y          driven by the simulated base (ground truth)
    normalised_entropy: Z  of the robot's map (Sec. 6.6.2)
and with --consensus also
    phi_map: F             sum over the neighbours of phi_ij (6.2) at the last integration
    bytes_per_s: B         mean bytes the robot sent per second (all roam/*_out topics)
    bytes_per_s_per_m2: C  bytes_per_s / ground area covered [m^2]
    bytes_per_s_<kind>: D  of it, the map, plan, ledger and pose messages
Exits 1 when some robot's metrics never arrived.
"""
import argparse
import math
import sys
import time

import rospy
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped
from roam.msg import GroundTruthMetrics
from std_msgs.msg import Bool


class Monitor:
    def __init__(self, robot_id, consensus):
        self.robot_id = robot_id
        self.metrics = None
        self.stats = {}
        self.done = False
        self.distance = 0.0
        self._last = None
        rospy.Subscriber(f"/{robot_id}/ground_truth_metrics", GroundTruthMetrics, self._on_metrics)
        rospy.Subscriber(f"/{robot_id}/ground_truth_pose", PoseStamped, self._on_pose)
        rospy.Subscriber(f"/{robot_id}/exploration_done", Bool, self._on_done)
        if consensus:
            rospy.Subscriber(f"/{robot_id}/consensus_stats", DiagnosticArray, self._on_stats)

    def _on_metrics(self, msg):
        self.metrics = msg

    def _on_done(self, msg):
        self.done = self.done or msg.data

    def _on_stats(self, msg):
        for status in msg.status:
            self.stats = {kv.key: kv.value for kv in status.values}

    def _on_pose(self, msg):
        p = (msg.pose.position.x, msg.pose.position.y)
        if self._last is not None:
            self.distance += math.hypot(p[0] - self._last[0], p[1] - self._last[1])
        self._last = p

    def covered_m2(self):
        m = self.metrics
        return m.covered_columns * m.resolution * m.resolution if m is not None else 0.0

    def stat(self, key):
        return float(self.stats.get(key, "nan"))

    def line(self, elapsed, prefix):
        m = self.metrics
        if m is None:
            text = f"t = {elapsed:5.0f} s  {prefix}driven {self.distance:6.1f} m  (no map evaluated yet)"
        else:
            text = (f"t = {elapsed:5.0f} s  {prefix}ground coverage {m.ground_coverage:.3f}  volume coverage "
                    f"{m.volume_coverage:.3f}  normalised entropy {m.normalised_entropy:.3f}  driven {self.distance:6.1f} m")
        if self.stats:
            text += (f"  phi {self.stat('phi_map'):.3g}  sent {self.stat('bytes_sent_per_s'):.0f} B/s  "
                     f"round {self.stats.get('round', '?')}")
        return text

    def results(self, prefix):
        m = self.metrics
        lines = [f"{prefix}coverage: {m.ground_coverage:.4f}", f"{prefix}distance_m: {self.distance:.2f}",
                 f"{prefix}normalised_entropy: {m.normalised_entropy:.4f}"]
        if self.stats:
            rate = self.stat("bytes_sent_per_s")
            area = self.covered_m2()
            lines += [f"{prefix}phi_map: {self.stat('phi_map'):.6g}", f"{prefix}bytes_per_s: {rate:.1f}",
                      f"{prefix}bytes_per_s_per_m2: {rate / area if area > 0 else float('nan'):.3f}"]
            for kind in ("map", "plan", "ledger", "pose"):
                lines.append(f"{prefix}bytes_per_s_{kind}: {self.stat('bytes_sent_per_s ' + kind):.1f}")
        return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot-id", action="append", dest="robot_ids",
                        help="a robot to follow (repeat for a team; default robot1)")
    parser.add_argument("--consensus", action="store_true", help="also follow each robot's consensus_stats")
    parser.add_argument("--seconds", type=float, required=True)
    parser.add_argument("--every", type=float, default=10.0)
    parser.add_argument("--settle", type=float, default=6.0,
                        help="seconds to wait for a last evaluation once the planner is done")
    args = parser.parse_args(rospy.myargv()[1:])
    robot_ids = args.robot_ids or ["robot1"]
    rospy.init_node("explore_monitor", disable_signals=True)
    monitors = [Monitor(robot_id, args.consensus) for robot_id in robot_ids]
    prefix = {m.robot_id: ("" if len(monitors) == 1 else f"{m.robot_id} ") for m in monitors}
    start = time.monotonic()
    next_line = args.every
    done_at = None
    while not rospy.is_shutdown():
        elapsed = time.monotonic() - start
        if elapsed >= args.seconds:
            break
        if done_at is None and all(m.done for m in monitors):
            done_at = elapsed
            print(f"t = {elapsed:5.0f} s  the planner reports the exploration done", flush=True)
        if done_at is not None and elapsed >= done_at + args.settle:
            break
        if elapsed >= next_line:
            for m in monitors:
                print(m.line(elapsed, prefix[m.robot_id]), flush=True)
            next_line += args.every
        time.sleep(0.2)
    for m in monitors:
        print(m.line(time.monotonic() - start, prefix[m.robot_id]), flush=True)
    missing = [m.robot_id for m in monitors if m.metrics is None]
    if missing:
        print(f"explore: no ground-truth metrics arrived for {', '.join(missing)}", file=sys.stderr)
        return 1
    for m in monitors:
        print("\n".join(m.results(prefix[m.robot_id])), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
