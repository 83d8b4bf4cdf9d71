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
echo "plots ok"
