#!/usr/bin/env python3
"""Period and amplitude decay of examples/oscillating-plate, and its figure.

Usage: plot_oscillating_plate.py OUT.png LABEL=tip.dat [LABEL=tip.dat ...]
Each tip.dat is fix ave/time output (step, tip deflection); the time step is
read from the 'dt' line the deck writes next to it (dt.txt) or given as
LABEL=tip.dat:dt. Prints, per file, the period from the zero crossings of the
deflection and the ratio of the last to the first peak, against the
thin-plate period of the default plate (--thin-plate-period for another
length: the deck prints it).
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

THIN_PLATE_PERIOD = 0.25406  # s, omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)), k L = 1.875, L = 0.2 m


def analyse(time, y):
    # deflection about its mean; upward zero crossings by linear interpolation,
    # or downward ones where two periods hold only one upward crossing (a
    # period longer than the run's nominal one puts the second beyond it)
    y0 = y - 0.5 * (y.max() + y.min())

    def crossings(upward):
        return [time[i] - y0[i] * (time[i + 1] - time[i]) / (y0[i + 1] - y0[i])
                for i in range(len(y0) - 1)
                if (y0[i] < 0.0 <= y0[i + 1] if upward else y0[i] >= 0.0 > y0[i + 1])]
    zeros = crossings(True)
    if len(zeros) < 2:
        zeros = crossings(False)
    period = float(np.mean(np.diff(zeros))) if len(zeros) >= 2 else float("nan")
    peaks = [y[i] for i in range(1, len(y) - 1) if y[i] >= y[i - 1] and y[i] > y[i + 1] and y[i] > 0]
    decay = peaks[-1] / peaks[0] if len(peaks) >= 2 else float("nan")
    return period, decay, len(peaks)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("figure", help="PNG to write")
    parser.add_argument("series", nargs="+", help="LABEL=tip.dat:dt")
    parser.add_argument("--thin-plate-period", type=float, default=THIN_PLATE_PERIOD,
                        help=f"reference period in s (default {THIN_PLATE_PERIOD}, L = 0.2 m)")
    args = parser.parse_args(argv)
    reference = args.thin_plate_period
    fig, ax = plt.subplots(figsize=(8, 4))
    for item in args.series:
        label, spec = item.split("=", 1)
        path, dt = spec.split(":")
        data = np.loadtxt(path, comments="#")
        time, y = data[:, 0] * float(dt), data[:, 1]
        period, decay, npeaks = analyse(time, y)
        print(f"{label}: period {period:.4f} s ({100 * (period / reference - 1):+.1f}% against "
              f"the thin-plate {reference} s), last/first of {npeaks} peaks {decay:.3f}")
        ax.plot(time, y * 1e3, label=f"{label}: T = {period:.4f} s")
    ax.axvline(reference, color="grey", ls=":", label=f"thin-plate period {reference} s")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("tip deflection (mm)")
    ax.set_title("oscillating plate, H = 0.02 m")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.figure, dpi=120)
    print(f"wrote {args.figure}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
