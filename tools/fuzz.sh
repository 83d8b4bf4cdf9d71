#!/usr/bin/env bash
# Coverage-guided fuzzing of one target with clang's libFuzzer, ASan and
# UBSan (docs/reliability.md).
#   tools/fuzz.sh TARGET SECONDS     TARGET: expression graph_yaml data_readers calibration_session dds_codec
# Builds the target and the libraries it needs, instrumented, in build-fuzz/
# (FUZZ_BUILD_DIR), installs clang and its runtime from Debian when missing
# (the project's own packages come with tools/setup.sh or run-tests.sh),
# and searches from the shipped corpus (tests/fuzz/corpus/TARGET) for
# SECONDS seconds. New inputs go to build-fuzz/corpus/TARGET; a crash is
# written to build-fuzz/findings/TARGET/ and the script exits 1: copy the
# file into tests/fuzz/corpus/TARGET/ once it is fixed, so that ctest
# replays it from then on.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
targets=(expression graph_yaml data_readers calibration_session dds_codec)
if [ $# -ne 2 ] || [[ ! " ${targets[*]} " =~ " $1 " ]] || ! [[ $2 =~ ^[0-9]+$ ]]; then
  echo "usage: tools/fuzz.sh TARGET SECONDS   (TARGET: ${targets[*]})" >&2
  exit 2
fi
target=$1 seconds=$2
build=${FUZZ_BUILD_DIR:-$root/build-fuzz}

missing=()
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "imanav fuzz: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

flags="-O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" -DIMANAV_LIBFUZZER=ON >/dev/null
cmake --build "$build" -j "${JOBS:-$(nproc)}" --target "fuzz_$target"

corpus=$build/corpus/$target findings=$build/findings/$target
mkdir -p "$corpus" "$findings"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
set +e
"$build/fuzz/fuzz_$target" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -max_len=65536 \
  -artifact_prefix="$findings/" "$corpus" "$root/tests/fuzz/corpus/$target"
status=$?
set -e
if [ $status -ne 0 ]; then
  echo "imanav fuzz: $target: finding in $findings (exit $status)" >&2
  exit 1
fi
echo "imanav fuzz: $target: no finding in $seconds s ($(ls "$corpus" | wc -l) inputs in $corpus)"
