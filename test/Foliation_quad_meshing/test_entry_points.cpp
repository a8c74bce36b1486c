// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the entry points CGAL::corner_preserving_foliation_quad_mesh() and
// CGAL::foliation_quad_mesh(): the whole pipeline on generated and real meshes, judged by the
// independent checker evaluate_quad_mesh_quality() and by the Hausdorff distance to the input.
// Each accepted input prints a line "ROW | input | quads | singularities | min SJ | mean SJ |
// max aspect | Hausdorff | seconds" (run with --log_level=message).

#define BOOST_TEST_MODULE test_entry_points
#include <boost/test/unit_test.hpp>

#include <CGAL/corner_preserving_foliation_quad_mesh.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include "fqm_test_compare.h"
#include "fqm_test_meshes.h"

#include <chrono>
#include <cmath>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace FQM = CGAL::Foliation_quad_meshing;
namespace FQMP = CGAL::Foliation_quad_meshing::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;
using FQM::Status;
using fqm_test::Point_3;
using fqm_test::Polyhedron;
using fqm_test::Surface_mesh;

namespace {

template <typename Mesh>
Mesh read_data(const std::string& name)
{
  Mesh m;
  BOOST_REQUIRE_MESSAGE(CGAL::IO::read_polygon_mesh("data/" + name, m), "cannot read data/" << name);
  return m;
}

template <typename Mesh>
double bbox_diagonal(const Mesh& m)
{
  CGAL::Bbox_3 b;
  for(auto v : vertices(m)) b += get(CGAL::vertex_point, m, v).bbox();
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) + CGAL::square(b.zmax() - b.zmin()));
}

// The symmetric Hausdorff distance between the input and a triangulated copy of the quads,
// relative to the input's bounding box diagonal.
template <typename Mesh>
double hausdorff(const Mesh& tm, const Mesh& quads)
{
  Mesh tri;
  CGAL::copy_face_graph(quads, tri);
  PMP::triangulate_faces(tri);
  const double d = PMP::approximate_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(
    tri, tm, PMP::parameters::number_of_points_per_area_unit(4000. / PMP::area(tm)).random_seed(1),
    PMP::parameters::number_of_points_per_area_unit(4000. / PMP::area(tm)).random_seed(2));
  return d / bbox_diagonal(tm);
}

// The acceptance checks of the brief: status OK, structurally valid, max aspect ratio <= 4,
// vertices on the surface; prints the row of the acceptance table.
template <typename Mesh>
void check_accepted(const std::string& name, const Mesh& tm, const Mesh& quads,
                    const FQM::Foliation_quad_mesh_result<Mesh>& r)
{
  BOOST_REQUIRE_MESSAGE(r.ok(), name << ": " << FQM::status_name(r.status) << ": " << r.message);
  const FQM::Quad_mesh_quality& q = r.quality;
  BOOST_CHECK_MESSAGE(q.is_structurally_valid(),
                      name << ": not structurally valid (pure " << q.pure_quads << ", manifold " << q.manifold
                           << ", components " << q.number_of_components << ", chi " << q.euler_characteristic << "/"
                           << q.input_euler_characteristic << ", loops " << q.number_of_boundary_loops << "/"
                           << q.input_number_of_boundary_loops << ", odd " << q.odd_interior_vertices << ", defect "
                           << q.interior_defect << "+" << q.boundary_defect << "/" << q.expected_defect << ", corners "
                           << q.preserved_corners << "/" << q.number_of_corners << ", inverted " << q.inverted_corners
                           << ")");
  BOOST_CHECK_MESSAGE(q.max_aspect_ratio <= 4, name << ": max aspect ratio " << q.max_aspect_ratio);
  BOOST_CHECK_MESSAGE(q.max_distance_to_surface <= 1e-6, name << ": distance to the input " << q.max_distance_to_surface);
  // the smoothing pass keeps every vertex on the input to rounding (issue 16: 1e-9 of the diagonal)
  BOOST_CHECK_MESSAGE(!r.smoothing.ran || q.max_distance_to_surface <= 1e-9,
                      name << ": smoothed, distance to the input " << q.max_distance_to_surface);
  BOOST_CHECK_EQUAL(r.number_of_quads, faces(quads).size());
  BOOST_CHECK(CGAL::is_quad_mesh(quads));
  // the checker's view agrees with the result's own
  const FQM::Quad_mesh_quality again = FQM::evaluate_quad_mesh_quality(quads, tm, r.method);
  BOOST_CHECK_EQUAL(again.number_of_faces, q.number_of_faces);
  const double hd = hausdorff(tm, quads);
  std::ostringstream row;
  row << "ROW | " << name << " | " << (r.method == FQM::Method::PLAIN ? "plain" : "corner t" + std::to_string(r.tagging))
      << " | " << r.number_of_quads << " | " << r.number_of_singularities << " | " << r.quality.min_scaled_jacobian << " | "
      << r.quality.mean_scaled_jacobian << " | " << r.quality.max_aspect_ratio << " | " << hd << " | "
      << r.tagging_reason;
  BOOST_TEST_MESSAGE(row.str());
}

template <typename Mesh, typename NP = FQMP::Default_named_parameters>
FQM::Foliation_quad_mesh_result<Mesh> corner_and_check(const std::string& name, const Mesh& tm, Mesh& quads,
                                                       const NP& np = FQMP::default_values())
{
  const auto r = CGAL::corner_preserving_foliation_quad_mesh(tm, quads, np);
  check_accepted(name, tm, quads, r);
  BOOST_CHECK(r.method == FQM::Method::CORNER_PRESERVING);
  BOOST_CHECK(r.all_corners_preserved);
  return r;
}

template <typename Mesh>
FQM::Foliation_quad_mesh_result<Mesh> plain_and_check(const std::string& name, const Mesh& tm, Mesh& quads)
{
  const auto r = CGAL::foliation_quad_mesh(tm, quads);
  check_accepted(name, tm, quads, r);
  BOOST_CHECK(r.method == FQM::Method::PLAIN);
  return r;
}

fqm_test::Soup one_hole() { return fqm_test::rectangle_with_holes(3, 2, {{1.5, 1.0, 0.45}}, 0.08); }
fqm_test::Soup two_holes() { return fqm_test::rectangle_with_holes(4, 2, {{1.0, 1.0, 0.4}, {3.0, 0.9, 0.3}}, 0.08); }
fqm_test::Soup two_holes_on_saddle()
{
  return fqm_test::mapped(two_holes(), [](const Point_3& p) { return fqm_test::on_saddle(p, 0.15, 2.0, 1.0); });
}

// The output maps of the entry points, checked against the mesh's own combinatorics: a regular
// vertex is interior with 4 edges, a boundary vertex has 2 quads, a corner is at an input corner,
// every other vertex is a zero; each quad's cylinder exists, and for the plain method (both
// sheets kept) every cylinder holds whole rows of quads.
template <typename Mesh>
void check_output_maps(const std::string& name, const Mesh& quads, const FQM::Foliation_quad_mesh_result<Mesh>& r,
                       const std::map<typename boost::graph_traits<Mesh>::vertex_descriptor, FQM::Quad_vertex_kind>& kind,
                       const std::map<typename boost::graph_traits<Mesh>::face_descriptor, std::size_t>& cylinder)
{
  typedef FQM::Quad_vertex_kind K;
  BOOST_REQUIRE_EQUAL(kind.size(), vertices(quads).size());
  BOOST_REQUIRE_EQUAL(cylinder.size(), faces(quads).size());
  const double tol = 1e-9 * bbox_diagonal(quads);
  std::size_t corners = 0, zeros = 0, wrong = 0;
  for(auto v : vertices(quads)) {
    const bool border = bool(CGAL::is_border(v, quads));
    std::size_t edges = 0, nq = 0;
    for(auto h : CGAL::halfedges_around_target(v, quads)) {
      ++edges;
      if(!CGAL::is_border(h, quads)) ++nq;
    }
    const auto p = get(CGAL::vertex_point, quads, v);
    bool at_corner = false;
    for(const auto& c : r.corners)
      at_corner = at_corner || (std::abs(p.x() - c.point[0]) + std::abs(p.y() - c.point[1]) + std::abs(p.z() - c.point[2]) < tol);
    const K k = kind.at(v);
    bool ok = false;
    switch(k) {
    case K::REGULAR: ok = !border && edges == 4; break;
    case K::BOUNDARY: ok = border && nq == 2 && !at_corner; break;
    case K::CORNER: ok = border && at_corner; ++corners; break;
    case K::ZERO: ok = !at_corner && (border ? nq >= 3 : edges >= 6); ++zeros; break;
    }
    // and conversely: a singular vertex is never called regular or boundary
    if(!border && edges != 4) ok = ok && k == K::ZERO;
    if(border && nq == 1) ok = ok && k == K::CORNER;
    if(!ok) ++wrong;
  }
  BOOST_CHECK_MESSAGE(wrong == 0, name << ": " << wrong << " vertices of the wrong kind");
  BOOST_CHECK_EQUAL(corners, r.corners.size());
  BOOST_CHECK_GE(zeros + corners, r.number_of_singularities > 0 ? 1u : 0u);
  const std::vector<std::size_t>& rows = r.quad_extraction.rows_per_cylinder;
  std::vector<std::size_t> count(rows.size(), 0);
  for(const auto& fc : cylinder) {
    BOOST_REQUIRE_LT(fc.second, count.size());
    ++count[fc.second];
  }
  if(r.method == FQM::Method::PLAIN)
    for(std::size_t c = 0; c < count.size(); ++c) BOOST_CHECK_EQUAL(rows[c] == 0 ? count[c] : count[c] % rows[c], 0u);
  BOOST_TEST_MESSAGE(name << ": " << corners << " corner and " << zeros << " zero vertices, " << count.size() << " cylinders");
}

} // namespace

// Rectangle: a regular grid, no singularity, each corner in one quad, on both mesh types.
BOOST_AUTO_TEST_CASE_TEMPLATE(rectangle_is_a_regular_grid, Mesh, fqm_test::Mesh_types)
{
  const Mesh m = fqm_test::to_mesh<Mesh>(fqm_test::rectangle_grid(3, 2, 30, 20));
  Mesh quads;
  const auto r = corner_and_check("rectangle", m, quads);
  BOOST_CHECK_EQUAL(r.number_of_singularities, 0u);
  BOOST_CHECK_EQUAL(r.corners.size(), 4u);
  for(const auto& c : r.corners) BOOST_CHECK_EQUAL(c.quads, 1);
  BOOST_CHECK_EQUAL(r.quality.interior_valences.size(), 1u);
  BOOST_CHECK_EQUAL(r.quality.interior_valences.count(4), 1u);
  BOOST_CHECK_EQUAL(r.number_of_zeros(), 0u);
  BOOST_CHECK_EQUAL(r.tagging_candidates.size(), 2u);
  for(const auto& c : r.tagging_candidates) BOOST_CHECK(!c.metric_tree); // convex corners only: the star
}

