#!/usr/bin/env bash
# One command from a fresh Debian 12 machine (as root) to the main job:
# installs missing packages, builds, runs the demo pipeline into out/demo.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export BUILD_DIR=${BUILD_DIR:-$root/build}
"$root/tools/setup.sh"
out=${OUT_DIR:-$root/out/demo}
"$BUILD_DIR/bin/imanav" run "$root/configs/demo/free-inertial.yaml" --out "$out" "$@"
echo "imanav demo: results in $out"
