#!/usr/bin/env bash
# The benchmark suite in one command (not part of CI; about 15 minutes on
# 2 cores, on a quiet machine): builds build-peers/ (lmp with MACHDYN), then
# writes into bench/ the CSV, PNG and Markdown of
#   throughput   the SPH step against smd/ulsph and smd/tlsph (run_throughput.py)
#   scaling      particles 1k-146k and 1-2 ranks, with memory, and GRANULAR (run_scaling.py)
#   stability    where SPH fails, and where DEM overlaps pass 10% of R (stability.py)
#   accuracy     cost against error on three measures, SPH 7-127 and DEM (accuracy.py)
# The DEM parts read the main job's DEM run (out/jamming-dem; bash tools/main.sh).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
SPHGRAN_BUILD=$top/build-peers SPHGRAN_CMAKE_ARGS="-DSPHGRAN_PEERS=ON" bash "$top/tools/setup.sh" lmp
[ -f "$top/out/jamming-dem/jamming-dem.dat" ] || bash "$top/tools/main.sh"
py=/usr/bin/python3
$py "$top/bench/run_throughput.py" "$top/build-peers/lmp"
$py "$top/bench/run_scaling.py" "$top/build-peers/lmp" --sizes 32 128 382
$py "$top/bench/stability.py" "$top/build-peers/lmp" "$top/bench" --dem "$top/out/jamming-dem"
# the accuracy chart's DEM points use a twin calibrated on 19-particle disks
calibration=$top/build-peers/calibration-19
mkdir -p "$calibration"
(cd "$calibration" && runs=$top/out && source "$top/tools/jamming_stage.sh" &&
  stage_decks jamming-dem in.calibrate in.restitution &&
  calibrate_twin "$top/build-peers/lmp" 19 0.75 outline 0 corrected bspline > /dev/null)
$py "$top/bench/accuracy.py" "$top/build-peers/lmp" "$top/bench" --dem-calibration "$calibration"
echo "bench: results in $top/bench (README.md explains them)"
