// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the automatic star weights: the objective's mathematics (scale invariance, the
// closed form on an annulus), the search's guarantees (swap symmetry, never worse than equal
// weights, safe range), and the effect on the quad mesh (more even edge lengths).

#define BOOST_TEST_MODULE test_star_weights
#include <boost/test/unit_test.hpp>

#include <CGAL/corner_preserving_foliation_quad_mesh.h>
#include <CGAL/Foliation_quad_meshing/star_weights.h>

#include "fqm_test_meshes.h"

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

namespace FQM = CGAL::Foliation_quad_meshing;
namespace FQMP = CGAL::Foliation_quad_meshing::parameters;
using FQM::Star_point;
using fqm_test::Surface_mesh;

namespace {

fqm_test::Soup one_hole() { return fqm_test::rectangle_with_holes(3, 2, {{1.5, 1.0, 0.45}}, 0.08); }
fqm_test::Soup two_holes() { return fqm_test::rectangle_with_holes(4, 2, {{1.0, 1.0, 0.4}, {3.0, 0.9, 0.3}}, 0.08); }

// The plain objective for given weights.
double plain_objective(const Surface_mesh& m, const FQM::Feasibility_report<Surface_mesh>& rep, const std::vector<double>& w)
{
  const auto star = FQM::make_plain_metric_star_graph(rep, FQMP::boundary_weights(w));
  BOOST_REQUIRE(star.status == FQM::Status::OK);
  auto phi = get(CGAL::dynamic_vertex_property_t<Star_point>(), m);
  const auto r = FQM::compute_plain_harmonic_map(m, rep, star, phi);
  BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
  return FQM::evaluate_star_weight_objective(m, phi);
}

// The cover objective for given weights, on the cover D.
double cover_objective(const FQM::Partial_double_cover<Surface_mesh>& cover, const std::vector<double>& w)
{
  const auto star = FQM::make_metric_star_graph(cover, FQMP::boundary_weights(w));
  BOOST_REQUIRE(star.status == FQM::Status::OK);
  std::vector<Star_point> phi(cover.mesh().number_of_vertices());
  const auto r = FQM::compute_cover_harmonic_map(cover, star, CGAL::make_property_map(phi));
  BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
  typedef FQM::Partial_double_cover<Surface_mesh>::Vertex Vertex;
  return FQM::evaluate_star_weight_objective(
    cover.mesh(), FQM::internal::Vector_vertex_map<Vertex, Star_point>{&phi});
}

// The plain problem's simplified copy of `m` at `limit` faces, checked: a triangle mesh of the
// surface's topology (Euler characteristic 2 - number of loops) with about `limit` faces, with
// the surface's border exactly (the same border vertices at the same places with the same
// Dirichlet legs, each its own representative) and no fixed interior vertex. Returns the copy's
// number of faces.
template <typename Mesh>
std::size_t check_plain_copy(const std::string& what, const Mesh& m, const FQM::Feasibility_report<Mesh>& rep, std::size_t limit)
{
  typedef FQM::internal::Sw_proxy::Mesh Copy;
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  BOOST_TEST_INFO(what);
  const auto fixed = FQM::internal::plain_fixed_map(m, rep);
  const auto vpm = get(CGAL::vertex_point, m);
  std::vector<int> fixed_data;
  for(vertex_descriptor v : vertices(m)) fixed_data.push_back(get(fixed, v));
  FQM::internal::Sw_proxy X;
  BOOST_REQUIRE(FQM::internal::sw_make_proxy(m, vpm, fixed_data, std::vector<char>(fixed_data.size(), 0), limit, X));
  const Copy& c = X.mesh;
  BOOST_TEST_MESSAGE(what << ": copy of " << c.number_of_faces() << " faces of " << num_faces(m));
  BOOST_CHECK_LE(c.number_of_faces(), limit + limit / 5);
  BOOST_CHECK_GE(c.number_of_faces(), limit / 2);
  BOOST_CHECK_EQUAL(long(c.number_of_vertices()) - long(c.number_of_edges()) + long(c.number_of_faces()),
                    2 - long(rep.boundary_loops.size()));
  BOOST_CHECK(CGAL::is_triangle_mesh(c));
  std::map<std::array<double, 3>, int> border_of_surface, border_of_copy;
  BOOST_REQUIRE_EQUAL(X.vertex.size(), X.fixed.size());
  for(Copy::Vertex_index v : c.vertices()) {
    BOOST_CHECK(X.vertex[X.index[v]] == v);
    const auto& q = c.point(v);
    if(c.is_border(v)) border_of_copy[{{q.x(), q.y(), q.z()}}] = X.fixed[X.index[v]];
    else BOOST_CHECK_EQUAL(X.fixed[X.index[v]], -1);
  }
  std::size_t i = 0;
  for(vertex_descriptor v : vertices(m)) {
    const auto& q = get(vpm, v);
    if(CGAL::is_border(v, m) != boost::none) {
      border_of_surface[{{CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())}}] = get(fixed, v);
      const auto& r = c.point(X.vertex[X.representative[i]]);
      BOOST_CHECK(r.x() == CGAL::to_double(q.x()) && r.y() == CGAL::to_double(q.y()) && r.z() == CGAL::to_double(q.z()));
    }
    ++i;
  }
  BOOST_CHECK(border_of_surface == border_of_copy);
  return c.number_of_faces();
}

} // namespace

// Annulus r1 < r < r2, plain method: f = (w1 + w2) log(r2/r)/log(r2/r1) - w2, so
// |grad f| = (w1 + w2)/(r log(r2/r1)) and the objective is the variance of log r over the
// annulus' area, whatever the weights.
BOOST_AUTO_TEST_CASE(annulus_closed_form)
{
  const double r1 = 0.5, r2 = 1.5;
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(fqm_test::annulus(r1, r2, 120, 0.04));
  const auto rep = FQM::analyze_plain_foliation_feasibility(m);
  BOOST_REQUIRE(rep.ok());
  BOOST_REQUIRE_EQUAL(rep.boundary_loops.size(), 2u);
  // closed form with the area density 2r/(r2^2 - r1^2)
  const double D = r2 * r2 - r1 * r1;
  auto P1 = [](double r) { return r * r * std::log(r) - r * r / 2; };
  auto P2 = [](double r) { const double l = std::log(r); return r * r * l * l - r * r * l + r * r / 2; };
  const double m1 = (P1(r2) - P1(r1)) / D, m2 = (P2(r2) - P2(r1)) / D;
  const double exact = m2 - m1 * m1;
  const double v11 = plain_objective(m, rep, {1, 1});
  const double v13 = plain_objective(m, rep, {1, 3});
  const double v31 = plain_objective(m, rep, {0.3, 0.1});
  BOOST_TEST_MESSAGE("annulus objective: closed form " << exact << ", weights (1,1) " << v11 << ", (1,3) " << v13
                                                       << ", (0.3,0.1) " << v31);
  BOOST_CHECK_CLOSE(v11, exact, 2.0);            // discretisation: within 2%
  BOOST_CHECK_CLOSE(v13, v11, 1e-6);             // independent of the weights (the signed map is affine in them)
  BOOST_CHECK_CLOSE(v31, v11, 1e-6);
  // the search cannot improve on it, and reports the same value
  const auto c = FQM::choose_plain_star_weights(m, rep);
  BOOST_REQUIRE_MESSAGE(c.ok(), c.message);
  BOOST_CHECK_CLOSE(c.objective, exact, 2.0);
  BOOST_CHECK_LE(c.objective, c.equal_weights_objective);
}

