#!/usr/bin/env bash
# The test command (README, .ci/run): installs what is missing, configures, builds and runs every test three ways:
#   1. the release suite (build/), with MPI: the MPI tests start mpirun (Open MPI) themselves;
#   2. the same suite under AddressSanitizer + UBSan (preset debug, build-debug/), built without MPI and without the
#      Python package (an instrumented extension module cannot load into the uninstrumented python3): the
#      one-process build every user without MPI gets. Seven tests that repeat whole runs for minutes at -O0 (the
#      thread-count and Ctrl-C/SIGTERM repeats, the two generalization goldens, the out-of-tree SDK build) run in
#      the release suite only: shorter tests drive the same code under the sanitizers, and they keep CI near 30 min;
#   3. a short smoke run of each loader fuzzer (preset fuzz, build-fuzz/; scripts/fuzz.sh), FUZZ_SECONDS each (15).
# Set NEUROEVO_TEST_QUICK=1 to run the release suite alone.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
if [[ "${NEUROEVO_TEST_QUICK:-0}" == 1 ]]; then exit 0; fi

echo "== sanitizer suite (AddressSanitizer + UBSan)"
if [[ ! -f build-debug/CMakeCache.txt ]]; then
  cmake --preset debug
fi
cmake --build build-debug -j "$(nproc)"
release_only='^(Runner\.(CtrlCCheckpointsAndTheResumedRunMatches|SigtermCheckpointsLikeCtrlCAndTheResumedRunMatches'
release_only+='|NeatIsIdenticalAtOneAndTwoThreadsAndAfterAResume|SbbIsIdenticalAtOneAndTwoThreadsAndAfterAResume)'
release_only+='|ShippedConfigs/Golden\.OutputsAreTheStoredOnes/quick_acrobot_generalization_(neat|sbb)'
release_only+='|Sdk\.OutOfTreePluginBuildsAndLoads)'
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest --test-dir build-debug --output-on-failure -j "$(nproc)" -E "$release_only"

echo "== fuzz smoke runs"
scripts/fuzz.sh "${FUZZ_SECONDS:-15}"
