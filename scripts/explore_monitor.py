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
    round: R               the planning round it was in at the end
and with --cut-link PEER:START:DURATION (the link to PEER is down from START for DURATION s)
    phi_<PEER>_before_cut: P       the median of phi to PEER (6.2) over the integrations of
                                   the last DURATION s before the cut
    phi_<PEER>_after_restore: Q    at the first integration of PEER's map after the link is back
    link_restore_to_agreement_s: T from the link's return to the first integration with phi
                                   to PEER below P (nan: not within the run)
With --csv the values of every progress line also go to a CSV file, a row per robot.
Exits 1 when some robot's metrics never arrived.
"""
import argparse
import fcntl
import math
import os
import statistics
import sys
import time

import rospy
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped
from roam.msg import GroundTruthMetrics
from std_msgs.msg import Bool


def say(text):
    """Prints text and its newline in one write: the monitors of a multi-master team share
    the terminal, and print() may split a line between two writes."""
    sys.stdout.write(text + "\n")
    sys.stdout.flush()


class LinkCutWatch:
    """phi to one peer around a link cut, by the time of the integration that computed it
    (consensus_stats keeps the last value while the link is down): the median before the
    cut, the first value after the link is back, and when it is below the median again.

    The median, not the last value: phi varies from one 5 s round to the next by a factor
    of 2-4 (one run of team_multimaster_test: 31e3-61e3 in the 30 s before the cut,
    5.6e3-26e3 after the link was back). A run whose last value before the cut was a low
    one (7.5e3) failed the test: no round after the return came below it within 60 s."""

    def __init__(self, spec, start_time):
        peer, start, duration = spec.rsplit(":", 2)
        self.peer = peer
        self.start_time = start_time
        self.start = float(start)
        self.end = self.start + float(duration)
        self.before_values = {}  # integration stamp -> phi, within `duration` s before the cut
        self.first_after = None
        self.agreement_after = None

    def update(self, stats):
        phi, stamp = stats.get("phi_" + self.peer), stats.get(f"phi_{self.peer} stamp")
        if phi is None or stamp is None:
            return
        phi, at = float(phi), float(stamp) - self.start_time
        if at < self.start:
            if at >= self.start - (self.end - self.start):
                self.before_values[at] = phi
        elif at >= self.end:
            if self.first_after is None:
                self.first_after = phi
            before = self.before()
            if self.agreement_after is None and before is not None and phi < before:
                self.agreement_after = at - self.end

    def before(self):
        return statistics.median(self.before_values.values()) if self.before_values else None

    def results(self, prefix):
        nan = float("nan")
        value = lambda v: v if v is not None else nan
        return [f"{prefix}phi_{self.peer}_before_cut: {value(self.before()):.6g}",
                f"{prefix}phi_{self.peer}_after_restore: {value(self.first_after):.6g}",
                f"{prefix}link_restore_to_agreement_s: {value(self.agreement_after):.1f}"]


CSV_COLUMNS = ("t_s,robot,ground_coverage,volume_coverage,normalised_entropy,distance_m,phi_map,"
               "bytes_sent_per_s,bytes_per_s_map,bytes_per_s_plan,bytes_per_s_ledger,bytes_per_s_pose,round")


def append_csv(path, rows):
    """Appends rows (lists of values) to the CSV at path, with the header when it is new.
    Under an exclusive lock: the monitors of a multi-master team write one file."""
    with open(path, "a") as f:
        fcntl.flock(f, fcntl.LOCK_EX)
        if os.fstat(f.fileno()).st_size == 0:
            f.write(CSV_COLUMNS + "\n")
        for row in rows:
            f.write(",".join(str(v) for v in row) + "\n")


class Monitor:
    def __init__(self, robot_id, consensus, link_cut=None):
        self.robot_id = robot_id
        self.link_cut = link_cut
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
        if self.link_cut is not None:
            self.link_cut.update(self.stats)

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

    def csv_row(self, elapsed):
        m = self.metrics
        nan = float("nan")
        row = [f"{elapsed:.1f}", self.robot_id]
        row += [f"{m.ground_coverage:.4f}", f"{m.volume_coverage:.4f}", f"{m.normalised_entropy:.4f}"] if m else [nan] * 3
        row.append(f"{self.distance:.2f}")
        row += [self.stat(k) for k in ("phi_map", "bytes_sent_per_s", "bytes_sent_per_s map", "bytes_sent_per_s plan",
                                        "bytes_sent_per_s ledger", "bytes_sent_per_s pose")]
        row.append(self.stats.get("round", nan))
        return row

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
            lines.append(f"{prefix}round: {self.stats.get('round', 'nan')}")
        if self.link_cut is not None:
            lines += self.link_cut.results(prefix)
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
    parser.add_argument("--prefix", action="store_true",
                        help="prefix the lines with the robot id even for one robot (one monitor per master)")
    parser.add_argument("--start-time", type=float,
                        help="time zero as seconds since the epoch (monitors of several masters share it)")
    parser.add_argument("--csv", help=f"append a row per robot to this CSV at every progress line and at the end ({CSV_COLUMNS})")
    parser.add_argument("--cut-link", metavar="PEER:START:DURATION",
                        help="the link to PEER is down from START s for DURATION s: measure phi to PEER around it")
    args = parser.parse_args(rospy.myargv()[1:])
    robot_ids = args.robot_ids or ["robot1"]
    if args.cut_link and len(robot_ids) != 1:
        parser.error("--cut-link is for the monitor of one robot")
    rospy.init_node("explore_monitor", anonymous=True, disable_signals=True)
    start = args.start_time if args.start_time is not None else time.time()
    clock = lambda: time.time() - start
    monitors = [Monitor(robot_id, args.consensus, LinkCutWatch(args.cut_link, start) if args.cut_link else None)
                for robot_id in robot_ids]
    prefix = {m.robot_id: ("" if len(monitors) == 1 and not args.prefix else f"{m.robot_id} ") for m in monitors}
    next_line = args.every
    done_at = None
    while not rospy.is_shutdown():
        elapsed = clock()
        if elapsed >= args.seconds:
            break
        if done_at is None and all(m.done for m in monitors):
            done_at = elapsed
            say(f"t = {elapsed:5.0f} s  the planner reports the exploration done")
        if done_at is not None and elapsed >= done_at + args.settle:
            break
        if elapsed >= next_line:
            for m in monitors:
                say(m.line(elapsed, prefix[m.robot_id]))
            if args.csv:
                append_csv(args.csv, [m.csv_row(elapsed) for m in monitors])
            next_line += args.every
        time.sleep(0.2)
    end = clock()
    for m in monitors:
        say(m.line(end, prefix[m.robot_id]))
    if args.csv:
        append_csv(args.csv, [m.csv_row(end) for m in monitors])
    missing = [m.robot_id for m in monitors if m.metrics is None]
    if missing:
        print(f"explore: no ground-truth metrics arrived for {', '.join(missing)}", file=sys.stderr)
        return 1
    for m in monitors:
        say("\n".join(m.results(prefix[m.robot_id])))
    return 0


if __name__ == "__main__":
    sys.exit(main())
