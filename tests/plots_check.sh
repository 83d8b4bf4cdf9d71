#!/usr/bin/env bash
# tools/plot_run.py on a short run writes every figure as a PNG.
set -euo pipefail
imanav=$1
work=$2
root=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$work"
"$imanav" run "$root/configs/demo/free-inertial.yaml" --out "$work" --log-level warn --set nodes.sim.params.duration=20 >/dev/null
/usr/bin/python3 "$root/tools/plot_run.py" "$work"
for f in trajectory east attitude velocity position; do
  test -s "$work/plots/$f.png" || { echo "missing $f.png"; exit 1; }
  head -c 8 "$work/plots/$f.png" | od -An -c | grep -q "P   N   G" || { echo "$f.png is not a PNG"; exit 1; }
done

# A recorded run without truth.csv: the simulated drive in KF-GINS files,
# imported, with two GNSS outages, scored against its reference truth.nav.
drive="$work/drive"
"$imanav" sim-drive --seed 2 --duration 60 --out "$drive" >/dev/null
"$imanav" import kfgins "$drive/kf-gins.yaml" --out "$drive/pipeline.yaml" >/dev/null
cat > "$drive/outages.yaml" <<'YAML'
include: pipeline.yaml
nodes:
  replay: {params: {reference_path: truth.nav}}
  cut: {plugin: gnss_outage, params: {windows: [35, 45, 50, 55]}}
  metrics: {plugin: metrics}
disconnect:
  - replay.gnss -> ins.gnss
connections:
  - replay.gnss -> cut.gnss
  - cut.gnss -> ins.gnss
  - replay.truth -> metrics.truth
  - ins.nav -> metrics.nav
YAML
"$imanav" run "$drive/outages.yaml" --out "$drive/run" --log-level warn >/dev/null
out=$(/usr/bin/python3 "$root/tools/plot_run.py" "$drive/run")
echo "$out"
for f in trajectory attitude velocity position; do
  test -s "$drive/run/plots/$f.png" || { echo "recorded run: missing $f.png"; exit 1; }
done
echo "$out" | grep -q "trajectory.png" || { echo "recorded run: no trajectory from the solution"; exit 1; }
echo "plots ok"
