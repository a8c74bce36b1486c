// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The simplified copy of the surface being foliated on which the star-weight search runs when the
// surface is large (user manual, section "Automatic star weights"; benchmark notes, "Weight
// search on a simplified copy").

#ifndef CGAL_FOLIATION_QUAD_MESHING_INTERNAL_STAR_WEIGHTS_PROXY_H
#define CGAL_FOLIATION_QUAD_MESHING_INTERNAL_STAR_WEIGHTS_PROXY_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Constrained_placement.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_length_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Midpoint_placement.h>
#include <CGAL/Surface_mesh_simplification/Edge_collapse_visitor_base.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/Foliation_quad_meshing/graph_valued_harmonic_map.h>
#include <CGAL/Foliation_quad_meshing/internal/indexed_union_find.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/property_map.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {
namespace internal {

// The copy, in double precision whatever the surface's kernel (the search only needs the
// objective's double geometry and a Laplacian). Its live vertices are numbered 0..n-1 by
// `index` (the removed ones stay in the mesh as garbage: `representative` refers to them while
// it is built); per vertex the Dirichlet leg (-1: free) and the swap-invariance restriction.
struct Sw_proxy
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
  typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
  Mesh mesh;
  Mesh::Property_map<Mesh::Vertex_index, std::size_t> index;
  std::vector<int> fixed;
  std::vector<char> restricted;
  // per vertex of the surface (in the order of its vertices()), the index of the copy's vertex it
  // was collapsed into (or that is itself), and its point
  std::vector<std::size_t> representative;
  std::vector<Mesh::Point> surface_points;
  std::vector<Mesh::Vertex_index> vertex; // per index, the copy's vertex
};

// An edge collapse keeps the target of the halfedge collapsed and moves it to the placement, so
// when the source is the border vertex (the constrained placement puts the result there) the
// kept vertex takes over the source's data. Each removed vertex records the vertex it went into.
struct Sw_proxy_collapse_visitor : CGAL::Surface_mesh_simplification::Edge_collapse_visitor_base<Sw_proxy::Mesh>
{
  typedef Sw_proxy::Mesh Mesh;
  Mesh::Property_map<Mesh::Vertex_index, int> fixed;
  Mesh::Property_map<Mesh::Vertex_index, bool> restricted;
  Mesh::Property_map<Mesh::Vertex_index, Mesh::Point> origin;
  Indexed_union_find* merged; // each set: the vertices collapsed into its representative
  Mesh::Vertex_index v0, v1;

  template <typename Profile, typename Point>
  void OnCollapsing(const Profile& profile, const Point&)
  {
    v0 = profile.v0();
    v1 = profile.v1();
  }

  template <typename Profile>
  void OnCollapsed(const Profile& profile, const Mesh::Vertex_index& kept)
  {
    const Mesh::Vertex_index removed = kept == v0 ? v1 : v0;
    merged->join(std::size_t(removed), std::size_t(kept));
    const Mesh::Point& p = profile.surface_mesh().point(kept);
    if(p == origin[removed] && p != origin[kept]) { // the kept vertex went to the removed border vertex
      fixed[kept] = fixed[removed];
      restricted[kept] = restricted[removed];
      origin[kept] = origin[removed];
    }
  }
};

