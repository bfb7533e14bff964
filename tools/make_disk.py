#!/usr/bin/env python3
"""Write a LAMMPS molecule template for one SPH disk of concentric rings.

Ring k (k = 0..K) holds 6k particles (1 at the centre) at radius k*dp, so a
disk has N = 1 + 3K(K+1) particles: 1, 7, 19, 37, 61, 91, 127, ...  The
rings fill a disk of radius R = (K + 1/2) dp; every particle gets the same
share of its area, V = pi R^2 / N, and mass m = rho0 V.  With --volumes
annulus each particle gets its ring's share of the annulus it stands for
instead: the centre pi dp^2 / 4 (the disk of radius dp / 2), every other
particle pi dp^2 / 3 (ring k's annulus from (k - 1/2) dp to (k + 1/2) dp,
2 pi k dp^2, over its 6k particles), the same total pi R^2; the equal
shares give the centre particle a third more than its area
(examples/brazilian/README.md: what that does to the stress there).  The paper's disk
(IMECE2016-67553, Table 2) is K = 4 (61 particles) with R = 3.026 mm,
so dp = 0.6724 mm and h = 1.5 dp = 1.0087 mm.

With --poles each ring k is turned so that its top two particles sit at
90 +- 30/k degrees (and its bottom two at 270 +- 30/k): the disk is then
mirror-symmetric about the y axis and rests on two rim particles under a
flat wall at either pole, as the Brazilian test loads it (the plain rings,
turned to put two rim particles under the wall, are not mirror-symmetric
about the load axis when K is even, and the disk rocks between the walls).

With --dem it writes the same disk as one LAMMPS granular particle (atom_style
sphere): diameter 2R and mass rho0 pi R^2, for the DEM twin of a scene.

Usage: make_disk.py --particles 61 --radius 3.026e-3 --rho0 11340 -o disk61.mol
       make_disk.py --particles 127 --poles --volumes annulus -o disk127-poles-annulus.mol
       make_disk.py --dem --radius 3.026e-3 -o dem-disk.mol
"""
import argparse
import math
import sys


def rings_for(particles):
    k = 0
    while 1 + 3 * k * (k + 1) < particles:
        k += 1
    if 1 + 3 * k * (k + 1) != particles:
        raise ValueError(f"{particles} is not 1 + 3K(K+1) (1, 7, 19, 37, 61, 91, 127, ...)")
    return k


def disk(rings, radius, poles=False):
    """Particle positions of a disk of the given number of rings and radius."""
    spacing = radius / (rings + 0.5)
    points = [(0.0, 0.0)]
    for k in range(1, rings + 1):
        offset = math.radians(90.0 - 30.0 / k) if poles else 0.0
        for j in range(6 * k):
            angle = offset + 2.0 * math.pi * j / (6 * k)
            points.append((k * spacing * math.cos(angle), k * spacing * math.sin(angle)))
    return spacing, points


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--particles", type=int, default=61, help="particles per disk (1 + 3K(K+1))")
    parser.add_argument("--radius", type=float, default=3.026e-3, help="disk radius (m)")
    parser.add_argument("--rho0", type=float, default=11340.0, help="reference density (kg/m^3)")
    parser.add_argument("--thickness", type=float, default=1.0,
                        help="out-of-plane thickness (m); 2D LAMMPS masses are per this thickness")
    parser.add_argument("--type", type=int, default=1, help="atom type of the particles")
    parser.add_argument("--poles", action="store_true",
                        help="turn each ring to put two particles at 90 +- 30/k degrees (Brazilian test)")
    parser.add_argument("--volumes", choices=["equal", "annulus"], default="equal",
                        help="each particle's share of the disk's area: equal (pi R^2 / N) or its ring's "
                             "annulus share (the centre pi dp^2 / 4, the others pi dp^2 / 3)")
    parser.add_argument("--dem", action="store_true", help="one granular particle instead of SPH rings")
    parser.add_argument("-o", "--output", required=True, help="molecule file to write")
    args = parser.parse_args(argv)
    if args.dem:
        return write_dem(args)

    try:
        rings = rings_for(args.particles)
    except ValueError as err:
        print(f"make_disk.py: {err}", file=sys.stderr)
        return 2
    spacing, points = disk(rings, args.radius, args.poles)
    n = len(points)
    mass = args.rho0 * math.pi * args.radius**2 * args.thickness / n
    masses = [mass] * n
    if args.volumes == "annulus":
        share = args.rho0 * math.pi * spacing**2 * args.thickness
        masses = [share / 4] + [share / 3] * (n - 1)
    h = 1.5 * spacing
    with open(args.output, "w") as out:
        out.write(f"# SPH disk: {n} particles in {rings + 1} rings, radius {args.radius:.6g} m, "
                  f"dp {spacing:.6g} m, h = 1.5 dp = {h:.6g} m, rho0 {args.rho0:g} kg/m^3 "
                  f"(tools/make_disk.py{' --poles' if args.poles else ''}"
                  f"{' --volumes annulus' if args.volumes == 'annulus' else ''})\n\n")
        out.write(f"{n} atoms\n")
        out.write(f"{sum(masses):.10g} mass\n\n")
        out.write("Coords\n\n")
        for i, (x, y) in enumerate(points, 1):
            out.write(f"{i} {x:.12g} {y:.12g} 0\n")
        out.write("\nTypes\n\n")
        for i in range(1, n + 1):
            out.write(f"{i} {args.type}\n")
        out.write("\nMasses\n\n")
        for i, m in enumerate(masses, 1):
            out.write(f"{i} {m:.12g}\n")
    each = (f"particle mass = {mass:.6g} kg" if args.volumes == "equal" else
            f"particle masses {masses[0]:.6g} kg (centre) and {masses[-1]:.6g} kg")
    print(f"wrote {args.output}: {n} particles, dp = {spacing:.6g} m, h = {h:.6g} m, "
          f"{each} (per {args.thickness:g} m thickness)")
    return 0


def write_dem(args):
    mass = args.rho0 * math.pi * args.radius**2 * args.thickness
    with open(args.output, "w") as out:
        out.write(f"# DEM disk: one granular particle, radius {args.radius:.6g} m, rho0 {args.rho0:g} kg/m^3, "
                  f"mass rho0 pi R^2 per {args.thickness:g} m (tools/make_disk.py --dem)\n\n")
        out.write("1 atoms\n\nCoords\n\n1 0 0 0\n")
        out.write(f"\nTypes\n\n1 {args.type}\n")
        out.write(f"\nDiameters\n\n1 {2 * args.radius:.12g}\n")
        out.write(f"\nMasses\n\n1 {mass:.12g}\n")
    print(f"wrote {args.output}: one granular disk, radius {args.radius:.6g} m, mass {mass:.6g} kg")
    return 0


if __name__ == "__main__":
    sys.exit(main())
