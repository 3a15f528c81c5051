#!/usr/bin/env bash
# One run of each of the paper's six arms (swing-up and generalization × SBB 0, SBB 1, NEAT), with two builds of
# neuroevo one after the other, one thread each: seconds per run, and whether the two builds wrote the same results
# (summary.json apart from wall_seconds, champion.json, the test tables, generations.csv apart from wall_seconds).
#
#   benchmarks/paper_arms.sh BEFORE_BIN AFTER_BIN OUT_DIR [SEED] [EXPERIMENTS]
#
# BEFORE_BIN / AFTER_BIN: neuroevo executables (a build of an older commit: `git worktree add /tmp/old COMMIT`, build
# it there, give /tmp/old/build/bin/neuroevo). EXPERIMENTS: "swingup generalization" (default) or one of them.
# A build that knows `run --from` runs SBB 1 from its own finished SBB 0 run (as a study with `from:` does), and the
# SBB 1 time it reports is then that of level 1 alone. Writes OUT_DIR/times.csv (build, experiment, arm, seconds,
# same) and prints it. About 25 min for both experiments on this project's 2-core machine (docs/performance.md).
set -euo pipefail
if (($# < 3)); then
  sed -n '2,12p' "$0"
  exit 2
fi
before=$1 after=$2 out=$3 seed=${4:-1} experiments=${5:-"swingup generalization"}
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
csv="$out/times.csv"
echo "build,experiment,arm,seconds,same" > "$csv"

same() {  # same A B: 1 when the two run folders hold the same results
  /usr/bin/python3 - "$1" "$2" <<'PY'
import json, sys, filecmp, os
a, b = sys.argv[1:]
def summary(d):
    s = json.load(open(os.path.join(d, "summary.json"))); s.pop("wall_seconds", None); return s
def log(d):
    return [line.rsplit(",", 1)[0] for line in open(os.path.join(d, "generations.csv"))]
files = [f for f in ("champion.json", "champion_test.csv", "population_test.csv", "champion_trajectory.csv")
         if os.path.exists(os.path.join(a, f))]
ok = summary(a) == summary(b) and log(a) == log(b) and all(
    filecmp.cmp(os.path.join(a, f), os.path.join(b, f), shallow=False) for f in files)
print(1 if ok else 0)
PY
}

run() {  # run BUILD_NAME BIN EXPERIMENT ARM CONFIG [EXTRA...]
  local name=$1 bin=$2 exp=$3 arm=$4 config=$5
  shift 5
  local dir="$out/$name/$exp/$arm"
  rm -rf "$dir"
  local t0 t1
  t0=$(date +%s%N)
  "$bin" run "$root/configs/paper/$config" --threads 1 --quiet --seed "$seed" --set experiment.test_every=50 \
    --out "$dir" "$@" > /dev/null
  t1=$(date +%s%N)
  local tenths=$(((t1 - t0) / 100000000))
  echo "$name,$exp,$arm,$((tenths / 10)).$((tenths % 10))" >> "$out/.times"
}

rm -f "$out/.times"
for exp in $experiments; do
  case $exp in
    swingup) stem=acrobot_swingup ;;
    generalization) stem=acrobot_generalization ;;
    *) echo "unknown experiment $exp (swingup or generalization)" >&2; exit 2 ;;
  esac
  for name in before after; do
    bin=$before
    [[ $name == after ]] && bin=$after
    run "$name" "$bin" "$exp" sbb0 "${stem}_sbb.yaml"
    if "$bin" run --help 2>&1 | grep -q -- "--from"; then
      run "$name" "$bin" "$exp" sbb1 "${stem}_hsbb.yaml" --from "$out/$name/$exp/sbb0"
    else
      run "$name" "$bin" "$exp" sbb1 "${stem}_hsbb.yaml"
    fi
    run "$name" "$bin" "$exp" neat "${stem}_neat.yaml"
  done
done
while IFS=, read -r name exp arm seconds; do
  echo "$name,$exp,$arm,$seconds,$(same "$out/before/$exp/$arm" "$out/$name/$exp/$arm")" >> "$csv"
done < "$out/.times"
rm -f "$out/.times"
column -s, -t < "$csv"
