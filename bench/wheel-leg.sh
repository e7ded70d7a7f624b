#!/usr/bin/env bash
# sim-run wheel-leg: Table 7's line tracked to the stop, physics at 1 kHz (RK4), a log row every
# main-board period (40 ms), twelve board apps in the loop; and a 60 s body-twist table for a
# steady figure. Prints the real-time factor and the microseconds per physics step (median over
# runs, CPU time of the whole process: its start, the model, the two joint LQI designs and the log
# included), and beside them the start-up and the microseconds per step of the loop alone (from a
# run of one held second, 1000 steps: start-up + 1000 steps). Then Table 8's figures, aligned and
# from heading 0. The peer, MuJoCo on the same robot, is bench/wheel-leg-mujoco.sh.
# Usage: bench/wheel-leg.sh [BUILD_DIR]   (default ../build)
set -euo pipefail
source "$(dirname "$0")/setup.sh" "${1:-../build}"
bin=$build/bin/sim-run
need "$bin"
printf 't,v,vn,omega\n0,0.3,0.1,0.2\n60,0.3,0.1,0.2\n' > "$work/twist.csv"
printf 't,v,vn,omega\n0,0,0,0\n' > "$work/still.csv" # one held second: start-up and 1000 steps

# median CPU time (user + system of the program, s, to the microsecond) of 11 runs of a
# command: on a shared machine the wall clock counts the other jobs too
median() {
  python3 - "$1" <<'PY'
import resource, shlex, subprocess, sys
times = []
for _ in range(11):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(shlex.split(sys.argv[1]), check=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    times.append(after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime)
print(sorted(times)[5])
PY
}
still=$(median "$bin wheel-leg $work/still.csv -o $work/run.csv")
# simulated time (s) of a run's summary
simulated() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['duration_s'])" "$1"; }

echo "| run | simulated, s | log rows | CPU, ms (median of 11) | real-time factor | us per physics step | the loop alone: us per step (start-up, ms) |"
echo "|---|---|---|---|---|---|---|"
for job in "line --path line --from 0,0 --to 4,1" "twist $work/twist.csv"; do
  name=${job%% *}
  args=${job#* }
  cmd="$bin wheel-leg $args -o $work/run.csv --summary $work/s.json"
  wall=$(median "$cmd")
  sim=$(simulated "$work/s.json")
  rows=$(($(grep -vc '^#' "$work/run.csv") - 1))
  python3 -c "
w, s, still = $wall, $sim, $still
steps = s / 1e-3
loop = (w - still) / (steps - 1000)
print('| %s | %.3f | %d | %.1f | %.0f | %.2f | %.2f (%.1f) |' % ('$name', s, $rows, w * 1e3, s / w, w / steps * 1e6, loop * 1e6, (still - 1000 * loop) * 1e3))"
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
reached = 'not reached' if s['time_to_target_s'] is None else '%.2f' % s['time_to_target_s']
print('| %s | %.4f / %.4f | %.4f / %.4f | %s (%.2f) |' % ('${run%%|*}', p['mean'], p['max'], h['mean'], h['max'], reached, s['nominal_time_s']))"
done
