#!/usr/bin/env bash
# A million-triangle mesh2 (bench/gen_mesh2.py), read and rendered at 800x600 by
# rayscene and by POV-Ray 3.7, one run each: parse time, wall time and peak RSS.
#
# usage:  bench/mesh2.sh [CELLS]      (default 708: 999,698 triangles)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
command -v povray >/dev/null || { echo "povray is not installed: apt-get install povray"; exit 2; }
(cd "$root" && cargo build --release --quiet)
bin="$root/target/release/rayscene"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 "$here/gen_mesh2.py" "${1:-708}" > "$tmp/mesh2.pov"
echo "scene: $(du -h "$tmp/mesh2.pov" | cut -f1)"
echo "== rayscene"
/usr/bin/time -v "$bin" render "$tmp/mesh2.pov" -o "$tmp/ours.ppm" -W 800 -H 600 --stats 2>&1 |
  grep -E "^(parse|evaluate|build|render) |Elapsed|Maximum resident"
echo "== POV-Ray"
/usr/bin/time -v povray +I"$tmp/mesh2.pov" +O"$tmp/pov.ppm" +FP +W800 +H600 -D -A +WT2 2>&1 |
  grep -E "Parse Time|Trace Time|Elapsed|Maximum resident"
python3 /work/shared/compat/ppm_compare.py "$tmp/pov.ppm" "$tmp/ours.ppm" 2>/dev/null || true
