// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The corner-preserving method step by step, from the corners to the foliation (steps 1 to 6,
// one call each), on a plate with a hole. Writes the input's sheet of the refined mesh with
// one colour per cylinder; step 7 would lay the quads on these cylinders.
//   foliation_steps [INPUT] [OUTPUT.off]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/IO/Color.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Foliation_quad_meshing/boundary_corners.h>
#include <CGAL/Foliation_quad_meshing/feasibility.h>
#include <CGAL/Foliation_quad_meshing/graph_valued_harmonic_map.h>
#include <CGAL/Foliation_quad_meshing/metric_star_graph.h>
#include <CGAL/Foliation_quad_meshing/partial_double_cover.h>
#include <CGAL/Foliation_quad_meshing/quadratic_differential.h>

#include <cstdlib>
#include <iostream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace FQM = CGAL::Foliation_quad_meshing;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : std::string(FQM_EXAMPLE_DATA_DIR) + "/plate_with_hole.off";
  const std::string output = argc > 2 ? argv[2] : "foliation_cylinders.off";
  Mesh tm;
  if(!CGAL::IO::read_polygon_mesh(input, tm) || !CGAL::is_triangle_mesh(tm)) {
    std::cerr << "cannot read a triangle mesh from " << input << "\n";
    return EXIT_FAILURE;
  }
  // Step 1: the corners, boundary vertices whose geodesic curvature is near a multiple of pi/2.
  std::vector<FQM::Boundary_corner<Mesh> > corners;
  FQM::boundary_corners(tm, std::back_inserter(corners));
  std::cout << "step 1: " << corners.size() << " corners\n";
  // Step 2: Gauss-Bonnet (Q integral and <= 0), genus 0, an even number of corners, ...
  const auto report = FQM::analyze_corner_preserving_feasibility(tm);
  std::cout << "step 2: " << FQM::status_name(report.status) << ", Q = " << report.Q() << ": "
            << report.message << "\n";
  if(!report.ok()) return 2;
  // Step 3: the input glued to its mirror image along every other segment between two corners.
  FQM::Partial_double_cover<Mesh> cover;
  FQM::make_partial_double_cover(tm, report, cover, FQM::parameters::tagging(0));
  std::cout << "step 3: " << FQM::status_name(cover.status()) << ": " << cover.message() << "\n";
  if(cover.status() != FQM::Status::OK) return 2;
  // Step 4: one leg per boundary of the cover; equal weights (the entry points choose them).
  const FQM::Metric_star_graph star = FQM::make_metric_star_graph(cover);
  std::cout << "step 4: " << star.message << "\n";
  // Step 5: the harmonic map from the cover to the star, each boundary at the end of its leg.
  std::vector<FQM::Star_point> phi(cover.mesh().number_of_vertices());
  const FQM::Harmonic_map_report map = FQM::compute_harmonic_map(cover, star, CGAL::make_property_map(phi));
  std::cout << "step 5: " << FQM::status_name(map.status) << ", energy " << map.energy << ": " << map.message << "\n";
  if(!map.ok()) return 2;
  // Step 6: the quadratic differential: its zeros, the critical graph and the cylinders.
  const auto fs = FQM::compute_foliation_structure(cover, star, CGAL::make_property_map(phi));
  std::cout << "step 6: " << FQM::status_name(fs.status) << ", " << fs.cylinders.size() << " cylinders, "
            << fs.zeros.size() << " zeros: " << fs.message << "\n";
  if(!fs.ok()) return 2;

  // The refined faces of sheet 0 (the input; sheet 1 is its mirror image), coloured by cylinder.
  const Mesh& R = fs.refined_mesh;
  Mesh out;
  auto color = out.add_property_map<Mesh::Face_index, CGAL::IO::Color>("f:color").first;
  const CGAL::IO::Color palette[6] = {CGAL::IO::red(), CGAL::IO::green(), CGAL::IO::blue(),
                                      CGAL::IO::yellow(), CGAL::IO::purple(), CGAL::IO::orange()};
  std::vector<Mesh::Vertex_index> copy(R.number_of_vertices(), Mesh::null_vertex());
  std::set<std::size_t> shown; // a cylinder around a corner-free loop's mirror image is on sheet 1 only
  for(auto f : faces(R)) {
    if(cover.sheet_of(Mesh::Face_index(Mesh::size_type(fs.face_origins[f]))) != 0) continue;
    std::vector<Mesh::Vertex_index> vs;
    for(auto v : vertices_around_face(halfedge(f, R), R)) {
      if(copy[v] == Mesh::null_vertex()) copy[v] = out.add_vertex(R.point(v));
      vs.push_back(copy[v]);
    }
    const std::size_t c = fs.face_cylinder[f];
    shown.insert(c);
    const auto g = out.add_face(vs);
    if(g != Mesh::null_face()) color[g] = palette[c % 6];
  }
  if(!CGAL::IO::write_polygon_mesh(output, out, CGAL::parameters::face_color_map(color).stream_precision(17))) {
    std::cerr << "cannot write " << output << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << output << ": " << out.number_of_faces() << " faces, " << shown.size() << " cylinders\n";
  return EXIT_SUCCESS;
}
