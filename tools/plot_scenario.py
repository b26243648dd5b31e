#!/usr/bin/env python3
"""Figures of one scenario run, like the allocation paper's: actuator commands over time,
attitude (measured against commanded), and the 3D path; the known-failure and unaware runs
side by side when both were recorded. Per run a detection figure: one panel per detector
pair, its statistic (PairResidual z_score) against its threshold, its alarm spans, the
failure onsets and the fault reports (the identifier's; in a known run the scenario's), and
under the panels what was injected, alarmed and reported (summary.json).

    tools/plot_scenario.py out/SCENARIO            # every run under it (known, unaware, identified, nominal)
    tools/plot_scenario.py out/SCENARIO/known      # one run
    tools/plot_scenario.py out/SCENARIO --detection FILE   # thresholds from FILE

Reads the CSVs `vtol-topic record` wrote into <run>/recording/ and writes PNGs into the
scenario folder: actuators.png, attitude.png, path.png (one run: actuators_RUN.png, ...) and
detection_RUN.png per run. The thresholds come from the detection file the run flew with
(--detection, which deploy/run.sh passes; else the files.detection of the scenario that
summary.json names); a run without PairResidual or summary.json gets no detection figure
and a line on stderr saying why. It only reads; it does not judge or re-run a detector.
Needs numpy, matplotlib and yaml (Debian: python3-numpy python3-matplotlib python3-yaml).
"""
import argparse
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
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    from matplotlib.ticker import FuncFormatter
    import yaml
except ImportError as e:  # the interpreter on PATH may lack them: say which
    sys.exit(f"plot_scenario: missing Python package ({e.name}); install python3-numpy, python3-matplotlib "
             f"and python3-yaml and run with the interpreter that has them (e.g. /usr/bin/python3)")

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


def read_summary(run_dir):
    """The run's summary.json, or None when it is missing or unreadable (a run cut short)."""
    path = os.path.join(run_dir, "summary.json")
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def quality_text(run_dir, group):
    """The judge's command quality of one group (summary.json), one line per phase; empty without it."""
    quality = (read_summary(run_dir) or {}).get("command_quality")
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


# Where a scenario's config paths are relative to, and the scenario reader's detection file
# when a scenario names none (ScenarioFiles::detection, components/scenario/include/vtol/
# scenario/scenario_definition.hpp).
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_DETECTION = "config/detection/tiltrotor.yaml"
MAX_REPORT_LINES = 6   # a lock's refreshed value can make dozens of reports: list the first few


def detection_file(summary, given):
    """The detection config of a run: the one given, else the files.detection of the scenario
    summary.json names (config/scenarios/NAME.yaml); None when neither can be found."""
    if given:
        return given
    scenario = os.path.join(REPO, "config", "scenarios", f"{summary.get('scenario')}.yaml")
    if not os.path.exists(scenario):
        return None
    with open(scenario) as f:
        files = (yaml.safe_load(f) or {}).get("files") or {}
    return os.path.join(REPO, files.get("detection", DEFAULT_DETECTION))


def pair_limits(path):
    """{pair: (threshold, direction)} in the config's order, each pair's own keys over the
    `detector: defaults:` as the detector reads them (detection_config.cpp)."""
    with open(path) as f:
        detector = (yaml.safe_load(f) or {}).get("detector") or {}
    defaults = detector.get("defaults") or {}
    limits = {}
    for pair in detector.get("pairs") or []:
        merged = {**defaults, **pair}
        limits[pair["name"]] = (merged.get("threshold"), merged.get("direction", "both"))
    return limits


def fault_text(actuator, kind, value):
    # A lock's value is an angle (rad), a loss's the remaining efficiency (fault.idl).
    if kind == "lock":
        return f"{actuator} locked at {value:.3f} rad ({math.degrees(value):.1f} deg)"
    return f"{actuator} {kind}, efficiency {value:.2f}"


def report_lines(reports):
    """The fault reports, repeats of the same finding folded, the first few listed."""
    lines, last = [], None
    for r in reports:
        key = (r["actuator"], r["kind"], round(r["value"], 3), r.get("evidence"))
        if key == last:
            continue
        last = key
        evidence = f" [{r['evidence']}]" if r.get("evidence") else ""
        lines.append(f"{r['time_s']:.2f} s: {fault_text(r['actuator'], r['kind'], r['value'])}"
                     f" ({r.get('source', '?')}{evidence})")
    if len(lines) > MAX_REPORT_LINES:
        lines = lines[:MAX_REPORT_LINES] + [f"... {len(lines) - MAX_REPORT_LINES} more, last at {reports[-1]['time_s']:.2f} s"]
    return lines


