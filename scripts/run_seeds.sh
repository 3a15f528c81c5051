#!/usr/bin/env bash
# Runs one config for several seeds, one after another, then prints a table of the results.
# Usage: scripts/run_seeds.sh CONFIG FIRST_SEED LAST_SEED OUT_DIR [neuroevo run options...]
# Each run goes to OUT_DIR/seed-N (an existing finished run is kept, an interrupted one resumed).
set -euo pipefail
cd "$(dirname "$0")/.."
config=$1 first=$2 last=$3 out=$4
shift 4
for seed in $(seq "$first" "$last"); do
  dir="$out/seed-$seed"
  if [[ -f "$dir/summary.json" ]]; then
    continue
  elif [[ -f "$dir/checkpoint.json" ]]; then
    build/bin/neuroevo run --resume "$dir" --quiet
  else
    build/bin/neuroevo run "$config" --seed "$seed" --out "$dir" --quiet "$@"
  fi
done
py=/usr/bin/python3; [[ -x $py ]] || py=python3
"$py" scripts/summarize_runs.py "$out"/seed-*
