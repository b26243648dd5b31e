#!/usr/bin/env python3
"""The coverage matrix's cases and report (tools/matrix.sh runs the cases in between).

    tools/matrix.py generate --out DIR [--wind] [--seeds N] [--modes M,..] [--filter REGEX]
    tools/matrix.py report --out DIR

generate: every single failure of the vehicle's actuators (config/vehicle/tiltrotor.yaml),
in hover and in cruise, as a scenario file and a sim file under DIR/cases/, and one job per
case, mode and seed in DIR/jobs.tsv (scenario, knowledge, sensor file, run directory) with
DIR/cases.json describing them. It does not fly anything.

report: reads each job's DIR/runs/.../summary.json and writes DIR/matrix.{json,csv,md} and
the heat map DIR/matrix.png. A job without a summary is a row with pass "error".

Not judged here: whether a trim exists for a failure (docs/SCENARIOS.md reasons about the
ones that fail when known), and detection (the in-process loop flies no detectors, so
first_alarm_s is null; the column stays for process runs that carry it).
"""
import argparse
import csv
import json
import os
import re
import statistics
import sys

try:
    import yaml
except ImportError as e:
    sys.exit(f"matrix: missing Python package ({e.name}); install python3-yaml (tools/bootstrap.sh)")

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CONFIG = os.environ.get("VTOL_CONFIG_DIR", os.path.join(REPO, "config"))
ALL_MODES = ("known", "unaware", "identified", "identified_nofb")

# The base scenario of each phase and actuator group: the Table I scenario of that phase
# which fails an actuator of the same group where there is one, otherwise the phase's motor
# loss (its cruise variant flies on to a back-transition, where a tilt or a rotor matters
# most). The case keeps the base's mission, bounds and fault onset, and swaps the fault.
BASES = {
    ("hover", "rotor"): "hover_motor_loss",
    ("hover", "tilt"): "hover_tilt_lock",
    ("hover", "surface"): "hover_tilt_lock",
    ("cruise", "rotor"): "cruise_motor_loss",
    ("cruise", "tilt"): "cruise_motor_loss",
    ("cruise", "elevator"): "cruise_elevator_lock",
    ("cruise", "surface"): "cruise_aileron_lock",  # ailerons and rudder: lateral-directional
}

# Rotors: the motor stopped (efficiency 0) and half its thrust lost (a damaged propeller,
# a sagging ESC).
LOSS_EFFICIENCIES = (0.0, 0.5)
# Locks: a servo that sticks where it was being driven, once towards each stop. The travel
# on either side of the phase's trim is unequal for the tilts (hover trim 0 rad sits 20 deg
# above the -20 deg stop and 100 deg below the +100 deg one), so the lock is a fraction of
# the travel on its own side: trim + 0.45 (stop - trim). That keeps both angles inside the
# travel, of opposite sign about the trim, and large (a surface at +-13.7 deg of its
# +-30 deg, close to the 15 deg aileron of Table I; a hover tilt at 45 deg forward, below
# the 60 deg of Table I, and at -9 deg back) while not at the stop, which is the worst case
# and not the typical stuck servo.
LOCK_FRACTION = 0.45


def load_yaml(path):
    with open(path) as f:
        return yaml.safe_load(f)


def config_file(relative):
    stripped = relative[len("config/"):] if relative.startswith("config/") else relative
    return relative if os.path.isabs(relative) else os.path.join(CONFIG, stripped)


def actuators(vehicle):
    """(name, group, min, max) in the vehicle's index order (rotors, tilts, surfaces)."""
    rd = vehicle["rotor_defaults"]
    out = []
    for r in vehicle["rotors"]:
        out.append(("rotor_" + r["name"], "rotor", 0.0, None))
    for r in vehicle["rotors"]:
        out.append(("tilt_" + r["name"], "tilt", r.get("tilt_min_rad", rd["tilt_min_rad"]),
                    r.get("tilt_max_rad", rd["tilt_max_rad"])))
    for s in vehicle["surfaces"]:
        out.append((s["name"], "surface", s["min_rad"], s["max_rad"]))
    return out


def trims():
    """The phase trim of a tilt and of a surface, from the controller's and allocator's config."""
    control = load_yaml(config_file("config/control/tiltrotor.yaml"))
    allocation = load_yaml(config_file("config/allocation/allocation.yaml"))
    surface = allocation["trim"]["surface_rad"]
    return {("hover", "tilt"): 0.0, ("cruise", "tilt"): control["transition"]["tilt_fixed_wing_rad"],
            ("hover", "surface"): surface, ("cruise", "surface"): surface}


