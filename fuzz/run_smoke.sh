#!/usr/bin/env bash
# One fuzz target's smoke test (CTest fuzz.NAME): every input of its committed corpus, then
# SECONDS of fuzzing from it. Any crash, leak or UndefinedBehaviorSanitizer report fails it; the
# input that caused it is left as BUILD_FUZZ/artifacts/NAME-*.
# usage: run_smoke.sh TARGET FUZZ_SOURCE_DIR NAME BUILD_FUZZ_DIR SECONDS
set -euo pipefail
target=$1 src=$2 name=$3 out=$4 seconds=$5
# new inputs go to a scratch corpus in the build tree, never into the committed one
work=$out/work/$name
mkdir -p "$work" "$out/artifacts"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
exec "$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -dict="$src/dict/$name.dict" -artifact_prefix="$out/artifacts/$name-" "$work" "$src/corpus/$name"
