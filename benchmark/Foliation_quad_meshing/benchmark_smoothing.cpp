// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of the smoothing post-pass (issue 16): the entry points at their defaults with
// smooth_quad_mesh(false) and with the pass (the default), side by side, on plates with holes
// (generated flat and curved, and the bundled files). Time = the whole call, the faster of two.
// Usage: benchmark_smoothing [file.off|.stl ...]   (files meshed by the plain method when the
// corner-preserving one refuses them; data/*.geo are Gmsh plates: gmsh -2 F.geo -format stl -o F.stl)

#include <CGAL/corner_preserving_foliation_quad_mesh.h>
#include <CGAL/Foliation_quad_meshing/IO/read_triangle_mesh.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include "benchmark_common.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace FQM = CGAL::Foliation_quad_meshing;
namespace FQMP = CGAL::Foliation_quad_meshing::parameters;
using fqm_test::Point_3;
using fqm_test::Surface_mesh;

namespace {

typedef FQM::Foliation_quad_mesh_result<Surface_mesh> Result;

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

// The faster of two identical calls (the output is deterministic; the machine is not quiet), and
// the Hausdorff distance of its mesh.
template <typename Call>
Result run(const Surface_mesh& m, Call call, bool smooth, double& distance)
{
  Surface_mesh quads;
  Result r = call(quads, FQMP::smooth_quad_mesh(smooth));
  Surface_mesh again;
  const Result t = call(again, FQMP::smooth_quad_mesh(smooth));
  if(t.timings.total < r.timings.total) r.timings = t.timings; // the timings of the faster call, all of them
  distance = r.ok() ? hausdorff(m, quads) : -1;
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
  const Result off = run(m, call, false, d_off), on = run(m, call, true, d_on);
  if(!off.ok() || !on.ok()) {
    std::printf("| %s | %s | failed: %s / %s |\n", name.c_str(), plain ? "plain" : "corner", off.message.c_str(),
                on.message.c_str());
    return;
  }
  const auto& s = on.smoothing;
  const double pass = on.timings.smoothing; // every candidate and size tried
  std::printf("| %s (%zu tri) | %s | %zu / %zu | %.3f / %.3f | %.3f / %.3f | %.3f / %.3f | %.2f / %.2f | %.3f -> %.3f, %.3f -> %.3f, "
              "%.2f -> %.2f | %.1e | %.1e / %.1e | %zu | %.3f | %.3f / %.3f | %.0f%% |\n",
              name.c_str(), faces(m).size(), plain ? "plain" : "corner", off.number_of_quads, on.number_of_quads,
              off.edge_length_variation, on.edge_length_variation, off.min_scaled_jacobian, on.min_scaled_jacobian,
              off.mean_scaled_jacobian, on.mean_scaled_jacobian, off.max_aspect_ratio, on.max_aspect_ratio,
              s.edge_length_variation_before, s.edge_length_variation_after, s.min_scaled_jacobian_before,
              s.min_scaled_jacobian_after, s.max_aspect_ratio_before, s.max_aspect_ratio_after, on.quality.max_distance_to_surface,
              d_off, d_on,
              s.iterations, pass, off.timings.total, on.timings.total, 100. * pass / on.timings.total);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  std::printf("| input | method | quads off / on | edge CV off / on | SJ min off / on | SJ mean off / on | aspect max off / on "
              "| pass on the kept mesh: CV, SJ min, aspect | max distance / diag | Hausdorff / diag off / on | sweeps | pass, all candidates [s] | total off / on [s] | pass share |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for(const auto& in : fqm_benchmark::plates_with_holes()) row(in.first, fqm_test::to_mesh<Surface_mesh>(in.second));
  for(int i = 1; i < argc; ++i) {
    Surface_mesh m;
    const auto report = FQM::read_triangle_mesh(argv[i], m);
    if(!report.ok()) { std::printf("| %s | unreadable: %s |\n", argv[i], report.message.c_str()); continue; }
    const std::string path = argv[i];
    row(path.substr(path.find_last_of('/') + 1), m);
  }
  return 0;
}
