// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 4 beyond the star: a metric tree as the target of the harmonic map, with boundaries
// at its leaves or pinned at internal nodes (reflex corners, issue 11).

#ifndef CGAL_FOLIATION_QUAD_MESHING_METRIC_TREE_H
#define CGAL_FOLIATION_QUAD_MESHING_METRIC_TREE_H

#include <CGAL/Foliation_quad_meshing/status.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief a point of a `Metric_tree`: the edge `edge`, at distance `t` in `[0, length]` from
  the edge's lower node `Metric_tree::edge_nodes[edge][0]`.

  A node is represented by any incident edge with `t = 0` or `t = length`.
*/
struct Tree_point
{
  /// the edge index, in `[0, Metric_tree::number_of_edges())`
  std::size_t edge = 0;
  /// the distance to the edge's lower node
  double t = 0;
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief a metric tree with a height function: the target of the harmonic map when some
  boundaries of the surface are pinned at internal nodes (reflex corners); when `k > 1`
  boundary loops carry corners, a metric graph with `k - 1` independent cycles (the leaf space of
  a cover of genus `k - 1`: left and right of a rectangular hole, two edges join the hole's
  bottom node to its top node).

  It generalises `Metric_star_graph`: the star is the tree with one internal node and every
  boundary at a leaf. Here every node `a` has a height `node_height[a]`, and every edge joins a
  lower node to a higher one, its length (Boost's `edge_weight_t` property) being their height
  difference; `edge_index_t` is the edge's position in `edge_nodes`. Boundary `i` of the
  surface sits at node `boundary_node[i]`; it is <em>pinned</em> when that node is internal
  (degree at least 2): its own cylinder has height `0` and the boundary is part of a critical
  level.

  The height function is `1`-Lipschitz on the tree (it changes at rate `1` along each edge);
  this is what makes the harmonic map into the tree the lift of a scalar harmonic function
  (see `compute_one_sheet_tree_harmonic_map()`).
*/
struct Metric_tree
{
  /// the graph type: undirected, edge length and edge index as properties
  typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                boost::property<boost::edge_weight_t, double,
                                                boost::property<boost::edge_index_t, std::size_t> > >
    Graph;

  /// the graph; `get(boost::edge_weight, graph)` is its edge length map
  Graph graph;
  /// the height of each node
  std::vector<double> node_height;
  /// for each edge, its lower and its higher node
  std::vector<std::array<std::size_t, 2> > edge_nodes;
  /// `boundary_node[i]` is the node where boundary `i` of the surface sits
  std::vector<std::size_t> boundary_node;
  /// `partner[i]`: the boundary the sheet swap maps boundary `i` to (`i` for swap-invariant ones)
  std::vector<std::size_t> partner;
  /// `Status::OK`, or why the tree could not be built
  Status status = Status::OK;
  /// a summary, or what went wrong
  std::string message;

  /// the number of nodes
  std::size_t number_of_nodes() const { return node_height.size(); }
  /// the number of edges
  std::size_t number_of_edges() const { return edge_nodes.size(); }
  /// the length of edge `e`
  double edge_length(std::size_t e) const { return node_height[edge_nodes[e][1]] - node_height[edge_nodes[e][0]]; }
  /// the degree of node `a`
  std::size_t degree(std::size_t a) const { return boost::degree(a, graph); }
  /// `true` iff boundary `i` sits at an internal node
  bool is_pinned(std::size_t i) const { return degree(boundary_node[i]) >= 2; }
  /// the height of a point
  double height(const Tree_point& p) const { return node_height[edge_nodes[p.edge][0]] + p.t; }

  /// adds a node of height `h` and returns its index
  std::size_t add_node(double h)
  {
    node_height.push_back(h);
    boost::add_vertex(graph);
    return node_height.size() - 1;
  }
  /// adds the edge between nodes `a` and `b` (of different heights) and returns its index
  std::size_t add_edge(std::size_t a, std::size_t b)
  {
    if(node_height[a] > node_height[b]) std::swap(a, b);
    const std::size_t e = edge_nodes.size();
    edge_nodes.push_back({a, b});
    boost::add_edge(a, b, typename boost::property<boost::edge_weight_t, double,
                                                   boost::property<boost::edge_index_t, std::size_t> >(
                              node_height[b] - node_height[a], e),
                    graph);
    m_distances.clear();
    return e;
  }

  /// the point of node `a` (on its first incident edge)
  Tree_point point_at_node(std::size_t a) const
  {
    Tree_point p;
    for(std::size_t e = 0; e < edge_nodes.size(); ++e)
      if(edge_nodes[e][0] == a || edge_nodes[e][1] == a) {
        p.edge = e;
        p.t = edge_nodes[e][0] == a ? 0. : edge_length(e);
        return p;
      }
    return p;
  }

  /// the distance between nodes `a` and `b` (infinite if they are not connected)
  double node_distance(std::size_t a, std::size_t b) const
  {
    if(m_distances.size() != number_of_nodes() * number_of_nodes()) compute_distances();
    return m_distances[a * number_of_nodes() + b];
  }

  /// the distance between two points of the tree
  double distance(const Tree_point& p, const Tree_point& q) const
  {
    if(p.edge == q.edge) return std::abs(p.t - q.t);
    const double lp = edge_length(p.edge), lq = edge_length(q.edge);
    double best = std::numeric_limits<double>::infinity();
    for(int i = 0; i < 2; ++i)
      for(int j = 0; j < 2; ++j) {
        const double dp = i == 0 ? p.t : lp - p.t, dq = j == 0 ? q.t : lq - q.t;
        best = (std::min)(best, dp + node_distance(edge_nodes[p.edge][i], edge_nodes[q.edge][j]) + dq);
      }
    return best;
  }

  /// `true` iff the graph is connected, has a node, and every edge has a positive length
  bool is_connected() const
  {
    if(number_of_nodes() == 0) return false;
    for(std::size_t e = 0; e < number_of_edges(); ++e)
      if(!(edge_length(e) > 0)) return false;
    for(std::size_t a = 0; a < number_of_nodes(); ++a)
      if(!(std::isfinite)(node_distance(0, a))) return false;
    return true;
  }
  /// the number of independent cycles of a connected graph, `E - V + 1`: `0` for a tree; the
  /// leaf space of a cover of genus `g` has `g` (one per hole with corners)
  std::size_t number_of_cycles() const { return number_of_edges() + 1 - (std::min)(number_of_edges() + 1, number_of_nodes()); }
  /// `true` iff the graph is a tree (connected, one edge fewer than nodes) and every edge has a positive length
  bool is_tree() const { return is_connected() && number_of_edges() + 1 == number_of_nodes(); }

  /// a one-line description: nodes, edges and cycles, each node's height, degree and boundaries
  std::string describe() const
  {
    std::ostringstream s;
    s << number_of_nodes() << " nodes, " << number_of_edges() << " edges";
    if(number_of_cycles() > 0) s << ", " << number_of_cycles() << " cycle(s)";
    s << ";";
    for(std::size_t a = 0; a < number_of_nodes(); ++a) {
      s << " node " << a << " (h " << node_height[a] << ", degree " << degree(a) << ", boundaries";
      for(std::size_t i = 0; i < boundary_node.size(); ++i)
        if(boundary_node[i] == a) s << ' ' << i;
      s << ")";
    }
    return s.str();
  }

private:
  mutable std::vector<double> m_distances;

  // Dijkstra from every node (Boost.Graph): the graph may have cycles (several cornered loops)
  void compute_distances() const
  {
    const std::size_t n = number_of_nodes();
    m_distances.assign(n * n, std::numeric_limits<double>::infinity());
    std::vector<double> d(n);
    for(std::size_t a = 0; a < n; ++a) {
      boost::dijkstra_shortest_paths(graph, a, boost::distance_map(d.data()));
      for(std::size_t b = 0; b < n; ++b)
        if(d[b] < (std::numeric_limits<double>::max)()) m_distances[a * n + b] = d[b];
    }
  }
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief `true` iff two metric trees are the same metric tree with the same boundaries: equal
  numbers of nodes and edges, and equal distances (to `tolerance` times the larger tree
  diameter) between the nodes of every pair of boundaries. When every leaf carries a boundary
  (as in every tree built by `compute_reflex_corner_foliation()`), these distances determine
  the tree.
*/
inline bool same_metric_tree(const Metric_tree& a, const Metric_tree& b, double tolerance = 1e-9)
{
  if(a.number_of_nodes() != b.number_of_nodes() || a.number_of_edges() != b.number_of_edges() ||
     a.boundary_node.size() != b.boundary_node.size())
    return false;
  double diameter = 0;
  const std::size_t n = a.boundary_node.size();
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < n; ++j)
      diameter = (std::max)({diameter, a.node_distance(a.boundary_node[i], a.boundary_node[j]),
                             b.node_distance(b.boundary_node[i], b.boundary_node[j])});
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < n; ++j)
      if(!(std::abs(a.node_distance(a.boundary_node[i], a.boundary_node[j]) -
                    b.node_distance(b.boundary_node[i], b.boundary_node[j])) <= tolerance * diameter))
        return false;
  return true;
}

} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_METRIC_TREE_H