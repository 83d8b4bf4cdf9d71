#!/usr/bin/env python3
"""Mutation probe of the inputs a user gives imanav (docs/reliability.md).

Takes valid inputs of every family, changes each a little (a field replaced
by an extreme or non-numeric value, a line deleted, duplicated or swapped,
the file truncated, bytes flipped, garbage inserted; for YAML also alias
bombs, deep nesting, huge counts, duplicated keys, bad includes), runs the
Release `imanav` on every case with a time and a memory limit, and sorts
how each ended:

  located    refused with an error that names the file and line
  short      refused: every record is valid but the data are too short for
             what the graph asks (an alignment that needs a moving fix);
             the message says what was seen ("it saw N IMU samples (a-b s)
             and M fixes ...") since no line is wrong
  fine       accepted, and every number written is finite and plausible
  unlocated  refused, but the message names no file:line
  crash      ended by a signal
  hang       still running after --timeout seconds
  memory     ran out of the --memory-mb limit
  silent     accepted, but an output holds a non-finite or absurd number

Families and what runs them:
  yaml         pipeline files of configs/      imanav validate FILE
  dataset      an `imanav sim` dataset folder  configs/recorded/array_three_layer.yaml
  kfgins       an `imanav sim-drive` recording configs/recorded/kfgins.yaml
  csv_rtklib   tests/data/replay IMU CSV + .pos configs/recorded/csv_rtklib.yaml
  calibration  an `imanav sim --calibration-session` folder   imanav calibrate

  tools/mutation-probe.py [--cases yaml=2400,dataset=1600,kfgins=1300,csv_rtklib=1000,calibration=480]
                          [--seed 1] [--jobs 2] [--build build] [--out DIR]

Prints the counts per family and outcome and the first cases of every bad
outcome (their inputs are kept in DIR/cases/); exits 1 if any case crashed,
hung, ran out of memory, was unlocated or silent.
"""
import argparse
import concurrent.futures
import math
import os
import random
import re
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BAD = ("crash", "hang", "memory", "unlocated", "silent")
OUTCOMES = ("located", "short", "fine") + BAD

EXTREMES = ["1e999", "-1e999", "nan", "NaN", "inf", "-inf", "1e308", "-1e308", "1e30", "-1e30", "1e15", "-1e15",
            "1e6", "-1e6", "0", "-0", "", "abc", "1e-320", "99999999999999999999999", "0x10", "1,5", "--1", "+",
            "1e", "١٢", "\x00", "1e300"]
YAML_VALUES = ["1e999", "-1", "0", "1e308", "-1e308", "nan", ".inf", "-.inf", "''", "abc", "[]", "{}", "null", "~",
               "100000000", "4097", "-4097", "2147483648", "1e-300", "true", "'${1e999}'", "'${(((1)))}'",
               "'${imus * 1e308}'", "/dev/zero", "'" + "x" * 5000 + "'", "*undefined_alias", "!!binary AAAA"]


