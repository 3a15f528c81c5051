#!/usr/bin/python3
"""Runs the configs of configs/gymnasium/ for several seeds through the Python package and prints the table of
docs/results.md ("Gymnasium environments"). Needs gymnasium importable (plugins/python/README.md).

    PYTHONPATH=build/python:$HOME/Gymnasium:$HOME/pyextra scripts/gymnasium_results.py OUT [--seeds N] [CONFIG...]

Each run goes to OUT/<config>/seed-K; a finished run is kept, an interrupted one resumed, so the script can be
stopped and started again. The table: runs solved (the mean return over the 100 held-out test seeds reaches the
environment's reward_threshold), the champion's test mean return (mean, s.d., best over runs), evaluations and
seconds per run.
"""
import argparse
import json
import pathlib
import statistics
import sys

import neuroevo

ROOT = pathlib.Path(__file__).resolve().parents[1]


def run_all(configs, out, seeds):
    for seed in range(1, seeds + 1):  # every config's seed 1 first, then seed 2, ...
        for config in configs:
            folder = out / config.stem / f"seed-{seed}"
            if (folder / "summary.json").exists():
                continue
            if (folder / "checkpoint.json").exists():
                neuroevo.resume(folder, quiet=True)
            else:
                neuroevo.run(config, seed=seed, out=folder, quiet=True)
            s = json.loads((folder / "summary.json").read_text())
            print(f"{config.stem} seed {seed}: test mean return {s.get('test_mean_return'):.2f}, "
                  f"{s['wall_seconds']:.0f} s", file=sys.stderr, flush=True)


def table(configs, out):
    rows = ["| config | runs | solved | champion's test mean return: mean ± s.d. (best) | evaluations | s per run |",
            "|---|---:|---:|---:|---:|---:|"]
    for config in configs:
        summaries = [json.loads(f.read_text()) for f in sorted((out / config.stem).glob("seed-*/summary.json"))]
        if not summaries:
            continue
        returns = [s["test_mean_return"] for s in summaries]
        sd = statistics.stdev(returns) if len(returns) > 1 else 0.0
        solved = sum(1 for s in summaries if s.get("solved"))
        has_goal = any("solved" in s for s in summaries)
        rows.append(f"| {config.stem} | {len(summaries)} | {f'{solved}' if has_goal else '—'} | "
                    f"{statistics.mean(returns):.1f} ± {sd:.1f} ({max(returns):.1f}) | "
                    f"{statistics.mean(s['evaluations'] for s in summaries):,.0f} | "
                    f"{statistics.mean(s['wall_seconds'] for s in summaries):.0f} |")
    return "\n".join(rows)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out", type=pathlib.Path)
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("configs", nargs="*", type=pathlib.Path)
    args = parser.parse_args()
    configs = args.configs or sorted((ROOT / "configs" / "gymnasium").glob("*.yaml"))
    run_all(configs, args.out, args.seeds)
    print(table(configs, args.out))


if __name__ == "__main__":
    main()
