#!/usr/bin/env bash
# lqi-gains: the Airsat thesis's 9-state LQI design (Appendix A), rig against scipy and Octave.
#   bench/lqi-gains.sh [BUILD_DIR]     (default ../build; builds nothing)
# 1. in-process median of one design (CARE solve, gain, closed-loop poles):
#    bench-lqi-design vs scipy.linalg.solve_continuous_are (+ K, eigvals) vs Octave lqr
# 2. whole program run (hyperfine): lqi-gains design airsat-lqi vs python3 + scipy vs octave-cli;
#    rig-startup (lqi-gains --help) is the cost of starting the process (librig is linked in statically)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-../build}" && pwd)
export RIG_SHARE="$here/../share/rig"
bin="$build/bin"
py=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
[[ -x "$bin/lqi-gains" && -x "$bin/bench-lqi-design" ]] || { echo "lqi-gains.sh: build lqi-gains and bench-lqi-design in $build first" >&2; exit 2; }

# the same problem for the peers: Appendix A lines 1-6, 49, 231-266
cat > "$tmp/peer.py" <<'PY'
import sys, timeit
import numpy as np
from scipy.linalg import solve_continuous_are
m = 9.56; Iz = 1 / 12 * m * (0.349 ** 2 + 0.360 ** 2); C_max = 2 * 54.8e-3
A = np.zeros((9, 9)); A[0:3, 3:6] = np.eye(3); A[6:9, 0:3] = -np.eye(3)
B = np.zeros((9, 3)); B[3, 0] = B[4, 1] = 1 / m; B[5, 2] = 1 / Iz
Q = np.diag([500, 500, 1, 50000, 50000, 5000, 500, 500, 1e-7]); R = np.diag([1 / 1.6 ** 2, 1 / 1.6 ** 2, 1 / C_max ** 2])
def design():
    X = solve_continuous_are(A, B, Q, R)
    K = np.linalg.solve(R, B.T @ X)
    return K, np.linalg.eigvals(A - B @ K)
if len(sys.argv) > 1:
    t = timeit.repeat(design, number=1, repeat=int(sys.argv[1]))
    print("median_us %.2f" % (1e6 * float(np.median(t))))
else:
    print(design()[0][0, 0])
PY
cat > "$tmp/peer.m" <<'OCT'
pkg load control
m = 9.56; Iz = 1/12*m*(0.349^2 + 0.360^2); C_max = 2*54.8e-3;
A = [zeros(3) eye(3) zeros(3); zeros(3, 9); -eye(3) zeros(3, 6)];
B = [zeros(3); diag([1/m 1/m 1/Iz]); zeros(3)];
Q = diag([500 500 1 50000 50000 5000 500 500 1e-7]); R = diag([1/1.6^2 1/1.6^2 1/C_max^2]);
reps = str2num(getenv('REPS'));
if reps > 0
  t = zeros(reps, 1);
  for i = 1:reps, tic; [K, X, P] = lqr(A, B, Q, R); t(i) = toc; end
  printf('median_us %.2f\n', 1e6*median(t));
else
  [K, X, P] = lqr(A, B, Q, R); disp(K(1, 1));
end
OCT

median() { sed -n 's/.*median_us \([0-9.]*\).*/\1/p'; }
echo "== load average: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores (the figures are wall times)"
echo "== in-process: one 9-state LQI design (median)"
rig_out=$("$bin/bench-lqi-design" 3000)
rig_us=$(echo "$rig_out" | median)
rig_min=$(echo "$rig_out" | sed -n "s/.*min_us \([0-9.]*\).*/\1/p")
scipy_us=$($py "$tmp/peer.py" 3000 | median)
octave_us=$(REPS=300 octave-cli -q "$tmp/peer.m" 2>/dev/null | median)
printf '  rig    %9.1f us  (fastest run %.1f us)\n  scipy  %9.1f us  (%.1fx rig)\n  octave %9.1f us  (%.1fx rig)\n' \
  "$rig_us" "$rig_min" "$scipy_us" "$(echo "$scipy_us / $rig_us" | bc -l)" "$octave_us" "$(echo "$octave_us / $rig_us" | bc -l)"

echo "== whole program run (median)"
if command -v hyperfine > /dev/null; then
  hyperfine -N --warmup 3 --runs 30 --export-json "$tmp/h.json" \
    -n rig "$bin/lqi-gains design airsat-lqi" \
    -n rig-startup "$bin/lqi-gains --help" \
    -n scipy "$py $tmp/peer.py" \
    -n octave "env REPS=0 octave-cli -q $tmp/peer.m" > /dev/null 2>&1
  $py - "$tmp/h.json" <<'PY'
import json, sys
r = {x["command"]: x["median"] for x in json.load(open(sys.argv[1]))["results"]}
base = r["rig"]
for k in ("rig", "rig-startup", "scipy", "octave"):
    print("  %-6s %9.2f ms  (%.1fx rig)" % (k, 1e3 * r[k], r[k] / base))
PY
else
  for c in "$bin/lqi-gains design airsat-lqi" "$py $tmp/peer.py"; do
    s=$(date +%s.%N); for i in $(seq 20); do $c > /dev/null; done; e=$(date +%s.%N)
    printf '  %-40s %.2f ms (mean of 20)\n' "${c%% *}" "$(echo "($e - $s) * 50" | bc -l)"
  done
fi
