#!/usr/bin/env bash
# Installs the reference peers used by bench/ and to make fixtures (never needed to build rig).
set -euo pipefail
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq octave octave-control octave-signal \
  python3-scipy python3-numpy miller gnuplot-nox hyperfine
