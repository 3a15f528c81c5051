"""Pinball's picture (Task::pictures): pinball_path.png, the table's obstacles, the target and the ball's path from
the table's start. Called by neuroevo.analysis.run with draw(run_dir, out, task); it lives beside the plug-in's file
(the build copies it and the built-in tables there)."""
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

from neuroevo.analysis.tables import read_numbers as read_csv  # noqa: E402  (run.draw puts the package on the path)


def pinball_table(task):
    """The polygons, target and radius of the run's table (built-in names are the plug-in's table files)."""
    name = str(task.get("table", "simple"))
    here = Path(__file__).resolve().parent / "tables"  # the source tree's, or the build's copy
    if not here.is_dir():
        here = Path(__file__).resolve().parent / "pinball_tables"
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


def draw(run, out, task):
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
