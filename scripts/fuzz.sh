#!/usr/bin/env bash
# Builds the libFuzzer targets (preset "fuzz": clang with AddressSanitizer + UBSan, build-fuzz/) and runs each on a
# working copy of its seed corpus (tests/fuzz/corpus/TARGET) for SECONDS (default 20).
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]   targets: config checkpoint champion action_file runs_csv (default: all)
# A finding (crash, sanitizer report, hang over 10 s, leak) stops with a non-zero exit and leaves the input in
# build-fuzz/artifacts/TARGET/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
shift || true
targets=("$@")
if ((${#targets[@]} == 0)); then targets=(config checkpoint champion action_file runs_csv); fi
if [[ ! -f build-fuzz/CMakeCache.txt ]]; then
  cmake --preset fuzz
fi
cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]/#/fuzz_}"
for t in "${targets[@]}"; do
  work=build-fuzz/corpus/$t
  mkdir -p "$work" "build-fuzz/artifacts/$t"
  cp -n tests/fuzz/corpus/"$t"/* "$work"/ 2>/dev/null || true
  log=build-fuzz/fuzz_$t.log
  rc=0
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    "build-fuzz/bin/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="build-fuzz/artifacts/$t/" "$work" >"$log" 2>&1 || rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  echo "fuzz: $t: ${runs:-?} inputs in ${seconds} s, exit $rc"
  if ((rc != 0)) || ls "build-fuzz/artifacts/$t"/* >/dev/null 2>&1; then
    tail -n 40 "$log" >&2
    echo "fuzz: $t failed (log $log, inputs in build-fuzz/artifacts/$t/)" >&2
    exit 1
  fi
done
