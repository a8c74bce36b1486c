// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of reflex corners (issue 11): the metric tree target, the estimator of the singular
// coefficient c1 at a reflex corner, the choice of the tree's lengths by superposition, and the
// harmonic map into the tree, checked against mathematics on rectilinear domains (L, T, U,
// staircase), flat and bent isometrically onto a cylinder, on both mesh types.

#define BOOST_TEST_MODULE test_reflex_corners
#include <boost/test/unit_test.hpp>

#include <CGAL/corner_preserving_foliation_quad_mesh.h>
#include <CGAL/Foliation_quad_meshing/quad_extraction.h>
#include <CGAL/Foliation_quad_meshing/quad_mesh_quality.h>
#include <CGAL/Foliation_quad_meshing/quadratic_differential.h>
#include <CGAL/Foliation_quad_meshing/tree_valued_harmonic_map.h>

#include "fqm_test_meshes.h"

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace FQM = CGAL::Foliation_quad_meshing;
namespace FQMP = CGAL::Foliation_quad_meshing::parameters;

namespace {

// A rectilinear domain: the union of the unit cells (i, j) of `cells`, each split into k x k
// squares of two right triangles (alternating diagonals).
fqm_test::Soup cell_domain(const std::vector<std::pair<int, int> >& cells, int k)
{
  fqm_test::Soup s;
  std::map<std::pair<int, int>, std::size_t> id;
  auto vertex = [&](int x, int y) {
    const auto key = std::make_pair(x, y);
    auto it = id.find(key);
    if(it != id.end()) return it->second;
    s.points.emplace_back(double(x) / k, double(y) / k, 0.);
    id[key] = s.points.size() - 1;
    return s.points.size() - 1;
  };
  for(const auto& c : cells)
    for(int j = 0; j < k; ++j)
      for(int i = 0; i < k; ++i) {
        const int x = c.first * k + i, y = c.second * k + j;
        const std::size_t a = vertex(x, y), b = vertex(x + 1, y), cc = vertex(x + 1, y + 1), d = vertex(x, y + 1);
        if((x + y) % 2 == 0) { s.faces.push_back({a, b, cc}); s.faces.push_back({a, cc, d}); }
        else { s.faces.push_back({a, b, d}); s.faces.push_back({b, cc, d}); }
      }
  return s;
}

// The cells of a w x h rectangle without the cells of `holes`.
std::vector<std::pair<int, int> > frame_cells(int w, int h, const std::vector<std::pair<int, int> >& holes)
{
  std::vector<std::pair<int, int> > cells;
  for(int j = 0; j < h; ++j)
    for(int i = 0; i < w; ++i)
      if(std::find(holes.begin(), holes.end(), std::make_pair(i, j)) == holes.end()) cells.emplace_back(i, j);
  return cells;
}

struct Shape
{
  std::string name;
  std::vector<std::pair<int, int> > cells;
  std::size_t nodes, edges;          // of the expected tree
  std::size_t reflex;                // reflex corners
  std::vector<double> edge_lengths;  // sorted
};

std::vector<Shape> shapes()
{
  return {
    {"L", {{0, 0}, {1, 0}, {0, 1}}, 3, 2, 1, {1, 1}},
    {"T", {{1, 0}, {1, 1}, {0, 2}, {1, 2}, {2, 2}}, 3, 2, 2, {1, 2}},
    {"T with an off-centre stem", {{1, 0}, {1, 1}, {0, 2}, {1, 2}, {2, 2}, {3, 2}}, 3, 2, 2, {1, 2}},
    {"U", {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {2, 1}}, 4, 3, 2, {1, 1, 1}},
    {"staircase", {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {0, 2}}, 4, 3, 2, {1, 1, 1}},
    // several cornered loops: the cover has genus k - 1, the leaf space k - 1 cycles (the
    // strips left and right of a hole join its bottom node to its top node)
    {"frame", frame_cells(3, 3, {{1, 1}}), 4, 4, 4, {1, 1, 1, 1}},
    {"plate with an off-centre hole", frame_cells(4, 3, {{1, 1}}), 4, 4, 4, {1, 1, 1, 1}},
    {"plate with a tall hole", frame_cells(3, 4, {{1, 1}, {1, 2}}), 4, 4, 4, {1, 1, 2, 2}},
    {"plate with two holes", frame_cells(5, 3, {{1, 1}, {3, 1}}), 4, 5, 8, {1, 1, 1, 1, 1}},
  };
}

template <typename Mesh>
struct Setup
{
  Mesh mesh;
  FQM::Feasibility_report<Mesh> report;
  FQM::Partial_double_cover<Mesh> cover;
};

// Builds the cover whose untagged segments are all horizontal (endpoints of equal y; the
// bendings used here keep y), among the 2^k taggings of k cornered loops.
template <typename Mesh>
void build(const fqm_test::Soup& soup, Setup<Mesh>& s, bool horizontal_untagged = true)
{
  s.mesh = fqm_test::to_mesh<Mesh>(soup);
  s.report = FQM::analyze_corner_preserving_feasibility(s.mesh, FQMP::allow_concave_corners(true));
  BOOST_REQUIRE_MESSAGE(s.report.ok(), s.report.message);
  for(int tagging = 0; tagging < (1 << s.report.number_of_cornered_loops); ++tagging) {
    const FQM::Status st = FQM::make_partial_double_cover(s.mesh, s.report, s.cover, FQMP::tagging(tagging));
    BOOST_REQUIRE_MESSAGE(st == FQM::Status::OK, s.cover.message());
    const auto& S = s.cover.sheet();
    bool all = true;
    for(const auto& seg : s.cover.segments()) {
      if(seg.tagged) continue;
      const auto h = seg.halfedges.front();
      const bool horizontal = std::abs(S.point(source(h, S)).y() - S.point(target(h, S)).y()) < 1e-12;
      all = all && horizontal == horizontal_untagged;
    }
    if(all) return;
  }
  BOOST_FAIL("no tagging with the requested untagged direction");
}

// the unbent y of a sheet vertex: y is kept by the bending used here
template <typename Cover>
double y_of(const Cover& c, std::size_t i)
{
  typedef typename Cover::Vertex V;
  return c.sheet().point(V(typename V::size_type(i))).y();
}

// A bending of the plane onto a cylinder of radius R around the y axis direction: isometric,
// keeps y, and keeps every grid triangle a right triangle.
fqm_test::Soup bent(const fqm_test::Soup& s, double R)
{
  return fqm_test::mapped(s, [R](const fqm_test::Point_3& p) { return fqm_test::on_cylinder(p, R); });
}

// A shape projected onto a sphere of radius 4 (surface 0), a saddle z = 0.15 (x^2 - y^2)
// (surface 1), or a wavy sheet z = 0.12 sin(2x) sin(2y) (surface 2), centred at (1, 1), or for the
// plates with holes 0.3 off their centre in x and y (not symmetric about it).
fqm_test::Soup curved(const Shape& shape, int surface)
{
  double cx = 1, cy = 1;
  if(shape.edges >= shape.nodes) {
    int w = 0, h = 0;
    for(const auto& c : shape.cells) { w = std::max(w, c.first + 1); h = std::max(h, c.second + 1); }
    cx = 0.5 * w + 0.3;
    cy = 0.5 * h + 0.3;
  }
  return fqm_test::mapped(cell_domain(shape.cells, 8), [surface, cx, cy](const fqm_test::Point_3& p) {
    if(surface == 2)
      return fqm_test::Point_3(p.x(), p.y(), 0.12 * std::sin(2 * (p.x() - cx)) * std::sin(2 * (p.y() - cy)));
    return surface == 0 ? fqm_test::on_sphere(p, 4., cx, cy) : fqm_test::on_saddle(p, 0.15, cx, cy);
  });
}

} // namespace

