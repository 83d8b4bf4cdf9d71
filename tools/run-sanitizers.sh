#!/usr/bin/env bash
# The test suite under sanitizers (docs/reliability.md), on a fresh Debian 12
# machine as root like run-tests.sh: installs what is missing (the project's
# packages, Fast DDS for the ROS 2 tests, clang 14 and its sanitizer runtime).
#   tools/run-sanitizers.sh [asan|tsan|all]        (default: all)
#   asan  the whole suite, ASan + UBSan            (build-asan/)
#   tsan  the runtime, DDS, deployment and ROS 2 tests under TSan (build-tsan/)
#   SAN_BUILD_ROOT  where the two build folders go (default: the repository)
#   JOBS            parallel build and test jobs (default: number of cores)
# Any finding ends the test that made it (ASan and TSan report and exit
# non-zero, UBSan is built without recovery), so the script fails when ctest
# does. Clang, not GCC: with UBSan its compile is twice as fast, which is
# what fits the whole ASan+UBSan suite in 45 minutes on 2 cores. -O1 keeps
# run time reasonable; line tables give located stack traces at little
# compile cost; NDEBUG as in the Release suite.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mode=${1:-all}
case $mode in asan|tsan|all) ;; *) echo "usage: tools/run-sanitizers.sh [asan|tsan|all]" >&2; exit 2 ;; esac
jobs=${JOBS:-$(nproc)}
build_root=${SAN_BUILD_ROOT:-$root}

IMANAV_EXTRA_PACKAGES="${IMANAV_EXTRA_PACKAGES:-} libfastrtps-dev libfastcdr-dev clang-14 libclang-rt-14-dev" \
  "$root/tools/setup.sh" --packages-only

export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=0:detect_stack_use_after_return=1:strict_init_order=1:check_initialization_order=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:suppressions=$root/tools/tsan-suppressions.txt}

# configure_and_build DIR SANITIZERS TARGET...
configure_and_build() {
  local dir=$1 sanitizers=$2
  shift 2
  cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
    -DIMANAV_SANITIZE="$sanitizers" >/dev/null
  local targets=()
  if (($#)); then targets=(--target "$@"); fi
  cmake --build "$dir" -j "$jobs" "${targets[@]}"
}

status=0
report=()
run_phase() {
  local name=$1 dir=$2 sanitizers=$3 tests=$4
  shift 4
  local start=$SECONDS
  configure_and_build "$dir" "$sanitizers" "$@"
  local built=$SECONDS
  local select=()
  if [ -n "$tests" ]; then select=(-R "$tests"); fi
  local phase_status=0
  ctest --test-dir "$dir" --output-on-failure -j "$jobs" "${select[@]}" || phase_status=$?
  ((phase_status == 0)) || status=1
  report+=("$name: build $((built - start)) s, tests $((SECONDS - built)) s, $( ((phase_status == 0)) && echo passed || echo FAILED)")
}

if [ "$mode" != tsan ]; then
  run_phase "ASan+UBSan, whole suite" "$build_root/build-asan" "address,undefined" ""
fi
if [ "$mode" != asan ]; then
  run_phase "TSan, runtime/DDS/deployment/ROS 2" "$build_root/build-tsan" "thread" '^(runtime|dds|deploy|ros2):' \
    imanav imanav_builtin_plugins test_runtime test_dds test_deploy test_ros2
fi
printf 'imanav sanitizers: %s\n' "${report[@]}"
exit $status
