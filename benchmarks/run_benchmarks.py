#!/usr/bin/python3
"""Runs neuroevo's benchmarks, prints one table per suite and writes JSON (docs/performance.md).

  benchmarks/run_benchmarks.py kernels     [--out DIR]   Google Benchmark kernels (about 2 minutes)
  benchmarks/run_benchmarks.py end-to-end  [--out DIR]   full paper-length runs (about 3 minutes)
  benchmarks/run_benchmarks.py all         [--out DIR]

DIR defaults to results/bench. Files written there:
  bench_*.json        Google Benchmark's own JSON, one per executable
  kernels.json        the kernel figures and ratios below, with the machine description
  end_to_end.json     wall times of the full runs, the targets and whether every run gave the same summary
  runs/               the full runs' output folders

Run from a release build (scripts/build.sh) on an otherwise idle machine: 2 threads means both cores.
"""
import argparse
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BIN = ROOT / "build" / "bin"


def machine():
    cpu = "unknown"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "system": platform.platform(), "python": platform.python_version()}


def gbench(name, out, extra=()):
    path = out / f"{name}.json"
    cmd = [str(BIN / name), f"--benchmark_out={path}", "--benchmark_out_format=json", *extra]
    print(f"$ {' '.join(cmd)}", flush=True)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    data = json.load(open(path))
    benches = {b["name"]: b for b in data["benchmarks"]}
    benches["context"] = data["context"]
    return benches


def ns(bench, counter):
    """A kInvert rate counter (Google Benchmark stores seconds per item) in nanoseconds."""
    return bench[counter] * 1e9


def table(title, header, rows):
    print(f"\n{title}")
    widths = [max(len(str(x)) for x in col) for col in zip(header, *rows)]
    for i, r in enumerate([header, *rows]):
        print("  " + "  ".join(str(x).rjust(w) if j else str(x).ljust(w) for j, (x, w) in enumerate(zip(r, widths))))
        if i == 0:
            print("  " + "  ".join("-" * w for w in widths))


def kernels(out):
    acro = gbench("bench_acrobot", out)
    prog = gbench("bench_programs", out)
    evalr = gbench("bench_evaluator", out)
    gens = gbench("bench_generations", out)
    width = int(acro["BM_AcrobotBatchStep/120"]["simd_width"])
    res = {"machine": machine(), "simd_width": width, "simd_arch": acro["context"].get("simd_arch")}

    scalar = ns(acro["BM_AcrobotScalarStep/120"], "ns_per_episode_decision")
    rows = [["scalar reference (decide + reward_terms per lane)", f"{scalar:.1f}", "1.00"]]
    res["acrobot_decision_ns"] = {"scalar": scalar}
    for lanes in (1, 4, 8, 16, 64, 120):
        t = ns(acro[f"BM_AcrobotBatchStep/{lanes}"], "ns_per_episode_decision")
        res["acrobot_decision_ns"][f"batch_{lanes}"] = t
        rows.append([f"lockstep batch, {lanes} lanes", f"{t:.1f}", f"{scalar / t:.2f}"])
    res["physics_speedup"] = scalar / res["acrobot_decision_ns"]["batch_120"]
    table(f"One Acrobot decision, ns per episode-decision ({res['simd_arch']}: {width} doubles per register)",
          ["path", "ns", "speed-up"], rows)

    rows = []
    res["program_ns"] = {}
    for kind, unit in (("Program", "ns_per_program_lane"), ("HostDecision", "ns_per_lane_decision")):
        s = ns(prog[f"BM_{kind}Scalar"], unit)
        res["program_ns"][f"{kind}_scalar"] = s
        rows.append([f"{kind} scalar", f"{s:.1f}", "1.00"])
        for lanes in (1, 8, 16, 64):
            t = ns(prog[f"BM_{kind}Batch/{lanes}"], unit)
            res["program_ns"][f"{kind}_batch_{lanes}"] = t
            rows.append([f"{kind} lockstep, {lanes} lanes", f"{t:.1f}", f"{s / t:.2f}"])
    table("Linear GP: one program execution / one host decision (10 symbionts), ns per lane",
          ["path", "ns", "speed-up"], rows)

    rows = []
    res["generations"] = {}
    for name in ("BM_SbbGeneration", "BM_NeatGeneration"):
        t1 = gens[f"{name}/threads:1/iterations:60/real_time"]
        t2 = gens[f"{name}/threads:2/iterations:60/real_time"]
        speedup = t1["real_time"] / t2["real_time"]
        res["generations"][name] = {"ms_per_generation_1": t1["real_time"], "ms_per_generation_2": t2["real_time"],
                                    "episodes_per_s_1": t1["episodes_per_s"], "episodes_per_s_2": t2["episodes_per_s"],
                                    "decisions_per_s_1": t1["decisions_per_s"],
                                    "decisions_per_s_2": t2["decisions_per_s"], "thread_speedup": speedup}
        for threads, t in ((1, t1), (2, t2)):
            rows.append([name.removeprefix("BM_").removesuffix("Generation"), threads, f"{t['real_time']:.1f}",
                         f"{t['episodes_per_s']:,.0f}", f"{t['decisions_per_s'] / 1e6:.2f}",
                         f"{speedup:.2f}" if threads == 2 else ""])
    # The machine's own ceiling for two threads: two independent single-thread processes at once, against one alone.
    # (Two vCPUs need not be two whole cores; anything the threads share slows both.)
    procs = []
    for i in (1, 2):
        path = out / f"bench_generations_concurrent_{i}.json"
        procs.append((path, subprocess.Popen([str(BIN / "bench_generations"), "--benchmark_filter=threads:1/",
                                              f"--benchmark_out={path}", "--benchmark_out_format=json"],
                                             stdout=subprocess.DEVNULL)))
    for _, proc in procs:
        if proc.wait() != 0:
            sys.exit("bench_generations (concurrent) failed")
    concurrent = [{b["name"]: b for b in json.load(open(path))["benchmarks"]} for path, _ in procs]
    for name in ("BM_SbbGeneration", "BM_NeatGeneration"):
        key = f"{name}/threads:1/iterations:60/real_time"
        mean = sum(c[key]["real_time"] for c in concurrent) / 2
        res["generations"][name]["two_process_ceiling"] = 2 * gens[key]["real_time"] / mean
        rows.append([f"{name.removeprefix('BM_').removesuffix('Generation')}: 2 processes × 1 thread", "2×1",
                     f"{mean:.1f}", "", "", f"{res['generations'][name]['two_process_ceiling']:.2f}"])
    for threads in (1, 2):
        e = evalr[f"BM_EvaluatorThroughput/threads:{threads}/real_time"]
        res.setdefault("evaluator", {})[f"episodes_per_s_{threads}"] = e["episodes_per_s"]
    ev = res["evaluator"]
    rows.append(["Evaluator (random linear policies)", 1, "", f"{ev['episodes_per_s_1']:,.0f}", "", ""])
    rows.append(["", 2, "", f"{ev['episodes_per_s_2']:,.0f}", "",
                 f"{ev['episodes_per_s_2'] / ev['episodes_per_s_1']:.2f}"])
    table("Generations at the paper's sizes (60 generations after the first 3)",
          ["algorithm", "threads", "ms/gen", "episodes/s", "M decisions/s", "2 vs 1"], rows)

    res["targets"] = {
        "physics_speedup_at_least_5": res["physics_speedup"] >= 5.0,
        "sbb_thread_speedup_at_least_1.8": res["generations"]["BM_SbbGeneration"]["thread_speedup"] >= 1.8,
        "neat_thread_speedup_at_least_1.8": res["generations"]["BM_NeatGeneration"]["thread_speedup"] >= 1.8,
    }
    print("\nTargets: " + ", ".join(f"{k} {'met' if v else 'MISSED'}" for k, v in res["targets"].items()))
    json.dump(res, open(out / "kernels.json", "w"), indent=2)
    print(f"\nwritten: {out / 'kernels.json'} and {out}/bench_*.json")