// Scaling every weight by c scales the map by c, so the objective is unchanged.
BOOST_AUTO_TEST_CASE(objective_is_scale_invariant)
{
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(two_holes());
  const auto rep = FQM::analyze_plain_foliation_feasibility(m);
  BOOST_REQUIRE(rep.ok());
  const std::vector<double> w = {1.0, 0.4, 0.7};
  const double v = plain_objective(m, rep, w);
  for(double c : {0.01, 3.0, 250.0}) {
    std::vector<double> wc = w;
    for(double& x : wc) x *= c;
    BOOST_CHECK_CLOSE(plain_objective(m, rep, wc), v, 1e-6);
  }
  // the corner-preserving method, on the cover
  const Surface_mesh p = fqm_test::to_mesh<Surface_mesh>(one_hole());
  const auto crep = FQM::analyze_corner_preserving_feasibility(p);
  BOOST_REQUIRE(crep.ok());
  FQM::Partial_double_cover<Surface_mesh> cover;
  BOOST_REQUIRE(FQM::make_partial_double_cover(p, crep, cover, FQMP::tagging(0)) == FQM::Status::OK);
  std::vector<double> cw;
  for(const auto& b : cover.boundaries()) cw.push_back(b.kind == FQM::Partial_double_cover<Surface_mesh>::Boundary_kind::CORNER_FREE_LOOP ? 0.5 : 1.0);
  const double cv = cover_objective(cover, cw);
  for(double c : {0.1, 7.0}) {
    std::vector<double> wc = cw;
    for(double& x : wc) x *= c;
    BOOST_CHECK_CLOSE(cover_objective(cover, wc), cv, 1e-6);
  }
  BOOST_TEST_MESSAGE("scale invariance: plain " << v << ", cover " << cv);
}

// The search on the cover: swapped boundaries share a weight, the weights stay in the safe
// range, the objective reported is that of the weights returned and never above equal weights.
BOOST_AUTO_TEST_CASE(search_respects_the_sheet_swap_and_improves)
{
  const Surface_mesh p = fqm_test::to_mesh<Surface_mesh>(one_hole());
  const auto rep = FQM::analyze_corner_preserving_feasibility(p);
  BOOST_REQUIRE(rep.ok());
  for(int t = 0; t < 2; ++t) {
    FQM::Partial_double_cover<Surface_mesh> cover;
    BOOST_REQUIRE(FQM::make_partial_double_cover(p, rep, cover, FQMP::tagging(t)) == FQM::Status::OK);
    const auto c = FQM::choose_star_weights(cover);
    BOOST_REQUIRE_MESSAGE(c.ok(), c.message);
    BOOST_TEST_MESSAGE("tagging " << t << ": " << c.message << ", " << c.time << " s");
    const auto partner = cover.boundary_partners();
    BOOST_REQUIRE_EQUAL(c.weights.size(), partner.size());
    for(std::size_t i = 0; i < partner.size(); ++i) BOOST_CHECK_EQUAL(c.weights[i], c.weights[partner[i]]);
    BOOST_CHECK_EQUAL(c.weights[0], 1.0);
    const double wmax = *std::max_element(c.weights.begin(), c.weights.end());
    const double wmin = *std::min_element(c.weights.begin(), c.weights.end());
    BOOST_CHECK_LE(wmax / wmin, 10.0 * (1 + 1e-9));
    BOOST_CHECK_LE(c.objective, c.equal_weights_objective);
    BOOST_CHECK_EQUAL(c.number_of_floored_faces, 0u);
    // the value reported is the value of the weights returned, recomputed on the cover
    BOOST_CHECK_CLOSE(cover_objective(cover, c.weights), c.objective, 0.01);
    BOOST_CHECK_CLOSE(cover_objective(cover, std::vector<double>(partner.size(), 1.0)), c.equal_weights_objective, 0.01);
    // a 1-pass search with a tight range stays in it
    const auto c2 = FQM::choose_star_weights(cover, FQMP::combine(FQMP::weight_ratio_range(2.0), FQMP::weight_search_passes(std::size_t(1))));
    BOOST_REQUIRE(c2.ok());
    const double r2 = *std::max_element(c2.weights.begin(), c2.weights.end()) / *std::min_element(c2.weights.begin(), c2.weights.end());
    BOOST_CHECK_LE(r2, 2.0 * (1 + 1e-9));
    BOOST_CHECK_LE(c2.objective, c2.equal_weights_objective);
  }
  // invalid parameters are refused
  FQM::Partial_double_cover<Surface_mesh> cover;
  BOOST_REQUIRE(FQM::make_partial_double_cover(p, rep, cover) == FQM::Status::OK);
  BOOST_CHECK(FQM::choose_star_weights(cover, FQMP::weight_ratio_range(0.5)).status == FQM::Status::INVALID_PARAMETER);
}

// The linear model of the weight search (internal::Sw_evaluator::linearised) against the maps it
// stands for, on the plain problem of a plate with two holes (three free weights):
// - at the weights of the map that set its labelling, it is that map (to the solver tolerance);
// - it is linear in the weights, so scaling all weights leaves its objective unchanged (as for
//   the map: scale invariance of log|grad f|'s variance);
// - near those weights (a 2% change of one weight) it agrees with a new map to first order.
BOOST_AUTO_TEST_CASE(linear_model_is_the_map_at_its_labelling)
{
  const Surface_mesh p = fqm_test::to_mesh<Surface_mesh>(two_holes());
  const auto rep = FQM::analyze_plain_foliation_feasibility(p);
  BOOST_REQUIRE(rep.ok());
  typedef boost::graph_traits<Surface_mesh>::vertex_descriptor vertex_descriptor;
  const auto np = FQMP::default_values();
  typedef FQM::internal::Harmonic_map_solver_traits<decltype(np)> Solver_traits;
  std::vector<std::size_t> partner(rep.boundary_loops.size());
  for(std::size_t i = 0; i < partner.size(); ++i) partner[i] = i;
  BOOST_REQUIRE_EQUAL(partner.size(), 3u);
  FQM::internal::Reusable_star_map_problem<Solver_traits> R;
  std::vector<vertex_descriptor> vd;
  BOOST_REQUIRE(FQM::internal::build_graph_valued_problem(p, partner.size(), FQM::internal::plain_fixed_map(p, rep), np, vd, R).ok());
  std::vector<std::size_t> index(p.number_of_vertices());
  for(std::size_t i = 0; i < vd.size(); ++i) index[std::size_t(vd[i])] = i;
  const auto G = FQM::internal::sw_geometry(p, p.points(), [&](vertex_descriptor v) { return index[std::size_t(v)]; });
  FQM::internal::Sw_evaluator<Solver_traits, decltype(np)> E(R, G, partner, FQM::internal::sw_map_tolerance, np);
  double map = 0, model = 0, scaled = 0;
  std::size_t floored = 0;
  BOOST_CHECK(!E.linearised({1., 1., 1.}, model, floored)); // no map yet: no labelling to model
  const std::vector<double> w = {1., 0.6, 1.5};
  BOOST_REQUIRE(E(w, map, floored) == FQM::Status::OK);
  BOOST_REQUIRE(E.linearised(w, model, floored));
  BOOST_TEST_MESSAGE("objective: map " << map << ", model " << model);
  BOOST_CHECK_SMALL(model - map, 1e-5);
  BOOST_REQUIRE(E.linearised({3., 1.8, 4.5}, scaled, floored));
  BOOST_CHECK_SMALL(scaled - model, 1e-12);
  const std::vector<double> w2 = {1., 0.6 * 1.02, 1.5};
  double model2 = 0, map2 = 0;
  BOOST_REQUIRE(E.linearised(w2, model2, floored));
  BOOST_REQUIRE(E(w2, map2, floored) == FQM::Status::OK);
  BOOST_TEST_MESSAGE("after a 2% change: map " << map2 << " (change " << map2 - map << "), model " << model2 << " (change "
                     << model2 - map << ")");
  BOOST_CHECK_LT(std::abs(model2 - map2), 0.1 * std::abs(map2 - map) + 1e-5);
}

