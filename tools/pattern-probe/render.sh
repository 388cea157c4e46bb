#!/usr/bin/env bash
# Render one pattern with POV-Ray 3.7 as linear 16-bit values on a plane seen by an
# orthographic camera, one ray per pixel, so that each pixel holds the pattern's value at a
# known point.
#
#   render.sh OUT.ppm WIDTH HEIGHT PLANE X0 X1 Y0 Y1 DEPTH 'PIGMENT BODY' ['GLOBAL SETTINGS']
#
# PLANE is xy (the plane z = DEPTH, x to the right, y up) or xz (the plane y = DEPTH, x to
# the right, z up). Pixel (c, r) samples x = X0 + (c + 0.5) (X1 - X0) / WIDTH and
# y (or z) = Y1 - (r + 0.5) (Y1 - Y0) / HEIGHT.
set -euo pipefail
out=$1 w=$2 h=$3 plane=$4 x0=$5 x1=$6 y0=$7 y1=$8 depth=$9 body=${10} globals=${11:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cx=$(echo "($x0 + $x1) / 2" | bc -l) cy=$(echo "($y0 + $y1) / 2" | bc -l)
sw=$(echo "$x1 - $x0" | bc -l) sh=$(echo "$y1 - $y0" | bc -l)
if [ "$plane" = xy ]; then
  camera="camera { orthographic location <$cx, $cy, $depth - 10> direction z up y*$sh right x*$sw }"
  object="plane { -z, -($depth)"
else
  camera="camera { orthographic location <$cx, $depth + 10, $cy> direction -y up z*$sh right x*$sw }"
  object="plane { y, $depth"
fi
cat > "$tmp/probe.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 $globals }
$camera
$object texture { pigment { $body } finish { ambient 1 diffuse 0 } } }
POV
povray "+I$tmp/probe.pov" "+O$tmp/out.ppm" "+W$w" "+H$h" +FP16 File_Gamma=1.0 -D -A -V +GA0 \
  >"$tmp/log" 2>&1 || { cat "$tmp/log" >&2; exit 1; }
mv "$tmp/out.ppm" "$out"
