#!/usr/bin/env bash
# Installs the Debian packages ringtoss needs (only those missing; quiet when all are there),
# then configures and builds into build/. Idempotent. Run as root on Debian 12.
#   scripts/setup.sh            # Release build with tests and benchmarks
#   RINGTOSS_BUILD_DIR=dir ...  # another build folder
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${RINGTOSS_BUILD_DIR:-$root/build}

packages=(
  build-essential cmake pkg-config
  libeigen3-dev liburdfdom-dev liburdfdom-headers-dev libyaml-cpp-dev libedit-dev
  libgtest-dev libgmock-dev libbenchmark-dev libnlopt-cxx-dev libbullet-dev
  liborocos-kdl-dev libkdl-parser-dev libmujoco-dev
  libompl-dev   # transit moves around obstacles (RRTConnect)
  libfcl-dev    # the collision benchmark's peer (tests/bench/collision_bench.cpp)
  librsvg2-dev librsvg2-bin   # the plot tests rasterise SVG with librsvg; rsvg-convert for looking at plots
  libjs-three                 # three.js, inlined into the page by `export replay`
  chromium nodejs             # the browser tests open that page in headless Chromium (tests/browser)
  clang libclang-rt-14-dev    # scripts/sanitize.sh (ASan + UBSan) and the fuzz targets
  parallel                    # trials in shards across cores and machines (README; tests/cli/shards_check.sh)
)

missing=()
for pkg in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$pkg")
  fi
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  if [[ $(id -u) -ne 0 ]]; then
    echo "setup: missing Debian packages; run as root or: apt-get install ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >/dev/null
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DRINGTOSS_WERROR=ON >/dev/null
cmake --build "$build_dir" --parallel "$jobs" -- --no-print-directory >/dev/null ||
  cmake --build "$build_dir" --parallel 1   # on failure, rebuild serially so the first error is readable
