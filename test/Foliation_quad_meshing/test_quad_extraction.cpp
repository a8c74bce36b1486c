// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of step 7: the quad mesh traced from the foliation, judged by mathematics (Euler
// characteristic, Gauss-Bonnet defect, valences forced by the topology) and by the independent
// checker `evaluate_quad_mesh_quality()`, never by the extraction's own report.

#define BOOST_TEST_MODULE test_quad_extraction
#include <boost/test/unit_test.hpp>

#include <CGAL/Foliation_quad_meshing/foliation_domain.h>
#include <CGAL/Foliation_quad_meshing/quad_extraction.h>
#include <CGAL/Foliation_quad_meshing/quad_mesh_quality.h>
#include <CGAL/Foliation_quad_meshing/star_weights.h>

#include "fqm_test_compare.h"
#include "fqm_test_meshes.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace FQM = CGAL::Foliation_quad_meshing;
namespace FQMP = CGAL::Foliation_quad_meshing::parameters;
using FQM::Star_point;
using fqm_test::Polyhedron;
using fqm_test::Surface_mesh;

namespace {

typedef FQM::Foliation_structure<fqm_test::Point_3> Structure;

// Plain method: feasibility, star (weights by loop order, default 1), harmonic map, step 6.
template <typename Mesh>
Structure plain_structure(const Mesh& m, const std::vector<double>& weights = std::vector<double>())
{
  const auto rep = FQM::analyze_plain_foliation_feasibility(m);
  BOOST_REQUIRE_MESSAGE(rep.ok(), rep.message);
  std::vector<double> w = weights;
  w.resize(rep.boundary_loops.size(), 1.0);
  const auto star = FQM::make_plain_metric_star_graph(rep, FQMP::boundary_weights(w));
  auto phi = get(CGAL::dynamic_vertex_property_t<Star_point>(), m);
  const auto r = FQM::compute_plain_harmonic_map(m, rep, star, phi);
  BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
  Structure fs = FQM::compute_foliation_structure(m, star, phi);
  BOOST_REQUIRE_MESSAGE(fs.ok(), fs.message);
  return fs;
}

template <typename Mesh>
struct Cover_result
{
  FQM::Partial_double_cover<Mesh> cover;
  Structure fs;
};

// Corner method: the cover with the given tagging, unit weights, step 5 and step 6.
template <typename Mesh>
// `top_weight > 0`: the weight of the untagged segment with the largest mean y
bool cover_structure(const Mesh& m, int tagging, Cover_result<Mesh>& out, double hole_weight = 1.0, double top_weight = 0)
{
  const auto rep = FQM::analyze_corner_preserving_feasibility(m);
  BOOST_REQUIRE_MESSAGE(rep.ok(), rep.message);
  if(FQM::make_partial_double_cover(m, rep, out.cover, FQMP::tagging(tagging)) != FQM::Status::OK) return false;
  typedef FQM::Partial_double_cover<Mesh> Cover;
  std::vector<double> w;
  const auto& D = out.cover.mesh();
  double ymax = -1e300;
  std::size_t top = 0;
  for(std::size_t i = 0; i < out.cover.boundaries().size(); ++i) {
    const auto& b = out.cover.boundaries()[i];
    w.push_back(b.kind == Cover::Boundary_kind::CORNER_FREE_LOOP ? hole_weight : 1.0);
    if(b.kind != Cover::Boundary_kind::UNTAGGED_SEGMENT) continue;
    double y = 0;
    for(auto h : b.halfedges) y += get(CGAL::vertex_point, D, target(h, D)).y();
    y /= double(b.halfedges.size());
    if(y > ymax) { ymax = y; top = i; }
  }
  if(top_weight > 0 && !w.empty()) w[top] = top_weight;
  const auto star = FQM::make_metric_star_graph(out.cover.boundary_partners(), FQMP::boundary_weights(w));
  BOOST_REQUIRE(star.status == FQM::Status::OK);
  std::vector<Star_point> phi(out.cover.mesh().number_of_vertices());
  const auto r = FQM::compute_cover_harmonic_map(out.cover, star, CGAL::make_property_map(phi));
  BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
  out.fs = FQM::compute_cover_foliation_structure(out.cover, star, CGAL::make_property_map(phi));
  BOOST_REQUIRE_MESSAGE(out.fs.ok(), out.fs.message);
  return true;
}

std::size_t singularities(const FQM::Quad_mesh_quality& q)
{
  std::size_t s = 0;
  for(const auto& kv : q.interior_valences)
    if(kv.first != 4) s += kv.second;
  for(const auto& kv : q.boundary_quad_counts)
    if(kv.first != 2) s += kv.second;
  return s;
}

void print(const std::string& name, const FQM::Quad_extraction_report& r, const FQM::Quad_mesh_quality& q)
{
  std::string val;
  for(const auto& kv : q.interior_valences) val += " " + std::to_string(kv.first) + ":" + std::to_string(kv.second);
  std::string bq;
  for(const auto& kv : q.boundary_quad_counts) bq += " " + std::to_string(kv.first) + ":" + std::to_string(kv.second);
  BOOST_TEST_MESSAGE(name << ": " << q.number_of_faces << " quads, valences{" << val << " }, boundary quads{" << bq
                          << " }, singularities " << singularities(q) << ", corners " << q.preserved_corners << "/"
                          << q.number_of_corners << ", SJ min " << q.min_scaled_jacobian << " mean "
                          << q.mean_scaled_jacobian << ", aspect max " << q.max_aspect_ratio << " mean "
                          << q.mean_aspect_ratio << ", distance " << q.max_distance_to_surface << " / boundary "
                          << q.max_boundary_distance << "; " << r.message << ", " << r.time_total << " s");
}

// The quality bar (user manual, "The Output Contract"), through the independent checker.
void check_quality(const std::string& name, const FQM::Quad_mesh_quality& q, double max_aspect)
{
  BOOST_CHECK_MESSAGE(q.is_structurally_valid(),
                      name << ": not structurally valid (pure " << q.pure_quads << ", manifold " << q.manifold
                           << ", components " << q.number_of_components << ", chi " << q.euler_characteristic << "/"
                           << q.input_euler_characteristic << ", loops " << q.number_of_boundary_loops << "/"
                           << q.input_number_of_boundary_loops << ", odd " << q.odd_interior_vertices << ", defect "
                           << q.interior_defect << "+" << q.boundary_defect << "/" << q.expected_defect << ", corners "
                           << q.preserved_corners << "/" << q.number_of_corners << ", inverted " << q.inverted_corners << ")");
  BOOST_CHECK_MESSAGE(q.max_aspect_ratio <= max_aspect, name << ": max aspect ratio " << q.max_aspect_ratio);
  BOOST_CHECK_MESSAGE(q.max_distance_to_surface <= 1e-6, name << ": distance to the input " << q.max_distance_to_surface);
  BOOST_CHECK_MESSAGE(q.max_boundary_distance <= 1e-6, name << ": distance to the boundary " << q.max_boundary_distance);
  auto one = q.boundary_quad_counts.find(1);
  BOOST_CHECK_MESSAGE(one == q.boundary_quad_counts.end() || one->second == 0,
                      name << ": a non-corner boundary vertex with one quad");
}

} // namespace