// The estimator, on the flat L (0,0) (2,0) (2,1) (1,1) (1,2) (0,2), vertical sides tagged:
// u = 1 - y (values 1, 0, -1 on the bottom, reflex and top segments) has c1 = 0 and c2 = 1;
// end values (a, -b) give c1 = kappa (a - b) with kappa > 0 (u = phi_bottom >= 0 near the
// corner for b = 0), and c1 is linear in (a, b).
BOOST_AUTO_TEST_CASE(c1_estimator_on_the_flat_L)
{
  typedef fqm_test::Surface_mesh Mesh;
  for(int k : {4, 8, 16}) {
    Setup<Mesh> s;
    build(cell_domain({{0, 0}, {1, 0}, {0, 1}}, k), s);
    const auto& cover = s.cover;
    BOOST_REQUIRE_EQUAL(cover.number_of_boundaries(), 3u);
    // boundary index of bottom, reflex, top
    std::vector<double> level(3);
    for(std::size_t i = 0; i < cover.sheet().number_of_vertices(); ++i) {
      const int b = cover.sheet_boundary_of(typename FQM::Partial_double_cover<Mesh>::Vertex(i));
      if(b >= 0) level[std::size_t(b)] = y_of(cover, i);
    }
    auto solve = [&](double a, double b) {
      std::vector<double> h(3);
      for(std::size_t i = 0; i < 3; ++i) h[i] = level[i] == 0 ? a : (level[i] == 1 ? 0. : -b);
      FQM::internal::Sheet_height_problem H;
      H.build(cover, CGAL::parameters::default_values());
      std::vector<double> u;
      BOOST_REQUIRE(H.solve(h, u));
      const auto fits = FQM::estimate_reflex_corner_coefficients(s.report, cover, u);
      BOOST_REQUIRE_EQUAL(fits.size(), 1u);
      return fits[0];
    };
    const FQM::Reflex_corner_fit exact = solve(1, 1);
    BOOST_TEST_MESSAGE("k " << k << ": u = 1 - y: wedge " << exact.wedge_angle << ", c1 " << exact.coefficients[0] << ", c2 "
                            << exact.coefficients[1] << ", c3 " << exact.coefficients[2] << ", " << exact.number_of_samples
                            << " samples, radius " << exact.radius);
    BOOST_CHECK_CLOSE(exact.wedge_angle, 1.5 * fqm_test::pi, 1e-9);
    BOOST_CHECK_CLOSE(exact.exponents[0], 1. / 3, 1e-9);
    BOOST_CHECK_SMALL(exact.coefficients[0], 1e-10);
    BOOST_CHECK_CLOSE(exact.coefficients[1], 1., 1e-8);
    BOOST_CHECK_SMALL(exact.coefficients[2], 1e-10);
    const FQM::Reflex_corner_fit f12 = solve(1, 2), f21 = solve(2, 1), f10 = solve(1, 0);
    BOOST_TEST_MESSAGE("k " << k << ": c1(1,2) " << f12.coefficients[0] << " (relative " << f12.relative_c1 << "), c1(2,1) "
                            << f21.coefficients[0] << ", c1(1,0) " << f10.coefficients[0] << " (relative " << f10.relative_c1
                            << "), fit rms " << f12.rms_residual);
    BOOST_CHECK_LT(f12.coefficients[0], 0.);
    BOOST_CHECK_GT(f21.coefficients[0], 0.);
    BOOST_CHECK_GT(f10.coefficients[0], 0.);
    BOOST_CHECK_GT(std::abs(f12.relative_c1), 0.05);
    // linearity: c1(2,1) = -c1(1,2), c1(1,0) = c1(2,1) - c1(1,1)
    BOOST_CHECK_CLOSE(f21.coefficients[0], -f12.coefficients[0], 1e-6);
    BOOST_CHECK_CLOSE(f10.coefficients[0], f21.coefficients[0], 1e-6);
  }
}

// The tree, its lengths, the map and the reflex conditions on every shape, flat and bent, on
// both mesh types.
BOOST_AUTO_TEST_CASE_TEMPLATE(rectilinear_domains, Mesh, fqm_test::Mesh_types)
{
  const int k = 8;
  for(const Shape& shape : shapes()) {
    FQM::Metric_tree flat_tree;
    for(double R : {0., 1.5}) {
      const fqm_test::Soup soup = R > 0 ? bent(cell_domain(shape.cells, k), R) : cell_domain(shape.cells, k);
      Setup<Mesh> s;
      build(soup, s);
      const auto& cover = s.cover;
      FQM::Metric_tree tree;
      std::vector<FQM::Tree_point> map;
      const auto t0 = std::chrono::steady_clock::now();
      const FQM::Tree_harmonic_map_report r = FQM::compute_reflex_corner_foliation(s.report, cover, tree, map);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      BOOST_REQUIRE_MESSAGE(r.ok(), shape.name << ": " << r.message);
      const std::string label = shape.name + (R > 0 ? " on a cylinder" : " flat");
      BOOST_TEST_MESSAGE(label << ": " << r.message << "; " << cover.sheet().number_of_vertices() << " vertices, "
                               << r.factorizations << " factorisation, " << r.solves << " solves, " << seconds << " s");
      BOOST_CHECK_EQUAL(tree.number_of_nodes(), shape.nodes);
      BOOST_CHECK_EQUAL(tree.number_of_edges(), shape.edges);
      BOOST_CHECK_EQUAL(r.corners.size(), shape.reflex);
      BOOST_CHECK_EQUAL(r.number_of_unresolved_vertices, 0u);
      BOOST_CHECK_SMALL(r.lift_defect, 1e-12);
      std::vector<double> lengths;
      for(std::size_t e = 0; e < tree.number_of_edges(); ++e) lengths.push_back(tree.edge_length(e));
      std::sort(lengths.begin(), lengths.end());
      BOOST_REQUIRE_EQUAL(lengths.size(), shape.edge_lengths.size());
      for(std::size_t e = 0; e < lengths.size(); ++e) BOOST_CHECK_SMALL(lengths[e] - shape.edge_lengths[e], 1e-9);
      // every reflex corner's boundary is pinned at an internal node, and c1 vanishes there
      for(const auto& c : r.corners) {
        BOOST_CHECK(tree.is_pinned(c.boundary));
        BOOST_CHECK_SMALL(c.coefficients[0], 1e-9);
        BOOST_CHECK_CLOSE(std::abs(c.coefficients[1]), 1., 1e-6);
      }
      BOOST_TEST_MESSAGE(label << ": max |c1| after " << r.max_abs_c1 << ", equally spaced heights " << r.initial_max_abs_c1);
      // the map is the linear function of y: u = y - y_min or y_max - y
      double ymin = 1e300, ymax = -1e300;
      for(std::size_t i = 0; i < map.size(); ++i) { ymin = std::min(ymin, y_of(cover, i)); ymax = std::max(ymax, y_of(cover, i)); }
      double dev_up = 0, dev_down = 0;
      for(std::size_t i = 0; i < map.size(); ++i) {
        const double u = tree.height(map[i]);
        dev_up = std::max(dev_up, std::abs(u - (y_of(cover, i) - ymin)));
        dev_down = std::max(dev_down, std::abs(u - (ymax - y_of(cover, i))));
      }
      const double dev = std::min(dev_up, dev_down);
      BOOST_TEST_MESSAGE(label << ": max |u - linear(y)| " << dev << ", energy " << r.energy);
      BOOST_CHECK_SMALL(dev, 1e-9);
      // energy = area (|grad u| = 1): the cell count flat, the area of the chord triangles bent
      const double area = CGAL::Polygon_mesh_processing::area(cover.sheet());
      BOOST_CHECK_CLOSE(r.energy, area, 1e-9);
      if(R == 0) BOOST_CHECK_CLOSE(area, double(shape.cells.size()), 1e-9);
      // the one-sheet map into the returned tree gives the same tree and map
      {
        std::vector<FQM::Tree_point> map2;
        FQM::Metric_tree leaf;
        const auto r2 = FQM::compute_one_sheet_tree_harmonic_map(s.report, cover, tree, map2, leaf);
        BOOST_CHECK_MESSAGE(r2.ok(), r2.message);
        BOOST_CHECK(FQM::same_metric_tree(leaf, tree));
        BOOST_CHECK_CLOSE(r2.energy, r.energy, 1e-10);
      }
      // the cover: copied from the sheet, and solved on D
      std::vector<FQM::Tree_point> cmap, cmap_d;
      std::vector<double> ch, ch_d;
      const auto rc = FQM::compute_cover_tree_harmonic_map(cover, tree, map, cmap, ch);
      const auto rd = FQM::compute_cover_tree_harmonic_map(cover, tree, map, cmap_d, ch_d, FQMP::solve_on_one_sheet(false));
      BOOST_REQUIRE(rc.ok() && rd.ok());
      BOOST_CHECK_CLOSE(rc.energy, 2 * r.energy, 1e-10);
      BOOST_CHECK_CLOSE(rd.energy, 2 * r.energy, 1e-8);
      double sym = 0, agree = 0;
      const auto& D = cover.mesh();
      for(auto d : vertices(D)) {
        sym = std::max(sym, std::abs(ch_d[std::size_t(d)] - ch_d[std::size_t(cover.swap(d))]));
        agree = std::max(agree, std::abs(ch_d[std::size_t(d)] - ch[std::size_t(d)]));
        BOOST_CHECK_EQUAL(cmap[std::size_t(d)].edge, cmap[std::size_t(cover.swap(d))].edge);
      }
      BOOST_TEST_MESSAGE(label << ": cover energy " << rd.energy << " = 2 x " << r.energy << "; swap asymmetry " << sym
                               << ", |u_D - u_S| " << agree);
      BOOST_CHECK_SMALL(sym, 1e-9);
      BOOST_CHECK_SMALL(agree, 1e-9);
      // isometric bending: the same tree
      if(R == 0) flat_tree = tree;
      else BOOST_CHECK_MESSAGE(FQM::same_metric_tree(flat_tree, tree, 1e-8), flat_tree.describe() << " vs " << tree.describe());
    }
  }
}

