"""The figures of a study (matplotlib, Graphviz): each function draws from what neuroevo.analysis.study computed or
from the run folders' tables, and appends the names it saved to `made`."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .tables import (GENERALIZATION, SPREAD, arm_tables, as_percent, location_means,  # noqa: E402
                     per_start_values, read_csv, run_dir, values)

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
    if len(present) > 4 or sum(len(labels[n]) for n in present) > 40:  # long or many labels: slanted, not overlapping
        ax.tick_params(axis="x", labelrotation=40)
        for t in ax.get_xticklabels():
            t.set_horizontalalignment("right")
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
    if not any(curves.values()):  # no run folder with its generations.csv (a study analysed from runs.csv alone)
        return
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

def training_points_map(study_dir, rows, labels, figures, made):
    """The paper's 'trained from uniform starts' made visible: for each arm, the share of training points in each
    bin of the first start value (θ1 for the Acrobot) by generation, pooled over the runs (training_points.csv,
    written with experiment.points_every)."""
    data = arm_tables(study_dir, rows, labels, "training_points.csv", "v0")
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
    fig, axes = plt.subplots(rows_n, cols, figsize=(4.2 * cols, 3.2 * rows_n), squeeze=False,
                             layout="constrained")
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


def training_spread(curves: dict, labels: dict, figures: Path, made: list):
    """The training points' spread columns over generations (median and IQR over runs), from the curves
    neuroevo.analysis.study.training_curves loaded."""
    if not curves:
        return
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


def measure_figures(study_dir: Path, spec: dict, rows: list, labels: dict, result: dict, tables: dict,
                    measures: list) -> tuple[list, list]:
    """Every figure of a study from what `compute` returned; the names saved, and notes for the report."""
    analysis = spec.get("analysis", {})
    paper = analysis.get("paper", {})
    arms = list(labels)
    figures = study_dir / "figures"
    figures.mkdir(exist_ok=True)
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
    training_spread(result.get("_training_curves", {}), labels, figures, made)
    training_points_map(study_dir, rows, labels, figures, made)
    test_start_rates(tables, labels, figures, made)
    by_run = {(r["arm"], int(r["run"])): r for r in rows}
    for arm, best in result.get("best_runs", {}).items():
        policy_tree(study_dir, by_run[(arm, best["run"])], f"best_policy_{arm}", figures, made, notes)
    return made, notes