// Planar annulus, plain method: the trajectories are circles and rays, so the quad mesh is a
// polar grid: no singularity (Q = 0), every boundary vertex with two quads, chi 0, 2 loops.
BOOST_AUTO_TEST_CASE(annulus_plain_is_a_polar_grid)
{
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(fqm_test::annulus(0.5, 1.5, 90, 0.06));
  const Structure fs = plain_structure(m, {1.0, 1.0});
  Surface_mesh quads;
  const auto r = FQM::extract_quad_mesh(fs, quads, FQMP::target_edge_length(0.15));
  BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
  const auto q = FQM::evaluate_quad_mesh_quality(quads, m, FQM::Method::PLAIN);
  print("annulus", r, q);
  check_quality("annulus", q, 4.);
  BOOST_CHECK_EQUAL(singularities(q), 0u);
  BOOST_CHECK_EQUAL(q.euler_characteristic, 0);
  BOOST_CHECK_EQUAL(q.number_of_boundary_loops, 2u);
  BOOST_CHECK_EQUAL(q.interior_valences.size(), 1u);
  BOOST_CHECK_EQUAL(q.interior_valences.count(4), 1u);
  BOOST_CHECK_GT(q.min_scaled_jacobian, 0.9);
  // an annulus quad mesh with every interior valence 4 and every boundary vertex in two quads is
  // combinatorially a polar grid: rings of equal size, so the quad count is a multiple of the ring size
  BOOST_CHECK_EQUAL(q.number_of_faces % (q.boundary_quad_counts.at(2) / 2), 0u);
}

// Rectangle, corner method: D is an annulus whose leaves are parallel to the untagged sides, so
// the quad mesh is a regular a x b grid: no singularity, interior valence 4, the 4 corners with
// one quad. From the checker's counts (2(a + b - 2) boundary vertices with two quads, ab quads)
// a and b follow, hence the cell ratio the aspect ratio must match.
BOOST_AUTO_TEST_CASE(rectangle_corner_method_is_a_regular_grid)
{
  const double W = 3, H = 2;
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(fqm_test::rectangle_grid(W, H, 30, 20));
  for(int tagging = 0; tagging < 2; ++tagging) {
    Cover_result<Surface_mesh> c;
    BOOST_REQUIRE(cover_structure(m, tagging, c));
    Surface_mesh quads;
    const auto r = FQM::extract_corner_preserving_quad_mesh(c.cover, c.fs, quads, FQMP::target_edge_length(0.25));
    BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
    const auto q = FQM::evaluate_quad_mesh_quality(quads, m);
    const std::string name = "rectangle, tagging " + std::to_string(tagging);
    print(name, r, q);
    check_quality(name, q, 4.);
    BOOST_CHECK_EQUAL(singularities(q), 0u);
    BOOST_CHECK_EQUAL(q.preserved_corners, 4u);
    BOOST_CHECK_EQUAL(q.interior_valences.size(), 1u);
    BOOST_CHECK_GT(q.min_scaled_jacobian, 0.95);
    // a + b = boundary/2 + 2, ab = quads
    const double s = double(q.boundary_quad_counts.count(2) ? q.boundary_quad_counts.at(2) : 0) / 2 + 2;
    const double p = double(q.number_of_faces);
    const double disc = s * s - 4 * p;
    BOOST_REQUIRE_GE(disc, 0);
    const double a = 0.5 * (s + std::sqrt(disc)), b = 0.5 * (s - std::sqrt(disc));
    BOOST_CHECK_CLOSE(a, std::round(a), 1e-9);
    const double ratio = std::max((W / a) / (H / b), (H / b) / (W / a)), ratio2 = std::max((W / b) / (H / a), (H / a) / (W / b));
    const double expected = std::min(ratio, ratio2);
    BOOST_TEST_MESSAGE("  grid " << a << " x " << b << ", cell ratio " << expected);
    BOOST_CHECK_CLOSE(q.mean_aspect_ratio, expected, 5.);
    BOOST_CHECK_LE(q.max_aspect_ratio, expected * 1.1);
  }
}

