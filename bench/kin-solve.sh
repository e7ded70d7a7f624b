#!/usr/bin/env bash
# kin-solve throughput: 10^6 rows of body twists through `kin-solve` (eqs. (9)-(12) for four legs
# plus the steering logic), side by side with peers that do the same arithmetic on the same file:
# an `mlr put` expression and a numpy script (both without the flip, hold and desaturation).
# Usage: bench/kin-solve.sh [BUILD_DIR] [ROWS]     (default ../build, 1000000)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=$(cd "${1:-$here/../../build}" && pwd)
rows=${2:-1000000}
kin="$build/bin/kin-solve"
model="$here/../share/rig/wheel-leg.json"
py=/usr/bin/python3 # Debian's, which has numpy
[ -x "$kin" ] || { echo "kin-solve: no $kin (build it first)" >&2; exit 2; }
export RIG_SHARE="$here/../share/rig"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# the input: a smooth drive with turns and reversals, t strictly increasing
awk -v n="$rows" 'BEGIN { print "t,v,vn,omega";
  for (i = 0; i < n; i++) printf "%.3f,%.6f,%.6f,%.6f\n", i * 0.001, 0.6 * sin(i * 0.0011), 0.4 * cos(i * 0.0007), 1.2 * sin(i * 0.0003) }' \
  > "$work/twist.csv"

# the peers' leg positions come from the same model file
legs=$("$py" -c 'import json,sys; m=json.load(open(sys.argv[1])); print(" ".join(repr(l[k]) for l in m["legs"] for k in ("x_m", "y_m")))' "$model")
read -r x0 y0 x1 y1 x2 y2 x3 y3 <<< "$legs"

# mlr: eqs. (9)-(12) per leg
expr=""
for l in 0 1 2 3; do
  eval "x=\$x$l; y=\$y$l"
  expr+="vx = \$v - \$omega * ($y); vy = \$vn + \$omega * ($x); \$leg${l}_steer = atan2(vy, vx); \$leg${l}_wheel = sqrt(vx*vx + vy*vy);"
done
printf '%s\n' "$expr" > "$work/legs.mlr"

# numpy: the same, on whole columns
cat > "$work/legs.py" <<PY
import sys
import numpy as np
d = np.loadtxt(sys.stdin, delimiter=",", skiprows=1)
t, v, vn, w = d.T
cols = [t, v, vn, w]
for x, y in [($x0, $y0), ($x1, $y1), ($x2, $y2), ($x3, $y3)]:
    vx = v - w * y
    vy = vn + w * x
    cols += [np.arctan2(vy, vx), np.hypot(vx, vy)]
names = "t,v,vn,omega," + ",".join(f"leg{l}_steer,leg{l}_wheel" for l in range(4))
np.savetxt(sys.stdout, np.column_stack(cols), delimiter=",", fmt="%.17g", header=names, comments="")
PY

# check the peers agree with kin-solve where they compute the same thing (first rows: no flips yet)
head -200 "$work/twist.csv" > "$work/twist.head"
"$kin" "$work/twist.head" | grep -v '^#' | cut -d, -f1-12 > "$work/kin.head"
mlr --csv put -f "$work/legs.mlr" "$work/twist.head" > "$work/mlr.head"
"$py" "$work/legs.py" < "$work/twist.head" > "$work/np.head"
"$py" - "$work/kin.head" "$work/np.head" "$work/mlr.head" <<'PY'
import sys, numpy as np
a = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1)
for peer in sys.argv[2:]:
    b = np.loadtxt(peer, delimiter=",", skiprows=1)
    # kin-solve may reverse a wheel (theta0 + pi, -speed): compare the wheel velocity vectors
    for l in range(4):
        s, w = 4 + 2 * l, 5 + 2 * l
        va = a[:, w] * np.array([np.cos(a[:, s]), np.sin(a[:, s])])
        vb = b[:, w] * np.array([np.cos(b[:, s]), np.sin(b[:, s])])
        if len(a) != len(b) or np.max(np.abs(va - vb)) > 1e-12:
            sys.exit(f"leg {l}: kin-solve and {peer} disagree")
print(f"check: kin-solve, numpy and mlr agree on the first {len(a)} rows' wheel velocities to 1e-12")
PY

echo "rows: $rows ($(du -h "$work/twist.csv" | cut -f1) of CSV)"
cmds=("$kin $work/twist.csv"
      "mlr --csv put -f $work/legs.mlr $work/twist.csv"
      "$py $work/legs.py < $work/twist.csv")
names=("kin-solve" "mlr put" "numpy")
if command -v hyperfine > /dev/null; then
  hyperfine --style basic --warmup 1 --runs "${RUNS:-5}" --output=null --export-json "$work/times.json" \
    -n "${names[0]}" "${cmds[0]}" -n "${names[1]}" "${cmds[1]}" -n "${names[2]}" "${cmds[2]}" > "$work/hyperfine.txt"
else
  # no hyperfine: five runs each with bash's time
  "$py" - "$work/times.json" "${names[@]}" -- "${cmds[@]}" <<'PY'
import json, subprocess, sys, time
out = sys.argv[1]; i = sys.argv.index("--"); names = sys.argv[2:i]; cmds = sys.argv[i + 1:]
res = []
for n, c in zip(names, cmds):
    ts = []
    for _ in range(5):
        t0 = time.perf_counter(); subprocess.run(c, shell=True, check=True, stdout=subprocess.DEVNULL); ts.append(time.perf_counter() - t0)
    res.append({"command": n, "times": ts})
json.dump({"results": res}, open(out, "w"))
PY
fi
"$py" - "$work/times.json" <<'PY'
import json, statistics, sys
r = json.load(open(sys.argv[1]))["results"]
med = {x["command"]: statistics.median(x["times"]) for x in r}
# CPU time (hyperfine's user + system means) says more than wall time on a busy machine
cpu = {x["command"]: x["user"] + x["system"] for x in r if "user" in x}
base = med["kin-solve"]
for name, m in med.items():
    line = f"{name:10s} median {m:7.3f} s"
    if name in cpu: line += f"   (cpu {cpu[name]:7.3f} s)"
    if name != "kin-solve": line += f"   {m / base:6.1f}x kin-solve's time"
    print(line)
print("kin-solve: 10^6 rows under 1 s:", "yes" if base < 1.0 else "NO", f"({base:.3f} s wall, load average {open('/proc/loadavg').read().split()[0]})")
PY