// The U's tree is a star whose centre carries the pinned boundary; the staircase's a path
// with one internal node per reflex height.
BOOST_AUTO_TEST_CASE(tree_topologies)
{
  typedef fqm_test::Surface_mesh Mesh;
  for(const Shape& shape : shapes()) {
    Setup<Mesh> s;
    build(cell_domain(shape.cells, 6), s);
    FQM::Metric_tree tree;
    std::vector<FQM::Tree_point> map;
    const auto r = FQM::compute_reflex_corner_foliation(s.report, s.cover, tree, map);
    BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
    std::vector<std::size_t> degrees;
    for(std::size_t a = 0; a < tree.number_of_nodes(); ++a) degrees.push_back(tree.degree(a));
    std::sort(degrees.begin(), degrees.end());
    BOOST_TEST_MESSAGE(shape.name << ": " << tree.describe());
    const bool holes = shape.edges >= shape.nodes; // plates with holes: one cycle per hole
    const std::size_t strips = shape.edges - 2;    // between the holes' bottom and top nodes
    if(shape.name == "U") BOOST_CHECK((degrees == std::vector<std::size_t>{1, 1, 1, 3}));
    else if(shape.name == "staircase") BOOST_CHECK((degrees == std::vector<std::size_t>{1, 1, 2, 2}));
    else if(holes) BOOST_CHECK((degrees == std::vector<std::size_t>{1, 1, strips + 1, strips + 1}));
    else BOOST_CHECK((degrees == std::vector<std::size_t>{1, 1, 2}));
    BOOST_CHECK_EQUAL(tree.number_of_cycles(), s.report.number_of_cornered_loops - 1);
    std::size_t pinned = 0;
    for(std::size_t i = 0; i < s.cover.number_of_boundaries(); ++i) pinned += tree.is_pinned(i) ? 1 : 0;
    // a U's and a hole's bottom and top segments carry two reflex corners each
    BOOST_CHECK_EQUAL(pinned, shape.name == "U" ? 1u : holes ? shape.reflex / 2 : shape.reflex);
  }
}

// The other tagging of the L (horizontal sides glued): the map is the linear function of x.
BOOST_AUTO_TEST_CASE(l_shape_other_tagging)
{
  typedef fqm_test::Surface_mesh Mesh;
  Setup<Mesh> s;
  build(cell_domain({{0, 0}, {1, 0}, {0, 1}}, 8), s, false);
  FQM::Metric_tree tree;
  std::vector<FQM::Tree_point> map;
  const auto r = FQM::compute_reflex_corner_foliation(s.report, s.cover, tree, map);
  BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
  double dev_up = 0, dev_down = 0;
  typedef typename FQM::Partial_double_cover<Mesh>::Vertex V;
  for(std::size_t i = 0; i < map.size(); ++i) {
    const double x = s.cover.sheet().point(V(typename V::size_type(i))).x();
    dev_up = std::max(dev_up, std::abs(tree.height(map[i]) - x));
    dev_down = std::max(dev_down, std::abs(tree.height(map[i]) - (2 - x)));
  }
  BOOST_CHECK_SMALL(std::min(dev_up, dev_down), 1e-9);
  BOOST_CHECK_SMALL(r.max_abs_c1, 1e-9);
}

// An L with unequal arm heights (bottom arm 1, upper arm 1.7, triangles of aspect 1.7 above):
// the chosen lengths are 1 and 1.7, not the equally spaced ones.
BOOST_AUTO_TEST_CASE(l_with_unequal_arms)
{
  typedef fqm_test::Surface_mesh Mesh;
  fqm_test::Soup soup = cell_domain({{0, 0}, {1, 0}, {2, 0}, {0, 1}}, 8);
  for(auto& p : soup.points)
    if(p.y() > 1) p = fqm_test::Point_3(p.x(), 1 + 1.7 * (p.y() - 1), 0);
  Setup<Mesh> s;
  build(soup, s);
  FQM::Metric_tree tree;
  std::vector<FQM::Tree_point> map;
  const auto r = FQM::compute_reflex_corner_foliation(s.report, s.cover, tree, map);
  BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
  BOOST_TEST_MESSAGE("L with arms 1 and 1.7: " << r.message);
  BOOST_CHECK_EQUAL(tree.number_of_edges(), 2u);
  BOOST_CHECK_SMALL(r.max_abs_c1, 1e-9);
  std::vector<double> lengths{tree.edge_length(0), tree.edge_length(1)};
  std::sort(lengths.begin(), lengths.end());
  BOOST_CHECK_SMALL(lengths[0] - 1., 1e-8);
  BOOST_CHECK_SMALL(lengths[1] - 1.7, 1e-8);
}

