#!/usr/bin/python3
"""Plots of an `imanav run --out DIR` folder, in the manner of the paper's figures.

    tools/plot_run.py RUN_DIR [--out PLOT_DIR]

Reads RUN_DIR/errors/<pipeline>.csv (written by the metrics node) and, if
present, RUN_DIR/truth.csv (nav_writer). A recorded run without truth.csv
(scored against a reference file) plots the solutions' own paths instead,
from the nav_writer CSVs in RUN_DIR, with the epochs no GNSS fix reached for
more than a second (outages) marked. Writes PNGs into PLOT_DIR (default
RUN_DIR/plots):
  trajectory.png   the path in local ENU metres (paper Fig. 3)
  east.png         attitude error about East (~ pitch), east velocity and
                   east position error over time (Figs. 5-7)
  attitude.png     attitude error magnitude, eq. (29) (Fig. 8)
  velocity.png     velocity error magnitude (Figs. 9, 12)
  position.png     horizontal position error (Figs. 10, 11, 13)
Uses Debian's python3-matplotlib (installed by tools/setup.sh).
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

WGS84_A = 6378137.0
WGS84_E2 = 6.69437999014e-3


# Pipelines of compare.yaml that run without GNSS.
UNAIDED = {"single_imu_inertial", "ima_uncompensated"}


def read_columns(path):
    with open(path, newline="") as f:
        rows = csv.reader(f)
        header = next(rows)
        cols = {h: [] for h in header}
        for line_no, row in enumerate(rows, start=2):
            if len(row) != len(header):
                sys.exit(f"{path}:{line_no}: expected {len(header)} columns, got {len(row)}")
            for h, v in zip(header, row):
                cols[h].append(float(v))
    return cols


def enu_of(truth):
    lat0, lon0, h0 = truth["lat_rad"][0], truth["lon_rad"][0], truth["h_m"][0]
    s = math.sin(lat0)
    w = math.sqrt(1 - WGS84_E2 * s * s)
    r_n = WGS84_A / w
    r_m = WGS84_A * (1 - WGS84_E2) / w**3
    east = [(lon - lon0) * (r_n + h0) * math.cos(lat0) for lon in truth["lon_rad"]]
    north = [(lat - lat0) * (r_m + h0) for lat in truth["lat_rad"]]
    up = [h - h0 for h in truth["h_m"]]
    return east, north, up


GNSS_AIDED = 1 << 3  # NavSolution flag kNavGnssAided (framework/include/imanav/runtime/messages.hpp)


def scored(values):
    """True if a series has a finite non-zero value (a channel the reference has)."""
    return any(math.isfinite(v) and v != 0 for v in values)


def outages(solution, min_gap=1.0):
    """Spans [t0, t1] of the solution with no GNSS-aided epoch for more than min_gap s."""
    spans, last = [], None
    for t, f in zip(solution["t_s"], solution["flags"]):
        if int(f) & GNSS_AIDED:
            if last is not None and t - last > min_gap:
                spans.append((last, t))
            last = t
    return spans


def plot_series(series, key, ylabel, title, path, log=False, spans=()):
    """Returns False (and writes nothing) if no pipeline has the channel."""
    if not any(key in cols and scored(cols[key]) for cols in series.values()):
        return False
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for t0, t1 in spans:
        ax.axvspan(t0, t1, color="0.85", linewidth=0)
    for name, cols in series.items():
        if key in cols and scored(cols[key]):
            ax.plot(cols["t_s"], cols[key], label=name, linewidth=0.8)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    if log:
        ax.set_yscale("log")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return True


def solution_files(run_dir):
    """nav_writer CSVs of the run: {name: columns}."""
    out = {}
    for f in sorted(os.listdir(run_dir)):
        path = os.path.join(run_dir, f)
        if not f.endswith(".csv") or f == "truth.csv" or not os.path.isfile(path):
            continue
        with open(path, newline="") as h:
            if not h.readline().startswith("t_s,lat_rad,lon_rad,h_m"):
                continue
        out[os.path.splitext(f)[0]] = read_columns(path)
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run_dir")
    p.add_argument("--out")
    a = p.parse_args()
    err_dir = os.path.join(a.run_dir, "errors")
    if not os.path.isdir(err_dir):
        sys.exit(f"{err_dir}: no error series (run a graph with a metrics node and --out)")
    out = a.out or os.path.join(a.run_dir, "plots")
    os.makedirs(out, exist_ok=True)
    series = {os.path.splitext(f)[0]: read_columns(os.path.join(err_dir, f))
              for f in sorted(os.listdir(err_dir)) if f.endswith(".csv")}
    written = []
    truth_path = os.path.join(a.run_dir, "truth.csv")
    if os.path.exists(truth_path):
        e, n, u = enu_of(read_columns(truth_path))
        fig = plt.figure(figsize=(7, 6))
        ax = fig.add_subplot(projection="3d")
        ax.plot(e, n, u, linewidth=1.0)
        ax.set_xlabel("east [m]")
        ax.set_ylabel("north [m]")
        ax.set_zlabel("up [m]")
        ax.set_title("flight trajectory (truth)")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "trajectory.png"), dpi=120)
        plt.close(fig)
        written.append("trajectory.png")
    solutions = {} if os.path.exists(truth_path) else solution_files(a.run_dir)
    spans = []
    if solutions:
        # A recorded run: the solutions' paths, the stretches without GNSS marked.
        fig, ax = plt.subplots(figsize=(7, 6))
        for name, cols in solutions.items():
            e, n, _ = enu_of(cols)
            ax.plot(e, n, linewidth=1.0, label=name)
            gaps = outages(cols)
            t = cols["t_s"]
            inside = [i for i, ti in enumerate(t) if any(t0 < ti < t1 for t0, t1 in gaps)]
            if inside:
                ax.plot([e[i] for i in inside], [n[i] for i in inside], ".", markersize=1.5, color="red",
                        label=f"{name}: no GNSS fix for > 1 s")
            spans = spans or gaps
        ax.set_xlabel("east [m]")
        ax.set_ylabel("north [m]")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_title("trajectory (the solution; no truth in this run)")
        ax.grid(True, alpha=0.3)
        ax.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(out, "trajectory.png"), dpi=120)
        plt.close(fig)
        written.append("trajectory.png")
    # GNSS-aided pipelines (the paper's Figs. 5-13) apart from the free-inertial
    # baselines, whose errors grow by orders of magnitude more.
    aided = {k: v for k, v in series.items() if k not in UNAIDED}
    unaided = {k: v for k, v in series.items() if k in UNAIDED}
    for name, group, title in (("east.png", aided, "GNSS-aided pipelines"),
                               ("free_inertial.png", unaided, "without GNSS (free inertial)")):
        if not group:
            continue
        fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
        for pipeline, cols in group.items():
            axes[0].plot(cols["t_s"], [math.degrees(v) for v in cols["att_e_rad"]], label=pipeline, linewidth=0.8)
            axes[1].plot(cols["t_s"], cols["vel_e_mps"], label=pipeline, linewidth=0.8)
            axes[2].plot(cols["t_s"], cols["pos_e_m"], label=pipeline, linewidth=0.8)
        for ax, label in zip(axes, ["attitude error about E [deg]", "east velocity error [m/s]", "east position error [m]"]):
            ax.set_ylabel(label)
            ax.grid(True, alpha=0.3)
        axes[0].set_title(title)
        axes[2].set_xlabel("time [s]")
        axes[0].legend()
        fig.tight_layout()
        fig.savefig(os.path.join(out, name), dpi=120)
        plt.close(fig)
        written.append(name)
    skipped = []
    for name, key, ylabel, title in (
            ("attitude.png", "attitude_rad", "attitude error [rad]", "attitude error magnitude, eq. (29)"),
            ("velocity.png", "velocity_mps", "velocity error [m/s]", "velocity error magnitude, eq. (29)"),
            ("position.png", "horizontal_m", "horizontal position error [m]", "horizontal position error")):
        if plot_series(series, key, ylabel, title, os.path.join(out, name), log=True, spans=spans):
            written.append(name)
        else:
            skipped.append(name)
    print(f"plots: {', '.join(written)} in {out}")
    if skipped:
        print(f"not plotted (the reference has no such channel): {', '.join(skipped)}")


if __name__ == "__main__":
    main()
