#!/usr/bin/env python3
"""DDS chaos trials of a split graph (docs/reliability.md).

Each trial replays the graph as fast as it goes under `imanav launch
--restart`, and on a seeded schedule SIGKILLs local-filter processes (the
launcher starts them again and they rejoin) or SIGSTOPs them for a while and
SIGCONTs them; a rogue participant (tests/deploy/helpers/dds_rogue) writes
random bytes on the IMU stream and another message type on a local filter's
stream all along. Afterwards every trial is checked against a clean
in-process run of the same graph:

  * the launch ended normally (exit 0) and wrote its summary.json;
  * every epoch of the clean run is accounted for: it has a solution
    (degraded ones carry their IMU count); no epoch has two solutions, and
    no solution is of an epoch the clean run does not have;
  * the rogue's samples were refused and counted by the readers;
  * memory stayed bounded: every process's peak RSS within --rss-ratio of
    the same process's peak in the first, undisturbed trial, plus
    --queue-allowance MB: while a consumer is stopped or lost, the producers
    upstream of it run ahead until their queues (executor.queue_capacity
    messages each) are full, which an undisturbed run, whose local filters
    keep up, never does (docs/reliability.md, "Chaos": measured at queue
    capacity 1024, main 34 -> 60 MB; at capacity 64, 23 -> 33 MB; during an
    8 s stop main's RSS rose 41 -> 53 MB within 2 s and then stayed flat).

  tools/dds-chaos.py [--trials 20] [--seed 1] [--duration 600] [--events 4]
                     [--build build] [--out DIR] [--graph FILE]

Prints one line per trial and a total; exits 1 if a trial fails a check.
"""
import argparse
import json
import os
import random
import re
import signal
import subprocess
import sys
import time

from process_memory import rss_kb

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def pids_of(out):
    try:
        with open(os.path.join(out, "launch.json")) as f:
            return {k: v for k, v in json.load(f)["processes"].items() if v > 0}
    except (OSError, ValueError, KeyError):
        return {}


def count_rows(path):
    try:
        with open(path, "rb") as f:
            return max(0, f.read().count(b"\n") - 1)
    except OSError:
        return 0


def epochs(path):
    """(times as printed, imus_used, flags) of a solution CSV."""
    times, imus = [], []
    with open(path) as f:
        header = f.readline().strip().split(",")
        t_col, imus_col = header.index("t_s"), header.index("imus_used")
        for line in f:
            fields = line.rstrip("\n").split(",")
            times.append(fields[t_col])
            imus.append(int(fields[imus_col]))
    return times, imus


def launch_args(args, out, extra_sets=()):
    sets = [f"vars.duration={args.duration}", "nodes.metrics.params.series=false", *extra_sets]
    cmd = [args.imanav, "launch", args.graph, "--out", out, "--restart", "100", "--log-level", "info"]
    for s in sets:
        cmd += ["--set", s]
    return cmd


