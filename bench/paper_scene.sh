#!/usr/bin/env bash
# The paper's scene (IMECE2016-67553: 2400 disks x 61 particles, ten cycles;
# here at 0.5 m/s with rim points, -var N 2400 -var P 61 -var cycles 10
# -var speed 0.5 -var rim_points 2): the packing's generation time, and the
# throughput and memory of its first piece (-var until 2000: one output
# interval, 2000 steps of 1e-7 s) on 1 and 2 ranks, interleaved, REPEATS
# times (medians); the default scene's first piece (200 x 37, its 2000 steps
# rounded up to its output interval) runs beside it for the ratio. Writes
# bench/paper_scene.md. Not part of CI; a quiet machine, about 25 minutes.
#   bash bench/paper_scene.sh [REPEATS]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
repeats=${1:-2}
lmp=${SPHGRAN_BUILD:-$top/build}/lmp
work=${SPHGRAN_BENCH_DIR:-$top/bench/paper_scene.work}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$work/jamming" && cd "$work/jamming"
runs=$work
# shellcheck source=tools/jamming_stage.sh
source "$top/tools/jamming_stage.sh"
stage_decks jamming in.prepare in.jamming scene.include protocol.include
for n in 2400 200; do
  if [ ! -f "disks.$n.mono.include" ]; then
    /usr/bin/time -f "%e s %M kB" -o "prepare.$n.time" "$lmp" -in in.prepare -var N "$n" -log "log.prepare.$n" -screen none
  fi
done
paper=(-var N 2400 -var P 61 -var cycles 10 -var speed 0.5 -var rim_points 2 -var until 2000)
small=(-var N 200 -var P 37 -var rim_points 2 -var until 2000)
rows=()
for r in $(seq "$repeats"); do
  for ranks in 1 2; do
    for scene in paper small; do
      if [ $scene = paper ]; then args=("${paper[@]}"); else args=("${small[@]}"); fi
      log=log.$scene.$ranks.$r
      /usr/bin/time -f "%M" -o "$log.rss" mpirun -np "$ranks" --oversubscribe "$lmp" -in in.jamming "${args[@]}" \
        -log "$log" -screen none
      rows+=("$scene $ranks $r $(grep '^Loop time' "$log" | awk '{print $4, $9, $12}') $(cat "$log.rss") $(grep 'Per MPI rank memory' "$log" | tail -1 | awk '{print $(NF-1)}')")
      rm -f restart.*.jamming contacts.*.dump
    done
  done
done
printf '%s\n' "${rows[@]}" > runs.txt
/usr/bin/python3 - "$work" "$top/bench/paper_scene.md" <<'PY'
import statistics, sys, re, os
work, out = sys.argv[1], sys.argv[2]
rows = [line.split() for line in open(os.path.join(work, "jamming", "runs.txt"))]
def steps_total(scene):
    log = open(os.path.join(work, "jamming", f"log.{scene}.1.1")).read()
    return int(re.search(r"^jamming: .* (\d+) steps$", log, re.M).group(1))
lines = ["# The paper's scene: cost measured", "",
         "`bash bench/paper_scene.sh` (medians of the repeats; loop time of the first piece, "
         "2000 steps from phi 0.80, where few disks touch yet).", "",
         "| scene | ranks | atoms | steps | loop time (s, median) | steps/s | M atom-steps/s | max RSS per rank (MB) | LAMMPS memory per rank (MB) |",
         "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
rates = {}
for scene in ("paper", "small"):
    for ranks in ("1", "2"):
        mine = [r for r in rows if r[0] == scene and r[1] == ranks]
        loop = statistics.median(float(r[3]) for r in mine)
        steps, atoms = int(mine[0][4]), int(mine[0][5])
        rss = max(float(r[6]) for r in mine) / 1024
        mem = float(mine[0][7])
        rates[scene, ranks] = steps / loop
        lines.append(f"| {scene} | {ranks} | {atoms} | {steps} | {loop:.1f} | {steps / loop:.2f} | "
                     f"{steps * atoms / loop / 1e6:.3f} | {rss:.0f} | {mem:.1f} |")
total = steps_total("paper")
lines += ["", f"Ten cycles of the paper's scene at 0.5 m/s: {total} steps."]
for ranks in ("1", "2"):
    hours = total / rates["paper", ranks] / 3600
    lines.append(f"- at the first piece's rate on {ranks} rank(s): {hours:.0f} h, {hours * int(ranks):.0f} core-hours")
open(out, "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
