// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of step 5: the graph-valued harmonic map, checked against mathematics (the annulus),
// between its two solvers, and between the double cover and the one-sheet problem.

#define BOOST_TEST_MODULE test_harmonic_map
#include <boost/test/unit_test.hpp>

#include <CGAL/Foliation_quad_meshing/graph_valued_harmonic_map.h>
#include <CGAL/Foliation_quad_meshing/internal/intrinsic_delaunay_laplacian.h>

#include "fqm_test_meshes.h"

#include <Eigen/SparseLU>
#include <boost/property_map/function_property_map.hpp>

#include <cmath>
#include <random>
#include <vector>

namespace FQM = CGAL::Foliation_quad_meshing;
namespace FQMP = CGAL::Foliation_quad_meshing::parameters;
using FQM::Star_point;
using fqm_test::Surface_mesh;

namespace {

typedef boost::graph_traits<Surface_mesh>::vertex_descriptor SM_vertex;

// A vertex -> Star_point map for any mesh, keyed through the vertex index map.
template <typename Mesh>
struct Map_holder
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::property_map<Mesh, CGAL::dynamic_vertex_property_t<Star_point> >::type type;
  type map;
  explicit Map_holder(Mesh& m) : map(get(CGAL::dynamic_vertex_property_t<Star_point>(), m)) {}
};

double max_distance(const std::vector<Star_point>& a, const std::vector<Star_point>& b)
{
  BOOST_REQUIRE_EQUAL(a.size(), b.size());
  double d = 0;
  for(std::size_t i = 0; i < a.size(); ++i) d = std::max(d, FQM::star_distance(a[i], b[i]));
  return d;
}

template <typename Mesh, typename Map>
std::vector<Star_point> to_vector(const Mesh& m, Map map)
{
  std::vector<Star_point> v;
  for(auto vd : vertices(m)) v.push_back(get(map, vd));
  return v;
}

void check_non_increasing(const std::vector<double>& h)
{
  BOOST_REQUIRE(!h.empty());
  for(std::size_t k = 1; k < h.size(); ++k) BOOST_CHECK_LE(h[k], h[k - 1] * (1 + 1e-13) + 1e-300);
}

template <typename Mesh>
std::vector<double> hole_weights(const Mesh& m, const FQM::Feasibility_report<Mesh>& rep, const std::vector<double>& by_size)
{
  // weights given in order of increasing loop length (outer loop last), mapped to the report's order
  std::vector<std::pair<double, std::size_t> > len;
  const auto vpm = get(CGAL::vertex_point, m);
  for(std::size_t i = 0; i < rep.boundary_loops.size(); ++i) {
    double l = 0;
    const auto& vs = rep.boundary_loops[i].vertices;
    for(std::size_t k = 0; k < vs.size(); ++k)
      l += std::sqrt(CGAL::squared_distance(get(vpm, vs[k]), get(vpm, vs[(k + 1) % vs.size()])));
    len.emplace_back(l, i);
  }
  std::sort(len.begin(), len.end());
  std::vector<double> w(rep.boundary_loops.size());
  for(std::size_t k = 0; k < len.size(); ++k) w[len[k].second] = by_size[k];
  return w;
}

fqm_test::Soup holes_domain(int holes, double size)
{
  std::vector<fqm_test::Circle_hole> all = {{1.0, 1.0, 0.35}, {3.0, 1.1, 0.45}, {2.0, 0.5, 0.2}, {2.1, 1.55, 0.25}};
  all.resize(std::size_t(holes));
  return fqm_test::rectangle_with_holes(4, 2, all, size);
}

} // namespace

