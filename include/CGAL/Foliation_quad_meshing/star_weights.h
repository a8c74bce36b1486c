// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Automatic star-graph weights (cylinder heights) that even out the surface size of the quads,
// chosen together with the tagging of the corner-preserving method.

#ifndef CGAL_FOLIATION_QUAD_MESHING_STAR_WEIGHTS_H
#define CGAL_FOLIATION_QUAD_MESHING_STAR_WEIGHTS_H

#include <CGAL/Foliation_quad_meshing/feasibility.h>
#include <CGAL/Foliation_quad_meshing/graph_valued_harmonic_map.h>
#include <CGAL/Foliation_quad_meshing/internal/star_weights_objective.h>
#include <CGAL/Foliation_quad_meshing/metric_star_graph.h>
#include <CGAL/Foliation_quad_meshing/parameters.h>
#include <CGAL/Foliation_quad_meshing/partial_double_cover.h>
#include <CGAL/Foliation_quad_meshing/quad_extraction.h>
#include <CGAL/Foliation_quad_meshing/quad_mesh_quality.h>
#include <CGAL/Foliation_quad_meshing/quadratic_differential.h>
#include <CGAL/Foliation_quad_meshing/status.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {

namespace fqm_np {
enum weight_ratio_range_t { weight_ratio_range };
enum weight_search_passes_t { weight_search_passes };
enum weight_search_tolerance_t { weight_search_tolerance };
enum weight_scan_points_t { weight_scan_points };
enum prefer_even_sizes_t { prefer_even_sizes };
} // namespace fqm_np

namespace parameters {
#ifndef DOXYGEN_RUNNING
CGAL_FQM_ADD_NAMED_PARAMETER(weight_ratio_range, weight_ratio_range)
CGAL_FQM_ADD_NAMED_PARAMETER(weight_search_passes, weight_search_passes)
CGAL_FQM_ADD_NAMED_PARAMETER(weight_search_tolerance, weight_search_tolerance)
CGAL_FQM_ADD_NAMED_PARAMETER(weight_scan_points, weight_scan_points)
CGAL_FQM_ADD_NAMED_PARAMETER(prefer_even_sizes, prefer_even_sizes)
#endif
} // namespace parameters

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the result of `choose_star_weights()` and `choose_plain_star_weights()`.

  <b>Objective.</b> On a face where the height `f` of the harmonic map has gradient
  `grad f`, a quad of flat size `delta` has surface size `delta / |grad f|`; the log of the
  local quad size is `log(delta) - log|grad f|`. The objective is the area-weighted variance,
  over the faces, of `log|grad f|` (the conformal factor of the flat metric `|Phi|`), with
  `f` the piecewise-linear height of the map, its sign flipped on the vertices that are not on
  the leg of the face's highest vertex (so that `f` is smooth across the zero level set). It
  is `0` when every quad has the same surface size, and it is invariant under scaling all
  weights by one factor (the map, hence `grad f`, scales by that factor), so only the weight
  ratios are free. Faces with `|grad f|` below `1e-3` times its area-weighted mean (regions
  collapsed onto the centre) count at that floor, which penalises them.

  <b>Search.</b> One log-weight per orbit of the sheet swap on the boundaries (an untagged
  segment is its own orbit; the two copies of a corner-free loop form one orbit; each loop of
  the plain method is its own orbit), the orbit of boundary `0` being fixed at weight `1`, in
  the safe range where every two weights are within a factor `weight_ratio_range` of each
  other (default `10`: below ratios of about `0.05` clusters of zeros collapse onto the glued
  segments and give bad quads). The objective is not unimodal (measured on a plate with two
  holes: local minima at hole weights 0.1 and 2), so the search has two stages:
  -# a scan of one common factor on the "hole" orbits (the corner-free loops of the cover; for
     the plain method every orbit but that of boundary `0`) on `weight_scan_points` values
     spaced evenly in log over `[1/R, R]`, `R = weight_ratio_range`;
  -# coordinate descent, each coordinate by golden section on its log-weight to
     `weight_search_tolerance`, for at most `weight_search_passes` passes (stopping after a pass
     without progress); in the first pass the hole orbits stay within one grid step of the scan's
     optimum, the others search their whole safe interval.

  <b>Cost.</b> Each evaluation is one harmonic map (for the corner-preserving method the
  one-sheet map, whose objective equals that on the cover by the sheet-swap symmetry), warm
  started from the last one with each leg rescaled, solved to tolerance `1e-7` instead of the
  default `1e-10` (the objective needs far less); no quad extraction. With the defaults (7 scan
  points, 1 pass, tolerance 0.2) a cover with `k` free orbits of which `g` are holes costs about
  `7 + 6 g + 9 (k - g)` evaluations: 19 for a plate with one hole, 25 with two holes.
