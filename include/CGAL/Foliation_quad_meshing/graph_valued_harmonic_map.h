// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 5 of the method: the graph-valued harmonic map (the foliation), from the surface to
// the metric star graph, with every boundary fixed at its leaf.

#ifndef CGAL_FOLIATION_QUAD_MESHING_GRAPH_VALUED_HARMONIC_MAP_H
#define CGAL_FOLIATION_QUAD_MESHING_GRAPH_VALUED_HARMONIC_MAP_H

#include <CGAL/Foliation_quad_meshing/feasibility.h>
#include <CGAL/Foliation_quad_meshing/foliation_domain.h>
#include <CGAL/Foliation_quad_meshing/metric_star_graph.h>
#include <CGAL/Foliation_quad_meshing/parameters.h>
#include <CGAL/Foliation_quad_meshing/partial_double_cover.h>
#include <CGAL/Foliation_quad_meshing/status.h>
#include <CGAL/Foliation_quad_meshing/internal/elapsed_seconds.h>
#include <CGAL/Foliation_quad_meshing/internal/harmonic_map_solver.h>
#include <CGAL/Foliation_quad_meshing/internal/intrinsic_delaunay_laplacian.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/property_map.h>

#include <Eigen/SparseCholesky>
#ifdef CGAL_FQM_USE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {

namespace fqm_np {
enum harmonic_map_tolerance_t { harmonic_map_tolerance };
enum use_reference_solver_t { use_reference_solver };
enum maximum_number_of_factorizations_t { maximum_number_of_factorizations };
enum initial_harmonic_map_t { initial_harmonic_map };
enum center_threshold_t { center_threshold };
enum invariant_legs_only_map_t { invariant_legs_only_map };
enum solve_on_one_sheet_t { solve_on_one_sheet };
} // namespace fqm_np

namespace parameters {
#ifndef DOXYGEN_RUNNING
CGAL_FQM_ADD_NAMED_PARAMETER(harmonic_map_tolerance, harmonic_map_tolerance)
CGAL_FQM_ADD_NAMED_PARAMETER(use_reference_solver, use_reference_solver)
CGAL_FQM_ADD_NAMED_PARAMETER(maximum_number_of_factorizations, maximum_number_of_factorizations)
CGAL_FQM_ADD_NAMED_PARAMETER(initial_harmonic_map, initial_harmonic_map)
CGAL_FQM_ADD_NAMED_PARAMETER(center_threshold, center_threshold)
CGAL_FQM_ADD_NAMED_PARAMETER(invariant_legs_only_map, invariant_legs_only_map)
CGAL_FQM_ADD_NAMED_PARAMETER(solve_on_one_sheet, solve_on_one_sheet)
#endif
} // namespace parameters

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief a point of a metric star graph: the edge (leg) `edge` of the star, at distance
  `t` in `[0, w_edge]` from the centre.

  The centre is represented canonically as `edge == Star_point::center_edge` and `t == 0`:
  the harmonic map stores every vertex within the centre threshold of the centre this way
  (see `compute_graph_valued_harmonic_map()`), so that `is_center()` is an exact test.
*/
struct Star_point
{
  /// the value of `edge` at the centre
  static constexpr std::size_t center_edge = std::size_t(-1);
  /// the leg, a boundary index of the star, or `center_edge`
  std::size_t edge = center_edge;
  /// the distance to the centre
  double t = 0;

  /// `true` iff the point is the centre
  bool is_center() const { return edge == center_edge; }
};

namespace internal {
// Vertex `i`'s point of the star in the solver's state (label -1: the centre).
inline Star_point star_point_of(const Star_map_state& s, std::size_t i)
{
  Star_point p;
  if(s.label[i] >= 0) {
    p.edge = std::size_t(s.label[i]);
    p.t = s.t[i];
  }
  return p;
}
} // namespace internal

