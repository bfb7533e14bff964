#!/usr/bin/env python3
"""The registration of a squeezed disk, statically, outside LAMMPS: the torque
two frictionless walls exert on a disk of tools/make_disk.py's rings squeezed
between them, as the disk is turned through one rim spacing, for several ways
of passing the walls' load to the rim particles (bench/README.md,
"Registration of a squeezed disk", measures it in LAMMPS).

The disk is the pair style's linearised corrected operator with plane-strain
Hooke (tools/brazilian_static_model.py); each wall is a penalty on the
overlap of the disk's surface (a curve through the rim particles, d0/2
further out) with Eq. 36's stiffness E / d0 against a rigid body, per unit
length of the surface times Eq. 43's V W(d0) (the outline law's weight, so
that a contact is as wide as in the runs). The overlap is sampled at points
of the curve, each sample's force passed to the rim particles by the
curve's weights. The disk is held at its orientation (a Lagrange multiplier
on its rotation, another on x-translation); the walls' torque over F_n R at
the orientations of one rim spacing is the registration.

Load paths (--law):
  particles   the rim particles alone (the colour law without rim points)
  points N    the rim particles and N Catmull-Rom points between each pair,
              1/(N+1) of the weight each (rim_points N)
  outline     the Catmull-Rom curve sampled densely (the outline law's
              integral; its circles differ from the cubic by 4e-4 d0)
  bspline     the uniform cubic B-spline of the rim particles sampled densely:
              a smoothing curve whose weights spread each sample over three
              or four particles (the outline law's curve bspline); with
              --degree 5 or 7 the quintic or septic B-spline, over six or
              eight (candidates, not in the package)
  spread      the outline's points (the Catmull-Rom curve), each loading the
              particles by the B-spline's weights plus the least change that
              places it there (sum 1, first moment the point: both momenta
              exact, as the outline law's weights; a candidate cure)

Usage: registration_static_model.py [--particles 37 61 127] [--law outline]
                                    [--squeeze 0.1] [--turns 12] [--degree 3]
                                    [--span 60] [--hourglass 5]
"""
import argparse
import math

import numpy as np

from brazilian_static_model import (RADIUS, RHO0, SHEAR, SOUND, corrected_weights, elastic_operator,
                                    hourglass_stiffness, kernel, ring_disk)


def catmull_rom_weights(t):
    return np.array([(-t + 2 * t * t - t ** 3) / 2, (2 - 5 * t * t + 3 * t ** 3) / 2,
                     (t + 4 * t * t - 3 * t ** 3) / 2, (-t * t + t ** 3) / 2])


def bspline_weights(t, degree=3):
    """the uniform B-spline's weights at t of a segment for its degree + 1
    control points, from (degree - 1) / 2 before the segment's first particle
    on (degree odd): the cardinal B-spline sum_k (-1)^k C(n+1, k) (x - k)_+^n / n!"""
    def cardinal(x):
        return sum((-1) ** k * math.comb(degree + 1, k) * max(x - k, 0.0) ** degree
                   for k in range(degree + 2)) / math.factorial(degree)
    return np.array([cardinal(t + degree - m) for m in range(degree + 1)])


def control_points(rim, k, degree):
    """the rim particles that weigh on segment k (from rim[k] to rim[k + 1])"""
    first = k - (degree - 1) // 2
    return [rim[(first + m) % len(rim)] for m in range(degree + 1)]


def placed_weights(base, quad, points, target):
    """the least change of the weights base that keeps their sum 1 and places
    their point at target (the outline law's construction)"""
    a = np.vstack([np.ones(4), points[quad, 0], points[quad, 1]])
    c = np.array([1.0, target[0], target[1]])
    return base + a.T @ np.linalg.solve(a @ a.T, c - a @ base)


def samples(points, rim, law, points_between, degree=3, dense=24):
    """per sample: the four rim particles (prev, a, b, next), their weights, and the
    sample's share of a rim spacing"""
    out = []
    m = len(rim)
    for k in range(m):
        quad = [rim[(k - 1) % m], rim[k], rim[(k + 1) % m], rim[(k + 2) % m]]
        if law == "spread":    # the cubic's points, loaded by B-spline weights placed there
            for p in range(dense):
                t = (p + 0.5) / dense
                target = catmull_rom_weights(t) @ points[quad]
                out.append((quad, placed_weights(bspline_weights(t), quad, points, target), 1.0 / dense))
            continue
        if law == "particles":
            out.append((quad, np.array([0.0, 1.0, 0.0, 0.0]), 1.0))
        elif law == "points":
            share = 1.0 / (points_between + 1)
            out.append((quad, np.array([0.0, 1.0, 0.0, 0.0]), share))
            for p in range(1, points_between + 1):
                out.append((quad, catmull_rom_weights(p * share), share))
        elif law == "outline":
            for p in range(dense):
                out.append((quad, catmull_rom_weights((p + 0.5) / dense), 1.0 / dense))
        else:
            spread = control_points(rim, k, degree)
            for p in range(dense):
                out.append((spread, bspline_weights((p + 0.5) / dense, degree), 1.0 / dense))
    return out