def failures(vehicle):
    """Every single failure: (actuator, group, kind, value, tag) per phase."""
    trim = trims()
    out = []
    for phase in ("hover", "cruise"):
        for name, group, lo, hi in actuators(vehicle):
            if group == "rotor":
                for e in LOSS_EFFICIENCIES:
                    out.append((phase, name, group, "loss", e, f"loss{round(100 * e)}"))
                continue
            t = trim[(phase, group)]
            for tag, stop in (("lockhi", hi), ("locklo", lo)):
                out.append((phase, name, group, "lock", round(t + LOCK_FRACTION * (stop - t), 4), tag))
    return out


def base_of(phase, name, group):
    return BASES.get((phase, name), BASES[(phase, group)])


def gusty_wind(phase, onset_s):
    """config/sim/gusty_hover.yaml's wind; in cruise the mean blows across the track (the
    mission's timing along it unchanged) and the gust comes as long after the onset as in
    the hover failures (onset 5 s, gust at 8 s)."""
    wind = load_yaml(config_file("config/sim/gusty_hover.yaml"))["wind"]
    if phase == "cruise":
        hover_onset_s = load_yaml(config_file("config/sim/motor_lost_hover.yaml"))["faults"][0]["at_time_s"]
        mx, my, mz = wind["mean_ned_mps"]
        wind["mean_ned_mps"] = [my, mx, mz]
        for g in wind.get("gusts", []):
            g["start_s"] = round(g["start_s"] - hover_onset_s + onset_s, 3)
    return wind


def sensor_file(mode, seed_index, cases_dir):
    base = config_file("config/sensing/no_actuator_feedback.yaml" if mode == "identified_nofb"
                       else "config/sensing/sensors.yaml")
    if seed_index == 0:
        return base
    with open(base) as f:
        text = f.read()
    seed = int(re.search(r"^seed:\s*(\d+)", text, re.M).group(1)) + seed_index
    path = os.path.join(cases_dir, "sensors", f"{os.path.splitext(os.path.basename(base))[0]}_seed{seed}.yaml")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(re.sub(r"^seed:\s*\d+", f"seed: {seed}", text, count=1, flags=re.M))
    return path


def write_case(cases_dir, case, phase, name, kind, value, seed_index, wind):
    """The case's sim file (the base's start, seed + seed_index, the one fault) and scenario
    file (the base's mission and bounds); returns the scenario path and the onset."""
    base = load_yaml(config_file(f"config/scenarios/{case['base']}.yaml"))
    sim = load_yaml(config_file(base["sim"]))
    onset_s = sim["faults"][0]["at_time_s"]
    fault = {"actuator": name, "kind": kind, "at_time_s": onset_s}
    fault["efficiency" if kind == "loss" else "angle_rad"] = value
    stem = case["case"] + (f"_seed{seed_index}" if seed_index else "")
    sim.update(name=stem, seed=sim["seed"] + seed_index, faults=[fault])
    if wind:
        sim["wind"] = gusty_wind(phase, onset_s)
    sim_path = os.path.join(cases_dir, stem + ".sim.yaml")
    with open(sim_path, "w") as f:
        f.write(f"# coverage matrix case, from {base['sim']} (tools/matrix.py)\n")
        yaml.safe_dump(sim, f, sort_keys=False)
    base.update(name=stem, description=f"{name} {kind} {value} in {phase} (matrix, from {case['base']})",
                sim=sim_path)
    scenario_path = os.path.join(cases_dir, stem + ".yaml")
    with open(scenario_path, "w") as f:
        f.write(f"# coverage matrix case, from config/scenarios/{case['base']}.yaml (tools/matrix.py)\n")
        yaml.safe_dump(base, f, sort_keys=False)
    return scenario_path, onset_s


