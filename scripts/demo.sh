#!/usr/bin/env bash
# The main job on the shipped defaults: the Airsat thesis's sine case end to end.
#   reference (gen-trajectory) -> LQI gains from the thesis's weights (lqi-gains)
#   -> simulation with the board's own control code (sim-run) -> plots (log-plot)
# Everything it writes goes to out/ (or the folder given as $1).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh build
bin=build/bin
out=${1:-out}
mkdir -p "$out"

$bin/gen-trajectory sine --a1 0.1 --a2 0.5 --omega 0.1 --t-end 25 \
  --vmax 0.06 --amax 0.002 --dt 0.1 --duration 100 > "$out/ref.csv"
$bin/lqi-gains design airsat-lqi > "$out/gains.json"
$bin/sim-run airsat --gains "$out/gains.json" --summary "$out/summary.json" < "$out/ref.csv" > "$out/run.csv"
$bin/log-plot --xy x,y --xy x_ref,y_ref --title "Airsat sine case: path over its reference" \
  -o "$out/path.svg" "$out/run.csv"
$bin/log-plot --y e_x,e_y --panel e_theta --events state --title "Airsat sine case: tracking errors" \
  -o "$out/errors.svg" "$out/run.csv"

echo "wrote $out/: ref.csv gains.json run.csv summary.json path.svg errors.svg" >&2
cat "$out/summary.json"