/// \ingroup PkgFoliationQuadMeshingRef
/// returns the distance of two points of a star: `|a.t - b.t|` on one leg, `a.t + b.t` across legs.
inline double star_distance(const Star_point& a, const Star_point& b)
{
  return a.edge == b.edge ? std::abs(a.t - b.t) : a.t + b.t;
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief what the harmonic map computation did.
*/
struct Harmonic_map_report
{
  /// `Status::OK`; `Status::INVALID_PARAMETER` (unusable star, fixed map or parameters);
  /// `Status::SOLVER_FAILED`; `Status::NOT_CONVERGED` (the map written is the last iterate)
  Status status = Status::INVALID_PARAMETER;
  /// a sentence describing the result or the failure
  std::string message;
  /// the energy `E = sum over the edges ij of w_ij d(phi_i, phi_j)^2` of the map written,
  /// with `w_ij = (cot alpha + cot beta)/2` (half the usual cotangent weight), so that for a
  /// map into one leg `E` is the Dirichlet integral of the height `t` (no factor 1/2)
  double energy = std::numeric_limits<double>::quiet_NaN();
  /// the largest violation of the optimality condition: the maximum, over the free vertices,
  /// of the star distance between the vertex's value and its exact one-vertex update, divided
  /// by the largest star weight
  double residual = std::numeric_limits<double>::infinity();
  /// the outer iterations (labelling, signed solve, relabelling) of the production solver
  std::size_t iterations = 0;
  /// the exact Gauss-Seidel sweeps (all of them for the reference solver)
  std::size_t sweeps = 0;
  /// the numeric factorisations (the harmonic-measure start counts one)
  std::size_t factorizations = 0;
  /// the triangular solves (back substitutions)
  std::size_t solves = 0;
  /// the production steps rejected because they would have raised the energy
  std::size_t rejected_steps = 0;
  /// the energy after the start and after each outer iteration (every 16 sweeps for the
  /// reference solver); never increasing
  std::vector<double> energy_history;
  /// the number of vertices of the problem
  std::size_t number_of_vertices = 0;
  /// the number of free vertices (not on a Dirichlet boundary)
  std::size_t number_of_free_vertices = 0;
  /// the number of free vertices mapped to the centre
  std::size_t number_of_center_vertices = 0;
  /// the number of intrinsic edge flips (of the sheet for the cover problems)
  std::size_t number_of_flips = 0;
  /// the number of negative edge weights set to `0` (border edges with an obtuse opposite
  /// angle, and rounding-level negative interior weights); only border edges with a free
  /// endpoint can change the result: glued edges of the one-sheet and cover problems
  std::size_t number_of_clamped_weights = 0;
  /// the number of clamped weights on border edges with a free endpoint
  std::size_t number_of_clamped_free_border_weights = 0;
  /// the smallest edge weight before clamping
  double smallest_weight = std::numeric_limits<double>::infinity();
  /// seconds spent building the intrinsic Delaunay Laplacian
  double time_laplacian = 0;
  /// seconds spent in the harmonic-measure start
  double time_start = 0;
  /// seconds spent in the labelled factorisations and solves
  double time_factorizations = 0;
  /// seconds spent in relabelling and exact sweeps
  double time_sweeps = 0;
  /// total seconds
  double time_total = 0;

  /// `true` iff `status == Status::OK`
  bool ok() const { return status == Status::OK; }
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the default sparse solver of the harmonic map: Eigen's `SimplicialLDLT`.

  CHOLMOD is selectable with `CGAL::parameters::sparse_linear_solver(CGAL::Eigen_solver_traits<
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double> > >())` when the package is built with
  `CGAL_FQM_USE_CHOLMOD` (the CMake target defines it and links CHOLMOD when found); on Debian 12
  with the reference BLAS it was measured slower than `SimplicialLDLT` on these Laplacians
  (benchmark/Foliation_quad_meshing/README.md), hence not the default.
*/
typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > > Default_harmonic_map_solver;

namespace internal {

template <typename NamedParameters>
using Harmonic_map_solver_traits =
  typename internal_np::Lookup_named_param_def<internal_np::sparse_linear_solver_t, NamedParameters,
                                               Default_harmonic_map_solver>::type;

// Reads the solver options, runs the reference or production solver on `P`, returns the state.
// `kept`, if not null, is a signed Laplacian of P's graph kept by the caller across solves.
template <typename NamedParameters, typename InitialValue>
Harmonic_map_report solve_star_map_problem(
  const Star_map_problem& P, Star_map_state& s, bool has_initial, InitialValue initial, const NamedParameters& np,
  Signed_laplacian<typename Harmonic_map_solver_traits<NamedParameters>::Solver>* kept = nullptr)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef Harmonic_map_solver_traits<NamedParameters> Solver_traits;
  const double tol = choose_parameter(get_parameter(np, fqm_np::harmonic_map_tolerance), 1e-10);
  const double ctr = choose_parameter(get_parameter(np, fqm_np::center_threshold), 1e-12);
  const bool reference = choose_parameter(get_parameter(np, fqm_np::use_reference_solver), false);
  const std::size_t max_fact = choose_parameter(get_parameter(np, fqm_np::maximum_number_of_factorizations), 50);
  const std::size_t max_sweeps = choose_parameter(get_parameter(np, internal_np::number_of_iterations),
                                                  reference ? std::size_t(10000000) : std::size_t(100000));
  const bool verbose = choose_parameter(get_parameter(np, internal_np::verbose), false);

  Harmonic_map_report r;
  if(!(tol > 0) || !(ctr >= 0) || !(ctr < 1)) {
    r.message = "harmonic_map_tolerance must be positive and center_threshold in [0, 1)";
    return r;
  }
  s.label.assign(P.n, -1);
  s.t.assign(P.n, 0.);
  if(has_initial) {
    for(std::size_t i = 0; i < P.n; ++i) {
      const Star_point p = initial(i);
      if(p.is_center() || p.edge >= P.leg_length.size() || !(p.t > 0)) continue;
      if(P.restricted[i] && !P.allowed_leg[p.edge]) continue;
      s.label[i] = int(p.edge);
      s.t[i] = (std::min)(p.t, P.leg_length[p.edge]);
    }
  }

  Star_map_solver S(P, ctr);
  Solver_statistics st;
  if(reference) S.solve_reference(s, tol, max_sweeps, st);
  else if(kept != nullptr) {
    Production_solver<typename Solver_traits::Solver> ps(S, *kept);
    ps.trace = verbose;
    ps.solve(s, !has_initial, tol, max_fact, max_sweeps, st);
  } else {
    Solver_traits traits = choose_parameter<Solver_traits>(get_parameter(np, internal_np::sparse_linear_solver));
    Production_solver<typename Solver_traits::Solver> ps(S, traits.solver());
    ps.trace = verbose;
    ps.solve(s, !has_initial, tol, max_fact, max_sweeps, st);
  }
  r.energy = S.energy(s);
  r.residual = st.residual;
  r.iterations = st.iterations;
  r.sweeps = st.sweeps;
  r.factorizations = st.factorizations;
  r.solves = st.solves;
  r.rejected_steps = st.rejected_steps;
  r.energy_history = st.energy_history;
  r.time_start = st.time_start;
  r.time_factorizations = st.time_factorizations;
  r.time_sweeps = st.time_sweeps;
  r.number_of_vertices = P.n;
  for(std::size_t i = 0; i < P.n; ++i)
    if(P.fixed[i] < 0) {
      ++r.number_of_free_vertices;
      if(s.label[i] < 0) ++r.number_of_center_vertices;
    }
  std::ostringstream msg;
  if(st.solver_failed) {
    r.status = Status::SOLVER_FAILED;
    msg << "the sparse solver failed (factorisation " << st.factorizations << ")";
  } else if(!st.converged) {
    r.status = Status::NOT_CONVERGED;
    msg << "not converged: residual " << st.residual << " > tolerance " << tol << " after " << st.factorizations
        << " factorisations and " << st.sweeps << " sweeps";
  } else if(!(std::isfinite)(r.energy)) {
    r.status = Status::SOLVER_FAILED;
    msg << "the energy is not finite: the mesh has numerically degenerate triangles";
  } else {
    r.status = Status::OK;
    msg << (reference ? "reference (Gauss-Seidel)" : "production") << " solver: energy " << r.energy << ", residual "
        << r.residual << ", " << st.factorizations << " factorisations, " << st.sweeps << " sweeps";
  }
  r.message = msg.str();
  if(verbose) std::cerr << "[harmonic map] " << r.message << std::endl;
  return r;
}

// Checks the star; fails with INVALID_PARAMETER.
inline Step_outcome check_star(const Metric_star_graph& star, std::size_t expected_edges)
{
  std::ostringstream msg;
  if(star.status != Status::OK) msg << "the star graph is not usable: " << star.message;
  else if(star.number_of_edges() == 0) msg << "the star graph has no edge";
  else if(expected_edges != std::size_t(-1) && star.number_of_edges() != expected_edges)
    msg << "the star graph has " << star.number_of_edges() << " edges for " << expected_edges << " boundaries";
  else if(star.partner.size() != star.number_of_edges()) msg << "the star graph's partner list has the wrong size";
  else if(boost::num_vertices(star.graph) != star.number_of_edges() + 1)
    msg << "the star graph does not have one node per edge plus the centre";
  else
    for(std::size_t e = 0; e < star.number_of_edges(); ++e) {
      const auto found = boost::edge(star.center, Metric_star_graph::vertex_descriptor(e + 1), star.graph);
      const double w = found.second ? get(boost::edge_weight, star.graph, found.first) : 0.;
      if(!found.second || !(w > 0) || !(std::isfinite)(w)) { msg << "leg " << e << " of the star graph is missing or has a non-positive weight"; break; }
    }
  // every failed check writes its reason: no text, no failure
  const std::string reason = msg.str();
  return reason.empty() ? Step_outcome() : step_failure(Status::INVALID_PARAMETER, reason);
}

inline void fill_legs(const Metric_star_graph& star, Star_map_problem& P)
{
  const std::size_t m = star.number_of_edges();
  P.leg_length.resize(m);
  P.allowed_leg.resize(m);
  P.max_leg = 0;
  for(std::size_t e = 0; e < m; ++e) {
    P.leg_length[e] = star.weight(e);
    P.allowed_leg[e] = star.partner[e] == e;
    P.max_leg = (std::max)(P.max_leg, P.leg_length[e]);
  }
}

// Clamps negative weights to 0, recording them in the report.
inline void clamp_weights(std::vector<Weighted_edge>& edges, const std::vector<int>& fixed, Harmonic_map_report& r)
{
  for(Weighted_edge& e : edges) {
    r.smallest_weight = (std::min)(r.smallest_weight, e.w);
    if(e.w < 0) {
      ++r.number_of_clamped_weights;
      if(e.on_border && (fixed[e.i] < 0 || fixed[e.j] < 0)) ++r.number_of_clamped_free_border_weights;
      e.w = 0;
    }
  }
}

// Intrinsic Delaunay cotangent weights of a triangle mesh.
template <typename TriangleMesh, typename NamedParameters>
std::vector<Weighted_edge> intrinsic_delaunay_weights(const TriangleMesh& tm, const NamedParameters& np,
                                                      std::size_t& flips)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename Get_traits<TriangleMesh, NamedParameters>::type GT;
  const GT gt = choose_parameter<GT>(get_parameter(np, internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, tm));
  const auto vim = get_initialized_vertex_index_map(tm, np);
  Intrinsic_triangulation it;
  it.build(tm, vpm, vim, gt.compute_squared_distance_3_object());
  const long f = it.make_delaunay(1e-10, 100 * it.src.size() + 1000);
  flips = f < 0 ? 0 : std::size_t(f);
  return it.cotangent_weights();
}

// A read-write property map from Surface_mesh indices into a vector.
template <typename Index, typename T>
struct Vector_vertex_map
{
  typedef Index key_type;
  typedef T value_type;
  typedef T& reference;
  typedef boost::lvalue_property_map_tag category;
  std::vector<T>* v;
  friend T& get(const Vector_vertex_map& m, Index i) { return (*m.v)[std::size_t(i)]; }
  friend void put(const Vector_vertex_map& m, Index i, const T& x) { (*m.v)[std::size_t(i)] = x; }
};

// A star-map problem whose graph (Laplacian, Dirichlet vertices, restricted vertices) stays
// fixed while the star's leg lengths change. Every harmonic map function builds one and
// solves it once; the weight search (star_weights.h) solves one for many stars, so that the
// intrinsic Delaunay Laplacian is built once and the sparse pattern analysed once: each solve
// then costs numeric factorisations only. Not copyable (the Laplacian refers to `P`).
template <typename SolverTraits>
struct Reusable_star_map_problem
{
  Star_map_problem P;
  Harmonic_map_report laplacian; // the Laplacian's statistics (clamped weights, smallest weight)
  std::size_t flips = 0;
  std::size_t degenerate_weights = 0;
  double time_laplacian = 0;
  SolverTraits traits;
  std::unique_ptr<Signed_laplacian<typename SolverTraits::Solver> > L;

  Reusable_star_map_problem() = default;
  Reusable_star_map_problem(const Reusable_star_map_problem&) = delete;
  Reusable_star_map_problem& operator=(const Reusable_star_map_problem&) = delete;

  // The graph part: `n` vertices, their Dirichlet legs and restrictions set in `P` beforehand,
  // `edges` with their weights (negative ones clamped to 0 and counted).
  template <typename NamedParameters>
  void set_graph(std::size_t n, std::vector<Weighted_edge>& edges, const NamedParameters& np,
                 std::chrono::steady_clock::time_point t0)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    clamp_weights(edges, P.fixed, laplacian);
    // A triangle that is numerically degenerate in the intrinsic Delaunay mesh (Heron's area
    // rounds to 0 on a needle of edge lengths 1e9, 1e9, 1) has an infinite cotangent: the
    // solves would produce NaN, or energies that overflow (both found by the fuzz harness).
    degenerate_weights = std::count_if(edges.begin(), edges.end(),
                                       [](const Weighted_edge& e) { return !(std::abs(e.w) < 1e150); });
    P.set_edges(n, edges);
    traits = choose_parameter<SolverTraits>(get_parameter(np, internal_np::sparse_linear_solver));
    L.reset(new Signed_laplacian<typename SolverTraits::Solver>(P, traits.solver()));
    time_laplacian = seconds_since(t0);
  }

  // Solves for the leg lengths of `star` from `initial(i)` (problem vertex i) if `has_initial`,
  // else from the harmonic-measure start; the report carries the Laplacian's statistics.
  template <typename NamedParameters, typename InitialValue>
  Harmonic_map_report solve(const Metric_star_graph& star, bool has_initial, InitialValue initial, Star_map_state& s,
                            const NamedParameters& np)
  {
    fill_legs(star, P);
    Harmonic_map_report r;
    if(degenerate_weights > 0) {
      r.status = Status::SOLVER_FAILED;
      r.message = std::to_string(degenerate_weights) + " Laplacian weight(s) infinite or above 1e150: a triangle of the "
                  "intrinsic Delaunay mesh is numerically degenerate";
    } else
      r = solve_star_map_problem(P, s, has_initial, initial, np, L.get());
    r.number_of_flips = flips;
    r.number_of_clamped_weights = laplacian.number_of_clamped_weights;
    r.number_of_clamped_free_border_weights = laplacian.number_of_clamped_free_border_weights;
    r.smallest_weight = laplacian.smallest_weight;
    r.time_laplacian = time_laplacian;
    return r;
  }

  // The same, from the named parameter `initial_harmonic_map` of `np` if given (read at `key(i)`).
  template <typename Key, typename KeyOf, typename NamedParameters>
  Harmonic_map_report solve(const Metric_star_graph& star, KeyOf key, Star_map_state& s, const NamedParameters& np)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    const bool has_initial = !parameters::is_default_parameter<NamedParameters, fqm_np::initial_harmonic_map_t>::value;
    const auto initial = choose_parameter(get_parameter(np, fqm_np::initial_harmonic_map),
                                          CGAL::Constant_property_map<Key, Star_point>(Star_point()));
    return solve(star, has_initial, [&](std::size_t i) { return Star_point(get(initial, key(i))); }, s, np);
  }
};