// The search on linear models (the default) against a map per evaluation: at most
// 5 + sw_max_models maps (equal weights, the scan, one per model), an objective never above the
// equal-weight one, and on this plate (two holes; both taggings and the plain method) no worse
// than the map-per-evaluation search by more than 0.01 (measured: see the benchmark notes, issue 13).
BOOST_AUTO_TEST_CASE(search_on_linear_models)
{
  const Surface_mesh p = fqm_test::to_mesh<Surface_mesh>(two_holes());
  const auto compare = [](const std::string& what, const FQM::Star_weight_choice& a, const FQM::Star_weight_choice& b) {
    BOOST_TEST_INFO(what);
    BOOST_REQUIRE_MESSAGE(a.ok(), a.message);
    BOOST_REQUIRE_MESSAGE(b.ok(), b.message);
    BOOST_TEST_MESSAGE(what << ": linear models " << a.objective << " (" << a.number_of_maps << " maps, "
                       << a.number_of_superpositions << " superpositions, " << a.number_of_factorizations
                       << " factorisations, " << a.time << " s); a map per evaluation " << b.objective << " ("
                       << b.number_of_maps << " maps, " << b.number_of_factorizations << " factorisations, " << b.time
                       << " s); equal weights " << a.equal_weights_objective);
    BOOST_CHECK_EQUAL(b.number_of_superpositions, 0u);
    BOOST_CHECK_EQUAL(b.number_of_maps, b.number_of_evaluations);
    BOOST_CHECK_LE(a.number_of_maps, 5 + FQM::internal::sw_max_models); // equal weights, 4 scan points, the models
    BOOST_CHECK_EQUAL(a.number_of_maps + a.number_of_superpositions, a.number_of_evaluations);
    BOOST_CHECK_LE(a.objective, a.equal_weights_objective);
    BOOST_CHECK_LE(a.objective, b.objective + 0.01);
  };
  const auto off = FQMP::weight_search_superposition(false);
  const auto rep = FQM::analyze_corner_preserving_feasibility(p);
  BOOST_REQUIRE(rep.ok());
  for(int t = 0; t < 2; ++t) {
    FQM::Partial_double_cover<Surface_mesh> cover;
    BOOST_REQUIRE(FQM::make_partial_double_cover(p, rep, cover, FQMP::tagging(t)) == FQM::Status::OK);
    compare("tagging " + std::to_string(t), FQM::choose_star_weights(cover), FQM::choose_star_weights(cover, off));
  }
  const auto prep = FQM::analyze_plain_foliation_feasibility(p);
  BOOST_REQUIRE(prep.ok());
  compare("plain", FQM::choose_plain_star_weights(p, prep), FQM::choose_plain_star_weights(p, prep, off));
}

// The search does not depend on the halfedge data structure: on a Surface_mesh and a
// Polyhedron_3 built from the same soup (same vertex order) both methods choose the same weights,
// with the same maps solved, and return the same map at them, one value per vertex of the
// surface foliated in the order of vertices() (the cover's sheet, or the input).
BOOST_AUTO_TEST_CASE(search_is_the_same_on_both_mesh_types)
{
  typedef fqm_test::Polyhedron Polyhedron;
  const Surface_mesh sm = fqm_test::to_mesh<Surface_mesh>(two_holes());
  const Polyhedron ph = fqm_test::to_mesh<Polyhedron>(two_holes());
  const auto same = [](const std::string& what, const FQM::Star_weight_choice& a, const FQM::Star_weight_choice& b,
                       std::size_t vertices) {
    BOOST_TEST_INFO(what);
    BOOST_REQUIRE_MESSAGE(a.ok() && b.ok(), a.message << " / " << b.message);
    BOOST_CHECK_EQUAL(a.number_of_maps, b.number_of_maps);
    BOOST_CHECK_EQUAL(a.number_of_superpositions, b.number_of_superpositions);
    BOOST_REQUIRE_EQUAL(a.weights.size(), b.weights.size());
    for(std::size_t i = 0; i < a.weights.size(); ++i) BOOST_CHECK_CLOSE(a.weights[i], b.weights[i], 1e-9);
    BOOST_CHECK_CLOSE(a.objective, b.objective, 1e-9);
    BOOST_REQUIRE_EQUAL(a.harmonic_map.size(), vertices);
    BOOST_REQUIRE_EQUAL(b.harmonic_map.size(), vertices);
    for(std::size_t i = 0; i < vertices; ++i) {
      BOOST_CHECK_EQUAL(a.harmonic_map[i].edge, b.harmonic_map[i].edge);
      BOOST_CHECK_SMALL(a.harmonic_map[i].t - b.harmonic_map[i].t, 1e-12);
    }
  };
  const auto srep = FQM::analyze_plain_foliation_feasibility(sm);
  const auto prep = FQM::analyze_plain_foliation_feasibility(ph);
  BOOST_REQUIRE(srep.ok() && prep.ok());
  same("plain", FQM::choose_plain_star_weights(sm, srep), FQM::choose_plain_star_weights(ph, prep), sm.number_of_vertices());
  const auto screp = FQM::analyze_corner_preserving_feasibility(sm);
  const auto pcrep = FQM::analyze_corner_preserving_feasibility(ph);
  BOOST_REQUIRE(screp.ok() && pcrep.ok());
  FQM::Partial_double_cover<Surface_mesh> scover;
  FQM::Partial_double_cover<Polyhedron> pcover;
  BOOST_REQUIRE(FQM::make_partial_double_cover(sm, screp, scover) == FQM::Status::OK);
  BOOST_REQUIRE(FQM::make_partial_double_cover(ph, pcrep, pcover) == FQM::Status::OK);
  BOOST_REQUIRE_EQUAL(scover.sheet().number_of_vertices(), pcover.sheet().number_of_vertices());
  same("corner, tagging 0", FQM::choose_star_weights(scover), FQM::choose_star_weights(pcover),
       scover.sheet().number_of_vertices());
}

