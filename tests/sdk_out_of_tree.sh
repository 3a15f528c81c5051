#!/usr/bin/env bash
# Installs the SDK from BUILD_DIR into a scratch prefix, builds the plug-in in PLUGIN_SRC out of tree against it,
# and loads it into the installed neuroevo. Usage: sdk_out_of_tree.sh BUILD_DIR PLUGIN_SRC
set -euo pipefail
build=$1 src=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build" --prefix "$scratch/prefix" > "$scratch/install.log"
cmake -S "$src" -B "$scratch/plugin" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$scratch/prefix" \
  > "$scratch/configure.log"
cmake --build "$scratch/plugin" > "$scratch/build.log"
out=$("$scratch/prefix/bin/neuroevo" list --plugin "$scratch/plugin/line_walk.so")
echo "$out"
grep -q "^task       line_walk .*\[plug-in .*line_walk.so\]" <<< "$out"
echo "out-of-tree plug-in: 1 passed, 0 failed"
