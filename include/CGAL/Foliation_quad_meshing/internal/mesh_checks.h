// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Structural checks that must not crash or loop on broken input.

#ifndef CGAL_FOLIATION_QUAD_MESHING_INTERNAL_MESH_CHECKS_H
#define CGAL_FOLIATION_QUAD_MESHING_INTERNAL_MESH_CHECKS_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {
namespace internal {

// True iff every face is a triangle; walks at most four `next` steps per face, so a
// corrupted `next` cycle cannot make it loop.
template <typename FaceGraph>
bool all_faces_are_triangles(const FaceGraph& g)
{
  for(auto f : faces(g)) {
    const auto h = halfedge(f, g);
    if(next(next(next(h, g), g), g) != h || next(h, g) == h || next(next(h, g), g) == h)
      return false;
  }
  return true;
}

// True iff every vertex has one fan: at most one border halfedge points to it (a bow-tie
// vertex on the boundary has two, its fans linked through the border), and the halfedges
// around it (by `opposite(next)` from `halfedge(v)`) are all the halfedges pointing to it (an
// interior pinch has two closed fans).
template <typename FaceGraph>
bool all_vertices_are_manifold(const FaceGraph& g)
{
  auto incoming = get(CGAL::dynamic_vertex_property_t<std::size_t>(), g);
  auto incoming_border = get(CGAL::dynamic_vertex_property_t<std::size_t>(), g);
  for(auto v : vertices(g)) { put(incoming, v, 0); put(incoming_border, v, 0); }
  for(auto h : halfedges(g)) {
    put(incoming, target(h, g), get(incoming, target(h, g)) + 1);
    if(is_border(h, g)) put(incoming_border, target(h, g), get(incoming_border, target(h, g)) + 1);
  }
  for(auto v : vertices(g))
    if(get(incoming_border, v) > 1) return false;
  for(auto v : vertices(g)) {
    std::size_t fan = 0;
    const auto h0 = halfedge(v, g);
    if(h0 == boost::graph_traits<FaceGraph>::null_halfedge()) {
      if(get(incoming, v) != 0) return false;
      continue;
    }
    auto h = h0;
    do {
      ++fan;
      h = opposite(next(h, g), g);
    } while(h != h0 && fan <= get(incoming, v));
    if(fan != get(incoming, v)) return false;
  }
  return true;
}

// Number of connected components (vertices joined by edges; an isolated vertex counts).
template <typename FaceGraph, typename VertexIndexMap>
std::size_t number_of_vertex_components(const FaceGraph& g, VertexIndexMap vim)
{
  // Index maps of a Surface_mesh holding garbage run past the live vertex count.
  std::size_t n = 0;
  for(auto v : vertices(g)) n = (std::max)(n, std::size_t(get(vim, v)) + 1);
  std::vector<std::size_t> component(n, std::size_t(-1));
  std::vector<typename boost::graph_traits<FaceGraph>::vertex_descriptor> stack;
  std::size_t count = 0;
  for(auto s : vertices(g)) {
    if(component[get(vim, s)] != std::size_t(-1)) continue;
    component[get(vim, s)] = count;
    stack.push_back(s);
    while(!stack.empty()) {
      const auto v = stack.back();
      stack.pop_back();
      if(halfedge(v, g) == boost::graph_traits<FaceGraph>::null_halfedge()) continue;
      for(auto h : halfedges_around_target(v, g)) {
        const auto w = source(h, g);
        if(component[get(vim, w)] == std::size_t(-1)) {
          component[get(vim, w)] = count;
          stack.push_back(w);
        }
      }
    }
    ++count;
  }
  return count;
}

} // namespace internal
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif
