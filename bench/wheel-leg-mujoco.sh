#!/usr/bin/env bash
# sim-run wheel-leg beside MuJoCo on the same robot: the Table 7 line (0,0)-(4,1) tracked to the
# stop, physics at the model's 1 ms step, a log row every main-board tick, timed by rig; and the
# robot as MJCF (bench-wheel-leg-mujoco writes it from the same model file) stepped as many times
# by MuJoCo's default solver. Prints microseconds per physics step, rig's real-time factor and the
# steps-per-second ratio. Medians of RUNS runs each, alternating; CPU time (rig: user + system
# of the whole process; MuJoCo: of its stepping), as on a shared machine the wall clock counts
# the other jobs too.
# Usage: bench/wheel-leg-mujoco.sh [BUILD_DIR [RUNS]]   (default ../build, 11)
set -euo pipefail
source "$(dirname "$0")/setup.sh" "${1:-../build}"
runs=${2:-11}
sim="$build/bin/sim-run"
mj="$build/bench/bench-wheel-leg-mujoco"
need "$sim" "$mj"

"$sim" wheel-leg --path line --from 0,0 --to 4,1 --summary "$work/summary.json" -o "$work/run.csv"
sim_s=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["duration_s"])' "$work/summary.json")
step_s=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["boards"]["physics_step_s"]["value"])' "$RIG_SHARE/wheel-leg.json")
steps=$(python3 -c "print(round($sim_s / $step_s))")
"$mj" wheel-leg "$steps" "$work/wheel-leg.xml" > /dev/null # the MJCF, kept for a look

median() { sort -n | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }
: > "$work/rig"; : > "$work/mujoco"
for _ in $(seq "$runs"); do
  python3 -c 'import resource, subprocess, sys
cpu = lambda r: r.ru_utime + r.ru_stime
before = cpu(resource.getrusage(resource.RUSAGE_CHILDREN))
subprocess.run(sys.argv[1:], check=True)
print(round((cpu(resource.getrusage(resource.RUSAGE_CHILDREN)) - before) * 1e6))' "$sim" wheel-leg --path line --from 0,0 --to 4,1 -o "$work/run.csv" >> "$work/rig"
  "$mj" wheel-leg "$steps" | awk '{ printf "%d\n", $2 * 1e6 }' >> "$work/mujoco"
done
rig_us=$(median < "$work/rig"); mj_us=$(median < "$work/mujoco")
python3 - "$rig_us" "$mj_us" "$steps" "$sim_s" <<'PY'
import sys
rig, mj, steps, sim_s = float(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
print(f"the line to its stop: {sim_s:.3f} s simulated, {steps} physics steps")
print(f"| simulator | CPU, ms | us per step | steps/s | real-time factor |")
print(f"|---|---|---|---|---|")
print(f"| sim-run wheel-leg (whole program: model, boards, log) | {rig/1e3:.1f} | {rig/steps:.2f} | {steps/rig*1e6:.0f} | {sim_s/rig*1e6:.0f}x |")
print(f"| MuJoCo mj_step (stepping only) | {mj/1e3:.1f} | {mj/steps:.2f} | {steps/mj*1e6:.0f} | {sim_s/mj*1e6:.0f}x |")
print(f"steps-per-second ratio rig/MuJoCo: {mj/rig:.2f}")
PY
