#!/usr/bin/env python3
"""Compare two jamming time series (fix ave/time files of in.jamming or
in.jamming-dem) column by column, as curves: the largest difference of each
observable over the run, relative to that observable's range in the first
file. Exits 1 when any exceeds the tolerance.

Usage: compare_series.py A.dat B.dat [--tolerance 0.01] [--exact]
  --exact   the rows must be identical (same seed, same rank count, or a
            run continued from restart files against the run done at once)
Of a step repeated in a file (a continued run appends from the step it
continued from) the first row counts.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_jamming import series_rows  # noqa: E402


def text_rows(path):
    """The data lines, the first of each step."""
    seen, rows = set(), []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        step = line.split()[0]
        if step not in seen:
            seen.add(step)
            rows.append(line)
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("a")
    parser.add_argument("b")
    parser.add_argument("--tolerance", type=float, default=0.01)
    parser.add_argument("--exact", action="store_true")
    args = parser.parse_args(argv)
    if args.exact:
        a, b = text_rows(args.a), text_rows(args.b)
        same = a == b
        print(f"compare_series: {args.a} and {args.b} {'identical' if same else 'differ'} ({len(a)} and {len(b)} rows)")
        return 0 if same else 1
    names, a = series_rows(args.a)
    _, b = series_rows(args.b)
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
