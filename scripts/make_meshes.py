#!/usr/bin/env python3
"""Writes the triangle meshes the shipped cases and the validation use (outward normals, closed):

  cases/meshes/breakwater.stl   a trapezoidal breakwater 0.16 m high, crest 0.08 m, faces rising 2 in 1,
                                 0.3 m long across the tank (binary STL, metres)
  validation/meshes/torus.stl   a torus of radii R = 0.1 m and r = 0.04 m, 48 x 24 quads split in
                                 two triangles each (binary STL, millimetres: the case scales it)

Usage: scripts/make_meshes.py  (from the repository root)
"""
import math
import struct


def normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    m = math.sqrt(sum(x * x for x in n)) or 1.0
    return [x / m for x in n]


def write_binary(path, tris, header=b"Seiche scripts/make_meshes.py"):
    with open(path, "wb") as f:
        f.write(header.ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for a, b, c in tris:
            f.write(struct.pack("<3f", *normal(a, b, c)))
            for p in (a, b, c):
                f.write(struct.pack("<3f", *p))
            f.write(b"\0\0")


def prism(section, y0, y1):
    """A prism along y of a convex polygon in the x-z plane (counter-clockwise seen from -y)."""
    tris = []
    n = len(section)
    front = [(x, y0, z) for x, z in section]
    back = [(x, y1, z) for x, z in section]
    for k in range(1, n - 1):  # end caps (fans): the front face looks along -y, the back along +y
        tris.append((front[0], front[k], front[k + 1]))
        tris.append((back[0], back[k + 1], back[k]))
    for k in range(n):  # sides
        a, b = front[k], front[(k + 1) % n]
        c, d = back[(k + 1) % n], back[k]
        tris.append((a, d, c))
        tris.append((a, c, b))
    return tris


def torus(R, r, nu, nv):
    def p(i, j):  # the grid wraps: the same corner, bit for bit, on both sides of the seam
        i, j = i % nu, j % nv
        u = 2 * math.pi * i / nu
        v = 2 * math.pi * j / nv
        return ((R + r * math.cos(v)) * math.cos(u), (R + r * math.cos(v)) * math.sin(u), r * math.sin(v))

    tris = []
    for i in range(nu):
        for j in range(nv):
            a, b, c, d = p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1)
            tris.append((a, b, c))
            tris.append((a, c, d))
    return tris


def main():
    # The breakwater: its toe at x = 1.0 and 1.24 m, crest from 1.08 to 1.16 m at z = 0.16 m.
    section = [(1.0, 0.0), (1.24, 0.0), (1.16, 0.16), (1.08, 0.16)]
    tris = prism(section, 0.2, 0.5)
    # The caps' orientation: make every normal point away from the prism's centre.
    cx, cy, cz = 1.12, 0.35, 0.07
    fixed = []
    for a, b, c in tris:
        n = normal(a, b, c)
        m = [(a[i] + b[i] + c[i]) / 3 for i in range(3)]
        if n[0] * (m[0] - cx) + n[1] * (m[1] - cy) + n[2] * (m[2] - cz) < 0:
            b, c = c, b
        fixed.append((a, b, c))
    write_binary("cases/meshes/breakwater.stl", fixed)
    write_binary("validation/meshes/torus.stl",
                 [tuple(tuple(1000 * x for x in q) for q in t) for t in torus(0.1, 0.04, 48, 24)],
                 b"Seiche scripts/make_meshes.py: torus R = 100 mm, r = 40 mm")


if __name__ == "__main__":
    main()