def run_trial(args, index, schedule_rng, domain):
    out = os.path.join(args.out, f"trial-{index:02d}")
    subprocess.run(["rm", "-rf", out], check=True)
    os.makedirs(out)
    env = dict(os.environ, IMANAV_DDS_DOMAIN=str(domain))
    rogues = []
    if index > 0:
        for topic, type_, mode, rate in ((f"imanav/{args.graph_topic}/sim/truth", "nav", "garbage", 300),
                                          (f"imanav/{args.graph_topic}/local_1/local", "error_state", "wrong-type", 50)):
            log = open(os.path.join(out, f"rogue-{mode}.log"), "w")
            rogues.append(subprocess.Popen([args.rogue, "--topic", topic, "--type", type_, "--mode", mode, "--rate",
                                            str(rate), "--seconds", "100000", "--seed", str(index)],
                                           stdout=log, stderr=subprocess.STDOUT, env=env))
    launch_log = open(os.path.join(out, "launch.log"), "w")
    started = time.monotonic()
    launch = subprocess.Popen(launch_args(args, out), stdout=launch_log, stderr=subprocess.STDOUT, env=env)
    # The schedule: epochs (solution rows) at which to act, and what to do.
    events = []
    if index > 0:
        total = int(args.duration * 100)
        for _ in range(args.events):
            at = schedule_rng.randint(int(0.05 * total), int(0.9 * total))
            victim = f"lf_{schedule_rng.randint(1, args.imus - 1)}"
            action = schedule_rng.choice(["kill", "stop"])
            pause = round(schedule_rng.uniform(0.2, 3.0), 2)
            events.append((at, victim, action, pause))
        events.sort()
    done_events, peaks, stopped = [], {}, {}
    csv = os.path.join(out, "three_layer.csv")
    while launch.poll() is None:
        pids = pids_of(out)
        for name, pid in pids.items():
            peaks[name] = max(peaks.get(name, 0), rss_kb(pid))
        rows = count_rows(csv) if events or stopped else 0
        now = time.monotonic()
        for victim, (pid, until) in list(stopped.items()):
            if now >= until:
                os.kill(pid, signal.SIGCONT)
                del stopped[victim]
        while events and rows >= events[0][0]:
            at, victim, action, pause = events.pop(0)
            pid = pids.get(victim)
            if not pid or victim in stopped:
                done_events.append(f"{action} {victim} at row {at}: skipped (not running)")
                continue
            if action == "kill":
                os.kill(pid, signal.SIGKILL)
                done_events.append(f"SIGKILL {victim} at row {rows}")
            else:
                os.kill(pid, signal.SIGSTOP)
                stopped[victim] = (pid, now + pause)
                done_events.append(f"SIGSTOP {victim} at row {rows} for {pause} s")
        if time.monotonic() - started > args.timeout:
            launch.send_signal(signal.SIGINT)
            done_events.append("TIMEOUT: launch interrupted")
            launch.wait(60)
            break
        time.sleep(0.05)
    for pid, _ in stopped.values():
        os.kill(pid, signal.SIGCONT)
    wall = time.monotonic() - started
    for r in rogues:
        r.send_signal(signal.SIGTERM)
        r.wait(10)
    return out, launch.returncode, wall, done_events, peaks


def logs_text(out):
    text = ""
    logs = os.path.join(out, "logs")
    for name in sorted(os.listdir(logs)) if os.path.isdir(logs) else []:
        with open(os.path.join(logs, name), errors="replace") as f:
            text += f.read()
    return text


