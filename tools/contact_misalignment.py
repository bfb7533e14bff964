#!/usr/bin/env python3
"""How far the contact forces of a jamming run miss the disks' centres.

Reads the contact dumps of examples/jamming/in.jamming (contacts.*.dump, the
columns of compute sphgran/contact/local: disk IDs, force on b, contact
point, branch vector b - a) and prints, per dump, the number of contacts,
their mean force and the force-weighted RMS (and the largest) of the sine of
the angle between force and branch vector. Between round rigid frictionless
disks that sine is 0; between deformable ones it is set by how much the
disks' outlines turn under their other contacts (of the order of the
force over G R), and by the contact law's own registration. A contact whose
force misses the line of centres by that sine exerts a torque of about
sine x |F| x R on each disk: what spins frictionless disks.

With --bins, all contacts of all dumps of a run binned by force: the RMS
sine per bin, and the least-squares line RMS sine = floor + slope x F
through the bins' values (a floor from the law, a slope from the
deformation).

Usage: contact_misalignment.py RUN_DIR [RUN_DIR ...] [--bins 8]
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_jamming import read_contacts  # noqa: E402


def misalignment(rows):
    """|F| and the sine of the angle between force and branch vector, per contact"""
    force, branch = rows[:, 2:4], rows[:, 6:8]
    magnitude = np.hypot(force[:, 0], force[:, 1])
    length = np.hypot(branch[:, 0], branch[:, 1])
    keep = (magnitude > 0) & (length > 0)
    cross = force[:, 0] * branch[:, 1] - force[:, 1] * branch[:, 0]
    return magnitude[keep], cross[keep] / (magnitude[keep] * length[keep])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", help="directories holding contacts.*.dump")
    parser.add_argument("--bins", type=int, default=0, help="bins of force for the floor and slope")
    args = parser.parse_args(argv)
    for run in args.runs:
        snapshots = read_contacts(run)
        if not snapshots:
            print(f"{run}: no contacts.*.dump")
            continue
        print(f"{run}:")
        print("     step  contacts   mean |F| (N/m)   RMS sine (force-weighted)   largest")
        forces, sines = [], []
        for step, rows in snapshots:
            magnitude, sine = misalignment(rows)
            if len(magnitude) == 0:
                continue
            forces.append(magnitude)
            sines.append(sine)
            weight = magnitude / magnitude.sum()
            print(f"  {step:7d}  {len(magnitude):8d}   {magnitude.mean():14.4g}   "
                  f"{np.sqrt((weight * sine ** 2).sum()):25.3e}   {np.abs(sine).max():.3e}")
        if args.bins > 0 and forces:
            magnitude, sine = np.concatenate(forces), np.concatenate(sines)
            edges = np.quantile(magnitude, np.linspace(0, 1, args.bins + 1))
            centres, values = [], []
            print("  force bin (N/m)           contacts   RMS sine")
            for low, high in zip(edges[:-1], edges[1:]):
                inside = (magnitude >= low) & (magnitude <= high)
                if inside.sum() < 2:
                    continue
                centres.append(magnitude[inside].mean())
                values.append(np.sqrt((sine[inside] ** 2).mean()))
                print(f"  {low:10.4g} - {high:10.4g}  {inside.sum():8d}   {values[-1]:.3e}")
            if len(centres) >= 2:
                slope, floor = np.polyfit(centres, values, 1)
                print(f"  RMS sine = {floor:.3e} + {slope:.3e} x F (F in N/m)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
