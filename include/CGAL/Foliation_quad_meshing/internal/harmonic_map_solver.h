// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The solvers of step 5 on an abstract weighted graph: the discrete harmonic map to a metric
// star graph, E = sum_edges w_ij d(phi_i, phi_j)^2.
//
// State of a vertex: a leg `label` (or -1, the centre) and t >= 0 (t = 0 iff centre).
// Exact one-vertex update: with W = sum_j w_ij, T = sum_j w_ij t_j
// and A_e = sum_{j on leg e} w_ij t_j, the minimiser of the local energy on leg e is
// s_e = (2 A_e - T) / W; at most one s_e is positive (A_e > T/2 for at most one e); move to it,
// else to the centre.  The energy is a sum of two-vertex terms whose one-sided directional
// derivatives add up over vertices, so a state where every vertex is at its exact update is a
// critical point of a convex function on a CAT(0) space, i.e. the global minimiser: the
// stopping rule tests exactly that.

#ifndef CGAL_FOLIATION_QUAD_MESHING_INTERNAL_HARMONIC_MAP_SOLVER_H
#define CGAL_FOLIATION_QUAD_MESHING_INTERNAL_HARMONIC_MAP_SOLVER_H

#include <CGAL/Foliation_quad_meshing/internal/elapsed_seconds.h>
#include <CGAL/Foliation_quad_meshing/internal/intrinsic_delaunay_laplacian.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <deque>
#include <iostream>
#include <limits>
#include <memory>
#include <numeric>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {
namespace internal {

// The problem: a symmetric weighted graph in CSR form, Dirichlet data and restrictions.
struct Star_map_problem
{
  std::size_t n = 0;
  std::vector<std::size_t> offset; // n + 1
  std::vector<std::size_t> nbr;
  std::vector<double> w;
  std::vector<int> fixed;          // leg index, or -1 if free
  // per vertex, where on its leg a fixed vertex sits; empty: at the leg's end. A boundary pinned
  // at an interior point of a leg (a reflex corner's boundary next to a corner-free loop's legs,
  // see tree_valued_harmonic_map.h) has t below the leg length.
  std::vector<double> fixed_t;
  std::vector<char> restricted;    // 1: may only sit on an allowed leg or at the centre
  std::vector<char> allowed_leg;   // per leg: allowed for restricted vertices
  std::vector<double> leg_length;  // per leg
  double max_leg = 1;

  double fixed_value(std::size_t i) const
  {
    return fixed_t.empty() ? leg_length[std::size_t(fixed[i])] : fixed_t[i];
  }

  // Builds the CSR adjacency from undirected edges (loops dropped, parallel edges merged).
  void set_edges(std::size_t nv, const std::vector<Weighted_edge>& edges)
  {
    n = nv;
    std::vector<std::size_t> deg(n + 1, 0);
    for(const Weighted_edge& e : edges)
      if(e.i != e.j) { ++deg[e.i]; ++deg[e.j]; }
    offset.assign(n + 1, 0);
    for(std::size_t i = 0; i < n; ++i) offset[i + 1] = offset[i] + deg[i];
    std::vector<std::size_t> fill(offset.begin(), offset.end() - 1);
    std::vector<std::size_t> nb(offset[n]);
    std::vector<double> ww(offset[n]);
    for(const Weighted_edge& e : edges) {
      if(e.i == e.j) continue;
      nb[fill[e.i]] = e.j; ww[fill[e.i]++] = e.w;
      nb[fill[e.j]] = e.i; ww[fill[e.j]++] = e.w;
    }
    // sort each row and merge duplicates
    nbr.clear(); w.clear();
    std::vector<std::size_t> new_offset(n + 1, 0);
    std::vector<std::pair<std::size_t, double> > row;
    for(std::size_t i = 0; i < n; ++i) {
      row.clear();
      for(std::size_t k = offset[i]; k < offset[i + 1]; ++k) row.emplace_back(nb[k], ww[k]);
      std::sort(row.begin(), row.end(),
                [](const std::pair<std::size_t, double>& a, const std::pair<std::size_t, double>& b) { return a.first < b.first; });
      for(std::size_t k = 0; k < row.size(); ++k) {
        if(!nbr.empty() && w.size() > new_offset[i] && nbr.back() == row[k].first) w.back() += row[k].second;
        else { nbr.push_back(row[k].first); w.push_back(row[k].second); }
      }
      new_offset[i + 1] = nbr.size();
    }
    offset.swap(new_offset);
  }
};

struct Star_map_state
{
  std::vector<int> label; // -1: centre
  std::vector<double> t;
};

struct Solver_statistics
{
  std::size_t sweeps = 0, factorizations = 0, solves = 0, iterations = 0, rejected_steps = 0;
  double residual = std::numeric_limits<double>::infinity();
  std::vector<double> energy_history;
  double time_start = 0, time_factorizations = 0, time_sweeps = 0;
  bool converged = false;
  bool solver_failed = false;
};

class Star_map_solver
{
public:
  const Star_map_problem& P;
  double center_eps; // absolute centre threshold

