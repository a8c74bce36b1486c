// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_FOLIATION_QUAD_MESHING_INTERNAL_BOUNDARY_LOOPS_H
#define CGAL_FOLIATION_QUAD_MESHING_INTERNAL_BOUNDARY_LOOPS_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Dynamic_property_map.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {
namespace internal {

// The border cycles of `g`, each as its border halfedges in `next` order, rotated to start
// at the halfedge whose source has the smallest index, and sorted by that index: the same
// input gives the same loops whatever the mesh data structure.
// Precondition: `g` is valid and manifold.
template <typename FaceGraph, typename VertexIndexMap>
std::vector<std::vector<typename boost::graph_traits<FaceGraph>::halfedge_descriptor> >
ordered_boundary_loops(const FaceGraph& g, VertexIndexMap vim)
{
  typedef typename boost::graph_traits<FaceGraph>::halfedge_descriptor halfedge_descriptor;
  std::vector<std::vector<halfedge_descriptor> > loops;
  auto visited = get(CGAL::dynamic_halfedge_property_t<bool>(), g);
  for(auto h : halfedges(g)) put(visited, h, false);
  for(auto h0 : halfedges(g)) {
    if(!is_border(h0, g) || get(visited, h0)) continue;
    std::vector<halfedge_descriptor> loop;
    auto h = h0;
    do {
      put(visited, h, true);
      loop.push_back(h);
      h = next(h, g);
    } while(h != h0);
    const auto first = std::min_element(loop.begin(), loop.end(),
      [&](halfedge_descriptor a, halfedge_descriptor b) { return get(vim, source(a, g)) < get(vim, source(b, g)); });
    std::rotate(loop.begin(), first, loop.end());
    loops.push_back(std::move(loop));
  }
  std::sort(loops.begin(), loops.end(), [&](const std::vector<halfedge_descriptor>& a,
                                            const std::vector<halfedge_descriptor>& b) {
    return get(vim, source(a.front(), g)) < get(vim, source(b.front(), g));
  });
  return loops;
}

} // namespace internal
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif
