// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Scale benchmark of the whole pipeline (issues 6 and 13): the entry points at their defaults
// (automatic weights, both taggings for the corner method) on the 4 x 2 rectangle with three
// holes at about 10k, 100k and 1M triangles, with the time of every stage, the peak memory of
// each case (its own child process), and the ratio of the whole call to one factorisation +
// solve of the input's own Laplacian measured in the same process. The weight searches are
// then run once more on their own to count their maps, factorisations, back substitutions and
// sweeps (the entry point's report counts the evaluations only), at the defaults (above 20,000
// faces on a simplified copy) and on the surface itself (weight_search_face_limit(0)), and the
// chosen weights compared by their objective on the surface (up to 100k triangles). The corner method runs
// both ways, its taggings at once (parallel_taggings, the default) and one after the other, in
// the same process: wall and CPU seconds, the peak resident memory of each call, and whether the
// outputs are identical.
//
//   benchmark_pipeline [max_triangles] [quads]      (defaults 1e6 and 2000)

#include "benchmark_common.h"

#include <CGAL/corner_preserving_foliation_quad_mesh.h>

#include <Eigen/SparseCholesky>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace FQM = CGAL::Foliation_quad_meshing;
typedef fqm_test::Surface_mesh Mesh;
typedef fqm_test::Point_3 FQM_point;

