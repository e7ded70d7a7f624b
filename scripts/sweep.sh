#!/usr/bin/env bash
# A seed and parameter sweep of sim-run with GNU parallel (sim-run(1), SWEEPS). Every
# combination of the seeds and the --set values runs once: its summary goes to DIR/run-N.json
# and its log to DIR/run-N.csv, N the combination's place in the list (the first list varies
# slowest). Then sim-run summarize writes DIR/sweep.csv, one row per run in that order, its
# varied columns read from the summaries: the same bytes whatever -j.
#
# usage: scripts/sweep.sh [--seeds LIST] [--set DOCUMENT.PATH=V1,V2,...]... [-j N] -o DIR \
#          -- SUBCOMMAND [SIM-RUN OPTIONS AND FILES...]
#   LIST is A..B (the whole numbers A to B) or V1,V2,...; a --set's values are split at commas.
#   -j N runs N at once (default: one per core); sim-run is the one on PATH, or $SIM_RUN.
#   The runs' inputs must be files (no -: every run reads them again).
# example: scripts/sweep.sh --seeds 1..8 --set scenario.events.0.torque_Nm=0.03,0.05 -j 2 \
#            -o sweep -- airsat --gains gains.json --scenario chapter7 ref.csv
set -euo pipefail

usage() {
  echo "usage: sweep.sh [--seeds A..B|V1,V2,...] [--set DOCUMENT.PATH=V1,V2,...]... [-j N] -o DIR -- SUBCOMMAND [ARGS...]" >&2
  exit 2
}
fail() {
  echo "sweep.sh: $*" >&2
  exit 2
}

seeds=() sets=() jobs="" dir=""
while [ $# -gt 0 ]; do
  case "$1" in
    --seeds)
      [ $# -ge 2 ] || usage
      if [[ "$2" =~ ^([0-9]+)\.\.([0-9]+)$ ]]; then
        [ "${BASH_REMATCH[1]}" -le "${BASH_REMATCH[2]}" ] || fail "--seeds $2: expected A..B with A <= B"
        mapfile -t seeds < <(seq "${BASH_REMATCH[1]}" "${BASH_REMATCH[2]}")
      elif [[ "$2" =~ ^[0-9]+(,[0-9]+)*$ ]]; then
        IFS=, read -r -a seeds <<< "$2"
      else
        fail "--seeds $2: expected A..B or whole numbers N,N,..."
      fi
      shift 2 ;;
    --set)
      [ $# -ge 2 ] || usage
      [[ "$2" == *=?* && "${2%%=*}" == *.* ]] || fail "--set $2: expected DOCUMENT.PATH=V1,V2,..."
      sets+=("$2")
      shift 2 ;;
    -j) [ $# -ge 2 ] || usage; [[ "$2" =~ ^[1-9][0-9]*$ ]] || fail "-j $2: expected a whole number >= 1"; jobs=$2; shift 2 ;;
    -o) [ $# -ge 2 ] || usage; dir=$2; shift 2 ;;
    --) shift; break ;;
    -h|--help) sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) fail "$1: unknown option (the run's own options come after --)" ;;
  esac
done
[ -n "$dir" ] || fail "expected -o DIR"
[ $# -ge 1 ] || fail "expected -- SUBCOMMAND [ARGS...] after the sweep's options"
command -v parallel > /dev/null || fail "GNU parallel is not installed (Debian: apt-get install parallel)"
sim_run=${SIM_RUN:-$(command -v sim-run || true)}
[ -n "$sim_run" ] || fail "sim-run is not on PATH (or set SIM_RUN)"
sim_run=$(realpath "$sim_run")
# one input source per varied input, in the order given: seeds first, then each --set
sources=() template=() runs=1
if [ ${#seeds[@]} -gt 0 ]; then
  sources+=(::: "${seeds[@]}")
  template+=(--seed "{1}")
  runs=$((runs * ${#seeds[@]}))
fi
for s in "${sets[@]}"; do
  IFS=, read -r -a values <<< "${s#*=}"
  sources+=(::: "${values[@]}")
  template+=(--set "${s%%=*}={$(( ${#template[@]} / 2 + 1 ))}")
  runs=$((runs * ${#values[@]}))
done
[ ${#sources[@]} -gt 0 ] || fail "nothing to sweep: expected --seeds or --set"

mkdir -p "$dir"
# parallel's own cache in a temporary folder (unless the user has chosen one), not in ~/.parallel
if [ -z "${PARALLEL_HOME:-}" ]; then
  PARALLEL_HOME=$(mktemp -d)
  export PARALLEL_HOME
  trap 'rm -rf "$PARALLEL_HOME"' EXIT
fi

# every run, its output named by its sequence number {#}: the place of its combination
# (the first run that fails stops the sweep: exit 1, an old sweep.csv left as it was)
if ! parallel --will-cite --halt soon,fail=1 ${jobs:+-j "$jobs"} -q \
  "$sim_run" "$@" "${template[@]}" --summary "$dir/run-{#}.json" -o "$dir/run-{#}.csv" "${sources[@]}"; then
  echo "sweep.sh: a run failed (its message is above): no sweep.csv written" >&2
  exit 1
fi

# the table, rows in the order of the combinations, summaries named relative to DIR (so the
# table's provenance line does not depend on where DIR is)
summaries=()
for ((n = 1; n <= runs; n++)); do summaries+=("run-$n.json"); done
(cd "$dir" && "$sim_run" summarize "${summaries[@]}" > sweep.csv.part && mv sweep.csv.part sweep.csv)
