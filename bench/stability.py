#!/usr/bin/env python3
"""Where the SPH method fails: a stability map of head-on collisions of two
SPH disks (bench/stability/in.impact), and where DEM fails: the packing
fraction at which the DEM twin's overlaps pass 10% of the radius.

Usage: bench/stability.py LMP OUT_DIR [--particles 19] [--jobs 2] [--dem DEM_RUN_DIR]
                          [--contact "normal outline curve bspline"]

For each cell (time step as a fraction of the stable step, impact speed,
artificial viscosity on/off, artificial stress on/off, boundary threshold)
the run is classified by measured criteria, in this order:
  refused          LAMMPS stops with the time-step error of fix sphgran/integrate
  blown up         the runaway or non-finite-state error, or lost atoms
  fragmented       a disk ends wider along x than 1.25 x its starting width
  interpenetrated  the largest contact penetration passes 0.5 d0, or the disks
                   end less than one radius apart (they passed into each other)
  stable           none of these
Writes stability.csv, stability.png and stability.md into OUT_DIR. The contact
law is the colour law unless --contact names another (the committed
stability.csv; fix sphgran/contact's own default is the outline law).
"""
import argparse
import concurrent.futures
import csv
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
FRACTIONS = [0.25, 0.5, 0.75, 0.9, 1.0, 1.5, 2.0]
SPEEDS = [1, 5, 20, 50, 100, 200]
PANELS = [  # (label, pair options, threshold)
    ("AV on, AS on, threshold 0.875", "", 0.875),
    ("AV off, AS on", "viscosity off", 0.875),
    ("AV on, AS off", "artificial_stress off", 0.875),
    ("AV off, AS off", "viscosity off artificial_stress off", 0.875),
    ("AV on, AS on, threshold 0.80", "", 0.80),
    ("AV on, AS on, threshold 0.95", "", 0.95),
]
OUTCOMES = ["stable", "interpenetrated", "fragmented", "blown up", "refused"]
RADIUS = 3.026e-3


def classify(log_text):
    if "above the stable limit" in log_text:
        return "refused", np.nan
    if re.search(r"runaway|non-finite|Lost atoms", log_text):
        return "blown up", np.nan
    error = re.search(r"ERROR.*", log_text)
    if error:    # anything else is a broken run, not a measurement
        raise RuntimeError(f"stability: a cell failed to run: {error.group(0)}")
    blocks, header = [], None    # thermo blocks of the log; the last is the collision
    for line in log_text.splitlines():
        fields = line.split()
        if fields[:2] == ["Step", "Time"]:
            header = fields
            blocks.append((header, []))
            continue
        if header and len(fields) == len(header):
            try:
                blocks[-1][1].append([float(v) for v in fields])
            except ValueError:
                header = None
        else:
            header = None
    header, rows = blocks[-1]
    data = np.array(rows)
    first, last = data[0], data[-1]
    penetration = data[:, header.index("f_contact[3]")].max()
    spread = header.index("v_spread")
    if last[spread] > 1.25 * first[spread]:
        return "fragmented", penetration
    if penetration > 0.5 or last[header.index("v_separation")] < RADIUS:
        return "interpenetrated", penetration
    return "stable", penetration


