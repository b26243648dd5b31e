#!/usr/bin/env python3
"""Threshold margins of every pair from a `vtol-alfa eval --trace DIR` run: for each pair, the
closest the statistic came to its threshold in healthy flight (no-failure flights, and failure
flights before their onset, after the warm-up), the threshold, and the weakest detection among
the flights this pair detected first within the timeout.

"Closest" honours persistence: at each sample it takes the least extreme statistic of the last
`persistence_samples` scored samples, i.e. the threshold at which an alarm would just have
been raised there. So "healthy" is the largest threshold (smallest, for a one-sided "below" or
an effectiveness ratio) that would have given a false alarm, and "detected" the one at which
the weakest detection would have been lost. Samples a one-sided channel holds after a
contradiction (contradiction_hold_s, judged at the configured threshold) cannot alarm and are
left out. A second table gives, for every fault flight not detected within the timeout, each
pair's closest approach in that window: the margin by which it was missed.

  build/bin/vtol-alfa eval --config config/detection/alfa.yaml --trace out/trace
  /usr/bin/python3 tools/alfa/margins.py --trace out/trace [--timeout 5]

Needs numpy (Debian: python3-numpy, for /usr/bin/python3). It only reads traces.
"""
import argparse
import csv
import glob
import json
import os
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--trace", required=True, help="folder written by vtol-alfa eval --trace")
    ap.add_argument("--timeout", type=float, default=5.0, help="detection window after the onset, s")
    args = ap.parse_args()
    try:
        import numpy as np
    except ImportError:
        sys.exit("margins.py: Python module 'numpy' is missing; install the Debian package 'python3-numpy' "
                 "and run with /usr/bin/python3")

    metas = sorted(glob.glob(os.path.join(args.trace, "*.json")))
    if not metas:
        sys.exit(f"margins.py: no trace in {args.trace} (run vtol-alfa eval --trace {args.trace})")
    healthy = {}   # pair -> (closest exceedance, sequence)
    missed = {}    # sequence -> {pair: closest exceedance within the timeout}
    detected = {}  # pair -> list of (exceedance, sequence)
    info = {}
    for path in metas:
        with open(path) as f:
            meta = json.load(f)
        with open(path[:-5] + ".csv") as f:
            rows = list(csv.reader(f))
        col = {name: i for i, name in enumerate(rows[0])}
        data = np.array([[float(x) for x in r] for r in rows[1:]])
        stamp = data[:, 0]
        onset = meta["onset_ns"]
        for p in meta["pairs"]:
            name, direction, th = p["name"], p["direction"], p["threshold"]
            info[name] = p
            stat = data[:, col[name + ".statistic"]]
            ok = np.isfinite(stat) & (data[:, col[name + ".stabilised"]] > 0.5)
            # Exceedance: larger means closer to an alarm; the alarm needs exceedance > limit.
            sign = {"above": 1.0, "below": -1.0, "ratio_below": -1.0}.get(direction)
            exceed = np.abs(stat) if sign is None else sign * stat
            hold = int(p.get("contradiction_hold_samples", 0))
            if hold > 0 and sign is not None:
                contradiction = np.flatnonzero(ok & (-sign * stat > th))
                held = np.zeros(len(stat), bool)
                for c in contradiction:
                    held[c:c + hold] = True
                exceed = np.where(held, -np.inf, exceed)
            idx = np.flatnonzero(ok)
            n = max(1, int(p["persistence_samples"]))
            sustained = np.full(len(stat), -np.inf)
            for k in range(n - 1, len(idx)):
                sustained[idx[k]] = np.min(exceed[idx[k - n + 1:k + 1]])
            before = stamp < onset if onset is not None else np.ones(len(stamp), bool)
            if np.any(before & ok):
                v = float(np.max(sustained[before]))
                if name not in healthy or v > healthy[name][0]:
                    healthy[name] = (v, meta["sequence"])
            if (onset is not None and meta["outcome"] == "TP" and meta["first_alarm_pair"] == name):
                window = (stamp >= onset) & (stamp <= onset + args.timeout * 1e9)
                detected.setdefault(name, []).append((float(np.max(sustained[window])), meta["sequence"]))
            if onset is not None and meta["outcome"] == "FN":
                window = (stamp >= onset) & (stamp <= onset + args.timeout * 1e9)
                v = float(np.max(sustained[window])) if np.any(window) else -np.inf
                missed.setdefault(meta["sequence"], {})[name] = v

    def shown(p, v):
        return -v if p["direction"] in ("below", "ratio_below") else v

    print(f"{'pair':<12} {'model':<13} {'healthy':>8} {'threshold':>9} {'weakest':>8}  detected  (healthy at; weakest at)")
    for name, p in info.items():
        h = healthy.get(name)
        d = min(detected.get(name, []), default=None)
        th = p["threshold"] if p["direction"] != "below" else -p["threshold"]
        print(f"{name:<12} {p.get('model', 'arx'):<13} {shown(p, h[0]) if h else float('nan'):8.2f} {th:9.2f} "
              f"{shown(p, d[0]) if d else float('nan'):8.2f}  {len(detected.get(name, [])):8d}  "
              f"({h[1] if h else '-'}; {d[1] if d else '-'})")
    if missed:
        names = list(info)
        print(f"\nmissed within {args.timeout:g} s: closest approach per pair (threshold; healthy)")
        print(f"{'sequence':<64} " + " ".join(f"{n:>11}" for n in names))
        print(f"{'':<64} " + " ".join(f"{info[n]['threshold'] * (-1 if info[n]['direction'] == 'below' else 1):>5.2f};"
                                     f"{shown(info[n], healthy[n][0]) if n in healthy else float('nan'):>5.2f}" for n in names))
        for seq, by_pair in sorted(missed.items()):
            cells = []
            for n in names:
                v = by_pair.get(n, -np.inf)
                cells.append(f"{shown(info[n], v):>11.2f}" if np.isfinite(v) else f"{'-':>11}")
            print(f"{seq:<64} " + " ".join(cells))


if __name__ == "__main__":
    main()
