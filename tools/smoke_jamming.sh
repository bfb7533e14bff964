#!/usr/bin/env bash
# A seconds-long run of the jamming decks (100 disks of 7 particles with the
# colour law, one fast cycle; and the start of a cycle of 19-particle disks
# with the decks' default outline law), of the DEM twin's calibration and
# run (hooke for the colour law, hertz for the outline law), and of the
# figure tool, so that the test suite catches a broken deck
# or tool.
#   tools/smoke_jamming.sh LMP WORKDIR
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
lmp=$1
work=$2
rm -rf "$work" && mkdir -p "$work/jamming" "$work/jamming-dem"
runs=$work
# shellcheck source=tools/jamming_stage.sh
source "$top/tools/jamming_stage.sh"
cd "$work/jamming"
stage_decks jamming in.prepare in.jamming scene.include protocol.include
"$lmp" -in in.prepare -var N 100 -log none -screen none
fast=(-var N 100 -var P 7 -var cycles 1 -var speed 20 -var hold_transits 1 -var normal colour -var rim_points 0)
"$lmp" -in in.jamming "${fast[@]}" -var frames 6 -log log.lammps -screen none
rows=$(grep -cv '^#' jamming.dat)
frames=$(find frames -name 'particles.*.dump' | wc -l)
[ "$frames" -eq 6 ] || { echo "smoke_jamming: $frames particle snapshots, expected 6" >&2; exit 1; }
[ "$rows" -gt 10 ] || { echo "smoke_jamming: only $rows rows in jamming.dat" >&2; exit 1; }

cd "$work/jamming-dem"
stage_decks jamming-dem in.calibrate in.restitution in.jamming-dem
calibrate_twin "$lmp" 7 5 colour 0 corrected circles
"$lmp" -in in.jamming-dem "${fast[@]}" -log log.lammps -screen none
dem_rows=$(grep -cv '^#' jamming-dem.dat)
[ "$dem_rows" -gt 10 ] || { echo "smoke_jamming: only $dem_rows rows in jamming-dem.dat" >&2; exit 1; }
# the outline law's twin has hertz contacts, from 19-particle disks; the
# fit first recovers the stiffnesses of columns made of hertz contacts
mkdir -p "$work/hertz" && cd "$work/hertz"
/usr/bin/python3 - <<'EOF'
import numpy as np
# disks of another radius than the package's, named on the first line as in.calibrate does
radius, kn_wall, kn_disk = 5e-3, 2.0e12, 1.0e12
force = np.linspace(0.0, 5e4, 200)
one = 2 * (force / (kn_wall * np.sqrt(radius))) ** (2 / 3)
two = one + (force / (kn_disk * np.sqrt(radius / 2))) ** (2 / 3)
for disks, approach in ((1, one), (2, two)):
    np.savetxt(f"synthetic.{disks}.dat", np.c_[np.arange(len(force)), approach, force],
               header=f"disk radius R {radius} m")
EOF
/usr/bin/python3 "$top/tools/calibrate_dem.py" synthetic.1.dat synthetic.2.dat synthetic.include --model hertz > /dev/null
awk '$2 == "kn_disk" { d = $4 } $2 == "kn_wall" { w = $4 }
     END { exit !(d > 0.999999e12 && d < 1.000001e12 && w > 1.999999e12 && w < 2.000001e12) }' synthetic.include ||
  { echo "smoke_jamming: the hertz fit does not recover its columns' stiffnesses" >&2; cat synthetic.include >&2; exit 1; }
stage_decks jamming-dem in.calibrate in.restitution in.jamming-dem
calibrate_twin "$lmp" 19 5 outline 0 corrected bspline > calibration.txt
grep -q "^variable *dem_model index hertz" dem-stiffness.19.include ||
  { echo "smoke_jamming: the outline law's twin is not hertz" >&2; exit 1; }
"$lmp" -in in.jamming-dem -var N 100 -var P 19 -var cycles 1 -var speed 20 -var hold_transits 1 -log log.lammps -screen none
grep -q "^pair_coeff *\* \* hertz " log.lammps ||
  { echo "smoke_jamming: in.jamming-dem did not run hertz contacts" >&2; exit 1; }
[ "$(grep -cv '^#' jamming-dem.dat)" -gt 10 ] || { echo "smoke_jamming: the hertz twin wrote too few rows" >&2; exit 1; }

cd "$work"
/usr/bin/python3 "$top/tools/plot_jamming.py" jamming figures --dem jamming-dem > summary.txt
grep -q "^SPH / DEM: wall pressure over phi " summary.txt ||
  { echo "smoke_jamming: plot_jamming.py printed no small-deformation comparison" >&2; exit 1; }
for f in force_chains coordination pressure force_pdf; do test -s "figures/$f.png"; done
/usr/bin/python3 "$top/tools/animate_cycle.py" jamming figures/cycle.gif
test -s figures/cycle.gif
/usr/bin/python3 "$top/tools/contact_misalignment.py" jamming --bins 3 > misalignment.txt
grep -q "^  RMS sine = " misalignment.txt ||
  { echo "smoke_jamming: contact_misalignment.py printed no fit" >&2; exit 1; }