// The annulus r1 < |z| < r2, inner circle fixed at the end of leg 1 (weight w1), outer at the
// end of leg 2 (weight w2): the map is u = a log r + b, the harmonic function equal to w1 on
// r1 and -w2 on r2, read as (leg 1, u) where u > 0 and (leg 2, -u) where u < 0.  The maximum
// nodal error must decrease under refinement at a rate close to 2; the energy converges to
// 2 pi (w1 + w2)^2 / log(r2 / r1).
BOOST_AUTO_TEST_CASE(annulus_is_a_log_r_plus_b_and_converges)
{
  const double r1 = 0.5, r2 = 2, w1 = 1, w2 = 2;
  const double exact_energy = 2 * fqm_test::pi * (w1 + w2) * (w1 + w2) / std::log(r2 / r1);
  std::vector<double> hs = {0.2, 0.1, 0.05}, errors, energy_errors;
  for(double h : hs) {
    Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(fqm_test::annulus(r1, r2, int(2 * fqm_test::pi * r2 / h), h));
    const auto rep = FQM::analyze_plain_foliation_feasibility(m);
    BOOST_REQUIRE(rep.ok());
    BOOST_REQUIRE_EQUAL(rep.boundary_loops.size(), 2u);
    const auto p0 = m.point(rep.boundary_loops[0].vertices[0]);
    const std::size_t inner = std::hypot(p0.x(), p0.y()) < 1 ? 0 : 1;
    std::vector<double> w(2);
    w[inner] = w1;
    w[1 - inner] = w2;
    const auto star = FQM::make_plain_metric_star_graph(rep, FQMP::boundary_weights(w));
    auto phi = m.add_property_map<SM_vertex, Star_point>("v:phi").first;
    const auto r = FQM::compute_plain_harmonic_map(m, rep, star, phi);
    BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
    BOOST_CHECK_LE(r.residual, 1e-10);
    double err = 0;
    std::size_t crossing_checked = 0;
    for(SM_vertex v : vertices(m)) {
      const double rr = std::hypot(m.point(v).x(), m.point(v).y());
      const double u = w1 - (w1 + w2) * std::log(rr / r1) / std::log(r2 / r1);
      const Star_point p = phi[v];
      const double val = p.is_center() ? 0 : (p.edge == inner ? p.t : -p.t);
      if(!p.is_center()) BOOST_CHECK(p.edge == inner || p.edge == 1 - inner);
      err = std::max(err, std::abs(val - u));
      // away from the level set u = 0 the leg is the one of the sign of u
      if(std::abs(u) > 0.1) {
        BOOST_CHECK_EQUAL(p.edge, u > 0 ? inner : 1 - inner);
        ++crossing_checked;
      }
    }
    BOOST_CHECK_GT(crossing_checked, 0u);
    errors.push_back(err);
    energy_errors.push_back(std::abs(r.energy - exact_energy) / exact_energy);
    BOOST_TEST_MESSAGE("annulus h = " << h << ": max error " << err << ", energy error " << energy_errors.back()
                       << ", factorisations " << r.factorizations);
  }
  BOOST_CHECK_LT(errors.back(), 2e-3);
  for(std::size_t k = 1; k < hs.size(); ++k) {
    const double rate = std::log(errors[k - 1] / errors[k]) / std::log(hs[k - 1] / hs[k]);
    const double energy_rate = std::log(energy_errors[k - 1] / energy_errors[k]) / std::log(hs[k - 1] / hs[k]);
    BOOST_TEST_MESSAGE("rates: nodal " << rate << ", energy " << energy_rate);
    BOOST_CHECK_GT(rate, 1.4);
    BOOST_CHECK_GT(energy_rate, 1.6);
  }
}

