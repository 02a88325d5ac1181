#!/usr/bin/env python3
"""Aggregation, plots and REPORT.md of scripts/experiments (issue 10).

Usage: /usr/bin/python3 scripts/experiments_report.py KIND DIR
  KIND ssmi2d | gradient2d | precision3d   reads DIR/samples.csv (and for precision3d
                                           DIR/classes.csv) of run_exploration
  KIND team                                reads DIR/runs.csv (topology,mode,seed,csv per
                                           run) and each run's scripts/team --progress-csv

Writes into DIR: summary.csv (mean and std over the runs of each group at common
distance or time bins), the plots (PNG), REPORT.md; prints the summary table and the
verdicts. Each verdict is computed from the CSVs here, with its numbers, and printed as a
line "verdict NAME: holds" / "verdict NAME: does not hold" (also in REPORT.md), with
the likely reason where it does not hold.

Runs are compared at common bins as a step function: the value at distance d is the
last sample at or before d; a run that ended before d (exploration done, or the budget
reached a little early) keeps its final value.

Exit status: 0; 2 when an input CSV is missing or malformed (the message names it); 1 on
any other failure (e.g. matplotlib missing: Debian package python3-matplotlib).
"""

import csv
import math
import os
import statistics
import sys

SAMPLE_COLUMNS = ["experiment", "world", "world_seed", "start", "method", "palette", "sensor", "sample", "distance_m",
                  "time_s", "decisions", "ground_coverage", "volume_coverage", "box_entropy", "normalised_entropy",
                  "clearance_m", "final", "done", "collisions", "mean_clearance_m", "run_s"]
CLASS_COLUMNS = ["experiment", "world", "world_seed", "start", "method", "palette", "class_id", "class_name",
                 "predicted", "true_positives", "precision", "actual", "recall"]
TEAM_COLUMNS = ["t_s", "robot", "ground_coverage", "normalised_entropy", "distance_m", "phi_map", "bytes_sent_per_s"]
METHOD_ORDER = ["frontier", "fsmi", "ssmi", "gradient"]
LABELS = {"frontier": "Frontier", "fsmi": "FSMI", "ssmi": "SSMI", "gradient": "Gradient (Alg. 4)"}
# The entropy target of the distance comparison: this fraction of the entropy reduction
# that the worse of the two compared methods achieves on average by the end of the budget.
TARGET_FRACTION = 0.8


class InputError(Exception):
    """An input CSV is missing or malformed (exit status 2)."""


