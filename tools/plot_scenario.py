#!/usr/bin/env python3
"""Figures of one scenario run, like the allocation paper's: actuator commands over time,
attitude (measured against commanded), and the 3D path; the known-failure and unaware runs
side by side when both were recorded.

    tools/plot_scenario.py out/SCENARIO            # every run under it (known, unaware, identified, nominal)
    tools/plot_scenario.py out/SCENARIO/known      # one run

Reads the CSVs `vtol-topic record` wrote into <run>/recording/ and writes PNGs into the
scenario folder. Needs numpy and matplotlib (Debian: python3-numpy python3-matplotlib).
"""
import csv
import json
import math
import os
import sys

try:
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:  # the interpreter on PATH may lack them: say which
    sys.exit(f"plot_scenario: missing Python package ({e.name}); install python3-numpy and "
             f"python3-matplotlib and run with the interpreter that has them (e.g. /usr/bin/python3)")

RUN_NAMES = ("known", "unaware", "identified", "nominal")
ACTUATORS = ["rotor FR", "rotor RL", "rotor FL", "rotor RR", "tilt FR", "tilt RL", "tilt FL", "tilt RR",
             "aileron L", "aileron R", "elevator", "rudder"]


def read_topic(run_dir, topic):
    path = os.path.join(run_dir, "recording", f"{topic}.csv")
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        return None
    header = [h.split(" [")[0] for h in rows[0]]
    # A recorder stopped mid-write leaves a short last row: drop it rather than fail on it.
    body = [r for r in rows[1:] if len(r) == len(header)]
    cols = {}
    for i, name in enumerate(header):
        values = [r[i] for r in body]
        try:
            cols[name] = np.array([float(v) for v in values])
        except ValueError:
            cols[name] = np.array(values)  # text column (source ids, pair names, enum names)
    return cols


def time_s(cols):
    return cols["header.stamp_ns"] * 1e-9


def runs_under(path):
    if os.path.isdir(os.path.join(path, "recording")):
        return {os.path.basename(os.path.normpath(path)): path}, os.path.dirname(os.path.normpath(path))
    found = {n: os.path.join(path, n) for n in RUN_NAMES if os.path.isdir(os.path.join(path, n, "recording"))}
    return found, path


GROUPS = (("rotors", "N/s", "N"), ("tilts", "rad/s", "rad"), ("surfaces", "rad/s", "rad"))


def quality_text(run_dir, group):
    """The judge's command quality of one group (summary.json), one line per phase; empty without it."""
    path = os.path.join(run_dir, "summary.json")
    if not os.path.exists(path):
        return ""
    with open(path) as f:
        quality = json.load(f).get("command_quality")
    if not quality:
        return ""
    name, tv_unit, unit = group
    q = quality[name]
    fmt = lambda v: "-" if v is None else f"{v:.3g}"
    return (f"TV pre {fmt(q['pre_failure_tv_per_s'])} / post {fmt(q['post_recovery_tv_per_s'])} {tv_unit}, "
            f"spread {fmt(q['spread'])} {unit}, on limit {fmt(q['on_limit_fraction'])} ({quality['judged_phase']})")


def plot_actuators(runs, out):
    fig, axes = plt.subplots(3, len(runs), figsize=(6 * len(runs), 8), squeeze=False, sharex="col")
    for c, (name, d) in enumerate(runs.items()):
        cmd = read_topic(d, "ActuatorCommand")
        if cmd is None:
            continue
        t = time_s(cmd)
        for i in range(4):
            axes[0][c].plot(t, cmd[f"command[{i}]"], label=ACTUATORS[i])
        for i in range(4, 8):
            axes[1][c].plot(t, np.degrees(cmd[f"command[{i}]"]), label=ACTUATORS[i])
        for i in range(8, 12):
            axes[2][c].plot(t, np.degrees(cmd[f"command[{i}]"]), label=ACTUATORS[i])
        axes[0][c].set_title(f"{name}: actuator commands")
        axes[0][c].set_ylabel("thrust [N]")
        axes[1][c].set_ylabel("tilt [deg]")
        axes[2][c].set_ylabel("surface [deg]")
        axes[2][c].set_xlabel("time [s]")
        for row, group in enumerate(GROUPS):
            text = quality_text(d, group)
            if text:
                axes[row][c].text(0.01, 0.02, text, transform=axes[row][c].transAxes, fontsize=7,
                                  bbox=dict(facecolor="white", alpha=0.7, linewidth=0))
        for a in axes[:, c]:
            a.grid(True, alpha=0.3)
            a.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def plot_attitude(runs, out):
    fig, axes = plt.subplots(3, len(runs), figsize=(6 * len(runs), 8), squeeze=False, sharex="col")
    for c, (name, d) in enumerate(runs.items()):
        state = read_topic(d, "VehicleState")
        setpoint = read_topic(d, "ControlSetpoint")
        if state is None:
            continue
        for i, label in enumerate(("roll", "pitch", "yaw")):
            axes[i][c].plot(time_s(state), np.degrees(state[f"euler_rpy_rad[{i}]"]), label="measured")
            if setpoint is not None:
                axes[i][c].plot(time_s(setpoint), np.degrees(setpoint[f"euler_rpy_rad[{i}]"]), "--", label="commanded")
            axes[i][c].set_ylabel(f"{label} [deg]")
            axes[i][c].grid(True, alpha=0.3)
            axes[i][c].legend(fontsize=7, loc="upper right")
        axes[0][c].set_title(f"{name}: attitude")
        axes[2][c].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def plot_path(runs, out):
    fig = plt.figure(figsize=(7, 6))
    ax = fig.add_subplot(111, projection="3d")
    for name, d in runs.items():
        state = read_topic(d, "VehicleState")
        if state is None:
            continue
        north, east, down = (state[f"position_ned_m[{i}]"] for i in range(3))
        ax.plot(east, north, -down, label=name)
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    ax.set_zlabel("height [m]")
    ax.set_title("path")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main(argv):
    if len(argv) != 2:
        sys.exit(__doc__)
    runs, out_dir = runs_under(argv[1])
    if not runs:
        sys.exit(f"plot_scenario: no recording under {argv[1]} (expected <run>/recording/*.csv)")
    suffix = "" if len(runs) > 1 else "_" + next(iter(runs))
    written = []
    for kind, fn in (("actuators", plot_actuators), ("attitude", plot_attitude), ("path", plot_path)):
        out = os.path.join(out_dir, f"{kind}{suffix}.png")
        fn(runs, out)
        written.append(out)
    print("\n".join(written))


if __name__ == "__main__":
    main(sys.argv)