def text_mutation(text, rng):
    """One random change of a text file (CSV, YAML, .pos, .txt)."""
    lines = text.split("\n")
    body = [i for i, l in enumerate(lines) if l.strip() and not l.lstrip().startswith(("#", "%"))]
    op = rng.choice(["field", "field", "field", "field", "delete_line", "duplicate_line", "swap_lines", "truncate",
                     "flip_bytes", "garbage_line", "empty", "long_line", "delete_field", "extra_field", "header"])
    if op == "empty":
        return "", op
    if op == "truncate":
        return text[: rng.randrange(0, max(1, len(text)))], op
    if op == "flip_bytes":
        data = bytearray(text.encode("utf-8", "surrogateescape"))
        for _ in range(rng.randint(1, 8)):
            if data:
                data[rng.randrange(len(data))] = rng.randrange(256)
        return data.decode("utf-8", "surrogateescape"), op
    if not body:
        return text + "\n" + "x" * 100, "append"
    i = rng.choice(body) if op != "header" else body[0]
    if op == "delete_line":
        del lines[i]
    elif op == "duplicate_line":
        lines.insert(i, lines[i])
    elif op == "swap_lines":
        j = min(i + 1, len(lines) - 1)
        lines[i], lines[j] = lines[j], lines[i]
    elif op == "garbage_line":
        lines.insert(i, "".join(chr(rng.randrange(1, 0x250)) for _ in range(rng.randint(1, 80))))
    elif op == "long_line":
        lines[i] = lines[i] + ("," + "1" * 40) * rng.randint(1000, 30000)
    else:
        tokens = re.split(r"([,\s:;]+)", lines[i])
        fields = [k for k, t in enumerate(tokens) if t and not re.fullmatch(r"[,\s:;]+", t)]
        if not fields:
            return "\n".join(lines) + "\nx", "append"
        k = rng.choice(fields)
        if op == "delete_field":
            del tokens[k]
        elif op == "extra_field":
            tokens.insert(k, tokens[k] + ",")
        else:  # field, header
            tokens[k] = rng.choice(EXTREMES)
        lines[i] = "".join(tokens)
    return "\n".join(lines), op


def yaml_mutation(text, rng):
    """A YAML-aware change, or a text one."""
    op = rng.choice(["value", "value", "value", "value", "text", "text", "alias_bomb", "deep_nesting",
                     "duplicate_key", "bad_include", "deep_expression", "count"])
    lines = text.split("\n")
    values = [i for i, l in enumerate(lines) if re.search(r":\s*\S", l) and not l.lstrip().startswith("#")]
    if op == "text" or not values:
        return text_mutation(text, rng)
    if op == "value":
        i = rng.choice(values)
        scalars = list(re.finditer(r"(?<=[:\[,{]\s)([^,\]\}\s#][^,\]\}#]*)", lines[i]))
        if scalars:
            m = rng.choice(scalars)
            lines[i] = lines[i][: m.start()] + rng.choice(YAML_VALUES) + lines[i][m.end():]
        return "\n".join(lines), op
    if op == "alias_bomb":
        bomb = ["bomb0: &b0 [x, x, x, x, x, x, x, x, x, x]"]
        for k in range(1, rng.randint(5, 12)):
            bomb.append(f"bomb{k}: &b{k} [" + ", ".join([f"*b{k - 1}"] * 10) + "]")
        return "\n".join(bomb) + "\n" + text, op
    if op == "deep_nesting":
        depth = rng.choice([1000, 20000, 100000])
        return text + "\nextra: " + "[" * depth + "]" * depth + "\n", op
    if op == "deep_expression":
        depth = rng.choice([1000, 40000, 200000])
        return text + "\nvars: {deep: '${" + "(" * depth + "1" + ")" * depth + "}'}\n", op
    if op == "duplicate_key":
        i = rng.choice(values)
        lines.insert(i, lines[i])
        return "\n".join(lines), op
    if op == "bad_include":
        return "include: " + rng.choice(["/dev/zero", "/proc/self/mem", "/", "missing.yaml", "/dev/urandom"]) + \
            "\n" + text, op
    counts = [i for i in values if re.search(r"count:", lines[i])]
    i = rng.choice(counts or values)
    lines[i] = re.sub(r"(count:\s*)[^,}\s]+", r"\g<1>" + rng.choice(["100000000", "-5", "0", "1e999", "'${1e308}'"]),
                      lines[i])
    return "\n".join(lines), op


class Family:
    def __init__(self, name, seed_dir, files, command, outputs):
        self.name, self.seed_dir, self.files, self.command, self.outputs = name, seed_dir, files, command, outputs


