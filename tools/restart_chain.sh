#!/usr/bin/env bash
# A jamming run in pieces gives the run done at once (small scene: 100 disks
# of 7 particles with rim points, one fast cycle): the whole run on 1 rank
# against three pieces, the first stopped by -var until, the second continued
# from its restart file and writing restart files on the way (-var
# restart_every, files written during a run), the third continued from the
# last of those on 2 ranks. jamming.dat (first row of each step) and every
# contact snapshot must be identical; tools/cycles.py reads the run and the
# cycle dissipates energy.
#   tools/restart_chain.sh LMP WORKDIR
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
lmp=$1
work=$2
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
rm -rf "$work" && mkdir -p "$work/jamming" && cd "$work/jamming"
runs=$work
# shellcheck source=tools/jamming_stage.sh
source "$top/tools/jamming_stage.sh"
stage_decks jamming in.prepare in.jamming scene.include protocol.include
scene=(-var N 100 -var P 7 -var cycles 1 -var speed 5 -var hold_transits 1 -var normal colour -var rim_points 2)
"$lmp" -in in.prepare -var N 100 -log none -screen none

for d in whole pieces; do
  mkdir $d && cp in.jamming scene.include protocol.include disks.100.mono.include $d/
done
(cd whole && "$lmp" -in in.jamming "${scene[@]}" -log log.lammps -screen none)
cd pieces
"$lmp" -in in.jamming "${scene[@]}" -var until 1500 -log log.1 -screen none
grep "^jamming: stopped" log.1
"$lmp" -in in.jamming "${scene[@]}" -var continue_from 1512 -var until 3000 -var restart_every 700 -log log.2 -screen none
grep "^jamming: stopped" log.2
ls restart.2100.jamming restart.2800.jamming restart.3010.jamming > /dev/null
mpirun -np 2 --oversubscribe "$lmp" -in in.jamming "${scene[@]}" -var continue_from 2800 -log log.3 -screen none
# a piece that would end before it starts is refused with a message
if "$lmp" -in in.jamming "${scene[@]}" -var continue_from 1512 -var until 1000 -log log.bad -screen none; then
  echo "restart_chain: until below the restart step was accepted"
  exit 1
fi
grep -q "^ERROR: in.jamming: the run is already at step 1512" log.bad
cd ..
/usr/bin/python3 "$top/tools/compare_series.py" --exact whole/jamming.dat pieces/jamming.dat
for f in whole/contacts.*.dump; do
  cmp "$f" "pieces/${f#whole/}"
done
# the per-cycle tool on the run: the cycle dissipates (the walls' work
# exceeds the kinetic energy left: neither the colour law nor the SPH
# stress may gain energy)
/usr/bin/python3 "$top/tools/cycles.py" cycles --sph whole --label chain > /dev/null
/usr/bin/python3 - cycles/cycles.csv <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 1, rows
work, dissipated = float(rows[0]["work"]), float(rows[0]["dissipated"])
print(f"restart_chain: cycle 1: walls' work {work:.4g} J/m, dissipated {dissipated:.4g} J/m")
assert 0.0 < dissipated <= work, "the cycle must dissipate"
PY
echo "restart_chain: $(ls whole/contacts.*.dump | wc -l) contact snapshots identical; passed"
