#!/usr/bin/env python3
"""An animation of one compression cycle of examples/jamming.

Reads the snapshots that in.jamming writes with -var frames N (N per cycle,
first cycle): RUN_DIR/frames/particles.STEP.dump (every SPH particle: id, mol,
x, y and its pressure from compute sphgran/stress/atom) and
RUN_DIR/frames/contacts.STEP.dump (compute sphgran/contact/local), and the
time series RUN_DIR/jamming.dat for the wall position, phi and the pressure.
Each frame draws the particles coloured by their pressure, the force chains
over them (lines between the disk centres, width by force), the moving
walls, and phi, P and the stage of the cycle in a corner. Writes a GIF
(Pillow, through matplotlib).

    python3 tools/animate_cycle.py out/jamming out/jamming-cycle.gif
"""
import argparse
import glob
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.animation import FuncAnimation, PillowWriter  # noqa: E402
from matplotlib.collections import EllipseCollection, LineCollection  # noqa: E402

from plot_jamming import STAGES, read_dump, read_series, state_at  # noqa: E402


def snapshots(run_dir):
    """(step, particle rows, contact rows) of every frame, by step."""
    frames = []
    for path in glob.glob(os.path.join(run_dir, "frames", "particles.*.dump")):
        step = int(re.search(r"particles\.(\d+)\.dump", path).group(1))
        particles = read_dump(path, "ITEM: ATOMS")
        contacts_path = os.path.join(run_dir, "frames", f"contacts.{step}.dump")
        contacts = read_dump(contacts_path, "ITEM: ENTRIES").reshape(-1, 8) \
            if os.path.exists(contacts_path) else np.zeros((0, 8))
        frames.append((step, particles, contacts))
    return sorted(frames, key=lambda f: f[0])


def particle_spacing(particles):
    """The median distance to the nearest particle of the same disk."""
    nearest = []
    for disk in np.unique(particles[:, 1])[:20]:
        xy = particles[particles[:, 1] == disk][:, 2:4]
        if len(xy) < 2:
            continue
        d = np.hypot(*(xy[:, None, :] - xy[None, :, :]).transpose(2, 0, 1))
        np.fill_diagonal(d, np.inf)
        nearest.extend(d.min(axis=1))
    return float(np.median(nearest))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run_dir", help="the run's folder (with jamming.dat and frames/)")
    parser.add_argument("output", help="the GIF to write")
    parser.add_argument("--fps", type=float, default=8.0, help="frames per second (default 8)")
    args = parser.parse_args(argv)

    frames = snapshots(args.run_dir)
    if not frames:
        sys.exit(f"animate_cycle: no frames in {args.run_dir}/frames "
                 "(run in.jamming with -var frames N)")
    series = read_series(os.path.join(args.run_dir, "jamming.dat"))
    if "wall" not in series:
        sys.exit("animate_cycle: jamming.dat has no wall position column (v_xhi)")
    dp = particle_spacing(frames[0][1])
    pressures = np.concatenate([f[1][:, 4] for f in frames])
    top = np.percentile(pressures, 95) / 1e6
    largest_wall = float(series["wall"].max())

    fig, ax = plt.subplots(figsize=(6.6, 5.6))
    ax.set_xlim(-0.02 * largest_wall * 1e3, 1.02 * largest_wall * 1e3)
    ax.set_ylim(-0.02 * largest_wall * 1e3, 1.02 * largest_wall * 1e3)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    first = frames[0][1]
    particles = EllipseCollection(np.full(len(first), dp * 1e3), np.full(len(first), dp * 1e3),
                                  np.zeros(len(first)), units="xy", offsets=first[:, 2:4] * 1e3,
                                  offset_transform=ax.transData, cmap="viridis")
    particles.set_clim(0.0, top)
    ax.add_collection(particles)
    fig.colorbar(particles, ax=ax, shrink=0.8, label="particle pressure (MPa)")
    chains = LineCollection([], colors="red", alpha=0.7)
    ax.add_collection(chains)
    walls, = ax.plot([], [], color="k", lw=2.0)
    label = ax.text(0.02, 0.98, "", transform=ax.transAxes, va="top", fontsize=9,
                    bbox=dict(facecolor="white", alpha=0.85, edgecolor="none"))

    def draw(k):
        step, rows, contacts = frames[k]
        particles.set_offsets(rows[:, 2:4] * 1e3)
        particles.set_array(rows[:, 4] / 1e6)
        if len(contacts):
            force = np.hypot(contacts[:, 2], contacts[:, 3])
            point, branch = contacts[:, 4:6], contacts[:, 6:8]
            chains.set_segments(np.stack([point - 0.5 * branch, point + 0.5 * branch], axis=1) * 1e3)
            chains.set_linewidths(np.minimum(1.2 * force / force.mean(), 4.0))
        else:
            chains.set_segments([])
        s = state_at(series, step)
        wall = s["wall"] * 1e3
        walls.set_data([0, wall, wall, 0, 0], [0, 0, wall, wall, 0])
        label.set_text(f"cycle {int(s['cycle'])}, {STAGES.get(int(s['stage']), '')}\n"
                       f"phi = {s['phi']:.4f}\nP (walls) = {s['p_walls'] / 1e6:.1f} MPa\n"
                       f"{len(contacts)} contacts")
        return particles, chains, walls, label

    ax.set_title("one cycle: particle pressure and force chains (red, width by force)", fontsize=10)
    fig.tight_layout()
    animation = FuncAnimation(fig, draw, frames=len(frames), blit=False)
    animation.save(args.output, writer=PillowWriter(fps=args.fps), dpi=100)
    print(f"animate_cycle: {len(frames)} frames, steps {frames[0][0]}-{frames[-1][0]}, "
          f"written to {args.output}")


if __name__ == "__main__":
    main()
