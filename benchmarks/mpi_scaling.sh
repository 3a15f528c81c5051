#!/usr/bin/env bash
# MPI against threads on one machine (docs/performance.md "Over MPI ranks"). Needs a build with MPI.
#   benchmarks/mpi_scaling.sh [OUT]          (default results/bench/mpi; ~6 min on 2 cores)
# 1. a study of 8 quick SBB swing-up runs: 1 process running one run at a time with 2 threads, the same with two
#    runs at once × 1 thread (the study's default here), and 2 MPI ranks × 1 thread;
# 2. one paper-length SBB level (configs/paper/acrobot_swingup_sbb.yaml): 1 process × 2 threads against
#    2 ranks × 1 thread, with the bytes rank 0 sent and received per generation.
# Every pair of outputs is also compared: the results must be the same bits. Ends with the scaling model
# (benchmarks/mpi_model.py) fed with these measurements.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/bench/mpi}
bin=build/bin/neuroevo
export OMPI_ALLOW_RUN_AS_ROOT=${OMPI_ALLOW_RUN_AS_ROOT:-1} OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=${OMPI_ALLOW_RUN_AS_ROOT_CONFIRM:-1}
rm -rf "$out"
mkdir -p "$out"
cat > "$out/study.yaml" <<YAML
name: mpi_bench
runs: 8
arms:
  - {name: sbb, label: SBB, config: $PWD/configs/quick/acrobot_swingup_sbb.yaml}
analysis: {measures: [swing_up_steps]}
YAML
seconds() { local t0=$EPOCHREALTIME; "$@" > /dev/null 2>> "$out/stderr.log"; awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { print b - a }'; }

s1=$(seconds "$bin" study "$out/study.yaml" --out "$out/study_1x2" --jobs 1)
s2=$(seconds "$bin" study "$out/study.yaml" --out "$out/study_2jobs" --jobs 2)
s3=$(seconds mpirun -np 2 "$bin" study "$out/study.yaml" --out "$out/study_2ranks")
strip() { sed -E 's/,[0-9.e+-]+$//' "$1/runs.csv"; }
cmp <(strip "$out/study_1x2") <(strip "$out/study_2ranks")
cmp <(strip "$out/study_1x2") <(strip "$out/study_2jobs")

cfg=configs/paper/acrobot_swingup_sbb.yaml
r0=$(seconds "$bin" run "$cfg" --out "$out/level_1x1" --threads 1 --quiet)
r1=$(seconds "$bin" run "$cfg" --out "$out/level_1x2" --threads 2 --quiet)
r2=$(seconds mpirun -np 2 "$bin" run "$cfg" --out "$out/level_2x1" --threads 1)
cmp "$out/level_1x2/champion.json" "$out/level_2x1/champion.json"
cmp "$out/level_1x1/champion.json" "$out/level_2x1/champion.json"
traffic=$(grep -h "bytes of candidates" "$out/stderr.log" | tail -1 | sed 's/^.*; per generation/per generation/')
gens=$(python3 -c "import json; print(json.load(open('$out/level_1x2/summary.json'))['generations'])")
# The measured figures the scaling model starts from (benchmarks/mpi_model.py).
python3 - "$out" "$r0" "$r1" "$r2" "$gens" "$traffic" <<'PY'
import json, re, sys
out, r0, r1, r2, gens, traffic = sys.argv[1], *map(float, sys.argv[2:6]), sys.argv[6]
n = [float(x) for x in re.findall(r"([0-9.]+)", traffic.replace("rank 0 ", ""))]
keys = ["candidate_bytes", "point_bytes", "outcome_bytes", "messages", "pieces", "episodes", "send_ms", "local_ms",
        "wait_ms"]
m = dict(zip(keys, n))
m.update(generations=gens, gen_ms_1x1=1000 * r0 / gens, gen_ms_1x2=1000 * r1 / gens, gen_ms_2x1=1000 * r2 / gens)
json.dump(m, open(f"{out}/measures.json", "w"), indent=2)
PY

{
  echo "| what | 1 process × 1 thread | 1 process × 2 threads | 1 process, 2 runs at once × 1 thread | 2 MPI ranks × 1 thread |"
  echo "| --- | --- | --- | --- | --- |"
  printf "| study of 8 quick SBB runs (s) | – | %.1f | %.1f | %.1f |\n" "$s1" "$s2" "$s3"
  printf "| paper SBB level, %s generations (s) | %.1f | %.1f | – | %.1f |\n" "$gens" "$r0" "$r1" "$r2"
  echo
  echo "rank 0's traffic in the paper level: $traffic"
  echo "identical results: study runs.csv (wall time aside) and the level's champion.json"
  echo
  python3 benchmarks/mpi_model.py "$out/measures.json"
} | tee "$out/table.md"
