#!/usr/bin/env bash
# A seconds-long subset of the benchmark suite, so that the test suite
# catches a broken bench script or deck: four cells of the stability map
# (which must classify as the full map does), the accuracy measures at 19
# and 37 particles, the scaling driver on its smallest lattice for the
# decks that need no MACHDYN, and the rolling disk once.
#   tools/smoke_bench.sh LMP WORKDIR
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
lmp=$1
work=$2
rm -rf "$work" && mkdir -p "$work"
/usr/bin/python3 "$top/bench/stability.py" "$lmp" "$work" --quick
grep -q "dt 0.5 | stable | interpenetrated |" "$work/stability.md"
grep -q "dt 1.5 | refused | refused |" "$work/stability.md"
/usr/bin/python3 "$top/bench/accuracy.py" "$lmp" "$work" --sizes 19 37 --packing > /dev/null
test -s "$work/accuracy.png"
/usr/bin/python3 "$top/bench/run_scaling.py" "$lmp" --sizes 32 --repeats 1 --ranks 1 --decks sphgran granular \
  --output "$work/scaling" > /dev/null
test -s "$work/scaling.png"
(cd "$top/bench/rolling_disk" && "$lmp" -in in.rolling -log none -var P 37 -var load walls -var Romega 1 \
  -var output "$work/rolling.dat" > /dev/null)
test "$(grep -vc '^#' "$work/rolling.dat")" -gt 100
echo "smoke_bench: stability, accuracy, scaling and rolling scripts ran"
