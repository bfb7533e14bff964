# Sourced by tools/main.sh, smoke_jamming.sh and reproduce_jamming.sh: copies
# of the jamming decks that run from any folder, and the DEM twin's
# calibration. Needs $top (the repository) and $runs (the folder holding the
# jamming/ and jamming-dem/ run folders).

# stage_decks EXAMPLE FILE...: copy examples/EXAMPLE/FILE here with the
# shared files found from anywhere
stage_decks() {
  local example=$1
  shift
  for f in "$@"; do
    # a new file, not the old one rewritten: a run still reading it goes on
    sed "s|\.\./disks/|$top/examples/disks/|; s|\.\./\.\./potentials/|$top/potentials/|; s|\.\./jamming/|$runs/jamming/|" \
      "$top/examples/$example/$f" > "$f.new"
    mv "$f.new" "$f"
  done
}

# calibrate_twin LMP P SPEED NORMAL RIM_POINTS MOMENTUM CURVE [calibrate_dem.py options]:
# in the jamming-dem run folder, the stiffnesses (columns of one and two SPH
# disks) and the restitution (a bounce at SPEED) of the DEM twin for disks of
# P particles whose contact pair force has fix sphgran/contact normal NORMAL
# rim_points RIM_POINTS (and curve CURVE with the outline law), and
# pair_style sphgran/elastic momentum MOMENTUM; hertz contacts for the
# outline law, hooke for the others
calibrate_twin() {
  local lmp=$1 p=$2 speed=$3 normal=$4 rim_points=$5 momentum=$6 curve=$7
  shift 7
  local contact=(-var normal "$normal" -var rim_points "$rim_points" -var momentum "$momentum" -var curve "$curve")
  for d in 1 2; do
    "$lmp" -in in.calibrate -var P "$p" "${contact[@]}" -var disks $d -log "log.calibrate.$d" -screen none
  done
  # the outline law's columns follow F ~ delta^1.5 (hertz), the other laws'
  # are close to straight lines (hooke); a --model in the options wins
  local model=hooke
  [ "$normal" = outline ] && model=hertz
  /usr/bin/python3 "$top/tools/calibrate_dem.py" "calibrate.$p.1.dat" "calibrate.$p.2.dat" "dem-stiffness.$p.include" --model "$model" "$@"
  "$lmp" -in in.restitution -var P "$p" "${contact[@]}" -var speed "$speed" -log log.restitution -screen none
  grep "^restitution:" log.restitution
}
