#!/usr/bin/env python3
"""Normal stiffnesses of the DEM twin from the SPH disks (examples/jamming-dem).

Usage: calibrate_dem.py calibrate.P.1.dat calibrate.P.2.dat dem-stiffness.P.include [--figure F.png]
                        [--model hertz|hooke] [--radius R]

The two curves come from in.calibrate: a column of one and of two SPH disks
squeezed between two rigid walls; columns step, approach of the walls (m),
wall force (N/m). With --model hooke (for the colour law and the particle
normals, whose columns are close to straight) each is fitted by a
least-squares line through the origin,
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

With --model hertz (the default, for the outline law, fix sphgran/contact's
default) the twin's contacts are LAMMPS GRANULAR hertz, F = kn
sqrt(R_eff delta) delta (R_eff = R against a wall, R / 2 between equal
disks of radius R, read from the first line of the one-disk column, which
in.calibrate writes, or --radius; 3.026 mm, the package's, for columns
that name none): the
outline law's penalty integrated over the overlap of two round outlines
grows so (Eq. 36's traction lambda_2 p over a width proportional to
sqrt(R_eff p)), and the SPH columns follow F ~ delta^1.5 within a few
percent. Each column is fitted by delta = h F^(2/3) through the origin:

    one disk:   h1 = 2 (kn_wall sqrt(R))^(-2/3)
    two disks:  h2 = h1 + (kn_disk sqrt(R / 2))^(-2/3)

The include then also names the model (dem_model) and the stiffness the
twin's time step uses (kn_step: the disk-disk contact's tangent stiffness
at an overlap of 0.1 R, the twin's limit of validity).
"""
import argparse
import re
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


def fit_hertz(path):
    """the column's delta = h F^(2/3) through the origin: approach, force, h and the
    largest deviation of F from the fit over the upper 90% of the approach"""
    approach, force, _, _ = fit(path)
    loaded = force > 0
    h = float(np.sum(approach[loaded] * force[loaded] ** (2 / 3)) / np.sum(force[loaded] ** (4 / 3)))
    upper = approach > 0.1 * approach.max()
    deviation = float(np.max(np.abs((approach[upper] / h) ** 1.5 / force[upper] - 1)))
    return approach, force, h, deviation


def column_radius(path):
    """the disks' radius that in.calibrate names on the column's first line, or None"""
    with open(path) as column:
        found = re.search(r"disk radius R ([-+0-9.eE]+) m", column.readline())
    return float(found.group(1)) if found else None


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("one_disk")
    parser.add_argument("two_disks")
    parser.add_argument("include")
    parser.add_argument("--figure")
    parser.add_argument("--model", choices=["hooke", "hertz"], default="hertz",
                        help="hertz for the outline law (fix sphgran/contact's default), whose columns follow "
                             "F ~ delta^1.5; hooke for the colour law and the particle normals (nearly straight)")
    parser.add_argument("--radius", type=float,
                        help="the disks' radius R (m); by default the one the column names, else 3.026e-3")
    args = parser.parse_args(argv)
    if args.radius is None:
        args.radius = column_radius(args.one_disk) or 3.026e-3
    # the one-disk column is the cleaner of the two (the two-disk column rings)
    deviation = {"hooke": fit(args.one_disk)[3], "hertz": fit_hertz(args.one_disk)[3]}
    other = "hooke" if args.model == "hertz" else "hertz"
    if deviation[other] < deviation[args.model] / 3:
        print(f"calibrate_dem: note: the one-disk column is {100 * deviation[args.model]:.0f}% off the {args.model} fit "
              f"and {100 * deviation[other]:.0f}% off a {other} one: --model {other} fits it better", file=sys.stderr)
    if args.model == "hertz":
        return hertz_twin(args)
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
        out.write("variable        dem_model index hooke\n")
        out.write(f"variable        kn_disk equal {kn_disk:.6g}\n")
        out.write(f"variable        kn_wall equal {kn_wall:.6g}\n")
    print(f"calibrate_dem: kn_disk = {kn_disk:.4g}, kn_wall = {kn_wall:.4g} N/m per m (one disk {curves[0][2]:.4g}, "
          f"two {curves[1][2]:.4g}; straight within {100 * curves[0][3]:.2f}% and {100 * curves[1][3]:.2f}%) "
          f"-> {args.include}")
    if args.figure:
        plot_fits(args.figure, [(a, f, k * a, f"fit {k:.3g} N/m per m") for a, f, k, _ in curves],
                  f"DEM calibration: kn_disk = {kn_disk:.3g}, kn_wall = {kn_wall:.3g}")
    return 0


def plot_fits(path, columns, title):
    """the SPH columns (approach, force) and the twin's (its force, a label), one disk and two"""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5.5, 4))
    for (approach, force, fitted, fit_label), label, colour in zip(columns, ("one disk", "two disks"), ("k", "b")):
        ax.plot(approach * 1e6, force / 1e3, ".", color=colour, ms=3, label=f"SPH, {label}")
        ax.plot(approach * 1e6, fitted / 1e3, "-", color=colour, lw=0.8, label=fit_label)
    ax.set_xlabel("approach of the walls (um)")
    ax.set_ylabel("wall force (kN/m)")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def hertz_twin(args):
    (a1, f1, h1, dev1), (a2, f2, h2, dev2) = fit_hertz(args.one_disk), fit_hertz(args.two_disks)
    if h2 <= h1:
        print(f"calibrate_dem: two disks ({h2:.4g}) are not more compliant than one ({h1:.4g}): "
              "check the calibration runs", file=sys.stderr)
        return 1
    radius = args.radius
    kn_wall = (2.0 / h1) ** 1.5 / np.sqrt(radius)
    kn_disk = (1.0 / (h2 - h1)) ** 1.5 / np.sqrt(0.5 * radius)
    # dF/d delta = 1.5 kn sqrt(R_eff delta) at delta = 0.1 R, R_eff = R / 2
    kn_step = 1.5 * kn_disk * np.sqrt(0.5 * radius * 0.1 * radius)
    with open(args.include, "w") as out:
        out.write(f"# DEM hertz contacts, F = kn sqrt(R_eff delta) delta, from {args.one_disk} and {args.two_disks}\n"
                  f"# (tools/calibrate_dem.py --model hertz, R = {radius:.6g} m): delta = h F^(2/3) with h1 = {h1:.5g},\n"
                  f"# h2 = {h2:.5g}; largest deviations from the fitted curves {100 * dev1:.2f}% and {100 * dev2:.2f}%\n")
        out.write("variable        dem_model index hertz\n")
        out.write(f"variable        kn_disk equal {kn_disk:.6g}\n")
        out.write(f"variable        kn_wall equal {kn_wall:.6g}\n")
        out.write(f"variable        kn_step index {kn_step:.6g}    # tangent stiffness at an overlap of 0.1 R (time step)\n")
    print(f"calibrate_dem: hertz kn_disk = {kn_disk:.4g}, kn_wall = {kn_wall:.4g} N/m^2 per m, kn_step = {kn_step:.4g} "
          f"N/m per m (curves within {100 * dev1:.2f}% and {100 * dev2:.2f}%) -> {args.include}")
    if args.figure:
        plot_fits(args.figure, [(a, f, (a / h) ** 1.5, f"fit delta = {h:.3g} F^(2/3)") for a, f, h in
                                ((a1, f1, h1), (a2, f2, h2))],
                  f"DEM calibration (hertz): kn_disk = {kn_disk:.3g}, kn_wall = {kn_wall:.3g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
