#!/usr/bin/python3
"""The analysis step of `neuroevo study`: statistics, report and figures of a study folder.

Usage: study_analyze.py STUDY_DIR      (what `neuroevo study --analyze STUDY_DIR` runs)

Reads STUDY_DIR/study.json (the resolved study), STUDY_DIR/runs.csv (one row per finished run) and, for the figures,
each run folder's generations.csv, training_points.csv, champion_test.csv, population_test.csv and champion.dot.
Writes report.md,
statistics.json and figures/*.png + *.svg. Exit code 2 (with a message) for a folder that is not a study.
"""

from __future__ import annotations

import csv
import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import study_stats as st  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

GENERALIZATION = [("test_champion_solved", "champion"),
                  ("test_population_mean_solved", "population mean"),
                  ("test_population_union_solved", "population union")]
DEFAULT_MEASURES = ["swing_up_steps"] + [m for m, _ in GENERALIZATION]


class BadInput(Exception):
    pass


def number(text: str):
    if text == "":
        return None
    try:
        return float(text)
    except ValueError:
        return text


def read_csv(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return [{k: number(v) for k, v in row.items()} for row in csv.DictReader(f)]


def load(study_dir: Path):
    try:
        spec = json.loads((study_dir / "study.json").read_text())
    except FileNotFoundError:
        raise BadInput(f"{study_dir}: not a study folder (no study.json)")
    except json.JSONDecodeError as e:
        raise BadInput(f"{study_dir / 'study.json'}: not JSON: {e}")
    if not (study_dir / "runs.csv").exists():
        raise BadInput(f"{study_dir}: no runs.csv (no run has finished yet)")
    rows = read_csv(study_dir / "runs.csv")
    arms = [a["name"] for a in spec["arms"]]
    for i, r in enumerate(rows):
        if r.get("arm") not in arms:
            raise BadInput(f"{study_dir / 'runs.csv'}: row {i + 2}: arm '{r.get('arm')}' is not an arm of the study")
    return spec, rows


def as_percent(rows: list[dict], measure: str) -> bool:
    return measure.startswith("test_") and measure != "test_counted" and all(r.get("test_counted") for r in rows)


def values(rows, arm, measure, percent):
    out = []
    for r in rows:
        if r["arm"] != arm:
            continue
        v = r.get(measure)
        if isinstance(v, float):
            out.append(100.0 * v / r["test_counted"] if percent else v)
    return out


def by_seed(rows, arm, measure) -> dict:
    """An arm's values of a measure keyed by seed, in runs.csv's own unit (runs without a value left out)."""
    return {int(r["seed"]): r[measure] for r in rows if r["arm"] == arm and isinstance(r.get(measure), float)}


def fmt(x, digits=3):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "–"
    if isinstance(x, float) and abs(x) >= 1000:
        return f"{x:,.0f}"
    return f"{x:.{digits}g}"


def run_dir(study_dir: Path, row: dict) -> Path:
    return study_dir / row["arm"] / f"run-{int(row['run']):03d}"


def save(fig, figures: Path, name: str, made: list):
    for ext in ("png", "svg"):
        fig.savefig(figures / f"{name}.{ext}", dpi=120, bbox_inches="tight")
    plt.close(fig)
    made.append(name)


def distribution_figure(ax, data: dict, labels: dict, ylabel: str, reference=None, reference_label=None,
                        paper=None):
    names = list(data)
    present = [n for n in names if data[n]]
    if not present:
        ax.text(0.5, 0.5, "no run has a value", ha="center", va="center", transform=ax.transAxes)
        ax.set_ylabel(ylabel)
        return
    ax.boxplot([data[n] for n in present], labels=[labels[n] for n in present], showfliers=False)
    rng = np.random.default_rng(0)  # jitter only
    for i, n in enumerate(present, start=1):
        ax.scatter(i + rng.uniform(-0.12, 0.12, len(data[n])), data[n], s=10, alpha=0.6, color="tab:blue")
        if paper and paper.get(n) is not None:
            ax.scatter([i + 0.3], [paper[n]], marker="D", color="tab:red", zorder=3,
                       label="paper" if i == 1 or not any(paper.get(m) is not None for m in present[: i - 1])
                       else None)
    if reference is not None:
        ax.axhline(reference, color="tab:green", linestyle="--", label=f"{reference_label or 'reference'} ({reference:g})")
    ax.set_ylabel(ylabel)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="best", fontsize=8)


def learning_curves(study_dir, spec, rows, labels, figures, made):
    columns = ["best_fitness", "mean_fitness", "champion_test_solved"]
    curves = {}
    for arm in labels:
        per_run = []
        for r in rows:
            if r["arm"] != arm:
                continue
            g = run_dir(study_dir, r) / "generations.csv"
            if g.exists():
                per_run.append(read_csv(g))
        curves[arm] = per_run
    has_test = any(runs and "champion_test_solved" in runs[0][0] for runs in curves.values() if runs and runs[0])
    panels = columns if has_test else columns[:2]
    fig, axes = plt.subplots(1, len(panels), figsize=(5 * len(panels), 4))
    for ax, col in zip(axes, panels):
        for arm, runs in curves.items():
            if not runs:
                continue
            length = min(len(r) for r in runs)
            gens, series = [], []
            for k in range(length):
                vals = [run[k].get(col) for run in runs]
                vals = [v for v in vals if isinstance(v, float)]
                if not vals:
                    continue
                if col == "champion_test_solved":
                    counted = [r["test_counted"] for r in rows if r["arm"] == arm and r.get("test_counted")]
                    vals = [100.0 * v / counted[0] for v in vals] if counted else vals
                gens.append(runs[0][k]["generation"])
                series.append(np.percentile(vals, [25, 50, 75]))
            if not series:
                continue
            s = np.array(series)
            ax.plot(gens, s[:, 1], label=labels[arm])
            ax.fill_between(gens, s[:, 0], s[:, 2], alpha=0.25)
        ax.set_xlabel("generation")
        ax.set_ylabel({"best_fitness": "best fitness (training points)", "mean_fitness": "mean fitness",
                       "champion_test_solved": "champion: % of counted test starts solved"}[col])
        ax.legend(fontsize=8)
    fig.suptitle("Median and interquartile range over runs")
    save(fig, figures, "learning_curves", made)


# Columns of champion_test.csv that are not a start's coordinates.
OUTCOME_COLUMNS = {"counts", "solved", "steps", "fitness", "trivial", "docked", "goal"}

SPREAD = [("points_distinct", "distinct training points"),
          ("points_test_coverage", "share of counted test starts covered"),
          ("points_theta1_sd", "circular s.d. of θ1 (rad)")]


def training_spread(study_dir, rows, labels, figures, made) -> dict:
    """The training points' spread columns of generations.csv (median and IQR over runs by generation), and their
    values at each run's last generation per arm."""
    final = {}
    curves = {}
    for arm in labels:
        per_run = []
        for r in rows:
            g = run_dir(study_dir, r) / "generations.csv"
            if r["arm"] == arm and g.exists():
                per_run.append(read_csv(g))
        per_run = [run for run in per_run if run and "points_distinct" in run[0]]
        if per_run:
            curves[arm] = per_run
            final[arm] = {col: st.describe([run[-1][col] for run in per_run if isinstance(run[-1].get(col), float)])
                          for col, _ in SPREAD if col in per_run[0][0]}
    if not curves:
        return {}
    cols = [(c, n) for c, n in SPREAD if any(c in runs[0][0] for runs in curves.values())]
    fig, axes = plt.subplots(1, len(cols), figsize=(5 * len(cols), 4), squeeze=False)
    for ax, (col, name) in zip(axes[0], cols):
        for arm, runs in curves.items():
            length = min(len(r) for r in runs)
            if col not in runs[0][0] or length == 0:
                continue
            s = np.array([np.percentile([run[k][col] for run in runs], [25, 50, 75]) for k in range(length)])
            gens = [runs[0][k]["generation"] for k in range(length)]
            ax.plot(gens, s[:, 1], label=labels[arm])
            ax.fill_between(gens, s[:, 0], s[:, 2], alpha=0.2)
        ax.set_xlabel("generation")
        ax.set_ylabel(name)
        ax.legend(fontsize=7)
    fig.suptitle("Training points: median and interquartile range over runs")
    save(fig, figures, "training_spread", made)
    return final


