#!/usr/bin/env bash
# Builds the unit tests with sanitizers and runs the whole suite: MODE is "address"
# (ASan+UBSan with leak detection, into build-asan/) or "thread" (TSan, into build-tsan/).
set -euo pipefail
cd "$(dirname "$0")/.."
mode="${1:-}"
case "$mode" in
  address) build=build-asan ;;
  thread) build=build-tsan ;;
  *) echo "usage: scripts/sanitize.sh address|thread" >&2; exit 2 ;;
esac
bash scripts/install-deps.sh
# Without MPI: Open MPI's own allocations at MPI_Init and MPI_Finalize read as leaks, and its
# uninstrumented progress engine as races; the release suite runs the MPI tests. Without the
# Python module: an uninstrumented interpreter cannot load a sanitized one.
# -O1 -g1: half the compile time of RelWithDebInfo's -O2 -g under instrumentation (the build, not
# the tests, is most of a sanitizer stage), with the line tables a report's stack needs.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DEVODYN_SANITIZE="$mode" -DEVODYN_BUILD_BENCH=OFF -DEVODYN_MPI=OFF -DEVODYN_PYTHON=OFF
cmake --build "$build" -j"$(nproc)"
# Suppressions (third-party noise only, each with the reason) live in .ci/<sanitizer>.supp.
suppress() { [ -f ".ci/$1.supp" ] && echo ":suppressions=$PWD/.ci/$1.supp" || true; }
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1$(suppress asan)"
export LSAN_OPTIONS="print_suppressions=0$(suppress lsan)"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1$(suppress ubsan)"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1$(suppress tsan)"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
