#!/usr/bin/env python3
"""tools/plot_scenario.py's detection figure on a synthetic scenario folder the test writes
itself (a few PairResidual rows, a summary.json, a detection file with a per-pair override):

- identified: PairResidual and summary -> detection_identified.png is written;
- nominal: no PairResidual recorded -> named on stderr, no figure, the other figures drawn;
- unaware: PairResidual but no summary.json -> named on stderr, no figure;
- the thresholds are the detection file's, each pair's own over the defaults.

Exit 0 on success, 1 on a failed check, 77 (ctest: skipped) without numpy, matplotlib or yaml.
Needs no build and no flight: seconds.
"""
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TOOL = os.path.join(ROOT, "tools", "plot_scenario.py")

try:
    import matplotlib  # noqa: F401  (the tool's own needs)
    import numpy  # noqa: F401
    import yaml  # noqa: F401
except ImportError as e:
    print(f"skipped: {e.name} missing for {sys.executable}")
    sys.exit(77)

DETECTION = """detector:
  frame_rate_hz: 50
  defaults: {threshold: 5.0, direction: both}
  pairs:
    - {name: roll_rate, output: roll_rate.measured, inputs: [{signal: roll_rate.commanded, nb: 3}]}
    - {name: pitch, output: pitch.measured, inputs: [{signal: pitch.commanded, nb: 3}], threshold: 7.5, direction: above}
    - {name: airspeed, output: airspeed.measured, inputs: [{signal: airspeed.commanded, nb: 3}]}
"""

SUMMARY = {
    "scenario": "synthetic_motor_loss", "knowledge": "identified", "passed": True,
    "injected": [{"actuator": "rotor_front_right", "kind": "loss", "value": 0.0, "onset_s": 1.0}],
    "alarms": [{"pair": "roll_rate", "raised_s": 1.2, "cleared_s": 1.6},
               {"pair": "pitch", "raised_s": 1.3, "cleared_s": None}],
    "first_alarm_s": 1.2, "first_alarm_pair": "roll_rate", "false_alarms": 0,
    "reports": [{"actuator": "rotor_front_right", "kind": "loss", "value": 0.0, "time_s": 1.05,
                 "source": "identifier", "evidence": "feedback+detector_alarm"}],
    "false_reports": 0, "identified_correctly": True,
}


def write_residuals(path):
    """Two pairs scored from 0.4 s, one (airspeed) never stabilised; the roll rate jumps at the onset."""
    rows = ["header.step,header.stamp_ns [ns],header.source,pair,prediction,measured,error,z_score,stabilised,alarm"]
    for k in range(100):
        t_ns = k * 20_000_000
        on = 1 if k >= 20 else 0
        jump = 40.0 if 50 <= k < 80 else 0.5
        rows.append(f"{k},{t_ns},detector_roll_rate,roll_rate,0,0,0,{jump * on},{on},{int(jump > 5)}")
        rows.append(f"{k},{t_ns},detector_pitch,pitch,0,0,0,{-0.3 * on},{on},0")
        rows.append(f"{k},{t_ns},detector_airspeed,airspeed,0,0,0,0,0,0")
    with open(path, "w") as f:
        f.write("\n".join(rows) + "\n")


def write_run(scenario_dir, name, residuals, summary):
    recording = os.path.join(scenario_dir, name, "recording")
    os.makedirs(recording)  # a recording/ folder makes it a run; its other figures stay empty
    if residuals:
        write_residuals(os.path.join(recording, "PairResidual.csv"))
    if summary:
        with open(os.path.join(scenario_dir, name, "summary.json"), "w") as f:
            json.dump(summary, f)


failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


with tempfile.TemporaryDirectory() as tmp:
    detection = os.path.join(tmp, "detection.yaml")
    with open(detection, "w") as f:
        f.write(DETECTION)
    scenario_dir = os.path.join(tmp, "synthetic_motor_loss")
    write_run(scenario_dir, "identified", residuals=True, summary=SUMMARY)
    write_run(scenario_dir, "nominal", residuals=False, summary=dict(SUMMARY, injected=[], alarms=[], reports=[]))
    write_run(scenario_dir, "unaware", residuals=True, summary=None)

    done = subprocess.run([sys.executable, TOOL, scenario_dir, "--detection", detection],
                          capture_output=True, text=True, timeout=120)
    print(done.stdout, done.stderr, sep="\n")
    check(done.returncode == 0, f"plot_scenario.py exits 0 (got {done.returncode})")

    figure = os.path.join(scenario_dir, "detection_identified.png")
    check(os.path.exists(figure), "detection_identified.png written")
    if os.path.exists(figure):
        with open(figure, "rb") as f:
            check(f.read(8) == b"\x89PNG\r\n\x1a\n", "detection_identified.png is a PNG")
        check(os.path.getsize(figure) > 20_000, f"detection_identified.png has content ({os.path.getsize(figure)} bytes)")
    check(figure in done.stdout.split(), "the detection figure is listed with the others")
    check(os.path.exists(os.path.join(scenario_dir, "actuators.png")), "the other figures are still drawn")

    check(not os.path.exists(os.path.join(scenario_dir, "detection_nominal.png")), "no figure without PairResidual")
    check("nominal: no PairResidual recorded; detection figure skipped" in done.stderr,
          "a run without PairResidual is reported")
    check(not os.path.exists(os.path.join(scenario_dir, "detection_unaware.png")), "no figure without summary.json")
    check("unaware: no readable summary.json; detection figure skipped" in done.stderr,
          "a run without summary.json is reported")

    # The thresholds: each pair's own keys over the defaults, in the file's order.
    sys.path.insert(0, os.path.dirname(TOOL))
    import plot_scenario  # noqa: E402
    limits = plot_scenario.pair_limits(detection)
    check(limits == {"roll_rate": (5.0, "both"), "pitch": (7.5, "above"), "airspeed": (5.0, "both")},
          f"pair thresholds read from the detection file, overrides applied (got {limits})")
    # Without --detection a scenario named in summary.json gives its files.detection.
    named = plot_scenario.detection_file({"scenario": "hover_motor_loss"}, None)
    check(named is not None and os.path.samefile(named, os.path.join(ROOT, "config/detection/tiltrotor.yaml")),
          f"hover_motor_loss's detection file found from its scenario (got {named})")
    check(plot_scenario.detection_file({"scenario": "no_such_scenario"}, None) is None,
          "an unknown scenario gives no detection file (thresholds not drawn, not guessed)")

sys.exit(1 if failures else 0)