# the quasi-static check's bin means are averages over phi: a quadratic
# P(phi) sampled at rows of any phase gives each bin's exact average to the
# interpolation's error (h^2 P'' / 12 over a row spacing h), where the mean
# of the rows would be off by up to half a row's slope
/usr/bin/python3 - "$top/tools" <<'PY'
import sys
import numpy as np
sys.path.insert(0, sys.argv[1])
from plot_jamming import bin_means
edges = np.array([0.84, 0.85, 0.86])
exact = [((b - 0.8) ** 3 - (a - 0.8) ** 3) / (3 * (b - a)) for a, b in zip(edges[:-1], edges[1:])]
for phase in (0.0, 0.3, 0.7):
    phi = 0.83 + 0.0006 * (np.arange(60) + phase)
    means = bin_means(phi, (phi - 0.8) ** 2, edges)
    error = np.max(np.abs(means / exact - 1))
    assert error < 0.0006 ** 2 / 12 / 0.04 ** 2 * 2, (phase, error)
print("smoke_jamming: quasi-static bin means exact for a smooth P(phi)")
PY
/usr/bin/python3 "$top/tools/quasistatic_check.py" jamming/jamming.dat jamming/jamming.dat --from 0.82 > quasistatic.txt
grep -q "largest change 0.0%, tolerance 5%: passed" quasistatic.txt ||
  { echo "smoke_jamming: quasistatic_check.py of a run against itself did not pass" >&2; exit 1; }
# an ensemble of pairs (here the run twice against itself) is compared by its means
/usr/bin/python3 "$top/tools/quasistatic_check.py" jamming/jamming.dat jamming/jamming.dat jamming/jamming.dat \
  jamming/jamming.dat --from 0.82 > quasistatic-ensemble.txt
grep -q "(means over 2 packings): largest change 0.0%, tolerance 5%: passed" quasistatic-ensemble.txt ||
  { echo "smoke_jamming: quasistatic_check.py of an ensemble of pairs did not pass" >&2; exit 1; }
if /usr/bin/python3 "$top/tools/quasistatic_check.py" jamming/jamming.dat jamming/jamming.dat jamming/jamming.dat \
  > /dev/null 2>&1; then
  echo "smoke_jamming: quasistatic_check.py took an odd number of series" >&2
  exit 1
fi
# the deck's material_options reach the pair style: a material with 9 times
# lead's sound speed puts the scene's step above the stable limit
mkdir -p "$work/stiff" && cd "$work/stiff"
stage_decks jamming in.jamming scene.include protocol.include
cp "$work/jamming/disks.100.mono.include" .
if "$lmp" -in in.jamming "${fast[@]}" -var material_options "c 11000" -log log.lammps -screen none; then
  echo "smoke_jamming: a stiffer material ran at lead's time step" >&2
  exit 1
fi
grep -q "^ERROR: Fix sphgran/integrate: time step .* is above the stable limit" log.lammps ||
  { echo "smoke_jamming: no stable-limit ERROR for a stiffer material" >&2; exit 1; }

# the deck's default contact (the outline law, B-spline curve; 19 particles
# per disk or more), the first 3000 steps of a cycle at 5 m/s
mkdir -p "$work/default" && cd "$work/default"
stage_decks jamming in.jamming scene.include protocol.include
cp "$work/jamming/disks.100.mono.include" .
"$lmp" -in in.jamming -var N 100 -var P 19 -var cycles 1 -var speed 5 -var hold_transits 1 -var until 3000 \
  -log log.lammps -screen none
grep -q "^fix  *contact all sphgran/contact normal outline rim_points 0 curve bspline *$" log.lammps ||
  { echo "smoke_jamming: the deck's default is not the outline law with the B-spline curve" >&2; exit 1; }
default_rows=$(grep -cv '^#' jamming.dat)
[ "$default_rows" -gt 10 ] || { echo "smoke_jamming: only $default_rows rows with the default law" >&2; exit 1; }
# the contact torques of three laws at the state the run stopped in (the
# nodes' own forces: the default, resultant centres, exerts none)
stage_decks jamming in.torque
state=$(ls restart.*.jamming)
for law in "both:normal outline curve bspline resultant nodes" \
  "one:normal outline curve bspline sides one resultant nodes" \
  "circles:normal outline curve circles resultant nodes"; do
  "$lmp" -in in.torque -var P 19 -var state "$state" -var law "${law#*:}" -var out "torque.${law%%:*}.dat" \
    -log none -screen none
done
/usr/bin/python3 "$top/tools/contact_torques.py" both=torque.both.dat one=torque.one.dat circles=torque.circles.dat \
  > torques.txt
grep -q "^one: 100 disks, RMS torque .*, correlation with both +0\.[0-9]*" torques.txt &&
  grep -q "^both: own error .* of its RMS torque, shared part" torques.txt ||
  { echo "smoke_jamming: contact_torques.py printed no comparison" >&2; cat torques.txt >&2; exit 1; }

echo "smoke_jamming: $rows rows of SPH observables, $dem_rows of DEM, 4 figures, an animation of $frames frames, a stiffer material refused, $default_rows rows with the default law, its contact torques under three laws"