  Star_map_solver(const Star_map_problem& p, double relative_center_threshold)
    : P(p), center_eps(relative_center_threshold * p.max_leg) {}

  static double distance(int la, double ta, int lb, double tb) { return la == lb ? std::abs(ta - tb) : ta + tb; }

  // The exact update of vertex i (for a free vertex).
  void exact_update(std::size_t i, const Star_map_state& s, int& label, double& t) const
  {
    double W = 0, T = 0;
    // legs of the neighbours, with their weighted sums (few distinct legs around a vertex)
    int legs[8]; double sums[8]; int nl = 0;
    int best = -1; double best_sum = 0;
    bool overflow = false;
    for(std::size_t k = P.offset[i]; k < P.offset[i + 1]; ++k) {
      const std::size_t j = P.nbr[k];
      const double wk = P.w[k];
      W += wk;
      const int lj = s.label[j];
      if(lj < 0) continue;
      const double c = wk * s.t[j];
      T += c;
      int q = 0;
      while(q < nl && legs[q] != lj) ++q;
      if(q == nl) {
        if(nl == 8) { overflow = true; continue; }
        legs[nl] = lj; sums[nl] = 0; ++nl;
      }
      sums[q] += c;
    }
    if(overflow) { // more than 8 legs around one vertex: recount exactly
      std::vector<std::pair<int, double> > acc;
      for(std::size_t k = P.offset[i]; k < P.offset[i + 1]; ++k) {
        const int lj = s.label[P.nbr[k]];
        if(lj < 0) continue;
        auto it = std::find_if(acc.begin(), acc.end(), [lj](const std::pair<int, double>& a) { return a.first == lj; });
        if(it == acc.end()) acc.emplace_back(lj, P.w[k] * s.t[P.nbr[k]]);
        else it->second += P.w[k] * s.t[P.nbr[k]];
      }
      for(const auto& a : acc) if(a.second > best_sum) { best_sum = a.second; best = a.first; }
    } else {
      for(int q = 0; q < nl; ++q) if(sums[q] > best_sum) { best_sum = sums[q]; best = legs[q]; }
    }
    label = -1; t = 0;
    if(best < 0 || !(W > 0)) return;
    const double se = (2 * best_sum - T) / W;
    if(se <= center_eps) return;
    if(P.restricted[i] && !P.allowed_leg[std::size_t(best)]) return;
    label = best;
    t = std::min(se, P.leg_length[std::size_t(best)]);
  }

  // The largest distance of a free vertex's value to its exact one-vertex update, each update
  // applied before the next vertex (Gauss-Seidel) when `State` is mutable, none when it is const.
  template <typename State>
  double largest_update(State& s) const
  {
    double maxd = 0;
    for(std::size_t i = 0; i < P.n; ++i) {
      if(P.fixed[i] >= 0) continue;
      int l; double t;
      exact_update(i, s, l, t);
      maxd = std::max(maxd, distance(l, t, s.label[i], s.t[i]));
      if constexpr(!std::is_const<State>::value) {
        s.label[i] = l;
        s.t[i] = t;
      }
    }
    return maxd;
  }

  // One Gauss-Seidel sweep; returns the largest displacement.
  double sweep(Star_map_state& s) const { return largest_update(s); }

  // max over free vertices of d(phi_i, update_i(phi)) / max leg length, without moving.
  double residual(const Star_map_state& s) const { return largest_update(s) / P.max_leg; }

  double energy(const Star_map_state& s) const
  {
    double e = 0;
    for(std::size_t i = 0; i < P.n; ++i)
      for(std::size_t k = P.offset[i]; k < P.offset[i + 1]; ++k) {
        const std::size_t j = P.nbr[k];
        if(j <= i) continue;
        const double d = distance(s.label[i], s.t[i], s.label[j], s.t[j]);
        e += P.w[k] * d * d;
      }
    return e;
  }