def training_points_map(study_dir, rows, labels, figures, made):
    """The paper's 'trained from uniform starts' made visible: for each arm, the share of training points in each
    bin of the first start value (θ1 for the Acrobot) by generation, pooled over the runs (training_points.csv,
    written with experiment.points_every)."""
    data = {}
    for arm in labels:
        frames = []
        for r in rows:
            f = run_dir(study_dir, r) / "training_points.csv"
            if r["arm"] == arm and f.exists():
                frames.append(read_csv(f))
        frames = [fr for fr in frames if fr and "v0" in fr[0]]
        if frames:
            data[arm] = frames
    if not data:
        return
    lo = min(min(p["v0"] for p in fr) for frames in data.values() for fr in frames)
    hi = max(max(p["v0"] for p in fr) for frames in data.values() for fr in frames)
    if hi <= lo:
        hi = lo + 1.0
    bins = np.linspace(lo, hi, 49)
    n = len(data)
    cols = min(n, 4)
    rows_n = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows_n, cols, figsize=(4.2 * cols, 3.2 * rows_n), squeeze=False)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    image = None
    for ax, (arm, frames) in zip(axes.flat, data.items()):
        gens = sorted({p["generation"] for fr in frames for p in fr})
        grid = np.zeros((len(bins) - 1, len(gens)))
        index = {g: i for i, g in enumerate(gens)}
        for fr in frames:
            for p in fr:
                k = min(np.searchsorted(bins, p["v0"], side="right") - 1, len(bins) - 2)
                grid[k, index[p["generation"]]] += 1
        grid /= np.maximum(grid.sum(axis=0, keepdims=True), 1)
        image = ax.imshow(grid, aspect="auto", origin="lower", cmap="magma", vmin=0, vmax=0.1,
                          extent=[gens[0], gens[-1], lo, hi])
        ax.set_title(f"{labels[arm]} ({len(frames)} runs)", fontsize=9)
        ax.set_xlabel("generation")
        ax.set_ylabel("training point v0 (θ1)")
    if image is not None:
        fig.colorbar(image, ax=axes, shrink=0.8, label="share of the training points")
    save(fig, figures, "training_points", made)


def per_start_tables(study_dir, rows, arms) -> dict:
    """Per test start and arm: the share of runs whose champion solves it and the mean share of the final
    populations solving it, with the starts' first coordinate and whether each counts (is non-trivial). Arms may
    have different test sets (xs and counted are per arm)."""
    out = {"x_name": "test start", "y_name": None, "xs": {}, "ys": {}, "counted": {}, "champion": {},
           "population": {}}
    for arm in arms:
        solved, shares = [], []
        for r in rows:
            if r["arm"] != arm:
                continue
            d = run_dir(study_dir, r)
            if (d / "champion_test.csv").exists():
                table = read_csv(d / "champion_test.csv")
                # The runner's table: the start's values (named by the task), counts, solved, steps, fitness.
                # Folders written before it hold the task's own (the Acrobot's `trivial`, the truck's `docked`).
                coords = [c for c in table[0] if c not in OUTCOME_COLUMNS]
                out["x_name"] = coords[0]
                out["xs"][arm] = [t[out["x_name"]] for t in table]
                if len(coords) > 1:  # the second coordinate, for a map of starts that share their first one
                    out["y_name"] = coords[1]
                    out["ys"][arm] = [t[out["y_name"]] for t in table]
                out["counted"][arm] = [t["counts"] == 1.0 if "counts" in t else t.get("trivial") != 1.0
                                       for t in table]
                if "solved" in table[0]:  # a task's own table may name its success otherwise (docked, goal)
                    solved.append([t["solved"] for t in table])
            if (d / "population_test.csv").exists() and r.get("test_population_size"):
                table = read_csv(d / "population_test.csv")  # the framework's table: point, counts, solved_by
                shares.append([t["solved_by"] / r["test_population_size"] for t in table])
                out["counted"][arm] = [t["counts"] == 1.0 for t in table]
                out["xs"].setdefault(arm, [t["point"] for t in table])
        if solved:
            out["champion"][arm] = np.mean(np.array(solved), axis=0)
        if shares:
            out["population"][arm] = np.mean(np.array(shares), axis=0)
    return out


