#!/usr/bin/env bash
# The contact's share of the step on the dense packing of bench/throughput
# (392 disks x 61 particles, every disk pressing on six others): in.packing
# with each contact law (colour-rim2: the colour law with rim_points 2;
# outline: the outline law, its nodes' own forces (resultant nodes);
# outline-bspline: with curve bspline;
# outline-bspline-one: that with sides one, the overlap integrated along
# one disk of a pair; outline-bspline-centres: with resultant centres, each
# contact's loads along the line of centres, through both centres) and
# in.packing-free (SPH alone), interleaved, REPEATS
# runs of STEPS steps each on 1 rank; prints the median loop and Modify
# times (fix sphgran/integrate, plus fix sphgran/contact where present) and
# the contact's share, (Modify - Modify free) / loop, and the loop time over
# that of SPH alone (the outline law needs no colour sums in the pair style,
# which the share does not see).
#   bench/contact_share.sh LMP [REPEATS] [STEPS]
set -euo pipefail
lmp=$(realpath "$1")
repeats=${2:-3}
steps=${3:-200}
cd "$(dirname "$0")/throughput"
laws=(colour colour-rim2 outline outline-bspline outline-bspline-one outline-bspline-centres central average free)
declare -A loops modifies
for ((r = 0; r < repeats; r++)); do
  for law in "${laws[@]}"; do
    if [ "$law" = free ]; then
      out=$("$lmp" -in in.packing-free -var steps "$steps" -log none)
    elif [ "$law" = colour-rim2 ]; then
      out=$("$lmp" -in in.packing -var steps "$steps" -var normal colour -var rim_points 2 -log none)
    elif [ "$law" = outline-bspline-one ]; then
      out=$("$lmp" -in in.packing -var steps "$steps" -var normal outline -var curve bspline -var contact_options "sides one resultant nodes" -log none)
    elif [ "$law" = outline-bspline-centres ]; then
      out=$("$lmp" -in in.packing -var steps "$steps" -var normal outline -var curve bspline -var contact_options "resultant centres" -log none)
    elif [ "$law" = outline-bspline ]; then
      out=$("$lmp" -in in.packing -var steps "$steps" -var normal outline -var curve bspline -var contact_options "resultant nodes" -log none)
    elif [ "$law" = outline ]; then
      out=$("$lmp" -in in.packing -var steps "$steps" -var normal outline -var contact_options "resultant nodes" -log none)
    else
      out=$("$lmp" -in in.packing -var steps "$steps" -var normal "$law" -log none)
    fi
    loops[$law]+="$(awk '/^Loop time/ {print $4}' <<<"$out") "
    modifies[$law]+="$(awk '/^Modify/ {print $3}' <<<"$out") "
  done
done
median() { tr ' ' '\n' <<<"$1" | grep . | sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
free_modify=$(median "${modifies[free]}")
free_loop=$(median "${loops[free]}")
printf '%-12s %10s %10s %8s %10s   (medians of %d runs of %d steps, 1 rank)\n' law loop_s modify_s share loop/free "$repeats" "$steps"
for law in "${laws[@]}"; do
  loop=$(median "${loops[$law]}")
  modify=$(median "${modifies[$law]}")
  share=$(awk -v m="$modify" -v f="$free_modify" -v l="$loop" 'BEGIN {printf "%.1f%%", 100 * (m - f) / l}')
  ratio=$(awk -v l="$loop" -v f="$free_loop" 'BEGIN {printf "%.3f", l / f}')
  printf '%-12s %10s %10s %8s %10s\n' "$law" "$loop" "$modify" "$share" "$ratio"
done
