// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Meshes a surface with seven boundary loops by the plain foliation method: each loop is a
// leaf, no corner is kept, and Gauss-Bonnet forces 2b - 4 = 10 valence-6 vertices.
//   plain_foliation_quad_mesh [INPUT] [OUTPUT.off]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/corner_preserving_foliation_quad_mesh.h>

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Polyhedron_3<K> Polyhedron;
namespace FQM = CGAL::Foliation_quad_meshing;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : std::string(FQM_TEST_DATA_DIR) + "/holes.off";
  const std::string output = argc > 2 ? argv[2] : "plain_quads.off";
  Polyhedron tm;
  if(!CGAL::IO::read_polygon_mesh(input, tm) || !CGAL::is_triangle_mesh(tm)) {
    std::cerr << "cannot read a triangle mesh from " << input << "\n";
    return EXIT_FAILURE;
  }

  // Any FaceListGraph in, any MutableFaceGraph out: here a Polyhedron_3 both ways. The default
  // size and the automatic star weights (one cylinder height per boundary loop) are used.
  Polyhedron quads;
  const auto result = CGAL::foliation_quad_mesh(tm, quads);

  std::cout << "status:          " << FQM::status_name(result.status) << ": " << result.message << "\n"
            << "boundary loops:  " << result.feasibility.boundary_loops.size() << "\n"
            << "quads:           " << result.number_of_quads << "\n"
            << "singularities:   " << result.number_of_singularities << " (" << result.number_of_zeros() << " zeros)\n"
            << "min scaled Jacobian: " << result.quality.min_scaled_jacobian << "\n"
            << "output contract: " << (result.quality.satisfies_output_contract() ? "holds" : "fails") << "\n";
  // A refused input (fewer than two boundary loops, genus > 0, ...) leaves `quads` empty.
  if(result.number_of_quads > 0 &&
     !CGAL::IO::write_polygon_mesh(output, quads, CGAL::parameters::stream_precision(17))) {
    std::cerr << "cannot write " << output << "\n";
    return EXIT_FAILURE;
  }
  return result.ok() ? EXIT_SUCCESS : 2;
}
