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
# Mixed mountings in raw axes (upside down, turned 90 deg, IMU2 at a general
# angle), no segments, a folder holding only imu_k.csv and session.yaml: the
# rotations are found and the fine parameters match the truth.
python3 - "$root/configs/calibration/paper-table1.yaml" "$work/mixed-truth.yaml" <<'PY'
import sys
mount = {"IMU1": "[0, 0, 180]", "IMU2": "[30, 20, 0]", "IMU3": "[-90, 0, 180]", "IMU4": "[90, 90, 0]"}
out = []
for l in open(sys.argv[1]):
    out.append(l)
    name = l.strip()[len("- name: "):] if l.strip().startswith("- name: ") else None
    if name in mount:
        out.append("    rotation_from_reference: {value: %s, unit: deg}\n" % mount[name])
open(sys.argv[2], "w").write("".join(out))
PY
"$imanav" sim --calibration-session --seed 4 --calibration "$work/mixed-truth.yaml" --out "$work/mixed" >/dev/null
mv "$work/mixed/truth-effective.yaml" "$work/mixed-truth-effective.yaml"
rm "$work/mixed"/meta.yaml "$work/mixed"/gnss.csv "$work/mixed"/truth.csv "$work/mixed"/truth.yaml
test "$(ls "$work/mixed" | grep -v '^imu_[0-9]*\.csv$')" = "session.yaml"
python3 - "$work/mixed/session.yaml" <<'PY'
import sys
p = sys.argv[1]
text = open(p).read()
open(p, "w").write(text[:text.index("segments:")])
PY
"$imanav" calibrate "$work/mixed" --out "$work/mixed-calib.yaml" --truth "$work/mixed-truth-effective.yaml" \
  > "$work/mixed-errors.json" 2> "$work/mixed.log"
grep -q "IMU4: rotation_from_reference \[yaw, pitch, roll\] = \[90, 90, 0\] deg" "$work/mixed.log"
grep -q "IMU2: rotation_from_reference \[yaw, pitch, roll\] = \[3[01]\..*(a general rotation" "$work/mixed.log"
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
# The same session with the rotations copied from that calib.yaml into
# session.yaml (IMU3 as a matrix): used as given; a wrong one is an error
# naming the IMU, a reflection a located ConfigError.
cp "$work/mixed/session.yaml" "$work/mixed-session.yaml"
python3 - "$work/mixed-calib.yaml" "$work/mixed/session.yaml" <<'PY'
import sys
names, rot = [], {}
for l in open(sys.argv[1]):
    if l.startswith("  - name: "):
        names.append(l.split(":", 1)[1].strip())
    elif l.strip().startswith("rotation_from_reference:"):
        rot[names[-1]] = l.split(":", 1)[1].split("#")[0].strip()
rot["IMU3"] = "[[0, -1, 0], [-1, 0, 0], [0, 0, -1]]"
with open(sys.argv[2], "a") as o:
    o.write("rotation_from_reference:\n" + "".join("  %s: %s\n" % (n, rot[n]) for n in names))
PY
"$imanav" calibrate "$work/mixed" --out "$work/given-calib.yaml" --truth "$work/mixed-truth-effective.yaml" \
  > "$work/given-errors.json" 2> "$work/given.log"