  void set_fixed(Star_map_state& s) const
  {
    for(std::size_t i = 0; i < P.n; ++i)
      if(P.fixed[i] >= 0) { s.label[i] = P.fixed[i]; s.t[i] = P.fixed_value(i); }
  }

  // Reference solver: Gauss-Seidel until the residual is below `tol`.
  void solve_reference(Star_map_state& s, double tol, std::size_t max_sweeps, Solver_statistics& st) const
  {
    const auto t0 = std::chrono::steady_clock::now();
    set_fixed(s);
    st.energy_history.push_back(energy(s));
    st.residual = residual(s);
    const std::size_t check_every = 16;
    while(st.residual > tol && st.sweeps < max_sweeps) {
      const double d = sweep(s);
      ++st.sweeps;
      if(st.sweeps % check_every == 0 || d / P.max_leg <= tol) {
        st.energy_history.push_back(energy(s));
        st.residual = residual(s);
      }
    }
    st.energy_history.push_back(energy(s));
    st.converged = st.residual <= tol;
    st.time_sweeps += seconds_since(t0);
  }
};

// The linear algebra of the production solver: the Laplacian restricted to the free vertices,
// with its sparsity pattern analysed once.  With labels fixed the energy is the quadratic
// sum_ij w_ij (t_i - s_ij t_j)^2, s_ij = +1 on one leg and -1 across legs: the "signed
// Laplacian" has the pattern of the mesh Laplacian, only the signs of off-diagonal entries
// change, so each relabelling costs one numeric factorisation.  A vertex at the centre is a
// Dirichlet condition t = 0 (identity row and column, kept in the pattern as zeros).
template <typename EigenSolver>
class Signed_laplacian
{
public:
  typedef Eigen::SparseMatrix<double> Matrix;
  typedef Eigen::VectorXd Vector;

  const Star_map_problem& P;
  std::vector<long> unknown;        // vertex -> unknown index, -1 if fixed
  std::vector<std::size_t> vertex;  // unknown -> vertex
  std::vector<long> nz_csr;         // nonzero -> CSR position of its off-diagonal, -1 for the diagonal
  std::vector<std::size_t> nz_row_vertex, nz_col_vertex;
  Matrix A;
  EigenSolver& solver;
  bool analysed = false;

  Signed_laplacian(const Star_map_problem& p, EigenSolver& s) : P(p), solver(s)
  {
    unknown.assign(P.n, -1);
    for(std::size_t i = 0; i < P.n; ++i)
      if(P.fixed[i] < 0) { unknown[i] = long(vertex.size()); vertex.push_back(i); }
    const std::size_t m = vertex.size();
    A.resize(Eigen::Index(m), Eigen::Index(m));
    // column c = vertex i: rows = free neighbours (CSR is sorted by vertex index and unknown
    // indices are increasing in vertex index, so rows come out sorted) plus the diagonal.
    std::vector<int> outer(m + 1, 0);
    std::vector<int> inner;
    inner.reserve(m * 7);
    for(std::size_t c = 0; c < m; ++c) {
      const std::size_t i = vertex[c];
      bool diag_done = false;
      for(std::size_t k = P.offset[i]; k < P.offset[i + 1]; ++k) {
        const long r = unknown[P.nbr[k]];
        if(r < 0) continue;
        if(!diag_done && std::size_t(r) > c) {
          inner.push_back(int(c)); nz_csr.push_back(-1); diag_done = true;
        }
        inner.push_back(int(r)); nz_csr.push_back(long(k));
      }
      if(!diag_done) { inner.push_back(int(c)); nz_csr.push_back(-1); }
      outer[c + 1] = int(inner.size());
    }
    A.resizeNonZeros(Eigen::Index(inner.size()));
    std::copy(outer.begin(), outer.end(), A.outerIndexPtr());
    std::copy(inner.begin(), inner.end(), A.innerIndexPtr());
    std::fill(A.valuePtr(), A.valuePtr() + inner.size(), 0.);
    nz_row_vertex.resize(inner.size());
    nz_col_vertex.resize(inner.size());
    for(std::size_t c = 0; c < m; ++c)
      for(int q = outer[c]; q < outer[c + 1]; ++q) {
        nz_col_vertex[std::size_t(q)] = vertex[c];
        nz_row_vertex[std::size_t(q)] = vertex[std::size_t(inner[std::size_t(q)])];
      }
  }