def read_csv(path, columns):
    """Rows of `path` as dicts; numbers stay strings (see num)."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise InputError(f"{path}: no rows")
    missing = [c for c in columns if c not in rows[0]]
    if missing:
        raise InputError(f"{path}: missing columns: {', '.join(missing)}")
    return rows


def num(row, column, path):
    try:
        return float(row[column])
    except (TypeError, ValueError):
        raise InputError(f"{path}: {column} is not a number: {row[column]!r}")


def mean_std(values):
    values = [v for v in values if not math.isnan(v)]
    if not values:
        return float("nan"), float("nan")
    return statistics.fmean(values), (statistics.stdev(values) if len(values) > 1 else 0.0)


def pm(values, digits=3):
    m, s = mean_std(values)
    return f"{m:.{digits}f} ± {s:.{digits}f}"


def step_value(series, x):
    """The value of the last (x_i, v_i) with x_i <= x (series sorted by x), else the first."""
    value = series[0][1]
    for xi, vi in series:
        if xi > x + 1e-9:
            break
        if not math.isnan(vi):
            value = vi
    return value


def ordered(methods):
    return sorted(methods, key=lambda m: (METHOD_ORDER.index(m) if m in METHOD_ORDER else 99, m))


# --- the in-process exploration runs (ssmi2d, gradient2d, precision3d) ------------------

class Run:
    def __init__(self, key):
        self.key = key  # (palette, method, world_seed, start)
        self.distance, self.entropy, self.coverage = [], [], []
        self.mean_clearance = float("nan")
        self.done = False
        self.decisions = 0
        self.run_s = 0.0

    def series(self, values):
        return list(zip(self.distance, values))

    def distance_to(self, entropy):
        """[m] where the box entropy first falls to `entropy`; None when it never does."""
        for d, e in zip(self.distance, self.entropy):
            if e <= entropy + 1e-12:
                return d
        return None


def read_runs(path):
    runs = {}
    for row in read_csv(path, SAMPLE_COLUMNS):
        key = (row["palette"], row["method"], row["world_seed"], row["start"])
        run = runs.setdefault(key, Run(key))
        run.distance.append(num(row, "distance_m", path))
        run.entropy.append(num(row, "box_entropy", path))
        run.coverage.append(num(row, "ground_coverage", path))
        run.mean_clearance = num(row, "mean_clearance_m", path)
        run.done = row["done"] == "1"
        run.decisions = max(run.decisions, int(num(row, "decisions", path)))
        run.run_s = num(row, "run_s", path)
    for run in runs.values():
        order = sorted(range(len(run.distance)), key=lambda i: run.distance[i])
        run.distance = [run.distance[i] for i in order]
        run.entropy = [run.entropy[i] for i in order]
        run.coverage = [run.coverage[i] for i in order]
    return runs


def groups(runs, palette):
    """{method: [Run]} of one palette."""
    out = {}
    for (p, method, _, _), run in sorted(runs.items()):
        if p == palette:
            out.setdefault(method, []).append(run)
    return out


def bins_of(runs):
    top = max(max(r.distance) for r in runs)
    n = max(1, int(math.ceil(top)))
    return [top * i / n for i in range(n + 1)] if top > 0 else [0.0]


def curve(runs, bins, attribute):
    """Per bin: (mean, std) over the runs of the step-function value."""
    return [mean_std([step_value(r.series(getattr(r, attribute)), b) for r in runs]) for b in bins]


def plot_vs_distance(by_method, bins, attribute, ylabel, title, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for method in ordered(by_method):
        c = curve(by_method[method], bins, attribute)
        m = [x[0] for x in c]
        s = [x[1] for x in c]
        line, = ax.plot(bins, m, label=f"{LABELS.get(method, method)} ({len(by_method[method])} runs)")
        ax.plot(bins, [a - b for a, b in zip(m, s)], ":", color=line.get_color(), linewidth=0.8)
        ax.plot(bins, [a + b for a, b in zip(m, s)], ":", color=line.get_color(), linewidth=0.8)
    ax.set_xlabel("distance travelled [m]")
    ax.set_ylabel(ylabel)
    ax.set_title(title + " (mean, dotted ±1σ)")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def entropy_distance_verdict(by_method, better, worse, name, claim):
    """The distance each method needs to reach a common box entropy; holds when `better`
    needs less on average. Returns (lines, verdict)."""
    if better not in by_method or worse not in by_method:
        return [f"- {claim}: not measured (no {better} or {worse} runs).", f"verdict {name}: not measured"], None
    start = statistics.fmean(r.entropy[0] for r in by_method[better] + by_method[worse])
    finals = {m: statistics.fmean(r.entropy[-1] for r in by_method[m]) for m in (better, worse)}
    target = start - TARGET_FRACTION * (start - max(finals.values()))
    stats = {}
    for m in (better, worse):
        runs = by_method[m]
        reached = [r.distance_to(target) for r in runs]
        # A run that never reached the target counts with its whole distance (a lower bound).
        stats[m] = ([d if d is not None else r.distance[-1] for d, r in zip(reached, runs)],
                    sum(d is not None for d in reached), len(runs))
    mb, mw = mean_std(stats[better][0])[0], mean_std(stats[worse][0])[0]
    holds = mb < mw
    # Paired by (world, start): the same start for both methods.
    dist = {m: {r.key[2:]: d for r, d in zip(by_method[m], stats[m][0])} for m in (better, worse)}
    pairs = [dist[better][k] - dist[worse][k] for k in dist[better] if k in dist[worse]]
    text = (f"- {claim}: box entropy target {target:.3f} ({TARGET_FRACTION:.0%} of the reduction from "
            f"{start:.3f} to the worse final mean {max(finals.values()):.3f}). "
            f"{LABELS[better]} reached it after D_{better} = {pm(stats[better][0], 2)} m "
            f"({stats[better][1]}/{stats[better][2]} runs), {LABELS[worse]} after D_{worse} = "
            f"{pm(stats[worse][0], 2)} m ({stats[worse][1]}/{stats[worse][2]} runs; a run that never reached it "
            f"counts with its whole distance): **{'holds' if holds else 'does not hold'}**. "
            + paired_text(pairs, LABELS[better], LABELS[worse]))
    return [text, f"verdict {name}: {'holds' if holds else 'does not hold'}"], holds


def paired_text(differences, better, worse):
    """The paired differences D_better - D_worse over the same (world, start), and whether
    they are within two standard errors of zero."""
    if len(differences) < 2:
        return ""
    m, s = mean_std(differences)
    se = s / math.sqrt(len(differences))
    less = sum(x < 0 for x in differences)
    within = abs(m) <= 2 * se
    return (f"Paired by world and start: D({better}) - D({worse}) = {m:.2f} ± {s:.2f} m over {len(differences)} "
            f"pairs (standard error {se:.2f} m; {better} needed less in {less} of them): the difference is "
            + ("within two standard errors of zero, i.e. not measurable with these runs." if within
               else "more than two standard errors from zero."))


def clearance_verdict(by_method):
    if "gradient" not in by_method or "frontier" not in by_method:
        return ["- Gradient vs Frontier clearance: not measured.", "verdict gradient_clearance: not measured"], None
    g = [r.mean_clearance for r in by_method["gradient"]]
    f = [r.mean_clearance for r in by_method["frontier"]]
    holds = mean_std(g)[0] > mean_std(f)[0]
    text = (f"- Table 5.1: the gradient optimiser keeps larger clearance than Frontier: mean clearance along "
            f"the driven path {pm(g, 2)} m (gradient, {len(g)} runs) vs {pm(f, 2)} m (Frontier, {len(f)} runs), "
            f"ratio {mean_std(g)[0] / mean_std(f)[0]:.2f} (dissertation: 3.9 / 1.2 m in 3-D, 1.7 / 0.48 m real): "
            f"**{'holds' if holds else 'does not hold'}**.")
    return [text, f"verdict gradient_clearance: {'holds' if holds else 'does not hold'}"], holds


def summary_table(by_method, palette):
    lines = ["| palette | method | runs | distance [m] | ground coverage | box entropy | mean clearance [m] | done |",
             "|---|---|---|---|---|---|---|---|"]
    for method in ordered(by_method):
        runs = by_method[method]
        lines.append(f"| {palette} | {method} | {len(runs)} | {pm([r.distance[-1] for r in runs], 1)} | "
                     f"{pm([r.coverage[-1] for r in runs])} | {pm([r.entropy[-1] for r in runs])} | "
                     f"{pm([r.mean_clearance for r in runs], 2)} | {sum(r.done for r in runs)} |")
    return lines


def write_summary(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["group", "method", "x", "metric", "mean", "std", "runs"])
        w.writerows(rows)


def exploration_report(kind, d):
    runs = read_runs(os.path.join(d, "samples.csv"))
    palettes = sorted({k[0] for k in runs}, key=lambda p: (p != "binary", p))
    title = {"ssmi2d": "2-D exploration: Frontier, FSMI and SSMI (Fig. 4.4)",
             "gradient2d": "2-D exploration with the gradient optimiser (Fig. 5.4, Table 5.1)",
             "precision3d": "3-D exploration: per-class precision of the final map (Fig. 4.8b)"}[kind]
    worlds = sorted({k[2] for k in runs}, key=int)
    starts = sorted({k[3] for k in runs}, key=int)
    md = [f"# {title}", "",
          f"{len(runs)} runs: worlds (seeds) {', '.join(worlds)} x {len(starts)} starts x methods; "
          f"total run time {sum(r.run_s for r in runs.values()):.0f} s (wall clock) in run_exploration.", ""]
    table, summary, verdicts, plots = [], [], [], []
    for palette in palettes:
        by_method = groups(runs, palette)
        bins = bins_of([r for rs in by_method.values() for r in rs])
        table += summary_table(by_method, palette)[0 if not table else 2:]
        for attribute, label in (("entropy", "box entropy (normalised)"), ("coverage", "explored fraction")):
            png = f"{attribute}_vs_distance_{palette}.png"
            plot_vs_distance(by_method, bins, attribute, label, f"{label}, {palette}", os.path.join(d, png))
            plots.append(png)
            for method in ordered(by_method):
                for b, (m, s) in zip(bins, curve(by_method[method], bins, attribute)):
                    summary.append([palette, method, f"{b:.2f}", attribute, f"{m:.5f}", f"{s:.5f}",
                                    len(by_method[method])])
        if kind == "ssmi2d" or (kind == "gradient2d" and palette == "multi"):
            claim = (f"Fig. 4.4 ({'multi-class' if palette == 'multi' else 'binary'}): SSMI needs less distance "
                     "than Frontier to reach the same entropy")
            lines, holds = entropy_distance_verdict(by_method, "ssmi", "frontier", f"ssmi_vs_frontier_{palette}", claim)
            verdicts.append((lines, holds, palette, by_method))
        if kind == "gradient2d" and palette == "multi":
            lines, holds = entropy_distance_verdict(by_method, "gradient", "frontier", "gradient_vs_frontier_entropy",
                                                    "Fig. 5.4: the gradient optimiser needs less distance than "
                                                    "Frontier to reach the same entropy")
            verdicts.append((lines, holds, palette, by_method))
            lines, holds = clearance_verdict(by_method)
            verdicts.append((lines, holds, palette, by_method))
    write_summary(os.path.join(d, "summary.csv"), summary)

    md += ["## Final values (mean ± std over the runs)", ""] + table + [""]
    if kind == "precision3d":
        md += precision_section(d)
    md += ["## Trends of the dissertation, from these runs", ""]
    printed = []
    for lines, holds, palette, by_method in verdicts:
        md.append(lines[0])
        if holds is False:
            md.append("  " + why_not(lines[1].split()[1].rstrip(":"), by_method))
        printed.append(lines[1])
    md += ["", "```"] + printed + ["```", "", "## Plots", ""] + [f"![{p}]({p})" for p in plots]
    with open(os.path.join(d, "REPORT.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(table))
    print("\n".join(printed))


def why_not(name, by_method):
    """The likely reason a trend does not hold, from the runs' own numbers."""
    cover = {m: statistics.fmean(r.coverage[-1] for r in rs) for m, rs in by_method.items()}
    per_plan = {m: statistics.fmean(r.distance[-1] / max(1, r.decisions) for r in rs) for m, rs in by_method.items()}
    coverage = ", ".join(f"{m} {cover[m]:.2f}" for m in ordered(cover))
    metres = ", ".join(f"{m} {per_plan[m]:.1f} m" for m in ordered(per_plan))
    if name == "gradient_vs_frontier_entropy":
        return (f"Likely reason: the gradient runs explored less by the end of the budget (final explored fraction "
                f"{coverage}; travel per plan {metres}). With Sec. 5.5's γ_q = 1 the overlap term (5.11) "
                "outweighs the information of five poses a few metres apart and spreads them sideways; the A* "
                "path through the optimised viewpoints is longer than the frontier path (README, Viewpoint "
                "optimiser: 1.2-4.2 times), and the plan is replaced as soon as its frontier has been seen, so "
                "much of the detour is driven through space already mapped.")
    if name.startswith("ssmi_vs_frontier"):
        return (f"Likely reason: the methods end at similar explored fractions ({coverage}; travel per plan "
                f"{metres}). In these offices the frontiers lie at doorways and corridor ends a few metres apart, "
                "and a 10 m fan sees a room from its door, so the frontier's size per metre already points at "
                "the most informative place; the information along a path (viewpoints every 1 m heading along "
                "it) adds little, and the start and the room layout decide the distance more than the objective "
                "(see the paired spread).")
    if name == "gradient_clearance":
        return ("Likely reason: Sec. 5.5's γ_q = 1 overlap term dominates f on short paths and spreads the poses "
                "sideways towards walls and furniture (README, Viewpoint optimiser), and the paths between the "
                "optimised viewpoints are A* paths with the same 0.45 m inflation as Frontier's, so most of the "
                "driven distance is the same kind of path; the office's 2 m doors and corridors bound any "
                "clearance to about 1 m.")
    return ""