// Inputs outside the supported class are refused with a message.
BOOST_AUTO_TEST_CASE(holes_are_refused)
{
  typedef fqm_test::Surface_mesh Mesh;
  Setup<Mesh> s;
  s.mesh = fqm_test::to_mesh<Mesh>(fqm_test::rectangle_with_holes(4, 2, {{2.0, 1.0, 0.4}}, 0.2));
  s.report = FQM::analyze_corner_preserving_feasibility(s.mesh, FQMP::allow_concave_corners(true));
  BOOST_REQUIRE(s.report.ok());
  BOOST_REQUIRE(FQM::make_partial_double_cover(s.mesh, s.report, s.cover, FQMP::tagging(0)) == FQM::Status::OK);
  FQM::Metric_tree tree;
  std::vector<FQM::Tree_point> map;
  const auto r = FQM::compute_reflex_corner_foliation(s.report, s.cover, tree, map);
  BOOST_CHECK(r.status == FQM::Status::INVALID_PARAMETER);
  BOOST_TEST_MESSAGE(r.message);
}
// Step 6 on a tree with a pinned node: the pinned boundary is a critical leaf, the reflex corner
// a boundary zero of order 4 (two critical leaves besides the boundary edges), the cylinders the
// regions between critical levels. On the L: two cylinders of height 1 (below and above y = 1),
// circumferences 4 and 2 on D, the critical leaf from (1,1) to (0,1).
BOOST_AUTO_TEST_CASE(foliation_structure_with_pinned_boundaries)
{
  typedef fqm_test::Surface_mesh Mesh;
  struct Case { std::string name; std::vector<std::pair<int, int> > cells; std::vector<double> heights; std::size_t zeros; };
  const std::vector<Case> cases = {
    {"L", {{0, 0}, {1, 0}, {0, 1}}, {1, 1}, 1},
    {"T", {{1, 0}, {1, 1}, {0, 2}, {1, 2}, {2, 2}}, {1, 2}, 2},
    {"T with an off-centre stem", {{1, 0}, {1, 1}, {0, 2}, {1, 2}, {2, 2}, {3, 2}}, {1, 2}, 2},
    {"U", {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {2, 1}}, {1, 1, 1}, 2},
    {"staircase", {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {0, 2}}, {1, 1, 1}, 2},
  };
  for(const Case& c : cases)
    for(double R : {0., 1.5}) {
      const std::string label = c.name + (R > 0 ? " on a cylinder" : " flat");
      Setup<Mesh> s;
      build(R > 0 ? bent(cell_domain(c.cells, 8), R) : cell_domain(c.cells, 8), s);
      FQM::Metric_tree tree;
      std::vector<FQM::Tree_point> map, cmap;
      std::vector<double> ch;
      BOOST_REQUIRE(FQM::compute_reflex_corner_foliation(s.report, s.cover, tree, map).ok());
      BOOST_REQUIRE(FQM::compute_cover_tree_harmonic_map(s.cover, tree, map, cmap, ch).ok());
      const auto F = FQM::compute_cover_tree_foliation_structure(s.cover, tree, cmap);
      BOOST_REQUIRE_MESSAGE(F.ok(), label << ": " << F.message);
      BOOST_TEST_MESSAGE(label << ": " << F.message);
      BOOST_CHECK_EQUAL(F.cylinders.size(), c.heights.size());
      std::vector<double> heights;
      for(const auto& C : F.cylinders) {
        heights.push_back(C.height());
        BOOST_TEST_MESSAGE(label << ": cylinder on leg " << C.leg << ", height " << C.height() << ", circumference "
                                 << C.circumference << ", conjugate residual " << C.conjugate_residual);
        BOOST_CHECK_SMALL(C.conjugate_residual, 1e-6);
      }
      std::sort(heights.begin(), heights.end());
      for(std::size_t k = 0; k < heights.size() && k < c.heights.size(); ++k) BOOST_CHECK_SMALL(heights[k] - c.heights[k], 1e-9);
      // zeros: the reflex corners, on the boundary, order 4; total order -2 chi(D)
      BOOST_CHECK_EQUAL(F.zeros.size(), c.zeros);
      for(const auto& z : F.zeros) {
        BOOST_CHECK(z.on_boundary);
        BOOST_CHECK_EQUAL(z.order, 4);
      }
      const auto& D = s.cover.mesh();
      const int chi = int(D.number_of_vertices()) - int(D.number_of_edges()) + int(D.number_of_faces());
      BOOST_CHECK_EQUAL(F.total_order(), -2 * chi);
      BOOST_CHECK_EQUAL(F.number_of_poles, 0u);
      if(c.name == "L") {
        // the critical leaf through (0,1): every point at y = 1 with x in [0, 1], ending at the reflex corner (1,1)
        const double x01 = R > 0 ? fqm_test::on_cylinder(fqm_test::Point_3(0, 1, 0), R).x() : 0.;
        const fqm_test::Point_3 p11 = R > 0 ? fqm_test::on_cylinder(fqm_test::Point_3(1, 1, 0), R) : fqm_test::Point_3(1, 1, 0);
        std::size_t found = 0;
        for(const auto& E : F.critical_edges) {
          bool through = false, level = true;
          for(const auto& q : E.points) {
            level = level && std::abs(q.y() - 1) < 1e-12;
            through = through || (std::abs(q.x() - x01) < 1e-12 && std::abs(q.y() - 1) < 1e-12 && std::abs(q.z()) < 1e-12);
          }
          if(!through) continue;
          ++found;
          BOOST_CHECK(level);
          BOOST_CHECK(!E.closed);
          BOOST_CHECK_LT(CGAL::squared_distance(E.points.front(), p11), 1e-24);
          BOOST_CHECK_LT(CGAL::squared_distance(E.points.back(), p11), 1e-24);
          // its flat length, in the cylinders on both sides: the top cylinder's circumference, 2 (flat)
          BOOST_TEST_MESSAGE(label << ": critical leaf through (0,1): " << E.points.size() << " points, flat lengths "
                                   << E.lengths[0] << ", " << E.lengths[1]);
          if(R == 0) { BOOST_CHECK_CLOSE(E.lengths[0], 2., 1e-6); BOOST_CHECK_CLOSE(E.lengths[1], 2., 1e-6); }
        }
        BOOST_CHECK_EQUAL(found, 1u);
        if(R == 0) {
          std::vector<double> circ;
          for(const auto& C : F.cylinders) circ.push_back(C.circumference);
          std::sort(circ.begin(), circ.end());
          BOOST_CHECK_CLOSE(circ[0], 2., 1e-6);
          BOOST_CHECK_CLOSE(circ[1], 4., 1e-6);
        }
      }
    }
}

// Curved, non-developable inputs (the shapes projected onto a sphere and a saddle, not
// symmetric about the projection centre): the conditions still have a solution (one per reflex
// corner, as many unknowns), the height is no longer linear, and its leaf space is the tree of
// the flat shape with lengths near the flat ones, except the T: its two reflex corners now lie
// at different heights (1-2% of the range apart), so its tree is a path with two internal nodes
// joined by a short edge (a thin cylinder in step 6). The map is exactly the lift of the height.
BOOST_AUTO_TEST_CASE(curved_inputs)
{
  typedef fqm_test::Surface_mesh Mesh;
  for(const Shape& shape : shapes())
    for(int surface = 0; surface < 2; ++surface) {
      const fqm_test::Soup soup = curved(shape, surface);
      const std::string label = shape.name + (surface == 0 ? " on a sphere" : " on a saddle");
      Setup<Mesh> s;
      build(soup, s);
      FQM::Metric_tree tree;
      std::vector<FQM::Tree_point> map;
      const auto r = FQM::compute_reflex_corner_foliation(s.report, s.cover, tree, map);
      BOOST_REQUIRE_MESSAGE(r.ok(), label << ": " << r.message);
      double smallest_sv = r.condition_singular_values.empty() ? 0. : r.condition_singular_values.back();
      BOOST_TEST_MESSAGE(label << ": " << tree.describe() << "; max |c1| " << r.max_abs_c1 << " (equally spaced "
                               << r.initial_max_abs_c1 << "), smallest singular value " << smallest_sv << ", energy "
                               << r.energy);
      const bool split_t = shape.name[0] == 'T';
      const bool holes = shape.edges >= shape.nodes;
      if(holes) {
        // 2g more conditions than unknowns (g = k - 1 the cover's genus, user manual): exact on
        // developable plates, a least-squares residual on curved ones (measured 8e-4 - 7e-3);
        // two holes side by side may get their bottom (or top) levels 0.1% apart
        BOOST_CHECK_LT(r.max_abs_c1, 1e-2);
        BOOST_CHECK_GT(r.max_abs_c1, 1e-6);
        BOOST_CHECK_GE(tree.number_of_nodes(), shape.nodes);
        BOOST_CHECK_EQUAL(tree.number_of_cycles(), s.report.number_of_cornered_loops - 1);
        if(tree.number_of_nodes() != shape.nodes) continue;
      } else {
        BOOST_CHECK_EQUAL(tree.number_of_nodes(), shape.nodes + (split_t ? 1 : 0));
        BOOST_CHECK_EQUAL(tree.number_of_edges(), shape.edges + (split_t ? 1 : 0));
        BOOST_CHECK_SMALL(r.max_abs_c1, 1e-9);
      }
      BOOST_CHECK_EQUAL(r.number_of_unresolved_vertices, 0u);
      BOOST_CHECK_SMALL(r.lift_defect, 1e-12);
      std::vector<double> lengths;
      for(std::size_t e = 0; e < tree.number_of_edges(); ++e) lengths.push_back(tree.edge_length(e));
      std::sort(lengths.begin(), lengths.end());
      if(split_t) {
        BOOST_CHECK_LT(lengths[0], 0.05);
        lengths.erase(lengths.begin());
      }
      for(std::size_t e = 0; e < lengths.size(); ++e) BOOST_CHECK_SMALL(lengths[e] - shape.edge_lengths[e], 0.15 * shape.edge_lengths[e]);
      for(const auto& c : r.corners) BOOST_CHECK(tree.is_pinned(c.boundary));
      // step 6 on it
      std::vector<FQM::Tree_point> cmap;
      std::vector<double> ch;
      BOOST_REQUIRE(FQM::compute_cover_tree_harmonic_map(s.cover, tree, map, cmap, ch).ok());
      const auto F = FQM::compute_cover_tree_foliation_structure(s.cover, tree, cmap);
      BOOST_CHECK_MESSAGE(F.ok(), label << ": " << F.message);
      if(!F.ok()) continue;
      BOOST_TEST_MESSAGE(label << ": " << F.message);
      BOOST_CHECK_EQUAL(F.cylinders.size(), tree.number_of_edges());
      BOOST_CHECK_EQUAL(F.zeros.size(), shape.reflex);
      const auto& D = s.cover.mesh();
      const int chi = int(D.number_of_vertices()) - int(D.number_of_edges()) + int(D.number_of_faces());
      BOOST_CHECK_EQUAL(F.total_order(), -2 * chi);
      BOOST_CHECK_EQUAL(F.number_of_poles, 0u);
    }
}

// A pinned boundary is a critical edge with one side, stored with its interior halfedges.
BOOST_AUTO_TEST_CASE(pinned_boundaries_are_one_sided_critical_edges)
{
  typedef fqm_test::Surface_mesh Mesh;
  Setup<Mesh> s;
  build(cell_domain({{0, 0}, {1, 0}, {0, 1}}, 8), s);
  FQM::Metric_tree tree;
  std::vector<FQM::Tree_point> map, cmap;
  std::vector<double> ch;
  BOOST_REQUIRE(FQM::compute_reflex_corner_foliation(s.report, s.cover, tree, map).ok());
  BOOST_REQUIRE(FQM::compute_cover_tree_harmonic_map(s.cover, tree, map, cmap, ch).ok());
  const auto F = FQM::compute_cover_tree_foliation_structure(s.cover, tree, cmap);
  BOOST_REQUIRE(F.ok());
  // the one-sided critical edges are stored with the surface on their left (interior halfedges)
  std::size_t one_sided = 0;
  for(const auto& E : F.critical_edges)
    if(E.cylinders[0] == E.cylinders[1]) {
      ++one_sided;
      for(auto h : E.halfedges) {
        BOOST_CHECK(!is_border(h, F.refined_mesh));
        BOOST_CHECK(is_border(opposite(h, F.refined_mesh), F.refined_mesh));
      }
    }
  BOOST_CHECK_EQUAL(one_sided, 1u);
}

// Step 7 on the tree's foliation structure: a reflex corner gets 3 quads; the shapes give their
// exact grids (12 quads for the L at the target edge length 1/2, 48 at 1/4), flat and bent. (At
// the target edge length 1 the L's critical leaf from the reflex corner back to itself through
// (0,1) would need 2 columns on D, two quad edges between the same two vertices: the extraction
// keeps at least 4, hence 6 quads instead of 3.)
BOOST_AUTO_TEST_CASE(quads_at_reflex_corners)
{
  typedef fqm_test::Surface_mesh Mesh;
  struct Case { std::string name; std::vector<std::pair<int, int> > cells; };
  const std::vector<Case> cases = {
    {"L", {{0, 0}, {1, 0}, {0, 1}}},
    {"T", {{1, 0}, {1, 1}, {0, 2}, {1, 2}, {2, 2}}},
    {"U", {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {2, 1}}},
    {"staircase", {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {0, 2}}},
    {"frame", frame_cells(3, 3, {{1, 1}})},
    {"plate with an off-centre hole", frame_cells(4, 3, {{1, 1}})},
    {"plate with two holes", frame_cells(5, 3, {{1, 1}, {3, 1}})},
  };
  for(const Case& c : cases)
    for(double R : {0., 1.5})
      for(double h : {0.5, 0.25}) {
        const std::string label = c.name + (R > 0 ? " on a cylinder" : " flat") + ", h " + std::to_string(h);
        Setup<Mesh> s;
        build(R > 0 ? bent(cell_domain(c.cells, 8), R) : cell_domain(c.cells, 8), s);
        FQM::Metric_tree tree;
        std::vector<FQM::Tree_point> map, cmap;
        std::vector<double> ch;
        BOOST_REQUIRE(FQM::compute_reflex_corner_foliation(s.report, s.cover, tree, map).ok());
        BOOST_REQUIRE(FQM::compute_cover_tree_harmonic_map(s.cover, tree, map, cmap, ch).ok());
        const auto F = FQM::compute_cover_tree_foliation_structure(s.cover, tree, cmap);
        BOOST_REQUIRE(F.ok());
        Mesh quads;
        const auto r = FQM::extract_corner_preserving_quad_mesh(s.cover, F, quads, FQMP::target_edge_length(h));
        BOOST_TEST_MESSAGE(label << ": " << r.message);
        BOOST_CHECK_MESSAGE(r.status == FQM::Status::OK, label << ": " << r.message);
        if(r.status != FQM::Status::OK) continue;
        const auto q = FQM::evaluate_quad_mesh_quality(quads, s.mesh, FQM::Method::CORNER_PRESERVING, CGAL::parameters::default_values(),
                                                       FQMP::allow_concave_corners(true));
        BOOST_TEST_MESSAGE(label << ": " << q.number_of_faces << " quads, corners " << q.preserved_corners << "/"
                                 << q.number_of_corners << ", min scaled Jacobian " << q.min_scaled_jacobian
                                 << ", max aspect " << q.max_aspect_ratio << ", defect " << q.interior_defect << " + "
                                 << q.boundary_defect << " (expected " << q.expected_defect << ")");
        BOOST_CHECK(q.is_structurally_valid());
        BOOST_CHECK_EQUAL(q.preserved_corners, q.number_of_corners);
        BOOST_CHECK_GT(q.min_scaled_jacobian, 0.99);
        BOOST_CHECK_LT(q.max_aspect_ratio, 1.01 * (R > 0 ? 1.001 : 1.));
        const double cells_per_unit = std::round(1 / h);
        BOOST_CHECK_EQUAL(q.number_of_faces, std::size_t(c.cells.size() * cells_per_unit * cells_per_unit));
      }
}

// Step 7 on curved inputs: valid quad meshes with every corner preserved (3 quads at each reflex
// corner), the defect that of Q = 0. Not where the exact conditions put two reflex levels closer
// than a row (the T, whose two reflex corners are at heights 0.016-0.02 apart; the two holes on
// the saddle, 0.0036): step 7 then merges the thin cylinder between them (0 rows) and the reflex
// corners lose their third quad. The entry point groups such levels (tested below).
BOOST_AUTO_TEST_CASE(quads_on_curved_inputs)
{
  typedef fqm_test::Surface_mesh Mesh;
  for(const Shape& shape : shapes())
    for(int surface = 0; surface < 2; ++surface) {
      const fqm_test::Soup soup = curved(shape, surface);
      const std::string label = shape.name + (surface == 0 ? " on a sphere" : " on a saddle");
      Setup<Mesh> s;
      build(soup, s);
      FQM::Metric_tree tree;
      std::vector<FQM::Tree_point> map, cmap;
      std::vector<double> ch;
      BOOST_REQUIRE(FQM::compute_reflex_corner_foliation(s.report, s.cover, tree, map).ok());
      if(tree.number_of_nodes() != shape.nodes) continue; // split levels: see above
      BOOST_REQUIRE(FQM::compute_cover_tree_harmonic_map(s.cover, tree, map, cmap, ch).ok());
      const auto F = FQM::compute_cover_tree_foliation_structure(s.cover, tree, cmap);
      BOOST_REQUIRE(F.ok());
      Mesh quads;
      const auto r = FQM::extract_corner_preserving_quad_mesh(s.cover, F, quads, FQMP::target_edge_length(0.25));
      BOOST_CHECK_MESSAGE(r.status == FQM::Status::OK, label << ": " << r.message);
      if(r.status != FQM::Status::OK) continue;
      const auto q = FQM::evaluate_quad_mesh_quality(quads, s.mesh, FQM::Method::CORNER_PRESERVING, CGAL::parameters::default_values(),
                                                     FQMP::allow_concave_corners(true));
      BOOST_TEST_MESSAGE(label << ": " << r.message << "; corners " << q.preserved_corners << "/" << q.number_of_corners
                               << ", min scaled Jacobian " << q.min_scaled_jacobian << ", max aspect " << q.max_aspect_ratio);
      BOOST_CHECK(q.is_structurally_valid());
      BOOST_CHECK_EQUAL(q.preserved_corners, q.number_of_corners);
      BOOST_CHECK_GT(q.min_scaled_jacobian, 0.5);
      BOOST_CHECK_LT(q.max_aspect_ratio, 3.);
    }
}


