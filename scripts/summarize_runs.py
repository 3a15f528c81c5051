#!/usr/bin/python3
"""Markdown table of finished runs (one row per run folder) with the figures the paper reports.
Usage: scripts/summarize_runs.py RUN_DIR..."""
import json
import statistics
import sys
from pathlib import Path


def main():
    runs = []
    for d in sys.argv[1:]:
        f = Path(d) / "summary.json"
        if f.exists():
            runs.append(json.loads(f.read_text()))
    if not runs:
        sys.exit("no finished runs")
    print("| seed | swing_up_steps | test solved (non-trivial of 181) | evaluations | episodes | wall s | episodes/s |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    for s in sorted(runs, key=lambda r: r["seed"]):
        steps = s.get("swing_up_steps")
        print(f"| {s['seed']} | {steps if steps is not None else '—'} | {s.get('test_champion_solved', s.get('test_solved_non_trivial', '—'))} | "
              f"{s['evaluations']:,} | {s['episodes']:,} | {s['wall_seconds']:.1f} | "
              f"{s['episodes'] / s['wall_seconds']:,.0f} |")
    solved = [s["swing_up_steps"] for s in runs if s.get("swing_up_steps") is not None]
    print()
    print(f"runs: {len(runs)}; reaching the capture region from the hanging start: {len(solved)}")
    if solved:
        print(f"steps: best {min(solved)}, mean {statistics.mean(solved):.1f}, median {statistics.median(solved)}")
    nt = [s.get("test_champion_solved", s.get("test_solved_non_trivial")) for s in runs
          if "test_champion_solved" in s or "test_solved_non_trivial" in s]
    if nt:
        print(f"non-trivial test starts solved: mean {statistics.mean(nt):.1f} of 181 "
              f"({100 * statistics.mean(nt) / 181:.2f} %)")
    print(f"wall time: mean {statistics.mean(s['wall_seconds'] for s in runs):.1f} s")


if __name__ == "__main__":
    main()
