#!/usr/bin/env bash
# The README's main-job command: set up and build, then run the cyclic
# compression of examples/jamming (200 lead disks of 37 SPH particles, two
# cycles, about 17 minutes on 2 cores), its DEM twin examples/jamming-dem
# (calibrated on the same SPH disks; seconds) and the elastic-disk example,
# and write their figures as PNG files into out/, with an animation of the
# first cycle (out/jamming-cycle.gif). Safe to run again: a run whose
# decks and lmp binary are unchanged and whose output is complete is not
# repeated, only plotted.
#   SPHGRAN_JAMMING_ARGS="-var N 100" bash tools/main.sh   (a smaller scene)
#   SPHGRAN_JAMMING_ARGS="-var P 19 -var normal average" bash tools/main.sh   (the paper's contact normal)
#   SPHGRAN_JAMMING_ARGS="-var normal colour -var rim_points 2" bash tools/main.sh   (the colour law with rim points: the default before 2026-12-21)
#   SPHGRAN_JAMMING_ARGS="-var normal colour -var rim_points 0 -var momentum paper" bash tools/main.sh   (the defaults before 2026-12-17)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${SPHGRAN_BUILD:-$top/build}
out=${SPHGRAN_OUT:-$top/out}
ranks=${SPHGRAN_RANKS:-2}
# the first cycle's snapshots for the animation (a -var frames of the
# user's comes first and wins)
jamming_args="${SPHGRAN_JAMMING_ARGS:-} -var frames 40"
bash "$top/tools/setup.sh" lmp
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
lmp=(mpirun -np "$ranks" --oversubscribe "$build/lmp")

runs=$out
# shellcheck source=tools/jamming_stage.sh
source "$top/tools/jamming_stage.sh"
# a run is repeated only when its decks, the binary or the arguments changed
fingerprint() {
  echo "$(cat "$@" "$build/lmp" | sha256sum | cut -c1-16)-$(echo "$ranks $jamming_args" | sha256sum | cut -c1-8)"
}
unchanged() {
  [ -f stamp ] && [ "$(cat stamp)" = "$1" ] && grep -q "^Total wall time" log.lammps 2>/dev/null
}
value_of() {    # value_of NAME DEFAULT: a -var NAME value of the jamming arguments
  local v
  v=$(echo "$jamming_args" | sed -n "s/.*-var $1 \([^ ]*\).*/\1/p")
  echo "${v:-$2}"
}

mkdir -p "$out/elastic-disk" "$out/jamming" "$out/jamming-dem"
cd "$out/elastic-disk"
stage_decks elastic-disk in.elastic-disk
"${lmp[@]}" -in in.elastic-disk -log log.lammps > /dev/null
/usr/bin/python3 "$top/tools/plot_elastic_disk.py" energy.dat "$out/elastic-disk-energy.png"

n=$(value_of N 200)
p=$(value_of P 37)
sizes=$(value_of sizes mono)
cd "$out/jamming"
stage_decks jamming in.prepare in.jamming scene.include protocol.include
stamp=$(fingerprint in.prepare in.jamming scene.include protocol.include)
if unchanged "$stamp"; then
  echo "main job: jamming run unchanged since $(date -r stamp), plotting only"
else
  rm -rf stamp contacts.*.dump jamming.dat frames
  "$build/lmp" -in in.prepare -var N "$n" -var sizes "$sizes" -log log.prepare | grep "^prepare:"
  echo "main job: running the cyclic compression on $ranks ranks (progress and time left in $out/jamming/log.lammps)"
  # shellcheck disable=SC2086
  "${lmp[@]}" -in in.jamming $jamming_args -log log.lammps | grep -E "^jamming:|Loop time|^onset"
  echo "$stamp" > stamp
fi

cd "$out/jamming-dem"
stage_decks jamming-dem in.calibrate in.restitution in.jamming-dem
stamp=$(fingerprint in.calibrate in.restitution in.jamming-dem "$top/tools/calibrate_dem.py" ../jamming/stamp)
if unchanged "$stamp"; then
  echo "main job: DEM twin unchanged since $(date -r stamp), plotting only"
else
  rm -f stamp dem-contacts.*.dump dem-disks.*.dump jamming-dem.dat
  calibrate_twin "$build/lmp" "$p" "$(value_of speed 0.75)" "$(value_of normal outline)" "$(value_of rim_points 0)" "$(value_of momentum corrected)" "$(value_of curve bspline)" --figure "$out/dem-calibration.png"
  echo "main job: running the DEM twin on $ranks ranks"
  # shellcheck disable=SC2086
  "${lmp[@]}" -in in.jamming-dem $jamming_args -log log.lammps | grep -E "^jamming-dem:|Loop time|^onset"
  echo "$stamp" > stamp
fi
cd "$out"
/usr/bin/python3 "$top/tools/plot_jamming.py" jamming "$out" --dem jamming-dem | tee "$out/jamming-summary.txt"
/usr/bin/python3 "$top/tools/animate_cycle.py" jamming "$out/jamming-cycle.gif"
echo "main job done: figures in $out"
