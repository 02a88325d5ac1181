#!/usr/bin/env python3
"""Resident memory of every process of a scripts/team session, over time (scripts/soak).

Every --every seconds, for every process whose ROS_LOG_DIR lies under --session-dir
(scripts/team gives robot N's processes SESSION/rosN), appends to --csv the row
    t_s,robot,process,pid,rss_kb
with t_s from --start-time (seconds since the epoch), robot from that directory, the
process named by its ROS node name (__name:=...) or else its program (rosmaster,
roslaunch and its launch file, ...). Runs until --seconds have passed or it is stopped (SIGINT / SIGTERM).
"""
import argparse
import os
import re
import signal
import sys
import time

COLUMNS = "t_s,robot,process,pid,rss_kb"


def process_robot(pid, session_dir):
    """robotN when pid belongs to the session (its ROS_LOG_DIR is SESSION/rosN), else None."""
    try:
        with open(f"/proc/{pid}/environ", "rb") as f:
            env = f.read().split(b"\0")
    except OSError:
        return None
    for entry in env:
        if entry.startswith(b"ROS_LOG_DIR="):
            match = re.fullmatch(re.escape(session_dir) + r"/ros([0-9]+)/?", entry[12:].decode(errors="replace"))
            return f"robot{match.group(1)}" if match else None
    return None


def process_name(pid):
    with open(f"/proc/{pid}/cmdline", "rb") as f:
        args = [a.decode(errors="replace") for a in f.read().split(b"\0") if a]
    for a in args:
        if a.startswith("__name:="):
            return a[len("__name:="):]
    if args and os.path.basename(args[0]).startswith("python"):
        args = args[1:]  # the script is the program
    if not args:
        return "?"
    program = os.path.basename(args[0])
    launch_files = [os.path.basename(a) for a in args[1:] if a.endswith(".launch")]
    return f"{program} {launch_files[0]}" if launch_files else program


def rss_kb(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0


def sample(session_dir, elapsed):
    rows = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        robot = process_robot(entry, session_dir)
        if robot is None:
            continue
        try:
            rows.append(f"{elapsed:.1f},{robot},{process_name(entry)},{entry},{rss_kb(entry)}")
        except OSError:
            continue  # it ended meanwhile
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--session-dir", required=True)
    parser.add_argument("--csv", required=True)
    parser.add_argument("--every", type=float, default=30.0)
    parser.add_argument("--seconds", type=float, required=True)
    parser.add_argument("--start-time", type=float, default=None)
    args = parser.parse_args()
    session_dir = os.path.realpath(args.session_dir)
    start = args.start_time if args.start_time is not None else time.time()
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    with open(args.csv, "a") as out:
        if out.tell() == 0:
            out.write(COLUMNS + "\n")
        try:
            while time.time() - start <= args.seconds:
                rows = sample(session_dir, time.time() - start)
                out.write("".join(r + "\n" for r in rows))
                out.flush()
                time.sleep(args.every)
        except KeyboardInterrupt:
            pass
    return 0


if __name__ == "__main__":
    sys.exit(main())
