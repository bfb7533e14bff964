#!/usr/bin/env bash
# The README's test command: set up, build, and run the whole test suite.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${SPHGRAN_BUILD:-$top/build}
bash "$top/tools/setup.sh"
# Open MPI refuses root without these; the tests run mpirun -np 2
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "$build" && ctest --output-on-failure -j 2 "$@"
