// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Automatic star-graph weights (cylinder heights) that even out the surface size of the quads,
// chosen together with the tagging of the corner-preserving method.

#ifndef CGAL_FOLIATION_QUAD_MESHING_STAR_WEIGHTS_H
#define CGAL_FOLIATION_QUAD_MESHING_STAR_WEIGHTS_H

#include <CGAL/Foliation_quad_meshing/feasibility.h>
#include <CGAL/Foliation_quad_meshing/foliation_domain.h>
#include <CGAL/Foliation_quad_meshing/graph_valued_harmonic_map.h>
#include <CGAL/Foliation_quad_meshing/internal/star_weights_objective.h>
#include <CGAL/Foliation_quad_meshing/internal/star_weights_proxy.h>
#include <CGAL/Foliation_quad_meshing/metric_star_graph.h>
#include <CGAL/Foliation_quad_meshing/parameters.h>
#include <CGAL/Foliation_quad_meshing/partial_double_cover.h>
#include <CGAL/Foliation_quad_meshing/status.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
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
enum automatic_star_weights_t { automatic_star_weights };
enum weight_search_superposition_t { weight_search_superposition };
enum weight_search_face_limit_t { weight_search_face_limit };
} // namespace fqm_np

namespace parameters {
#ifndef DOXYGEN_RUNNING
CGAL_FQM_ADD_NAMED_PARAMETER(weight_ratio_range, weight_ratio_range)
CGAL_FQM_ADD_NAMED_PARAMETER(weight_search_passes, weight_search_passes)
CGAL_FQM_ADD_NAMED_PARAMETER(weight_search_tolerance, weight_search_tolerance)
CGAL_FQM_ADD_NAMED_PARAMETER(weight_scan_points, weight_scan_points)
CGAL_FQM_ADD_NAMED_PARAMETER(automatic_star_weights, automatic_star_weights)
CGAL_FQM_ADD_NAMED_PARAMETER(weight_search_superposition, weight_search_superposition)
CGAL_FQM_ADD_NAMED_PARAMETER(weight_search_face_limit, weight_search_face_limit)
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

  <b>Linear models (the default).</b> For a fixed labelling (the leg of each vertex and the set
  at the centre) the signed system of the map is linear in the leg lengths, so the map at
  weights `w` is `sum_o w_o x_o`, one basis solution `x_o` per weight orbit `o` (a back
  substitution with a factorisation of that labelling). That superposition, its signed heights
  taken as they come (a vertex whose combination is negative sits on the other side of the
  centre, as in the signed system), is the model of the objective on which stage B runs: the
  coordinate descent on the model of the best map's labelling, then one map at the model's
  optimum, kept if its objective improves on the best map (a trust-region step); after an
  improvement the next model is that of the new map, every coordinate within one grid step of it;
  after none, the same model within half the last move; at most 3 models. Stage A stays on maps:
  a model of one labelling does not predict the objective across the whole safe range (on a
  square with a round hole the model of the equal-weight labelling moved the hole weight up,
  where the maps find the optimum at the floor of the range). So a search costs
  `1 + weight_scan_points - 1 + 3` maps at most (8 at the defaults), against 16 to 30 with a map
  per evaluation (`weight_search_superposition(false)`), and the objective returned is always a
  map's. With the reference solver (no factorisation) every evaluation is a map. Measured: see
  the benchmark notes (issue 13).

  <b>Cost of a map.</b> Each map is one harmonic map (for the corner-preserving method the
  one-sheet map, whose objective equals that on the cover by the sheet-swap symmetry) of one
  problem built once: the intrinsic Delaunay Laplacian is computed and the sparse pattern
  analysed once per search. A map is warm-started from the last or the best map so far,
  whichever has the nearer weights, each leg rescaled to the new weights, if no weight differs by
  more than a factor 4 from that map's; otherwise it starts from the harmonic measure, as the
  first one (after a factor 10 the rescaled start leaves the zero set far from its place, and at
  1M triangles the solver then needed more than 12 factorisations where a cold start needs 8). It
  is solved to tolerance `1e-7` instead of the default `1e-10` (the objective needs far less),
  with at most 12 factorisations (a map still unconverged then is ranked as it is); no quad
  extraction. A star with two legs costs one evaluation: the weights only scale the map, so the
  objective does not depend on them.

