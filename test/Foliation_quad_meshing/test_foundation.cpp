// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Steps 1-4: corner classification, feasibility, partial double cover, metric star graph.
// Every expectation comes from geometry or topology (angles of the domain, Gauss-Bonnet,
// Euler characteristics), not from the program's own output.

#define BOOST_TEST_MODULE foliation_quad_meshing_foundation
#include <boost/test/unit_test.hpp>

#include "fqm_test_meshes.h"

#include <CGAL/Foliation_quad_meshing/boundary_corners.h>
#include <CGAL/Foliation_quad_meshing/feasibility.h>
#include <CGAL/Foliation_quad_meshing/metric_star_graph.h>
#include <CGAL/Foliation_quad_meshing/partial_double_cover.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/border.h>

#include <array>
#include <set>

namespace FQM = CGAL::Foliation_quad_meshing;
using FQM::Status;
using namespace fqm_test;

namespace {

template <typename Mesh>
std::array<int, 4> corner_class_counts(const FQM::Feasibility_report<Mesh>& r)
{ // counts of n = 1, -1, -2 and the number of boundary vertices
  std::array<int, 4> c{0, 0, 0, 0};
  for(const auto& loop : r.boundary_loops)
    for(int n : loop.targets) {
      if(n == 1) ++c[0];
      if(n == -1) ++c[1];
      if(n == -2) ++c[2];
      ++c[3];
    }
  return c;
}

template <typename Mesh>
std::size_t number_of_border_cycles(const Mesh& m)
{
  std::vector<typename boost::graph_traits<Mesh>::halfedge_descriptor> cycles;
  CGAL::Polygon_mesh_processing::extract_boundary_cycles(m, std::back_inserter(cycles));
  return cycles.size();
}

template <typename Mesh>
int euler_characteristic(const Mesh& m)
{
  return int(vertices(m).size()) - int(edges(m).size()) + int(faces(m).size());
}

const Soup& one_hole_plate()
{
  static const Soup s = planar_domain(rectangle(2, 1), {circle(1, 0.5, 0.25, 32)}, 0.1);
  return s;
}
const Soup& two_hole_plate()
{
  static const Soup s = planar_domain(rectangle(3, 1), {circle(0.8, 0.5, 0.25, 32), circle(2.2, 0.5, 0.2, 32)}, 0.12);
  return s;
}

// The domains of the tests and their expected corner data; `holes` corner-free loops.
struct Domain
{
  const char* name;
  Soup soup;
  int convex, holes;
};

std::vector<Domain> cornered_domains()
{
  std::vector<Domain> d;
  d.push_back({"grid", rectangle_grid(2, 1, 8, 4), 4, 0});
  d.push_back({"delaunay rectangle", planar_domain(rectangle(2, 1), {}, 0.15), 4, 0});
  d.push_back({"one hole", one_hole_plate(), 4, 1});
  d.push_back({"two holes", two_hole_plate(), 4, 2});
  d.push_back({"one hole on a cylinder", mapped(one_hole_plate(), [](const Point_3& p) { return on_cylinder(p, 1.5); }), 4, 1});
  d.push_back({"one hole on a saddle", mapped(one_hole_plate(), [](const Point_3& p) { return on_saddle(p, 0.3, 1, 0.5); }), 4, 1});
  d.push_back({"two holes on a sphere", mapped(two_hole_plate(), [](const Point_3& p) { return on_sphere(p, 3, 1.5, 0.5); }), 4, 2});
  d.push_back({"grid on a saddle", mapped(rectangle_grid(2, 1, 10, 5), [](const Point_3& p) { return on_saddle(p, 0.4, 1, 0.5); }), 4, 0});
  return d;
}

} // namespace

// ---------------------------------------------------------------- step 1