// The problem of compute_graph_valued_harmonic_map() on `tm`: vertex i is vd[i], in the order
// of vertices(tm) (a Surface_mesh holding garbage has indices past its live vertex count).
// Fails with INVALID_PARAMETER, saying what is wrong with `fixed`.
template <typename TriangleMesh, typename FixedMap, typename NamedParameters, typename SolverTraits>
Step_outcome build_graph_valued_problem(const TriangleMesh& tm, std::size_t number_of_legs, FixedMap fixed,
                                        const NamedParameters& np,
                                        std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& vd,
                                        Reusable_star_map_problem<SolverTraits>& R)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  const auto t0 = std::chrono::steady_clock::now();
  auto compact_index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  vd.clear();
  for(vertex_descriptor v : vertices(tm)) {
    put(compact_index, v, vd.size());
    vd.push_back(v);
  }
  const std::size_t n = vd.size();
  Star_map_problem& P = R.P;
  P.fixed.assign(n, -1);
  P.restricted.assign(n, 0);
  bool any_fixed = false;
  for(std::size_t i = 0; i < n; ++i) {
    const long f = long(get(fixed, vd[i]));
    if(f < -1 || f >= long(number_of_legs))
      return step_failure(Status::INVALID_PARAMETER, "the fixed map gives a leg outside [-1, number of star edges)");
    P.fixed[i] = int(f);
    any_fixed = any_fixed || f >= 0;
  }
  if(!any_fixed) return step_failure(Status::INVALID_PARAMETER, "no vertex is fixed: the harmonic map is not defined");
  const auto restricted = choose_parameter(get_parameter(np, fqm_np::invariant_legs_only_map),
                                           CGAL::Constant_property_map<vertex_descriptor, bool>(false));
  for(std::size_t i = 0; i < n; ++i) P.restricted[i] = get(restricted, vd[i]) ? 1 : 0;
  std::vector<Weighted_edge> edges = intrinsic_delaunay_weights(
    tm, parameters::combine(np, CGAL::parameters::vertex_index_map(compact_index)), R.flips);
  R.set_graph(n, edges, np, t0);
  return Step_outcome();
}
} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief computes the discrete harmonic map from a triangle mesh to a metric star graph
  (step 5 of the method): the map `phi` minimising
  \f$ E(\phi) = \sum_{ij} w_{ij}\, d(\phi_i, \phi_j)^2 \f$ over the edges `ij`, where `d` is the
  star distance (`star_distance()`), each vertex `v` with `get(fixed, v) = i >= 0` is fixed at
  the end of leg `i` (the point `(i, w_i)`), and the other vertices are free.

  <b>Weights.</b> `w_ij = (cot alpha + cot beta)/2` are the cotangent weights of the
  <em>intrinsic Delaunay triangulation</em> of `tm` (edge flips on edge lengths, the vertices
  unchanged), which are non-negative on interior edges; a border edge has `cot(alpha)/2`,
  set to `0` if negative (it only matters when an endpoint is free; such clamps are counted in
  the report). Extrinsic cotangent weights go negative on obtuse triangles and make `E`
  non-convex; clamping them instead was measured to lower the mean scaled Jacobian of the final
  quad mesh from 0.98-0.99 to 0.90-0.93 on a paraboloid grid. An edge is flipped only if
  `cot alpha + cot beta < -1e-10`, so cocircular ties (the right triangles of regular grids)
  never flip.

  <b>Solvers.</b> The energy is convex (the star is a tree) and its minimiser unique. Both
  solvers stop on the optimality condition of the local problems: every free vertex is within
  `harmonic_map_tolerance * max_i w_i` (star distance) of its exact one-vertex update; since
  the directional derivatives of `E` add up over vertices, this is the optimality condition of
  the whole problem.
  - The reference solver (`use_reference_solver(true)`) is nonlinear Gauss-Seidel with the
    exact one-vertex update: with `W = sum_j w_ij` and `x_j = t_j` if `j` is on leg `e`,
    `-t_j` otherwise, the local minimiser on leg `e` is `s_e = sum_j w_ij x_j / W`; at most one
    `s_e` is positive; the vertex moves there, else to the centre. It needs `O(n)` sweeps.
  - The production solver (default) starts from the harmonic measures (one factorisation of
    the Laplacian and one back substitution per boundary; label = the leg `k` maximising
    `w_k h_k`), then repeats: fix the labels, solve the signed Laplacian system (the Laplacian
    with the sign of `w_ij` flipped across legs; vertices at the centre are Dirichlet `0`);
    relabel the vertices whose value went negative (they take the leg of the region they
    crossed into, by a flood from that region); two exact sweeps. The pattern of the signed
    Laplacian never changes, so it is analysed once (`analyzePattern()`) and each iteration
    costs one numeric factorisation. It stops when the optimality condition holds (after the
    labels stop changing, the solve is exact to rounding). A step that would raise the energy
    is rejected and replaced by exact sweeps, so the energy never increases.

  <b>Centre state.</b> A free vertex whose exact update is within
  `center_threshold * max_i w_i` of the centre is put at the centre (`Star_point::center_edge`,
  `t = 0`): vertices exactly at the centre are common on glued segments of the double cover,
  where two swapped legs pull equally, and would otherwise flip between legs on rounding noise.

  \tparam TriangleMesh a model of `FaceListGraph` (triangle faces)
  \tparam FixedMap a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
          as key type and an integer value type: the leg (boundary index of `star`) a vertex is fixed to, or `-1`
  \tparam OutputMap a model of `WritablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
          as key type and `Star_point` as value type
  \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

  \param tm the mesh
  \param star the target star graph
  \param fixed the Dirichlet data
  \param out receives the map, for every vertex (fixed ones included)
  \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below

  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `tm`}
      \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `%Point_3` as value type}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{an instance of a geometric traits class (for squared distances)}
      \cgalParamType{a model of `FoliationQuadMeshTraits_3`}
      \cgalParamDefault{`Foliation_quad_mesh_traits_3` of the point's kernel}
    \cgalParamNEnd
    \cgalParamNBegin{sparse_linear_solver}
      \cgalParamDescription{the sparse symmetric positive definite solver of the production solver}
      \cgalParamType{`CGAL::Eigen_solver_traits<S>` where `S` is an Eigen sparse direct solver of
        `Eigen::SparseMatrix<double>` with `analyzePattern()`, `factorize()`, `solve()` and `info()`,
        e.g. `Eigen::SimplicialLDLT`, `Eigen::CholmodSupernodalLLT`, `Eigen::SparseLU`}
      \cgalParamDefault{`Default_harmonic_map_solver`}
    \cgalParamNEnd
    \cgalParamNBegin{use_reference_solver}
      \cgalParamDescription{if `true`, nonlinear Gauss-Seidel with the exact one-vertex update}
      \cgalParamType{`bool`}
      \cgalParamDefault{`false`}
    \cgalParamNEnd
    \cgalParamNBegin{harmonic_map_tolerance}
      \cgalParamDescription{the stopping tolerance on the optimality residual, relative to the largest star weight}
      \cgalParamType{`double`}
      \cgalParamDefault{`1e-10`}
    \cgalParamNEnd
    \cgalParamNBegin{center_threshold}
      \cgalParamDescription{a free vertex whose exact update is within this distance of the centre,
        relative to the largest star weight, is put at the centre}
      \cgalParamType{`double` in `[0, 1)`}
      \cgalParamDefault{`1e-12`}
    \cgalParamNEnd
    \cgalParamNBegin{maximum_number_of_factorizations}
      \cgalParamDescription{the largest number of numeric factorisations of the production solver;
        when reached, it continues with exact sweeps}
      \cgalParamType{`std::size_t`}
      \cgalParamDefault{`50`}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_iterations}
      \cgalParamDescription{the largest number of exact Gauss-Seidel sweeps}
      \cgalParamType{`std::size_t`}
      \cgalParamDefault{`10^7` for the reference solver, `10^5` for the production solver}
    \cgalParamNEnd
    \cgalParamNBegin{initial_harmonic_map}
      \cgalParamDescription{a warm start: the initial value of each free vertex (values not on an
        allowed leg, or at `t <= 0`, start at the centre); replaces the harmonic-measure start}
      \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `Star_point` as value type}
      \cgalParamDefault{the harmonic-measure start (production), the centre (reference)}
    \cgalParamNEnd
    \cgalParamNBegin{invariant_legs_only_map}
      \cgalParamDescription{the vertices that may only be mapped to a leg `e` with `star.partner[e] == e`
        or to the centre (the fixed points of the sheet swap in the one-sheet problem)}
      \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `bool` as value type}
      \cgalParamDefault{no vertex is restricted}
    \cgalParamNEnd
    \cgalParamNBegin{verbose}
      \cgalParamDescription{if `true`, a summary is printed to `std::cerr`}
      \cgalParamType{`bool`}
      \cgalParamDefault{`false`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \return the report; the map is written whenever the status is `Status::OK` or `Status::NOT_CONVERGED`.
  \pre `tm` is a triangle mesh; `get(fixed, v)` is in `[-1, star.number_of_edges())`, and some vertex is fixed.
*/
template <typename TriangleMesh, typename FixedMap, typename OutputMap,
          typename NamedParameters = parameters::Default_named_parameters>
Harmonic_map_report compute_graph_valued_harmonic_map(const TriangleMesh& tm, const Metric_star_graph& star,
                                                      FixedMap fixed, OutputMap out,
                                                      const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  const auto t0 = std::chrono::steady_clock::now();
  Harmonic_map_report r;
  const internal::Step_outcome usable = internal::check_star(star, std::size_t(-1));
  if(!usable.ok()) { r.status = usable.status; r.message = usable.message; return r; }
  std::vector<vertex_descriptor> vd;
  internal::Reusable_star_map_problem<internal::Harmonic_map_solver_traits<NamedParameters> > R;
  const internal::Step_outcome built = internal::build_graph_valued_problem(tm, star.number_of_edges(), fixed, np, vd, R);
  if(!built.ok()) { r.status = built.status; r.message = built.message; return r; }
  internal::Star_map_state s;
  r = R.template solve<vertex_descriptor>(star, [&](std::size_t i) { return vd[i]; }, s, np);
  if(r.status == Status::OK || r.status == Status::NOT_CONVERGED)
    for(std::size_t i = 0; i < vd.size(); ++i) put(out, vd[i], internal::star_point_of(s, i));
  r.time_total = internal::seconds_since(t0);
  return r;
}

namespace internal {

// Boundary loop i of `report` fixed at leg i, every other vertex free.
template <typename TriangleMesh>
auto plain_fixed_map(const TriangleMesh& tm, const Feasibility_report<TriangleMesh>& report)
{
  auto fixed = get(CGAL::dynamic_vertex_property_t<int>(), tm);
  for(auto v : vertices(tm)) put(fixed, v, -1);
  for(std::size_t i = 0; i < report.boundary_loops.size(); ++i)
    for(auto v : report.boundary_loops[i].vertices) put(fixed, v, int(i));
  return fixed;
}

} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief computes the harmonic map of the plain method (the paper's section 3.1): boundary
  loop `i` of `report` is fixed at the end of leg `i` of `star`.

  \tparam TriangleMesh a model of `FaceListGraph`
  \tparam OutputMap a model of `WritablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
          as key type and `Star_point` as value type
  \param tm the input mesh
  \param report its feasibility analysis (`analyze_plain_foliation_feasibility()`), which defines the loop order
  \param star the star, e.g. from `make_plain_metric_star_graph(report)`
  \param out receives the map
  \param np the named parameters of `compute_graph_valued_harmonic_map()` (except `invariant_legs_only_map`)
  \return the report; `Status::INVALID_PARAMETER` if `star` does not have one edge per loop