namespace {

std::vector<fqm_test::Soup> one_hole_plates()
{
  const fqm_test::Soup flat = fqm_test::rectangle_with_holes(3, 2, {{1.5, 1.0, 0.45}}, 0.08);
  return {flat,
          fqm_test::mapped(flat, [](const fqm_test::Point_3& p) { return fqm_test::on_saddle(p, 0.2, 1.5, 1.0); }),
          fqm_test::mapped(flat, [](const fqm_test::Point_3& p) { return fqm_test::on_cylinder(p, 2.0); })};
}
const char* shape_names[] = {"flat", "saddle", "cylinder patch"};

template <typename Mesh>
void check_plain_and_corner(const fqm_test::Soup& soup, const std::string& name, double h, std::size_t& cases)
{
  const Mesh m = fqm_test::to_mesh<Mesh>(soup);
  {
    const Structure fs = plain_structure(m);
    Mesh quads;
    const auto r = FQM::extract_quad_mesh(fs, quads, FQMP::target_edge_length(h));
    BOOST_REQUIRE_MESSAGE(r.ok(), name << ", plain: " << r.message);
    const auto q = FQM::evaluate_quad_mesh_quality(quads, m, FQM::Method::PLAIN);
    print(name + ", plain", r, q);
    check_quality(name + ", plain", q, 4.);
    ++cases;
  }
  for(int tagging = 0; tagging < 2; ++tagging) {
    Cover_result<Mesh> c;
    if(!cover_structure(m, tagging, c)) continue;
    Mesh quads;
    const auto r = FQM::extract_corner_preserving_quad_mesh(c.cover, c.fs, quads, FQMP::target_edge_length(h));
    const std::string n = name + ", corner, tagging " + std::to_string(tagging);
    BOOST_CHECK_MESSAGE(r.ok(), n << ": " << r.message);
    if(!r.ok()) continue;
    const auto q = FQM::evaluate_quad_mesh_quality(quads, m);
    print(n, r, q);
    check_quality(n, q, 4.);
    ++cases;
  }
}

} // namespace

// A plate with one hole (flat, on a saddle, on a cylinder), both methods, both taggings.
BOOST_AUTO_TEST_CASE(plate_with_one_hole)
{
  const auto plates = one_hole_plates();
  std::size_t cases = 0;
  for(std::size_t k = 0; k < plates.size(); ++k)
    check_plain_and_corner<Surface_mesh>(plates[k], std::string("one hole, ") + shape_names[k], 0.2, cases);
  BOOST_CHECK_EQUAL(cases, 9u);
}

// A plate with two holes: two (plain) or more zeros, a critical graph with several edges.
BOOST_AUTO_TEST_CASE(plate_with_two_holes)
{
  const fqm_test::Soup flat = fqm_test::rectangle_with_holes(4, 2, {{1.0, 1.0, 0.4}, {3.0, 0.9, 0.3}}, 0.08);
  std::size_t cases = 0;
  check_plain_and_corner<Surface_mesh>(flat, "two holes, flat", 0.2, cases);
  check_plain_and_corner<Surface_mesh>(
    fqm_test::mapped(flat, [](const fqm_test::Point_3& p) { return fqm_test::on_saddle(p, 0.15, 2.0, 1.0); }),
    "two holes, saddle", 0.2, cases);
  BOOST_CHECK_EQUAL(cases, 6u);
}

// Polyhedron_3 as input and output: the same checks.
BOOST_AUTO_TEST_CASE(polyhedron_input_and_output)
{
  std::size_t cases = 0;
  check_plain_and_corner<Polyhedron>(one_hole_plates()[1], "one hole, saddle, Polyhedron_3", 0.2, cases);
  BOOST_CHECK_EQUAL(cases, 3u);
  // Surface_mesh structure, Polyhedron_3 output
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(one_hole_plates()[0]);
  const Structure fs = plain_structure(m);
  Polyhedron quads;
  const auto r = FQM::extract_quad_mesh(fs, quads, FQMP::target_edge_length(0.2));
  BOOST_REQUIRE(r.ok());
  const auto q = FQM::evaluate_quad_mesh_quality(quads, m, FQM::Method::PLAIN);
  check_quality("Surface_mesh to Polyhedron_3", q, 4.);
}