// Plates with one and two holes, flat and on a saddle, both methods, both mesh types.
BOOST_AUTO_TEST_CASE_TEMPLATE(plates_with_holes, Mesh, fqm_test::Mesh_types)
{
  const auto saddle1 = [](const Point_3& p) { return fqm_test::on_saddle(p, 0.2, 1.5, 1.0); };
  const std::vector<std::pair<std::string, fqm_test::Soup> > inputs = {
    {"one hole", one_hole()},
    {"two holes", two_holes()},
    {"one hole, saddle", fqm_test::mapped(one_hole(), saddle1)},
    {"two holes, saddle", two_holes_on_saddle()}};
  for(const auto& in : inputs) {
    const Mesh m = fqm_test::to_mesh<Mesh>(in.second);
    Mesh q1, q2;
    corner_and_check(in.first + ", corner", m, q1);
    const auto p = plain_and_check(in.first + ", plain", m, q2);
    // plain: 2b - 4 simple zeros
    const std::size_t b = p.feasibility.boundary_loops.size();
    int order = 0;
    for(int o : p.zero_orders) order += o;
    BOOST_CHECK_EQUAL(order, int(2 * b - 4));
  }
}

// The rectangle and the plates bent onto a cylinder of radius 2 (a developable surface: the
// rectangle stays a regular grid of nearly square quads).
BOOST_AUTO_TEST_CASE_TEMPLATE(cylinder_patches, Mesh, fqm_test::Mesh_types)
{
  const auto bend = [](const Point_3& p) { return fqm_test::on_cylinder(p, 2.0); };
  {
    const Mesh m = fqm_test::to_mesh<Mesh>(fqm_test::mapped(fqm_test::rectangle_grid(3, 2, 30, 20), bend));
    Mesh quads;
    const auto r = corner_and_check("rectangle, cylinder", m, quads);
    BOOST_CHECK_EQUAL(r.number_of_singularities, 0u);
    BOOST_CHECK_GT(r.quality.min_scaled_jacobian, 0.95);
    BOOST_CHECK_LT(r.quality.max_aspect_ratio, 1.3);
  }
  for(const auto& in : std::vector<std::pair<std::string, fqm_test::Soup> >{{"one hole, cylinder", fqm_test::mapped(one_hole(), bend)},
                                                                          {"two holes, cylinder", fqm_test::mapped(two_holes(), bend)}}) {
    const Mesh m = fqm_test::to_mesh<Mesh>(in.second);
    Mesh q1, q2;
    corner_and_check(in.first + ", corner", m, q1);
    plain_and_check(in.first + ", plain", m, q2);
  }
}

// A sphere cap (positive curvature) rectangle with a hole.
BOOST_AUTO_TEST_CASE(sphere_cap_plate)
{
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(
    fqm_test::mapped(one_hole(), [](const Point_3& p) { return fqm_test::on_sphere(p, 3.0, 1.5, 1.0); }));
  Surface_mesh q1, q2;
  corner_and_check("one hole, sphere cap, corner", m, q1);
  plain_and_check("one hole, sphere cap, plain", m, q2);
}

// A 6-corner disk on a monkey saddle z = a (x^3 - 3 x y^2): a hexagon, its six vertices
// marked as corners with n = 1 (a planar regular hexagon's corners sit exactly at the
// threshold, which classifies them as n = 0), so Q = 2 - 3 = -1: one simple zero.
BOOST_AUTO_TEST_CASE_TEMPLATE(monkey_saddle_hexagon, Mesh, fqm_test::Mesh_types)
{
  std::vector<fqm_test::Point_2> hex;
  for(int k = 0; k < 6; ++k) hex.emplace_back(std::cos(k * fqm_test::pi / 3), std::sin(k * fqm_test::pi / 3));
  const fqm_test::Soup soup = fqm_test::mapped(fqm_test::planar_domain(hex, {}, 0.06), [](const Point_3& p) {
    return Point_3(p.x(), p.y(), 0.3 * (p.x() * p.x() * p.x() - 3 * p.x() * p.y() * p.y()));
  });
  const Mesh m = fqm_test::to_mesh<Mesh>(soup);
  auto targets = get(CGAL::dynamic_vertex_property_t<int>(), m);
  std::size_t marked = 0;
  for(auto v : vertices(m)) {
    const auto p = get(CGAL::vertex_point, m, v);
    int n = 0;
    for(const auto& h : hex)
      if(std::abs(p.x() - h.x()) < 1e-9 && std::abs(p.y() - h.y()) < 1e-9) n = 1;
    put(targets, v, n);
    if(n) ++marked;
  }
  BOOST_REQUIRE_EQUAL(marked, 6u);
  const auto np = FQMP::corner_target_map(targets);
  Mesh quads;
  const auto r = CGAL::corner_preserving_foliation_quad_mesh(m, quads, np);
  BOOST_REQUIRE_MESSAGE(r.ok(), FQM::status_name(r.status) << ": " << r.message);
  BOOST_CHECK_EQUAL(r.feasibility.twice_Q, -2);
  // the result's quality was measured with the user's corners
  check_accepted("monkey saddle hexagon", m, quads, r);
  BOOST_CHECK_EQUAL(r.corners.size(), 6u);
  BOOST_CHECK(r.all_corners_preserved);
  BOOST_CHECK_EQUAL(r.quality.interior_defect + r.quality.boundary_defect, 2);
}

// The real meshes a user should get a quad mesh for (the user manual's table of real meshes), with the default
// size (three_peaks.off also at 1200 quads; its default size is checked below).
BOOST_AUTO_TEST_CASE_TEMPLATE(feasible_data_meshes, Mesh, fqm_test::Mesh_types)
{
  for(const char* f : {"plane.off", "mesh_with_border.off"}) {
    const Mesh m = read_data<Mesh>(f);
    Mesh quads;
    corner_and_check(std::string(f) + ", corner", m, quads);
  }
  {
    const Mesh m = read_data<Mesh>("three_peaks.off");
    Mesh quads;
    corner_and_check("three_peaks.off, corner, 1200 quads", m, quads, FQMP::number_of_quads(1200));
  }
  for(const char* f : {"holes.off", "mech-holes-shark.off"}) {
    const Mesh m = read_data<Mesh>(f);
    Mesh quads;
    plain_and_check(std::string(f) + ", plain", m, quads);
  }
  // blade.off: an annulus whose cross-section is a thin airfoil. The nodes of its critical loop are
  // placed so that no quad edge cuts across the sharp trailing edge (at phase 0 one column straddled
  // it: max aspect ratio 6.86).
  const Mesh blade = read_data<Mesh>("blade.off");
  Mesh quads;
  plain_and_check("blade.off, plain", blade, quads);
}

// The default size of step 7 is too coarse for three_peaks.off (168 quads, 2 inverted quad
// corners, min scaled Jacobian -0.26); the entry points then refine it by sqrt(2) in edge length
// while a refinement improves a mesh that misses the quality bar. An explicit size is never
// refined. Without smoothing first, then with the pass (the default): the size is refined there
// too, but less, as the smoothed meshes miss the bar by less (measured: 340 quads against 1326,
// the pass taking the kept mesh's minimum scaled Jacobian from 0.254 to 0.343).
BOOST_AUTO_TEST_CASE(three_peaks_default_size)
{
  const Surface_mesh m = read_data<Surface_mesh>("three_peaks.off");
  Surface_mesh quads;
  const auto r = corner_and_check("three_peaks.off, corner, default size", m, quads, FQMP::smooth_quad_mesh(false));
  std::size_t refinements = 0;
  for(const auto& c : r.tagging_candidates) refinements += c.number_of_size_refinements;
  BOOST_CHECK_GE(refinements, 1u);
  BOOST_CHECK_GT(r.number_of_quads, 168u);
  // the result meets the quality bar (min scaled Jacobian >= 0.3, max aspect ratio <= 4)
  BOOST_CHECK_GE(r.quality.min_scaled_jacobian, 0.3);
  BOOST_CHECK_LE(r.quality.max_aspect_ratio, 4.);
  Surface_mesh smoothed;
  const auto s = corner_and_check("three_peaks.off, corner, default size, smoothed", m, smoothed);
  BOOST_CHECK(s.smoothing.ran);
  BOOST_CHECK_GE(s.quality.min_scaled_jacobian, 0.3); // the quality bar
  BOOST_CHECK_LE(s.quality.max_aspect_ratio, 4.);
  BOOST_CHECK_GE(s.quality.min_scaled_jacobian, std::min(s.smoothing.min_scaled_jacobian_before, 0.9) - 1e-12);
  BOOST_CHECK_LT(s.number_of_quads, r.number_of_quads);

  // At the explicit coarse size the mesh has inverted quad corners: the output contract makes
  // that a failure (it was OK before the contract), and the mesh is still there to inspect.
  Surface_mesh fixed;
  const auto f = CGAL::corner_preserving_foliation_quad_mesh(m, fixed, FQMP::smooth_quad_mesh(FQMP::number_of_quads(168.), false));
  BOOST_CHECK_MESSAGE(f.status == Status::QUAD_MESH_CHECK_FAILED, FQM::status_name(f.status) << ": " << f.message);
  BOOST_CHECK_GT(f.quality.inverted_corners, 0u);
  BOOST_CHECK(f.message.find("inverted") != std::string::npos);
  BOOST_CHECK_EQUAL(faces(fixed).size(), f.number_of_quads);
  BOOST_CHECK_GT(f.number_of_quads, 0u);
  for(const auto& c : f.tagging_candidates) BOOST_CHECK_EQUAL(c.number_of_size_refinements, 0u);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(output_maps, Mesh, fqm_test::Mesh_types)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<Mesh>::face_descriptor face_descriptor;
  for(int corner = 0; corner < 2; ++corner)
    for(const fqm_test::Soup& soup : {one_hole(), two_holes()}) {
      const Mesh m = fqm_test::to_mesh<Mesh>(soup);
      Mesh quads;
      std::map<vertex_descriptor, FQM::Quad_vertex_kind> kind;
      std::map<face_descriptor, std::size_t> cylinder;
      const auto np_out = FQMP::quad_cylinder_map(FQMP::quad_vertex_kind_map(boost::make_assoc_property_map(kind)),
                                                  boost::make_assoc_property_map(cylinder));
      const auto r = corner ? CGAL::corner_preserving_foliation_quad_mesh(m, quads, FQMP::default_values(), np_out)
                            : CGAL::foliation_quad_mesh(m, quads, FQMP::default_values(), np_out);
      BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
      check_output_maps(corner ? "corner" : "plain", quads, r, kind, cylinder);
    }
}