*/
struct Star_weight_choice
{
  /// `Status::OK`; `Status::INVALID_PARAMETER` for unusable search parameters; the harmonic
  /// map's status if the equal-weight map failed
  Status status = Status::OK;
  /// a sentence describing the choice, or the failure
  std::string message;
  /// the chosen weights, one per boundary of the surface being foliated (in the order of the
  /// star graph), the orbit of boundary `0` at weight `1`; swapped boundaries share a weight
  std::vector<double> weights;
  /// the orbit index of each boundary (orbits numbered by their smallest boundary)
  std::vector<std::size_t> orbit;
  /// the number of orbits (one more than the number of free parameters)
  std::size_t number_of_orbits = 0;
  /// the objective at the chosen weights
  double objective = std::numeric_limits<double>::infinity();
  /// the objective at equal weights (the search's start; `objective <= equal_weights_objective`)
  double equal_weights_objective = std::numeric_limits<double>::infinity();
  /// the number of faces at the gradient floor for the chosen weights
  std::size_t number_of_floored_faces = 0;
  /// the number of objective evaluations (harmonic maps), the equal-weight one included
  std::size_t number_of_evaluations = 0;
  /// seconds spent
  double time = 0;
  /// `true` iff `status == Status::OK`
  bool ok() const { return status == Status::OK; }
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief returns the size-evenness objective of `Star_weight_choice` for a graph-valued map
  `phi` on the triangle mesh `tm`: the area-weighted variance over the faces of
  `log|grad f|`, `f` the signed piecewise-linear height of `phi`.

  \tparam TriangleMesh a model of `FaceListGraph`
  \tparam StarPointMap a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
          as key type and `Star_point` as value type
  \param tm the mesh the map is defined on
  \param phi the map, e.g. from `compute_plain_harmonic_map()`
  \param np optional named parameters: `vertex_point_map` (default `boost::get(CGAL::vertex_point, tm)`)
  \return the objective (`+infinity` if every face has zero area or zero gradient)
*/
template <typename TriangleMesh, typename StarPointMap, typename NamedParameters = parameters::Default_named_parameters>
double evaluate_star_weight_objective(const TriangleMesh& tm, StarPointMap phi,
                                      const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, tm));
  std::vector<internal::Sw_face_sample> samples;
  samples.reserve(faces(tm).size());
  for(auto f : faces(tm)) {
    double p[3][3];
    Star_point s[3];
    int k = 0;
    for(auto v : vertices_around_face(halfedge(f, tm), tm)) {
      if(k == 3) break;
      const auto& q = get(vpm, v);
      p[k][0] = CGAL::to_double(q.x()); p[k][1] = CGAL::to_double(q.y()); p[k][2] = CGAL::to_double(q.z());
      s[k] = get(phi, v);
      ++k;
    }
    if(k == 3) samples.push_back(internal::sw_face_sample(p, s));
  }
  std::size_t clamped = 0;
  return internal::sw_log_variance(samples, 1e-3, clamped);
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief returns the coefficient of variation (standard deviation over mean) of the edge lengths
  of a polygon mesh, the measure of quad size evenness of the benchmarks.

  \tparam PolygonMesh a model of `FaceListGraph`
  \param pm the mesh
  \param np optional named parameters: `vertex_point_map`
*/
template <typename PolygonMesh, typename NamedParameters = parameters::Default_named_parameters>
double edge_length_variation(const PolygonMesh& pm, const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, pm));
  double s = 0, s2 = 0;
  std::size_t n = 0;
  for(auto e : edges(pm)) {
    const auto& a = get(vpm, source(e, pm));
    const auto& b = get(vpm, target(e, pm));
    const double l = std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b)));
    s += l; s2 += l * l; ++n;
  }
  if(n == 0 || !(s > 0)) return 0;
  const double m = s / double(n);
  return std::sqrt((std::max)(0., s2 / double(n) - m * m)) / m;
}

