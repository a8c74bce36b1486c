// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Python module `fqm` (issue 14): the two entry points on numpy arrays or a meshio Mesh,
// returning numpy arrays and a report dict; refused inputs raise fqm.FoliationError.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/corner_preserving_foliation_quad_mesh.h>

#include <boost/property_map/property_map.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace py = pybind11;
namespace FQM = CGAL::Foliation_quad_meshing;
namespace FQMP = CGAL::Foliation_quad_meshing::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;

PyObject* foliation_error = nullptr;

struct Soup
{
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t> > faces;
};

// numpy.asarray(obj), with a clear TypeError if that fails
py::array as_array(const py::object& obj, const char* name)
{
  py::module_ np = py::module_::import("numpy");
  try {
    return np.attr("asarray")(obj);
  } catch(py::error_already_set&) {
    throw py::type_error(std::string(name) + " must be a numpy array (or convertible to one)");
  }
}

// V and F from numpy arrays (any real dtype for V, any integer dtype for F) or a meshio Mesh
// (its points and "triangle" cells); non-contiguous arrays are copied.
Soup to_soup(const py::object& V_in, const py::object& F_in)
{
  py::object V = V_in, F = F_in;
  if(py::hasattr(V_in, "points") && py::hasattr(V_in, "cells")) {
    if(!F_in.is_none()) throw py::type_error("F must be None when the first argument is a meshio Mesh");
    V = V_in.attr("points");
    // meshio keeps planar meshes as (n, 2) points: they lie in z = 0
    const py::array p = as_array(V, "the meshio Mesh's points");
    if(p.ndim() == 2 && p.shape(1) == 2) {
      py::module_ np = py::module_::import("numpy");
      V = np.attr("hstack")(py::make_tuple(p, np.attr("zeros")(py::make_tuple(p.shape(0), 1))));
    }
    py::list triangles;
    for(py::handle block : V_in.attr("cells"))
      if(py::str(block.attr("type")).cast<std::string>() == "triangle") triangles.append(block.attr("data"));
    if(py::len(triangles) == 0) throw py::value_error("the meshio Mesh has no \"triangle\" cells");
    F = py::module_::import("numpy").attr("concatenate")(triangles);
  } else if(F_in.is_none()) {
    throw py::type_error("F (the triangles) is required unless the first argument is a meshio Mesh");
  }
  const py::array v = as_array(V, "V"), f = as_array(F, "F");
  const char vk = v.dtype().kind(), fk = f.dtype().kind();
  if(vk != 'f' && vk != 'i' && vk != 'u')
    throw py::type_error("V must have a real (float or integer) dtype, not " + py::str(v.dtype()).cast<std::string>());
  if(fk != 'i' && fk != 'u')
    throw py::type_error("F must have an integer dtype, not " + py::str(f.dtype()).cast<std::string>());
  if(v.ndim() != 2 || v.shape(1) != 3)
    throw py::value_error("V must have shape (n, 3), not " + py::str(py::object(v.attr("shape"))).cast<std::string>());
  if(f.ndim() != 2 || f.shape(1) != 3)
    throw py::value_error("F must have shape (m, 3) (triangles), not " + py::str(py::object(f.attr("shape"))).cast<std::string>());
  if(v.shape(0) == 0) throw py::value_error("V is empty");
  if(f.shape(0) == 0) throw py::value_error("F is empty");
  const long long n = static_cast<long long>(v.shape(0));
  // range check on Python integers (no overflow whatever the dtype)
  const py::int_ fmin = f.attr("min")(), fmax = f.attr("max")();
  if(fmin < py::int_(0)) throw py::value_error("F has a negative index (" + py::str(py::object(fmin)).cast<std::string>() + ")");
  if(fmax >= py::int_(n))
    throw py::value_error("F has an index " + py::str(py::object(fmax)).cast<std::string>() + " out of range: V has " + std::to_string(n) + " vertices");

  const auto vd = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v);
  const auto fd = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(f);
  if(!vd || !fd) throw py::type_error("V or F could not be converted to float64 / int64");
  Soup s;
  const auto va = vd.unchecked<2>();
  s.points.reserve(std::size_t(n));
  for(py::ssize_t i = 0; i < va.shape(0); ++i) {
    for(int c = 0; c < 3; ++c)
      if(!std::isfinite(va(i, c)))
        throw py::value_error("V[" + std::to_string(i) + "] has a non-finite coordinate (NaN or inf)");
    s.points.emplace_back(va(i, 0), va(i, 1), va(i, 2));
  }
  const auto fa = fd.unchecked<2>();
  s.faces.reserve(std::size_t(fa.shape(0)));
  for(py::ssize_t i = 0; i < fa.shape(0); ++i) {
    const std::size_t a = std::size_t(fa(i, 0)), b = std::size_t(fa(i, 1)), c = std::size_t(fa(i, 2));
    if(a == b || b == c || a == c) throw py::value_error("F[" + std::to_string(i) + "] repeats a vertex");
    s.faces.push_back({a, b, c});
  }
  if(!PMP::is_polygon_soup_a_polygon_mesh(s.faces))
    throw py::value_error("F is not a manifold, consistently oriented triangle mesh (a non-manifold edge or vertex, "
                          "or neighbouring triangles of opposite orientation)");
  return s;
}

