#!/usr/bin/env bash
# The ten-cycle study (examples/jamming/README.md, "Ten cycles"): mono-sized
# and bidisperse packings of N disks of P particles on several seeds, each
# compressed through ten cycles by SPH (the colour law with rim points) and
# by its DEM twin calibrated on the same disks; then tools/cycles.py writes
# the per-cycle table and figures. Runs are serial, JOBS at a time; a run
# whose log is complete and whose settings and binary are unchanged is not
# repeated.
#   tools/ten_cycles.sh OUT_DIR
#   env: SPHGRAN_BUILD (build/), SEEDS ("1 2 3"), N (100), P (19), JOBS (2),
#        CYCLES (10), SPH_ARGS ("-var normal colour -var rim_points 2"), SCENE_ARGS (more -var
#        settings for both decks, e.g. "-var speed 5 -var hold_transits 1")
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
out=$(mkdir -p "$1" && cd "$1" && pwd)
build=${SPHGRAN_BUILD:-$top/build}
lmp=$build/lmp
seeds=${SEEDS:-1 2 3}
n=${N:-100}
p=${P:-19}
jobs=${JOBS:-2}
cycles=${CYCLES:-10}
sph_args=${SPH_ARGS:--var normal colour -var rim_points 2}
rim_points=$(echo "$sph_args" | sed -n 's/.*-var rim_points \([^ ]*\).*/\1/p')
momentum=$(echo "$sph_args" | sed -n 's/.*-var momentum \([^ ]*\).*/\1/p')
normal=$(echo "$sph_args" | sed -n 's/.*-var normal \([^ ]*\).*/\1/p')
curve=$(echo "$sph_args" | sed -n 's/.*-var curve \([^ ]*\).*/\1/p')
scene="-var N $n -var P $p -var cycles $cycles ${SCENE_ARGS:-}"
speed=$(echo "$scene" | sed -n 's/.*-var speed \([^ ]*\).*/\1/p')
# a run is repeated when the binary, a deck or the settings changed
stamp="$(cat "$lmp" "$top"/examples/jamming/{in.prepare,in.jamming,scene.include,protocol.include} \
  "$top"/examples/jamming-dem/{in.calibrate,in.restitution,in.jamming-dem} | sha256sum | cut -c1-16) $scene $sph_args"
# shellcheck source=tools/jamming_stage.sh
source "$top/tools/jamming_stage.sh"

done_before() {    # done_before DIR: its run is complete with these settings
  [ -f "$1/stamp" ] && [ "$(cat "$1/stamp")" = "$stamp" ] && grep -q "^Total wall time" "$1/log.lammps"
}

# the DEM twin's calibration on the SPH disks, once
mkdir -p "$out/calibration/jamming-dem"
(
  cd "$out/calibration/jamming-dem"
  runs=$out/calibration
  if [ ! -f stamp ] || [ "$(cat stamp)" != "$stamp" ]; then
    stage_decks jamming-dem in.calibrate in.restitution in.jamming-dem
    # the twin calibrated on the law the SPH runs use (the decks' defaults
    # where SPH_ARGS names none: the outline law with the B-spline curve)
    calibrate_twin "$lmp" "$p" "${speed:-0.75}" "${normal:-outline}" "${rim_points:-0}" "${momentum:-corrected}" "${curve:-bspline}"
    echo "$stamp" > stamp
  fi
)

# the packings (serial, quick) and the list of runs
tasks=()
for sizes in mono bi; do
  for seed in $seeds; do
    runs=$out/$sizes/seed$seed
    mkdir -p "$runs/jamming" "$runs/jamming-dem"
    (cd "$runs/jamming" && stage_decks jamming in.prepare in.jamming scene.include protocol.include &&
      { [ -f "disks.$n.$sizes.include" ] || "$lmp" -in in.prepare -var N "$n" -var sizes "$sizes" -var seed "$seed" -log log.prepare -screen none; })
    (cd "$runs/jamming-dem" && stage_decks jamming-dem in.jamming-dem &&
      cp "$out/calibration/jamming-dem/dem-stiffness.$p.include" "$out/calibration/jamming-dem/restitution.$p.include" .)
    done_before "$runs/jamming" || tasks+=("$runs/jamming in.jamming $sizes $sph_args")
    done_before "$runs/jamming-dem" || tasks+=("$runs/jamming-dem in.jamming-dem $sizes")
  done
done

run_one() {    # run_one DIR DECK SIZES [ARGS...]
  local dir=$1 deck=$2 sizes=$3
  shift 3
  cd "$dir"
  rm -f stamp contacts.*.dump dem-contacts.*.dump dem-disks.*.dump
  # shellcheck disable=SC2086
  if "$lmp" -in "$deck" $scene -var sizes "$sizes" "$@" -log log.lammps -screen none; then
    echo "$stamp" > stamp
    echo "ten_cycles: $dir: $(grep '^Loop time' log.lammps | tail -1)"
  else
    echo "ten_cycles: $dir FAILED: $(grep "^ERROR" log.lammps | head -1)"
  fi
}
export -f run_one
export lmp scene stamp
printf '%s\n' "${tasks[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one {}'

for sizes in mono bi; do
  sph=() dem=()
  for seed in $seeds; do
    sph+=("$out/$sizes/seed$seed/jamming")
    dem+=("$out/$sizes/seed$seed/jamming-dem")
  done
  /usr/bin/python3 "$top/tools/cycles.py" "$out/$sizes" --sph "${sph[@]}" --dem "${dem[@]}" --label "$sizes" |
    tee "$out/$sizes/cycles.txt"
done
