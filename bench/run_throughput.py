#!/usr/bin/env python3
"""Throughput of the SPH step: USER-SPHGRAN against MACHDYN smd/ulsph and
smd/tlsph on the same 40,000-particle lattice with 30 neighbours each.

Runs each deck several times, interleaved so that all peers see the same
machine state, takes medians of particle-steps per second from LAMMPS' loop
time, and writes throughput.csv and throughput.md next to this script.

Usage: run_throughput.py LMP [--repeats 5] [--steps 200] [--ranks 1 2]
LMP must contain MACHDYN (bash bench/throughput.sh builds one).
"""
import argparse
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tools"))
from lammps_log import loops  # noqa: E402
DECKS = ["sphgran", "ulsph", "tlsph"]


def run(lmp, deck, steps, ranks):
    cmd = [lmp, "-in", f"in.{deck}", "-log", "none", "-var", "steps", str(steps)]
    if ranks > 1:
        cmd = ["mpirun", "-np", str(ranks), "--oversubscribe"] + cmd
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    out = subprocess.run(cmd, cwd=os.path.join(HERE, "throughput"), capture_output=True, text=True, env=env)
    timings = loops(out.stdout)
    if out.returncode != 0 or not timings:
        sys.exit(f"{deck} on {ranks} ranks failed:\n{out.stdout[-2000:]}\n{out.stderr[-2000:]}")
    loop = timings[-1]
    return loop.atoms * loop.steps / loop.seconds, loop.atoms


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("lmp")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--decks", nargs="+", default=DECKS)
    parser.add_argument("--output", default=os.path.join(HERE, "throughput"))
    args = parser.parse_args()
    args.lmp = os.path.abspath(args.lmp)

    samples = {}
    natoms = 0
    for repeat in range(args.repeats):
        for ranks in args.ranks:
            for deck in args.decks:
                rate, natoms = run(args.lmp, deck, args.steps, ranks)
                samples.setdefault((deck, ranks), []).append(rate)
                print(f"repeat {repeat + 1}: {deck:8s} {ranks} rank(s): {rate / 1e6:.3f} M particle-steps/s", flush=True)

    median = {key: statistics.median(v) for key, v in samples.items()}
    with open(args.output + ".csv", "w") as out:
        out.write("method,ranks,particles,repeats,median_particle_steps_per_s,min,max\n")
        for (deck, ranks), values in sorted(samples.items()):
            out.write(f"{deck},{ranks},{natoms},{len(values)},{median[(deck, ranks)]:.6g},{min(values):.6g},{max(values):.6g}\n")
    lines = [f"Throughput of one SPH step, {natoms} particles, 30 neighbours each, "
             f"{args.steps} steps, median of {args.repeats} interleaved runs "
             f"({time.strftime('%Y-%m-%d')}, {os.uname().nodename}, {os.cpu_count()} cores).", "",
             "| method | ranks | M particle-steps/s | per rank | vs smd/ulsph (same ranks) | parallel efficiency |",
             "| --- | --- | --- | --- | --- | --- |"]
    for deck in args.decks:
        for ranks in args.ranks:
            m = median[(deck, ranks)]
            ratio = m / median[("ulsph", ranks)] if ("ulsph", ranks) in median else float("nan")
            eff = m / (ranks * median[(deck, args.ranks[0])]) if ranks != args.ranks[0] else 1.0
            lines.append(f"| {deck} | {ranks} | {m / 1e6:.3f} | {m / ranks / 1e6:.3f} | {ratio:.2f} | {eff:.2f} |")
    with open(args.output + ".md", "w") as out:
        out.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
