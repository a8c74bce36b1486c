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
# an L with an octagonal hole (a corner-free loop next to a reflex corner: Q = -2), triangulated by
# Gmsh at h = 0.45 (the L (0,0) (2,0) (2,1) (1,1) (1,2) (0,2), the octagon of radius 0.25 about (0.5, 0.5))
lh_p = [(0, 0, 0), (2, 0, 0), (2, 1, 0), (1, 1, 0), (1, 2, 0), (0, 2, 0), (0.75, 0.5, 0), (0.676777, 0.676777, 0), (0.5, 0.75, 0), (0.323223, 0.676777, 0), (0.25, 0.5, 0), (0.323223, 0.323223, 0), (0.5, 0.25, 0), (0.676777, 0.323223, 0), (0.4, 0, 0), (0.8, 0, 0), (1.2, 0, 0), (1.6, 0, 0), (2, 0.333333, 0), (2, 0.666667, 0), (1.66667, 1, 0), (1.33333, 1, 0), (1, 1.33333, 0), (1, 1.66667, 0), (0.666667, 2, 0), (0.333333, 2, 0), (0, 1.6, 0), (0, 1.2, 0), (0, 0.8, 0), (0, 0.4, 0), (0.738509, 1.13215, 0), (1.13215, 0.738509, 0), (0.524603, 1.7201, 0), (1.7201, 0.524603, 0), (0.283514, 0.839553, 0), (0.839846, 0.282806, 0), (0.654188, 0.893431, 0), (0.893431, 0.654188, 0), (1.48365, 0.720762, 0), (1.36687, 0.390184, 0), (0.720762, 1.48365, 0), (0.390184, 1.36687, 0), (0.468456, 1.01469, 0), (1.01474, 0.468338, 0), (0.232977, 1.06192, 0), (1.06197, 0.232859, 0), (0.160539, 0.645705, 0), (0.643325, 0.171206, 0), (1.75598, 0.755983, 0), (0.755983, 1.75598, 0), (0.249624, 1.73739, 0), (1.73739, 0.249624, 0), (0.851026, 0.851026, 0), (0.191908, 0.338009, 0), (0.199279, 0.148356, 0), (0.355626, 0.180395, 0)]
lh_f = [(26, 27, 41), (16, 17, 39), (26, 41, 50), (39, 17, 51), (0, 14, 54), (53, 29, 54), (16, 39, 45), (41, 27, 44), (41, 32, 50), (33, 39, 51), (9, 34, 46), (35, 13, 47), (35, 15, 45), (28, 34, 44), (8, 36, 42), (37, 6, 43), (30, 36, 52), (37, 31, 52), (34, 8, 42), (6, 35, 43), (14, 12, 55), (29, 0, 54), (34, 28, 46), (15, 35, 47), (10, 29, 53), (29, 10, 46), (12, 14, 47), (40, 32, 41), (33, 38, 39), (3, 22, 30), (21, 3, 31), (18, 19, 33), (24, 25, 32), (3, 30, 52), (31, 3, 52), (15, 16, 45), (27, 28, 44), (21, 31, 38), (30, 22, 40), (20, 21, 38), (22, 23, 40), (36, 30, 42), (31, 37, 43), (30, 40, 41), (38, 31, 39), (5, 26, 50), (17, 1, 51), (36, 7, 52), (7, 37, 52), (19, 2, 48), (2, 20, 48), (23, 4, 49), (4, 24, 49), (25, 5, 50), (1, 18, 51), (8, 7, 36), (7, 6, 37), (9, 8, 34), (6, 13, 35), (30, 41, 42), (39, 31, 43), (11, 53, 54), (40, 23, 49), (20, 38, 48), (13, 12, 47), (33, 19, 48), (24, 32, 49), (10, 9, 46), (32, 40, 49), (38, 33, 48), (32, 25, 50), (18, 33, 51), (34, 42, 44), (43, 35, 45), (42, 41, 44), (39, 43, 45), (11, 10, 53), (12, 11, 55), (11, 54, 55), (54, 14, 55), (14, 15, 47), (28, 29, 46)]
write("l_with_round_hole.off", "0", off(lh_p, lh_f))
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