def generate(args):
    out = os.path.abspath(args.out)
    cases_dir = os.path.join(out, "cases")
    os.makedirs(cases_dir, exist_ok=True)
    vehicle = load_yaml(config_file("config/vehicle/tiltrotor.yaml"))
    modes = args.modes.split(",")
    for m in modes:
        if m not in ALL_MODES:
            sys.exit(f"matrix: unknown mode '{m}' (modes: {','.join(ALL_MODES)})")
    selector = re.compile(args.filter) if args.filter else None
    jobs = []
    for phase, name, group, kind, value, tag in failures(vehicle):
        case = {"case": f"{phase}_{name}_{tag}", "phase": phase, "actuator": name, "group": group, "kind": kind,
                "value": value, "base": base_of(phase, name, group)}
        for seed_index in range(args.seeds):
            for mode in modes:
                key = f"{case['case']}/{mode}/seed{seed_index}"
                if selector and not selector.search(key):
                    continue
                scenario, onset = write_case(cases_dir, case, phase, name, kind, value, seed_index, args.wind)
                jobs.append(dict(case, mode=mode, seed_index=seed_index, key=key, onset_s=onset, scenario=scenario,
                                 knowledge="identified" if mode.startswith("identified") else mode,
                                 sensors=sensor_file(mode, seed_index, cases_dir), wind=args.wind,
                                 run_dir=os.path.join(out, "runs", key)))
    if not jobs:
        sys.exit("matrix: no case matches the filter")
    with open(os.path.join(out, "cases.json"), "w") as f:
        json.dump(jobs, f, indent=1)
    with open(os.path.join(out, "jobs.tsv"), "w") as f:
        for j in jobs:
            f.write("\t".join((j["scenario"], j["knowledge"], j["sensors"], j["run_dir"])) + "\n")
    print(f"matrix: {len(jobs)} runs in {out}/jobs.tsv")


# ---- report ----------------------------------------------------------------------------

def first_identification(summary, job):
    """Time of the first report naming the failed actuator with the right kind."""
    for r in summary.get("reports") or []:
        if r.get("source") != "identifier":
            continue
        if r["actuator"] == job["actuator"] and r["kind"] == job["kind"]:
            return r["time_s"]
    return None


def named(summary):
    """What the identifier's last report named: 'actuator kind value', ';'-joined."""
    reports = [r for r in summary.get("reports") or [] if r.get("source") == "identifier"]
    if not reports:
        return ""
    last_t = reports[-1]["time_s"]
    return "; ".join(f"{r['actuator']} {r['kind']} {r['value']:.3f}" for r in reports if r["time_s"] == last_t)


def failed_criteria(summary):
    """The criteria a run failed, short: a crash fails them all, so it says only when."""
    if summary["crashed"]:
        return f"crashed at {summary['crash_time_s']:.1f} s"
    names = [c["criterion"] for c in summary.get("criteria", []) if not c["passed"]]
    return " ".join(n.replace("command_quality.", "cq.").replace("max_", "") for n in names)


def row_of(job):
    row = {k: job[k] for k in ("case", "actuator", "group", "kind", "value", "phase", "mode", "seed_index", "base",
                                "onset_s", "wind")}
    path = os.path.join(job["run_dir"], "summary.json")
    try:
        with open(path) as f:
            s = json.load(f)
    except (OSError, ValueError):
        row.update(passed="error", crashed=None, max_attitude_error_deg=None, recovery_time_s=None, first_alarm_s=None,
                   identification_delay_s=None, named="", named_ever=[], identified_correctly=None, failed_criteria="no summary.json")
        return row
    t_id = first_identification(s, job)
    row.update(passed=bool(s["passed"]), crashed=bool(s["crashed"]),
               crash_time_s=s.get("crash_time_s") if s["crashed"] else None,
               max_attitude_error_deg=s["max_attitude_error_deg"], altitude_loss_m=s["altitude_loss_m"],
               max_cross_track_m=s["max_cross_track_m"], recovery_time_s=s["recovery_time_s"],
               first_alarm_s=s.get("first_alarm_s"),
               identification_delay_s=None if t_id is None else round(t_id - job["onset_s"], 4),
               named=named(s),
               named_ever=sorted({r["actuator"] for r in s.get("reports") or [] if r.get("source") == "identifier"}),
               identified_correctly=s.get("identified_correctly"),
               false_reports=s.get("false_reports"),
               failed_criteria=failed_criteria(s))
    return row


def fmt(v, digits=2):
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.{digits}f}"
    return str(v)


COLUMNS = ("actuator", "kind", "value", "phase", "mode", "seed_index", "passed", "crashed", "max_attitude_error_deg",
           "recovery_time_s", "first_alarm_s", "identification_delay_s", "named", "identified_correctly",
           "failed_criteria")
NUMBERS = ("value", "max_attitude_error_deg", "recovery_time_s", "first_alarm_s", "identification_delay_s")
HEADERS = ("actuator", "kind", "value", "phase", "mode", "seed", "pass", "crash", "max att. err. (deg)",
           "recovery (s)", "first alarm (s)", "identified after (s)", "named (last report)", "named right",
           "failed criteria")


