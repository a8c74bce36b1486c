// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The independent quad mesh checker, on quad meshes whose properties are known by
// construction: grids, polar grids, a triangle split into three quads, broken variants; and the
// smoothing pass on grids whose optimum is known (the regular grid).

#define BOOST_TEST_MODULE foliation_quad_meshing_quad_mesh_quality
#include <boost/test/unit_test.hpp>

#include "fqm_test_meshes.h"

#include <CGAL/Foliation_quad_meshing/quad_mesh_quality.h>
#include <CGAL/Foliation_quad_meshing/quad_mesh_smoothing.h>

namespace FQM = CGAL::Foliation_quad_meshing;
using namespace fqm_test;

namespace {

// The nx x ny quad grid of a w x h rectangle, on the same vertices as rectangle_grid().
Soup quad_rectangle(double w, double h, int nx, int ny)
{
  Soup s = rectangle_grid(w, h, nx, ny);
  s.faces.clear();
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i) {
      const std::size_t a = std::size_t(j * (nx + 1) + i);
      s.faces.push_back({a, a + 1, a + std::size_t(nx) + 2, a + std::size_t(nx) + 1});
    }
  return s;
}

// A polar grid of the annulus r1 < r < r2 (nr rings of cells, nt sectors), as quads or triangles.
Soup polar_grid(double r1, double r2, int nr, int nt, bool triangles)
{
  Soup s;
  for(int j = 0; j <= nr; ++j)
    for(int i = 0; i < nt; ++i) {
      const double r = r1 + (r2 - r1) * j / nr, a = 2 * pi * i / nt;
      s.points.emplace_back(r * std::cos(a), r * std::sin(a), 0);
    }
  auto id = [nt](int i, int j) { return std::size_t(j * nt + (i % nt)); };
  for(int j = 0; j < nr; ++j)
    for(int i = 0; i < nt; ++i) {
      if(triangles) {
        s.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        s.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      } else
        s.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return s;
}

} // namespace

typedef boost::mpl::list<std::pair<Surface_mesh, Surface_mesh>, std::pair<Polyhedron, Surface_mesh>,
                         std::pair<Surface_mesh, Polyhedron> > Pairs;

