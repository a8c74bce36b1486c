#!/usr/bin/env python3
# Copyright (c) 2026 The Foliation_quad_meshing authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Writes the seed corpus of the fuzz harness into corpus/ (committed; rerun only to change it).
# Each file is one selector byte (see fqm_fuzz_input.h: '0' OFF -> Surface_mesh, '1' OBJ ->
# Surface_mesh, '2' OFF -> Polyhedron_3, '4' OFF soup repaired -> Surface_mesh, '8' as '0'
# with concave corners allowed, ...) followed by the text of a mesh file.
import math, os

here = os.path.dirname(os.path.abspath(__file__))
out = os.path.join(here, "corpus")
os.makedirs(out, exist_ok=True)

def off(points, faces, header="OFF"):
    s = "%s\n%d %d 0\n" % (header, len(points), len(faces))
    for p in points:
        s += " ".join(repr(float(c)) if isinstance(c, float) else str(c) for c in p) + "\n"
    for f in faces:
        s += "%d %s\n" % (len(f), " ".join(str(i) for i in f))
    return s

def obj(points, faces):
    s = "# fuzz seed\n"
    for p in points:
        s += "v %s\n" % " ".join(str(c) for c in p)
    for f in faces:
        s += "f %s\n" % " ".join(str(i + 1) for i in f)
    return s

def grid(nx, ny, w=1.0, h=1.0):
    pts = [(w * i / nx, h * j / ny, 0.0) for j in range(ny + 1) for i in range(nx + 1)]
    fs = []
    for j in range(ny):
        for i in range(nx):
            a = j * (nx + 1) + i; b = a + 1; c = a + nx + 2; d = a + nx + 1
            if (i + j) % 2 == 0: fs += [(a, b, c), (a, c, d)]
            else: fs += [(a, b, d), (b, c, d)]
    return pts, fs

def ring(outer, inner):
    # two closed polygons with the same number of vertices, outer counter-clockwise
    n = len(outer)
    pts = outer + inner
    fs = []
    for i in range(n):
        o0, o1, i0, i1 = i, (i + 1) % n, n + i, n + (i + 1) % n
        fs += [(o0, o1, i1), (o0, i1, i0)]
    return pts, fs

def write(name, selector, text):
    with open(os.path.join(out, name), "w") as f:
        f.write(selector + text)

# valid inputs
g = grid(3, 3)
write("grid3x3.off", "0", off(*g))
write("grid3x3_polyhedron.off", "2", off(*g))
write("grid3x3_soup.off", "4", off(*g))
write("grid3x3.obj", "1", obj(*g))
write("grid3x3_polyhedron.obj", "3", obj(*g))
sq = [(1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (-1.0, 1.0), (-1.0, 0.0), (-1.0, -1.0), (0.0, -1.0), (1.0, -1.0)]
octo = [(0.4 * math.cos(k * math.pi / 4), 0.4 * math.sin(k * math.pi / 4)) for k in range(8)]
hole = ring([(x, y, 0.0) for x, y in sq], [(round(x, 6), round(y, 6), 0.0) for x, y in octo])
write("rectangle_with_hole.off", "0", off(*hole))
write("rectangle_with_hole_polyhedron.off", "6", off(*hole))
ann = ring([(round(2 * math.cos(k * math.pi / 6), 6), round(2 * math.sin(k * math.pi / 6), 6), 0.0) for k in range(12)],
           [(round(math.cos(k * math.pi / 6), 6), round(math.sin(k * math.pi / 6), 6), 0.0) for k in range(12)])
write("annulus.off", "0", off(*ann))
# a grid with a square hole: concave hole corners, two cornered loops
g6 = grid(3, 3)
write("square_hole.off", "8", off(g6[0], [f for k, f in enumerate(g6[1]) if k not in (8, 9)]))
# L shape: one concave corner
lp = [(0, 0, 0), (1, 0, 0), (2, 0, 0), (0, 1, 0), (1, 1, 0), (2, 1, 0), (0, 2, 0), (1, 2, 0)]
lf = [(0, 1, 4), (0, 4, 3), (1, 2, 5), (1, 5, 4), (3, 4, 7), (3, 7, 6)]
write("l_shape.off", "0", off(lp, lf))
write("l_shape_concave_allowed.off", "8", off(lp, lf))
# hexagon fan: boundary curvature exactly at the pi/3 threshold
hexa = [(0.0, 0.0, 0.0)] + [(round(math.cos(k * math.pi / 3), 9), round(math.sin(k * math.pi / 3), 9), 0.0) for k in range(6)]
write("hexagon_fan.off", "0", off(hexa, [(0, 1 + k, 1 + (k + 1) % 6) for k in range(6)]))
# a curved grid (saddle)
cg = grid(4, 2, 2.0, 1.0)
write("saddle_grid.off", "0", off([(x, y, round(0.3 * ((x - 1) ** 2 - (y - 0.5) ** 2), 6)) for x, y, _ in cg[0]], cg[1]))

# broken inputs
write("tetrahedron.off", "0", off([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)], [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)]))
write("quad.off", "0", off([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)], [(0, 1, 2, 3)]))
write("quad_soup.off", "4", off([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)], [(0, 1, 2, 3)]))
bow = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (-1, 0, 0), (-1, -1, 0)]
write("bow_tie.off", "0", off(bow, [(0, 1, 2), (0, 3, 4)]))
write("bow_tie_soup.off", "4", off(bow, [(0, 1, 2), (0, 3, 4)]))
# homogeneous coordinates with w = 0: the reader divides by w, giving NaN and infinity
write("nan_coordinate.off", "0", "4OFF\n4 2 0\n0 0 0 1\n1 0 0 1\n1 1 0 0\n0 1 0 1\n3 0 1 2\n3 0 2 3\n")
write("nan_coordinate.obj", "1", "v 0 0 0\nv 1 0 0\nv nan 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n")
write("huge_coordinates.off", "0", off([(0, 0, 0), (1e200, 0, 0), (1e200, 1e200, 0), (0, 1e200, 0)], [(0, 1, 2), (0, 2, 3)]))
write("index_out_of_range.off", "0", off([(0, 0, 0), (1, 0, 0), (1, 1, 0)], [(0, 1, 7)]))
write("index_out_of_range.obj", "1", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 9\nf -1 -2 -7\n")
write("degenerate_triangle.off", "0", off([(0, 0, 0), (1, 0, 0), (2, 0, 0), (1, 1, 0)], [(0, 1, 3), (1, 2, 3), (0, 2, 1)]))
write("two_components.off", "0", off([(0, 0, 0), (1, 0, 0), (0, 1, 0), (5, 0, 0), (6, 0, 0), (5, 1, 0)], [(0, 1, 2), (3, 4, 5)]))
write("isolated_vertex.off", "0", off([(0, 0, 0), (1, 0, 0), (0, 1, 0), (3, 3, 3)], [(0, 1, 2)]))
write("truncated.off", "0", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1")
write("empty.off", "0", "")
write("empty.obj", "1", "")
