#!/usr/bin/env python3
"""Cycle by cycle: what changes over the cycles of examples/jamming runs, on
several packings (seeds), for SPH and the DEM twin (examples/jamming/README.md,
"Ten cycles").

Usage: cycles.py OUT_DIR --sph DIR [DIR ...] [--dem DIR [DIR ...]]
                 [--label NAME] [--phi 0.84 0.87 0.90]

Each DIR is one run's folder (jamming.dat or jamming-dem.dat, the contact
snapshots, log.lammps). Per run and cycle:
  phi_J        onset on the cycle's compression: the first point with a
               non-rattler backbone, and the first from which it persists
  Z, P at phi  Z without rattlers and the walls' pressure at fixed packing
               fractions, on compression and on expansion (interpolated)
  hold         compressed hold: P walls, network / walls, Z, psi_6, the RMS
               speed of the disk centres and their RMS spin R omega
  work, D      the walls' work on the disks over the cycle (their power,
               averaged by the deck over each output interval, times the
               interval) and D = work - change of kinetic energy, the energy
               the cycle dissipates (the packing is unjammed at the ends of a
               cycle, so little elastic energy is stored there); W_in, the
               work of compression and compressed hold
  beta         tail of the force PDF in the most compressed snapshot of the
               cycle, p(x) ~ exp(-beta x) for x = f / <f> > 1, fitted by
               maximum likelihood (beta = 1 / mean(x - 1), error beta / sqrt n)
Writes OUT_DIR/cycles.csv (every run and cycle), cycles.md (mean and spread
over the seeds per cycle, and the trend tests), and the figures
coordination_cycles.png, pressure_cycles.png (the first seed, all cycles
coloured by cycle, Fig. 3 and 4) and cycle_trends.png (phi_J persisting, P hold,
dissipation and beta against the cycle, mean and spread over the seeds).
Trends: cycle 1 against the mean of cycles 2 to the last (per seed, then
mean and standard error over seeds), and the slope over cycles 2 to the last
(per seed, then mean and standard error); called a difference or a trend
where the mean is outside the 95% interval of Student's t with (seeds - 1)
degrees of freedom (4.30 standard errors for 3 seeds, 12.7 for 2).
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lammps_log import time_step  # noqa: E402
from plot_jamming import (Run, onset, plot_against_phi, read_contacts,  # noqa: E402
                          read_dem_contacts, read_series, state_at)


def deck_time_step(run_dir):
    """The deck's time step, from the timestep command echoed in its log."""
    dt = time_step(open(os.path.join(run_dir, "log.lammps")).read())
    if dt is None:
        sys.exit(f"cycles: no timestep command in {run_dir}/log.lammps")
    return dt


def load(run_dir, method):
    if method == "SPH":
        series = read_series(os.path.join(run_dir, "jamming.dat"))
        snapshots = read_contacts(run_dir)
    else:
        series = read_series(os.path.join(run_dir, "jamming-dem.dat"))
        snapshots = read_dem_contacts(run_dir)
    for need in ("wall_power", "kinetic"):
        if need not in series:
            sys.exit(f"cycles: {run_dir} has no {need} column (a run of an older deck)")
    interval = np.diff(series["step"], prepend=series["step"][0]) * deck_time_step(run_dir)
    series["work"] = series["wall_power"] * interval
    return Run(method, series, snapshots, "-" if method == "SPH" else "--")


def tail_beta(forces):
    """Maximum-likelihood exponential tail above the mean and its error."""
    x = forces / forces.mean()
    tail = x[x > 1.0] - 1.0
    if len(tail) < 5 or tail.mean() <= 0.0:
        return np.nan, np.nan
    beta = 1.0 / tail.mean()
    return beta, beta / np.sqrt(len(tail))


def at_phi(series, mask, phi):
    """Z without rattlers and P walls at phi, interpolated along the rows."""
    x = series["phi"][mask]
    order = np.argsort(x)
    x = x[order]
    if len(x) < 2 or phi < x[0] or phi > x[-1]:
        return np.nan, np.nan
    return (float(np.interp(phi, x, series["z_nr"][mask][order])),
            float(np.interp(phi, x, series["p_walls"][mask][order])))


