// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Scale benchmark of the whole pipeline (issue 6): the entry points on the 4 x 2 rectangle
// with three holes at about 10k, 100k and 1M triangles, corner-preserving and plain, with the
// time of every stage and the peak memory of each case (its own child process).
//
//   benchmark_pipeline [max_triangles] [quads]      (defaults 1e6 and 2000)

#include "benchmark_common.h"

#include <CGAL/corner_preserving_foliation_quad_mesh.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace FQM = CGAL::Foliation_quad_meshing;
typedef fqm_test::Surface_mesh Mesh;

namespace {

void run_case(const std::string& method, double triangles, double quads)
{
  const Mesh mesh = fqm_benchmark::three_hole_plate<Mesh>(triangles);
  Mesh out;
  const auto np = FQM::parameters::number_of_quads(quads);
  const auto r = method == "corner" ? CGAL::corner_preserving_foliation_quad_mesh(mesh, out, np)
                                    : CGAL::foliation_quad_mesh(mesh, out, np);
  const auto& t = r.timings;
  std::printf("  %zu triangles: %s, %zu quads, %zu singularities, min/mean SJ %.3f/%.3f, max aspect %.2f\n",
              mesh.number_of_faces(), FQM::status_name(r.status), r.number_of_quads, r.number_of_singularities,
              r.min_scaled_jacobian, r.mean_scaled_jacobian, r.max_aspect_ratio);
  std::printf("  seconds: feasibility %.2f, cover %.2f, star %.3f, harmonic map %.2f (%zu factorisations), "
              "foliation %.2f, quads %.2f, quality %.2f, total %.2f\n",
              t.feasibility, t.cover, t.star_graph, t.harmonic_map, r.harmonic_map.factorizations, t.foliation,
              t.quad_extraction, t.quality, t.total);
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