// Same input, same output; the target number of quads is approached; bad parameters refused.
BOOST_AUTO_TEST_CASE(determinism_and_parameters)
{
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(one_hole_plates()[0]);
  Cover_result<Surface_mesh> c;
  BOOST_REQUIRE(cover_structure(m, 0, c));
  Surface_mesh a, b;
  const auto ra = FQM::extract_corner_preserving_quad_mesh(c.cover, c.fs, a, FQMP::number_of_quads(300));
  const auto rb = FQM::extract_corner_preserving_quad_mesh(c.cover, c.fs, b, FQMP::number_of_quads(300));
  BOOST_REQUIRE(ra.ok() && rb.ok());
  BOOST_REQUIRE_EQUAL(a.number_of_vertices(), b.number_of_vertices());
  BOOST_REQUIRE_EQUAL(a.number_of_faces(), b.number_of_faces());
  for(auto v : vertices(a)) BOOST_CHECK(a.point(v) == b.point(v));
  for(auto f : faces(a)) {
    auto ha = halfedge(f, a), hb = halfedge(f, b);
    for(int k = 0; k < 4; ++k, ha = next(ha, a), hb = next(hb, b)) BOOST_CHECK(target(ha, a) == target(hb, b));
  }
  BOOST_TEST_MESSAGE("number_of_quads(300): " << a.number_of_faces() << " quads");
  BOOST_CHECK_GT(a.number_of_faces(), 150u);
  BOOST_CHECK_LT(a.number_of_faces(), 600u);
  // default target edge length
  Surface_mesh d;
  BOOST_CHECK(FQM::extract_corner_preserving_quad_mesh(c.cover, c.fs, d).ok());
  BOOST_CHECK_GT(d.number_of_faces(), 0u);
  // parameters out of range
  Surface_mesh e;
  BOOST_CHECK(FQM::extract_quad_mesh(c.fs, e, FQMP::merge_threshold(1.5)).status == FQM::Status::INVALID_PARAMETER);
  BOOST_CHECK(FQM::extract_quad_mesh(c.fs, e, FQMP::target_edge_length(-1.)).status == FQM::Status::INVALID_PARAMETER);
  BOOST_CHECK_EQUAL(e.number_of_faces(), 0u);
  // a structure that is not valid
  Structure bad;
  BOOST_CHECK(FQM::extract_quad_mesh(bad, e).status == FQM::Status::INVALID_FOLIATION);
}

// A saddle of the height (the Strebel configuration would be a dumbbell): the leaf space is not
// the star, two cylinders are bridges between the saddle level and the centre, with equal
// column totals on both sides and a twist. A simple saddle is a double zero: one valence-8 vertex.
BOOST_AUTO_TEST_CASE(bridges_between_critical_levels)
{
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(
    fqm_test::rectangle_with_holes(4, 2, {{1.0, 1.0, 0.35}, {3.0, 1.1, 0.45}}, 0.06));
  const Structure fs = plain_structure(m, {3.0, 0.2, 0.2});
  BOOST_REQUIRE_EQUAL(fs.saddle_levels.size(), 1u);
  std::size_t bridges = 0, double_zeros = 0;
  for(const auto& C : fs.cylinders) bridges += !C.upper_edges.empty();
  for(const auto& z : fs.zeros) double_zeros += (z.order == 2);
  BOOST_REQUIRE_GT(bridges, 0u);
  Surface_mesh quads;
  const auto r = FQM::extract_quad_mesh(fs, quads, FQMP::target_edge_length(0.15));
  BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
  const auto q = FQM::evaluate_quad_mesh_quality(quads, m, FQM::Method::PLAIN);
  print("bridges", r, q);
  check_quality("bridges", q, 4.);
  BOOST_CHECK_EQUAL(q.interior_valences.count(8) ? q.interior_valences.at(8) : 0u, double_zeros);
}

