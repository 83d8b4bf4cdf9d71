#!/usr/bin/env bash
# Installs the Debian 12 packages imanav needs (only those missing), then
# configures and builds. Used by run-main.sh and run-tests.sh.
#   tools/setup.sh [TARGET...]   builds only these CMake targets (default: all)
#   tools/setup.sh --packages-only   installs the packages, builds nothing
#   BUILD_DIR  build folder (default: build)     BUILD_TYPE  (default: Release)
#   JOBS       parallel build jobs (default: number of cores)
#   IMANAV_EXTRA_PACKAGES  more Debian packages to install (space-separated),
#              e.g. what optional parts need (run-tests.sh: Fast DDS for the
#              ROS 2 interop tests)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
build_type=${BUILD_TYPE:-Release}
jobs=${JOBS:-$(nproc)}

packages=(
  cmake g++ make
  libeigen3-dev libboost-dev libboost-filesystem-dev libyaml-cpp-dev libspdlog-dev
  cyclonedds-dev cyclonedds-tools catch2 libcli11-dev
  python3 python3-matplotlib python3-numpy
)
read -r -a extra <<< "${IMANAV_EXTRA_PACKAGES:-}"
packages+=("${extra[@]}")

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "imanav setup: installing missing Debian packages: ${missing[*]}"
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "imanav setup: run as root (or install sudo) to install: ${missing[*]}" >&2; exit 1; }
    sudo_cmd=(sudo)
  fi
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "imanav setup: all Debian packages present"
fi

if [ "${1:-}" = "--packages-only" ]; then exit 0; fi

cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE="$build_type" >/dev/null
targets=()
if (($#)); then targets=(--target "$@"); fi
cmake --build "$build_dir" -j "$jobs" "${targets[@]}"
echo "imanav setup: built ${*:-everything} in $build_dir"
