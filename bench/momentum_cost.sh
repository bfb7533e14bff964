#!/usr/bin/env bash
# The cost of pair_style sphgran/elastic forms side by side in one
# invocation: the free 40,000-particle lattice of bench/throughput
# (in.sphgran) and the dense packing with contact (in.packing, the colour
# law with rim points 2), interleaved, REPEATS runs of STEPS steps each on
# 1 rank; prints the median loop times and their ratios to the first form.
#   bench/momentum_cost.sh LMP [REPEATS] [STEPS] [LABEL=KEYWORDS ...]
# Without forms: momentum paper (Eq. 16) against momentum corrected (the
# default). The total Lagrangian forms against the default:
#   bench/momentum_cost.sh build/lmp 5 200 "updated=" "total=lagrangian total" \
#       "quadratic=lagrangian total gradient quadratic"
set -euo pipefail
lmp=$(realpath "$1")
repeats=${2:-3}
steps=${3:-200}
shift $(($# < 3 ? $# : 3))
forms=("$@")
[ ${#forms[@]} -eq 0 ] && forms=("paper=momentum paper" "corrected=momentum corrected")
cd "$(dirname "$0")/throughput"
declare -A loops
for ((r = 0; r < repeats; r++)); do
  for form in "${forms[@]}"; do
    for deck in sphgran packing; do
      extra=()
      [ "$deck" = packing ] && extra=(-var rim_points 2)
      out=$("$lmp" -in "in.$deck" -var steps "$steps" -var pair_options "${form#*=}" "${extra[@]}" -log none)
      loops[$deck.${form%%=*}]+="$(awk '/^Loop time/ {print $4}' <<<"$out") "
    done
  done
done
median() { tr ' ' '\n' <<<"$1" | grep . | sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
printf '(medians of %d runs of %d steps, 1 rank; ratio to %s)\n' "$repeats" "$steps" "${forms[0]%%=*}"
printf '%-8s %-10s %12s %8s\n' deck form loop_s ratio
for deck in sphgran packing; do
  first=$(median "${loops[$deck.${forms[0]%%=*}]}")
  for form in "${forms[@]}"; do
    label=${form%%=*}
    loop=$(median "${loops[$deck.$label]}")
    printf '%-8s %-10s %12s %8s\n' "$deck" "$label" "$loop" "$(awk -v a="$loop" -v b="$first" 'BEGIN {printf "%.3f", a / b}')"
  done
done