def per_start_values(tables: dict, arm: str, rate) -> list[float]:
    """An arm's per-start shares, in %, over its counted test starts."""
    return [100 * float(v) for v, c in zip(rate, tables["counted"][arm]) if c]


def per_start_statistics(tables: dict, labels: dict) -> dict:
    """The paper's Fig. 6 statistic: the sample is the counted test starts, the value of each the percentage of
    individuals (final hosts / genomes over every run of the arm) solving it; the same tests as per run. Only
    where every arm has the same test starts."""
    out = {}
    xs = list(tables["xs"].values())
    if not xs or any(x != xs[0] for x in xs):
        return out
    for reading, per_arm in (("population", tables["population"]), ("champion", tables["champion"])):
        if len(per_arm) < 2:
            continue
        groups = {arm: per_start_values(tables, arm, rate) for arm, rate in per_arm.items()}
        entry = {"starts": len(next(iter(groups.values()))),
                 "per_arm": {arm: st.describe(v) | {"mean_ci95": st.mean_ci(v)} for arm, v in groups.items()},
                 "omnibus": st.omnibus(groups), "pairwise": st.pairwise(groups)}
        entry["sentences"] = [st.sentence(f"{reading} share per test start", c, labels, False)
                              for c in entry["pairwise"]]
        out[reading] = entry
    return out


def location_means(xs, ys, rate, counted) -> list[tuple]:
    """(x, y, mean share) for each location of the counted test starts: a start set of more than two dimensions
    (the truck's headings at each (x, y)) is averaged over the starts that share their first two coordinates."""
    sums = {}
    for x, y, v, c in zip(xs, ys, rate, counted):
        if c:
            total, n = sums.get((x, y), (0.0, 0))
            sums[(x, y)] = (total + float(v), n + 1)
    return [(x, y, total / n) for (x, y), (total, n) in sums.items()]


def test_start_maps(panels, tables, labels, figures, made):
    """Fig. 5 for starts of two or more coordinates: per arm, a map of the first two coloured by the share."""
    arms = list(dict.fromkeys(a for _, _, per_arm in panels for a in per_arm))
    fig, axes = plt.subplots(len(panels), len(arms), figsize=(4.2 * len(arms), 3.8 * len(panels)), squeeze=False)
    for row, (title, ylabel, per_arm) in enumerate(panels):
        for col, arm in enumerate(arms):
            ax = axes[row][col]
            if arm not in per_arm:
                ax.axis("off")
                continue
            cells = location_means(tables["xs"][arm], tables["ys"][arm], per_arm[arm], tables["counted"][arm])
            points = ax.scatter([c[0] for c in cells], [c[1] for c in cells], c=[c[2] for c in cells], s=60,
                                marker="s", cmap="viridis", vmin=0.0, vmax=1.0)
            ax.set_title(labels[arm], fontsize=10)
            ax.set_xlabel(tables["x_name"])
            if col == 0:
                ax.set_ylabel(tables["y_name"])
        fig.colorbar(points, ax=list(axes[row]), label="champions: share of runs" if per_arm is tables["champion"]
                     else "final populations: mean share")
    fig.suptitle(f"test starts by ({tables['x_name']}, {tables['y_name']}): the share solving them, averaged over "
                 "the starts at each place", fontsize=10)
    save(fig, figures, "test_start_rate", made)


