// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of the smoothing post-pass (issue 16): the entry points at their defaults with
// smooth_quad_mesh(false) and with the pass (the default), side by side, on plates with holes
// (generated flat and curved, and the bundled files). Times: of the call with the candidates one
// after the other.
// A second table: the sizing field (a grading along x) against the uniform size.
// Usage: benchmark_smoothing [--grid-steps one|local] [file.off|.stl ...]   (files meshed by the plain method when the
// corner-preserving one refuses them; data/*.geo are Gmsh plates: gmsh -2 F.geo -format stl -o F.stl)

#include <CGAL/corner_preserving_foliation_quad_mesh.h>
#include <CGAL/Foliation_quad_meshing/IO/read_triangle_mesh.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include "benchmark_common.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace FQM = CGAL::Foliation_quad_meshing;
namespace FQMP = CGAL::Foliation_quad_meshing::parameters;
using fqm_test::Point_3;
using fqm_test::Surface_mesh;

namespace {

typedef FQM::Foliation_quad_mesh_result<Surface_mesh> Result;

int grid_steps = -1; // --grid-steps one|local: every call with local_grid_steps(false|true); else the default (both tried)

// The symmetric Hausdorff distance between the input and the quad mesh (split into triangles),
// sampled, relative to the input's bounding box diagonal.
double hausdorff(const Surface_mesh& m, Surface_mesh quads)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  PMP::triangulate_faces(quads);
  const CGAL::Bbox_3 b = PMP::bbox(m);
  const double diag = std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) + CGAL::square(b.zmax() - b.zmin()));
  const double d = PMP::approximate_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(
    m, quads, CGAL::parameters::number_of_points_per_area_unit(4e4 / (diag * diag)),
    CGAL::parameters::number_of_points_per_area_unit(4e4 / (diag * diag)));
  return d / diag;
}

// Two calls: the default one (the candidates on two threads at once), whose mesh and measures the
// row reports, and the same call with the candidates one after the other (the same output), whose
// wall time is the call's work and gives the timings (the faster of two such calls, by the
// package's stage timer). And the Hausdorff distance of the mesh.
struct Timed
{
  Result result;
  FQM::Foliation_quad_mesh_timings timings;
};

template <typename Call>
Timed run(const Surface_mesh& m, Call call, bool smooth, double& distance)
{
  const auto np = FQMP::smooth_quad_mesh(smooth);
  const auto once = [&](Surface_mesh& q, bool parallel, FQM::Foliation_quad_mesh_stage_timer& timer) {
    const auto pnp = FQMP::parallel_taggings(FQMP::visitor(np, std::ref(timer)), parallel);
    return grid_steps < 0 ? call(q, pnp) : call(q, FQMP::local_grid_steps(pnp, grid_steps == 1));
  };
  Surface_mesh quads;
  FQM::Foliation_quad_mesh_stage_timer first;
  Timed r{once(quads, true, first), {}};
  for(int i = 0; i < 2; ++i) { // the faster of two (the machine is not quiet)
    Surface_mesh again;
    FQM::Foliation_quad_mesh_stage_timer timer;
    once(again, false, timer);
    if(i == 0 || timer.timings().total < r.timings.total) r.timings = timer.timings();
  }
  distance = r.result.ok() ? hausdorff(m, quads) : -1;
  return r;
}

// One row: the measures of the kept mesh without and with the pass, the pass's own report on the
// kept mesh, and the time of the pass (all candidates) against the whole call.
void row(const std::string& name, const Surface_mesh& m)
{
  Surface_mesh probe; // the corner-preserving method when it serves the input (reflex corners included)
  const bool plain = !CGAL::corner_preserving_foliation_quad_mesh(m, probe).ok();
  const auto call = [&](Surface_mesh& q, const auto& np) {
    return plain ? CGAL::foliation_quad_mesh(m, q, np) : CGAL::corner_preserving_foliation_quad_mesh(m, q, np);
  };
  double d_off = 0, d_on = 0;
  const Timed timed_off = run(m, call, false, d_off), timed_on = run(m, call, true, d_on);
  const Result &off = timed_off.result, &on = timed_on.result;
  if(!off.ok() || !on.ok()) {
    std::printf("| %s | %s | failed: %s / %s |\n", name.c_str(), plain ? "plain" : "corner", off.message.c_str(),
                on.message.c_str());
    return;
  }
  const auto& s = on.smoothing;
  const double pass = timed_on.timings.smoothing; // every candidate and size tried
  // the share of the sequential call's wall time
  const double work = timed_on.timings.total;
  std::printf("| %s (%zu tri) | %s | %zu / %zu | %.3f / %.3f | %.3f / %.3f | %.3f / %.3f | %.2f / %.2f | %.3f -> %.3f, %.3f -> %.3f, "
              "%.2f -> %.2f | %.1e | %.1e / %.1e | %zu | %.3f | %.3f / %.3f | %.0f%% |\n",
              name.c_str(), faces(m).size(), plain ? "plain" : "corner", off.number_of_quads, on.number_of_quads,
              off.edge_length_variation, on.edge_length_variation, off.quality.min_scaled_jacobian, on.quality.min_scaled_jacobian,
              off.quality.mean_scaled_jacobian, on.quality.mean_scaled_jacobian, off.quality.max_aspect_ratio, on.quality.max_aspect_ratio,
              s.edge_length_variation_before, s.edge_length_variation_after, s.min_scaled_jacobian_before,
              s.min_scaled_jacobian_after, s.max_aspect_ratio_before, s.max_aspect_ratio_after, on.quality.max_distance_to_surface,
              d_off, d_on,
              s.iterations, pass, timed_off.timings.total, work, 100. * pass / work);
  std::fflush(stdout);
}