// The output's own pack (np_out): a vertex_point_map other than the mesh's points receives the
// quad mesh, and maps kept as Surface_mesh properties of the output survive the entry point's
// clearing of it, call after call (Surface_mesh::clear() would remove them).
BOOST_AUTO_TEST_CASE(output_pack_with_surface_mesh_properties)
{
  typedef Surface_mesh::Vertex_index V;
  typedef Surface_mesh::Face_index F;
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(one_hole());
  Surface_mesh reference;
  std::map<V, FQM::Quad_vertex_kind> kind_ref;
  std::map<F, std::size_t> cylinder_ref;
  const auto r0 = CGAL::corner_preserving_foliation_quad_mesh(
    m, reference, FQMP::default_values(),
    FQMP::quad_cylinder_map(FQMP::quad_vertex_kind_map(boost::make_assoc_property_map(kind_ref)),
                            boost::make_assoc_property_map(cylinder_ref)));
  BOOST_REQUIRE_MESSAGE(r0.ok(), r0.message);

  Surface_mesh quads;
  auto points = quads.add_property_map<V, Surface_mesh::Point>("v:fqm_point", Surface_mesh::Point(0, 0, 0)).first;
  auto kind = quads.add_property_map<V, FQM::Quad_vertex_kind>("v:fqm_kind", FQM::Quad_vertex_kind::BOUNDARY).first;
  auto cylinder = quads.add_property_map<F, std::size_t>("f:fqm_cylinder", std::size_t(-1)).first;
  for(int call = 0; call < 2; ++call) {
    const auto r = CGAL::corner_preserving_foliation_quad_mesh(
      m, quads, FQMP::default_values(),
      FQMP::quad_cylinder_map(FQMP::quad_vertex_kind_map(FQMP::vertex_point_map(points), kind), cylinder));
    BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
    const bool still_there = quads.property_map<V, Surface_mesh::Point>("v:fqm_point").second;
    BOOST_TEST_REQUIRE(still_there);
    BOOST_TEST_REQUIRE(vertices(quads).size() == vertices(reference).size());
    BOOST_TEST_REQUIRE(faces(quads).size() == faces(reference).size());
    std::size_t wrong_point = 0, wrong_kind = 0, wrong_cylinder = 0;
    for(V v : vertices(quads)) {
      if(points[v] != reference.point(v)) ++wrong_point;
      if(kind[v] != kind_ref.at(v)) ++wrong_kind;
    }
    for(F f : faces(quads))
      if(cylinder[f] != cylinder_ref.at(f)) ++wrong_cylinder;
    BOOST_TEST(wrong_point == 0u);
    BOOST_TEST(wrong_kind == 0u);
    BOOST_TEST(wrong_cylinder == 0u);
    BOOST_TEST(r.corners.size() == r0.corners.size());
    BOOST_TEST(r.all_corners_preserved == r0.all_corners_preserved); // found through the output's point map
  }
}

// Refused or failed inputs: their status, and the output untouched. blade.off (two cornered loops,
// two reflex corners on each) reaches the metric-graph path, whose leaf space there has an unpinned
// node: not a graph with one cycle.
BOOST_AUTO_TEST_CASE_TEMPLATE(infeasible_inputs_leave_the_output_untouched, Mesh, fqm_test::Mesh_types)
{
  const Mesh sentinel = fqm_test::to_mesh<Mesh>(fqm_test::rectangle_grid(1, 1, 1, 1));
  struct Case
  {
    const char* file;
    bool corner;
    Status expected;
  };
  for(const Case& c : {Case{"nefertiti.off", true, Status::Q_NOT_INTEGRAL}, Case{"nefertiti.off", false, Status::Q_POSITIVE},
                       Case{"blade.off", true, Status::INVALID_FOLIATION}}) {
    const Mesh m = read_data<Mesh>(c.file);
    Mesh out = sentinel, empty;
    const auto r = c.corner ? CGAL::corner_preserving_foliation_quad_mesh(m, out) : CGAL::foliation_quad_mesh(m, out);
    BOOST_CHECK_MESSAGE(r.status == c.expected, c.file << ": " << FQM::status_name(r.status) << ": " << r.message);
    BOOST_CHECK(!r.message.empty());
    BOOST_CHECK_EQUAL(vertices(out).size(), vertices(sentinel).size());
    BOOST_CHECK_EQUAL(faces(out).size(), faces(sentinel).size());
    const auto r2 = c.corner ? CGAL::corner_preserving_foliation_quad_mesh(m, empty) : CGAL::foliation_quad_mesh(m, empty);
    BOOST_CHECK(r2.status == c.expected);
    BOOST_CHECK(CGAL::is_empty(empty));
  }
}

// Concave corners: an L is meshed through the metric tree of its reflex corner (test_reflex_corners
// has the exact grids); with allow_concave_corners(true) the outcome is the same, each corner flagged.
BOOST_AUTO_TEST_CASE_TEMPLATE(concave_corners_opt_in, Mesh, fqm_test::Mesh_types)
{
  const Mesh m = fqm_test::to_mesh<Mesh>(fqm_test::l_shape(0.08));
  Mesh out;
  const auto tree = CGAL::corner_preserving_foliation_quad_mesh(m, out);
  BOOST_CHECK_MESSAGE(tree.ok(), FQM::status_name(tree.status) << ": " << tree.message);
  BOOST_CHECK(tree.reflex_corners);
  CGAL::clear(out);
  std::map<typename boost::graph_traits<Mesh>::vertex_descriptor, FQM::Quad_vertex_kind> kind;
  std::map<typename boost::graph_traits<Mesh>::face_descriptor, std::size_t> cylinder;
  const auto r = CGAL::corner_preserving_foliation_quad_mesh(
    m, out, FQMP::allow_concave_corners(true),
    FQMP::quad_cylinder_map(FQMP::quad_vertex_kind_map(boost::make_assoc_property_map(kind)),
                            boost::make_assoc_property_map(cylinder)));
  BOOST_REQUIRE_MESSAGE(r.ok(), FQM::status_name(r.status) << ": " << r.message);
  BOOST_CHECK(r.reflex_corners);
  BOOST_CHECK(r.quality.satisfies_output_contract());
  BOOST_CHECK(CGAL::is_quad_mesh(out));
  check_output_maps("L-shape", out, r, kind, cylinder);
  BOOST_CHECK_EQUAL(r.corners.size(), 6u);
  std::size_t convex_preserved = 0, concave = 0;
  for(const auto& c : r.corners) {
    BOOST_CHECK_EQUAL(c.expected_quads, 2 - c.target);
    BOOST_CHECK_EQUAL(c.preserved, c.quads == c.expected_quads);
    if(c.target > 0 && c.preserved) ++convex_preserved;
    if(c.target < 0) {
      ++concave;
      BOOST_TEST_MESSAGE("L-shape reflex corner: " << c.quads << " quad(s), wants " << c.expected_quads);
    }
  }
  BOOST_CHECK_EQUAL(concave, 1u);
  BOOST_CHECK_EQUAL(convex_preserved, 5u);
  bool all = true;
  for(const auto& c : r.corners) all = all && c.preserved;
  BOOST_CHECK_EQUAL(r.all_corners_preserved, all);
  // a reflex corner in one quad makes that quad non-convex (angle 3 pi/2 there, scaled Jacobian -1):
  // the only quad corners allowed to be inverted are those at unpreserved concave corners
  BOOST_CHECK_LE(r.quality.inverted_corners, concave);
  BOOST_TEST_MESSAGE("L-shape (allow concave): " << r.message << "; min SJ " << r.quality.min_scaled_jacobian << ", max aspect "
                                                 << r.quality.max_aspect_ratio);
}

// The ranking's documented trade: a candidate with every quad within the shape targets (min SJ
// >= 0.6, max aspect <= 3) beats one with more even sizes but bad quads, unless the other's
// edge-length variation is lower by more than 0.1; among candidates on target, the variation decides.
BOOST_AUTO_TEST_CASE(ranking_trades_even_sizes_against_bad_quads)
{
  auto candidate = [](double sj, double aspect, double cv) {
    FQM::Tagging_candidate c;
    c.status = FQM::Status::OK;
    FQM::Quad_mesh_quality& q = c.quality;
    q.number_of_faces = q.number_of_vertices = 100;
    q.pure_quads = q.manifold = true;
    q.number_of_components = 1;
    q.number_of_boundary_loops = q.input_number_of_boundary_loops = 2;
    q.number_of_corners = q.preserved_corners = 4;
    q.min_scaled_jacobian = sj;
    q.max_aspect_ratio = aspect;
    c.edge_length_variation = cv;
    c.number_of_quads = 100;
    return c;
  };
  const auto on_target = candidate(0.74, 2.86, 0.267), ring = candidate(0.69, 3.73, 0.240); // the bundled plate's two taggings
  BOOST_REQUIRE(on_target.quality.satisfies_output_contract() && ring.quality.satisfies_output_contract());
  std::string why;
  BOOST_TEST(FQM::is_better_tagging(on_target, ring, &why));
  BOOST_TEST(!FQM::is_better_tagging(ring, on_target));
  BOOST_TEST(why.find("shape targets") != std::string::npos);
  // beyond the trade (variation 0.1 higher), the even sizes win
  const auto uneven = candidate(0.74, 2.86, 0.345);
  BOOST_TEST(FQM::is_better_tagging(ring, uneven));
  BOOST_TEST(!FQM::is_better_tagging(uneven, ring));
  // both on target: the variation decides; within 0.01, the scaled Jacobian
  BOOST_TEST(FQM::is_better_tagging(candidate(0.65, 2.9, 0.20), candidate(0.95, 1.2, 0.25)));
  BOOST_TEST(FQM::is_better_tagging(candidate(0.95, 1.2, 0.205), candidate(0.65, 2.9, 0.20)));
  // below the "good" bar (min SJ 0.5) neither the trade nor the variation applies: the scaled Jacobian decides
  BOOST_TEST(FQM::is_better_tagging(candidate(0.7, 2.5, 0.30), candidate(0.45, 2.0, 0.10)));
}

// The ranking is a policy: a user's order (here: the most quads among the OK candidates) picks
// the configuration kept, and the reason comes from it.
BOOST_AUTO_TEST_CASE_TEMPLATE(candidate_ranking_is_replaceable, Mesh, fqm_test::Mesh_types)
{
  struct Most_quads
  {
    bool operator()(const FQM::Tagging_candidate& a, const FQM::Tagging_candidate& b, std::string* reason) const
    {
      if(reason) *reason = "more quads";
      if(a.ok() != b.ok()) return a.ok();
      return a.number_of_quads > b.number_of_quads;
    }
  };
  const Mesh m = fqm_test::to_mesh<Mesh>(two_holes());
  Mesh out;
  const auto r = CGAL::corner_preserving_foliation_quad_mesh(m, out, FQMP::candidate_ranking(Most_quads()));
  BOOST_REQUIRE(r.ok());
  BOOST_REQUIRE(r.tagging_candidates.size() >= 2u);
  std::size_t most = 0;
  for(const auto& c : r.tagging_candidates)
    if(c.ok()) most = (std::max)(most, c.number_of_quads);
  BOOST_TEST(r.number_of_quads == most);
  BOOST_TEST(r.tagging_reason.find("more quads") != std::string::npos);
}

