#!/usr/bin/env bash
# sim-run wheel-leg: Table 7's line tracked to the stop, physics at 1 kHz (RK4), a log row every
# main-board period (40 ms), twelve board apps in the loop; and a 60 s body-twist table for a
# steady figure. Prints the real-time factor and the microseconds per physics step (median over
# runs, CPU time of the whole process: model, the two joint LQI designs and the log included). Then Table 8's
# figures, aligned and from heading 0. No peer yet (the MuJoCo model of the same robot is not
# written). Usage: bench/wheel-leg.sh [BUILD_DIR]   (default ../build)
set -euo pipefail
source "$(dirname "$0")/setup.sh" "${1:-../build}"
bin=$build/bin/sim-run
need "$bin"
printf 't,v,vn,omega\n0,0.3,0.1,0.2\n60,0.3,0.1,0.2\n' > "$work/twist.csv"

# median CPU time (user + system, s) of 11 runs of a command: on a shared machine the wall
# clock counts the other jobs too
median() {
  local times=()
  for _ in $(seq 11); do
    times+=("$( { /usr/bin/time -f '%U %S' bash -c "$1" ; } 2>&1 | tail -n 1 | awk '{print $1 + $2}')")
  done
  printf '%s\n' "${times[@]}" | sort -g | sed -n 6p
}
# simulated time (s) of a run's summary
simulated() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['duration_s'])" "$1"; }

echo "| run | simulated, s | log rows | CPU, ms (median of 11) | real-time factor | us per physics step |"
echo "|---|---|---|---|---|---|"
for job in "line --path line --from 0,0 --to 4,1" "twist $work/twist.csv"; do
  name=${job%% *}
  args=${job#* }
  cmd="$bin wheel-leg $args -o $work/run.csv --summary $work/s.json"
  wall=$(median "$cmd")
  sim=$(simulated "$work/s.json")
  rows=$(($(grep -vc '^#' "$work/run.csv") - 1))
  python3 -c "
w, s = $wall, $sim
print('| %s | %.3f | %d | %.1f | %.0f | %.2f |' % ('$name', s, $rows, w * 1e3, s / w, w / (s / 1e-3) * 1e6))"
done

echo
echo "| Table 8 | distance mean / max, m | heading mean / max, rad | to target, s (nominal) |"
echo "|---|---|---|---|"
echo "| paper, line | 0.018 / 0.097 | 0.014 / 0.129 | |"
echo "| paper, curve | 0.027 / 0.138 | 0.060 / 0.514 | |"
for run in "line, along it|--path line --from 0,0 --to 4,1" "curve, along it|--path arc --through 0,0 0.75,-0.2077 2,0.5" \
  "line, from heading 0|--path line --from 0,0 --to 4,1 --start-heading 0" \
  "curve, from heading 0|--path arc --through 0,0 0.75,-0.2077 2,0.5 --start-heading 0"; do
  "$bin" wheel-leg ${run#*|} -o "$work/run.csv" --summary "$work/s.json"
  python3 -c "
import json
s = json.load(open('$work/s.json'))
p, h = s['position_error_m'], s['heading_error_rad']
print('| %s | %.4f / %.4f | %.4f / %.4f | %.2f (%.2f) |' % ('${run%%|*}', p['mean'], p['max'], h['mean'], h['max'], s['time_to_target_s'], s['nominal_time_s']))"
done