// Timing and accuracy on finer L grids (16 and 32 squares per unit cell).
BOOST_AUTO_TEST_CASE(fine_l_timing)
{
  typedef fqm_test::Surface_mesh Mesh;
  for(int k : {16, 32}) {
    Setup<Mesh> s;
    build(cell_domain({{0, 0}, {1, 0}, {0, 1}}, k), s);
    FQM::Metric_tree tree;
    std::vector<FQM::Tree_point> map;
    const auto r = FQM::compute_reflex_corner_foliation(s.report, s.cover, tree, map);
    BOOST_REQUIRE(r.ok());
    double up = 0, down = 0;
    for(std::size_t i = 0; i < map.size(); ++i) {
      up = std::max(up, std::abs(tree.height(map[i]) - y_of(s.cover, i)));
      down = std::max(down, std::abs(tree.height(map[i]) - (2 - y_of(s.cover, i))));
    }
    const double dev = std::min(up, down);
    BOOST_TEST_MESSAGE("L, " << k << " x " << k << " squares per cell: " << s.cover.sheet().number_of_vertices()
                             << " vertices; max |c1| " << r.max_abs_c1 << ", max |u - linear(y)| " << dev << "; seconds: Laplacian "
                             << r.time_laplacian << ", solves " << r.time_solves << ", fits " << r.time_fits << ", tree "
                             << r.time_tree << ", total " << r.time_total);
    BOOST_CHECK_SMALL(dev, 1e-9);
    BOOST_CHECK_SMALL(r.max_abs_c1, 1e-9);
  }
}

// One row of the benchmark notes' tables (run with --log_level=message).
template <typename Result, typename Mesh>
void print_row(const std::string& label, const Result& r, const Mesh& quads)
{
  BOOST_TEST_MESSAGE("ROW | " << label << " | tagging " << r.tagging << " | " << r.number_of_quads << " quads | "
                     << r.number_of_singularities << " singular | min SJ " << r.quality.min_scaled_jacobian << " | mean SJ "
                     << r.quality.mean_scaled_jacobian << " | edge CV " << FQM::edge_length_variation(quads) << " | max aspect "
                     << r.quality.max_aspect_ratio << " | |c1| " << r.tree_harmonic_map.initial_max_abs_c1 << " -> "
                     << r.tree_harmonic_map.max_abs_c1 << " | " << r.target_graph);
}

// Every reflex corner of an entry point's result has its 3 quads, and there are as many as the shape has.
template <typename Result, typename AnyShape>
void check_reflex_corners(const Result& r, const AnyShape& shape)
{
  std::size_t reflex = 0;
  for(const auto& c : r.corners)
    if(c.target == -1) {
      ++reflex;
      BOOST_CHECK_EQUAL(c.quads, 3);
    }
  BOOST_CHECK_EQUAL(reflex, shape.reflex);
  for(const auto& c : r.tagging_candidates) BOOST_CHECK(c.metric_tree); // every tagging tried the graph, none the star
}

// The entry point on the rectilinear shapes (L, T centred and off-centre, U, staircase), flat and
// bent onto a cylinder of radius 1.5 (isometric: the same grid), on both mesh types: status OK
// with the metric-tree target, and the exact grid of size h = 1/4 (the independent checker's
// view): cells x 16 quads, no irregular vertex, every corner with its 2 - n quads (3 at each
// reflex corner), every quad a square to 1e-3.
BOOST_AUTO_TEST_CASE_TEMPLATE(entry_point_gives_exact_grids, Mesh, fqm_test::Mesh_types)
{
  for(const Shape& shape : shapes())
    for(double R : {0., 1.5}) {
      const std::string label = shape.name + (R > 0 ? " on a cylinder" : " flat");
      const Mesh m = fqm_test::to_mesh<Mesh>(R > 0 ? bent(cell_domain(shape.cells, 8), R) : cell_domain(shape.cells, 8));
      Mesh quads;
      const auto r = CGAL::corner_preserving_foliation_quad_mesh(m, quads, FQMP::target_edge_length(0.25));
      BOOST_REQUIRE_MESSAGE(r.ok(), label << ": " << FQM::status_name(r.status) << ": " << r.message);
      print_row(label, r, quads);
      BOOST_CHECK(r.reflex_corners);
      BOOST_CHECK_EQUAL(r.number_of_quads, shape.cells.size() * 16);
      BOOST_CHECK_EQUAL(r.number_of_singularities, 0u);
      BOOST_CHECK(r.all_corners_preserved);
      check_reflex_corners(r, shape);
      BOOST_CHECK_LE(r.tree_harmonic_map.max_abs_c1, 1e-9);
      BOOST_CHECK_GT(r.quality.min_scaled_jacobian, 0.999);
      BOOST_CHECK_LT(r.quality.max_aspect_ratio, R > 0 ? 1.002 : 1.001); // bent: chords of arcs across, straight along
      const auto q = FQM::evaluate_quad_mesh_quality(quads, m, FQM::Method::CORNER_PRESERVING, CGAL::parameters::default_values(),
                                                     FQMP::allow_concave_corners(true));
      BOOST_CHECK_MESSAGE(q.satisfies_output_contract(), label << ": " << q.failed_checks());
      // every edge has the grid size (flat: exactly; on the cylinder: the chord of an arc of 1/4)
      for(auto e : edges(quads)) {
        const double l = std::sqrt(CGAL::to_double(CGAL::squared_distance(get(CGAL::vertex_point, quads, source(e, quads)),
                                                                          get(CGAL::vertex_point, quads, target(e, quads)))));
        BOOST_CHECK_CLOSE(l, 0.25, R > 0 ? 0.2 : 1e-6);
      }
    }
}

// The entry point on the curved shapes (sphere, saddle, wavy sheet; not developable), both mesh types: status
// OK, every corner with its 2 - n quads, no interior singularity (Q = 0), and the bar
// (minimum scaled Jacobian >= 0.5, maximum aspect ratio <= 4). Where the exact reflex levels are
// closer than half a row (the T, two holes on the saddle) the run groups them and says so.
BOOST_AUTO_TEST_CASE_TEMPLATE(entry_point_on_curved_inputs, Mesh, fqm_test::Mesh_types)
{
  for(const Shape& shape : shapes())
    for(int surface = 0; surface < 3; ++surface) {
      const std::string label = shape.name + (surface == 0 ? " on a sphere" : surface == 1 ? " on a saddle" : " wavy");
      const Mesh m = fqm_test::to_mesh<Mesh>(curved(shape, surface));
      Mesh quads;
      const auto r = CGAL::corner_preserving_foliation_quad_mesh(m, quads, FQMP::target_edge_length(0.25));
      BOOST_CHECK_MESSAGE(r.ok(), label << ": " << FQM::status_name(r.status) << ": " << r.message);
      if(!r.ok()) continue;
      BOOST_TEST_MESSAGE("ROW | " << label << " | tagging " << r.tagging << " | " << r.number_of_quads << " quads | "
                         << r.number_of_singularities << " singular | min SJ " << r.quality.min_scaled_jacobian << " | mean SJ "
                         << r.quality.mean_scaled_jacobian << " | edge CV " << FQM::edge_length_variation(quads) << " | max aspect "
                         << r.quality.max_aspect_ratio << " | |c1| " << r.tree_harmonic_map.initial_max_abs_c1 << " -> "
                         << r.tree_harmonic_map.max_abs_c1 << " | " << r.target_graph
                         << " | " << r.tree_harmonic_map.message);
      BOOST_CHECK(r.reflex_corners);
      BOOST_CHECK(r.all_corners_preserved);
      BOOST_CHECK_EQUAL(r.number_of_singularities, 0u);
      BOOST_CHECK_GE(r.quality.min_scaled_jacobian, 0.5);
      BOOST_CHECK_LE(r.quality.max_aspect_ratio, 4.);
      check_reflex_corners(r, shape);
    }
}

