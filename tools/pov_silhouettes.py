#!/usr/bin/env python3
"""Renders the silhouette of every case in tests/data/silhouettes/cases.txt with POV-Ray
3.7 and writes it as a text mask next to it ('#' object, '.' background), for
tests/pov_silhouettes.rs to compare with rays cast through our kernels.

Each case gives a shape and the numbers our kernel takes; this script writes the same
shape in POV-Ray's syntax. The camera is orthographic, at the case's location looking
at the origin, `right x*4 up y*3`, 64x48 pixels, no anti-aliasing; the object is white
with ambient 1 and diffuse 0 over black, so a pixel is white exactly when the ray
through its centre hits the object. Tori and polynomials use `sturm` unless the shape
name ends in `-nosturm`. An optional clip box becomes `clipped_by { box {...} }`.

    python3 tools/pov_silhouettes.py [NAME...]
"""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "tests", "data", "silhouettes")
WIDTH, HEIGHT, RIGHT, UP = 64, 48, 4, 3


def vec(v):
    return "<%s>" % ", ".join(v)


def pov_object(shape, n):
    """POV-Ray syntax for a shape given the numbers our kernel takes."""
    sturm = "" if shape.endswith("-nosturm") else " sturm"
    shape = shape.replace("-nosturm", "")
    if shape == "torus":
        return "torus { %s, %s%s }" % (n[0], n[1], sturm)
    if shape == "disc":
        return "disc { %s, %s, %s, %s }" % (vec(n[0:3]), vec(n[3:6]), n[6], n[7])
    if shape == "triangle":
        return "triangle { %s, %s, %s }" % (vec(n[0:3]), vec(n[3:6]), vec(n[6:9]))
    if shape == "smooth_triangle":
        return "smooth_triangle { %s }" % ", ".join(vec(n[i:i + 3]) for i in range(0, 18, 3))
    if shape == "polygon":
        points = [vec(n[i:i + 3]) for i in range(0, len(n), 3)]
        return "polygon { %d, %s }" % (len(points), ", ".join(points))
    if shape == "quadric":
        return "quadric { %s, %s, %s, %s }" % (vec(n[0:3]), vec(n[3:6]), vec(n[6:9]), n[9])
    if shape in ("cubic", "quartic"):
        return "%s { %s%s }" % (shape, vec(n), sturm)
    if shape == "poly":
        return "poly { %s, %s%s }" % (n[0], vec(n[1:]), sturm)
    if shape == "superellipsoid":
        return "superellipsoid { <%s, %s> }" % (n[0], n[1])
    if shape == "ovus":
        return "ovus { %s, %s }" % (n[0], n[1])
    raise ValueError("unknown shape " + shape)


def read_ppm(path):
    data = open(path, "rb").read()
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace() or data[pos:pos + 1] == b"#":
            if data[pos:pos + 1] == b"#":
                pos = data.index(b"\n", pos)
            pos += 1
        start = pos
        while not data[pos:pos + 1].isspace():
            pos += 1
        fields.append(data[start:pos])
    return int(fields[1]), int(fields[2]), data[pos + 1:]


def render(obj, camera, directory):
    scene = os.path.join(directory, "s.pov")
    image = os.path.join(directory, "s.ppm")
    with open(scene, "w") as f:
        f.write("#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n")
        f.write("camera { orthographic location <%s> look_at <0, 0, 0> right x*%d up y*%d }\n"
                % (", ".join(camera), RIGHT, UP))
        f.write("background { color rgb 0 }\n")
        f.write("object { %s pigment { color rgb 1 } finish { ambient 1 diffuse 0 } }\n" % obj)
    subprocess.run(["povray", "-i" + scene, "-o" + image, "+W%d" % WIDTH, "+H%d" % HEIGHT,
                    "-D", "-A", "+FP", "-GA"], check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    w, h, pixels = read_ppm(image)
    return ["".join("#" if pixels[3 * (w * y + x)] > 127 else "." for x in range(w)) for y in range(h)]


def main(names):
    with open(os.path.join(DATA, "cases.txt")) as f:
        cases = [line.strip() for line in f if line.strip() and not line.startswith("#")]
    with tempfile.TemporaryDirectory() as directory:
        for line in cases:
            fields = [x.strip() for x in line.split("|")]
            name, shape, numbers, camera = fields[:4]
            if names and name not in names:
                continue
            obj = pov_object(shape, numbers.split())
            if len(fields) > 4:
                c = fields[4].split()
                obj = "object { %s clipped_by { box { %s, %s } } }" % (obj, vec(c[:3]), vec(c[3:]))
            rows = render(obj, camera.split(), directory)
            with open(os.path.join(DATA, name + ".txt"), "w") as out:
                out.write("# %s\n" % obj)
                out.write("\n".join(rows) + "\n")
            print(name, sum(r.count("#") for r in rows), "pixels")


if __name__ == "__main__":
    main(sys.argv[1:])
