#!/usr/bin/env bash
# NEAT validation on its standard benchmarks (a benchmark, not a unit test): RUNS seeds of XOR and POLE_RUNS of
# Markov double pole balancing, reporting the success rate, mean and median evaluations to solve and the solvers'
# hidden nodes, beside the NEAT paper's figures. Usage: benchmarks/neat_validation.sh [RUNS] [POLE_RUNS] [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-100}
pole_runs=${2:-20}
out=${3:-results/neat_validation}
rm -rf "$out/xor" "$out/double_pole"
build/bin/neuroevo run configs/neat/xor.yaml --set experiment.runs="$runs" --out "$out/xor" --quiet > /dev/null
build/bin/neuroevo run configs/neat/double_pole.yaml --set experiment.runs="$pole_runs" --out "$out/double_pole" \
  --quiet > /dev/null
py=/usr/bin/python3; [[ -x $py ]] || py=python3
"$py" - "$out/xor/runs.json" "$out/double_pole/runs.json" <<'PY'
import json, statistics as st, sys
papers = {"XOR": "100/100 solved, mean 4 755 evaluations, 2.35 hidden nodes",
          "double pole (Markov)": "mean 3 600 evaluations"}
for name, path in zip(papers, sys.argv[1:]):
    runs = json.load(open(path))["runs"]
    solved = [r for r in runs if r["solved"]]
    ev = [r["evaluations_to_solve"] for r in solved]
    print(f"{name}: {len(solved)}/{len(runs)} runs solved (NEAT paper: {papers[name]})")
    if ev:
        print(f"  evaluations to solve: mean {st.mean(ev):.0f}, median {st.median(ev):.0f}, worst {max(ev)}")
        print(f"  hidden nodes of the solvers: mean {st.mean(r['champion_hidden_nodes'] for r in solved):.2f}")
PY
