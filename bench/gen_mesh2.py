#!/usr/bin/env python3
"""Writes a mesh2 of about a million triangles (a rippled grid) and a camera and light
to look at it, for timing how fast a large mesh2 is read and rendered.

    python3 bench/gen_mesh2.py [N] > /tmp/mesh2_1m.pov

N is the number of grid cells along a side (default 708: 2 * 707^2 = 999,698 triangles).
"""
import math
import sys

n = int(sys.argv[1]) if len(sys.argv) > 1 else 708
m = n - 1
w = sys.stdout.write
w("#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n")
w("camera { location <0.5, 1.2, -0.7> look_at <0.5, 0, 0.5> angle 60 right x*image_width/image_height }\n")
w("light_source { <-2, 4, -3> color rgb 1 }\nbackground { color rgb <0.2, 0.25, 0.35> }\n")
w("mesh2 {\n  vertex_vectors { %d,\n" % (n * n))
lines = []
for j in range(n):
    z = j / m
    for i in range(n):
        x = i / m
        y = 0.05 * math.sin(x * 25.0) * math.cos(z * 19.0)
        lines.append("<%.6f,%.6f,%.6f>" % (x, y, z))
w(",\n".join(lines))
w("\n  }\n  face_indices { %d,\n" % (2 * m * m))
lines = []
for j in range(m):
    for i in range(m):
        a = j * n + i
        b, c, d = a + 1, a + n, a + n + 1
        lines.append("<%d,%d,%d>,<%d,%d,%d>" % (a, b, d, a, d, c))
w(",\n".join(lines))
w("\n  }\n  pigment { color rgb <0.8, 0.7, 0.5> }\n}\n")
