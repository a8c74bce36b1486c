// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact comparison of two polygon meshes, for the tests that check that two ways of computing a
// mesh (a visitor or not, a step's overload or its method-specific form) give the same one.

#ifndef FQM_TEST_COMPARE_H
#define FQM_TEST_COMPARE_H

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <cstddef>
#include <vector>

namespace fqm_test {

// `true` iff `a` and `b` have the same points in the order of vertices(), and the same faces in
// the order of faces(), each as the positions in vertices() of its vertices in halfedge order.
template <typename Mesh>
bool same_mesh(const Mesh& a, const Mesh& b)
{
  if(num_vertices(a) != num_vertices(b) || num_faces(a) != num_faces(b)) return false;
  auto faces_of = [](const Mesh& m) {
    auto position = get(CGAL::dynamic_vertex_property_t<std::size_t>(), m);
    std::size_t k = 0;
    for(auto v : vertices(m)) put(position, v, k++);
    std::vector<std::vector<std::size_t> > out;
    for(auto f : faces(m)) {
      out.emplace_back();
      for(auto v : vertices_around_face(halfedge(f, m), m)) out.back().push_back(get(position, v));
    }
    return out;
  };
  auto vb = vertices(b).begin();
  for(auto va : vertices(a)) {
    if(get(CGAL::vertex_point, a, va) != get(CGAL::vertex_point, b, *vb)) return false;
    ++vb;
  }
  return faces_of(a) == faces_of(b);
}

} // namespace fqm_test

#endif // FQM_TEST_COMPARE_H