// The default tagging is the better one by the documented criterion; a forced one is used.
BOOST_AUTO_TEST_CASE(default_tagging_is_the_better_one)
{
  for(const auto& soup : {one_hole(), two_holes()}) {
    const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(soup);
    Surface_mesh out;
    const auto r = CGAL::corner_preserving_foliation_quad_mesh(m, out);
    BOOST_REQUIRE(r.ok());
    // both taggings with automatic weights, then both with equal weights if neither met the quality bar
    // (only for the taggings whose automatic weights are not all equal)
    BOOST_REQUIRE(r.tagging_candidates.size() >= 2u && r.tagging_candidates.size() <= 4u);
    BOOST_CHECK(!r.tagging_forced);
    std::size_t kept = r.tagging_candidates.size();
    for(std::size_t i = 0; i < r.tagging_candidates.size(); ++i) {
      const auto& c = r.tagging_candidates[i];
      if(i < 2) BOOST_CHECK_EQUAL(c.tagging, int(i));
      BOOST_CHECK_EQUAL(c.automatic_weights, i < 2);
      if(kept == r.tagging_candidates.size() && c.tagging == r.tagging && c.star_weights == r.star_weights) kept = i;
    }
    BOOST_REQUIRE_LT(kept, r.tagging_candidates.size());
    const auto& chosen = r.tagging_candidates[kept];
    const auto& other = r.tagging_candidates[kept == 0 ? 1 : 0];
    for(const auto& c : r.tagging_candidates) BOOST_CHECK(!FQM::is_better_tagging(c, chosen));
    BOOST_CHECK(!r.tagging_reason.empty());
    BOOST_CHECK_EQUAL(chosen.number_of_quads, r.number_of_quads);
    BOOST_TEST_MESSAGE("tagging " << r.tagging << ": " << r.tagging_reason << " (SJ " << chosen.quality.min_scaled_jacobian
                                  << " vs " << other.quality.min_scaled_jacobian << ", aspect "
                                  << chosen.quality.max_aspect_ratio << " vs " << other.quality.max_aspect_ratio << ")");
    for(int t = 0; t < 2; ++t) {
      Surface_mesh forced;
      const auto f = CGAL::corner_preserving_foliation_quad_mesh(m, forced, FQMP::tagging(t));
      BOOST_REQUIRE(f.ok());
      BOOST_CHECK(f.tagging_forced);
      BOOST_CHECK_EQUAL(f.tagging, t);
      BOOST_CHECK_EQUAL(f.tagging_candidates.size(), 1u);
      BOOST_CHECK_EQUAL(f.number_of_quads, r.tagging_candidates[std::size_t(t)].number_of_quads);
    }
  }
  // an unusable forced tagging
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(one_hole());
  Surface_mesh out;
  const auto bad = CGAL::corner_preserving_foliation_quad_mesh(m, out, FQMP::tagging(2));
  BOOST_CHECK(bad.status == Status::INVALID_PARAMETER);
  BOOST_CHECK(CGAL::is_empty(out));
}

// The named parameters reach the stages: number_of_quads and target_edge_length.
BOOST_AUTO_TEST_CASE(named_parameters_are_forwarded)
{
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(one_hole());
  Surface_mesh coarse, fine;
  const auto a = CGAL::corner_preserving_foliation_quad_mesh(m, coarse, FQMP::number_of_quads(100));
  const auto b = CGAL::corner_preserving_foliation_quad_mesh(m, fine, FQMP::target_edge_length(0.1).verbose(false));
  BOOST_REQUIRE(a.ok() && b.ok());
  BOOST_CHECK_LT(a.number_of_quads, b.number_of_quads);
  BOOST_CHECK_CLOSE(double(a.number_of_quads), 100., 40.);
  BOOST_CHECK_CLOSE(b.quad_extraction.target_edge_length, 0.1, 1e-9);
}

// An input without corners: the corner entry point runs the plain method and says so.
BOOST_AUTO_TEST_CASE(no_corners_runs_the_plain_method)
{
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(fqm_test::annulus(0.5, 1.5, 90, 0.08));
  Surface_mesh out;
  const auto r = CGAL::corner_preserving_foliation_quad_mesh(m, out);
  BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
  BOOST_CHECK(r.ran_plain_method_without_corners);
  BOOST_CHECK(r.method == FQM::Method::PLAIN);
  BOOST_CHECK(r.quality.is_structurally_valid());
  BOOST_CHECK_EQUAL(r.number_of_singularities, 0u);
}

// The default grid steps of the entry points (user manual, "Size Control"): a step per cylinder,
// and for a candidate whose per-cylinder mesh misses the shape targets (scaled Jacobian 0.6,
// aspect ratio 3, the output contract) one step for the whole surface as well, the ranking
// keeping one. Checked against the two choices imposed with local_grid_steps(true) and (false),
// candidate by candidate: a candidate that kept its per-cylinder mesh is the imposed per-cylinder
// one; a candidate that kept one step is the imposed one-step one, and its imposed per-cylinder
// mesh misses the targets. On holes.off (plain method) local steps make quads of scaled Jacobian
// below 0.6, so a fallback must happen; on the plate with a hole every candidate meets the
// targets with local steps, so none may. A candidate that kept local steps although they miss
// the targets was rebuilt after the one-step mesh lost, and given back its smoothed points: on
// the L bracket with a hole tagging 0 must be one (`expect_restore`), and equal the imposed
// per-cylinder candidate all the same.
template <typename Mesh>
void check_default_grid_steps(const std::string& name, const Mesh& m, bool plain, bool expect_fallback,
                              bool expect_restore = false)
{
  auto call = [&](Mesh& q, const auto& np) {
    return plain ? CGAL::foliation_quad_mesh(m, q, np) : CGAL::corner_preserving_foliation_quad_mesh(m, q, np);
  };
  Mesh q_default, q_local, q_one;
  const auto d = call(q_default, FQMP::smooth_quad_mesh(true));
  const auto local = call(q_local, FQMP::local_grid_steps(true));
  const auto one = call(q_one, FQMP::local_grid_steps(false));
  BOOST_REQUIRE_MESSAGE(d.ok() && local.ok() && one.ok(), name << ": " << d.message << " / " << local.message << " / " << one.message);
  BOOST_REQUIRE_EQUAL(d.tagging_candidates.size(), local.tagging_candidates.size());
  BOOST_REQUIRE_EQUAL(d.tagging_candidates.size(), one.tagging_candidates.size());
  std::size_t fallbacks = 0, restores = 0;
  for(std::size_t i = 0; i < d.tagging_candidates.size(); ++i) {
    const FQM::Tagging_candidate& c = d.tagging_candidates[i];
    const FQM::Tagging_candidate& l = local.tagging_candidates[i];
    const FQM::Tagging_candidate& o = one.tagging_candidates[i];
    BOOST_CHECK(l.local_grid_steps);
    BOOST_CHECK(!o.local_grid_steps);
    const bool l_on_targets = l.ok() && l.quality.satisfies_output_contract() && l.quality.min_scaled_jacobian >= 0.6 &&
                              l.quality.max_aspect_ratio <= 3;
    const FQM::Tagging_candidate& same = c.local_grid_steps ? l : o;
    BOOST_CHECK_MESSAGE(c.local_grid_steps || !l_on_targets, name << ", candidate " << i << ": one step kept though local steps meet the targets");
    BOOST_CHECK_EQUAL(c.number_of_quads, same.number_of_quads);
    BOOST_CHECK_EQUAL(c.edge_length_variation, same.edge_length_variation);
    BOOST_CHECK_EQUAL(c.quality.min_scaled_jacobian, same.quality.min_scaled_jacobian);
    if(!c.local_grid_steps) ++fallbacks;
    else if(!l_on_targets) ++restores;
  }
  BOOST_CHECK_MESSAGE((fallbacks > 0) == expect_fallback, name << ": " << fallbacks << " candidate(s) kept one step");
  BOOST_CHECK_MESSAGE((restores > 0) == expect_restore, name << ": " << restores << " candidate(s) kept local steps after the fallback");
  // the measures reported are those of the mesh returned, also when it is a mesh extracted again
  // and given back its smoothed points (after a lost fallback or a finer size that was not better)
  const auto same_measures = [&](const auto& r, const Mesh& q, const std::string& run) {
    const FQM::Quad_mesh_quality again = FQM::evaluate_quad_mesh_quality(q, m, r.method);
    BOOST_CHECK_MESSAGE(std::abs(again.min_scaled_jacobian - r.quality.min_scaled_jacobian) <= 1e-12 &&
                          std::abs(again.max_aspect_ratio - r.quality.max_aspect_ratio) <= 1e-12 &&
                          std::abs(FQM::edge_length_variation(q) - r.edge_length_variation) <= 1e-12,
                        name << ", " << run << ": reported min SJ " << r.quality.min_scaled_jacobian << ", aspect "
                             << r.quality.max_aspect_ratio << ", CV " << r.edge_length_variation << "; the mesh has "
                             << again.min_scaled_jacobian << ", " << again.max_aspect_ratio << ", "
                             << FQM::edge_length_variation(q));
  };
  same_measures(d, q_default, "default");
  same_measures(local, q_local, "local steps");
  same_measures(one, q_one, "one step");
  BOOST_CHECK(d.quality.satisfies_output_contract());
}

BOOST_AUTO_TEST_CASE(default_grid_steps_fall_back_to_one_step)
{
  check_default_grid_steps("holes.off, Surface_mesh", read_data<Surface_mesh>("holes.off"), true, true);
  check_default_grid_steps("holes.off, Polyhedron_3", read_data<Polyhedron>("holes.off"), true, true);
  check_default_grid_steps("one hole, Surface_mesh", fqm_test::to_mesh<Surface_mesh>(one_hole()), false, false);
  check_default_grid_steps("one hole, Polyhedron_3", fqm_test::to_mesh<Polyhedron>(one_hole()), false, false);
  const std::string bracket = "../../examples/Foliation_quad_meshing/data/l_bracket_with_hole.off";
  Surface_mesh sm;
  Polyhedron ph;
  BOOST_REQUIRE(CGAL::IO::read_polygon_mesh(bracket, sm) && CGAL::IO::read_polygon_mesh(bracket, ph));
  check_default_grid_steps("L bracket with a hole, Surface_mesh", sm, false, false, true);
  check_default_grid_steps("L bracket with a hole, Polyhedron_3", ph, false, false, true);
}

