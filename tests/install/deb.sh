#!/usr/bin/env bash
# The Debian package: `cpack -G DEB` in the build tree, its contents listed by dpkg-deb, then the
# package extracted with dpkg -x and its programs run from there, the source and build trees out
# of reach (RIG_SHARE unset, a scratch folder as the working directory, the share/rig found beside
# the programs, which a changed model in the extracted copy shows).
# usage: tests/install/deb.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
unset RIG_SHARE
(cd "$build" && cpack -G DEB -B "$work/pkg" > "$work/cpack.log")
deb=$(find "$work/pkg" -maxdepth 1 -name 'rig_*.deb')
[ -n "$deb" ] || { echo "deb: cpack made no package" >&2; cat "$work/cpack.log" >&2; exit 1; }
dpkg-deb -c "$deb" | awk '{ print $NF }' | sed 's|^\./||' > "$work/contents"
for f in usr/bin/gen-trajectory usr/bin/lqi-gains usr/bin/kin-solve usr/bin/sim-run usr/bin/log-plot \
  usr/share/man/man1/kin-solve.1 usr/share/man/man1/sim-run.1 usr/share/rig/airsat.json usr/share/rig/wheel-leg.json \
  usr/include/rig/version.hpp usr/include/rig/firmware/core/rigfw/pid.hpp usr/lib/cmake/rig/rigConfig.cmake \
  usr/share/rig/joint-params.json usr/include/rig/firmware/joint/param_layout.hpp usr/include/rig/firmware/joint/joint_link.hpp \
  usr/share/bash-completion/completions/kin-solve usr/share/bash-completion/completions/sim-run; do
  grep -qx "$f" "$work/contents" || { echo "deb: $f is not in the package" >&2; exit 1; }
done
# log-plot's shared libraries, found by dpkg-shlibdeps
dpkg-deb -f "$deb" Depends | grep -q libcairo2 || { echo "deb: Depends does not name libcairo2" >&2; exit 1; }
dpkg -x "$deb" "$work/root"
bin=$work/root/usr/bin
cd "$work"
for p in gen-trajectory lqi-gains kin-solve sim-run log-plot; do "$bin/$p" --version | grep -qx "$p [0-9.]*"; done
# the README's pipeline, from the extracted copy
"$bin/gen-trajectory" sine --vmax 0.06 --amax 0.002 --duration 100 > ref.csv
"$bin/lqi-gains" design airsat-lqi > gains.json
"$bin/sim-run" airsat --gains gains.json --summary summary.json < ref.csv > run.csv
"$bin/log-plot" --xy x,y --xy x_ref,y_ref -o path.svg run.csv
grep -q '"position_error_m"' summary.json
[ -s path.svg ]
# and the data it reads is the extracted copy's: a model changed there changes the answer
printf 't,v,vn,omega\n0,0.5,0,0.2\n' | "$bin/kin-solve" --units motor > legs.csv
sed -i 's/"radius_m": 0.05,/"radius_m": 0.1,/' "$work/root/usr/share/rig/wheel-leg.json"
printf 't,v,vn,omega\n0,0.5,0,0.2\n' | "$bin/kin-solve" --units motor > legs2.csv
if cmp -s legs.csv legs2.csv; then echo "deb: a changed model in the extracted share/rig changed nothing" >&2; exit 1; fi
echo "deb: $(wc -l < "$work/contents") entries; the extracted programs answer and run the README's pipeline"
