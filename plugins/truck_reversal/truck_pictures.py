"""The truck's picture (Task::pictures): truck_path.png, the trailer's path from the test start farthest from the
dock, with the cab and trailer drawn every few decisions, and the dock. Called by neuroevo.analysis.run with
draw(run_dir, out, task); it lives beside the plug-in's file (the build copies it there)."""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from neuroevo.analysis.tables import read_numbers as read_csv  # noqa: E402  (run.draw puts the package on the path)


def draw(run, out, task):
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