def check_trial(out, rc, reference_times, args):
    problems = []
    if rc != 0:
        problems.append(f"launch exit {rc}")
    if not os.path.exists(os.path.join(out, "summary.json")):
        problems.append("no summary.json")
    try:
        times, imus = epochs(os.path.join(out, "three_layer.csv"))
    except (OSError, ValueError) as e:
        return problems + [f"no solution CSV ({e})"], {}
    seen = set()
    twice = [t for t in times if t in seen or seen.add(t)]
    if twice:
        problems.append(f"{len(twice)} epochs twice (first {twice[0]})")
    if times != sorted(times, key=float):
        problems.append("solutions out of time order")
    reference = set(reference_times)
    foreign = [t for t in times if t not in reference]
    if foreign:
        problems.append(f"{len(foreign)} solutions of epochs the clean run does not have")
    missing = [t for t in reference_times if t not in seen]
    if missing:
        problems.append(f"{len(missing)} epochs without a solution (first {missing[0]})")
    logs = logs_text(out)
    refused = sum(int(n) for n in re.findall(r"producers lost, ([0-9]+) samples refused", logs))
    degraded = sum(1 for n in imus if n < args.imus)
    return problems, {"solutions": len(times), "degraded": degraded, "missing": len(missing), "refused": refused,
                      "min_imus": min(imus) if imus else 0}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--trials", type=int, default=20)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--duration", type=float, default=600.0, help="seconds of flight per trial")
    p.add_argument("--events", type=int, default=4, help="kills and stops per trial")
    p.add_argument("--imus", type=int, default=5)
    p.add_argument("--build", default=os.path.join(ROOT, "build"))
    p.add_argument("--out", default="/tmp/imanav-dds-chaos")
    p.add_argument("--graph", default=os.path.join(ROOT, "configs/paper/three_layer_dds.yaml"))
    p.add_argument("--graph-topic", default="paper_three_layer_dds", help="the graph's name as in its topics")
    p.add_argument("--rss-ratio", type=float, default=1.5)
    p.add_argument("--queue-allowance", type=float, default=32.0,
                   help="MB a process's full queues may hold beyond --rss-ratio (see above)")
    p.add_argument("--timeout", type=float, default=1800.0, help="seconds of wall time per trial")
    args = p.parse_args()
    args.imanav = os.path.join(args.build, "bin", "imanav")
    args.rogue = os.path.join(args.build, "tests", "deploy", "dds_rogue")
    for exe in (args.imanav, args.rogue):
        if not os.access(exe, os.X_OK):
            sys.exit(f"dds-chaos: {exe} not built (cmake --build {args.build})")
    os.makedirs(args.out, exist_ok=True)
    domain = 1 + os.getpid() % 200

    clean = os.path.join(args.out, "clean")
    subprocess.run(["rm", "-rf", clean], check=True)
    # In one process on one thread (the same outputs as every deployment, and fast).
    subprocess.run([args.imanav, "run", args.graph, "--out", clean, "--log-level", "warn", "--set",
                    f"vars.duration={args.duration}", "--set", "nodes.metrics.params.series=false",
                    "--set", "executor.type=deterministic"],
                   check=True, stdout=subprocess.DEVNULL)
    reference_times, _ = epochs(os.path.join(clean, "three_layer.csv"))
    print(f"dds-chaos: {args.trials} trials of {args.duration:g} s of flight, seed {args.seed}; "
          f"clean run: {len(reference_times)} epochs", flush=True)

    schedule = random.Random(args.seed)
    failed, baseline = 0, None
    # Trial 0 is undisturbed: its peaks are the memory baseline.
    for index in range(args.trials + 1):
        out, rc, wall, events, peaks = run_trial(args, index, schedule, domain)
        problems, counts = check_trial(out, rc, reference_times, args)
        if index == 0:
            baseline = peaks
            if counts.get("solutions") != len(reference_times) or counts.get("degraded"):
                problems.append("the undisturbed run differs from the clean run")
        else:
            for name, kb in peaks.items():
                base = baseline.get(name) or baseline.get("lf_1", 0)
                if base and kb > args.rss_ratio * base + args.queue_allowance * 1024:
                    problems.append(f"{name} peak RSS {kb / 1024:.0f} MB > {args.rss_ratio}x {base / 1024:.0f} MB "
                                    f"+ {args.queue_allowance:.0f} MB of queues")
            if counts.get("refused", 0) == 0:
                problems.append("no rogue sample refused")
        peak_text = ", ".join(f"{n} {kb / 1024:.0f}" for n, kb in sorted(peaks.items()))
        status = "ok" if not problems else "FAILED: " + "; ".join(problems)
        label = "undisturbed" if index == 0 else f"trial {index:2d}"
        print(f"{label}: {wall:6.1f} s wall, {counts.get('solutions', 0)} solutions "
              f"({counts.get('degraded', 0)} degraded, fewest IMUs {counts.get('min_imus', 0)}), "
              f"{counts.get('missing', 0)} missing, {counts.get('refused', 0)} rogue samples refused; "
              f"peak RSS MB: {peak_text}; {status}")
        for e in events:
            print(f"    {e}")
        sys.stdout.flush()
        failed += bool(problems)
    print(f"dds-chaos: {args.trials - failed if failed <= args.trials else 0} of {args.trials} trials passed"
          + ("" if failed == 0 else f", {failed} failed (outputs in {args.out})"))
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
