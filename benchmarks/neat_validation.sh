#!/usr/bin/env bash
# NEAT validation on its own benchmarks (a benchmark, not a unit test): XOR_RUNS seeds of XOR, POLE_RUNS of Markov
# double pole balancing and NV_RUNS of non-Markov double pole balancing, each with its configs/neat/ setup, printed as
# one table beside the NEAT paper's figures (Stanley & Miikkulainen 2002) and, where per-run files of NEAT 1.2.1 are
# given (docs/data/neat121/{xor,pole_markov,pole_nonmarkov}.csv: run,solved,evaluations[,…,generalization]), a
# Mann–Whitney U test against them.
# Usage: benchmarks/neat_validation.sh [XOR_RUNS] [POLE_RUNS] [NV_RUNS] [OUT_DIR]   (defaults 300 60 20; 0 re-reads
# the earlier results of that task in OUT_DIR)
set -euo pipefail
cd "$(dirname "$0")/.."
xor_runs=${1:-300}
pole_runs=${2:-60}
nv_runs=${3:-20}
out=${4:-results/neat_validation}
threads=${NEUROEVO_THREADS:-0}
for task in xor:"$xor_runs" double_pole:"$pole_runs" double_pole_nv:"$nv_runs"; do
  name=${task%%:*} runs=${task##*:}
  [[ $runs -gt 0 ]] || continue  # 0 runs: keep (and re-read) what an earlier call left in OUT_DIR
  rm -rf "${out:?}/$name"
  build/bin/neuroevo run "configs/neat/$name.yaml" --set experiment.runs="$runs" --out "$out/$name" --quiet \
    --threads "$threads" > /dev/null
done
py=/usr/bin/python3; [[ -x $py ]] || py=python3
"$py" - "$out" docs/data/neat121 <<'PY'
import csv, json, os, statistics as st, sys
from scipy import stats

out, ref_dir = sys.argv[1:]
paper = {"xor": "100/100, mean 4 755, 2.35 hidden nodes", "double_pole": "mean 3 600",
         "double_pole_nv": "mean 33 184, generalization 286/625"}
labels = {"xor": "XOR", "double_pole": "double pole, Markov", "double_pole_nv": "double pole, non-Markov"}
reference = {"xor": "xor.csv", "double_pole": "pole_markov.csv", "double_pole_nv": "pole_nonmarkov.csv"}
print("| task | runs solved | evaluations to solve: mean / median / worst | hidden nodes | generalization"
      " (of 625) | NEAT paper | NEAT 1.2.1 (same machine) |")
print("| --- | ---: | --- | ---: | ---: | --- | --- |")
notes = []
for name in ("xor", "double_pole", "double_pole_nv"):
    path = os.path.join(out, name, "runs.json")
    if not os.path.exists(path):
        continue
    runs = json.load(open(path))["runs"]
    solved = [r for r in runs if r["solved"]]
    ev = [r["evaluations_to_solve"] for r in solved]
    cell = f"{st.mean(ev):.0f} / {st.median(ev):.0f} / {max(ev)}" if ev else "–"
    hidden = f"{st.mean(r['champion_hidden_nodes'] for r in solved):.2f}" if solved else "–"
    general = (f"{st.mean(r['generalization'] for r in solved):.1f}"
               if solved and "generalization" in solved[0] else "")
    ref = ""
    ref_path = os.path.join(ref_dir, reference.get(name, ""))
    if name in reference and os.path.exists(ref_path):
        rows = list(csv.DictReader(open(ref_path)))
        won = [r for r in rows if r["solved"] == "1"]
        theirs = [int(r["evaluations"]) for r in won]
        ref = f"{len(theirs)}/{len(rows)}, mean {st.mean(theirs):.0f}, median {st.median(theirs):.0f}"
        if ev and theirs:
            u = stats.mannwhitneyu(ev, theirs, alternative="two-sided")
            notes.append(f"{labels[name]}: Mann–Whitney U = {u.statistic:.0f}, p = {u.pvalue:.3g} "
                         f"(ours n = {len(ev)}, NEAT 1.2.1 n = {len(theirs)}; evaluations of solved runs)")
        if general and won and "generalization" in won[0]:
            g_theirs = [int(r["generalization"]) for r in won]
            ref += f", generalization {st.mean(g_theirs):.1f}"
            g_ours = [r["generalization"] for r in solved]
            u = stats.mannwhitneyu(g_ours, g_theirs, alternative="two-sided")
            notes.append(f"{labels[name]}: generalization Mann–Whitney U = {u.statistic:.0f}, p = {u.pvalue:.3g} "
                         f"(ours mean {st.mean(g_ours):.1f}, NEAT 1.2.1 mean {st.mean(g_theirs):.1f})")
    print(f"| {labels[name]} | {len(solved)} / {len(runs)} | {cell} | {hidden} | {general} | {paper[name]} | {ref} |")
for n in notes:
    print(n)
PY