def test_start_rates(tables, labels, figures, made):
    """Fig. 5: per test start, the share of runs whose champion solves it (and the mean share of each population).
    Starts that share their first coordinate (a grid of positions) are drawn as maps instead of lines."""
    panels = [(title, ylabel, per_arm) for title, ylabel, per_arm in (
        ("runs whose champion solves the start", "share of runs", tables["champion"]),
        ("hosts / genomes of the final population solving the start", "mean share of the population",
         tables["population"])) if per_arm]
    if not panels:
        return
    mapped = {a for _, _, per_arm in panels for a in per_arm}
    if mapped <= set(tables["ys"]) and any(len(set(tables["xs"][a])) < len(tables["xs"][a]) for a in mapped):
        test_start_maps(panels, tables, labels, figures, made)
        return
    fig, axes = plt.subplots(1, len(panels), figsize=(6 * len(panels), 4), squeeze=False)
    for ax, (title, ylabel, per_arm) in zip(axes[0], panels):
        for arm, rate in per_arm.items():
            ax.plot(tables["xs"][arm], rate, label=labels[arm])
        ax.set_title(title)
        ax.set_xlabel(tables["x_name"])
        ax.set_ylabel(ylabel)
        ax.legend(fontsize=8)
    save(fig, figures, "test_start_rate", made)


def policy_tree(study_dir, best, name, figures, made, notes):
    dot_file = run_dir(study_dir, best) / "champion.dot"
    if not dot_file.exists():
        return
    dot = shutil.which("dot")
    if dot is None:
        notes.append(f"Graphviz (`dot`) is not installed: {name} was not drawn.")
        return
    for ext in ("png", "svg"):  # at most 12 × 12 inches at 96 dpi: a large NEAT genome stays a readable file
        subprocess.run([dot, f"-T{ext}", "-Gsize=12,12", "-Gdpi=96", str(dot_file), "-o",
                        str(figures / f"{name}.{ext}")], check=True)
    made.append(name)


def paper_comparisons(paper, result):
    """The paper's figures against ours: is each inside our 95 % interval of the mean? A key names a measure of the
    study (or success); `generalization`, when the study has no measure of that name, stands for the three test-set
    readings (the Acrobot paper's percentages). A figure with nothing to compare is a BadInput."""
    comparisons = []
    for arm, figs in paper.items():
        for key, value in figs.items():
            if key == "success":
                s = result["arms"].get(arm, {}).get("success")
                if s:
                    comparisons.append({"arm": arm, "measure": "success", "paper": value, "ours": s["rate"],
                                        "low": s["low"], "high": s["high"],
                                        "inside": s["low"] <= value <= s["high"]})
                continue
            if key in result["measures"]:
                targets = [key]
            elif key == "generalization":
                targets = [g for g, _ in GENERALIZATION if g in result["measures"]]
            else:
                targets = []
            if not targets:
                raise BadInput(f"analysis.paper.{arm}.{key}: the study has no measure {key!r} to compare")
            for t in targets:
                d = result["measures"][t]["per_arm"].get(arm)
                low, high = d["mean_ci95"]
                comparisons.append({"arm": arm, "measure": t, "paper": value, "ours": d["mean"], "low": low,
                                    "high": high, "inside": low is not None and low <= value <= high})
    return comparisons