// The entry points' default (automatic weights) against equal weights, at the same quad count
// target, on plates with holes, flat and on a saddle: the targets for the corner method
// (edge-length variation <= 0.35, never worse than equal weights, min scaled Jacobian >= 0.5,
// max aspect <= 4) and, for the plain method, never worse than equal weights (it keeps the
// equal-weight mesh when that one is better).
BOOST_AUTO_TEST_CASE(entry_points_even_out_quad_sizes)
{
  const auto saddle = [](const fqm_test::Point_3& q) { return fqm_test::on_saddle(q, 0.15, 2.0, 1.0); };
  const std::vector<std::pair<std::string, fqm_test::Soup> > inputs = {
    {"one hole", one_hole()}, {"two holes", two_holes()}, {"two holes, saddle", fqm_test::mapped(two_holes(), saddle)}};
  const auto np = FQMP::number_of_quads(300.);
  for(const auto& in : inputs) {
    const Surface_mesh p = fqm_test::to_mesh<Surface_mesh>(in.second);
    Surface_mesh q_equal, q_auto, p_equal, p_auto;
    const auto e = CGAL::corner_preserving_foliation_quad_mesh(p, q_equal, FQMP::automatic_star_weights(np, false));
    const auto a = CGAL::corner_preserving_foliation_quad_mesh(p, q_auto, np);
    BOOST_TEST_INFO(in.first);
    BOOST_REQUIRE_MESSAGE(e.ok(), e.message);
    BOOST_REQUIRE_MESSAGE(a.ok(), a.message);
    const double cv_e = FQM::edge_length_variation(q_equal), cv_a = FQM::edge_length_variation(q_auto);
    BOOST_TEST_MESSAGE(in.first << ", corner: equal CV " << cv_e << " (" << e.number_of_quads << " quads); automatic CV "
                                << cv_a << " (" << a.number_of_quads << " quads); " << a.tagging_reason);
    BOOST_CHECK(!e.automatic_star_weights);
    BOOST_CHECK(a.automatic_star_weights);
    BOOST_CHECK_CLOSE(a.edge_length_variation, cv_a, 1e-9);
    BOOST_CHECK_LE(cv_a, 0.35);
    BOOST_CHECK_LE(cv_a, cv_e + 1e-12);
    BOOST_CHECK_GE(a.quality.min_scaled_jacobian, 0.5);
    BOOST_CHECK_LE(a.quality.max_aspect_ratio, 4.0);
    BOOST_CHECK(a.quality.is_structurally_valid());
    BOOST_CHECK_EQUAL(faces(q_auto).size(), a.number_of_quads);
    BOOST_CHECK_LE(a.star_weight_objective, a.tagging_candidates[0].equal_weights_objective + 1e-12);
    // swapped boundaries of the cover share their weight
    BOOST_CHECK_EQUAL(a.star_weights.size(), a.number_of_cover_boundaries);
    for(const auto& c : a.tagging_candidates) {
      BOOST_TEST_MESSAGE("  candidate " << FQM::internal::ep_candidate_name(c) << ": CV " << c.edge_length_variation
                         << ", min SJ " << c.quality.min_scaled_jacobian << ", objective " << c.objective << " (equal "
                         << c.equal_weights_objective << "), " << c.number_of_weight_evaluations << " evaluations ("
                         << c.number_of_weight_maps << " maps)");
      BOOST_CHECK(c.automatic_weights);
      BOOST_CHECK_GE(c.number_of_weight_evaluations, 1u);
      // the equal-weight map, 4 more of the scan at the default 5 points, one per model
      BOOST_CHECK_LE(c.number_of_weight_maps, 5 + FQM::internal::sw_max_models);
    }

    const auto pe = CGAL::foliation_quad_mesh(p, p_equal, FQMP::automatic_star_weights(np, false));
    const auto pa = CGAL::foliation_quad_mesh(p, p_auto, np);
    BOOST_REQUIRE_MESSAGE(pe.ok(), pe.message);
    BOOST_REQUIRE_MESSAGE(pa.ok(), pa.message);
    BOOST_TEST_MESSAGE(in.first << ", plain: equal CV " << pe.edge_length_variation << ", kept CV " << pa.edge_length_variation
                       << "; " << pa.tagging_reason);
    BOOST_CHECK_LE(pa.edge_length_variation, pe.edge_length_variation + 0.01);
    BOOST_CHECK_GE(pa.tagging_candidates.size(), 1u);
    BOOST_CHECK_LE(pa.tagging_candidates.size(), 2u);
  }
}

// Explicit weights are used as given (no search), and equal weights on request.
BOOST_AUTO_TEST_CASE(explicit_weights_are_kept)
{
  const Surface_mesh p = fqm_test::to_mesh<Surface_mesh>(one_hole());
  Surface_mesh q;
  const std::vector<double> w = {1.0, 1.5, 0.5, 0.5};
  FQM::Foliation_quad_mesh_stage_timer timer;
  const auto r = CGAL::corner_preserving_foliation_quad_mesh(
    p, q, FQMP::visitor(FQMP::boundary_weights(FQMP::tagging(0), w), std::ref(timer)));
  BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
  BOOST_CHECK(!r.automatic_star_weights);
  BOOST_CHECK(r.star_weights == w);
  BOOST_CHECK_EQUAL(r.tagging_candidates.size(), 1u);
  BOOST_CHECK_EQUAL(r.tagging_candidates[0].number_of_weight_evaluations, 0u);
  BOOST_CHECK_EQUAL(timer.timings().star_weights, 0.); // no search ran
  BOOST_CHECK_GT(timer.timings().harmonic_map, 0.);
  const auto e = CGAL::corner_preserving_foliation_quad_mesh(p, q, FQMP::automatic_star_weights(false));
  BOOST_REQUIRE(e.ok());
  for(double x : e.star_weights) BOOST_CHECK_EQUAL(x, 1.);
  // a two-boundary surface (an annulus, plain method): the weights only scale the map, no search
  const Surface_mesh ann = fqm_test::to_mesh<Surface_mesh>(fqm_test::annulus(0.5, 1.0, 48, 0.08));
  const auto rep = FQM::analyze_plain_foliation_feasibility(ann);
  BOOST_REQUIRE(rep.ok());
  const auto c = FQM::choose_plain_star_weights(ann, rep);
  BOOST_CHECK(c.ok());
  BOOST_CHECK_EQUAL(c.number_of_evaluations, 1u);
  BOOST_CHECK(c.weights == std::vector<double>(2, 1.0));
}

