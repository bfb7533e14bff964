#!/usr/bin/env bash
# Reproducibility of the jamming decks on a small scene (100 disks of 7
# particles, one fast cycle): the same seed gives the same packing (in.prepare
# is run serially, as the decks and tools/main.sh do: its damped relaxation
# follows a different path on another rank count) and, on the same rank
# count, the same output file; 1 and 2 ranks give the same curves within
# plotting accuracy (1% of each observable's range), for SPH and the DEM twin.
# The colour contact law with rim points (7-particle disks are too coarse
# for the decks' default outline law), and the same without rim points and
# with the paper's momentum equation. 1 and 2 ranks sum the pairs of a disk split between ranks in
# another order: the printed series agree to round-off, amplified by the
# packing's dynamics (5e-7 of a range at most with the defaults).
#   tools/reproduce_jamming.sh LMP WORKDIR
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
lmp=$1
work=$2
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
two=(mpirun -np 2 --oversubscribe "$lmp")
compare=(/usr/bin/python3 "$top/tools/compare_series.py")
rm -rf "$work" && mkdir -p "$work/jamming" "$work/jamming-dem"
runs=$work
# shellcheck source=tools/jamming_stage.sh
source "$top/tools/jamming_stage.sh"
scene=(-var N 100 -var P 7 -var cycles 1 -var speed 5 -var hold_transits 1 -var normal colour -var rim_points 2)

cd "$work/jamming"
stage_decks jamming in.prepare in.jamming scene.include protocol.include
"$lmp" -in in.prepare -var N 100 -var seed 4711 -log none -screen none && mv disks.100.mono.include first.include
"$lmp" -in in.prepare -var N 100 -var seed 4711 -log none -screen none
cmp first.include disks.100.mono.include
echo "reproduce_jamming: in.prepare, same seed: the same packing"
for run in a b; do
  "$lmp" -in in.jamming "${scene[@]}" -log none -screen none && mv jamming.dat "sph.1.$run.dat"
done
"${compare[@]}" --exact sph.1.a.dat sph.1.b.dat
"${two[@]}" -in in.jamming "${scene[@]}" -log none -screen none && mv jamming.dat sph.2.dat
"${compare[@]}" sph.1.a.dat sph.2.dat --tolerance 0.01
# without rim points, and with Eq. 16
other=(-var rim_points 0 -var momentum paper)
"$lmp" -in in.jamming "${scene[@]}" "${other[@]}" -log none -screen none && mv jamming.dat plain.1.dat
"${two[@]}" -in in.jamming "${scene[@]}" "${other[@]}" -log none -screen none && mv jamming.dat plain.2.dat
"${compare[@]}" plain.1.dat plain.2.dat --tolerance 0.01

cd "$work/jamming-dem"
stage_decks jamming-dem in.calibrate in.restitution in.jamming-dem
calibrate_twin "$lmp" 7 5 colour 0 corrected circles > /dev/null
for run in a b; do
  "$lmp" -in in.jamming-dem "${scene[@]}" -log none -screen none && mv jamming-dem.dat "dem.1.$run.dat"
done
"${compare[@]}" --exact dem.1.a.dat dem.1.b.dat
"${two[@]}" -in in.jamming-dem "${scene[@]}" -log none -screen none && mv jamming-dem.dat dem.2.dat
"${compare[@]}" dem.1.a.dat dem.2.dat --tolerance 0.01
echo "reproduce_jamming: passed"