py::dict quality_dict(const FQM::Quad_mesh_quality& q)
{
  py::dict d;
  d["number_of_vertices"] = q.number_of_vertices;
  d["number_of_faces"] = q.number_of_faces;
  d["pure_quads"] = q.pure_quads;
  d["manifold"] = q.manifold;
  d["number_of_components"] = q.number_of_components;
  d["euler_characteristic"] = q.euler_characteristic;
  d["input_euler_characteristic"] = q.input_euler_characteristic;
  d["number_of_boundary_loops"] = q.number_of_boundary_loops;
  d["input_number_of_boundary_loops"] = q.input_number_of_boundary_loops;
  d["interior_valences"] = q.interior_valences;
  d["boundary_quad_counts"] = q.boundary_quad_counts;
  d["odd_interior_vertices"] = q.odd_interior_vertices;
  d["interior_defect"] = q.interior_defect;
  d["boundary_defect"] = q.boundary_defect;
  d["expected_defect"] = q.expected_defect;
  d["number_of_corners"] = q.number_of_corners;
  d["preserved_corners"] = q.preserved_corners;
  d["missing_corners"] = q.missing_corners;
  d["min_scaled_jacobian"] = q.min_scaled_jacobian;
  d["mean_scaled_jacobian"] = q.mean_scaled_jacobian;
  d["inverted_corners"] = q.inverted_corners;
  d["max_aspect_ratio"] = q.max_aspect_ratio;
  d["mean_aspect_ratio"] = q.mean_aspect_ratio;
  d["max_distance_to_surface"] = q.max_distance_to_surface;
  d["max_boundary_distance"] = q.max_boundary_distance;
  d["is_structurally_valid"] = q.is_structurally_valid();
  return d;
}

struct Options
{
  py::object quads, edge_length, tagging;
  bool equal_weights = false;
  py::object weight_search_faces;
};

typedef std::map<Mesh::Face_index, std::size_t> Cylinder_map;
typedef std::map<Mesh::Vertex_index, FQM::Quad_vertex_kind> Kind_map;

// Runs `method` with the size and tagging parameters present or not (their presence, not only
// their value, changes the behaviour: default size refinement, both taggings tried). As in C++,
// a given edge length wins over a given number of quads.
template <typename Run, typename NP>
FQM::Foliation_quad_mesh_result<Mesh> with_tagging(const Run& run, const NP& np, bool has_tagging, int tagging)
{
  if(has_tagging) return run(FQMP::tagging(np, tagging));
  return run(np);
}

// `run(np)` calls an entry point with the input's pack `np`; the output maps are its own business.
template <typename Run>
FQM::Foliation_quad_mesh_result<Mesh> dispatch(const Run& run, double h, double n, bool has_tagging, int tagging,
                                                bool equal_weights, std::size_t weight_search_faces)
{
  const auto weights =
    FQMP::weight_search_face_limit(FQMP::automatic_star_weights(!equal_weights), weight_search_faces);
  if(h > 0) return with_tagging(run, FQMP::target_edge_length(weights, h), has_tagging, tagging);
  if(n > 0) return with_tagging(run, FQMP::number_of_quads(weights, n), has_tagging, tagging);
  return with_tagging(run, weights, has_tagging, tagging);
}

// The keyword arguments, checked (TypeError, ValueError) and converted: `edge_length` -1 and
// `quads` 0 when not given.
struct Checked_options
{
  double edge_length = -1, quads = 0;
  std::size_t weight_search_faces = 20000;
  bool has_tagging = false;
  int tagging = 0;
};

