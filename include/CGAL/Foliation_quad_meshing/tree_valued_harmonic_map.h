// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 5 beyond the star (issue 11): the harmonic map from the partial double cover to a
// metric tree whose internal nodes carry the boundaries pinned by reflex corners, the
// estimator of the singular coefficient c1 at a reflex corner, and the choice of the tree's
// lengths by superposition so that c1 = 0 at every reflex corner.

#ifndef CGAL_FOLIATION_QUAD_MESHING_TREE_VALUED_HARMONIC_MAP_H
#define CGAL_FOLIATION_QUAD_MESHING_TREE_VALUED_HARMONIC_MAP_H

#include <CGAL/Foliation_quad_meshing/feasibility.h>
#include <CGAL/Foliation_quad_meshing/graph_valued_harmonic_map.h>
#include <CGAL/Foliation_quad_meshing/metric_tree.h>
#include <CGAL/Foliation_quad_meshing/partial_double_cover.h>
#include <CGAL/Foliation_quad_meshing/status.h>
#include <CGAL/Foliation_quad_meshing/internal/elapsed_seconds.h>
#include <CGAL/Foliation_quad_meshing/internal/indexed_union_find.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <deque>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {

namespace fqm_np {
enum reflex_fit_rings_t { reflex_fit_rings };
enum reflex_level_tolerance_t { reflex_level_tolerance };
enum hole_leg_length_t { hole_leg_length };
} // namespace fqm_np

namespace parameters {
#ifndef DOXYGEN_RUNNING
CGAL_FQM_ADD_NAMED_PARAMETER(reflex_fit_rings, reflex_fit_rings)
CGAL_FQM_ADD_NAMED_PARAMETER(reflex_level_tolerance, reflex_level_tolerance)
CGAL_FQM_ADD_NAMED_PARAMETER(hole_leg_length, hole_leg_length)
#endif
} // namespace parameters

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the local expansion of a function at a reflex corner, fitted by least squares.

  In the polar coordinates `(r, theta)` of the corner `p` (`theta = 0` on the untagged
  segment `s`, `theta = omega` on the tagged one, `omega` the corner's angle, `3 pi / 2` for a
  right reflex corner) a solution of the mixed problem (Dirichlet on `s`, Neumann on the
  tagged side) is `u - u(p) = sum_k c_k r^(lambda_k) sin(lambda_k theta)` with
  `lambda_k = (2k - 1) pi / (2 omega)`, i.e. `1/3, 1, 5/3` for `omega = 3 pi / 2`. The
  coefficients `c1, c2, c3` are fitted on the vertices within a few rings of `p`.
*/
struct Reflex_corner_fit
{
  /// the corner, a vertex of the cover's sheet `S`
  std::size_t sheet_vertex = 0;
  /// the boundary of the cover containing its untagged segment (the pinned boundary)
  std::size_t boundary = 0;
  /// the corner's angle `omega` (sum of the triangle angles at `p`)
  double wedge_angle = 0;
  /// the exponents `lambda_1, lambda_2, lambda_3`
  std::array<double, 3> exponents = {{0, 0, 0}};
  /// the fitted coefficients `c1, c2, c3`
  std::array<double, 3> coefficients = {{0, 0, 0}};
  /// the number of vertices used in the fit
  std::size_t number_of_samples = 0;
  /// the largest distance of a sample to `p`
  double radius = 0;
  /// the root mean square residual of the fit
  double rms_residual = 0;
  /// `c1` made dimensionless: `c1 * radius^(lambda_1) / max |u - u(p)|` over the samples
  double relative_c1 = 0;
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief what `compute_reflex_corner_foliation()` and the tree harmonic maps did.
*/
struct Tree_harmonic_map_report
{
  /// `Status::OK`; `Status::INVALID_PARAMETER` (input outside the supported class, see the message);
  /// `Status::SOLVER_FAILED`; `Status::INVALID_FOLIATION` (the leaf space of the height is not the expected tree)
  Status status = Status::INVALID_PARAMETER;
  /// a sentence describing the result or the failure
  std::string message;
  /// the Dirichlet energy of the map (the one-sheet energy for the one-sheet problem, the cover's for the cover)
  double energy = std::numeric_limits<double>::quiet_NaN();
  /// the height of every boundary of the cover
  std::vector<double> boundary_heights;
  /// next to round holes (`compute_reflex_corner_foliation_with_holes()`): the length of the leg of
  /// every boundary of the cover on a corner-free loop, `0` for the other boundaries (empty otherwise)
  std::vector<double> hole_leg_lengths;
  /// the fits at the reflex corners for the heights chosen
  std::vector<Reflex_corner_fit> corners;
  /// the largest `|c1|` at the reflex corners for the first heights (the "before" value): equally spaced heights
  /// in the order of the chosen ones, or, next to round holes, the heights solved with the holes free
  double initial_max_abs_c1 = std::numeric_limits<double>::quiet_NaN();
  /// the largest `|c1|` at the reflex corners for the heights chosen
  double max_abs_c1 = std::numeric_limits<double>::quiet_NaN();
  /// the singular values of the reduced condition matrix (see the user manual), decreasing
  std::vector<double> condition_singular_values;
  /// the largest excess, over the Laplacian's edges, of the tree distance over the height difference
  /// (zero when the map is exactly the lift of the height)
  double lift_defect = 0;
  /// the vertices whose value lies outside the height range of their region's edge (placed by clamping)
  std::size_t number_of_unresolved_vertices = 0;
  /// the numeric factorisations
  std::size_t factorizations = 0;
  /// the back substitutions
  std::size_t solves = 0;
  /// seconds spent building and factorising the sheet Laplacian
  double time_laplacian = 0;
  /// seconds spent in the back substitutions
  double time_solves = 0;
  /// seconds spent in the fits at the reflex corners
  double time_fits = 0;
  /// seconds spent building the leaf-space tree
  double time_tree = 0;
  /// total seconds
  double time_total = 0;
  /// `true` iff `status == Status::OK`
  bool ok() const { return status == Status::OK; }
};

namespace internal {

// The scalar problem on the sheet S: Dirichlet on the boundaries of the cover (S vertices with
// sheet_boundary_of >= 0), Neumann elsewhere (tagged segments). One factorisation; each
// right-hand side is one back substitution.
struct Sheet_height_problem
{
  std::size_t n = 0;
  std::vector<int> fixed;              // boundary index or -1
  std::vector<long> unknown;           // vertex -> unknown or -1
  std::vector<Weighted_edge> edges;    // intrinsic Delaunay weights, negative ones clamped to 0
  Eigen::SparseMatrix<double> A;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > solver;
  std::size_t clamped = 0, flips = 0, factorizations = 0, solves = 0;
  bool ok = false;

  // `neumann[b] != 0`: boundary b is left free (a corner-free loop, whose leaves the height
  // cannot describe: see compute_reflex_corner_foliation_with_holes())
  template <typename Cover, typename NamedParameters>
  void build(const Cover& cover, const NamedParameters& np, const std::vector<char>& neumann = {})
  {
    const auto& S = cover.sheet();
    n = S.number_of_vertices();
    fixed.assign(n, -1);
    for(auto v : vertices(S)) {
      const int b = cover.sheet_boundary_of(v);
      fixed[std::size_t(v)] = b >= 0 && std::size_t(b) < neumann.size() && neumann[std::size_t(b)] ? -1 : b;
    }
    edges = sheet_weights(cover, np, flips);
    for(Weighted_edge& e : edges)
      if(e.w < 0) { e.w = 0; ++clamped; }
    unknown.assign(n, -1);
    long m = 0;
    for(std::size_t i = 0; i < n; ++i)
      if(fixed[i] < 0) unknown[i] = m++;
    std::vector<Eigen::Triplet<double> > trip;
    for(const Weighted_edge& e : edges) {
      if(e.i == e.j) continue;
      const long a = unknown[e.i], b = unknown[e.j];
      if(a >= 0) trip.emplace_back(a, a, e.w);
      if(b >= 0) trip.emplace_back(b, b, e.w);
      if(a >= 0 && b >= 0) { trip.emplace_back(a, b, -e.w); trip.emplace_back(b, a, -e.w); }
    }
    A.resize(m, m);
    A.setFromTriplets(trip.begin(), trip.end());
    // a free vertex without any weight would make A singular: give it a unit diagonal
    for(long c = 0; c < m; ++c)
      if(!(A.coeff(c, c) > 0)) A.coeffRef(c, c) = 1;
    solver.compute(A);
    ++factorizations;
    ok = solver.info() == Eigen::Success;
  }

  // u on every vertex, from the value of each boundary
  bool solve(const std::vector<double>& boundary_value, std::vector<double>& u)
  {
    u.assign(n, 0.);
    for(std::size_t i = 0; i < n; ++i)
      if(fixed[i] >= 0) u[i] = boundary_value[std::size_t(fixed[i])];
    Eigen::VectorXd b = Eigen::VectorXd::Zero(A.rows());
    for(const Weighted_edge& e : edges) {
      const long a = unknown[e.i], c = unknown[e.j];
      if(a >= 0 && c < 0) b[a] += e.w * u[e.j];
      if(c >= 0 && a < 0) b[c] += e.w * u[e.i];
    }
    Eigen::VectorXd x = solver.solve(b);
    ++solves;
    if(solver.info() != Eigen::Success || !x.allFinite()) return false;
    for(std::size_t i = 0; i < n; ++i)
      if(unknown[i] >= 0) u[i] = x[unknown[i]];
    return true;
  }

  double energy(const std::vector<double>& u) const
  {
    double E = 0;
    for(const Weighted_edge& e : edges) E += e.w * (u[e.i] - u[e.j]) * (u[e.i] - u[e.j]);
    return E;
  }
};

// Local polar coordinates at a reflex corner of S, by unfolding the triangles within `rings`
// rings of p into the plane (exact on developable surfaces), and the least-squares fit of the
// three leading modes of the mixed wedge problem.
struct Reflex_corner_chart
{
  Reflex_corner_fit fit;
  std::vector<std::size_t> sample;      // vertices used
  Eigen::MatrixXd A;                    // samples x 3 design matrix
  Eigen::MatrixXd pinv;                 // 3 x samples
  bool ok = false;

  template <typename Mesh>
  void build(const Mesh& S, typename Mesh::Vertex_index p, typename Mesh::Vertex_index q_untagged, std::size_t rings)
  {
    typedef typename Mesh::Face_index F;
    const std::size_t n = S.number_of_vertices();
    fit.sheet_vertex = std::size_t(p);
    const std::vector<int> ring = ring_distances(S, p, rings);
    std::vector<std::array<double, 2> > pos(n, {{0, 0}});
    std::vector<char> placed(n, 0);
    std::vector<char> face_done(S.number_of_faces() + S.number_of_removed_faces(), 0);
    std::deque<F> queue;
    unfold_fan(S, p, q_untagged, pos, placed, face_done, queue);
    unfold_outwards(S, ring, pos, placed, face_done, queue);
    fit_modes(std::size_t(p), pos, placed);
  }