// The intrinsic Delaunay Laplacian: non-negative interior weights, no flip on cocircular ties
// of a regular grid, and (planar domain) the exact Dirichlet energy of a linear function,
// whatever the flips (an intrinsic triangulation of a flat domain interpolates it exactly).
BOOST_AUTO_TEST_CASE(intrinsic_delaunay_laplacian)
{
  namespace I = CGAL::Foliation_quad_meshing::internal;
  auto build = [](const Surface_mesh& m) {
    I::Intrinsic_triangulation it;
    it.build(m, get(CGAL::vertex_point, m), get(CGAL::vertex_index, m), fqm_test::K().compute_squared_distance_3_object());
    return it;
  };
  {
    // a regular grid of right isosceles triangles: every interior edge is a cocircular tie
    Surface_mesh grid = fqm_test::to_mesh<Surface_mesh>(fqm_test::rectangle_grid(1, 1, 8, 8));
    I::Intrinsic_triangulation it = build(grid);
    BOOST_CHECK_EQUAL(it.make_delaunay(1e-10, 100000), 0);
  }
  // a sheared, jittered grid: many obtuse triangles
  fqm_test::Soup s = fqm_test::rectangle_grid(2, 1, 16, 8);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for(auto& p : s.points) {
    const bool border = p.x() == 0 || p.y() == 0 || std::abs(p.x() - 2) < 1e-12 || std::abs(p.y() - 1) < 1e-12;
    const double dx = border ? 0 : jitter(gen) / 8, dy = border ? 0 : jitter(gen) / 8;
    p = fqm_test::Point_3(p.x() + 0.6 * p.y() + dx, p.y() + dy, 0);
  }
  Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(s);
  I::Intrinsic_triangulation it = build(m);
  std::size_t negative_before = 0;
  for(const auto& e : it.cotangent_weights()) if(!e.on_border && e.w < 0) ++negative_before;
  const long flips = it.make_delaunay(1e-10, 100000);
  BOOST_CHECK_GT(negative_before, 0u);
  BOOST_CHECK_GT(flips, 0);
  const auto weights = it.cotangent_weights();
  double energy_x = 0, energy_y = 0, area = 0;
  for(const auto& e : weights) {
    if(!e.on_border) BOOST_CHECK_GE(e.w, -1e-10);
    const auto p = m.point(SM_vertex(Surface_mesh::size_type(e.i))), q = m.point(SM_vertex(Surface_mesh::size_type(e.j)));
    energy_x += e.w * (p.x() - q.x()) * (p.x() - q.x());
    energy_y += e.w * (p.y() - q.y()) * (p.y() - q.y());
  }
  for(std::size_t f = 0; f < it.number_of_faces(); ++f)
    area += I::Intrinsic_triangulation::triangle_area(it.len[3 * f], it.len[3 * f + 1], it.len[3 * f + 2]);
  BOOST_CHECK_CLOSE(area, 2.0, 1e-9);      // the parallelogram (2 x 1, sheared)
  BOOST_CHECK_CLOSE(energy_x, area, 1e-8); // |grad x|^2 = 1
  BOOST_CHECK_CLOSE(energy_y, area, 1e-8);
}

// Production and reference solvers agree on 2, 3, 4 and 5 boundaries with unequal weights;
// both energy histories never increase.
BOOST_AUTO_TEST_CASE(production_matches_reference)
{
  const std::vector<std::vector<double> > weights = {{1.0, 0.6}, {0.8, 0.5, 1.0}, {0.4, 0.9, 0.6, 1.2}, {0.3, 0.5, 0.8, 0.6, 1.0}};
  for(int holes = 1; holes <= 4; ++holes) {
    Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(holes_domain(holes, 0.09));
    const auto rep = FQM::analyze_plain_foliation_feasibility(m);
    BOOST_REQUIRE(rep.ok());
    BOOST_REQUIRE_EQUAL(rep.boundary_loops.size(), std::size_t(holes + 1));
    const auto star = FQM::make_plain_metric_star_graph(rep, FQMP::boundary_weights(hole_weights(m, rep, weights[holes - 1])));
    auto a = m.add_property_map<SM_vertex, Star_point>("v:a").first;
    auto b = m.add_property_map<SM_vertex, Star_point>("v:b").first;
    const auto rp = FQM::compute_plain_harmonic_map(m, rep, star, a);
    const auto rr = FQM::compute_plain_harmonic_map(m, rep, star, b,
                      FQMP::harmonic_map_tolerance(FQMP::use_reference_solver(true), 1e-14));
    BOOST_REQUIRE_MESSAGE(rp.ok(), rp.message);
    BOOST_REQUIRE_MESSAGE(rr.ok(), rr.message);
    BOOST_TEST_MESSAGE(holes + 1 << " boundaries, " << m.number_of_vertices() << " vertices: production "
                       << rp.factorizations << " factorisations, " << rp.sweeps << " sweeps, " << rp.number_of_center_vertices
                       << " at the centre; reference " << rr.sweeps << " sweeps; energies " << rp.energy << " " << rr.energy);
    BOOST_CHECK_LE(std::abs(rp.energy - rr.energy), 1e-10 * rr.energy);
    BOOST_CHECK_LE(max_distance(to_vector(m, a), to_vector(m, b)), 1e-8);
    BOOST_CHECK_LE(rp.factorizations, 10u);
    check_non_increasing(rp.energy_history);
    check_non_increasing(rr.energy_history);
    // every leg is used near its boundary
    std::vector<bool> used(star.number_of_edges(), false);
    for(SM_vertex v : vertices(m)) if(!a[v].is_center()) used[a[v].edge] = true;
    for(bool u : used) BOOST_CHECK(u);
  }
}