namespace {

template <typename Mesh>
void check_sizing_field_entry_point(const std::string& name)
{
  const Mesh m = fqm_test::to_mesh<Mesh>(one_hole());
  // from 0.1 at x = 0 to 0.3 at x = 3: the thirds' centres ask for sizes 2 apart
  const auto field = [](const fqm_test::Point_3& p) { return 0.1 * (1 + 2 * CGAL::to_double(p.x()) / 3); };
  Mesh even, sized, counted;
  const auto re = CGAL::corner_preserving_foliation_quad_mesh(m, even, FQMP::target_edge_length(0.2));
  const auto rs = CGAL::corner_preserving_foliation_quad_mesh(m, sized, FQMP::sizing_field(field));
  const auto rn = CGAL::corner_preserving_foliation_quad_mesh(m, counted, FQMP::number_of_quads(FQMP::sizing_field(field), 300));
  BOOST_REQUIRE_MESSAGE(re.ok() && rs.ok() && rn.ok(), name << ": " << re.message << " / " << rs.message << " / " << rn.message);
  const double ratio_even = fqm_test::mean_edge_length_in(even, 2, 3) / fqm_test::mean_edge_length_in(even, 0, 1);
  const double ratio_sized = fqm_test::mean_edge_length_in(sized, 2, 3) / fqm_test::mean_edge_length_in(sized, 0, 1);
  BOOST_TEST_MESSAGE(name << ": sizing field, " << rs.number_of_quads << " quads (tagging " << rs.tagging
                          << "), right / left third mean edge " << ratio_sized << " (target_edge_length 0.2: "
                          << ratio_even << "), min SJ " << rs.quality.min_scaled_jacobian << ", max aspect " << rs.quality.max_aspect_ratio
                          << "; with number_of_quads 300: " << rn.number_of_quads);
  BOOST_CHECK(rs.quality.satisfies_output_contract());
  BOOST_CHECK(rs.all_corners_preserved);
  BOOST_CHECK_LT(std::abs(ratio_even - 1), 0.15);
  BOOST_CHECK_GT(ratio_sized, 1.5);
  BOOST_CHECK_CLOSE(double(rn.number_of_quads), 300., 15.);
  // the quads asked for: the integral of 1 / s^2 over the plate (about 240)
  BOOST_CHECK_CLOSE(double(rs.number_of_quads), rs.tagging_candidates[std::size_t(rs.tagging)].target_number_of_quads, 20.);

  // a constant field is a target edge length to the weight search too (the objective is the
  // variance of log(|grad f| s)): the same weights
  Mesh constant;
  const auto rc = CGAL::corner_preserving_foliation_quad_mesh(
    m, constant, FQMP::sizing_field([](const fqm_test::Point_3&) { return 0.2; }));
  BOOST_REQUIRE_MESSAGE(rc.ok(), rc.message);
  for(std::size_t t = 0; t < 2; ++t) {
    const auto& a = rc.tagging_candidates[t].star_weights;
    const auto& b = re.tagging_candidates[t].star_weights;
    BOOST_REQUIRE_EQUAL(a.size(), b.size());
    for(std::size_t i = 0; i < a.size(); ++i) BOOST_CHECK_CLOSE(a[i], b[i], 1e-6);
  }

  // refused, never a mesh: both sizes, a field out of range, not finite, or not positive
  const auto refused = [&](const auto& np, const char* what) {
    Mesh out;
    const auto r = CGAL::corner_preserving_foliation_quad_mesh(m, out, np);
    BOOST_CHECK_MESSAGE(r.status == FQM::Status::INVALID_PARAMETER, name << ", " << what << ": " << r.message);
    BOOST_CHECK_EQUAL(faces(out).size(), 0u);
    BOOST_TEST_MESSAGE("  refused (" << what << "): " << r.message);
  };
  refused(FQMP::target_edge_length(FQMP::sizing_field(field), 0.2), "with target_edge_length");
  refused(FQMP::sizing_field([](const fqm_test::Point_3&) { return 1e-12; }), "too small");
  refused(FQMP::sizing_field([](const fqm_test::Point_3& p) { return p.x() > 2 ? std::nan("") : 0.2; }), "NaN");
  refused(FQMP::number_of_quads(FQMP::sizing_field([](const fqm_test::Point_3&) { return -1.; }), 100), "negative");
}

} // namespace

// The sizing field through the corner-preserving entry point (automatic weights, both taggings):
// the quads follow a field graded along the plate, number_of_quads scales it, a constant field
// gives the weights of the same target edge length, and unusable fields are refused.
BOOST_AUTO_TEST_CASE(sizing_field_through_the_entry_point)
{
  check_sizing_field_entry_point<Surface_mesh>("Surface_mesh");
  check_sizing_field_entry_point<fqm_test::Polyhedron>("Polyhedron_3");
}

namespace {

// The wanted size of check_sizing_field_entry_point(): from 0.1 at x = 0 to 0.3 at x = 3.
double linear_size(double x) { return 0.1 * (1 + 2 * x / 3); }

// `Mesh`'s vertex_descriptor -> double, `f` of the vertex's point, in a std::map (the storage
// behind a boost::associative_property_map).
template <typename Mesh, typename F>
std::map<typename boost::graph_traits<Mesh>::vertex_descriptor, double> vertex_values(const Mesh& m, F f)
{
  std::map<typename boost::graph_traits<Mesh>::vertex_descriptor, double> values;
  for(auto v : vertices(m)) values[v] = f(get(CGAL::vertex_point, m, v));
  return values;
}

// The interpolation itself, without the pipeline: exact for a linear function on a flat plate,
// the vertex value at a vertex, the mean of the three at a face's centroid, between the face's
// values anywhere on it, and the same values queried from four threads at once.
template <typename Mesh, typename Map>
void check_vertex_sizing_field_values(const std::string& name, const Mesh& m, const Map& linear_map)
{
  typedef fqm_test::Point_3 Point;
  const auto vpm = get(CGAL::vertex_point, m);
  const FQM::internal::Vertex_sizing_field linear = FQM::internal::make_vertex_sizing_field(m, vpm, linear_map, 1.);
  auto curved_values = vertex_values(m, [](const Point& p) { return 1 + p.x() * p.x() + std::sin(3 * p.y()); });
  const auto curved_map = boost::make_assoc_property_map(curved_values);
  const FQM::internal::Vertex_sizing_field curved = FQM::internal::make_vertex_sizing_field(m, vpm, curved_map, 1.);
  const FQM::internal::Vertex_sizing_field copy = curved; // shares the tree
  double worst_linear = 0, worst_vertex = 0, worst_centroid = 0;
  std::size_t outside = 0;
  std::vector<Point> queries;
  for(auto f : faces(m)) {
    std::vector<Point> p;
    std::vector<double> s;
    for(auto v : vertices_around_face(halfedge(f, m), m)) {
      p.push_back(get(vpm, v));
      s.push_back(curved_values.at(v));
    }
    BOOST_REQUIRE_EQUAL(p.size(), 3u);
    // a point inside (barycentric 0.2, 0.3, 0.5) and the centroid
    const Point q(0.2 * p[0].x() + 0.3 * p[1].x() + 0.5 * p[2].x(), 0.2 * p[0].y() + 0.3 * p[1].y() + 0.5 * p[2].y(), 0.);
    const Point c = CGAL::centroid(p[0], p[1], p[2]);
    queries.push_back(q);
    worst_linear = (std::max)(worst_linear, std::abs(linear(q) / linear_size(q.x()) - 1));
    worst_centroid = (std::max)(worst_centroid, std::abs(copy(c) - (s[0] + s[1] + s[2]) / 3));
    const double sq = curved(q);
    if(sq < *std::min_element(s.begin(), s.end()) - 1e-12 || sq > *std::max_element(s.begin(), s.end()) + 1e-12) ++outside;
  }
  for(auto v : vertices(m)) worst_vertex = (std::max)(worst_vertex, std::abs(curved(get(vpm, v)) - curved_values.at(v)));
  BOOST_TEST_MESSAGE(name << ": interpolation errors: linear " << worst_linear << " (relative), at vertices " << worst_vertex
                          << ", at centroids " << worst_centroid);
  BOOST_CHECK_LT(worst_linear, 1e-12);
  BOOST_CHECK_LT(worst_vertex, 1e-12);
  BOOST_CHECK_LT(worst_centroid, 1e-12);
  BOOST_CHECK_EQUAL(outside, 0u);
  // concurrent const queries (the candidates of parallel_taggings): the sequential values
  std::vector<double> sequential;
  for(const Point& q : queries) sequential.push_back(curved(q));
  std::vector<std::vector<double> > parallel(4);
  std::vector<std::thread> threads;
  for(std::size_t t = 0; t < parallel.size(); ++t)
    threads.emplace_back([&, t]() {
      const FQM::internal::Vertex_sizing_field mine = curved; // each thread its copy, one tree
      for(const Point& q : queries) parallel[t].push_back(mine(q));
    });
  for(auto& t : threads) t.join();
  for(const auto& p : parallel) BOOST_CHECK(p == sequential);
}

template <typename Mesh>
void check_vertex_sizing_map_entry_point(const std::string& name)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  typedef fqm_test::Point_3 Point;
  Mesh m = fqm_test::to_mesh<Mesh>(one_hole());
  const auto field = [](const Point& p) { return linear_size(CGAL::to_double(p.x())); };
  std::map<vertex_descriptor, double> values = vertex_values(m, field);

