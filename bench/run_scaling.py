#!/usr/bin/env python3
"""How cost grows: particle-steps per second of the SPH step against the
particle count (about 1,000 to the paper's 146,400) and the rank count, with
the memory LAMMPS reports per particle; MACHDYN smd/ulsph and smd/tlsph on
the same lattices and LAMMPS GRANULAR on as many disks as the lattice has
61-particle disks, side by side in the same invocation.

Usage: run_scaling.py LMP [--repeats 3] [--ranks 1 2] [--sizes 32 64 128 200 382]
A size is nx of the hex lattice of bench/throughput (ny = nx / 2, 2 nx ny
particles: 1,024 to 145,924). LMP must contain MACHDYN (bash
bench/scaling.sh builds one). Writes scaling.csv, scaling.md and
scaling.png next to this script.
"""
import argparse
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tools"))
from lammps_log import loops, memory_per_rank  # noqa: E402
DECKS = ["sphgran", "ulsph", "tlsph", "granular"]


def run(lmp, deck, nx, steps, ranks):
    cmd = [lmp, "-in", f"in.{deck}", "-log", "none", "-var", "steps", str(steps), "-var", "nx", str(nx),
           "-var", "ny", str(nx // 2)]
    if ranks > 1:
        cmd = ["mpirun", "-np", str(ranks), "--oversubscribe"] + cmd
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    out = subprocess.run(cmd, cwd=os.path.join(HERE, "throughput"), capture_output=True, text=True, env=env)
    timings, memory = loops(out.stdout), memory_per_rank(out.stdout)
    if out.returncode != 0 or not timings or not memory:
        sys.exit(f"{deck} nx {nx} on {ranks} ranks failed:\n{out.stdout[-2000:]}\n{out.stderr[-2000:]}")
    loop = timings[-1]
    bytes_per_particle = memory[1] * ranks * 2**20 / loop.atoms
    return loop.atoms * loop.steps / loop.seconds, loop.atoms, bytes_per_particle


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("lmp")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--sizes", type=int, nargs="+", default=[32, 64, 128, 200, 382])
    parser.add_argument("--decks", nargs="+", default=DECKS)
    parser.add_argument("--output", default=os.path.join(HERE, "scaling"))
    parser.add_argument("--plot-only", action="store_true", help="redraw scaling.png from scaling.csv")
    args = parser.parse_args()
    if args.plot_only:
        plot(args.output)
        return
    lmp = os.path.abspath(args.lmp)
    rates, atoms, memory = {}, {}, {}
    for repeat in range(args.repeats):
        for nx in args.sizes:
            # fewer steps on the large lattices, so that every run lasts about a second
            steps = max(10, int(4e6 / (2 * nx * (nx // 2))))
            for ranks in args.ranks:
                for deck in args.decks:
                    rate, n, mem = run(lmp, deck, nx, steps if deck != "granular" else 20 * steps, ranks)
                    rates.setdefault((deck, nx, ranks), []).append(rate)
                    atoms[(deck, nx)] = n
                    memory[(deck, nx, ranks)] = mem
                    print(f"repeat {repeat + 1}: {deck:8s} nx {nx:4d} ({n:6d} atoms) {ranks} rank(s): "
                          f"{rate / 1e6:.3f} M atom-steps/s, {mem:.0f} bytes/atom", flush=True)
    median = {key: statistics.median(v) for key, v in rates.items()}
    with open(args.output + ".csv", "w") as out:
        out.write("method,nx,atoms,ranks,repeats,median_atom_steps_per_s,min,max,bytes_per_atom\n")
        for (deck, nx, ranks), values in sorted(rates.items()):
            out.write(f"{deck},{nx},{atoms[(deck, nx)]},{ranks},{len(values)},{median[(deck, nx, ranks)]:.6g},"
                      f"{min(values):.6g},{max(values):.6g},{memory[(deck, nx, ranks)]:.0f}\n")
    first = args.ranks[0]
    lines = [f"Scaling, median of {args.repeats} interleaved runs ({time.strftime('%Y-%m-%d')}, "
             f"{os.uname().nodename}, {os.cpu_count()} cores). Atoms: SPH particles, or DEM disks (granular).", "",
             "| method | atoms | ranks | M atom-steps/s | vs ulsph | parallel efficiency | bytes/atom |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for deck in args.decks:
        for nx in args.sizes:
            for ranks in args.ranks:
                m = median[(deck, nx, ranks)]
                ulsph = median.get(("ulsph", nx, ranks))
                vs = f"{m / ulsph:.2f}" if ulsph and deck != "granular" else "-"
                eff = m / (ranks * median[(deck, nx, first)] / first)
                lines.append(f"| {deck} | {atoms[(deck, nx)]} | {ranks} | {m / 1e6:.3f} | {vs} | {eff:.2f} | "
                             f"{memory[(deck, nx, ranks)]:.0f} |")
    open(args.output + ".md", "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))

    plot(args.output)


def plot(output):
    """scaling.png from scaling.csv: one colour per method, one line style per rank count."""
    import csv

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = list(csv.DictReader(open(output + ".csv")))
    methods = list(dict.fromkeys(r["method"] for r in rows))
    ranks = sorted(set(int(r["ranks"]) for r in rows))
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for k, method in enumerate(methods):
        colour = f"C{k}"
        for rank, style in zip(ranks, ("-", "--", ":")):
            mine = sorted((int(r["atoms"]), float(r["median_atom_steps_per_s"]), float(r["bytes_per_atom"]))
                          for r in rows if r["method"] == method and int(r["ranks"]) == rank)
            left.plot([m[0] for m in mine], [m[1] / 1e6 for m in mine], "o" + style, color=colour,
                      label=f"{method}, {rank} rank(s)")
            if rank == ranks[0]:
                right.plot([m[0] for m in mine], [m[2] for m in mine], "o-", color=colour, label=method)
    for ax in (left, right):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("atoms (SPH particles; DEM disks for granular)")
    left.set_ylabel("M atom-steps/s")
    left.legend(fontsize=7, ncol=2)
    right.set_ylabel(f"bytes per atom (LAMMPS estimate, {ranks[0]} rank)")
    right.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(output + ".png", dpi=110)


if __name__ == "__main__":
    main()
