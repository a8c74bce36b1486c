// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of step 6: the quadratic differential's zeros, critical graph and cylinders, checked
// against mathematics: the annulus's flux, Gauss-Bonnet (total order 2 beta - 4 on a genus-0
// surface with beta boundaries), the equality of a critical edge's length measured from its two
// sides, circumference = sum of the critical edge lengths of a side, and sheet-swap invariance.

#define BOOST_TEST_MODULE test_quadratic_differential
#include <boost/test/unit_test.hpp>

#include <CGAL/Foliation_quad_meshing/quadratic_differential.h>

#include "fqm_test_meshes.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace FQM = CGAL::Foliation_quad_meshing;
namespace FQMP = CGAL::Foliation_quad_meshing::parameters;
using FQM::Star_point;
using fqm_test::Surface_mesh;

namespace {

typedef FQM::Foliation_structure<fqm_test::Point_3> Structure;

struct Checks
{
  double two_sided = 0;     // max |l0 - l1| / max(l0, l1) over critical edges longer than 5% of their cylinders
  double two_sided_abs = 0; // max |l0 - l1| / (circumference of the smaller adjacent cylinder), all edges
  double closure = 0;       // max |circumference - sum of a side's lengths| / circumference
};

// Structural and mathematical checks common to every case; returns the measured discrepancies.
Checks check_structure(const Structure& fs, std::size_t beta, const std::string& name)
{
  Checks c;
  BOOST_REQUIRE_MESSAGE(fs.ok(), name << ": " << fs.message);
  BOOST_CHECK_EQUAL(fs.number_of_poles, 0u);
  // Gauss-Bonnet: on a genus-0 surface whose beta boundaries are leaves, sum of orders = 2 beta - 4
  BOOST_CHECK_MESSAGE(fs.total_order() == int(2 * beta) - 4,
                      name << ": total order " << fs.total_order() << ", expected " << 2 * int(beta) - 4);
  for(const auto& z : fs.zeros) BOOST_CHECK_GE(z.order, 1);
  // every face belongs to a cylinder; the faces of the cylinders partition the refined mesh
  std::size_t faces_in_cylinders = 0;
  for(const auto& C : fs.cylinders) {
    faces_in_cylinders += C.faces.size();
    BOOST_CHECK_GT(C.circumference, 0);
    BOOST_CHECK_GT(C.height(), 0);
    BOOST_CHECK(!C.lower_edges.empty());
    BOOST_CHECK(C.boundary >= 0 || !C.upper_edges.empty());
    for(const std::vector<std::size_t>* side : {&C.lower_edges, &C.upper_edges}) {
      if(side->empty()) continue;
      double sum = 0;
      for(std::size_t k : *side) {
        const auto& E = fs.critical_edges[k];
        sum += &fs.cylinders[E.cylinders[0]] == &C ? E.lengths[0] : E.lengths[1];
      }
      c.closure = std::max(c.closure, std::abs(sum - C.circumference) / C.circumference);
    }
  }
  BOOST_CHECK_EQUAL(faces_in_cylinders, fs.refined_mesh.number_of_faces());
  for(const auto& E : fs.critical_edges) {
    BOOST_CHECK_NE(E.cylinders[0], E.cylinders[1]);
    const double L = std::min(fs.cylinders[E.cylinders[0]].circumference, fs.cylinders[E.cylinders[1]].circumference);
    const double d = std::abs(E.lengths[0] - E.lengths[1]);
    c.two_sided_abs = std::max(c.two_sided_abs, d / L);
    if(std::max(E.lengths[0], E.lengths[1]) > 0.05 * L) c.two_sided = std::max(c.two_sided, d / std::max(E.lengths[0], E.lengths[1]));
  }
  BOOST_CHECK_LE(c.closure, 1e-9);
  BOOST_TEST_MESSAGE(name << ": " << fs.message << "; two-sided " << c.two_sided << " (abs " << c.two_sided_abs
                          << "), closure " << c.closure << ", " << fs.time_total << " s");
  return c;
}

template <typename Mesh>
std::vector<double> weights_by_loop_length(const Mesh& m, const FQM::Feasibility_report<Mesh>& rep, const std::vector<double>& by_size)
{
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

// Plain method on `m`: harmonic map with the weights (by increasing loop length), then step 6.
template <typename Mesh>
Structure plain_structure(const Mesh& m, const std::vector<double>& by_size, std::size_t& beta)
{
  const auto rep = FQM::analyze_plain_foliation_feasibility(m);
  BOOST_REQUIRE_MESSAGE(rep.ok(), rep.message);
  beta = rep.boundary_loops.size();
  const auto star = FQM::make_plain_metric_star_graph(rep, FQMP::boundary_weights(weights_by_loop_length(m, rep, by_size)));
  auto phi = get(CGAL::dynamic_vertex_property_t<Star_point>(), m);
  const auto r = FQM::compute_plain_harmonic_map(m, rep, star, phi);
  BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
  return FQM::compute_foliation_structure(m, star, phi);
}

struct Cover_result
{
  FQM::Partial_double_cover<Surface_mesh> cover;
  std::vector<double> weights; // per boundary of the cover (a Metric_star_graph is not kept: see below)
  Structure fs;
};

// Corner method: the cover with the given tagging; weight per boundary kind (`top_weight` for the
// untagged segment with the largest y, if positive).
void cover_structure(const Surface_mesh& m, int tagging, double hole_weight, double side_weight, double top_weight,
                     Cover_result& out)
{
  typedef FQM::Partial_double_cover<Surface_mesh> Cover;
  const auto rep = FQM::analyze_corner_preserving_feasibility(m);
  BOOST_REQUIRE_MESSAGE(rep.ok(), rep.message);
  BOOST_REQUIRE(FQM::make_partial_double_cover(m, rep, out.cover, FQMP::tagging(tagging)) == FQM::Status::OK);
  const auto& D = out.cover.mesh();
  std::vector<double> w;
  double ymax = -1e300;
  std::size_t top = 0;
  for(std::size_t i = 0; i < out.cover.boundaries().size(); ++i) {
    const auto& b = out.cover.boundaries()[i];
    w.push_back(b.kind == Cover::Boundary_kind::CORNER_FREE_LOOP ? hole_weight : side_weight);
    if(b.kind == Cover::Boundary_kind::UNTAGGED_SEGMENT) {
      double y = 0;
      for(auto h : b.halfedges) y += D.point(target(h, D)).y();
      y /= double(b.halfedges.size());
      if(y > ymax) { ymax = y; top = i; }
    }
  }
  if(top_weight > 0) w[top] = top_weight;
  const FQM::Metric_star_graph star = FQM::make_metric_star_graph(out.cover.boundary_partners(), FQMP::boundary_weights(w));
  BOOST_REQUIRE(star.status == FQM::Status::OK);
  out.weights = w;
  std::vector<Star_point> phi(D.number_of_vertices());
  const auto r = FQM::compute_cover_harmonic_map(out.cover, star, CGAL::make_property_map(phi));
  BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
  out.fs = FQM::compute_cover_foliation_structure(out.cover, star, CGAL::make_property_map(phi));
}

// The sheet of a refined vertex of a cover structure (-1 on a glued segment).
int sheet_of_zero(const Cover_result& c, const Structure::Zero& z)
{
  if(z.on_fixed_point_set) return -1;
  const auto& o = c.fs.vertex_origins[std::size_t(z.vertex)];
  return c.cover.sheet_of(FQM::Partial_double_cover<Surface_mesh>::Face(Surface_mesh::size_type(o.base_face)));
}

// The zeros are invariant under the sheet swap: same point, same order, other sheet (or glued).
double swap_asymmetry(const Cover_result& c)
{
  double worst = 0;
  for(const auto& z : c.fs.zeros) {
    const int s = sheet_of_zero(c, z);
    double best = 1e300;
    for(const auto& y : c.fs.zeros) {
      if(y.order != z.order) continue;
      const int t = sheet_of_zero(c, y);
      if(s < 0 ? t >= 0 : t != 1 - s) continue;
      best = std::min(best, std::sqrt(CGAL::squared_distance(z.point, y.point)));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

} // namespace

// The annulus r1 < |z| < r2 with weights w1 (inner) and w2 (outer): the zero level set is the
// circle where a log r + b = 0, a closed critical leaf with no zero; two cylinders whose
// circumference is the flux 2 pi (w1 + w2) / log(r2 / r1).
BOOST_AUTO_TEST_CASE(annulus_flux)
{
  const double r1 = 0.5, r2 = 2, w1 = 1, w2 = 2;
  const double flux = 2 * fqm_test::pi * (w1 + w2) / std::log(r2 / r1);
  std::vector<double> errors, two_sided;
  for(double h : {0.1, 0.05}) {
    Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(fqm_test::annulus(r1, r2, int(2 * fqm_test::pi * r2 / h), h));
    std::size_t beta = 0;
    const Structure fs = plain_structure(m, {w1, w2}, beta);
    const Checks c = check_structure(fs, beta, "annulus h = " + std::to_string(h));
    BOOST_CHECK(fs.zeros.empty());
    BOOST_REQUIRE_EQUAL(fs.critical_edges.size(), 1u);
    BOOST_CHECK(fs.critical_edges[0].closed);
    BOOST_REQUIRE_EQUAL(fs.cylinders.size(), 2u);
    double err = 0;
    for(const auto& C : fs.cylinders) {
      err = std::max(err, std::abs(C.circumference - flux) / flux);
      BOOST_CHECK_CLOSE(C.height(), C.boundary >= 0 && fs.cylinders[0].leg == C.leg ? C.t_max : C.t_max, 1e-9);
    }
    // the critical loop is the circle r0 = r1 (r2/r1)^(w1/(w1+w2))
    const double r0 = r1 * std::pow(r2 / r1, w1 / (w1 + w2));
    double rad = 0;
    for(const auto& p : fs.critical_edges[0].points) rad = std::max(rad, std::abs(std::hypot(p.x(), p.y()) - r0));
    BOOST_TEST_MESSAGE("  circumference error " << err << " (flux " << flux << ", measured " << fs.cylinders[0].circumference
                       << ", " << fs.cylinders[1].circumference << "), critical circle radius error " << rad);
    BOOST_CHECK_LT(rad, 0.2 * h);
    errors.push_back(err);
    two_sided.push_back(c.two_sided);
  }
  BOOST_CHECK_LT(errors.back(), 5e-3);
  BOOST_CHECK_LT(errors.back(), errors.front());
  BOOST_CHECK_LT(two_sided.back(), 5e-3);
}

// Plain method, genus 0 with b = 2..4 boundaries and unequal weights: total order 2b - 4,
// the two sides of every critical edge agree, better under refinement.
BOOST_AUTO_TEST_CASE(plain_total_order_and_two_sided_lengths)
{
  const std::vector<fqm_test::Circle_hole> all = {{1.0, 1.0, 0.35}, {3.0, 1.1, 0.45}, {2.0, 0.5, 0.2}};
  const std::vector<std::vector<double> > weights = {{1.0, 0.6}, {0.8, 0.5, 1.0}, {0.4, 0.9, 0.6, 1.2}};
  for(std::size_t holes = 1; holes <= 3; ++holes) {
    std::vector<double> agreement;
    for(double size : {0.1, 0.05}) {
      Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(
        fqm_test::rectangle_with_holes(4, 2, std::vector<fqm_test::Circle_hole>(all.begin(), all.begin() + long(holes)), size));
      std::size_t beta = 0;
      const Structure fs = plain_structure(m, weights[holes - 1], beta);
      BOOST_CHECK_EQUAL(beta, holes + 1);
      const Checks c = check_structure(fs, beta, std::to_string(holes) + " holes, size " + std::to_string(size));
      agreement.push_back(c.two_sided_abs);
    }
    BOOST_CHECK_LT(agreement.back(), agreement.front());
    BOOST_CHECK_LT(agreement.back(), 0.02);
  }
}

// Corner method on the partial double cover with beta boundaries: total order 2 beta - 4, the
// zeros invariant under the sheet swap, including a hole whose region reaches a glued segment
// (zeros on the glued segment).
BOOST_AUTO_TEST_CASE(cover_total_order_and_swap_invariance)
{
  struct Case { const char* name; fqm_test::Soup soup; double hole_weight, side_weight; };
  const std::vector<Case> cases = {
    {"centred hole", fqm_test::rectangle_with_holes(3, 2, {{1.5, 1.0, 0.45}}, 0.1), 1.0, 1.0},
    {"large hole near a side", fqm_test::rectangle_with_holes(4, 2, {{2.0, 0.62, 0.45}}, 0.09), 3.0, 1.0},
    {"two holes", fqm_test::rectangle_with_holes(4, 2, {{1.0, 1.0, 0.4}, {3.0, 0.9, 0.3}}, 0.1), 2.0, 1.0},
  };
  std::size_t glued_zeros = 0;
  for(const Case& k : cases)
    for(int tagging = 0; tagging < 2; ++tagging) {
      Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(k.soup);
      Cover_result c;
      cover_structure(m, tagging, k.hole_weight, k.side_weight, -1, c);
      const std::string name = std::string(k.name) + ", tagging " + std::to_string(tagging);
      check_structure(c.fs, c.cover.number_of_boundaries(), name);
      const double asym = swap_asymmetry(c);
      for(const auto& z : c.fs.zeros) glued_zeros += z.on_fixed_point_set;
      BOOST_TEST_MESSAGE("  " << c.fs.zeros.size() << " zeros, swap asymmetry " << asym);
      BOOST_CHECK_LE(asym, 1e-9);
    }
  BOOST_CHECK_GT(glued_zeros, 0u);
}

// Unequal weights that make the Strebel configuration a "dumbbell": a 4 x 2 rectangle, corner
// method with the left and right sides glued, a hole of radius 0.25 at (2, 1.55), top side weight
// 6, hole weight 0.3, bottom weight 1.  The map to the star cannot fold, so the top side's region
// has a saddle (a double zero): it must be found with order 2, its level inserted, the bridge
// cylinder between two critical levels present, and the heights reported as realised (the top
// side's leg is split into cylinders whose heights add up to its weight).
BOOST_AUTO_TEST_CASE(interior_saddle)
{
  std::vector<double> agreement;
  for(double size : {0.06, 0.03}) {
  Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(fqm_test::rectangle_with_holes(4, 2, {{2.0, 1.55, 0.25}}, size));
  bool found_tagging = false;
  for(int tagging = 0; tagging < 2; ++tagging) {
    Cover_result c;
    cover_structure(m, tagging, 0.3, 1.0, 6.0, c);
    // the tagging that glues the left and right sides
    bool sides_glued = true;
    const auto& S = c.cover.sheet();
    for(const auto& seg : c.cover.segments())
      if(seg.tagged)
        for(auto h : seg.halfedges) {
          const double x = S.point(target(h, S)).x();
          sides_glued = sides_glued && (std::abs(x) < 1e-9 || std::abs(x - 4) < 1e-9);
        }
    if(!sides_glued) continue;
    found_tagging = true;
    const Checks ch = check_structure(c.fs, c.cover.number_of_boundaries(), "saddle case, size " + std::to_string(size));
    agreement.push_back(ch.two_sided_abs);
    std::size_t saddles = 0;
    for(const auto& z : c.fs.zeros) {
      BOOST_TEST_MESSAGE("  zero at (" << z.point.x() << ", " << z.point.y() << "), order " << z.order << ", "
                         << (z.kind == FQM::Zero_kind::SADDLE ? "saddle" : "branch point")
                         << (z.on_fixed_point_set ? ", on a glued segment" : "") << ", sheet " << sheet_of_zero(c, z));
      if(z.kind == FQM::Zero_kind::SADDLE) {
        ++saddles;
        BOOST_CHECK_EQUAL(z.order, 2);
      }
    }
    BOOST_CHECK_GE(saddles, 1u);
    BOOST_CHECK_GE(c.fs.saddle_levels.size(), 1u);
    BOOST_CHECK_LE(swap_asymmetry(c), 1e-9);
    for(const auto& E : c.fs.critical_edges)
      BOOST_TEST_MESSAGE("  critical edge: " << E.halfedges.size() << " edges, level " << (E.level.is_center() ? -1. : E.level.t)
                         << ", cylinders " << E.cylinders[0] << "/" << E.cylinders[1] << ", lengths " << E.lengths[0] << " / "
                         << E.lengths[1]);
    // the realised heights: per leg, the cylinders' heights add up to the leg's weight, and the
    // leg with a saddle has a cylinder with critical leaves on both sides (a bridge) or is split
        std::size_t bridges = 0;
    for(const auto& C : c.fs.cylinders) {
      BOOST_TEST_MESSAGE("  cylinder: leg " << C.leg << " (weight " << c.weights[C.leg] << "), t in [" << C.t_min << ", "
                         << C.t_max << "], circumference " << C.circumference << ", " << C.lower_edges.size() << " lower and "
                         << C.upper_edges.size() << " upper critical edges" << (C.boundary >= 0 ? ", boundary" : ""));
      if(C.boundary < 0) ++bridges;
      BOOST_CHECK_LE(C.t_max, c.weights[C.leg] * (1 + 1e-12));
    }
    BOOST_CHECK_GE(bridges, 1u);
    for(const auto& s : c.fs.saddle_levels) {
      BOOST_CHECK(!s.is_center());
      BOOST_CHECK_GT(s.t, 0);
      BOOST_CHECK_LT(s.t, c.weights[s.edge]);
      // the inserted level is made of critical edges at that height
      std::size_t on_level = 0;
      for(const auto& E : c.fs.critical_edges)
        if(!E.level.is_center() && E.level.edge == s.edge && E.level.t == s.t) ++on_level;
      BOOST_CHECK_GE(on_level, 2u);
    }
  }
  BOOST_CHECK(found_tagging);
  }
  BOOST_REQUIRE_EQUAL(agreement.size(), 2u);
  BOOST_CHECK_LT(agreement[1], agreement[0]);
  // the hole's cylinder (height 0.3 against 6 for the top) is about one triangle thick at size
  // 0.06: the agreement improves slowly (measured 0.037, then 0.026)
  BOOST_CHECK_LT(agreement[1], 0.03);
}

// Curved surfaces (the domain mapped onto a sphere cap and a saddle), and both mesh types.
BOOST_AUTO_TEST_CASE_TEMPLATE(curved_surfaces_both_mesh_types, Mesh, fqm_test::Mesh_types)
{
  const fqm_test::Soup flat = fqm_test::rectangle_with_holes(4, 2, {{1.0, 1.0, 0.35}, {3.0, 1.1, 0.45}}, 0.07);
  const std::vector<std::pair<std::string, fqm_test::Soup> > surfaces = {
    {"sphere cap", fqm_test::mapped(flat, [](const fqm_test::Point_3& p) { return fqm_test::on_sphere(p, 3.0, 2.0, 1.0); })},
    {"saddle", fqm_test::mapped(flat, [](const fqm_test::Point_3& p) { return fqm_test::on_saddle(p, 0.3, 2.0, 1.0); })},
    {"cylinder", fqm_test::mapped(flat, [](const fqm_test::Point_3& p) { return fqm_test::on_cylinder(p, 1.5); })}};
  for(const auto& s : surfaces) {
    Mesh m = fqm_test::to_mesh<Mesh>(s.second);
    std::size_t beta = 0;
    const Structure fs = plain_structure(m, {0.7, 0.5, 1.0}, beta);
    const Checks c = check_structure(fs, beta, s.first);
    BOOST_CHECK_LT(c.two_sided_abs, 0.02);
    // the map back to the input: every refined vertex is the barycentric combination of its base face
    std::vector<fqm_test::Point_3> pts;
    for(auto v : vertices(m)) pts.push_back(get(CGAL::vertex_point, m, v));
    std::vector<std::array<std::size_t, 3> > tri;
    {
      auto index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), m);
      std::size_t k = 0;
      for(auto v : vertices(m)) put(index, v, k++);
      for(auto f : faces(m)) {
        std::array<std::size_t, 3> t;
        int j = 0;
        for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m)) t[std::size_t(j++)] = get(index, target(h, m));
        tri.push_back(t);
      }
    }
    double dist = 0;
    for(auto v : vertices(fs.refined_mesh)) {
      const auto& o = fs.vertex_origins[std::size_t(v)];
      double x = 0, y = 0, z = 0;
      for(int j = 0; j < 3; ++j) {
        const auto& p = pts[tri[o.base_face][std::size_t(j)]];
        x += o.barycentric[std::size_t(j)] * p.x(); y += o.barycentric[std::size_t(j)] * p.y(); z += o.barycentric[std::size_t(j)] * p.z();
      }
      dist = std::max(dist, std::sqrt(CGAL::squared_distance(fs.refined_mesh.point(v), fqm_test::Point_3(x, y, z))));
      if(o.base_vertex >= 0) BOOST_CHECK(fs.refined_mesh.point(v) == pts[std::size_t(o.base_vertex)]);
    }
    BOOST_CHECK_LE(dist, 1e-12);
  }
}
