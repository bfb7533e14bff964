#!/usr/bin/env python3
"""Speed against accuracy: for SPH disks of 7 to 127 particles (and the DEM
twin where the measure applies), cost in core-seconds per simulated
millisecond per disk against the error on
  - the Brazilian test's stresses at the centre (examples/brazilian: the mean
    of the centre particle's ring against the closed form's mean there),
  - the force-approach curve of a column of two disks squeezed between
    walls (examples/jamming-dem/in.calibrate, the finest SPH as reference),
  - P(phi) and Z(phi) of a small packing (100 disks) under one compression
    (examples/jamming, the finest SPH that runs as reference): the mean
    relative difference of their averages over phi in bins of 0.01 from
    0.85 to 0.918.
The DEM twin has no stress inside a disk (no Brazilian point); on the
force-approach curve it is the twin's column calibrated on the 19-particle
disks (hertz for the outline law, a hooke line for the colour law), and its
cost is the granular step of bench/scaling.csv.

The contact (force-approach, P(phi), Z(phi), the twin's calibration) is
fix sphgran/contact's default, the outline law on the B-spline curve, for
disks of 19 particles or more, and the colour law with 2 rim points for the
7-particle disks, which the outline law does not take (--law colour: the
colour law with rim points at every size, the chart until 2026-12-21).

Usage: accuracy.py LMP OUT_DIR [--sizes 7 19 37 61 91 127] [--scaling bench/scaling.csv]
                   [--packing 7 19 37 61 --dem-calibration out/jamming-dem] [--law outline]
Writes accuracy.csv, accuracy.md and accuracy.png into OUT_DIR.
"""
import argparse
import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(TOP, "tools"))
import brazilian  # noqa: E402
import calibrate_dem  # noqa: E402
from lammps_log import loops, time_step  # noqa: E402


def stage(deck, work, jamming=None):
    """A copy of an example deck in work that finds the shared files (and the
    jamming run folder, for the DEM twin) from there."""
    text = open(deck).read()
    text = text.replace("../disks/", os.path.join(TOP, "examples/disks/"))
    text = text.replace("../../potentials/", os.path.join(TOP, "potentials/"))
    if jamming:
        text = text.replace("../jamming/", jamming + "/")
    path = os.path.join(work, os.path.basename(deck))
    open(path, "w").write(text)
    return path


def run(lmp, deck, work, variables):
    cmd = [lmp, "-in", deck, "-log", "log.lammps", "-screen", "none"]
    for name, value in variables.items():
        cmd += ["-var", name, str(value)]
    subprocess.run(cmd, cwd=work, check=True, stdout=subprocess.DEVNULL)
    log = open(os.path.join(work, "log.lammps")).read()
    timings = loops(log)
    core_seconds = sum(loop.seconds * loop.procs for loop in timings)
    steps = sum(loop.steps for loop in timings)
    return core_seconds, steps


def contact_law(law, particles):
    """the in.jamming / in.calibrate variables of the contact law for disks of
    this many particles"""
    if law == "outline" and particles >= 19:
        return {"normal": "outline", "rim_points": 0, "curve": "bspline"}
    return {"normal": "colour", "rim_points": 2}


def packing_curve(series):
    """Wall pressure and Z without rattlers of the first compression, each
    averaged over phi in bins of 0.01 (plot_jamming.bin_means, as the
    quasi-static check and the small-deformation ratio average)."""
    from plot_jamming import bin_means, first_compression, read_series

    data = read_series(series)
    edges = np.arange(0.85, 0.9181, 0.01)
    phi, p = first_compression(data)
    z = data["z_nr"][(data["cycle"] == 1) & (data["stage"] == 1)]
    return bin_means(phi, p, edges), bin_means(phi, z, edges)


def packing_rows(lmp, sizes, calibration, law):
    """One compression of 100 disks by each SPH resolution and the DEM twin."""
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    two = ["mpirun", "-np", "2", "--oversubscribe", lmp]
    scene = ["-var", "N", "100", "-var", "cycles", "1", "-var", "speed", "0.75"]

    def variables(particles):
        return [word for name, value in contact_law(law, particles).items() for word in ("-var", name, str(value))]
    rows, curves = [], {}
    with tempfile.TemporaryDirectory() as work:
        jam, dem = os.path.join(work, "jamming"), os.path.join(work, "jamming-dem")
        os.makedirs(jam)
        os.makedirs(dem)
        for deck in ("in.prepare", "in.jamming", "scene.include", "protocol.include"):
            stage(os.path.join(TOP, "examples/jamming", deck), jam)
        subprocess.run([lmp, "-in", "in.prepare", "-var", "N", "100", "-log", "none", "-screen", "none"],
                       cwd=jam, check=True)
        for n in sizes:
            subprocess.run(two + ["-in", "in.jamming", "-var", "P", str(n), "-log", "log.lammps", "-screen", "none"]
                           + scene + variables(n), cwd=jam, check=True, env=env, stdout=subprocess.DEVNULL)
            log = open(os.path.join(jam, "log.lammps")).read()
            loop, dt = loops(log)[-1], time_step(log)
            curves[f"SPH {n}"] = packing_curve(os.path.join(jam, "jamming.dat"))
            rows.append((f"SPH {n}", loop.seconds * loop.procs / (loop.steps * dt * 1e3) / 100))
        stage(os.path.join(TOP, "examples/jamming-dem/in.jamming-dem"), dem, jamming=jam)
        for name in ("dem-stiffness.19.include", "restitution.19.include"):
            shutil.copy(os.path.join(calibration, name), dem)
        subprocess.run(two + ["-in", "in.jamming-dem", "-var", "P", "19", "-log", "log.lammps", "-screen", "none"]
                       + scene + variables(19), cwd=dem,
                       check=True, env=env, stdout=subprocess.DEVNULL)
        log = open(os.path.join(dem, "log.lammps")).read()
        loop, dt = loops(log)[-1], time_step(log)
        curves["DEM (calibrated on SPH 19)"] = packing_curve(os.path.join(dem, "jamming-dem.dat"))
        rows.append(("DEM (calibrated on SPH 19)", loop.seconds * loop.procs / (loop.steps * dt * 1e3) / 100))
    reference = curves[f"SPH {max(sizes)}"]
    result = []
    for method, cost in rows:
        if method == f"SPH {max(sizes)}":
            continue
        p, z = curves[method]
        ok = np.isfinite(p) & np.isfinite(reference[0]) & (reference[0] > 0)
        p_error = float(np.mean(np.abs(p[ok] / reference[0][ok] - 1)))
        z_ok = np.isfinite(z) & np.isfinite(reference[1]) & (reference[1] > 0)
        z_error = float(np.mean(np.abs(z[z_ok] / reference[1][z_ok] - 1))) if z_ok.any() else float("nan")
        result.append(dict(method=method, measure="P(phi)", error=p_error, cost=cost,
                           detail=f"mean over {ok.sum()} bins of 0.01"))
        result.append(dict(method=method, measure="Z(phi)", error=z_error, cost=cost,
                           detail=f"mean over {z_ok.sum()} bins with a backbone in the reference"))
    result.append(dict(method=f"SPH {max(sizes)}", measure="P(phi)", error=0.0,
                       cost=dict(rows)[f"SPH {max(sizes)}"], detail="reference"))
    return result


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("lmp")
    parser.add_argument("out_dir")
    parser.add_argument("--sizes", type=int, nargs="+", default=[7, 19, 37, 61, 91, 127])
    parser.add_argument("--scaling", default=os.path.join(HERE, "scaling.csv"))
    parser.add_argument("--packing", type=int, nargs="*", default=[7, 19, 37, 61])
    parser.add_argument("--law", choices=["outline", "colour"], default="outline",
                        help="outline: the outline law (B-spline) from 19 particles on, the colour law "
                             "with 2 rim points at 7; colour: the colour law with 2 rim points at every size")
    parser.add_argument("--approach-max", type=float, default=50e-6,
                        help="compare force-approach curves up to this approach (m): the 127-particle "
                             "column yields beyond about 50 um")
    parser.add_argument("--dem-calibration", default=os.path.join(TOP, "out", "jamming-dem"),
                        help="folder with dem-stiffness.19.include and restitution.19.include")
    args = parser.parse_args(argv)
    os.makedirs(args.out_dir, exist_ok=True)
    lmp = os.path.abspath(args.lmp)
    rows = []
    curves = {}
    with tempfile.TemporaryDirectory() as work:
        brazil = stage(os.path.join(TOP, "examples/brazilian/in.brazilian"), work)
        column = stage(os.path.join(TOP, "examples/jamming-dem/in.calibrate"), work)
        for n in args.sizes:
            seconds, steps = run(lmp, brazil, work, {"N": n})
            simulated_ms = steps * 1e-7 * 1e3          # both decks step 1e-7 s
            cwd = os.getcwd()
            os.chdir(work)
            force, sph, exact = brazilian.centre_stresses(n)
            os.chdir(cwd)
            # the ring mean against the exact field's mean over the same six
            # particles (the closed form of the deck's two-point load), in units
            # of the point load's centre stresses 2F/(pi D) and 6F/(pi D) (at 7
            # particles the exact centre sigma_xx, cos 90 degrees, is zero)
            ring, exact_ring = sph[1], exact[1]
            scale = 2 * force / (math.pi * 2 * brazilian.RADIUS)
            err_xx, err_yy = (ring[0] - exact_ring[0]) / scale, (ring[1] - exact_ring[1]) / (-3 * scale)
            rows.append(dict(method=f"SPH {n}", measure="brazilian", error=max(abs(err_xx), abs(err_yy)),
                             detail=f"sigma_xx {100 * err_xx:+.1f}%, sigma_yy {100 * err_yy:+.1f}% (ring mean, of the point load's)",
                             cost=seconds / simulated_ms))
            seconds, steps = run(lmp, column, work, dict(P=n, disks=2, **contact_law(args.law, n)))
            data = np.loadtxt(os.path.join(work, f"calibrate.{n}.2.dat"), comments="#")
            curves[n] = (data[:, 1], data[:, 2])
            rows.append(dict(method=f"SPH {n}", measure="force-approach", error=None, detail="",
                             cost=seconds / (steps * 1e-7 * 1e3) / 2))
            shutil.copy(os.path.join(work, f"calibrate.{n}.2.dat"), args.out_dir)
    # the force-approach error against the finest SPH, from 10% of the range
    # to where the reference column stays elastic
    finest = max(args.sizes)
    approach, reference = curves[finest]
    upper = (approach > 0.1 * args.approach_max) & (approach <= args.approach_max)
    for row in rows:
        if row["measure"] == "force-approach":
            n = int(row["method"].split()[1])
            a, f = curves[n]
            diff = np.interp(approach[upper], a, f) / reference[upper] - 1
            row["error"] = float(np.max(np.abs(diff)))
            row["detail"] = f"largest |F / F_{finest} - 1|, approach {1e6 * args.approach_max / 10:.0f}-{1e6 * args.approach_max:.0f} um"
    if 19 in curves:
        # the twin's column of two disks: hertz for the outline law (delta = h F^(2/3)), a hooke line else
        column_19 = os.path.join(args.out_dir, "calibrate.19.2.dat")
        if contact_law(args.law, 19)["normal"] == "outline":
            h = calibrate_dem.fit_hertz(column_19)[2]
            twin, twin_detail = (approach[upper] / h) ** 1.5, f"hertz, delta = {h:.4g} F^(2/3)"
        else:
            k = calibrate_dem.fit(column_19)[2]
            twin, twin_detail = k * approach[upper], f"hooke line k = {k:.4g} N/m per m"
        diff = twin / reference[upper] - 1
        granular = None
        if os.path.exists(args.scaling):
            rates = [float(r["median_atom_steps_per_s"]) for r in csv.DictReader(open(args.scaling))
                     if r["method"] == "granular" and r["ranks"] == "1"]
            granular = min(rates) if rates else None
        # one DEM disk a step of 6.4e-7 s (in.jamming-dem for 19-particle calibration)
        cost = (1.0 / granular) / (6.4e-7 * 1e3) if granular else float("nan")
        rows.append(dict(method="DEM (calibrated on SPH 19)", measure="force-approach",
                         error=float(np.max(np.abs(diff))), detail=twin_detail,
                         cost=cost))

    if args.packing:
        rows += packing_rows(lmp, args.packing, args.dem_calibration, args.law)

    with open(os.path.join(args.out_dir, "accuracy.csv"), "w", newline="") as out:
        writer = csv.DictWriter(out, ["method", "measure", "error", "cost", "detail"])
        writer.writeheader()
        for row in rows:
            writer.writerow(dict(row, error=f"{row['error']:.4g}", cost=f"{row['cost']:.4g}"))
    lines = ["| method | measure | error | core-s per simulated ms per disk | detail |", "| --- | --- | --- | --- | --- |"]
    lines += [f"| {r['method']} | {r['measure']} | {100 * r['error']:.1f}% | {r['cost']:.3g} | {r['detail']} |"
              for r in rows]
    open(os.path.join(args.out_dir, "accuracy.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    reference = max(args.packing) if args.packing else None
    fig, axes = plt.subplots(1, 4, figsize=(20, 4.2))
    for ax, measure, title in zip(axes, ("brazilian", "force-approach", "P(phi)", "Z(phi)"),
                                  ("Brazilian centre stresses (closed form)",
                                   f"force-approach of two disks (reference: SPH {finest})",
                                   f"P(phi), 100 disks, one compression (reference: SPH {reference})",
                                   f"Z(phi), 100 disks, one compression (reference: SPH {reference})")):
        mine = [r for r in rows if r["measure"] == measure and r["error"] > 0]
        if not mine:    # a measure not run (--packing with no sizes)
            ax.axis("off")
            continue
        sph = [r for r in mine if r["method"].startswith("SPH")]
        ax.plot([r["cost"] for r in sph], [100 * r["error"] for r in sph], "o-", label="SPH")
        for r in sph:
            ax.annotate(r["method"].split()[1], (r["cost"], 100 * r["error"]), fontsize=8,
                        xytext=(4, 4), textcoords="offset points")
        dem = [r for r in mine if r["method"].startswith("DEM") and math.isfinite(r["cost"])]
        if dem:
            ax.plot([r["cost"] for r in dem], [100 * r["error"] for r in dem], "s", color="C3", label=dem[0]["method"])
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("core-seconds per simulated ms per disk")
        ax.set_ylabel("error (%)")
        ax.set_title(title, fontsize=10)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out_dir, "accuracy.png"), dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
