#!/usr/bin/env python3
"""The particles of examples/oscillating-plate near the clamp, from the
plate.end.dump files the deck writes at its end, one panel per run.

Usage: plot_plate_lattice.py OUT.png LABEL=plate.end.dump [LABEL=plate.end.dump ...] [--xmax M]

Shows what a run did to the lattice: pairs of particles on the plate's
tensile side (the tensile instability) or a lattice gone irregular.
"""
import argparse
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("figure")
    parser.add_argument("dumps", nargs="+", help="LABEL=plate.end.dump")
    parser.add_argument("--xmax", type=float, default=0.07, help="right edge of the view in m (default 0.07)")
    args = parser.parse_args(argv)
    fig, axes = plt.subplots(len(args.dumps), 1, figsize=(10, 2.6 * len(args.dumps)), squeeze=False)
    for ax, item in zip(axes[:, 0], args.dumps):
        label, path = item.rsplit("=", 1)  # a label may hold "="
        rows = np.loadtxt(path, skiprows=9)
        x, y = rows[:, 1], rows[:, 2]
        near = x < args.xmax
        ax.scatter(x[near] * 1e3, y[near] * 1e3, s=3, c="k")
        ax.set_aspect("equal")
        ax.set_title(label, fontsize=10)
        ax.set_ylabel("y (mm)")
    axes[-1, 0].set_xlabel("x (mm)")
    fig.tight_layout()
    fig.savefig(args.figure, dpi=110)
    print(f"wrote {args.figure}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
