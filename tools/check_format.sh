#!/usr/bin/env bash
# The package's C++ against LAMMPS' own .clang-format files: src/USER-SPHGRAN
# with LAMMPS' src/.clang-format, unittest/ with its unittest/.clang-format.
# Exits 77 (the ctest skips) where clang-format is not installed.
#   tools/check_format.sh LAMMPS_SOURCE
#   tools/check_format.sh LAMMPS_SOURCE --fix     (reformat in place)
set -euo pipefail
lammps=$1
mode=${2:-}
top=$(cd "$(dirname "$0")/.." && pwd)
if ! command -v clang-format > /dev/null; then
  echo "check_format: SKIPPED: clang-format is not installed (tools/setup.sh installs it)"
  exit 77
fi
status=0
check() {    # check STYLE_DIR FILES...
  local style=$1/.clang-format
  shift
  if [ "$mode" = --fix ]; then
    clang-format --style="file:$style" -i "$@"
  elif ! clang-format --style="file:$style" --dry-run -Werror "$@" 2> "$tmp"; then
    # one line per file: its name and how many places differ
    grep -E "^[^ ].*: error:" "$tmp" | cut -d: -f1 | sort | uniq -c | awk '{print $2 ": " $1 " places"}'
    status=1
  fi
}
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
check "$lammps/src" "$top"/src/USER-SPHGRAN/*.cpp "$top"/src/USER-SPHGRAN/*.h
check "$lammps/unittest" "$top"/unittest/*.cpp "$top"/unittest/*.h
if [ "$status" -ne 0 ]; then
  echo "check_format: the places above differ from LAMMPS' style; tools/check_format.sh $lammps --fix reformats them"
  exit 1
fi
echo "check_format: $(clang-format --version | head -1): src/USER-SPHGRAN and unittest follow LAMMPS' style"
