#!/usr/bin/env python3
"""Plot the energy time series of examples/elastic-disk (energy.dat) to a PNG.

Usage: plot_elastic_disk.py energy.dat elastic-disk-energy.png
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    data = np.loadtxt(argv[1], comments="#")
    step, total, kinetic, internal = data[:, 0], data[:, 1], data[:, 2], data[:, 3]
    time_us = step * 1e-7 * 1e6
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(time_us, kinetic, label="kinetic")
    ax.plot(time_us, internal, label="internal (sum m e)")
    ax.plot(time_us, total, "k", lw=2, label="total")
    drift = (total[-1] - total[0]) / total[0]
    ax.set_xlabel("time (us)")
    ax.set_ylabel("energy per unit thickness (J/m)")
    ax.set_title(f"vibrating 61-particle lead disk: total energy changes {100 * drift:+.2f}%")
    ax.legend(loc="center right")
    fig.tight_layout()
    fig.savefig(argv[2], dpi=120)
    print(f"wrote {argv[2]} (total energy change {100 * drift:+.2f}% over {time_us[-1]:.0f} us)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