def prepare(args, work):
    """Seed inputs of every family, made by the project itself."""
    imanav = args.imanav
    seeds = os.path.join(work, "seeds")
    shutil.rmtree(seeds, ignore_errors=True)
    os.makedirs(seeds)
    run = lambda *c: subprocess.run(c, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    families = {}

    yaml_files = []
    for sub in ("paper", "demo", "recorded", "bench"):
        d = os.path.join(ROOT, "configs", sub)
        yaml_files += [os.path.join(d, f) for f in sorted(os.listdir(d)) if f.endswith(".yaml")]
    ydir = os.path.join(seeds, "yaml")
    shutil.copytree(os.path.join(ROOT, "configs"), ydir)
    families["yaml"] = Family("yaml", ydir, [os.path.relpath(f, os.path.join(ROOT, "configs")) for f in yaml_files],
                              lambda d, f, o: [imanav, "validate", os.path.join(d, f)], None)

    ds = os.path.join(seeds, "dataset")
    run(imanav, "sim", "--out", os.path.join(ds, "array"), "--imus", "3", "--duration", "20", "--seed", "2")
    shutil.copy(os.path.join(ROOT, "configs/recorded/array_three_layer.yaml"), ds)
    families["dataset"] = Family(
        "dataset", ds, ["array/imu_0.csv", "array/imu_1.csv", "array/imu_2.csv", "array/gnss.csv", "array/meta.yaml"],
        lambda d, f, o: [imanav, "run", os.path.join(d, "array_three_layer.yaml"), "--out", o, "--log-level", "error",
                         "--set", "vars.imus=3"], "csv")

    kf = os.path.join(seeds, "kfgins")
    run(imanav, "sim-drive", "--out", kf, "--duration", "60", "--seed", "2")
    shutil.copy(os.path.join(ROOT, "configs/recorded/kfgins.yaml"), kf)
    families["kfgins"] = Family(
        "kfgins", kf, ["imu.txt", "gnss.txt"],
        lambda d, f, o: [imanav, "run", os.path.join(d, "kfgins.yaml"), "--out", o, "--log-level", "error"], "csv")

    # The same drive as the user's own files: its IMU increments as an IMU
    # CSV described by an options YAML (FRD axes, GPS seconds of week), its
    # fixes as an RTKLIB .pos.
    cr = os.path.join(seeds, "csv_rtklib")
    os.makedirs(cr)
    with open(os.path.join(kf, "gnss.txt")) as f:
        fixes = [l.split() for l in f if l.strip()]
    t0 = float(fixes[0][0])
    with open(os.path.join(cr, "rover.pos"), "w") as f:
        f.write("% made by tools/mutation-probe.py from an imanav sim-drive\n")
        f.write("%  GPST             latitude(deg) longitude(deg)  height(m)   Q  ns   sdn(m)   sde(m)   sdu(m)"
                "  sdne(m)  sdeu(m)  sdun(m) age(s)  ratio\n")
        for x in fixes:
            f.write(f"2086 {float(x[0]):.4f} {float(x[1]):.9f} {float(x[2]):.9f} {float(x[3]):.4f} 1 18 "
                    f"{float(x[4]):.4f} {float(x[5]):.4f} {float(x[6]):.4f} 0.0000 0.0000 0.0000 1.00 999.9\n")
    shutil.copy(os.path.join(kf, "imu.txt"), os.path.join(cr, "imu.txt"))
    with open(os.path.join(cr, "imu.yaml"), "w") as f:
        f.write(f"file: imu.txt\ndelimiter: whitespace\nheader: false\ntime_column: 0\ntime_offset_s: {-t0!r}\n"
                "gyro_unit: rad\naccel_unit: m/s\naxes: [y, x, -z]\nimus:\n  - {index: 0, gyro: [1, 2, 3], "
                "accel: [4, 5, 6]}\nvalidation: {nominal_interval_s: 0.01}\n")
    shutil.copy(os.path.join(ROOT, "configs/recorded/csv_rtklib.yaml"), cr)
    families["csv_rtklib"] = Family(
        "csv_rtklib", cr, ["imu.txt", "imu.yaml", "rover.pos"],
        lambda d, f, o: [imanav, "run", os.path.join(d, "csv_rtklib.yaml"), "--out", o, "--log-level", "error"],
        "csv")

    cal = os.path.join(seeds, "calibration")
    run(imanav, "sim", "--calibration-session", "--seed", "3", "--out", cal)
    cal_files = sorted(f for f in os.listdir(cal) if f.endswith((".csv", ".yaml")) and not f.startswith("truth"))
    families["calibration"] = Family(
        "calibration", cal, cal_files,
        lambda d, f, o: [imanav, "calibrate", d, "--out", os.path.join(o, "calibration.yaml")], "yaml")
    return families


NUMBER = re.compile(rb"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|\b(?:nan|inf|-nan|-inf)\b", re.IGNORECASE)


def silent_garbage(out_dir):
    """What is wrong with the outputs of an accepted case, or None."""
    if not os.path.isdir(out_dir):
        return None
    for root, _, files in os.walk(out_dir):
        for name in files:
            if not name.endswith((".csv", ".yaml", ".json", ".pos", ".nav")) or name == "graph.resolved.yaml":
                continue
            with open(os.path.join(root, name), "rb") as f:
                data = f.read(64 << 20)
            if re.search(rb"\b-?(?:nan|inf)\b", data, re.IGNORECASE):
                return f"{name}: a non-finite value"
            for m in NUMBER.finditer(data):
                try:
                    v = float(m.group())
                except ValueError:
                    continue
                if not math.isfinite(v) or abs(v) > 1e12:
                    return f"{name}: {m.group().decode()}"
    return None


LOCATION = re.compile(r"[\w./@+-]+\.(?:yaml|csv|txt|pos|nav|yml)(?::\d+|, line \d+| line \d+)")


def run_case(args, family, index, seed, work):
    rng = random.Random(f"{seed}-{family.name}-{index}")
    case_dir = os.path.join(work, "run", f"{family.name}-{index:05d}")
    shutil.rmtree(case_dir, ignore_errors=True)
    shutil.copytree(family.seed_dir, case_dir)
    target = rng.choice(family.files)
    path = os.path.join(case_dir, target)
    with open(path, encoding="utf-8", errors="surrogateescape") as f:
        text = f.read()
    mutate = yaml_mutation if target.endswith(".yaml") else text_mutation
    mutated, op = mutate(text, rng)
    with open(path, "w", encoding="utf-8", errors="surrogateescape") as f:
        f.write(mutated)
    out = os.path.join(case_dir, "out")
    cmd = family.command(case_dir, target, out)
    limit = args.memory_mb << 20
    started = time.monotonic()
    env, preexec = None, None
    if args.sanitized:
        # A sanitizer maps terabytes of shadow memory: no address-space
        # limit, its own RSS limit instead; a huge allocation returns null
        # (std::bad_alloc) as it does in the Release build.
        env = dict(os.environ)
        env["ASAN_OPTIONS"] = (env.get("ASAN_OPTIONS", "") +
                               f":hard_rss_limit_mb={args.memory_mb}:allocator_may_return_null=1").lstrip(":")
    else:
        preexec = lambda: __import__("resource").setrlimit(__import__("resource").RLIMIT_AS, (limit, limit))
    try:
        p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=args.timeout, env=env,
                           preexec_fn=preexec)
        rc, err = p.returncode, p.stderr.decode("utf-8", "replace")
    except subprocess.TimeoutExpired:
        rc, err = None, ""
    wall = time.monotonic() - started
    if rc is None:
        outcome, why = "hang", f"still running after {args.timeout:g} s"
    elif rc < 0 or rc >= 128:
        outcome, why = "crash", f"signal {-rc if rc < 0 else rc - 128}"
    elif "rss limit exhausted" in err:
        outcome, why = "memory", "the sanitizer's RSS limit"
    elif "ERROR: AddressSanitizer" in err or "runtime error:" in err:
        outcome, why = "crash", next(l for l in err.splitlines() if "ERROR: AddressSanitizer" in l or "runtime error:" in l)[:300]
    elif rc == 0:
        problem = silent_garbage(out) if family.outputs else None
        outcome, why = ("silent", problem) if problem else ("fine", "")
    elif "out of memory" in err or "bad_alloc" in err:
        outcome, why = "memory", err.strip().splitlines()[-1][:300] if err.strip() else ""
    elif "never completed" in err and "; it saw " in err:
        outcome, why = "short", ""
    elif LOCATION.search(err) or (not mutated.strip() and os.path.basename(target) + ": error" in err):
        # An empty file has no line to name: its name is the location.
        outcome, why = "located", ""
    else:
        outcome, why = "unlocated", (err.strip().splitlines() or [""])[-1][:300]
    if outcome in BAD:
        keep = os.path.join(work, "cases", f"{family.name}-{index:05d}")
        shutil.rmtree(keep, ignore_errors=True)
        shutil.copytree(case_dir, keep, ignore=shutil.ignore_patterns("out"))
    shutil.rmtree(case_dir, ignore_errors=True)
    return family.name, index, target, op, outcome, why, wall