// Different initial maps (random warm starts, the centre, the harmonic-measure start)
// converge to the same map: the minimiser is unique.
BOOST_AUTO_TEST_CASE(uniqueness_from_different_starts)
{
  Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(holes_domain(3, 0.1));
  const auto rep = FQM::analyze_plain_foliation_feasibility(m);
  BOOST_REQUIRE(rep.ok());
  const auto star = FQM::make_plain_metric_star_graph(rep, FQMP::boundary_weights(hole_weights(m, rep, {0.4, 0.9, 0.6, 1.2})));
  auto ref = m.add_property_map<SM_vertex, Star_point>("v:ref").first;
  const auto r0 = FQM::compute_plain_harmonic_map(m, rep, star, ref);
  BOOST_REQUIRE(r0.ok());
  auto start = m.add_property_map<SM_vertex, Star_point>("v:start").first;
  auto out = m.add_property_map<SM_vertex, Star_point>("v:out").first;
  for(int seed = 0; seed < 4; ++seed) {
    std::mt19937 gen(seed);
    std::uniform_int_distribution<int> leg(-1, int(star.number_of_edges()) - 1);
    std::uniform_real_distribution<double> t(0, 1);
    for(SM_vertex v : vertices(m)) {
      const int l = seed == 0 ? -1 : leg(gen);
      start[v] = l < 0 ? Star_point() : Star_point{std::size_t(l), t(gen) * star.weight(std::size_t(l))};
    }
    const auto r = FQM::compute_plain_harmonic_map(m, rep, star, out, FQMP::initial_harmonic_map(start));
    BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
    BOOST_TEST_MESSAGE("start " << seed << ": " << r.factorizations << " factorisations, " << r.sweeps << " sweeps");
    BOOST_CHECK_LE(std::abs(r.energy - r0.energy), 1e-10 * r0.energy);
    BOOST_CHECK_LE(max_distance(to_vector(m, ref), to_vector(m, out)), 1e-8);
    check_non_increasing(r.energy_history);
  }
}