// The smoothing pass of the entry points (issue 16), on by default: against the same run with
// smooth_quad_mesh(false) (same tagging, equal weights, explicit size and grid steps, so the same
// extraction: by default a candidate that misses the quality bar, or the shape targets, is also
// run with equal weights, or one grid step, and the unsmoothed mesh may miss them where the
// smoothed one does not), the connectivity
// is identical, the corners and zeros have not moved, every vertex is on the input to 1e-9, the
// report's "before" is the unsmoothed mesh's measures and its "after" the result's, and the
// minimum scaled Jacobian has not dropped below the smaller of its value before and 0.9.
BOOST_AUTO_TEST_CASE(smoothing_is_on_by_default)
{
  typedef boost::graph_traits<Surface_mesh>::vertex_descriptor vertex_descriptor;
  const std::vector<std::pair<std::string, fqm_test::Soup> > inputs = {
    {"one hole", one_hole()}, {"two holes, saddle", two_holes_on_saddle()}};
  for(const auto& in : inputs)
    for(int corner = 0; corner < 2; ++corner) {
      const std::string name = in.first + (corner ? ", corner" : ", plain");
      const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(in.second);
      Surface_mesh q_on, q_off;
      std::map<vertex_descriptor, FQM::Quad_vertex_kind> kind;
      const auto grid = FQMP::automatic_star_weights(FQMP::local_grid_steps(FQMP::number_of_quads(300.), true), false);
      const auto kinds = FQMP::quad_vertex_kind_map(boost::make_assoc_property_map(kind));
      const auto on = corner ? CGAL::corner_preserving_foliation_quad_mesh(m, q_on, FQMP::tagging(grid, 0), kinds)
                             : CGAL::foliation_quad_mesh(m, q_on, grid, kinds);
      const auto off = corner ? CGAL::corner_preserving_foliation_quad_mesh(m, q_off, FQMP::smooth_quad_mesh(FQMP::tagging(grid, 0), false))
                              : CGAL::foliation_quad_mesh(m, q_off, FQMP::smooth_quad_mesh(grid, false));
      BOOST_REQUIRE_MESSAGE(on.ok() && off.ok(), name << ": " << on.message << " / " << off.message);
      const FQM::Quad_mesh_smoothing_report& s = on.smoothing;
      BOOST_CHECK_MESSAGE(s.ran, name << ": " << s.message);
      BOOST_CHECK(!off.smoothing.ran);
      for(const auto& c : off.tagging_candidates) BOOST_CHECK(!c.smoothing.ran);
      // same connectivity
      BOOST_REQUIRE_MESSAGE(q_on.number_of_vertices() == q_off.number_of_vertices() &&
                              q_on.number_of_faces() == q_off.number_of_faces(),
                            name << ": " << q_on.number_of_vertices() << " / " << q_off.number_of_vertices() << " vertices; "
                                 << on.tagging_reason << " / " << off.tagging_reason);
      bool same = true;
      for(auto f : faces(q_on)) {
        std::vector<std::size_t> a, b;
        for(auto v : vertices_around_face(halfedge(f, q_on), q_on)) a.push_back(std::size_t(v));
        for(auto v : vertices_around_face(halfedge(f, q_off), q_off)) b.push_back(std::size_t(v));
        if(a != b) same = false;
      }
      BOOST_CHECK_MESSAGE(same, name << ": the connectivity changed");
      // corners and zeros stay; something else moved
      std::size_t fixed = 0, moved = 0;
      for(auto v : vertices(q_on)) {
        const auto k = kind.find(v);
        BOOST_REQUIRE(k != kind.end());
        if(k->second == FQM::Quad_vertex_kind::CORNER || k->second == FQM::Quad_vertex_kind::ZERO) {
          ++fixed;
          BOOST_CHECK_MESSAGE(q_on.point(v) == q_off.point(v), name << ": corner or zero " << std::size_t(v) << " moved");
        } else if(q_on.point(v) != q_off.point(v))
          ++moved;
      }
      BOOST_CHECK_GT(moved, 0u);
      BOOST_CHECK_LE(fixed, s.number_of_fixed_vertices);
      BOOST_CHECK_EQUAL(s.number_of_free_vertices + s.number_of_sliding_vertices + s.number_of_fixed_vertices,
                        q_on.number_of_vertices());
      BOOST_CHECK_LE(on.quality.max_distance_to_surface, 1e-9);
      // the report's measures: before = the unsmoothed mesh's, after = the result's
      BOOST_CHECK_CLOSE(s.min_scaled_jacobian_before, off.quality.min_scaled_jacobian, 1e-7);
      BOOST_CHECK_CLOSE(s.mean_scaled_jacobian_before, off.quality.mean_scaled_jacobian, 1e-7);
      BOOST_CHECK_CLOSE(s.max_aspect_ratio_before, off.quality.max_aspect_ratio, 1e-7);
      BOOST_CHECK_CLOSE(s.edge_length_variation_before, off.edge_length_variation, 1e-7);
      BOOST_CHECK_CLOSE(s.min_scaled_jacobian_after, on.quality.min_scaled_jacobian, 1e-7);
      BOOST_CHECK_CLOSE(s.mean_scaled_jacobian_after, on.quality.mean_scaled_jacobian, 1e-7);
      BOOST_CHECK_CLOSE(s.max_aspect_ratio_after, on.quality.max_aspect_ratio, 1e-7);
      BOOST_CHECK_CLOSE(s.edge_length_variation_after, on.edge_length_variation, 1e-7);
      // the acceptance rule, and the effect it is there for
      BOOST_CHECK_GE(on.quality.min_scaled_jacobian, std::min(off.quality.min_scaled_jacobian, 0.9) - 1e-12);
      BOOST_CHECK_LT(on.edge_length_variation, off.edge_length_variation);
      BOOST_TEST_MESSAGE(name << ": edge CV " << off.edge_length_variation << " -> " << on.edge_length_variation
                              << ", min SJ " << off.quality.min_scaled_jacobian << " -> " << on.quality.min_scaled_jacobian
                              << ", max aspect " << off.quality.max_aspect_ratio << " -> " << on.quality.max_aspect_ratio);
    }
}

// Two runs give identical output.
BOOST_AUTO_TEST_CASE(deterministic)
{
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(two_holes());
  Surface_mesh a, b;
  const auto ra = CGAL::corner_preserving_foliation_quad_mesh(m, a);
  const auto rb = CGAL::corner_preserving_foliation_quad_mesh(m, b);
  BOOST_REQUIRE(ra.ok() && rb.ok());
  BOOST_CHECK_EQUAL(ra.tagging, rb.tagging);
  BOOST_REQUIRE_EQUAL(a.number_of_vertices(), b.number_of_vertices());
  BOOST_REQUIRE_EQUAL(a.number_of_faces(), b.number_of_faces());
  bool same = true;
  for(auto v : vertices(a))
    if(a.point(v) != b.point(v)) same = false;
  for(auto f : faces(a)) {
    std::vector<std::size_t> fa, fb;
    for(auto v : vertices_around_face(halfedge(f, a), a)) fa.push_back(std::size_t(v));
    for(auto v : vertices_around_face(halfedge(f, b), b)) fb.push_back(std::size_t(v));
    if(fa != fb) same = false;
  }
  BOOST_CHECK(same);
}

// A user's vertex point map for the input goes to the input's stages only (the cover and the
// output use their own), with a Polyhedron_3 input and output.
BOOST_AUTO_TEST_CASE(user_vertex_point_map)
{
  const Polyhedron m = fqm_test::to_mesh<Polyhedron>(one_hole());
  Polyhedron a, b;
  const auto np = FQMP::combine(FQMP::tagging(1), CGAL::parameters::vertex_point_map(get(CGAL::vertex_point, m)));
  const auto ra = CGAL::corner_preserving_foliation_quad_mesh(m, a, np);
  const auto rb = CGAL::corner_preserving_foliation_quad_mesh(m, b, FQMP::tagging(1));
  BOOST_REQUIRE(ra.ok() && rb.ok());
  BOOST_CHECK_EQUAL(ra.number_of_quads, rb.number_of_quads);
  BOOST_CHECK(ra.quality.is_structurally_valid());
  Polyhedron c;
  const auto rc = CGAL::foliation_quad_mesh(m, c, CGAL::parameters::vertex_point_map(get(CGAL::vertex_point, m)));
  BOOST_REQUIRE(rc.ok());
  BOOST_CHECK(rc.quality.is_structurally_valid());
}

// ------------------------------------------------------------------ the output contract (issue 15)

namespace {

// The contract, judged by the independent checker on the mesh the entry point returned: OK
// only for a mesh that passes it, and a failure never leaves a mesh claimed as good.
template <typename Mesh>
void check_contract(const std::string& name, const Mesh& tm, const Mesh& quads, const FQM::Foliation_quad_mesh_result<Mesh>& r)
{
  if(r.ok()) {
    const FQM::Quad_mesh_quality q = FQM::evaluate_quad_mesh_quality(quads, tm, r.method);
    BOOST_CHECK_MESSAGE(q.satisfies_output_contract(), name << ": OK but the checker says: " << q.failed_checks());
    BOOST_CHECK(std::isfinite(r.quality.min_scaled_jacobian) && r.quality.min_scaled_jacobian > 0);
  } else if(r.status == Status::QUAD_MESH_CHECK_FAILED) {
    BOOST_CHECK_MESSAGE(!r.quality.satisfies_output_contract(), name);
    BOOST_CHECK(!r.quality.failed_checks().empty());
    BOOST_CHECK_EQUAL(faces(quads).size(), r.number_of_quads); // returned for inspection
  } else {
    BOOST_CHECK_MESSAGE(!r.message.empty(), name << ": " << FQM::status_name(r.status) << " without a message");
  }
  // every number in a message is finite
  BOOST_CHECK_MESSAGE(!std::regex_search(r.message, std::regex("(^|[^a-z])-?(nan|inf)([^a-z]|$)")), name << ": " << r.message);
}

} // namespace

// Coarse sizes on one- and two-hole plates, both methods: the tool used to exit 0 with a
// reversed quad (quads 0.5..4, edge lengths 2..5) and, on a two-hole plate at edge length 4..6,
// with a non-manifold mesh of 7 boundary loops ranked first because its unmeasured minimum
// scaled Jacobian stayed +inf. With and without the smoothing pass (which un-inverts some).
BOOST_AUTO_TEST_CASE(contract_holds_at_coarse_sizes)
{
  for(bool smooth : {false, true}) {
    std::size_t ok = 0, failed_check = 0, refused = 0;
    for(const fqm_test::Soup& soup : {one_hole(), two_holes()}) {
      const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(soup);
      for(int corner = 0; corner < 2; ++corner) {
        auto run = [&](const std::string& name, const auto& size) {
          Surface_mesh quads;
          const auto np = FQMP::smooth_quad_mesh(size, smooth);
          const auto r = corner ? CGAL::corner_preserving_foliation_quad_mesh(m, quads, np) : CGAL::foliation_quad_mesh(m, quads, np);
          check_contract(name, m, quads, r);
          (r.ok() ? ok : r.status == Status::QUAD_MESH_CHECK_FAILED ? failed_check : refused) += 1;
        };
        for(double n : {1., 2., 3., 4., 6., 10.}) run("quads " + std::to_string(n), FQMP::number_of_quads(n));
        for(double h : {0.8, 1.2, 1.6, 2., 3., 4.}) run("edge length " + std::to_string(h), FQMP::target_edge_length(h));
      }
    }
    BOOST_TEST_MESSAGE("coarse sizes" << (smooth ? ", smoothed: " : ": ") << ok << " OK, " << failed_check
                       << " QUAD_MESH_CHECK_FAILED, " << refused << " other");
    if(!smooth) BOOST_CHECK_GT(failed_check, 0u); // the sweep does reach meshes that fail their check
  }
}

