#!/usr/bin/env python3
"""Figures of a jamming run (examples/jamming), after IMECE2016-67553 Fig. 1-5,
with the DEM twin (examples/jamming-dem) overlaid where it was run.

Usage: plot_jamming.py RUN_DIR OUT_DIR [--dem DEM_DIR]

Reads RUN_DIR/jamming.dat (fix ave/time of in.jamming; columns found by their
LAMMPS names) and RUN_DIR/contacts.*.dump (compute sphgran/contact/local:
disks a b, force x y, contact point x y, branch x y); with --dem also
DEM_DIR/jamming-dem.dat, dem-contacts.*.dump (atom IDs a b, distance, force
on a) and dem-disks.*.dump (id x y radius). Writes
  force_chains.png   contact forces at stages of the first cycle (Fig. 1-2),
                     a second row for DEM
  coordination.png   Z without rattlers against phi, per cycle (Fig. 3)
  pressure.png       pressure from the walls against phi, per cycle (Fig. 4)
  force_pdf.png      PDF of contact forces in the compressed state of each
                     cycle, semi-log, with the fitted exponential tail (Fig. 5)
and prints, per method: the onset of jamming, the held states of each cycle
(pressure from walls and contacts, Z without rattlers, psi_6) and the fitted
tail exponents; with --dem also the small-deformation comparison: the wall
pressures of the first compression averaged over phi (between the rows,
interpolated) in the 0.01 above the twin's onset, their ratio, and the phi
at which the twin's overlap passes 10% of R.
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

# LAMMPS names of the columns of both decks' fix ave/time files
COLUMNS = {"TimeStep": "step", "f_cyc[3]": "cycle", "f_cyc[4]": "stage", "c_phi[1]": "phi", "v_phi": "phi",
           "c_phi[2]": "phi_sph", "c_z[1]": "z", "c_z[2]": "z_nr", "c_z[3]": "rattlers", "c_p[4]": "p_walls",
           "v_pwalls": "p_walls", "c_p[8]": "p_contacts", "v_pcontacts": "p_contacts",
           "c_p[12]": "p_total", "v_ptotal": "p_total", "f_contact[3]": "penetration", "v_overlap": "overlap", "c_order[1]": "psi6", "c_order[2]": "psi6_local",
           "v_disk_speed": "disk_speed", "v_disk_spin": "disk_spin", "f_power": "wall_power",
           "c_kinetic": "kinetic", "v_kinetic_energy": "kinetic", "v_xhi": "wall"}
STAGES = {1: "compress", 2: "hold", 3: "expand", 4: "hold"}


def series_rows(path):
    """The header names and the rows of a fix ave/time file. A run continued
    from a restart file (in.jamming -var continue_from) appends its rows,
    starting with the step it continued from again: of a repeated step the
    first row is kept."""
    header = [line for line in open(path) if line.startswith("#")][-1].split()[1:]
    data = np.loadtxt(path, comments="#", ndmin=2)
    _, first = np.unique(data[:, 0], return_index=True)
    return header, data[np.sort(first)]


def read_series(path):
    header, data = series_rows(path)
    return {COLUMNS[name]: data[:, k] for k, name in enumerate(header) if name in COLUMNS}


def read_dump(path, item):
    lines = open(path).read().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(item)) + 1
    rows = [[float(v) for v in line.split()] for line in lines[start:] if line.strip()]
    return np.array(rows)


def read_dem_contacts(run_dir):
    """DEM touching pairs in the rows of compute sphgran/contact/local."""
    snapshots = []
    for path in glob.glob(os.path.join(run_dir, "dem-contacts.*.dump")):
        step = int(re.search(r"dem-contacts\.(\d+)\.dump", path).group(1))
        pairs = read_dump(path, "ITEM: ENTRIES").reshape(-1, 5)
        disks = read_dump(os.path.join(run_dir, f"dem-disks.{step}.dump"), "ITEM: ATOMS")
        where = {int(d[0]): d[1:] for d in disks}
        rows = []
        for a, b, dist, fx, fy in pairs:
            xa, xb = where[int(a)], where[int(b)]
            branch = xb[:2] - xa[:2]
            overlap = xa[2] + xb[2] - dist
            point = xa[:2] + (xa[2] - 0.5 * overlap) * branch / dist
            rows.append([a, b, -fx, -fy, point[0], point[1], branch[0], branch[1]])
        snapshots.append((step, np.array(rows).reshape(-1, 8)))
    return sorted(snapshots, key=lambda s: s[0])


def read_contacts(run_dir):
    snapshots = []
    for path in glob.glob(os.path.join(run_dir, "contacts.*.dump")):
        step = int(re.search(r"contacts\.(\d+)\.dump", path).group(1))
        lines = open(path).read().splitlines()
        start = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ENTRIES")) + 1
        rows = np.array([[float(v) for v in line.split()] for line in lines[start:] if line.strip()])
        snapshots.append((step, rows.reshape(-1, 8)))
    return sorted(snapshots, key=lambda s: s[0])


def first_compression(series):
    """phi and the wall pressure of the first compression (cycle 1, stage 1)."""
    mask = (series["cycle"] == 1) & (series["stage"] == 1)
    return series["phi"][mask], series["p_walls"][mask]


def bin_means(phi, p, edges):
    """The average over phi of each bin [edges[k], edges[k+1]] of the
    piecewise-linear P(phi) through the rows (phi increasing); NaN for a bin
    the rows do not cover."""
    order = np.argsort(phi, kind="stable")
    phi, p = phi[order], p[order]
    means = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        if lo < phi[0] or hi > phi[-1]:
            means.append(np.nan)
            continue
        inside = (phi > lo) & (phi < hi)
        x = np.concatenate(([lo], phi[inside], [hi]))
        y = np.concatenate(([np.interp(lo, phi, p)], p[inside], [np.interp(hi, phi, p)]))
        means.append(np.trapz(y, x) / (hi - lo))
    return np.array(means)


def state_at(series, step):
    k = int(np.argmin(np.abs(series["step"] - step)))
    return {n: v[k] for n, v in series.items()}


class Run:
    """One method's time series and contact snapshots."""

    def __init__(self, label, series, snapshots, style):
        self.label, self.series, self.snapshots, self.style = label, series, snapshots, style

    def cycles(self):
        return sorted(set(int(c) for c in self.series["cycle"]) - {0})


