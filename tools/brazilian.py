#!/usr/bin/env python3
"""Centre stresses of examples/brazilian against the closed form of its load.

Usage: brazilian.py OUT.png N [N ...]    (run in examples/brazilian after the decks)

Reads brazilian.N.force (time-averaged wall force F per unit thickness) and
the last snapshot of brazilian.N.dump (time-averaged total stress sigma_xx,
sigma_yy of each particle, from compute sphgran/stress/atom). Each wall
pushes two rim particles at +-alpha = +-30/K degrees from the load axis (K
rings, N = 1 + 3K(K+1)); the exact centre stresses of a disk of diameter D
under two such pairs of forces F/2 are
    sigma_xx = (2F / pi D) cos 3alpha,
    sigma_yy = -(2F / pi D) (2 cos alpha + cos 3alpha)
(the superposition of four Flamant fields and the disk's uniform
correction; alpha -> 0 gives the point load's 2F/pi D and -6F/pi D).
Prints the stress of the centre particle and the mean of its ring of six
neighbours against it, and plots the errors against the particles per disk.
"""
import argparse
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
import numpy as np  # noqa: E402

RADIUS = 3.026e-3    # the deck's disk radius


def last_snapshot(path):
    lines = open(path).read().split("ITEM: TIMESTEP")[-1].splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS")) + 1
    return np.array([[float(v) for v in line.split()] for line in lines[start:] if line.strip()])


def rings(n):
    return round((math.sqrt(9 + 12 * (n - 1)) - 3) / 6)


def two_point_centre_stress(force, n):
    """sigma_xx, sigma_yy at the centre for the deck's two loaded rim particles per wall."""
    alpha = math.radians(30.0 / rings(n))
    scale = 2 * force / (math.pi * 2 * RADIUS)
    return scale * math.cos(3 * alpha), -scale * (2 * math.cos(alpha) + math.cos(3 * alpha))


def centre_stresses(n):
    """F, and (sigma_xx, sigma_yy) of the centre particle and of the mean of its ring."""
    force = float(open(f"brazilian.{n}.force").read().split()[-1])
    rows = last_snapshot(f"brazilian.{n}.dump")
    distance = np.hypot(rows[:, 1], rows[:, 2])
    order = np.argsort(distance)
    centre = rows[order[0], 3:5]
    ring = rows[order[1:7], 3:5].mean(axis=0)
    return force, centre, ring


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("figure", help="PNG to write")
    parser.add_argument("sizes", nargs="+", type=int, help="particles per disk of the runs to read")
    args = parser.parse_args(argv)
    errors = {key: [] for key in ("xx centre", "xx ring", "yy centre", "yy ring")}
    print("| particles | F (N/m) | sigma_xx exact (MPa) | centre | ring | sigma_yy exact (MPa) | centre | ring |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for n in args.sizes:
        force, centre, ring = centre_stresses(n)
        exact = two_point_centre_stress(force, n)
        cells = []
        for k, name in enumerate(("xx", "yy")):
            cells.append(f"{exact[k] / 1e6:.3f}")
            for where, value in (("centre", centre[k]), ("ring", ring[k])):
                error = value / exact[k] - 1
                errors[f"{name} {where}"].append(error)
                cells.append(f"{value / 1e6:.3f} ({100 * error:+.1f}%)")
        print(f"| {n} | {force:.0f} | " + " | ".join(cells) + " |")
    fig, ax = plt.subplots(figsize=(6, 4))
    for key, style in (("xx centre", "o-"), ("xx ring", "o--"), ("yy centre", "s-"), ("yy ring", "s--")):
        ax.plot(args.sizes, [100 * max(abs(e), 1e-3) for e in errors[key]], style, label=f"sigma_{key}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("SPH particles per disk")
    ax.set_ylabel("|error| of the centre stress (%)")
    ax.set_title("Brazilian test against the two-point-load closed form")
    ax.set_xticks(args.sizes)
    ax.set_xticklabels([str(n) for n in args.sizes])
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.yaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
    ax.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.figure, dpi=120)
    print(f"wrote {args.figure}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