// Sizes validated before any work: a quad count or an edge length the input cannot carry is
// INVALID_PARAMETER at once (was: an empty mesh with exit 0 at 1e45+ quads, bad_alloc at 1e9),
// and a memory estimate above memory_limit is MEMORY_LIMIT_EXCEEDED.
BOOST_AUTO_TEST_CASE_TEMPLATE(sizes_are_checked_before_the_work, Mesh, fqm_test::Mesh_types)
{
  const Mesh m = fqm_test::to_mesh<Mesh>(one_hole());
  struct Case
  {
    double quads, edge;
    Status expected;
    const char* words;
  };
  const double diagonal = std::sqrt(13.);
  for(const Case& c : {Case{1e100, 0, Status::INVALID_PARAMETER, "number_of_quads"},
                       Case{1e45, 0, Status::INVALID_PARAMETER, "number_of_quads"},
                       Case{0.5, 0, Status::INVALID_PARAMETER, "number_of_quads"},
                       Case{std::nan(""), 0, Status::INVALID_PARAMETER, "number_of_quads"},
                       Case{1e9, 0, Status::MEMORY_LIMIT_EXCEEDED, "memory_limit"},
                       Case{0, 1e-100, Status::INVALID_PARAMETER, "target_edge_length"},
                       Case{0, 1e-20, Status::INVALID_PARAMETER, "target_edge_length"},
                       Case{0, 0.5e-6 * diagonal, Status::INVALID_PARAMETER, "target_edge_length"},
                       Case{0, 1.01 * diagonal, Status::INVALID_PARAMETER, "bounding box diagonal"},
                       Case{0, 1e-4, Status::MEMORY_LIMIT_EXCEEDED, "MiB"}}) {
    Mesh out = fqm_test::to_mesh<Mesh>(fqm_test::rectangle_grid(1, 1, 1, 1));
    const std::size_t before = faces(out).size();
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = c.quads != 0 ? CGAL::corner_preserving_foliation_quad_mesh(m, out, FQMP::number_of_quads(c.quads))
                                : CGAL::corner_preserving_foliation_quad_mesh(m, out, FQMP::target_edge_length(c.edge));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    BOOST_CHECK_MESSAGE(r.status == c.expected, c.quads << " / " << c.edge << ": " << FQM::status_name(r.status) << ": " << r.message);
    BOOST_CHECK_MESSAGE(r.message.find(c.words) != std::string::npos, r.message);
    BOOST_CHECK_EQUAL(faces(out).size(), before); // untouched
    BOOST_CHECK_LT(seconds, 2.);                  // refused before the work, not after it
  }
  // the cap is a named parameter: a small one refuses the default size, a large one lets 1e6 quads through the check
  Mesh out;
  const auto tight = CGAL::corner_preserving_foliation_quad_mesh(m, out, FQMP::memory_limit(1e5));
  BOOST_CHECK(tight.status == Status::MEMORY_LIMIT_EXCEEDED);
  // the edge length at the top of the range is accepted by the check (the mesh may then fail its own)
  const auto coarse = CGAL::foliation_quad_mesh(m, out, FQMP::target_edge_length(diagonal));
  BOOST_CHECK(coarse.status != Status::INVALID_PARAMETER);
  BOOST_CHECK(coarse.status != Status::MEMORY_LIMIT_EXCEEDED);
}

// Scale: a power-of-two scaling is exact, so the mesh of a scaled input is the scaled mesh,
// bit for bit, from 2^-900 to 2^900; a decimal scaling (1e100, 1e-100: was Q_POSITIVE with
// "182 concave corners" and DEGENERATE_FACES with "-nan") gives the same status and structure.
BOOST_AUTO_TEST_CASE(scale_invariance)
{
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(one_hole());
  Surface_mesh reference;
  const auto r0 = CGAL::corner_preserving_foliation_quad_mesh(m, reference);
  BOOST_REQUIRE(r0.ok());
  auto scaled = [&](double s) {
    Surface_mesh c = m;
    for(auto v : vertices(c)) {
      const Point_3 p = c.point(v);
      c.point(v) = Point_3(s * p.x(), s * p.y(), s * p.z());
    }
    return c;
  };
  for(int e : {-900, -300, -40, 3, 40, 300, 900}) {
    const double s = std::ldexp(1., e);
    const Surface_mesh c = scaled(s);
    Surface_mesh quads;
    const auto r = CGAL::corner_preserving_foliation_quad_mesh(c, quads);
    BOOST_REQUIRE_MESSAGE(r.ok(), "2^" << e << ": " << FQM::status_name(r.status) << ": " << r.message);
    BOOST_REQUIRE_EQUAL(quads.number_of_vertices(), reference.number_of_vertices());
    std::size_t differ = 0;
    for(auto v : vertices(quads)) {
      const Point_3 p = quads.point(v), q = reference.point(v);
      if(p.x() != s * q.x() || p.y() != s * q.y() || p.z() != s * q.z()) ++differ;
    }
    BOOST_CHECK_MESSAGE(differ == 0, "2^" << e << ": " << differ << " vertices differ from the scaled reference");
    BOOST_CHECK_EQUAL(r.tagging, r0.tagging);
    check_contract("2^" + std::to_string(e), c, quads, r);
  }
  for(double s : {1e-300, 1e-100, 1e100, 1e300}) {
    const Surface_mesh c = scaled(s);
    Surface_mesh quads;
    const auto r = CGAL::corner_preserving_foliation_quad_mesh(c, quads);
    BOOST_CHECK_MESSAGE(r.ok(), s << ": " << FQM::status_name(r.status) << ": " << r.message);
    BOOST_CHECK_EQUAL(r.feasibility.number_of_convex_corners, 4u);
    BOOST_CHECK_EQUAL(r.feasibility.number_of_concave_corners, 0u);
    BOOST_CHECK_EQUAL(r.number_of_quads, r0.number_of_quads);
    check_contract(std::to_string(s), c, quads, r);
    // the standalone analysis and checker are scale-free too
    const auto f = FQM::analyze_corner_preserving_feasibility(c);
    BOOST_CHECK_MESSAGE(f.ok(), f.message);
    const auto q = FQM::evaluate_quad_mesh_quality(quads, c);
    BOOST_CHECK(q.satisfies_output_contract());
  }
}

// A mesh whose halfedge structure is broken gets the worst measures, so no ranking prefers it.
BOOST_AUTO_TEST_CASE(quality_of_an_empty_mesh_ranks_last)
{
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(one_hole());
  Surface_mesh empty;
  const FQM::Quad_mesh_quality q = FQM::evaluate_quad_mesh_quality(empty, m);
  BOOST_CHECK(!q.satisfies_output_contract());
  BOOST_CHECK(q.min_scaled_jacobian < 0);
  BOOST_CHECK(q.failed_checks().find("no quad") != std::string::npos);
}

// Kernel genericity: the entry point on a Surface_mesh with exact constructions gives the same
// structure as with EPICK (the stages compute in double from the kernel's points). Left out of
// the sanitizer build (FQM_SANITIZE): the second instantiation of the whole pipeline doubles the
// instrumented compile time of this file, and the code paths are those tested with EPICK.
#ifndef FQM_NO_EXACT_KERNEL_TEST
BOOST_AUTO_TEST_CASE(exact_constructions_kernel)
{
  typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
  typedef CGAL::Surface_mesh<EK::Point_3> Exact_mesh;
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(one_hole());
  Exact_mesh em;
  CGAL::copy_face_graph(m, em);
  Surface_mesh quads;
  Exact_mesh equads;
  const auto r = CGAL::corner_preserving_foliation_quad_mesh(m, quads);
  const auto er = CGAL::corner_preserving_foliation_quad_mesh(em, equads);
  BOOST_REQUIRE_MESSAGE(er.ok(), FQM::status_name(er.status) << ": " << er.message);
  // exact constructions round differently in the cover's refinement (measured: 198 quads vs 191,
  // min scaled Jacobian 0.857 vs 0.852), so the same structure is asserted, not the same bits
  BOOST_CHECK_EQUAL(er.number_of_singularities, r.number_of_singularities);
  BOOST_CHECK(er.quality.satisfies_output_contract());
  BOOST_CHECK_LT(std::abs(double(er.number_of_quads) - double(r.number_of_quads)), 0.1 * double(r.number_of_quads));
  BOOST_CHECK_GT(er.quality.min_scaled_jacobian, 0.8);
}
#endif // FQM_NO_EXACT_KERNEL_TEST