  // the coefficients of u - u(p)
  std::array<double, 3> coefficients(const std::vector<double>& u) const
  {
    Eigen::VectorXd b(Eigen::Index(sample.size()));
    for(std::size_t k = 0; k < sample.size(); ++k) b[Eigen::Index(k)] = u[sample[k]] - u[fit.sheet_vertex];
    const Eigen::VectorXd c = pinv * b;
    return {{c[0], c[1], c[2]}};
  }

  Reflex_corner_fit evaluate(const std::vector<double>& u) const
  {
    Reflex_corner_fit f = fit;
    f.coefficients = coefficients(u);
    Eigen::VectorXd b(Eigen::Index(sample.size()));
    double umax = 0;
    for(std::size_t k = 0; k < sample.size(); ++k) {
      b[Eigen::Index(k)] = u[sample[k]] - u[fit.sheet_vertex];
      umax = (std::max)(umax, std::abs(b[Eigen::Index(k)]));
    }
    const Eigen::Vector3d c(f.coefficients[0], f.coefficients[1], f.coefficients[2]);
    f.rms_residual = sample.empty() ? 0. : std::sqrt((A * c - b).squaredNorm() / double(sample.size()));
    f.relative_c1 = umax > 0 ? f.coefficients[0] * std::pow(f.radius, f.exponents[0]) / umax : 0.;
    return f;
  }

private:
  template <typename Mesh>
  static double edge_length(const Mesh& S, typename Mesh::Vertex_index a, typename Mesh::Vertex_index b)
  {
    return std::sqrt(CGAL::to_double(CGAL::squared_distance(S.point(a), S.point(b))));
  }

  // the ring distance from p of the vertices within `rings` rings of it, -1 beyond
  template <typename Mesh>
  static std::vector<int> ring_distances(const Mesh& S, typename Mesh::Vertex_index p, std::size_t rings)
  {
    typedef typename Mesh::Vertex_index V;
    typedef typename Mesh::Halfedge_index H;
    std::vector<int> ring(S.number_of_vertices(), -1);
    std::deque<V> queue(1, p);
    ring[std::size_t(p)] = 0;
    while(!queue.empty()) {
      const V x = queue.front();
      queue.pop_front();
      if(ring[std::size_t(x)] >= int(rings)) continue;
      for(H h : CGAL::halfedges_around_target(x, S)) {
        const V y = source(h, S);
        if(ring[std::size_t(y)] < 0) { ring[std::size_t(y)] = ring[std::size_t(x)] + 1; queue.push_back(y); }
      }
    }
    return ring;
  }

  // the fan of p, from the untagged edge p q_untagged across the faces to the other border edge:
  // its vertices placed at their polar coordinates (the angles accumulated from the triangle
  // angles), its faces done and queued for the unfolding; sets the wedge angle
  template <typename Mesh>
  void unfold_fan(const Mesh& S, typename Mesh::Vertex_index p, typename Mesh::Vertex_index q_untagged,
                  std::vector<std::array<double, 2> >& pos, std::vector<char>& placed, std::vector<char>& face_done,
                  std::deque<typename Mesh::Face_index>& queue)
  {
    typedef typename Mesh::Vertex_index V;
    typedef typename Mesh::Halfedge_index H;
    typedef typename Mesh::Face_index F;
    auto angle_at = [&](V a, V b, V c) { // angle at a in triangle abc
      const double x = edge_length(S, a, b), y = edge_length(S, a, c), z = edge_length(S, b, c);
      const double cs = (x * x + y * y - z * z) / (2 * x * y);
      return std::acos((std::max)(-1., (std::min)(1., cs)));
    };
    placed[std::size_t(p)] = 1;
    H h = halfedge(p, q_untagged, S).first; // p -> q
    bool forward = !is_border(h, S);        // walk p->q, p->r, ... through face(h)
    if(!forward) h = opposite(h, S);        // q -> p, interior
    double theta = 0;
    V cur = q_untagged;
    {
      const double r = edge_length(S, p, cur);
      pos[std::size_t(cur)] = {{r, 0}};
      placed[std::size_t(cur)] = 1;
    }
    for(std::size_t guard = 0; guard < 1000; ++guard) {
      if(is_border(h, S)) break;
      const F f = face(h, S);
      V nxt;
      H h_next;
      if(forward) { // h = p -> cur, face (p, cur, nxt)
        nxt = target(next(h, S), S);
        h_next = opposite(prev(h, S), S); // p -> nxt
      } else {      // h = cur -> p, face (cur, p, nxt)
        nxt = target(next(h, S), S);
        h_next = opposite(next(h, S), S); // nxt -> p
      }
      theta += angle_at(p, cur, nxt);
      const double r = edge_length(S, p, nxt);
      if(!placed[std::size_t(nxt)]) { pos[std::size_t(nxt)] = {{r * std::cos(theta), r * std::sin(theta)}}; placed[std::size_t(nxt)] = 1; }
      face_done[std::size_t(f)] = 1;
      queue.push_back(f);
      cur = nxt;
      h = h_next;
    }
    fit.wedge_angle = theta;
  }

  // unfold outwards, up to the faces whose third vertex is beyond the rings: a face with two
  // placed vertices gets its third on the side away from the face it was reached from
  template <typename Mesh>
  static void unfold_outwards(const Mesh& S, const std::vector<int>& ring, std::vector<std::array<double, 2> >& pos,
                              std::vector<char>& placed, std::vector<char>& face_done,
                              std::deque<typename Mesh::Face_index>& queue)
  {
    typedef typename Mesh::Vertex_index V;
    typedef typename Mesh::Halfedge_index H;
    typedef typename Mesh::Face_index F;
    while(!queue.empty()) {
      const F f = queue.front();
      queue.pop_front();
      for(H g : CGAL::halfedges_around_face(halfedge(f, S), S)) {
        const H o = opposite(g, S);
        if(is_border(o, S)) continue;
        const F f2 = face(o, S);
        if(face_done[std::size_t(f2)]) continue;
        const V a = source(g, S), b = target(g, S), c = target(next(o, S), S), c_old = target(next(g, S), S);
        if(ring[std::size_t(c)] < 0 || !placed[std::size_t(a)] || !placed[std::size_t(b)]) continue;
        face_done[std::size_t(f2)] = 1;
        if(!placed[std::size_t(c)]) {
          const double ab = edge_length(S, a, b), ac = edge_length(S, a, c), bc = edge_length(S, b, c);
          const double ex = (pos[std::size_t(b)][0] - pos[std::size_t(a)][0]) / ab,
                       ey = (pos[std::size_t(b)][1] - pos[std::size_t(a)][1]) / ab;
          const double x = (ac * ac - bc * bc + ab * ab) / (2 * ab);
          const double y = std::sqrt((std::max)(0., ac * ac - x * x));
          // side of the old third vertex
          const double ox = pos[std::size_t(c_old)][0] - pos[std::size_t(a)][0],
                       oy = pos[std::size_t(c_old)][1] - pos[std::size_t(a)][1];
          const double side = ex * oy - ey * ox;
          const double s = side > 0 ? -1. : 1.;
          pos[std::size_t(c)] = {{pos[std::size_t(a)][0] + x * ex - s * y * ey, pos[std::size_t(a)][1] + x * ey + s * y * ex}};
          placed[std::size_t(c)] = 1;
        }
        queue.push_back(f2);
      }
    }
  }