BOOST_AUTO_TEST_CASE_TEMPLATE(rectangle_corners_and_gauss_bonnet, Mesh, Mesh_types)
{
  for(const Domain& d : cornered_domains()) {
    BOOST_TEST_CONTEXT(d.name)
    {
      const Mesh m = to_mesh<Mesh>(d.soup);
      auto n = get(CGAL::dynamic_vertex_property_t<int>(), m);
      auto k = get(CGAL::dynamic_vertex_property_t<double>(), m);
      const std::size_t corners = FQM::classify_boundary_corners(m, n, FQM::parameters::boundary_curvature_map(k));
      BOOST_TEST(corners == std::size_t(d.convex));

      // Discrete Gauss-Bonnet: boundary curvature + interior angle defects = 2 pi chi.
      double total = 0;
      int convex = 0;
      bool planar = true;
      for(auto v : vertices(m)) planar = planar && get(CGAL::vertex_point, m, v).z() == 0;
      for(auto v : vertices(m)) {
        if(CGAL::is_border(v, m)) {
          total += get(k, v);
          if(get(n, v) == 1) {
            ++convex;
            // a rectangle corner; a bent one keeps its class
            BOOST_TEST(std::abs(get(k, v) - pi / 2) < (planar ? 1e-12 : pi / 6));
          } else
            BOOST_TEST(get(n, v) == 0);
        } else {
          BOOST_TEST(get(n, v) == 0);
          total += 2 * pi + FQM::boundary_vertex_curvature(v, m) - pi; // 2 pi - angle sum
        }
      }
      BOOST_TEST(convex == d.convex);
      BOOST_TEST(std::abs(total - 2 * pi * euler_characteristic(m)) < 1e-9);
    }
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(l_shape_has_a_reflex_corner, Mesh, Mesh_types)
{
  const Mesh m = to_mesh<Mesh>(l_shape(0.15));
  std::vector<FQM::Boundary_corner<Mesh> > corners;
  FQM::boundary_corners(m, std::back_inserter(corners));
  BOOST_TEST(corners.size() == 6u);
  int convex = 0, concave = 0;
  for(const auto& c : corners) {
    if(c.target == 1) { ++convex; BOOST_TEST(std::abs(c.curvature - pi / 2) < 1e-9); }
    if(c.target == -1) { ++concave; BOOST_TEST(std::abs(c.curvature + pi / 2) < 1e-9); }
  }
  BOOST_TEST(convex == 5);
  BOOST_TEST(concave == 1);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(thresholds_and_user_corners, Mesh, Mesh_types)
{
  const Mesh m = to_mesh<Mesh>(rectangle_grid(2, 1, 6, 3));
  auto n = get(CGAL::dynamic_vertex_property_t<int>(), m);
  // Raising the convex threshold above pi/2 removes the rectangle's corners.
  BOOST_TEST(FQM::classify_boundary_corners(m, n, FQM::parameters::convex_corner_threshold(1.6)) == 0u);
  BOOST_TEST(FQM::classify_boundary_corners(m, n, FQM::parameters::convex_corner_threshold(1.5)) == 4u);

  // vertex_is_constrained_map: exactly the marked vertices are corners, with their nearest class.
  auto marked = get(CGAL::dynamic_vertex_property_t<bool>(), m);
  std::size_t boundary_marked = 0;
  for(auto v : vertices(m)) {
    const auto p = get(CGAL::vertex_point, m, v);
    const bool mark = (p.x() == 0 && p.y() == 0) || (p.x() == 1 && p.y() == 0) || (p.x() == 2 && p.y() == 1);
    put(marked, v, mark);
    boundary_marked += mark;
  }
  BOOST_TEST(FQM::classify_boundary_corners(m, n, CGAL::parameters::vertex_is_constrained_map(marked)) == boundary_marked);
  for(auto v : vertices(m)) {
    const auto p = get(CGAL::vertex_point, m, v);
    if(p.x() == 1 && p.y() == 0) BOOST_TEST(get(n, v) == 1); // k = 0 on a straight side: nearest non-zero is +1
    if(p.x() == 0 && p.y() == 0) BOOST_TEST(get(n, v) == 1);
    if(p.x() == 2 && p.y() == 0) BOOST_TEST(get(n, v) == 0); // a geometric corner that was not marked
  }
}

// ---------------------------------------------------------------- step 2

BOOST_AUTO_TEST_CASE_TEMPLATE(feasible_cornered_domains, Mesh, Mesh_types)
{
  for(const Domain& d : cornered_domains()) {
    BOOST_TEST_CONTEXT(d.name)
    {
      const Mesh m = to_mesh<Mesh>(d.soup);
      const auto r = FQM::analyze_corner_preserving_feasibility(m);
      BOOST_TEST(r.ok(), r.message);
      const int chi = 1 - d.holes;
      BOOST_TEST(r.euler_characteristic == chi);
      BOOST_TEST(r.genus == 0);
      BOOST_TEST(r.number_of_components == 1u);
      BOOST_TEST(r.boundary_loops.size() == std::size_t(1 + d.holes));
      BOOST_TEST(r.sum_of_targets == 4);
      BOOST_TEST(r.twice_Q == 4 * chi - 4); // Q = 2 chi - 2
      BOOST_TEST(r.Q_is_integral());
      BOOST_TEST(r.number_of_cornered_loops == 1u);
      BOOST_TEST(r.boundary_loops[std::size_t(r.cornered_loop)].corners.size() == 4u);

      const auto plain = FQM::analyze_plain_foliation_feasibility(m);
      BOOST_TEST(plain.twice_Q == 4 * chi);
      BOOST_TEST((plain.status == (d.holes > 0 ? Status::OK : Status::Q_POSITIVE)), plain.message);
    }
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(every_failure_condition, Mesh, Mesh_types)
{
  auto corner_status = [](const Mesh& m) { return FQM::analyze_corner_preserving_feasibility(m).status; };
  BOOST_TEST((corner_status(to_mesh_by_faces<Mesh>(quad_grid(3))) == Status::NOT_TRIANGLE_MESH));
  BOOST_TEST((corner_status(to_mesh_by_faces<Mesh>(bow_tie())) == Status::INVALID_MESH));
  BOOST_TEST((corner_status(to_mesh<Mesh>(grid_with_nan())) == Status::NON_FINITE_COORDINATES));
  BOOST_TEST((corner_status(to_mesh<Mesh>(grid_with_degenerate_triangle())) == Status::DEGENERATE_FACES));
  BOOST_TEST((corner_status(to_mesh<Mesh>(two_components())) == Status::NOT_CONNECTED));
  BOOST_TEST((corner_status(to_mesh<Mesh>(tetrahedron())) == Status::CLOSED_SURFACE));
  const auto torus = FQM::analyze_corner_preserving_feasibility(to_mesh<Mesh>(torus_with_hole(12, 8)));
  BOOST_TEST((torus.status == Status::POSITIVE_GENUS));
  BOOST_TEST(torus.genus == 1);

  // A triangle: three corners of curvature 2pi/3, Q = 2 - 3/2.
  const auto tri = FQM::analyze_corner_preserving_feasibility(
    to_mesh<Mesh>(planar_domain({Point_2(0, 0), Point_2(1, 0), Point_2(0.5, std::sqrt(0.75))}, {}, 0.1)));
  BOOST_TEST((tri.status == Status::Q_NOT_INTEGRAL));
  BOOST_TEST(tri.twice_Q == 1);
  BOOST_TEST(tri.failed(Status::Q_POSITIVE));
  BOOST_TEST(tri.failed(Status::ODD_CORNER_COUNT));
  BOOST_TEST(!tri.failed(Status::CONCAVE_CORNERS));

  // A disk: no corners, Q = 2 > 0.
  const Mesh disk_mesh = to_mesh<Mesh>(disk(1, 48, 0.2));
  const auto dsk = FQM::analyze_corner_preserving_feasibility(disk_mesh);
  BOOST_TEST((dsk.status == Status::Q_POSITIVE));
  BOOST_TEST(dsk.twice_Q == 4);
  BOOST_TEST((FQM::analyze_plain_foliation_feasibility(disk_mesh).status == Status::Q_POSITIVE));

  // A plate with a square hole: the hole's 4 corners are reflex (n = -1), so two loops have corners.
  const Mesh square_hole = to_mesh<Mesh>(planar_domain(rectangle(3, 2),
    {{Point_2(1, 0.5), Point_2(2, 0.5), Point_2(2, 1.5), Point_2(1, 1.5)}}, 0.2));
  const auto sq = FQM::analyze_corner_preserving_feasibility(square_hole);
  BOOST_TEST((sq.status == Status::SEVERAL_CORNERED_LOOPS), sq.message);
  BOOST_TEST(sq.failed(Status::CONCAVE_CORNERS));
  BOOST_TEST(sq.twice_Q == 0);
  BOOST_TEST(sq.number_of_concave_corners == 4u);
  BOOST_TEST((FQM::analyze_plain_foliation_feasibility(square_hole).status == Status::OK));

  // The L-shape: feasible but for its reflex corner.
  const Mesh ell = to_mesh<Mesh>(l_shape(0.15));
  const auto l = FQM::analyze_corner_preserving_feasibility(ell);
  BOOST_TEST((l.status == Status::CONCAVE_CORNERS));
  BOOST_TEST(l.failed_conditions.size() == 1u);
  BOOST_TEST(l.twice_Q == 0); // 2 - (5 - 1)/2
  BOOST_TEST(FQM::analyze_corner_preserving_feasibility(ell, FQM::parameters::allow_concave_corners(true)).ok());

  // The user's corner map: odd corner count with an integral Q <= 0, and an invalid value.
  const Mesh plate = to_mesh<Mesh>(one_hole_plate());
  auto user = get(CGAL::dynamic_vertex_property_t<int>(), plate);
  for(auto v : vertices(plate)) {
    const auto p = get(CGAL::vertex_point, plate, v);
    int n = 0;
    if(p.y() == 0 && (p.x() == 0 || p.x() == 2)) n = 1;
    if(p.y() == 1 && p.x() == 2) n = -2;
    put(user, v, n);
  }
  const auto odd = FQM::analyze_corner_preserving_feasibility(plate, FQM::parameters::corner_target_map(user));
  BOOST_TEST((odd.status == Status::ODD_CORNER_COUNT), odd.message);
  BOOST_TEST(odd.twice_Q == 0);
  for(auto v : vertices(plate))
    if(get(user, v) == -2) put(user, v, 3);
  BOOST_TEST((FQM::analyze_corner_preserving_feasibility(plate, FQM::parameters::corner_target_map(user)).status ==
              Status::INVALID_PARAMETER));
  for(Status s : {Status::OK, Status::Q_NOT_INTEGRAL, Status::STITCHING_FAILED})
    BOOST_TEST(std::string(FQM::status_name(s)) != "UNKNOWN");
}

// The real meshes of data/, with what a user should get (the user manual's table of real meshes).
BOOST_AUTO_TEST_CASE_TEMPLATE(cgal_data_meshes, Mesh, Mesh_types)
{
  struct Expected
  {
    const char* file;
    std::size_t loops;
    std::array<int, 3> classes; // n = 1, -1, -2 over all loops
    int twice_Q;
    Status corner, plain;
  };
  const std::vector<Expected> expected = {
    {"data/plane.off", 1, {4, 0, 0}, 0, Status::OK, Status::Q_POSITIVE},
    {"data/mesh_with_border.off", 1, {4, 0, 0}, 0, Status::OK, Status::Q_POSITIVE},
    {"data/three_peaks.off", 1, {4, 0, 0}, 0, Status::OK, Status::Q_POSITIVE},
    {"data/nefertiti.off", 1, {1, 0, 0}, 3, Status::Q_NOT_INTEGRAL, Status::Q_POSITIVE},
    {"data/blade.off", 2, {4, 4, 0}, 0, Status::SEVERAL_CORNERED_LOOPS, Status::OK},
    {"data/holes.off", 7, {0, 1, 0}, -19, Status::Q_NOT_INTEGRAL, Status::OK},
    {"data/mech-holes-shark.off", 4, {47, 29, 19}, 12, Status::Q_POSITIVE, Status::OK},
  };
  for(const auto& e : expected) {
    BOOST_TEST_CONTEXT(e.file)
    {
      Mesh m;
      BOOST_TEST_REQUIRE(CGAL::IO::read_polygon_mesh(e.file, m));
      const auto r = FQM::analyze_corner_preserving_feasibility(m);
      BOOST_TEST((r.status == e.corner), r.message);
      BOOST_TEST(r.boundary_loops.size() == e.loops);
      const auto c = corner_class_counts(r);
      BOOST_TEST(c[0] == e.classes[0]);
      BOOST_TEST(c[1] == e.classes[1]);
      BOOST_TEST(c[2] == e.classes[2]);
      BOOST_TEST(r.twice_Q == e.twice_Q);
      const auto p = FQM::analyze_plain_foliation_feasibility(m);
      BOOST_TEST((p.status == e.plain), p.message);
    }
  }
  // blade: also refused for its concave corners, and each loop has 2 convex and 2 concave corners.
  Mesh blade;
  BOOST_TEST_REQUIRE(CGAL::IO::read_polygon_mesh("data/blade.off", blade));
  const auto r = FQM::analyze_corner_preserving_feasibility(blade);
  BOOST_TEST(r.failed(Status::CONCAVE_CORNERS));
  for(const auto& loop : r.boundary_loops) BOOST_TEST(loop.corners.size() == 4u);
}

// ---------------------------------------------------------------- step 3

template <typename Mesh, typename Cover>
void check_cover(const Mesh& m, const FQM::Feasibility_report<Mesh>& r, const Cover& cover, int holes)
{
  typedef typename Cover::Mesh C;
  const C& D = cover.mesh();
  const C& S = cover.sheet();
  const std::size_t corners = r.boundary_loops[std::size_t(r.cornered_loop)].corners.size();
  const int a = int(corners / 2);

  BOOST_TEST(cover.number_of_glued_arcs() == std::size_t(a));
  BOOST_TEST(CGAL::is_valid_polygon_mesh(D));
  BOOST_TEST(CGAL::is_triangle_mesh(D));
  BOOST_TEST(euler_characteristic(S) == euler_characteristic(m)); // splits keep the topology
  BOOST_TEST(euler_characteristic(D) == 2 * euler_characteristic(m) - a);
  const std::size_t beta = number_of_border_cycles(D);
  BOOST_TEST(beta == std::size_t(a + 2 * holes));
  BOOST_TEST(cover.number_of_boundaries() == beta);
  BOOST_TEST(2 - euler_characteristic(D) - int(beta) == 0); // genus 0
  BOOST_TEST(D.number_of_faces() == 2 * S.number_of_faces());

  // Every glued edge was stitched.
  std::size_t glued_edges = 0;
  std::set<std::size_t> on_tagged;
  for(const auto& seg : cover.segments())
    if(seg.tagged) {
      glued_edges += seg.halfedges.size();
      for(auto h : seg.halfedges) {
        on_tagged.insert(std::size_t(source(h, S)));
        on_tagged.insert(std::size_t(target(h, S)));
      }
    }
  BOOST_TEST(cover.number_of_stitched_pairs() == glued_edges);
  BOOST_TEST(cover.number_of_obtuse_glued_edges() == 0u); // the refinement reached its goal

  // The sheet swap: an involution, fixing exactly the vertices of the tagged segments, mapping
  // each face to a face with the same vertices in reversed order (orientation-reversing).
  std::size_t fixed = 0;
  for(auto d : vertices(D)) {
    const auto s = cover.swap(d);
    BOOST_TEST_REQUIRE(s != C::null_vertex());
    BOOST_TEST((cover.swap(s) == d));
    BOOST_TEST((D.point(s) == D.point(d)));
    const bool is_fixed = s == d;
    fixed += is_fixed;
    BOOST_TEST(is_fixed == (on_tagged.count(std::size_t(cover.sheet_vertex(d))) == 1));
    BOOST_TEST(is_fixed == cover.is_glued(d));
    BOOST_TEST((S.point(cover.sheet_vertex(d)) == D.point(d)));
  }
  BOOST_TEST(fixed == on_tagged.size());
  BOOST_TEST(D.number_of_vertices() == 2 * S.number_of_vertices() - on_tagged.size());
  for(auto f : faces(D)) {
    const auto g = cover.swap(f);
    BOOST_TEST((g != f));
    BOOST_TEST((cover.swap(g) == f));
    std::vector<typename C::Vertex_index> vf, vg;
    for(auto v : vertices_around_face(halfedge(f, D), D)) vf.push_back(cover.swap(v));
    for(auto v : vertices_around_face(halfedge(g, D), D)) vg.push_back(v);
    std::reverse(vg.begin(), vg.end());
    BOOST_TEST_REQUIRE(vf.size() == 3u);
    const auto it = std::find(vg.begin(), vg.end(), vf[0]);
    BOOST_TEST_REQUIRE((it != vg.end()));
    std::rotate(vg.begin(), it, vg.end());
    BOOST_TEST((vf == vg));
  }

  // No two edges of D join the same pair of vertices.
  std::set<std::pair<std::size_t, std::size_t> > pairs;
  for(auto e : edges(D)) {
    std::size_t u = std::size_t(source(halfedge(e, D), D)), v = std::size_t(target(halfedge(e, D), D));
    if(u > v) std::swap(u, v);
    BOOST_TEST(pairs.insert({u, v}).second);
  }

  // Boundaries: kinds, partners, vertex maps.
  for(std::size_t i = 0; i < cover.number_of_boundaries(); ++i) {
    const auto& b = cover.boundaries()[i];
    BOOST_TEST(cover.boundaries()[b.partner].partner == i);
    BOOST_TEST(((b.partner == i) == (b.kind == Cover::Boundary_kind::UNTAGGED_SEGMENT)));
    for(auto h : b.halfedges) {
      BOOST_TEST(CGAL::is_border(h, D));
      BOOST_TEST(cover.boundary_of(source(h, D)) == int(i));
      BOOST_TEST(cover.boundary_of(cover.swap(source(h, D))) == int(b.partner));
    }
  }
  for(auto s : vertices(S)) {
    if(cover.is_glued_sheet_vertex(s)) {
      const bool corner = cover.sheet_boundary_of(s) >= 0;
      BOOST_TEST(corner == bool(CGAL::is_border(cover.cover_vertex(s, 0), D)));
    } else if(bool(CGAL::is_border(s, S))) {
      BOOST_TEST(cover.sheet_boundary_of(s) == cover.boundary_of(cover.cover_vertex(s, 0)));
    } else
      BOOST_TEST(cover.sheet_boundary_of(s) == -1);
    if(cover.input_vertex(s) != boost::graph_traits<Mesh>::null_vertex())
      BOOST_TEST((cover.sheet_vertex_of_input(cover.input_vertex(s)) == s));
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(partial_double_cover_topology, Mesh, Mesh_types)
{
  std::vector<Domain> domains = cornered_domains();
  // Coarse grids: every side a single edge, or ear triangles with both ends on glued sides.
  domains.push_back({"1x1 grid", rectangle_grid(1, 1, 1, 1), 4, 0});
  domains.push_back({"2x1 grid", rectangle_grid(2, 1, 2, 1), 4, 0});
  domains.push_back({"3x3 grid", rectangle_grid(1, 1, 3, 3), 4, 0});
  for(const Domain& d : domains)
    for(int tagging : {0, 1}) {
      BOOST_TEST_CONTEXT(d.name << ", tagging " << tagging)
      {
        const Mesh m = to_mesh<Mesh>(d.soup);
        const auto r = FQM::analyze_corner_preserving_feasibility(m);
        BOOST_TEST_REQUIRE(r.ok(), r.message);
        FQM::Partial_double_cover<Mesh> cover;
        const Status s = FQM::make_partial_double_cover(m, r, cover, FQM::parameters::tagging(tagging));
        BOOST_TEST_REQUIRE((s == Status::OK), cover.message());
        BOOST_TEST(cover.tagging() == tagging);
        check_cover(m, r, cover, d.holes);
        // Two triangles: the diagonal and the two untagged sides join glued corners.
        if(std::string(d.name) == "1x1 grid") BOOST_TEST(cover.number_of_split_chords() == 3u);
      }
    }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(partial_double_cover_of_a_concave_domain, Mesh, Mesh_types)
{
  // The L-shape, opted in for its reflex corner: 6 corners, 3 glued arcs.
  const Mesh ell = to_mesh<Mesh>(l_shape(0.2));
  const auto np = FQM::parameters::allow_concave_corners(true);
  const auto r = FQM::analyze_corner_preserving_feasibility(ell, np);
  BOOST_TEST_REQUIRE(r.ok(), r.message);
  for(int tagging : {0, 1}) {
    FQM::Partial_double_cover<Mesh> cover;
    BOOST_TEST_REQUIRE((FQM::make_partial_double_cover(ell, r, cover, FQM::parameters::tagging(np, tagging)) == Status::OK));
    check_cover(ell, r, cover, 0);
    BOOST_TEST(cover.number_of_boundaries() == 3u);
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(partial_double_cover_refusals, Mesh, Mesh_types)
{
  const Mesh plate = to_mesh<Mesh>(one_hole_plate());
  const auto r = FQM::analyze_corner_preserving_feasibility(plate);
  FQM::Partial_double_cover<Mesh> cover;
  BOOST_TEST((FQM::make_partial_double_cover(plate, r, cover, FQM::parameters::tagging(2)) == Status::INVALID_PARAMETER));
  BOOST_TEST((cover.status() == Status::INVALID_PARAMETER));

  const Mesh ell = to_mesh<Mesh>(l_shape(0.2));
  const auto refused = FQM::analyze_corner_preserving_feasibility(ell);
  BOOST_TEST((FQM::make_partial_double_cover(ell, refused, cover) == Status::CONCAVE_CORNERS));

  // Without corners (a thresholds choice), there is nothing to glue.
  const auto no_corners = FQM::analyze_corner_preserving_feasibility(plate, FQM::parameters::convex_corner_threshold(3.0));
  BOOST_TEST_REQUIRE(no_corners.ok(), no_corners.message);
  BOOST_TEST((FQM::make_partial_double_cover(plate, no_corners, cover) == Status::NO_CORNERS));
}

BOOST_AUTO_TEST_CASE(taggings_differ_and_named_parameters_combine)
{
  const Surface_mesh plate = to_mesh<Surface_mesh>(one_hole_plate());
  const auto r = FQM::analyze_corner_preserving_feasibility(plate);
  FQM::Partial_double_cover<Surface_mesh> c0, c1;
  BOOST_TEST_REQUIRE((FQM::make_partial_double_cover(plate, r, c0) == Status::OK));
  // combine(): the package's tag with a CGAL tag, in either order.
  const auto np = FQM::parameters::combine(CGAL::parameters::vertex_point_map(get(CGAL::vertex_point, plate)),
                                           FQM::parameters::tagging(1));
  BOOST_TEST_REQUIRE((FQM::make_partial_double_cover(plate, r, c1, np) == Status::OK));
  BOOST_TEST(c0.tagging() == 0);
  BOOST_TEST(c1.tagging() == 1);
  for(std::size_t j = 0; j < c0.segments().size(); ++j) BOOST_TEST(c0.segments()[j].tagged != c1.segments()[j].tagged);
}

// ---------------------------------------------------------------- step 4

BOOST_AUTO_TEST_CASE_TEMPLATE(metric_star_graphs, Mesh, Mesh_types)
{
  const Mesh plate = to_mesh<Mesh>(two_hole_plate());
  const auto r = FQM::analyze_corner_preserving_feasibility(plate);
  FQM::Partial_double_cover<Mesh> cover;
  BOOST_TEST_REQUIRE((FQM::make_partial_double_cover(plate, r, cover) == Status::OK));

  const auto star = FQM::make_metric_star_graph(cover);
  BOOST_TEST((star.status == Status::OK));
  BOOST_TEST(star.number_of_edges() == 6u); // 2 untagged sides + 2 holes x 2 sheets
  BOOST_TEST(num_vertices(star.graph) == 7u);
  BOOST_TEST(num_edges(star.graph) == 6u);
  for(std::size_t i = 0; i < 6; ++i) {
    BOOST_TEST(star.weight(i) == 1.0);
    BOOST_TEST((source(star.boundary_edges[i], star.graph) == star.center ||
                target(star.boundary_edges[i], star.graph) == star.center));
    BOOST_TEST(degree(target(star.boundary_edges[i], star.graph) == star.center ? source(star.boundary_edges[i], star.graph)
                                                                                  : target(star.boundary_edges[i], star.graph),
                      star.graph) == 1u);
  }

  // Explicit weights: swapped boundaries must share theirs.
  std::vector<double> w = {1, 2, 0.5, 0.5, 3, 3};
  const auto weighted = FQM::make_metric_star_graph(cover, FQM::parameters::boundary_weights(w));
  BOOST_TEST((weighted.status == Status::OK), weighted.message);
  for(std::size_t i = 0; i < 6; ++i) BOOST_TEST(weighted.weight(i) == w[i]);
  w[2] = 0.6;
  BOOST_TEST((FQM::make_metric_star_graph(cover, FQM::parameters::boundary_weights(w)).status == Status::INVALID_PARAMETER));
  BOOST_TEST((FQM::make_metric_star_graph(cover, FQM::parameters::boundary_weights(std::vector<double>{1, 1})).status ==
              Status::INVALID_PARAMETER));
  BOOST_TEST((FQM::make_metric_star_graph(cover, FQM::parameters::boundary_weights(std::vector<double>{1, -1, 1, 1, 1, 1})).status ==
              Status::INVALID_PARAMETER));

  // Copies own their edges: Boost's undirected edge descriptors point into their graph.
  const std::vector<double> w0 = {1, 2, 0.5, 0.5, 3, 3};
  FQM::Metric_star_graph copy;
  {
    FQM::Metric_star_graph original = FQM::make_metric_star_graph(cover, FQM::parameters::boundary_weights(w0));
    copy = original;
    FQM::Metric_star_graph moved(std::move(original));
    BOOST_TEST(moved.weight(4) == 3.0);
  }
  for(std::size_t i = 0; i < 6; ++i) BOOST_TEST(copy.weight(i) == w0[i]);

  // The plain method: one edge per input loop, nobody swapped.
  const auto plain = FQM::make_plain_metric_star_graph(FQM::analyze_plain_foliation_feasibility(plate));
  BOOST_TEST(plain.number_of_edges() == 3u);
  for(std::size_t i = 0; i < 3; ++i) BOOST_TEST(plain.partner[i] == i);
}

// The analysis does not depend on the data structure: same loops, corners, Q.
BOOST_AUTO_TEST_CASE(same_report_on_both_mesh_types)
{
  const Soup soup = two_hole_plate();
  const auto a = FQM::analyze_corner_preserving_feasibility(to_mesh<Surface_mesh>(soup));
  const Polyhedron poly = to_mesh<Polyhedron>(soup);
  const auto b = FQM::analyze_corner_preserving_feasibility(poly);
  BOOST_TEST(a.twice_Q == b.twice_Q);
  BOOST_TEST_REQUIRE(a.boundary_loops.size() == b.boundary_loops.size());
  for(std::size_t l = 0; l < a.boundary_loops.size(); ++l) {
    BOOST_TEST(a.boundary_loops[l].corners == b.boundary_loops[l].corners);
    BOOST_TEST(a.boundary_loops[l].targets == b.boundary_loops[l].targets);
    BOOST_TEST(a.boundary_loops[l].vertices.size() == b.boundary_loops[l].vertices.size());
  }
}