def run_text(summary, limits_note):
    """What the run injected, alarmed and reported, under the panels."""
    injected = summary.get("injected") or []
    alarms = summary.get("alarms") or []
    lines = ["injected: " + ("; ".join(f"{fault_text(i['actuator'], i['kind'], i['value'])} at {i['onset_s']:.2f} s"
                                       for i in injected) or "nothing (nominal run)")]
    first = summary.get("first_alarm_s")
    lines.append(f"alarms: {len(alarms)}, false {summary.get('false_alarms', '?')}; first "
                 + (f"{first:.2f} s ({summary.get('first_alarm_pair')})" if first is not None else "none"))
    reports = summary.get("reports") or []
    verdict = {True: "yes", False: "NO", None: "not judged"}.get(summary.get("identified_correctly"), "?")
    lines.append(f"reports: {len(reports)}, false {summary.get('false_reports', '?')}; identified correctly: {verdict}"
                 + ("; reported:" if reports else ""))
    lines += ["    " + line for line in report_lines(reports)]
    lines.append(limits_note)
    return lines


def draw_pair(ax, pair, t, z, stabilised, limit, summary, t_end):
    """One pair's panel: its samples (t, z, stabilised), its (threshold, direction) or None,
    and the run's alarms of this pair, onsets and report times from summary.json."""
    threshold, direction = limit or (None, None)
    z_range = (0.0, 0.0)
    if not len(t):
        ax.text(0.5, 0.5, "no samples recorded", transform=ax.transAxes, ha="center", color="0.4")
    elif not stabilised.any():
        ax.text(0.5, 0.5, "never stabilised: no statistic", transform=ax.transAxes, ha="center", color="0.4")
    else:
        # Before the warm-up gate the topic carries zeros, not a statistic: leave a gap.
        z = np.where(stabilised, z, np.nan)
        ax.plot(t, z, lw=0.8, color="C0")
        z_range = (np.nanmin(z), np.nanmax(z))
    if threshold is not None:
        for sign in {"above": (1,), "below": (-1,)}.get(direction, (1, -1)):
            ax.axhline(sign * threshold, color="k", ls="--", lw=0.8)
        # Linear inside the threshold, logarithmic beyond: a failure's Z-score of hundreds
        # and the nominal noise around 1 both stay readable.
        ax.set_yscale("symlog", linthresh=threshold)
        low, high = min(-1.5 * threshold, 1.3 * z_range[0]), max(1.5 * threshold, 1.3 * z_range[1])
        ax.set_ylim(low, high)
        # Ticks at the threshold and its decades, so the limit reads off the axis.
        ticks, tick = [0.0], threshold
        while tick <= max(-low, high):
            ticks, tick = ticks + [-tick, tick], tick * 10
        ax.set_yticks(ticks)
        ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    spans = [a for a in summary.get("alarms") or [] if a["pair"] == pair]
    for a in spans:
        cleared = t_end if a["cleared_s"] is None else a["cleared_s"]  # still raised at the end
        ax.axvspan(a["raised_s"], cleared, color="orange", alpha=0.35, lw=0)
    for i in summary.get("injected") or []:
        ax.axvline(i["onset_s"], color="red", lw=1.2)
    for report_s in sorted({r["time_s"] for r in summary.get("reports") or []}):
        ax.axvline(report_s, color="green", ls=":", lw=1.0)
    rule = ("threshold unknown" if threshold is None else
            {"above": f"z > {threshold:g}", "below": f"z < {-threshold:g}"}.get(direction, f"|z| > {threshold:g}"))
    ax.set_title(f"{pair}: {rule}, {len(spans)} alarm{'s' if len(spans) != 1 else ''}", fontsize=9)
    ax.set_ylabel("z", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.grid(True, alpha=0.3)
    ax.set_xlim(0.0, t_end)


def plot_detection(name, run_dir, out, given_detection=None):
    """One panel per detector pair: its statistic (PairResidual.z_score, stabilised samples only)
    against its threshold, its alarm spans, the failure onsets and the fault reports.
    Returns why the figure was not drawn, or None once written."""
    residual = read_topic(run_dir, "PairResidual")
    if residual is None or "pair" not in residual or not len(residual["pair"]):
        return "no PairResidual recorded"
    summary = read_summary(run_dir)
    if summary is None:
        return "no readable summary.json"
    limits, path = {}, None
    try:
        path = detection_file(summary, given_detection)
        if path:
            limits = pair_limits(path)
            limits_note = f"thresholds: {os.path.relpath(path, REPO) if path.startswith(REPO) else path}"
        else:
            limits_note = f"thresholds not drawn: no config/scenarios/{summary.get('scenario')}.yaml (give --detection FILE)"
    except (OSError, yaml.YAMLError, KeyError, TypeError, AttributeError) as e:
        limits_note = f"thresholds not drawn: cannot read the detection config {path or ''} ({e})"
    # The config's pairs first, in its order (one that recorded nothing is shown as such),
    # then any recorded pair the config does not name.
    pairs = list(limits) + [p for p in dict.fromkeys(residual["pair"]) if p not in limits]

    t = time_s(residual)
    stabilised = residual["stabilised"] > 0.5
    t_end = float(t.max())
    rows = math.ceil(len(pairs) / 2)
    text = run_text(summary, limits_note)
    text_in = 0.16 * len(text) + 0.3
    fig, axes = plt.subplots(rows, 2, figsize=(12, 1.7 * rows + text_in + 0.5), sharex=True, squeeze=False)
    for ax in axes.flat[len(pairs):]:
        ax.set_visible(False)
    for ax, pair in zip(axes.flat, pairs):
        mine = residual["pair"] == pair
        draw_pair(ax, pair, t[mine], residual["z_score"][mine], stabilised[mine], limits.get(pair), summary, t_end)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
        ax.tick_params(labelbottom=True)
    if len(pairs) % 2 and rows > 1:  # the last row's empty cell: the panel above it shows the time axis
        axes[-2][1].set_xlabel("time [s]")
        axes[-2][1].tick_params(labelbottom=True)
    handles = [Line2D([], [], color="C0", lw=0.8, label="statistic (z)"),
               Line2D([], [], color="k", ls="--", lw=0.8, label="threshold"),
               Patch(color="orange", alpha=0.35, label="alarm raised"),
               Line2D([], [], color="red", lw=1.2, label="failure onset"),
               Line2D([], [], color="green", ls=":", lw=1.0, label="fault report")]
    fig.legend(handles=handles, loc="upper right", ncol=5, fontsize=8, frameon=False)
    fig.suptitle(f"{summary.get('scenario', '?')} ({name}): detection", x=0.01, ha="left", fontsize=11)
    height = fig.get_figheight()
    fig.text(0.01, 0.01, "\n".join(text), fontsize=8, family="monospace", va="bottom")
    fig.tight_layout(rect=(0, text_in / height, 1, 1 - 0.45 / height))
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return None


def main(argv):
    args = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    args.add_argument("run", help="out/SCENARIO (every run under it) or out/SCENARIO/RUN")
    args.add_argument("--detection", metavar="FILE",
                      help="the detection config the run flew (default: its scenario's files.detection)")
    opts = args.parse_args(argv[1:])
    runs, out_dir = runs_under(opts.run)
    if not runs:
        sys.exit(f"plot_scenario: no recording under {opts.run} (expected <run>/recording/*.csv)")
    suffix = "" if len(runs) > 1 else "_" + next(iter(runs))
    written = []
    for kind, fn in (("actuators", plot_actuators), ("attitude", plot_attitude), ("path", plot_path)):
        out = os.path.join(out_dir, f"{kind}{suffix}.png")
        fn(runs, out)
        written.append(out)
    # One detection figure per run (its pairs fill a page), named as a single run's figures are.
    for name, run_dir in runs.items():
        out = os.path.join(out_dir, f"detection_{name}.png")
        skipped = plot_detection(name, run_dir, out, opts.detection)
        if skipped:
            print(f"plot_scenario: {name}: {skipped}; detection figure skipped", file=sys.stderr)
        else:
            written.append(out)
    print("\n".join(written))


if __name__ == "__main__":
    main(sys.argv)