  // the map: CGAL's dynamic vertex property on a Surface_mesh, a boost::associative_property_map
  // over a std::map on a Polyhedron_3
  Mesh by_field, by_map, counted;
  FQM::Foliation_quad_mesh_result<Mesh> rf, rm, rn;
  rf = CGAL::corner_preserving_foliation_quad_mesh(m, by_field, FQMP::sizing_field(field));
  if constexpr(std::is_same<Mesh, Surface_mesh>::value) {
    auto dynamic = get(CGAL::dynamic_vertex_property_t<double>(), m);
    for(auto v : vertices(m)) put(dynamic, v, values.at(v));
    check_vertex_sizing_field_values(name, m, dynamic);
    rm = CGAL::corner_preserving_foliation_quad_mesh(m, by_map, FQMP::vertex_sizing_map(dynamic));
    rn = CGAL::corner_preserving_foliation_quad_mesh(m, counted, FQMP::number_of_quads(FQMP::vertex_sizing_map(dynamic), 300));
  } else {
    const auto assoc = boost::make_assoc_property_map(values);
    check_vertex_sizing_field_values(name, m, assoc);
    rm = CGAL::corner_preserving_foliation_quad_mesh(m, by_map, FQMP::vertex_sizing_map(assoc));
    rn = CGAL::corner_preserving_foliation_quad_mesh(m, counted, FQMP::number_of_quads(FQMP::vertex_sizing_map(assoc), 300));
  }
  BOOST_REQUIRE_MESSAGE(rf.ok() && rm.ok() && rn.ok(), name << ": " << rf.message << " / " << rm.message << " / " << rn.message);
  const double ratio_field = fqm_test::mean_edge_length_in(by_field, 2, 3) / fqm_test::mean_edge_length_in(by_field, 0, 1);
  const double ratio_map = fqm_test::mean_edge_length_in(by_map, 2, 3) / fqm_test::mean_edge_length_in(by_map, 0, 1);
  BOOST_TEST_MESSAGE(name << ": vertex_sizing_map, " << rm.number_of_quads << " quads (tagging " << rm.tagging
                          << "), right / left third mean edge " << ratio_map << "; sizing_field: " << rf.number_of_quads
                          << " quads, ratio " << ratio_field << "; with number_of_quads 300: " << rn.number_of_quads);
  // a linear function interpolated on flat triangles is the function: the callable's behaviour
  BOOST_CHECK(rm.quality.satisfies_output_contract());
  BOOST_CHECK(rm.all_corners_preserved);
  BOOST_CHECK_EQUAL(faces(by_map).size(), rm.number_of_quads);
  BOOST_CHECK_GT(ratio_map, 1.5);
  BOOST_CHECK_LT(std::abs(ratio_map - ratio_field), 0.05);
  BOOST_CHECK_CLOSE(double(rm.number_of_quads), double(rf.number_of_quads), 3.);
  BOOST_CHECK_CLOSE(double(rm.number_of_quads), rm.tagging_candidates[std::size_t(rm.tagging)].target_number_of_quads, 20.);
  BOOST_CHECK_CLOSE(double(rn.number_of_quads), 300., 15.);
  BOOST_CHECK(rn.quality.satisfies_output_contract());

  // refused before any work, never a mesh: both kinds of field, a map with target_edge_length,
  // a vertex value that is not a length (named by its vertex index), and interpolated values out
  // of range (the sizing field's own check at the face centroids)
  // (counts the stages that started)
  struct Stage_counter : FQM::Default_foliation_quad_mesh_visitor
  {
    std::size_t started = 0;
    void stage_started(FQM::Stage, int) { ++started; }
  };
  const auto refused = [&](const auto& np, const char* what, const std::string& expected, bool before_any_work) {
    Mesh out, plain_out;
    Stage_counter stages;
    const auto r = CGAL::corner_preserving_foliation_quad_mesh(m, out, FQMP::visitor(np, std::ref(stages)));
    const auto p = CGAL::foliation_quad_mesh(m, plain_out, FQMP::visitor(np, std::ref(stages)));
    BOOST_TEST_MESSAGE("  refused (" << what << "): " << r.message);
    for(const auto* x : {&r, &p}) {
      BOOST_CHECK_MESSAGE(x->status == FQM::Status::INVALID_PARAMETER, name << ", " << what << ": " << x->message);
      BOOST_CHECK_MESSAGE(x->message.find(expected) != std::string::npos, name << ", " << what << ": " << x->message);
    }
    if(before_any_work) BOOST_CHECK_EQUAL(stages.started, 0u);
    BOOST_CHECK_EQUAL(faces(out).size(), 0u);
    BOOST_CHECK_EQUAL(faces(plain_out).size(), 0u);
  };
  const auto assoc = boost::make_assoc_property_map(values);
  refused(FQMP::sizing_field(FQMP::vertex_sizing_map(assoc), field), "with sizing_field",
          "give vertex_sizing_map or sizing_field, not both", true);
  refused(FQMP::target_edge_length(FQMP::vertex_sizing_map(assoc), 0.2), "with target_edge_length",
          "give vertex_sizing_map or target_edge_length, not both", true);
  const std::size_t k = 17; // the 17th vertex: its index in both mesh types
  const vertex_descriptor bad = *std::next(vertices(m).begin(), std::ptrdiff_t(k));
  for(const double x : {-0.2, 0., std::nan(""), std::numeric_limits<double>::infinity()}) {
    std::map<vertex_descriptor, double> wrong = values;
    wrong[bad] = x;
    std::ostringstream expected;
    expected << "vertex_sizing_map is " << x << " at vertex " << k << " (";
    refused(FQMP::vertex_sizing_map(boost::make_assoc_property_map(wrong)), "a vertex not a length", expected.str(), true);
    // with number_of_quads too (there, any positive scale is accepted)
    refused(FQMP::number_of_quads(FQMP::vertex_sizing_map(boost::make_assoc_property_map(wrong)), 100), "with number_of_quads",
            expected.str(), true);
  }
  std::map<vertex_descriptor, double> tiny = vertex_values(m, [](const Point&) { return 1e-12; });
  refused(FQMP::vertex_sizing_map(boost::make_assoc_property_map(tiny)), "too small",
          "vertex_sizing_map, interpolated, is 1e-12", false);
}

} // namespace

