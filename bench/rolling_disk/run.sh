#!/bin/bash
# The spin a squeezed disk keeps over a quarter turn (in.rolling), for the
# disk sizes given, both loads and both Lagrangian forms of the pair style:
# the least and largest R omega over R omega0 (a round continuum disk: 1
# and 1) and the change of the internal energy over that turn, in % of it;
# then the same disks squeezed smoothly and left at rest for 10 ms: the
# largest R omega they reach and the change of their internal energy.
#   bash bench/rolling_disk/run.sh build/lmp [P ...]
set -euo pipefail
lmp=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
shift
cd "$(dirname "$0")"
sizes=${*:-37 61 127}
printf "| particles | load | pair options | least R omega / R omega0 | largest | internal energy change |\n"
printf "| --- | --- | --- | --- | --- | --- |\n"
for p in $sizes; do
  for load in body walls; do
    for options in "" "lagrangian total"; do
      "$lmp" -in in.rolling -log none -var P "$p" -var load "$load" \
        -var pair_options "$options" > /dev/null
      awk -v p="$p" -v load="$load" -v options="${options:-default}" '
        !/^#/ { if (n == 0) { least = largest = $2; e0 = $3; omega0 = $2 }
                if ($2 < least) least = $2; if ($2 > largest) largest = $2; e = $3; n++ }
        END { printf "| %s | %s | %s | %.3f | %.3f | %+.3f%% |\n", p, load, options,
                     least / omega0, largest / omega0, 100 * (e - e0) / e0 }' rolling.dat
    done
  done
done
echo
printf "| particles | strain | pair options | largest R omega at rest (m/s) | internal energy change |\n"
printf "| --- | --- | --- | --- | --- |\n"
for p in $sizes; do
  for strain in 0.005 0.01 0.02; do
    for options in "" "lagrangian total"; do
      "$lmp" -in in.rolling -log none -var P "$p" -var load body -var strain "$strain" \
        -var Romega 0 -var duration 0.01 -var pair_options "$options" > /dev/null
      awk -v p="$p" -v strain="$strain" -v options="${options:-default}" '
        !/^#/ { if (n == 0) e0 = $3; if ($2 * $2 > largest) largest = $2 * $2; e = $3; n++ }
        END { printf "| %s | %s | %s | %.4f | %+.3f%% |\n", p, strain, options, sqrt(largest),
                     100 * (e - e0) / e0 }' rolling.dat
    done
  done
done
rm -f rolling.dat
