#!/usr/bin/env bash
# Installs the build into a scratch prefix, then builds and runs examples/custom_task against
# the installed CMake package, and runs the installed CLI away from the source tree (it must
# find its shipped MJCF and configs under the prefix).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build" --prefix "$scratch/prefix" > /dev/null
cmake -S examples/custom_task -B "$scratch/example" -DCMAKE_PREFIX_PATH="$scratch/prefix" > /dev/null
cmake --build "$scratch/example" -j"$(nproc)" > /dev/null
"$scratch/example/custom_task" | tail -n 2
(cd "$scratch" && prefix/bin/evodyn info --config prefix/share/evodyn/configs/walker_quick.toml | head -n 4)
echo "install check passed"