namespace internal {

struct Sw_options
{
  double log_range = std::log(10.);
  std::size_t passes = 1;
  double tolerance = 0.2;
  std::size_t scan_points = 7;
  std::string error;
};

template <typename NamedParameters>
Sw_options sw_options(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Sw_options o;
  const double R = choose_parameter(get_parameter(np, fqm_np::weight_ratio_range), 10.);
  o.passes = std::size_t(choose_parameter(get_parameter(np, fqm_np::weight_search_passes), std::size_t(1)));
  o.tolerance = choose_parameter(get_parameter(np, fqm_np::weight_search_tolerance), 0.2);
  o.scan_points = std::size_t(choose_parameter(get_parameter(np, fqm_np::weight_scan_points), std::size_t(7)));
  if(!(R >= 1) || !std::isfinite(R)) o.error = "weight_ratio_range must be finite and at least 1";
  else if(!(o.tolerance > 0)) o.error = "weight_search_tolerance must be positive";
  o.log_range = std::log(R);
  return o;
}

// The search shared by both methods. `evaluate(weights, objective&, floored&)` returns the map's status.
inline Star_weight_choice sw_search(const std::vector<std::size_t>& partner, const std::vector<bool>& in_group, const Sw_options& o,
                                    const std::function<Status(const std::vector<double>&, double&, std::size_t&)>& evaluate)
{
  const auto t0 = std::chrono::steady_clock::now();
  Star_weight_choice c;
  const std::size_t n = partner.size();
  c.orbit.assign(n, 0);
  std::vector<std::size_t> orbit_root;
  for(std::size_t i = 0; i < n; ++i) {
    const std::size_t r = (std::min)(i, partner[i] < n ? partner[i] : i);
    if(r == i) { c.orbit[i] = orbit_root.size(); orbit_root.push_back(i); }
    else c.orbit[i] = c.orbit[r];
  }
  c.number_of_orbits = orbit_root.size();
  c.weights.assign(n, 1.);
  if(!o.error.empty()) {
    c.status = Status::INVALID_PARAMETER;
    c.message = o.error;
    return c;
  }
  auto weights_of = [&](const std::vector<double>& x) {
    std::vector<double> w(n);
    for(std::size_t i = 0; i < n; ++i) w[i] = std::exp(x[c.orbit[i]]);
    return w;
  };
  std::size_t floored = 0;
  const Status s0 = evaluate(c.weights, c.equal_weights_objective, floored);
  ++c.number_of_evaluations;
  if(s0 != Status::OK && s0 != Status::NOT_CONVERGED) {
    c.status = s0;
    c.message = "the equal-weight harmonic map failed";
    c.time = seconds_since(t0);
    return c;
  }
  std::vector<double> x(c.number_of_orbits, 0.);
  double best_seen = c.equal_weights_objective;
  c.number_of_floored_faces = floored;
  const std::function<double(const std::vector<double>&)> f = [&](const std::vector<double>& y) {
    double v = std::numeric_limits<double>::infinity();
    std::size_t fl = 0;
    const Status s = evaluate(weights_of(y), v, fl);
    ++c.number_of_evaluations;
    if(!((s == Status::OK || s == Status::NOT_CONVERGED) && std::isfinite(v))) return std::numeric_limits<double>::infinity();
    if(v < best_seen) { best_seen = v; c.number_of_floored_faces = fl; }
    return v;
  };
  // stage A: one common factor on the group's orbits (the holes), on a coarse grid
  std::vector<std::size_t> group;
  for(std::size_t k = 1; k < c.number_of_orbits; ++k)
    if(in_group[orbit_root[k]]) group.push_back(k);
  double best = c.equal_weights_objective;
  const double step = o.scan_points > 1 ? 2 * o.log_range / double(o.scan_points - 1) : std::numeric_limits<double>::infinity();
  if(o.scan_points > 1) best = sw_group_scan(x, group, o.log_range, o.scan_points, f, best);
  // stage B: coordinate descent; in its first pass the group's orbits stay within one grid step
  std::vector<double> half_width(c.number_of_orbits, std::numeric_limits<double>::infinity());
  if(o.scan_points > 1)
    for(std::size_t k : group) half_width[k] = step;
  best = sw_coordinate_search(x, o.log_range, o.passes, o.tolerance, f, best, half_width);
  c.weights = weights_of(x);
  c.objective = best;
  std::ostringstream msg;
  msg << "weights";
  for(double w : c.weights) msg << " " << w;
  msg << ": objective " << c.objective << " (equal weights " << c.equal_weights_objective << "), "
      << c.number_of_evaluations << " evaluations";
  c.message = msg.str();
  c.time = seconds_since(t0);
  return c;
}

// A read-write property map into a vector through a vertex index map.
template <typename Key, typename VIM>
struct Sw_indexed_map
{
  typedef Key key_type;
  typedef Star_point value_type;
  typedef Star_point& reference;
  typedef boost::lvalue_property_map_tag category;
  std::vector<Star_point>* v;
  VIM vim;
  friend Star_point& get(const Sw_indexed_map& m, Key x) { return (*m.v)[std::size_t(get(m.vim, x))]; }
  friend void put(const Sw_indexed_map& m, Key x, const Star_point& p) { (*m.v)[std::size_t(get(m.vim, x))] = p; }
};

// Scales the warm start to new weights (t on leg e times w_new[e] / w_old[e]).
inline void sw_rescale(std::vector<Star_point>& phi, const std::vector<double>& w_old, const std::vector<double>& w_new)
{
  for(Star_point& p : phi)
    if(!p.is_center() && p.edge < w_old.size()) p.t *= w_new[p.edge] / w_old[p.edge];
}

} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief chooses the star weights of the corner-preserving method for one partial double cover
  (one tagging) so that the quads have sizes as even as possible (see `Star_weight_choice`).

  Pass the result to `make_metric_star_graph(cover, parameters::boundary_weights(choice.weights))`.

  \param cover a partial double cover built by `make_partial_double_cover()`
  \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones
    listed below, and the solver parameters of `compute_one_sheet_harmonic_map()`, forwarded
    (its `initial_harmonic_map` is replaced by the search's warm start)
  \cgalNamedParamsBegin
    \cgalParamNBegin{weight_ratio_range}
      \cgalParamDescription{the safe range: every two weights stay within this factor of each other}
      \cgalParamType{`double`, at least `1`}
      \cgalParamDefault{`10`}
    \cgalParamNEnd
    \cgalParamNBegin{weight_search_passes}
      \cgalParamDescription{the largest number of coordinate-descent passes over the free log-weights}
      \cgalParamType{`std::size_t`}
      \cgalParamDefault{`1`}
    \cgalParamNEnd
    \cgalParamNBegin{weight_scan_points}
      \cgalParamDescription{the number of values of the common hole factor scanned first (`0` or `1`: no scan)}
      \cgalParamType{`std::size_t`}
      \cgalParamDefault{`7`}
    \cgalParamNEnd
    \cgalParamNBegin{weight_search_tolerance}
      \cgalParamDescription{the golden-section tolerance, in log-weight}
      \cgalParamType{`double`}
      \cgalParamDefault{`0.2`}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \return the choice; its objective is never larger than the equal-weight objective
*/
template <typename TriangleMesh, typename GeomTraits, typename NamedParameters = parameters::Default_named_parameters>
Star_weight_choice choose_star_weights(const Partial_double_cover<TriangleMesh, GeomTraits>& cover,
                                       const NamedParameters& np = parameters::default_values())
{
  typedef typename Partial_double_cover<TriangleMesh, GeomTraits>::Vertex Vertex;
  const auto& S = cover.sheet();
  const std::vector<std::size_t> partner = cover.boundary_partners();
  std::vector<Star_point> phi(S.number_of_vertices()), warm;
  std::vector<double> last_w;
  auto evaluate = [&](const std::vector<double>& w, double& value, std::size_t& floored) -> Status {
    const Metric_star_graph star = make_metric_star_graph(partner, parameters::boundary_weights(w));
    if(star.status != Status::OK) return star.status;
    Harmonic_map_report r;
    if(last_w.empty())
      r = compute_one_sheet_harmonic_map(cover, star, internal::Vector_vertex_map<Vertex, Star_point>{&phi},
                                         parameters::harmonic_map_tolerance(np, 1e-7));
    else {
      warm = phi;
      internal::sw_rescale(warm, last_w, w);
      r = compute_one_sheet_harmonic_map(
        cover, star, internal::Vector_vertex_map<Vertex, Star_point>{&phi},
        parameters::initial_harmonic_map(parameters::harmonic_map_tolerance(np, 1e-7),
                                         internal::Vector_vertex_map<Vertex, Star_point>{&warm}));
    }
    if(r.status != Status::OK && r.status != Status::NOT_CONVERGED) { last_w.clear(); return r.status; }
    last_w = w;
    std::vector<internal::Sw_face_sample> samples;
    samples.reserve(S.number_of_faces());
    for(auto f : faces(S)) {
      double p[3][3];
      Star_point s[3];
      int k = 0;
      for(Vertex v : vertices_around_face(S.halfedge(f), S)) {
        if(k == 3) break;
        const auto& q = S.point(v);
        p[k][0] = CGAL::to_double(q.x()); p[k][1] = CGAL::to_double(q.y()); p[k][2] = CGAL::to_double(q.z());
        s[k] = phi[std::size_t(v)];
        ++k;
      }
      if(k == 3) samples.push_back(internal::sw_face_sample(p, s));
    }
    value = internal::sw_log_variance(samples, 1e-3, floored);
    return r.status;
  };
  std::vector<bool> hole(partner.size(), false);
  for(std::size_t i = 0; i < partner.size(); ++i)
    hole[i] = cover.boundaries()[i].kind == Partial_double_cover<TriangleMesh, GeomTraits>::Boundary_kind::CORNER_FREE_LOOP;
  return internal::sw_search(partner, hole, internal::sw_options(np), evaluate);
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief chooses the star weights of the plain method (one leg per boundary loop of `report`)
  so that the quads have sizes as even as possible (see `Star_weight_choice`).

  Pass the result to `make_plain_metric_star_graph(report, parameters::boundary_weights(choice.weights))`.

  \param tm the input mesh
  \param report its feasibility analysis (`analyze_plain_foliation_feasibility()`)
  \param np the named parameters of `choose_star_weights()`, and those of
    `compute_plain_harmonic_map()` (forwarded; `vertex_point_map` is also used by the objective)
  \return the choice; its objective is never larger than the equal-weight objective
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Star_weight_choice choose_plain_star_weights(const TriangleMesh& tm, const Feasibility_report<TriangleMesh>& report,
                                             const NamedParameters& np = parameters::default_values())
{
  const auto vim = get_initialized_vertex_index_map(tm, np);
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef internal::Sw_indexed_map<vertex_descriptor, std::remove_const_t<decltype(vim)> > Indexed_map;
  std::vector<std::size_t> partner(report.boundary_loops.size());
  for(std::size_t i = 0; i < partner.size(); ++i) partner[i] = i;
  std::vector<Star_point> phi(vertices(tm).size()), warm;
  std::vector<double> last_w;
  auto evaluate = [&](const std::vector<double>& w, double& value, std::size_t& floored) -> Status {
    const Metric_star_graph star = make_metric_star_graph(partner, parameters::boundary_weights(w));
    if(star.status != Status::OK) return star.status;
    Harmonic_map_report r;
    if(last_w.empty())
      r = compute_plain_harmonic_map(tm, report, star, Indexed_map{&phi, vim}, parameters::harmonic_map_tolerance(np, 1e-7));
    else {
      warm = phi;
      internal::sw_rescale(warm, last_w, w);
      r = compute_plain_harmonic_map(tm, report, star, Indexed_map{&phi, vim},
                                     parameters::initial_harmonic_map(parameters::harmonic_map_tolerance(np, 1e-7),
                                                                      Indexed_map{&warm, vim}));
    }
    if(r.status != Status::OK && r.status != Status::NOT_CONVERGED) { last_w.clear(); return r.status; }
    last_w = w;
    using parameters::choose_parameter;
    using parameters::get_parameter;
    const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, tm));
    std::vector<internal::Sw_face_sample> samples;
    for(auto f : faces(tm)) {
      double p[3][3];
      Star_point s[3];
      int k = 0;
      for(auto v : vertices_around_face(halfedge(f, tm), tm)) {
        if(k == 3) break;
        const auto& q = get(vpm, v);
        p[k][0] = CGAL::to_double(q.x()); p[k][1] = CGAL::to_double(q.y()); p[k][2] = CGAL::to_double(q.z());
        s[k] = phi[std::size_t(get(vim, v))];
        ++k;
      }
      if(k == 3) samples.push_back(internal::sw_face_sample(p, s));
    }
    value = internal::sw_log_variance(samples, 1e-3, floored);
    return r.status;
  };
  return internal::sw_search(partner, std::vector<bool>(partner.size(), true), internal::sw_options(np), evaluate);
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief one configuration (tagging and weights) tried by `choose_star_weights_and_tagging()`.
*/
struct Star_weight_candidate
{
  /// the tagging, `0` or `1`
  int tagging = 0;
  /// `true` for the automatic weights, `false` for equal (or user-given) weights
  bool automatic = true;
  /// the weights (cover boundary order)
  std::vector<double> weights;
  /// the size-evenness objective of these weights (see `Star_weight_choice`)
  double objective = std::numeric_limits<double>::infinity();
  /// the objective at equal weights for this tagging
  double equal_weights_objective = std::numeric_limits<double>::infinity();
  /// `Status::OK` iff every step up to the quad mesh succeeded
  Status status = Status::OK;
  /// what happened
  std::string message;
  /// the quality of its quad mesh (meaningful if `status == Status::OK`)
  Quad_mesh_quality quality;
  /// its number of quads
  std::size_t number_of_quads = 0;
  /// the coefficient of variation of its quad edge lengths (`edge_length_variation()`)
  double edge_length_variation = 0;
  /// `true` iff OK, structurally valid, minimum scaled Jacobian at least `0.3` and maximum aspect ratio at most `4`
  bool meets_quality_bar = false;
  /// seconds spent on this candidate (weight search included)
  double time = 0;
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the result of `choose_star_weights_and_tagging()`.
*/
struct Star_weight_and_tagging_choice
{
  /// `Status::OK` iff a candidate produced a quad mesh; otherwise the status of the last failure
  Status status = Status::OK;
  /// why this candidate
  std::string message;
  /// the tagging kept
  int tagging = -1;
  /// the weights kept (cover boundary order)
  std::vector<double> weights;
  /// `true` iff the kept weights are the automatic ones
  bool automatic = false;
  /// the index of the kept candidate in `candidates`
  std::size_t chosen = 0;
  /// every configuration tried, with its objective value and quality
  std::vector<Star_weight_candidate> candidates;
  /// the objective evaluations (harmonic maps) of the weight searches
  std::size_t number_of_evaluations = 0;
  /// total seconds
  double time = 0;
  /// `true` iff `status == Status::OK`
  bool ok() const { return status == Status::OK; }
};

namespace internal {

inline bool sw_good(const Star_weight_candidate& a)
{
  return a.status == Status::OK && a.quality.is_structurally_valid() && a.quality.min_scaled_jacobian >= 0.5 &&
         a.quality.max_aspect_ratio <= 4;
}

// The entry points' order: OK, structurally valid, min scaled Jacobian (by more than 0.02),
// max aspect ratio (by more than 1%), then the lower objective. With `even_first`, two
// candidates that both have min scaled Jacobian >= 0.5 and max aspect <= 4 compare by objective.
inline bool sw_better(const Star_weight_candidate& a, const Star_weight_candidate& b, bool even_first)
{
  if((a.status == Status::OK) != (b.status == Status::OK)) return a.status == Status::OK;
  if(a.status != Status::OK) return false;
  if(a.quality.is_structurally_valid() != b.quality.is_structurally_valid()) return a.quality.is_structurally_valid();
  if(even_first && sw_good(a) && sw_good(b) && a.objective != b.objective) return a.objective < b.objective;
  if(std::abs(a.quality.min_scaled_jacobian - b.quality.min_scaled_jacobian) > 0.02)
    return a.quality.min_scaled_jacobian > b.quality.min_scaled_jacobian;
  if(std::abs(a.quality.max_aspect_ratio - b.quality.max_aspect_ratio) >
     0.01 * (std::max)(a.quality.max_aspect_ratio, b.quality.max_aspect_ratio))
    return a.quality.max_aspect_ratio < b.quality.max_aspect_ratio;
  return a.objective < b.objective;
}

} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief chooses the tagging and the star weights of the corner-preserving method together,
  and builds the quad mesh of the configuration kept (steps 3 to 7).

  For each tagging (only the one given by `tagging`, if passed): the partial double cover, the
  automatic weights of `choose_star_weights()` (or the weights of `boundary_weights`, if passed),
  the harmonic map, the foliation structure, the quad mesh (with the `number_of_quads` or
  `target_edge_length` of `np`) and its quality (`evaluate_quad_mesh_quality()`). Candidates
  below the quality bar (minimum scaled Jacobian below `0.3` or maximum aspect ratio above `4`)
  are rejected. Among the others the order is: a quad mesh built, structurally valid; then, by
  default (`prefer_even_sizes(true)`), if both have minimum scaled Jacobian at least `0.5` and
  maximum aspect ratio at most `4`, the lower objective (more even quad sizes); otherwise, and
  always with `prefer_even_sizes(false)`, the entry points' criterion: higher minimum scaled
  Jacobian by more than `0.02`, lower maximum aspect ratio by more than 1%, then the lower
  objective. (Measured on a plate with two holes: tagging 0 gives edge-length variation 0.31 with
  min scaled Jacobian 0.64, tagging 1 gives 0.52 with 0.68; the entry points' criterion alone
  keeps the latter.) If no automatic candidate meets the bar, the
  equal-weight configurations of the taggings are tried as well and compete under the same rule;
  if none meets the bar, the best of all is kept.

  \cgalNamedParamsBegin
    \cgalParamNBegin{prefer_even_sizes}
      \cgalParamDescription{if `true`, candidates of acceptable quality compare by the objective first}
      \cgalParamType{`bool`}
      \cgalParamDefault{`true`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  Cost: the weight searches (see `Star_weight_choice`) plus one harmonic map, foliation
  structure and quad extraction per tagging (twice that when the fallback runs).

  \tparam TriangleMesh a model of `FaceListGraph`
  \tparam QuadMesh a model of `MutableFaceGraph` with an internal point property map
  \param tm the input mesh
  \param report `analyze_corner_preserving_feasibility(tm, np)`
  \param quads receives the quad mesh of the configuration kept (cleared if none succeeded)
  \param np the named parameters of `make_partial_double_cover()`, `choose_star_weights()`,
    `compute_cover_harmonic_map()`, `compute_cover_foliation_structure()` and
    `extract_corner_preserving_quad_mesh()`, forwarded; `tagging` and `boundary_weights` restrict the choice
*/
template <typename TriangleMesh, typename QuadMesh, typename NamedParameters = parameters::Default_named_parameters>
Star_weight_and_tagging_choice
choose_star_weights_and_tagging(const TriangleMesh& tm, const Feasibility_report<TriangleMesh>& report, QuadMesh& quads,
                                const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename internal::Get_traits<TriangleMesh, NamedParameters>::type GT;
  typedef Partial_double_cover<TriangleMesh, GT> Cover;
  const auto t0 = std::chrono::steady_clock::now();
  Star_weight_and_tagging_choice out;
  const bool forced_tagging = !parameters::is_default_parameter<NamedParameters, fqm_np::tagging_t>::value;
  const bool forced_weights = !parameters::is_default_parameter<NamedParameters, fqm_np::boundary_weights_t>::value;
  const bool even_first = choose_parameter(get_parameter(np, fqm_np::prefer_even_sizes), true);
  std::vector<int> taggings;
  if(forced_tagging) taggings.push_back(choose_parameter(get_parameter(np, fqm_np::tagging), 0));
  else taggings = {0, 1};

  std::vector<QuadMesh> meshes;
  auto run = [&](int t, bool automatic, const std::vector<double>* given) {
    const auto tc = std::chrono::steady_clock::now();
    Star_weight_candidate c;
    c.tagging = t;
    c.automatic = automatic;
    meshes.emplace_back();
    QuadMesh& qm = meshes.back();
    Cover cover;
    c.status = make_partial_double_cover(tm, report, cover, parameters::tagging(np, t));
    if(c.status != Status::OK) {
      c.message = "partial double cover: " + cover.message();
      out.candidates.push_back(c);
      return;
    }
    if(given != nullptr) c.weights = *given;
    else if(automatic) {
      const Star_weight_choice w = choose_star_weights(cover, np);
      out.number_of_evaluations += w.number_of_evaluations;
      c.weights = w.weights;
      c.objective = w.objective;
      c.equal_weights_objective = w.equal_weights_objective;
      if(!w.ok()) { c.status = w.status; c.message = "weight search: " + w.message; out.candidates.push_back(c); return; }
    } else
      c.weights.assign(cover.number_of_boundaries(), 1.);
    const Metric_star_graph star = make_metric_star_graph(cover, parameters::boundary_weights(c.weights));
    if(star.status != Status::OK) { c.status = star.status; c.message = star.message; out.candidates.push_back(c); return; }
    std::vector<Star_point> phi(cover.mesh().number_of_vertices());
    const auto phimap = internal::Vector_vertex_map<typename Cover::Vertex, Star_point>{&phi};
    const Harmonic_map_report hr = compute_cover_harmonic_map(cover, star, phimap, np);
    if(!(hr.status == Status::OK || hr.status == Status::NOT_CONVERGED)) {
      c.status = hr.status; c.message = "harmonic map: " + hr.message; out.candidates.push_back(c); return;
    }
    if(!automatic || given != nullptr) {
      // the objective of these weights, on the cover (equal to the one-sheet value)
      c.objective = evaluate_star_weight_objective(cover.mesh(), phimap);
    }
    const auto fs = compute_cover_foliation_structure(cover, star, phimap, np);
    if(!fs.ok()) { c.status = Status::INVALID_FOLIATION; c.message = "foliation: " + fs.message; out.candidates.push_back(c); return; }
    const Quad_extraction_report qr = extract_corner_preserving_quad_mesh(cover, fs, qm, np);
    if(!qr.ok()) { c.status = qr.status; c.message = "quad extraction: " + qr.message; out.candidates.push_back(c); return; }
    c.quality = evaluate_quad_mesh_quality(qm, tm, Method::CORNER_PRESERVING, parameters::default_values(), np);
    c.number_of_quads = qr.number_of_quads;
    c.edge_length_variation = edge_length_variation(qm);
    c.meets_quality_bar = c.quality.is_structurally_valid() && c.quality.min_scaled_jacobian >= 0.3 &&
                          c.quality.max_aspect_ratio <= 4;
    c.time = internal::seconds_since(tc);
    std::ostringstream m;
    m << "tagging " << t << (automatic ? ", automatic" : ", equal") << " weights: " << c.number_of_quads
      << " quads, min SJ " << c.quality.min_scaled_jacobian << ", max aspect " << c.quality.max_aspect_ratio
      << ", edge CV " << c.edge_length_variation << ", objective " << c.objective;
    c.message = m.str();
    out.candidates.push_back(c);
  };

  const std::vector<double> given = choose_parameter(get_parameter(np, fqm_np::boundary_weights), std::vector<double>());
  for(int t : taggings) run(t, !forced_weights, forced_weights ? &given : nullptr);
  auto pick = [&](bool bar_only) {
    std::size_t best = out.candidates.size();
    for(std::size_t i = 0; i < out.candidates.size(); ++i) {
      if(bar_only && !out.candidates[i].meets_quality_bar) continue;
      if(best == out.candidates.size() || internal::sw_better(out.candidates[i], out.candidates[best], even_first)) best = i;
    }
    return best;
  };
  std::size_t best = pick(true);
  std::string why = "meets the quality bar";
  if(best == out.candidates.size() && !forced_weights) {
    for(int t : taggings) run(t, false, nullptr);
    best = pick(true);
    why = "no automatic configuration met the quality bar; equal weights do";
  }
  if(best == out.candidates.size()) {
    best = pick(false);
    why = "no configuration met the quality bar (min scaled Jacobian >= 0.3, max aspect <= 4); best of all kept";
  }
  CGAL::clear(quads);
  if(best < out.candidates.size() && out.candidates[best].status == Status::OK) {
    const Star_weight_candidate& c = out.candidates[best];
    out.chosen = best;
    out.tagging = c.tagging;
    out.weights = c.weights;
    out.automatic = c.automatic;
    CGAL::copy_face_graph(meshes[best], quads);
    std::ostringstream m;
    m << "kept " << c.message << " (" << why << ")";
    out.message = m.str();
  } else {
    out.status = out.candidates.empty() ? Status::INVALID_PARAMETER : out.candidates.back().status;
    out.message = out.candidates.empty() ? "no tagging tried" : "every configuration failed; last: " + out.candidates.back().message;
  }
  out.time = internal::seconds_since(t0);
  return out;
}

} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_STAR_WEIGHTS_H
