#!/usr/bin/python3
"""Pictures of one run folder: fitness.png (per-generation log) and, by task, the champion's episode:
every task with a test set: test_set.png (which test starts the champion solves);
Acrobot: trajectory.png (the swing-up);
truck_reversal: truck_path.png (the trailer's path, cab and trailer drawn every few decisions, the dock);
pinball: pinball_path.png (the table's obstacles, the target and the ball's path).
Usage: scripts/plot_run.py RUN_DIR"""
import csv
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        return [{k: float(v) if v != "" else math.nan for k, v in row.items()} for row in csv.DictReader(f)]


def task_of(run):
    """The task section of the run's config.yaml."""
    import yaml  # Debian's python3-yaml

    config = yaml.safe_load((run / "config.yaml").read_text()) if (run / "config.yaml").exists() else {}
    return (config or {}).get("task", {}) or {}


def plot_truck(run, out, task):
    """The trailer's rear path, with the cab and trailer drawn as segments every few decisions, and the dock."""
    rows = read_csv(run / "champion_trajectory.csv")
    ds, dc = float(task.get("trailer_length", 14.0)), float(task.get("cab_length", 6.0))
    fig, ax = plt.subplots(figsize=(7, 6))
    ax.plot([r["x"] for r in rows], [r["y"] for r in rows], color="tab:blue", lw=1, label="trailer rear")
    every = max(1, len(rows) // 25)
    for r in rows[::every] + rows[-1:]:
        hx, hy = r["x"] + ds * math.cos(r["theta_trailer"]), r["y"] + ds * math.sin(r["theta_trailer"])
        cx, cy = hx + dc * math.cos(r["theta_cab"]), hy + dc * math.sin(r["theta_cab"])
        ax.plot([r["x"], hx], [r["y"], hy], color="tab:orange", lw=2, alpha=0.6)
        ax.plot([hx, cx], [hy, cy], color="tab:red", lw=2, alpha=0.6)
    ax.plot([0, 0], [-3, 3], color="black", lw=4, label="dock")
    ends = {0: "still going", 1: "docked", 2: "jackknifed", 3: "left the yard"}
    last = rows[-1] if rows else None
    ax.set_title(f"champion: {ends.get(int(last['end']), '?')} after {int(last['step'])} decisions" if last else "")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_aspect("equal")
    ax.legend(loc="best")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def pinball_table(task):
    """The polygons, target and radius of the run's table (built-in names are the plug-in's table files)."""
    name = str(task.get("table", "simple"))
    here = Path(__file__).resolve().parent.parent / "plugins" / "pinball" / "tables"
    path = {"simple": here / "pinball_simple_single.cfg", "hard": here / "pinball_hard_single.cfg"}.get(name, Path(name))
    polygons, target, ball = [], None, 0.02
    for line in path.read_text().splitlines():
        words = line.split()
        if not words:
            continue
        v = [float(w) for w in words[1:]] if words[0] in ("ball", "target", "start", "polygon") else []
        if words[0] == "polygon":
            polygons.append(list(zip(v[0::2], v[1::2])))
        elif words[0] == "target":
            target = v
        elif words[0] == "ball":
            ball = v[0]
    return polygons, target, ball


def plot_pinball(run, out, task):
    rows = read_csv(run / "champion_trajectory.csv")
    polygons, target, ball = pinball_table(task)
    fig, ax = plt.subplots(figsize=(6, 6))
    for poly in polygons:
        ax.add_patch(matplotlib.patches.Polygon(poly, closed=True, color="dimgrey"))
    if target:
        ax.add_patch(matplotlib.patches.Circle(target[:2], target[2], color="tab:green", alpha=0.6, label="target"))
    ax.plot([r["x"] for r in rows], [r["y"] for r in rows], color="tab:blue", lw=1, label="ball centre")
    if rows:
        ax.add_patch(matplotlib.patches.Circle((rows[0]["x"], rows[0]["y"]), ball, color="tab:blue"))
        goal = rows[-1]["goal"] == 1
        ax.set_title(f"champion: {'target after ' + str(int(rows[-1]['step'])) + ' decisions' if goal else 'no target'}")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.set_aspect("equal")
    ax.legend(loc="best")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def plot_fitness(run, out):
    rows = read_csv(run / "generations.csv")
    fig, ax = plt.subplots(figsize=(7, 4))
    g = [r["generation"] for r in rows]
    ax.plot(g, [r["champion_fitness"] for r in rows], label="champion")
    ax.plot(g, [r["mean_fitness"] for r in rows], label="population mean", alpha=0.7)
    ax.set_xlabel("generation")
    ax.set_ylabel("fitness")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def plot_trajectory(run, out):
    rows = read_csv(run / "champion_trajectory.csv")
    steps = [r["step"] for r in rows]
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    a1.plot(steps, [r["theta1"] for r in rows], label="θ1")
    a1.plot(steps, [(r["theta1"] + r["theta2"]) % (2 * math.pi) for r in rows], label="θ1+θ2 (wrapped)")
    a1.axhline(math.pi / 2, color="grey", lw=0.8, ls="--", label="upright")
    a1.set_ylabel("angle (rad)")
    a1.legend(loc="upper right")
    a2.plot(steps, [r["Fp"] for r in rows], label="F_p")
    a2.plot(steps, [r["G"] for r in rows], label="G so far")
    a2.step(steps, [r["action"] for r in rows], where="post", label="torque", alpha=0.5)
    a2.set_xlabel("decision")
    a2.legend(loc="upper left")
    done = rows and rows[-1]["in_capture_region"] == 1
    a1.set_title(f"champion from the hanging start: {'capture region at step ' + str(int(steps[-1])) if done else 'not captured'}")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def plot_test_set(run, out):
    """The champion on each test start (the runner's champion_test.csv): steps to success against the start's first
    coordinate; starts that do not count in the generalization score (the Acrobot's trivial ones) in grey."""
    rows = read_csv(run / "champion_test.csv")
    if not rows:
        return
    x = next(c for c in rows[0] if c not in ("counts", "solved", "steps", "fitness", "trivial"))
    counts = [r.get("counts", 1.0 - r.get("trivial", 0.0)) == 1.0 for r in rows]
    fig, ax = plt.subplots(figsize=(7, 3))
    ax.scatter([r[x] for r in rows], [r["steps"] if r["solved"] else 0 for r in rows], s=10,
               c=["tab:green" if r["solved"] and c else "tab:red" if c else "grey" for r, c in zip(rows, counts)])
    ax.set_xlabel("test start: " + ("θ1 (rad)" if x == "theta1" else x))
    ax.set_ylabel("decisions to success (0 = not solved)")
    ax.set_title(f"champion: {sum(1 for r, c in zip(rows, counts) if r['solved'] and c)} of {sum(counts)} counted "
                 "test starts solved (grey: not counted)", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    run = Path(sys.argv[1])
    task = task_of(run)
    name = str(task.get("name", "acrobot"))
    made = []
    jobs = [("fitness.png", plot_fitness, "generations.csv")]
    if name == "truck_reversal":
        jobs.append(("truck_path.png", lambda r, o: plot_truck(r, o, task), "champion_trajectory.csv"))
    elif name == "pinball":
        jobs.append(("pinball_path.png", lambda r, o: plot_pinball(r, o, task), "champion_trajectory.csv"))
    elif name.startswith("acrobot"):
        jobs.append(("trajectory.png", plot_trajectory, "champion_trajectory.csv"))
    jobs.append(("test_set.png", plot_test_set, "champion_test.csv"))  # every task with a test set
    for file, fn, needs in jobs:
        if (run / needs).exists():
            fn(run, run / file)
            made.append(str(run / file))
    print("pictures: " + ", ".join(made))


if __name__ == "__main__":
    main()