def summary_lines(rows):
    """Counts per mode, identified-without-feedback against known, wrong names, median delays."""
    lines = []
    by_mode = {}
    for r in rows:
        by_mode.setdefault(r["mode"], []).append(r)
    lines.append("| mode | runs | passed | crashed | error |")
    lines.append("|---|---|---|---|---|")
    for m in [m for m in ALL_MODES if m in by_mode]:
        rs = by_mode[m]
        lines.append(f"| {m} | {len(rs)} | {sum(r['passed'] is True for r in rs)} | {sum(r['crashed'] is True for r in rs)} "
                     f"| {sum(r['passed'] == 'error' for r in rs)} |")
    lines.append("")
    key = lambda r: (r["case"], r["seed_index"])
    known = {key(r): r["passed"] is True for r in by_mode.get("known", [])}
    for m in ("identified", "identified_nofb", "unaware"):
        if m not in by_mode or not known:
            continue
        rs = [r for r in by_mode[m] if key(r) in known]
        passed_known = sum(known.values())
        both = sum(1 for r in rs if r["passed"] is True and known[key(r)])
        only = sum(1 for r in rs if r["passed"] is True and not known[key(r)])
        lines.append(f"- {m}: passes {both} of the {passed_known} cases known mode passes "
                     f"({100.0 * both / max(passed_known, 1):.0f} %), and {only} of the "
                     f"{len(known) - passed_known} it fails")
    for m in ("identified", "identified_nofb"):
        rs = by_mode.get(m, [])
        if not rs:
            continue
        wrong = [r for r in rs if any(n.split()[0] != r["actuator"] for n in r["named"].split("; ") if n)]
        ever_wrong = [r for r in rs if any(a != r["actuator"] for a in r.get("named_ever", []))]
        nothing = [r for r in rs if not r["named"]]
        right = [r for r in rs if r["identified_correctly"] is True]
        lines.append(f"- {m}: named right (actuator, kind, value within 2 deg / 0.1) {len(right)} of {len(rs)}; "
                     f"a wrong actuator in the last report in {len(wrong)}, in any report in {len(ever_wrong)}; "
                     f"nothing named in {len(nothing)}")
        for kind in ("loss", "lock"):
            d = [r["identification_delay_s"] for r in rs if r["kind"] == kind and r["identification_delay_s"] is not None]
            n = sum(1 for r in rs if r["kind"] == kind)
            if d:
                lines.append(f"  - {kind}: median identification delay {1000 * statistics.median(d):.0f} ms "
                             f"(min {1000 * min(d):.0f}, max {1000 * max(d):.0f}; the actuator named with its kind in "
                             f"{len(d)} of {n})")
            else:
                lines.append(f"  - {kind}: the actuator never named with its kind (0 of {n})")
    return lines


def verdict_cell(r):
    if r is None:
        return ""
    if r["passed"] == "error":
        return "error"
    word = "pass" if r["passed"] else "**crash**" if r["crashed"] else "fail"
    return f"{word} {r['max_attitude_error_deg']:.1f}"


def named_cell(r):
    if r is None or not r["named"]:
        return "-" if r is None else "nothing"
    delay = r["identification_delay_s"]
    right = "" if r["identified_correctly"] else " (value off)" if delay is not None else " (wrong)"
    return f"{r['named'].split('; ')[0].split(' ', 1)[1]}, {'-' if delay is None else f'{1000 * delay:.0f} ms'}{right}"


def case_table(rows):
    """One line per case and seed, one verdict cell per mode (pass/fail/crash and the max
    attitude error in deg), and what each identified mode named, how long after the onset."""
    modes = [m for m in ALL_MODES if any(r["mode"] == m for r in rows)]
    ident = [m for m in ("identified", "identified_nofb") if m in modes]
    by = {(r["case"], r["seed_index"], r["mode"]): r for r in rows}
    lines = ["| phase | actuator | failure | " + " | ".join(modes) + "".join(f" | {m}: named, after" for m in ident) + " |",
             "|---|---|---|" + "---|" * (len(modes) + len(ident))]
    seen = []
    for r in rows:
        if (r["case"], r["seed_index"]) in seen:
            continue
        seen.append((r["case"], r["seed_index"]))
        cells = [r["phase"], r["actuator"], f"{r['kind']} {r['value']:g}" + (f" (seed {r['seed_index']})" if r["seed_index"] else "")]
        cells += [verdict_cell(by.get((r["case"], r["seed_index"], m))) for m in modes]
        cells += [named_cell(by.get((r["case"], r["seed_index"], m))) for m in ident]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def write_markdown(path, rows, title):
    with open(path, "w") as f:
        f.write(f"# {title}\n\n")
        f.write("\n".join(summary_lines(rows)) + "\n\n")
        f.write("By case (verdict and max attitude error, deg):\n\n" + "\n".join(case_table(rows)) + "\n\n")
        f.write("Every run:\n\n")
        f.write("| " + " | ".join(HEADERS) + " |\n|" + "---|" * len(HEADERS) + "\n")
        for r in rows:
            cells = [fmt(float(r[c]) if c in NUMBERS and isinstance(r.get(c), int) else r.get(c),
                         3 if c in ("value", "identification_delay_s") else 2) for c in COLUMNS]
            f.write("| " + " | ".join(cells) + " |\n")


