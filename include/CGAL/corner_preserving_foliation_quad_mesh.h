// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The two entry points of the package: the whole pipeline, one call per step of the paper,
// for the corner-preserving method (section 3.2) and for the plain method (section 3.1).

#ifndef CGAL_CORNER_PRESERVING_FOLIATION_QUAD_MESH_H
#define CGAL_CORNER_PRESERVING_FOLIATION_QUAD_MESH_H

#include <CGAL/Foliation_quad_meshing/boundary_corners.h>
#include <CGAL/Foliation_quad_meshing/feasibility.h>
#include <CGAL/Foliation_quad_meshing/foliation_domain.h>
#include <CGAL/Foliation_quad_meshing/graph_valued_harmonic_map.h>
#include <CGAL/Foliation_quad_meshing/metric_star_graph.h>
#include <CGAL/Foliation_quad_meshing/parameters.h>
#include <CGAL/Foliation_quad_meshing/partial_double_cover.h>
#include <CGAL/Foliation_quad_meshing/quad_extraction.h>
#include <CGAL/Foliation_quad_meshing/quad_mesh_quality.h>
#include <CGAL/Foliation_quad_meshing/quad_mesh_smoothing.h>
#include <CGAL/Foliation_quad_meshing/quadratic_differential.h>
#include <CGAL/Foliation_quad_meshing/star_weights.h>
#include <CGAL/Foliation_quad_meshing/tree_valued_harmonic_map.h>
#include <CGAL/Foliation_quad_meshing/status.h>
#include <CGAL/Foliation_quad_meshing/internal/elapsed_seconds.h>
#include <CGAL/Foliation_quad_meshing/internal/scale_normalisation.h>
#include <CGAL/Foliation_quad_meshing/internal/vertex_sizing_field.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Polyhedron_3_fwd.h>
#include <CGAL/Surface_mesh/Surface_mesh_fwd.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/bounding_box.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <boost/functional/hash.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <map>
#include <mutex>
#include <numeric>
#include <thread>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {

namespace fqm_np {
enum memory_limit_t { memory_limit };
enum candidate_ranking_t { candidate_ranking };
enum visitor_t { visitor };
enum parallel_taggings_t { parallel_taggings };
} // namespace fqm_np

namespace parameters {
#ifndef DOXYGEN_RUNNING
CGAL_FQM_ADD_NAMED_PARAMETER(memory_limit, memory_limit)
CGAL_FQM_ADD_NAMED_PARAMETER(candidate_ranking, candidate_ranking)
CGAL_FQM_ADD_NAMED_PARAMETER(visitor, visitor)
CGAL_FQM_ADD_NAMED_PARAMETER(parallel_taggings, parallel_taggings)
#endif
} // namespace parameters

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief seconds spent in each stage of the pipeline, as `Foliation_quad_mesh_stage_timer` adds
  up the visitor's calls: one field per `Stage`, and the whole call.