def wall_torque(points, spacing, stiffness, rim_samples, squeeze, contact_stiffness, shrink=0.0):
    """equilibrium between the walls y = +-(RADIUS - squeeze spacing), the disk held at
    its orientation: the walls' total force on the top and their torque; shrink: how
    far inside the rim circle the curve lies at its particles (the B-spline's), added
    to the surface's offset so that every law is squeezed alike"""
    n = len(points)
    wall = RADIUS - squeeze * spacing
    rows, gaps, shares = [], [], []
    for quad, beta, share in rim_samples:
        y = beta @ points[quad, 1]
        side = 1.0 if y > 0 else -1.0    # the nearer wall
        row = np.zeros(2 * n)
        for m, j in enumerate(quad):
            row[2 * j + 1] += side * beta[m]
        rows.append(row)
        gaps.append(side * y + 0.5 * spacing + shrink - wall)    # overlap at u = 0
        shares.append(share)
    rows, gaps, shares = np.array(rows), np.array(gaps), np.array(shares)
    # hold x-translation and rotation (their multipliers are the holding force, torque)
    hold = np.zeros((2, 2 * n))
    hold[0, 0::2] = 1.0
    hold[1, 0::2] = -points[:, 1]
    hold[1, 1::2] = points[:, 0]
    active = gaps > 0
    for _ in range(50):
        k = contact_stiffness * shares * active
        system = np.block([[stiffness + rows.T @ (k[:, None] * rows), hold.T], [hold, np.zeros((2, 2))]])
        rhs = np.concatenate([-rows.T @ (k * gaps), np.zeros(2)])
        u = np.linalg.solve(system, rhs)[:2 * n]
        overlap = gaps + rows @ u
        now = overlap > 0
        if np.array_equal(now, active):
            break
        active = now
    push = contact_stiffness * shares * np.maximum(overlap, 0.0)    # along -side on each sample
    force = -rows.T @ push    # on the particles (y components, signed by the wall)
    torque = np.sum(points[:, 0] * force[1::2] - points[:, 1] * force[0::2])
    top = np.array([r[1::2].sum() > 0 for r in rows])
    return push[top].sum(), torque


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--particles", type=int, nargs="+", default=[37, 61, 127])
    parser.add_argument("--law", choices=["particles", "points", "outline", "bspline", "spread"], default="outline")
    parser.add_argument("--points-between", type=int, default=2)
    parser.add_argument("--squeeze", type=float, default=0.1, help="each wall's approach, in d0")
    parser.add_argument("--turns", type=int, default=12, help="orientations across one rim spacing")
    parser.add_argument("--degree", type=int, choices=[3, 5, 7], default=3, help="the B-spline's (--law bspline)")
    parser.add_argument("--span", type=float, default=0.0,
                        help="the turns' range in degrees (default: one rim spacing; 60: the rings' common period)")
    parser.add_argument("--hourglass", type=float, default=0.0, metavar="ALPHA",
                        help="the disk with hourglass control's energy (pair_style sphgran/elastic lagrangian total"
                             " hourglass ALPHA, linearised: brazilian_static_model.py --hourglass-order 1)")
    args = parser.parse_args(argv)
    span = f"{args.span:g} degrees" if args.span > 0.0 else "one rim spacing"
    print(f"law {args.law}: the walls' torque / (F_n R) over {args.turns} turns of {span},"
          f" squeeze {args.squeeze} d0 at each wall")
    for n in args.particles:
        rings = round((math.sqrt(9 + 12 * (n - 1)) - 3) / 6)
        base, spacing = ring_disk(rings, True)
        volumes = np.full(len(base), math.pi * RADIUS ** 2 / len(base))
        w, _ = kernel(1.5 * spacing)
        youngs = 9 * RHO0 * SOUND ** 2 * SHEAR / (3 * RHO0 * SOUND ** 2 + SHEAR)
        # Eq. 36 against a rigid wall, per unit length, with Eq. 43's V W(d0)
        contact_stiffness = youngs / spacing * volumes[0] * w(spacing)
        radius = np.hypot(base[:, 0], base[:, 1])
        rim_radius = radius.max()
        step = math.radians(args.span) if args.span > 0.0 else 2 * math.pi / (6 * rings)
        ratios = []
        for turn in range(args.turns):
            angle = step * turn / args.turns
            rotation = np.array([[math.cos(angle), -math.sin(angle)], [math.sin(angle), math.cos(angle)]])
            points = base @ rotation.T
            rim = [i for i in np.argsort(np.arctan2(points[:, 1], points[:, 0]))
                   if abs(np.hypot(*points[i]) - rim_radius) < 0.1 * spacing]
            weights = corrected_weights(points, volumes, 1.5 * spacing)
            _, _, stiffness = elastic_operator(points, volumes, weights)
            if args.hourglass > 0.0:
                stiffness = stiffness + hourglass_stiffness(points, volumes, weights, 1.5 * spacing, args.hourglass, 1)
            shrink = 0.0
            if args.law == "bspline":
                shrink = rim_radius - np.hypot(*(bspline_weights(0.0, args.degree) @
                                                 points[control_points(rim, 0, args.degree)]))
            force, torque = wall_torque(points, spacing, stiffness,
                                        samples(points, rim, args.law, args.points_between, args.degree),
                                        args.squeeze,
                                        contact_stiffness * spacing, shrink)
            ratios.append(torque / (force * RADIUS))
        ratios = np.array(ratios)
        print(f"{n:5d} particles: max |torque| / (F_n R) {np.abs(ratios).max():.2e}  "
              f"(" + " ".join(f"{r:+.1e}" for r in ratios) + ")")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