Checked_options check_options(bool corner, const Options& o)
{
  auto number = [](const py::object& x, const char* name) {
    try {
      return x.cast<double>();
    } catch(const py::cast_error&) {
      throw py::type_error(std::string(name) + " must be a number or None");
    }
  };
  Checked_options c;
  if(!o.edge_length.is_none()) {
    c.edge_length = number(o.edge_length, "edge_length");
    if(!(c.edge_length > 0) || !std::isfinite(c.edge_length)) throw py::value_error("edge_length must be a positive finite number");
  }
  if(!o.quads.is_none()) {
    c.quads = number(o.quads, "quads");
    if(!(c.quads >= 1) || !std::isfinite(c.quads)) throw py::value_error("quads must be a finite number >= 1");
  }
  long long k = -1;
  try {
    k = o.weight_search_faces.cast<long long>();
  } catch(const py::cast_error&) {
    throw py::type_error("weight_search_faces must be an int");
  }
  if(k < 0) throw py::value_error("weight_search_faces must be >= 0 (0: the weight search on the surface itself)");
  c.weight_search_faces = std::size_t(k);
  c.has_tagging = !o.tagging.is_none();
  if(c.has_tagging) {
    if(!corner) throw py::value_error("tagging applies to corner_preserving_quad_mesh only");
    try {
      c.tagging = o.tagging.cast<int>();
    } catch(const py::cast_error&) {
      throw py::type_error("tagging must be an int (0 or 1; below 2^k with k cornered loops) or None");
    }
    if(c.tagging < 0) throw py::value_error("tagging must be 0 or 1 (below 2^k with k cornered loops), or None");
  }
  return c;
}

// The result as the report dict, `seconds` the wall clock of the call.
py::dict report_of(const FQM::Foliation_quad_mesh_result<Mesh>& r, double seconds)
{
  py::dict report;
  report["status"] = std::string(FQM::status_name(r.status));
  report["message"] = r.message;
  report["method"] = std::string(r.method == FQM::Method::PLAIN ? "plain" : "corner_preserving");
  report["ran_plain_method_without_corners"] = r.ran_plain_method_without_corners;
  report["Q"] = r.feasibility.Q();
  report["tagging"] = r.tagging;
  report["tagging_reason"] = r.tagging_reason;
  report["quality"] = quality_dict(r.quality);
  report["number_of_quads"] = r.number_of_quads;
  report["number_of_singularities"] = r.number_of_singularities;
  report["all_corners_preserved"] = r.all_corners_preserved;
  report["star_weights"] = r.star_weights;
  report["time"] = seconds;
  py::list corners;
  for(const auto& c : r.corners) {
    py::dict d;
    d["loop"] = c.loop;
    d["position"] = c.position;
    d["vertex_index"] = c.vertex_index;
    d["point"] = c.point;
    d["target"] = c.target;
    d["expected_quads"] = c.expected_quads;
    d["quads"] = c.quads;
    d["preserved"] = c.preserved;
    corners.append(d);
  }
  report["corners"] = corners;
  return report;
}

// The quad mesh as arrays (V, F), and into `report` the cylinder of each quad and the kind of
// each vertex (-1 where the maps have none).
py::tuple quad_arrays(const Mesh& quads, const Kind_map& kind, const Cylinder_map& cyl, py::dict& report)
{
  const std::size_t nv = vertices(quads).size(), nf = faces(quads).size();
  py::array_t<double> QV({py::ssize_t(nv), py::ssize_t(3)});
  py::array_t<long long> QF({py::ssize_t(nf), py::ssize_t(4)});
  py::array_t<long long> cylinders(static_cast<py::ssize_t>(nf));
  py::array_t<int> kinds(static_cast<py::ssize_t>(nv));
  auto qv = QV.mutable_unchecked<2>();
  auto qf = QF.mutable_unchecked<2>();
  auto cy = cylinders.mutable_unchecked<1>();
  auto kd = kinds.mutable_unchecked<1>();
  std::map<Mesh::Vertex_index, py::ssize_t> pos;
  py::ssize_t i = 0;
  for(auto v : vertices(quads)) {
    const Point_3& p = quads.point(v);
    qv(i, 0) = p.x();
    qv(i, 1) = p.y();
    qv(i, 2) = p.z();
    const auto k = kind.find(v);
    kd(i) = k == kind.end() ? -1 : int(k->second);
    pos[v] = i++;
  }
  i = 0;
  for(auto f : faces(quads)) {
    int c = 0;
    for(auto v : vertices_around_face(halfedge(f, quads), quads)) {
      if(c < 4) qf(i, c) = pos.at(v);
      ++c;
    }
    const auto cc = cyl.find(f);
    cy(i) = cc == cyl.end() ? -1 : static_cast<long long>(cc->second);
    ++i;
  }
  report["cylinders"] = cylinders;
  report["vertex_kinds"] = kinds;
  return py::make_tuple(QV, QF);
}

