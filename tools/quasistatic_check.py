#!/usr/bin/env python3
"""Quasi-static check of a jamming run: the wall pressure P(phi) of the first
compression at one wall speed against the run at half that speed, in bins
of phi, and the pressure of the first compressed hold.

Usage: quasistatic_check.py FAST.dat SLOW.dat [--bin 0.01] [--from 0.85] [--tolerance 0.05]

Both files are fix ave/time series of in.jamming or in.jamming-dem. Prints
the relative change of the bin means (slow / fast - 1) and exits 1 when any
bin or the hold changes by more than the tolerance. A bin's mean is the
average over phi of the pressure interpolated linearly between the rows,
not the mean of the rows in it: the rows of two runs fall at other phases
of the bin, and on a steep P(phi) the mean of the rows moves with the
phase by up to half a row's slope (2.5% in the bin above the onset of the
jamming example), while the interpolated average agrees within 0.2% with
a series ten times denser (examples/jamming/README.md, "Quasi-static").
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_jamming import bin_means, read_series  # noqa: E402


def first_compression(series):
    mask = (series["cycle"] == 1) & (series["stage"] == 1)
    return series["phi"][mask], series["p_walls"][mask]


def first_hold(series):
    mask = (series["cycle"] == 1) & (series["stage"] == 2)
    return float(np.mean(series["p_walls"][mask]))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("fast")
    parser.add_argument("slow")
    parser.add_argument("--bin", type=float, default=0.01)
    parser.add_argument("--from", dest="start", type=float, default=0.85)
    parser.add_argument("--tolerance", type=float, default=0.05)
    args = parser.parse_args(argv)
    fast, slow = read_series(args.fast), read_series(args.slow)
    (phi_f, p_f), (phi_s, p_s) = first_compression(fast), first_compression(slow)
    # bins of the given width up to the largest phi both runs reach (a rest
    # narrower than half a bin joins the last bin)
    top = min(phi_f.max(), phi_s.max())
    edges = np.arange(args.start, top, args.bin)
    if len(edges) > 1 and top - edges[-1] < 0.5 * args.bin:
        edges[-1] = top
    else:
        edges = np.append(edges, top)
    worst = 0.0
    print("phi bin        P fast (MPa)  P slow (MPa)  change")
    for lo, hi, a, b in zip(edges[:-1], edges[1:], bin_means(phi_f, p_f, edges), bin_means(phi_s, p_s, edges)):
        if np.isnan(a) or np.isnan(b):
            continue
        change = b / a - 1.0
        worst = max(worst, abs(change))
        print(f"{lo:.3f}-{hi:.3f}  {a / 1e6:12.3f}  {b / 1e6:12.3f}  {100 * change:+6.1f}%")
    hold_f, hold_s = first_hold(fast), first_hold(slow)
    change = hold_s / hold_f - 1.0
    worst = max(worst, abs(change))
    print(f"compressed hold {hold_f / 1e6:10.3f}  {hold_s / 1e6:12.3f}  {100 * change:+6.1f}%")
    ok = worst <= args.tolerance
    print(f"quasi-static check: largest change {100 * worst:.1f}%, tolerance {100 * args.tolerance:.0f}%: "
          f"{'passed' if ok else 'NOT quasi-static'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