*/
struct Foliation_quad_mesh_timings
{
  /// steps 1 and 2: corners and feasibility
  double feasibility = 0;
  /// step 3: the partial double cover (`0` for the plain method)
  double cover = 0;
  /// the automatic choice of the star weights (`Foliation_quad_meshing::choose_star_weights()`)
  double star_weights = 0;
  /// step 4: the metric star graph
  double star_graph = 0;
  /// step 5: the graph-valued harmonic map
  double harmonic_map = 0;
  /// step 6: the quadratic differential (zeros, critical graph, cylinders)
  double foliation = 0;
  /// step 7: the quad extraction
  double quad_extraction = 0;
  /// the smoothing post-pass (`Foliation_quad_meshing::smooth_quad_mesh()`), every size tried
  double smoothing = 0;
  /// the quality evaluations
  double quality = 0;
  /// the whole call (`Foliation_quad_mesh_stage_timer::timings()` only)
  double total = 0;
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the outcome of the pipeline for one configuration: a tagging of the corner-preserving
  method (`-1` for the plain method) and the star weights.
*/
struct Tagging_candidate
{
  /// the tagging, `0` or `1` (`-1` for the plain method)
  int tagging = 0;
  /// `true` iff the configuration used the metric tree or graph of the reflex corners instead of
  /// the star, also when it failed (`star_weights` then holds the heights of the cover's
  /// boundaries in the graph, or nothing if the graph could not be built)
  bool metric_tree = false;
  /// for the metric tree or graph: the largest `|c1|` at the reflex corners of its map
  /// (`Tree_harmonic_map_report::max_abs_c1`); NaN for the star
  double max_abs_c1 = std::numeric_limits<double>::quiet_NaN();
  /// the star weights used, one per boundary of the surface foliated
  std::vector<double> star_weights;
  /// `true` iff the weights were chosen by `Foliation_quad_meshing::choose_star_weights()`
  /// (or `choose_plain_star_weights()`), `false` for equal or user-given weights
  bool automatic_weights = false;
  /// the size-evenness objective of its harmonic map (see `Foliation_quad_meshing::Star_weight_choice`)
  double objective = std::numeric_limits<double>::quiet_NaN();
  /// for automatic weights: the objective at equal weights
  double equal_weights_objective = std::numeric_limits<double>::quiet_NaN();
  /// for automatic weights: the number of objective evaluations of the weight search (harmonic
  /// maps, and superpositions of a linear model; see `Foliation_quad_meshing::Star_weight_choice`)
  std::size_t number_of_weight_evaluations = 0;
  /// for automatic weights: the harmonic maps among those evaluations
  std::size_t number_of_weight_maps = 0;
  /// the coefficient of variation of its quad edge lengths (`Foliation_quad_meshing::edge_length_variation()`;
  /// with a `sizing_field`, of the lengths over the field)
  double edge_length_variation = std::numeric_limits<double>::quiet_NaN();
  /// the smoothing pass run on its quad mesh before the measures above (`Foliation_quad_meshing::smooth_quad_mesh()`;
  /// `ran == false` with `smooth_quad_mesh(false)`)
  Quad_mesh_smoothing_report smoothing;
  /// how many times the default quad size was refined (edge length divided by `sqrt(2)`) because
  /// the mesh had an inverted quad corner or missed the quality bar, each refinement kept only if
  /// better (`0` when `target_edge_length` or `number_of_quads` is given)
  std::size_t number_of_size_refinements = 0;
  /// `true` iff its quad mesh was quantised with a grid step per cylinder (`local_grid_steps`), the
  /// default; `false` if the user asked for one step for the whole surface, or if that was tried
  /// because the per-cylinder mesh missed the shape targets, and the ranking preferred it (user
  /// manual, "Size Control")
  bool local_grid_steps = false;
  /// `Status::OK` if steps 3 to 7 succeeded, else the status of the first failing step
  Status status = Status::INVALID_PARAMETER;
  /// the message of the last step run
  std::string message;
  /// the quality of its quad mesh (meaningful if `status == Status::OK`)
  Quad_mesh_quality quality;
  /// the number of quads
  std::size_t number_of_quads = 0;
  /// the number of quads aimed at: `number_of_quads` if given, else the input area over the
  /// square of the target edge length used
  double target_number_of_quads = 0;
  /// `true` iff `status == Status::OK`
  bool ok() const { return status == Status::OK; }
  /// `true` iff OK, the output contract holds (`Quad_mesh_quality::satisfies_output_contract()`),
  /// minimum scaled Jacobian at least `0.3` and maximum aspect ratio at most `4`: the bar below
  /// which automatic weights are not trusted
  bool meets_quality_bar() const
  {
    return ok() && quality.satisfies_output_contract() && quality.min_scaled_jacobian >= 0.3 &&
           quality.max_aspect_ratio <= 4;
  }
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the stages of the pipeline that the entry points report to their visitor (named
  parameter `visitor`, concept `FoliationQuadMeshVisitor`), in pipeline order;
  `Foliation_quad_mesh_stage_timer` adds up their seconds in the fields of
  `Foliation_quad_mesh_timings` of the same names.
*/
enum class Stage
{
  FEASIBILITY,     ///< steps 1 and 2: corners and feasibility
  COVER,           ///< step 3: the partial double cover (corner-preserving method only)
  STAR_WEIGHTS,    ///< the automatic choice of the star weights
  STAR_GRAPH,      ///< step 4: the metric star graph (not for reflex corners: their graph is made with the map)
  HARMONIC_MAP,    ///< step 5: the graph-valued harmonic map (for reflex corners: the metric graph and its map)
  FOLIATION,       ///< step 6: the quadratic differential (zeros, critical graph, cylinders)
  QUAD_EXTRACTION, ///< step 7: the quad extraction
  SMOOTHING,       ///< the smoothing post-pass
  QUALITY          ///< the quality evaluation of a quad mesh
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief a few words naming `s`, for progress messages: "feasibility", "partial double cover",
  "star weights", "star graph", "harmonic map", "foliation", "quad extraction", "smoothing", "quality".
*/
inline const char* stage_name(Stage s)
{
  switch(s) {
    case Stage::FEASIBILITY: return "feasibility";
    case Stage::COVER: return "partial double cover";
    case Stage::STAR_WEIGHTS: return "star weights";
    case Stage::STAR_GRAPH: return "star graph";
    case Stage::HARMONIC_MAP: return "harmonic map";
    case Stage::FOLIATION: return "foliation";
    case Stage::QUAD_EXTRACTION: return "quad extraction";
    case Stage::SMOOTHING: return "smoothing";
    case Stage::QUALITY: return "quality";
  }
  return "unknown stage";
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the default of the named parameter `visitor` of the entry points: does nothing.

  \cgalModels `FoliationQuadMeshVisitor`

  A visitor that reacts to only some calls can derive from it and hide the others.
*/
struct Default_foliation_quad_mesh_visitor
{
  /// called when stage `s` starts, for configuration `tagging` (`-1` for the plain method and
  /// for the stages not tied to a tagging)
  void stage_started(Stage /*s*/, int /*tagging*/) {}
  /// called when stage `s` ends, with the wall-clock seconds it took
  void stage_finished(Stage /*s*/, int /*tagging*/, double /*seconds*/) {}
  /// called when a configuration has run, with what it gave (the entry of
  /// `Foliation_quad_mesh_result::tagging_candidates` it becomes)
  void candidate_finished(const Tagging_candidate& /*candidate*/) {}
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief a visitor that adds up the seconds of the stages of a call: over the whole call, and
  per configuration tried.

  \cgalModels `FoliationQuadMeshVisitor`

  The entry points take their visitor by copy: pass the timer as
  `parameters::visitor(std::ref(timer))` to read it afterwards. A timer serves one call
  (`reset()` makes it ready for another). With `parallel_taggings(true)` the configurations'
  stages overlap in time, so their sums can exceed `timings().total`.
*/
class Foliation_quad_mesh_stage_timer
{
public:
  /// the first call starts the clock of `timings().total`
  void stage_started(Stage /*s*/, int /*tagging*/)
  {
    if(!started_) start_ = std::chrono::steady_clock::now();
    started_ = true;
  }
  /// adds `seconds` to the stage's field: in `timings()`, and, except for the feasibility
  /// analysis, in the open configuration of `tagging`
  void stage_finished(Stage s, int tagging, double seconds)
  {
    field(all_, s) += seconds;
    if(s != Stage::FEASIBILITY) field(open_[tagging], s) += seconds;
    all_.total = internal::seconds_since(start_);
  }
  /// closes the open configuration of `candidate.tagging`: the stages of that tagging since its
  /// previous configuration ended (for the plain method, the weight search included)
  void candidate_finished(const Tagging_candidate& candidate)
  {
    ended_[candidate.tagging].push_back(open_[candidate.tagging]);
    open_.erase(candidate.tagging);
    all_.total = internal::seconds_since(start_);
  }

  /// every stage's seconds summed over the configurations, and in `total` the wall-clock seconds
  /// from the start of the first stage to the last call
  const Foliation_quad_mesh_timings& timings() const { return all_; }
  /// the seconds of each configuration's stages (`feasibility` and `total` zero), entry `i` for
  /// `candidates[i]`, the result's `Foliation_quad_mesh_result::tagging_candidates`: the `j`-th
  /// configuration of a tagging to end is the result's `j`-th of that tagging (with
  /// `parallel_taggings(true)` they may end out of the result's order)
  std::vector<Foliation_quad_mesh_timings> candidate_timings(const std::vector<Tagging_candidate>& candidates) const
  {
    std::vector<Foliation_quad_mesh_timings> out;
    std::map<int, std::size_t> seen;
    for(const Tagging_candidate& c : candidates) {
      const auto it = ended_.find(c.tagging);
      const std::size_t j = seen[c.tagging]++;
      out.push_back(it != ended_.end() && j < it->second.size() ? it->second[j] : Foliation_quad_mesh_timings());
    }
    return out;
  }
  /// forgets every call
  void reset() { *this = Foliation_quad_mesh_stage_timer(); }

private:
  static double& field(Foliation_quad_mesh_timings& t, Stage s)
  {
    switch(s) {
      case Stage::FEASIBILITY: return t.feasibility;
      case Stage::COVER: return t.cover;
      case Stage::STAR_WEIGHTS: return t.star_weights;
      case Stage::STAR_GRAPH: return t.star_graph;
      case Stage::HARMONIC_MAP: return t.harmonic_map;
      case Stage::FOLIATION: return t.foliation;
      case Stage::QUAD_EXTRACTION: return t.quad_extraction;
      case Stage::SMOOTHING: return t.smoothing;
      case Stage::QUALITY: return t.quality;
    }
    return t.total; // (unreachable: every stage is listed)
  }

  bool started_ = false;
  std::chrono::steady_clock::time_point start_;
  Foliation_quad_mesh_timings all_;
  std::map<int, Foliation_quad_mesh_timings> open_;
  std::map<int, std::vector<Foliation_quad_mesh_timings> > ended_;
};

namespace internal {
// Runs `work()` as stage `s` of `tagging`: the visitor's pair of calls around it, with the
// wall-clock seconds it took; returns what `work()` returns.
template <typename Visitor, typename Work>
decltype(auto) ep_stage(Visitor& vis, Stage s, int tagging, Work&& work)
{
  vis.stage_started(s, tagging);
  const auto t = std::chrono::steady_clock::now();
  if constexpr(std::is_void_v<decltype(work())>) {
    work();
    vis.stage_finished(s, tagging, seconds_since(t));
  } else {
    auto result = work();
    vis.stage_finished(s, tagging, seconds_since(t));
    return result;
  }
}

// The visitor of the named parameter `visitor` (a copy of it, taken once per call) or the one
// its `std::reference_wrapper` refers to.
template <typename Visitor>
Visitor& ep_visitor_ref(Visitor& v) { return v; }
template <typename Visitor>
Visitor& ep_visitor_ref(std::reference_wrapper<Visitor>& v) { return v.get(); }
} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief a corner of the input and what the quad mesh made of it.

  A corner with target `n` is *preserved* if a quad mesh vertex lies at it (within `1e-6` of the
  bounding box diagonal of the input) with exactly `2 - n` incident quads. With
  `allow_concave_corners(true)`, concave corners (`n < 0`) are generally not preserved (they get
  one quad, see the user manual); this record says so per corner.
*/
struct Corner_outcome
{
  /// the index of the loop in `Feasibility_report::boundary_loops`
  std::size_t loop = 0;
  /// the position of the corner in that loop's `vertices`
  std::size_t position = 0;
  /// the position of the corner's vertex in `vertices(tm)`
  std::size_t vertex_index = 0;
  /// the corner's coordinates
  std::array<double, 3> point = {{0, 0, 0}};
  /// its target class `n`
  int target = 0;
  /// the number of quads it wants, `2 - n`
  int expected_quads = 0;
  /// the number of quads at the quad mesh vertex at the corner, or `-1` if there is none
  int quads = -1;
  /// `quads == expected_quads`
  bool preserved = false;
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the result of `CGAL::corner_preserving_foliation_quad_mesh()` and
  `CGAL::foliation_quad_mesh()`: a status, and a report on every step.

  When `status` is not `Status::OK`, the fields of the steps that did not run keep their
  default values and the output mesh was not modified.

  \tparam TriangleMesh the input mesh type
*/
template <typename TriangleMesh>
struct Foliation_quad_mesh_result
{
  /// `Status::OK`, or the status of the first step that failed (the feasibility analysis'
  /// first failed condition, or a later step's status)
  Status status = Status::INVALID_PARAMETER;
  /// a sentence: what was made, or why nothing was
  std::string message;
  /// the method that produced the mesh (`Method::PLAIN` when the corner-preserving entry point
  /// found no corner and ran the plain method)
  Method method = Method::CORNER_PRESERVING;
  /// `true` iff the corner-preserving entry point was called on an input without corners and
  /// ran the plain method instead
  bool ran_plain_method_without_corners = false;

  /// steps 1 and 2: the corners, `Q` and every condition (of the method actually run)
  Feasibility_report<TriangleMesh> feasibility;

  /// step 3: the tagging used (`-1` for the plain method)
  int tagging = -1;
  /// `true` iff the tagging was passed with the named parameter `tagging`
  bool tagging_forced = false;
  /// why this configuration (tagging and weights): forced, the only one that succeeded, or which measure decided
  std::string tagging_reason;
  /// the configurations tried, in the order they were run: by default for the corner-preserving
  /// method the two taggings with automatic weights (then with equal weights if neither met the
  /// quality bar); for the plain method the automatic weights, then equal weights if they differ
  std::vector<Tagging_candidate> tagging_candidates;
  /// the number of boundaries of the partial double cover (`0` for the plain method)
  std::size_t number_of_cover_boundaries = 0;

  /// step 4: the star graph weights, one per boundary of the surface foliated
  std::vector<double> star_weights;
  /// `true` iff `star_weights` were chosen automatically (the default)
  bool automatic_star_weights = false;
  /// the size-evenness objective of the map kept, and the edge-length variation of the output
  double star_weight_objective = std::numeric_limits<double>::quiet_NaN();
  /// the coefficient of variation of the output's edge lengths
  double edge_length_variation = std::numeric_limits<double>::quiet_NaN();
  /// the smoothing pass on the output: what moved, the measures before and after, its time
  Quad_mesh_smoothing_report smoothing;

  /// step 5: the report of the harmonic map (energy, iterations, factorisations, ...)
  Harmonic_map_report harmonic_map;
  /// `true` iff the input has reflex corners and the target graph is a metric tree, or a graph with
  /// cycles for several cornered loops (`Foliation_quad_meshing::compute_reflex_corner_foliation()`),
  /// instead of the star
  bool reflex_corners = false;
  /// for reflex corners: the metric tree or graph (`Foliation_quad_meshing::Metric_tree::describe()`:
  /// nodes, edges, cycles, heights, pinned boundaries; heights in the scale-normalised frame)
  std::string target_graph;
  /// for reflex corners: the report of the tree-valued map (heights, the fits at the corners,
  /// `|c1|` before and after the lengths were solved for)
  Tree_harmonic_map_report tree_harmonic_map;

  /// step 6: the height of each cylinder
  std::vector<double> cylinder_heights;
  /// step 6: the circumference of each cylinder
  std::vector<double> cylinder_circumferences;
  /// step 6: the order of each zero (on the cover, both sheets, for the corner-preserving method)
  std::vector<int> zero_orders;
  /// step 6: the number of zeros on a glued segment (fixed points of the sheet swap)
  std::size_t number_of_zeros_on_glued_segments = 0;
  /// step 6: the number of critical edges
  std::size_t number_of_critical_edges = 0;
  /// step 6: the message of the foliation structure
  std::string foliation_message;

  /// step 7: the report of the quad extraction
  Quad_extraction_report quad_extraction;

  /// the quality of the output, by `evaluate_quad_mesh_quality()`
  Quad_mesh_quality quality;
  /// the number of quads of the output
  std::size_t number_of_quads = 0;
  /// the number of irregular vertices: interior vertices of valence other than 4 and
  /// non-corner boundary vertices with other than two quads
  std::size_t number_of_singularities = 0;
  /// each corner of the input and whether it got its `2 - n` quads (empty for the plain method)
  std::vector<Corner_outcome> corners;
  /// `true` iff every entry of `corners` is preserved
  bool all_corners_preserved = true;

  /// the number of zeros of the quadratic differential
  std::size_t number_of_zeros() const { return zero_orders.size(); }
  /// `true` iff `status == Status::OK`
  bool ok() const { return status == Status::OK; }
};

namespace internal {

// `true` iff every weight is 1 (the equal-weight configuration).
inline bool ep_all_weights_one(const std::vector<double>& w)
{
  return std::all_of(w.begin(), w.end(), [](double x) { return x == 1.; });
}

// "tagging 1 with automatic weights", "equal weights", ...
inline std::string ep_candidate_name(const Tagging_candidate& c)
{
  std::string weights = "its weights";
  if(c.metric_tree) weights = "the metric tree of its reflex corners";
  else if(c.automatic_weights) weights = "automatic weights";
  else if(ep_all_weights_one(c.star_weights))
    weights = "equal weights";
  return (c.tagging >= 0 ? "tagging " + std::to_string(c.tagging) + " with " : std::string()) + weights;
}

// is_better_tagging(): `true` iff `c` is a metric-graph map whose reflex-corner conditions hold
inline bool ep_exact_reflex_corners(const Tagging_candidate& c) { return c.metric_tree && c.max_abs_c1 <= 1e-9; }

// is_better_tagging(): the shape targets a candidate's every quad should meet
constexpr double ep_target_scaled_jacobian = 0.6;
constexpr double ep_target_aspect_ratio = 3;

// `true` iff `c` succeeded with a quad mesh that passes the output contract and has every quad
// within the shape targets above
inline bool ep_on_shape_targets(const Tagging_candidate& c)
{
  return c.ok() && c.quality.satisfies_output_contract() && c.quality.min_scaled_jacobian >= ep_target_scaled_jacobian &&
         c.quality.max_aspect_ratio <= ep_target_aspect_ratio;
}

} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the criterion by which the entry points choose among the configurations they tried
  (the two taggings, automatic or equal weights): returns `true` iff candidate `a` is better
  than candidate `b`.

  Lexicographic, the first measure that differs decides:
  -# a candidate whose pipeline succeeded beats one that failed;
  -# a quad mesh that satisfies the output contract (`Quad_mesh_quality::satisfies_output_contract()`)
     beats one that does not;
  -# for reflex corners, a map whose conditions at the reflex corners hold (`max_abs_c1` at most
     `1e-9`) beats one that solves them in the least-squares sense only (a tagging that gives two
     reflex corners of a T one pinned node, on a curved T: `|c1|` `5.6e-4`);
  -# one that meets the quality bar (`Tagging_candidate::meets_quality_bar()`: minimum scaled
     Jacobian at least `0.3`, maximum aspect ratio at most `4`) beats one that does not;
  -# if both have a minimum scaled Jacobian of at least `0.5` and a maximum aspect ratio of at
     most `4`, but only one has every quad within the shape targets (minimum scaled Jacobian at
     least `0.6`, maximum aspect ratio at most `3`), that one, unless the other's edge-length
     variation is lower by more than `0.1`: the trade of even sizes against a few bad quads
     (measured on the bundled plate with two holes: tagging 1 has variation 0.267 and every quad
     within the targets, tagging 2 has 0.240 and a ring of quads of aspect ratio 3.7 around the
     round hole; the next rule alone would keep tagging 2);
  -# if both have a minimum scaled Jacobian of at least `0.5` and a maximum aspect ratio of at
     most `4` (good quads either way), the more even quad sizes: the lower coefficient of
     variation of the edge lengths, unless the two differ by at most `0.01` (measured on a plate
     with two holes: tagging 0 gives 0.31 with minimum scaled Jacobian 0.64, tagging 1 gives
     0.52 with 0.68; the next rule alone would keep the latter);
  -# the higher minimum scaled Jacobian, unless the two differ by at most `0.02`;
  -# the lower maximum aspect ratio, unless the two differ by at most 1% (relative);
  -# the quad count nearer the target: the mean of the two candidates'
     `Tagging_candidate::target_number_of_quads` (they differ only when the default edge length,
     derived from each cover's refined mesh, is used).

  If no measure decides, neither is better (the entry point then keeps the one run first).
  When `reason` is not null it receives a sentence naming the deciding measure.
*/
inline bool is_better_tagging(const Tagging_candidate& a, const Tagging_candidate& b, std::string* reason = nullptr)
{
  std::ostringstream why;
  bool better = false;
  const auto decide = [&](bool a_better, const std::string& s) {
    better = a_better;
    why << s;
  };
  const auto name = [](const Tagging_candidate& c) { return internal::ep_candidate_name(c); };
  const auto good = [](const Tagging_candidate& c) {
    return c.quality.min_scaled_jacobian >= 0.5 && c.quality.max_aspect_ratio <= 4;
  };
  const auto on_target = [](const Tagging_candidate& c) {
    return c.quality.min_scaled_jacobian >= internal::ep_target_scaled_jacobian &&
           c.quality.max_aspect_ratio <= internal::ep_target_aspect_ratio;
  };
  if(a.ok() != b.ok()) {
    decide(a.ok(), "only " + name(a.ok() ? a : b) + " succeeded");
  } else if(!a.ok()) {
    decide(false, "both failed");
  } else if(a.quality.satisfies_output_contract() != b.quality.satisfies_output_contract()) {
    decide(a.quality.satisfies_output_contract(), "only " + name(a.quality.satisfies_output_contract() ? a : b) +
                                                    " gives a quad mesh that passes the output contract");
  } else if(internal::ep_exact_reflex_corners(a) != internal::ep_exact_reflex_corners(b)) {
    decide(internal::ep_exact_reflex_corners(a), "only " + name(internal::ep_exact_reflex_corners(a) ? a : b) +
                                                   " meets the conditions at the reflex corners (|c1| <= 1e-9)");
  } else if(a.meets_quality_bar() != b.meets_quality_bar()) {
    decide(a.meets_quality_bar(), "only " + name(a.meets_quality_bar() ? a : b) +
                                    " meets the quality bar (minimum scaled Jacobian >= 0.3, maximum aspect ratio <= 4)");
  } else if(good(a) && good(b) && on_target(a) != on_target(b) &&
            (on_target(a) ? a : b).edge_length_variation <= (on_target(a) ? b : a).edge_length_variation + 0.1) {
    const bool ab = on_target(a);
    std::ostringstream s;
    s << "only " << name(ab ? a : b) << " has every quad within the shape targets (minimum scaled Jacobian "
      << (ab ? a : b).quality.min_scaled_jacobian << " >= " << internal::ep_target_scaled_jacobian << ", maximum aspect ratio "
      << (ab ? a : b).quality.max_aspect_ratio << " <= " << internal::ep_target_aspect_ratio
      << "), at an edge-length variation at most 0.1 higher (" << (ab ? a : b).edge_length_variation << " vs "
      << (ab ? b : a).edge_length_variation << ")";
    decide(ab, s.str());
  } else if(good(a) && good(b) && std::abs(a.edge_length_variation - b.edge_length_variation) > 0.01) {
    const bool ab = a.edge_length_variation < b.edge_length_variation;
    std::ostringstream s;
    s << "good quads either way, more even sizes (edge-length variation " << (ab ? a : b).edge_length_variation
      << " vs " << (ab ? b : a).edge_length_variation << ")";
    decide(ab, s.str());
  } else if(std::abs(a.quality.min_scaled_jacobian - b.quality.min_scaled_jacobian) > 0.02) {
    const bool ab = a.quality.min_scaled_jacobian > b.quality.min_scaled_jacobian;
    std::ostringstream s;
    s << "higher minimum scaled Jacobian (" << (ab ? a : b).quality.min_scaled_jacobian << " vs "
      << (ab ? b : a).quality.min_scaled_jacobian << ")";
    decide(ab, s.str());
  } else if(std::abs(a.quality.max_aspect_ratio - b.quality.max_aspect_ratio) >
            0.01 * (std::max)(a.quality.max_aspect_ratio, b.quality.max_aspect_ratio)) {
    const bool ab = a.quality.max_aspect_ratio < b.quality.max_aspect_ratio;
    std::ostringstream s;
    s << "minimum scaled Jacobians within 0.02, lower maximum aspect ratio (" << (ab ? a : b).quality.max_aspect_ratio
      << " vs " << (ab ? b : a).quality.max_aspect_ratio << ")";
    decide(ab, s.str());
  } else {
    const double target = 0.5 * (a.target_number_of_quads + b.target_number_of_quads);
    const double da = std::abs(double(a.number_of_quads) - target);
    const double db = std::abs(double(b.number_of_quads) - target);
    if(da != db) {
      std::ostringstream s;
      s << "equal quality, quad count nearer the target (" << (da < db ? a : b).number_of_quads << " vs "
        << (da < db ? b : a).number_of_quads << " for " << target << ")";
      decide(da < db, s.str());
    } else {
      decide(false, "equally good");
    }
  }
  if(reason) *reason = why.str();
  return better;
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the default of the named parameter `candidate_ranking` of the entry points: `is_better_tagging()`.

  A replacement is any object `f` with `bool f(const Tagging_candidate& a, const Tagging_candidate& b,
  std::string* reason)` that returns `true` iff `a` is better than `b`, writes a sentence into
  `*reason` when `reason` is not null, and is a strict weak order (the entry points keep the
  first candidate that no later one beats).
*/
struct Default_candidate_ranking
{
  /// returns `is_better_tagging(a, b, reason)`
  bool operator()(const Tagging_candidate& a, const Tagging_candidate& b, std::string* reason) const
  {
    return is_better_tagging(a, b, reason);
  }
};

namespace internal {
// The ranking of the candidates: the named parameter `candidate_ranking`, or is_better_tagging().
template <typename NamedParameters>
auto ep_ranking(const NamedParameters& np)
{
  return parameters::choose_parameter(parameters::get_parameter(np, fqm_np::candidate_ranking), Default_candidate_ranking());
}
} // namespace internal

namespace internal {

// Irregular vertices of a quad mesh, from the checker's histograms.
inline std::size_t ep_singularities(const Quad_mesh_quality& q)
{
  std::size_t s = 0;
  for(const auto& kv : q.interior_valences)
    if(kv.first != 4) s += kv.second;
  for(const auto& kv : q.boundary_quad_counts)
    if(kv.first != 2) s += kv.second;
  return s;
}

// What one run of steps 4-7 produced (step 3 too for the corner method), kept until the
// tagging is chosen.
template <typename QuadMesh>
struct Ep_run
{
  typedef typename boost::graph_traits<QuadMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<QuadMesh>::face_descriptor face_descriptor;
  Tagging_candidate candidate;
  QuadMesh quads;
  // the extraction's output maps on `quads`, copied to the user's maps by ep_finish()
  std::unordered_map<face_descriptor, std::size_t, boost::hash<face_descriptor> > quad_cylinder;
  std::unordered_map<vertex_descriptor, Quad_vertex_kind, boost::hash<vertex_descriptor> > vertex_kind;
  // the named parameters that make an extraction fill them, on top of `onp`
  template <typename OutNP>
  auto output_maps(const OutNP& onp)
  {
    return parameters::quad_vertex_kind_map(parameters::quad_cylinder_map(onp, boost::make_assoc_property_map(quad_cylinder)),
                                            boost::make_assoc_property_map(vertex_kind));
  }
  std::size_t number_of_cover_boundaries = 0;
  Harmonic_map_report harmonic_map;
  std::vector<double> heights, circumferences;
  std::vector<int> zero_orders;
  std::size_t zeros_on_glued = 0, critical_edges = 0;
  std::string foliation_message;
  Quad_extraction_report quad_extraction;
  std::string target_graph;
  Tree_harmonic_map_report tree_harmonic_map;
};

// `run` becomes the second attempt `aside` on the same cover, which keeps step 3's records. A Surface_mesh's descriptors are indices, which survive a move of the
// run: it is moved. Other meshes' descriptors (Polyhedron_3's handles) may not survive it, so
// `rerun()` repeats the attempt in `run` (deterministic: the same result, its work twice).
template <typename QuadMesh>
struct Ep_descriptors_survive_a_move : std::false_type {};
template <typename P>
struct Ep_descriptors_survive_a_move<Surface_mesh<P> > : std::true_type {};

template <typename QuadMesh, typename Rerun>
void ep_take_run(Ep_run<QuadMesh>& run, Ep_run<QuadMesh>& aside, Rerun rerun)
{
  if constexpr(Ep_descriptors_survive_a_move<QuadMesh>::value) {
    const std::size_t boundaries = run.number_of_cover_boundaries;
    run = std::move(aside);
    run.number_of_cover_boundaries = boundaries;
  } else {
    rerun();
  }
}

// Forgets what steps 4 to 7 recorded in `run` (they append), before they run again on the same cover.
template <typename QuadMesh>
void ep_clear_steps(Ep_run<QuadMesh>& run)
{
  run.candidate.number_of_size_refinements = 0;
  run.heights.clear();
  run.circumferences.clear();
  run.zero_orders.clear();
  run.zeros_on_glued = 0;
}

template <typename Point_3, typename QuadMesh>
void ep_record_foliation(const Foliation_structure<Point_3>& fs, Ep_run<QuadMesh>& run)
{
  run.foliation_message = fs.message;
  run.critical_edges = fs.critical_edges.size();
  for(const auto& c : fs.cylinders) {
    run.heights.push_back(c.height());
    run.circumferences.push_back(c.circumference);
  }
  for(const auto& z : fs.zeros) {
    run.zero_orders.push_back(z.order);
    if(z.on_fixed_point_set) ++run.zeros_on_glued;
  }
}

template <typename NamedParameters>
double ep_target_number_of_quads(const NamedParameters& np, const Quad_extraction_report& qx, double area)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const double n = double(choose_parameter(get_parameter(np, fqm_np::number_of_quads), 0.));
  if(n > 0) return n;
  const double h = qx.target_edge_length;
  return h > 0 ? area / (h * h) : 0.;
}

// What the steps need to know of the input, in the normalised frame (the points scaled by
// `scale`, a power of two; internal/scale_normalisation.h).
struct Ep_input
{
  double scale = 1;        // normalised = user coordinates x scale
  double area = 0;         // surface area
  double diagonal = 0;     // bounding box diagonal
  double edge_length = 0;  // the user's target_edge_length, normalised; 0 if not given
};

template <typename TriangleMesh, typename NamedParameters>
Ep_input ep_input(const TriangleMesh& tm, double scale, const NamedParameters& snp)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Ep_input in;
  in.scale = scale;
  in.area = CGAL::to_double(Polygon_mesh_processing::area(tm, snp));
  const auto vpm = choose_parameter(get_parameter(snp, internal_np::vertex_point), get_const_property_map(vertex_point, tm));
  std::vector<typename boost::property_traits<decltype(vpm)>::value_type> points;
  for(auto v : vertices(tm)) points.push_back(get(vpm, v));
  const auto box = CGAL::bounding_box(points.begin(), points.end());
  in.diagonal = std::sqrt(CGAL::to_double(CGAL::squared_distance(box.min(), box.max())));
  if(!parameters::is_default_parameter<NamedParameters, fqm_np::target_edge_length_t>::value)
    in.edge_length = scale * double(choose_parameter(get_parameter(snp, fqm_np::target_edge_length), 0.));
  return in;
}

// Memory of a run, estimated before any allocation, in bytes: per input triangle (the cover,
// its refinement, the Laplacian and its factorisation; measured peak 1.25 kB at 1M triangles,
// corner method) and per quad (the candidate meshes kept until the tagging is chosen, the
// extraction's grid, the quality evaluation; measured 650 B at 400k quads), each with a margin.
inline double ep_estimated_memory(std::size_t input_faces, double quads)
{
  return 2048. * double(input_faces) + 1024. * quads;
}

inline double ep_memory_limit_default() { return 8. * (1u << 30); }

// The requested size against what the input can carry, and the memory estimate against the
// cap: false (with the result failed and a sentence in user units) if either is out of range.
// `estimate_out`, if not null, receives the estimate of one run.
template <typename TriangleMesh, typename NamedParameters, typename Result>
bool ep_check_size(const TriangleMesh& tm, const Ep_input& in, const NamedParameters& np, Result& r,
                   double* estimate_out = nullptr)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  std::ostringstream msg;
  const double diagonal = in.diagonal / in.scale; // user units
  const double lo = 1e-6 * in.diagonal, hi = in.diagonal;
  double quads = double(faces(tm).size()); // the default size: 3 mean edges, fewer quads than triangles
  if constexpr(!parameters::is_default_parameter<NamedParameters, fqm_np::sizing_field_t>::value) {
    // the field (normalised by with_normalised_points) at the input's face centroids: in range,
    // and the quads it asks for
    const auto field = parameters::get_parameter(np, fqm_np::sizing_field);
    const auto vpm = parameters::get_parameter(np, internal_np::vertex_point);
    typedef typename boost::property_traits<decltype(vpm)>::value_type Point;
    auto fail = [&](const std::string& m) {
      r.status = Status::INVALID_PARAMETER;
      r.message = m;
      return false;
    };
    if(!parameters::is_default_parameter<NamedParameters, fqm_np::target_edge_length_t>::value)
      return fail("give sizing_field or target_edge_length, not both");
    // with number_of_quads the field is scaled to it: only its ratios matter
    const bool relative = !parameters::is_default_parameter<NamedParameters, fqm_np::number_of_quads_t>::value;
    double wanted = 0;
    for(auto f : faces(tm)) {
      std::array<Point, 3> p;
      int k = 0;
      for(auto v : vertices_around_face(halfedge(f, tm), tm))
        if(k < 3) p[std::size_t(k++)] = get(vpm, v);
      const double s = CGAL::to_double(field(CGAL::centroid(p[0], p[1], p[2])));
      if(relative ? !(s > 0 && std::isfinite(s)) : !(s >= lo && s <= hi)) {
        const Point c = CGAL::centroid(p[0], p[1], p[2]);
        // a vertex_sizing_map is the field here (internal/vertex_sizing_field.h): say so
        msg << (parameters::is_default_parameter<NamedParameters, fqm_np::vertex_sizing_map_t>::value
                  ? "sizing_field is "
                  : "vertex_sizing_map, interpolated, is ")
            << s / in.scale << " at (" << CGAL::to_double(c.x()) / in.scale << ", "
            << CGAL::to_double(c.y()) / in.scale << ", " << CGAL::to_double(c.z()) / in.scale << "), ";
        if(relative) msg << "not positive and finite";
        else
          msg << "outside [1e-6, 1] x the bounding box diagonal " << diagonal << ", i.e. [" << lo / in.scale << ", "
              << hi / in.scale << "]";
        return fail(msg.str());
      }
      wanted += CGAL::to_double(Polygon_mesh_processing::face_area(f, tm, np)) / (s * s);
    }
    quads = wanted;
  }
  if(!parameters::is_default_parameter<NamedParameters, fqm_np::target_edge_length_t>::value) {
    const double h = in.edge_length;
    if(!(h >= lo && h <= hi)) {
      msg << "target_edge_length " << h / in.scale << " is outside [1e-6, 1] x the bounding box diagonal "
          << diagonal << ", i.e. [" << lo / in.scale << ", " << hi / in.scale << "]";
      r.status = Status::INVALID_PARAMETER;
      r.message = msg.str();
      return false;
    }
    quads = in.area / (h * h);
  } else if(!parameters::is_default_parameter<NamedParameters, fqm_np::number_of_quads_t>::value) {
    const double n = double(choose_parameter(get_parameter(np, fqm_np::number_of_quads), 0.));
    const double most = in.area / (lo * lo);
    if(!(n >= 1 && n <= most)) {
      msg << "number_of_quads " << n << " is outside [1, " << most
          << "] (at most one quad per square of 1e-6 x the bounding box diagonal)";
      r.status = Status::INVALID_PARAMETER;
      r.message = msg.str();
      return false;
    }
    quads = n;
  }
  const double limit = double(choose_parameter(get_parameter(np, fqm_np::memory_limit), ep_memory_limit_default()));
  const double estimate = ep_estimated_memory(faces(tm).size(), quads);
  if(estimate_out) *estimate_out = estimate;
  if(!(estimate <= limit)) {
    msg << "the run would need about " << estimate / double(1u << 20) << " MiB (" << faces(tm).size()
        << " input triangles, about " << quads << " quads), more than memory_limit = " << limit / double(1u << 20)
        << " MiB; ask for fewer quads or raise memory_limit";
    r.status = Status::MEMORY_LIMIT_EXCEEDED;
    r.message = msg.str();
    return false;
  }
  return true;
}

// Step 7 and the evaluation, shared by both methods; `extract(out, h)` calls the extraction
// with the output's own point map, and with target edge length `h` if `h > 0`. When the size is
// the default one (neither target_edge_length nor number_of_quads given) and the mesh has an
// inverted quad corner, or misses the quality bar (the surface is curved too strongly for quads
// that coarse), the extraction is repeated with the edge length divided by sqrt(2), at most
// three times, as long as each refinement is better (fewer inverted corners, or a minimum
// scaled Jacobian higher by 0.02); a refinement that is not is undone. The `tolerated` inverted
// corners are those a concave input corner in one quad makes anyway; with such corners the
// quality bar is out of reach and only inverted corners count.
template <typename TriangleMesh, typename QuadMesh, typename NamedParameters, typename Extract, typename Visitor>
class Ep_sized_extraction
{
  static constexpr bool no_field = parameters::is_default_parameter<NamedParameters, fqm_np::sizing_field_t>::value;
  // Unless the user chose (a sizing field always has a step per cylinder), a step per cylinder
  // first, and one step for the whole surface if that mesh misses the shape targets: the first
  // gives more even sizes on most inputs, the second is safer where the steps differ much
  // between cylinders (user manual, "Size Control").
  static constexpr bool fall_back_to_one_step =
    no_field && parameters::is_default_parameter<NamedParameters, fqm_np::local_grid_steps_t>::value;
  typedef typename boost::property_traits<typename boost::property_map<QuadMesh, CGAL::vertex_point_t>::type>::value_type
    Quad_point;
  // A mesh to come back to after a try that loses: its smoothed points and its candidate. A run's
  // meshes cannot be copied in general (see ep_take_run()), but the extraction is deterministic: the
  // same size gives the same mesh again, which then takes back its points and measures instead of
  // being smoothed and measured a second time.
  struct Kept
  {
    Tagging_candidate candidate;
    std::vector<Quad_point> points;
  };

public:
  Ep_sized_extraction(const TriangleMesh& tm, const Feasibility_report<TriangleMesh>& report, const Ep_input& input,
                      std::size_t tolerated, const NamedParameters& np, Extract extract, Ep_run<QuadMesh>& run,
                      Visitor& vis)
    : tm_(tm), report_(report), input_(input), tolerated_(tolerated), np_(np), extract_(extract), run_(run), vis_(vis)
  {}

  void run()
  {
    const bool default_size = parameters::is_default_parameter<NamedParameters, fqm_np::target_edge_length_t>::value &&
                              parameters::is_default_parameter<NamedParameters, fqm_np::number_of_quads_t>::value && no_field;
    double h = input_.edge_length; // the user's edge length in the normalised frame, or 0
    if(!run_at(h)) return;
    while(default_size && run_.candidate.number_of_size_refinements < 3 && wants_finer() &&
          run_.quad_extraction.target_edge_length > 0) {
      const Kept coarser = keep();
      const double finer = run_.quad_extraction.target_edge_length / std::sqrt(2.);
      if(run_at(finer) && better(run_.candidate.quality, coarser.candidate.quality)) {
        h = finer;
        ++run_.candidate.number_of_size_refinements;
        continue;
      }
      // not better (or failed): back to the coarser mesh
      if(!restore(h, coarser)) return;
      break;
    }
    measure();
    if constexpr(fall_back_to_one_step) {
      if(ep_on_shape_targets(run_.candidate)) return;
      // The same size with one step, kept if the ranking prefers it; else back to the first mesh.
      const Kept per_cylinder = keep();
      local_ = false;
      if(run_at(h)) {
        measure();
        if(ep_ranking(np_)(run_.candidate, per_cylinder.candidate, nullptr)) return;
      }
      local_ = true;
      if(restore(h, per_cylinder)) measure();
    }
  }

private:
  // step 7 alone, at edge length `h`
  bool extract_at(double h)
  {
    ep_stage(vis_, Stage::QUAD_EXTRACTION, run_.candidate.tagging, [&] {
      CGAL::clear(run_.quads);
      run_.quad_cylinder.clear();
      run_.vertex_kind.clear();
      run_.candidate.local_grid_steps = local_;
      run_.quad_extraction = extract_(run_.quads, h, local_);
    });
    run_.candidate.status = run_.quad_extraction.status;
    run_.candidate.message = run_.quad_extraction.message;
    return run_.quad_extraction.ok();
  }

  void evaluate()
  {
    run_.candidate.quality = ep_stage(vis_, Stage::QUALITY, run_.candidate.tagging, [&] {
      return evaluate_quad_mesh_quality_against(run_.quads, tm_, report_, parameters::default_values(), np_);
    });
  }

  // step 7, the quality check and the smoothing pass, at edge length `h`
  bool run_at(double h)
  {
    if(!extract_at(h)) return false;
    evaluate();
    if(!parameters::choose_parameter(parameters::get_parameter(np_, fqm_np::smooth_quad_mesh), true)) return true;
    // The pass moves vertices only: a mesh whose connectivity fails the contract (valences,
    // corners, topology) fails it after the pass too, and loses to any mesh that passes.
    if(run_.candidate.quality.has_valid_connectivity()) {
      run_.candidate.smoothing = ep_stage(vis_, Stage::SMOOTHING, run_.candidate.tagging, [&] {
        return smooth_quad_mesh(run_.quads, tm_,
                                parameters::quad_vertex_kind_map(boost::make_assoc_property_map(run_.vertex_kind)), np_);
      });
      evaluate();
    } else {
      run_.candidate.smoothing = Quad_mesh_smoothing_report();
      run_.candidate.smoothing.message = "not smoothed: the connectivity fails the output contract";
    }
    return true;
  }

  bool wants_finer() const
  {
    return run_.candidate.quality.inverted_corners > tolerated_ || (tolerated_ == 0 && !run_.candidate.meets_quality_bar());
  }

  static bool better(const Quad_mesh_quality& a, const Quad_mesh_quality& b)
  {
    if(a.inverted_corners != b.inverted_corners) return a.inverted_corners < b.inverted_corners;
    return a.min_scaled_jacobian > b.min_scaled_jacobian + 0.02;
  }

  Kept keep() const
  {
    Kept k{run_.candidate, {}};
    const auto vpm = get(CGAL::vertex_point, run_.quads);
    for(auto v : vertices(run_.quads)) k.points.push_back(get(vpm, v));
    return k;
  }

  bool restore(double h, const Kept& k)
  {
    if(!extract_at(h)) return false;
    CGAL_assertion(vertices(run_.quads).size() == k.points.size());
    if(vertices(run_.quads).size() != k.points.size()) return run_at(h); // (unreachable: deterministic)
    const auto vpm = get(CGAL::vertex_point, run_.quads);
    std::size_t i = 0;
    for(auto v : vertices(run_.quads)) put(vpm, v, k.points[i++]);
    run_.candidate = k.candidate;
    return true;
  }

  void measure()
  {
    run_.candidate.number_of_quads = faces(run_.quads).size();
    run_.candidate.target_number_of_quads = ep_target_number_of_quads(np_, run_.quad_extraction, input_.area);
    // with a sizing field, how evenly the quads follow it (the ranking compares this)
    if constexpr(no_field)
      run_.candidate.edge_length_variation = edge_length_variation(run_.quads);
    else
      run_.candidate.edge_length_variation =
        edge_length_variation(run_.quads, parameters::sizing_field(parameters::get_parameter(np_, fqm_np::sizing_field)));
  }

  const TriangleMesh& tm_;
  const Feasibility_report<TriangleMesh>& report_;
  const Ep_input& input_;
  const std::size_t tolerated_;
  const NamedParameters& np_;
  Extract extract_;
  Ep_run<QuadMesh>& run_;
  Visitor& vis_;
  bool local_ = parameters::choose_parameter(parameters::get_parameter(np_, fqm_np::local_grid_steps), true) || !no_field;
};

template <typename TriangleMesh, typename QuadMesh, typename NamedParameters, typename Extract, typename Visitor>
void ep_extract_and_evaluate(const TriangleMesh& tm, const Feasibility_report<TriangleMesh>& report, const Ep_input& input,
                             std::size_t tolerated, const NamedParameters& np, Extract extract, Ep_run<QuadMesh>& run,
                             Visitor& vis)
{
  Ep_sized_extraction<TriangleMesh, QuadMesh, NamedParameters, Extract, Visitor>(tm, report, input, tolerated, np, extract,
                                                                                 run, vis)
    .run();
}

// Where the star weights of a run come from.
enum class Ep_weights { AUTOMATIC, EQUAL, GIVEN };

template <typename NamedParameters>
Ep_weights ep_weight_mode(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  if(!parameters::is_default_parameter<NamedParameters, fqm_np::boundary_weights_t>::value) return Ep_weights::GIVEN;
  return choose_parameter(get_parameter(np, fqm_np::automatic_star_weights), true) ? Ep_weights::AUTOMATIC
                                                                                  : Ep_weights::EQUAL;
}

// Records the weight search in the run; false (with the run failed) if it failed.
template <typename QuadMesh>
bool ep_record_weight_choice(const Star_weight_choice& w, Ep_run<QuadMesh>& run)
{
  run.candidate.automatic_weights = true;
  run.candidate.equal_weights_objective = w.equal_weights_objective;
  run.candidate.objective = w.objective;
  run.candidate.number_of_weight_evaluations = w.number_of_evaluations;
  run.candidate.number_of_weight_maps = w.number_of_maps;
  if(w.ok()) return true;
  run.candidate.status = w.status;
  run.candidate.message = "star weights: " + w.message;
  return false;
}

// A run failed at a stage: its status and the stage's message.
template <typename QuadMesh>
void ep_fail(Ep_run<QuadMesh>& run, Status status, const std::string& stage, const std::string& message)
{
  run.candidate.status = status;
  run.candidate.message = stage + ": " + message;
}

// Step 3: the partial double cover for `tagging` (the last `tagging` in a pack wins); false
// (the run failed) if it could not be built.
template <typename TriangleMesh, typename Cover, typename QuadMesh, typename NamedParameters, typename Visitor>
bool ep_make_cover(const TriangleMesh& tm, const Feasibility_report<TriangleMesh>& report, int tagging,
                   const NamedParameters& np, Cover& cover, Ep_run<QuadMesh>& run, Visitor& vis)
{
  run.candidate.tagging = tagging;
  const Status cs = ep_stage(vis, Stage::COVER, tagging,
                             [&] { return make_partial_double_cover(tm, report, cover, parameters::tagging(np, tagging)); });
  run.candidate.status = cs;
  run.candidate.message = cover.message();
  if(cs != Status::OK) {
    ep_fail(run, cs, "partial double cover", cover.message());
    return false;
  }
  run.number_of_cover_boundaries = cover.number_of_boundaries();
  return true;
}

// The later steps work on the cover's own meshes: its point and index maps replace those of
// the input (every other named parameter is forwarded unchanged).
template <typename Cover, typename NamedParameters>
auto ep_cover_parameters(const Cover& cover, const NamedParameters& np)
{
  return np.vertex_point_map(get(CGAL::vertex_point, cover.sheet())).vertex_index_map(get(boost::vertex_index, cover.sheet()));
}

// Step 7 on a foliation domain: the trajectories traced into quads (on the cover, the half on the
// input's sheet kept). `np` is the input's pack: the evaluation reads the input's points from it;
// `dnp` the domain's (the cover's own maps, or `np` itself for the plain method).
template <typename TriangleMesh, typename Domain, typename Foliation, typename NamedParameters, typename DomainParameters,
          typename QuadMesh, typename Visitor>
void ep_extract_on(const TriangleMesh& tm, const Feasibility_report<TriangleMesh>& report, const Ep_input& input,
                   std::size_t tolerated, const Domain& domain, const Foliation& fs, const NamedParameters& np,
                   const DomainParameters& dnp, Ep_run<QuadMesh>& run, Visitor& vis)
{
  ep_extract_and_evaluate(tm, report, input, tolerated, np,
                          [&](QuadMesh& out, double h, bool local) {
                            const auto onp = parameters::local_grid_steps(
                              run.output_maps(dnp.vertex_point_map(get(CGAL::vertex_point, out))), local);
                            return h > 0 ? extract_quad_mesh(domain, fs, out, parameters::target_edge_length(onp, h))
                                         : extract_quad_mesh(domain, fs, out, onp);
                          },
                          run, vis);
}

// What the step runner needs of each model of FoliationDomain besides the concept: the mesh the
// weight search solved on (the cover's sheet: one sheet is enough; the input itself), the search's
// map on it (in the order of its vertices) as a warm start, storage for the map on the domain, and
// the weight objective of that map (on the cover's own points; on the input's, from `np`).
template <typename TriangleMesh, typename GeomTraits>
const typename Partial_double_cover<TriangleMesh, GeomTraits>::Mesh&
ep_search_mesh(const Partial_double_cover<TriangleMesh, GeomTraits>& cover) { return cover.sheet(); }
template <typename TriangleMesh>
const TriangleMesh& ep_search_mesh(const Plain_foliation_domain<TriangleMesh>& domain) { return domain.mesh(); }

template <typename TriangleMesh, typename GeomTraits>
auto ep_initial_map(const Partial_double_cover<TriangleMesh, GeomTraits>&, const std::vector<Star_point>& searched)
{
  return CGAL::make_property_map(searched); // (sheet indices)
}
template <typename TriangleMesh>
auto ep_initial_map(const Plain_foliation_domain<TriangleMesh>& domain, const std::vector<Star_point>& searched)
{
  auto m = get(CGAL::dynamic_vertex_property_t<Star_point>(), domain.mesh());
  std::size_t i = 0;
  for(auto v : vertices(domain.mesh())) put(m, v, searched[i++]);
  return m;
}

template <typename TriangleMesh, typename GeomTraits>
auto ep_map_storage(const Partial_double_cover<TriangleMesh, GeomTraits>& cover, std::vector<Star_point>& storage)
{
  storage.resize(cover.mesh().number_of_vertices());
  return CGAL::make_property_map(storage);
}
template <typename TriangleMesh>
auto ep_map_storage(const Plain_foliation_domain<TriangleMesh>& domain, std::vector<Star_point>&)
{
  return get(CGAL::dynamic_vertex_property_t<Star_point>(), domain.mesh());
}

template <typename TriangleMesh, typename GeomTraits, typename Map, typename NamedParameters>
double ep_objective(const Partial_double_cover<TriangleMesh, GeomTraits>& cover, Map phi, const NamedParameters&)
{
  return evaluate_star_weight_objective(cover.mesh(), phi);
}
template <typename TriangleMesh, typename Map, typename NamedParameters>
double ep_objective(const Plain_foliation_domain<TriangleMesh>& domain, Map phi, const NamedParameters& np)
{
  return evaluate_star_weight_objective(domain.mesh(), phi, np);
}

// Steps 4 to 7 on a foliation domain (the cover of one tagging, or the input itself for the plain
// method), with the weights of `mode`: `automatic` is the search's choice for Ep_weights::AUTOMATIC
// (read in that mode only), `tolerated` the inverted quad corners the input's concave corners make
// anyway, `np` the input's pack and `dnp` the domain's (ep_extract_on()).
template <typename TriangleMesh, typename Domain, typename QuadMesh, typename NamedParameters,
          typename DomainParameters, typename Visitor>
void ep_run_steps(const TriangleMesh& tm, const Feasibility_report<TriangleMesh>& report, const Domain& domain,
                  Ep_weights mode, const Star_weight_choice* automatic, std::size_t tolerated, const Ep_input& input,
                  const NamedParameters& np, const DomainParameters& dnp, Ep_run<QuadMesh>& run, Visitor& vis)
{
  const int tagging = run.candidate.tagging;
  std::vector<double> weights(domain.number_of_boundaries(), 1.);
  if(mode == Ep_weights::AUTOMATIC) {
    if(!ep_record_weight_choice(*automatic, run)) return;
    weights = automatic->weights;
  }

  // Step 4: the metric star graph, one edge per boundary of the domain.
  const Metric_star_graph star = ep_stage(vis, Stage::STAR_GRAPH, tagging, [&] {
    return mode == Ep_weights::GIVEN ? make_metric_star_graph(domain, np)
                                     : make_metric_star_graph(domain, parameters::boundary_weights(weights));
  });
  if(star.status != Status::OK) return ep_fail(run, star.status, "metric star graph", star.message);
  for(std::size_t i = 0; i < star.number_of_edges(); ++i) run.candidate.star_weights.push_back(star.weight(i));

  // Step 5: the graph-valued harmonic map from the domain to the star, warm-started from the
  // search's map when there is one (the same minimiser, fewer factorisations).
  const auto& searched_on = ep_search_mesh(domain);
  const bool warm = mode == Ep_weights::AUTOMATIC &&
                    automatic->harmonic_map.size() == std::size_t(num_vertices(searched_on));
  std::vector<Star_point> storage;
  auto phi = ep_map_storage(domain, storage);
  run.harmonic_map = ep_stage(vis, Stage::HARMONIC_MAP, tagging, [&] {
    return warm ? compute_harmonic_map(domain, star, phi,
                                       parameters::initial_harmonic_map(dnp, ep_initial_map(domain, automatic->harmonic_map)))
                : compute_harmonic_map(domain, star, phi, dnp);
  });
  if(!run.harmonic_map.ok()) return ep_fail(run, run.harmonic_map.status, "harmonic map", run.harmonic_map.message);
  // (a search on a simplified copy gives the copy's objective: the ranking compares the surface's)
  if(mode != Ep_weights::AUTOMATIC || automatic->number_of_search_faces != std::size_t(faces(searched_on).size()))
    run.candidate.objective = ep_objective(domain, phi, dnp);

  // Step 6: the holomorphic quadratic differential: zeros, critical graph, cylinders.
  const auto fs = ep_stage(vis, Stage::FOLIATION, tagging, [&] { return compute_foliation_structure(domain, star, phi, dnp); });
  ep_record_foliation(fs, run);
  if(!fs.ok()) return ep_fail(run, fs.status, "foliation", fs.message);

  // Step 7: the trajectories traced into quads.
  ep_extract_on(tm, report, input, tolerated, domain, fs, np, dnp, run, vis);
}

// Steps 3 to 7 of the corner-preserving method for one tagging, with the weights of `mode`.
template <typename TriangleMesh, typename QuadMesh, typename NamedParameters, typename Visitor>
void ep_run_corner_steps(const TriangleMesh& tm, const Feasibility_report<TriangleMesh>& report, int tagging,
                         Ep_weights mode, const Ep_input& input, const NamedParameters& np, Ep_run<QuadMesh>& run,
                         Visitor& vis)
{
  typedef typename Get_traits<TriangleMesh, NamedParameters>::type GT;
  Partial_double_cover<TriangleMesh, GT> cover;
  if(!ep_make_cover(tm, report, tagging, np, cover, run, vis)) return;
  // The star weights: the automatic choice (the weights that make the quad sizes most even),
  // equal weights, or the user's.
  Star_weight_choice w;
  if(mode == Ep_weights::AUTOMATIC) w = ep_stage(vis, Stage::STAR_WEIGHTS, tagging, [&] { return choose_star_weights(cover, np); });
  // (a concave corner in one quad makes inverted corners anyway: tolerated)
  ep_run_steps(tm, report, cover, mode, &w, report.number_of_concave_corners, input, np, ep_cover_parameters(cover, np),
               run, vis);
}

// ep_run_reflex_steps() lengthens the holes' legs once when the shortest is below this fraction of
// the row height, to at most this factor of the holes' radii (measured: bundled plate with two
// holes 0.51 -> 0.98, L bracket with a hole 0.43 -> 1.17)
constexpr double ep_hole_leg_row_fraction = 0.75;
constexpr double ep_hole_leg_max_factor = 2;

// Steps 4 to 7 of a reflex-corner configuration on its cover, the boundary heights within
// `level_tolerance` of the height range grouped, the holes' legs `leg_factor` times their radius.
template <typename TriangleMesh, typename Cover, typename QuadMesh, typename NamedParameters, typename CoverParameters,
          typename Visitor>
void ep_reflex_attempt(const TriangleMesh& tm, const Feasibility_report<TriangleMesh>& report, Cover& cover,
                       bool with_holes, const Ep_input& input, const NamedParameters& np, const CoverParameters& cnp,
                       double level_tolerance, double leg_factor, Ep_run<QuadMesh>& out, Visitor& vis)
{
  const int tagging = out.candidate.tagging;
  out.candidate.metric_tree = true;
  // Steps 4 and 5: the graph and its lengths (the reflex-corner conditions), then the map on the cover.
  Metric_tree tree;
  std::vector<Tree_point> sheet_map, cover_map;
  std::vector<double> heights;
  Tree_harmonic_map_report cover_report;
  ep_stage(vis, Stage::HARMONIC_MAP, tagging, [&] {
    if(with_holes) { // corner-free loops: the star solver with pinned boundaries, on both sheets at once
      out.tree_harmonic_map = compute_reflex_corner_foliation_with_holes(
        report, cover, tree, cover_map,
        parameters::hole_leg_length(parameters::reflex_level_tolerance(np, level_tolerance), leg_factor));
      cover_report = out.tree_harmonic_map;
    } else {
      out.tree_harmonic_map =
        compute_reflex_corner_foliation(report, cover, tree, sheet_map, parameters::reflex_level_tolerance(np, level_tolerance));
      if(out.tree_harmonic_map.ok())
        cover_report = compute_cover_tree_harmonic_map(cover, tree, sheet_map, cover_map, heights, np);
    }
  });
  if(!out.tree_harmonic_map.ok())
    return ep_fail(out, out.tree_harmonic_map.status, "reflex-corner foliation", out.tree_harmonic_map.message);
  if(!cover_report.ok()) return ep_fail(out, cover_report.status, "tree harmonic map", cover_report.message);
  out.target_graph = tree.describe();
  out.candidate.max_abs_c1 = out.tree_harmonic_map.max_abs_c1;
  out.candidate.star_weights = out.tree_harmonic_map.boundary_heights;
  out.harmonic_map.status = Status::OK;
  out.harmonic_map.energy = cover_report.energy;
  out.harmonic_map.factorizations = out.tree_harmonic_map.factorizations;
  out.harmonic_map.solves = out.tree_harmonic_map.solves;
  out.harmonic_map.message = out.tree_harmonic_map.message;

  // Step 6 on the graph, step 7 unchanged.
  const auto fs =
    ep_stage(vis, Stage::FOLIATION, tagging, [&] { return compute_foliation_structure(cover, tree, cover_map, cnp); });
  ep_record_foliation(fs, out);
  if(!fs.ok()) return ep_fail(out, fs.status, "foliation", fs.message);
  ep_extract_on(tm, report, input, 0, cover, fs, np, cnp, out, vis); // every corner exact: nothing tolerated
}

// Steps 3 to 7 of the corner-preserving method on an input with reflex corners (n = -1) (user
// manual, "Target graphs beyond the star"): the target is the metric tree or graph whose lengths
// make every reflex corner's singular coefficient c1 vanish (next to round holes: the tree with
// the holes' legs at a junction, "Reflex Corners next to Round Holes"), so there are no weights
// to search; steps 6 and 7 are those of the star, on the graph's foliation.
template <typename TriangleMesh, typename QuadMesh, typename NamedParameters, typename Visitor>
void ep_run_reflex_steps(const TriangleMesh& tm, const Feasibility_report<TriangleMesh>& report, int tagging,
                         const Ep_input& input, const NamedParameters& np, Ep_run<QuadMesh>& run, Visitor& vis)
{
  typedef typename Get_traits<TriangleMesh, NamedParameters>::type GT;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  run.candidate.metric_tree = true; // also on failure, so that the candidate is named by its method
  Partial_double_cover<TriangleMesh, GT> cover;
  if(!ep_make_cover(tm, report, tagging, np, cover, run, vis)) return;
  const auto cnp = ep_cover_parameters(cover, np);
  const bool with_holes = internal::has_corner_free_loops(cover);

  auto attempt = [&](double level_tolerance, double leg_factor, Ep_run<QuadMesh>& out) {
    ep_reflex_attempt(tm, report, cover, with_holes, input, np, cnp, level_tolerance, leg_factor, out, vis);
  };
  const double tolerance = choose_parameter(get_parameter(np, fqm_np::reflex_level_tolerance), 1e-3);
  const double leg_factor = choose_parameter(get_parameter(np, fqm_np::hole_leg_length), 0.5);
  attempt(tolerance, leg_factor, run);

  // A second attempt, tried aside first and, if `adopt(aside)`, taken into `run` (ep_take_run()),
  // its `note` added to the message.
  auto retry = [&](double level_tolerance, double legs, auto adopt, const std::string& note) {
    Ep_run<QuadMesh> aside;
    aside.candidate.tagging = tagging;
    aside.candidate.metric_tree = true;
    attempt(level_tolerance, legs, aside);
    if(!adopt(aside)) return;
    ep_take_run(run, aside, [&] {
      ep_clear_steps(run);
      attempt(level_tolerance, legs, run);
    });
    run.tree_harmonic_map.message += note;
  };

  // Two pinned levels closer than half a row cannot both be kept by the quantisation: the layer
  // between them gets no row and the reflex corners on them lose a quad (on curved surfaces the
  // exact conditions put the two reflex levels of a T, or of holes side by side, 0.1-2% of the
  // height range apart). Once, their boundaries are then given one height: the conditions are
  // solved with one unknown for them, in the least-squares sense.
  if(run.quad_extraction.number_of_merged_layers > 0 && !run.candidate.quality.satisfies_output_contract()) {
    const std::vector<double>& h = run.tree_harmonic_map.boundary_heights;
    const double range = h.empty() ? 0. : *std::max_element(h.begin(), h.end()) - *std::min_element(h.begin(), h.end());
    const double snap = range > 0 ? 0.5 * run.quad_extraction.target_edge_length / range : 0.;
    if(snap > tolerance && snap < 0.5)
      retry(snap, leg_factor, [](const Ep_run<QuadMesh>& snapped) { return snapped.candidate.quality.satisfies_output_contract(); },
            "; boundary heights within half a row grouped (reflex_level_tolerance " + std::to_string(snap) + ")");
  }

  // A hole's cylinder is as high as its leg, and gets at least one row: a leg much lower than the
  // row height `delta` makes a ring of flat quads around the hole (on the bundled plate with two
  // holes, legs of 0.51 delta gave aspect ratio 3.9). Once, the legs are then lengthened to one
  // row, and that map is kept if the ranking (`is_better_tagging()` by default) prefers it. (The row height grows with the
  // legs, through the flat area, so the ring gets nearer to one row, not exactly one.)
  if(with_holes && run.candidate.ok() && parameters::is_default_parameter<NamedParameters, fqm_np::hole_leg_length_t>::value) {
    const std::vector<double>& legs = run.tree_harmonic_map.hole_leg_lengths;
    double shortest = std::numeric_limits<double>::infinity();
    for(double e : legs) if(e > 0) shortest = (std::min)(shortest, e);
    const double delta = run.quad_extraction.delta;
    if(std::isfinite(shortest) && delta > 0 && shortest < ep_hole_leg_row_fraction * delta) {
      const double longer = (std::min)(leg_factor * delta / shortest, ep_hole_leg_max_factor);
      retry(tolerance, longer,
            [&](const Ep_run<QuadMesh>& lengthened) { return ep_ranking(np)(lengthened.candidate, run.candidate, nullptr); },
            "; holes' legs lengthened to one row (hole_leg_length " + std::to_string(longer) + ")");
    }
  }
}

// The most cornered loops the graph pipeline takes: it tries every tagging, 2^k of them.
constexpr std::size_t ep_max_cornered_loops = 3;

// The inputs the metric-graph pipeline serves: concave corners and no failed condition but
// CONCAVE_CORNERS and SEVERAL_CORNERED_LOOPS, every concave corner reflex (n = -1), and at most
// ep_max_cornered_loops cornered loops (holes without corners are served by
// compute_reflex_corner_foliation_with_holes()). `why` says what is missing when only the
// configuration is at fault.
template <typename TriangleMesh>
bool ep_reflex_corners_supported(const Feasibility_report<TriangleMesh>& f, std::string& why)
{
  if(f.number_of_concave_corners == 0) return false;
  for(Status c : f.failed_conditions)
    if(c != Status::CONCAVE_CORNERS && c != Status::SEVERAL_CORNERED_LOOPS) return false;
  for(const auto& loop : f.boundary_loops)
    for(std::size_t c : loop.corners)
      if(loop.targets[c] < -1) {
        why = "a corner has n = -2 (a slit): not supported yet";
        return false;
      }
  if(f.number_of_cornered_loops > ep_max_cornered_loops) {
    std::ostringstream m;
    m << f.number_of_cornered_loops << " loops with corners: at most " << ep_max_cornered_loops
      << " are supported (every tagging is tried, 2^k of them)";
    why = m.str();
    return false;
  }
  return true;
}

// Emptying the output before it is written. Surface_mesh::clear() would also remove the property
// maps added to it, some of which may be the user's maps of np_out: those are kept.
template <typename QuadMesh>
void ep_clear_output(QuadMesh& m) { CGAL::clear(m); }
template <typename P>
void ep_clear_output(Surface_mesh<P>& m) { m.clear_without_removing_property_maps(); }

// Copies the kept run into the result and the output mesh (through np_out), back in the user's
// coordinates (the inverse of the normalising power of two: exact). A mesh that fails the output
// contract is copied too, for inspection, but its status is QUAD_MESH_CHECK_FAILED.
template <typename TriangleMesh, typename QuadMesh, typename NamedParametersOut>
void ep_finish(Ep_run<QuadMesh>& run, const Ep_input& input, Foliation_quad_mesh_result<TriangleMesh>& r,
               QuadMesh& quad_mesh, const NamedParametersOut& np_out)
{
  typedef typename boost::graph_traits<QuadMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<QuadMesh>::face_descriptor face_descriptor;
  r.number_of_cover_boundaries = run.number_of_cover_boundaries;
  r.star_weights = run.candidate.star_weights;
  r.automatic_star_weights = run.candidate.automatic_weights;
  r.star_weight_objective = run.candidate.objective;
  r.edge_length_variation = run.candidate.edge_length_variation;
  r.smoothing = run.candidate.smoothing;
  r.harmonic_map = run.harmonic_map;
  r.target_graph = run.target_graph;
  r.tree_harmonic_map = run.tree_harmonic_map;
  r.cylinder_heights = run.heights;
  r.cylinder_circumferences = run.circumferences;
  r.zero_orders = run.zero_orders;
  r.number_of_zeros_on_glued_segments = run.zeros_on_glued;
  r.number_of_critical_edges = run.critical_edges;
  r.foliation_message = run.foliation_message;
  r.quad_extraction = run.quad_extraction;
  r.quad_extraction.target_edge_length /= input.scale;
  r.quad_extraction.surface_area /= input.scale * input.scale;
  r.status = run.candidate.status;
  if(!run.candidate.ok()) {
    r.message = run.candidate.message;
    return;
  }
  r.quality = run.candidate.quality;
  r.number_of_quads = run.candidate.number_of_quads;
  r.number_of_singularities = ep_singularities(r.quality);
  if(!r.quality.satisfies_output_contract()) {
    r.status = Status::QUAD_MESH_CHECK_FAILED;
    r.message = "the quad mesh fails the output contract: " + r.quality.failed_checks() +
                " (it is returned for inspection; a concave corner, or a size too coarse or too fine for the"
                " foliation to resolve, can cause this)";
  }
  // the output is written only now, when a mesh was made, through the output's own pack
  ep_clear_output(quad_mesh);
  std::vector<std::pair<vertex_descriptor, vertex_descriptor> > v2v;
  std::vector<std::pair<face_descriptor, face_descriptor> > f2f;
  auto qpm = parameters::choose_parameter(parameters::get_parameter(np_out, internal_np::vertex_point),
                                          get_property_map(CGAL::vertex_point, quad_mesh));
  CGAL::copy_face_graph(run.quads, quad_mesh,
                        parameters::vertex_to_vertex_output_iterator(std::back_inserter(v2v))
                          .face_to_face_output_iterator(std::back_inserter(f2f)),
                        parameters::vertex_point_map(qpm));
  auto cylinder_map = quad_cylinder_map_of<QuadMesh>(np_out);
  auto kind_map = quad_vertex_kind_map_of<QuadMesh>(np_out);
  for(const auto& vv : v2v) put(kind_map, vv.second, run.vertex_kind[vv.first]);
  for(const auto& ff : f2f) put(cylinder_map, ff.second, run.quad_cylinder[ff.first]);
  if(input.scale != 1) {
    typedef typename boost::property_traits<decltype(qpm)>::value_type Quad_point;
    const double back = 1. / input.scale;
    for(auto v : vertices(quad_mesh)) {
      const auto& p = get(qpm, v);
      put(qpm, v, Quad_point(back * CGAL::to_double(p.x()), back * CGAL::to_double(p.y()), back * CGAL::to_double(p.z())));
    }
  }
}

// The best run by the ranking (the first one on ties), and why, against each other run.
template <typename QuadMesh, typename Ranking>
std::size_t ep_pick(const std::deque<Ep_run<QuadMesh> >& runs, const Ranking& better, std::string& reason)
{
  std::size_t best = 0;
  for(std::size_t i = 1; i < runs.size(); ++i)
    if(better(runs[i].candidate, runs[best].candidate, nullptr)) best = i;
  std::ostringstream why;
  why << ep_candidate_name(runs[best].candidate) << " kept";
  for(std::size_t i = 0; i < runs.size(); ++i) {
    if(i == best) continue;
    std::string w;
    better(runs[best].candidate, runs[i].candidate, &w);
    why << (i == 0 || (i == 1 && best == 0) ? ": " : "; ") << "over " << ep_candidate_name(runs[i].candidate) << ", " << w;
  }
  reason = why.str();
  return best;
}

// The visitor as the candidates see it: its calls one at a time, since with
// parallel_taggings(true) they come from several worker threads.
template <typename Visitor>
class Ep_serialised_visitor
{
public:
  explicit Ep_serialised_visitor(Visitor& v) : v_(v) {}
  void stage_started(Stage s, int tagging)
  {
    std::lock_guard<std::mutex> lock(m_);
    v_.stage_started(s, tagging);
  }
  void stage_finished(Stage s, int tagging, double seconds)
  {
    std::lock_guard<std::mutex> lock(m_);
    v_.stage_finished(s, tagging, seconds);
  }
  void candidate_finished(const Tagging_candidate& c)
  {
    std::lock_guard<std::mutex> lock(m_);
    v_.candidate_finished(c);
  }

private:
  Visitor& v_;
  std::mutex m_;
};

// A visitor that keeps its calls, to be replayed to the real visitor later (or dropped): the
// plain method's equal-weight candidate, run alongside the search and the automatic candidate,
// reports through it, so the visitor sees the calls of the sequential order.
class Ep_recorded_visitor
{
public:
  void stage_started(Stage s, int tagging) { calls_.push_back(Call{0, s, tagging, 0, {}}); }
  void stage_finished(Stage s, int tagging, double seconds) { calls_.push_back(Call{1, s, tagging, seconds, {}}); }
  void candidate_finished(const Tagging_candidate& c) { calls_.push_back(Call{2, Stage::FEASIBILITY, 0, 0, c}); }
  template <typename Visitor>
  void replay(Visitor& v) const
  {
    for(const Call& c : calls_) {
      if(c.kind == 0) v.stage_started(c.stage, c.tagging);
      else if(c.kind == 1) v.stage_finished(c.stage, c.tagging, c.seconds);
      else v.candidate_finished(c.candidate);
    }
  }

private:
  struct Call
  {
    int kind; // 0 stage_started, 1 stage_finished, 2 candidate_finished
    Stage stage;
    int tagging;
    double seconds;
    Tagging_candidate candidate;
  };
  std::vector<Call> calls_;
};

// Whether the worker threads of parallel_taggings(true) may share the input. They only read it,
// some through dynamic property maps (the cover's input_to_sheet, the smoothing's positions,
// CGAL::copy_face_graph()'s halfedge map from the input) and index maps: on a const
// Surface_mesh CGAL makes those outside the mesh (Dynamic_with_index: a vector per map; only a
// non-const Surface_mesh gets a property array added to itself, which two threads could not
// do at once), and so it does for a Polyhedron_3 (its vertex ids, if any, are initialised by
// the feasibility analysis, before the threads). Checked with ThreadSanitizer on both (benchmark
// notes). Other mesh types are not known to be safe: sequential.
template <typename TriangleMesh>
struct Ep_shared_input_is_safe : std::false_type {};
template <typename P>
struct Ep_shared_input_is_safe<Surface_mesh<P> > : std::true_type {};
template <class Gt, class I, template <class, class, class> class HDS, class A>
struct Ep_shared_input_is_safe<Polyhedron_3<Gt, I, HDS, A> > : std::true_type {};

// How many of `n` candidates run at once: with parallel_taggings(true) (the default), as many
// as the hardware runs and as the memory limit allows, each needing the memory of one run
// (`estimate`, from ep_check_size()); 1 (sequential) otherwise.
template <typename TriangleMesh, typename NamedParameters>
std::size_t ep_workers(const NamedParameters& np, std::size_t n, double estimate)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  if(!Ep_shared_input_is_safe<TriangleMesh>::value || !choose_parameter(get_parameter(np, fqm_np::parallel_taggings), true))
    return 1;
  const double limit = double(choose_parameter(get_parameter(np, fqm_np::memory_limit), ep_memory_limit_default()));
  const double by_memory = estimate > 0 ? std::floor(limit / estimate) : double(n);
  std::size_t k = (std::min)(n, std::size_t((std::max)(1u, std::thread::hardware_concurrency())));
  if(by_memory < double(k)) k = std::size_t((std::max)(1., by_memory));
  return k;
}

// Runs `task(i)` for every candidate `i` in [0, n). With `workers < 2`, in order on the calling
// thread, exactly the sequential loop. Else on `workers` threads (the calling one among them),
// each taking the next index. An
// exception in a task (std::bad_alloc, or the visitor's) must not reach std::terminate: it is
// caught, the threads take no new candidate, and after the join the one of the first candidate
// by index is rethrown, as the sequential loop would have let it out.
template <typename Task>
void ep_run_candidates(std::size_t n, std::size_t workers, Task task)
{
  if(workers < 2 || n < 2) {
    for(std::size_t i = 0; i < n; ++i) task(i);
    return;
  }
  std::atomic<std::size_t> next(0);
  std::atomic<bool> stop(false);
  std::vector<std::exception_ptr> errors(n);
  auto work = [&]() {
    while(!stop) {
      const std::size_t i = next++;
      if(i >= n) break;
      try {
        task(i);
      } catch(...) {
        errors[i] = std::current_exception();
        stop = true;
      }
    }
  };
  std::vector<std::thread> threads;
  try {
    threads.reserve(workers - 1);
    for(std::size_t w = 1; w < workers; ++w) threads.emplace_back(work);
  } catch(...) {
    // a thread that cannot be started (std::system_error) only means fewer at once: the calling
    // thread and those already started take every candidate
  }
  work();
  for(std::thread& t : threads) t.join();
  for(const std::exception_ptr& e : errors)
    if(e) std::rethrow_exception(e);
}

// For each input corner, the quad mesh vertex at it (the nearest, found in a kd-tree of the quad
// mesh's vertices, within 1e-6 of the input's bounding-box diagonal) and its number of quads.
template <typename TriangleMesh, typename QuadMesh, typename NamedParameters, typename NamedParametersOut>
void ep_corner_outcomes(const TriangleMesh& tm, const QuadMesh& quads, const NamedParameters& np,
                        const NamedParametersOut& np_out, Foliation_quad_mesh_result<TriangleMesh>& r)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef CGAL::Simple_cartesian<double> K;
  typedef typename boost::graph_traits<QuadMesh>::vertex_descriptor Quad_vertex;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, tm));
  const auto qpm = choose_parameter(get_parameter(np_out, internal_np::vertex_point), get_const_property_map(vertex_point, quads));
  auto to3 = [](const auto& p) {
    return std::array<double, 3>{{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  };
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(tm, CGAL::parameters::vertex_point_map(vpm));
  const double tol = 1e-6 * std::sqrt(CGAL::square(box.x_span()) + CGAL::square(box.y_span()) + CGAL::square(box.z_span()));
  std::vector<K::Point_3> points;
  std::vector<Quad_vertex> quad_vertex;
  for(Quad_vertex w : vertices(quads)) {
    const auto q = to3(get(qpm, w));
    points.emplace_back(q[0], q[1], q[2]);
    quad_vertex.push_back(w);
  }
  typedef decltype(CGAL::make_property_map(points)) Point_of_index;
  typedef CGAL::Search_traits_adapter<std::size_t, Point_of_index, CGAL::Search_traits_3<K> > Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  const Point_of_index point_of(CGAL::make_property_map(points));
  std::vector<std::size_t> indices(points.size());
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  typename Search::Tree tree(indices.begin(), indices.end(), typename Search::Tree::Splitter(), Traits(point_of));
  // positions in vertices(tm)
  auto vindex = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  std::size_t k = 0;
  for(auto v : vertices(tm)) put(vindex, v, k++);
  r.all_corners_preserved = true;
  for(std::size_t l = 0; l < r.feasibility.boundary_loops.size(); ++l) {
    const auto& loop = r.feasibility.boundary_loops[l];
    for(std::size_t i : loop.corners) {
      Corner_outcome c;
      c.loop = l;
      c.position = i;
      c.vertex_index = get(vindex, loop.vertices[i]);
      c.point = to3(get(vpm, loop.vertices[i]));
      c.target = loop.targets[i];
      c.expected_quads = 2 - c.target;
      double best = std::numeric_limits<double>::max();
      Quad_vertex bv = boost::graph_traits<QuadMesh>::null_vertex();
      if(!points.empty()) {
        const Search nearest(tree, K::Point_3(c.point[0], c.point[1], c.point[2]), 1, 0, true,
                             typename Search::Distance(point_of));
        if(nearest.begin() != nearest.end()) {
          bv = quad_vertex[nearest.begin()->first];
          best = std::sqrt(nearest.begin()->second); // (the search's distance is squared)
        }
      }
      if(bv != boost::graph_traits<QuadMesh>::null_vertex() && best <= tol) {
        int n = 0;
        for(auto f : faces_around_target(halfedge(bv, quads), quads))
          if(f != boost::graph_traits<QuadMesh>::null_face()) ++n;
        c.quads = n;
      }
      c.preserved = (c.quads == c.expected_quads);
      if(!c.preserved) r.all_corners_preserved = false;
      r.corners.push_back(c);
    }
  }
}

} // namespace internal
} // namespace Foliation_quad_meshing

