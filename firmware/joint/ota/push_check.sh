#!/usr/bin/env bash
# Run by image_check.cmake: the joint app's real Cortex-M0+ image (its size and layout, packed as
# 1.1.0) installed over the air on the emulated robot, over the bus and over WiFi, each board
# rebooted into it and its self-test passed (the emulated board runs its host build whatever
# its slot holds: the image's bytes are what is sent, written, checked and swapped).
# usage: push_check.sh BIN_DIR OUT_DIR
set -euo pipefail
bin=$1
cd "$2"
export PATH=$bin:$PATH
"$bin/ota-push" pack joint.bin --board joint --version 1.1.0 -o joint-1.1.0.rigimg
"$bin/sim-run" wheel-leg --serve robot --pace none --idle-exit 10 -o served.csv 2> serve.log &
robot=$!
trap 'kill $robot 2> /dev/null; wait $robot 2> /dev/null' EXIT
trap 'echo "push_check.sh: failed; what ota-push and the robot said:" >&2; cat bus.txt wifi.txt serve.log >&2 2> /dev/null' ERR
"$bin/bus-send" -p robot --wait-port 10 estop > /dev/null
rm -f ota-push.journal
"$bin/ota-push" -p robot --image joint-1.1.0.rigimg leg1.joint2 > bus.txt
"$bin/ota-push" -p robot --via wifi --image joint-1.1.0.rigimg leg2.joint2 > wifi.txt
"$bin/ota-push" -p robot status leg1.joint2 leg2.joint2 | tee status.txt
test "$(grep -c ' idle *1.1.0 *1.0.0 *passed' status.txt)" -eq 2
