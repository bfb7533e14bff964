#!/usr/bin/env bash
# The README's main-job command: set up and build, run the main example on
# 2 MPI ranks, and write its figure as PNG. Safe to run again.
# Until the cyclic-compression scene exists, the main job is the elastic-disk
# example (a vibrating lead disk of the paper's size).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${SPHGRAN_BUILD:-$top/build}
out=${SPHGRAN_OUT:-$top/out}
bash "$top/tools/setup.sh" lmp
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$out/elastic-disk"
cd "$out/elastic-disk"
cp "$top/examples/elastic-disk/in.elastic-disk" .
sed -i "s|\.\./disks/|$top/examples/disks/|; s|\.\./\.\./potentials/|$top/potentials/|" in.elastic-disk
mpirun -np 2 --oversubscribe "$build/lmp" -in in.elastic-disk -log log.lammps | grep -E "^ +[0-9]+ |Loop time" || true
/usr/bin/python3 "$top/tools/plot_elastic_disk.py" energy.dat "$out/elastic-disk-energy.png"
echo "main job done: figures in $out"