// The sizing field (user manual, "Size Control"): a field growing linearly along x by a factor 3
// across the bounding box (2 between the centres of its thirds), scaled to the quad count of the
// default run; the ratio of the mean edge lengths of the right and left thirds, against the
// default run's.
void sizing_row(const std::string& name, const Surface_mesh& m)
{
  Surface_mesh probe;
  FQM::Foliation_quad_mesh_stage_timer t0, t1;
  const Result even = CGAL::corner_preserving_foliation_quad_mesh(m, probe, FQMP::visitor(std::ref(t0)));
  const bool plain = !even.ok();
  Surface_mesh q0, q1;
  if(plain) t0.reset();
  const Result r0 = plain ? CGAL::foliation_quad_mesh(m, q0, FQMP::visitor(std::ref(t0))) : even;
  if(!plain) q0 = probe;
  const CGAL::Bbox_3 b = CGAL::Polygon_mesh_processing::bbox(m);
  const double x0 = b.xmin(), w = b.xmax() - b.xmin();
  const auto field = [=](const Point_3& p) { return 1 + 2 * (p.x() - x0) / w; };
  const auto np = FQMP::visitor(FQMP::number_of_quads(FQMP::sizing_field(field), double(r0.number_of_quads)), std::ref(t1));
  const Result r1 = plain ? CGAL::foliation_quad_mesh(m, q1, np) : CGAL::corner_preserving_foliation_quad_mesh(m, q1, np);
  if(!r0.ok() || !r1.ok()) {
    std::printf("| %s | %s | failed: %s / %s |\n", name.c_str(), plain ? "plain" : "corner", r0.message.c_str(), r1.message.c_str());
    return;
  }
  const auto ratio = [&](const Surface_mesh& q) { return fqm_test::mean_edge_length_in(q, x0 + 2 * w / 3, x0 + w) / fqm_test::mean_edge_length_in(q, x0, x0 + w / 3); };
  std::printf("| %s | %s | %zu / %zu | %.2f / %.2f | %.3f | %.3f / %.3f | %.2f / %.2f | %s | %.3f / %.3f |\n", name.c_str(),
              plain ? "plain" : "corner", r0.number_of_quads, r1.number_of_quads, ratio(q0), ratio(q1),
              r1.edge_length_variation, r0.quality.min_scaled_jacobian, r1.quality.min_scaled_jacobian, r0.quality.max_aspect_ratio,
              r1.quality.max_aspect_ratio, r1.quality.satisfies_output_contract() ? "yes" : "NO", t0.timings().total, t1.timings().total);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  std::printf("| input | method | quads off / on | edge CV off / on | SJ min off / on | SJ mean off / on | aspect max off / on "
              "| pass on the kept mesh: CV, SJ min, aspect | max distance / diag | Hausdorff / diag off / on | sweeps | pass, all candidates [s] | total off / on [s], sequential | pass share of the sequential call |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<std::string> files;
  for(int i = 1; i < argc; ++i) {
    if(std::string(argv[i]) == "--grid-steps" && i + 1 < argc) grid_steps = std::string(argv[++i]) == "local" ? 1 : 0;
    else files.push_back(argv[i]);
  }
  for(const auto& in : fqm_benchmark::plates_with_holes()) row(in.first, fqm_test::to_mesh<Surface_mesh>(in.second));
  for(const std::string& file : files) {
    Surface_mesh m;
    const auto report = FQM::read_triangle_mesh(file, m);
    if(!report.ok()) { std::printf("| %s | unreadable: %s |\n", file.c_str(), report.message.c_str()); continue; }
    const std::string& path = file;
    row(path.substr(path.find_last_of('/') + 1), m);
  }
  std::printf("\n| input | method | quads uniform / field | right / left third mean edge, uniform / field (asked: 2) "
              "| edge CV over the field | SJ min uniform / field | aspect max uniform / field | contract | time uniform / field [s] |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for(const auto& in : fqm_benchmark::plates_with_holes()) sizing_row(in.first, fqm_test::to_mesh<Surface_mesh>(in.second));
  for(const std::string& path : files) {
    Surface_mesh m;
    if(!FQM::read_triangle_mesh(path, m).ok()) continue;
    sizing_row(path.substr(path.find_last_of('/') + 1), m);
  }
  return 0;
}