// Thin layers: as the outer weight decreases, the saddle level approaches the centre and the two
// bridges between them get thinner than the grid. A bridge lower than layer_merge_threshold *
// delta (0.45) gets 0 rows, its two sides becoming one row of vertices; with the merge disabled
// (threshold 0) the same structure keeps one row of slivers. Measured (thinnest bridge / delta:
// max aspect ratio merged vs one row): 0.39: 4.00 vs 5.40; 0.28: 3.62 vs 7.56; 0.14: 3.58 vs 14.2
// (one row has inverted corners there); at 0.49 and 0.58 one row is better (4.39, 3.76) and is kept.
BOOST_AUTO_TEST_CASE(thin_layers_get_no_row)
{
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(
    fqm_test::rectangle_with_holes(4, 2, {{1.0, 1.0, 0.35}, {3.0, 1.1, 0.45}}, 0.06));
  std::size_t merged_cases = 0;
  for(double w : {0.7, 0.55, 0.5, 0.45, 0.4}) {
    const Structure fs = plain_structure(m, {w, 0.2, 0.2});
    Surface_mesh merged, one_row;
    const auto r = FQM::extract_quad_mesh(fs, merged, FQMP::target_edge_length(0.15));
    const auto r1 = FQM::extract_quad_mesh(fs, one_row, FQMP::layer_merge_threshold(FQMP::target_edge_length(0.15), 0.));
    BOOST_REQUIRE_MESSAGE(r.ok() && r1.ok(), r.message << " / " << r1.message);
    BOOST_CHECK_EQUAL(r1.number_of_merged_layers, 0u);
    std::size_t thin = 0, zero_rows = 0;
    for(std::size_t c = 0; c < fs.cylinders.size(); ++c) {
      const bool bridge = !fs.cylinders[c].upper_edges.empty();
      thin += bridge && fs.cylinders[c].height() < 0.45 * r.delta;
      zero_rows += r.rows_per_cylinder[c] == 0;
      if(r.rows_per_cylinder[c] == 0) BOOST_CHECK(bridge);
      BOOST_CHECK_GE(r1.rows_per_cylinder[c], 1u);
    }
    BOOST_CHECK_EQUAL(zero_rows, thin);
    BOOST_CHECK_EQUAL(r.number_of_merged_layers, thin);
    const auto q = FQM::evaluate_quad_mesh_quality(merged, m, FQM::Method::PLAIN);
    const auto q1 = FQM::evaluate_quad_mesh_quality(one_row, m, FQM::Method::PLAIN);
    const std::string name = "thin layers, outer weight " + std::to_string(w);
    print(name, r, q);
    check_quality(name, q, thin > 0 ? 4.01 : 4.4);
    if(thin > 0) {
      ++merged_cases;
      // the merge removes the slivers of the one-row layer
      BOOST_CHECK_LT(q.max_aspect_ratio, q1.max_aspect_ratio);
      BOOST_CHECK_EQUAL(r.number_of_quads, faces(merged).size());
      BOOST_CHECK_LT(faces(merged).size(), faces(one_row).size());
    }
  }
  BOOST_CHECK_EQUAL(merged_cases, 3u);
}

// Corner method with a small weight on the hole: its region reaches the glued segments, which
// then carry zeros; each is a boundary vertex of the input with three quads (curvature -pi/2).
BOOST_AUTO_TEST_CASE(zeros_on_glued_segments)
{
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(fqm_test::rectangle_with_holes(3, 2, {{1.5, 1.0, 0.45}}, 0.07));
  std::size_t glued_total = 0;
  for(int tagging = 0; tagging < 2; ++tagging) {
    Cover_result<Surface_mesh> c;
    BOOST_REQUIRE(cover_structure(m, tagging, c, 0.3));
    std::size_t glued = 0;
    for(const auto& z : c.fs.zeros) glued += z.on_fixed_point_set;
    glued_total += glued;
    Surface_mesh quads;
    const auto r = FQM::extract_corner_preserving_quad_mesh(c.cover, c.fs, quads, FQMP::target_edge_length(0.15));
    BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
    const auto q = FQM::evaluate_quad_mesh_quality(quads, m);
    const std::string name = "glued zeros, tagging " + std::to_string(tagging);
    print(name, r, q);
    check_quality(name, q, 4.);
    BOOST_CHECK_EQUAL(q.boundary_quad_counts.count(3) ? q.boundary_quad_counts.at(3) : 0u, glued);
  }
  BOOST_CHECK_GT(glued_total, 0u);
}

// Thin layers on the partial double cover: the dumbbell configuration of the corner method (a
// hole at (2, 1.55), weights: hole 0.3, top side 6; the tagging that glues the left and right
// sides) has a saddle whose bridges are 0.20 delta high. Merged, they respect the sheet swap (the
// result is a valid quad mesh of the input) and the slivers go: max aspect ratio 8.95 vs 13.1.
BOOST_AUTO_TEST_CASE(thin_layers_on_the_cover)
{
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(fqm_test::rectangle_with_holes(4, 2, {{2.0, 1.55, 0.25}}, 0.06));
  std::size_t merged_cases = 0;
  for(int tagging = 0; tagging < 2; ++tagging) {
    Cover_result<Surface_mesh> c;
    BOOST_REQUIRE(cover_structure(m, tagging, c, 0.3, 6.0));
    Surface_mesh merged, one_row;
    const auto r = FQM::extract_corner_preserving_quad_mesh(c.cover, c.fs, merged, FQMP::target_edge_length(0.15));
    const auto r1 = FQM::extract_corner_preserving_quad_mesh(c.cover, c.fs, one_row,
                                                             FQMP::layer_merge_threshold(FQMP::target_edge_length(0.15), 0.));
    BOOST_REQUIRE_MESSAGE(r.ok() && r1.ok(), r.message << " / " << r1.message);
    const auto q = FQM::evaluate_quad_mesh_quality(merged, m);
    const auto q1 = FQM::evaluate_quad_mesh_quality(one_row, m);
    const std::string name = "thin layers on the cover, tagging " + std::to_string(tagging);
    print(name, r, q);
    BOOST_CHECK(q.is_structurally_valid());
    BOOST_CHECK_EQUAL(q.preserved_corners, q.number_of_corners);
    if(r.number_of_merged_layers == 0) continue;
    ++merged_cases;
    BOOST_CHECK_LT(q.max_aspect_ratio, q1.max_aspect_ratio);
    BOOST_CHECK_LT(faces(merged).size(), faces(one_row).size());
  }
  BOOST_CHECK_EQUAL(merged_cases, 1u);
}