BOOST_AUTO_TEST_CASE_TEMPLATE(regular_grid_is_perfect, P, Pairs)
{
  typedef typename P::first_type Quads;
  typedef typename P::second_type Tris;
  const Quads quads = to_mesh<Quads>(quad_rectangle(2, 1, 8, 3));
  const Tris tris = to_mesh<Tris>(rectangle_grid(2, 1, 8, 3));
  const auto q = FQM::evaluate_quad_mesh_quality(quads, tris);
  BOOST_TEST(q.is_structurally_valid());
  BOOST_TEST(q.number_of_faces == 24u);
  BOOST_TEST(q.number_of_corners == 4u);
  BOOST_TEST(q.preserved_corners == 4u);
  BOOST_TEST(q.expected_defect == 0);
  BOOST_TEST(q.interior_defect == 0);
  BOOST_TEST(q.interior_valences.size() == 1u);
  BOOST_TEST(q.interior_valences.at(4) == 7u * 2u);
  BOOST_TEST(q.boundary_quad_counts.at(2) == 2u * 7u + 2u * 2u);
  BOOST_TEST(std::abs(q.min_scaled_jacobian - 1) < 1e-12);
  BOOST_TEST(std::abs(q.mean_scaled_jacobian - 1) < 1e-12);
  BOOST_TEST(std::abs(q.max_aspect_ratio - (1. / 3) / 0.25) < 1e-12); // cells 0.25 x 1/3
  BOOST_TEST(q.max_distance_to_surface < 1e-15);
  BOOST_TEST(q.max_boundary_distance < 1e-15);

  // The plain method expects two quads at every boundary vertex: the four corners have one.
  const auto plain = FQM::evaluate_quad_mesh_quality(quads, tris, FQM::Method::PLAIN);
  BOOST_TEST(plain.number_of_corners == 0u);
  BOOST_TEST(plain.boundary_quad_counts.at(1) == 4u);
  // Gauss-Bonnet holds for every quad mesh of the rectangle: -4 = -2 Q with Q = 2 chi = 2.
  BOOST_TEST(plain.interior_defect + plain.boundary_defect == plain.expected_defect);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(curved_grid, Mesh, Mesh_types)
{
  auto bend = [](const Point_3& p) { return on_cylinder(p, 0.8); };
  const Mesh quads = to_mesh<Mesh>(mapped(quad_rectangle(2, 1, 16, 6), bend));
  const Mesh tris = to_mesh<Mesh>(mapped(rectangle_grid(2, 1, 16, 6), bend));
  const auto q = FQM::evaluate_quad_mesh_quality(quads, tris);
  BOOST_TEST(q.is_structurally_valid());
  // Each quad is a planar rectangle; the nearest triangle's normal is within half a cell's bend.
  BOOST_TEST(q.min_scaled_jacobian > std::cos(0.125 / 0.8));
  BOOST_TEST(q.max_distance_to_surface < 1e-15);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(annulus_plain_method, Mesh, Mesh_types)
{
  const Mesh quads = to_mesh<Mesh>(polar_grid(0.5, 1, 4, 32, false));
  const Mesh tris = to_mesh<Mesh>(polar_grid(0.5, 1, 4, 32, true));
  const auto q = FQM::evaluate_quad_mesh_quality(quads, tris, FQM::Method::PLAIN);
  BOOST_TEST(q.is_structurally_valid());
  BOOST_TEST(q.euler_characteristic == 0);
  BOOST_TEST(q.number_of_boundary_loops == 2u);
  BOOST_TEST(q.boundary_quad_counts.at(2) == 64u);
  BOOST_TEST(q.min_scaled_jacobian > 0.99); // a polar cell's angle is pi/2 - pi/32 at most
}

BOOST_AUTO_TEST_CASE_TEMPLATE(broken_quad_meshes_are_flagged, Mesh, Mesh_types)
{
  const Mesh tris = to_mesh<Mesh>(rectangle_grid(2, 1, 8, 4));

  // An interior vertex pushed past its neighbour folds its quads.
  Soup folded = quad_rectangle(2, 1, 8, 4);
  folded.points[std::size_t(2 * 9 + 4)] = Point_3(1.6, 0.5, 0);
  const auto f = FQM::evaluate_quad_mesh_quality(to_mesh<Mesh>(folded), tris);
  BOOST_TEST(f.inverted_corners > 0u);
  BOOST_TEST(f.min_scaled_jacobian <= 0);
  BOOST_TEST(!f.is_structurally_valid());

  // A vertex lifted off the plane by 0.1.
  Soup lifted = quad_rectangle(2, 1, 8, 4);
  lifted.points[std::size_t(2 * 9 + 4)] = Point_3(1, 0.5, 0.1);
  const auto l = FQM::evaluate_quad_mesh_quality(to_mesh<Mesh>(lifted), tris);
  BOOST_TEST(std::abs(l.max_distance_to_surface - 0.1 / std::sqrt(5.)) < 1e-12);

  // Triangles are not quads.
  const auto t = FQM::evaluate_quad_mesh_quality(tris, tris);
  BOOST_TEST(!t.pure_quads);
  BOOST_TEST(!t.is_structurally_valid());
}

BOOST_AUTO_TEST_CASE_TEMPLATE(triangle_split_into_three_quads, Mesh, Mesh_types)
{
  // An equilateral triangle: corners n = 1 (curvature 2pi/3), Q = 2 - 3/2. Its three quads meet
  // at a valence-3 centre, the defect -1 that Gauss-Bonnet requires, which the method never makes.
  const double s3 = std::sqrt(3.);
  Soup tri;
  tri.points = {Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0.5, s3 / 2, 0)};
  tri.faces = {{0, 1, 2}};
  Soup quads;
  quads.points = {Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0.5, s3 / 2, 0), Point_3(0.5, 0, 0),
                  Point_3(0.75, s3 / 4, 0), Point_3(0.25, s3 / 4, 0), Point_3(0.5, s3 / 6, 0)};
  quads.faces = {{0, 3, 6, 5}, {3, 1, 4, 6}, {6, 4, 2, 5}};
  const auto q = FQM::evaluate_quad_mesh_quality(to_mesh<Mesh>(quads), to_mesh<Mesh>(tri));
  BOOST_TEST(q.expected_defect == -1);
  BOOST_TEST(q.preserved_corners == 3u);
  BOOST_TEST(q.interior_valences.at(3) == 1u);
  BOOST_TEST(q.odd_interior_vertices == 1u);
  BOOST_TEST(q.interior_defect + q.boundary_defect == q.expected_defect);
  BOOST_TEST(!q.is_structurally_valid());
  BOOST_TEST(q.inverted_corners == 0u);
  BOOST_TEST(std::abs(q.min_scaled_jacobian - std::sin(pi / 3)) < 1e-12); // 60 and 120 degree corners
}

