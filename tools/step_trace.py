#!/usr/bin/env python3
"""Where a lockstep step's time goes, per hop, from the step trace of one run.

Reads the DIR/<process>.csv files that every process of a lockstep run writes when
$VTOL_STEP_TRACE=DIR (components/common/include/vtol/common/step_trace.hpp) and prints the
median and p99 over the steps of each hop:

  plant write         plant: VehicleState, ActuatorState, SimStep written
  <c> delivery+wake   <c>'s trigger sample written (its DDS source timestamp) -> <c>'s loop
                      wakes with it: transport, Cyclone's receive thread, the thread
                      wake-up, and queueing behind the other processes on the cores
  <c> take+join       wake -> step begins (samples taken, joins checked)
  <c> compute+write   step begins -> every output written
  <c> ack write       outputs written -> its StepAck written (the steps it acknowledges:
                      a detector those it uses, sensing, controller and allocator, whose
                      step the ActuatorCommand acknowledges, only the first and the last)
  <c> ack delivery    StepAck written -> the plant takes it
  allocator command delivery   the allocator's outputs written -> the plant takes the
                      ActuatorCommand of the step
  plant published -> last answer   the plant waiting for the StepAcks and the command
  plant last answer -> release     the release after the last of them
  plant physics       the control period's physics steps
  plant loop          physics done -> the next step's publish begins
  step period         publish k -> publish k+1

A consumer can wake on its trigger while the producer still writes its later outputs, so the
hops of one chain overlap a little and do not add up to the step exactly.
A component's delivery+wake counts the steps the plant waits for it at (a detector's frames
between its ticks are taken, unwoken, with the next one it uses).
The wake counted is the one of the pass that computed the step: for a component whose joins
arrive after its trigger (the scenario's ActuatorCommand k, after its VehicleState k) its
delivery+wake row holds the wait for those joins.
Standard library only.

  tools/step_trace.py DIR [--skip-steps N] [--rows PREFIX]

--rows prints bench rows (name, value, unit, baseline name, baseline value: each hop's p50
beside the step period's p50) instead of the table.
"""
import argparse
import csv
import glob
import os
import statistics
import sys
from collections import defaultdict

# The control path first in the table, then the other components by name.
CONTROL_PATH = ["sensing", "controller", "allocator"]


def load(directory):
    """{process: {step: {event: t_ns}}}; a repeated event keeps its first time."""
    traces = {}
    for path in sorted(glob.glob(os.path.join(directory, "*.csv"))):
        steps = defaultdict(dict)
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                steps[int(row["step"])].setdefault(row["event"], int(row["t_ns"]))
        traces[os.path.splitext(os.path.basename(path))[0]] = steps
    return traces


def percentile(values, q):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(len(ordered) * q))]


class Hops:
    """Named hop -> per-step durations (us), in insertion order."""

    def __init__(self):
        self.us = {}

    def add(self, name, start_ns, end_ns):
        if start_ns is not None and end_ns is not None:
            self.us.setdefault(name, []).append((end_ns - start_ns) / 1000.0)


def breakdown(traces, skip_steps):
    plant = traces.get("plant")
    if not plant:
        raise SystemExit("step_trace.py: no plant.csv in the trace (was the run in lockstep with VTOL_STEP_TRACE set?)")
    components = [p for p in traces if p != "plant"]
    ordered = [c for c in CONTROL_PATH if c in traces] + sorted(c for c in components if c not in CONTROL_PATH)
    steps = sorted(s for s in plant if s >= skip_steps and "stepped" in plant[s] and "publish" in plant.get(s + 1, {}))
    hops = Hops()
    last_ack = defaultdict(int)
    for k in steps:
        p = plant[k]
        hops.add("plant write", p.get("publish"), p.get("published"))
        for c in ordered:
            e = traces[c].get(k, {})
            hops.add(f"{c} delivery+wake", e.get("written"), e.get("wake"))
            hops.add(f"{c} take+join", e.get("wake"), e.get("begin"))
            hops.add(f"{c} compute+write", e.get("begin"), e.get("end"))
            hops.add(f"{c} ack write", e.get("end"), e.get("acked"))
            hops.add(f"{c} ack delivery", e.get("acked"), p.get("ack:" + c))
        if "allocator" in traces:
            hops.add("allocator command delivery", traces["allocator"].get(k, {}).get("end"), p.get("command"))
        acks = {ev[4:]: t for ev, t in p.items() if ev.startswith("ack:")}
        if "command" in p:
            acks["ActuatorCommand"] = p["command"]
        if acks:
            last = max(acks, key=acks.get)
            last_ack[last] += 1
            hops.add("plant published -> last answer", p.get("published"), acks[last])
            hops.add("plant last answer -> release", acks[last], p.get("released"))
        hops.add("plant physics", p.get("released"), p.get("stepped"))
        hops.add("plant loop", p.get("stepped"), plant[k + 1].get("publish"))
        hops.add("step period", p.get("publish"), plant[k + 1].get("publish"))
    return hops, last_ack, len(steps)


def fold_detectors(hops):
    """One row per hop over every detector process (they are alike), not one per process."""
    folded = Hops()
    detectors = set()
    for name, values in hops.us.items():
        process, _, hop = name.partition(" ")
        if process.startswith("detector"):
            detectors.add(process)
            folded.us.setdefault(f"detectors {hop}", []).extend(values)
        else:
            folded.us[name] = values
    return folded, len(detectors)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("directory")
    ap.add_argument("--skip-steps", type=int, default=25, help="start-up steps left out (default 25: 0.1 s)")
    ap.add_argument("--rows", metavar="PREFIX", help="print bench rows named PREFIX/<hop>_p50_us")
    args = ap.parse_args()
    hops, last_ack, n = breakdown(load(args.directory), args.skip_steps)
    if n == 0:
        raise SystemExit("step_trace.py: no complete step in the trace")
    hops, detectors = fold_detectors(hops)
    period = statistics.median(hops.us["step period"])
    if args.rows:
        for name, values in hops.us.items():
            if name == "step period":
                continue
            key = name.replace(" -> ", "_to_").replace("+", "_").replace(" ", "_")
            print(f"{args.rows}/{key}_p50_us\t{statistics.median(values):.1f}\tus\t{args.rows}/step_period_p50_us\t{period:.1f}")
        return
    print(f"{n} steps, {detectors} detector processes (their rows pooled); times in us")
    print(f"{'hop':<40} {'p50':>8} {'p99':>8} {'share of p50 step':>18}")
    for name, values in hops.us.items():
        p50 = statistics.median(values)
        print(f"{name:<40} {p50:8.1f} {percentile(values, 0.99):8.1f} {100.0 * p50 / period:17.0f}%")
    print("last answer to arrive (a StepAck or the ActuatorCommand): " + ", ".join(f"{c} {100.0 * m / n:.0f}%" for c, m in sorted(last_ack.items(), key=lambda x: -x[1])))


if __name__ == "__main__":
    sys.exit(main())
