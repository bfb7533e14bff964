#!/usr/bin/env python3
"""Compare two jamming time series (fix ave/time files of in.jamming or
in.jamming-dem) column by column, as curves: the largest difference of each
observable over the run, relative to that observable's range in the first
file. Exits 1 when any exceeds the tolerance.

Usage: compare_series.py A.dat B.dat [--tolerance 0.01] [--exact]
  --exact   the files must be identical (same seed, same rank count)
"""
import argparse
import sys

import numpy as np


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("a")
    parser.add_argument("b")
    parser.add_argument("--tolerance", type=float, default=0.01)
    parser.add_argument("--exact", action="store_true")
    args = parser.parse_args(argv)
    if args.exact:
        same = open(args.a).read() == open(args.b).read()
        print(f"compare_series: {args.a} and {args.b} {'identical' if same else 'differ'}")
        return 0 if same else 1
    names = [line for line in open(args.a) if line.startswith("#")][-1].split()[1:]
    a = np.loadtxt(args.a, comments="#", ndmin=2)
    b = np.loadtxt(args.b, comments="#", ndmin=2)
    if a.shape != b.shape or not np.array_equal(a[:, 0], b[:, 0]):
        print(f"compare_series: {args.a} and {args.b} have different rows")
        return 1
    worst = 0.0
    for k, name in enumerate(names[1:], 1):
        span = np.ptp(a[:, k])
        diff = np.max(np.abs(a[:, k] - b[:, k]))
        rel = diff / span if span > 0 else (0.0 if diff == 0 else np.inf)
        worst = max(worst, rel)
        print(f"  {name:14s} largest difference {diff:.4g} = {rel:.2e} of its range")
    ok = worst <= args.tolerance
    print(f"compare_series: worst {worst:.2e} of range, tolerance {args.tolerance:g}: {'same curves' if ok else 'DIFFERENT'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
