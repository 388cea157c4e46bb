#!/usr/bin/env bash
# Side-by-side benchmark of rayscene and POV-Ray 3.7 (apt-get install povray).
#
# Renders each bench scene with both renderers alternately, RUNS times each, and
# prints the median wall time and peak resident memory of each (/usr/bin/time -f
# "%e %M"), their ratios, and the PSNR of rayscene's image against POV-Ray's, so that
# speed is never bought with a different picture.
#
# usage (from anywhere):  bench/compare.sh [RUNS]      (default 3)
# The release binary is built first; images go to a temporary folder.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
runs=${1:-3}
command -v povray >/dev/null || { echo "povray is not installed: apt-get install povray"; exit 2; }
[[ -x /usr/bin/time ]] || { echo "/usr/bin/time is missing: apt-get install time"; exit 2; }
(cd "$root" && cargo build --release --quiet)
bin="$root/target/release/rayscene"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
threads=$(nproc)

# name | scene | width | height | rayscene flags | POV-Ray flags
# An animation's time is that of all its frames; its last frames' images are compared.
cases=(
  "whitted|whitted.pov|1920|1080||-A"
  "grid32k|grid32k.pov|800|600||-A"
  "spheres1M|spheres1M.pov|800|600|-D N=100|-A Declare=N=100"
  "whitted-aa|whitted.pov|800|600|--aa-threshold 0.3|+A0.3"
  "csg10k|csg10k.pov|800|600||-A"
  "isosurface|isosurface.pov|640|480||-A"
  "patterns|patterns.pov|1920|1080||-A"
  "lights|lights.pov|1920|1080||-A"
  "loops-anim|../scenes/loops.scn|320|240|--frames 1..100|-A +KFI1 +KFF100"
)

# Runs a command, appending "seconds kilobytes" to the file $1.
measure() {
  local log=$1; shift
  /usr/bin/time -f "%e %M" -o "$out/time" "$@" >/dev/null 2>&1
  cat "$out/time" >>"$log"
}

printf '%-11s %-10s %9s %9s %7s   %9s %9s %7s   %s\n' scene size "pov s" "ours s" speed "pov MB" "ours MB" memory "PSNR"
for case in "${cases[@]}"; do
  IFS='|' read -r name scene w h ours_flags pov_flags <<<"$case"
  : >"$out/$name.pov.log"
  : >"$out/$name.ours.log"
  for ((i = 0; i < runs; i++)); do
    # shellcheck disable=SC2086
    measure "$out/$name.pov.log" povray +I"$here/$scene" +O"$out/$name.pov.ppm" +FP +W"$w" +H"$h" -D +WT"$threads" -GA $pov_flags
    # shellcheck disable=SC2086
    measure "$out/$name.ours.log" "$bin" render "$here/$scene" -o "$out/$name.ours.ppm" -W "$w" -H "$h" --quiet $ours_flags
  done
  last=""
  [[ $ours_flags == *--frames* ]] && last=${ours_flags##*..}
  python3 "$here/summarise.py" "$name" "${w}x$h" "$out/$name.pov.log" "$out/$name.ours.log" \
    "$out/$name.pov$last.ppm" "$out/$name.ours$last.ppm"
done