// The sparse solver is selectable; every choice gives the same map.
BOOST_AUTO_TEST_CASE(sparse_solver_is_selectable)
{
  Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(holes_domain(2, 0.1));
  const auto rep = FQM::analyze_plain_foliation_feasibility(m);
  const auto star = FQM::make_plain_metric_star_graph(rep, FQMP::boundary_weights(hole_weights(m, rep, {0.8, 0.5, 1.0})));
  auto a = m.add_property_map<SM_vertex, Star_point>("v:a").first;
  auto b = m.add_property_map<SM_vertex, Star_point>("v:b").first;
  typedef Eigen::SparseMatrix<double> M;
  const auto r0 = FQM::compute_plain_harmonic_map(m, rep, star, a,
                    CGAL::parameters::sparse_linear_solver(CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<M> >()));
  BOOST_REQUIRE(r0.ok());
  const auto r1 = FQM::compute_plain_harmonic_map(m, rep, star, b,
                    CGAL::parameters::sparse_linear_solver(CGAL::Eigen_solver_traits<Eigen::SparseLU<M> >()));
  BOOST_REQUIRE(r1.ok());
  BOOST_CHECK_LE(std::abs(r0.energy - r1.energy), 1e-10 * r0.energy);
  BOOST_CHECK_LE(max_distance(to_vector(m, a), to_vector(m, b)), 1e-8);
#ifdef CGAL_FQM_USE_CHOLMOD
  const auto r2 = FQM::compute_plain_harmonic_map(m, rep, star, b,
                    CGAL::parameters::sparse_linear_solver(CGAL::Eigen_solver_traits<Eigen::CholmodSupernodalLLT<M> >()));
  BOOST_REQUIRE(r2.ok());
  BOOST_CHECK_LE(std::abs(r0.energy - r2.energy), 1e-10 * r0.energy);
  BOOST_CHECK_LE(max_distance(to_vector(m, a), to_vector(m, b)), 1e-8);
#endif
}

BOOST_AUTO_TEST_CASE(invalid_parameters_are_reported)
{
  Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(holes_domain(1, 0.2));
  const auto rep = FQM::analyze_plain_foliation_feasibility(m);
  auto a = m.add_property_map<SM_vertex, Star_point>("v:a").first;
  const auto wrong = FQM::make_metric_star_graph(std::vector<std::size_t>{0, 1, 2});
  BOOST_CHECK(FQM::compute_plain_harmonic_map(m, rep, wrong, a).status == FQM::Status::INVALID_PARAMETER);
  const auto star = FQM::make_plain_metric_star_graph(rep);
  BOOST_CHECK(FQM::compute_graph_valued_harmonic_map(m, star, CGAL::Constant_property_map<SM_vertex, int>(-1), a).status ==
              FQM::Status::INVALID_PARAMETER);
  BOOST_CHECK(FQM::compute_graph_valued_harmonic_map(m, star, CGAL::Constant_property_map<SM_vertex, int>(5), a).status ==
              FQM::Status::INVALID_PARAMETER);
  BOOST_CHECK(FQM::compute_plain_harmonic_map(m, rep, star, a, FQMP::harmonic_map_tolerance(-1.)).status ==
              FQM::Status::INVALID_PARAMETER);
  // a tiny factorisation budget still converges (exact sweeps take over) or says it did not
  const auto r = FQM::compute_plain_harmonic_map(m, rep, star, a, FQMP::maximum_number_of_factorizations(0));
  BOOST_CHECK(r.status == FQM::Status::OK || r.status == FQM::Status::NOT_CONVERGED);
}

// ---------------------------------------------------------------------------------------
// Corner-preserving method: the partial double cover and the one-sheet problem.

namespace {

struct Cover_case
{
  const char* name;
  fqm_test::Soup soup;
  double hole_weight, side_weight;
};

std::vector<Cover_case> cover_cases()
{
  return {
    {"centred hole", fqm_test::rectangle_with_holes(3, 2, {{1.5, 1.0, 0.45}}, 0.1), 1.0, 1.0},
    // a large hole near the bottom side, weight 3x the sides': its region reaches that side
    {"large hole near a side", fqm_test::rectangle_with_holes(4, 2, {{2.0, 0.62, 0.45}}, 0.09), 3.0, 1.0},
    {"two holes", fqm_test::rectangle_with_holes(4, 2, {{1.0, 1.0, 0.4}, {3.0, 0.9, 0.3}}, 0.1), 2.0, 1.0},
  };
}

template <typename Mesh>
struct Built_cover
{
  FQM::Partial_double_cover<Mesh> cover;
  FQM::Metric_star_graph star;
};

template <typename Mesh>
bool build_cover(const Mesh& m, int tagging, double hole_weight, double side_weight, Built_cover<Mesh>& out)
{
  const auto rep = FQM::analyze_corner_preserving_feasibility(m);
  BOOST_REQUIRE_MESSAGE(rep.ok(), rep.message);
  const FQM::Status st = FQM::make_partial_double_cover(m, rep, out.cover, FQMP::tagging(tagging));
  BOOST_REQUIRE_MESSAGE(st == FQM::Status::OK, out.cover.message());
  std::vector<double> w;
  for(const auto& b : out.cover.boundaries())
    w.push_back(b.kind == FQM::Partial_double_cover<Mesh>::Boundary_kind::CORNER_FREE_LOOP ? hole_weight : side_weight);
  out.star = FQM::make_metric_star_graph(out.cover.boundary_partners(), FQMP::boundary_weights(w));
  BOOST_REQUIRE(out.star.status == FQM::Status::OK);
  return true;
}

} // namespace

