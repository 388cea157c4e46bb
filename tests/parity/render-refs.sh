#!/usr/bin/env bash
# Re-renders the POV-Ray reference images for the parity test (tests/parity.rs) with
# POV-Ray 3.7 itself: apt-get install povray. Run from anywhere.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cd "$here"
for scene in *.pov; do
  name=${scene%.pov}
  povray +I"$scene" +O"ref/$name.png" +FN +W160 +H120 -D -A +WT2 -GA +L/usr/share/fonts/truetype/dejavu >/dev/null 2>&1
  echo "rendered ref/$name.png"
done