  // the exponents, the samples (the placed vertices but p) with their radius, the design
  // matrix and its pseudo-inverse
  void fit_modes(std::size_t p, const std::vector<std::array<double, 2> >& pos, const std::vector<char>& placed)
  {
    const double omega = fit.wedge_angle;
    const double pi = 3.14159265358979323846;
    for(int k = 0; k < 3; ++k) fit.exponents[std::size_t(k)] = (2 * k + 1) * pi / (2 * omega);
    for(std::size_t i = 0; i < placed.size(); ++i)
      if(placed[i] && i != p) sample.push_back(i);
    fit.number_of_samples = sample.size();
    A.resize(Eigen::Index(sample.size()), 3);
    for(std::size_t k = 0; k < sample.size(); ++k) {
      const double x = pos[sample[k]][0], y = pos[sample[k]][1];
      const double r = std::sqrt(x * x + y * y);
      double th = std::atan2(y, x);
      if(th < 0) th += 2 * pi;
      if(th > 0.5 * (omega + 2 * pi)) th -= 2 * pi; // just below the untagged side
      fit.radius = (std::max)(fit.radius, r);
      for(int c = 0; c < 3; ++c) {
        const double l = fit.exponents[std::size_t(c)];
        A(Eigen::Index(k), c) = std::pow(r, l) * std::sin(l * th);
      }
    }
    ok = sample.size() >= 3;
    if(ok) pinv = A.completeOrthogonalDecomposition().pseudoInverse();
  }
};

// The reflex corners of the cornered loops as vertices of S, with the neighbour of each along
// its untagged segment. Fails with INVALID_PARAMETER, saying why the input is outside the
// supported class.
template <typename TriangleMesh, typename Cover>
Step_outcome reflex_corners_of_cover(const Feasibility_report<TriangleMesh>& report, const Cover& cover,
                                     std::vector<std::array<std::size_t, 3> >& corners) // (p, q, boundary)
{
  corners.clear();
  const auto& S = cover.sheet();
  for(std::size_t l : cover.cornered_loops()) {
    const auto& loop = report.boundary_loops[l];
    for(std::size_t c : loop.corners) {
      if(loop.targets[c] == -2) return step_failure(Status::INVALID_PARAMETER, "a corner has n = -2 (slit): not supported");
      if(loop.targets[c] != -1) continue;
      const auto p = cover.sheet_vertex_of_input(loop.vertices[c]);
      bool found = false;
      for(const auto& seg : cover.segments()) {
        if(seg.tagged || seg.halfedges.empty() || seg.input_loop != l) continue;
        std::size_t q;
        if(seg.first_corner == c) q = std::size_t(target(seg.halfedges.front(), S));
        else if(seg.last_corner == c) q = std::size_t(source(seg.halfedges.back(), S));
        else continue;
        const int b = cover.sheet_boundary_of(p);
        if(b < 0) return step_failure(Status::INVALID_PARAMETER, "internal: a reflex corner is not on a boundary of the cover");
        corners.push_back({{std::size_t(p), q, std::size_t(b)}});
        found = true;
        break;
      }
      if(!found) return step_failure(Status::INVALID_PARAMETER, "internal: no untagged segment found at a reflex corner");
    }
  }
  return Step_outcome();
}

// For leaf_space_tree(): follows the critical level of every boundary b (see there), filling
// `on_node`, the classes of the boundaries and `cut_by`.
template <typename Mesh>
void leaf_space_levels(const Mesh& S, const std::vector<int>& fixed, const std::vector<double>& u,
                       const std::vector<double>& boundary_height, double eps, Indexed_union_find& level_classes,
                       std::vector<long>& on_node, std::vector<std::vector<std::size_t> >& cut_by)
{
  typedef typename Mesh::Vertex_index V;
  typedef typename Mesh::Face_index F;
  typedef typename Mesh::Halfedge_index H;
  const std::size_t nb = boundary_height.size();
  const std::size_t nf = S.number_of_faces() + S.number_of_removed_faces();
  auto straddles = [&](double a, double b, double h) { return (std::min)(a, b) - eps <= h && h <= (std::max)(a, b) + eps; };
  std::vector<char> seen(nf, 0);
  for(std::size_t b = 0; b < nb; ++b) {
    const double h = boundary_height[b];
    std::fill(seen.begin(), seen.end(), 0);
    std::deque<F> queue;
    for(V v : vertices(S)) {
      if(fixed[std::size_t(v)] != int(b)) continue;
      for(F f : CGAL::faces_around_target(halfedge(v, S), S))
        if(f != Mesh::null_face() && !seen[std::size_t(f)]) { seen[std::size_t(f)] = 1; queue.push_back(f); }
    }
    while(!queue.empty()) {
      const F f = queue.front();
      queue.pop_front();
      for(H g : CGAL::halfedges_around_face(halfedge(f, S), S)) {
        const std::size_t a = std::size_t(source(g, S)), c = std::size_t(target(g, S));
        if(std::abs(u[c] - h) <= eps) {
          if(fixed[c] >= 0) { if(std::abs(boundary_height[std::size_t(fixed[c])] - h) <= eps) level_classes.join(std::size_t(fixed[c]), b); }
          else if(on_node[c] < 0) on_node[c] = long(b);
          else level_classes.join(std::size_t(on_node[c]), b);
        }
        if(!straddles(u[a], u[c], h)) continue;
        {
          std::vector<std::size_t>& cb = cut_by[std::size_t(edge(g, S))];
          if(std::find(cb.begin(), cb.end(), b) == cb.end()) cb.push_back(b);
        }
        const H o = opposite(g, S);
        if(is_border(o, S)) continue;
        const F f2 = face(o, S);
        if(seen[std::size_t(f2)]) continue;
        double mn = std::numeric_limits<double>::infinity(), mx = -mn;
        for(V w : CGAL::vertices_around_face(halfedge(f2, S), S)) { mn = (std::min)(mn, u[std::size_t(w)]); mx = (std::max)(mx, u[std::size_t(w)]); }
        if(mn - eps <= h && h <= mx + eps) { seen[std::size_t(f2)] = 1; queue.push_back(f2); }
      }
    }
  }
}

// For leaf_space_tree(): the regions, the components of the vertices off the nodes over the
// edges crossing no critical level (`region`, -1 on a node), and for each the boundaries whose
// levels bound it (`region_nodes`).
template <typename Mesh>
void leaf_space_regions(const Mesh& S, const std::vector<double>& u, const std::vector<double>& boundary_height,
                        const std::vector<long>& on_node, const std::vector<std::vector<std::size_t> >& cut_by,
                        std::vector<long>& region, std::vector<std::vector<std::size_t> >& region_nodes)
{
  typedef typename Mesh::Vertex_index V;
  typedef typename Mesh::Halfedge_index H;
  for(V v0 : vertices(S)) {
    if(on_node[std::size_t(v0)] >= 0 || region[std::size_t(v0)] >= 0) continue;
    const long id = long(region_nodes.size());
    region_nodes.emplace_back();
    std::deque<V> queue(1, v0);
    region[std::size_t(v0)] = id;
    while(!queue.empty()) {
      const V v = queue.front();
      queue.pop_front();
      for(H g : CGAL::halfedges_around_target(halfedge(v, S), S)) {
        const std::size_t j = std::size_t(source(g, S));
        // the critical levels met along the edge from v: the nearest one bounds the region
        long nearest = -1;
        double best = std::numeric_limits<double>::infinity();
        auto consider = [&](std::size_t b) {
          const double d = std::abs(boundary_height[b] - u[std::size_t(v)]);
          if(d < best) { best = d; nearest = long(b); }
        };
        for(std::size_t b : cut_by[std::size_t(edge(g, S))]) consider(b);
        if(on_node[j] >= 0) consider(std::size_t(on_node[j]));
        if(nearest >= 0) region_nodes[std::size_t(id)].push_back(std::size_t(nearest));
        else if(region[j] < 0) { region[j] = id; queue.push_back(V(typename V::size_type(j))); }
      }
    }
  }
}

// For leaf_space_tree(): the edge of the tree of every region, between the two nodes it touches
// (`node(b)`: the node of boundary b's class); fails if a region touches another number of nodes,
// or two of one height.
template <typename NodeOf>
Step_outcome leaf_space_region_edges(const std::vector<std::vector<std::size_t> >& region_nodes,
                                     const std::vector<double>& boundary_height, double eps, const NodeOf& node,
                                     Metric_tree& tree, std::vector<std::size_t>& region_edge)
{
  for(std::size_t k = 0; k < region_nodes.size(); ++k) {
    std::vector<std::size_t> ends;
    for(std::size_t b : region_nodes[k]) ends.push_back(node(b));
    std::sort(ends.begin(), ends.end());
    ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
    if(ends.size() != 2 || !(std::abs(tree.node_height[ends[0]] - tree.node_height[ends[1]]) > eps)) {
      std::ostringstream msg;
      msg << "a region of the height touches " << ends.size()
          << " node(s) of distinct heights instead of two (an interior critical point, or a level crossing a single edge):";
      for(std::size_t a : ends) msg << " height " << tree.node_height[a];
      msg << " (boundary heights";
      for(double h : boundary_height) msg << ' ' << h;
      msg << ")";
      return step_failure(Status::INVALID_FOLIATION, "the leaf space of the height could not be built: " + msg.str());
    }
    region_edge[k] = tree.add_edge(ends[0], ends[1]);
  }
  return Step_outcome();
}

// For leaf_space_tree(): the edges of the regions too thin to hold a vertex: two critical levels
// crossed one after the other by a mesh edge, with no region between their nodes yet
template <typename Mesh, typename NodeOf>
void leaf_space_thin_regions(const Mesh& S, const std::vector<double>& boundary_height, double eps,
                             const std::vector<long>& on_node, const std::vector<std::vector<std::size_t> >& cut_by,
                             const NodeOf& node, Metric_tree& tree)
{
  typedef typename Mesh::Halfedge_index H;
  std::set<std::pair<std::size_t, std::size_t> > linked;
  for(std::size_t e = 0; e < tree.number_of_edges(); ++e)
    linked.insert(std::make_pair(tree.edge_nodes[e][0], tree.edge_nodes[e][1]));
  for(auto ed : edges(S)) {
    const H g = halfedge(ed, S);
    const std::size_t a = std::size_t(source(g, S)), c = std::size_t(target(g, S));
    std::vector<std::pair<double, std::size_t> > crossings; // (height, node) along the edge
    for(std::size_t b : cut_by[std::size_t(ed)]) crossings.emplace_back(boundary_height[b], node(b));
    if(on_node[a] >= 0) crossings.emplace_back(boundary_height[std::size_t(on_node[a])], node(std::size_t(on_node[a])));
    if(on_node[c] >= 0) crossings.emplace_back(boundary_height[std::size_t(on_node[c])], node(std::size_t(on_node[c])));
    std::sort(crossings.begin(), crossings.end());
    crossings.erase(std::unique(crossings.begin(), crossings.end()), crossings.end());
    for(std::size_t k = 0; k + 1 < crossings.size(); ++k) {
      const std::size_t x = crossings[k].second, y = crossings[k + 1].second;
      if(x == y || !(crossings[k + 1].first - crossings[k].first > eps)) continue;
      const std::pair<std::size_t, std::size_t> key = tree.node_height[x] < tree.node_height[y] ? std::make_pair(x, y) : std::make_pair(y, x);
      if(linked.insert(key).second) tree.add_edge(key.first, key.second);
    }
  }
}

// The leaf space of the height u on S, for a height whose critical levels are the boundary
// levels only (no interior critical point). For every boundary b, the component of the level
// set {u = h_b} through b is followed across the triangles it passes through (a flood over
// the triangles straddling h_b, from those incident to b): the vertices on it join b's node,
// boundaries it reaches (same height) join b's node too, and the mesh edges crossing it are
// cut. The components of the remaining vertices over the uncut edges are the regions; each
// must touch exactly two nodes (through a neighbour on a node, or a cut edge), and is the
// edge of the tree between them. A level crossing not connected to a boundary of that
// height is a regular level and cuts nothing.
template <typename Mesh>
Step_outcome leaf_space_tree(const Mesh& S, const std::vector<int>& fixed, const std::vector<double>& u,
                             const std::vector<double>& boundary_height, Metric_tree& tree, std::vector<Tree_point>& map,
                             Tree_harmonic_map_report& r)
{
  const std::size_t nv = S.number_of_vertices(), nb = boundary_height.size();
  const std::size_t ne = S.number_of_edges() + S.number_of_removed_edges();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for(double h : boundary_height) { lo = (std::min)(lo, h); hi = (std::max)(hi, h); }
  const double eps = 1e-9 * (hi > lo ? hi - lo : 1.);
  // classes of boundaries joined by a critical level; a class's node takes the height of its
  // representative, which join() keeps as the set joined to (the heights within a class
  // differ by up to eps, so the choice shows in the tree)
  Indexed_union_find level_classes(nb);
  std::vector<long> on_node(nv, -1); // the boundary whose node a vertex sits on
  for(std::size_t i = 0; i < nv; ++i)
    if(fixed[i] >= 0) on_node[i] = fixed[i];
  std::vector<std::vector<std::size_t> > cut_by(ne); // the boundaries whose critical level crosses the edge
  leaf_space_levels(S, fixed, u, boundary_height, eps, level_classes, on_node, cut_by);
  std::vector<long> region(nv, -1);
  std::vector<std::vector<std::size_t> > region_nodes;
  leaf_space_regions(S, u, boundary_height, on_node, cut_by, region, region_nodes);
  // the tree: one node per class of boundaries, one edge per region
  tree = Metric_tree();
  std::vector<std::size_t> node_of(nb, std::size_t(-1));
  auto node = [&](std::size_t b) {
    const std::size_t root = level_classes.find(b);
    if(node_of[root] == std::size_t(-1)) node_of[root] = tree.add_node(boundary_height[root]);
    return node_of[root];
  };
  std::vector<std::size_t> region_edge(region_nodes.size());
  const Step_outcome edges_built = leaf_space_region_edges(region_nodes, boundary_height, eps, node, tree, region_edge);
  if(!edges_built.ok()) return edges_built;
  leaf_space_thin_regions(S, boundary_height, eps, on_node, cut_by, node, tree);
  tree.boundary_node.resize(nb);
  for(std::size_t b = 0; b < nb; ++b) tree.boundary_node[b] = node(b);
  tree.partner.resize(nb);
  std::iota(tree.partner.begin(), tree.partner.end(), 0);
  // the map
  map.assign(nv, Tree_point());
  r.number_of_unresolved_vertices = 0;
  for(std::size_t i = 0; i < nv; ++i) {
    if(on_node[i] >= 0) { map[i] = tree.point_at_node(node(std::size_t(on_node[i]))); continue; }
    const std::size_t e = region_edge[std::size_t(region[i])];
    const double h0 = tree.node_height[tree.edge_nodes[e][0]], len = tree.edge_length(e);
    if(u[i] < h0 - eps || u[i] > h0 + len + eps) ++r.number_of_unresolved_vertices;
    map[i].edge = e;
    map[i].t = (std::max)(0., (std::min)(len, u[i] - h0));
  }
  return Step_outcome();
}

// The sorted distinct heights of the boundaries.
inline std::vector<double> distinct_levels(const std::vector<double>& h)
{
  std::vector<double> levels(h);
  std::sort(levels.begin(), levels.end());
  const double range = levels.empty() ? 0. : levels.back() - levels.front();
  const double eps = 1e-12 * (range > 0 ? range : 1.);
  levels.erase(std::unique(levels.begin(), levels.end(), [eps](double a, double b) { return std::abs(a - b) <= eps; }),
               levels.end());
  return levels;
}

// `true` iff the cover has a boundary that is a corner-free loop (a hole's copy on one sheet,
// swapped with its partner), which the height method cannot describe.
template <typename Cover>
bool has_corner_free_loops(const Cover& cover)
{
  for(const auto& b : cover.boundaries())
    if(b.kind == Cover::Boundary_kind::CORNER_FREE_LOOP) return true;
  return false;
}

// Checks that the cover is in the class handled here: every boundary swap-invariant (no
// corner-free loop), so the sheet swap acts trivially on the tree. Fails with INVALID_PARAMETER.
template <typename Cover>
Step_outcome check_tree_cover(const Cover& cover)
{
  if(cover.status() != Status::OK)
    return step_failure(Status::INVALID_PARAMETER, "the partial double cover is not usable: " + cover.message());
  if(has_corner_free_loops(cover))
    return step_failure(Status::INVALID_PARAMETER,
                        "the cover has corner-free loops (holes): their two copies need partnered legs, see "
                        "compute_reflex_corner_foliation_with_holes()");
  return Step_outcome();
}

// u on S for the boundary heights of `target`, its leaf-space tree, and the map into `target`.
template <typename Cover>
Tree_harmonic_map_report one_sheet_tree_map(const Cover& cover, Sheet_height_problem& H,
                                            const std::vector<double>& heights, std::vector<double>& u,
                                            Metric_tree& tree, std::vector<Tree_point>& map)
{
  Tree_harmonic_map_report r;
  r.boundary_heights = heights;
  const auto t0 = std::chrono::steady_clock::now();
  if(!H.solve(heights, u)) {
    r.status = Status::SOLVER_FAILED;
    r.message = "the back substitution failed";
    return r;
  }
  r.time_solves += seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  const std::vector<double> levels = distinct_levels(heights);
  if(levels.size() < 2) {
    r.status = Status::INVALID_PARAMETER;
    r.message = "every boundary has the same height: the map is constant";
    return r;
  }
  const Step_outcome leaves = leaf_space_tree(cover.sheet(), H.fixed, u, heights, tree, map, r);
  r.time_tree = seconds_since(t1);
  if(!leaves.ok()) {
    r.status = leaves.status;
    r.message = leaves.message;
    return r;
  }
  r.energy = H.energy(u);
  for(const Weighted_edge& e : H.edges)
    if(e.w > 0) r.lift_defect = (std::max)(r.lift_defect, tree.distance(map[e.i], map[e.j]) - std::abs(u[e.i] - u[e.j]));
  // the leaf space of a height on a cover of genus g has g independent cycles
  if(!tree.is_connected() || tree.number_of_cycles() + 1 != cover.cornered_loops().size()) {
    r.status = Status::INVALID_FOLIATION;
    std::ostringstream m;
    m << "the leaf space of the height is not a connected graph with " << cover.cornered_loops().size() - 1
      << " cycle(s) (the genus of the cover): " << tree.describe();
    r.message = m.str();
    return r;
  }
  r.status = Status::OK;
  std::ostringstream msg;
  msg << "tree map: " << tree.describe() << "; energy " << r.energy;
  r.message = msg.str();
  tree.message = r.message;
  return r;
}

// For reflex_corner_heights(): the charts at the reflex corners and the condition matrix C
// (R x N, zero on input): C_pj is the coefficient c1 at corner p of the harmonic measure phi_j.
// Returns false with r's status and message if a corner has too few vertices for the fit.
template <typename Cover>
bool reflex_condition_matrix(const Cover& cover, const std::vector<std::array<std::size_t, 3> >& corners,
                             const std::vector<std::vector<double> >& phi, std::size_t rings,
                             std::vector<Reflex_corner_chart>& charts, Eigen::MatrixXd& C, Tree_harmonic_map_report& r)
{
  typedef typename Cover::Vertex Vertex;
  const std::size_t N = phi.size(), R = corners.size();
  charts.assign(R, Reflex_corner_chart());
  for(std::size_t p = 0; p < R; ++p) {
    charts[p].build(cover.sheet(), Vertex(typename Vertex::size_type(corners[p][0])),
                    Vertex(typename Vertex::size_type(corners[p][1])), rings);
    charts[p].fit.boundary = corners[p][2];
    if(!charts[p].ok) { r.status = Status::INVALID_PARAMETER; r.message = "too few vertices around a reflex corner for the fit"; return false; }
    for(std::size_t j = 0; j < N; ++j) C(Eigen::Index(p), Eigen::Index(j)) = charts[p].coefficients(phi[j])[0];
  }
  return true;
}

// For reflex_corner_heights(): the groups of the heights h, sorted, that agree to `level_tol`
// times their range, numbered in the order of their first boundary.
inline std::vector<std::size_t> reflex_level_groups(const std::vector<double>& h, double level_tol)
{
  const std::size_t N = h.size();
  const double hmin = *std::min_element(h.begin(), h.end()), hmax = *std::max_element(h.begin(), h.end());
  const double tol = level_tol * (hmax - hmin);
  std::vector<std::size_t> order(N);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&h](std::size_t a, std::size_t b) { return h[a] < h[b]; });
  std::vector<std::size_t> new_group(N);
  std::size_t g = 0;
  for(std::size_t k = 0; k < N; ++k) {
    if(k > 0 && h[order[k]] - h[order[k - 1]] > tol) ++g;
    new_group[order[k]] = g;
  }
  // canonical numbering: by first boundary
  std::vector<std::size_t> renum(N, std::size_t(-1));
  std::size_t next = 0;
  for(std::size_t j = 0; j < N; ++j) {
    if(renum[new_group[j]] == std::size_t(-1)) renum[new_group[j]] = next++;
    new_group[j] = renum[new_group[j]];
  }
  return new_group;
}