def write_heatmap(path, rows):
    try:
        import numpy as np
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.colors import ListedColormap
    except ImportError as e:
        print(f"matrix: no heat map, missing Python package ({e.name}); install python3-numpy python3-matplotlib",
              file=sys.stderr)
        return
    modes = [m for m in ALL_MODES if any(r["mode"] == m for r in rows)]
    phases = [p for p in ("hover", "cruise") if any(r["phase"] == p for r in rows)]
    # 0 passed, 1 failed in flight, 2 crashed, 3 no result; several seeds: the worst
    cmap = ListedColormap(["#4caf50", "#ffb300", "#e53935", "#9e9e9e"])
    most = max(len({r["case"] for r in rows if r["phase"] == p}) for p in phases)
    fig, axes = plt.subplots(1, len(phases), figsize=(4.6 * len(phases) + 1.5, 0.3 * most + 2.2), squeeze=False)
    for ax, phase in zip(axes[0], phases):
        cases = []
        for r in rows:
            if r["phase"] == phase and r["case"] not in cases:
                cases.append(r["case"])
        grid = np.full((len(cases), len(modes)), 3.0)
        text = [["" for _ in modes] for _ in cases]
        for r in rows:
            if r["phase"] != phase:
                continue
            i, j = cases.index(r["case"]), modes.index(r["mode"])
            v = 3 if r["passed"] == "error" else 0 if r["passed"] else 2 if r["crashed"] else 1
            grid[i, j] = v if grid[i, j] == 3 else max(grid[i, j], v)
            if r.get("max_attitude_error_deg") is not None:
                worst = max(r["max_attitude_error_deg"], float(text[i][j]) if text[i][j] else 0.0)
                text[i][j] = f"{worst:.0f}"
        ax.imshow(grid, cmap=cmap, vmin=0, vmax=3, aspect="auto")
        for i in range(len(cases)):
            for j in range(len(modes)):
                ax.text(j, i, text[i][j], ha="center", va="center", fontsize=7)
        labels = []
        for c in cases:
            r = next(r for r in rows if r["case"] == c)
            labels.append(f"{r['actuator']} {r['kind']} {r['value']:g}")
        ax.set_yticks(range(len(cases)), labels, fontsize=7)
        ax.set_xticks(range(len(modes)), modes, fontsize=8, rotation=20)
        ax.set_title(phase)
    fig.suptitle("coverage matrix: green passed, amber failed its bounds, red crashed, grey no run\n"
                 "(the worst over seeds); numbers: max attitude error, deg", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def report(args):
    out = os.path.abspath(args.out)
    with open(os.path.join(out, "cases.json")) as f:
        jobs = json.load(f)
    rows = [row_of(j) for j in jobs]
    with open(os.path.join(out, "matrix.json"), "w") as f:
        json.dump(rows, f, indent=1)
    keys = list(dict.fromkeys(k for r in rows for k in r))
    with open(os.path.join(out, "matrix.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    write_markdown(os.path.join(out, "matrix.md"), rows, "Coverage matrix")
    write_heatmap(os.path.join(out, "matrix.png"), rows)
    print("\n".join(summary_lines(rows)))
    print(f"matrix: {len(rows)} rows in {out}/matrix.md, matrix.json, matrix.csv, matrix.png")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = p.add_subparsers(dest="command", required=True)
    g = sub.add_parser("generate")
    g.add_argument("--out", required=True)
    g.add_argument("--modes", default=",".join(ALL_MODES))
    g.add_argument("--wind", action="store_true")
    g.add_argument("--seeds", type=int, default=1)
    g.add_argument("--filter", default="")
    r = sub.add_parser("report")
    r.add_argument("--out", required=True)
    args = p.parse_args()
    if args.command == "generate":
        if args.seeds < 1:
            sys.exit("matrix: --seeds must be at least 1")
        generate(args)
    else:
        report(args)


if __name__ == "__main__":
    main()
