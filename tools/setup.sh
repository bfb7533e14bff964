#!/usr/bin/env bash
# Set-up shared by the README's two commands: install the Debian packages the
# build needs (once), obtain the pinned LAMMPS source (once), configure and
# build the custom lmp and the tests. Safe to run again: each step is skipped
# or incremental when nothing changed.
#   tools/setup.sh [make targets...]     (default: lmp and the unit tests)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${SPHGRAN_BUILD:-$top/build}
# ccache hits across clones in other folders
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$top}

packages=(cmake g++ make libopenmpi-dev openmpi-bin libeigen3-dev libgtest-dev ccache
          python3 python3-numpy python3-matplotlib clang-format)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd=sudo
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}" >/dev/null
fi

bash "$top/cmake/fetch-lammps.sh" >/dev/null

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$top" -B "$build" ${SPHGRAN_CMAKE_ARGS:-} >/dev/null
fi
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(all)
log=$build/build.log
if ! cmake --build "$build" -j "$(nproc)" --target "${targets[@]}" >"$log" 2>&1; then
  grep -E "error|Error" "$log" | head -n 40 >&2
  echo "setup: the build failed; the whole log is $log" >&2
  exit 1
fi
echo "setup: built ${targets[*]} in $build (lmp: $build/lmp)"