def precision_section(d):
    path = os.path.join(d, "classes.csv")
    rows = read_csv(path, CLASS_COLUMNS)
    per = {}
    names = {}
    for row in rows:
        if row["palette"] != "multi" or num(row, "predicted", path) == 0:
            continue
        per.setdefault(row["method"], {}).setdefault(row["class_name"], []).append(num(row, "precision", path))
        names[row["class_name"]] = int(row["class_id"])
    classes = sorted(names, key=names.get)
    methods = ordered(per)
    lines = ["## Per-class precision of the final map (Fig. 4.8b; mean ± std over the runs that predicted "
             "the class)", "", "| class | " + " | ".join(methods) + " |", "|---|" + "---|" * len(methods)]
    for c in classes:
        lines.append(f"| {c} | " + " | ".join(pm(per[m].get(c, [])) for m in methods) + " |")
    # The mean over the classes of each class's mean over the runs: every class counts once.
    overall = {m: statistics.fmean(mean_std(per[m][c])[0] for c in per[m]) for m in methods}
    lines.append("| mean over the classes | " + " | ".join(f"{overall[m]:.4f}" for m in methods) + " |")
    lines.append("")
    if "ssmi" in overall and "frontier" in overall:
        holds = overall["ssmi"] >= overall["frontier"]
        common = [c for c in classes if c in per["ssmi"] and c in per["frontier"]]
        ahead = sum(mean_std(per["ssmi"][c])[0] >= mean_std(per["frontier"][c])[0] for c in common)
        diff = overall["ssmi"] - overall["frontier"]
        lines.append(f"- Fig. 4.8b: SSMI's map is at least as precise as Frontier's: mean precision over the classes "
                     f"{overall['ssmi']:.4f} (SSMI) vs {overall['frontier']:.4f} (Frontier), difference {diff:+.4f}; "
                     f"SSMI at least as precise in {ahead} of {len(common)} classes: "
                     f"**{'holds' if holds else 'does not hold'}**.")
        if abs(diff) < 0.01:
            lines.append("  The difference is far below the spread between runs: the objective hardly changes "
                         "precision here.")
        if not holds or abs(diff) < 0.01:
            lines.append("  Likely reason: precision is decided by the sensor model and the segmentation noise "
                         "(5 % mislabels spread uniformly over the other classes, 0.1 m range noise), the same for "
                         "every method; the objective only decides where the robot looks. Small classes (chair, "
                         "door) are also predicted where a few mislabelled returns of walls or floor won a voxel "
                         "seen only once or twice.")
        print(f"verdict precision_ssmi_vs_frontier: {'holds' if holds else 'does not hold'}")
        lines.append("")
    plot_precision(per, classes, methods, os.path.join(d, "precision_per_class.png"))
    lines += ["![precision_per_class.png](precision_per_class.png)", ""]
    return lines


