"""A run's pictures: fitness.png (generations.csv), test_set.png (champion_test.csv, every task with a test set),
and the pictures its task declares (Task::pictures, listed by the runner in pictures.json: each a Python file with
draw(run_dir, out, task)), so that a plug-in ships its own picture.

Usage: python3 -m neuroevo.analysis.run RUN_DIR   (scripts/plot_run.py RUN_DIR)
"""

from __future__ import annotations

import importlib.util
import json
import sys
from pathlib import Path

from .tables import OUTCOME_COLUMNS, read_csv


def task_of(run: Path) -> dict:
    """The task section of the run's config.yaml."""
    import yaml  # Debian's python3-yaml

    config = yaml.safe_load((run / "config.yaml").read_text()) if (run / "config.yaml").exists() else {}
    return (config or {}).get("task", {}) or {}


def fitness(run: Path, out: Path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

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


def test_set(run: Path, out: Path):
    """The champion on each test start (the runner's champion_test.csv): decisions to success against the start's
    first coordinate; starts that do not count in the generalization score (the Acrobot's trivial ones) in grey."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = read_csv(run / "champion_test.csv")
    if not rows:
        return
    x = next(c for c in rows[0] if c not in OUTCOME_COLUMNS)
    counts = [r["counts"] == 1.0 if "counts" in r else r.get("trivial") != 1.0 for r in rows]
    solved = [r.get("solved", r.get("docked", r.get("goal"))) == 1.0 for r in rows]
    fig, ax = plt.subplots(figsize=(7, 3))
    ax.scatter([r[x] for r in rows], [r["steps"] if s else 0 for r, s in zip(rows, solved)], s=10,
               c=["tab:green" if s and c else "tab:red" if c else "grey" for s, c in zip(solved, counts)])
    ax.set_xlabel("test start: " + ("θ1 (rad)" if x == "theta1" else x))
    ax.set_ylabel("decisions to success (0 = not solved)")
    ax.set_title(f"champion: {sum(1 for s, c in zip(solved, counts) if s and c)} of {sum(counts)} counted test "
                 "starts solved (grey: not counted)", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def declared(run: Path) -> list[dict]:
    """The pictures the task declares: pictures.json's entries (file, script)."""
    f = run / "pictures.json"
    return json.loads(f.read_text()) if f.exists() else []


def draw_declared(run: Path, picture: dict, task: dict) -> Path:
    script = Path(picture["script"])
    if not script.exists():
        raise FileNotFoundError(f"{run / 'pictures.json'}: the picture script {script} is missing")
    spec = importlib.util.spec_from_file_location(f"neuroevo_picture_{script.stem}", script)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    out = run / picture["file"]
    module.draw(run, out, task)
    return out


def draw(run: Path) -> list[Path]:
    """Every picture of a run folder; the files written."""
    made = []
    for name, needs, fn in (("fitness.png", "generations.csv", fitness), ("test_set.png", "champion_test.csv", test_set)):
        if (run / needs).exists():
            fn(run, run / name)
            made.append(run / name)
    task = task_of(run)
    for picture in declared(run):
        made.append(draw_declared(run, picture, task))
    return made


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        made = draw(Path(argv[1]))
    except FileNotFoundError as e:
        print(f"plot_run: error: {e}", file=sys.stderr)
        return 2
    print("pictures: " + ", ".join(str(m) for m in made))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