// The default size on a flat L, and a configuration not served: four cornered loops (a plate with
// three rectangular holes; 2^4 taggings) are refused with a status that says why.
BOOST_AUTO_TEST_CASE(entry_point_default_size_and_unsupported_configurations)
{
  typedef fqm_test::Surface_mesh Mesh;
  typedef fqm_test::Point_2 P;
  const Mesh l = fqm_test::to_mesh<Mesh>(cell_domain({{0, 0}, {1, 0}, {0, 1}}, 8));
  Mesh quads;
  const auto r = CGAL::corner_preserving_foliation_quad_mesh(l, quads);
  BOOST_REQUIRE_MESSAGE(r.ok(), FQM::status_name(r.status) << ": " << r.message);
  BOOST_CHECK(r.all_corners_preserved);
  BOOST_CHECK_EQUAL(r.number_of_singularities, 0u);
  auto rect = [](double x) { return std::vector<P>{P(x, 0.5), P(x, 1.5), P(x + 1, 1.5), P(x + 1, 0.5)}; };
  const Mesh holed = fqm_test::to_mesh<Mesh>(fqm_test::planar_domain({P(0, 0), P(7, 0), P(7, 2), P(0, 2)},
                                                                     {rect(1), rect(3), rect(5)}, 0.2));
  Mesh out;
  const auto refused = CGAL::corner_preserving_foliation_quad_mesh(holed, out);
  BOOST_CHECK_MESSAGE(refused.status == FQM::Status::CONCAVE_CORNERS || refused.status == FQM::Status::SEVERAL_CORNERED_LOOPS,
                      FQM::status_name(refused.status));
  BOOST_CHECK_MESSAGE(refused.message.find("at most 3") != std::string::npos, refused.message);
  BOOST_CHECK(CGAL::is_empty(out));
}

namespace {

// Rectilinear parts with a round hole (a corner-free loop: Q = -2, two interior zeros besides
// the reflex corners): the outer polygon, the hole, and the number of reflex corners.
struct Holed_shape
{
  std::string name;
  std::vector<fqm_test::Point_2> outer;
  double cx, cy, r;
  std::size_t reflex;
  std::vector<std::vector<fqm_test::Point_2> > other_holes = {};
};
std::vector<Holed_shape> holed_shapes()
{
  typedef fqm_test::Point_2 P;
  return {
    {"L with a round hole", {P(0, 0), P(2, 0), P(2, 1), P(1, 1), P(1, 2), P(0, 2)}, 0.5, 0.5, 0.2, 1},
    {"T with a round hole", {P(1, 0), P(2, 0), P(2, 1), P(3, 1), P(3, 2), P(0, 2), P(0, 1), P(1, 1)}, 1.5, 1.5, 0.25, 2},
    {"U with a round hole", {P(0, 0), P(3, 0), P(3, 2), P(2, 2), P(2, 1), P(1, 1), P(1, 2), P(0, 2)}, 1.5, 0.5, 0.25, 2},
    {"staircase with a round hole", {P(0, 0), P(3, 0), P(3, 1), P(2, 1), P(2, 2), P(1, 2), P(1, 3), P(0, 3)}, 0.5, 0.5, 0.25, 2},
    // corners on two loops (the rectangular hole's four corners are reflex) and a corner-free loop
    {"plate with a rectangular and a round hole", {P(0, 0), P(4, 0), P(4, 2), P(0, 2)}, 3, 1, 0.3, 4,
     {{P(1, 0.5), P(1, 1.5), P(2, 1.5), P(2, 0.5)}}},
  };
}

fqm_test::Soup holed_soup(const Holed_shape& shape, int surface)
{
  std::vector<std::vector<fqm_test::Point_2> > holes = shape.other_holes;
  holes.push_back(fqm_test::circle(shape.cx, shape.cy, shape.r, 24));
  const fqm_test::Soup flat = fqm_test::planar_domain(shape.outer, holes, 0.1);
  if(surface == 1) return bent(flat, 1.5);
  if(surface == 2) return fqm_test::mapped(flat, [](const fqm_test::Point_3& p) { return fqm_test::on_saddle(p, 0.15, 1., 1.); });
  if(surface == 3) return fqm_test::mapped(flat, [](const fqm_test::Point_3& p) { return fqm_test::on_sphere(p, 4., 1., 1.); });
  if(surface == 4)
    return fqm_test::mapped(flat, [](const fqm_test::Point_3& p) {
      return fqm_test::Point_3(p.x(), p.y(), 0.12 * std::sin(2 * (p.x() - 1)) * std::sin(2 * (p.y() - 1)));
    });
  return flat;
}

} // namespace

// Steps 4 and 5 with a round hole, against the mathematics: c1 = 0 at every reflex corner, the
// map on D symmetric under the sheet swap (the holes' two copies exchanged), its energy on the
// mirrored Laplacian of D the reported one, the boundaries at their nodes, and the tree a tree
// whose internal nodes are the junction of the holes' legs (degree 4) and the pinned boundaries.
BOOST_AUTO_TEST_CASE(tree_map_with_a_round_hole)
{
  typedef fqm_test::Surface_mesh Mesh;
  const Holed_shape shape = holed_shapes()[0];
  for(int tagging = 0; tagging < 2; ++tagging) {
    Setup<Mesh> s;
    s.mesh = fqm_test::to_mesh<Mesh>(holed_soup(shape, 0));
    s.report = FQM::analyze_corner_preserving_feasibility(s.mesh, FQMP::allow_concave_corners(true));
    BOOST_REQUIRE(s.report.ok());
    BOOST_REQUIRE(FQM::make_partial_double_cover(s.mesh, s.report, s.cover, FQMP::tagging(tagging)) == FQM::Status::OK);
    FQM::Metric_tree tree;
    std::vector<FQM::Tree_point> map;
    const auto r = FQM::compute_reflex_corner_foliation_with_holes(s.report, s.cover, tree, map);
    BOOST_TEST_MESSAGE("tagging " << tagging << ": " << r.message);
    BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
    BOOST_CHECK(tree.is_tree());
    BOOST_CHECK_EQUAL(tree.number_of_nodes(), 6u); // junction, pinned node, two leaves, two hole copies
    std::size_t junctions = 0, pinned = 0;
    for(std::size_t a = 0; a < tree.number_of_nodes(); ++a) {
      if(tree.degree(a) == 4) ++junctions;
      if(tree.degree(a) == 2) ++pinned;
    }
    BOOST_CHECK_EQUAL(junctions, 1u);
    BOOST_CHECK_EQUAL(pinned, 1u);
    BOOST_CHECK_SMALL(r.max_abs_c1, 1e-9);
    BOOST_CHECK_GT(r.initial_max_abs_c1, 1e3 * r.max_abs_c1);
    const auto& cover = s.cover;
    // the reported legs: the holes' copies (and only they) at the junction's height plus their leg,
    // of hole_leg_length 0.5 times the hole's perimeter on D over 2 pi, the two copies alike
    double hJ = 0;
    for(std::size_t a = 0; a < tree.number_of_nodes(); ++a)
      if(tree.degree(a) == 4) hJ = tree.node_height[a];
    BOOST_REQUIRE_EQUAL(r.hole_leg_lengths.size(), cover.number_of_boundaries());
    for(std::size_t b = 0; b < cover.number_of_boundaries(); ++b) {
      const auto& B = cover.boundaries()[b];
      if(B.kind != FQM::Partial_double_cover<Mesh>::Boundary_kind::CORNER_FREE_LOOP) {
        BOOST_CHECK_EQUAL(r.hole_leg_lengths[b], 0.);
        continue;
      }
      double perimeter = 0;
      for(auto h : B.halfedges) perimeter += std::sqrt(CGAL::squared_distance(cover.mesh().point(source(h, cover.mesh())),
                                                                             cover.mesh().point(target(h, cover.mesh()))));
      BOOST_CHECK_CLOSE(r.hole_leg_lengths[b], 0.5 * perimeter / (2 * 3.14159265358979323846), 1e-9);
      BOOST_CHECK_EQUAL(r.hole_leg_lengths[b], r.hole_leg_lengths[B.partner]);
      BOOST_CHECK_CLOSE(r.boundary_heights[b], hJ + r.hole_leg_lengths[b], 1e-9);
    }
    const auto& D = cover.mesh();
    // the boundary at each node (the hole copies' nodes are leaves of their own)
    const std::size_t N = cover.number_of_boundaries();
    std::vector<std::size_t> boundary_at(tree.number_of_nodes(), N);
    for(std::size_t b = 0; b < N; ++b) boundary_at[tree.boundary_node[b]] = b;
    double asym = 0;
    std::size_t exchanged = 0, wrong_exchange = 0;
    for(auto d : vertices(D)) {
      const FQM::Tree_point p = map[std::size_t(d)], q = map[std::size_t(cover.swap(d))];
      asym = std::max(asym, std::abs(tree.height(p) - tree.height(q)));
      const int b = cover.boundary_of(d);
      if(b >= 0) BOOST_CHECK_SMALL(tree.distance(p, tree.point_at_node(tree.boundary_node[std::size_t(b)])), 1e-12);
      // the swap exchanges the holes' legs only: edges ending at partner boundaries
      if(p.edge != q.edge) {
        ++exchanged;
        const std::size_t bp = boundary_at[tree.edge_nodes[p.edge][1]], bq = boundary_at[tree.edge_nodes[q.edge][1]];
        if(bp == N || bq == N || cover.boundaries()[bp].partner != bq) ++wrong_exchange;
      }
    }
    BOOST_CHECK_SMALL(asym, 1e-12);
    BOOST_CHECK_GT(exchanged, 0u);
    BOOST_CHECK_EQUAL(wrong_exchange, 0u);
    std::size_t flips = 0;
    double E = 0;
    for(const auto& e : FQM::internal::sheet_weights(cover, CGAL::parameters::default_values(), flips))
      for(int k = 0; k < 2; ++k) {
        typedef Mesh::Vertex_index V;
        const auto a = cover.cover_vertex(V(V::size_type(e.i)), k), b = cover.cover_vertex(V(V::size_type(e.j)), k);
        const double dd = tree.distance(map[std::size_t(a)], map[std::size_t(b)]);
        E += std::max(0., e.w) * dd * dd;
      }
    BOOST_CHECK_CLOSE(E, r.energy, 1e-6);
  }
}

