#!/usr/bin/env python3
"""Figures of a jamming run (examples/jamming), after IMECE2016-67553 Fig. 1-5.

Usage: plot_jamming.py RUN_DIR OUT_DIR [--label SPH]

Reads RUN_DIR/jamming.dat (fix ave/time: step, cycle, stage, phi, phi_sph,
Z, Z without rattlers, rattler fraction, P walls, P contacts, largest
penetration) and RUN_DIR/contacts.*.dump (compute sphgran/contact/local:
disks a b, force x y, contact point x y, branch x y), and writes
  force_chains.png   contact forces at stages of the first cycle (Fig. 1-2)
  coordination.png   Z without rattlers against phi, per cycle (Fig. 3)
  pressure.png       pressure from the walls (and the contacts) against phi (Fig. 4)
  force_pdf.png      PDF of contact forces in the compressed state of each
                     cycle, semi-log, with the fitted exponential tail (Fig. 5)
and prints the onset packing fraction (first phi with Z > 0 on compression),
Z there, and the fitted tail exponents.
"""
import argparse
import glob
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

STAGES = {1: "compress", 2: "hold", 3: "expand", 4: "hold"}


def read_series(path):
    data = np.loadtxt(path, comments="#")
    names = ["step", "cycle", "stage", "phi", "phi_sph", "z", "z_nr", "rattlers", "p_walls", "p_contacts",
             "penetration"]
    return {n: data[:, k] for k, n in enumerate(names)}


def read_contacts(run_dir):
    snapshots = []
    for path in glob.glob(os.path.join(run_dir, "contacts.*.dump")):
        step = int(re.search(r"contacts\.(\d+)\.dump", path).group(1))
        lines = open(path).read().splitlines()
        start = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ENTRIES")) + 1
        rows = np.array([[float(v) for v in line.split()] for line in lines[start:] if line.strip()])
        snapshots.append((step, rows.reshape(-1, 8)))
    return sorted(snapshots, key=lambda s: s[0])


def state_at(series, step):
    k = int(np.argmin(np.abs(series["step"] - step)))
    return {n: v[k] for n, v in series.items()}


def onset(series):
    """First compression point of cycle 1 with a non-rattler backbone."""
    mask = (series["cycle"] == 1) & (series["stage"] == 1) & (series["z_nr"] > 0)
    if not mask.any():
        return None, None
    k = int(np.argmax(mask))
    return series["phi"][k], series["z_nr"][k]


def plot_chains(snapshots, series, out):
    first = [s for s in snapshots if state_at(series, s[0])["cycle"] == 1 and len(s[1])][:4]
    if not first:
        return
    fig, axes = plt.subplots(1, len(first), figsize=(4 * len(first), 4.2), squeeze=False)
    for ax, (step, rows) in zip(axes[0], first):
        force = np.hypot(rows[:, 2], rows[:, 3])
        mean = force.mean()
        point, branch = rows[:, 4:6], rows[:, 6:8]
        segments = np.stack([point - 0.5 * branch, point + 0.5 * branch], axis=1) * 1e3
        ax.add_collection(LineCollection(segments, linewidths=2.0 * force / mean, colors="k"))
        ax.autoscale()
        ax.set_aspect("equal")
        s = state_at(series, step)
        ax.set_title(f"{STAGES.get(int(s['stage']), '')}, phi = {s['phi']:.3f}\n"
                     f"{len(rows)} contacts, <f> = {mean:.3g} N/m", fontsize=9)
        ax.set_xlabel("x (mm)")
    axes[0][0].set_ylabel("y (mm)")
    fig.suptitle("force chains, first cycle (line width: force / mean force)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def plot_against_phi(series, key, ylabel, title, out, second=None, log=False):
    fig, ax = plt.subplots(figsize=(6, 4.2))
    cycles = sorted(set(int(c) for c in series["cycle"]) - {0})
    for c in cycles:
        mask = series["cycle"] == c
        line, = ax.plot(series["phi"][mask], series[key][mask], "-", lw=1.2, label=f"cycle {c}")
        if second:
            ax.plot(series["phi"][mask], series[second][mask], ":", color=line.get_color(), lw=1.0)
    ax.set_xlabel("packing fraction phi (nominal disk areas)")
    ax.set_ylabel(ylabel)
    if log:
        ax.set_yscale("log")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def plot_pdf(snapshots, series, out):
    fig, ax = plt.subplots(figsize=(6, 4.2))
    fits = []
    cycles = sorted(set(int(state_at(series, s[0])["cycle"]) for s in snapshots) - {0})
    for c in cycles:
        mine = [s for s in snapshots if int(state_at(series, s[0])["cycle"]) == c and len(s[1])]
        if not mine:
            continue
        step, rows = max(mine, key=lambda s: state_at(series, s[0])["phi"])
        force = np.hypot(rows[:, 2], rows[:, 3])
        ratio = force / force.mean()
        counts, edges = np.histogram(ratio, bins=np.linspace(0, max(4.0, ratio.max()), 25), density=True)
        centres = 0.5 * (edges[1:] + edges[:-1])
        ok = counts > 0
        line, = ax.plot(centres[ok], counts[ok], "o-", ms=3, label=f"cycle {c}, phi {state_at(series, step)['phi']:.3f}")
        tail = ok & (centres > 1.0)
        if tail.sum() >= 3:
            slope, intercept = np.polyfit(centres[tail], np.log(counts[tail]), 1)
            beta = -slope
            fits.append((c, beta, len(force)))
            ax.plot(centres[tail], np.exp(intercept + slope * centres[tail]), "--", color=line.get_color(), lw=0.8)
    ax.set_yscale("log")
    ax.set_xlabel("f / <f>")
    ax.set_ylabel("PDF")
    ax.set_title("contact forces in the compressed state; dashed: exp(-beta f/<f>) above the mean", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    return fits


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run_dir")
    parser.add_argument("out_dir")
    args = parser.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    series = read_series(os.path.join(args.run_dir, "jamming.dat"))
    snapshots = read_contacts(args.run_dir)
    plot_chains(snapshots, series, os.path.join(args.out_dir, "force_chains.png"))
    plot_against_phi(series, "z_nr", "Z without rattlers", "coordination number (dotted: all disks)",
                     os.path.join(args.out_dir, "coordination.png"), second="z")
    positive = dict(series)
    positive["p_walls"] = np.where(series["p_walls"] > 0, series["p_walls"], np.nan)
    positive["p_contacts"] = np.where(series["p_contacts"] > 0, series["p_contacts"], np.nan)
    plot_against_phi(positive, "p_walls", "pressure (Pa), -trace/2", "pressure from the walls, Eq. 44 "
                     "(dotted: from the contact network)", os.path.join(args.out_dir, "pressure.png"),
                     second="p_contacts", log=True)
    fits = plot_pdf(snapshots, series, os.path.join(args.out_dir, "force_pdf.png"))
    phi_c, z_c = onset(series)
    if phi_c is not None:
        print(f"onset of jamming (first non-rattler backbone on compression): phi = {phi_c:.4f}, Z = {z_c:.2f}")
    for c, beta, n in fits:
        print(f"cycle {c}: force PDF tail exp(-beta f/<f>), beta = {beta:.2f} ({n} contacts)")
    print(f"wrote force_chains.png coordination.png pressure.png force_pdf.png in {args.out_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
