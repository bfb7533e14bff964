#!/usr/bin/env bash
# examples/tutorial/in.tutorial runs as a user would copy it: the two disks
# collide and part (disk a moves back, -x), disk b bounces off the wall and
# comes back (-x), and the dumps are written.
#   tools/tutorial_smoke.sh LMP WORKDIR
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
lmp=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
sed "s|\.\./disks/|$top/examples/disks/|; s|\.\./\.\./potentials/|$top/potentials/|" \
  "$top/examples/tutorial/in.tutorial" > in.tutorial
"$lmp" -in in.tutorial -log log.tutorial -screen none
grep "^tutorial:" log.tutorial
grep -q "^tutorial: disk a leaves at -0\.[0-9]* m/s, disk b comes back from the wall at -0\.[0-9]* m/s" log.tutorial
test -s dump.tutorial && test -s dump.tutorial-contacts