// The property-map form of the sizing field (vertex_sizing_map, issue 16): the interpolation's
// mathematics, the same quads as the callable of the same linear function on a flat plate, and
// the refusals.
BOOST_AUTO_TEST_CASE(vertex_sizing_map_through_the_entry_points)
{
  check_vertex_sizing_map_entry_point<Surface_mesh>("Surface_mesh");
  check_vertex_sizing_map_entry_point<fqm_test::Polyhedron>("Polyhedron_3");
}

// Large surfaces: the search on a simplified copy (`weight_search_face_limit`), forced here on
// a plate of about 5,000 faces with a limit of 1500. The copy is a triangle mesh of the surface's
// topology (Euler characteristic 2 - number of boundaries) with about the limit's faces, and
// keeps the surface's border exactly: the same border vertices at the same places with the
// same Dirichlet legs, each its own representative; no interior vertex of the copy is fixed.
// The weights it chooses give, on the surface itself, an objective within 2% of that of the
// search on the surface; its map carried to the surface starts the final map, which converges
// to the map of a cold start (the minimiser is unique) with fewer factorisations. On a
// Surface_mesh and a Polyhedron_3 of the same soup the copies, hence the weights, are the same.
BOOST_AUTO_TEST_CASE(search_on_a_simplified_copy)
{
  typedef fqm_test::Polyhedron Polyhedron;
  const std::size_t limit = 1500;
  const Surface_mesh p = fqm_test::to_mesh<Surface_mesh>(two_holes());
  const auto prep = FQM::analyze_plain_foliation_feasibility(p);
  BOOST_REQUIRE(prep.ok());
  BOOST_REQUIRE_EQUAL(prep.boundary_loops.size(), 3u);
  BOOST_REQUIRE_GT(p.number_of_faces(), 3 * limit);

  const std::size_t copy_faces = check_plain_copy("plate with two holes", p, prep, limit);

  // the search on it, against the search on the surface
  const auto full = FQM::choose_plain_star_weights(p, prep, FQMP::weight_search_face_limit(std::size_t(0)));
  const auto on_copy = FQM::choose_plain_star_weights(p, prep, FQMP::weight_search_face_limit(limit));
  BOOST_REQUIRE_MESSAGE(full.ok() && on_copy.ok(), full.message << " / " << on_copy.message);
  BOOST_CHECK_EQUAL(full.number_of_search_faces, p.number_of_faces());
  BOOST_CHECK_EQUAL(on_copy.number_of_search_faces, copy_faces);
  const double f_full = plain_objective(p, prep, full.weights), f_copy = plain_objective(p, prep, on_copy.weights);
  BOOST_TEST_MESSAGE("objective on the surface: weights of the surface's search " << f_full << ", of the copy's "
                     << f_copy << " (" << on_copy.number_of_maps << " maps on " << on_copy.number_of_search_faces
                     << " faces, " << on_copy.time << " s; surface " << full.time << " s)");
  BOOST_CHECK_LE(f_copy, 1.02 * f_full);

  // the carried map as the final map's start
  BOOST_REQUIRE_EQUAL(on_copy.harmonic_map.size(), p.number_of_vertices());
  const auto star = FQM::make_plain_metric_star_graph(prep, FQMP::boundary_weights(on_copy.weights));
  auto start = get(CGAL::dynamic_vertex_property_t<Star_point>(), p);
  std::size_t i = 0;
  for(auto v : vertices(p)) put(start, v, on_copy.harmonic_map[i++]);
  auto cold = get(CGAL::dynamic_vertex_property_t<Star_point>(), p);
  auto warm = get(CGAL::dynamic_vertex_property_t<Star_point>(), p);
  const auto rc = FQM::compute_plain_harmonic_map(p, prep, star, cold);
  const auto rw = FQM::compute_plain_harmonic_map(p, prep, star, warm, FQMP::initial_harmonic_map(start));
  BOOST_REQUIRE(rc.ok() && rw.ok());
  BOOST_TEST_MESSAGE("final map: " << rc.factorizations << " factorisations cold, " << rw.factorizations << " warm");
  BOOST_CHECK_LT(rw.factorizations, rc.factorizations);
  double largest = 0;
  for(auto v : vertices(p)) {
    const Star_point a = get(cold, v), b = get(warm, v);
    const double ta = a.is_center() ? 0 : a.t, tb = b.is_center() ? 0 : b.t;
    if(ta > 1e-6 || tb > 1e-6) BOOST_CHECK_EQUAL(a.edge, b.edge);
    largest = (std::max)(largest, std::abs(ta - tb));
  }
  BOOST_CHECK_SMALL(largest, 1e-8);

  // the corner-preserving search, on both mesh types
  const Polyhedron ph = fqm_test::to_mesh<Polyhedron>(two_holes());
  const auto screp = FQM::analyze_corner_preserving_feasibility(p);
  const auto pcrep = FQM::analyze_corner_preserving_feasibility(ph);
  BOOST_REQUIRE(screp.ok() && pcrep.ok());
  FQM::Partial_double_cover<Surface_mesh> scover;
  FQM::Partial_double_cover<Polyhedron> pcover;
  BOOST_REQUIRE(FQM::make_partial_double_cover(p, screp, scover) == FQM::Status::OK);
  BOOST_REQUIRE(FQM::make_partial_double_cover(ph, pcrep, pcover) == FQM::Status::OK);
  const auto sw = FQM::choose_star_weights(scover, FQMP::weight_search_face_limit(limit));
  const auto pw = FQM::choose_star_weights(pcover, FQMP::weight_search_face_limit(limit));
  BOOST_REQUIRE_MESSAGE(sw.ok() && pw.ok(), sw.message << " / " << pw.message);
  BOOST_CHECK_LT(sw.number_of_search_faces, scover.sheet().number_of_faces());
  BOOST_CHECK_EQUAL(sw.number_of_search_faces, pw.number_of_search_faces);
  BOOST_REQUIRE_EQUAL(sw.weights.size(), pw.weights.size());
  for(std::size_t k = 0; k < sw.weights.size(); ++k) BOOST_CHECK_CLOSE(sw.weights[k], pw.weights[k], 1e-9);
  const auto sfull = FQM::choose_star_weights(scover, FQMP::weight_search_face_limit(std::size_t(0)));
  BOOST_REQUIRE(sfull.ok());
  const double g_full = cover_objective(scover, sfull.weights), g_copy = cover_objective(scover, sw.weights);
  BOOST_TEST_MESSAGE("corner, tagging 0, objective on the cover: surface's search " << g_full << ", copy's " << g_copy);
  BOOST_CHECK_LE(g_copy, 1.02 * g_full);
}

