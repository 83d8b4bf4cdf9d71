#!/usr/bin/env bash
# Benchmark of the DDS-deployed paper pipeline beside the in-process runs
# (docs/distributed.md): as fast as it goes (real-time factor) and paced in
# real time at 100 Hz (latency IMU sample due -> fused solution out, p50/p99).
# Not a test. Usage: tools/bench-dds.sh [DURATION_FAST_S] [DURATION_RT_S]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${BUILD_DIR:-$root/build}/bin/imanav
fast=${1:-600}
rt=${2:-60}
out=$(mktemp -d /tmp/imanav-bench-dds-XXXXXX)
export IMANAV_DDS_DOMAIN=${IMANAV_DDS_DOMAIN:-$((1 + $$ % 200))}
common=(--log-level warn --set nodes.metrics.params.series=false)

wall() {  # seconds of wall time of a command
  local t0 t1
  t0=$(date +%s.%N)
  "$@" > /dev/null 2>&1
  t1=$(date +%s.%N)
  python3 -c "print($t1 - $t0)"
}

printf "paper pipeline, 5 IMUs, UKF everywhere, %s s of flight as fast as possible\n" "$fast"
printf "%-44s %10s %12s\n" "deployment" "wall [s]" "real time x"
for row in \
  "one process, deterministic executor|run $root/configs/paper/three_layer.yaml --out $out/det" \
  "one process, threaded executor|run $root/configs/paper/three_layer_dds.yaml --out $out/thr" \
  "5 processes over DDS (local filters apart)|launch $root/configs/paper/three_layer_dds.yaml --out $out/dds"; do
  name=${row%%|*}
  args=${row#*|}
  # shellcheck disable=SC2086
  w=$(wall "$bin" $args --set vars.duration="$fast" "${common[@]}")
  printf "%-44s %10.2f %12.1f\n" "$name" "$w" "$(python3 -c "print($fast / $w)")"
done
cmp -s "$out/det/summary.json" "$out/dds/summary.json" && echo "summary.json: DDS run identical to the in-process run" ||
  echo "summary.json: DDS run DIFFERS from the in-process run"

printf "\nreal time at 100 Hz, %s s: latency from an IMU epoch's due time to its fused solution\n" "$rt"
printf "%-44s %10s %10s %10s\n" "deployment" "p50 [us]" "p99 [us]" "max [us]"
"$bin" run "$root/configs/bench/latency.yaml" --out "$out/lat" --set vars.duration="$rt" "${common[@]}" > /dev/null 2>&1
"$bin" launch "$root/configs/bench/latency_dds.yaml" --out "$out/latdds" --set vars.duration="$rt" "${common[@]}" > /dev/null 2>&1
for row in "one process, threaded executor|$out/lat" "5 processes over DDS|$out/latdds"; do
  name=${row%%|*}
  dir=${row#*|}
  /usr/bin/python3 - "$name" "$dir/latency.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[2]))
print("%-44s %10.0f %10.0f %10.0f" % (sys.argv[1], d["p50_s"] * 1e6, d["p99_s"] * 1e6, d["max_s"] * 1e6))
PY
done
echo "(outputs in $out)"