// The sizing field in the quantisation (user manual, "Size Control"). On a rectangle the conformal
// factor is constant, so a constant field h (a step per cylinder) is the target edge length h with
// one step for the whole surface: the same rows and columns. A field graded across it gives about
// the quads it asks for in total, the integral of 1 / s^2. On plates with a hole (flat and curved, both methods, unit weights) each cylinder has
// its own step: the quads grow where the field does when the cylinders separate small from large
// sizes, and cannot when the cylinders are symmetric across the grading. Unusable fields are refused.
BOOST_AUTO_TEST_CASE(sizing_field_in_the_quantisation)
{
  const double W = 3, H = 2;
  const Surface_mesh rect = fqm_test::to_mesh<Surface_mesh>(fqm_test::rectangle_grid(W, H, 30, 20));
  Cover_result<Surface_mesh> c;
  BOOST_REQUIRE(cover_structure(rect, 0, c));
  Surface_mesh uniform, constant, graded;
  const auto ru = FQM::extract_corner_preserving_quad_mesh(c.cover, c.fs, uniform,
                                                           FQMP::local_grid_steps(FQMP::target_edge_length(0.25), false));
  const auto rc = FQM::extract_corner_preserving_quad_mesh(c.cover, c.fs, constant,
                                                           FQMP::sizing_field([](const fqm_test::Point_3&) { return 0.25; }));
  BOOST_REQUIRE_MESSAGE(ru.ok() && rc.ok(), ru.message << " / " << rc.message);
  BOOST_CHECK(ru.rows_per_cylinder == rc.rows_per_cylinder);
  BOOST_CHECK(ru.columns_per_critical_edge == rc.columns_per_critical_edge);
  BOOST_CHECK_EQUAL(faces(uniform).size(), faces(constant).size());
  BOOST_CHECK_CLOSE(rc.target_edge_length, 0.25, 1e-6);
  // s = 0.15 on the left half, 0.3 on the right: integral of 1 / s^2 = 3 / 0.0225 + 3 / 0.09 = 166.7
  const auto step = [](const fqm_test::Point_3& p) { return p.x() < 1.5 ? 0.15 : 0.3; };
  const auto rg = FQM::extract_corner_preserving_quad_mesh(c.cover, c.fs, graded, FQMP::sizing_field(step));
  BOOST_REQUIRE_MESSAGE(rg.ok(), rg.message);
  BOOST_TEST_MESSAGE("rectangle, graded field: " << faces(graded).size() << " quads (166.7 asked), cylinders "
                                                 << rg.rows_per_cylinder.size());
  BOOST_CHECK_CLOSE(double(faces(graded).size()), 166.7, 15.);
  const auto q = FQM::evaluate_quad_mesh_quality(graded, rect);
  check_quality("rectangle, graded field", q, 4.);

  // unusable fields: refused, out left empty
  for(auto bad : {std::function<double(const fqm_test::Point_3&)>([](const fqm_test::Point_3&) { return -1.; }),
                  std::function<double(const fqm_test::Point_3&)>([](const fqm_test::Point_3& p) {
                    return p.x() > 2 ? std::numeric_limits<double>::quiet_NaN() : 0.2;
                  })}) {
    Surface_mesh out;
    const auto r = FQM::extract_corner_preserving_quad_mesh(c.cover, c.fs, out, FQMP::sizing_field(bad));
    BOOST_CHECK(r.status == FQM::Status::INVALID_PARAMETER);
    BOOST_CHECK_EQUAL(faces(out).size(), 0u);
    BOOST_TEST_MESSAGE("refused: " << r.message);
  }
  {
    Surface_mesh out;
    const auto r = FQM::extract_corner_preserving_quad_mesh(c.cover, c.fs, out,
                                                            FQMP::target_edge_length(FQMP::sizing_field(step), 0.2));
    BOOST_CHECK(r.status == FQM::Status::INVALID_PARAMETER);
  }

  // plates with a hole: s from 0.1 at x = 0 to 0.3 at x = 3 (ratio 2 between the thirds' centres)
  const auto plates = one_hole_plates();
  const auto field = [](const fqm_test::Point_3& p) { return 0.1 * (1 + 2 * p.x() / 3); };
  for(std::size_t k = 0; k < 2; ++k) {
    const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(plates[k]);
    for(int method = 0; method < 3; ++method) { // plain, corner tagging 0, corner tagging 1
      Surface_mesh even, sized;
      FQM::Quad_extraction_report re, rs;
      if(method == 0) {
        const Structure fs = plain_structure(m);
        re = FQM::extract_quad_mesh(fs, even, FQMP::target_edge_length(0.2));
        rs = FQM::extract_quad_mesh(fs, sized, FQMP::sizing_field(field));
      } else {
        Cover_result<Surface_mesh> cr;
        if(!cover_structure(m, method - 1, cr)) continue;
        re = FQM::extract_corner_preserving_quad_mesh(cr.cover, cr.fs, even, FQMP::target_edge_length(0.2));
        rs = FQM::extract_corner_preserving_quad_mesh(cr.cover, cr.fs, sized, FQMP::sizing_field(field));
      }
      const std::string name = std::string("one hole, ") + shape_names[k] + (method == 0 ? ", plain" : ", corner, tagging ") +
                               (method == 0 ? "" : std::to_string(method - 1));
      BOOST_REQUIRE_MESSAGE(re.ok() && rs.ok(), name << ": " << re.message << " / " << rs.message);
      const double ratio_even = fqm_test::mean_edge_length_in(even, 2, 3) / fqm_test::mean_edge_length_in(even, 0, 1);
      const double ratio_sized = fqm_test::mean_edge_length_in(sized, 2, 3) / fqm_test::mean_edge_length_in(sized, 0, 1);
      const auto qs = FQM::evaluate_quad_mesh_quality(sized, m, method == 0 ? FQM::Method::PLAIN : FQM::Method::CORNER_PRESERVING);
      print(name + ", sized", rs, qs);
      BOOST_TEST_MESSAGE("  right / left third mean edge: " << ratio_sized << " (target_edge_length: " << ratio_even << ")");
      BOOST_CHECK(qs.is_structurally_valid());
      BOOST_CHECK_LE(qs.max_distance_to_surface, 1e-6);
      BOOST_CHECK_LT(std::abs(ratio_even - 1), 0.1);
      // The plain method's two rings and tagging 0's cylinders are symmetric under x -> 3 - x (with
      // unit weights), so no count of theirs can grade along x; tagging 1 cuts the plate into left
      // and right cylinders.
      if(method == 2) BOOST_CHECK_GT(ratio_sized, 1.3);
      else BOOST_CHECK_LT(std::abs(ratio_sized - 1), 0.1);
    }
  }
}

