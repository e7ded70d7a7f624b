#!/usr/bin/env bash
# Two builds of rig side by side on the rig half of every bench/ job, in one sitting: the runs
# alternate (old, new, old, new, ...) so both see the same machine load, and each job prints both
# medians and their ratio. Use it to show a refactoring did not cost speed: build the parent
# commit in one tree and the change in another, then
#   bash bench/compare-builds.sh OLD_BUILD NEW_BUILD [RUNS]     (RUNS default 11)
# A build is a folder with bin/ (and bench/bench-csv-cat), and share/rig when its models differ
# from the source tree's (a build of an older commit). Each job's outputs are also compared: the
# two builds must give the same bytes, or the timing is of different work.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
old=$(cd "${1:?usage: compare-builds.sh OLD_BUILD NEW_BUILD [RUNS]}" && pwd)
new=$(cd "${2:?usage: compare-builds.sh OLD_BUILD NEW_BUILD [RUNS]}" && pwd)
runs=${3:-11}
export RIG_SHARE="$here/../share/rig"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# the inputs of bench/*.sh, made once by the old build (untimed)
python3 "$here/make-csv.py" 1000000 10 > "$work/rows.csv"
awk -v n=1000000 'BEGIN { print "t,v,vn,omega";
  for (i = 0; i < n; i++) printf "%.3f,%.6f,%.6f,%.6f\n", i * 0.001, 0.6 * sin(i * 0.0011), 0.4 * cos(i * 0.0007), 1.2 * sin(i * 0.0003) }' \
  > "$work/twist.csv"
awk 'BEGIN{print "t,a,b,c"; for(i=0;i<1000000;i++){t=i*0.001;
  printf "%.3f,%.6f,%.6f,%.6f\n", t, sin(t), cos(3*t)+((i%99991)==0?5:0), (0.001*i)%7}}' > "$work/log.csv"
share_of() { if [ -d "$1/share/rig" ]; then echo "$1/share/rig"; else echo "$here/../share/rig"; fi; }
RIG_SHARE=$(share_of "$old") "$old/bin/gen-trajectory" sine --a1 0.1 --a2 0.5 --omega 0.1 --t-end 25 --vmax 0.06 --amax 0.002 \
  --dt 0.1 --duration 100 > "$work/ref.csv"
RIG_SHARE=$(share_of "$old") "$old/bin/lqi-gains" design airsat-lqi > "$work/gains.json"

# name and command, with @ standing for the build folder and OUT for the output file
jobs=(
  "csv-io|@/bench/bench-csv-cat < $work/rows.csv > OUT"
  "gen-trajectory line|@/bin/gen-trajectory line --from 0,0 --to 100,0 --vmax 1 --amax 0.5 --dt 0.000102 > OUT"
  "gen-trajectory sine|@/bin/gen-trajectory sine --dt 0.00007463301741397826 > OUT"
  "lqi-gains design|@/bin/lqi-gains design airsat-lqi > OUT"
  "kin-solve|@/bin/kin-solve < $work/twist.csv > OUT"
  "sim-run airsat|@/bin/sim-run airsat --gains $work/gains.json --dt 0.001 $work/ref.csv > OUT"
  "log-plot|@/bin/log-plot --y a,b,c -o OUT.png $work/log.csv && mv OUT.png OUT"
)

# one timed run of a command, in seconds
timed() {
  local s e
  s=$(date +%s%N)
  bash -c "$1"
  e=$(date +%s%N)
  echo $(((e - s) / 1000)) # microseconds
}
median() { sort -n | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }

printf '%-20s %12s %12s %8s\n' job "old ms" "new ms" new/old
for job in "${jobs[@]}"; do
  name=${job%%|*}
  template=${job#*|}
  cmd_old="RIG_SHARE=$(share_of "$old") ${template//@/$old}"; cmd_old=${cmd_old//OUT/$work/out.old}
  cmd_new="RIG_SHARE=$(share_of "$new") ${template//@/$new}"; cmd_new=${cmd_new//OUT/$work/out.new}
  bash -c "$cmd_old"; bash -c "$cmd_new" # warm-up, and the outputs to compare
  # the provenance line names the program's path: compare what follows it
  if ! cmp -s <(grep -av '^# ' "$work/out.old") <(grep -av '^# ' "$work/out.new"); then
    echo "$name: the two builds' outputs differ" >&2
    exit 1
  fi
  : > "$work/t.old"; : > "$work/t.new"
  for _ in $(seq "$runs"); do
    timed "$cmd_old" >> "$work/t.old"
    timed "$cmd_new" >> "$work/t.new"
  done
  mo=$(median < "$work/t.old"); mn=$(median < "$work/t.new")
  printf '%-20s %12.1f %12.1f %8.3f\n' "$name" "$(echo "$mo / 1000" | bc -l)" "$(echo "$mn / 1000" | bc -l)" \
    "$(echo "$mn / $mo" | bc -l)"
done
echo "medians of $runs alternating runs each; old: $old, new: $new"
