#!/usr/bin/env python3
# Copyright (c) 2026 The Foliation_quad_meshing authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Quad-meshes a plate with a hole with the Python module fqm and writes the result.

    PYTHONPATH=<build>/python/module /usr/bin/python3 plate_with_hole.py [in.off|in.msh] [out.vtu]

Without arguments it builds a small plate with a hole itself (a regular grid minus a disk).
With meshio installed (Debian python3-meshio) the input may be any format meshio reads and the
quads are written to out.vtu (default plate_with_hole_quads.vtu) with the cylinder ids and the
vertex kinds.
"""
import sys

import numpy as np

import fqm


def read_off(path):
    with open(path) as f:
        words = f.read().split()
    assert words[0] == "OFF", "not an OFF file"
    nv, nf = int(words[1]), int(words[2])
    values = words[4:]
    V = np.array(values[:3 * nv], dtype=float).reshape(nv, 3)
    rest = np.array(values[3 * nv:], dtype=np.int64).reshape(nf, 4)
    return V, rest[:, 1:]


def small_plate():
    # a 3 x 2 grid of points with the ones inside a disk removed, triangulated by meshio-free
    # means: keep the grid triangles whose three vertices are outside the disk
    nx, ny = 31, 21
    x, y = np.meshgrid(np.linspace(0, 3, nx), np.linspace(0, 2, ny))
    V = np.column_stack([x.ravel(), y.ravel(), np.zeros(nx * ny)])
    F = []
    for j in range(ny - 1):
        for i in range(nx - 1):
            a, b, c, d = j * nx + i, j * nx + i + 1, (j + 1) * nx + i + 1, (j + 1) * nx + i
            F += [(a, b, c), (a, c, d)] if (i + j) % 2 == 0 else [(a, b, d), (b, c, d)]
    F = np.array(F)
    outside = np.hypot(V[:, 0] - 1.5, V[:, 1] - 1.0) > 0.5
    return V, F[outside[F].all(axis=1)]


def main():
    if len(sys.argv) > 1 and sys.argv[1].endswith(".off"):
        V, F = read_off(sys.argv[1])
        source = sys.argv[1]
    elif len(sys.argv) > 1:
        import meshio
        mesh = meshio.read(sys.argv[1])
        V, F, source = mesh, None, sys.argv[1]
    else:
        V, F = small_plate()
        source = "a generated plate with a hole"
    try:
        QV, QF, report = fqm.corner_preserving_quad_mesh(V, F)
    except fqm.FoliationError as e:
        print(f"refused ({e.status}): {e.message}")
        return 1
    q = report["quality"]
    print(f"{source}: {report['status']}, {report['message']}")
    print(f"  {len(QV)} vertices, {len(QF)} quads, Q = {report['Q']}, tagging {report['tagging']}")
    print(f"  min scaled Jacobian {q['min_scaled_jacobian']:.3f}, max aspect ratio {q['max_aspect_ratio']:.2f}, "
          f"structurally valid: {q['is_structurally_valid']}")
    print(f"  {len(report['corners'])} corners, {len(set(report['cylinders'].tolist()))} cylinders")
    try:
        import meshio
    except ImportError:
        return 0
    out = sys.argv[2] if len(sys.argv) > 2 else "plate_with_hole_quads.vtu"
    meshio.write(out, meshio.Mesh(QV, [("quad", QF)], cell_data={"cylinder": [report["cylinders"]]},
                                  point_data={"vertex_kind": report["vertex_kinds"]}))
    print(f"  written to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