py::tuple quad_mesh_impl(bool corner, const py::object& V, const py::object& F, const Options& o)
{
  const Soup s = to_soup(V, F);
  const Checked_options c = check_options(corner, o);
  Mesh tm, quads;
  PMP::polygon_soup_to_polygon_mesh(s.points, s.faces, tm);
  Cylinder_map cyl;
  Kind_map kind;
  const auto np_out = FQMP::quad_cylinder_map(FQMP::quad_vertex_kind_map(boost::make_assoc_property_map(kind)),
                                              boost::make_assoc_property_map(cyl));
  FQM::Foliation_quad_mesh_result<Mesh> r;
  const auto start = std::chrono::steady_clock::now();
  {
    py::gil_scoped_release release; // the pipeline touches no Python object
    if(corner)
      r = dispatch([&](const auto& np) { return CGAL::corner_preserving_foliation_quad_mesh(tm, quads, np, np_out); },
                   c.edge_length, c.quads, c.has_tagging, c.tagging, o.equal_weights, c.weight_search_faces);
    else
      r = dispatch([&](const auto& np) { return CGAL::foliation_quad_mesh(tm, quads, np, np_out); }, c.edge_length,
                   c.quads, false, 0, o.equal_weights, c.weight_search_faces);
  }
  py::dict report = report_of(r, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  if(!r.ok()) {
    py::object err = py::reinterpret_borrow<py::object>(foliation_error)(std::string(FQM::status_name(r.status)) + ": " + r.message);
    err.attr("status") = report["status"];
    err.attr("message") = r.message;
    err.attr("report") = report;
    PyErr_SetObject(foliation_error, err.ptr());
    throw py::error_already_set();
  }
  const py::tuple mesh = quad_arrays(quads, kind, cyl, report);
  return py::make_tuple(mesh[0], mesh[1], report);
}

const char* doc_corner = R"doc(corner_preserving_quad_mesh(V, F=None, quads=None, edge_length=None, tagging=None, equal_weights=False, weight_search_faces=20000)

Quad-meshes a triangulated genus-0 surface with boundary by the corner-preserving foliation
method (CGAL::corner_preserving_foliation_quad_mesh). Without corners the plain method runs.

V: (n, 3) array of any real dtype, or a meshio Mesh (then F is None and its "triangle" cells
are used); F: (m, 3) array of any integer dtype. Non-contiguous arrays are copied.
quads: target number of quads; edge_length: target edge length (wins over quads); default:
chosen from the input. tagging: force tagging 0 or 1 (default: both tried). equal_weights:
all star weights 1 instead of the automatic choice. weight_search_faces: with three or more
boundary loops, the automatic weights are searched on a simplified copy of about this many
faces when the surface has more (0: on the surface itself; the C++ weight_search_face_limit).

Returns (QV, QF, report): float64 (k, 3) and int64 (q, 4) arrays and a dict (status, message,
Q, tagging, tagging_reason, quality, corners, number_of_quads, cylinders, vertex_kinds, ...).
Raises TypeError / ValueError for malformed input and fqm.FoliationError (attributes status,
message, report) when the method refuses the input.)doc";

const char* doc_plain = R"doc(quad_mesh(V, F=None, quads=None, edge_length=None, equal_weights=False, weight_search_faces=20000)

The plain foliation method (CGAL::foliation_quad_mesh): every boundary loop a leaf, no corners;
needs at least two boundary loops. Arguments, result and exceptions as for
corner_preserving_quad_mesh().)doc";

} // namespace

PYBIND11_MODULE(fqm, m)
{
  m.doc() = "Quad meshing of triangulated genus-0 surfaces with boundary by the surface-foliation method "
            "(Foliation_quad_meshing, GPL-3.0-or-later)";
  foliation_error = PyErr_NewExceptionWithDoc(
    "fqm.FoliationError", "The method refused the input: attributes status (the Status name), message and report.",
    PyExc_RuntimeError, nullptr);
  m.attr("FoliationError") = py::reinterpret_borrow<py::object>(foliation_error);
  m.attr("__version__") = "0.1";
  m.def(
    "corner_preserving_quad_mesh",
    [](const py::object& V, const py::object& F, const py::object& quads, const py::object& edge_length,
       const py::object& tagging, bool equal_weights, const py::object& weight_search_faces) {
      return quad_mesh_impl(true, V, F, Options{quads, edge_length, tagging, equal_weights, weight_search_faces});
    },
    py::arg("V"), py::arg("F") = py::none(), py::arg("quads") = py::none(), py::arg("edge_length") = py::none(),
    py::arg("tagging") = py::none(), py::arg("equal_weights") = false, py::arg("weight_search_faces") = 20000, doc_corner);
  m.def(
    "quad_mesh",
    [](const py::object& V, const py::object& F, const py::object& quads, const py::object& edge_length, bool equal_weights,
       const py::object& weight_search_faces) {
      return quad_mesh_impl(false, V, F, Options{quads, edge_length, py::none(), equal_weights, weight_search_faces});
    },
    py::arg("V"), py::arg("F") = py::none(), py::arg("quads") = py::none(), py::arg("edge_length") = py::none(),
    py::arg("equal_weights") = false, py::arg("weight_search_faces") = 20000, doc_plain);
}
