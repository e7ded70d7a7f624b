#!/usr/bin/env bash
# The round trip of a binary ping to the emulated wheel-legged robot's main board (sim-run
# wheel-leg --serve) over a pty: rig's client (lib/bus's LinkClient over Boost.Asio) beside a
# pyserial client doing the same exchange (HELLO once, then pings of 4 bytes, framed in Python
# from the wire schema). Unpaced, the emulator runs its 1 ms physics steps back to back and takes
# the host's bytes at each step's start; paced to the wall clock, at the next step's wall time
# (half a millisecond on average), shown for comparison.
# Usage: bench/link-roundtrip.sh [BUILD_DIR] [N]   (default ../build, 10000 exchanges)
set -euo pipefail
source "$(dirname "$0")/setup.sh" "${1:-../build}"
n=${2:-10000}
need "$build/bin/sim-run" "$build/bin/bus-send" "$build/bench/bench-link-roundtrip"
py=/usr/bin/python3
[ -x "$py" ] || py=python3
if ! "$py" -c 'import serial' 2> /dev/null; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get install -y -qq python3-serial >&2
fi

# runs CLIENT... PORT N against a fresh emulated robot at pace $1; prints its "n p50 p99 max"
exchange() {
  local pace=$1
  shift
  "$build/bin/sim-run" wheel-leg --serve "$work/robot" --pace "$pace" --idle-exit 30 -o /dev/null 2> "$work/serve.log" &
  local robot=$!
  for _ in $(seq 200); do [ -e "$work/robot" ] && break; sleep 0.05; done
  local status=0
  "$@" "$work/robot" "$n" || status=$?
  kill $robot
  wait $robot || true
  return $status
}

report() {
  local count p50 p99 max
  read -r count p50 p99 max <<< "$2"
  printf '%-30s %6d pings  p50 %8.1f us  p99 %8.1f us  max %8.1f us\n' "$1" "$count" "$p50" "$p99" "$max"
}
# the schema the Python peer's HELLO must carry, as the main board reports it
"$build/bin/sim-run" wheel-leg --serve "$work/robot" --pace none --idle-exit 5 -o /dev/null 2> "$work/serve.log" &
robot=$!
hash=$("$build/bin/bus-send" -p "$work/robot" --wait-port 10 identity main | sed 's/.*schema //')
kill $robot && wait $robot || true
version=$(sed -n 's/.*schema_version = \([0-9]*\);.*/\1/p' "$here/../firmware/core/rigfw/message_ids.hpp")

rig_client=$build/bench/bench-link-roundtrip
py_client=("$py" "$here/link_roundtrip.py")
py_args() { "${py_client[@]}" "$1" "$2" "$version" "$hash"; }
report "rig lib/bus, unpaced" "$(exchange none "$rig_client")"
report "pyserial, unpaced" "$(exchange none py_args)"
n=$((n / 10 > 100 ? n / 10 : 100))
report "rig lib/bus, paced (real)" "$(exchange real "$rig_client")"
report "pyserial, paced (real)" "$(exchange real py_args)"