namespace {

void print_search(const char* what, const FQM::Star_weight_choice& w)
{
  std::printf("  search %s: %.3f s on %zu faces, %zu evaluations (%zu maps, %zu superpositions of %zu models), %zu factorisations, "
              "%zu solves, %zu sweeps, objective %.9f, weights",
              what, w.time, w.number_of_search_faces, w.number_of_evaluations, w.number_of_maps, w.number_of_superpositions,
              w.number_of_models, w.number_of_factorizations, w.number_of_solves, w.number_of_sweeps, w.objective);
  for(double x : w.weights) std::printf(" %.6f", x);
  std::printf("\n");
}

// Both searches: the default and the search on the surface itself; the largest relative
// difference of the chosen weights, and of the objectives each search reports (its own mesh's).
void compare_searches(const char* what, const FQM::Star_weight_choice& a, const FQM::Star_weight_choice& b)
{
  print_search(what, a);
  print_search("  (on the surface itself)", b);
  double d = a.weights.size() == b.weights.size() ? 0 : 1;
  for(std::size_t i = 0; i < a.weights.size() && i < b.weights.size(); ++i)
    d = (std::max)(d, std::abs(a.weights[i] - b.weights[i]) / b.weights[i]);
  std::printf("  largest relative difference of the chosen weights: %.3g; objective difference %.3g\n", d,
              a.objective - b.objective);
}

// The CPU seconds of the process (every thread), user and system.
double cpu_seconds()
{
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

// The process's resident memory in MB, now ("VmRSS") or at its peak ("VmHWM"); -1 if unknown.
double resident_mb(const std::string& field)
{
  std::ifstream in("/proc/self/status");
  std::string line;
  while(std::getline(in, line))
    if(line.compare(0, field.size() + 1, field + ":") == 0) return std::atof(line.c_str() + field.size() + 1) / 1024.;
  return -1;
}

// Restarts the peak at the current resident memory (Linux 4.0 and later), so that the peak of a
// call is its own: that of the memory it takes beyond what the process already holds.
void reset_peak_memory() { std::ofstream("/proc/self/clear_refs") << "5"; }

// The points and the faces of a mesh, to compare two outputs exactly.
std::pair<std::vector<FQM_point>, std::vector<std::vector<std::size_t> > > arrays(const Mesh& m)
{
  std::vector<FQM_point> points;
  for(auto v : vertices(m)) points.push_back(m.point(v));
  std::vector<std::vector<std::size_t> > polygons;
  for(auto f : faces(m)) {
    polygons.emplace_back();
    for(auto v : vertices_around_face(halfedge(f, m), m)) polygons.back().push_back(std::size_t(v));
  }
  return {points, polygons};
}

void run_case(const std::string& method, double triangles, double quads)
{
  const Mesh mesh = fqm_benchmark::three_hole_plate<Mesh>(triangles);
  Mesh out;
  const auto np = FQM::parameters::number_of_quads(quads);
  const double rss0 = resident_mb("VmRSS"), cpu0 = cpu_seconds();
  reset_peak_memory();
  FQM::Foliation_quad_mesh_stage_timer timer;
  const auto timed = FQM::parameters::visitor(np, std::ref(timer));
  const auto r = method == "corner" ? CGAL::corner_preserving_foliation_quad_mesh(mesh, out, timed)
                                    : CGAL::foliation_quad_mesh(mesh, out, timed);
  const double cpu = cpu_seconds() - cpu0, peak = resident_mb("VmHWM");
  const double t_one = fqm_benchmark::one_factorization_and_solve<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > >(
    fqm_benchmark::input_laplacian_problem(mesh, r.feasibility));
  // (the stages summed over the configurations tried: with the taggings at once, more than the wall clock)
  const FQM::Foliation_quad_mesh_timings& t = timer.timings();
  std::printf("  %zu triangles: %s, %zu quads, %zu singularities, min/mean SJ %.3f/%.3f, max aspect %.2f\n",
              mesh.number_of_faces(), FQM::status_name(r.status), r.number_of_quads, r.number_of_singularities,
              r.quality.min_scaled_jacobian, r.quality.mean_scaled_jacobian, r.quality.max_aspect_ratio);
  std::printf("  seconds: feasibility %.2f, cover %.2f, star weights %.2f, star %.3f, harmonic map %.2f (%zu factorisations, "
              "%zu solves), foliation %.2f, quads %.2f, quality %.2f, total %.2f\n",
              t.feasibility, t.cover, t.star_weights, t.star_graph, t.harmonic_map, r.harmonic_map.factorizations,
              r.harmonic_map.solves, t.foliation, t.quad_extraction, t.quality, t.total);
  std::printf("  one factorisation + solve of the input's Laplacian: %.3f s; total / that: %.1f\n", t_one, t.total / t_one);
  for(const auto& c : r.tagging_candidates) {
    std::printf("  candidate (tagging %d) weights", c.tagging);
    for(double w : c.star_weights) std::printf(" %.4f", w);
    std::printf(" (%zu evaluations, objective %.6f)\n", c.number_of_weight_evaluations, c.objective);
  }
  if(method == "corner") {
    // the same call with the taggings one after the other
    Mesh seq_out;
    const double seq_rss0 = resident_mb("VmRSS"), seq_cpu0 = cpu_seconds();
    reset_peak_memory();
    FQM::Foliation_quad_mesh_stage_timer seq_timer;
    const auto s = CGAL::corner_preserving_foliation_quad_mesh(
      mesh, seq_out, FQM::parameters::parallel_taggings(FQM::parameters::visitor(np, std::ref(seq_timer)), false));
    const double seq_total = seq_timer.timings().total;
    const double seq_cpu = cpu_seconds() - seq_cpu0, seq_peak = resident_mb("VmHWM");
    bool same = r.status == s.status && r.tagging == s.tagging && r.tagging_reason == s.tagging_reason &&
                r.tagging_candidates.size() == s.tagging_candidates.size() && arrays(out) == arrays(seq_out);
    for(std::size_t i = 0; same && i < r.tagging_candidates.size(); ++i) {
      const auto &a = r.tagging_candidates[i], &b = s.tagging_candidates[i];
      same = a.status == b.status && a.tagging == b.tagging && a.number_of_quads == b.number_of_quads &&
             a.star_weights == b.star_weights && a.objective == b.objective;
    }
    std::printf("  taggings at once: %.2f s wall, %.2f s CPU, peak %.0f MB (from %.0f MB), total / 1 f+s %.1f\n", t.total, cpu,
                peak, rss0, t.total / t_one);
    std::printf("  one after the other: %.2f s wall, %.2f s CPU, peak %.0f MB (from %.0f MB), total / 1 f+s %.1f\n", seq_total,
                seq_cpu, seq_peak, seq_rss0, seq_total / t_one);
    std::printf("  speed-up %.2f; outputs (mesh, kept tagging, candidates) %s\n", seq_total / t.total,
                same ? "identical" : "DIFFERENT");
  }
  // The default search (on a simplified copy above weight_search_face_limit faces) against the
  // search on the surface itself, each judged by the objective of its weights' map on the surface.
  // (The search on the surface at 1M triangles takes minutes: compared up to 100k triangles only.)
  if(mesh.number_of_faces() > 200000) return;
  const auto on_surface = FQM::parameters::weight_search_face_limit(std::size_t(0));
  if(method == "corner") {
    for(int tagging : {0, 1}) {
      FQM::Partial_double_cover<Mesh> cover;
      if(FQM::make_partial_double_cover(mesh, r.feasibility, cover, FQM::parameters::tagging(tagging)) != FQM::Status::OK) continue;
      const auto a = FQM::choose_star_weights(cover), b = FQM::choose_star_weights(cover, on_surface);
      compare_searches(tagging == 0 ? "tagging 0" : "tagging 1", a, b);
      const auto objective = [&](const std::vector<double>& w) {
        const auto star = FQM::make_metric_star_graph(cover, FQM::parameters::boundary_weights(w));
        std::vector<FQM::Star_point> phi(cover.mesh().number_of_vertices());
        FQM::compute_cover_harmonic_map(cover, star, CGAL::make_property_map(phi));
        return FQM::evaluate_star_weight_objective(cover.mesh(), CGAL::make_property_map(phi));
      };
      std::printf("  objective on the surface: default search %.6f, search on the surface %.6f\n", objective(a.weights),
                  objective(b.weights));
    }
  } else {
    const auto a = FQM::choose_plain_star_weights(mesh, r.feasibility);
    const auto b = FQM::choose_plain_star_weights(mesh, r.feasibility, on_surface);
    compare_searches("plain", a, b);
    const auto objective = [&](const std::vector<double>& w) {
      const auto star = FQM::make_plain_metric_star_graph(r.feasibility, FQM::parameters::boundary_weights(w));
      auto phi = get(CGAL::dynamic_vertex_property_t<FQM::Star_point>(), mesh);
      FQM::compute_plain_harmonic_map(mesh, r.feasibility, star, phi);
      return FQM::evaluate_star_weight_objective(mesh, phi);
    };
    std::printf("  objective on the surface: default search %.6f, search on the surface %.6f\n", objective(a.weights),
                objective(b.weights));
  }
}

} // namespace

int main(int argc, char** argv)
{
  const double max_triangles = argc > 1 ? std::atof(argv[1]) : 1e6;
  const double quads = argc > 2 ? std::atof(argv[2]) : 2000;
  std::printf("whole pipeline, %.0f quads requested (both taggings tried for the corner method)\n", quads);
  for(double n : {1e4, 1e5, 1e6}) {
    if(n > max_triangles) break;
    for(const std::string method : {"corner", "plain"}) {
      std::printf("%s method, about %.0f triangles:\n", method.c_str(), n);
      fqm_benchmark::run_in_child_process([&] { run_case(method, n, quads); });
    }
  }
  return EXIT_SUCCESS;
}
