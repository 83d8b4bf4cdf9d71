#!/usr/bin/env bash
# `imanav run --plots` and `imanav plot` (tools/plot_run.py) write every
# figure as a PNG; without Python/matplotlib a clear error (plot) or a
# warning (run --plots).
set -euo pipefail
imanav=$1
work=$2
root=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$work"
"$imanav" run "$root/configs/demo/free-inertial.yaml" --out "$work" --log-level warn --set nodes.sim.params.duration=20 --plots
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
out=$("$imanav" plot "$drive/run")
echo "$out"
for f in trajectory attitude velocity position; do
  test -s "$drive/run/plots/$f.png" || { echo "recorded run: missing $f.png"; exit 1; }
done
echo "$out" | grep -q "trajectory.png" || { echo "recorded run: no trajectory from the solution"; exit 1; }

# Into another folder.
"$imanav" plot "$work" --out "$work/other" >/dev/null
test -s "$work/other/trajectory.png" || { echo "plot --out: missing trajectory.png"; exit 1; }

# expect_fail CODE PATTERN CMD...: CMD exits with CODE and says PATTERN on stderr.
expect_fail() {
  local code=$1 pattern=$2 rc=0
  shift 2
  "$@" >"$work/fail.out" 2>"$work/fail.err" || rc=$?
  [ "$rc" -eq "$code" ] || { echo "$*: exit $rc, expected $code"; cat "$work/fail.err"; exit 1; }
  grep -q "$pattern" "$work/fail.err" || { echo "$*: no '$pattern' in:"; cat "$work/fail.err"; exit 1; }
}
expect_fail 1 "is not a directory" "$imanav" plot "$work/no-such-run"
expect_fail 1 "no error series" "$imanav" plot "$drive"
expect_fail 1 "nowhere/python3: not found.*python3-matplotlib" env IMANAV_PYTHON=/nowhere/python3 "$imanav" plot "$work"
expect_fail 1 "cannot import matplotlib" env IMANAV_PYTHON=/bin/false "$imanav" plot "$work"
expect_fail 2 "requires --out" "$imanav" run "$root/configs/demo/free-inertial.yaml" --plots

# run --plots without matplotlib: the run succeeds, with a warning.
nompl="$work/no-matplotlib"
IMANAV_PYTHON=/bin/false "$imanav" run "$root/configs/demo/free-inertial.yaml" --out "$nompl" --log-level warn \
  --set nodes.sim.params.duration=5 --plots >"$work/warn.out" 2>"$work/warn.err" \
  || { echo "run --plots failed without matplotlib"; cat "$work/warn.err"; exit 1; }
grep -q "plots not written: .*cannot import matplotlib" "$work/warn.err" "$nompl/log.txt" \
  || { echo "run --plots: no warning without matplotlib"; cat "$work/warn.err"; exit 1; }
test -s "$nompl/truth.csv" || { echo "run --plots without matplotlib: no run outputs"; exit 1; }
test ! -e "$nompl/plots" || { echo "run --plots without matplotlib: a plots folder anyway"; exit 1; }
echo "plots ok"
