#!/usr/bin/env python3
"""Quasi-static check of a jamming run: the wall pressure P(phi) of the first
compression at one wall speed against the run at half that speed, in bins
of phi, and the pressure of the first compressed hold.

Usage: quasistatic_check.py FAST.dat SLOW.dat [FAST2.dat SLOW2.dat ...]
                            [--bin 0.01] [--from 0.85] [--tolerance 0.05]

The files are fix ave/time series of in.jamming or in.jamming-dem, in pairs
of one packing each (the run at one speed, then at half of it). Prints the
relative change of the bin means (slow / fast - 1) and exits 1 when any
bin or the hold changes by more than the tolerance. With several pairs
(an ensemble of packings) it compares the means over the packings at each
speed, and prints beside each bin the spread of the pairs' own changes
(their standard deviation over sqrt(pairs), the ensemble mean's
uncertainty): where a scene's P(phi) depends on when its packing orders,
which a small change of the protocol moves, one pair cannot tell a rate
dependence from that. A bin's mean is the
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
from plot_jamming import bin_means, first_compression, read_series  # noqa: E402


def first_hold(series):
    mask = (series["cycle"] == 1) & (series["stage"] == 2)
    return float(np.mean(series["p_walls"][mask]))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", metavar="FAST SLOW", help="pairs of series: fast, slow, fast, slow, ...")
    parser.add_argument("--bin", type=float, default=0.01)
    parser.add_argument("--from", dest="start", type=float, default=0.85)
    parser.add_argument("--tolerance", type=float, default=0.05)
    args = parser.parse_args(argv)
    if len(args.runs) % 2:
        parser.error("the series come in pairs (fast, slow) of one packing each")
    series = [read_series(path) for path in args.runs]
    pairs = [(series[k], series[k + 1]) for k in range(0, len(series), 2)]
    curves = [(first_compression(fast), first_compression(slow)) for fast, slow in pairs]
    # bins of the given width up to the largest phi every run reaches (a
    # rest narrower than half a bin joins the last bin)
    top = min(min(f[0].max(), s[0].max()) for f, s in curves)
    edges = np.arange(args.start, top, args.bin)
    if len(edges) > 1 and top - edges[-1] < 0.5 * args.bin:
        edges[-1] = top
    else:
        edges = np.append(edges, top)
    fast_bins = np.array([bin_means(*f, edges) for f, _ in curves])
    slow_bins = np.array([bin_means(*s, edges) for _, s in curves])
    holds = np.array([(first_hold(fast), first_hold(slow)) for fast, slow in pairs])
    ensemble = len(pairs) > 1
    worst = 0.0
    print("phi bin        P fast (MPa)  P slow (MPa)  change" + ("   pairs' changes: spread / sqrt(n)" if ensemble else ""))

    def row(label, fast, slow):
        change = slow.mean() / fast.mean() - 1.0
        spread = ""
        if ensemble:
            own = slow / fast - 1.0
            spread = f"   {100 * own.std(ddof=1) / np.sqrt(len(own)):5.1f}%  ({', '.join(f'{100 * c:+.1f}' for c in own)})"
        print(f"{label}  {fast.mean() / 1e6:12.3f}  {slow.mean() / 1e6:12.3f}  {100 * change:+6.1f}%{spread}")
        return abs(change)

    for k, (lo, hi) in enumerate(zip(edges[:-1], edges[1:])):
        if np.isnan(fast_bins[:, k]).any() or np.isnan(slow_bins[:, k]).any():
            continue
        worst = max(worst, row(f"{lo:.3f}-{hi:.3f}", fast_bins[:, k], slow_bins[:, k]))
    worst = max(worst, row("compressed hold", holds[:, 0], holds[:, 1]))
    ok = worst <= args.tolerance
    print(f"quasi-static check{f' (means over {len(pairs)} packings)' if ensemble else ''}: largest change "
          f"{100 * worst:.1f}%, tolerance {100 * args.tolerance:.0f}%: {'passed' if ok else 'NOT quasi-static'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
