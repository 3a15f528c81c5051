#!/usr/bin/env bash
# Installs the Debian 12 packages neuroevo needs, only those missing. Usage: scripts/install-deps.sh
# (The Python and Graphviz packages serve the study analysis step, plots and policy-tree drawings; the test suite
# runs that step. `--plots` is accepted for older instructions and changes nothing.)
set -euo pipefail
packages=(build-essential cmake ninja-build pkg-config
          libeigen3-dev libxsimd-dev libtbb-dev libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
          libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev
          clang libclang-rt-14-dev  # clang: the libFuzzer targets (scripts/fuzz.sh)
          python3 python3-numpy python3-scipy python3-matplotlib python3-yaml graphviz  # the study analysis step
          python3-dev pybind11-dev  # the Python package and the Python/Gymnasium task plug-in (python/, plugins/python/)
          libopenmpi-dev openmpi-bin)  # optional for users (NEUROEVO_MPI); the test suite runs the MPI tests
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
sudo=()
if [[ $(id -u) -ne 0 ]]; then sudo=(sudo); fi
echo "install-deps: installing ${missing[*]}"
"${sudo[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
