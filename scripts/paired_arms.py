#!/usr/bin/env python3
"""Compares two arms of a study seed by seed: the Wilcoxon signed-rank test on the per-seed differences (B - A) of
each measure, from the study's runs.csv alone (scripts/study_stats.py, scipy.stats).

Use it where the arms share their seeds and one builds on the other, as SBB 1 builds on SBB 0: level 0 of a two-level
run with seed s is the one-level run with seed s, so the difference isolates what the second level did. The study's
own report compares the arms unpaired, as the paper does.

Usage: scripts/paired_arms.py STUDY_DIR ARM_A ARM_B [MEASURE ...]
  (default measures: test_champion_solved, test_population_mean_solved, test_population_union_solved)
"""
import csv
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import study_stats  # noqa: E402

DEFAULT_MEASURES = ["test_champion_solved", "test_population_mean_solved", "test_population_union_solved"]


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    folder, arm_a, arm_b = Path(argv[0]), argv[1], argv[2]
    measures = argv[3:] or DEFAULT_MEASURES
    path = folder / "runs.csv"
    try:
        rows = list(csv.DictReader(open(path, newline="")))
    except OSError as e:
        print(f"cannot read {path}: {e.strerror}", file=sys.stderr)
        return 2
    arms = {r["arm"] for r in rows}
    for arm in (arm_a, arm_b):
        if arm not in arms:
            print(f"{path}: no arm '{arm}' (arms: {', '.join(sorted(arms))})", file=sys.stderr)
            return 2
    for m in measures:
        if rows and m not in rows[0]:
            print(f"{path}: no column '{m}'", file=sys.stderr)
            return 2
    print(f"| measure | seeds | {arm_b} higher / lower / equal | mean difference ({arm_b} - {arm_a}) | Wilcoxon p |")
    print("|---|---:|---|---:|---:|")
    for m in measures:
        x = {r["seed"]: number(r[m]) for r in rows if r["arm"] == arm_a}
        y = {r["seed"]: number(r[m]) for r in rows if r["arm"] == arm_b}
        r = study_stats.paired(x, y)
        p = "–" if r["p"] is None else f"{r['p']:.3g}"
        diff = "–" if r["mean_difference"] is None else f"{r['mean_difference']:+.3g}"
        print(f"| {m} | {r['n']} | {r['higher']} / {r['lower']} / {r['equal']} | {diff} | {p} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