namespace {

// x -> w (x / w)^1.6 and y -> h (y / h)^1.6: a rectangle's grid with rows and columns of uneven size.
Point_3 graded(const Point_3& p, double w, double h)
{
  return Point_3(w * std::pow(p.x() / w, 1.6), h * std::pow(p.y() / h, 1.6), p.z());
}

template <typename Mesh>
std::vector<std::vector<std::size_t> > face_vertex_indices(const Mesh& m)
{
  std::map<typename boost::graph_traits<Mesh>::vertex_descriptor, std::size_t> index;
  for(auto v : vertices(m)) index.emplace(v, index.size());
  std::vector<std::vector<std::size_t> > fv;
  for(auto f : faces(m)) {
    fv.emplace_back();
    for(auto v : vertices_around_face(halfedge(f, m), m)) fv.back().push_back(index.at(v));
  }
  return fv;
}

template <typename Mesh>
std::vector<Point_3> points_of(const Mesh& m)
{
  std::vector<Point_3> p;
  for(auto v : vertices(m)) p.push_back(get(CGAL::vertex_point, m, v));
  return p;
}

} // namespace

// A graded grid of a 2 x 1 rectangle with its interior vertices pushed off the grid: the pass
// evens the sizes and keeps the structure (same connectivity, corners untouched), every
// vertex on the rectangle, every boundary vertex on its side, no quad worse than before.
BOOST_AUTO_TEST_CASE_TEMPLATE(smoothing_evens_a_perturbed_grid, P, Pairs)
{
  typedef typename P::first_type Quads;
  typedef typename P::second_type Tris;
  const int nx = 16, ny = 8;
  Soup soup = mapped(quad_rectangle(2, 1, nx, ny), [](const Point_3& p) { return graded(p, 2, 1); });
  for(int j = 1; j < ny; ++j)
    for(int i = 1; i < nx; ++i) {
      Point_3& p = soup.points[std::size_t(j * (nx + 1) + i)];
      p = Point_3(p.x() + 0.015 * std::sin(12.9898 * i + 78.233 * j), p.y() + 0.01 * std::cos(4.1414 * i + 9.77 * j), 0);
    }
  Quads quads = to_mesh<Quads>(soup);
  const Tris tris = to_mesh<Tris>(rectangle_grid(2, 1, 10, 5));
  const auto q0 = FQM::evaluate_quad_mesh_quality(quads, tris);
  BOOST_REQUIRE(q0.is_structurally_valid());
  const auto connectivity = face_vertex_indices(quads);
  const auto before = points_of(quads);

  const FQM::Quad_mesh_smoothing_report r = FQM::smooth_quad_mesh(quads, tris);
  BOOST_TEST_MESSAGE("perturbed grid: edge CV " << r.edge_length_variation_before << " -> " << r.edge_length_variation_after
                     << ", min SJ " << r.min_scaled_jacobian_before << " -> " << r.min_scaled_jacobian_after << ", mean SJ "
                     << r.mean_scaled_jacobian_before << " -> " << r.mean_scaled_jacobian_after << ", max aspect "
                     << r.max_aspect_ratio_before << " -> " << r.max_aspect_ratio_after << ", " << r.iterations << " sweeps, "
                     << r.rejected_moves << " rejected, " << r.time << " s");
  BOOST_TEST(r.ran);
  BOOST_TEST(r.number_of_fixed_vertices == 4u); // the corners
  BOOST_TEST(r.number_of_sliding_vertices == std::size_t(2 * (nx - 1) + 2 * (ny - 1)));
  BOOST_TEST(r.number_of_free_vertices == std::size_t((nx - 1) * (ny - 1)));
  BOOST_TEST(r.edge_length_variation_after < 0.5 * r.edge_length_variation_before);
  BOOST_TEST(r.min_scaled_jacobian_after >= r.min_scaled_jacobian_before);
  BOOST_TEST(r.mean_scaled_jacobian_after > r.mean_scaled_jacobian_before);
  BOOST_TEST(r.max_aspect_ratio_after < r.max_aspect_ratio_before);
  BOOST_TEST(std::abs(r.edge_length_variation_after - FQM::edge_length_variation(quads)) < 1e-15);
  BOOST_TEST(r.max_aspect_ratio_after <= (std::max)(r.max_aspect_ratio_before, 2.) + 1e-12);

  // the structure: byte-identical connectivity, the same valences, the corners where they were
  BOOST_TEST(face_vertex_indices(quads) == connectivity);
  const auto q1 = FQM::evaluate_quad_mesh_quality(quads, tris);
  BOOST_TEST(q1.is_structurally_valid());
  BOOST_TEST(q1.interior_valences == q0.interior_valences);
  BOOST_TEST(q1.boundary_quad_counts == q0.boundary_quad_counts);
  BOOST_TEST(q1.inverted_corners == 0u);
  BOOST_TEST(std::abs(q1.min_scaled_jacobian - r.min_scaled_jacobian_after) < 1e-15);
  const auto after = points_of(quads);
  for(std::size_t c : {std::size_t(0), std::size_t(nx), std::size_t(ny * (nx + 1)), std::size_t(ny * (nx + 1) + nx)})
    BOOST_TEST(after[c] == before[c]);
  // on the rectangle, the boundary vertices on their side
  for(std::size_t k = 0; k < after.size(); ++k) {
    const Point_3& p = after[k];
    BOOST_TEST(p.z() == 0.);
    BOOST_TEST((p.x() >= 0 && p.x() <= 2 && p.y() >= 0 && p.y() <= 1));
    const int i = int(k) % (nx + 1), j = int(k) / (nx + 1);
    if(i == 0) BOOST_TEST(p.x() == 0.);
    if(i == nx) BOOST_TEST(p.x() == 2.);
    if(j == 0) BOOST_TEST(p.y() == 0.);
    if(j == ny) BOOST_TEST(p.y() == 1.);
  }
  BOOST_TEST(q1.max_boundary_distance < 1e-15);
}