  <b>Large surfaces: the search on a simplified copy.</b> The weights depend on the shape of the
  domain and of its boundaries, not on how finely it is triangulated, while a map's cost grows
  faster than the number of faces. So when the surface being foliated has more than
  `weight_search_face_limit` faces (default `20000`; `0`: never) and at least three boundaries,
  the search runs on a copy of it in double precision whose interior edges are collapsed
  (`CGAL::Surface_mesh_simplification::edge_collapse()`, shortest edges first, midpoint placement,
  no collapse that turns a face's normal by more than 90 degrees) down to about that many faces.
  Every border edge is constrained, so the copy has the surface's own border: the same vertices
  at the same places, the same Dirichlet legs, glued segments and corners; only the interior is
  coarser. The copy's vertices are spatially sorted first (the collapses then touch nearby
  memory). The chosen weights are then used on the surface itself: `objective` and
  `equal_weights_objective` are the copy's (the entry points rank their candidates by the
  objective of the final map on the surface), `number_of_search_faces` gives the copy's size,
  and `harmonic_map` is the copy's map carried to the surface, interpolated in the copy's faces
  around the vertex each surface vertex was collapsed into (user manual, "Large surfaces"): a
  start from which the final map needs about half the factorisations of a start from the
  harmonic measure. The map on the surface is unique, so
  the start changes its cost only. If no copy can be made with the border intact the search runs
  on the surface. Measured: see the benchmark notes (issue 13).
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
  /// the number of objective evaluations, the equal-weight one included: harmonic maps
  /// (`number_of_maps`) and evaluations of a linear model (`number_of_superpositions`)
  std::size_t number_of_evaluations = 0;
  /// the harmonic maps solved
  std::size_t number_of_maps = 0;
  /// the evaluations of a linear model: a superposition of basis solutions, no map solved
  std::size_t number_of_superpositions = 0;
  /// the linear models searched (one labelling's basis solutions each)
  std::size_t number_of_models = 0;
  /// the numeric factorisations of the sparse system over all evaluations (the pattern is
  /// analysed once per search)
  std::size_t number_of_factorizations = 0;
  /// the back substitutions over all evaluations (the superposition's basis solutions included)
  std::size_t number_of_solves = 0;
  /// the exact one-vertex (Gauss-Seidel) sweeps over all evaluations
  std::size_t number_of_sweeps = 0;
  /// the harmonic map at the chosen weights, the one the search solved there (to its tolerance
  /// `1e-7`; on a simplified copy, that copy's map carried to the surface), at the vertices of
  /// the surface foliated in the order of `vertices()`: the cover's sheet (`cover.sheet()`) or
  /// the input mesh; empty if the search failed. The entry points pass
  /// it as `initial_harmonic_map` to the final map at these weights, which then starts converged
  /// to the search's tolerance (from the copy's map: close to it).
  std::vector<Star_point> harmonic_map;
  /// the number of faces of the mesh the search ran on: the surface's, or that of its simplified
  /// copy (see "Large surfaces" above)
  std::size_t number_of_search_faces = 0;
  /// seconds spent (with the simplified copy's construction)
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
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  auto index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  std::vector<Star_point> values;
  for(vertex_descriptor v : vertices(tm)) {
    put(index, v, values.size());
    values.push_back(get(phi, v));
  }
  std::size_t floored = 0;
  return internal::sw_geometry(tm, vpm, [&](vertex_descriptor v) { return get(index, v); }).objective(values, floored);
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief returns the coefficient of variation (standard deviation over mean) of the edge lengths
  of a polygon mesh, the measure of quad size evenness of the benchmarks; with a `sizing_field`
  `s`, that of the edge lengths over `s` at their midpoints (how evenly the mesh follows the field).

  \tparam PolygonMesh a model of `FaceListGraph`
  \param pm the mesh
  \param np optional named parameters: `vertex_point_map`; `sizing_field` (a callable `s` with
    `CGAL::to_double(s(p))` the wanted edge length at a point `p` of the mesh's point type)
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
    double l = std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b)));
    if constexpr(!parameters::is_default_parameter<NamedParameters, fqm_np::sizing_field_t>::value)
      l /= CGAL::to_double(get_parameter(np, fqm_np::sizing_field)(CGAL::midpoint(a, b)));
    s += l; s2 += l * l; ++n;
  }
  if(n == 0 || !(s > 0)) return 0;
  const double m = s / double(n);
  return std::sqrt((std::max)(0., s2 / double(n) - m * m)) / m;
}

