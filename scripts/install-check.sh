#!/usr/bin/env bash
# Installs the build into a scratch prefix, then builds and runs examples/custom_task against
# the installed CMake package, and runs the installed CLI away from the source tree (it must
# find its shipped MJCF and configs under the prefix), and imports the installed Python module.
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
# The installed Python module (when the build has one) finds the installed configs and MJCF.
site=$(find "$scratch/prefix/lib" -maxdepth 3 -type d -name site-packages | head -n 1)
if [ -n "$site" ] && ls "$site"/evodyn*.so > /dev/null 2>&1; then
  (cd "$scratch" && PYTHONPATH="$site" /usr/bin/python3 -c \
    "import evodyn; print('python module:', evodyn.info(evodyn.Config.load('prefix/share/evodyn/configs/walker_quick.toml'))['parameters'], 'parameters')")
fi
echo "install check passed"