*/
template <typename TriangleMesh, typename OutputMap,
          typename NamedParameters = parameters::Default_named_parameters>
Harmonic_map_report compute_plain_harmonic_map(const TriangleMesh& tm, const Feasibility_report<TriangleMesh>& report,
                                               const Metric_star_graph& star, OutputMap out,
                                               const NamedParameters& np = parameters::default_values())
{
  Harmonic_map_report r;
  const internal::Step_outcome usable = internal::check_star(star, report.boundary_loops.size());
  if(!usable.ok()) { r.status = usable.status; r.message = usable.message; return r; }
  return compute_graph_valued_harmonic_map(tm, star, internal::plain_fixed_map(tm, report), out, np);
}

namespace internal {

// The intrinsic Delaunay Laplacian of the sheet S of a cover (border edges are never flipped).
template <typename Cover, typename NamedParameters>
std::vector<Weighted_edge> sheet_weights(const Cover& cover, const NamedParameters& np, std::size_t& flips)
{
  const auto& S = cover.sheet();
  return intrinsic_delaunay_weights(S, CGAL::parameters::vertex_index_map(get(CGAL::vertex_index, S))
                                         .geom_traits(typename Get_traits<typename Cover::Mesh, NamedParameters>::type()),
                                    flips);
}

// Checks that the star fits the cover; fails with INVALID_PARAMETER.
template <typename Cover>
Step_outcome check_cover(const Cover& cover, const Metric_star_graph& star)
{
  if(cover.status() != Status::OK)
    return step_failure(Status::INVALID_PARAMETER, "the partial double cover is not usable: " + cover.message());
  Step_outcome star_usable = check_star(star, cover.number_of_boundaries());
  if(!star_usable.ok()) return star_usable;
  for(std::size_t i = 0; i < cover.number_of_boundaries(); ++i)
    if(star.partner[i] != cover.boundaries()[i].partner)
      return step_failure(Status::INVALID_PARAMETER, "the star's partners are not the cover's");
  return Step_outcome();
}

// The one-sheet problem on S (vertex i is S's vertex i): Dirichlet on sheet_boundary_of >= 0,
// free elsewhere, glued vertices restricted to swap-invariant legs or the centre.
template <typename Cover, typename NamedParameters, typename SolverTraits>
void build_one_sheet_problem(const Cover& cover, const NamedParameters& np, Reusable_star_map_problem<SolverTraits>& R)
{
  const auto t0 = std::chrono::steady_clock::now();
  const auto& S = cover.sheet();
  const std::size_t n = S.number_of_vertices();
  Star_map_problem& P = R.P;
  P.fixed.assign(n, -1);
  P.restricted.assign(n, 0);
  for(auto v : vertices(S)) {
    const std::size_t i = std::size_t(v);
    P.fixed[i] = cover.sheet_boundary_of(v);
    P.restricted[i] = (P.fixed[i] < 0 && cover.is_glued_sheet_vertex(v)) ? 1 : 0;
  }
  std::vector<Weighted_edge> edges = sheet_weights(cover, np, R.flips);
  R.set_graph(n, edges, np, t0);
}

} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief computes the harmonic map of the one-sheet problem of a partial double cover, on its
  sheet `S = cover.sheet()`: the vertices with `cover.sheet_boundary_of(s) = i >= 0` are fixed
  at the end of leg `i`, the others are free (natural boundary conditions on the tagged
  segments), and the vertices on tagged segments (`cover.is_glued_sheet_vertex(s)`) may only
  sit on a leg `e` with `star.partner[e] == e` or at the centre: a fixed point of the sheet
  swap must map to a fixed point of the star. Without that restriction the one-sheet map is
  wrong whenever a corner-free loop's region reaches a glued segment.

  Its result is the sheet-0 half of the map on the cover (`compute_cover_harmonic_map()`): the
  cover's Laplacian is, by construction, the mirror of the intrinsic Delaunay Laplacian of
  `S` (a glued edge, interior in `D`, gets twice its one-sided weight of `S`), so the cover
  energy is exactly twice the one-sheet energy. A glued edge whose one-sided weight is negative
  (its opposite angle in the intrinsic triangulation is obtuse; the cover builder splits the
  extrinsically obtuse ones) gets weight `0` on both problems, counted in
  `number_of_clamped_free_border_weights`.

  \tparam TriangleMesh, GeomTraits the cover's template parameters
  \tparam OutputMap a model of `WritablePropertyMap` with `Partial_double_cover<TriangleMesh, GeomTraits>::Vertex`
          as key type and `Star_point` as value type
  \param cover the partial double cover
  \param star the star of the cover: one edge per boundary of the cover, with the cover's partners
  \param out receives the map on the vertices of `cover.sheet()`
  \param np the named parameters of `compute_graph_valued_harmonic_map()` that control the solver
     (`sparse_linear_solver`, `use_reference_solver`, `harmonic_map_tolerance`, `center_threshold`,
     `maximum_number_of_factorizations`, `number_of_iterations`, `initial_harmonic_map` (keyed by sheet vertices), `verbose`)
  \return the report (its energy is the one-sheet energy)
