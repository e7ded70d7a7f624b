#!/usr/bin/env bash
# Installs what rig needs from Debian's packages (only what is missing), then configures and
# builds it. usage: scripts/setup.sh [BUILD_DIR [CMAKE_ARGS...]]   (default BUILD_DIR: build)
set -euo pipefail
cd "$(dirname "$0")/.."

# the build's dependencies (doc/design.md, Dependencies) and the test tools (clang and its
# sanitizer and libFuzzer runtimes for the sanitizer build)
packages=(cmake make g++ pkg-config libeigen3-dev libcli11-dev libfmt-dev libboost-dev
  doctest-dev nlohmann-json3-dev libcairo2-dev fonts-dejavu-core mandoc dpkg-dev file libmujoco-dev libsodium-dev
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib parallel
  clang libclang-rt-14-dev)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

build=${1:-build}
shift || true
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "$@" >&2
cmake --build "$build" -j "$(nproc)" >&2