def analyze(study_dir: Path) -> dict:
    spec, rows = load(study_dir)
    analysis = spec.get("analysis", {})
    labels = {a["name"]: a["label"] for a in spec["arms"]}
    arms = list(labels)
    measures = analysis.get("measures") or [m for m in DEFAULT_MEASURES if any(m in r for r in rows)] or [
        "champion_fitness"]
    lower = set(analysis.get("lower_is_better", []))
    success_key = analysis.get("success", "solved")
    paper = analysis.get("paper", {})
    figures = study_dir / "figures"
    figures.mkdir(exist_ok=True)

    result = {"study": spec["name"], "runs_per_arm": spec["runs"], "arms": {}, "measures": {}}
    for arm in arms:
        mine = [r for r in rows if r["arm"] == arm]
        successes = sum(1 for r in mine if r.get(success_key) == 1.0)
        result["arms"][arm] = {"label": labels[arm], "runs": len(mine),
                               "success": st.success_rate(successes, len(mine)) if any(
                                   success_key in r for r in mine) else None}
    for m in measures:
        if not any(m in r for r in rows):
            raise BadInput(f"analysis.measures: '{m}' is not a field of runs.csv")
        pct = as_percent(rows, m)
        groups = {arm: values(rows, arm, m, pct) for arm in arms}
        entry = {"percent_of_counted_test_starts": pct, "lower_is_better": m in lower,
                 "per_arm": {arm: st.describe(v) | {"mean_ci95": st.mean_ci(v)} for arm, v in groups.items()},
                 "omnibus": st.omnibus(groups), "pairwise": st.pairwise(groups)}
        entry["sentences"] = [st.sentence(m, c, labels, m in lower) for c in entry["pairwise"]]
        result["measures"][m] = entry

    # Arms run on the same seeds where one builds on the other (SBB 1 on SBB 0): seed by seed, B - A.
    result["paired"] = []
    for a, b in analysis.get("paired", []):
        for m in measures:
            result["paired"].append({"a": a, "b": b, "measure": m} | st.paired(by_seed(rows, a, m),
                                                                              by_seed(rows, b, m)))

    result["paper"] = paper_comparisons(paper, result)

    made, notes = [], []
    pct_label = "% of counted test starts solved"
    first = measures[0]
    for m in measures:
        if m in dict(GENERALIZATION):
            continue
        fig, ax = plt.subplots(figsize=(6, 4))
        pct = result["measures"][m]["percent_of_counted_test_starts"]
        distribution_figure(ax, {a: values(rows, a, m, pct) for a in arms}, labels, m,
                            analysis.get("reference") if m == first else None, analysis.get("reference_label"),
                            {a: paper.get(a, {}).get(m) for a in arms})
        unsolved = {a: sum(1 for r in rows if r["arm"] == a and not isinstance(r.get(m), float)) for a in arms}
        if any(unsolved.values()):
            ax.set_title("runs without a value: " + ", ".join(f"{labels[a]} {n}" for a, n in unsolved.items()),
                         fontsize=9)
        save(fig, figures, m, made)
    tables = per_start_tables(study_dir, rows, arms)
    result["per_test_start"] = per_start_statistics(tables, labels)
    gen = [(g, name) for g, name in GENERALIZATION if g in result["measures"]]
    if gen:
        per_start = result["per_test_start"].get("population")
        panels = len(gen) + (1 if per_start else 0)
        fig, axes = plt.subplots(1, panels, figsize=(5 * panels, 4), squeeze=False)
        for ax, (g, name) in zip(axes[0], gen):
            distribution_figure(ax, {a: values(rows, a, g, as_percent(rows, g)) for a in arms}, labels, pct_label,
                                paper={a: paper.get(a, {}).get("generalization") for a in arms})
            ax.set_title(f"per run: {name}")
        if per_start:  # the paper's Fig. 6: one value per counted test start
            distribution_figure(axes[0][-1], {a: per_start_values(tables, a, rate)
                                              for a, rate in tables["population"].items()}, labels,
                                "% of final hosts / genomes solving the start",
                                paper={a: paper.get(a, {}).get("generalization") for a in arms})
            axes[0][-1].set_title("per test start: population share (Fig. 6)")
        save(fig, figures, "generalization", made)
    learning_curves(study_dir, spec, rows, labels, figures, made)
    result["training_spread"] = training_spread(study_dir, rows, labels, figures, made)
    training_points_map(study_dir, rows, labels, figures, made)
    test_start_rates(tables, labels, figures, made)
    # The best run of each arm: the best value of the first measure (ties, and runs without one: the higher champion
    # fitness); its champion drawn (the paper's Fig. 3 for SBB's policy trees).
    sign = 1 if first in lower else -1

    def rank(r):
        v = r.get(first)
        return (0, sign * v, -(r.get("champion_fitness") or 0)) if isinstance(v, float) else (
            1, 0, -(r.get("champion_fitness") or 0))

    result["best_runs"] = {}
    for arm in arms:
        mine = [r for r in rows if r["arm"] == arm]
        if not mine:
            continue
        best = min(mine, key=rank)
        result["best_runs"][arm] = {"run": int(best["run"]), "seed": int(best["seed"]), first: best.get(first)}
        policy_tree(study_dir, best, f"best_policy_{arm}", figures, made, notes)
    result["figures"] = made
    result["notes"] = notes
    write_report(study_dir, spec, result, labels, measures)
    (study_dir / "statistics.json").write_text(json.dumps(result, indent=1) + "\n")
    return result


