#!/usr/bin/env python3
"""Centre stresses of examples/brazilian against the point-load solution.

Usage: brazilian.py OUT.png N [N ...]    (run in examples/brazilian after the decks)

Reads brazilian.N.force (time-averaged wall force F per unit thickness) and
the last snapshot of brazilian.N.dump (time-averaged rho, e, s_xx, s_yy per
particle), forms the total stress sigma = s - p(rho, e) with the
Mie-Grueneisen EOS of lead (Eq. 27-32), and estimates the stress at the
disk centre by the SPH (Shepard) interpolation
sigma(0) = sum_j V_j sigma_j W(r_j) / sum_j V_j W(r_j), h = 1.5 dp.
Prints the errors against sigma_xx = +2F/(pi D), sigma_yy = -6F/(pi D) and
plots them against the number of particles per disk.
"""
import argparse
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

RHO0, C0, S, GAMMA = 11340.0, 1190.0, 1.8, 2.0
RADIUS = 3.026e-3


def pressure(rho, e):
    a0 = RHO0 * C0 * C0
    b0 = a0 * (1 + 2 * (S - 1))
    c0 = a0 * (2 * (S - 1) + 3 * (S - 1) ** 2)
    eta = rho / RHO0 - 1
    hugoniot = a0 * eta + b0 * eta**2 + c0 * eta**3 if eta > 0 else a0 * eta
    return (1 - 0.5 * GAMMA * eta) * hugoniot + GAMMA * rho * e


def kernel(r, h):
    q = r / h
    t, u = max(2 - q, 0.0), max(1 - q, 0.0)
    return 15 / (7 * math.pi * h * h) * (t**3 - 4 * u**3) / 6


def last_snapshot(path):
    lines = open(path).read().split("ITEM: TIMESTEP")[-1].splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS")) + 1
    return [[float(v) for v in line.split()] for line in lines[start:] if line.strip()]


def centre_stress(n):
    force = float(open(f"brazilian.{n}.force").read().split()[-1])
    rings = round((math.sqrt(9 + 12 * (n - 1)) - 3) / 6)
    dp = RADIUS / (rings + 0.5)
    h = 1.5 * dp
    mass = RHO0 * math.pi * RADIUS**2 / n
    num_xx = num_yy = den = 0.0
    for _, x, y, rho, e, sxx, syy in last_snapshot(f"brazilian.{n}.dump"):
        w = mass / rho * kernel(math.hypot(x, y), h)
        p = pressure(rho, e)
        num_xx += w * (sxx - p)
        num_yy += w * (syy - p)
        den += w
    return force, num_xx / den, num_yy / den


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("figure", help="PNG to write")
    parser.add_argument("sizes", nargs="+", type=int, help="particles per disk of the runs to read")
    args = parser.parse_args(argv)
    sizes = args.sizes
    diameter = 2 * RADIUS
    errors_xx, errors_yy = [], []
    print("| particles | F (N/m) | sigma_xx (MPa) | 2F/(pi D) | error | sigma_yy (MPa) | -6F/(pi D) | error |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for n in sizes:
        force, sxx, syy = centre_stress(n)
        exact_xx, exact_yy = 2 * force / (math.pi * diameter), -6 * force / (math.pi * diameter)
        errors_xx.append(sxx / exact_xx - 1)
        errors_yy.append(syy / exact_yy - 1)
        print(f"| {n} | {force:.0f} | {sxx / 1e6:.3f} | {exact_xx / 1e6:.3f} | {100 * errors_xx[-1]:+.1f}% "
              f"| {syy / 1e6:.3f} | {exact_yy / 1e6:.3f} | {100 * errors_yy[-1]:+.1f}% |")
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(sizes, [100 * abs(e) for e in errors_xx], "o-", label="sigma_xx (tension across the load line)")
    ax.plot(sizes, [100 * abs(e) for e in errors_yy], "s-", label="sigma_yy (compression along it)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("SPH particles per disk")
    ax.set_ylabel("|error| of the centre stress (%)")
    ax.set_title("Brazilian test against the point-load solution")
    ax.set_xticks(sizes)
    ax.set_xticklabels([str(n) for n in sizes])
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.yaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
    ax.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_yticks([5, 10, 20, 50, 100])
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.figure, dpi=120)
    print(f"wrote {args.figure}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
