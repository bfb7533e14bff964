#!/usr/bin/env python3
"""Per-disk contact torques of several contact laws at one state
(examples/jamming/in.torque): how much of the torque the laws share and how
much is each law's own.

Usage: contact_torques.py LABEL=FILE LABEL=FILE LABEL=FILE [...]

Each FILE is the fix ave/time vector output of in.torque (one row per disk:
the torque about its centre of mass, N m per m of thickness). Prints each
law's RMS torque, its correlation with the first law's and the RMS of their
difference; for the first three, the three-cornered hat: if each law's
torque is a shared part plus an error of its own, independent of the others'
and of the shared part, the pairwise differences' mean squares d_ab^2 =
s_a^2 + s_b^2 give each law's own error s_a, and the first law's shared part
is sqrt(RMS^2 - s_1^2). A negative s_a^2 (printed as 0) means that law's own
error is below what the other two resolve.
"""
import sys

import numpy as np


def read_torques(path):
    rows = [line.split() for line in open(path) if not line.startswith("#")]
    return np.array([float(r[1]) for r in rows[1:]])    # rows[0]: the step and the row count


def rms(x):
    return float(np.sqrt(np.mean(x ** 2)))


def three_cornered_hat(a, b, c):
    """the own errors' mean squares of a, b and c from their pairwise differences"""
    ab, ac, bc = rms(a - b) ** 2, rms(a - c) ** 2, rms(b - c) ** 2
    return 0.5 * (ab + ac - bc), 0.5 * (ab + bc - ac), 0.5 * (ac + bc - ab)


def main(argv):
    if len(argv) < 3 or any("=" not in a for a in argv):
        print(__doc__)
        return 2
    laws = [a.split("=", 1) for a in argv]
    torques = {label: read_torques(path) for label, path in laws}
    if len({len(t) for t in torques.values()}) != 1:
        print("contact_torques: the files hold different numbers of disks ("
              + ", ".join(f"{label} {len(t)}" for label, t in torques.items())
              + "): compare laws at one state of one run")
        return 2
    first_label = laws[0][0]
    first = torques[first_label]
    for label, _ in laws:
        t = torques[label]
        print(f"{label}: {len(t)} disks, RMS torque {rms(t):.4e}, correlation with {first_label} "
              f"{np.corrcoef(t, first)[0, 1]:+.3f}, RMS difference {rms(t - first):.4e} "
              f"({rms(t - first) / rms(first):.2f} of {first_label}'s RMS)")
    names = [label for label, _ in laws[:3]]
    own = three_cornered_hat(*(torques[n] for n in names))
    print("three-cornered hat, own error RMS: " +
          ", ".join(f"{n} {np.sqrt(max(s, 0.0)):.4e}" for n, s in zip(names, own)))
    print(f"{first_label}: own error {np.sqrt(max(own[0], 0.0)) / rms(first):.2f} of its RMS torque, "
          f"shared part {np.sqrt(rms(first) ** 2 - max(own[0], 0.0)) / rms(first):.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
