#!/usr/bin/env bash
# Build an lmp that also has MACHDYN (build-peers/) and measure how the cost
# grows with particles and ranks (bench/run_scaling.py). Not part of CI.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
SPHGRAN_BUILD=$top/build-peers SPHGRAN_CMAKE_ARGS="-DSPHGRAN_PEERS=ON" bash "$top/tools/setup.sh" lmp
/usr/bin/python3 "$top/bench/run_scaling.py" "$top/build-peers/lmp" "$@"