namespace Foliation_quad_meshing {
namespace internal {
// The output maps belong to the output's pack (`np_out`): in the input's pack they would be
// ignored, so they are refused at compile time.
template <typename NamedParameters>
constexpr void ep_check_output_maps_not_in_input()
{
  static_assert(parameters::is_default_parameter<NamedParameters, fqm_np::quad_vertex_kind_map_t>::value &&
                  parameters::is_default_parameter<NamedParameters, fqm_np::quad_cylinder_map_t>::value,
                "quad_vertex_kind_map and quad_cylinder_map describe the output mesh: pass them in the "
                "last argument (np_out), not with the input's named parameters");
}

// A vertex_sizing_map given with another size, or with a value that is not a length, is refused
// before any work: `false`, with the result's status and message.
template <typename TriangleMesh, typename NamedParameters>
bool ep_vertex_sizing_map_usable(const TriangleMesh& tm, const NamedParameters& np, Foliation_quad_mesh_result<TriangleMesh>& r)
{
  const Step_outcome usable = check_vertex_sizing_map(tm, np);
  if(usable.ok()) return true;
  r.status = usable.status;
  r.message = usable.message;
  return false;
}

// `true` iff no failed condition is about the mesh or its topology: a surface on which "no
// corners" means that the plain method can run instead.
template <typename TriangleMesh>
bool ep_structurally_sound(const Feasibility_report<TriangleMesh>& f)
{
  return f.ok() || !(f.failed(Status::NOT_TRIANGLE_MESH) || f.failed(Status::INVALID_MESH) ||
                     f.failed(Status::NON_FINITE_COORDINATES) || f.failed(Status::DEGENERATE_FACES) ||
                     f.failed(Status::NOT_CONNECTED) || f.failed(Status::CLOSED_SURFACE) ||
                     f.failed(Status::POSITIVE_GENUS) || f.failed(Status::INVALID_PARAMETER));
}

// Reflex corners (n = -1), every loop cornered: the analysis again with concave corners allowed,
// and the target graph becomes a metric tree, or a graph with cycles for several cornered loops
// (the paper's star cannot give reflex corners their three quads); other concave
// configurations stay refused, the message saying what is not supported.
template <typename TriangleMesh, typename NamedParameters>
void ep_take_reflex_corners(const TriangleMesh& tm, const NamedParameters& pnp, Foliation_quad_mesh_result<TriangleMesh>& r)
{
  std::string unsupported;
  if(ep_reflex_corners_supported(r.feasibility, unsupported)) {
    r.feasibility = analyze_corner_preserving_feasibility(tm, parameters::allow_concave_corners(pnp, true));
    r.reflex_corners = r.feasibility.ok();
  } else if((r.feasibility.status == Status::CONCAVE_CORNERS || r.feasibility.status == Status::SEVERAL_CORNERED_LOOPS) &&
            !unsupported.empty()) {
    r.feasibility.message += "; " + unsupported;
  }
}

// The taggings of the first round: the forced one, or both alternating taggings (with reflex
// corners, one bit per cornered loop: every one of the 2^k).
template <typename TriangleMesh, typename NamedParameters>
std::vector<int> ep_taggings(const Foliation_quad_mesh_result<TriangleMesh>& r, const NamedParameters& np)
{
  if(r.tagging_forced)
    return {int(parameters::choose_parameter(parameters::get_parameter(np, fqm_np::tagging), 0))};
  std::vector<int> taggings = {0, 1};
  if(r.reflex_corners)
    for(int t = 2; t < (1 << r.feasibility.number_of_cornered_loops); ++t) taggings.push_back(t);
  return taggings;
}

// The message of a corner-preserving quad mesh made: its counts, and the corners that lack their quads.
template <typename TriangleMesh>
std::string ep_corner_message(const Foliation_quad_mesh_result<TriangleMesh>& r)
{
  std::ostringstream msg;
  msg << "corner-preserving foliation quad mesh (tagging " << r.tagging << "): " << r.number_of_quads << " quads, "
      << r.number_of_singularities << " singularities, " << r.corners.size() << " corner(s)";
  if(r.reflex_corners)
    msg << " of which " << r.feasibility.number_of_concave_corners << " reflex (target: a metric "
        << (r.feasibility.number_of_cornered_loops > 1 ? "graph with cycles)" : "tree)");
  if(!r.all_corners_preserved) {
    const auto lost = std::count_if(r.corners.begin(), r.corners.end(), [](const Corner_outcome& c) { return !c.preserved; });
    msg << ", " << lost << " of them without their 2 - n quads";
  }
  return msg.str();
}

// The body of CGAL::foliation_quad_mesh(), with its visitor already taken from `np` (the corner
// entry point, on an input without corners, calls it with its own visitor).
template <typename TriangleMesh, typename QuadMesh, typename NamedParameters, typename NamedParametersOut,
          typename Visitor>
Foliation_quad_mesh_result<TriangleMesh> ep_foliation_quad_mesh(const TriangleMesh& tm, QuadMesh& quad_mesh,
                                                                const NamedParameters& np,
                                                                const NamedParametersOut& np_out, Visitor& vis)
{
  namespace FQM = Foliation_quad_meshing;
  typedef FQM::Stage Stage;
  FQM::Foliation_quad_mesh_result<TriangleMesh> r;
  r.method = FQM::Method::PLAIN;
  if(!FQM::internal::ep_vertex_sizing_map_usable(tm, np, r)) return r;

  // Every stage sees the points scaled by a power of two into the unit range (exact).
  double scale = 1;
  const auto pnp = FQM::internal::with_normalised_points(tm, np, scale);

  // Step 2 (there is no step 1: no corners): the topology, Q = 2 chi, and the conditions.
  r.feasibility =
    FQM::internal::ep_stage(vis, Stage::FEASIBILITY, -1, [&] { return FQM::analyze_plain_foliation_feasibility(tm, pnp); });
  if(!r.feasibility.ok()) {
    r.status = r.feasibility.status;
    r.message = r.feasibility.message;
    return r;
  }
  // the vertex_sizing_map, if any, as the sizing field from here on (its tree built once)
  const auto snp = FQM::internal::with_vertex_sizing_field(tm, pnp, scale);
  const FQM::internal::Ep_input input = FQM::internal::ep_input(tm, scale, snp);
  double estimate = 0; // the memory of one run
  if(!FQM::internal::ep_check_size(tm, input, snp, r, &estimate)) return r;
  // one AABB tree of the input for every smoothing pass and quality check of the run
  // (internal/shared_input_surface.h; counted in the total only)
  const FQM::internal::Shared_input_surface<TriangleMesh, std::decay_t<decltype(snp)> > surface(tm, snp);
  const auto qnp = surface.parameters(snp);

  // Steps 4 to 7 (no step 3: the input itself is foliated), with the automatic weights by
  // default; if they are not all equal, with equal weights as well, the better mesh kept.
  // The equal-weight candidate does not depend on the search: with parallel_taggings(true) and
  // three or more boundary loops it runs on a second thread while the first searches and runs
  // the automatic candidate, and is dropped afterwards if the search chose equal weights (so the
  // candidates, the mesh kept and the visitor's calls are those of the sequential order). With
  // two loops the search keeps equal weights (the objective does not depend on them): one
  // candidate.
  const FQM::internal::Ep_weights mode = FQM::internal::ep_weight_mode(np);
  FQM::Star_weight_choice w;
  std::deque<FQM::internal::Ep_run<QuadMesh> > runs(mode == FQM::internal::Ep_weights::AUTOMATIC ? 2 : 1);
  const bool speculative = runs.size() == 2 && r.feasibility.boundary_loops.size() >= 3 &&
                           FQM::internal::ep_workers<TriangleMesh>(np, 2, estimate) >= 2;
  const FQM::Plain_foliation_domain<TriangleMesh> domain(tm, r.feasibility);
  // a candidate's steps 4 to 7 (the plain method's `tagging` is -1; the equal-weight run reads no
  // search, which may still be running: nullptr)
  auto run_steps = [&](FQM::internal::Ep_weights m, const FQM::Star_weight_choice* searched,
                       FQM::internal::Ep_run<QuadMesh>& run, auto& visitor) {
    run.candidate.tagging = -1;
    FQM::internal::ep_run_steps(tm, r.feasibility, domain, m, searched, 0, input, qnp, qnp, run, visitor);
    visitor.candidate_finished(run.candidate);
  };
  // (the automatic candidate's thread is the only one that calls `vis` while both run)
  auto automatic_run = [&] {
    if(mode == FQM::internal::Ep_weights::AUTOMATIC)
      w = FQM::internal::ep_stage(vis, Stage::STAR_WEIGHTS, -1, [&] { return FQM::choose_star_weights(domain, snp); });
    run_steps(mode, &w, runs[0], vis);
  };
  // the search kept equal weights: the equal-weight candidate would be the same
  auto search_kept_equal_weights = [&] { return w.ok() && FQM::internal::ep_all_weights_one(w.weights); };
  if(speculative) {
    // its calls kept, and replayed after the automatic candidate's: the sequential order
    FQM::internal::Ep_recorded_visitor recorded;
    FQM::internal::ep_run_candidates(2, 2, [&](std::size_t i) {
      if(i == 0) automatic_run();
      else run_steps(FQM::internal::Ep_weights::EQUAL, nullptr, runs[1], recorded);
    });
    if(search_kept_equal_weights()) runs.pop_back();
    else recorded.replay(vis);
  } else {
    automatic_run();
    if(runs.size() == 2) {
      if(search_kept_equal_weights()) runs.pop_back();
      else run_steps(FQM::internal::Ep_weights::EQUAL, nullptr, runs[1], vis);
    }
  }
  for(const auto& run : runs) r.tagging_candidates.push_back(run.candidate);
  const std::size_t kept = FQM::internal::ep_pick(runs, FQM::internal::ep_ranking(np), r.tagging_reason);
  FQM::internal::ep_finish(runs[kept], input, r, quad_mesh, np_out);
  if(r.ok()) {
    std::ostringstream msg;
    msg << "plain foliation quad mesh: " << r.number_of_quads << " quads, " << r.number_of_singularities
        << " singularities, " << r.zero_orders.size() << " zero(s)";
    r.message = msg.str();
  }
  return r;
}
} // namespace internal
} // namespace Foliation_quad_meshing

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief meshes `tm` with quads by the plain foliation method (the paper's section 3.1): every
  boundary loop is a leaf, no corner is preserved, and the quad mesh has the `-Q = 2b - 4`
  simple zeros (valence-6 vertices) that Gauss-Bonnet forces on a genus-0 surface with `b >= 2`
  boundary loops.

  <b>Star weights.</b> By default the weights are chosen by
  `Foliation_quad_meshing::choose_plain_star_weights()`; when they are not all equal, steps 4 to
  7 also run with equal weights and the better mesh is kept by
  `Foliation_quad_meshing::is_better_tagging()` (the size objective does not always follow the
  measured edge lengths, so the automatic weights never make the output worse by that criterion).
  `boundary_weights` and `automatic_star_weights(false)` as for the corner-preserving method.

  <b>Sizes.</b> `target_edge_length`, `number_of_quads`, `sizing_field` and `vertex_sizing_map` (a
  wanted edge length per input vertex, interpolated linearly on the faces) as for the corner-preserving
  method, with the same refusals.

  The steps: (2) `Foliation_quad_meshing::analyze_plain_foliation_feasibility()`,
  (4) `Foliation_quad_meshing::make_plain_metric_star_graph()`,
  (5) `Foliation_quad_meshing::compute_plain_harmonic_map()`,
  (6) `Foliation_quad_meshing::compute_foliation_structure()`,
  (7) `Foliation_quad_meshing::extract_quad_mesh()`, then `Foliation_quad_meshing::smooth_quad_mesh()` and
  `Foliation_quad_meshing::evaluate_quad_mesh_quality()` with `Method::PLAIN`.

  \tparam TriangleMesh a model of `FaceListGraph` (e.g. `CGAL::Surface_mesh`, `CGAL::Polyhedron_3`)
  \tparam QuadMesh a model of `MutableFaceGraph`, default constructible, whose points are
          constructible from three `double`s
  \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  \tparam NamedParametersOut a sequence of \ref bgl_namedparameters "Named Parameters"
  \param tm the input triangle mesh
  \param quad_mesh receives the quad mesh (its previous content is replaced) if the status is
     `Status::OK` or `Status::QUAD_MESH_CHECK_FAILED` (see `CGAL::corner_preserving_foliation_quad_mesh()`);
     it is left untouched otherwise
  \param np the named parameters of `CGAL::corner_preserving_foliation_quad_mesh()` (those of
     steps 1 and 3 are ignored); with `parallel_taggings(true)`, the default, and three or more
     boundary loops, the equal-weight configuration runs on a second thread while the first
     searches the weights and runs the automatic configuration, and is dropped if the search chose
     equal weights: the output, and the visitor's calls, are those of `parallel_taggings(false)`,
     except for their seconds (see the user manual, \ref sec_FQM_parallel);
     the `visitor` sees the feasibility analysis, the weight search and, for each configuration,
     steps 4 to 7, the smoothing and the evaluations, all with tagging `-1`
  \param np_out the named parameters of `quad_mesh`, as for `CGAL::corner_preserving_foliation_quad_mesh()`
  \return the result; it never throws on bad input
*/
template <typename TriangleMesh, typename QuadMesh,
          typename NamedParameters = Foliation_quad_meshing::parameters::Default_named_parameters,
          typename NamedParametersOut = Foliation_quad_meshing::parameters::Default_named_parameters>
Foliation_quad_meshing::Foliation_quad_mesh_result<TriangleMesh>
foliation_quad_mesh(const TriangleMesh& tm, QuadMesh& quad_mesh,
                    const NamedParameters& np = Foliation_quad_meshing::parameters::default_values(),
                    const NamedParametersOut& np_out = Foliation_quad_meshing::parameters::default_values())
{
  namespace FQM = Foliation_quad_meshing;
  FQM::internal::ep_check_output_maps_not_in_input<NamedParameters>();
  auto visitor = FQM::parameters::choose_parameter(FQM::parameters::get_parameter(np, FQM::fqm_np::visitor),
                                                   FQM::Default_foliation_quad_mesh_visitor());
  return FQM::internal::ep_foliation_quad_mesh(tm, quad_mesh, np, np_out, FQM::internal::ep_visitor_ref(visitor));
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief meshes `tm` with quads by the corner-preserving foliation method (the paper's
  section 3.2): every convex corner of the input becomes a quad mesh vertex with one quad.

  The body runs the paper's seven steps, one call each:
  -# the boundary curvature and the corner classes, and
  -# the Gauss-Bonnet criterion with the conditions the paper leaves implicit: one call to
     `Foliation_quad_meshing::analyze_corner_preserving_feasibility()`; on an infeasible input
     the result carries its first failed condition as status and its message, and `quad_mesh`
     is left untouched;
  -# the partial double cover, `Foliation_quad_meshing::make_partial_double_cover()`;
  -# the metric star graph, `Foliation_quad_meshing::make_metric_star_graph()`;
  -# the harmonic map, `Foliation_quad_meshing::compute_cover_harmonic_map()`;
  -# the quadratic differential, `Foliation_quad_meshing::compute_cover_foliation_structure()`;
  -# the quads, `Foliation_quad_meshing::extract_corner_preserving_quad_mesh()`, followed by the
     smoothing pass `Foliation_quad_meshing::smooth_quad_mesh()` and
     `Foliation_quad_meshing::evaluate_quad_mesh_quality()`.

  <b>Star weights and tagging.</b> The weights of the star graph (the cylinder heights) are the
  method's free parameters. By default they are chosen per tagging by
  `Foliation_quad_meshing::choose_star_weights()`, so that the quads have sizes as even as
  possible, and steps 3 to 7 run for both alternating taggings; the better quad mesh is kept by
  the lexicographic criterion of `Foliation_quad_meshing::is_better_tagging()` (success,
  structural validity, the quality bar, then the more even edge lengths when both have good quads,
  then minimum scaled Jacobian, maximum aspect ratio, quad count nearest the target; the first
  one run on a tie). If no configuration meets the quality bar (minimum scaled Jacobian `0.3`,
  maximum aspect ratio `4`), both taggings are run again with equal weights and compete as well.
  `tagging` forces one tagging, `boundary_weights` gives the weights, and
  `automatic_star_weights(false)` uses equal weights. The result names the configuration kept,
  the reason, and every candidate's weights, objective and measures. Cost: the weight search
  solves at most 8 harmonic maps per tagging on a Laplacian built once, the rest of its
  evaluations being superpositions of basis solutions (`Foliation_quad_meshing::Star_weight_choice`),
  and the final map starts from the search's (measured: see the benchmark notes, issue 13).

  <b>No corners.</b> If no boundary vertex of `tm` is a corner, the corner-preserving method has
  nothing to preserve and its cover does not exist; this function then runs
  `CGAL::foliation_quad_mesh()` and sets `ran_plain_method_without_corners`.

  <b>Visitor.</b> The named parameter `visitor` sees the run as it goes (a progress display, a
  profiler): `stage_started(s, t)` and `stage_finished(s, t, seconds)` in matched pairs around
  each stage, `t` the tagging of the configuration (`-1` for the feasibility analysis). The
  feasibility analysis comes first; then, per configuration, in pipeline order, the cover, the
  weight search (automatic weights only), the star graph (not for reflex corners: the metric
  graph is made with the map, under `Stage::HARMONIC_MAP`), the harmonic map, the foliation, and
  the extraction, each extraction followed by the quality evaluation, the smoothing and the
  evaluation again (the extraction repeats when the default size is refined, the map and the
  later stages when the reflex-corner graph is tried again, sometimes aside, for a candidate that is
  not kept). After each configuration, `candidate_finished()` gets its `Tagging_candidate`. On an
  input without corners the plain method's calls (tagging `-1`) follow the feasibility pair. With
  `parallel_taggings(true)` (the default) the configurations of a round run at once: the calls come
  from their threads, one at a time, each configuration's still in that order, interleaved with
  the others', and `candidate_finished()` in the order the configurations end.

  <b>The output contract.</b> The status is `Status::OK` only if the quad mesh passes the
  package's own independent check, `Quad_mesh_quality::satisfies_output_contract()`: pure quads,
  manifold, one component with the input's Euler characteristic and boundary loop count, the
  valence defects Gauss-Bonnet requires, every corner with its `2 - n` quads, no quad corner
  inverted against the input's normal, every vertex on the input surface and every boundary
  vertex on its boundary (within `1e-6` of the bounding box diagonal). A mesh that was built but
  fails it is returned with `Status::QUAD_MESH_CHECK_FAILED`, the failed checks in the message
  and in `Foliation_quad_mesh_result::quality`.

  <b>Sizes and memory.</b> Before any step runs, `target_edge_length` must lie in `[1e-6, 1]`
  times the input's bounding box diagonal and `number_of_quads` in `[1, A / (1e-6 d)^2]` (`A` the
  area, `d` the diagonal), else `Status::INVALID_PARAMETER`; and the memory the run needs is
  estimated from the input's triangle count and the quad count asked for: above `memory_limit`
  the input is refused with `Status::MEMORY_LIMIT_EXCEEDED`. Configurations that run at once
  (`parallel_taggings`) each count once: as many run at once as fit in `memory_limit`, and when
  two do not fit they run one after the other.

  <b>Scale.</b> Every step sees the input's points multiplied by the power of two that brings
  the largest absolute coordinate into `[0.5, 1)`, and the output is scaled back: both are exact
  in floating point, so an input and its copy scaled by any power of two give the same statuses
  and the same mesh, scaled, from about `1e-300` to `1e300`.

  <b>Reflex corners.</b> When every concave corner is reflex (`n = -1`) and every boundary loop has
  corners (L, T, U, staircase shapes; plates with up to two rectangular holes: at most three
  cornered loops), steps 4 and 5 map the cover to the metric graph whose edge lengths make the
  singular coefficient of every reflex corner vanish
  (`Foliation_quad_meshing::compute_reflex_corner_foliation()`, the user manual's section on target
  graphs beyond the star): a tree for one cornered loop, a graph with `k - 1` cycles for `k`
  cornered loops, whose cover has genus `k - 1`. Each reflex corner then gets its three quads, and
  `Foliation_quad_mesh_result::reflex_corners`, `target_graph` and `tree_harmonic_map` say what was
  done. There are no star weights to search in that case; every one of the `2^k` taggings is tried
  (bit `i` of a tagging is that of the `i`-th cornered loop).

  <b>Other concave corners.</b> An input with a slit corner (`n = -2`), or with reflex corners and a
  hole without corners, is refused with `Status::CONCAVE_CORNERS` (or `Status::SEVERAL_CORNERED_LOOPS`)
  and a message naming what is not supported. With
  `allow_concave_corners(true)` the paper's star mesh is built anyway, for inspection: a concave
  corner then gets one quad instead of `2 - n`, so the mesh fails the output contract and the
  status is `Status::QUAD_MESH_CHECK_FAILED`; `Foliation_quad_mesh_result::corners` says, per
  corner, whether it got its `2 - n` quads.

  \tparam TriangleMesh a model of `FaceListGraph` (e.g. `CGAL::Surface_mesh`, `CGAL::Polyhedron_3`)
  \tparam QuadMesh a model of `MutableFaceGraph`, default constructible, whose points are
          constructible from three `double`s
  \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  \tparam NamedParametersOut a sequence of \ref bgl_namedparameters "Named Parameters"
  \param tm the input triangle mesh: connected, manifold, oriented, genus 0, with boundary
  \param quad_mesh receives the quad mesh (its previous content is replaced, through the
     vertex point map of `np_out`) if the status is `Status::OK`, and, for inspection, the mesh
     that failed the output contract if it is `Status::QUAD_MESH_CHECK_FAILED`; it is left
     untouched otherwise
  \param np an optional sequence of \ref bgl_namedparameters "Named Parameters"; the main ones
     are listed below. Every named parameter of the stage functions is also accepted and
     forwarded unchanged: those of `Foliation_quad_meshing::classify_boundary_corners()`,
     `Foliation_quad_meshing::analyze_corner_preserving_feasibility()`,
     `Foliation_quad_meshing::make_partial_double_cover()`,
     `Foliation_quad_meshing::make_metric_star_graph()`,
     `Foliation_quad_meshing::compute_cover_harmonic_map()` (with those of
     `Foliation_quad_meshing::compute_graph_valued_harmonic_map()`),
     `Foliation_quad_meshing::compute_foliation_structure()` and
     `Foliation_quad_meshing::extract_quad_mesh()`; on the cover (steps 5 to 7) the cover's own
     vertex point and index maps replace `vertex_point_map` and `vertex_index_map`.
  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `tm`}
      \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                     as key type and `%Point_3` as value type}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{an instance of a geometric traits class}
      \cgalParamType{a model of `FoliationQuadMeshTraits_3`}
      \cgalParamDefault{a \cgal kernel deduced from the point type}
    \cgalParamNEnd
    \cgalParamNBegin{corner_target_map}
      \cgalParamDescription{the class `n` of every boundary vertex, replacing the curvature thresholds}
      \cgalParamType{a model of `ReadablePropertyMap` with vertex descriptors as key and `int` as value}
      \cgalParamDefault{unused: the paper's thresholds classify the corners}
    \cgalParamNEnd
    \cgalParamNBegin{allow_concave_corners}
      \cgalParamDescription{if `true`, an input with concave corners is meshed anyway (see above)}
      \cgalParamType{`bool`}
      \cgalParamDefault{`false`}
    \cgalParamNEnd
    \cgalParamNBegin{tagging}
      \cgalParamDescription{forces one alternating tagging: `0` or `1`, or with `k` cornered loops (reflex corners) a number in `[0, 2^k)` whose bit `i` is the tagging of the `i`-th cornered loop}
      \cgalParamType{`int`}
      \cgalParamDefault{both are tried and the better quad mesh is kept}
    \cgalParamNEnd
    \cgalParamNBegin{boundary_weights}
      \cgalParamDescription{the star graph weights, one per boundary of the partial double cover
        (one per boundary loop for the plain method); no weight search then runs}
      \cgalParamType{`std::vector<double>`}
      \cgalParamDefault{chosen automatically (see above)}
    \cgalParamNEnd
    \cgalParamNBegin{automatic_star_weights}
      \cgalParamDescription{if `false` (and `boundary_weights` is not given), all weights are `1`;
        the search's own parameters are those of `Foliation_quad_meshing::choose_star_weights()`}
      \cgalParamType{`bool`}
      \cgalParamDefault{`true`}
    \cgalParamNEnd
    \cgalParamNBegin{target_edge_length}
      \cgalParamDescription{the target edge length of the quads, on the input}
      \cgalParamType{`double`}
      \cgalParamDefault{from `number_of_quads` if given, else `3` times the mean edge length of the
        refined mesh, divided by `sqrt(2)` (at most three times) while the quad mesh has an inverted
        quad corner other than at a concave input corner or, on an input without concave corners, misses
        the quality bar of `Tagging_candidate::meets_quality_bar()`; a refinement is kept only if it has
        fewer inverted corners or a minimum scaled Jacobian higher by `0.02`
        (`Tagging_candidate::number_of_size_refinements`)}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_quads}
      \cgalParamDescription{the target number of quads, used if `target_edge_length` is not given}
      \cgalParamType{`double` (or any arithmetic type)}
      \cgalParamDefault{unused}
    \cgalParamNEnd
    \cgalParamNBegin{sizing_field}
      \cgalParamDescription{a callable `s`, `CGAL::to_double(s(p))` the wanted edge length at a point `p` of the input's point
        type and coordinates: the weights, the quantisation and the ranking follow it as far as the structure allows
        (user manual, \ref sec_FQM_sizes); with `number_of_quads` it is scaled to that count; not with
        `target_edge_length`; values outside `[1e-6, 1]` times the bounding box diagonal (any scale with
        `number_of_quads`), or not finite, give `Status::INVALID_PARAMETER`; with `parallel_taggings` it is
        called from several threads at once}
      \cgalParamType{a callable}
      \cgalParamDefault{unused}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_sizing_map}
      \cgalParamDescription{the wanted edge length at each vertex of `tm` (`CGAL::to_double()` of the value, in the input's
        units), interpolated linearly on each face into a `sizing_field` that is then used as above (user manual,
        \ref sec_FQM_sizes); not with `sizing_field` or `target_edge_length`, and a vertex value that is not positive
        and finite gives `Status::INVALID_PARAMETER` before any step runs, the message naming the vertex's index and
        value; the map is read only before the steps run, on the calling thread}
      \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                     as key type and a number type as value type}
      \cgalParamDefault{unused}
    \cgalParamNEnd
    \cgalParamNBegin{local_grid_steps}
      \cgalParamDescription{`true`: each cylinder gets the flat grid step of its own area (`Foliation_quad_meshing::extract_quad_mesh()`);
        `false`: one step for the whole surface; by default the first, and for a candidate whose mesh then misses
        the shape targets (minimum scaled Jacobian 0.6, maximum aspect ratio 3) also the second, the ranking
        choosing (user manual, \ref sec_FQM_sizes; `Tagging_candidate::local_grid_steps` says which was kept)}
      \cgalParamType{`bool`}
      \cgalParamDefault{both, as described}
    \cgalParamNEnd
    \cgalParamNBegin{merge_threshold}
      \cgalParamDescription{in units of the flat grid size: critical edges shorter than this get no column}
      \cgalParamType{`double` in `[0, 1)`}
      \cgalParamDefault{`0.35`}
    \cgalParamNEnd
    \cgalParamNBegin{layer_merge_threshold}
      \cgalParamDescription{in units of the flat grid size: bridge cylinders lower than this get no row
        (see `Foliation_quad_meshing::extract_quad_mesh()`)}
      \cgalParamType{`double` in `[0, 1)`}
      \cgalParamDefault{`0.45`}
    \cgalParamNEnd
    \cgalParamNBegin{smooth_quad_mesh}
      \cgalParamDescription{if `true`, every quad mesh made whose connectivity passes the output contract is
        smoothed by `Foliation_quad_meshing::smooth_quad_mesh()` (same connectivity, corners and zeros fixed, no quad
        made worse than scaled Jacobian `0.9` or more elongated than aspect ratio `2`) before it is measured and
        ranked; `Foliation_quad_mesh_result::smoothing` reports the measures before and after}
      \cgalParamType{`bool`}
      \cgalParamDefault{`true`}
    \cgalParamNEnd
    \cgalParamNBegin{candidate_ranking}
      \cgalParamDescription{the order by which the configurations tried (taggings, weights, the holes' legs
        lengthened) are ranked: `f(a, b, reason)` returns `true` iff candidate `a` is better than `b` (see
        `Foliation_quad_meshing::Default_candidate_ranking`)}
      \cgalParamType{a class model of that call}
      \cgalParamDefault{`Foliation_quad_meshing::Default_candidate_ranking` (`Foliation_quad_meshing::is_better_tagging()`)}
    \cgalParamNEnd
    \cgalParamNBegin{visitor}
      \cgalParamDescription{called at the start and the end of every stage (`Foliation_quad_meshing::Stage`), with
        the seconds it took (`Foliation_quad_meshing::Foliation_quad_mesh_stage_timer` adds them up), and once per entry of
        `Foliation_quad_mesh_result::tagging_candidates` when it has run (see below); it does not change the
        output. Set with `Foliation_quad_meshing::parameters::visitor()` (the member `.visitor()` of \cgal's own
        packs sets another tag, which is ignored). The pack holds a copy: the entry point copies it once
        more and calls that copy, so pass `std::ref(v)` for the calls to reach `v` itself}
      \cgalParamType{a class model of `FoliationQuadMeshVisitor`, or a `std::reference_wrapper` to one}
      \cgalParamDefault{`Foliation_quad_meshing::Default_foliation_quad_mesh_visitor` (does nothing)}
    \cgalParamNEnd
    \cgalParamNBegin{memory_limit}
      \cgalParamDescription{the most memory, in bytes, the run may need by the estimate made before any
        allocation (2 KiB per input triangle plus 1 KiB per quad asked for; see the user manual); with
        `parallel_taggings`, each configuration running at once counts once}
      \cgalParamType{`double`}
      \cgalParamDefault{`8 GiB`}
    \cgalParamNEnd
    \cgalParamNBegin{parallel_taggings}
      \cgalParamDescription{if `true`, the configurations of each round (the taggings, then, if any, those with
        equal weights) run at once on their own threads: at most `std::thread::hardware_concurrency()`, and at
        most `memory_limit` divided by one run's memory estimate (sequentially if that is below `2`). The output
        (the mesh, the configuration kept, every field of the result) is the same as with `false`; the
        visitor's seconds are each the wall clock of its stage in its thread (their sums over the configurations can
        then exceed the call's). Only for `CGAL::Surface_mesh` and `CGAL::Polyhedron_3` inputs (the threads share
        `tm`, which they only read); other mesh types always run sequentially. The `visitor` is then called
        from the threads, one call at a time (see
        `FoliationQuadMeshVisitor`), `candidate_ranking` may be called from several threads at once, and the
        stages' `verbose` lines interleave. An exception in a thread (`std::bad_alloc`) is thrown again by
        this function once every thread has stopped}
      \cgalParamType{`bool`}
      \cgalParamDefault{`true`}
    \cgalParamNEnd
    \cgalParamNBegin{verbose}
      \cgalParamDescription{if `true`, the stages write summaries to `std::cerr`}
      \cgalParamType{`bool`}
      \cgalParamDefault{`false`}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \param np_out an optional sequence of \ref bgl_namedparameters "Named Parameters" of the output,
     `quad_mesh` (as `CGAL::copy_face_graph()` takes one pack per mesh); `quad_cylinder_map` or
     `quad_vertex_kind_map` in `np` is a compile-time error
  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `quad_mesh`, through which
        the quad mesh is written}
      \cgalParamType{a model of `ReadWritePropertyMap` with `boost::graph_traits<QuadMesh>::%vertex_descriptor`
                     as key type, whose value type is constructible from three `double`s}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, quad_mesh)`}
    \cgalParamNEnd
    \cgalParamNBegin{quad_cylinder_map}
      \cgalParamDescription{receives, for each quad of `quad_mesh`, the index of its cylinder (in the order of
        `Foliation_quad_mesh_result::cylinder_heights`)}
      \cgalParamType{a class model of `WritablePropertyMap` with `boost::graph_traits<QuadMesh>::%face_descriptor`
                     as key type and `std::size_t` as value type}
      \cgalParamDefault{unused}
    \cgalParamNEnd
    \cgalParamNBegin{quad_vertex_kind_map}
      \cgalParamDescription{receives, for each vertex of `quad_mesh`, its `Foliation_quad_meshing::Quad_vertex_kind`}
      \cgalParamType{a class model of `WritablePropertyMap` with `boost::graph_traits<QuadMesh>::%vertex_descriptor`
                     as key type and `Foliation_quad_meshing::Quad_vertex_kind` as value type}
      \cgalParamDefault{unused}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \return the result; it never throws on bad input
  \sa `CGAL::foliation_quad_mesh()`
*/
template <typename TriangleMesh, typename QuadMesh,
          typename NamedParameters = Foliation_quad_meshing::parameters::Default_named_parameters,
          typename NamedParametersOut = Foliation_quad_meshing::parameters::Default_named_parameters>
Foliation_quad_meshing::Foliation_quad_mesh_result<TriangleMesh>
corner_preserving_foliation_quad_mesh(const TriangleMesh& tm, QuadMesh& quad_mesh,
                                      const NamedParameters& np = Foliation_quad_meshing::parameters::default_values(),
                                      const NamedParametersOut& np_out = Foliation_quad_meshing::parameters::default_values())
{
  namespace FQM = Foliation_quad_meshing;
  FQM::internal::ep_check_output_maps_not_in_input<NamedParameters>();
  FQM::Foliation_quad_mesh_result<TriangleMesh> r;
  r.method = FQM::Method::CORNER_PRESERVING;
  // one copy of the visitor per call (or the user's own object, through a std::reference_wrapper)
  auto visitor = FQM::parameters::choose_parameter(FQM::parameters::get_parameter(np, FQM::fqm_np::visitor),
                                                   FQM::Default_foliation_quad_mesh_visitor());
  auto& vis = FQM::internal::ep_visitor_ref(visitor);
  if(!FQM::internal::ep_vertex_sizing_map_usable(tm, np, r)) return r;

  // Every stage sees the points scaled by a power of two into the unit range (exact).
  double scale = 1;
  const auto pnp = FQM::internal::with_normalised_points(tm, np, scale);

  // Steps 1 and 2: the corner classes (curvature thresholds or the user's map), Q, and every
  // condition of the method; the analysis checks the mesh before classifying its corners.
  r.feasibility = FQM::internal::ep_stage(vis, FQM::Stage::FEASIBILITY, -1,
                                          [&] { return FQM::analyze_corner_preserving_feasibility(tm, pnp); });
  // No corner at all: nothing to preserve, so the plain method runs (documented above).
  if(FQM::internal::ep_structurally_sound(r.feasibility) &&
     r.feasibility.number_of_convex_corners + r.feasibility.number_of_concave_corners == 0) {
    FQM::Foliation_quad_mesh_result<TriangleMesh> p = FQM::internal::ep_foliation_quad_mesh(tm, quad_mesh, np, np_out, vis);
    p.ran_plain_method_without_corners = true;
    p.message = "no corners: the plain method was run; " + p.message;
    return p;
  }
  FQM::internal::ep_take_reflex_corners(tm, pnp, r);
  if(!r.feasibility.ok()) {
    r.status = r.feasibility.status;
    r.message = r.feasibility.message;
    return r;
  }
  // the vertex_sizing_map, if any, as the sizing field from here on (its tree built once, after
  // the hand-over to the plain method above, which builds its own)
  const auto snp = FQM::internal::with_vertex_sizing_field(tm, pnp, scale);
  const FQM::internal::Ep_input input = FQM::internal::ep_input(tm, scale, snp);
  double estimate = 0; // the memory of one run
  if(!FQM::internal::ep_check_size(tm, input, snp, r, &estimate)) return r;
  // one AABB tree of the input for every smoothing pass and quality check of the run, shared by
  // the threads (its queries are const; CGAL builds it under a mutex)
  const FQM::internal::Shared_input_surface<TriangleMesh, std::decay_t<decltype(snp)> > surface(tm, snp);
  const auto qnp = surface.parameters(snp);

  // Steps 3 to 7 for the forced tagging, or for every one, with the automatic weights by default;
  // if no configuration meets the quality bar, with equal weights as well.
  const FQM::internal::Ep_weights mode = FQM::internal::ep_weight_mode(np);
  r.tagging_forced = !FQM::parameters::is_default_parameter<NamedParameters, FQM::fqm_np::tagging_t>::value;
  const std::vector<int> taggings = FQM::internal::ep_taggings(r, np);
  // Each round's candidates are independent (each its own cover, maps and meshes; the input and
  // the feasibility report are only read): with parallel_taggings(true) they run concurrently
  // (internal::ep_run_candidates()), each into its preallocated run, so `runs` keeps the
  // candidates' order and the choice below is the sequential one.
  std::deque<FQM::internal::Ep_run<QuadMesh> > runs;
  FQM::internal::Ep_serialised_visitor<std::remove_reference_t<decltype(vis)> > svis(vis);
  auto run_round = [&](const std::vector<int>& round, FQM::internal::Ep_weights weights) {
    const std::size_t first = runs.size();
    runs.resize(first + round.size());
    FQM::internal::ep_run_candidates(
      round.size(), FQM::internal::ep_workers<TriangleMesh>(np, round.size(), estimate), [&](std::size_t i) {
        FQM::internal::Ep_run<QuadMesh>& run = runs[first + i];
        if(r.reflex_corners) FQM::internal::ep_run_reflex_steps(tm, r.feasibility, round[i], input, qnp, run, svis);
        else FQM::internal::ep_run_corner_steps(tm, r.feasibility, round[i], weights, input, qnp, run, svis);
        svis.candidate_finished(run.candidate);
      });
  };
  run_round(taggings, mode);
  if(!r.reflex_corners && mode == FQM::internal::Ep_weights::AUTOMATIC &&
     std::none_of(runs.begin(), runs.end(), [](const auto& run) { return run.candidate.meets_quality_bar(); })) {
    std::vector<int> again;
    for(std::size_t i = 0; i < taggings.size(); ++i)
      if(!(runs[i].candidate.ok() && FQM::internal::ep_all_weights_one(runs[i].candidate.star_weights))) // else already equal
        again.push_back(taggings[i]);
    run_round(again, FQM::internal::Ep_weights::EQUAL);
  }
  for(const auto& run : runs) r.tagging_candidates.push_back(run.candidate);

  // The choice of the configuration.
  const std::size_t kept = FQM::internal::ep_pick(runs, FQM::internal::ep_ranking(np), r.tagging_reason);
  if(r.tagging_forced) r.tagging_reason = "tagging forced by the named parameter tagging; " + r.tagging_reason;
  r.tagging = runs[kept].candidate.tagging;
  FQM::internal::ep_finish(runs[kept], input, r, quad_mesh, np_out);
  if(r.ok() || r.status == FQM::Status::QUAD_MESH_CHECK_FAILED) FQM::internal::ep_corner_outcomes(tm, quad_mesh, np, np_out, r);
  if(r.ok()) r.message = FQM::internal::ep_corner_message(r);
  return r;
}

} // namespace CGAL

#endif // CGAL_CORNER_PRESERVING_FOLIATION_QUAD_MESH_H
