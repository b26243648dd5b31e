#!/usr/bin/env python3
"""Wake-ups and CPU time per step of every process of one run, by process and thread.

Samples /proc every 0.3 s for the processes whose environment holds VTOL_DOMAIN_ID=DOMAIN
(the run's DDS domain) until they have all ended, keeping each thread's last counters:
voluntary context switches (the thread blocked and was woken again: a wake-up), involuntary
ones (preempted) and user+system CPU time. Divided by STEPS, they say what one lockstep step
costs the machine beyond the step trace's per-hop times (tools/step_trace.py): on 2 cores
shared by 16 processes a step is as fast as the wake-ups it takes. Cyclone's threads are
named: recvUC takes the unicast data, tev sends heartbeats and acknowledgements, the
process's own thread runs the component.

  tools/wakeups.py DOMAIN STEPS [--rows PREFIX]    (start it before the run; it waits 120 s for one)

STEPS is a number, or the plant's log (a glob pattern: read once the run has ended, its
"final step N" line gives N + 1).

--rows prints bench rows instead of the table: PREFIX/wakeups_per_step beside the number
of processes (their ratio: wake-ups per process per step) and PREFIX/cpu_us_per_step beside
the same steps' time in one process: --inprocess-s, vtol-scenario-loop's wall time of the
same flight (one thread), divided by STEPS.
Standard library only; Linux.
"""
import argparse
import collections
import glob
import os
import re
import time


def sample(domain):
    """{(pid, tid): (process, thread, voluntary, involuntary, cpu_ticks)} of the domain's vtol-* threads."""
    want = f"VTOL_DOMAIN_ID={domain}".encode()
    out = {}
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            if want not in open(f"/proc/{pid}/environ", "rb").read().split(b"\0"):
                continue
            process = os.path.basename(os.readlink(f"/proc/{pid}/exe"))
            if not process.startswith("vtol"):
                continue  # the shells that start them, this script
            for tid in os.listdir(f"/proc/{pid}/task"):
                status = open(f"/proc/{pid}/task/{tid}/status").read()
                fields = dict(line.split(":\t", 1) for line in status.splitlines() if ":\t" in line)
                stat = open(f"/proc/{pid}/task/{tid}/stat").read().rsplit(")", 1)[1].split()
                out[(pid, tid)] = (process, fields["Name"].strip(), int(fields["voluntary_ctxt_switches"]),
                                   int(fields["nonvoluntary_ctxt_switches"]), int(stat[11]) + int(stat[12]))
        except (FileNotFoundError, ProcessLookupError, PermissionError, KeyError, IndexError):
            continue
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("domain")
    ap.add_argument("steps")
    ap.add_argument("--rows", metavar="PREFIX")
    ap.add_argument("--inprocess-s", type=float, default=0.0)
    args = ap.parse_args()
    last = {}
    started, idle, t0 = False, 0, time.time()
    while True:
        now = sample(args.domain)
        last.update(now)
        if now:
            started, idle = True, 0
        elif started:
            idle += 1
            if idle > 6:  # ~2 s without a process: the run is over
                break
        elif time.time() - t0 > 120:
            raise SystemExit(f"wakeups.py: no process on domain {args.domain} within 120 s")
        time.sleep(0.3)
    if args.steps.isdigit():
        steps = int(args.steps)
    else:
        logs = [open(f).read() for f in glob.glob(args.steps)]
        found = [int(m) for log in logs for m in re.findall(r"final step (\d+) ", log)]
        if not found:
            raise SystemExit(f"wakeups.py: no 'final step' line in {args.steps}")
        steps = found[-1] + 1
    args.steps = steps
    hz = os.sysconf("SC_CLK_TCK")
    by_thread = collections.defaultdict(lambda: [0, 0, 0, set()])
    for (pid, _), (process, thread, voluntary, involuntary, ticks) in last.items():
        t = by_thread[(process, thread)]
        t[0] += voluntary
        t[1] += involuntary
        t[2] += ticks
        t[3].add(pid)
    per_step = lambda n: n / args.steps
    cpu_us = lambda ticks: ticks / hz / args.steps * 1e6
    wakeups = per_step(sum(t[0] for t in by_thread.values()))
    cpu = cpu_us(sum(t[2] for t in by_thread.values()))
    if args.rows:
        processes = len({pid for (pid, _) in last})
        print(f"{args.rows}/wakeups_per_step\t{wakeups:.1f}\tcount\t{args.rows}/processes\t{processes}")
        print(f"{args.rows}/cpu_us_per_step\t{cpu:.0f}\tus\tloop/inprocess_us_per_step\t{args.inprocess_s / args.steps * 1e6:.0f}")
        return
    print(f"{'process':<18}{'thread':<16}{'n':>3}{'woken/step':>11}{'preempted/step':>15}{'cpu us/step':>12}")
    for (process, thread), (v, n, ticks, pids) in sorted(by_thread.items(), key=lambda x: -x[1][0]):
        if per_step(v) >= 0.05:
            print(f"{process:<18}{thread:<16}{len(pids):>3}{per_step(v):11.2f}{per_step(n):15.2f}{cpu_us(ticks):12.1f}")
    print(f"{'all':<37}{wakeups:11.2f}{per_step(sum(t[1] for t in by_thread.values())):15.2f}{cpu:12.1f}")
    by_process = collections.defaultdict(int)
    for (process, _), t in by_thread.items():
        by_process[process] += t[2]
    print("cpu us/step by process (all its instances): " +
          ", ".join(f"{p} {cpu_us(c):.0f}" for p, c in sorted(by_process.items(), key=lambda x: -x[1])))


if __name__ == "__main__":
    main()
