#!/usr/bin/env python3
"""Soak: hours of flight replayed as fast as it goes (docs/reliability.md).

Runs the paper pipeline (5 IMUs, the three layers as separate nodes, UKF
everywhere) over configs/motion/racetrack-10h.yaml in one process and
samples the process's resident memory every 0.1 s. Checks:

  * the run ends normally and its outputs are complete: one solution per
    IMU epoch, strictly in time order, up to the last epoch, and a
    summary.json with that many samples;
  * memory does not grow: the RSS at the end is within --rss-tolerance
    (5 %) of the RSS after the first minute of wall time.

  tools/soak.py [--hours 10] [--build build] [--out DIR] [--graph FILE]

Prints the RSS series every --report seconds and a verdict; exits 1 if a
check fails. The solution CSV (about 1 GB for 10 hours) is deleted after
it is checked unless --keep.
"""
import argparse
import json
import os
import subprocess
import sys
import time

from process_memory import rss_kb

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def check_csv(path, expected_rows, last_t):
    """Problems of the solution CSV: row count, time order, last epoch."""
    problems = []
    rows, previous, last = 0, -1.0, None
    with open(path) as f:
        header = f.readline().strip().split(",")
        t_col = header.index("t_s")
        for line in f:
            t = float(line.split(",", t_col + 1)[t_col])
            if t <= previous:
                problems.append(f"row {rows + 2}: t {t} not after {previous}")
                break
            previous, last = t, t
            rows += 1
    if rows != expected_rows:
        problems.append(f"{rows} solutions, expected {expected_rows}")
    if last is None or abs(last - last_t) > 1e-6:
        problems.append(f"last solution at {last} s, expected {last_t} s")
    return problems, rows


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--hours", type=float, default=10.0)
    p.add_argument("--build", default=os.path.join(ROOT, "build"))
    p.add_argument("--out", default="/tmp/imanav-soak")
    p.add_argument("--graph", default=os.path.join(ROOT, "configs/paper/three_layer.yaml"))
    p.add_argument("--motion", default=os.path.join(ROOT, "configs/motion/racetrack-10h.yaml"))
    p.add_argument("--rss-tolerance", type=float, default=0.05)
    p.add_argument("--first", type=float, default=60.0, help="seconds of wall time to the reference RSS")
    p.add_argument("--report", type=float, default=30.0, help="seconds between RSS lines")
    p.add_argument("--keep", action="store_true", help="keep the solution CSV")
    args = p.parse_args()
    imanav = os.path.join(args.build, "bin", "imanav")
    if not os.access(imanav, os.X_OK):
        sys.exit(f"soak: {imanav} not built (cmake --build {args.build})")
    duration = args.hours * 3600.0
    subprocess.run(["rm", "-rf", args.out], check=True)
    cmd = [imanav, "run", args.graph, "--out", args.out, "--log-level", "warn",
           "--set", f"vars.duration={duration:g}", "--set", f"nodes.sim.params.motion={args.motion}",
           "--set", "nodes.metrics.params.series=false"]
    print(f"soak: {args.hours:g} h of flight ({int(duration * 100)} IMU epochs at 100 Hz), 5 IMUs, as fast as it goes")
    sys.stdout.flush()
    os.makedirs(args.out, exist_ok=True)
    log = open(os.path.join(args.out, "soak-run.log"), "w")
    start = time.monotonic()
    run = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
    first, last, peak, next_report = None, 0, 0, args.report
    while run.poll() is None:
        now = time.monotonic() - start
        kb = rss_kb(run.pid)
        if kb:
            last, peak = kb, max(peak, kb)
        if first is None and now >= args.first:
            first = last
            print(f"  {now:7.1f} s wall: RSS {last / 1024:.1f} MB (reference)")
        elif now >= next_report:
            print(f"  {now:7.1f} s wall: RSS {last / 1024:.1f} MB")
            next_report += args.report
        sys.stdout.flush()
        time.sleep(0.1)
    wall = time.monotonic() - start
    problems = []
    if run.returncode != 0:
        problems.append(f"imanav exit {run.returncode} (see {args.out}/soak-run.log)")
    if first is None:
        problems.append(f"the run took {wall:.0f} s, less than the {args.first:g} s to the reference RSS")
    csv = os.path.join(args.out, "three_layer.csv")
    rows = 0
    if os.path.exists(csv):
        csv_problems, rows = check_csv(csv, int(round(duration * 100)), duration)
        problems += csv_problems
        if not args.keep:
            os.remove(csv)
    else:
        problems.append("no three_layer.csv")
    try:
        with open(os.path.join(args.out, "summary.json")) as f:
            samples = json.load(f)["pipelines"]["three_layer"]["samples"]
        if samples != rows:
            problems.append(f"summary.json counts {samples} samples, the CSV has {rows}")
    except (OSError, ValueError, KeyError) as e:
        problems.append(f"summary.json: {e}")
    growth = (last - first) / first if first else float("nan")
    if first and growth > args.rss_tolerance:
        problems.append(f"RSS grew {100 * growth:.1f} % (more than {100 * args.rss_tolerance:g} %)")
    print(f"soak: {wall:.1f} s wall ({duration / wall:.0f}x real time), {rows} solutions; "
          f"RSS after {args.first:g} s {first / 1024 if first else 0:.1f} MB, at the end {last / 1024:.1f} MB "
          f"({100 * growth:+.2f} %), peak {peak / 1024:.1f} MB")
    print("soak: " + ("passed" if not problems else "FAILED: " + "; ".join(problems)))
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