def per_cycle(run, phis):
    s = run.series
    rows = []
    for c in run.cycles():
        if not ((s["cycle"] == c) & (s["stage"] == 4)).any():
            continue    # incomplete cycles are left out
        row = {"method": run.label, "cycle": c}
        (phi_b, _), (phi_p, _) = onset(s, c)
        row["phi_J_backbone"] = phi_b if phi_b is not None else np.nan
        row["phi_J_persisting"] = phi_p if phi_p is not None else np.nan
        for stage, name in ((1, "comp"), (3, "exp")):
            mask = (s["cycle"] == c) & (s["stage"] == stage)
            for phi in phis:
                z, p = at_phi(s, mask, phi)
                row[f"Z_{name}_{phi:g}"] = z
                row[f"P_{name}_{phi:g}"] = p
        hold = (s["cycle"] == c) & (s["stage"] == 2)
        row["P_hold"] = float(np.mean(s["p_walls"][hold]))
        row["network_over_walls"] = float(np.mean(s["p_contacts"][hold])) / row["P_hold"]
        row["Z_hold"] = float(np.mean(s["z_nr"][hold]))
        row["psi6_hold"] = float(np.mean(s["psi6"][hold])) if "psi6" in s else np.nan
        row["speed_hold"] = float(np.mean(s["disk_speed"][hold]))
        row["spin_hold"] = float(np.mean(s["disk_spin"][hold]))
        mine = np.flatnonzero(s["cycle"] == c)
        before = mine[0] - 1 if mine[0] > 0 else 0
        row["work"] = float(np.sum(s["work"][mine]))
        loading = mine[s["stage"][mine] <= 2]
        row["work_in"] = float(np.sum(s["work"][loading]))
        row["dissipated"] = row["work"] - (s["kinetic"][mine[-1]] - s["kinetic"][before])
        row["dissipated_fraction"] = row["dissipated"] / row["work_in"]
        snaps = [sn for sn in run.snapshots if int(state_at(s, sn[0])["cycle"]) == c and len(sn[1])]
        if snaps:
            step, contacts = max(snaps, key=lambda sn: state_at(s, sn[0])["phi"])
            row["beta"], row["beta_error"] = tail_beta(np.hypot(contacts[:, 2], contacts[:, 3]))
            row["beta_phi"] = state_at(s, step)["phi"]
        else:
            row["beta"] = row["beta_error"] = row["beta_phi"] = np.nan
        rows.append(row)
    return rows


def spread(values):
    """Mean and standard deviation over seeds (nan-free values)."""
    v = np.array([x for x in values if np.isfinite(x)])
    if len(v) == 0:
        return np.nan, np.nan, 0
    return float(v.mean()), float(v.std(ddof=1)) if len(v) > 1 else np.nan, len(v)


def trend(per_seed, key):
    """Cycle 1 minus the mean of the later cycles, and the slope over the later
    cycles: per seed, then mean and standard error over the seeds."""
    firsts, slopes = [], []
    for rows in per_seed:
        c = np.array([r["cycle"] for r in rows], float)
        y = np.array([r[key] for r in rows], float)
        ok = np.isfinite(y)
        later = ok & (c >= 2)
        if ok[c == 1].any() and later.sum() >= 1:
            firsts.append(float(y[c == 1][0] - y[later].mean()))
        if later.sum() >= 3:
            slopes.append(float(np.polyfit(c[later], y[later], 1)[0]))

    def mean_se(v):
        v = np.array(v)
        if len(v) == 0:
            return np.nan, np.nan, 0
        return float(v.mean()), float(v.std(ddof=1) / np.sqrt(len(v))) if len(v) > 1 else np.nan, len(v)
    return mean_se(firsts), mean_se(slopes)


