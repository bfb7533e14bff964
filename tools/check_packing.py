#!/usr/bin/env python3
"""Check a packing written by examples/jamming/in.prepare on its own terms:
no two disks overlap and no disk crosses a wall of the container [0, L]^2.
The radii come from the command line (the scene's R and the large disks'
ratio), the container from the file's header line."""
import argparse
import re
import sys

import numpy as np


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("include", help="disks.N.SIZES.include from in.prepare")
    parser.add_argument("--radius", type=float, default=3.026e-3, help="radius of molecule 'disk' (m)")
    parser.add_argument("--ratio", type=float, default=1.4, help="radius of 'large' over 'disk'")
    parser.add_argument("--count", type=int, help="the number of disks the file must hold")
    args = parser.parse_args()

    text = open(args.include).read()
    side = float(re.search(r"container (\S+) m", text).group(1))
    rows = re.findall(r"^create_atoms 0 single (\S+) (\S+) 0 mol (\w+)", text, re.M)
    centres = np.array([[float(x), float(y)] for x, y, _ in rows])
    radii = np.array([args.radius * (args.ratio if mol == "large" else 1.0) for _, _, mol in rows])
    if args.count is not None and len(rows) != args.count:
        sys.exit(f"check_packing: {len(rows)} disks in {args.include}, expected {args.count}")

    gap = np.linalg.norm(centres[:, None, :] - centres[None, :, :], axis=2) - (radii[:, None] + radii[None, :])
    np.fill_diagonal(gap, np.inf)
    wall_gap = np.min(np.concatenate([centres - radii[:, None], side - centres - radii[:, None]], axis=1), axis=1)
    phi = np.sum(np.pi * radii**2) / side**2
    print(f"check_packing: {len(rows)} disks, phi {phi:.4f}, smallest gap between disks "
          f"{gap.min() / args.radius:.2e} R, to a wall {wall_gap.min() / args.radius:.2e} R")
    if gap.min() < 0 or wall_gap.min() < 0:
        sys.exit("check_packing: disks overlap each other or a wall")


if __name__ == "__main__":
    main()
