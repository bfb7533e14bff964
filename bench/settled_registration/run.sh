#!/bin/bash
# The settled registration torque of in.registration over one rim spacing
# (turns 0, 1/8, ..., 4/8 of it; the torque is odd about 0 and half a
# spacing), for the disk sizes and contact laws given.
#   bash bench/settled_registration/run.sh build/lmp [P ...]
set -euo pipefail
lmp=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
shift
cd "$(dirname "$0")"
sizes=${*:-37 61 127}
for contact in "normal outline curve circles resultant nodes" "normal outline curve bspline resultant nodes" "normal colour rim_points 2"; do
  for p in $sizes; do
    k=$(awk -v p="$p" 'BEGIN { printf "%d", (sqrt(9 + 12 * (p - 1)) - 3) / 6 + 0.5 }')
    for eighth in 0 1 2 3 4; do
      turn=$(awk -v k="$k" -v e="$eighth" 'BEGIN { printf "%.6g", 60.0 / k * e / 8 }')
      "$lmp" -in in.registration -var P "$p" -var turn "$turn" -var contact "$contact" \
        -log none -var squeeze 0.2 | grep "^registration:" | sed "s/^/$contact: /"
    done
  done
done
