#!/usr/bin/env bash
# Build an lmp that also has MACHDYN (build-peers/) and measure the SPH step
# against smd/ulsph and smd/tlsph. Not part of CI. Arguments go to
# run_throughput.py (e.g. --repeats 3 --steps 100).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
SPHGRAN_BUILD=$top/build-peers SPHGRAN_CMAKE_ARGS="-DSPHGRAN_PEERS=ON" bash "$top/tools/setup.sh" lmp
/usr/bin/python3 "$top/bench/run_throughput.py" "$top/build-peers/lmp" "$@"
