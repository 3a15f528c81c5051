#!/usr/bin/env bash
# NEAT against NEAT 1.2.1, side by side on one machine: evaluations per CPU second (one thread, so per core) on XOR
# and on the Markov double pole, and simulated double-pole decisions per CPU second.
#
#   benchmarks/neat121_compare.sh NEAT121_DIR [REPEATS] [POLE_SEEDS]
#   benchmarks/neat121_compare.sh --table MEASURES.csv      # the tables again from a run's measures
#
# NEAT121_DIR holds a NEAT 1.2.1 build as docs/data/neat121/README.md describes it (the executable `neat`, built with
# `g++ -O2 -std=gnu++98`, with the NEAT_SEED and memoised-depth edits) and its data files (test.ne, xorstartgenes,
# pole2_markov.ne, pole2startgenes1). This script neither fetches nor builds it. Ours: build/bin/neuroevo (or
# $NEUROEVO_BIN). REPEATS (default 2) rounds, each running theirs and ours alternately:
#   XOR    theirs: echo 4 | NEAT_SEED=1001 ./neat test.ne         (100 runs of at most 100 generations)
#          ours:   configs/neat/xor.yaml, 100 runs, at most 100 generations (1.2.1's xor_test(100)), --threads 1
#   pole   theirs: echo 2 | NEAT_SEED=s ./neat pole2_markov.ne, s = 2001 … 2000+POLE_SEEDS (one run per process)
#          ours:   configs/neat/double_pole.yaml, POLE_SEEDS runs (default 10), --threads 1
# Every process runs at `nice -n 10`. Time is the process's user + system CPU time (GNU time), so that other load on
# a shared machine does not count; wall time is printed too. Evaluations: ours from each run's summary.json
# (`evaluations`); theirs 150 per generation (every organism of an epoch is evaluated, the solving epoch included; the
# per-run "evaluations to solve" of docs/data/neat121 are pop_size · (gen − 1) + winnernum of the same runs).
# Decisions: ours summary.json `simulation_steps` (decisions balanced) plus one failing decision per episode that
# did not reach max_steps (within a few per run; the test after training is not counted); theirs the number of
# CartPole::performAction calls, counted once per seed in an extra, untimed run with a perf uprobe (needs root and
# perf; the column reads "n/a" otherwise). Same seed, same run: 1.2.1 is deterministic given NEAT_SEED. The summary
# divides ours by theirs within each round (run back to back) and gives the median of those ratios.
set -euo pipefail

