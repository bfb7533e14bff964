#!/usr/bin/env bash
# A seconds-long run of the jamming decks (100 disks of 7 particles, one fast
# cycle) and its figures, so that the test suite catches a broken deck or tool.
#   tools/smoke_jamming.sh LMP WORKDIR
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
lmp=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
for deck in in.prepare in.jamming; do
  sed "s|\.\./disks/|$top/examples/disks/|; s|\.\./\.\./potentials/|$top/potentials/|" \
    "$top/examples/jamming/$deck" > "$deck"
done
"$lmp" -in in.prepare -var N 100 -log none -screen none
"$lmp" -in in.jamming -var N 100 -var P 7 -var cycles 1 -var speed 20 -var hold_transits 1 -log log.lammps -screen none
rows=$(grep -cv '^#' jamming.dat)
[ "$rows" -gt 10 ] || { echo "smoke_jamming: only $rows rows in jamming.dat" >&2; exit 1; }
/usr/bin/python3 "$top/tools/plot_jamming.py" . figures
for f in force_chains coordination pressure force_pdf; do test -s "figures/$f.png"; done
echo "smoke_jamming: $rows rows of observables, 4 figures"
