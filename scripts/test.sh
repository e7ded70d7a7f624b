#!/usr/bin/env bash
# Sets up, builds and runs the whole suite twice (doc/design.md, Tests): an optimized build (g++),
# then a debug build with clang under AddressSanitizer and UndefinedBehaviorSanitizer, whose tree
# also holds the libFuzzer targets (fuzz/) and their smoke tests, so they cost only their own files.
# usage: scripts/test.sh [--fast]   (--fast: the optimized build only)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

bash scripts/setup.sh build
(cd build && ctest --output-on-failure -j "$jobs")

if [ "${1:-}" != "--fast" ]; then
  # -O1 keeps Eigen-heavy tests quick under the sanitizers; assertions stay on (no NDEBUG);
  # -g1 (line tables: the sanitizers' reports keep file:line) compiles about a fifth faster than -g
  bash scripts/setup.sh build-asan -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-g1 -O1" \
    -DRIG_SANITIZE=ON -DRIG_FUZZ=ON -DRIG_BENCH=OFF
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  (cd build-asan && ctest --output-on-failure -j "$jobs")
fi
