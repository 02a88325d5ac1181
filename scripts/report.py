#!/usr/bin/env python3
"""The demo report (issue 10): plots and REPORT.md of one team run.

Usage: /usr/bin/python3 scripts/report.py RESULTS_DIR

Reads RESULTS_DIR/metrics.csv (one row per robot per sample; columns COLUMNS below,
optional covered_m2; a value may be "nan" or empty before the robot's first
evaluation) and the optional RESULTS_DIR/run.json (a dict of the run's parameters), and
writes into RESULTS_DIR the plots PLOTS and REPORT.md: the parameters, a table of each
robot's final values (from its last row holding a value; printed exactly as in the CSV),
the plots, the images ground_truth.png / robotN_map.png found there side by side, and
the .ot files found there.

Exit status: 0; 2 when metrics.csv is missing or malformed (the message names the line);
1 on any other failure (e.g. matplotlib missing: Debian package python3-matplotlib).
"""

import csv
import json
import math
import os
import re
import sys

COLUMNS = ["t_s", "robot", "ground_coverage", "volume_coverage", "normalised_entropy", "distance_m",
           "phi_map", "bytes_sent_per_s", "bytes_per_s_map", "bytes_per_s_plan", "bytes_per_s_ledger",
           "bytes_per_s_pose", "round"]
OPTIONAL_COLUMNS = ["covered_m2"]
KINDS = ["map", "plan", "ledger", "pose"]
PLOTS = ["coverage_vs_time.png", "entropy_vs_time.png", "coverage_vs_distance.png", "entropy_vs_distance.png",
         "phi_vs_time.png", "bandwidth_vs_coverage.png"]


class CsvError(Exception):
    """metrics.csv is missing or malformed (exit status 2)."""


def read_metrics(path):
    """{robot: [row, ...]} sorted by t_s; a row maps each column to (raw text, float)."""
    if not os.path.isfile(path):
        raise CsvError(f"{path}: no such file")
    try:
        with open(path, newline="") as f:
            lines = list(csv.reader(f))
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise CsvError(f"{path}: cannot be read: {e}")
    if not lines or not lines[0]:
        raise CsvError(f"{path}: empty (expected the header {','.join(COLUMNS)})")
    header = [h.strip() for h in lines[0]]
    missing = [c for c in COLUMNS if c not in header]
    unknown = [c for c in header if c not in COLUMNS + OPTIONAL_COLUMNS]
    if missing or unknown or len(set(header)) != len(header):
        raise CsvError(f"{path}: line 1: the header must be {','.join(COLUMNS)} (optionally covered_m2)"
                       + (f"; missing: {', '.join(missing)}" if missing else "")
                       + (f"; unexpected: {', '.join(unknown)}" if unknown else ""))
    robots = {}
    for number, fields in enumerate(lines[1:], start=2):
        if not fields or all(not x.strip() for x in fields):
            continue
        if len(fields) != len(header):
            raise CsvError(f"{path}: line {number}: {len(fields)} fields, the header has {len(header)}")
        row = {}
        for name, text in zip(header, (x.strip() for x in fields)):
            if name == "robot":
                if not text:
                    raise CsvError(f"{path}: line {number}: empty robot")
                row[name] = (text, None)
                continue
            try:
                value = float(text) if text else math.nan
            except ValueError:
                raise CsvError(f"{path}: line {number}: {name} is not a number: '{text}'")
            if math.isinf(value):
                raise CsvError(f"{path}: line {number}: {name} is infinite")
            row[name] = (text, value)
        if math.isnan(row["t_s"][1]):
            raise CsvError(f"{path}: line {number}: t_s must be a number")
        robots.setdefault(row["robot"][0], []).append(row)
    if not robots:
        raise CsvError(f"{path}: no data rows")
    for rows in robots.values():
        rows.sort(key=lambda r: r["t_s"][1])
    return dict(sorted(robots.items(), key=lambda kv: robot_order(kv[0])))


def robot_order(name):
    """robot2 before robot10."""
    m = re.match(r"^(.*?)(\d+)$", name)
    return (m.group(1), int(m.group(2)), name) if m else (name, -1, name)


def series(rows, column):
    return [r[column][1] for r in rows]


def final(rows, column):
    """Raw text of the last value of `column` that is a number, or None."""
    for r in reversed(rows):
        if column in r and not math.isnan(r[column][1]):
            return r[column][0]
    return None


