#!/usr/bin/env python3
"""Writes the seed corpus of FuzzRender (Testing/Fuzz/corpus): small hand-made scenes in the
fuzzer's byte layout (see Decode in FuzzRender.cxx). Rerun after changing the layout."""
import os
import struct

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")


def num(v):
    """A moderate number: kind 0 (int16 / 64), or kind 176 (int16 / 1024 * 10^e) when large."""
    if abs(v) * 64 <= 32767:
        return bytes([0]) + struct.pack("<h", int(round(v * 64)))
    import math
    e = int(math.floor(math.log10(abs(v))))
    return bytes([176]) + struct.pack("<h", int(round(v / 10 ** e * 1024))) + bytes([e + 30])


def special(index):
    return bytes([230, index])


def raw(v):
    return bytes([250]) + struct.pack("<d", v)


def vec(x, y, z):
    return num(x) + num(y) + num(z)


def scene(flags, w, h, eye, target, fovy, near, far, scale, material, lights, points,
          triangles, normals=None, options=0, feature=30):
    b = bytes([flags, w - 1, h - 1]) + num(0.0)
    b += vec(*eye) + vec(*target) + num(fovy) + num(near) + num(far) + num(scale)
    b += b"".join(num(v) for v in material)
    b += bytes([len(lights)])
    for positional, pos, direction, intensity, att, cone in lights:
        b += bytes([(1 if positional else 0) | (2 if cone < 180 else 0)])
        b += vec(*pos) + vec(*direction) + num(intensity) + b"".join(num(a) for a in att)
        if cone < 180:
            b += num(cone)
        b += num(1.0)
    b += bytes([len(points)]) + b"".join(p if isinstance(p, bytes) else vec(*p) for p in points)
    if normals:
        b += b"".join(vec(*n) for n in normals)
    b += bytes([len(triangles)]) + b"".join(bytes(t) for t in triangles)
    b += bytes([options]) + num(feature)
    return b


cube_points = [(x, y, z) for z in (-1, 1) for y in (-1, 1) for x in (-1, 1)]
cube_triangles = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
                  (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]
light = (True, (2, 3, 4), (0, 0, -1), 1.0, (1, 1, 0), 180)
sun = (False, (0, 0, 0), (-1, -1, -2), 0.8, (1, 0, 0), 180)
material = (0.1, 0.7, 0.3, 30)
seeds = {
    "cube-phong": scene(2, 32, 24, (3, 2, 5), (0, 0, 0), 30, 1, 20, 1, material, [light],
                        cube_points, cube_triangles),
    "cube-gouraud-parallel": scene(1 | 64, 24, 24, (3, 2, 5), (0, 0, 0), 30, 1, 20, 2, material,
                                   [light, sun], cube_points, cube_triangles),
    "cube-flat-culling": scene(0 | 32, 16, 16, (3, 2, 5), (0, 0, 0), 30, 1, 20, 1, material, [sun],
                               cube_points, cube_triangles, options=1 | 32),
    "camera-inside-cube": scene(2, 20, 20, (0.2, 0.1, 0.3), (1, 0, 0), 90, 0.05, 10, 1, material,
                                [light], cube_points, cube_triangles, options=2 | 8),
    "near-plane-crossing": scene(2, 32, 16, (0, 0, 1), (0, 10, 0), 100, 0.1, 50, 1, material,
                                 [light], [(-50, -50, 0), (50, -50, 0), (50, 50, 0), (-50, 50, 0)],
                                 [(0, 1, 2), (0, 2, 3)],
                                 normals=[(0, 0, 1)] * 4),
    "degenerate-and-slivers": scene(1, 32, 32, (0, 0, 5), (0, 0, 0), 40, 1, 10, 1, material,
                                    [light], [(0, 0, 0), (1, 0, 0), (2, 0, 0), (0.5, 0.0002, 0),
                                              (0, 1, 0)],
                                    [(0, 1, 2), (0, 0, 1), (0, 1, 3), (0, 3, 4), (4, 4, 4)]),
    "opposing-normals": scene(2 | 128, 16, 16, (0, 0, 5), (0, 0, 0), 40, 1, 10, 1, material,
                              [light], [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)],
                              [(0, 1, 2), (0, 2, 3), (0, 2, 1)],
                              normals=[(0, 0, 1), (0, 0, -1), (0, 0, 1), (0, 0, -1)]),
    "light-on-surface": scene(1 | 8, 17, 17, (0, 0, 3), (0, 0, 0), 40, 0.5, 10, 1, material,
                              [(True, (0, 0, 0), (0, 0, -1), 1.0, (0, 0, 1), 180)],
                              [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0), (0, 0, 0)],
                              [(0, 1, 4), (1, 2, 4), (2, 3, 4), (3, 0, 4)]),
    "spot-light": scene(2, 24, 24, (0, 0, 4), (0, 0, 0), 40, 0.5, 10, 1, (0, 1, 0.5, 1000),
                        [(True, (0, 0, 2), (0, 0, -1), 2.0, (1, 0, 0), 20)],
                        [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)], [(0, 1, 2), (0, 2, 3)]),
    "far-from-origin": scene(2, 16, 16, (0, 0, 0), (0, 0, -1), 40, 0.5, 10, 1, material, [sun],
                             [special(10) + special(10) + num(-3),
                              special(10) + num(1) + num(-3), num(1) + special(10) + num(-3)],
                             [(0, 1, 2)]),
    "nan-point": scene(2, 8, 8, (0, 0, 4), (0, 0, 0), 40, 0.5, 10, 1, material, [light],
                       [raw(float("nan")) + num(0) + num(0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2)]),
    "empty": b"",
}
os.makedirs(HERE, exist_ok=True)
for name, data in seeds.items():
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)
print(f"wrote {len(seeds)} seeds to {HERE}")
