#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ with clang (ASan+UBSan) into build-fuzz/ and
# runs each for a fixed number of inputs: scripts/fuzz.sh [RUNS [HARNESS...]] (default 20000
# runs of every harness). Seeds: configs/ for config_fuzz, mjcf/ for model_fuzz and body_fuzz,
# fuzz/corpus/<name>/ for the others. What a harness adds to its corpus goes to
# build-fuzz/corpus/<name>/; a crash leaves build-fuzz/crash-* (the input that crashed) and a
# non-zero exit.
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-20000}"
shift $(($# > 0 ? 1 : 0))
bash scripts/install-deps.sh
missing=()
for p in clang-14 libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 -DEVODYN_FUZZ=ON \
  -DEVODYN_BUILD_TESTS=OFF -DEVODYN_BUILD_BENCH=OFF
harnesses=(config_fuzz set_fuzz genome_fuzz checkpoint_fuzz model_fuzz body_fuzz)
(("$#")) && harnesses=("$@")
cmake --build build-fuzz -j"$(nproc)" --target "${harnesses[@]}"
declare -A seeds=([config_fuzz]=configs [set_fuzz]=fuzz/corpus/set [model_fuzz]=mjcf [body_fuzz]=mjcf
                  [genome_fuzz]=fuzz/corpus/genome [checkpoint_fuzz]=fuzz/corpus/checkpoint)
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
for h in "${harnesses[@]}"; do
  mkdir -p "build-fuzz/corpus/$h"
  echo "== $h: $runs runs"
  # -rss_limit_mb: a config may legitimately ask for a large population; 2 GB stays well clear of it.
  (cd build-fuzz && "bin/$h" -runs="$runs" -max_len=65536 -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
    "corpus/$h" "../${seeds[$h]}")
done
