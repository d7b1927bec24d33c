#!/usr/bin/env bash
# Draws the layers and the dependencies the build enforces into docs/figures/architecture.png,
# from CMake's own graph of the targets (graphviz's dot lays it out).
set -euo pipefail
cd "$(dirname "$0")/.."
command -v dot > /dev/null || { echo "architecture-graph: needs graphviz (apt-get install graphviz)" >&2; exit 1; }
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake -S . -B "$scratch/build" -DEVODYN_BUILD_TESTS=OFF -DEVODYN_BUILD_BENCH=OFF --graphviz="$scratch/evodyn.dot" > /dev/null
python3 scripts/architecture-graph.py "$scratch/evodyn.dot" docs/figures/architecture.png
echo "wrote docs/figures/architecture.png"
