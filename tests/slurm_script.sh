#!/usr/bin/env bash
# scripts/slurm/study.sbatch outside Slurm: it runs a tiny study under mpirun (2 ranks) and the study completes.
# Usage: tests/slurm_script.sh BUILD_BIN_NEUROEVO SOURCE_DIR
set -euo pipefail
bin=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/sbb.yaml" <<'YAML'
experiment: {name: slurm_sbb}
task: {name: acrobot_swingup, max_steps: 100, test_points: 20}
algorithm: {name: sbb, generations: 6, host_population: 12, host_gap: 6, point_population: 6, point_gap: 2}
YAML
cat > "$work/study.yaml" <<'YAML'
name: slurm_tiny
runs: 3
arms:
  - {name: sbb, label: SBB, config: sbb.yaml}
analysis: {measures: [swing_up_fitness]}
YAML
NEUROEVO_BIN=$bin NEUROEVO_RANKS=2 "$src/scripts/slurm/study.sbatch" "$work/study.yaml" "$work/out" > "$work/log" 2>&1 ||
  { cat "$work/log"; exit 1; }
grep -q "2 MPI ranks" "$work/log" || { cat "$work/log"; echo "not run over 2 ranks"; exit 1; }
rows=$(($(wc -l < "$work/out/runs.csv") - 1))
[[ $rows -eq 3 ]] || { echo "runs.csv has $rows rows, expected 3"; exit 1; }
test -f "$work/out/report.md"
echo "slurm script: 3 runs over 2 ranks, report written"
