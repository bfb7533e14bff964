#!/usr/bin/env python3
"""Centre stresses of examples/brazilian against the closed form of its load.

Usage: brazilian.py OUT.png N [N ...]    (run in examples/brazilian after the decks)

Reads brazilian.N.force (time-averaged wall force F per unit thickness) and
the last snapshot of brazilian.N.dump (time-averaged total stress sigma_xx,
sigma_yy of each particle, from compute sphgran/stress/atom). Each wall
pushes two rim particles at +-alpha = +-30/K degrees from the load axis (K
rings, N = 1 + 3K(K+1)). The exact stress of a disk of diameter D under two
such pairs of forces F/2 is the superposition of the four forces' Flamant
fields (each force's radial field in the half-plane tangent at its point)
and the uniform tension F cos(alpha) / (pi R) that frees the rim; at the
centre
    sigma_xx = (2F / pi D) cos 3alpha,
    sigma_yy = -(2F / pi D) (2 cos alpha + cos 3alpha)
(alpha -> 0 gives the point load's 2F/pi D and -6F/pi D).
Prints three readings of the SPH stress near the centre, each against the
same reading of the exact field: the centre particle (against the centre's
closed form), the mean of its ring of six neighbours (against the exact
field's mean over the same six particles, which lies 10% / 3% below the
centre's in sigma_xx / sigma_yy at 61 particles: the field varies over dp),
and the kernel average sum_j W_j sigma_j / sum_j W_j over the particles
within 2h of the centre (h = 1.5 dp, against the same average of the
exact field); and plots the errors against the particles per disk.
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


def two_point_loads(n):
    """the deck's load: (angle from the pole, share of F) of each loaded rim
    particle of the top wall (the bottom wall's mirror it)"""
    alpha = math.radians(30.0 / rings(n))
    return [(alpha, 0.5), (-alpha, 0.5)]


def disk_stress(points, force, loads, radius=RADIUS):
    """(sigma_xx, sigma_yy, sigma_xy) at points (m x 2) inside a disk of the
    given radius pushed by vertical forces share F at angles a from the top
    pole and, mirrored, from the bottom one: their Flamant fields,
    -(2P / pi) (e . d) / r e (x) e with e the unit vector from the force's
    point and d its direction, and the uniform tension that frees the rim,
    F sum(share cos a) / (pi R)"""
    points = np.atleast_2d(points)
    stress = np.zeros((len(points), 3))
    for pole in (1.0, -1.0):
        for angle, share in loads:
            at = radius * np.array([math.sin(angle), pole * math.cos(angle)])
            direction = np.array([0.0, -pole])
            r = points - at
            distance = np.hypot(r[:, 0], r[:, 1])
            e = r / distance[:, None]
            radial = -(2 * share * force / math.pi) * np.maximum(e @ direction, 0.0) / distance
            stress += radial[:, None] * np.stack([e[:, 0] ** 2, e[:, 1] ** 2, e[:, 0] * e[:, 1]], axis=1)
    tension = force * sum(share * math.cos(angle) for angle, share in loads) / (math.pi * radius)
    stress[:, :2] += tension
    return stress


def spline_shape(q):
    """the cubic spline kernel of the pair style without its normalisation,
    at q = r / h"""
    q = np.asarray(q, dtype=float)
    return np.where(q < 1, 2 / 3 - q ** 2 + q ** 3 / 2, np.where(q < 2, (2 - q) ** 3 / 6, 0.0))


def readings(points, stress, spacing):
    """(sigma_xx, sigma_yy) of the particle nearest the centre, the mean of its
    six nearest neighbours, and the kernel average over 2h (h = 1.5 dp)"""
    distance = np.hypot(points[:, 0], points[:, 1])
    order = np.argsort(distance)
    h = 1.5 * spacing
    w = spline_shape(np.hypot(*(points - points[order[0]]).T) / h)
    return stress[order[0], :2], stress[order[1:7], :2].mean(axis=0), (w[:, None] * stress[:, :2]).sum(0) / w.sum()


def centre_stresses(n):
    """F, and the SPH and exact (sigma_xx, sigma_yy) of the centre particle, its
    ring and the kernel average"""
    force = float(open(f"brazilian.{n}.force").read().split()[-1])
    rows = last_snapshot(f"brazilian.{n}.dump")
    points = rows[:, 1:3]
    spacing = RADIUS / (rings(n) + 0.5)
    sph = readings(points, rows[:, 3:5], spacing)
    exact = readings(points, disk_stress(points, force, two_point_loads(n)), spacing)
    return force, sph, exact


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("figure", help="PNG to write")
    parser.add_argument("sizes", nargs="+", type=int, help="particles per disk of the runs to read")
    args = parser.parse_args(argv)
    places = ("centre", "ring", "kernel")
    errors = {f"{name} {where}": [] for name in ("xx", "yy") for where in places}
    print("| particles | F (N/m) | sigma_xx exact, centre (MPa) | centre | ring | kernel "
          "| sigma_yy exact, centre (MPa) | centre | ring | kernel |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for n in args.sizes:
        force, sph, exact = centre_stresses(n)
        cells = []
        for k, name in enumerate(("xx", "yy")):
            cells.append(f"{exact[0][k] / 1e6:.3f}")
            for where, value, reference in zip(places, sph, exact):
                error = value[k] / reference[k] - 1
                errors[f"{name} {where}"].append(error)
                cells.append(f"{value[k] / 1e6:.3f} ({100 * error:+.1f}%)")
        print(f"| {n} | {force:.0f} | " + " | ".join(cells) + " |")
    fig, ax = plt.subplots(figsize=(6, 4))
    for key, style in (("xx centre", "o-"), ("xx ring", "o--"), ("xx kernel", "o:"), ("yy centre", "s-"),
                       ("yy ring", "s--"), ("yy kernel", "s:")):
        ax.plot(args.sizes, [100 * max(abs(e), 1e-3) for e in errors[key]], style, label=f"sigma_{key}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("SPH particles per disk")
    ax.set_ylabel("|error| (%)")
    ax.set_title("Brazilian test against the two-point-load closed form\n"
                 "(centre particle, its ring of six, kernel average; each against the exact field's same reading)",
                 fontsize=8)
    ax.set_xticks(args.sizes)
    ax.set_xticklabels([str(n) for n in args.sizes])
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_yticks([0.5, 1, 2, 5, 10, 20, 50, 100])
    ax.yaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
    ax.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.figure, dpi=120)
    print(f"wrote {args.figure}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
