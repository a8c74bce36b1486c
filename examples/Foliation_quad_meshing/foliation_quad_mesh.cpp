// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's command-line tool. Today it runs steps 1-4 of the method (corners,
// feasibility, partial double cover, metric star graph) and prints the analysis.
//
//   foliation_quad_mesh [INPUT] [--plain] [--tagging 0|1] [--allow-concave]
//
// Exit status: 0 feasible, 2 infeasible (with the reason), 1 unreadable input or bad usage.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Foliation_quad_meshing/feasibility.h>
#include <CGAL/Foliation_quad_meshing/metric_star_graph.h>
#include <CGAL/Foliation_quad_meshing/partial_double_cover.h>

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace FQM = CGAL::Foliation_quad_meshing;

namespace {

int usage(const char* program)
{
  std::cerr << "usage: " << program << " [INPUT] [--plain] [--tagging 0|1] [--allow-concave]\n";
  return EXIT_FAILURE;
}

void print_report(const FQM::Feasibility_report<Mesh>& r)
{
  std::cout << "  vertices " << r.number_of_vertices << ", edges " << r.number_of_edges << ", faces "
            << r.number_of_faces << ", chi " << r.euler_characteristic << ", genus " << r.genus << ", "
            << r.boundary_loops.size() << " boundary loop(s)\n";
  for(std::size_t l = 0; l < r.boundary_loops.size(); ++l) {
    const auto& loop = r.boundary_loops[l];
    int classes[4] = {0, 0, 0, 0}; // n = 1, -1, -2
    for(int n : loop.targets) {
      if(n == 1) ++classes[0];
      if(n == -1) ++classes[1];
      if(n == -2) ++classes[2];
    }
    std::cout << "  loop " << l << ": " << loop.vertices.size() << " vertices, corners n=+1/-1/-2: " << classes[0]
              << "/" << classes[1] << "/" << classes[2] << ", sum n = " << loop.sum_of_targets << "\n";
  }
  std::cout << "  Q = 2 chi - (sum n)/2 = " << r.Q() << "\n  status " << FQM::status_name(r.status) << ": "
            << r.message << "\n";
}

} // namespace

int main(int argc, char** argv)
{
  std::string input = std::string(FQM_EXAMPLE_DATA_DIR) + "/plate_with_hole.off";
  bool plain = false, allow_concave = false;
  int tagging = 0;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--plain") plain = true;
    else if(a == "--allow-concave") allow_concave = true;
    else if(a == "--tagging" && i + 1 < argc) tagging = std::atoi(argv[++i]);
    else if(!a.empty() && a[0] == '-') return usage(argv[0]);
    else input = a;
  }

  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(input, mesh) || mesh.is_empty()) {
    std::cerr << "error: cannot read a polygon mesh from " << input << "\n";
    return EXIT_FAILURE;
  }
  std::cout << input << "\n";

  const auto np = FQM::parameters::tagging(FQM::parameters::allow_concave_corners(allow_concave), tagging);
  if(plain) {
    std::cout << "plain foliation method (every boundary loop a leaf):\n";
    const auto report = FQM::analyze_plain_foliation_feasibility(mesh, np);
    print_report(report);
    if(!report.ok()) return 2;
    const auto star = FQM::make_plain_metric_star_graph(report, np);
    std::cout << "  metric star graph: " << star.number_of_edges() << " edges, equal weights\n";
    return EXIT_SUCCESS;
  }

  std::cout << "corner-preserving foliation method:\n";
  const auto report = FQM::analyze_corner_preserving_feasibility(mesh, np);
  print_report(report);
  if(!report.ok()) return 2;
  FQM::Partial_double_cover<Mesh> cover;
  if(FQM::make_partial_double_cover(mesh, report, cover, np) != FQM::Status::OK) {
    std::cout << "  partial double cover: " << FQM::status_name(cover.status()) << ": " << cover.message() << "\n";
    return 2;
  }
  std::cout << "  " << cover.message() << "\n";
  const auto star = FQM::make_metric_star_graph(cover, np);
  std::cout << "  metric star graph: " << star.number_of_edges() << " edges (";
  for(std::size_t i = 0; i < cover.number_of_boundaries(); ++i) {
    const auto& b = cover.boundaries()[i];
    std::cout << (i ? ", " : "")
              << (b.kind == FQM::Partial_double_cover<Mesh>::Boundary_kind::UNTAGGED_SEGMENT
                    ? "untagged segment " + std::to_string(b.segment)
                    : "loop " + std::to_string(b.input_loop) + " sheet " + std::to_string(b.sheet));
  }
  std::cout << "), equal weights\n";
  return EXIT_SUCCESS;
}
