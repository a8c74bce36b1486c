#!/usr/bin/env python3
# Copyright (c) 2026 The Foliation_quad_meshing authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""External checks of the files test_io writes (issue 14).

    check_io_files.py gmsh   DIR   -- `gmsh FILE -check` on every .msh: exit code 0, no "Error";
                                      every 4.1 file re-saved by gmsh as 2.2 has the elements per
                                      (type, physical group) of the 2.2 file the writer made
    check_io_files.py meshio DIR   -- meshio reads every .msh and .vtu: counts and data names

DIR holds test_io's output, each FILE with FILE.expected (counts and group names). Exit code 77 (CTest: skipped) if the tool
is missing, with a message saying which Debian package provides it.
"""
import glob
import os
import shutil
import subprocess
import sys

SKIP = 77


def expected(path):
    e = {}
    with open(path + ".expected") as f:
        for line in f:
            key, *values = line.split()
            e[key] = values if key == "groups" else int(values[0])
    return e


def files(directory, ext):
    found = sorted(glob.glob(os.path.join(directory, "*." + ext)))
    if not found:
        sys.exit(f"no .{ext} file in {directory}: run test_io first")
    return found


def msh22_groups(path):
    """{(element type, physical name): count} and the names of a MSH 2.2 file."""
    with open(path) as f:
        lines = f.read().splitlines()
    names = {}
    i = lines.index("$PhysicalNames")
    for line in lines[i + 2:i + 2 + int(lines[i + 1])]:
        dim, tag, name = line.split(maxsplit=2)
        names[(int(dim), int(tag))] = name.strip('"')
    dim_of_type = {1: 1, 3: 2, 15: 0}
    counts = {}
    i = lines.index("$Elements")
    for line in lines[i + 2:i + 2 + int(lines[i + 1])]:
        w = line.split()
        t, phys = int(w[1]), int(w[3])
        key = (t, names[(dim_of_type[t], phys)])
        counts[key] = counts.get(key, 0) + 1
    return counts


def check_gmsh(directory):
    gmsh = shutil.which("gmsh")
    if gmsh is None:
        print("SKIPPED: gmsh not found (Debian package gmsh; scripts/install_dependencies.sh installs it)")
        return SKIP
    env = dict(os.environ)
    env.pop("DISPLAY", None)  # headless
    failures = 0
    for f in files(directory, "msh"):
        e = expected(f)
        p = subprocess.run([gmsh, f, "-check", "-nopopup"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True, timeout=300, env=env, stdin=subprocess.DEVNULL)
        errors = [line for line in p.stdout.splitlines() if "Error" in line]
        warnings = [line for line in p.stdout.splitlines() if line.startswith("Warning")]
        nodes = [line for line in p.stdout.splitlines() if line.strip().endswith(" nodes")]
        ok = p.returncode == 0 and not errors and any(f" {e['nodes']} nodes" in line for line in nodes)
        print(f"{os.path.basename(f)}: gmsh -check exit code {p.returncode}, {len(errors)} error line(s), "
              f"{len(warnings)} warning(s), {nodes[0].split(':', 1)[-1].strip() if nodes else 'no node count'}"
              f" -> {'OK' if ok else 'FAILED'}")
        for line in errors + warnings[:5]:
            print("   ", line)
        failures += 0 if ok else 1
        if f.endswith("_4_1.msh") and os.path.exists(f[:-8] + "_2_2.msh"):
            resaved = os.path.join(directory, "gmsh_resaved_" + os.path.basename(f)[:-8] + ".msh22")
            p = subprocess.run([gmsh, f, "-save", "-format", "msh22", "-o", resaved, "-nopopup"], stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True, timeout=300, env=env, stdin=subprocess.DEVNULL)
            same = p.returncode == 0 and "Error" not in p.stdout and msh22_groups(resaved) == msh22_groups(f[:-8] + "_2_2.msh")
            print(f"{os.path.basename(f)}: re-saved by gmsh as 2.2: {'the same groups and elements' if same else 'DIFFERENT'}"
                  f" as {os.path.basename(f[:-8])}_2_2.msh")
            failures += 0 if same else 1
    return 1 if failures else 0


def check_meshio(directory):
    try:
        import meshio
    except ImportError:
        print("SKIPPED: meshio not importable by " + sys.executable +
              " (Debian package python3-meshio; scripts/install_dependencies.sh installs it)")
        return SKIP
    import numpy as np
    failures = []

    def check(cond, what):
        if not cond:
            failures.append(what)

    reference = None
    for f in files(directory, "msh"):
        e = expected(f)
        m = meshio.read(f)
        name = os.path.basename(f)
        cells = {}
        for block in m.cells:
            cells[block.type] = cells.get(block.type, 0) + len(block.data)
        check(len(m.points) == e["nodes"], f"{name}: {len(m.points)} points")
        check(cells.get("quad") == e["quads"], f"{name}: {cells.get('quad')} quads")
        # 2.2 writes each boundary line once per physical group (loop, segment)
        lines = cells.get("line", 0)
        check(lines in (e["boundary_edges"], 2 * e["boundary_edges"]), f"{name}: {lines} lines")
        check(cells.get("vertex", 0) == e["corners"], f"{name}: {cells.get('vertex', 0)} corner points")
        check(sorted(m.field_data) == sorted(e["groups"]), f"{name}: groups {sorted(m.field_data)}")
        check("gmsh:physical" in m.cell_data, f"{name}: no gmsh:physical cell data")
        # the quads' corner coordinates, quad by quad (meshio may order the 4.1 nodes by entity)
        geometry = np.concatenate([m.points[b.data] for b in m.cells if b.type == "quad"])
        if reference is None:
            reference = geometry
        else:
            check(np.max(np.abs(reference - geometry)) <= 1e-12, f"{name}: coordinates differ")
        print(f"{name}: meshio {meshio.__version__}: {len(m.points)} points, cells {cells}, "
              f"{len(m.field_data)} physical groups")
    for f in files(directory, "vtu"):
        e = expected(f)
        m = meshio.read(f)
        name = os.path.basename(f)
        quads = sum(len(b.data) for b in m.cells if b.type == "quad")
        check(quads == e["quads"] and len(m.cells) == 1, f"{name}: {quads} quads")
        check(len(m.points) == e["nodes"], f"{name}: {len(m.points)} points")
        cell_names = sorted(m.cell_data)
        bare = "bare" in name
        want = ["aspect_ratio", "scaled_jacobian"] if bare else ["aspect_ratio", "cylinder", "scaled_jacobian"]
        check(cell_names == want, f"{name}: cell data {cell_names}")
        check(sorted(m.point_data) == ([] if bare else ["vertex_kind"]), f"{name}: point data {sorted(m.point_data)}")
        geometry = np.concatenate([m.points[b.data] for b in m.cells if b.type == "quad"])
        check(np.max(np.abs(reference - geometry)) <= 1e-12, f"{name}: coordinates differ from the .msh")
        if not bare:
            check(np.count_nonzero(m.point_data["vertex_kind"] == 2) == e["corners"], f"{name}: corner count")
        print(f"{name}: meshio: {len(m.points)} points, {quads} quads, cell data {cell_names}, "
              f"point data {sorted(m.point_data)}")
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] not in ("gmsh", "meshio"):
        sys.exit(__doc__)
    sys.exit(check_gmsh(sys.argv[2]) if sys.argv[1] == "gmsh" else check_meshio(sys.argv[2]))