// The map on the cover, solved on D itself, is invariant under the sheet swap:
// phi(swap(d)) = sigma(phi(d)), sigma the partner involution of the star.
BOOST_AUTO_TEST_CASE(cover_map_is_swap_symmetric)
{
  for(const Cover_case& c : cover_cases())
    for(int tagging = 0; tagging < 2; ++tagging) {
      Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(c.soup);
      Built_cover<Surface_mesh> bc;
      build_cover(m, tagging, c.hole_weight, c.side_weight, bc);
      const auto& D = bc.cover.mesh();
      std::vector<Star_point> phi(D.number_of_vertices());
      const auto r = FQM::compute_cover_harmonic_map(bc.cover, bc.star, CGAL::make_property_map(phi),
                                                     FQMP::solve_on_one_sheet(false));
      BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
      double asym = 0;
      std::size_t glued_center = 0;
      for(auto d : vertices(D)) {
        Star_point p = phi[std::size_t(d)];
        if(!p.is_center()) p.edge = bc.star.partner[p.edge];
        asym = std::max(asym, FQM::star_distance(p, phi[std::size_t(bc.cover.swap(d))]));
        if(bc.cover.is_glued(d) && phi[std::size_t(d)].is_center()) ++glued_center;
        // a fixed point of the swap maps to a fixed point of the star
        if(bc.cover.is_glued(d) && !phi[std::size_t(d)].is_center())
          BOOST_CHECK_EQUAL(bc.star.partner[phi[std::size_t(d)].edge], phi[std::size_t(d)].edge);
      }
      BOOST_TEST_MESSAGE(c.name << ", tagging " << tagging << ": " << D.number_of_vertices() << " cover vertices, "
                         << r.factorizations << " factorisations, asymmetry " << asym << ", glued vertices at the centre "
                         << glued_center);
      BOOST_CHECK_LE(asym, 1e-9);
      check_non_increasing(r.energy_history);
    }
}

