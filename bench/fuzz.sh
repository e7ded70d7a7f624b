#!/usr/bin/env bash
# The fuzz targets (fuzz/) run long, each from its committed corpus plus what earlier long runs
# found: each until N executions (default 10^7) or for SECONDS, one at a time (the machines are
# shared) or JOBS at a time with -j. Prints a table, in the order the targets were named: target,
# executions, executions per second, crashes (and timeouts, out-of-memory), leaks,
# UndefinedBehaviorSanitizer reports, corpus size at the end. A finding stops its target; its
# input is left in BUILD_DIR/fuzz/long/artifacts/ and the log beside it.
# usage: bench/fuzz.sh [-j JOBS] [SECONDS | --runs N] [BUILD_DIR] [TARGET...]
#        (default: -j 1 --runs 10000000 build-asan, every target; the tree of scripts/test.sh, RIG_FUZZ=ON)
set -euo pipefail
limit=(-runs=10000000)
jobs=1
if [ "${1:-}" = "-j" ]; then
  jobs=${2:?-j JOBS}
  [[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: -j takes a count of targets to run at once, not '$jobs'" >&2; exit 2; }
  shift 2
fi
if [ "${1:-}" = "--runs" ]; then
  limit=(-runs="${2:?--runs N}")
  shift 2
elif [[ "${1:-}" =~ ^[0-9]+$ ]]; then
  limit=(-max_total_time="$1")
  shift
fi
source "$(dirname "$0")/setup.sh" "${1:-build-asan}"
shift || true
src=$here/../fuzz
long=$build/fuzz/long
mkdir -p "$long/artifacts"
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for t in "$build"/fuzz/fuzz_*; do targets+=("${t##*/fuzz_}"); done
fi
[ ${#targets[@]} -gt 0 ] || { echo "fuzz.sh: no fuzz targets in $build/fuzz (configure with -DRIG_FUZZ=ON)" >&2; exit 2; }
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

# one target's run; its row of the table goes to $long/NAME.row
run_target() {
  local name=$1 tool=$build/fuzz/fuzz_$1 log=$long/$1.log status=0
  mkdir -p "$long/$name"
  "$tool" "${limit[@]}" -seed=1 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -dict="$src/dict/$name.dict" \
    -artifact_prefix="$long/artifacts/$name-" "$long/$name" "$src/corpus/$name" > "$log" 2>&1 || status=$?
  local execs rate corpus
  execs=$(awk '/^stat::number_of_executed_units:/ {print $2}' "$log" | tail -1)
  rate=$(awk '/^stat::average_exec_per_sec:/ {print $2}' "$log" | tail -1)
  corpus=$(grep -o 'corp: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || true)
  # libFuzzer stops at its first finding: which kind it was
  local crashes=0 leaks=0 ubsan=0
  if [ "$status" -ne 0 ]; then
    if grep -q 'ERROR: LeakSanitizer' "$log"; then leaks=1
    elif grep -q 'runtime error:' "$log"; then ubsan=1
    else crashes=1
    fi
  fi
  printf '%-16s %12s %9s %8s %6s %6s %8s\n' "$name" "${execs:-?}" "${rate:-?}" "$crashes" "$leaks" "$ubsan" "${corpus:-?}" > "$long/$name.row"
}

for name in "${targets[@]}"; do need "$build/fuzz/fuzz_$name"; rm -f "$long/$name.row"; done
started=$(date -u +%Y-%m-%dT%H:%MZ)
running=0
for name in "${targets[@]}"; do
  if [ "$running" -ge "$jobs" ]; then
    wait -n
    running=$((running - 1))
  fi
  run_target "$name" &
  running=$((running + 1))
done
wait
printf '%-16s %12s %9s %8s %6s %6s %8s\n' target executions exec/s crashes leaks ubsan corpus
for name in "${targets[@]}"; do cat "$long/$name.row"; done
echo "started: $started; -j $jobs"
echo "ended: $(date -u +%Y-%m-%dT%H:%MZ); load average: $(cut -d' ' -f1-3 /proc/loadavg); logs: $long"