// The entry point on the parts with a round hole (L, T, U, staircase, a plate with a rectangular
// hole next to the round one), flat, bent onto a cylinder, on a saddle, a sphere (radius 4) and a
// wavy sheet z = 0.12 sin 2x sin 2y, on both mesh types: status OK with the tree target, the output contract, every
// corner with its 2 - n quads (3 at each reflex corner), interior defects adding up to -2Q = 4
// (two simple zeros: valence-6 vertices), c1 = 0 (least squares with the rectangular hole), min
// scaled Jacobian >= 0.5, max aspect <= 4.
BOOST_AUTO_TEST_CASE_TEMPLATE(entry_point_with_a_round_hole, Mesh, fqm_test::Mesh_types)
{
  for(const Holed_shape& shape : holed_shapes())
    for(int surface = 0; surface < 5; ++surface) {
      const char* where[] = {" flat", " on a cylinder", " on a saddle", " on a sphere", " wavy"};
      const std::string label = shape.name + where[surface];
      const Mesh m = fqm_test::to_mesh<Mesh>(holed_soup(shape, surface));
      Mesh quads;
      const auto r = CGAL::corner_preserving_foliation_quad_mesh(m, quads);
      BOOST_REQUIRE_MESSAGE(r.ok(), label << ": " << FQM::status_name(r.status) << ": " << r.message);
      print_row(label, r, quads);
      BOOST_CHECK(r.all_corners_preserved);
      check_reflex_corners(r, shape);
      // one cornered loop: as many conditions as unknowns, met exactly; with the rectangular hole two
      // more conditions than unknowns (the cover has genus 1, periods not solved): least squares
      BOOST_CHECK_LE(r.tree_harmonic_map.max_abs_c1, shape.other_holes.empty() ? 1e-9 : 0.05);
      BOOST_CHECK_GE(r.quality.min_scaled_jacobian, 0.5);
      BOOST_CHECK_LE(r.quality.max_aspect_ratio, 4.);
      const auto q = FQM::evaluate_quad_mesh_quality(quads, m, FQM::Method::CORNER_PRESERVING, CGAL::parameters::default_values(),
                                                     FQMP::allow_concave_corners(true));
      BOOST_CHECK_MESSAGE(q.satisfies_output_contract(), label << ": " << q.failed_checks());
      BOOST_CHECK_EQUAL(q.expected_defect, 4);
      BOOST_CHECK_EQUAL(q.interior_defect + q.boundary_defect, q.expected_defect);
      for(const auto& kv : q.interior_valences) BOOST_CHECK_MESSAGE(kv.first == 4 || kv.first == 6, label << ": valence " << kv.first);
      BOOST_CHECK_GE(r.number_of_singularities, 2u);
    }
}

// A second attempt the entry point adopts (here the holes' legs lengthened to one row) is taken
// by moving the run on a Surface_mesh and by running the attempt again on a Polyhedron_3, whose
// handles would not survive a move (ep_take_run()): both give the same mesh and measures.
BOOST_AUTO_TEST_CASE(adopted_second_attempt_alike_on_both_mesh_types)
{
  const std::string file = "../../examples/Foliation_quad_meshing/data/plate_with_two_holes.off";
  fqm_test::Surface_mesh sm, sm_quads;
  fqm_test::Polyhedron ph, ph_quads;
  BOOST_REQUIRE(CGAL::IO::read_polygon_mesh(file, sm) && CGAL::IO::read_polygon_mesh(file, ph));
  // (counts the stages run, per tagging)
  struct Stage_counter : FQM::Default_foliation_quad_mesh_visitor
  {
    std::map<std::pair<FQM::Stage, int>, int> runs;
    void stage_started(FQM::Stage s, int tagging) { ++runs[{s, tagging}]; }
  } stages;
  const auto a = CGAL::corner_preserving_foliation_quad_mesh(sm, sm_quads, FQMP::visitor(std::ref(stages)));
  const auto b = CGAL::corner_preserving_foliation_quad_mesh(ph, ph_quads);
  BOOST_REQUIRE_MESSAGE(a.ok() && b.ok(), a.message << " / " << b.message);
  BOOST_TEST(a.reflex_corners);
  const std::string note = "holes' legs lengthened to one row";
  BOOST_TEST(a.tree_harmonic_map.message.find(note) != std::string::npos, a.tree_harmonic_map.message);
  BOOST_TEST(b.tree_harmonic_map.message == a.tree_harmonic_map.message);
  BOOST_TEST(b.number_of_quads == a.number_of_quads);
  BOOST_TEST(b.tagging == a.tagging);
  BOOST_TEST(b.quality.min_scaled_jacobian == a.quality.min_scaled_jacobian);
  BOOST_TEST(b.quality.max_aspect_ratio == a.quality.max_aspect_ratio);
  BOOST_TEST(b.edge_length_variation == a.edge_length_variation);
  BOOST_TEST(b.tree_harmonic_map.hole_leg_lengths == a.tree_harmonic_map.hole_leg_lengths, boost::test_tools::per_element());
  auto sorted_points = [](const auto& q) {
    std::vector<std::array<double, 3> > p;
    for(auto v : vertices(q)) {
      const auto& x = get(CGAL::vertex_point, q, v);
      p.push_back({{x.x(), x.y(), x.z()}});
    }
    std::sort(p.begin(), p.end());
    return p;
  };
  BOOST_TEST((sorted_points(sm_quads) == sorted_points(ph_quads)));
  // both attempts reach the visitor, on one cover
  BOOST_TEST((stages.runs[{FQM::Stage::HARMONIC_MAP, a.tagging}]) >= 2);
  BOOST_TEST((stages.runs[{FQM::Stage::COVER, a.tagging}]) == 1);
}
