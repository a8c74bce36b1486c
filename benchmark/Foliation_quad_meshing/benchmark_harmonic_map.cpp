// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of step 5 (not a test): the graph-valued harmonic map on a rectangle with holes
// (plain method) and on its partial double cover, at about 10k, 100k and 1M triangles.
// For each case it prints the time of the harmonic map, the time of one factorisation +
// solve of the same Laplacian with the same sparse solver in the same run, their ratio, the
// number of factorisations and the peak memory (each case runs in its own child process, so
// the peak resident set size is the case's own).
//
// usage: benchmark_harmonic_map [ldlt|cholmod] [max_triangles]

#include <CGAL/Foliation_quad_meshing/graph_valued_harmonic_map.h>
#include <CGAL/Foliation_quad_meshing/partial_double_cover.h>

#include "benchmark_common.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace FQM = CGAL::Foliation_quad_meshing;
namespace FQMP = CGAL::Foliation_quad_meshing::parameters;
typedef fqm_test::Surface_mesh Mesh;
typedef Eigen::SparseMatrix<double> Matrix;

namespace {

Mesh domain(double triangles) { return fqm_benchmark::three_hole_plate<Mesh>(triangles); }

template <typename Solver>
void report(const char* what, std::size_t triangles, std::size_t vertices, const FQM::Harmonic_map_report& r,
            double t_one)
{
  std::printf("%-22s %9zu triangles %9zu vertices | map %8.3f s (laplacian %.3f, start %.3f, solves %.3f, sweeps %.3f) | "
              "1 fact+solve %7.3f s | ratio %5.2f | %zu fact, %zu solves, %zu sweeps | %s, residual %.1e\n",
              what, triangles, vertices, r.time_total, r.time_laplacian, r.time_start, r.time_factorizations, r.time_sweeps,
              t_one, r.time_total / t_one, r.factorizations, r.solves, r.sweeps, FQM::status_name(r.status), r.residual);
  std::fflush(stdout);
}

template <typename Solver>
void plain_case(double triangles)
{
  const double t0 = fqm_benchmark::now();
  Mesh m = domain(triangles);
  const auto rep = FQM::analyze_plain_foliation_feasibility(m);
  std::vector<double> w = {1.0, 0.6, 0.8, 0.4}; // by loop order of the report
  w.resize(rep.boundary_loops.size(), 1.0);
  const auto star = FQM::make_plain_metric_star_graph(rep, FQMP::boundary_weights(w));
  std::printf("  [mesh generated in %.1f s]\n", fqm_benchmark::now() - t0);
  auto phi = m.add_property_map<Mesh::Vertex_index, FQM::Star_point>("v:phi").first;
  const auto r = FQM::compute_plain_harmonic_map(m, rep, star, phi,
                   CGAL::parameters::sparse_linear_solver(CGAL::Eigen_solver_traits<Solver>()));
  // the same Laplacian
  const double t_one = fqm_benchmark::one_factorization_and_solve<Solver>(fqm_benchmark::input_laplacian_problem(m, rep));
  report<Solver>("plain (input)", m.number_of_faces(), m.number_of_vertices(), r, t_one);
}

template <typename Solver>
void cover_case(double cover_triangles)
{
  const double t0 = fqm_benchmark::now();
  Mesh m = domain(cover_triangles / 2);
  const auto rep = FQM::analyze_corner_preserving_feasibility(m);
  if(!rep.ok()) { std::printf("  infeasible: %s\n", rep.message.c_str()); return; }
  FQM::Partial_double_cover<Mesh> cover;
  if(FQM::make_partial_double_cover(m, rep, cover, FQMP::tagging(0)) != FQM::Status::OK) {
    std::printf("  cover failed: %s\n", cover.message().c_str());
    return;
  }
  std::vector<double> w;
  for(const auto& b : cover.boundaries())
    w.push_back(b.kind == FQM::Partial_double_cover<Mesh>::Boundary_kind::CORNER_FREE_LOOP ? 0.6 + 0.2 * double(b.input_loop % 3) : 1.0);
  const FQM::Metric_star_graph star = FQM::make_metric_star_graph(cover.boundary_partners(), FQMP::boundary_weights(w));
  std::printf("  [mesh and cover generated in %.1f s]\n", fqm_benchmark::now() - t0);
  const auto& D = cover.mesh();
  std::vector<FQM::Star_point> phi(D.number_of_vertices());
  const auto solver = CGAL::parameters::sparse_linear_solver(CGAL::Eigen_solver_traits<Solver>());
  const auto r = FQM::compute_cover_harmonic_map(cover, star, CGAL::make_property_map(phi),
                                                 FQMP::solve_on_one_sheet(solver, false));
  // the Laplacian of D: the mirror of the sheet's
  FQM::internal::Star_map_problem P;
  {
    std::size_t flips;
    auto sedges = FQM::internal::sheet_weights(cover, CGAL::parameters::default_values(), flips);
    std::vector<FQM::internal::Weighted_edge> dedges;
    for(const auto& e : sedges)
      for(int k = 0; k < 2; ++k)
        dedges.push_back({std::size_t(cover.cover_vertex(Mesh::Vertex_index(Mesh::size_type(e.i)), k)),
                          std::size_t(cover.cover_vertex(Mesh::Vertex_index(Mesh::size_type(e.j)), k)), std::max(e.w, 0.), false});
    P.fixed.assign(D.number_of_vertices(), -1);
    for(auto d : vertices(D)) P.fixed[std::size_t(d)] = cover.boundary_of(d);
    P.set_edges(D.number_of_vertices(), dedges);
  }
  const double t_one = fqm_benchmark::one_factorization_and_solve<Solver>(P);
  report<Solver>("cover D", D.number_of_faces(), D.number_of_vertices(), r, t_one);

  // the fast path: the one-sheet problem (half the unknowns), ratio against D's factorisation
  std::vector<FQM::Star_point> phi2(D.number_of_vertices());
  const auto r2 = FQM::compute_cover_harmonic_map(cover, star, CGAL::make_property_map(phi2), solver);
  double diff = 0;
  for(std::size_t i = 0; i < phi.size(); ++i) diff = std::max(diff, FQM::star_distance(phi[i], phi2[i]));
  report<Solver>("cover via one sheet", D.number_of_faces(), D.number_of_vertices(), r2, t_one);
  std::printf("  energies: D %.12g, via one sheet %.12g (relative difference %.1e), max value difference %.1e\n",
              r.energy, r2.energy, std::abs(r.energy - r2.energy) / r.energy, diff);
}

template <typename Solver>
void run_case(const std::string& kind, double n)
{
  if(kind == "plain") plain_case<Solver>(n);
  else cover_case<Solver>(n);
}

} // namespace

int main(int argc, char** argv)
{
  const std::string solver = argc > 1 ? argv[1] : "ldlt";
  const double max_triangles = argc > 2 ? std::atof(argv[2]) : 1e6;
#ifndef CGAL_FQM_USE_CHOLMOD
  if(solver == "cholmod") { std::printf("CHOLMOD is not available in this build\n"); return EXIT_FAILURE; }
#endif
  std::printf("harmonic map benchmark, solver %s\n", solver.c_str());
  for(double n : {1e4, 1e5, 1e6}) {
    if(n > max_triangles) break;
    for(const std::string kind : {"plain", "cover"}) {
      std::printf("%s, about %.0f triangles:\n", kind.c_str(), n);
      fqm_benchmark::run_in_child_process([&] {
        if(solver == "ldlt") run_case<Eigen::SimplicialLDLT<Matrix> >(kind, n);
#ifdef CGAL_FQM_USE_CHOLMOD
        else run_case<Eigen::CholmodSupernodalLLT<Matrix> >(kind, n);
#endif
      });
    }
  }
  return EXIT_SUCCESS;
}