def run_cell(lmp, particles, fraction, speed, options, threshold, contact="normal colour"):
    with tempfile.TemporaryDirectory() as tmp:
        log = os.path.join(tmp, "log")
        subprocess.run([lmp, "-in", "in.impact", "-var", "P", str(particles), "-var", "speed", str(speed),
                        "-var", "fraction", str(fraction), "-var", "pair_options", options, "-var",
                        "threshold", str(threshold), "-var", "contact", contact, "-log", log,
                        "-screen", "none"],
                       cwd=os.path.join(HERE, "stability"), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
        text = open(log).read() if os.path.exists(log) else "ERROR: LAMMPS wrote no log"
    return classify(text)


def dem_failure(run_dir):
    """First compression point where the DEM overlap passes 10% of R."""
    path = os.path.join(run_dir, "jamming-dem.dat")
    names = [line for line in open(path) if line.startswith("#")][-1].split()[1:]
    data = np.loadtxt(path, comments="#", ndmin=2)
    phi, overlap, stage = data[:, names.index("v_phi")], data[:, names.index("v_overlap")], data[:, 2]
    beyond = np.flatnonzero((stage == 1) & (overlap > 0.10))
    return (phi[beyond[0]], overlap.max()) if beyond.size else (None, overlap.max())


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("lmp")
    parser.add_argument("out_dir")
    parser.add_argument("--particles", type=int, default=19)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--dem", help="run directory of examples/jamming-dem (its jamming-dem.dat)")
    parser.add_argument("--quick", action="store_true", help="four cells of the first panel (the ctest smoke run)")
    parser.add_argument("--contact", default="normal colour",
                        help="fix sphgran/contact keywords, e.g. 'normal outline curve bspline'")
    args = parser.parse_args(argv)
    global FRACTIONS, SPEEDS, PANELS
    if args.quick:
        FRACTIONS, SPEEDS, PANELS = [0.5, 1.5], [1, 100], PANELS[:1]
    os.makedirs(args.out_dir, exist_ok=True)
    lmp = os.path.abspath(args.lmp)
    cells = [(p, f, s) for p in range(len(PANELS)) for f in FRACTIONS for s in SPEEDS]
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        results = list(pool.map(lambda c: run_cell(lmp, args.particles, c[1], c[2], PANELS[c[0]][1],
                                                   PANELS[c[0]][2], args.contact), cells))
    with open(os.path.join(args.out_dir, "stability.csv"), "w", newline="") as out:
        writer = csv.writer(out)
        writer.writerow(["panel", "pair_options", "threshold", "dt_fraction", "speed_m_s", "outcome",
                         "max_penetration_over_d0"])
        for (p, f, s), (outcome, penetration) in zip(cells, results):
            writer.writerow([PANELS[p][0], PANELS[p][1], PANELS[p][2], f, s, outcome, f"{penetration:.4g}"])

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap

    colours = ListedColormap(["#2ca02c", "#ff7f0e", "#9467bd", "#d62728", "#7f7f7f"])
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.5), sharex=True, sharey=True, squeeze=False)
    for p, ax in zip(range(len(PANELS)), axes.flat):
        grid = np.zeros((len(FRACTIONS), len(SPEEDS)))
        for (q, f, s), (outcome, _) in zip(cells, results):
            if q == p:
                grid[FRACTIONS.index(f), SPEEDS.index(s)] = OUTCOMES.index(outcome)
        ax.imshow(grid, cmap=colours, vmin=-0.5, vmax=len(OUTCOMES) - 0.5, origin="lower", aspect="auto")
        ax.set_title(PANELS[p][0], fontsize=9)
        ax.set_xticks(range(len(SPEEDS)), [str(s) for s in SPEEDS])
        ax.set_yticks(range(len(FRACTIONS)), [str(f) for f in FRACTIONS])
    for ax in axes[1]:
        ax.set_xlabel("impact speed (m/s; c = 1441)")
    for ax in axes[:, 0]:
        ax.set_ylabel("dt / stable dt")
    handles = [plt.Rectangle((0, 0), 1, 1, color=colours(k)) for k in range(len(OUTCOMES))]
    fig.legend(handles, OUTCOMES, loc="lower center", ncol=len(OUTCOMES))
    law = f", contact {args.contact}" if args.contact != "normal colour" else ""
    fig.suptitle(f"head-on collision of two {args.particles}-particle SPH disks{law}")
    fig.tight_layout(rect=(0, 0.05, 1, 0.97))
    fig.savefig(os.path.join(args.out_dir, "stability.png"), dpi=100)

    lines = [f"# Stability map: two {args.particles}-particle disks, head-on{law}\n",
             "| panel | " + " | ".join(f"{s} m/s" for s in SPEEDS) + " |",
             "| --- | " + " | ".join("---" for _ in SPEEDS) + " |"]
    for p in range(len(PANELS)):
        for f in FRACTIONS:
            row = [results[cells.index((p, f, s))][0] for s in SPEEDS]
            lines.append(f"| {PANELS[p][0]}, dt {f} | " + " | ".join(row) + " |")
    if args.dem:
        phi, worst = dem_failure(args.dem)
        lines.append("")
        lines.append(f"DEM twin ({args.dem}): overlap passes 10% of R at phi = {phi:.4f}; largest {worst:.3f} R"
                     if phi is not None else f"DEM twin: overlap stays below 10% of R (largest {worst:.3f} R)")
    open(os.path.join(args.out_dir, "stability.md"), "w").write("\n".join(lines) + "\n")
    counts = {o: sum(r[0] == o for r in results) for o in OUTCOMES}
    print(f"stability: {len(cells)} cells: " + ", ".join(f"{o} {n}" for o, n in counts.items()))
    if args.dem:
        print(lines[-1])
    return 0


if __name__ == "__main__":
    sys.exit(main())