namespace {

// A visitor that records every call (passed with std::ref, so the test's object sees them), and
// passes it on to the package's stage timer, whose sums check_visits() recomputes from the calls.
struct Recording_visitor
{
  struct Event
  {
    bool started;
    FQM::Stage stage;
    int tagging;
    double seconds;
  };
  std::vector<Event> events;
  std::vector<FQM::Tagging_candidate> candidates;
  std::vector<std::size_t> candidate_ends; // events.size() at each candidate_finished()
  FQM::Foliation_quad_mesh_stage_timer timer;
  void stage_started(FQM::Stage s, int t)
  {
    events.push_back({true, s, t, 0.});
    timer.stage_started(s, t);
  }
  void stage_finished(FQM::Stage s, int t, double seconds)
  {
    events.push_back({false, s, t, seconds});
    timer.stage_finished(s, t, seconds);
  }
  void candidate_finished(const FQM::Tagging_candidate& c)
  {
    candidates.push_back(c);
    candidate_ends.push_back(events.size());
    timer.candidate_finished(c);
  }
};

double stage_seconds(const FQM::Foliation_quad_mesh_timings& t, FQM::Stage s)
{
  switch(s) {
    case FQM::Stage::FEASIBILITY: return t.feasibility;
    case FQM::Stage::COVER: return t.cover;
    case FQM::Stage::STAR_WEIGHTS: return t.star_weights;
    case FQM::Stage::STAR_GRAPH: return t.star_graph;
    case FQM::Stage::HARMONIC_MAP: return t.harmonic_map;
    case FQM::Stage::FOLIATION: return t.foliation;
    case FQM::Stage::QUAD_EXTRACTION: return t.quad_extraction;
    case FQM::Stage::SMOOTHING: return t.smoothing;
    case FQM::Stage::QUALITY: return t.quality;
  }
  return -1;
}

// The calls a recording visitor received against the result of the run: matched pairs, the
// feasibility first, each configuration's stages in pipeline order, one candidate_finished()
// per candidate, and the stage timer's sums those of the calls' seconds, per candidate (the
// calls attributed to candidates here by the concept's rule, independently of the timer) and
// over the call. With `sequential`, the configurations also come one after the other, in the
// result's order; else (parallel_taggings) those of a round may interleave and end in any order.
void check_visits(const std::string& name, const Recording_visitor& v, const FQM::Foliation_quad_mesh_result<Surface_mesh>& r,
                  bool corner, bool sequential)
{
  typedef FQM::Stage S;
  const auto& e = v.events;
  BOOST_REQUIRE_MESSAGE(e.size() >= 2 && e.size() % 2 == 0, name << ": " << e.size() << " calls");
  // no stage nests in another: every start is followed by its end (in parallel, by the end of
  // the next call of its configuration; checked per candidate below)
  auto matched = [&](std::size_t i, std::size_t j) {
    BOOST_CHECK_MESSAGE(e[i].started && !e[j].started && e[i].stage == e[j].stage && e[i].tagging == e[j].tagging,
                        name << ": call " << i << " (" << FQM::stage_name(e[i].stage) << ") is not a matched pair");
    BOOST_CHECK_GE(e[j].seconds, 0.);
  };
  for(std::size_t i = 0; i < e.size(); i += 2)
    if(sequential || i == 0) matched(i, i + 1);
  BOOST_CHECK(e[0].stage == S::FEASIBILITY && e[0].tagging == -1);
  // the timer keeps the very seconds of the feasibility, and none in a candidate
  BOOST_CHECK_EQUAL(e[1].seconds, v.timer.timings().feasibility);
  for(std::size_t i = 2; i < e.size(); ++i) BOOST_CHECK(e[i].stage != S::FEASIBILITY);
  // the configurations: one call per candidate, the same candidate as the result's. A round
  // tries each tagging once and the rounds follow each other, so the j-th candidate_finished()
  // of a tagging is the result's j-th candidate of that tagging, and a stage belongs to the
  // first candidate of its tagging to end after it (the first one's stages also include, for
  // the plain method, the weight search made before it).
  BOOST_REQUIRE_EQUAL(v.candidates.size(), r.tagging_candidates.size());
  const std::size_t n = v.candidates.size();
  std::vector<std::size_t> in_result(n);
  std::map<int, std::size_t> ended;
  for(std::size_t c = 0; c < n; ++c) {
    std::size_t j = ended[v.candidates[c].tagging]++, k = 0;
    for(; k < n; ++k)
      if(r.tagging_candidates[k].tagging == v.candidates[c].tagging && j-- == 0) break;
    BOOST_REQUIRE_LT(k, n);
    in_result[c] = k;
    if(sequential) BOOST_CHECK_EQUAL(k, c);
  }
  const std::vector<FQM::Foliation_quad_mesh_timings> timed = v.timer.candidate_timings(r.tagging_candidates);
  BOOST_REQUIRE_EQUAL(timed.size(), n);
  std::vector<std::vector<std::size_t> > calls_of(n);
  for(std::size_t i = 2; i < e.size(); ++i) {
    std::size_t c = 0;
    while(c < n && !(v.candidate_ends[c] > i && v.candidates[c].tagging == e[i].tagging)) ++c;
    BOOST_REQUIRE_MESSAGE(c < n, name << ": call " << i << " belongs to no candidate");
    if(sequential) BOOST_CHECK(c == 0 || v.candidate_ends[c - 1] <= i); // since the previous candidate
    calls_of[c].push_back(i);
  }
  for(std::size_t c = 0; c < n; ++c) {
    const FQM::Tagging_candidate& a = v.candidates[c];
    const FQM::Tagging_candidate& b = r.tagging_candidates[in_result[c]];
    BOOST_CHECK_EQUAL(a.tagging, b.tagging);
    BOOST_CHECK(a.status == b.status);
    BOOST_CHECK_EQUAL(a.number_of_quads, b.number_of_quads);
    BOOST_CHECK(a.star_weights == b.star_weights);
    if(sequential) BOOST_CHECK_EQUAL(v.candidate_ends[c] % 2, 0u);
    const std::vector<std::size_t>& calls = calls_of[c];
    BOOST_REQUIRE_EQUAL(calls.size() % 2, 0u);
    std::map<S, double> sum;
    std::map<S, std::size_t> first;
    for(std::size_t k = 0; k < calls.size(); k += 2) {
      const std::size_t i = calls[k];
      matched(i, calls[k + 1]);
      sum[e[i].stage] += e[calls[k + 1]].seconds; // in the order the entry point adds them
      first.emplace(e[i].stage, i);
    }
    const FQM::Foliation_quad_mesh_timings& t = timed[in_result[c]];
    BOOST_CHECK_EQUAL(t.feasibility, 0.);
    for(S s : {S::COVER, S::STAR_WEIGHTS, S::STAR_GRAPH, S::HARMONIC_MAP, S::FOLIATION, S::QUAD_EXTRACTION, S::SMOOTHING, S::QUALITY})
      BOOST_CHECK_MESSAGE(sum[s] == stage_seconds(t, s), name << ", candidate " << c << ", " << FQM::stage_name(s)
                                                               << ": visitor " << sum[s] << " s, timer " << stage_seconds(t, s) << " s");
    // pipeline order: each stage's first call after those of the stages before it
    std::size_t last = 0;
    for(S s : {S::COVER, S::STAR_WEIGHTS, S::STAR_GRAPH, S::HARMONIC_MAP, S::FOLIATION, S::QUAD_EXTRACTION, S::QUALITY}) {
      if(!first.count(s)) continue;
      BOOST_CHECK_MESSAGE(first[s] >= last, name << ", candidate " << c << ": " << FQM::stage_name(s) << " out of order");
      last = first[s];
    }
    if(b.ok()) {
      BOOST_CHECK(first.count(S::QUAD_EXTRACTION) && first.count(S::QUALITY));
      BOOST_CHECK_EQUAL(first.count(S::COVER), corner ? 1u : 0u);
      if(b.smoothing.ran) BOOST_CHECK(first.count(S::SMOOTHING) && first[S::SMOOTHING] > first[S::QUALITY]);
    }
  }
  BOOST_CHECK_EQUAL(v.candidate_ends.back(), e.size()); // nothing runs after the last candidate
  // the timer's sums over the call, and its wall clock, which covers every stage (in parallel,
  // at least the longest)
  double longest = 0;
  for(S s : {S::COVER, S::STAR_WEIGHTS, S::STAR_GRAPH, S::HARMONIC_MAP, S::FOLIATION, S::QUAD_EXTRACTION, S::SMOOTHING, S::QUALITY}) {
    double total = 0;
    for(std::size_t i = 0; i < e.size(); ++i)
      if(!e[i].started && e[i].stage == s) {
        total += e[i].seconds;
        longest = (std::max)(longest, e[i].seconds);
      }
    BOOST_CHECK_LE(std::abs(total - stage_seconds(v.timer.timings(), s)), 1e-12 * (1 + total));
  }
  BOOST_CHECK_GE(v.timer.timings().total, (std::max)(longest, e[1].seconds));
  std::set<int> taggings;
  for(const auto& x : e) taggings.insert(x.tagging);
  if(corner) BOOST_CHECK(taggings.count(0) && taggings.count(1));
  else BOOST_CHECK(taggings == std::set<int>{-1});
}

} // namespace

// The named parameter visitor on both entry points: the calls match the result, and the output
// is the same as without a visitor.
BOOST_AUTO_TEST_CASE(visitor_sees_every_stage)
{
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(one_hole());
  // the default (the taggings at once: the calls interleave) and parallel_taggings(false)
  for(bool parallel : {true, false})
    for(int corner = 0; corner < 2; ++corner) {
      const std::string name = std::string(corner ? "corner" : "plain") + (parallel ? "" : ", sequential");
      Recording_visitor v;
      Surface_mesh with, without;
      const auto np = FQMP::parallel_taggings(FQMP::visitor(std::ref(v)), parallel);
      const auto r = corner ? CGAL::corner_preserving_foliation_quad_mesh(m, with, np) : CGAL::foliation_quad_mesh(m, with, np);
      const auto r0 = corner ? CGAL::corner_preserving_foliation_quad_mesh(m, without) : CGAL::foliation_quad_mesh(m, without);
      BOOST_REQUIRE_MESSAGE(r.ok() && r0.ok(), name << ": " << r.message << " / " << r0.message);
      check_visits(name, v, r, corner == 1, !parallel || corner == 0); // one plain candidate with two loops
      BOOST_CHECK_EQUAL(r.tagging, r0.tagging);
      BOOST_CHECK_EQUAL(r.tagging_candidates.size(), r0.tagging_candidates.size());
      BOOST_CHECK_MESSAGE(fqm_test::same_mesh(with, without), name << ": the visitor changed the output");
      BOOST_TEST_MESSAGE(name << ": " << v.events.size() / 2 << " stages, " << v.candidates.size() << " candidates");
    }
  // the plain method with three loops: its two candidates at once, but the calls in the
  // sequential order (the equal-weight candidate's are replayed after the automatic one's)
  for(bool parallel : {true, false}) {
    const Surface_mesh m3 = fqm_test::to_mesh<Surface_mesh>(two_holes());
    Recording_visitor v;
    Surface_mesh out;
    const auto r = CGAL::foliation_quad_mesh(m3, out, FQMP::parallel_taggings(FQMP::visitor(std::ref(v)), parallel));
    BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
    BOOST_REQUIRE_EQUAL(r.tagging_candidates.size(), 2u);
    check_visits(parallel ? "plain, three loops" : "plain, three loops, sequential", v, r, false, true);
  }
  // reflex corners: the metric tree, no star graph, every tagging
  for(bool parallel : {true, false}) {
    const Surface_mesh l = fqm_test::to_mesh<Surface_mesh>(fqm_test::l_shape(0.08));
    Recording_visitor v;
    Surface_mesh out;
    const auto r = CGAL::corner_preserving_foliation_quad_mesh(l, out, FQMP::parallel_taggings(FQMP::visitor(std::ref(v)), parallel));
    BOOST_REQUIRE_MESSAGE(r.ok() && r.reflex_corners, r.message);
    check_visits(parallel ? "reflex" : "reflex, sequential", v, r, true, !parallel);
    for(const auto& x : v.events) BOOST_CHECK(x.stage != FQM::Stage::STAR_GRAPH);
  }
  // no corners: the corner entry point's feasibility, then the plain method's calls
  const Surface_mesh annulus = fqm_test::to_mesh<Surface_mesh>(fqm_test::annulus(0.5, 1.5, 90, 0.08));
  Recording_visitor v;
  Surface_mesh out;
  const auto r = CGAL::corner_preserving_foliation_quad_mesh(annulus, out, FQMP::visitor(std::ref(v)));
  BOOST_REQUIRE_MESSAGE(r.ok() && r.ran_plain_method_without_corners, r.message);
  BOOST_REQUIRE_GE(v.events.size(), 4u);
  BOOST_CHECK(v.events[0].stage == FQM::Stage::FEASIBILITY && v.events[2].stage == FQM::Stage::FEASIBILITY);
  BOOST_CHECK_EQUAL(v.candidates.size(), r.tagging_candidates.size());
  for(const auto& x : v.events) BOOST_CHECK_EQUAL(x.tagging, -1);
}