def sanitizer_build(build):
    """True for a build configured with IMANAV_SANITIZE (tools/run-sanitizers.sh)."""
    try:
        with open(os.path.join(build, "CMakeCache.txt")) as f:
            return any(re.match(r"IMANAV_SANITIZE:STRING=\S", line) for line in f)
    except OSError:
        return False


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cases", default="yaml=2400,dataset=1600,kfgins=1300,csv_rtklib=1000,calibration=480")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    p.add_argument("--timeout", type=float, default=30.0)
    p.add_argument("--memory-mb", type=int, default=4096)
    p.add_argument("--build", default=os.path.join(ROOT, "build"))
    p.add_argument("--out", default="/tmp/imanav-mutation-probe")
    args = p.parse_args()
    args.imanav = os.path.join(args.build, "bin", "imanav")
    args.sanitized = sanitizer_build(args.build)
    if not os.access(args.imanav, os.X_OK):
        sys.exit(f"mutation-probe: {args.imanav} not built (cmake --build {args.build})")
    counts = {}
    for item in args.cases.split(","):
        name, n = item.split("=")
        counts[name] = int(n)
    work = os.path.abspath(args.out)
    os.makedirs(work, exist_ok=True)
    shutil.rmtree(os.path.join(work, "cases"), ignore_errors=True)
    families = prepare(args, work)
    unknown = set(counts) - set(families)
    if unknown:
        sys.exit(f"mutation-probe: unknown families {sorted(unknown)} (known: {sorted(families)})")
    started = time.monotonic()
    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        jobs = [pool.submit(run_case, args, families[name], i, args.seed, work)
                for name, n in counts.items() for i in range(n)]
        for job in concurrent.futures.as_completed(jobs):
            results.append(job.result())
    wall = time.monotonic() - started
    print(f"mutation-probe: {len(results)} cases in {wall:.0f} s ({args.jobs} jobs), seed {args.seed}")
    print(f"{'family':<12}" + "".join(f"{o:>10}" for o in OUTCOMES) + f"{'cases':>8}")
    for name in counts:
        row = [r for r in results if r[0] == name]
        print(f"{name:<12}" + "".join(f"{sum(r[4] == o for r in row):>10}" for o in OUTCOMES) + f"{len(row):>8}")
    bad = sorted((r for r in results if r[4] in BAD), key=lambda r: (r[0], r[1]))
    for r in bad[:40]:
        print(f"  {r[4]}: {r[0]} case {r[1]} ({r[2]}, {r[3]}): {r[5]}  [{work}/cases/{r[0]}-{r[1]:05d}]")
    if len(bad) > 40:
        print(f"  ... and {len(bad) - 40} more in {work}/cases")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