test "$(grep -c "given in the session (the static data agree within" "$work/given.log")" = 4
grep -q "rotation_from_reference: {value: \[-90, 0, 180\], unit: deg}" "$work/given-calib.yaml"
python3 - "$work/given-errors.json" "$work/mixed-errors.json" <<'PY'
import json, sys
g, d = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
print("mixed mountings given in the session:", g)
sys.exit(0 if all(g[k] <= 1.5 * d[k] + 2e-5 for k in d) else 1)
PY
sed -i 's/^  IMU1: .*/  IMU1: [0, 0, 0]/' "$work/mixed/session.yaml"
if "$imanav" calibrate "$work/mixed" --out "$work/wrong-calib.yaml" 2> "$work/wrong.log"; then exit 1; fi
grep -q "IMU1: the static data contradict the rotation_from_reference given in the session: the measured rotation is 1[78][0-9]\.[0-9] deg" "$work/wrong.log"
sed -i 's/^  IMU1: .*/  IMU1: [[1, 0, 0], [0, 1, 0], [0, 0, -1]]/' "$work/mixed/session.yaml"
if "$imanav" calibrate "$work/mixed" --out "$work/wrong-calib.yaml" 2> "$work/reflection.log"; then exit 1; fi
grep -q "session.yaml:[0-9]*:[0-9]*: .*reflection (determinant -1)" "$work/reflection.log"
cp "$work/mixed-session.yaml" "$work/mixed/session.yaml"
# A plain imanav dataset folder (meta.yaml + imu_k.csv, no session.yaml) with
# the session file given by --session: imu_count and imu_rate from meta.yaml.
mkdir -p "$work/plain"
cp "$work/session"/meta.yaml "$work/session"/imu_*.csv "$work/plain/"
printf 'latitude: 31.29 deg\nreference_imu: 0\n' > "$work/plain-session.yaml"
"$imanav" calibrate "$work/plain" --session "$work/plain-session.yaml" --out "$work/plain-calib.yaml" \
  --truth "$work/session/truth-effective.yaml" > "$work/plain-errors.json" 2> "$work/plain.log"
grep -q "found 20 static positions" "$work/plain.log"
# User CSV files: one wide file in ms, deg/s and g, declared once in an options file (imu_csv:).
mkdir -p "$work/csv"
python3 - "$work/session" "$work/csv" <<'PY'
import math, sys
src, dst = sys.argv[1], sys.argv[2]
files = [open("%s/imu_%d.csv" % (src, k)).read().split("\n")[1:] for k in range(5)]
with open(dst + "/array.csv", "w") as out:
    out.write("time_ms," + ",".join("g%dx,g%dy,g%dz,a%dx,a%dy,a%dz" % ((k,) * 6) for k in range(5)) + "\n")
    for rows in zip(*files):
        if not rows[0]:
            continue
        f = [r.split(",") for r in rows]
        vals = []
        for r in f:
            vals += ["%.12g" % (float(v) * 180 / math.pi) for v in r[1:4]] + ["%.12g" % (float(v) / 9.80665) for v in r[4:7]]
        out.write("%.9f," % (float(f[0][0]) * 1e3) + ",".join(vals) + "\n")
with open(dst + "/imu.yaml", "w") as o:
    o.write("file: array.csv\ntime_column: time_ms\ntime_unit: ms\ngyro_unit: deg/s\naccel_unit: g\nimus:\n")
    for k in range(5):
        o.write("  - {index: %d, gyro: [g%dx, g%dy, g%dz], accel: [a%dx, a%dy, a%dz]}\n" % ((k,) * 7))
with open(dst + "/session.yaml", "w") as o:
    o.write("imu_csv: imu.yaml\nimu_rate: 100 Hz\nlatitude: 31.29 deg\nreference_imu: 0\n")
PY
"$imanav" calibrate "$work/csv" --out "$work/csv-calib.yaml" --truth "$work/session/truth-effective.yaml" \
  > "$work/csv-errors.json" 2> "$work/csv.log"
grep -q "found 20 static positions" "$work/csv.log"
for f in plain-errors csv-errors; do
python3 - "$work/$f.json" "$f" <<'PY'
import json, sys
e = json.load(open(sys.argv[1]))
limits = {"accel_scale": 2e-4, "accel_bias": 1e-3, "gyro_scale": 2e-4, "gyro_bias": 1e-4}
bad = {k: (e[k], v) for k, v in limits.items() if not e[k] <= v}
print(sys.argv[2], e)
sys.exit(1 if bad else 0)
PY
done
echo "calibration CLI: session -> calibrate -> pipeline ok"
