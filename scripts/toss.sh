#!/usr/bin/env bash
# Sets up, builds and runs the main job: scripts/toss.rts on the default scene.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
exec "$root/build/ringtoss" "$root/scenes/ring_toss.yaml" "$root/scripts/toss.rts"