summarize() {
  python3 - "$1" <<'EOF'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print("| round | task | who | CPU s | wall s | evaluations | evaluations / CPU s | decisions / CPU s |")
print("| ---: | --- | --- | ---: | ---: | ---: | ---: | ---: |")
for r in rows:
    cpu = float(r["cpu_s"])
    dec = f'{float(r["decisions"]) / cpu:,.0f}' if r["decisions"] not in ("", "n/a") else ""
    print(f'| {r["round"]} | {r["task"]} | {r["who"]} | {cpu:.2f} | {float(r["wall_s"]):.2f} | '
          f'{int(r["evaluations"]):,} | {int(r["evaluations"]) / cpu:,.0f} | {dec} |')
print()
print("| task | measure | neuroevo (median) | NEAT 1.2.1 (median) | ratio per round | median ratio |")
print("| --- | --- | ---: | ---: | --- | ---: |")
def rate(task, who, key, rnd):
    for r in rows:
        if r["task"] == task and r["who"] == who and r["round"] == rnd and r[key] not in ("", "n/a"):
            return float(r[key]) / float(r["cpu_s"])
    return None
def median(v):
    v = sorted(v)
    n = len(v)
    return (v[n // 2] + v[(n - 1) // 2]) / 2
rounds = sorted({r["round"] for r in rows}, key=int)
for task, key, label in (("xor", "evaluations", "evaluations / CPU s"),
                         ("double_pole", "evaluations", "evaluations / CPU s"),
                         ("double_pole", "decisions", "decisions / CPU s")):
    pairs = [(rate(task, "neuroevo", key, k), rate(task, "neat-1.2.1", key, k)) for k in rounds]
    pairs = [(a, b) for a, b in pairs if a is not None and b is not None]
    if not pairs:
        continue
    # Ours over theirs within each round (run back to back), so that a drift of the machine cancels.
    ratios = [a / b for a, b in pairs]
    print(f"| {task} | {label} | {median([a for a, _ in pairs]):,.0f} | {median([b for _, b in pairs]):,.0f} | "
          f"{', '.join(f'{x:.2f}' for x in ratios)} | {median(ratios):.2f}× |")
EOF
}

# --table CSV: only the tables, from the measures of an earlier run (NEAT121_COMPARE_CSV).
if [[ ${1:-} == --table ]]; then
  summarize "$2"
  exit 0
fi
if [[ $# -lt 1 ]]; then
  sed -n 2,26p "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
theirs_dir=$(cd "$1" && pwd)
repeats=${2:-2}
pole_seeds=${3:-10}
root=$(cd "$(dirname "$0")/.." && pwd)
ours=${NEUROEVO_BIN:-$root/build/bin/neuroevo}
[[ -x "$theirs_dir/neat" ]] || { echo "no executable $theirs_dir/neat" >&2; exit 2; }
[[ -x "$ours" ]] || { echo "no executable $ours (build first, or set NEUROEVO_BIN)" >&2; exit 2; }
for f in test.ne xorstartgenes pole2_markov.ne pole2startgenes1; do
  [[ -f "$theirs_dir/$f" ]] || { echo "missing $theirs_dir/$f" >&2; exit 2; }
done

work=$(mktemp -d /tmp/neat121_compare.XXXXXX)
trap 'rm -rf "$work"' EXIT
results="$work/measures.csv"
echo "round,task,who,cpu_s,wall_s,evaluations,decisions" >"$results"

# cpu and wall seconds of a command, appended to $work/time.
timed() {
  /usr/bin/time -f "%U %S %e" -o "$work/time" nice -n 10 "$@"
}
cpu_of() { awk '{printf "%.3f", $1 + $2}' "$work/time"; }
wall_of() { awk '{printf "%.3f", $3}' "$work/time"; }

# Sums of summary.json fields over the runs in a results folder: evaluations, and decisions simulated.
ours_counts() {
  python3 - "$1" <<'EOF'
import json, pathlib, sys
evals = decisions = 0
for p in sorted(pathlib.Path(sys.argv[1]).rglob("summary.json")):
    s = json.loads(p.read_text())
    evals += s["evaluations"]
    decisions += s.get("simulation_steps", 0)
    # one failing decision per episode that ended before max_steps (the solved ones ran max_steps; counted as one
    # per solved run, so this may be off by the few other episodes of the solving generation that also solved)
    decisions += s.get("episodes", 0) - (1 if s.get("solved") else 0)
print(evals, decisions)
EOF
}

# Decisions of 1.2.1's pole runs (CartPole::performAction calls), counted once per seed.
their_decisions=n/a
count_their_decisions() {
  command -v perf >/dev/null && [[ $(id -u) == 0 ]] || return 0
  local bin=$work/theirs/neat addr
  addr=$(nm "$bin" | awk '/ T .*CartPole13performAction/ {print $1}' | head -n 1) || true
  [[ -n "$addr" ]] || return 0
  perf probe -q -x "$bin" --del 'probe_neat:n121pa' >/dev/null 2>&1 || true
  perf probe -q -x "$bin" --add "n121pa=0x$addr" >/dev/null 2>&1 || return 0
  local total=0 s n
  for ((s = 2001; s < 2001 + pole_seeds; ++s)); do
    (cd "$work/theirs" && perf stat -x, -e probe_neat:n121pa -o "$work/pstat" \
      sh -c "echo 2 | NEAT_SEED=$s ./neat pole2_markov.ne >/dev/null")
    n=$(awk -F, '/probe_neat:n121pa/ {print $1}' "$work/pstat")
    total=$((total + n))
  done
  perf probe -q --del 'probe_neat:n121pa' >/dev/null 2>&1 || true
  their_decisions=$total
}

mkdir -p "$work/theirs"
cp "$theirs_dir"/neat "$theirs_dir"/*.ne "$theirs_dir"/xorstartgenes "$theirs_dir"/pole2startgenes* "$work/theirs/"
count_their_decisions

run_theirs_xor() {
  rm -f "$work/theirs"/gen_*
  (cd "$work/theirs" && echo 4 | NEAT_SEED=1001 timed ./neat test.ne >"$work/theirs/xor.out")
  local epochs
  epochs=$(grep -ac '^Epoch ' "$work/theirs/xor.out")
  echo "$1,xor,neat-1.2.1,$(cpu_of),$(wall_of),$((150 * epochs)),"
}
run_theirs_pole() {
  local cpu=0 wall=0 epochs=0 s
  for ((s = 2001; s < 2001 + pole_seeds; ++s)); do
    rm -f "$work/theirs"/gen_*
    (cd "$work/theirs" && echo 2 | NEAT_SEED=$s timed ./neat pole2_markov.ne >"$work/theirs/pole.out")
    cpu=$(awk -v a="$cpu" -v b="$(cpu_of)" 'BEGIN {printf "%.3f", a + b}')
    wall=$(awk -v a="$wall" -v b="$(wall_of)" 'BEGIN {printf "%.3f", a + b}')
    epochs=$((epochs + $(grep -ac '^Epoch ' "$work/theirs/pole.out")))
  done
  echo "$1,double_pole,neat-1.2.1,$cpu,$wall,$((150 * epochs)),$their_decisions"
}
run_ours() {  # round task config args...
  local round=$1 task=$2 config=$3
  shift 3
  rm -rf "$work/ours"
  timed "$ours" run "$root/$config" --threads 1 --quiet --out "$work/ours" "$@" >/dev/null
  local counts
  counts=$(ours_counts "$work/ours")
  local decisions=${counts#* }
  [[ $task == xor ]] && decisions=
  echo "$round,$task,neuroevo,$(cpu_of),$(wall_of),${counts% *},$decisions"
}

for ((r = 1; r <= repeats; ++r)); do
  echo "round $r of $repeats" >&2
  # Alternate who goes first, so that a drift of the machine's speed does not favour either side.
  if ((r % 2 == 1)); then
    run_theirs_xor "$r" >>"$results"
    run_ours "$r" xor configs/neat/xor.yaml --set experiment.runs=100 --set algorithm.generations=100 >>"$results"
    run_theirs_pole "$r" >>"$results"
    run_ours "$r" double_pole configs/neat/double_pole.yaml --seed 2001 --set "experiment.runs=$pole_seeds" >>"$results"
  else
    run_ours "$r" xor configs/neat/xor.yaml --set experiment.runs=100 --set algorithm.generations=100 >>"$results"
    run_theirs_xor "$r" >>"$results"
    run_ours "$r" double_pole configs/neat/double_pole.yaml --seed 2001 --set "experiment.runs=$pole_seeds" >>"$results"
    run_theirs_pole "$r" >>"$results"
  fi
done

if [[ -n "${NEAT121_COMPARE_CSV:-}" ]]; then cp "$results" "$NEAT121_COMPARE_CSV"; fi
summarize "$results"
