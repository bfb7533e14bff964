#!/usr/bin/env bash
# The README's main-job command: set up and build, then run the cyclic
# compression of examples/jamming (200 lead disks of 19 SPH particles, two
# cycles, about 3 minutes on 2 cores) and the elastic-disk example, and
# write their figures as PNG files into out/. Safe to run again: a run whose
# decks and lmp binary are unchanged and whose output is complete is not
# repeated, only plotted.
#   SPHGRAN_JAMMING_ARGS="-var N 100 -var P 19" bash tools/main.sh   (a smaller scene)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${SPHGRAN_BUILD:-$top/build}
out=${SPHGRAN_OUT:-$top/out}
ranks=${SPHGRAN_RANKS:-2}
jamming_args=${SPHGRAN_JAMMING_ARGS:-}
bash "$top/tools/setup.sh" lmp
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
lmp=(mpirun -np "$ranks" --oversubscribe "$build/lmp")

# a copy of an example deck that finds the shared files from anywhere
stage() {
  sed "s|\.\./disks/|$top/examples/disks/|; s|\.\./\.\./potentials/|$top/potentials/|" "$1" > "$(basename "$1")"
}

mkdir -p "$out/elastic-disk" "$out/jamming"
cd "$out/elastic-disk"
stage "$top/examples/elastic-disk/in.elastic-disk"
"${lmp[@]}" -in in.elastic-disk -log log.lammps > /dev/null
/usr/bin/python3 "$top/tools/plot_elastic_disk.py" energy.dat "$out/elastic-disk-energy.png"

cd "$out/jamming"
stage "$top/examples/jamming/in.prepare"
stage "$top/examples/jamming/in.jamming"
stamp=$(cat in.prepare in.jamming "$build/lmp" | sha256sum | cut -c1-16)-$(echo "$ranks $jamming_args" | sha256sum | cut -c1-8)
if [ -f stamp ] && [ "$(cat stamp)" = "$stamp" ] && grep -q "^Total wall time" log.lammps 2>/dev/null; then
  echo "main job: jamming run unchanged since $(date -r stamp), plotting only"
else
  rm -f stamp contacts.*.dump jamming.dat
  n=$(echo "$jamming_args" | sed -n 's/.*-var N \([0-9]*\).*/\1/p'); n=${n:-200}
  "$build/lmp" -in in.prepare -var N "$n" -log log.prepare | grep "^prepare:"
  echo "main job: running the cyclic compression on $ranks ranks (progress and time left in $out/jamming/log.lammps)"
  # shellcheck disable=SC2086
  "${lmp[@]}" -in in.jamming $jamming_args -log log.lammps | grep -E "^jamming:|Loop time"
  echo "$stamp" > stamp
fi
/usr/bin/python3 "$top/tools/plot_jamming.py" . "$out"
echo "main job done: figures in $out"
