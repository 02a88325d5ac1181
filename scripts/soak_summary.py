#!/usr/bin/env python3
"""The verdict of a soak run (scripts/soak) from what it left in its directory.

Reads rss.csv (scripts/rss_sampler.py), progress.csv (explore_monitor.py --csv),
team.txt (scripts/team's output) and logs/ (every process's output). Prints per process
its RSS at the end of its warm-up (the median of the samples 5 to 7 minutes after it
started) and at the end (the median of its last 2 minutes), the growth in % and per hour (least-squares slope after the warm-up); per robot
the last message rates (bytes/s per kind) and its ERROR / FATAL log lines (the most
frequent ones); node deaths and whether the restarted robot resumed its map.
Exit status 1 when a node died, the restarted robot did not resume, or a process's RSS
grew by more than --max-growth % after its warm-up.
"""
import argparse
import collections
import csv
import glob
import math
import os
import re
import sys

WARM_UP_S = 300.0
WINDOW_S = 120.0  # the medians at both ends of the measured stretch


def rss_series(path):
    series = collections.defaultdict(list)  # (robot, process, pid) -> [(t, kB)]
    with open(path) as f:
        for row in csv.DictReader(f):
            series[(row["robot"], row["process"], row["pid"])].append((float(row["t_s"]), int(row["rss_kb"])))
    return series


def growth(samples):
    """(kB after warm-up, kB at the end, growth %, % per hour) or None when too short.
    Both ends are medians over WINDOW_S: one sample swings by +-5 % with the allocator
    (1 MB map messages come and go), so a single one at a dip would read as growth."""
    start = samples[0][0]
    after = [(t, kb) for t, kb in samples if t >= start + WARM_UP_S]
    if len(after) < 3 or after[-1][0] - after[0][0] < 2 * WINDOW_S:
        return None
    median = lambda values: sorted(values)[len(values) // 2]
    base = median([kb for t, kb in after if t <= after[0][0] + WINDOW_S])
    end = median([kb for t, kb in after if t >= after[-1][0] - WINDOW_S])
    n = len(after)
    mean_t = sum(t for t, _ in after) / n
    mean_kb = sum(kb for _, kb in after) / n
    var = sum((t - mean_t) ** 2 for t, _ in after)
    slope = sum((t - mean_t) * (kb - mean_kb) for t, kb in after) / var if var > 0 else 0.0
    return base, end, 100.0 * (end - base) / base, 100.0 * slope * 3600.0 / base


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("directory")
    parser.add_argument("--restarted", help="the robot that was restarted and must have resumed its map")
    parser.add_argument("--max-growth", type=float, default=10.0, help="[%%] allowed RSS growth after the warm-up")
    args = parser.parse_args()
    d = args.directory
    failures = []

    print("== resident memory per process (median of 2 min after its 5 min warm-up -> of its last 2 min)")
    for (robot, process, pid), samples in sorted(rss_series(os.path.join(d, "rss.csv")).items()):
        g = growth(samples)
        if g is None:
            continue
        base, end, percent, per_hour = g
        print(f"{robot:8s} {process:40s} {base / 1024:8.1f} MiB -> {end / 1024:8.1f} MiB  "
              f"{percent:+6.1f} %  ({per_hour:+7.1f} %/h)")
        if percent > args.max_growth:
            failures.append(f"{robot} {process} (pid {pid}) grew by {percent:.1f} % after its warm-up")

    print("== message rates at the end (bytes/s sent per kind)")
    last = {}
    with open(os.path.join(d, "progress.csv")) as f:
        for row in csv.DictReader(f):
            last[row["robot"]] = row
    for robot, row in sorted(last.items()):
        kinds = "  ".join(f"{k} {float(row['bytes_per_s_' + k]):.0f}" for k in ("map", "plan", "ledger", "pose"))
        print(f"{robot:8s} total {float(row['bytes_sent_per_s']):.0f}  {kinds}  (coverage {row['ground_coverage']})")

    print("== ERROR / FATAL log lines per robot")
    for robot_logs in sorted({re.sub(r"_.*", "", os.path.basename(p)) for p in glob.glob(os.path.join(d, "logs", "robot*.log"))}):
        counts = collections.Counter()
        for path in glob.glob(os.path.join(d, "logs", robot_logs + "_*.log")):
            with open(path, errors="replace") as f:
                for line in f:
                    line = re.sub(r"\x1b\[[0-9;]*m", "", line)  # the terminal colours of rosconsole
                    match = re.search(r"\[(ERROR|FATAL)\] \[[0-9.]+\]: (.*)", line)
                    if match:
                        counts[f"{match.group(1)} {re.sub(r'[0-9.]+', '#', match.group(2))[:100]}"] += 1
        print(f"{robot_logs}: {sum(counts.values())}")
        for text, n in counts.most_common(5):
            print(f"    {n:6d} x {text}")

    with open(os.path.join(d, "team.txt"), errors="replace") as f:
        team = f.read()
    for robot, died in re.findall(r"^(robot[0-9]) nodes_died: ([0-9]+)$", team, re.M):
        if int(died):
            failures.append(f"{robot}: {died} node(s) died")
    if not re.search(r"^robot[0-9] nodes_died:", team, re.M):
        failures.append("scripts/team printed no nodes_died lines (it did not finish)")
    if args.restarted:
        resumed = re.search(rf"{args.restarted} is back: (resumed [0-9]+ leaves.*)", team)
        print(f"== {args.restarted} after its restart: {resumed.group(1) if resumed else 'did not resume a map'}")
        if not resumed:
            failures.append(f"{args.restarted} did not resume its map after the restart")

    for f in failures:
        print(f"soak: FAIL: {f}")
    print("soak: " + ("passed" if not failures else f"{len(failures)} failure(s)"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