// For reflex_corner_heights(): solves C G y = 0 on the complement of the constants, G the
// grouping (boundary -> group), regrouping until the grouping is stable (at most 8 passes);
// `group` and the heights `h = G y` of the N boundaries. Returns false with r's status and
// message if all boundaries fall in one group.
inline bool reflex_null_heights(const Eigen::MatrixXd& C, double level_tol, std::vector<std::size_t>& group,
                                std::vector<double>& h, Tree_harmonic_map_report& r)
{
  const std::size_t N = std::size_t(C.cols()), R = std::size_t(C.rows());
  group.resize(N);
  std::iota(group.begin(), group.end(), 0);
  h.assign(N, 0.);
  for(int pass = 0; pass < 8; ++pass) {
    const std::size_t ng = *std::max_element(group.begin(), group.end()) + 1;
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(Eigen::Index(N), Eigen::Index(ng));
    for(std::size_t j = 0; j < N; ++j) G(Eigen::Index(j), Eigen::Index(group[j])) = 1;
    if(ng < 2) { r.status = Status::INVALID_PARAMETER; r.message = "all boundaries at one level"; return false; }
    // orthonormal basis of the vectors y of R^ng with G y orthogonal to the constant vector of R^N
    Eigen::VectorXd w = G.transpose() * Eigen::VectorXd::Ones(Eigen::Index(N)); // group sizes
    Eigen::MatrixXd M = Eigen::MatrixXd::Identity(Eigen::Index(ng), Eigen::Index(ng));
    M.col(0) = w;
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(M);
    Eigen::MatrixXd Qfull = qr.householderQ();
    Eigen::MatrixXd Q = Qfull.rightCols(Eigen::Index(ng - 1)); // orthogonal to w
    Eigen::VectorXd y;
    if(R == 0) y = Q.col(0);
    else {
      Eigen::MatrixXd CQ = C * G * Q;
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(CQ, Eigen::ComputeFullV);
      y = Q * svd.matrixV().col(svd.matrixV().cols() - 1);
      r.condition_singular_values.assign(svd.singularValues().data(),
                                         svd.singularValues().data() + svd.singularValues().size());
    }
    Eigen::VectorXd hv = G * y;
    for(std::size_t j = 0; j < N; ++j) h[j] = hv[Eigen::Index(j)];
    std::vector<std::size_t> new_group = reflex_level_groups(h, level_tol);
    // grouped heights must be exactly equal in the end: repeat if the grouping changed
    bool same = true;
    for(std::size_t a = 0; a < N && same; ++a)
      for(std::size_t b = 0; b < N && same; ++b) same = (group[a] == group[b]) == (new_group[a] == new_group[b]);
    group = new_group;
    if(same) break;
  }
  return true;
}

