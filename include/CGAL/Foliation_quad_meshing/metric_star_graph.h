// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 4 of the method: the metric star graph, the target of the harmonic map.

#ifndef CGAL_FOLIATION_QUAD_MESHING_METRIC_STAR_GRAPH_H
#define CGAL_FOLIATION_QUAD_MESHING_METRIC_STAR_GRAPH_H

#include <CGAL/Foliation_quad_meshing/feasibility.h>
#include <CGAL/Foliation_quad_meshing/foliation_domain.h>
#include <CGAL/Foliation_quad_meshing/partial_double_cover.h>
#include <CGAL/Foliation_quad_meshing/parameters.h>
#include <CGAL/Foliation_quad_meshing/status.h>

#include <boost/graph/adjacency_list.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the metric star graph: one centre node and one edge per boundary of the surface being
  foliated, the edge weight `w_i` (Boost's `edge_weight_t` property) being the height of the
  cylinder around boundary `i`.

  Node `0` is the centre; boundary `i` is the edge from the centre to node `i + 1`.
  A point of the star is a pair (edge, `t` in `[0, w_e]`), `t = 0` being the centre; the
  distance is <code>|t - t'|</code> on one edge and <code>t + t'</code> across edges.
*/
struct Metric_star_graph
{
  /// the graph type
  typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                boost::property<boost::edge_weight_t, double> > Graph;
  /// its vertex descriptor
  typedef boost::graph_traits<Graph>::vertex_descriptor vertex_descriptor;
  /// its edge descriptor
  typedef boost::graph_traits<Graph>::edge_descriptor edge_descriptor;

  /// the graph; `get(boost::edge_weight, graph)` is its edge weight map
  Graph graph;
  /// the centre node
  vertex_descriptor center = 0;
  /// `boundary_edges[i]` is the edge of boundary `i`
  std::vector<edge_descriptor> boundary_edges;
  /// `partner[i]` is the boundary that the sheet swap maps boundary `i` to (`i` itself for the
  /// plain method and for swap-invariant boundaries)
  std::vector<std::size_t> partner;
  /// `Status::OK`, or `Status::INVALID_PARAMETER` when the weights were unusable (the graph is then empty)
  Status status = Status::OK;
  /// what went wrong, or a summary
  std::string message;

  Metric_star_graph() = default;
  /// copies `other`; the edge descriptors are looked up again in the copied graph (Boost's
  /// undirected edge descriptors point into the graph that made them)
  Metric_star_graph(const Metric_star_graph& other)
    : graph(other.graph), center(other.center), partner(other.partner), status(other.status), message(other.message)
  {
    relink(other.boundary_edges.size());
  }
  /// move constructor, with the same relinking
  Metric_star_graph(Metric_star_graph&& other)
    : graph(std::move(other.graph)), center(other.center), partner(std::move(other.partner)), status(other.status),
      message(std::move(other.message))
  {
    relink(other.boundary_edges.size());
  }
  /// assignment, with the same relinking
  Metric_star_graph& operator=(const Metric_star_graph& other)
  {
    if(this != &other) {
      Metric_star_graph copy(other);
      *this = std::move(copy);
    }
    return *this;
  }
  /// move assignment, with the same relinking
  Metric_star_graph& operator=(Metric_star_graph&& other)
  {
    const std::size_t n = other.boundary_edges.size();
    graph = std::move(other.graph);
    center = other.center;
    partner = std::move(other.partner);
    status = other.status;
    message = std::move(other.message);
    relink(n);
    return *this;
  }

  /// the number of edges (= boundaries)
  std::size_t number_of_edges() const { return boundary_edges.size(); }
  /// the weight (length) of the edge of boundary `i`
  double weight(std::size_t i) const { return get(boost::edge_weight, graph, boundary_edges[i]); }

private:
  void relink(std::size_t n)
  {
    boundary_edges.clear();
    for(std::size_t i = 0; i < n; ++i)
      boundary_edges.push_back(boost::edge(center, vertex_descriptor(i + 1), graph).first);
  }
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief builds the metric star graph for a surface with `partner.size()` boundaries.

  \param partner `partner[i]` is the boundary swapped with boundary `i` (an involution)
  \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below
  \cgalNamedParamsBegin
    \cgalParamNBegin{boundary_weights}
      \cgalParamDescription{the edge weights, one per boundary in the surface's boundary order;
        each must be finite and positive, and swapped boundaries must have equal weights
        (relative difference at most `1e-12`)}
      \cgalParamType{`std::vector<double>`}
      \cgalParamDefault{all weights `1`}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \return the graph; its `status` is `Status::INVALID_PARAMETER` if the weights are unusable.
*/
template <typename NamedParameters = parameters::Default_named_parameters>
Metric_star_graph make_metric_star_graph(const std::vector<std::size_t>& partner,
                                         const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const std::size_t n = partner.size();
  const std::vector<double> weights =
    choose_parameter(get_parameter(np, fqm_np::boundary_weights), std::vector<double>(n, 1.));

  Metric_star_graph star;
  star.partner = partner;
  std::ostringstream msg;
  if(weights.size() != n)
    msg << "boundary_weights has " << weights.size() << " values for " << n << " boundaries";
  for(std::size_t i = 0; i < n && msg.str().empty(); ++i) {
    if(partner[i] >= n || partner[partner[i]] != i)
      msg << "the boundary partners are not an involution";
    else if(!(std::isfinite)(weights[i]) || !(weights[i] > 0))
      msg << "boundary weight " << i << " is " << weights[i] << "; weights must be finite and positive";
    else if(std::abs(weights[i] - weights[partner[i]]) > 1e-12 * weights[i])
      msg << "boundaries " << i << " and " << partner[i] << " are swapped by the sheet swap but have weights "
          << weights[i] << " and " << weights[partner[i]];
  }
  if(!msg.str().empty()) {
    star.status = Status::INVALID_PARAMETER;
    star.message = msg.str();
    return star;
  }

  star.graph = Metric_star_graph::Graph(n + 1);
  for(std::size_t i = 0; i < n; ++i)
    star.boundary_edges.push_back(boost::add_edge(star.center, Metric_star_graph::vertex_descriptor(i + 1),
                                                  weights[i], star.graph).first);
  msg << "star graph with " << n << " edges";
  star.message = msg.str();
  return star;
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief builds the metric star graph of the plain method: one edge per boundary loop of the
  input, in the order of `report.boundary_loops`; no two loops are swapped.

  \param report the feasibility analysis of the input (its boundary loops define the order)
  \param np optional named parameters: `boundary_weights`, as for `make_metric_star_graph()`
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Metric_star_graph make_plain_metric_star_graph(const Feasibility_report<TriangleMesh>& report,
                                               const NamedParameters& np = parameters::default_values())
{
  return make_metric_star_graph(internal::identity_partners(report.boundary_loops.size()), np);
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief builds the metric star graph of the corner-preserving method: one edge per boundary of
  the partial double cover, in the order of `cover.boundaries()`; the two copies of a
  corner-free loop are partners and must share a weight.

  \param cover a partial double cover built by `make_partial_double_cover()`
  \param np optional named parameters: `boundary_weights`, as for `make_metric_star_graph()`
*/
template <typename TriangleMesh, typename GeomTraits, typename NamedParameters = parameters::Default_named_parameters>
Metric_star_graph make_metric_star_graph(const Partial_double_cover<TriangleMesh, GeomTraits>& cover,
                                         const NamedParameters& np = parameters::default_values())
{
  return make_metric_star_graph(cover.boundary_partners(), np);
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief builds the metric star graph of the plain method on its domain (`FoliationDomain`): one
  edge per boundary loop of the input, in the order of the report's loops, no two swapped; the
  same graph as `make_plain_metric_star_graph(domain.feasibility(), np)`.

  \param domain the input with its feasibility analysis
  \param np optional named parameters: `boundary_weights`, as for `make_metric_star_graph()`
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Metric_star_graph make_metric_star_graph(const Plain_foliation_domain<TriangleMesh>& domain,
                                         const NamedParameters& np = parameters::default_values())
{
  return make_metric_star_graph(domain.boundary_partners(), np);
}

} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_METRIC_STAR_GRAPH_H