  std::size_t size() const { return vertex.size(); }

  // Fills the values for the labels `label` (signed = false: the plain Laplacian).
  void assemble(const std::vector<int>& label, bool signed_) 
  {
    double* val = A.valuePtr();
    for(std::size_t q = 0; q < nz_csr.size(); ++q) {
      const std::size_t i = nz_col_vertex[q], j = nz_row_vertex[q];
      const bool ci = signed_ && label[i] < 0, cj = signed_ && label[j] < 0;
      if(nz_csr[q] < 0) {
        if(ci) { val[q] = 1; continue; }
        double W = 0;
        for(std::size_t k = P.offset[i]; k < P.offset[i + 1]; ++k) W += P.w[k];
        val[q] = W;
      } else {
        if(ci || cj) { val[q] = 0; continue; }
        const double s = (!signed_ || label[i] == label[j]) ? 1. : -1.;
        val[q] = -s * P.w[std::size_t(nz_csr[q])];
      }
    }
  }

  bool factorize()
  {
    if(!analysed) { solver.analyzePattern(A); analysed = true; }
    solver.factorize(A);
    return solver.info() == Eigen::Success;
  }

  // Assembles and factorises the system of `label`, unless the factorisation held is already
  // that of an equivalent labelling: same centre set, and a sign per unknown, D, with
  // A(label) = D A(factorised) D. The values depend only on the centre set and on which edges
  // join two legs, and moving a vertex across an interface of two legs (what the labelled
  // iterations and a change of weights mostly do) flips the sign of its row and column; only
  // a change at a junction of three legs or of the centre set needs a new factorisation.
  // Since negation is exact, solving through D gives bitwise the solution that factorising
  // A(label) would give. The reuse also matters across solves of a kept Laplacian: a map
  // warm-started from the previous solve's result starts with the labels it ended with.
  // Returns 0 if the factorisation failed, 1 if it was computed, 2 if it was reused.
  int factorize_for(const std::vector<int>& label, bool signed_)
  {
    if(factored && factored_signed == signed_ && (!signed_ || switching_to(label))) return 2;
    factored = false;
    flip.clear();
    assemble(label, signed_);
    if(!factorize()) return 0;
    factored = true;
    factored_signed = signed_;
    factored_label = label;
    return 1;
  }

private:
  bool factored = false, factored_signed = false;
  std::vector<int> factored_label;
  // the signs D of the labelling last passed to factorize_for() relative to the factorised one,
  // per unknown; empty for D = I
  std::vector<signed char> flip;

  // Finds D (into `flip`) by a breadth-first search over the labelled unknowns: on each edge
  // between two of them, D_i D_j is +1 iff the edge joins two legs in both labellings or in
  // neither. False if the centre sets differ or the signs conflict around a cycle.
  bool switching_to(const std::vector<int>& label)
  {
    const std::size_t m = vertex.size();
    std::vector<signed char> d(m, 0);
    std::vector<std::size_t> queue;
    bool identity = true;
    for(std::size_t c0 = 0; c0 < m; ++c0) {
      if((label[vertex[c0]] < 0) != (factored_label[vertex[c0]] < 0)) return false;
      if(label[vertex[c0]] < 0 || d[c0] != 0) continue;
      d[c0] = 1;
      queue.assign(1, c0);
      while(!queue.empty()) {
        const std::size_t c = queue.back();
        queue.pop_back();
        const std::size_t i = vertex[c];
        for(std::size_t k = P.offset[i]; k < P.offset[i + 1]; ++k) {
          const std::size_t j = P.nbr[k];
          if(P.fixed[j] >= 0 || label[j] < 0 || factored_label[j] < 0) continue;
          const bool same = (label[i] == label[j]) == (factored_label[i] == factored_label[j]);
          const signed char dj = same ? d[c] : static_cast<signed char>(-d[c]);
          const std::size_t cj = std::size_t(unknown[j]);
          if(d[cj] == 0) { d[cj] = dj; queue.push_back(cj); if(dj < 0) identity = false; }
          else if(d[cj] != dj) return false;
        }
      }
    }
    if(identity) flip.clear();
    else flip.swap(d);
    return true;
  }

public:

