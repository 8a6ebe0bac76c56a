#!/usr/bin/env python3
"""The figure of `navbox-latency --plot FILE.png --plot-input HIST[:LABEL]...`
(cf. thesis Paper 3 Fig. 6): one panel per histogram file (its threads summed),
samples per 1 µs bin on a log scale against the wake-up latency, with the
file's minimum, average and maximum latency."""

import argparse
import csv
import json
import os
import sys


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("data", help="FILE_histograms.json that navbox-latency --plot FILE.png writes "
                                     "beside the PNG (with FILE_histograms.csv)")
    parser.add_argument("png", help="the figure to write (PNG)")
    args = parser.parse_args()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        print(f"plot_latency.py: {e}: install python3-matplotlib (sudo apt-get install python3-matplotlib)",
              file=sys.stderr)
        sys.exit(3)  # sim/plots/plot_script.cpp tells the user what to install
    with open(args.data, encoding="utf-8") as f:
        data = json.load(f)
    with open(os.path.join(os.path.dirname(os.path.abspath(args.data)), data["histograms_csv"]),
              newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    latency = [float(r["latency_us"]) for r in rows]
    histograms = data["histograms"]
    fig, axes = plt.subplots(len(histograms), 1, figsize=(14, 4.5 * len(histograms) + 0.8), squeeze=False,
                             constrained_layout=True)
    fig.suptitle("scheduler wake-up latency histograms (cf. thesis Paper 3 Fig. 6)", fontsize=14)
    for i, (h, a) in enumerate(zip(histograms, axes[:, 0])):
        counts = [float(r[h["column"]]) for r in rows]
        a.bar(latency, counts, width=1.0, align="edge", color=f"C{i}", label=h["label"])
        a.set_yscale("log")
        a.set_xlim(0, max(latency[-1], 1))
        low = min(h["min_us"]) if h["min_us"] else 0
        high = max(h["max_us"]) if h["max_us"] else 0
        avg = sum(h["avg_us"]) / len(h["avg_us"]) if h["avg_us"] else 0
        out = f", {h['overflows']} samples beyond the histogram" if h["overflows"] else ""
        a.set(title=f"{h['label']}: min / avg / max {low} / {avg:.0f} / {high} µs, {h['threads']} thread(s) "
                    f"summed{out}", xlabel="latency [µs]", ylabel="samples per 1 µs bin")
        a.grid(True, alpha=0.3)
        a.legend(loc="upper right", fontsize=9)
    fig.savefig(args.png, dpi=100)
    print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
