#!/usr/bin/env bash
# Sets up, builds and runs every test through CTest.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
cd "${RINGTOSS_BUILD_DIR:-$root/build}"
exec ctest --output-on-failure --parallel "$(nproc 2>/dev/null || echo 2)"
