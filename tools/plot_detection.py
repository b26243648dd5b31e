#!/usr/bin/env python3
"""Plot one ALFA sequence's detection trace: commanded/measured signals, each pair's
measured output against its prediction, and each pair's statistic (windowed Z-score, or the
effectiveness ratio of an effectiveness channel) with its threshold, the ground-truth onset
(red) and the alarms (black) marked. Writes a PNG.

The trace is what `vtol-alfa eval --trace DIR` writes: DIR/<sequence>.csv (signals and
residuals per frame) and DIR/<sequence>.json (onset, pairs, alarms).

  build/bin/vtol-alfa eval --config config/detection/alfa.yaml --trace out/trace
  /usr/bin/python3 tools/plot_detection.py --trace out/trace --sequence NAME [--signals roll,pitch]
      [--pairs thrust,sideforce] [--window 40 15] --out out/NAME.png

Needs numpy and matplotlib (Debian: python3-numpy python3-matplotlib, for /usr/bin/python3).
It only reads traces; it does not run the detector.
"""
import argparse
import csv
import json
import os
import sys


def need(module, package):
    try:
        return __import__(module)
    except ImportError:
        sys.exit(f"plot_detection.py: Python module '{module}' is missing; install the Debian package "
                 f"'{package}' and run with /usr/bin/python3")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--trace", required=True, help="folder written by vtol-alfa eval --trace")
    ap.add_argument("--sequence", required=True, help="sequence name (trace file stem)")
    ap.add_argument("--signals", default="", help="comma-separated signals to draw commanded/measured of "
                    "(default: every signal with a commanded value)")
    ap.add_argument("--pairs", default="", help="comma-separated pairs (default: all)")
    ap.add_argument("--window", nargs=2, type=float, metavar=("BEFORE_S", "AFTER_S"),
                    help="time window around the onset (default: whole sequence)")
    ap.add_argument("--out", required=True, help="PNG to write")
    args = ap.parse_args()

    np = need("numpy", "python3-numpy")
    matplotlib = need("matplotlib", "python3-matplotlib")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    base = os.path.join(args.trace, args.sequence)
    for ext in (".csv", ".json"):
        if not os.path.exists(base + ext):
            sys.exit(f"plot_detection.py: {base + ext} not found (run vtol-alfa eval --trace {args.trace})")
    with open(base + ".json") as f:
        meta = json.load(f)
    with open(base + ".csv") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    data = np.array([[float(x) for x in r] for r in rows[1:]])
    col = {name: i for i, name in enumerate(header)}
    t0 = meta["first_stamp_ns"]
    t = (data[:, 0] - t0) * 1e-9
    onset = (meta["onset_ns"] - t0) * 1e-9 if meta["onset_ns"] is not None else None
    raises = [((a["stamp_ns"] - t0) * 1e-9, a["pair"]) for a in meta["alarms"] if a["raised"]]

    pairs = [p["name"] for p in meta["pairs"]]
    if args.pairs:
        wanted = args.pairs.split(",")
        unknown = [p for p in wanted if p not in pairs]
        if unknown:
            sys.exit(f"plot_detection.py: no pair {unknown} in the trace (have {pairs})")
        pairs = wanted
    signal_names = sorted({h.rsplit(".", 1)[0] for h in header[1:] if h.endswith(".commanded")
                           and h.rsplit(".", 1)[0] not in [p["name"] for p in meta["pairs"]]})
    if args.signals:
        signals = args.signals.split(",")
        missing = [s for s in signals if s + ".measured" not in col]
        if missing:
            sys.exit(f"plot_detection.py: no signal {missing} in the trace")
    else:
        signals = [s for s in signal_names if np.any(data[:, col[s + ".commanded"]] != 0.0)]

    panels = len(signals) + 2 * len(pairs)
    fig, axes = plt.subplots(panels, 1, figsize=(12, 1.9 * panels + 1), sharex=True, squeeze=False)
    axes = axes[:, 0]
    k = 0
    for s in signals:
        ax = axes[k]
        k += 1
        ax.plot(t, data[:, col[s + ".commanded"]], label="commanded", lw=1)
        ax.plot(t, data[:, col[s + ".measured"]], label="measured", lw=1)
        ax.set_ylabel(s)
        ax.legend(loc="upper left", fontsize=7)
    thresholds = {p["name"]: (p["threshold"], p["direction"]) for p in meta["pairs"]}
    for p in pairs:
        ax = axes[k]
        k += 1
        ax.plot(t, data[:, col[p + ".measured"]], label="measured", lw=1)
        ax.plot(t, data[:, col[p + ".prediction"]], label="prediction", lw=1)
        ax.set_ylabel(p + "\noutput", fontsize=8)
        ax.legend(loc="upper left", fontsize=7)
        ax = axes[k]
        k += 1
        ax.plot(t, data[:, col[p + ".statistic"]], label="statistic", lw=1, color="tab:purple")
        th, direction = thresholds[p]
        if direction in ("both", "above", "ratio_below"):
            ax.axhline(th, color="gray", ls=":")
        if direction in ("both", "below"):
            ax.axhline(-th, color="gray", ls=":")
        # An effectiveness channel's statistic is the ratio of its current gain to its history.
        ax.set_ylabel(p + ("\nratio" if direction == "ratio_below" else "\nZ-score"), fontsize=8)
        for rt, rp in raises:
            if rp == p:
                ax.axvline(rt, color="black", ls="--", lw=1)
    for ax in axes:
        if onset is not None:
            ax.axvline(onset, color="red", lw=1.2)
        ax.grid(alpha=0.3)
    if args.window and onset is not None:
        axes[0].set_xlim(onset - args.window[0], onset + args.window[1])
    axes[-1].set_xlabel("time since first frame (s)")
    title = f"{meta['sequence']}  ({meta['failed']}, {meta['outcome']})"
    if meta["first_detection_ns"] is not None:
        title += f"  first alarm {(meta['first_detection_ns'] - t0) * 1e-9:.2f} s by {meta['first_alarm_pair']}"
    axes[0].set_title(title, fontsize=9)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out, dpi=80)
    print(f"plot_detection.py: wrote {args.out}")


if __name__ == "__main__":
    main()
