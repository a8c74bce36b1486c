// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The C++ reference of the Python tests: reads an OFF file as a polygon soup, builds the mesh as
// the module does (polygon_soup_to_polygon_mesh), runs an entry point and writes the quads as
// OFF with 17 significant digits, so that the Python result can be compared exactly.
//   fqm_reference in.off out.off [corner|plain] [number_of_quads]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/corner_preserving_foliation_quad_mesh.h>

#include <fstream>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace FQM = CGAL::Foliation_quad_meshing;

int main(int argc, char** argv)
{
  if(argc < 3) {
    std::cerr << "usage: fqm_reference in.off out.off [corner|plain] [number_of_quads]\n";
    return 2;
  }
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  if(!CGAL::IO::read_polygon_soup(argv[1], points, polygons)) {
    std::cerr << "cannot read " << argv[1] << "\n";
    return 2;
  }
  Mesh tm, quads;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, tm);
  const bool plain = argc > 3 && std::string(argv[3]) == "plain";
  FQM::Foliation_quad_mesh_result<Mesh> r;
  if(argc > 4) {
    const double n = std::stod(argv[4]);
    const auto np = FQM::parameters::number_of_quads(n);
    r = plain ? CGAL::foliation_quad_mesh(tm, quads, np) : CGAL::corner_preserving_foliation_quad_mesh(tm, quads, np);
  } else {
    r = plain ? CGAL::foliation_quad_mesh(tm, quads) : CGAL::corner_preserving_foliation_quad_mesh(tm, quads);
  }
  std::cout << FQM::status_name(r.status) << ": " << r.message << "\n";
  if(!r.ok()) return 1;
  std::ofstream os(argv[2]);
  os.precision(17);
  os << "OFF\n" << vertices(quads).size() << ' ' << faces(quads).size() << " 0\n";
  for(auto v : vertices(quads)) os << quads.point(v) << "\n";
  for(auto f : faces(quads)) {
    os << 4;
    for(auto v : vertices_around_face(halfedge(f, quads), quads)) os << ' ' << std::size_t(v);
    os << "\n";
  }
  return os ? 0 : 2;
}
