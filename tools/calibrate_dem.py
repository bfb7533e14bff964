#!/usr/bin/env python3
"""Normal stiffnesses of the DEM twin from the SPH disks (examples/jamming-dem).

Usage: calibrate_dem.py calibrate.P.1.dat calibrate.P.2.dat dem-stiffness.P.include [--figure F.png]

The two curves come from in.calibrate: a column of one and of two SPH disks
squeezed between two rigid walls; columns step, approach of the walls (m),
wall force (N/m). Each is fitted by a least-squares line through the origin,
giving the compliances c1 = approach / F of one disk and c2 of two. A column
of one disk has two disk-wall contacts; a column of two adds one disk-disk
contact. For LAMMPS hooke contacts (overlap = F / kn) the same columns give
c1 = 2 / kn_wall and c2 = 2 / kn_wall + 1 / kn_disk, so

    kn_wall = 2 / c1           (disk-wall contacts)
    kn_disk = 1 / (c2 - c1)    (disk-disk contacts)

and a column of any length then has the SPH compliance, each disk carrying
its share of the elastic deformation and each contact its penalty layers and
rim geometry. The values go into the include file as LAMMPS variables. The
script prints how far each SPH curve is from its line (the largest
deviation of F over the upper 90% of the approach).
"""
import argparse
import sys

import numpy as np


def fit(path):
    data = np.loadtxt(path, comments="#")
    approach, force = data[:, 1], data[:, 2]
    loaded = approach > 0
    approach, force = approach[loaded], force[loaded]
    k = float(np.sum(force * approach) / np.sum(approach * approach))
    upper = approach > 0.1 * approach.max()
    if np.any(force[upper] <= 0.0):
        first = approach[upper][force[upper] <= 0.0][0]
        sys.exit(f"calibrate_dem: the column of {path} carries no force at an approach of {first * 1e6:.3g} um "
                 "(over the upper 90% of the squeeze): its disks and walls do not stay in contact, so no "
                 "stiffness can be fitted; check the contact settings of in.calibrate (-var rim_points, -var P)")
    deviation = float(np.max(np.abs(force[upper] - k * approach[upper]) / force[upper]))
    return approach, force, k, deviation


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("one_disk")
    parser.add_argument("two_disks")
    parser.add_argument("include")
    parser.add_argument("--figure")
    args = parser.parse_args(argv)
    curves = [fit(args.one_disk), fit(args.two_disks)]
    c1, c2 = 1.0 / curves[0][2], 1.0 / curves[1][2]
    if c2 <= c1:
        print(f"calibrate_dem: two disks ({c2:.4g}) are not more compliant than one ({c1:.4g}): "
              "check the calibration runs", file=sys.stderr)
        return 1
    kn_wall, kn_disk = 2.0 / c1, 1.0 / (c2 - c1)
    with open(args.include, "w") as out:
        out.write(f"# DEM normal stiffnesses (N/m per m) from {args.one_disk} and {args.two_disks}\n"
                  f"# (tools/calibrate_dem.py): compliance of one disk c1 = {c1:.5g}, of two c2 = {c2:.5g} m per N/m;\n"
                  f"# largest deviations from the fitted lines {100 * curves[0][3]:.2f}% and {100 * curves[1][3]:.2f}%\n")
        out.write(f"variable        kn_disk equal {kn_disk:.6g}\n")
        out.write(f"variable        kn_wall equal {kn_wall:.6g}\n")
    print(f"calibrate_dem: kn_disk = {kn_disk:.4g}, kn_wall = {kn_wall:.4g} N/m per m (one disk {curves[0][2]:.4g}, "
          f"two {curves[1][2]:.4g}; straight within {100 * curves[0][3]:.2f}% and {100 * curves[1][3]:.2f}%) "
          f"-> {args.include}")
    if args.figure:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(5.5, 4))
        for (approach, force, k, _), label, colour in zip(curves, ("one disk", "two disks"), ("k", "b")):
            ax.plot(approach * 1e6, force / 1e3, ".", color=colour, ms=3, label=f"SPH, {label}")
            ax.plot(approach * 1e6, k * approach / 1e3, "-", color=colour, lw=0.8, label=f"fit {k:.3g} N/m per m")
        ax.set_xlabel("approach of the walls (um)")
        ax.set_ylabel("wall force (kN/m)")
        ax.set_title(f"DEM calibration: kn_disk = {kn_disk:.3g}, kn_wall = {kn_wall:.3g}", fontsize=10)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.figure, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