// Cover vs one-sheet problem: cover energy = 2 x one-sheet energy and the same values on the
// input's sheet, including the case where the hole's region reaches a glued segment (then
// glued vertices sit exactly at the centre).  Without the restriction of glued vertices to
// swap-invariant legs, the one-sheet energy is wrong in that case.
BOOST_AUTO_TEST_CASE(cover_equals_twice_one_sheet)
{
  bool some_region_reaches_a_glued_segment = false;
  for(const Cover_case& c : cover_cases())
    for(int tagging = 0; tagging < 2; ++tagging) {
      Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(c.soup);
      Built_cover<Surface_mesh> bc;
      build_cover(m, tagging, c.hole_weight, c.side_weight, bc);
      const auto& D = bc.cover.mesh();
      const auto& S = bc.cover.sheet();
      std::vector<Star_point> phi_d(D.number_of_vertices()), phi_s(S.number_of_vertices()), phi_u(S.number_of_vertices());
      const auto rd = FQM::compute_cover_harmonic_map(bc.cover, bc.star, CGAL::make_property_map(phi_d),
                                                      FQMP::solve_on_one_sheet(false));
      const auto rs = FQM::compute_one_sheet_harmonic_map(bc.cover, bc.star, CGAL::make_property_map(phi_s));
      BOOST_REQUIRE_MESSAGE(rd.ok(), rd.message);
      BOOST_REQUIRE_MESSAGE(rs.ok(), rs.message);
      BOOST_CHECK_LE(std::abs(rd.energy - 2 * rs.energy), 1e-12 * rd.energy);
      double diff = 0;
      std::size_t glued_center = 0;
      for(auto s : vertices(S)) {
        diff = std::max(diff, FQM::star_distance(phi_s[std::size_t(s)], phi_d[std::size_t(bc.cover.cover_vertex(s, 0))]));
        if(bc.cover.is_glued_sheet_vertex(s) && bc.cover.sheet_boundary_of(s) < 0 && phi_s[std::size_t(s)].is_center())
          ++glued_center;
      }
      BOOST_CHECK_LE(diff, 1e-9);
      // the default cover computation goes through the one-sheet problem and agrees too
      std::vector<Star_point> phi_fast(D.number_of_vertices());
      const auto rf = FQM::compute_cover_harmonic_map(bc.cover, bc.star, CGAL::make_property_map(phi_fast));
      BOOST_REQUIRE(rf.ok());
      BOOST_CHECK_LE(std::abs(rf.energy - rd.energy), 1e-12 * rd.energy);
      BOOST_CHECK_LE(max_distance(phi_fast, phi_d), 1e-9);
      // reference solver on the one-sheet problem
      const auto rr = FQM::compute_one_sheet_harmonic_map(bc.cover, bc.star, CGAL::make_property_map(phi_u),
                        FQMP::harmonic_map_tolerance(FQMP::use_reference_solver(true), 1e-14));
      BOOST_REQUIRE(rr.ok());
      BOOST_CHECK_LE(std::abs(rr.energy - rs.energy), 1e-10 * rs.energy);
      BOOST_CHECK_LE(max_distance(phi_u, phi_s), 1e-8);
      // the unrestricted one-sheet problem (glued vertices free to take any leg)
      const auto ru = FQM::compute_graph_valued_harmonic_map(
        S, bc.star,
        boost::make_function_property_map<SM_vertex, int>([&bc](SM_vertex s) { return bc.cover.sheet_boundary_of(s); }),
        CGAL::make_property_map(phi_u));
      BOOST_REQUIRE(ru.ok());
      BOOST_TEST_MESSAGE(c.name << ", tagging " << tagging << ": E_D " << rd.energy << ", 2 E_S " << 2 * rs.energy
                         << ", unrestricted 2 E " << 2 * ru.energy << ", glued vertices at the centre " << glued_center
                         << ", clamped glued weights " << rs.number_of_clamped_free_border_weights
                         << ", factorisations D/S " << rd.factorizations << "/" << rs.factorizations);
      if(glued_center > 0) {
        some_region_reaches_a_glued_segment = true;
        BOOST_CHECK_LT(ru.energy, rs.energy * (1 - 1e-6)); // the restriction is active
      } else {
        BOOST_CHECK_LE(std::abs(ru.energy - rs.energy), 1e-10 * rs.energy);
      }
    }
  BOOST_CHECK(some_region_reaches_a_glued_segment);
}

