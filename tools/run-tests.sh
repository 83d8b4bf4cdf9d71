#!/usr/bin/env bash
# One command from a fresh Debian 12 machine (as root) to the full test suite:
# installs missing packages, builds, runs every test under ctest. Fast DDS
# (libfastrtps-dev, libfastcdr-dev) is installed too: the ROS 2 interop tests
# against it (docs/ros2.md) are built only when it is found.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export BUILD_DIR=${BUILD_DIR:-$root/build}
export IMANAV_EXTRA_PACKAGES="${IMANAV_EXTRA_PACKAGES:-} libfastrtps-dev libfastcdr-dev"
"$root/tools/setup.sh"
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "${JOBS:-$(nproc)}" "$@"