namespace internal {

// The harmonic maps of the search are solved to this tolerance instead of the default 1e-10:
// the objective needs far less (see the documentation of Star_weight_choice).
constexpr double sw_map_tolerance = 1e-7;
// ... and with at most this many factorisations each (a map that needs more, near junctions of
// three legs after a large change of the weights, is used unconverged: its objective is
// accurate enough to rank, and the search's best map is then solved to the end by the entry points)
constexpr std::size_t sw_max_factorizations = 12;
// ... and warm-started from the previous map only if no weight changes by more than this factor
constexpr double sw_warm_start_ratio = 4;

struct Sw_options
{
  double log_range = std::log(10.);
  std::size_t passes = 1;
  double tolerance = 0.35;
  std::size_t scan_points = 5;
  bool superposition = true;
  Step_outcome validity; // INVALID_PARAMETER if a parameter is out of range
};

// The linear models of the search (with superposition): at most this many, each followed by one map.
constexpr std::size_t sw_max_models = 3;

// The named parameter `sizing_field` (if given) on the faces of `G`, whose points are of type
// `Point`: the objective then measures the quad size against it.
template <typename Point, typename NamedParameters>
Step_outcome sw_apply_sizing_field(Sw_geometry& G, const NamedParameters& np)
{
  if constexpr(!parameters::is_default_parameter<NamedParameters, fqm_np::sizing_field_t>::value)
    if(!sw_set_sizes<Point>(G, parameters::get_parameter(np, fqm_np::sizing_field)))
      return step_failure(Status::INVALID_PARAMETER, "sizing_field must be positive and finite on the surface");
  return Step_outcome();
}

template <typename NamedParameters>
Sw_options sw_options(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Sw_options o;
  const double R = choose_parameter(get_parameter(np, fqm_np::weight_ratio_range), 10.);
  o.passes = std::size_t(choose_parameter(get_parameter(np, fqm_np::weight_search_passes), std::size_t(1)));
  o.tolerance = choose_parameter(get_parameter(np, fqm_np::weight_search_tolerance), 0.35);
  o.scan_points = std::size_t(choose_parameter(get_parameter(np, fqm_np::weight_scan_points), std::size_t(5)));
  o.superposition = choose_parameter(get_parameter(np, fqm_np::weight_search_superposition), true);
  if(!(R >= 1) || !std::isfinite(R))
    o.validity = step_failure(Status::INVALID_PARAMETER, "weight_ratio_range must be finite and at least 1");
  else if(!(o.tolerance > 0))
    o.validity = step_failure(Status::INVALID_PARAMETER, "weight_search_tolerance must be positive");
  o.log_range = std::log(R);
  return o;
}

// For sw_search(): the orbits of the sheet swap on the boundaries, numbered by their smallest
// boundary (c.orbit, c.number_of_orbits); returns the smallest boundary of every orbit.
inline std::vector<std::size_t> sw_orbits(const std::vector<std::size_t>& partner, Star_weight_choice& c)
{
  const std::size_t n = partner.size();
  c.orbit.assign(n, 0);
  std::vector<std::size_t> orbit_root;
  for(std::size_t i = 0; i < n; ++i) {
    const std::size_t r = (std::min)(i, partner[i] < n ? partner[i] : i);
    if(r == i) { c.orbit[i] = orbit_root.size(); orbit_root.push_back(i); }
    else c.orbit[i] = c.orbit[r];
  }
  c.number_of_orbits = orbit_root.size();
  return orbit_root;
}

// For sw_search(), stage B on the linear model of the best map's labelling (`fm`, `probe` its
// value at the best map's log-weights x), then one map (`f`) at the model's optimum, kept if it
// improves on the best map (a trust-region step): after an improvement the next model is the new
// map's, within one grid step of it for every coordinate; after none, the same model within half
// the last move. Returns the best map's objective, x its log-weights.
inline double sw_model_search(std::vector<double>& x, double best, double probe, double step,
                              const std::vector<double>& half_width, const Sw_options& o,
                              const std::function<double(const std::vector<double>&)>& f,
                              const std::function<double(const std::vector<double>&)>& fm,
                              const std::function<void()>& model_best_map, Star_weight_choice& c)
{
  double radius = step;
  for(std::size_t it = 0; it < sw_max_models; ++it) {
    std::vector<double> y = x;
    const double m = it == 0 ? probe : fm(y);
    std::vector<double> hw = half_width;
    if(it > 0) hw.assign(c.number_of_orbits, radius);
    sw_coordinate_search(y, o.log_range, o.passes, o.tolerance, fm, m, hw);
    ++c.number_of_models;
    double moved = 0;
    for(std::size_t k = 0; k < y.size(); ++k) moved = (std::max)(moved, std::abs(y[k] - x[k]));
    if(!(moved > 0)) break; // the model sees no better weights
    const double v = f(y);
    if(sw_improves(v, best)) { best = v; x = y; radius = step; }
    else { radius = moved / 2; model_best_map(); }
  }
  return best;
}

// For sw_search(): the message of a finished search.
inline std::string sw_choice_message(const Star_weight_choice& c)
{
  std::ostringstream msg;
  msg << "weights";
  for(double w : c.weights) msg << " " << w;
  msg << ": objective " << c.objective << " (equal weights " << c.equal_weights_objective << "), "
      << c.number_of_evaluations << " evaluations";
  return msg.str();
}

// The search shared by both methods. `evaluate(weights, objective&, floored&)` solves a map and
// returns its status; `model(weights, objective&, floored&)` evaluates the linear model of the
// last map's labelling, false if there is none (then every evaluation is a map);
// `model_best_map()` makes the next models those of the best map's labelling.
inline Star_weight_choice sw_search(const std::vector<std::size_t>& partner, const std::vector<bool>& in_group, const Sw_options& o,
                                    const std::function<Status(const std::vector<double>&, double&, std::size_t&)>& evaluate,
                                    const std::function<bool(const std::vector<double>&, double&, std::size_t&)>& model,
                                    const std::function<void()>& model_best_map)
{
  const auto t0 = std::chrono::steady_clock::now();
  Star_weight_choice c;
  const std::size_t n = partner.size();
  const std::vector<std::size_t> orbit_root = sw_orbits(partner, c);
  c.weights.assign(n, 1.);
  if(!o.validity.ok()) {
    c.status = o.validity.status;
    c.message = o.validity.message;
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
  if(n <= 2) {
    // a star with two legs: the map is one harmonic function, w_0 on one boundary and -w_1 on
    // the other, so the weights only scale |grad f| and the objective does not depend on them
    c.objective = c.equal_weights_objective;
    c.message = "two boundaries: the objective does not depend on the weights; equal weights kept";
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
  const std::function<double(const std::vector<double>&)> fm = [&](const std::vector<double>& y) {
    double v = std::numeric_limits<double>::infinity();
    std::size_t fl = 0;
    if(!model(weights_of(y), v, fl)) return std::numeric_limits<double>::infinity();
    ++c.number_of_evaluations;
    return std::isfinite(v) ? v : std::numeric_limits<double>::infinity();
  };
  std::vector<std::size_t> group;
  for(std::size_t k = 1; k < c.number_of_orbits; ++k)
    if(in_group[orbit_root[k]]) group.push_back(k);
  double best = c.equal_weights_objective;
  const double step = o.scan_points > 1 ? 2 * o.log_range / double(o.scan_points - 1) : std::numeric_limits<double>::infinity();
  // (stage B's first pass keeps the group's orbits within one grid step of the scan's optimum)
  std::vector<double> half_width(c.number_of_orbits, std::numeric_limits<double>::infinity());
  if(o.scan_points > 1)
    for(std::size_t k : group) half_width[k] = step;
  // stage A, one common factor on the group's orbits (the holes) on a coarse grid, on maps: the
  // objective is not unimodal in that factor, and a linear model of one labelling does not
  // predict it across the whole safe range (measured: on a square with a round hole the model of
  // the equal-weight labelling moves the hole weight up, the maps find the optimum at the floor)
  if(o.scan_points > 1) best = sw_group_scan(x, group, o.log_range, o.scan_points, f, best);
  double probe = 0;
  std::size_t probe_floored = 0;
  bool use_model = o.superposition;
  if(use_model) {
    model_best_map();
    use_model = model(weights_of(x), probe, probe_floored);
  }
  if(use_model) {
    ++c.number_of_evaluations;
    best = sw_model_search(x, best, probe, step, half_width, o, f, fm, model_best_map, c);
  } else
    best = sw_coordinate_search(x, o.log_range, o.passes, o.tolerance, f, best, half_width);
  c.weights = weights_of(x);
  c.objective = best;
  c.message = sw_choice_message(c);
  c.time = seconds_since(t0);
  return c;
}

// The objective as a function of the weights, two ways. operator(): one harmonic map of the
// reusable problem, warm-started from the previous map with each leg rescaled to the new weights
// (t on leg e times w_new[e] / w_old[e]), solved to `tolerance`; it also sets the labelling of
// the linear model. linearised(): for that fixed labelling (leg per vertex, centre set) the
// signed system is linear in the leg lengths, so the map at weights w is modelled by
// sum_o w_o x_o, one basis solution x_o per weight orbit o (a back substitution with the
// factorisation held, computed once per labelling); no solve per evaluation.
template <typename SolverTraits, typename NamedParameters>
class Sw_evaluator
{
public:
  Sw_evaluator(Reusable_star_map_problem<SolverTraits>& problem, const Sw_geometry& geometry,
               const std::vector<std::size_t>& partner, double tolerance, const NamedParameters& np)
    : R(problem), G(geometry), partner_(partner), tolerance_(tolerance), np_(np), phi_(problem.P.n)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    center_threshold_ = choose_parameter(get_parameter(np, fqm_np::center_threshold), 1e-12);
    root_.resize(partner_.size());
    for(std::size_t e = 0; e < partner_.size(); ++e) root_[e] = (std::min)(e, partner_[e] < partner_.size() ? partner_[e] : e);
  }

  Status operator()(const std::vector<double>& w, double& value, std::size_t& floored)
  {
    const Metric_star_graph star = make_metric_star_graph(partner_, parameters::boundary_weights(w));
    if(star.status != Status::OK) return star.status;
    // Warm-started from the last or the best map, whichever has the nearer weights, its legs
    // rescaled (t on leg e times w[e] / w_old[e]), when no weight differs by more than a factor
    // sw_warm_start_ratio; otherwise from the harmonic measure, as the first map. After a large
    // change a rescaled start puts the zero set far from its place and the labelled solves move it
    // by a few rings each (measured at 1M triangles: a scan step of the hole weights 1 -> 0.1 was
    // still 2e-5 from converged after 12 factorisations warm, against 8 for a cold start).
    const auto distance = [&](const std::vector<double>& v) {
      double d = std::numeric_limits<double>::infinity();
      if(v.size() != w.size()) return d;
      d = 0;
      for(std::size_t e = 0; e < w.size(); ++e) d = (std::max)(d, std::abs(std::log(w[e] / v[e])));
      return d;
    };
    const bool from_best = distance(best_w_) < distance(last_w_);
    const std::vector<Star_point>& start = from_best ? best_phi_ : phi_;
    const std::vector<double>& start_w = from_best ? best_w_ : last_w_;
    const bool warm = distance(start_w) <= std::log(sw_warm_start_ratio);
    const auto initial = [&](std::size_t i) {
      Star_point p = start[i];
      if(!p.is_center() && p.edge < w.size()) p.t *= w[p.edge] / start_w[p.edge];
      return p;
    };
    Star_map_state s;
    const Harmonic_map_report r = R.solve(
      star, warm, initial, s,
      parameters::maximum_number_of_factorizations(parameters::harmonic_map_tolerance(np_, tolerance_), sw_max_factorizations));
    factorizations += r.factorizations;
    solves += r.solves;
    sweeps += r.sweeps;
    ++maps;
    if(r.status != Status::OK && r.status != Status::NOT_CONVERGED) { last_w_.clear(); label_.clear(); basis_.clear(); return r.status; }
    for(std::size_t i = 0; i < R.P.n; ++i) phi_[i] = star_point_of(s, i);
    if(s.label != label_) { label_.swap(s.label); basis_.clear(); }
    last_w_ = w;
    value = G.objective(phi_, floored);
    if(value < best_value_) { best_value_ = value; best_w_ = w; best_phi_ = phi_; best_label_ = label_; }
    return r.status;
  }

  // The linear model of the objective at the last map's labelling: the map at weights `w` taken
  // as sum_o w_o x_o (see the documentation of Star_weight_choice), a labelled vertex whose
  // combination is not above the centre threshold counted at the centre. False if there is no
  // usable labelling (no map solved yet, or its factorisation failed).
  bool linearised(const std::vector<double>& w, double& value, std::size_t& floored)
  {
    if(!ensure_basis()) return false;
    const Metric_star_graph star = make_metric_star_graph(partner_, parameters::boundary_weights(w));
    if(star.status != Status::OK) return false;
    Star_map_problem& P = R.P;
    fill_legs(star, P);
    const Signed_laplacian<typename SolverTraits::Solver>& L = *R.L;
    const Star_map_solver S(P, center_threshold_);
    Star_map_state s;
    s.label = label_;
    s.t.assign(P.n, 0.);
    S.set_fixed(s);
    for(std::size_t c = 0; c < L.size(); ++c) {
      const std::size_t i = L.vertex[c];
      if(label_[i] < 0) continue;
      double t = 0;
      for(const auto& bo : basis_) t += P.leg_length[bo.first] * bo.second[Eigen::Index(c)];
      s.t[i] = (std::min)(t, P.leg_length[std::size_t(label_[i])]);
    }
    model_.resize(P.n);
    for(std::size_t i = 0; i < P.n; ++i) model_[i] = star_point_of(s, i);
    ++superposed;
    value = G.objective(model_, floored);
    return true;
  }

  // The next models are those of the best map's labelling (refactorised when the basis is built).
  void model_best_map()
  {
    if(best_label_.empty() || best_label_ == label_) return;
    label_ = best_label_;
    basis_.clear();
  }

  // linearised() as the search's `model`
  std::function<bool(const std::vector<double>&, double&, std::size_t&)> model()
  {
    return [this](const std::vector<double>& w, double& value, std::size_t& floored) { return linearised(w, value, floored); };
  }

  // `c` with the counters of all the evaluations
  Star_weight_choice record(Star_weight_choice c) const
  {
    c.number_of_maps = maps;
    c.number_of_superpositions = superposed;
    c.number_of_factorizations = factorizations;
    c.number_of_solves = solves;
    c.number_of_sweeps = sweeps;
    if(c.ok() && best_w_ == c.weights) c.harmonic_map = best_phi_;
    return c;
  }

private:
  // The basis solutions x_o of the last map's labelling, one per weight orbit o: the signed
  // system with the leg lengths of orbit o at 1 and the others at 0 (a back substitution each,
  // with the factorisation the map left, refactorised only if it is of another labelling).
  bool ensure_basis()
  {
    if(label_.empty() || R.degenerate_weights > 0 || !R.L) return false;
    if(!basis_.empty()) return true;
    const Star_map_problem& P = R.P;
    Signed_laplacian<typename SolverTraits::Solver>& L = *R.L;
    const std::size_t m = L.size();
    const int f = L.factorize_for(label_, true);
    if(f == 1) ++factorizations;
    if(f == 0) { label_.clear(); return false; }
    Eigen::VectorXd b, x;
    for(std::size_t o = 0; o < root_.size(); ++o) {
      if(root_[o] != o) continue;
      b.setZero(Eigen::Index(m));
      bool any = false;
      for(std::size_t c = 0; c < m; ++c) {
        const std::size_t i = L.vertex[c];
        if(label_[i] < 0) continue;
        double r = 0;
        for(std::size_t k = P.offset[i]; k < P.offset[i + 1]; ++k) {
          const int lj = P.fixed[P.nbr[k]];
          if(lj < 0 || root_[std::size_t(lj)] != o) continue;
          r += (lj == label_[i] ? 1. : -1.) * P.w[k];
        }
        b[Eigen::Index(c)] = r;
        any = any || r != 0;
      }
      if(!any) continue;
      ++solves;
      if(!L.solve(b, x)) { basis_.clear(); label_.clear(); return false; }
      basis_.emplace_back(o, x);
    }
    if(basis_.empty()) { label_.clear(); return false; }
    return true;
  }

  std::size_t maps = 0, factorizations = 0, solves = 0, sweeps = 0, superposed = 0;
  Reusable_star_map_problem<SolverTraits>& R;
  const Sw_geometry& G;
  std::vector<std::size_t> partner_;
  double tolerance_;
  const NamedParameters& np_;
  std::vector<Star_point> phi_, model_;
  std::vector<double> last_w_;
  double best_value_ = std::numeric_limits<double>::infinity(); // the best map so far: objective, weights, map
  std::vector<double> best_w_;
  std::vector<Star_point> best_phi_;
  std::vector<int> best_label_;
  double center_threshold_ = 1e-12;
  std::vector<std::size_t> root_;      // per leg: the smallest leg of its orbit
  std::vector<int> label_;             // the labelling of the last map (empty: none usable)
  std::vector<std::pair<std::size_t, Eigen::VectorXd> > basis_; // (orbit root, x_o) for label_
};

// The search on a built problem `R` over a mesh of `faces` faces, with the objective's geometry
// `G` (its sizing field applied here, for points of type `SurfacePoint`), into `c`: what the three
// searches (cover sheet, plain input, simplified copy) share. False (`c` the failure) if the
// sizing field is unusable, so that no search ran.
template <typename SurfacePoint, typename NamedParameters>
bool sw_search_problem(Reusable_star_map_problem<Harmonic_map_solver_traits<NamedParameters> >& R, Sw_geometry& G,
                       std::size_t faces, const std::vector<std::size_t>& partner, const std::vector<bool>& hole,
                       const NamedParameters& np, Star_weight_choice& c)
{
  const Step_outcome sized = sw_apply_sizing_field<SurfacePoint>(G, np);
  if(!sized.ok()) {
    c = Star_weight_choice();
    c.status = sized.status;
    c.message = sized.message;
    return false;
  }
  Sw_evaluator<Harmonic_map_solver_traits<NamedParameters>, NamedParameters> evaluate(R, G, partner, sw_map_tolerance, np);
  c = evaluate.record(
    sw_search(partner, hole, sw_options(np), std::ref(evaluate), evaluate.model(), [&] { evaluate.model_best_map(); }));
  c.number_of_search_faces = faces;
  return true;
}

// The search on the simplified copy of a surface `S` with more than `weight_search_face_limit`
// faces and at least three boundaries (see Star_weight_choice, "Large surfaces"): `fixed_of(v)`
// and `restricted_of(v)` give the problem's data at vertex `v` of `S`, `SurfacePoint` is the
// point type of the sizing field. False if the search is to run on `S` itself (small, or no copy
// with the border intact); true with `c` its result otherwise.
template <typename SurfacePoint, typename SurfaceMesh, typename PointMap, typename FixedOf, typename RestrictedOf,
          typename NamedParameters>
bool sw_search_on_proxy(const SurfaceMesh& S, PointMap vpm, FixedOf fixed_of, RestrictedOf restricted_of,
                        const std::vector<std::size_t>& partner, const std::vector<bool>& hole,
                        const NamedParameters& np, Star_weight_choice& c)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const std::size_t limit =
    std::size_t(choose_parameter(get_parameter(np, fqm_np::weight_search_face_limit), std::size_t(20000)));
  if(limit == 0 || partner.size() <= 2 || std::size_t(faces(S).size()) <= limit) return false;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<int> fixed;
  std::vector<char> restricted;
  for(auto v : vertices(S)) {
    fixed.push_back(int(fixed_of(v)));
    restricted.push_back(restricted_of(v) ? 1 : 0);
  }
  Sw_proxy X;
  if(!sw_make_proxy(S, vpm, fixed, restricted, limit, X)) return false;
  Reusable_star_map_problem<Harmonic_map_solver_traits<NamedParameters> > R;
  R.P.fixed = X.fixed;
  R.P.restricted = X.restricted;
  std::vector<Weighted_edge> edges = intrinsic_delaunay_weights(X.mesh, CGAL::parameters::vertex_index_map(X.index), R.flips);
  R.set_graph(X.fixed.size(), edges, np, t0);
  Sw_geometry G = sw_geometry(X.mesh, X.mesh.points(), [&](Sw_proxy::Mesh::Vertex_index v) { return X.index[v]; });
  if(!sw_search_problem<SurfacePoint>(R, G, X.mesh.number_of_faces(), partner, hole, np, c)) return true;
  // the copy's map at the chosen weights carried to the surface: a start for the final map there
  if(c.harmonic_map.size() == X.fixed.size()) c.harmonic_map = sw_carry_map(X, c.harmonic_map);
  else c.harmonic_map.clear();
  c.message += ", on a simplified copy of " + std::to_string(c.number_of_search_faces) + " faces";
  c.time = seconds_since(t0);
  return true;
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
      \cgalParamDefault{`5`}
    \cgalParamNEnd
    \cgalParamNBegin{sizing_field}
      \cgalParamDescription{a callable `s`, `CGAL::to_double(s(p))` the wanted edge length at a point `p` of the surface's
        point type: the objective is then the variance of `log(|grad f| s)`, quads proportional to `s` (user manual,
        \ref sec_FQM_sizes); a value that is not positive and finite gives `Status::INVALID_PARAMETER`}
      \cgalParamType{a callable}
      \cgalParamDefault{unused: the variance of `log |grad f|`}
    \cgalParamNEnd
    \cgalParamNBegin{weight_search_superposition}
      \cgalParamDescription{whether the search runs on linear models of superposed basis solutions, with one map per model (`true`), or solves a map per evaluation (`false`); see `Star_weight_choice`}
      \cgalParamType{`bool`}
      \cgalParamDefault{`true`}
    \cgalParamNEnd
    \cgalParamNBegin{weight_search_tolerance}
      \cgalParamDescription{the golden-section tolerance, in log-weight}
      \cgalParamType{`double`}
      \cgalParamDefault{`0.35`}
    \cgalParamNEnd
    \cgalParamNBegin{weight_search_face_limit}
      \cgalParamDescription{above this many faces of the surface being foliated, the search runs on a simplified copy of
        about this many faces with the surface's own border (see `Star_weight_choice`, "Large surfaces"); `0`: always on
        the surface itself}
      \cgalParamType{`std::size_t`}
      \cgalParamDefault{`20000`}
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
  if(cover.status() != Status::OK) {
    Star_weight_choice c;
    c.status = Status::INVALID_PARAMETER;
    c.message = "the partial double cover is not usable: " + cover.message();
    return c;
  }
  std::vector<bool> hole(partner.size(), false);
  for(std::size_t i = 0; i < partner.size(); ++i)
    hole[i] = cover.boundaries()[i].kind == Partial_double_cover<TriangleMesh, GeomTraits>::Boundary_kind::CORNER_FREE_LOOP;
  typedef typename std::decay_t<decltype(S)>::Point Sheet_point;
  Star_weight_choice on_copy;
  if(internal::sw_search_on_proxy<Sheet_point>(
       S, get(CGAL::vertex_point, S), [&](Vertex v) { return cover.sheet_boundary_of(v); },
       [&](Vertex v) { return cover.sheet_boundary_of(v) < 0 && cover.is_glued_sheet_vertex(v); }, partner, hole, np,
       on_copy))
    return on_copy;
  internal::Reusable_star_map_problem<internal::Harmonic_map_solver_traits<NamedParameters> > R;
  internal::build_one_sheet_problem(cover, np, R);
  internal::Sw_geometry G = internal::sw_geometry(S, get(CGAL::vertex_point, S), [](Vertex v) { return std::size_t(v); });
  Star_weight_choice c;
  internal::sw_search_problem<Sheet_point>(R, G, std::size_t(faces(S).size()), partner, hole, np, c);
  return c;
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
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  const std::vector<std::size_t> partner = internal::identity_partners(report.boundary_loops.size());
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, tm));
  typedef typename boost::property_traits<decltype(vpm)>::value_type Point;
  const auto fixed = internal::plain_fixed_map(tm, report);
  const auto restricted = choose_parameter(get_parameter(np, fqm_np::invariant_legs_only_map),
                                           CGAL::Constant_property_map<vertex_descriptor, bool>(false));
  const std::vector<bool> hole(partner.size(), true);
  Star_weight_choice on_copy;
  if(internal::sw_search_on_proxy<Point>(
       tm, vpm, [&](vertex_descriptor v) { return get(fixed, v); }, [&](vertex_descriptor v) { return get(restricted, v); },
       partner, hole, np, on_copy))
    return on_copy;
  internal::Reusable_star_map_problem<internal::Harmonic_map_solver_traits<NamedParameters> > R;
  std::vector<vertex_descriptor> vd;
  const internal::Step_outcome built = internal::build_graph_valued_problem(tm, partner.size(), fixed, np, vd, R);
  if(!built.ok()) {
    Star_weight_choice c;
    c.status = built.status;
    c.message = built.message;
    return c;
  }
  auto index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  for(std::size_t i = 0; i < vd.size(); ++i) put(index, vd[i], i);
  internal::Sw_geometry G = internal::sw_geometry(tm, vpm, [&](vertex_descriptor v) { return get(index, v); });
  Star_weight_choice c;
  internal::sw_search_problem<Point>(R, G, std::size_t(faces(tm).size()), partner, hole, np, c);
  return c;
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the automatic star weights on the plain method's domain (`FoliationDomain`); this is
  `choose_plain_star_weights(domain.mesh(), domain.feasibility(), np)`.

  \param domain the input with its feasibility analysis
  \param np the named parameters of `choose_plain_star_weights()`
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Star_weight_choice choose_star_weights(const Plain_foliation_domain<TriangleMesh>& domain,
                                       const NamedParameters& np = parameters::default_values())
{
  return choose_plain_star_weights(domain.mesh(), domain.feasibility(), np);
}

} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_STAR_WEIGHTS_H
