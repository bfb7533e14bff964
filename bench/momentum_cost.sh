#!/usr/bin/env bash
# The cost of pair_style sphgran/elastic momentum corrected (the default)
# against momentum paper (Eq. 16), side by side in one invocation: the free
# 40,000-particle lattice of bench/throughput (in.sphgran) and the dense
# packing with contact (in.packing, the colour law with rim points 2),
# interleaved, REPEATS runs of STEPS steps each on 1 rank; prints the median
# loop times and their ratio.
#   bench/momentum_cost.sh LMP [REPEATS] [STEPS]
set -euo pipefail
lmp=$(realpath "$1")
repeats=${2:-3}
steps=${3:-200}
cd "$(dirname "$0")/throughput"
forms=(paper corrected)
declare -A loops
for ((r = 0; r < repeats; r++)); do
  for form in "${forms[@]}"; do
    for deck in sphgran packing; do
      extra=()
      [ "$deck" = packing ] && extra=(-var rim_points 2)
      out=$("$lmp" -in "in.$deck" -var steps "$steps" -var pair_options "momentum $form" "${extra[@]}" -log none)
      loops[$deck.$form]+="$(awk '/^Loop time/ {print $4}' <<<"$out") "
    done
  done
done
median() { tr ' ' '\n' <<<"$1" | grep . | sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
printf '%-8s %12s %12s %8s   (medians of %d runs of %d steps, 1 rank)\n' deck paper_s corrected_s ratio "$repeats" "$steps"
for deck in sphgran packing; do
  paper=$(median "${loops[$deck.paper]}")
  corrected=$(median "${loops[$deck.corrected]}")
  printf '%-8s %12s %12s %8s\n' "$deck" "$paper" "$corrected" "$(awk -v a="$corrected" -v b="$paper" 'BEGIN {printf "%.3f", a / b}')"
done