def onset(series, cycle=1):
    """On the compression of a cycle (the first by default): the first point
    with a non-rattler backbone, and the first from which the backbone
    persists to full compression."""
    first = np.flatnonzero((series["cycle"] == cycle) & (series["stage"] == 1))
    backbone = series["z_nr"][first] > 0
    result = []
    if backbone.any():
        k = first[int(np.argmax(backbone))]
        result.append((series["phi"][k], series["z_nr"][k]))
    else:
        result.append((None, None))
    if backbone.size and backbone[-1]:
        broken = np.flatnonzero(~backbone)
        k = first[broken[-1] + 1] if broken.size else first[0]
        result.append((series["phi"][k], series["z_nr"][k]))
    else:
        result.append((None, None))
    return result


def held_states(series):
    """Means over the compressed (stage 2) and expanded (stage 4) holds, and
    the spin over the first and the last fifth of each."""
    rows = []
    for c in sorted(set(int(c) for c in series["cycle"]) - {0}):
        for stage in (2, 4):
            mask = (series["cycle"] == c) & (series["stage"] == stage)
            if mask.sum() < 2:
                continue
            mean = {k: float(np.mean(v[mask])) for k, v in series.items()}
            if "disk_spin" in series:
                # a frictionless packing has no torque to stop a disk's spin:
                # whether the hold keeps or loses what the stage before left
                spin = series["disk_spin"][mask]
                fifth = max(len(spin) // 5, 1)
                mean["spin_start"], mean["spin_end"] = float(spin[:fifth].mean()), float(spin[-fifth:].mean())
            rows.append((c, stage, mean))
    return rows


def plot_chains(runs, out):
    rows_of_panels = []
    for run in runs:
        first = [s for s in run.snapshots if state_at(run.series, s[0])["cycle"] == 1 and len(s[1])][:4]
        if first:
            rows_of_panels.append((run, first))
    if not rows_of_panels:
        return
    ncols = max(len(first) for _, first in rows_of_panels)
    fig, axes = plt.subplots(len(rows_of_panels), ncols, figsize=(4 * ncols, 4.2 * len(rows_of_panels)),
                             squeeze=False)
    for r, (run, first) in enumerate(rows_of_panels):
        for ax, (step, rows) in zip(axes[r], first):
            force = np.hypot(rows[:, 2], rows[:, 3])
            mean = force.mean()
            point, branch = rows[:, 4:6], rows[:, 6:8]
            segments = np.stack([point - 0.5 * branch, point + 0.5 * branch], axis=1) * 1e3
            ax.add_collection(LineCollection(segments, linewidths=2.0 * force / mean, colors="k"))
            ax.autoscale()
            ax.set_aspect("equal")
            s = state_at(run.series, step)
            ax.set_title(f"{run.label}: {STAGES.get(int(s['stage']), '')}, phi = {s['phi']:.3f}\n"
                         f"{len(rows)} contacts, <f> = {mean:.3g} N/m", fontsize=9)
            ax.set_xlabel("x (mm)")
        for ax in axes[r][len(first):]:
            ax.axis("off")
        axes[r][0].set_ylabel("y (mm)")
    fig.suptitle("force chains, first cycle (line width: force / mean force)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def plot_against_phi(runs, key, ylabel, title, out, log=False):
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for run in runs:
        for c in run.cycles():
            mask = run.series["cycle"] == c
            y = run.series[key][mask]
            if log:
                y = np.where(y > 0, y, np.nan)
            ax.plot(run.series["phi"][mask], y, run.style, color=colours[(c - 1) % len(colours)], lw=1.1,
                    label=f"{run.label} cycle {c}")
    ax.set_xlabel("packing fraction phi (nominal disk areas)")
    ax.set_ylabel(ylabel)
    if log:
        ax.set_yscale("log")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def plot_pdf(runs, out):
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    fits = []
    for run in runs:
        for c in run.cycles():
            mine = [s for s in run.snapshots if int(state_at(run.series, s[0])["cycle"]) == c and len(s[1])]
            if not mine:
                continue
            step, rows = max(mine, key=lambda s: state_at(run.series, s[0])["phi"])
            force = np.hypot(rows[:, 2], rows[:, 3])
            ratio = force / force.mean()
            counts, edges = np.histogram(ratio, bins=np.linspace(0, max(4.0, ratio.max()), 25), density=True)
            centres = 0.5 * (edges[1:] + edges[:-1])
            ok = counts > 0
            colour = colours[(c - 1) % len(colours)]
            marker = "o" + run.style
            ax.plot(centres[ok], counts[ok], marker, color=colour, ms=3, lw=1,
                    label=f"{run.label} cycle {c}, phi {state_at(run.series, step)['phi']:.3f}")
            tail = ok & (centres > 1.0)
            if tail.sum() >= 3:
                slope, intercept = np.polyfit(centres[tail], np.log(counts[tail]), 1)
                fits.append((run.label, c, -slope, len(force)))
                ax.plot(centres[tail], np.exp(intercept + slope * centres[tail]), "-", color=colour, lw=0.6)
    ax.set_yscale("log")
    ax.set_xlabel("f / <f>")
    ax.set_ylabel("PDF")
    ax.set_title("contact forces in the compressed state; thin: exp(-beta f/<f>) above the mean", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    return fits


def report(run):
    (phi_b, z_b), (phi_p, z_p) = onset(run.series)
    if phi_b is not None:
        print(f"{run.label}: onset, first non-rattler backbone on compression: phi = {phi_b:.4f}, Z = {z_b:.2f}")
    if phi_p is not None:
        print(f"{run.label}: onset, backbone persisting to full compression: phi = {phi_p:.4f}, Z = {z_p:.2f}")
    for c, stage, m in held_states(run.series):
        walls = m["p_walls"] if m["p_walls"] else float("nan")
        extra = f", psi6 {m['psi6']:.3f}" if "psi6" in m else ""
        if "disk_speed" in m:
            extra += (f", disk speed {m['disk_speed']:.2f} m/s, spin {m['disk_spin']:.2f} m/s "
                      f"({m['spin_start']:.3f} -> {m['spin_end']:.3f} from the hold's first to its last fifth)")
        print(f"{run.label}: cycle {c} {STAGES[stage]} ({'compressed' if stage == 2 else 'expanded'}): "
              f"phi {m['phi']:.4f}, P walls {m['p_walls'] / 1e6:.3f} MPa, contacts {m['p_contacts'] / 1e6:.3f} "
              f"({m['p_contacts'] / walls:.3f}), contacts + kinetic {m['p_total'] / 1e6:.3f} "
              f"({m['p_total'] / walls:.3f}), Z {m['z']:.2f}, Z_nr {m['z_nr']:.2f}{extra}")


def small_deformation(sph, dem, width=0.01):
    """SPH against its DEM twin where rigid disks are a fair model: the first
    compression's wall pressures averaged over phi from the twin's onset
    (first backbone) to 0.01 above it, and where the twin's overlap passes
    10% of R."""
    start = onset(dem.series)[0][0]
    if start is None:
        return
    edges = np.array([start, start + width])
    means = []
    for run in (sph, dem):
        means.append(bin_means(*first_compression(run.series), edges)[0])
    if np.isnan(means).any() or means[1] <= 0:
        return
    print(f"SPH / DEM: wall pressure over phi {start:.4f}-{start + width:.4f} (the twin's onset and "
          f"{width} above): {means[0] / 1e6:.3f} / {means[1] / 1e6:.3f} MPa = {means[0] / means[1]:.2f}")
    s = dem.series
    deep = (s["cycle"] == 1) & (s["stage"] == 1) & (s["overlap"] > 0.1)
    if deep.any():
        print(f"DEM: overlap passes 10% of R at phi {s['phi'][deep].min():.4f}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run_dir")
    parser.add_argument("out_dir")
    parser.add_argument("--dem", help="run directory of examples/jamming-dem")
    args = parser.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    runs = [Run("SPH", read_series(os.path.join(args.run_dir, "jamming.dat")), read_contacts(args.run_dir), "-")]
    if args.dem:
        runs.append(Run("DEM", read_series(os.path.join(args.dem, "jamming-dem.dat")),
                        read_dem_contacts(args.dem), "--"))
    plot_chains(runs, os.path.join(args.out_dir, "force_chains.png"))
    plot_against_phi(runs, "z_nr", "Z without rattlers", "coordination number without rattlers (Fig. 3)",
                     os.path.join(args.out_dir, "coordination.png"))
    plot_against_phi(runs, "p_walls", "pressure (Pa), -trace/2", "pressure from the walls, Eq. 44 (Fig. 4)",
                     os.path.join(args.out_dir, "pressure.png"), log=True)
    fits = plot_pdf(runs, os.path.join(args.out_dir, "force_pdf.png"))
    for run in runs:
        report(run)
    for label, c, beta, n in fits:
        print(f"{label}: cycle {c}: force PDF tail exp(-beta f/<f>), beta = {beta:.2f} ({n} contacts)")
    if len(runs) == 2:
        small_deformation(*runs)
    print(f"wrote force_chains.png coordination.png pressure.png force_pdf.png in {args.out_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