namespace {

// A mesh as arrays: the points in the order of vertices(m), each face its vertices' positions there.
template <typename Mesh>
std::pair<std::vector<Point_3>, std::vector<std::vector<std::size_t> > > mesh_arrays(const Mesh& m)
{
  auto index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), m);
  std::vector<Point_3> points;
  for(auto v : vertices(m)) {
    put(index, v, points.size());
    points.push_back(get(CGAL::vertex_point, m, v));
  }
  std::vector<std::vector<std::size_t> > polygons;
  for(auto f : faces(m)) {
    polygons.emplace_back();
    for(auto v : vertices_around_face(halfedge(f, m), m)) polygons.back().push_back(get(index, v));
  }
  return {points, polygons};
}

bool same_number(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

// Two runs of an entry point on the same input (at once and one after the other) gave the same
// result: every candidate, the one kept and why, and the mesh point for point, face for face.
template <typename Result, typename Mesh>
void check_same_run(const std::string& name, const Result& rp, const Result& rs, const Mesh& a, const Mesh& b)
{
  BOOST_TEST_INFO(name);
  BOOST_CHECK(rp.status == rs.status);
  BOOST_CHECK_EQUAL(rp.message, rs.message);
  BOOST_CHECK_EQUAL(rp.tagging, rs.tagging);
  BOOST_CHECK_EQUAL(rp.tagging_reason, rs.tagging_reason);
  BOOST_CHECK_EQUAL(rp.number_of_quads, rs.number_of_quads);
  BOOST_CHECK(rp.star_weights == rs.star_weights);
  BOOST_CHECK(rp.cylinder_heights == rs.cylinder_heights);
  BOOST_CHECK_EQUAL(rp.quality.min_scaled_jacobian, rs.quality.min_scaled_jacobian);
  BOOST_REQUIRE_EQUAL(rp.tagging_candidates.size(), rs.tagging_candidates.size());
  for(std::size_t i = 0; i < rp.tagging_candidates.size(); ++i) {
    const FQM::Tagging_candidate &p = rp.tagging_candidates[i], &s = rs.tagging_candidates[i];
    BOOST_CHECK(p.status == s.status);
    BOOST_CHECK_EQUAL(p.message, s.message);
    BOOST_CHECK_EQUAL(p.tagging, s.tagging);
    BOOST_CHECK_EQUAL(p.number_of_quads, s.number_of_quads);
    BOOST_CHECK(p.star_weights == s.star_weights);
    BOOST_CHECK(same_number(p.objective, s.objective));
    BOOST_CHECK(same_number(p.edge_length_variation, s.edge_length_variation));
    BOOST_CHECK(same_number(p.quality.min_scaled_jacobian, s.quality.min_scaled_jacobian));
    BOOST_CHECK_EQUAL(p.number_of_size_refinements, s.number_of_size_refinements);
  }
  BOOST_CHECK_MESSAGE(mesh_arrays(a) == mesh_arrays(b), name << ": the meshes differ");
}

// A visitor that throws when tagging 1's cover starts.
struct Throwing_visitor : FQM::Default_foliation_quad_mesh_visitor
{
  void stage_started(FQM::Stage s, int tagging)
  {
    if(s == FQM::Stage::COVER && tagging == 1) throw std::runtime_error("stopped by the visitor");
  }
};

// The threads the visitor's calls come from.
struct Thread_visitor : FQM::Default_foliation_quad_mesh_visitor
{
  std::set<std::thread::id> threads;
  void stage_started(FQM::Stage, int) { threads.insert(std::this_thread::get_id()); }
};

} // namespace

// The candidates of a round at once (parallel_taggings, the default) give the sequential output:
// the same candidates, the same one kept for the same reason, the same mesh point for point and
// face for face, on both mesh types; with two taggings (corners) and with four (a plate with a
// rectangular hole: reflex corners, two cornered loops).
namespace {
// The stage timer of a finished call, on any mesh type: every stage but the feasibility analysis
// belongs to one candidate, so the candidates' sums make the call's; every candidate that made a
// mesh had a map and an extraction; with `sequential`, the stages ran one at a time inside the
// timer's window, so their seconds add up to at most its wall clock.
template <typename Result>
void check_timer(const std::string& name, const FQM::Foliation_quad_mesh_stage_timer& timer, const Result& r, bool sequential)
{
  typedef FQM::Stage S;
  const std::vector<FQM::Foliation_quad_mesh_timings> per = timer.candidate_timings(r.tagging_candidates);
  BOOST_REQUIRE_EQUAL(per.size(), r.tagging_candidates.size());
  double all = timer.timings().feasibility;
  for(S s : {S::COVER, S::STAR_WEIGHTS, S::STAR_GRAPH, S::HARMONIC_MAP, S::FOLIATION, S::QUAD_EXTRACTION, S::SMOOTHING, S::QUALITY}) {
    double sum = 0;
    for(const auto& t : per) sum += stage_seconds(t, s);
    const double total = stage_seconds(timer.timings(), s);
    BOOST_CHECK_MESSAGE(std::abs(sum - total) <= 1e-12 * (1 + total),
                        name << ", " << FQM::stage_name(s) << ": candidates " << sum << " s, call " << total << " s");
    all += total;
  }
  for(std::size_t c = 0; c < per.size(); ++c) {
    BOOST_CHECK_EQUAL(per[c].feasibility, 0.);
    if(r.tagging_candidates[c].number_of_quads > 0)
      BOOST_CHECK_MESSAGE(per[c].harmonic_map > 0 && per[c].quad_extraction > 0, name << ", candidate " << c);
  }
  BOOST_CHECK_GT(timer.timings().total, 0.);
  if(sequential) BOOST_CHECK_LE(all, timer.timings().total);
}
} // namespace

BOOST_AUTO_TEST_CASE_TEMPLATE(parallel_taggings_give_the_sequential_output, Mesh, fqm_test::Mesh_types)
{
  typedef fqm_test::Point_2 P;
  const std::vector<std::pair<std::string, fqm_test::Soup> > inputs = {
    {"one hole", one_hole()},
    {"plate with a rectangular hole",
     fqm_test::planar_domain({P(0, 0), P(4, 0), P(4, 3), P(0, 3)}, {{P(1, 1), P(1, 2), P(2, 2), P(2, 1)}}, 0.15)}};
  for(const auto& input : inputs) {
    const Mesh m = fqm_test::to_mesh<Mesh>(input.second);
    Mesh a, b;
    FQM::Foliation_quad_mesh_stage_timer tp, ts;
    const auto rp = CGAL::corner_preserving_foliation_quad_mesh(m, a, FQMP::visitor(std::ref(tp)));
    const auto rs =
      CGAL::corner_preserving_foliation_quad_mesh(m, b, FQMP::parallel_taggings(FQMP::visitor(std::ref(ts)), false));
    BOOST_REQUIRE_MESSAGE(rp.ok() && rs.ok(), input.first << ": " << rp.message << " / " << rs.message);
    BOOST_CHECK_GE(rp.tagging_candidates.size(), input.first == "one hole" ? 2u : 4u);
    check_same_run(input.first, rp, rs, a, b);
    check_timer(input.first + ", at once", tp, rp, false);
    check_timer(input.first + ", one after the other", ts, rs, true);
    BOOST_TEST_MESSAGE(input.first << ": " << rp.tagging_candidates.size() << " candidates, " << tp.timings().total
                                   << " s at once, " << ts.timings().total << " s one after the other");
  }
  // the plain method with three boundary loops: the equal-weight candidate alongside the search
  // and the automatic candidate, against the two one after the other
  for(const auto& input : {std::make_pair(std::string("two holes"), two_holes()),
                           std::make_pair(std::string("two holes, saddle"), two_holes_on_saddle())}) {
    const Mesh m = fqm_test::to_mesh<Mesh>(input.second);
    Mesh a, b;
    FQM::Foliation_quad_mesh_stage_timer tp, ts;
    const auto rp = CGAL::foliation_quad_mesh(m, a, FQMP::visitor(std::ref(tp)));
    const auto rs = CGAL::foliation_quad_mesh(m, b, FQMP::parallel_taggings(FQMP::visitor(std::ref(ts)), false));
    BOOST_REQUIRE_MESSAGE(rp.ok() && rs.ok(), input.first << ": " << rp.message << " / " << rs.message);
    BOOST_CHECK_EQUAL(rp.tagging_candidates.size(), 2u);
    check_same_run(input.first + ", plain", rp, rs, a, b);
    check_timer(input.first + ", plain, at once", tp, rp, false);
    check_timer(input.first + ", plain, one after the other", ts, rs, true);
    BOOST_TEST_MESSAGE(input.first << ", plain: " << tp.timings().total << " s at once, " << ts.timings().total
                                   << " s one after the other");
  }
}

// An exception in a candidate (here the visitor's) leaves the entry point as in the sequential
// loop, not through std::terminate; with room in memory_limit for one run only, the candidates
// run one after the other, on the calling thread.
BOOST_AUTO_TEST_CASE(parallel_taggings_exceptions_and_memory_limit)
{
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(one_hole());
  for(bool parallel : {true, false}) {
    Surface_mesh out;
    BOOST_CHECK_THROW(CGAL::corner_preserving_foliation_quad_mesh(
                        m, out, FQMP::parallel_taggings(FQMP::visitor(Throwing_visitor()), parallel)),
                      std::runtime_error);
    BOOST_CHECK(CGAL::is_empty(out));
  }
  const double one_run = 3072. * double(m.number_of_faces()); // ep_estimated_memory() at the default size
  for(double limit : {1.5 * one_run, 8. * (1u << 30)}) {
    Thread_visitor v;
    Surface_mesh out;
    const auto r = CGAL::corner_preserving_foliation_quad_mesh(m, out, FQMP::memory_limit(FQMP::visitor(std::ref(v)), limit));
    BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
    if(limit < 2 * one_run) BOOST_CHECK(v.threads == std::set<std::thread::id>{std::this_thread::get_id()});
    BOOST_TEST_MESSAGE("memory_limit " << limit / (1u << 20) << " MiB: the calls came from " << v.threads.size()
                                       << " thread(s)");
  }
}