// For reflex_corner_heights(): the sign, translation and scale of the heights h of the N
// boundaries with Dirichlet data (`phi` their harmonic measures), then every group snapped to
// one height. Returns false with r's status and message if the height is constant.
template <typename Cover>
bool reflex_normalise_heights(const Cover& cover, const Sheet_height_problem& H,
                              const std::vector<std::vector<double> >& phi, const std::vector<std::size_t>& group,
                              std::vector<double>& h, Tree_harmonic_map_report& r)
{
  const std::size_t N = h.size();
  const double mean = std::accumulate(h.begin(), h.end(), 0.) / double(N);
  if(h[0] > mean) for(double& x : h) x = -x;
  const double hmin = *std::min_element(h.begin(), h.end());
  for(double& x : h) x -= hmin;
  std::vector<double> u(H.n, 0.); // for the scale only
  for(std::size_t j = 0; j < N; ++j)
    for(std::size_t i = 0; i < H.n; ++i) u[i] += h[j] * phi[j][i];
  double area = 0;
  {
    const auto& S = cover.sheet();
    for(auto f : faces(S)) {
      const auto hf = halfedge(f, S);
      area += std::sqrt(CGAL::to_double(CGAL::squared_area(S.point(source(hf, S)), S.point(target(hf, S)),
                                                           S.point(target(next(hf, S), S)))));
    }
  }
  const double E = H.energy(u);
  if(!(E > 0)) { r.status = Status::INVALID_PARAMETER; r.message = "the chosen height is constant"; return false; }
  const double scale = std::sqrt(area / E);
  for(double& x : h) x *= scale;
  // snap the groups to one height
  {
    std::vector<double> sum(N, 0.), cnt(N, 0.);
    for(std::size_t j = 0; j < N; ++j) { sum[group[j]] += h[j]; cnt[group[j]] += 1; }
    for(std::size_t j = 0; j < N; ++j) h[j] = sum[group[j]] / cnt[group[j]];
  }
  return true;
}

// For reflex_corner_heights(), the "before" value: the largest |c1| at the reflex corners for
// equally spaced heights in the order of the heights h (of the columns of C), same range.
inline double reflex_initial_max_abs_c1(const Eigen::MatrixXd& C, const std::vector<double>& h)
{
  const std::size_t N = h.size(), R = std::size_t(C.rows());
  const std::vector<double> levels = distinct_levels(h);
  std::vector<double> h0(N);
  for(std::size_t j = 0; j < N; ++j) {
    const std::size_t k = std::size_t(std::lower_bound(levels.begin(), levels.end(), h[j] - 1e-12 * levels.back()) - levels.begin());
    h0[j] = levels.size() > 1 ? levels.back() * double(k) / double(levels.size() - 1) : 0.;
  }
  double max_abs_c1 = 0;
  for(std::size_t p = 0; p < R; ++p) {
    double c = 0;
    for(std::size_t j = 0; j < N; ++j) c += C(Eigen::Index(p), Eigen::Index(j)) * h0[j];
    max_abs_c1 = (std::max)(max_abs_c1, std::abs(c));
  }
  return max_abs_c1;
}

// The boundary heights of compute_reflex_corner_foliation() (see there), for the boundaries of
// the cover not marked in `neumann`; the marked ones (corner-free loops) are left free in `H`
// and get height 0. Fills `H`, the reflex corners and their charts, `heights` (one per boundary
// of the cover) and, in `r`, the timings, the singular values of the reduced conditions and the
// "before" c1. Returns false with r's status and message on failure.
template <typename TriangleMesh, typename Cover, typename NamedParameters>
bool reflex_corner_heights(const Feasibility_report<TriangleMesh>& report, const Cover& cover, const NamedParameters& np,
                           const std::vector<char>& neumann, std::chrono::steady_clock::time_point t0,
                           Sheet_height_problem& H, std::vector<std::array<std::size_t, 3> >& corners,
                           std::vector<Reflex_corner_chart>& charts, std::vector<double>& heights,
                           Tree_harmonic_map_report& r)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const std::size_t rings = choose_parameter(get_parameter(np, fqm_np::reflex_fit_rings), std::size_t(3));
  const double level_tol = choose_parameter(get_parameter(np, fqm_np::reflex_level_tolerance), 1e-3);
  const Step_outcome found = reflex_corners_of_cover(report, cover, corners);
  if(!found.ok()) { r.status = found.status; r.message = found.message; return false; }
  std::vector<std::size_t> active;
  for(std::size_t b = 0; b < cover.number_of_boundaries(); ++b)
    if(b >= neumann.size() || !neumann[b]) active.push_back(b);
  const std::size_t N = active.size(), R = corners.size();
  if(N < 2) { r.message = "the cover has fewer than two boundaries with Dirichlet data"; return false; }

  H.build(cover, np, neumann);
  r.time_laplacian = seconds_since(t0);
  if(!H.ok) { r.status = Status::SOLVER_FAILED; r.message = "the factorisation of the sheet Laplacian failed"; return false; }

  // basis solutions, one back substitution each
  auto t1 = std::chrono::steady_clock::now();
  std::vector<std::vector<double> > phi(N);
  for(std::size_t j = 0; j < N; ++j) {
    std::vector<double> e(cover.number_of_boundaries(), 0.);
    e[active[j]] = 1;
    if(!H.solve(e, phi[j])) { r.status = Status::SOLVER_FAILED; r.message = "a back substitution failed"; return false; }
  }
  r.time_solves = seconds_since(t1);

  t1 = std::chrono::steady_clock::now();
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(Eigen::Index(R), Eigen::Index(N));
  if(!reflex_condition_matrix(cover, corners, phi, rings, charts, C, r)) return false;
  r.time_fits = seconds_since(t1);

  std::vector<std::size_t> group;
  std::vector<double> h;
  if(!reflex_null_heights(C, level_tol, group, h, r)) return false;
  if(!reflex_normalise_heights(cover, H, phi, group, h, r)) return false;
  r.initial_max_abs_c1 = reflex_initial_max_abs_c1(C, h);

  std::vector<double> h_all(cover.number_of_boundaries(), 0.);
  for(std::size_t j = 0; j < N; ++j) h_all[active[j]] = h[j];
  heights.swap(h_all);
  return true;
}

} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief estimates the singular coefficients of a function `u` on the sheet `S = cover.sheet()`
  at every reflex corner of the cornered loop (see `Reflex_corner_fit`).

  The local polar coordinates are obtained by unfolding the triangles within
  `reflex_fit_rings` rings of the corner into the plane, from the untagged segment (at angle
  `0`) across the fan of the corner (angles accumulated from the triangle angles) and then face
  by face from the edge lengths: exact on developable surfaces, a second-order approximation on
  curved ones. The fit is unweighted least squares on the three modes.

  \param report the feasibility analysis the cover was built from
  \param cover the partial double cover
  \param u the function, indexed by the vertices of `cover.sheet()`
  \param np optional named parameters: `reflex_fit_rings` (`std::size_t`, default `3`)
  \return one fit per reflex corner, in the order of the cornered loop; empty if the loop has a
     slit corner (`n = -2`)
