#!/usr/bin/python3
"""Decisions per second through the Python-task bridge, against the same environment stepped directly in Python.

    PYTHONPATH=build/python:tests/python benchmarks/python_bridge.py [--episodes N] [--env module:Class | --gym ID]
        [--json FILE]

"direct": a Python loop that resets one environment with a seed per episode and steps it to the episode's end with
a fixed action pattern (the least a caller of the environment pays). "bridge": a neuroevo random_search run on the same
environment, one thread, where C++ drives the episodes through the bridge; decisions are summary.json's
simulation_steps, time is its wall_seconds (everything: the C++ policies, the run's bookkeeping, the bridge).
Prints both rates and the bridge's cost per decision beyond the environment's own.
"""
import argparse
import importlib
import json
import pathlib
import tempfile
import time

import neuroevo


def direct(make, episodes, max_steps, discrete):
    env = make()  # one environment, reset with a seed per episode (the bridge pools its environments too)
    steps, start = 0, time.perf_counter()
    for i in range(episodes):
        env.reset(seed=i)
        for t in range(max_steps):
            action = (i + t) % 2 if discrete else [0.0]
            _, _, terminated, truncated, _ = env.step(action)
            steps += 1
            if terminated or truncated:
                break
    return steps, time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--env", default="gym_envs:CartPole", help="module:Class of the `python` task")
    parser.add_argument("--gym", help="a Gymnasium id instead (the `gymnasium` task)")
    parser.add_argument("--episodes", type=int, default=2000)
    parser.add_argument("--max-steps", type=int, default=200)
    parser.add_argument("--json", help="also write the figures to this file")
    args = parser.parse_args()

    if args.gym:
        import gymnasium
        make = lambda: gymnasium.make(args.gym)  # noqa: E731
        task = {"name": "gymnasium", "id": args.gym}
        label = args.gym
    else:
        module, cls = args.env.split(":")
        make = getattr(importlib.import_module(module), cls)
        task = {"name": "python", "class": args.env}
        label = args.env
    probe = make()
    discrete = hasattr(probe.action_space, "n")
    steps, seconds = direct(make, args.episodes, args.max_steps, discrete)

    # random_search evaluates `samples` policies on `points` start points per generation.
    generations = max(1, args.episodes // (8 * 20))
    config = {"experiment": {"name": "bridge_bench", "seed": 1, "threads": 1},
              "task": dict(task, max_steps=args.max_steps, test_seeds=0),
              "algorithm": {"name": "random_search", "generations": generations, "samples": 8, "points": 20}}
    if not discrete:  # random_search chooses discrete actions; NEAT acts in a box
        config["algorithm"] = {"name": "neat", "generations": generations, "population": 8, "point_population": 20,
                               "point_gap": 0}
    with tempfile.TemporaryDirectory() as tmp:
        summary = neuroevo.run(config, out=pathlib.Path(tmp) / "run", quiet=True)["summary"]
    b_steps, b_seconds = summary["simulation_steps"], summary["wall_seconds"]

    d_rate, b_rate = steps / seconds, b_steps / b_seconds
    result = {"environment": label, "direct_decisions": steps, "direct_seconds": seconds,
              "direct_decisions_per_second": d_rate, "bridge_decisions": b_steps, "bridge_seconds": b_seconds,
              "bridge_decisions_per_second": b_rate,
              "bridge_overhead_us_per_decision": 1e6 * (1 / b_rate - 1 / d_rate)}
    print(f"{label}: direct {d_rate:,.0f} decisions/s ({steps} in {seconds:.2f} s); "
          f"bridge {b_rate:,.0f} decisions/s ({b_steps} in {b_seconds:.2f} s); "
          f"bridge cost beyond the environment {result['bridge_overhead_us_per_decision']:.2f} µs per decision")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(result, indent=2) + "\n")


if __name__ == "__main__":
    main()
