#!/usr/bin/env bash
# Thesis 7.2.2: the chapter7 push on a 120 s zero-heading hold with four gain sets, and
# the figures that must not move (the sine case, the 30-degree rotation, the cut-off). Prints the
# table of bench/chapter7.md. Not a timing: a fidelity check against the thesis's figures.
# Usage: bench/chapter7.sh [BUILD_DIR] [MODEL]   (default ../build, airsat; MODEL may be a path,
# e.g. a copy of share/rig/airsat.json with board.wheel_integrates_ramped_speed false)
set -euo pipefail
source "$(dirname "$0")/setup.sh" "${1:-../build}"
model=${2:-airsat}
bin=$build/bin
need "$bin/sim-run" "$bin/gen-trajectory" "$bin/lqi-gains"
"$bin/gen-trajectory" hold --duration 120 > "$work/hold.csv"
# Table 7.1's Bryson weights: Q = 1/eps^2, R = 1/max^2; epsilon_theta 1 rad (as printed) or 1 degree
table71() {
  printf '{"schema": "rig.design/1", "name": "airsat-table-7.1", "plant": "airsat", "integrate": ["x", "y", "theta"],
  "weights": {"Q": [625, 625, %s, 62500, 62500, 100, 625, 625, 0.0001], "R_max": [0.16, 0.16, 0.15]}, "dt": null, "integral_scale": 1}' "$1"
}
table71 1 > "$work/t71-rad.json"
table71 3282.806350011744 > "$work/t71-deg.json"
"$bin/lqi-gains" design airsat-lqi > "$work/A.json"
"$bin/lqi-gains" design airsat-lqi --integral-scale 1e-4 > "$work/A4.json"
"$bin/lqi-gains" design airsat-lqi-hold > "$work/H.json"
"$bin/lqi-gains" design airsat-lqi-hold --integral-scale 1e-4 > "$work/H4.json"
"$bin/lqi-gains" design "$work/t71-rad.json" > "$work/T.json"
"$bin/lqi-gains" design "$work/t71-deg.json" > "$work/Td.json"
# the figures of one log: cycle before the push, heading from 30 s after it to the end
figures() {
  python3 - "$1" <<'PY'
import csv, math, sys
rows = [r for r in csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith('#')) if r['state'] == '2']
push0, push1 = 20.0, 20.5  # share/rig/scenarios/chapter7.json
def win(col, a, b):
    v = [abs(float(r[col])) for r in rows if a <= float(r['t']) < b]
    return sum(v) / len(v), max(v)
_, cyc = win('omega', 8, push0)
_, cyc_after = win('omega', push1 + 30, 1e9)
mean, peak = win('e_theta', push1 + 30, 1e9)
print(f"| {cyc:.4f} | {math.degrees(mean):.2f} | {math.degrees(peak):.2f} | {cyc_after:.4f} |")
PY
}
echo "| gains | cycle before, rad/s | mean abs heading after, deg | max, deg | peak omega after, rad/s |"
echo "|---|---|---|---|---|"
for g in "H:Appendix A zero hold, as solved" "H4:Appendix A zero hold, integral x 1e-4" \
  "A:Appendix A trajectories, as solved" "A4:Appendix A trajectories, integral x 1e-4" "T:Table 7.1, eps_theta 1 rad" "Td:Table 7.1, eps_theta 1 deg"; do
  "$bin/sim-run" airsat --model "$model" --gains "$work/${g%%:*}.json" --scenario chapter7 < "$work/hold.csv" > "$work/run.csv"
  printf '| %s ' "${g#*:}"; figures "$work/run.csv"
done
# the figures that must not move
"$bin/gen-trajectory" sine --a1 0.1 --a2 0.5 --omega 0.1 --t-end 25 --vmax 0.06 --amax 0.002 --dt 0.1 --duration 100 > "$work/sine.csv"
"$bin/sim-run" airsat --model "$model" --gains "$work/A.json" --summary "$work/s.json" < "$work/sine.csv" > /dev/null
python3 -c "import json,sys; print('sine case (4.2.5), Appendix A: max position error %.2f mm (thesis margin 5 mm)' % (1e3*json.load(open(sys.argv[1]))['position_error_m']['max']))" "$work/s.json"
"$bin/gen-trajectory" rotate --angle 0.5235987755982988 --omega-max 0.075 --alpha-max 0.015 --duration 60 > "$work/rot.csv"
"$bin/sim-run" airsat --model "$model" --gains "$work/T.json" --scenario chapter4-model --summary "$work/s.json" < "$work/rot.csv" > /dev/null
python3 -c "import json,sys,math; print('30-degree rotation (7.2.1), Table 7.1: max heading error %.3f deg (margin 1 deg)' % math.degrees(json.load(open(sys.argv[1]))['heading_error_rad']['max']))" "$work/s.json"
"$bin/gen-trajectory" hold --duration 60 > "$work/hold60.csv"
"$bin/sim-run" airsat --model "$model" --gains "$work/A.json" --scenario chapter7-cutoff < "$work/hold60.csv" > "$work/cut.csv"
python3 - "$work/cut.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith('#')))
w = max(abs(float(r['omega'])) for r in rows if float(r['t']) >= 35)
print(f'cut-off (7.2.2), Appendix A: peak omega from 35 s {w:.5f} rad/s (margin 0.005)')
PY
