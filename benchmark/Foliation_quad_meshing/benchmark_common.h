// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the benchmark programs share: the scalable input and the per-case peak memory.

#ifndef FQM_BENCHMARK_COMMON_H
#define FQM_BENCHMARK_COMMON_H

#include "fqm_test_meshes.h"

#include <CGAL/Foliation_quad_meshing/feasibility.h>
#include <CGAL/Foliation_quad_meshing/graph_valued_harmonic_map.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace fqm_benchmark {

inline const std::vector<fqm_test::Circle_hole>& three_holes()
{
  static const std::vector<fqm_test::Circle_hole> h = {{1.0, 1.0, 0.35}, {3.0, 1.1, 0.45}, {2.0, 0.5, 0.2}};
  return h;
}

// The 4 x 2 rectangle with three holes, with about `triangles` triangles (Mesh_2).
template <typename Mesh>
Mesh three_hole_plate(double triangles)
{
  double area = 8;
  for(const auto& h : three_holes()) area -= fqm_test::pi * h.r * h.r;
  const double size = std::sqrt(area / (0.19 * triangles)); // Mesh_2 gives about 0.19 size^2 per triangle
  return fqm_test::to_mesh<Mesh>(fqm_test::rectangle_with_holes(4, 2, three_holes(), size));
}

// The plates with holes of the benchmark notes (Mesh_2), flat and curved, with their names.
inline std::vector<std::pair<std::string, fqm_test::Soup> > plates_with_holes()
{
  using fqm_test::Point_3;
  const fqm_test::Soup one = fqm_test::rectangle_with_holes(3, 2, {{1.5, 1.0, 0.45}}, 0.06);
  const fqm_test::Soup two = fqm_test::rectangle_with_holes(4, 2, {{1.0, 1.0, 0.4}, {3.0, 0.9, 0.3}}, 0.06);
  const fqm_test::Soup square = fqm_test::rectangle_with_holes(2, 2, {{1.0, 1.0, 0.3}}, 0.05);
  const fqm_test::Soup small = fqm_test::rectangle_with_holes(3, 2, {{1.0, 1.0, 0.2}}, 0.05);
  return {
    {"one hole, flat", one},
    {"one hole, saddle", fqm_test::mapped(one, [](const Point_3& p) { return fqm_test::on_saddle(p, 0.2, 1.5, 1.0); })},
    {"one hole, cylinder", fqm_test::mapped(one, [](const Point_3& p) { return fqm_test::on_cylinder(p, 2.0); })},
    {"two holes, flat", two},
    {"two holes, saddle", fqm_test::mapped(two, [](const Point_3& p) { return fqm_test::on_saddle(p, 0.15, 2.0, 1.0); })},
    {"square, small hole", square},
    {"off-centre small hole", small},
  };
}

inline double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Seconds of one factorisation (symbolic analysis included) + one solve of the Laplacian of the
// problem `P` (restricted to its free vertices), with the solver `Solver`: the unit the
// pipeline's times are compared with.
template <typename Solver>
double one_factorization_and_solve(const CGAL::Foliation_quad_meshing::internal::Star_map_problem& P)
{
  Solver solver;
  CGAL::Foliation_quad_meshing::internal::Signed_laplacian<Solver> L(P, solver);
  std::vector<int> labels(P.n, 0);
  L.assemble(labels, false);
  Eigen::VectorXd b = Eigen::VectorXd::Ones(Eigen::Index(L.size())), x;
  const double t0 = now();
  if(!L.factorize() || !L.solve(b, x)) std::printf("  (reference factorisation failed)\n");
  return now() - t0;
}

// The problem of the input's own Laplacian: the intrinsic Delaunay Laplacian of `m`, every
// boundary loop of `report` fixed (the plain method's system).
template <typename Mesh, typename Report>
CGAL::Foliation_quad_meshing::internal::Star_map_problem input_laplacian_problem(const Mesh& m, const Report& report)
{
  namespace FQMI = CGAL::Foliation_quad_meshing::internal;
  FQMI::Star_map_problem P;
  std::size_t flips;
  auto edges = FQMI::intrinsic_delaunay_weights(m, CGAL::parameters::default_values(), flips);
  P.fixed.assign(m.number_of_vertices(), -1);
  for(std::size_t i = 0; i < report.boundary_loops.size(); ++i)
    for(auto v : report.boundary_loops[i].vertices) P.fixed[std::size_t(v)] = int(i);
  for(auto& e : edges) e.w = (std::max)(e.w, 0.);
  P.set_edges(m.number_of_vertices(), edges);
  return P;
}

// Runs `f` in a child process and prints that process's peak memory (max RSS), so that each
// case is measured alone.
template <typename F>
void run_in_child_process(F f)
{
  std::fflush(stdout);
  const pid_t pid = fork();
  if(pid == 0) {
    f();
    std::fflush(stdout);
    _exit(0);
  }
  int status = 0;
  struct rusage ru;
  std::memset(&ru, 0, sizeof(ru));
  wait4(pid, &status, 0, &ru);
  std::printf("  peak memory (max RSS of the case's process, mesh generation included): %.0f MB\n", ru.ru_maxrss / 1024.);
}

} // namespace fqm_benchmark

#endif
