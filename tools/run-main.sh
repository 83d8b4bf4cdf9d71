#!/usr/bin/env bash
# One command from a fresh Debian 12 machine (as root) to the main job:
# installs missing packages, builds, and runs the paper's comparison (the
# simulated 600 s flight, every pipeline, Table 2) into out/paper.
#   OUT_DIR=...  another output folder;  extra arguments go to `imanav run`
#   (e.g. --runs 20 for the mean and spread over 20 seeds).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export BUILD_DIR=${BUILD_DIR:-$root/build}
# Only the command and the plugins it loads at run time, not the test suite.
"$root/tools/setup.sh" imanav imanav_builtin_plugins
out=${OUT_DIR:-$root/out/paper}
"$BUILD_DIR/bin/imanav" run "$root/configs/paper/compare.yaml" --out "$out" --log-level warn --plots "$@"
echo "imanav: Table 2 above; summary.json, per-pipeline CSVs, error series and plots/ in $out"