*/
template <typename TriangleMesh, typename GeomTraits, typename NamedParameters = parameters::Default_named_parameters>
std::vector<Reflex_corner_fit> estimate_reflex_corner_coefficients(const Feasibility_report<TriangleMesh>& report,
                                                                   const Partial_double_cover<TriangleMesh, GeomTraits>& cover,
                                                                   const std::vector<double>& u,
                                                                   const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename Partial_double_cover<TriangleMesh, GeomTraits>::Vertex Vertex;
  const std::size_t rings = choose_parameter(get_parameter(np, fqm_np::reflex_fit_rings), std::size_t(3));
  std::vector<std::array<std::size_t, 3> > corners;
  std::vector<Reflex_corner_fit> out;
  if(!internal::reflex_corners_of_cover(report, cover, corners).ok()) return out;
  for(const auto& c : corners) {
    internal::Reflex_corner_chart chart;
    chart.build(cover.sheet(), Vertex(typename Vertex::size_type(c[0])), Vertex(typename Vertex::size_type(c[1])), rings);
    chart.fit.boundary = c[2];
    out.push_back(chart.evaluate(u));
  }
  return out;
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief computes the harmonic map of the one-sheet problem of `cover` into the metric tree
  `target`, whose boundary `i` sits at node `target.boundary_node[i]` of height `h_i`.

  The sheet swap acts trivially on such a tree (the cover must have no corner-free loop: every
  boundary is an untagged segment, swap-invariant), and the height function `h` of the tree is
  `1`-Lipschitz, so for any map `psi` into the tree with the boundary data, `h o psi` is a
  scalar function with the same Dirichlet data and at most the same energy. Hence if the scalar
  harmonic function `u` (Dirichlet `h_i` on boundary `i`, Neumann on the tagged segments; the
  intrinsic Delaunay Laplacian of `S`) lifts to the tree, i.e. the tree is the leaf space of `u`,
  the lift is the harmonic map. This function solves for `u` (one factorisation, one back
  substitution), builds the leaf space of `u` and checks that it is `target`
  (`same_metric_tree()`); the map then is the lift. The leaf space assumes that the critical
  levels of `u` are the boundary levels (no interior critical point, true without interior
  zeros): for each boundary `b` the component of the level set `u = h_b` through `b` is
  followed across the triangles it passes through; it forms `b`'s node with the vertices on it
  and the boundaries of the same height it reaches, and cuts the mesh edges it crosses. The
  components of the other vertices over the uncut edges are the edges of the tree, each
  between the two nodes it touches (through an edge, the nearest critical level crossed);
  two critical levels crossed one after the other by a mesh edge with no region between them
  are joined by an edge without vertices (a cylinder thinner than the mesh).

  \param report the feasibility analysis the cover was built from
  \param cover the partial double cover, without corner-free loops
  \param target the tree
  \param out receives the map: `out[s]` for the vertex `s` of `cover.sheet()`, a point of the leaf space
     tree, which is `target` up to the numbering of nodes and edges (returned in `leaf_space`)
  \param leaf_space receives the leaf-space tree of `u`
  \return the report; `Status::INVALID_FOLIATION` if the leaf space is not `target`
*/
template <typename TriangleMesh, typename GeomTraits, typename NamedParameters = parameters::Default_named_parameters>
Tree_harmonic_map_report compute_one_sheet_tree_harmonic_map(const Feasibility_report<TriangleMesh>& report,
                                                             const Partial_double_cover<TriangleMesh, GeomTraits>& cover,
                                                             const Metric_tree& target, std::vector<Tree_point>& out,
                                                             Metric_tree& leaf_space,
                                                             const NamedParameters& np = parameters::default_values())
{
  const auto t0 = std::chrono::steady_clock::now();
  Tree_harmonic_map_report r;
  const internal::Step_outcome usable = internal::check_tree_cover(cover);
  if(!usable.ok()) { r.status = usable.status; r.message = usable.message; return r; }
  if(target.boundary_node.size() != cover.number_of_boundaries()) {
    r.message = "the tree does not have one boundary node per boundary of the cover";
    return r;
  }
  std::vector<double> heights(cover.number_of_boundaries());
  for(std::size_t i = 0; i < heights.size(); ++i) heights[i] = target.node_height[target.boundary_node[i]];
  internal::Sheet_height_problem H;
  H.build(cover, np);
  r.time_laplacian = internal::seconds_since(t0);
  if(!H.ok) { r.status = Status::SOLVER_FAILED; r.message = "the factorisation of the sheet Laplacian failed"; return r; }
  std::vector<double> u;
  Tree_harmonic_map_report m = internal::one_sheet_tree_map(cover, H, heights, u, leaf_space, out);
  m.time_laplacian = r.time_laplacian;
  m.factorizations = H.factorizations;
  m.solves = H.solves;
  m.corners = estimate_reflex_corner_coefficients(report, cover, u, np);
  m.max_abs_c1 = 0;
  for(const auto& c : m.corners) m.max_abs_c1 = (std::max)(m.max_abs_c1, std::abs(c.coefficients[0]));
  if(m.ok() && !same_metric_tree(leaf_space, target, 1e-6)) {
    m.status = Status::INVALID_FOLIATION;
    m.message = "the leaf space of the height is not the target tree (the map would need a fold): leaf space " +
                leaf_space.describe() + "; target " + target.describe();
  }
  m.time_total = internal::seconds_since(t0);
  return m;
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief chooses the metric tree of a surface with one cornered loop, reflex corners and no
  corner-free loop, and computes the harmonic map of the one-sheet problem into it (step 4 and 5
  beyond the star).

  <b>Construction.</b> Let `phi_j` be the harmonic measure of boundary `j` of the cover on the
  sheet (Dirichlet `1` on boundary `j`, `0` on the others, Neumann on the tagged segments): one
  factorisation, one back substitution per boundary. For heights `h` of the boundaries the
  height is `u = sum_j h_j phi_j`, linear in `h`, and so is its coefficient `c1(p)` at each
  reflex corner `p` (`estimate_reflex_corner_coefficients()`): `c1(p) = sum_j C_pj h_j`. Constant
  heights give `c1 = 0`, so the conditions `C h = 0` are solved on the complement of the
  constants: `h` is the right singular vector of smallest singular value of `C` restricted to
  that complement. Boundaries whose heights agree to `reflex_level_tolerance` times the height range
  are then grouped (they share a node of the tree: the two reflex segments of a T, the tops of
  the arms of a U are not grouped, their nodes differ by the leaf-space construction only if
  their regions differ) and the conditions are solved again with one unknown per group, until
  the grouping is stable. The sign of `h` is chosen so that boundary `0` lies at or below the
  mean height, the heights are translated to start at `0`, and scaled so that the Dirichlet
  energy of `u` equals the area of the surface (mean squared gradient `1`: on a flat rectilinear
  domain the heights are the segments' coordinates). The tree is the leaf space of `u`
  (`compute_one_sheet_tree_harmonic_map()`): its leaves are the boundaries without a reflex
  corner, its internal nodes carry the pinned boundaries.

  \param report the feasibility analysis (with `allow_concave_corners(true)`)
  \param cover the partial double cover
  \param tree receives the tree
  \param out receives the map on the vertices of `cover.sheet()`
  \param np optional named parameters: `reflex_fit_rings` (`std::size_t`, default `3`),
    `reflex_level_tolerance` (`double`, default `1e-3`)
  \return the report, with the heights, the fits before (equally spaced heights in the order of the
    chosen ones) and after, and the singular values of the reduced conditions
*/
template <typename TriangleMesh, typename GeomTraits, typename NamedParameters = parameters::Default_named_parameters>
Tree_harmonic_map_report compute_reflex_corner_foliation(const Feasibility_report<TriangleMesh>& report,
                                                         const Partial_double_cover<TriangleMesh, GeomTraits>& cover,
                                                         Metric_tree& tree, std::vector<Tree_point>& out,
                                                         const NamedParameters& np = parameters::default_values())
{
  const auto t0 = std::chrono::steady_clock::now();
  Tree_harmonic_map_report r;
  const internal::Step_outcome usable = internal::check_tree_cover(cover);
  if(!usable.ok()) { r.status = usable.status; r.message = usable.message; return r; }
  std::vector<std::array<std::size_t, 3> > corners;
  internal::Sheet_height_problem H;
  std::vector<internal::Reflex_corner_chart> charts;
  std::vector<double> h, u;
  if(!internal::reflex_corner_heights(report, cover, np, std::vector<char>(), t0, H, corners, charts, h, r)) return r;
  const std::size_t R = corners.size();

  Tree_harmonic_map_report m = internal::one_sheet_tree_map(cover, H, h, u, tree, out);
  m.time_laplacian = r.time_laplacian;
  m.time_solves += r.time_solves;
  m.time_fits = r.time_fits;
  m.factorizations = H.factorizations;
  m.solves = H.solves;
  m.initial_max_abs_c1 = r.initial_max_abs_c1;
  m.condition_singular_values = r.condition_singular_values;
  m.max_abs_c1 = 0;
  for(std::size_t p = 0; p < R; ++p) {
    m.corners.push_back(charts[p].evaluate(u));
    m.max_abs_c1 = (std::max)(m.max_abs_c1, std::abs(m.corners.back().coefficients[0]));
  }
  if(m.ok()) {
    for(std::size_t p = 0; p < R; ++p)
      if(!tree.is_pinned(corners[p][2])) {
        m.status = Status::INVALID_FOLIATION;
        m.message = "the boundary of a reflex corner is not at an internal node of the tree: " + tree.describe();
        break;
      }
  }
  if(m.ok()) {
    std::ostringstream msg;
    msg << "reflex-corner " << (tree.is_tree() ? "tree: " : "graph: ") << tree.describe() << "; max |c1| " << m.max_abs_c1
        << " (equally spaced heights: " << m.initial_max_abs_c1 << "); energy " << m.energy;
    m.message = msg.str();
    tree.message = m.message;
  }
  m.time_total = internal::seconds_since(t0);
  return m;
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the harmonic map on the partial double cover `D = cover.mesh()` into the tree of the
  one-sheet problem: the sheet swap acts trivially on the tree, so the map of a vertex `d` of
  `D` is the one-sheet map of `cover.sheet_vertex(d)`.

  With `solve_on_one_sheet(false)` the height is solved on `D` itself (Dirichlet `h_i` on
  boundary `i` of `D`, the Laplacian of `D` being the mirror of the sheet's), as an independent
  check: the result is then swap-symmetric and its energy twice the one-sheet energy.

  \param cover the partial double cover
  \param tree a tree returned by `compute_reflex_corner_foliation()` or `compute_one_sheet_tree_harmonic_map()`
  \param sheet_map the one-sheet map returned with it
  \param out receives the map, indexed by the vertices of `D`
  \param heights receives the height on `D`
  \param np optional named parameter `solve_on_one_sheet` (default `true`)
  \return the report; its energy is the energy on `D`
*/
template <typename TriangleMesh, typename GeomTraits, typename NamedParameters = parameters::Default_named_parameters>
Tree_harmonic_map_report compute_cover_tree_harmonic_map(const Partial_double_cover<TriangleMesh, GeomTraits>& cover,
                                                         const Metric_tree& tree, const std::vector<Tree_point>& sheet_map,
                                                         std::vector<Tree_point>& out, std::vector<double>& heights,
                                                         const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename Partial_double_cover<TriangleMesh, GeomTraits>::Vertex Vertex;
  const auto t0 = std::chrono::steady_clock::now();
  Tree_harmonic_map_report r;
  const internal::Step_outcome usable = internal::check_tree_cover(cover);
  if(!usable.ok()) { r.status = usable.status; r.message = usable.message; return r; }
  const auto& D = cover.mesh();
  const std::size_t n = D.number_of_vertices();
  const bool one_sheet = choose_parameter(get_parameter(np, fqm_np::solve_on_one_sheet), true);
  std::vector<double> bh(cover.number_of_boundaries());
  for(std::size_t i = 0; i < bh.size(); ++i) bh[i] = tree.node_height[tree.boundary_node[i]];
  r.boundary_heights = bh;
  out.assign(n, Tree_point());
  heights.assign(n, 0.);
  // the mirrored Laplacian of D (used for the energy either way)
  std::size_t flips = 0;
  std::vector<internal::Weighted_edge> sedges = internal::sheet_weights(cover, np, flips);
  std::vector<internal::Weighted_edge> dedges;
  for(const internal::Weighted_edge& e : sedges)
    for(int k = 0; k < 2; ++k)
      dedges.push_back(internal::Weighted_edge{std::size_t(cover.cover_vertex(Vertex(typename Vertex::size_type(e.i)), k)),
                                               std::size_t(cover.cover_vertex(Vertex(typename Vertex::size_type(e.j)), k)),
                                               (std::max)(0., e.w), false});
  if(one_sheet) {
    for(Vertex d : vertices(D)) {
      out[std::size_t(d)] = sheet_map[std::size_t(cover.sheet_vertex(d))];
      heights[std::size_t(d)] = tree.height(out[std::size_t(d)]);
    }
  } else {
    std::vector<long> unknown(n, -1);
    long m = 0;
    for(Vertex d : vertices(D))
      if(cover.boundary_of(d) < 0) unknown[std::size_t(d)] = m++;
      else heights[std::size_t(d)] = bh[std::size_t(cover.boundary_of(d))];
    std::vector<Eigen::Triplet<double> > trip;
    Eigen::VectorXd b = Eigen::VectorXd::Zero(m);
    for(const internal::Weighted_edge& e : dedges) {
      const long a = unknown[e.i], c = unknown[e.j];
      if(a >= 0) trip.emplace_back(a, a, e.w);
      if(c >= 0) trip.emplace_back(c, c, e.w);
      if(a >= 0 && c >= 0) { trip.emplace_back(a, c, -e.w); trip.emplace_back(c, a, -e.w); }
      if(a >= 0 && c < 0) b[a] += e.w * heights[e.j];
      if(c >= 0 && a < 0) b[c] += e.w * heights[e.i];
    }
    Eigen::SparseMatrix<double> A(m, m);
    A.setFromTriplets(trip.begin(), trip.end());
    for(long c = 0; c < m; ++c)
      if(!(A.coeff(c, c) > 0)) A.coeffRef(c, c) = 1;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > solver(A);
    r.factorizations = 1;
    r.solves = 1;
    if(solver.info() != Eigen::Success) { r.status = Status::SOLVER_FAILED; r.message = "the factorisation on D failed"; return r; }
    const Eigen::VectorXd x = solver.solve(b);
    for(Vertex d : vertices(D))
      if(unknown[std::size_t(d)] >= 0) heights[std::size_t(d)] = x[unknown[std::size_t(d)]];
    // the tree point: the one-sheet point's edge, at the height found on D
    for(Vertex d : vertices(D)) {
      Tree_point p = sheet_map[std::size_t(cover.sheet_vertex(d))];
      p.t = (std::max)(0., (std::min)(tree.edge_length(p.edge), heights[std::size_t(d)] - tree.node_height[tree.edge_nodes[p.edge][0]]));
      out[std::size_t(d)] = p;
    }
  }
  r.energy = 0;
  for(const internal::Weighted_edge& e : dedges) {
    const double dd = tree.distance(out[e.i], out[e.j]);
    r.energy += e.w * dd * dd;
  }
  r.status = Status::OK;
  r.message = one_sheet ? "cover map copied from the one-sheet map" : "cover map solved on D";
  r.time_total = internal::seconds_since(t0);
  return r;
}


namespace internal {

// compute_reflex_corner_foliation_with_holes(), one member per step of its documentation. Each
// step returns false with the report's status and message set when the input is outside the
// class or a solve fails; the steps run in order, each on what the previous ones computed.
template <typename TriangleMesh, typename GeomTraits, typename NamedParameters>
class Reflex_holes_foliation
{
  typedef Partial_double_cover<TriangleMesh, GeomTraits> Cover;
  typedef typename Cover::Vertex Vertex;

public:
  Reflex_holes_foliation(const Feasibility_report<TriangleMesh>& report, const Cover& cover, const NamedParameters& np,
                         std::chrono::steady_clock::time_point t0, Tree_harmonic_map_report& r)
    : report_(report), cover_(cover), np_(np), t0_(t0), r_(r)
  {}

  // The cover, `hole_leg_length`, and which boundaries are the holes' copies.
  bool check_input()
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    if(cover_.status() != Status::OK) { r_.message = "the partial double cover is not usable: " + cover_.message(); return false; }
    leg_factor_ = choose_parameter(get_parameter(np_, fqm_np::hole_leg_length), 0.5);
    if(!(leg_factor_ > 0) || !(leg_factor_ < 1e3)) { r_.message = "hole_leg_length must be in (0, 1000)"; return false; }
    N_ = cover_.number_of_boundaries();
    hole_.assign(N_, 0);
    if(!has_corner_free_loops(cover_)) { r_.message = "the cover has no corner-free loop"; return false; }
    for(std::size_t b = 0; b < N_; ++b) hole_[b] = cover_.boundaries()[b].kind == Cover::Boundary_kind::CORNER_FREE_LOOP;
    return true;
  }

  // (1) The cornered loop's heights, the holes free, and the first height on the sheet.
  bool first_heights()
  {
    if(!reflex_corner_heights(report_, cover_, np_, hole_, t0_, H0_, corners_, charts_, h_, r_)) return false;
    R_ = corners_.size();
    if(R_ == 0) { r_.message = "no reflex corner"; return false; }
    // the first height, whose mean on the holes places the junction
    if(!H0_.solve(h_, u0_) || !std::all_of(h_.begin(), h_.end(), [](double x) { return (std::isfinite)(x); })) {
      r_.status = Status::SOLVER_FAILED;
      r_.message = "the first heights are not finite (numerically degenerate triangles)";
      return false;
    }
    pinned_.assign(N_, 0);
    for(const auto& c : corners_) pinned_[c[2]] = 1;
    hmin_ = std::numeric_limits<double>::infinity();
    hmax_ = -hmin_;
    for(std::size_t b = 0; b < N_; ++b)
      if(!hole_[b]) { hmin_ = (std::min)(hmin_, h_[b]); hmax_ = (std::max)(hmax_, h_[b]); }
    range_ = hmax_ - hmin_;
    if(!(range_ > 0)) { r_.message = "every boundary has the same height"; return false; }
    return true;
  }

  // (2) The junction's height and the holes' legs.
  bool junction_and_legs()
  {
    const auto& S = cover_.sheet();
    const auto& D = cover_.mesh();
    double sum = 0, count = 0;
    for(Vertex v : vertices(S)) {
      const int b = cover_.sheet_boundary_of(v);
      if(b >= 0 && hole_[std::size_t(b)]) { sum += u0_[std::size_t(v)]; count += 1; }
    }
    if(!(count > 0)) {
      r_.status = Status::INVALID_PARAMETER;
      r_.message = "no vertex of the sheet lies on a corner-free loop";
      return false;
    }
    hJ_ = sum / count;
    for(std::size_t b = 0; b < N_; ++b)
      if(pinned_[b] && std::abs(hJ_ - h_[b]) < 0.02 * range_) hJ_ = h_[b] + (hJ_ >= h_[b] ? 0.02 : -0.02) * range_;
    hJ_ = (std::max)(hmin_ + 0.02 * range_, (std::min)(hmax_ - 0.02 * range_, hJ_));
    leg_of_hole_.assign(N_, 0.);
    for(std::size_t b = 0; b < N_; ++b) {
      if(!hole_[b]) continue;
      double perimeter = 0;
      for(auto hd : cover_.boundaries()[b].halfedges)
        perimeter += std::sqrt(CGAL::to_double(CGAL::squared_distance(D.point(source(hd, D)), D.point(target(hd, D)))));
      leg_of_hole_[b] = leg_factor_ * perimeter / (2 * 3.14159265358979323846);
    }
    for(std::size_t b = 0; b < N_; ++b) // the two copies of a loop have the same length
      if(hole_[b])
        leg_of_hole_[b] = leg_of_hole_[cover_.boundaries()[b].partner] =
          (std::max)(leg_of_hole_[b], leg_of_hole_[cover_.boundaries()[b].partner]);
    return true;
  }

  // (3) The star centred at J: leg 0 up, leg 1 down, then one leg per hole copy; the pinned
  // groups of equal height, whose heights are the unknowns; and the one-sheet problem with every
  // boundary at its leg and distance from J.
  bool star_at_junction()
  {
    leg_.assign(N_, 0);
    std::vector<std::size_t> hole_leg(N_, 0);
    partner_legs_ = {0, 1};
    lengths_ = {hmax_ - hJ_, hJ_ - hmin_};
    for(std::size_t b = 0; b < N_; ++b)
      if(hole_[b]) { hole_leg[b] = lengths_.size(); lengths_.push_back(leg_of_hole_[b]); partner_legs_.push_back(0); }
    for(std::size_t b = 0; b < N_; ++b) {
      leg_[b] = hole_[b] ? hole_leg[b] : (h_[b] > hJ_ ? 0 : 1);
      if(hole_[b]) partner_legs_[hole_leg[b]] = hole_leg[cover_.boundaries()[b].partner];
    }
    // every boundary short of its leg's end must be pinned, and every pinned one short of it
    for(std::size_t b = 0; b < N_; ++b) {
      if(hole_[b]) continue;
      const bool at_end = std::abs(std::abs(h_[b] - hJ_) - lengths_[leg_[b]]) <= 1e-9 * range_;
      if(at_end == bool(pinned_[b])) {
        std::ostringstream m;
        m << "the tree forks beyond the junction of the holes' legs (boundary " << b << " at height " << h_[b]
          << (pinned_[b] ? " is pinned at the end of its leg" : " ends short of its leg") << "): not supported yet";
        r_.status = Status::INVALID_PARAMETER;
        r_.message = m.str();
        return false;
      }
    }
    star_ = make_metric_star_graph(partner_legs_, parameters::boundary_weights(lengths_));
    if(star_.status != Status::OK) { r_.status = Status::INVALID_PARAMETER; r_.message = "the star: " + star_.message; return false; }
    group_.assign(N_, std::size_t(-1));
    for(std::size_t b = 0; b < N_; ++b) {
      if(!pinned_[b]) continue;
      for(std::size_t a = 0; a < b && group_[b] == std::size_t(-1); ++a)
        if(pinned_[a] && h_[a] == h_[b]) group_[b] = group_[a];
      if(group_[b] == std::size_t(-1)) { group_[b] = x_.size(); x_.push_back(h_[b]); }
    }
    // (the pinned boundaries' vertices, sheet vertex and boundary, are moved by each evaluation)
    build_one_sheet_problem(cover_, np_, P_);
    P_.P.fixed_t.assign(P_.P.fixed.size(), 0.);
    for(Vertex v : vertices(cover_.sheet())) {
      const int b = cover_.sheet_boundary_of(v);
      if(b < 0) continue;
      const std::size_t i = std::size_t(v), bb = std::size_t(b);
      P_.P.fixed[i] = int(leg_[bb]);
      P_.P.fixed_t[i] = hole_[bb] ? leg_of_hole_[bb] : std::abs(boundary_height(bb, x_) - hJ_);
      if(pinned_[bb]) pinned_vertices_.emplace_back(i, bb);
    }
    u_.assign(cover_.sheet().number_of_vertices(), 0.);
    return true;
  }

  // (4) Gauss-Newton on the pinned heights, then the map for the heights kept (`u` and the
  // solver's report are those of the last evaluation).
  bool solve_pinned_heights()
  {
    Eigen::VectorXd c;
    if(!evaluate(x_, state_, c)) return map_failed();
    if(!c.allFinite()) return fits_not_finite();
    has_state_ = true;
    r_.initial_max_abs_c1 = c.cwiseAbs().maxCoeff();
    const double step = 1e-4 * range_;
    for(int it = 0; it < 8 && c.cwiseAbs().maxCoeff() > 1e-12; ++it) {
      Eigen::MatrixXd J(Eigen::Index(R_), Eigen::Index(x_.size()));
      for(std::size_t g = 0; g < x_.size(); ++g) {
        std::vector<double> xg = x_;
        xg[g] += step;
        Star_map_state sg = state_;
        Eigen::VectorXd cg;
        if(!evaluate(xg, sg, cg)) return map_failed();
        J.col(Eigen::Index(g)) = (cg - c) / step;
      }
      const Eigen::VectorXd dx = J.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(-c);
      bool improved = false;
      for(double lambda = 1; lambda > 0.05 && !improved; lambda *= 0.5) {
        std::vector<double> xn = x_;
        for(std::size_t g = 0; g < x_.size(); ++g) {
          xn[g] += lambda * dx[Eigen::Index(g)];
          // a pinned boundary stays strictly inside its leg
          const bool up = x_[g] > hJ_;
          const double lo = up ? hJ_ + 1e-3 * range_ : hmin_ + 1e-3 * range_, hi = up ? hmax_ - 1e-3 * range_ : hJ_ - 1e-3 * range_;
          xn[g] = (std::max)(lo, (std::min)(hi, xn[g]));
        }
        Star_map_state sn = state_;
        Eigen::VectorXd cn;
        if(!evaluate(xn, sn, cn)) return map_failed();
        if(cn.cwiseAbs().maxCoeff() < c.cwiseAbs().maxCoeff()) { x_ = xn; state_ = sn; c = cn; improved = true; }
      }
      if(!improved) break;
    }
    Star_map_state s = state_;
    Eigen::VectorXd cf;
    if(!evaluate(x_, s, cf)) return map_failed();
    if(!cf.allFinite()) return fits_not_finite();
    state_ = s;
    return true;
  }

  // (5) The tree: J, the two legs subdivided at the boundaries' heights, the holes' legs; and
  // the map on the cover as points of it, the holes' legs swapped on sheet 1.
  void make_tree(Metric_tree& tree, std::vector<Tree_point>& cover_map)
  {
    tree = Metric_tree();
    const std::size_t J = tree.add_node(hJ_);
    tree.boundary_node.assign(N_, 0);
    tree.partner = cover_.boundary_partners();
    std::array<std::vector<double>, 2> dist; // distances from J of the nodes along legs 0 and 1
    std::array<std::vector<std::size_t>, 2> node, edge;
    for(int l = 0; l < 2; ++l) {
      dist[std::size_t(l)].push_back(0);
      node[std::size_t(l)].push_back(J);
    }
    hb_.assign(N_, 0.);
    for(std::size_t b = 0; b < N_; ++b) hb_[b] = boundary_height(b, x_);
    for(int l = 0; l < 2; ++l) {
      std::vector<double> d;
      for(std::size_t b = 0; b < N_; ++b)
        if(!hole_[b] && leg_[b] == std::size_t(l)) d.push_back(std::abs(hb_[b] - hJ_));
      std::sort(d.begin(), d.end());
      d.erase(std::unique(d.begin(), d.end()), d.end());
      for(double dd : d) {
        const std::size_t a = tree.add_node(l == 0 ? hJ_ + dd : hJ_ - dd);
        edge[std::size_t(l)].push_back(tree.add_edge(node[std::size_t(l)].back(), a));
        node[std::size_t(l)].push_back(a);
        dist[std::size_t(l)].push_back(dd);
      }
    }
    std::vector<std::size_t> tree_edge_of_leg(lengths_.size(), 0); // for the holes' legs
    for(std::size_t b = 0; b < N_; ++b) {
      if(hole_[b]) {
        tree.boundary_node[b] = tree.add_node(hb_[b]);
        tree_edge_of_leg[leg_[b]] = tree.add_edge(J, tree.boundary_node[b]);
        continue;
      }
      const std::vector<double>& d = dist[leg_[b]];
      const std::size_t k = std::size_t(std::find(d.begin(), d.end(), std::abs(hb_[b] - hJ_)) - d.begin());
      tree.boundary_node[b] = node[leg_[b]][k];
    }
    auto to_tree = [&](int label, double t) {
      Tree_point q;
      if(label < 0) { // the centre J: the lower end of leg 0's first edge
        q.edge = edge[0][0];
        q.t = 0;
      } else if(label >= 2) {
        q.edge = tree_edge_of_leg[std::size_t(label)];
        q.t = (std::min)(t, tree.edge_length(q.edge));
      } else {
        const std::vector<double>& d = dist[std::size_t(label)];
        std::size_t k = 0;
        while(k + 2 < d.size() && t > d[k + 1]) ++k;
        q.edge = edge[std::size_t(label)][k];
        const double tc = (std::max)(d[k], (std::min)(d[k + 1], t));
        q.t = label == 0 ? tc - d[k] : d[k + 1] - tc;
      }
      return q;
    };
    const auto& D = cover_.mesh();
    cover_map.assign(D.number_of_vertices(), Tree_point());
    for(Vertex d : vertices(D)) {
      const std::size_t i = std::size_t(cover_.sheet_vertex(d));
      int label = state_.label[i];
      if(label >= 2 && cover_.sheet_of(d) == 1) label = int(partner_legs_[std::size_t(label)]);
      cover_map[std::size_t(d)] = to_tree(label, state_.t[i]);
    }
  }

  // (6) The report, and the tree's message.
  void finish_report(Metric_tree& tree)
  {
    r_.status = last_.status;
    r_.energy = 2 * last_.energy;
    r_.boundary_heights = hb_;
    r_.hole_leg_lengths = leg_of_hole_;
    r_.max_abs_c1 = 0;
    for(std::size_t p = 0; p < R_; ++p) {
      r_.corners.push_back(charts_[p].evaluate(u_));
      r_.max_abs_c1 = (std::max)(r_.max_abs_c1, std::abs(r_.corners.back().coefficients[0]));
    }
    std::ostringstream msg;
    msg << "reflex-corner tree with holes' legs at a junction: " << tree.describe() << "; max |c1| " << r_.max_abs_c1
        << " (first heights: " << r_.initial_max_abs_c1 << "); energy " << r_.energy << "; " << last_.message;
    r_.message = msg.str();
    tree.message = r_.message;
    r_.time_total = seconds_since(t0_);
  }

private:
  // the height of boundary `b` for the pinned groups' heights `xs`
  double boundary_height(std::size_t b, const std::vector<double>& xs) const
  {
    return hole_[b] ? hJ_ + leg_of_hole_[b] : pinned_[b] ? xs[group_[b]] : h_[b];
  }

  // The conditions `c` for the pinned heights `xs`, the map solved from `s` (which receives it).
  bool evaluate(const std::vector<double>& xs, Star_map_state& s, Eigen::VectorXd& c)
  {
    for(const auto& vb : pinned_vertices_) P_.P.fixed_t[vb.first] = std::abs(boundary_height(vb.second, xs) - hJ_);
    const Star_map_state start = s;
    last_ = P_.solve(star_, has_state_, [&](std::size_t i) {
      Star_point q;
      if(start.label[i] >= 0) { q.edge = std::size_t(start.label[i]); q.t = start.t[i]; }
      return q;
    }, s, np_);
    r_.factorizations += last_.factorizations;
    r_.solves += last_.solves;
    if(last_.status != Status::OK) return false;
    for(std::size_t i = 0; i < u_.size(); ++i)
      u_[i] = s.label[i] < 0 ? hJ_ : s.label[i] == 1 ? hJ_ - s.t[i] : hJ_ + s.t[i];
    c.resize(Eigen::Index(R_));
    for(std::size_t p = 0; p < R_; ++p) c[Eigen::Index(p)] = charts_[p].coefficients(u_)[0];
    return true;
  }

  bool map_failed()
  {
    r_.status = last_.status;
    r_.message = "the star map: " + last_.message;
    return false;
  }

  bool fits_not_finite()
  {
    r_.status = Status::SOLVER_FAILED;
    r_.message = "the fits at the reflex corners are not finite";
    return false;
  }

  const Feasibility_report<TriangleMesh>& report_;
  const Cover& cover_;
  const NamedParameters& np_;
  const std::chrono::steady_clock::time_point t0_;
  Tree_harmonic_map_report& r_;
  double leg_factor_ = 0;
  std::size_t N_ = 0, R_ = 0;
  std::vector<char> hole_, pinned_;
  // (1)
  Sheet_height_problem H0_;
  std::vector<std::array<std::size_t, 3> > corners_;
  std::vector<Reflex_corner_chart> charts_;
  std::vector<double> h_, u0_;
  double hmin_ = 0, hmax_ = 0, range_ = 0;
  // (2)
  double hJ_ = 0;
  std::vector<double> leg_of_hole_;
  // (3)
  std::vector<std::size_t> leg_, partner_legs_, group_;
  std::vector<double> lengths_, x_;
  Metric_star_graph star_;
  Reusable_star_map_problem<Harmonic_map_solver_traits<NamedParameters> > P_;
  std::vector<std::pair<std::size_t, std::size_t> > pinned_vertices_;
  // (4)
  Star_map_state state_;
  bool has_state_ = false;
  Harmonic_map_report last_;
  std::vector<double> u_;
  // (5)
  std::vector<double> hb_;
};

} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief chooses the target tree of a surface with reflex corners and corner-free loops (round
  holes: `Q < 0`, interior zeros), and computes the harmonic map from the partial double cover
  into it (steps 4 and 5 beyond the star).

  A corner-free loop has two copies on the cover, swapped by the sheet swap; its leaves circle
  the hole, so the map is no longer the lift of one height on the sheet, and the height method
  of `compute_reflex_corner_foliation()` does not apply. The target is built instead as a star
  read off a tree (user manual, "Reflex corners next to round holes"):
  -# the heights `h_b` of the cornered loop's boundaries are those of
     `compute_reflex_corner_foliation()` with the corner-free loops left free (Neumann);
  -# the holes' legs meet at a junction `J` at the mean height `h_J` of that first height on the
     holes (moved off a pinned level by 2% of the height range if closer), each of length
     `hole_leg_length * perimeter / (2 pi)`;
  -# `J` is the centre of a star with one leg up (the boundaries above `h_J`, a boundary at
     distance `h_b - h_J`), one leg down, and one leg per hole copy (the copies' legs partnered).
     The boundaries of reflex corners are pinned at interior points of their leg: the star
     solver of `compute_one_sheet_harmonic_map()` with a Dirichlet position per boundary. Each
     leg must end at the boundaries without a reflex corner: a fork of the tree beyond a pinned
     node at different heights is refused;
  -# the heights of the pinned boundaries (one unknown per group of equal height) are then
     corrected by Gauss-Newton steps on the reflex-corner conditions `c1(p) = 0` (finite
     differences, a few star solves per step, each started from the previous map).

  The tree is then `J` with the two legs subdivided at the boundaries' heights and the holes'
  legs; `cover_map` is the one-sheet map copied to both sheets, the holes' legs swapped on sheet
  `1`, as points of `tree`. `compute_cover_tree_foliation_structure()` reads it back as the star
  centred at `J`. With corners on several loops (a rectangular hole next to a round one) the
  graph of `compute_reflex_corner_foliation()` has cycles whose two strips span the same heights
  (period 0); on the star they lie on one leg, so the tree returned is that graph with its
  cycles folded, and step 6 separates the strips again (they are different cylinders).

  \param report the feasibility analysis (with `allow_concave_corners(true)`)
  \param cover the partial double cover: reflex corners, and at least one corner-free loop
  \param tree receives the tree
  \param cover_map receives the map, indexed by the vertices of `cover.mesh()`
  \param np optional named parameters: `reflex_fit_rings` and `reflex_level_tolerance` of
    `compute_reflex_corner_foliation()`, the solver parameters of `compute_one_sheet_harmonic_map()`,
    and `hole_leg_length` (`double`, default `0.5`)
  \return the report: the boundary heights (a hole's copies at `h_J` plus their leg length), the
    fits at the corners after the correction, `initial_max_abs_c1` before it; `Status::INVALID_PARAMETER`
    for inputs outside this class (with the reason), `Status::SOLVER_FAILED`, `Status::NOT_CONVERGED`
*/
template <typename TriangleMesh, typename GeomTraits, typename NamedParameters = parameters::Default_named_parameters>
Tree_harmonic_map_report compute_reflex_corner_foliation_with_holes(const Feasibility_report<TriangleMesh>& report,
                                                                    const Partial_double_cover<TriangleMesh, GeomTraits>& cover,
                                                                    Metric_tree& tree, std::vector<Tree_point>& cover_map,
                                                                    const NamedParameters& np = parameters::default_values())
{
  const auto t0 = std::chrono::steady_clock::now();
  Tree_harmonic_map_report r;
  internal::Reflex_holes_foliation<TriangleMesh, GeomTraits, NamedParameters> F(report, cover, np, t0, r);
  if(!F.check_input() || !F.first_heights() || !F.junction_and_legs() || !F.star_at_junction() ||
     !F.solve_pinned_heights())
    return r;
  F.make_tree(tree, cover_map);
  F.finish_report(tree);
  return r;
}

} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_TREE_VALUED_HARMONIC_MAP_H