// The copy of a triangle soup: `points`, `triangles` (indices into `points`), and per point its
// data and whether it is on the surface's border; collapsed to about `target_faces` faces with
// every border edge constrained (see sw_make_proxy()). Not a template: edge_collapse() is
// compiled once, whatever the surface, its kernel and the named parameters.
inline bool sw_simplify_soup(const std::vector<Sw_proxy::Mesh::Point>& points,
                             std::vector<std::array<std::size_t, 3> > triangles, const std::vector<int>& fixed_in,
                             const std::vector<char>& restricted_in, const std::vector<char>& on_border,
                             std::size_t target_faces, Sw_proxy& out)
{
  namespace SMS = CGAL::Surface_mesh_simplification;
  typedef Sw_proxy::Mesh Mesh;
  Mesh& m = out.mesh;
  m.clear();
  Sw_proxy_collapse_visitor visitor;
  visitor.fixed = m.add_property_map<Mesh::Vertex_index, int>("v:fqm_fixed", -1).first;
  visitor.restricted = m.add_property_map<Mesh::Vertex_index, bool>("v:fqm_restricted", false).first;
  visitor.origin = m.add_property_map<Mesh::Vertex_index, Mesh::Point>("v:fqm_origin").first;
  auto& fixed = visitor.fixed;
  auto& restricted = visitor.restricted;
  auto& origin = visitor.origin;
  // The copy's vertices in Hilbert order and its faces by their first vertex: the collapses touch
  // neighbourhoods, and at 1M faces in the input's order the simplification took 20% longer.
  std::vector<std::size_t> order(points.size());
  for(std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  CGAL::spatial_sort(order.begin(), order.end(),
                     CGAL::Spatial_sort_traits_adapter_3<Sw_proxy::Kernel, decltype(CGAL::make_property_map(points))>(
                       CGAL::make_property_map(points)));
  std::vector<std::size_t> copy_of(points.size());
  std::size_t border_vertices = 0;
  for(std::size_t i : order) {
    const Mesh::Vertex_index w = m.add_vertex(points[i]);
    copy_of[i] = std::size_t(w);
    origin[w] = points[i];
    fixed[w] = fixed_in[i];
    restricted[w] = restricted_in[i] != 0;
    if(!on_border[i] && (fixed[w] >= 0 || restricted[w])) return false;
    if(on_border[i]) ++border_vertices;
  }
  for(auto& t : triangles)
    for(std::size_t& v : t) v = copy_of[v];
  std::sort(triangles.begin(), triangles.end(), [](const std::array<std::size_t, 3>& a, const std::array<std::size_t, 3>& b) {
    return (std::min)({a[0], a[1], a[2]}) < (std::min)({b[0], b[1], b[2]});
  });
  for(const auto& t : triangles)
    if(m.add_face(Mesh::Vertex_index(Mesh::size_type(t[0])), Mesh::Vertex_index(Mesh::size_type(t[1])),
                  Mesh::Vertex_index(Mesh::size_type(t[2]))) == Mesh::null_face())
      return false;
  auto constrained = m.add_property_map<Mesh::Edge_index, bool>("e:fqm_border", false).first;
  for(Mesh::Edge_index e : m.edges()) constrained[e] = m.is_border(e);
  // (the collapses that would fold a face over its neighbours are refused by edge_collapse() itself)
  typedef SMS::Constrained_placement<SMS::Midpoint_placement<Mesh>, decltype(constrained)> Placement;
  const std::size_t copied = m.number_of_vertices();
  Indexed_union_find merged(copied);
  visitor.merged = &merged;
  // (a triangle mesh has about 3/2 edges per face)
  SMS::Count_stop_predicate<Mesh> stop(target_faces + target_faces / 2);
  SMS::edge_collapse(m, stop,
                     CGAL::parameters::edge_is_constrained_map(constrained)
                       .get_cost(SMS::Edge_length_cost<Mesh>())
                       .get_placement(Placement(constrained))
                       .visitor(visitor));
  // check that every border vertex survived with its own data, at its own place
  out.index = m.add_property_map<Mesh::Vertex_index, std::size_t>("v:fqm_index", 0).first;
  std::size_t n = 0, kept_border = 0;
  for(Mesh::Vertex_index v : m.vertices()) {
    out.index[v] = n++;
    if(m.is_border(v)) {
      if(m.point(v) != origin[v]) return false;
      ++kept_border;
    } else if(fixed[v] >= 0 || restricted[v])
      return false;
  }
  if(kept_border != border_vertices) return false;
  out.fixed.assign(n, -1);
  out.restricted.assign(n, 0);
  out.vertex.resize(n);
  for(Mesh::Vertex_index v : m.vertices()) {
    out.vertex[out.index[v]] = v;
    out.fixed[out.index[v]] = fixed[v];
    out.restricted[out.index[v]] = restricted[v] ? 1 : 0;
  }
  out.representative.resize(points.size());
  for(std::size_t i = 0; i < points.size(); ++i)
    out.representative[i] = out.index[Mesh::Vertex_index(Mesh::size_type(merged.find(copy_of[i])))];
  return true;
}

// Copies `S` (points `vpm`) and collapses its interior edges, shortest first, until about
// `target_faces` faces are left. Every border edge is constrained, so the border (its vertices,
// their positions and their boundary data) is the surface's own: the Dirichlet data, the glued
// segments and the corners of the problem are unchanged, only the interior is coarser.
// `fixed[i]` and `restricted[i]` are the data of the i-th vertex of `vertices(S)`. False, and no
// proxy, if a vertex off the border carries data, or if the border did not survive as it was
// (the search then runs on `S`).
template <typename SurfaceMesh, typename PointMap>
bool sw_make_proxy(const SurfaceMesh& S, PointMap vpm, const std::vector<int>& fixed, const std::vector<char>& restricted,
                   std::size_t target_faces, Sw_proxy& out)
{
  typedef typename boost::graph_traits<SurfaceMesh>::vertex_descriptor vertex_descriptor;
  std::vector<Sw_proxy::Mesh::Point> points;
  std::vector<char> on_border;
  auto index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), S);
  for(vertex_descriptor v : vertices(S)) {
    const auto& p = get(vpm, v);
    put(index, v, points.size());
    points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    on_border.push_back(CGAL::is_border(v, S) != boost::none ? 1 : 0);
  }
  if(fixed.size() != points.size() || restricted.size() != points.size()) return false;
  std::vector<std::array<std::size_t, 3> > triangles;
  triangles.reserve(std::size_t(num_faces(S)));
  for(auto f : faces(S)) {
    std::array<std::size_t, 3> t;
    std::size_t k = 0;
    for(vertex_descriptor v : vertices_around_face(halfedge(f, S), S)) {
      if(k == 3) return false;
      t[k++] = get(index, v);
    }
    if(k != 3) return false;
    triangles.push_back(t);
  }
  if(!sw_simplify_soup(points, std::move(triangles), fixed, restricted, on_border, target_faces, out)) return false;
  out.surface_points = std::move(points);
  return true;
}