// The regular grid is the optimum: nothing moves (to 1e-12), with either mesh type.
BOOST_AUTO_TEST_CASE_TEMPLATE(smoothing_keeps_a_regular_grid, P, Pairs)
{
  typedef typename P::first_type Quads;
  typedef typename P::second_type Tris;
  Quads quads = to_mesh<Quads>(quad_rectangle(2, 1, 8, 3));
  const Tris tris = to_mesh<Tris>(rectangle_grid(2, 1, 8, 3));
  const auto before = points_of(quads);
  const auto r = FQM::smooth_quad_mesh(quads, tris);
  BOOST_TEST(r.ran);
  BOOST_TEST(r.max_displacement <= 1e-12);
  const auto after = points_of(quads);
  for(std::size_t k = 0; k < after.size(); ++k) BOOST_TEST(std::sqrt(CGAL::squared_distance(after[k], before[k])) <= 1e-12);
  BOOST_TEST(std::abs(r.min_scaled_jacobian_after - 1) < 1e-12);
}

// A graded grid on a cylinder (the triangle mesh on the same vertices): the vertices move on
// the faceted surface and stay on it to 1e-9 of the diagonal, the boundary ones on its boundary.
BOOST_AUTO_TEST_CASE_TEMPLATE(smoothing_on_a_cylinder, Mesh, Mesh_types)
{
  auto bend = [](const Point_3& p) { return on_cylinder(graded(p, 2, 1), 0.8); };
  Mesh quads = to_mesh<Mesh>(mapped(quad_rectangle(2, 1, 16, 6), bend));
  const Mesh tris = to_mesh<Mesh>(mapped(rectangle_grid(2, 1, 16, 6), bend));
  const auto q0 = FQM::evaluate_quad_mesh_quality(quads, tris);
  const auto r = FQM::smooth_quad_mesh(quads, tris);
  BOOST_TEST_MESSAGE("cylinder: edge CV " << r.edge_length_variation_before << " -> " << r.edge_length_variation_after
                     << ", min SJ " << r.min_scaled_jacobian_before << " -> " << r.min_scaled_jacobian_after
                     << ", max aspect " << r.max_aspect_ratio_before << " -> " << r.max_aspect_ratio_after);
  BOOST_TEST(r.ran);
  BOOST_TEST(r.edge_length_variation_after < 0.7 * r.edge_length_variation_before);
  BOOST_TEST(r.min_scaled_jacobian_after >= 0.9);
  BOOST_TEST(r.max_distance_to_surface <= 1e-9);
  // no quad gets more elongated than the worst one before, or than aspect ratio 2
  BOOST_TEST(r.max_aspect_ratio_after <= (std::max)(r.max_aspect_ratio_before, 2.) + 1e-12);
  const auto q1 = FQM::evaluate_quad_mesh_quality(quads, tris);
  BOOST_TEST(q1.is_structurally_valid());
  BOOST_TEST(q1.interior_valences == q0.interior_valences);
  BOOST_TEST(q1.inverted_corners == 0u);
  BOOST_TEST(q1.max_distance_to_surface <= 1e-9);
  BOOST_TEST(q1.max_boundary_distance <= 1e-9);
  BOOST_TEST(q1.satisfies_output_contract());
}