QUANTITIES = [("phi_J_backbone", "phi_J (first backbone)", "{:.4f}", 1),
              ("phi_J_persisting", "phi_J (persisting)", "{:.4f}", 1),
              ("P_hold", "P hold walls (MPa)", "{:.2f}", 1e-6),
              ("network_over_walls", "network / walls", "{:.3f}", 1),
              ("Z_hold", "Z hold", "{:.2f}", 1),
              ("psi6_hold", "psi_6 hold", "{:.3f}", 1),
              ("speed_hold", "disk speed hold (m/s)", "{:.2f}", 1),
              ("spin_hold", "R omega hold (m/s)", "{:.2f}", 1),
              ("dissipated", "D (J/m)", "{:.3g}", 1),
              ("dissipated_fraction", "D / W_in", "{:.3f}", 1),
              ("beta", "beta", "{:.2f}", 1)]


# two-sided 95% quantiles of Student's t by degrees of freedom
T95 = {1: 12.71, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262}


def verdict(first, slope, scale):
    (d, d_se, n), (k, k_se, m) = first, slope

    def significant(x, se, seeds):
        return np.isfinite(x) and np.isfinite(se) and abs(x) > T95.get(seeds - 1, 1.96) * se
    f = (lambda v: f"{v * scale:.3g}" if np.isfinite(v) else "-")
    return (f"cycle 1 - later {f(d)} +- {f(d_se)} ({n} seeds{', a difference' if significant(d, d_se, n) else ''}); "
            f"slope over later cycles {f(k)} +- {f(k_se)} per cycle ({m} seeds{', a trend' if significant(k, k_se, m) else ', no trend'})")


def cycle_cells(per_seed, cycle, keys):
    """Table cells of one cycle: mean +- standard deviation over the seeds."""
    cells = []
    for key, _, fmt, scale in keys:
        mean, sd, _ = spread([r[key] for rows in per_seed for r in rows if r["cycle"] == cycle])
        cells.append("-" if not np.isfinite(mean) else
                     fmt.format(mean * scale) + (f" +- {fmt.format(sd * scale)}" if np.isfinite(sd) else ""))
    return cells


