// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of the automatic star weights (issue 7): equal weights against the automatic
// choice of weights and tagging, side by side, on plates with holes (flat and curved).
// Usage: benchmark_star_weights [number_of_quads]   (default 400)

#include <CGAL/Foliation_quad_meshing/star_weights.h>

#include "fqm_test_meshes.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace FQM = CGAL::Foliation_quad_meshing;
namespace FQMP = CGAL::Foliation_quad_meshing::parameters;
using fqm_test::Point_3;
using fqm_test::Surface_mesh;

namespace {

struct Input
{
  std::string name;
  fqm_test::Soup soup;
};

struct Row
{
  bool ok = false;
  int tagging = -1;
  std::size_t quads = 0;
  double cv = 0, sj_min = 0, sj_mean = 0, aspect = 0, time = 0, objective = 0;
  std::string weights;
};

Row run_corner(const Surface_mesh& m, double N, bool automatic, bool even_first = true)
{
  Row row;
  const auto t0 = std::chrono::steady_clock::now();
  const auto rep = FQM::analyze_corner_preserving_feasibility(m);
  if(!rep.ok()) return row;
  Surface_mesh quads;
  FQM::Star_weight_and_tagging_choice c;
  if(automatic)
    c = FQM::choose_star_weights_and_tagging(m, rep, quads, FQMP::prefer_even_sizes(FQMP::number_of_quads(N), even_first));
  else {
    // equal weights; both taggings, the entry points' selection rule (quality first)
    FQM::Partial_double_cover<Surface_mesh> cover;
    FQM::make_partial_double_cover(m, rep, cover);
    c = FQM::choose_star_weights_and_tagging(
      m, rep, quads,
      FQMP::prefer_even_sizes(FQMP::boundary_weights(FQMP::number_of_quads(N), std::vector<double>(cover.number_of_boundaries(), 1.0)), false));
  }
  row.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if(!c.ok()) { std::fprintf(stderr, "failed: %s\n", c.message.c_str()); return row; }
  const auto& k = c.candidates[c.chosen];
  row.ok = true;
  row.tagging = c.tagging;
  row.quads = k.number_of_quads;
  row.cv = k.edge_length_variation;
  row.sj_min = k.quality.min_scaled_jacobian;
  row.sj_mean = k.quality.mean_scaled_jacobian;
  row.aspect = k.quality.max_aspect_ratio;
  row.objective = k.objective;
  char buf[32];
  for(double w : c.weights) { std::snprintf(buf, sizeof buf, "%s%.2f", row.weights.empty() ? "" : " ", w); row.weights += buf; }
  if(automatic && even_first)
    for(const auto& cand : c.candidates)
      std::fprintf(stderr, "    candidate: %s, %.2f s\n", cand.message.c_str(), cand.time);
  return row;
}

Row run_plain(const Surface_mesh& m, double N, bool automatic)
{
  Row row;
  const auto t0 = std::chrono::steady_clock::now();
  const auto rep = FQM::analyze_plain_foliation_feasibility(m);
  if(!rep.ok()) return row;
  std::vector<double> w(rep.boundary_loops.size(), 1.0);
  if(automatic) {
    const auto c = FQM::choose_plain_star_weights(m, rep);
    if(!c.ok()) return row;
    w = c.weights;
    row.objective = c.objective;
  }
  const auto star = FQM::make_plain_metric_star_graph(rep, FQMP::boundary_weights(w));
  auto phi = get(CGAL::dynamic_vertex_property_t<FQM::Star_point>(), m);
  if(!FQM::compute_plain_harmonic_map(m, rep, star, phi).ok()) return row;
  if(!automatic) row.objective = FQM::evaluate_star_weight_objective(m, phi);
  const auto fs = FQM::compute_foliation_structure(m, star, phi);
  if(!fs.ok()) return row;
  Surface_mesh quads;
  const auto r = FQM::extract_quad_mesh(fs, quads, FQMP::number_of_quads(N));
  if(!r.ok()) return row;
  const auto q = FQM::evaluate_quad_mesh_quality(quads, m, FQM::Method::PLAIN);
  row.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  row.ok = true;
  row.quads = r.number_of_quads;
  row.cv = FQM::edge_length_variation(quads);
  row.sj_min = q.min_scaled_jacobian;
  row.sj_mean = q.mean_scaled_jacobian;
  row.aspect = q.max_aspect_ratio;
  char buf[32];
  for(double x : w) { std::snprintf(buf, sizeof buf, "%s%.2f", row.weights.empty() ? "" : " ", x); row.weights += buf; }
  return row;
}

void print(const std::string& name, const std::string& method, const char* mode, const Row& r, double N)
{
  if(!r.ok) { std::printf("| %s | %s | %s | failed |\n", name.c_str(), method.c_str(), mode); return; }
  std::printf("| %s | %s | %s | %s | %d | %.3f | %.3f | %.3f | %.2f | %zu (%.2f) | %.3f | %.3f |\n", name.c_str(),
              method.c_str(), mode, r.weights.c_str(), r.tagging, r.cv, r.sj_min, r.sj_mean, r.aspect, r.quads,
              double(r.quads) / N, r.objective, r.time);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  const double N = argc > 1 ? std::atof(argv[1]) : 400.;
  const fqm_test::Soup one = fqm_test::rectangle_with_holes(3, 2, {{1.5, 1.0, 0.45}}, 0.06);
  const fqm_test::Soup two = fqm_test::rectangle_with_holes(4, 2, {{1.0, 1.0, 0.4}, {3.0, 0.9, 0.3}}, 0.06);
  const fqm_test::Soup square = fqm_test::rectangle_with_holes(2, 2, {{1.0, 1.0, 0.3}}, 0.05);
  const fqm_test::Soup small = fqm_test::rectangle_with_holes(3, 2, {{1.0, 1.0, 0.2}}, 0.05);
  std::vector<Input> inputs = {
    {"one hole, flat", one},
    {"one hole, saddle", fqm_test::mapped(one, [](const Point_3& p) { return fqm_test::on_saddle(p, 0.2, 1.5, 1.0); })},
    {"one hole, cylinder", fqm_test::mapped(one, [](const Point_3& p) { return fqm_test::on_cylinder(p, 2.0); })},
    {"two holes, flat", two},
    {"two holes, saddle", fqm_test::mapped(two, [](const Point_3& p) { return fqm_test::on_saddle(p, 0.15, 2.0, 1.0); })},
    {"square, small hole", square},
    {"off-centre small hole", small},
    {"rectangle (no hole)", fqm_test::rectangle_grid(3, 2, 45, 30)},
  };
  std::printf("target %g quads\n\n", N);
  std::printf("| input | method | weights | chosen weights | tagging | edge CV | SJ min | SJ mean | aspect max | quads (/target) | objective | time [s] |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for(const Input& in : inputs) {
    const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(in.soup);
    print(in.name + " (" + std::to_string(faces(m).size()) + " tri)", "corner", "equal", run_corner(m, N, false), N);
    print(in.name, "corner", "auto", run_corner(m, N, true), N);
    print(in.name, "corner", "auto, quality-first", run_corner(m, N, true, false), N);
  }
  for(std::size_t i : {std::size_t(0), std::size_t(3), std::size_t(4)}) {
    const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(inputs[i].soup);
    print(inputs[i].name, "plain", "equal", run_plain(m, N, false), N);
    print(inputs[i].name, "plain", "auto", run_plain(m, N, true), N);
  }
  return 0;
}