def mean(values):
    finite = [v for v in values if not math.isnan(v)]
    return sum(finite) / len(finite) if finite else None


def read_run(path):
    """The run.json dict, {} when absent; a warning (not an error) when unreadable."""
    if not os.path.isfile(path):
        return {}
    try:
        with open(path) as f:
            run = json.load(f)
    except (OSError, ValueError) as e:
        print(f"report.py: warning: {path} ignored: {e}", file=sys.stderr)
        return {}
    if not isinstance(run, dict):
        print(f"report.py: warning: {path} ignored: not a JSON object", file=sys.stderr)
        return {}
    return run


def plot_all(robots, out_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    colours = {robot: plt.get_cmap("tab10")(i % 10) for i, robot in enumerate(robots)}

    def save(fig, name):
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, name), dpi=100)
        plt.close(fig)

    def lines(name, title, xcol, xlabel, ycols, ylabel, log=False):
        fig, ax = plt.subplots(figsize=(7, 4.5))
        points = 0
        for robot, rows in robots.items():
            for ycol, style, label in ycols:
                x, y = series(rows, xcol), series(rows, ycol)
                if log:  # log axis: no zero or negative values
                    y = [v if v > 0 else math.nan for v in y]
                points += sum(1 for a, b in zip(x, y) if not math.isnan(a) and not math.isnan(b))
                ax.plot(x, y, style, color=colours[robot], marker=".", markersize=4,
                        label=f"{robot} {label}".strip())
        if points == 0:  # e.g. phi of a robot alone: nan or 0 throughout
            ax.text(0.5, 0.5, "no values to plot" + (" (none > 0)" if log else ""), transform=ax.transAxes,
                    ha="center", va="center", color="grey")
        elif log:
            ax.set_yscale("log")
        ax.set_title(title)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="small")
        save(fig, name)

    coverage = [("ground_coverage", "-", "ground"), ("volume_coverage", "--", "volume")]
    lines("coverage_vs_time.png", "Coverage over time", "t_s", "time since start [s]", coverage,
          "coverage [fraction of the observable ground / volume]")
    lines("entropy_vs_time.png", "Normalised map entropy over time", "t_s", "time since start [s]",
          [("normalised_entropy", "-", "")], "normalised entropy [nats per voxel]")
    lines("coverage_vs_distance.png", "Coverage against distance driven", "distance_m",
          "distance driven [m]", coverage, "coverage [fraction of the observable ground / volume]")
    lines("entropy_vs_distance.png", "Normalised map entropy against distance driven", "distance_m",
          "distance driven [m]", [("normalised_entropy", "-", "")], "normalised entropy [nats per voxel]")
    lines("phi_vs_time.png", "Map discrepancy \u03c6 between the robots over time", "t_s", "time since start [s]",
          [("phi_map", "-", "")], "\u03c6 (map discrepancy) [log scale]", log=True)

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 7.5), gridspec_kw={"height_ratios": [3, 2]})
    for robot, rows in robots.items():
        top.plot(series(rows, "ground_coverage"), [v / 1000 for v in series(rows, "bytes_sent_per_s")], "-",
                 color=colours[robot], marker=".", markersize=4, label=robot)
    top.set_title("Bandwidth sent against ground coverage")
    top.set_xlabel("ground coverage [fraction]")
    top.set_ylabel("sent [kB/s]")
    top.grid(True, alpha=0.3)
    top.legend(fontsize="small")
    names = list(robots)
    left = [0.0] * len(names)
    kind_colours = plt.get_cmap("Set2")
    for k, kind in enumerate(KINDS):
        widths = [(mean(series(robots[r], f"bytes_per_s_{kind}")) or 0.0) / 1000 for r in names]
        bottom.barh(names, widths, left=left, color=kind_colours(k), label=kind)
        left = [a + b for a, b in zip(left, widths)]
    bottom.invert_yaxis()
    bottom.set_title("Mean bandwidth sent per robot, by kind of message")
    bottom.set_xlabel("mean sent [kB/s]")
    bottom.grid(True, axis="x", alpha=0.3)
    bottom.legend(fontsize="small", ncol=len(KINDS))
    save(fig, "bandwidth_vs_coverage.png")


def fmt(value, digits):
    return "n/a" if value is None else f"{value:.{digits}f}"