// Curved inputs, on Surface_mesh and Polyhedron_3: production = reference, both mesh types
// give the same map, and curved cover = 2 x one-sheet.
BOOST_AUTO_TEST_CASE_TEMPLATE(curved_inputs, Mesh, fqm_test::Mesh_types)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  const fqm_test::Soup flat = holes_domain(2, 0.12);
  const std::vector<std::pair<const char*, std::function<fqm_test::Point_3(const fqm_test::Point_3&)> > > maps = {
    {"saddle", [](const fqm_test::Point_3& p) { return fqm_test::on_saddle(p, 0.4, 2, 1); }},
    {"cylinder", [](const fqm_test::Point_3& p) { return fqm_test::on_cylinder(p, 1.2); }},
    {"sphere", [](const fqm_test::Point_3& p) { return fqm_test::on_sphere(p, 3, 2, 1); }},
  };
  for(const auto& f : maps) {
    const fqm_test::Soup soup = fqm_test::mapped(flat, f.second);
    Mesh m = fqm_test::to_mesh<Mesh>(soup);
    Surface_mesh sm = fqm_test::to_mesh<Surface_mesh>(soup);
    const auto rep = FQM::analyze_plain_foliation_feasibility(m);
    const auto srep = FQM::analyze_plain_foliation_feasibility(sm);
    BOOST_REQUIRE(rep.ok());
    const auto star = FQM::make_plain_metric_star_graph(rep, FQMP::boundary_weights(hole_weights(m, rep, {0.5, 0.8, 1.0})));
    const auto sstar = FQM::make_plain_metric_star_graph(srep, FQMP::boundary_weights(hole_weights(sm, srep, {0.5, 0.8, 1.0})));
    Map_holder<Mesh> a(m), b(m);
    Map_holder<Surface_mesh> c(sm);
    const auto rp = FQM::compute_plain_harmonic_map(m, rep, star, a.map);
    const auto rr = FQM::compute_plain_harmonic_map(m, rep, star, b.map,
                      FQMP::harmonic_map_tolerance(FQMP::use_reference_solver(true), 1e-14));
    const auto rs = FQM::compute_plain_harmonic_map(sm, srep, sstar, c.map);
    BOOST_REQUIRE_MESSAGE(rp.ok(), rp.message);
    BOOST_REQUIRE_MESSAGE(rr.ok(), rr.message);
    BOOST_REQUIRE(rs.ok());
    BOOST_TEST_MESSAGE(f.first << ": energy " << rp.energy << ", " << rp.number_of_flips << " flips, "
                       << rp.factorizations << " factorisations");
    BOOST_CHECK_LE(std::abs(rp.energy - rr.energy), 1e-10 * rr.energy);
    BOOST_CHECK_LE(max_distance(to_vector(m, a.map), to_vector(m, b.map)), 1e-8);
    BOOST_CHECK_LE(std::abs(rp.energy - rs.energy), 1e-12 * rs.energy);
    check_non_increasing(rp.energy_history);
    // the same soup gives the same vertex order in both mesh types: same values
    std::vector<Star_point> va = to_vector(m, a.map), vc = to_vector(sm, c.map);
    std::vector<double> ta, tc;
    for(const auto& p : va) ta.push_back(p.t);
    for(const auto& p : vc) tc.push_back(p.t);
    std::sort(ta.begin(), ta.end());
    std::sort(tc.begin(), tc.end());
    double d = 0;
    for(std::size_t k = 0; k < ta.size(); ++k) d = std::max(d, std::abs(ta[k] - tc[k]));
    BOOST_CHECK_LE(d, 1e-9);
    (void)sizeof(vertex_descriptor);
  }
  // a curved cover: rectangle with a hole on the saddle
  {
    Mesh m = fqm_test::to_mesh<Mesh>(fqm_test::mapped(fqm_test::rectangle_with_holes(3, 2, {{1.5, 0.8, 0.45}}, 0.12),
                                     [](const fqm_test::Point_3& p) { return fqm_test::on_saddle(p, 0.3, 1.5, 1); }));
    Built_cover<Mesh> bc;
    build_cover(m, 0, 2.0, 1.0, bc);
    std::vector<Star_point> phi_d(bc.cover.mesh().number_of_vertices()), phi_s(bc.cover.sheet().number_of_vertices());
    const auto rd = FQM::compute_cover_harmonic_map(bc.cover, bc.star, CGAL::make_property_map(phi_d), FQMP::solve_on_one_sheet(false));
    const auto rs = FQM::compute_one_sheet_harmonic_map(bc.cover, bc.star, CGAL::make_property_map(phi_s));
    BOOST_REQUIRE(rd.ok());
    BOOST_REQUIRE(rs.ok());
    BOOST_CHECK_LE(std::abs(rd.energy - 2 * rs.energy), 1e-12 * rd.energy);
  }
}