// The copy's map `on_copy` (per copy index) carried to the surface, as the final map's start
// (per surface vertex, in the order of `representative`). Each surface point is projected onto the
// faces around the copy vertex it was collapsed into and interpolated in the one whose barycentric
// coordinates have the largest minimum (clamped to the face): on one leg linearly in t, across two
// legs linearly in the signed coordinate (+t on one, -t on the other), where three legs meet the
// value of the nearest corner. A value per representative instead (constant over each collapsed
// patch) mislabels a band one copy edge wide around the centre, and the final map pays for it in
// factorisations (benchmark notes, "Weight search on a simplified copy").
inline std::vector<Star_point> sw_carry_map(const Sw_proxy& X, const std::vector<Star_point>& on_copy)
{
  typedef Sw_proxy::Mesh Mesh;
  typedef Sw_proxy::Kernel::Vector_3 Vector;
  const Mesh& m = X.mesh;
  std::vector<Star_point> out;
  out.reserve(X.representative.size());
  for(std::size_t i = 0; i < X.representative.size(); ++i) {
    const std::size_t r = X.representative[i];
    const Mesh::Point& p = X.surface_points[i];
    double best = -std::numeric_limits<double>::infinity();
    std::array<double, 3> lambda = {{1., 0., 0.}};
    std::array<std::size_t, 3> corner = {{r, r, r}};
    for(Mesh::Halfedge_index h : CGAL::halfedges_around_target(m.halfedge(X.vertex[r]), m)) {
      if(m.is_border(h)) continue;
      const std::array<Mesh::Vertex_index, 3> v = {{m.target(h), m.target(m.next(h)), m.source(h)}};
      const Vector e1 = m.point(v[1]) - m.point(v[0]), e2 = m.point(v[2]) - m.point(v[0]), d = p - m.point(v[0]);
      const double a = e1 * e1, b = e1 * e2, c = e2 * e2, d1 = d * e1, d2 = d * e2, det = a * c - b * b;
      if(!(det > 0)) continue;
      const double l1 = (c * d1 - b * d2) / det, l2 = (a * d2 - b * d1) / det, l0 = 1 - l1 - l2;
      const double score = (std::min)({l0, l1, l2});
      if(!(score > best)) continue;
      best = score;
      lambda = {{(std::max)(l0, 0.), (std::max)(l1, 0.), (std::max)(l2, 0.)}};
      const double sum = lambda[0] + lambda[1] + lambda[2];
      for(double& l : lambda) l /= sum;
      for(int k = 0; k < 3; ++k) corner[std::size_t(k)] = X.index[v[std::size_t(k)]];
    }
    std::size_t legs[2] = {Star_point::center_edge, Star_point::center_edge};
    bool three_legs = false;
    for(std::size_t c : corner) {
      const std::size_t e = on_copy[c].edge;
      if(e == Star_point::center_edge || e == legs[0] || e == legs[1]) continue;
      if(legs[0] == Star_point::center_edge) legs[0] = e;
      else if(legs[1] == Star_point::center_edge) legs[1] = e;
      else three_legs = true;
    }
    Star_point q;
    if(three_legs) {
      const std::size_t k = std::size_t(std::max_element(lambda.begin(), lambda.end()) - lambda.begin());
      q = on_copy[corner[k]];
    } else if(legs[0] != Star_point::center_edge) {
      double s = 0;
      for(int k = 0; k < 3; ++k) {
        const Star_point& c = on_copy[corner[std::size_t(k)]];
        s += lambda[std::size_t(k)] * (c.edge == legs[0] ? c.t : c.edge == legs[1] ? -c.t : 0.);
      }
      if(s > 0) q = Star_point{legs[0], s};
      else if(s < 0 && legs[1] != Star_point::center_edge) q = Star_point{legs[1], -s};
    }
    out.push_back(q);
  }
  return out;
}

} // namespace internal
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_INTERNAL_STAR_WEIGHTS_PROXY_H