  // Solves the system of the labelling last passed to factorize_for(): x = D A^-1 D b.
  bool solve(const Vector& b, Vector& x)
  {
    if(flip.empty()) x = solver.solve(b);
    else {
      Vector db(b);
      for(Eigen::Index c = 0; c < db.size(); ++c) if(flip[std::size_t(c)] < 0) db[c] = -db[c];
      x = solver.solve(db);
      for(Eigen::Index c = 0; c < x.size(); ++c) if(flip[std::size_t(c)] < 0) x[c] = -x[c];
    }
    return solver.info() == Eigen::Success && x.allFinite();
  }

  // Right-hand side of the signed system for labels (fixed neighbours' contributions).
  void signed_rhs(const Star_map_state& s, Vector& b) const
  {
    b.setZero(Eigen::Index(size()));
    for(std::size_t c = 0; c < size(); ++c) {
      const std::size_t i = vertex[c];
      if(s.label[i] < 0) continue;
      double r = 0;
      for(std::size_t k = P.offset[i]; k < P.offset[i + 1]; ++k) {
        const std::size_t j = P.nbr[k];
        if(P.fixed[j] < 0) continue;
        r += (s.label[j] == s.label[i] ? 1. : -1.) * P.w[k] * s.t[j];
      }
      b[Eigen::Index(c)] = r;
    }
  }
};

// The production solver (see the public documentation of compute_graph_valued_harmonic_map()).
template <typename EigenSolver>
class Production_solver
{
public:
  const Star_map_solver& S;
  const Star_map_problem& P;
private:
  std::unique_ptr<Signed_laplacian<EigenSolver> > own_laplacian;
public:
  // the signed Laplacian: its own, or one kept by the caller across solves of problems that
  // differ only in their leg lengths (its pattern analysis is then done once)
  Signed_laplacian<EigenSolver>& L;
  std::size_t sweeps_between = 2;
  bool trace = false;
  // how many outer iterations changed each vertex's label: a vertex that keeps changing
  // (a 2-cycle of the labelled solves near a junction or a tie) is left to the exact sweeps:
  // it goes to the centre instead of being flooded when it crosses it
  std::vector<unsigned char> label_changes;
  bool oscillating(std::size_t i) const { return label_changes[i] >= 2; }

  Production_solver(const Star_map_solver& s, EigenSolver& solver)
    : S(s), P(s.P), own_laplacian(new Signed_laplacian<EigenSolver>(s.P, solver)), L(*own_laplacian) {}
  Production_solver(const Star_map_solver& s, Signed_laplacian<EigenSolver>& laplacian)
    : S(s), P(s.P), L(laplacian) {}

  // Harmonic-measure start: h_k harmonic, 1 on boundary k, 0 on the others (free vertices
  // have natural conditions); label = argmax_k w_k h_k over allowed legs, t = max(0, 2 w_k h_k
  // - sum_j w_j h_j) (exact for two boundaries: the harmonic function w_1 on B_1, -w_2 on B_2).
  bool harmonic_measure_start(Star_map_state& s, Solver_statistics& st)
  {
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t m = L.size();
    std::vector<char> used(P.leg_length.size(), 0);
    for(std::size_t i = 0; i < P.n; ++i) if(P.fixed[i] >= 0) used[std::size_t(P.fixed[i])] = 1;
    std::vector<double> best(m, -1), sum(m, 0);
    std::vector<int> best_leg(m, -1);
    std::vector<double> best_allowed(m, -1);
    std::vector<int> best_allowed_leg(m, -1);
    if(m > 0) {
      const int f = L.factorize_for(s.label, false);
      if(f == 0) { ++st.factorizations; st.solver_failed = true; return false; }
      if(f == 1) ++st.factorizations;
      typename Signed_laplacian<EigenSolver>::Vector b(m), x(m);
      for(std::size_t e = 0; e < used.size(); ++e) {
        if(!used[e]) continue;
        b.setZero();
        for(std::size_t c = 0; c < m; ++c) {
          const std::size_t i = L.vertex[c];
          double r = 0;
          for(std::size_t k = P.offset[i]; k < P.offset[i + 1]; ++k)
            if(P.fixed[P.nbr[k]] == int(e))
              r += P.fixed_t.empty() ? P.w[k] : P.w[k] * P.fixed_t[P.nbr[k]] / P.leg_length[e];
          b[Eigen::Index(c)] = r;
        }
        ++st.solves;
        if(!L.solve(b, x)) { st.solver_failed = true; return false; }
        for(std::size_t c = 0; c < m; ++c) {
          const double v = P.leg_length[e] * x[Eigen::Index(c)];
          sum[c] += v;
          if(v > best[c]) { best[c] = v; best_leg[c] = int(e); }
          if(P.allowed_leg[e] && v > best_allowed[c]) { best_allowed[c] = v; best_allowed_leg[c] = int(e); }
        }
      }
    }
    for(std::size_t c = 0; c < m; ++c) {
      const std::size_t i = L.vertex[c];
      int l = best_leg[c];
      double v = best[c];
      if(P.restricted[i] && (l < 0 || !P.allowed_leg[std::size_t(l)])) { l = best_allowed_leg[c]; v = best_allowed[c]; }
      const double t = 2 * v - sum[c];
      if(l < 0 || !(t > S.center_eps)) { s.label[i] = -1; s.t[i] = 0; }
      else { s.label[i] = l; s.t[i] = std::min(t, P.leg_length[std::size_t(l)]); }
    }
    st.time_start += seconds_since(t0);
    return true;
  }