def table(method, per_seed, phis, label):
    cycles = sorted(set(r["cycle"] for rows in per_seed for r in rows))
    mid = phis[len(phis) // 2]
    keys = QUANTITIES[:2] + [(f"Z_comp_{mid:g}", f"Z comp {mid:g}", "{:.2f}", 1),
                             (f"Z_exp_{mid:g}", f"Z exp {mid:g}", "{:.2f}", 1),
                             (f"P_comp_{mid:g}", f"P comp {mid:g} (MPa)", "{:.2f}", 1e-6),
                             (f"P_exp_{mid:g}", f"P exp {mid:g} (MPa)", "{:.2f}", 1e-6)] + QUANTITIES[2:]
    lines = [f"### {label}: {method}, {len(per_seed)} seeds (mean +- standard deviation over seeds)", "",
             "| cycle | " + " | ".join(k[1] for k in keys) + " |",
             "|" + "---|" * (len(keys) + 1)]
    for c in cycles:
        lines.append(f"| {c} | " + " | ".join(cycle_cells(per_seed, c, keys)) + " |")
    lines.append("")
    errors = [r["beta_error"] for rows in per_seed for r in rows if np.isfinite(r["beta_error"])]
    if errors:
        lines.append(f"beta's fit error in one snapshot: {min(errors):.2f} to {max(errors):.2f}")
        lines.append("")
    lines.append("Trends:")
    lines.append("")
    for key, name, fmt, scale in keys:
        lines.append(f"- {name}: " + verdict(*trend(per_seed, key), scale))
    lines.append("")
    return lines


COMPACT = [("phi_J_persisting", "phi_J persisting", "{:.4f}", 1), ("Z_comp_{mid}", "Z at {mid} (comp.)", "{:.2f}", 1),
           ("P_comp_{mid}", "P at {mid} (comp., MPa)", "{:.1f}", 1e-6), ("P_hold", "P hold (MPa)", "{:.1f}", 1e-6),
           ("network_over_walls", "network / walls", "{:.3f}", 1), ("spin_hold", "R omega hold (m/s)", "{:.2f}", 1),
           ("dissipated_fraction", "D / W_in", "{:.3f}", 1), ("beta", "beta", "{:.2f}", 1)]


def compact_table(groups, phis, label):
    """Cycles 1, 2 and the last, a few columns, both methods."""
    mid = phis[len(phis) // 2]
    keys = [(k.format(mid=f"{mid:g}"), n.format(mid=f"{mid:g}"), fmt, scale) for k, n, fmt, scale in COMPACT]
    lines = [f"### {label}: cycles 1, 2 and the last (mean +- standard deviation over seeds)", "",
             "| method | cycle | " + " | ".join(k[1] for k in keys) + " |", "|" + "---|" * (len(keys) + 2)]
    for method, per_seed in groups:
        cycles = sorted(set(r["cycle"] for rows in per_seed for r in rows))
        for c in sorted(set([1, 2, cycles[-1]]) & set(cycles)):
            lines.append(f"| {method} | {c} | " + " | ".join(cycle_cells(per_seed, c, keys)) + " |")
    return lines + [""]


def plot_trends(groups, out, label):
    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    panels = [("phi_J_persisting", "phi_J (backbone persisting)", 1), ("P_hold", "P hold, walls (MPa)", 1e-6),
              ("dissipated_fraction", "dissipated / work in", 1), ("beta", "force PDF tail beta", 1)]
    for ax, (key, name, scale) in zip(axes.flat, panels):
        for method, per_seed in groups:
            cycles = sorted(set(r["cycle"] for rows in per_seed for r in rows))
            stats = [spread([r[key] for rows in per_seed for r in rows if r["cycle"] == c]) for c in cycles]
            mean = np.array([m for m, _, _ in stats]) * scale
            sd = np.nan_to_num(np.array([s for _, s, _ in stats])) * scale
            ax.errorbar(cycles, mean, yerr=sd, marker="o" if method == "SPH" else "s", capsize=3,
                        ls="-" if method == "SPH" else "--", label=method)
            for rows in per_seed:
                ax.plot([r["cycle"] for r in rows], [r[key] * scale for r in rows], ".", color="0.6", ms=3)
        ax.set_xlabel("cycle")
        ax.xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))
        ax.set_ylabel(name)
        ax.legend(fontsize=8)
    fig.suptitle(f"{label}: per cycle, mean and spread over the seeds (grey: each seed)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out_dir")
    parser.add_argument("--sph", nargs="+", required=True)
    parser.add_argument("--dem", nargs="*", default=[])
    parser.add_argument("--label", default="jamming")
    parser.add_argument("--phi", nargs="+", type=float, default=[0.84, 0.87, 0.90])
    args = parser.parse_args(argv)
    os.makedirs(args.out_dir, exist_ok=True)
    groups, first_runs, csv_rows = [], [], []
    for method, dirs in (("SPH", args.sph), ("DEM", args.dem)):
        if not dirs:
            continue
        runs = [load(d, method) for d in dirs]
        per_seed = [per_cycle(run, args.phi) for run in runs]
        for d, rows in zip(dirs, per_seed):
            for r in rows:
                csv_rows.append({"run": os.path.relpath(d, args.out_dir), **r})
        groups.append((method, per_seed))
        first_runs.append(runs[0])
    lines = [f"## {args.label}: cycle by cycle", ""] + compact_table(groups, args.phi, args.label)
    for method, per_seed in groups:
        lines += table(method, per_seed, args.phi, args.label)
    open(os.path.join(args.out_dir, "cycles.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))
    with open(os.path.join(args.out_dir, "cycles.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(csv_rows[0].keys()))
        writer.writeheader()
        writer.writerows(csv_rows)
    plot_against_phi(first_runs, "z_nr", "Z without rattlers",
                     f"{args.label}: Z without rattlers, every cycle (Fig. 3), first seed",
                     os.path.join(args.out_dir, "coordination_cycles.png"))
    plot_against_phi(first_runs, "p_walls", "pressure (Pa), -trace/2",
                     f"{args.label}: pressure from the walls, every cycle (Fig. 4), first seed",
                     os.path.join(args.out_dir, "pressure_cycles.png"), log=True)
    plot_trends(groups, os.path.join(args.out_dir, "cycle_trends.png"), args.label)
    print(f"wrote cycles.md cycles.csv coordination_cycles.png pressure_cycles.png cycle_trends.png in {args.out_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
