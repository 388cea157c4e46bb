#!/usr/bin/env bash
# Side-by-side parse benchmark against POV-Ray 3.7, two cases:
#
#   loops  the million-sphere scene (three nested #while loops, N=100): what a scene
#          writer's loops cost;
#   flat   200,000 spheres written out one per line, as an exporter writes them
#          (21.7 MB, generated here): what raw parsing throughput costs.
#
# rayscene: `rayscene check --stats` (parse, evaluate and flatten; no rendering).
# POV-Ray:  the "Parse Time" it reports for a 1x1 render with no output file.
# Both:     peak RSS of the whole process.
#
# usage:  bench/parse.sh [N] [RUNS]      (defaults 100 and 3)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
n=${1:-100}
runs=${2:-3}
command -v povray >/dev/null || { echo "povray is not installed: apt-get install povray"; exit 2; }
(cd "$root" && cargo build --release --quiet)
bin="$root/target/release/rayscene"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The flat scene: positions and colours from a fixed linear congruential generator.
awk 'BEGIN {
  s = 1; srand(1)
  print "camera { location <0, 0, -10> look_at 0 }"
  print "light_source { <10, 10, -10> color rgb 1 }"
  for (i = 0; i < 200000; i++) {
    for (k = 0; k < 6; k++) { s = (s * 1103515245 + 12345) % 2147483648; r[k] = s / 2147483648 }
    printf "sphere { <%.4f, %.4f, %.4f>, 0.05 pigment { color rgb <%.3f, %.3f, %.3f> } finish { phong 0.5 } }\n",
      10 * r[0] - 5, 10 * r[1] - 5, 10 * r[2] - 5, r[3], r[4], r[5]
  }
}' >"$tmp/flat.pov"

# Appends "pov_parse_s pov_rss_kb ours_parse_eval_s ours_with_flatten_s ours_rss_kb" to $1.
measure() {
  local log=$1 scene=$2; shift 2
  /usr/bin/time -f "%M" -o "$tmp/pov_rss" povray +I"$scene" +W1 +H1 -D -F "${@/#/Declare=}" >"$tmp/pov_out" 2>&1
  local pov
  pov=$(sed -n 's/.*Parse Time:.*(\([0-9.]*\) seconds).*/\1/p' "$tmp/pov_out")
  local defines=()
  for d in "$@"; do defines+=(-D "$d"); done
  /usr/bin/time -f "%M" -o "$tmp/ours_rss" "$bin" check "$scene" "${defines[@]}" --stats 2>"$tmp/stats" >/dev/null
  local ours
  ours=$(awk '/^parse/ {p=$2} /^evaluate/ {e=$2} /^flatten/ {f=$2} END {print p + e, p + e + f}' "$tmp/stats")
  echo "$pov $(cat "$tmp/pov_rss") $ours $(cat "$tmp/ours_rss")" >>"$log"
}

for ((i = 0; i < runs; i++)); do
  measure "$tmp/loops" "$here/spheres1M.pov" "N=$n"
  measure "$tmp/flat" "$tmp/flat.pov"
done
python3 - "$tmp" "$n" "$runs" <<'PY'
import statistics, sys
tmp, n, runs = sys.argv[1], int(sys.argv[2]), sys.argv[3]
for case, title in (("loops", f"loops: {n**3} spheres from #while loops"), ("flat", "flat: 200000 spheres, one per line (21.7 MB)")):
    rows = [[float(v) for v in l.split()] for l in open(f"{tmp}/{case}") if l.strip()]
    pov, pov_rss, pe, pef, rss = (statistics.median(r[i] for r in rows) for i in range(5))
    print(f"{title}, medians of {runs} runs")
    print(f"  POV-Ray parse time            {pov:7.3f} s   peak RSS {pov_rss / 1024:6.0f} MB")
    print(f"  rayscene parse + evaluate     {pe:7.3f} s   {pov / pe:5.2f}x")
    print(f"  rayscene + flatten            {pef:7.3f} s   {pov / pef:5.2f}x   peak RSS {rss / 1024:6.0f} MB")
PY