  // Labels from the signed solution x: t >= 0 keeps its label; t < 0 means the vertex crossed
  // the centre, and it takes the leg of the region it crossed into (a breadth-first flood from
  // the vertices that kept a positive value), with value |t|.
  void relabel(Star_map_state& s, const typename Signed_laplacian<EigenSolver>::Vector& x) const
  {
    const std::size_t m = L.size();
    std::vector<char> negative(P.n, 0);
    std::deque<std::size_t> queue;
    std::vector<int> old_label(s.label);
    for(std::size_t c = 0; c < m; ++c) {
      const std::size_t i = L.vertex[c];
      if(s.label[i] < 0) continue; // was a Dirichlet centre: the sweeps decide
      const double v = x[Eigen::Index(c)];
      if(v > S.center_eps) s.t[i] = std::min(v, P.leg_length[std::size_t(s.label[i])]);
      else if(v >= -S.center_eps) { s.label[i] = -1; s.t[i] = 0; }
      else { negative[i] = 1; s.t[i] = -v; }
    }
    // seeds: negative vertices next to a non-negative vertex of another leg
    std::vector<char> done(P.n, 0);
    for(std::size_t i = 0; i < P.n; ++i) {
      if(!negative[i]) continue;
      int best = -1; double bw = 0;
      for(std::size_t k = P.offset[i]; k < P.offset[i + 1]; ++k) {
        const std::size_t j = P.nbr[k];
        if(negative[j] || s.label[j] < 0 || s.label[j] == old_label[i]) continue;
        if(P.w[k] * s.t[j] > bw) { bw = P.w[k] * s.t[j]; best = s.label[j]; }
      }
      if(best >= 0) { s.label[i] = best; done[i] = 1; queue.push_back(i); }
    }
    while(!queue.empty()) {
      const std::size_t i = queue.front();
      queue.pop_front();
      for(std::size_t k = P.offset[i]; k < P.offset[i + 1]; ++k) {
        const std::size_t j = P.nbr[k];
        if(!negative[j] || done[j] || old_label[j] != old_label[i]) continue;
        s.label[j] = s.label[i]; done[j] = 1; queue.push_back(j);
      }
    }
    for(std::size_t i = 0; i < P.n; ++i) {
      if(!negative[i]) continue;
      if(!done[i] || oscillating(i) || (P.restricted[i] && !P.allowed_leg[std::size_t(s.label[i])])) { s.label[i] = -1; s.t[i] = 0; }
      else s.t[i] = std::min(s.t[i], P.leg_length[std::size_t(s.label[i])]);
    }
  }