def run(out, name, config, *args):
    folder = out / "runs" / name
    cmd = [str(BIN / "neuroevo"), "run", str(ROOT / config), "--out", str(folder), "--quiet", *args]
    print(f"$ {' '.join(cmd)}", flush=True)
    start = time.monotonic()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    wall = time.monotonic() - start
    s = json.load(open(folder / "summary.json"))
    keep = {k: v for k, v in s.items() if k not in ("wall_seconds", "config")}
    return {"wall_seconds": wall, "episodes": s["episodes"], "simulation_steps": s["simulation_steps"],
            "evaluations": s["evaluations"], "generations": s.get("generations"),
            "swing_up_steps": s.get("swing_up_steps"), "summary": keep}


def end_to_end(out):
    sbb = "configs/paper/acrobot_swingup_sbb.yaml"
    neat = "configs/paper/acrobot_swingup_neat.yaml"
    runs = {
        "sbb_level_2_threads": run(out, "sbb_level_2_threads", sbb, "--threads", "2"),
        "sbb_level_1_thread": run(out, "sbb_level_1_thread", sbb, "--threads", "1"),
        "sbb_level_2_threads_batch_1": run(out, "sbb_level_2_threads_batch_1", sbb, "--threads", "2", "--set",
                                           "experiment.batch_width=1"),
        "neat_run_2_threads": run(out, "neat_run_2_threads", neat, "--threads", "2"),
        "neat_run_1_thread": run(out, "neat_run_1_thread", neat, "--threads", "1"),
    }
    same_sbb = len({json.dumps(runs[k]["summary"], sort_keys=True) for k in runs if k.startswith("sbb")}) == 1
    same_neat = len({json.dumps(runs[k]["summary"], sort_keys=True) for k in runs if k.startswith("neat")}) == 1
    rows = []
    for k, r in runs.items():
        rows.append([k, f"{r['wall_seconds']:.1f}", r["generations"], f"{r['evaluations']:,}", f"{r['episodes']:,}",
                     f"{r['simulation_steps'] / r['wall_seconds'] / 1e6:.2f}", r["swing_up_steps"]])
    table("Full paper-length runs (swing-up, paper parameters)",
          ["run", "wall s", "gens", "evaluations", "episodes", "M decisions/s", "swing-up steps"], rows)
    res = {"machine": machine(), "runs": {k: {x: y for x, y in r.items() if x != "summary"} for k, r in runs.items()},
           "identical_summaries": {"sbb": same_sbb, "neat": same_neat}}
    res["targets"] = {
        "sbb_level_under_180_s": runs["sbb_level_2_threads"]["wall_seconds"] < 180.0,
        "neat_run_under_360_s": runs["neat_run_2_threads"]["wall_seconds"] < 360.0,
        "sbb_end_to_end_thread_speedup":
            runs["sbb_level_1_thread"]["wall_seconds"] / runs["sbb_level_2_threads"]["wall_seconds"],
        "neat_end_to_end_thread_speedup":
            runs["neat_run_1_thread"]["wall_seconds"] / runs["neat_run_2_threads"]["wall_seconds"],
        "sbb_lockstep_vs_batch_1_speedup":
            runs["sbb_level_2_threads_batch_1"]["wall_seconds"] / runs["sbb_level_2_threads"]["wall_seconds"],
    }
    print(f"\nSame summary.json at every thread count and batch width: SBB {'yes' if same_sbb else 'NO'}, "
          f"NEAT {'yes' if same_neat else 'NO'}")
    print("Targets: " + ", ".join(f"{k} {v if isinstance(v, bool) else f'{v:.2f}'}" for k, v in res["targets"].items()))
    json.dump(res, open(out / "end_to_end.json", "w"), indent=2)
    print(f"\nwritten: {out / 'end_to_end.json'}")
    if not (same_sbb and same_neat):
        sys.exit(1)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("suite", choices=["kernels", "end-to-end", "all"])
    ap.add_argument("--out", default=str(ROOT / "results" / "bench"))
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    if a.suite in ("kernels", "all"):
        kernels(out)
    if a.suite in ("end-to-end", "all"):
        end_to_end(out)


if __name__ == "__main__":
    main()
