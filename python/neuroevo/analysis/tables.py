"""Loading a study's and a run's tables: runs.csv, study.json and each run folder's CSV files (no drawing here)."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np

GENERALIZATION = [("test_champion_solved", "champion"),
                  ("test_population_mean_solved", "population mean"),
                  ("test_population_union_solved", "population union")]

# Without analysis.measures a study compares the test-set readings every task with a test set has; a task's own
# measure (the Acrobot's swing_up_steps, the double pole's generalization) is named in the study file.
DEFAULT_MEASURES = [m for m, _ in GENERALIZATION]

# Columns of champion_test.csv that are not a start's coordinates.
OUTCOME_COLUMNS = {"counts", "solved", "steps", "fitness", "trivial", "docked", "goal"}

SPREAD = [("points_distinct", "distinct training points"),
          ("points_test_coverage", "share of counted test starts covered"),
          ("points_theta1_sd", "circular s.d. of θ1 (rad)")]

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

def arm_tables(study_dir: Path, rows: list, labels: dict, file: str, column: str) -> dict:
    """Per arm, the table `file` of each of its run folders that has one with a `column`."""
    out = {}
    for arm in labels:
        per_run = [read_csv(run_dir(study_dir, r) / file) for r in rows
                   if r["arm"] == arm and (run_dir(study_dir, r) / file).exists()]
        per_run = [t for t in per_run if t and column in t[0]]
        if per_run:
            out[arm] = per_run
    return out


def read_numbers(path: Path) -> list[dict]:
    """A CSV file of numbers (an empty cell is NaN), as the picture scripts read a run's tables."""
    with open(path, newline="") as f:
        return [{k: float(v) if v != "" else math.nan for k, v in row.items()} for row in csv.DictReader(f)]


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

def location_means(xs, ys, rate, counted) -> list[tuple]:
    """(x, y, mean share) for each location of the counted test starts: a start set of more than two dimensions
    (the truck's headings at each (x, y)) is averaged over the starts that share their first two coordinates."""
    sums = {}
    for x, y, v, c in zip(xs, ys, rate, counted):
        if c:
            total, n = sums.get((x, y), (0.0, 0))
            sums[(x, y)] = (total + float(v), n + 1)
    return [(x, y, total / n) for (x, y), (total, n) in sums.items()]
