// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Meshes a plate with a hole by the corner-preserving foliation method: each convex corner of
// the outer boundary becomes a quad mesh vertex with one quad.
//   corner_preserving_quad_mesh [INPUT] [OUTPUT.off]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/corner_preserving_foliation_quad_mesh.h>

#include <cstddef>
#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace FQM = CGAL::Foliation_quad_meshing;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : std::string(FQM_EXAMPLE_DATA_DIR) + "/plate_with_hole.off";
  const std::string output = argc > 2 ? argv[2] : "corner_preserving_quads.off";
  Mesh tm;
  if(!CGAL::IO::read_polygon_mesh(input, tm) || !CGAL::is_triangle_mesh(tm)) {
    std::cerr << "cannot read a triangle mesh from " << input << "\n";
    return EXIT_FAILURE;
  }

  // The quad mesh can be any MutableFaceGraph; here the input's type. Asking for a number of
  // quads fixes the size; all else (the tagging, the star weights, smoothing) is automatic.
  // A second, optional pack describes the output: here each quad vertex's kind (regular, zero,
  // corner, boundary) goes into a property of `quads`, which the entry point keeps.
  Mesh quads;
  auto kind = quads.add_property_map<Mesh::Vertex_index, FQM::Quad_vertex_kind>("v:kind").first;
  const auto result = CGAL::corner_preserving_foliation_quad_mesh(tm, quads, FQM::parameters::number_of_quads(500),
                                                                  FQM::parameters::quad_vertex_kind_map(kind));
  std::size_t zeros = 0;
  for(Mesh::Vertex_index v : vertices(quads))
    if(kind[v] == FQM::Quad_vertex_kind::ZERO) ++zeros;

  // The entry point never throws on bad input: the status and the message say what happened.
  std::cout << "status:            " << FQM::status_name(result.status) << ": " << result.message << "\n"
            << "quads:             " << result.number_of_quads << "\n"
            << "singularities:     " << result.number_of_singularities << " (" << zeros << " at zeros)\n"
            << "corners preserved: " << (result.all_corners_preserved ? "all " : "not all ")
            << result.corners.size() << "\n"
            << "min scaled Jacobian: " << result.quality.min_scaled_jacobian << "\n"
            << "output contract:   " << (result.quality.satisfies_output_contract() ? "holds" : "fails") << "\n";
  // `quads` is written only when a mesh was made (a refused input leaves it empty).
  if(result.number_of_quads > 0 &&
     !CGAL::IO::write_polygon_mesh(output, quads, CGAL::parameters::stream_precision(17))) {
    std::cerr << "cannot write " << output << "\n";
    return EXIT_FAILURE;
  }
  return result.ok() ? EXIT_SUCCESS : 2;
}
