#!/usr/bin/env bash
# The paper's scene (IMECE2016-67553: 2400 disks x 61 particles, ten cycles;
# here at 0.5 m/s with rim points, -var N 2400 -var P 61 -var cycles 10
# -var speed 0.5 -var normal colour -var rim_points 2): the packing's generation time, and the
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
paper=(-var N 2400 -var P 61 -var cycles 10 -var speed 0.5 -var normal colour -var rim_points 2 -var until 2000)
small=(-var N 200 -var P 37 -var normal colour -var rim_points 2 -var until 2000)
for r in $(seq "$repeats"); do
  for ranks in 1 2; do
    for scene in paper small; do
      if [ $scene = paper ]; then args=("${paper[@]}"); else args=("${small[@]}"); fi
      log=log.$scene.$ranks.$r
      /usr/bin/time -f "%M" -o "$log.rss" mpirun -np "$ranks" --oversubscribe "$lmp" -in in.jamming "${args[@]}" \
        -log "$log" -screen none
      rm -f restart.*.jamming contacts.*.dump
    done
  done
done
/usr/bin/python3 - "$work/jamming" "$repeats" "$top/bench/paper_scene.md" "$top/tools" <<'PY'
import os, re, statistics, sys
work, repeats, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
sys.path.insert(0, sys.argv[4])
from lammps_log import loops, memory_per_rank
lines = ["# The paper's scene: cost measured", "",
         f"`bash bench/paper_scene.sh {repeats}`: medians of {repeats} interleaved repeats; loop time of the first "
         "piece (`-var until 2000`), from phi 0.80, where few disks touch yet.", "",
         "| scene | ranks | atoms | steps | loop time (s, median) | steps/s | M atom-steps/s | max RSS per rank (MB) | LAMMPS memory per rank (MB, max) |",
         "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
rates = {}
for scene in ("paper", "small"):
    for ranks in (1, 2):
        logs = [open(os.path.join(work, f"log.{scene}.{ranks}.{r}")).read() for r in range(1, repeats + 1)]
        timing = [loops(text)[-1] for text in logs]
        seconds = statistics.median(t.seconds for t in timing)
        steps, atoms = timing[0].steps, timing[0].atoms
        rss = max(float(open(os.path.join(work, f"log.{scene}.{ranks}.{r}.rss")).read().split()[-1])
                  for r in range(1, repeats + 1)) / 1024
        rates[scene, ranks] = steps / seconds
        lines.append(f"| {scene} | {ranks} | {atoms} | {steps} | {seconds:.1f} | {steps / seconds:.2f} | "
                     f"{steps * atoms / seconds / 1e6:.3f} | {rss:.0f} | {memory_per_rank(logs[0])[2]:.1f} |")
total = int(re.search(r"^jamming: .* (\d+) steps$", open(os.path.join(work, "log.paper.1.1")).read(), re.M).group(1))
lines += ["", f"Ten cycles of the paper's scene at 0.5 m/s: {total} steps."]
for ranks in (1, 2):
    hours = total / rates["paper", ranks] / 3600
    lines.append(f"- at the first piece's rate on {ranks} rank(s): {hours:.0f} h, {hours * ranks:.0f} core-hours")
open(out, "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