namespace {

// Every field of two maps on the same vertices agrees exactly (the same arithmetic).
template <typename Mesh, typename MapA, typename MapB>
std::size_t map_differences(const Mesh& m, MapA a, MapB b)
{
  std::size_t d = 0;
  for(auto v : vertices(m)) {
    const Star_point p = get(a, v), q = get(b, v);
    if(p.is_center() != q.is_center() || (!p.is_center() && (p.edge != q.edge || p.t != q.t))) ++d;
  }
  return d;
}

// The steps on a FoliationDomain: the plain method's domain and the partial double cover give,
// step by step, exactly what the method-specific functions give, and a quad mesh that passes the
// independent checker (Gauss-Bonnet: the zero orders sum to -2 chi of the foliated surface).
template <typename Mesh>
void check_domain_steps(const Mesh& m, const std::string& name)
{
  {
    const auto rep = FQM::analyze_plain_foliation_feasibility(m);
    BOOST_REQUIRE_MESSAGE(rep.ok(), rep.message);
    const FQM::Plain_foliation_domain<Mesh> domain(m, rep);
    BOOST_CHECK(domain.status() == FQM::Status::OK);
    BOOST_CHECK_EQUAL(&domain.mesh(), &m);
    BOOST_REQUIRE_EQUAL(domain.number_of_boundaries(), rep.boundary_loops.size());
    const std::vector<std::size_t> partners = domain.boundary_partners();
    for(std::size_t i = 0; i < partners.size(); ++i) BOOST_CHECK_EQUAL(partners[i], i);

    const FQM::Star_weight_choice w = FQM::choose_star_weights(domain), w0 = FQM::choose_plain_star_weights(m, rep);
    BOOST_REQUIRE_MESSAGE(w.ok(), w.message);
    BOOST_CHECK(w.weights == w0.weights);
    BOOST_CHECK_EQUAL(w.objective, w0.objective);
    const auto star = FQM::make_metric_star_graph(domain, FQMP::boundary_weights(w.weights));
    const auto star0 = FQM::make_plain_metric_star_graph(rep, FQMP::boundary_weights(w.weights));
    BOOST_REQUIRE(star.status == FQM::Status::OK);
    BOOST_CHECK(star.partner == star0.partner);
    for(std::size_t i = 0; i < star.number_of_edges(); ++i) BOOST_CHECK_EQUAL(star.weight(i), star0.weight(i));

    auto phi = get(CGAL::dynamic_vertex_property_t<Star_point>(), m);
    auto phi0 = get(CGAL::dynamic_vertex_property_t<Star_point>(), m);
    const auto r = FQM::compute_harmonic_map(domain, star, phi);
    const auto r0 = FQM::compute_plain_harmonic_map(m, rep, star, phi0);
    BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
    BOOST_CHECK_EQUAL(r.energy, r0.energy);
    BOOST_CHECK_EQUAL(map_differences(m, phi, phi0), 0u);

    const Structure fs = FQM::compute_foliation_structure(domain, star, phi);
    const Structure fs0 = FQM::compute_foliation_structure(m, star, phi0);
    BOOST_REQUIRE_MESSAGE(fs.ok(), fs.message);
    BOOST_CHECK_EQUAL(fs.cylinders.size(), fs0.cylinders.size());
    BOOST_CHECK_EQUAL(fs.zeros.size(), fs0.zeros.size());
    const int chi = int(vertices(m).size()) - int(edges(m).size()) + int(faces(m).size());
    BOOST_CHECK_EQUAL(fs.total_order(), -2 * chi);

    Mesh quads, quads0;
    const auto x = FQM::extract_quad_mesh(domain, fs, quads, FQMP::target_edge_length(0.2));
    const auto x0 = FQM::extract_quad_mesh(fs0, quads0, FQMP::target_edge_length(0.2));
    BOOST_REQUIRE_MESSAGE(x.ok(), name << ", plain: " << x.message);
    BOOST_CHECK(fqm_test::same_mesh(quads, quads0));
    const auto q = FQM::evaluate_quad_mesh_quality(quads, m, FQM::Method::PLAIN);
    print(name + ", plain domain", x, q);
    check_quality(name + ", plain domain", q, 4.);
  }
  {
    const auto rep = FQM::analyze_corner_preserving_feasibility(m);
    BOOST_REQUIRE_MESSAGE(rep.ok(), rep.message);
    FQM::Partial_double_cover<Mesh> cover;
    BOOST_REQUIRE(FQM::make_partial_double_cover(m, rep, cover, FQMP::tagging(0)) == FQM::Status::OK);
    // (equal weights: the cover's weight search has no method-specific form to compare with)
    const auto star = FQM::make_metric_star_graph(cover);
    const auto star0 = FQM::make_metric_star_graph(cover.boundary_partners());
    BOOST_REQUIRE(star.status == FQM::Status::OK);
    BOOST_CHECK(star.partner == star0.partner);
    for(std::size_t i = 0; i < star.number_of_edges(); ++i) BOOST_CHECK_EQUAL(star.weight(i), star0.weight(i));

    const auto& D = cover.mesh();
    std::vector<Star_point> phi(D.number_of_vertices()), phi0(D.number_of_vertices()),
      sheet(cover.sheet().number_of_vertices());
    const auto r = FQM::compute_harmonic_map(cover, star, CGAL::make_property_map(phi));
    const auto r0 = FQM::compute_cover_harmonic_map(cover, star, CGAL::make_property_map(phi0));
    const auto rs = FQM::compute_one_sheet_harmonic_map(cover, star, CGAL::make_property_map(sheet));
    BOOST_REQUIRE_MESSAGE(r.ok() && rs.ok(), r.message << "; " << rs.message);
    BOOST_CHECK_EQUAL(r.energy, r0.energy);
    BOOST_CHECK_CLOSE(r.energy, 2 * rs.energy, 1e-9); // the cover's energy is twice one sheet's
    BOOST_CHECK_EQUAL(map_differences(D, CGAL::make_property_map(phi), CGAL::make_property_map(phi0)), 0u);

    const Structure fs = FQM::compute_foliation_structure(cover, star, CGAL::make_property_map(phi));
    const Structure fs0 = FQM::compute_cover_foliation_structure(cover, star, CGAL::make_property_map(phi0));
    BOOST_REQUIRE_MESSAGE(fs.ok(), fs.message);
    BOOST_CHECK_EQUAL(fs.cylinders.size(), fs0.cylinders.size());
    BOOST_CHECK_EQUAL(fs.zeros.size(), fs0.zeros.size());
    const int chi_D = int(D.number_of_vertices()) - int(D.number_of_edges()) + int(D.number_of_faces());
    BOOST_CHECK_EQUAL(fs.total_order(), -2 * chi_D);

    Mesh quads, quads0;
    const auto x = FQM::extract_quad_mesh(cover, fs, quads, FQMP::target_edge_length(0.2));
    const auto x0 = FQM::extract_corner_preserving_quad_mesh(cover, fs0, quads0, FQMP::target_edge_length(0.2));
    BOOST_REQUIRE_MESSAGE(x.ok(), name << ", cover: " << x.message);
    BOOST_CHECK(fqm_test::same_mesh(quads, quads0));
    const auto q = FQM::evaluate_quad_mesh_quality(quads, m);
    print(name + ", cover domain", x, q);
    check_quality(name + ", cover domain", q, 4.);
    BOOST_CHECK_EQUAL(q.preserved_corners, q.number_of_corners);
  }
}

} // namespace

// One function per step on both models of FoliationDomain, on a curved plate with two holes
// (three loops: the weight search is not trivial), input on Surface_mesh and on Polyhedron_3.
BOOST_AUTO_TEST_CASE(foliation_domain_steps_match_the_method_specific_forms)
{
  const fqm_test::Soup saddle = fqm_test::mapped(
    fqm_test::rectangle_with_holes(4, 2, {{1.0, 1.0, 0.4}, {3.0, 0.9, 0.3}}, 0.08),
    [](const fqm_test::Point_3& p) { return fqm_test::on_saddle(p, 0.15, 2.0, 1.0); });
  check_domain_steps(fqm_test::to_mesh<Surface_mesh>(saddle), "two holes, saddle, Surface_mesh");
  check_domain_steps(fqm_test::to_mesh<Polyhedron>(saddle), "two holes, saddle, Polyhedron_3");
}
