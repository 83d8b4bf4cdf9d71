#!/usr/bin/env bash
# End to end: simulate a calibration session, calibrate it, check the JSON
# error report against the documented tolerances, and run a pipeline with
# the estimated calibration file.
set -euo pipefail
imanav=$1
work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"
mkdir -p "$work"
"$imanav" sim --calibration-session --seed 3 --out "$work/session" >/dev/null
"$imanav" calibrate "$work/session" --out "$work/calib.yaml" --truth "$work/session/truth-effective.yaml" > "$work/errors.json"
grep -q "accel_rms" "$work/calib.yaml"
python3 - "$work/errors.json" <<'PY'
import json, sys
e = json.load(open(sys.argv[1]))
limits = {"accel_scale": 2e-4, "accel_nonorth": 1e-4, "accel_bias": 1e-3, "gyro_scale": 2e-4,
          "gyro_nonorth": 2e-4, "gyro_bias": 1e-4, "misalignment": 2e-4}
bad = {k: (e[k], v) for k, v in limits.items() if not e[k] <= v}
print(e)
sys.exit(1 if bad else 0)
PY
"$imanav" run "$root/configs/demo/free-inertial.yaml" --out "$work/run" --log-level warn \
  --set nodes.sim.params.duration=10 --set "nodes.calibrated_0.params.calibration=$work/calib.yaml" >/dev/null
test -s "$work/run/calibrated_0.csv"
# A bare session: no segments, no gravity (normal gravity from the latitude), --out into a missing folder.
cp -r "$work/session" "$work/bare"
python3 - "$work/bare/session.yaml" <<'PY'
import sys
p = sys.argv[1]
lines = open(p).read().split("\n")
out = []
for l in lines:
    if l.startswith("segments:"):
        break
    if not l.startswith("gravity:"):
        out.append(l)
open(p, "w").write("\n".join(out) + "\n")
PY
"$imanav" calibrate "$work/bare" --out "$work/new/folder/calib.yaml" 2> "$work/bare.log"
grep -q "no segments given: found 20 static positions" "$work/bare.log"
grep -q "normal gravity" "$work/bare.log"
test -s "$work/new/folder/calib.yaml"
# An --out folder that cannot be created is refused before the computation.
if "$imanav" calibrate "$work/bare" --out /proc/imanav-no-such/calib.yaml 2> "$work/refused.log"; then exit 1; fi
grep -q "cannot create the folder" "$work/refused.log"
if grep -q "gravity" "$work/refused.log"; then exit 1; fi  # refused before reading the session
# Mixed mountings in raw axes (upside down, turned 90 deg), no segments: the
# rotations are found and the fine parameters match the truth.
python3 - "$root/configs/calibration/paper-table1.yaml" "$work/mixed-truth.yaml" <<'PY'
import sys
mount = {"IMU1": "[0, 0, 180]", "IMU2": "[90, 0, 0]", "IMU3": "[-90, 0, 180]", "IMU4": "[90, 90, 0]"}
out = []
for l in open(sys.argv[1]):
    out.append(l)
    name = l.strip()[len("- name: "):] if l.strip().startswith("- name: ") else None
    if name in mount:
        out.append("    rotation_from_reference: {value: %s, unit: deg}\n" % mount[name])
open(sys.argv[2], "w").write("".join(out))
PY
"$imanav" sim --calibration-session --seed 4 --calibration "$work/mixed-truth.yaml" --out "$work/mixed" >/dev/null
python3 - "$work/mixed/session.yaml" <<'PY'
import sys
p = sys.argv[1]
text = open(p).read()
open(p, "w").write(text[:text.index("segments:")])
PY
"$imanav" calibrate "$work/mixed" --out "$work/mixed-calib.yaml" --truth "$work/mixed/truth-effective.yaml" \
  > "$work/mixed-errors.json" 2> "$work/mixed.log"
grep -q "IMU4: rotation_from_reference \[yaw, pitch, roll\] = \[90, 90, 0\] deg" "$work/mixed.log"
grep -q "rotation_from_reference: {value: \[-90, 0, 180\], unit: deg}" "$work/mixed-calib.yaml"
python3 - "$work/mixed-errors.json" <<'PY'
import json, sys
e = json.load(open(sys.argv[1]))
# No face normals: the rotations are relative to the reference accelerometer, not compared here.
limits = {"accel_scale": 2e-4, "accel_bias": 1e-3, "gyro_scale": 2e-4, "gyro_bias": 1e-4}
bad = {k: (e[k], v) for k, v in limits.items() if not e[k] <= v}
print("mixed mountings, no segments:", e)
sys.exit(1 if bad else 0)
PY
echo "calibration CLI: session -> calibrate -> pipeline ok"