def tests_section(e: dict, labels: dict, sample: str) -> list[str]:
    """One measure's table per arm (n is the sample: runs or test starts), its omnibus test and its sentences."""
    L = [f"| arm | {sample} | mean (95 % CI) | sd | median | IQR | min – max | Shapiro–Wilk p |",
         "|---|---:|---|---:|---:|---:|---|---:|"]
    for arm, d in e["per_arm"].items():
        lo, hi = d["mean_ci95"]
        ci = f" ({fmt(lo)} – {fmt(hi)})" if lo is not None else ""
        L.append(f"| {labels[arm]} | {d['n']} | {fmt(d['mean'])}{ci} | {fmt(d['sd'])} | {fmt(d['median'])} | "
                 f"{fmt(d['iqr'])} | {fmt(d['min'])} – {fmt(d['max'])} | {fmt(d['shapiro_p'])} |")
    o = e["omnibus"]
    L += ["", f"Omnibus: {o['test']}, statistic {fmt(o['statistic'])}, p = {fmt(o['p'])}"
              f" ({'significant' if o['significant'] else 'not significant'} at 0.05)." if o["test"] else
          f"Omnibus: no test ({o['reason']}).", ""]
    return L + [f"- {s}" for s in e["sentences"]]


def write_report(study_dir, spec, result, labels, measures):
    L = [f"# Study {spec['name']}", "",
         f"Made by `neuroevo study {spec['file']}`, redrawn by `neuroevo study --analyze {study_dir}`; "
         f"{spec['runs']} runs per arm planned, seeds {spec['first_seed']} … {spec['first_seed'] + spec['runs'] - 1}.",
         "Statistics: Shapiro–Wilk per arm; ANOVA when every arm is normal and Levene accepts equal variances, else "
         "Kruskal–Wallis; pairwise t-tests (both arms normal) or Mann–Whitney U, Bonferroni-corrected; "
         "Vargha–Delaney A12 (scipy.stats).", "", "## Arms", "",
         "| arm | config | runs | success (95 % Wilson interval) |", "|---|---|---:|---|"]
    for a in spec["arms"]:
        r = result["arms"][a["name"]]
        s = r["success"]
        succ = f"{s['successes']}/{s['n']} = {100 * s['rate']:.1f} % ({100 * s['low']:.1f} – {100 * s['high']:.1f})" \
            if s and s["n"] else "–"
        extra = (" " + " ".join(f"`--set {x}`" for x in a["set"])) if a["set"] else ""
        L.append(f"| {a['label']} | `{a['config']}`{extra} | {r['runs']} | {succ} |")
    for m in measures:
        e = result["measures"][m]
        unit = " (% of counted test starts)" if e["percent_of_counted_test_starts"] else ""
        L += ["", f"## {m}{unit}", ""] + tests_section(e, labels, "n")
    gen = [(g, n) for g, n in GENERALIZATION if g in result["measures"]]
    if gen:
        L += ["", "## Generalization, three readings", "",
              "Per run: the champion's share of the counted test starts solved; the mean share over every host / "
              "genome of the final population; the share solved by at least one of them (the union).", "",
              "| arm | " + " | ".join(n for _, n in gen) + " |", "|---|" + "---:|" * len(gen)]
        for arm in labels:
            L.append(f"| {labels[arm]} | " + " | ".join(
                f"{fmt(result['measures'][g]['per_arm'][arm]['mean'])} %" for g, _ in gen) + " |")
    for reading, e in result.get("per_test_start", {}).items():
        what = "the mean share of the final populations" if reading == "population" else "the share of runs' champions"
        paper = (" This is the paper's Fig. 6 statistic ('average solution rates per point'): its mean over the starts "
                 "equals the per-run population mean reading, but the tests see the starts, not the runs."
                 if reading == "population" else "")
        L += ["", f"## Per test start: {what} solving it (%)", "",
              f"The sample is the {e['starts']} counted test starts, not the runs.{paper}", ""] + tests_section(
            e, labels, "starts")
    if result.get("paired"):
        L += ["", "## Paired by seed", "",
              "Arm B against arm A on the seeds both ran: the Wilcoxon signed-rank test on the differences B − A "
              "(seeds with no difference left out), in runs.csv's unit (test starts, for the test counts).", "",
              "| A | B | measure | seeds | B higher / lower / equal | mean difference | Wilcoxon p |",
              "|---|---|---|---:|---|---:|---:|"]
        for c in (c for c in result["paired"] if c["n"]):
            verdict = " (significant at 0.05)" if c["significant"] else ""
            L.append(f"| {labels[c['a']]} | {labels[c['b']]} | {c['measure']} | {c['n']} | {c['higher']} / "
                     f"{c['lower']} / {c['equal']} | {fmt(c['mean_difference'])} | {fmt(c['p'])}{verdict} |")
    if result["paper"]:
        L += ["", "## Against the paper", "",
              "| arm | measure | paper | ours: mean (95 % CI) | paper's value inside? |", "|---|---|---:|---|---|"]
        for c in result["paper"]:
            L.append(f"| {labels.get(c['arm'], c['arm'])} | {c['measure']} | {fmt(c['paper'])} | {fmt(c['ours'])} "
                     f"({fmt(c['low'])} – {fmt(c['high'])}) | {'yes' if c['inside'] else 'no'} |")
        gen_rows = [c for c in result["paper"] if c["measure"] in dict(GENERALIZATION)]
        for arm in dict.fromkeys(c["arm"] for c in gen_rows):
            mine = [c for c in gen_rows if c["arm"] == arm]
            close = min(mine, key=lambda c: abs(c["ours"] - c["paper"]) if c["ours"] is not None else 1e9)
            inside = [dict(GENERALIZATION)[c["measure"]] for c in mine if c["inside"]]
            L.append("")
            L.append(f"{labels.get(arm, arm)}: the paper's generalization figure ({fmt(close['paper'])} %) is closest "
                     f"to the {dict(GENERALIZATION)[close['measure']]} reading ({fmt(close['ours'])} %); inside the "
                     f"95 % interval of: {', '.join(inside) if inside else 'none'}.")
    if result.get("training_spread"):
        spread = result["training_spread"]
        cols = [(c, n) for c, n in SPREAD if any(c in v for v in spread.values())]
        L += ["", "## The training points at the end", "",
              "Each run's last row of generations.csv: median (interquartile range) over the runs.", "",
              "| arm | " + " | ".join(n for _, n in cols) + " |", "|---|" + "---:|" * len(cols)]
        for arm, v in spread.items():
            cells = [f"{fmt(v[c]['median'])} ({fmt(v[c]['q1'])} – {fmt(v[c]['q3'])})" if c in v and v[c]["n"] else "–"
                     for c, _ in cols]
            L.append(f"| {labels[arm]} | " + " | ".join(cells) + " |")
    if result.get("best_runs"):
        first = measures[0]
        L += ["", "Best run of each arm (by " + first + "; its champion is drawn below): " + "; ".join(
            f"{labels[a]} run {b['run']} (seed {b['seed']}, {first} {fmt(b[first])})"
            for a, b in result["best_runs"].items()) + "."]
    L += ["", "## Figures", ""] + [f"![{f}](figures/{f}.png)" for f in result["figures"]]
    L += [f"", *result["notes"]] if result["notes"] else []
    (study_dir / "report.md").write_text("\n".join(L) + "\n")


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        result = analyze(Path(argv[1]))
    except BadInput as e:
        print(f"neuroevo study: error: {e}", file=sys.stderr)
        return 2
    n = sum(a["runs"] for a in result["arms"].values())
    print(f"analysis: {n} runs, {len(result['figures'])} figures, report {Path(argv[1]) / 'report.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
