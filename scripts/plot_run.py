#!/usr/bin/python3
"""Pictures of one run folder: fitness.png (per-generation log), trajectory.png (the champion's swing-up) and
test_set.png (which test starts the champion solves). Usage: scripts/plot_run.py RUN_DIR"""
import csv
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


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
    rows = read_csv(run / "champion_test.csv")
    fig, ax = plt.subplots(figsize=(7, 3))
    ax.scatter([r["theta1"] for r in rows], [r["steps"] if r["solved"] else 0 for r in rows],
               c=["tab:green" if r["solved"] else "tab:red" for r in rows], s=10)
    ax.set_xlabel("start θ1 (rad)")
    ax.set_ylabel("steps to capture (0 = not solved)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    run = Path(sys.argv[1])
    made = []
    for name, fn, needs in [("fitness.png", plot_fitness, "generations.csv"),
                            ("trajectory.png", plot_trajectory, "champion_trajectory.csv"),
                            ("test_set.png", plot_test_set, "champion_test.csv")]:
        if (run / needs).exists():
            fn(run, run / name)
            made.append(str(run / name))
    print("pictures: " + ", ".join(made))


if __name__ == "__main__":
    main()