def write_report(robots, run, out_dir):
    has_m2 = all(any("covered_m2" in r for r in rows) for rows in robots.values())
    out = []
    title = "ROAM demo report"
    brief = ", ".join(f"{k} {run[k]}" for k in ("world", "robots", "topology", "mode", "seconds") if k in run)
    out.append(f"# {title}" + (f": {brief}" if brief else ""))
    out.append("")
    if run:
        out.append("## Run")
        out.append("")
        out.append("| parameter | value |")
        out.append("|---|---|")
        for key, value in run.items():
            text = value if isinstance(value, str) else json.dumps(value)
            out.append(f"| {key} | {str(text).replace('|', '/')} |")
        out.append("")
    samples = sum(len(rows) for rows in robots.values())
    last_t = max(rows[-1]["t_s"][1] for rows in robots.values())
    out.append("## Final values per robot")
    out.append("")
    out.append(f"From `metrics.csv`: {samples} samples of {len(robots)} robots over {last_t:g} s. Each value is "
               "the robot's last one that is a number, as written in the CSV; mean bytes/s is the mean of "
               "`bytes_sent_per_s` over the robot's samples.")
    out.append("")
    head = ["robot", "t_s", "ground coverage", "volume coverage", "normalised entropy", "distance [m]", "\u03c6",
            "mean bytes/s"] + (["covered [m\u00b2]", "mean bytes/s per m\u00b2"] if has_m2 else []) + ["round"]
    out.append("| " + " | ".join(head) + " |")
    out.append("|" + "---|" * len(head))
    for robot, rows in robots.items():
        mean_bytes = mean(series(rows, "bytes_sent_per_s"))
        cells = [robot, rows[-1]["t_s"][0]]
        cells += [final(rows, c) or "n/a" for c in
                  ("ground_coverage", "volume_coverage", "normalised_entropy", "distance_m", "phi_map")]
        cells.append(fmt(mean_bytes, 0))
        if has_m2:
            m2 = final(rows, "covered_m2")
            per = mean_bytes / float(m2) if mean_bytes is not None and m2 and float(m2) > 0 else None
            cells += [m2 or "n/a", fmt(per, 1)]
        cells.append(final(rows, "round") or "n/a")
        out.append("| " + " | ".join(cells) + " |")
    out.append("")
    out.append("## Plots")
    out.append("")
    for name in PLOTS:
        out.append(f"![{name[:-4].replace('_', ' ')}]({name})")
        out.append("")

    files = sorted(os.listdir(out_dir))
    maps = sorted((f for f in files if re.match(r"^.+_map\.png$", f)), key=lambda f: robot_order(f[:-8]))
    images = (["ground_truth.png"] if "ground_truth.png" in files else []) + maps
    if images:
        out.append("## Maps from above")
        out.append("")
        out.append("| " + " | ".join(f[:-4].replace("_", " ") for f in images) + " |")
        out.append("|" + "---|" * len(images))
        out.append("| " + " | ".join(f"![{f[:-4]}]({f})" for f in images) + " |")
        out.append("")
    octrees = []
    for root, _, names in os.walk(out_dir):
        for n in names:
            if n.endswith(".ot"):
                p = os.path.join(root, n)
                octrees.append((os.path.relpath(p, out_dir), os.path.getsize(p)))
    if octrees:
        out.append("## Map files")
        out.append("")
        for rel, size in sorted(octrees):
            out.append(f"- [`{rel}`]({rel}) ({size} bytes)")
        out.append("")
    with open(os.path.join(out_dir, "REPORT.md"), "w") as f:
        f.write("\n".join(out))


def main(argv):
    if len(argv) != 2 or argv[1].startswith("-"):
        print("usage: report.py RESULTS_DIR", file=sys.stderr)
        return 2
    out_dir = argv[1]
    try:
        robots = read_metrics(os.path.join(out_dir, "metrics.csv"))
    except CsvError as e:
        print(f"report.py: error: {e}", file=sys.stderr)
        return 2
    run = read_run(os.path.join(out_dir, "run.json"))
    try:
        plot_all(robots, out_dir)
    except ImportError as e:
        print(f"report.py: error: {e} (install the Debian package python3-matplotlib)", file=sys.stderr)
        return 1
    write_report(robots, run, out_dir)
    print(f"report.py: wrote {os.path.join(out_dir, 'REPORT.md')} and {len(PLOTS)} plots "
          f"({len(robots)} robots)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
