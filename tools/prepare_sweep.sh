#!/usr/bin/env bash
# The packing generator (examples/jamming/in.prepare) across sizes, seeds and
# packing fractions: each packing it writes is checked on its own terms by
# tools/check_packing.py (no two disks, no disk and wall overlapping), and a
# packing fraction out of reach (10 equal disks at phi 0.80 in a square with
# the walls a radius away) stops with an ERROR that says how far it got.
#   tools/prepare_sweep.sh LMP WORKDIR
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
lmp=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
cp "$top/examples/jamming/in.prepare" "$top/examples/jamming/scene.include" .

# sizes N seed phi0
cases=("mono 100 1 0.80" "mono 100 2 0.80" "mono 100 3 0.80" "mono 100 5 0.80"
       "mono 40 1 0.75" "bi 20 2 0.75" "bi 80 3 0.80")
for c in "${cases[@]}"; do
  read -r sizes n seed phi0 <<< "$c"
  "$lmp" -in in.prepare -var N "$n" -var seed "$seed" -var sizes "$sizes" -var phi0 "$phi0" \
    -log none -screen none
  echo -n "prepare_sweep: $sizes N $n seed $seed phi0 $phi0: "
  /usr/bin/python3 "$top/tools/check_packing.py" "disks.$n.$sizes.include" --count "$n"
  rm "disks.$n.$sizes.include"
done

if "$lmp" -in in.prepare -var N 10 -var seed 1 -log none > unreachable.out 2>&1; then
  echo "prepare_sweep: 10 disks at phi0 0.80 should be refused"
  exit 1
fi
grep "^ERROR: 10 disks (0 large) do not fit at phi0 0.8 .* reaches phi 0\.[0-9]*" unreachable.out
test ! -e disks.10.mono.include