// The same on a curved surface (the plate with two holes on a saddle) and on a real mesh
// (holes.off, 8,288 faces, seven loops, plain method) on both mesh types: the copy keeps the
// border; the weights chosen on it give, on the surface, an objective within 2% of the weights
// of the search on the surface; a Polyhedron_3 and a Surface_mesh of the same file choose the same.
// The copy's map carried to the surface (the final map's start) interpolates linearly inside
// the copy's faces: on the plane, a map linear in the plane's coordinates comes back exactly at
// every surface point located inside a face around its representative, on one leg (t = 2 + x +
// 2y) and across two legs (signed coordinate x - 2: leg 0 right of x = 2, leg 1 left of it).
BOOST_AUTO_TEST_CASE(carried_map_interpolates_linear_maps)
{
  typedef FQM::internal::Sw_proxy::Mesh Copy;
  const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(two_holes());
  const auto rep = FQM::analyze_plain_foliation_feasibility(m);
  BOOST_REQUIRE(rep.ok());
  const auto fixed = FQM::internal::plain_fixed_map(m, rep);
  std::vector<int> fixed_data;
  for(auto v : vertices(m)) fixed_data.push_back(get(fixed, v));
  FQM::internal::Sw_proxy X;
  BOOST_REQUIRE(FQM::internal::sw_make_proxy(m, get(CGAL::vertex_point, m), fixed_data,
                                             std::vector<char>(fixed_data.size(), 0), 1500, X));
  BOOST_REQUIRE_EQUAL(X.surface_points.size(), std::size_t(m.number_of_vertices()));
  const auto one_leg = [](double x, double y) { return 2 + x + 2 * y; };
  const auto signed_x = [](double x, double) { return x - 2; };
  for(int two_legs = 0; two_legs < 2; ++two_legs) {
    const auto f = [&](const Copy::Point& q) { return two_legs ? signed_x(q.x(), q.y()) : one_leg(q.x(), q.y()); };
    std::vector<Star_point> on_copy(X.vertex.size());
    for(std::size_t i = 0; i < on_copy.size(); ++i) {
      const double s = f(X.mesh.point(X.vertex[i]));
      on_copy[i] = s > 0 ? Star_point{0, s} : s < 0 ? Star_point{1, -s} : Star_point();
    }
    const std::vector<Star_point> carried = FQM::internal::sw_carry_map(X, on_copy);
    BOOST_REQUIRE_EQUAL(carried.size(), X.surface_points.size());
    std::size_t exact = 0, wrong_leg = 0;
    double worst = 0;
    for(std::size_t i = 0; i < carried.size(); ++i) {
      const double s = f(X.surface_points[i]);
      const double got = carried[i].is_center() ? 0. : carried[i].edge == 0 ? carried[i].t : -carried[i].t;
      if(std::abs(s) > 1e-9 && (s > 0) != (got > 0)) ++wrong_leg;
      worst = (std::max)(worst, std::abs(got - s));
      if(std::abs(got - s) <= 1e-12 * (1 + std::abs(s))) ++exact;
    }
    BOOST_TEST_MESSAGE((two_legs ? "two legs" : "one leg") << ": " << exact << " of " << carried.size()
                       << " surface vertices exact, " << wrong_leg << " on the wrong leg, largest error " << worst);
    // a point outside every face around its representative is clamped to the nearest one: off by
    // at most |grad f| (<= sqrt(5)) times its distance to that face, below a copy edge (about 0.15)
    BOOST_CHECK_GE(double(exact), 0.98 * double(carried.size()));
    BOOST_CHECK_LE(worst, 0.35);
    if(two_legs) BOOST_CHECK_LE(double(wrong_leg), 0.01 * double(carried.size()));
    else BOOST_CHECK_EQUAL(wrong_leg, 0u);
  }
}

BOOST_AUTO_TEST_CASE(search_on_a_simplified_copy_curved_and_real)
{
  typedef fqm_test::Polyhedron Polyhedron;
  const auto saddle = [](const fqm_test::Point_3& q) { return fqm_test::on_saddle(q, 0.15, 2.0, 1.0); };
  const Surface_mesh curved = fqm_test::to_mesh<Surface_mesh>(fqm_test::mapped(two_holes(), saddle));
  const auto crep = FQM::analyze_plain_foliation_feasibility(curved);
  BOOST_REQUIRE(crep.ok());
  check_plain_copy("saddle", curved, crep, 1500);
  const auto compare = [](const std::string& what, double full, double copy) {
    BOOST_TEST_MESSAGE(what << ": objective on the surface, surface's search " << full << ", copy's " << copy);
    BOOST_TEST_INFO(what);
    BOOST_CHECK_LE(copy, 1.02 * full);
  };
  const auto lim = FQMP::weight_search_face_limit(std::size_t(1500));
  const auto off = FQMP::weight_search_face_limit(std::size_t(0));
  {
    const auto a = FQM::choose_plain_star_weights(curved, crep, lim), b = FQM::choose_plain_star_weights(curved, crep, off);
    BOOST_REQUIRE(a.ok() && b.ok());
    BOOST_CHECK_LT(a.number_of_search_faces, curved.number_of_faces());
    compare("saddle, plain", plain_objective(curved, crep, b.weights), plain_objective(curved, crep, a.weights));
    const auto rep = FQM::analyze_corner_preserving_feasibility(curved);
    BOOST_REQUIRE(rep.ok());
    FQM::Partial_double_cover<Surface_mesh> cover;
    BOOST_REQUIRE(FQM::make_partial_double_cover(curved, rep, cover, FQMP::tagging(1)) == FQM::Status::OK);
    const auto ca = FQM::choose_star_weights(cover, lim), cb = FQM::choose_star_weights(cover, off);
    BOOST_REQUIRE(ca.ok() && cb.ok());
    BOOST_CHECK_LT(ca.number_of_search_faces, cover.sheet().number_of_faces());
    compare("saddle, corner, tagging 1", cover_objective(cover, cb.weights), cover_objective(cover, ca.weights));
  }
  Surface_mesh sm;
  Polyhedron ph;
  BOOST_REQUIRE(CGAL::IO::read_polygon_mesh("data/holes.off", sm));
  BOOST_REQUIRE(CGAL::IO::read_polygon_mesh("data/holes.off", ph));
  const auto srep = FQM::analyze_plain_foliation_feasibility(sm);
  const auto prep = FQM::analyze_plain_foliation_feasibility(ph);
  BOOST_REQUIRE(srep.ok() && prep.ok());
  check_plain_copy("holes.off, Surface_mesh", sm, srep, 3000);
  check_plain_copy("holes.off, Polyhedron_3", ph, prep, 3000);
  const auto lim3 = FQMP::weight_search_face_limit(std::size_t(3000));
  const auto a = FQM::choose_plain_star_weights(sm, srep, lim3), b = FQM::choose_plain_star_weights(sm, srep, off);
  const auto pa = FQM::choose_plain_star_weights(ph, prep, lim3);
  BOOST_REQUIRE_MESSAGE(a.ok() && b.ok() && pa.ok(), a.message << " / " << b.message << " / " << pa.message);
  BOOST_CHECK_LT(a.number_of_search_faces, sm.number_of_faces());
  BOOST_CHECK_EQUAL(a.number_of_search_faces, pa.number_of_search_faces);
  BOOST_REQUIRE_EQUAL(a.weights.size(), pa.weights.size());
  for(std::size_t k = 0; k < a.weights.size(); ++k) BOOST_CHECK_CLOSE(a.weights[k], pa.weights[k], 1e-9);
  BOOST_REQUIRE_EQUAL(pa.harmonic_map.size(), ph.size_of_vertices());
  compare("holes.off, plain", plain_objective(sm, srep, b.weights), plain_objective(sm, srep, a.weights));
}