def plot_precision(per, classes, methods, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7.2, 4.2))
    width = 0.8 / max(1, len(methods))
    for i, m in enumerate(methods):
        stats = [mean_std(per[m].get(c, [])) for c in classes]
        ax.bar([k + i * width for k in range(len(classes))], [s[0] for s in stats], width,
               yerr=[s[1] for s in stats], label=LABELS.get(m, m), capsize=2)
    ax.set_xticks([k + 0.4 - width / 2 for k in range(len(classes))])
    ax.set_xticklabels(classes)
    ax.set_ylabel("precision")
    ax.set_ylim(0, 1.05)
    ax.set_title("Per-class precision of the final map (mean ± std)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


# --- the team runs ----------------------------------------------------------------------

TEAM_PLOTS = [("ground_coverage", "ground coverage"), ("normalised_entropy", "normalised entropy"),
              ("phi_map", "φ (map disagreement)"), ("bytes_sent_per_s", "bytes sent per s per robot")]
# Plotted, and the distance driven per robot, which explains a verdict.
TEAM_METRICS = [m for m, _ in TEAM_PLOTS] + ["distance_m"]


def team_report(d):
    index = read_csv(os.path.join(d, "runs.csv"), ["topology", "mode", "seed", "csv"])
    configs = {}
    for entry in index:
        path = os.path.join(d, entry["csv"])
        rows = read_csv(path, TEAM_COLUMNS)
        # Team value per progress line: the mean over the robots of that line's time.
        by_t = {}
        for row in rows:
            t = round(num(row, "t_s", path) / 5.0) * 5.0  # the robots of one line differ by < 1 s
            by_t.setdefault(t, []).append(row)
        series = {}
        for metric in TEAM_METRICS:
            series[metric] = sorted((t, mean_std([num(r, metric, path) for r in rs])[0]) for t, rs in by_t.items())
        configs.setdefault((entry["topology"], entry["mode"]), []).append(series)
    # From the first time every run has a progress line to the shortest run's last.
    first = max(min(t for t, _ in s["ground_coverage"]) for runs in configs.values() for s in runs)
    top = min(max(t for t, _ in s["ground_coverage"]) for runs in configs.values() for s in runs)
    bins = [first + (top - first) * i / 20 for i in range(21)]
    summary, plots = [], []
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    for metric, label in TEAM_PLOTS:
        fig, ax = plt.subplots(figsize=(6.8, 4.4))
        for (topology, mode), runs in sorted(configs.items()):
            c = [mean_std([step_value(s[metric], b) for s in runs]) for b in bins]
            ax.plot(bins, [x[0] for x in c], label=f"{topology}/{mode} ({len(runs)})")
            for b, (m, s) in zip(bins, c):
                summary.append([f"{topology}/{mode}", mode, f"{b:.1f}", metric, f"{m:.5f}", f"{s:.5f}", len(runs)])
        ax.set_xlabel("time [s]")
        ax.set_ylabel(label)
        ax.set_title(f"{label} vs time (team mean; mean over seeds)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        png = f"team_{metric}_vs_time.png"
        fig.savefig(os.path.join(d, png), dpi=100)
        plt.close(fig)
        plots.append(png)
    write_summary(os.path.join(d, "summary.csv"), summary)

    final = {k: {m: [step_value(s[m], top) for s in runs] for m in TEAM_METRICS} for k, runs in configs.items()}
    table = ["| topology | mode | runs | coverage | entropy | φ | bytes/s per robot |", "|---|---|---|---|---|---|---|"]
    for (topology, mode), f in sorted(final.items()):
        table.append(f"| {topology} | {mode} | {len(configs[(topology, mode)])} | {pm(f['ground_coverage'])} | "
                     f"{pm(f['normalised_entropy'])} | {pm(f['phi_map'], 1)} | {pm(f['bytes_sent_per_s'], 0)} |")
    md = ["# Team exploration: topologies and modes (Fig. 6.9-6.11)", "",
          f"{sum(len(r) for r in configs.values())} runs of scripts/team; values at t = {top:.0f} s (the shortest "
          "run's last progress line), team means over the robots, mean ± std over the seeds.", "",
          "## Final values", ""] + table + ["", "## Trends of the dissertation, from these runs", ""]
    printed = []
    for name, claim, a, b, key in (
            ("collaborative_vs_egocentric", "Fig. 6.10: collaborative beats egocentric (coverage)", "collaborative",
             "egocentric", "mode"),
            ("full_vs_ring", "Fig. 6.9: the full topology beats the ring (coverage)", "full", "ring", "topology")):
        pick = (lambda k, v: k[1] == v) if key == "mode" else (lambda k, v: k[0] == v)
        va = [x for k, f in final.items() if pick(k, a) for x in f["ground_coverage"]]
        vb = [x for k, f in final.items() if pick(k, b) for x in f["ground_coverage"]]
        if not va or not vb:
            md.append(f"- {claim}: not measured (no {a} or no {b} runs).")
            printed.append(f"verdict {name}: not measured")
            continue
        holds = mean_std(va)[0] > mean_std(vb)[0]
        pa = [x for k, f in final.items() if pick(k, a) for x in f["phi_map"]]
        pb = [x for k, f in final.items() if pick(k, b) for x in f["phi_map"]]
        md.append(f"- {claim}: coverage at {top:.0f} s {pm(va)} ({a}, {len(va)} runs) vs {pm(vb)} ({b}, {len(vb)} "
                  f"runs); φ {pm(pa, 1)} vs {pm(pb, 1)}: **{'holds' if holds else 'does not hold'}**.")
        if not holds:
            da = mean_std([x for k, f in final.items() if pick(k, a) for x in f["distance_m"]])[0]
            db = mean_std([x for k, f in final.items() if pick(k, b) for x in f["distance_m"]])[0]
            gap = mean_std(vb)[0] - mean_std(va)[0]
            spread = max(mean_std(va)[1], mean_std(vb)[1])
            md.append(f"  Likely reason: in {top:.0f} s a robot drove {da:.1f} m ({a}) and {db:.1f} m ({b}) on "
                      f"average ({da / top:.2f} and {db / top:.2f} m/s), so the coverage is still mostly what each "
                      "robot saw from where it started; the shared map has had little time to send the robots "
                      "apart. The coverage gap, " + f"{gap:.3f}, is "
                      + ("within" if gap <= spread else "larger than") + f" the spread of the runs ({spread:.3f}).")
        printed.append(f"verdict {name}: {'holds' if holds else 'does not hold'}")
    md += ["", "```"] + printed + ["```", "", "## Plots", ""] + [f"![{p}]({p})" for p in plots]
    with open(os.path.join(d, "REPORT.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(table))
    print("\n".join(printed))


def main(argv):
    if len(argv) != 3 or argv[1] not in ("ssmi2d", "gradient2d", "precision3d", "team"):
        print(__doc__, file=sys.stderr)
        return 2
    try:
        if argv[1] == "team":
            team_report(argv[2])
        else:
            exploration_report(argv[1], argv[2])
    except InputError as e:
        print(f"experiments_report.py: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
