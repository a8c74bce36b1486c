# Copyright (c) 2026 The Foliation_quad_meshing authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""pytest suite of the Python module fqm (issue 14); run by ctest as python_tests, with
PYTHONPATH at the module and FQM_REFERENCE_EXE at the C++ reference program."""
import os
import subprocess
import threading
import time

import numpy as np
import pytest

import fqm

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.environ.get("FQM_SOURCE_DIR", os.path.join(HERE, "..", ".."))
PLATE = os.path.join(SOURCE, "examples", "Foliation_quad_meshing", "data", "plate_with_hole.off")


def read_off(path):
    with open(path) as f:
        words = f.read().split()
    assert words[0] == "OFF"
    nv, nf = int(words[1]), int(words[2])
    values = words[4:]
    V = np.array([float(x) for x in values[:3 * nv]]).reshape(nv, 3)
    faces = np.array(values[3 * nv:], dtype=np.int64).reshape(nf, -1)
    return V, faces[:, 1:]


@pytest.fixture(scope="module")
def plate():
    return read_off(PLATE)


def reference(tmp_path, method, quads=None):
    exe = os.environ.get("FQM_REFERENCE_EXE")
    if not exe or not os.path.exists(exe):
        pytest.skip("FQM_REFERENCE_EXE (the C++ reference fqm_reference) is not set: run through ctest")
    out = tmp_path / f"reference_{method}.off"
    cmd = [exe, PLATE, str(out), method] + ([str(quads)] if quads is not None else [])
    subprocess.run(cmd, check=True, stdout=subprocess.PIPE)
    return read_off(out)


# ---- the same result as the C++ entry points, exactly ----

@pytest.mark.parametrize("method,quads", [("corner", None), ("plain", None), ("corner", 300)])
def test_matches_cpp_exactly(plate, tmp_path, method, quads):
    RV, RF = reference(tmp_path, method, quads)
    V, F = plate
    run = fqm.corner_preserving_quad_mesh if method == "corner" else fqm.quad_mesh
    QV, QF, report = run(V, F, quads=quads)
    assert report["status"] == "OK"
    assert QV.shape == RV.shape and QF.shape == RF.shape
    assert np.array_equal(QV, RV)  # bit for bit: the reference writes 17 significant digits
    assert np.array_equal(QF, RF)


def test_result_types_and_report(plate):
    V, F = plate
    QV, QF, r = fqm.corner_preserving_quad_mesh(V, F)
    assert QV.dtype == np.float64 and QV.ndim == 2 and QV.shape[1] == 3
    assert QF.dtype == np.int64 and QF.ndim == 2 and QF.shape[1] == 4
    assert QF.min() >= 0 and QF.max() < len(QV)
    for key in ("status", "message", "Q", "tagging", "tagging_reason", "quality", "corners", "number_of_quads",
                "cylinders", "vertex_kinds", "method"):
        assert key in r, key
    assert r["status"] == "OK" and r["method"] == "corner_preserving"
    assert r["number_of_quads"] == len(QF)
    assert r["Q"] == -2.0  # a plate with one hole: Q = 2 chi - (sum n)/2 = 0 - 4/2
    assert r["tagging"] in (0, 1) and r["tagging_reason"]
    q = r["quality"]
    assert q["number_of_faces"] == len(QF) and q["is_structurally_valid"]
    assert 0 < q["min_scaled_jacobian"] <= 1 and q["max_aspect_ratio"] >= 1
    assert len(r["corners"]) == 4
    assert all(c["preserved"] and c["target"] == 1 and len(c["point"]) == 3 for c in r["corners"])
    assert r["cylinders"].shape == (len(QF),) and r["cylinders"].min() >= 0
    assert r["vertex_kinds"].shape == (len(QV),)
    assert set(r["vertex_kinds"].tolist()) <= {0, 1, 2, 3}
    assert np.count_nonzero(r["vertex_kinds"] == 2) == 4  # the corners


def test_parameters(plate):
    V, F = plate
    _, QF, r = fqm.corner_preserving_quad_mesh(V, F, quads=150, tagging=1, equal_weights=True)
    assert r["tagging"] == 1 and "forced" in r["tagging_reason"]
    assert all(w == 1 for w in r["star_weights"])
    _, QF2, _ = fqm.corner_preserving_quad_mesh(V, F, edge_length=0.05)
    assert len(QF2) > len(QF)
    _, _, rp = fqm.quad_mesh(V, F)
    assert rp["method"] == "plain" and rp["corners"] == []


def test_weight_search_faces():
    # three boundary loops and 1678 faces: a copy of about 500 faces is searched; 0 searches the
    # surface itself. Both give a mesh that passes the output contract, with automatic weights.
    V, F = read_off(os.path.join(SOURCE, "examples", "Foliation_quad_meshing", "data", "plate_with_two_holes.off"))
    for k in (0, 500):
        _, QF, r = fqm.corner_preserving_quad_mesh(V, F, weight_search_faces=k)
        assert r["status"] == "OK" and len(QF) > 0 and len(r["star_weights"]) > 0
        _, QF, r = fqm.quad_mesh(V, F, weight_search_faces=k)
        assert r["status"] == "OK" and len(QF) > 0
    with pytest.raises(ValueError, match="weight_search_faces must be >= 0"):
        fqm.quad_mesh(V, F, weight_search_faces=-1)
    with pytest.raises(TypeError, match="weight_search_faces must be an int"):
        fqm.quad_mesh(V, F, weight_search_faces="all")


def test_dtypes_and_layouts(plate):
    V, F = plate
    QV, QF, _ = fqm.corner_preserving_quad_mesh(V, F)
    # other integer dtypes, non-contiguous arrays (copied), lists: the same result
    for V2, F2 in [(V, F.astype(np.int32)), (V, F.astype(np.uint32)), (np.asfortranarray(V), np.asfortranarray(F)),
                   (np.hstack([V, V])[:, :3], F), (V.tolist(), F.tolist())]:
        QV2, QF2, _ = fqm.corner_preserving_quad_mesh(V2, F2)
        assert np.array_equal(QV2, QV) and np.array_equal(QF2, QF)
    # float32 coordinates are converted (a slightly different input)
    _, _, r = fqm.corner_preserving_quad_mesh(V.astype(np.float32), F)
    assert r["status"] == "OK"


def test_meshio_input(plate):
    meshio = pytest.importorskip("meshio")
    V, F = plate
    QV, QF, _ = fqm.corner_preserving_quad_mesh(V, F)
    mesh = meshio.Mesh(V, [("line", np.array([[0, 1]])), ("triangle", F)])
    QV2, QF2, _ = fqm.corner_preserving_quad_mesh(mesh)
    assert np.array_equal(QV2, QV) and np.array_equal(QF2, QF)
    with pytest.raises(ValueError, match="no \"triangle\" cells"):
        fqm.corner_preserving_quad_mesh(meshio.Mesh(V, [("line", np.array([[0, 1]]))]))
    with pytest.raises(TypeError, match="F must be None"):
        fqm.corner_preserving_quad_mesh(mesh, F)
    # planar meshio meshes have (n, 2) points
    QV3, QF3, _ = fqm.corner_preserving_quad_mesh(meshio.Mesh(V[:, :2], [("triangle", F)]))
    assert np.array_equal(QV3, QV) and np.array_equal(QF3, QF)
    # a file read by meshio: the triangle mesh written as Gmsh 2.2 ASCII
    path = os.path.join(os.environ.get("TMPDIR", "/tmp"), f"fqm_test_{os.getpid()}.msh")
    try:
        meshio.write(path, meshio.Mesh(V, [("triangle", F)]), file_format="gmsh22", binary=False)
        _, QF4, r4 = fqm.corner_preserving_quad_mesh(meshio.read(path))
    finally:
        if os.path.exists(path):
            os.remove(path)
    assert r4["status"] == "OK" and len(QF4) > 0


def bad(V, F, exc, match, **kw):
    with pytest.raises(exc, match=match):
        fqm.corner_preserving_quad_mesh(V, F, **kw)


def test_bad_inputs(plate):
    V, F = plate
    bad(V, F.astype(float), TypeError, "integer dtype")
    bad(V.astype(str), F, TypeError, "real")
    bad(V.astype(complex), F, TypeError, "real")
    bad(V, None, TypeError, "F .* is required")
    bad(V[:, :2], F, ValueError, r"shape \(n, 3\)")
    bad(V, np.hstack([F, F[:, :1]]), ValueError, r"shape \(m, 3\)")
    bad(V[0], F, ValueError, "shape")
    bad(np.zeros((0, 3)), F, ValueError, "V is empty")
    bad(V, np.zeros((0, 3), dtype=int), ValueError, "F is empty")
    G = F.copy()
    G[5, 1] = -1
    bad(V, G, ValueError, "negative index")
    G[5, 1] = len(V)
    bad(V, G, ValueError, "out of range")
    bad(V, np.array([[0, 1, 2**63 + 5]], dtype=np.uint64), ValueError, "out of range")
    W = V.copy()
    W[3, 2] = np.nan
    bad(W, F, ValueError, "non-finite")
    W[3, 2] = np.inf
    bad(W, F, ValueError, "non-finite")
    G = F.copy()
    G[0] = [G[0, 0], G[0, 0], G[0, 1]]
    bad(V, G, ValueError, "repeats a vertex")
    bad(V, np.vstack([F, F[:1]]), ValueError, "manifold")
    bad(V, F, ValueError, "tagging", tagging=-1)
    with pytest.raises(fqm.FoliationError) as e:  # one cornered loop: taggings 0 and 1 only
        fqm.corner_preserving_quad_mesh(V, F, tagging=2)
    assert e.value.status == "INVALID_PARAMETER" and "tagging must be in [0, 2)" in e.value.message
    bad(V, F, TypeError, "tagging", tagging="one")
    bad(V, F, TypeError, "quads must be a number", quads="many")
    bad(V, F, ValueError, "quads", quads=-3)
    bad(V, F, ValueError, "edge_length", edge_length=float("nan"))
    with pytest.raises(TypeError):
        fqm.quad_mesh(V, F, tagging=0)  # the plain method has no tagging


def test_refused_input_raises_foliation_error(plate):
    # a closed surface (a tetrahedron)
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
    F = np.array([[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]])
    with pytest.raises(fqm.FoliationError) as e:
        fqm.corner_preserving_quad_mesh(V, F)
    assert e.value.status == "CLOSED_SURFACE"
    assert e.value.message and e.value.message in str(e.value)
    assert e.value.report["status"] == "CLOSED_SURFACE"
    assert issubclass(fqm.FoliationError, RuntimeError)
    # the plain method needs two boundary loops: a single triangle has one
    with pytest.raises(fqm.FoliationError) as e:
        fqm.quad_mesh(V[:3], F[:1])
    assert e.value.status == "Q_POSITIVE"


def test_gil_is_released(plate):
    V, F = plate
    stamps = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            stamps.append(time.perf_counter())
            time.sleep(0.002)

    t = threading.Thread(target=ticker)
    t.start()
    try:
        t0 = time.perf_counter()
        fqm.corner_preserving_quad_mesh(V, F, edge_length=0.02)
        t1 = time.perf_counter()
    finally:
        stop.set()
        t.join()
    if t1 - t0 < 0.1:
        pytest.skip(f"the call took only {t1 - t0:.3f} s")
    inside = [s for s in stamps if t0 + 0.03 < s < t1 - 0.03]
    assert len(inside) > 5, f"the other thread did not run during the {t1 - t0:.2f} s call"
