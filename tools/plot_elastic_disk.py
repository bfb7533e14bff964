#!/usr/bin/env python3
"""Plot the energy time series of examples/elastic-disk (energy.dat) to a PNG.

energy.dat has the columns step, time, total, kinetic, internal energy; its
first line names the disk (the deck's title).

Usage: plot_elastic_disk.py energy.dat elastic-disk-energy.png
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("series", help="energy.dat of in.elastic-disk")
    parser.add_argument("figure", help="PNG to write")
    args = parser.parse_args(argv)
    with open(args.series) as f:
        title = f.readline().lstrip("# ").split(" (")[0].strip()
    data = np.loadtxt(args.series, comments="#")
    time_us, total, kinetic, internal = data[:, 1] * 1e6, data[:, 2], data[:, 3], data[:, 4]
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(time_us, kinetic, label="kinetic")
    ax.plot(time_us, internal, label="internal (sum m e)")
    ax.plot(time_us, total, "k", lw=2, label="total")
    drift = (total[-1] - total[0]) / total[0]
    ax.set_xlabel("time (us)")
    ax.set_ylabel("energy per unit thickness (J/m)")
    ax.set_title(f"{title}: total energy changes {100 * drift:+.2f}%")
    ax.legend(loc="center right")
    fig.tight_layout()
    fig.savefig(args.figure, dpi=120)
    print(f"wrote {args.figure} (total energy change {100 * drift:+.2f}% over {time_us[-1]:.0f} us)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