  void solve(Star_map_state& s, bool start_from_harmonic_measure, double tol, std::size_t max_factorizations,
             std::size_t max_sweeps, Solver_statistics& st)
  {
    S.set_fixed(s);
    label_changes.assign(P.n, 0);
    if(start_from_harmonic_measure && !harmonic_measure_start(s, st)) return;
    double E = S.energy(s);
    st.energy_history.push_back(E);
    st.residual = S.residual(s);
    typename Signed_laplacian<EigenSolver>::Vector b, x;
    Star_map_state saved;
    // (bounded by the iterations too: an iteration that reuses a factorisation does not count one)
    while(st.residual > tol && st.factorizations < max_factorizations && st.iterations < max_factorizations + 8) {
      ++st.iterations;
      saved = s;
      const std::vector<int> solved_labels = s.label;
      auto t0 = std::chrono::steady_clock::now();
      const int f = L.factorize_for(s.label, true);
      if(f != 2) ++st.factorizations;
      if(f == 0) { st.solver_failed = true; s = saved; break; }
      L.signed_rhs(s, b);
      ++st.solves;
      if(!L.solve(b, x)) { st.solver_failed = true; s = saved; break; }
      st.time_factorizations += seconds_since(t0);
      t0 = std::chrono::steady_clock::now();
      relabel(s, x);
      for(std::size_t k = 0; k < sweeps_between; ++k) { S.sweep(s); ++st.sweeps; }
      double E_new = S.energy(s);
      if(E_new > E * (1 + 1e-12)) {
        // the relabelled solution is worse (possible near junctions of 3+ legs): keep the
        // previous state and let exact sweeps (which never increase E) move the labels.
        ++st.rejected_steps;
        s = saved;
        for(std::size_t k = 0; k < 4 * sweeps_between + 2; ++k) { S.sweep(s); ++st.sweeps; }
        E_new = S.energy(s);
      }
      for(std::size_t i = 0; i < P.n; ++i)
        if(s.label[i] != saved.label[i] && label_changes[i] < 255) ++label_changes[i];
      E = E_new;
      st.energy_history.push_back(E);
      const double previous_residual = st.residual;
      st.residual = S.residual(s);
      if(st.residual > tol && st.residual > 0.5 * previous_residual) {
        // stalled (a cycle of the labelled solves): a block of exact sweeps, which never
        // increase the energy, moves the labels near the offending vertices
        for(std::size_t k = 0; k < 25 && st.sweeps < max_sweeps; ++k) { S.sweep(s); ++st.sweeps; }
        std::fill(label_changes.begin(), label_changes.end(), 0);
        E = S.energy(s);
        st.energy_history.push_back(E);
        st.residual = S.residual(s);
      }
      if(trace) {
        std::size_t changed = 0, centre = 0;
        for(std::size_t i = 0; i < P.n; ++i) { if(s.label[i] != solved_labels[i]) ++changed; if(P.fixed[i] < 0 && s.label[i] < 0) ++centre; }
        std::cerr << "  iteration " << st.iterations << ": energy " << E << ", residual " << st.residual << ", labels changed "
                  << changed << ", at the centre " << centre << (st.rejected_steps ? " (rejections so far)" : "") << std::endl;
      }
      // Same labels as solved with: the labelled optimum is reached; polish the centre states.
      std::size_t polish = 0;
      while(st.residual > tol && s.label == solved_labels && polish < 64 && st.sweeps < max_sweeps) {
        S.sweep(s); ++st.sweeps; ++polish;
        st.residual = S.residual(s);
      }
      if(polish > 0) { E = S.energy(s); st.energy_history.push_back(E); }
      st.time_sweeps += seconds_since(t0);
    }
    if(st.residual > tol && !st.solver_failed) {
      // out of factorisations: finish with the reference iteration, while it converges. Exact
      // sweeps contract the error by about 1 - c/n per sweep on n vertices, so on a large mesh
      // they stall far from the tolerance (measured: a scan map of the weight search at 1M
      // triangles ran 100,000 sweeps, over 10 minutes): stop when 256 sweeps do not halve the
      // residual (the map is then NOT_CONVERGED, with its residual reported).
      const auto t0 = std::chrono::steady_clock::now();
      double checkpoint = st.residual;
      std::size_t since = 0;
      while(st.residual > tol && st.sweeps < max_sweeps) {
        S.sweep(s); ++st.sweeps; ++since;
        if(st.sweeps % 16 == 0) st.residual = S.residual(s);
        if(since >= 256) {
          if(!(st.residual < 0.5 * checkpoint)) break;
          checkpoint = st.residual;
          since = 0;
        }
      }
      st.residual = S.residual(s);
      st.energy_history.push_back(S.energy(s));
      st.time_sweeps += seconds_since(t0);
    }
    st.converged = st.residual <= tol;
  }
};

} // namespace internal
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_INTERNAL_HARMONIC_MAP_SOLVER_H