*/
template <typename TriangleMesh, typename GeomTraits, typename OutputMap,
          typename NamedParameters = parameters::Default_named_parameters>
Harmonic_map_report compute_one_sheet_harmonic_map(const Partial_double_cover<TriangleMesh, GeomTraits>& cover,
                                                   const Metric_star_graph& star, OutputMap out,
                                                   const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename Partial_double_cover<TriangleMesh, GeomTraits>::Vertex Vertex;
  const auto t0 = std::chrono::steady_clock::now();
  Harmonic_map_report r;
  const internal::Step_outcome usable = internal::check_cover(cover, star);
  if(!usable.ok()) { r.status = usable.status; r.message = usable.message; return r; }
  internal::Reusable_star_map_problem<internal::Harmonic_map_solver_traits<NamedParameters> > R;
  internal::build_one_sheet_problem(cover, np, R);
  internal::Star_map_state s;
  Harmonic_map_report rs = R.template solve<Vertex>(
    star, [](std::size_t i) { return Vertex(typename Vertex::size_type(i)); }, s, np);
  if(rs.status == Status::OK || rs.status == Status::NOT_CONVERGED)
    for(Vertex v : vertices(cover.sheet())) put(out, v, internal::star_point_of(s, std::size_t(v)));
  rs.time_total = internal::seconds_since(t0);
  return rs;
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief computes the harmonic map on the partial double cover `D = cover.mesh()` (the
  corner-preserving method): boundary `i` of the cover is fixed at the end of leg `i`.

  The Laplacian of `D` is the mirror image of the intrinsic Delaunay Laplacian of the sheet
  (see `compute_one_sheet_harmonic_map()`), so that the map is exactly symmetric under the
  sheet swap (`phi(swap(d))` is `phi(d)` with its leg replaced by its partner) and the two
  problems agree. The glued vertices of `D` (fixed points of the swap) are restricted to
  swap-invariant legs or the centre: the minimiser is unique, hence symmetric, so it satisfies
  this anyway; imposing it removes the exact tie between two swapped legs at such a vertex,
  on which the signed solves would otherwise flip it between the legs. By default the cover map is computed through the one-sheet problem (half
  the unknowns) and copied to both sheets; `solve_on_one_sheet(false)` solves on `D` itself.

  \tparam TriangleMesh, GeomTraits the cover's template parameters
  \tparam OutputMap a model of `WritablePropertyMap` with `Partial_double_cover<TriangleMesh, GeomTraits>::Vertex`
          as key type and `Star_point` as value type
  \param cover the partial double cover
  \param star the star of the cover, with the cover's partners
  \param out receives the map on the vertices of `cover.mesh()`
  \param np the solver named parameters of `compute_one_sheet_harmonic_map()` (with
     `initial_harmonic_map` keyed by cover vertices when solving on `D`), and:
  \cgalNamedParamsBegin
    \cgalParamNBegin{solve_on_one_sheet}
      \cgalParamDescription{if `true`, solve the one-sheet problem and copy it to both sheets; if `false`, solve on `D`}
      \cgalParamType{`bool`}
      \cgalParamDefault{`true`}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \return the report; its energy is the energy on `D`, with the factor convention of
    `Harmonic_map_report::energy` (twice the one-sheet energy)
*/
template <typename TriangleMesh, typename GeomTraits, typename OutputMap,
          typename NamedParameters = parameters::Default_named_parameters>
Harmonic_map_report compute_cover_harmonic_map(const Partial_double_cover<TriangleMesh, GeomTraits>& cover,
                                               const Metric_star_graph& star, OutputMap out,
                                               const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef Partial_double_cover<TriangleMesh, GeomTraits> Cover;
  typedef typename Cover::Vertex Vertex;
  const auto t0 = std::chrono::steady_clock::now();
  Harmonic_map_report r;
  const internal::Step_outcome usable = internal::check_cover(cover, star);
  if(!usable.ok()) { r.status = usable.status; r.message = usable.message; return r; }
  const auto& D = cover.mesh();
  const bool one_sheet = choose_parameter(get_parameter(np, fqm_np::solve_on_one_sheet), true);
  auto swapped = [&star](Star_point p) {
    if(!p.is_center()) p.edge = star.partner[p.edge];
    return p;
  };

  if(one_sheet) {
    std::vector<Star_point> sheet_map(cover.sheet().number_of_vertices());
    r = compute_one_sheet_harmonic_map(cover, star, internal::Vector_vertex_map<Vertex, Star_point>{&sheet_map}, np);
    if(r.status == Status::OK || r.status == Status::NOT_CONVERGED) {
      for(Vertex d : vertices(D)) {
        const Star_point p = sheet_map[std::size_t(cover.sheet_vertex(d))];
        put(out, d, cover.sheet_of(d) == 0 ? p : swapped(p));
      }
      r.energy *= 2;
      for(double& e : r.energy_history) e *= 2;
      if(r.status == Status::OK && !(std::isfinite)(r.energy)) {
        r.status = Status::SOLVER_FAILED;
        r.message = "the cover energy overflows: the mesh has numerically degenerate triangles";
      }
      r.number_of_vertices = D.number_of_vertices();
      r.number_of_free_vertices = 0;
      r.number_of_center_vertices = 0;
      for(Vertex d : vertices(D))
        if(cover.boundary_of(d) < 0) {
          ++r.number_of_free_vertices;
          if(sheet_map[std::size_t(cover.sheet_vertex(d))].is_center()) ++r.number_of_center_vertices;
        }
    }
    r.time_total = internal::seconds_since(t0);
    return r;
  }

  // On D: the mirror of the sheet's Laplacian.
  internal::Reusable_star_map_problem<internal::Harmonic_map_solver_traits<NamedParameters> > R;
  std::vector<internal::Weighted_edge> sedges = internal::sheet_weights(cover, np, R.flips);
  {
    // clamped on the sheet, with the sheet's Dirichlet data, so that the statistics are the one-sheet ones
    std::vector<int> sfixed(cover.sheet().number_of_vertices(), -1);
    for(auto v : vertices(cover.sheet())) sfixed[std::size_t(v)] = cover.sheet_boundary_of(v);
    internal::clamp_weights(sedges, sfixed, R.laplacian);
  }
  const std::size_t n = D.number_of_vertices();
  std::vector<internal::Weighted_edge> dedges;
  dedges.reserve(2 * sedges.size());
  for(const internal::Weighted_edge& e : sedges)
    for(int k = 0; k < 2; ++k) {
      const std::size_t a = std::size_t(cover.cover_vertex(Vertex(typename Vertex::size_type(e.i)), k));
      const std::size_t b = std::size_t(cover.cover_vertex(Vertex(typename Vertex::size_type(e.j)), k));
      // a glued edge of S appears twice (once per sheet) on the same pair of D: set_edges adds them
      dedges.push_back(internal::Weighted_edge{a, b, e.w, false});
    }
  internal::Star_map_problem& P = R.P;
  P.fixed.assign(n, -1);
  P.restricted.assign(n, 0);
  for(Vertex d : vertices(D)) {
    P.fixed[std::size_t(d)] = cover.boundary_of(d);
    // A glued vertex is a fixed point of the swap; the minimiser is unique, hence swap-
    // symmetric, so it maps it to a fixed point of the star: a swap-invariant leg or the
    // centre. Imposing this does not change the minimiser, and it removes the exact tie
    // between two swapped legs that would otherwise let the signed solves flip such vertices
    // between the legs on rounding noise.
    P.restricted[std::size_t(d)] = (P.fixed[std::size_t(d)] < 0 && cover.is_glued(d)) ? 1 : 0;
  }
  R.set_graph(n, dedges, np, t0);
  internal::Star_map_state s;
  Harmonic_map_report rs = R.template solve<Vertex>(
    star, [](std::size_t i) { return Vertex(typename Vertex::size_type(i)); }, s, np);
  if(rs.status == Status::OK || rs.status == Status::NOT_CONVERGED)
    for(Vertex d : vertices(D)) put(out, d, internal::star_point_of(s, std::size_t(d)));
  rs.time_total = internal::seconds_since(t0);
  return rs;
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief step 5 on the plain method's domain (`FoliationDomain`): boundary loop `i` fixed at the
  end of leg `i`; this is `compute_plain_harmonic_map(domain.mesh(), domain.feasibility(), star, out, np)`.

  \tparam OutputMap a model of `WritablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
          as key type and `Star_point` as value type
  \param domain the input with its feasibility analysis
  \param star the star, e.g. from `make_metric_star_graph(domain)`
  \param out receives the map
  \param np the named parameters of `compute_plain_harmonic_map()`
*/
template <typename TriangleMesh, typename OutputMap, typename NamedParameters = parameters::Default_named_parameters>
Harmonic_map_report compute_harmonic_map(const Plain_foliation_domain<TriangleMesh>& domain,
                                         const Metric_star_graph& star, OutputMap out,
                                         const NamedParameters& np = parameters::default_values())
{
  return compute_plain_harmonic_map(domain.mesh(), domain.feasibility(), star, out, np);
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief step 5 on the corner-preserving method's domain (`FoliationDomain`), the partial double
  cover: boundary `i` of the cover fixed at the end of leg `i`, the map on every vertex of
  `cover.mesh()`; this is `compute_cover_harmonic_map(cover, star, out, np)`.

  \tparam OutputMap a model of `WritablePropertyMap` with `Partial_double_cover<TriangleMesh, GeomTraits>::Vertex`
          as key type and `Star_point` as value type
  \param cover the partial double cover
  \param star the star of the cover, e.g. from `make_metric_star_graph(cover)`
  \param out receives the map on the vertices of `cover.mesh()`
  \param np the named parameters of `compute_cover_harmonic_map()`
*/
template <typename TriangleMesh, typename GeomTraits, typename OutputMap,
          typename NamedParameters = parameters::Default_named_parameters>
Harmonic_map_report compute_harmonic_map(const Partial_double_cover<TriangleMesh, GeomTraits>& cover,
                                         const Metric_star_graph& star, OutputMap out,
                                         const NamedParameters& np = parameters::default_values())
{
  return compute_cover_harmonic_map(cover, star, out, np);
}

} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_GRAPH_VALUED_HARMONIC_MAP_H
