#!/usr/bin/env bash
# The chunked OTA push over an emulated UART, in emulated time (bench-ota-line-rate): a 100 kB
# image to one emulated joint board whose flash stalls its CPU as the SAMD21's does (6 ms a row
# erased, 2.5 ms a page written), the host pipelining its chunks (rig/ota/pipelined_push.hpp).
# The target: >= 90 % of the line rate at 115200 baud. Emulated time is deterministic, so one run
# is the figure; the faster bauds show where the board's flash becomes the limit. No peer runs
# here: mcumgr (Go) is not in Debian; the issue's figures for it are quoted in bench/README.md.
# usage: bench/ota-line-rate.sh [BUILD_DIR]   (default: build)
set -euo pipefail
source "$(dirname "$0")/setup.sh" "${1:-build}"
tool="$build/bench/bench-ota-line-rate"
need "$tool"

"$tool" 100000 115200 236 | tee "$work/115200"
share=$(awk '$1 == "share_of_line_rate" {print $2}' "$work/115200")
awk -v s="$share" 'BEGIN { printf "115200 baud: %.1f %% of the line rate (target >= 90 %%): %s\n", 100 * s, (s >= 0.9) ? "met" : "NOT met" }'
for baud in 230400 460800 1000000; do
  "$tool" 100000 $baud 236 | awk -v b=$baud '$1 == "share_of_line_rate" {printf "%7d baud: %.1f %% of the line rate\n", b, 100 * $2}'
done