// Constrained vertices and vertices of kind CORNER or ZERO stay; what is not a quad mesh is not touched.
BOOST_AUTO_TEST_CASE(smoothing_respects_constraints)
{
  const int nx = 8, ny = 4;
  Surface_mesh quads = to_mesh<Surface_mesh>(mapped(quad_rectangle(2, 1, nx, ny), [](const Point_3& p) { return graded(p, 2, 1); }));
  const Surface_mesh tris = to_mesh<Surface_mesh>(rectangle_grid(2, 1, nx, ny));
  const auto before = points_of(quads);
  std::map<Surface_mesh::Vertex_index, bool> pinned;
  std::map<Surface_mesh::Vertex_index, FQM::Quad_vertex_kind> kinds;
  for(auto v : vertices(quads)) {
    pinned[v] = std::size_t(v) == std::size_t(2 * (nx + 1) + 3);
    kinds[v] = std::size_t(v) == std::size_t(2 * (nx + 1) + 5) ? FQM::Quad_vertex_kind::ZERO
             : std::size_t(v) == 3u ? FQM::Quad_vertex_kind::CORNER : FQM::Quad_vertex_kind::REGULAR;
  }
  const auto r = FQM::smooth_quad_mesh(quads, tris,
                                       FQM::parameters::quad_vertex_kind_map(CGAL::parameters::vertex_is_constrained_map(
                                                                               boost::make_assoc_property_map(pinned)),
                                                                             boost::make_assoc_property_map(kinds)));
  BOOST_TEST(r.number_of_fixed_vertices == 4u + 3u);
  BOOST_TEST(r.max_displacement > 1e-3);
  const auto after = points_of(quads);
  for(std::size_t k : {std::size_t(2 * (nx + 1) + 3), std::size_t(2 * (nx + 1) + 5), std::size_t(3)}) BOOST_TEST(after[k] == before[k]);

  Surface_mesh triangles = tris;
  const auto t = FQM::smooth_quad_mesh(triangles, tris);
  BOOST_TEST(!t.ran);
  BOOST_TEST(points_of(triangles) == points_of(tris));
}
