// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of the automatic star weights (issue 7): the entry points with equal weights
// (automatic_star_weights(false)) against their default (automatic weights, chosen with the
// tagging), side by side, on plates with holes (flat and curved). Time = the whole call, the
// fastest of three.
// Usage: benchmark_star_weights [number_of_quads]   (default 400)

#include <CGAL/corner_preserving_foliation_quad_mesh.h>

#include "benchmark_common.h"
#include "fqm_test_meshes.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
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
  double cv = 0, sj_min = 0, sj_mean = 0, aspect = 0, time = 0, objective = 0, search = 0;
  std::size_t evaluations = 0;
  std::string weights;
};

// One entry point call; `automatic` false: automatic_star_weights(false) (all weights 1).
template <typename Call>
Row run(Call call, bool automatic, double N)
{
  Row row;
  Surface_mesh quads;
  FQM::Foliation_quad_mesh_stage_timer timer;
  const auto np = FQMP::visitor(FQMP::automatic_star_weights(FQMP::number_of_quads(N), automatic), std::ref(timer));
  auto r = call(quads, np);
  if(!r.ok()) { std::fprintf(stderr, "failed: %s\n", r.message.c_str()); return row; }
  // the fastest of three runs (the output is deterministic; the machine is not quiet), by the
  // package's stage timer (the search's seconds summed over the taggings)
  double best = timer.timings().total, best_search = timer.timings().star_weights;
  for(int k = 0; k < 2; ++k) {
    Surface_mesh again;
    timer.reset();
    call(again, np);
    if(timer.timings().total < best) {
      best = timer.timings().total;
      best_search = timer.timings().star_weights;
    }
  }
  row.ok = true;
  row.tagging = r.tagging;
  row.quads = r.number_of_quads;
  row.cv = r.edge_length_variation;
  row.sj_min = r.quality.min_scaled_jacobian;
  row.sj_mean = r.quality.mean_scaled_jacobian;
  row.aspect = r.quality.max_aspect_ratio;
  row.objective = r.star_weight_objective;
  row.time = best;
  row.search = best_search;
  for(const auto& c : r.tagging_candidates) row.evaluations += c.number_of_weight_evaluations;
  char buf[32];
  for(double w : r.star_weights) { std::snprintf(buf, sizeof buf, "%s%.2f", row.weights.empty() ? "" : " ", w); row.weights += buf; }
  if(automatic) std::fprintf(stderr, "    %s\n", r.tagging_reason.c_str());
  return row;
}

void print(const std::string& name, const std::string& method, const char* mode, const Row& r, double N, double base)
{
  if(!r.ok) { std::printf("| %s | %s | %s | failed |\n", name.c_str(), method.c_str(), mode); return; }
  std::printf("| %s | %s | %s | %s | %d | %.3f | %.3f | %.3f | %.2f | %zu (%.2f) | %.3f | %zu | %.3f | %.3f | %.2f |\n",
              name.c_str(), method.c_str(), mode, r.weights.c_str(), r.tagging, r.cv, r.sj_min, r.sj_mean, r.aspect, r.quads,
              double(r.quads) / N, r.objective, r.evaluations, r.search, r.time, base > 0 ? r.time / base : 1.0);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  const double N = argc > 1 ? std::atof(argv[1]) : 400.;
  std::vector<Input> inputs;
  for(const auto& p : fqm_benchmark::plates_with_holes()) inputs.push_back({p.first, p.second});
  inputs.push_back({"rectangle (no hole)", fqm_test::rectangle_grid(3, 2, 45, 30)});
  std::printf("target %g quads\n\n", N);
  std::printf("| input | method | weights | chosen weights | tagging | edge CV | SJ min | SJ mean | aspect max | quads (/target) | objective | maps | search [s] | total [s] | time / equal |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for(const Input& in : inputs) {
    const Surface_mesh m = fqm_test::to_mesh<Surface_mesh>(in.soup);
    const auto corner = [&](Surface_mesh& q, const auto& np) { return CGAL::corner_preserving_foliation_quad_mesh(m, q, np); };
    const auto plain = [&](Surface_mesh& q, const auto& np) { return CGAL::foliation_quad_mesh(m, q, np); };
    const Row ce = run(corner, false, N), ca = run(corner, true, N);
    print(in.name + " (" + std::to_string(faces(m).size()) + " tri)", "corner", "equal", ce, N, ce.time);
    print(in.name, "corner", "auto", ca, N, ce.time);
    const Row pe = run(plain, false, N), pa = run(plain, true, N);
    print(in.name, "plain", "equal", pe, N, pe.time);
    print(in.name, "plain", "auto", pa, N, pe.time);
  }
  return 0;
}
