// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The shape measures of quads against the surface they mesh (scaled Jacobian against the
// input's normal, aspect ratio) and the input surface as AABB trees, shared by the quality
// check (quad_mesh_quality.h) and the smoothing pass (quad_mesh_smoothing.h), so that the pass
// accepts a move by exactly the measure the check applies afterwards.

#ifndef CGAL_FOLIATION_QUAD_MESHING_INTERNAL_QUAD_SHAPE_H
#define CGAL_FOLIATION_QUAD_MESHING_INTERNAL_QUAD_SHAPE_H

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_halfedge_graph_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Simple_cartesian.h>
#include <boost/property_map/property_map.hpp>
#include <CGAL/bounding_box.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {
namespace internal {

// `VertexPointMap` read as Simple_cartesian<double> points (the AABB primitives default-construct
// their point map, which CGAL::Cartesian_converter_property_map does not allow).
template <typename VertexPointMap>
struct Double_point_map
{
  typedef typename boost::property_traits<VertexPointMap>::key_type key_type;
  typedef CGAL::Simple_cartesian<double>::Point_3 value_type;
  typedef value_type reference;
  typedef boost::readable_property_map_tag category;

  VertexPointMap points;

  Double_point_map() = default;
  explicit Double_point_map(VertexPointMap m) : points(m) {}

  friend value_type get(const Double_point_map& m, const key_type& k)
  {
    const auto& p = get(m.points, k);
    return value_type(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
};

// The input triangle mesh as seen by the quad measures: its bounding box diagonal, its surface
// and its border edges as AABB trees (built once, queries are then logarithmic). The trees hold
// the points in Simple_cartesian<double>: nearest points are computed in double whatever the
// kernel (as Epick computes them too), and the traversal's sphere-box tests, filtered predicates
// with Epick (and far slower with exact constructions), were half of a smoothing pass's time.
template <typename TriangleMesh, typename VertexPointMap, typename GT>
class Input_surface
{
public:
  typedef typename GT::Point_3 Point_3;
  typedef typename GT::Vector_3 Vector_3;
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef CGAL::Simple_cartesian<double> Query_kernel;
  typedef Query_kernel::Point_3 Query_point;
  typedef Double_point_map<VertexPointMap> Query_point_map;
  // The primitives cache their triangle and segment (CacheDatum): without it each visit of a leaf
  // walked the mesh and converted three points (benchmark notes, "A cheaper smoothing pass").
  typedef CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, Query_point_map, CGAL::Tag_true, CGAL::Tag_true>
    Face_primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Query_kernel, Face_primitive> > Face_tree;
  typedef CGAL::AABB_halfedge_graph_segment_primitive<TriangleMesh, Query_point_map, CGAL::Tag_true, CGAL::Tag_true>
    Edge_primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Query_kernel, Edge_primitive> > Edge_tree;
  // a point of the input and its face, as the face tree returns it (usable as a search hint)
  typedef typename Face_tree::Point_and_primitive_id Nearest;

  Input_surface(const TriangleMesh& tm, VertexPointMap vpm)
    : tm_(tm), vpm_(vpm), query_vpm_(vpm), border_edges_(border_edges(tm)),
      face_tree_(faces(tm).first, faces(tm).second, tm, query_vpm_),
      edge_tree_(border_edges_.begin(), border_edges_.end(), tm, query_vpm_),
      normals_(get(CGAL::dynamic_face_property_t<Vector_3>(), tm))
  {
    for(face_descriptor f : faces(tm)) put(normals_, f, face_normal(f));
    std::vector<Point_3> points;
    for(auto v : vertices(tm)) points.push_back(get(vpm, v));
    const auto box = CGAL::bounding_box(points.begin(), points.end());
    diagonal = std::sqrt(CGAL::to_double(CGAL::squared_distance(box.min(), box.max())));
    face_tree_.accelerate_distance_queries();
    edge_tree_.accelerate_distance_queries();
  }

  static Query_point query(const Point_3& p)
  {
    return Query_point(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  static Point_3 point(const Query_point& q) { return Point_3(q.x(), q.y(), q.z()); }

  // the input point nearest to `p`, and its face (from the search hint `hint` if given)
  Nearest nearest(const Point_3& p) const { return face_tree_.closest_point_and_primitive(query(p)); }
  Nearest nearest(const Point_3& p, const Nearest& hint) const { return face_tree_.closest_point_and_primitive(query(p), hint); }
  // the input point nearest to `p`, searched from `hint`
  Point_3 closest_point(const Point_3& p, const Point_3& hint) const
  {
    return point(face_tree_.closest_point(query(p), query(hint)));
  }
  double squared_distance(const Point_3& p) const { return face_tree_.squared_distance(query(p)); }
  // the squared distance from `p` to the input's boundary
  double squared_border_distance(const Point_3& p) const { return edge_tree_.squared_distance(query(p)); }
  // the boundary point nearest to `p`, and its edge
  std::pair<Point_3, edge_descriptor> nearest_on_border(const Point_3& p) const
  {
    const auto cp = edge_tree_.closest_point_and_primitive(query(p));
    return std::make_pair(point(cp.first), cp.second);
  }

  // the unit normal of the input face nearest to `p`
  Vector_3 normal_near(const Point_3& p) const { return normal_of(nearest(p).second); }

  // the unit normal of the input face `f` (computed once: the smoothing pass asks for one per
  // trial quad)
  Vector_3 normal_of(face_descriptor f) const { return get(normals_, f); }

private:
  Vector_3 face_normal(face_descriptor f) const
  {
    const auto th = halfedge(f, tm_);
    const Point_3 a = get(vpm_, source(th, tm_)), b = get(vpm_, target(th, tm_)), c = get(vpm_, target(next(th, tm_), tm_));
    const Vector_3 normal = CGAL::cross_product(b - a, c - a);
    return normal / std::sqrt(CGAL::to_double(normal.squared_length()));
  }

  static std::vector<edge_descriptor> border_edges(const TriangleMesh& tm)
  {
    std::vector<edge_descriptor> border;
    for(auto e : edges(tm))
      if(is_border(e, tm)) border.push_back(e);
    return border;
  }

  const TriangleMesh& tm_;
  VertexPointMap vpm_;
  // passed to the trees as an lvalue: CGAL's AABB_tree forwards its extra arguments to every
  // primitive, and a temporary would be moved from by the first (a Surface_mesh point map is
  // then empty)
  Query_point_map query_vpm_;
  std::vector<edge_descriptor> border_edges_;
  Face_tree face_tree_;
  Edge_tree edge_tree_;
  // (CGAL keeps a dynamic map of a const mesh outside it: the surface is shared by threads)
  decltype(get(CGAL::dynamic_face_property_t<Vector_3>(), std::declval<const TriangleMesh&>())) normals_;

public:
  double diagonal = 0;
};

template <typename Point_3>
Point_3 polygon_centroid(const std::vector<Point_3>& p)
{
  // Each coordinate is summed in ascending order, so that the centroid is bitwise the same
  // whichever corner a face's cycle starts at: a copy of the mesh (copy_face_graph) may start
  // it elsewhere, and on a folded input a centroid one ulp away can be nearest to the other
  // side of the fold, whose normal flips the sign of the scaled Jacobians.
  // (A quad's coordinates are sorted on the stack: this runs for every trial move of the pass.)
  const std::size_t k = p.size();
  double c[3];
  std::array<double, 8> small;
  std::vector<double> large(k > small.size() ? k : 0);
  double* v = k > small.size() ? large.data() : small.data();
  for(int axis = 0; axis < 3; ++axis) {
    for(std::size_t i = 0; i < k; ++i) v[i] = CGAL::to_double(p[i][axis]);
    std::sort(v, v + k);
    c[axis] = 0;
    for(std::size_t i = 0; i < k; ++i) c[axis] += v[i];
    c[axis] /= double(k);
  }
  return Point_3(c[0], c[1], c[2]);
}

// Running extremes and sums of the shape measures over polygons. The scaled Jacobian at a corner
// `p` with neighbours `a` (next) and `b` (previous) is `((a - p) x (b - p)) . N / (|a - p| |b - p|)`,
// `N` the unit normal of the input face nearest to the polygon's centroid; the aspect ratio of a
// polygon is its longest over its shortest edge.
struct Polygon_shape
{
  double min_scaled_jacobian = std::numeric_limits<double>::infinity();
  double sum_scaled_jacobian = 0;
  std::size_t corners = 0;
  std::size_t inverted_corners = 0;
  double max_aspect_ratio = 0;
  double sum_aspect_ratio = 0;
  std::size_t polygons = 0;

  // adds the polygon `p` (its corners in order) to the measures, `normal` the unit normal there;
  // returns the polygon's smallest scaled Jacobian
  template <typename Point_3, typename Vector_3>
  double add(const std::vector<Point_3>& p, const Vector_3& normal)
  {
    const std::size_t k = p.size();
    double smallest = std::numeric_limits<double>::infinity();
    double shortest = std::numeric_limits<double>::infinity(), longest = 0;
    for(std::size_t i = 0; i < k; ++i) {
      const Vector_3 e1 = p[(i + 1) % k] - p[i], e2 = p[(i + k - 1) % k] - p[i];
      const double l1 = std::sqrt(CGAL::to_double(e1.squared_length())), l2 = std::sqrt(CGAL::to_double(e2.squared_length()));
      const double sj = (l1 > 0 && l2 > 0) ? CGAL::to_double(CGAL::cross_product(e1, e2) * normal) / (l1 * l2) : 0.;
      smallest = (std::min)(smallest, sj);
      sum_scaled_jacobian += sj;
      ++corners;
      if(sj <= 0) ++inverted_corners;
      shortest = (std::min)(shortest, l1);
      longest = (std::max)(longest, l1);
    }
    const double aspect = shortest > 0 ? longest / shortest : std::numeric_limits<double>::infinity();
    max_aspect_ratio = (std::max)(max_aspect_ratio, aspect);
    sum_aspect_ratio += aspect;
    ++polygons;
    min_scaled_jacobian = (std::min)(min_scaled_jacobian, smallest);
    return smallest;
  }

  // adds the face `f` of `pm`, whose vertex points `point(v)` gives
  template <typename PolygonMesh, typename PointOf, typename Surface>
  void add_face(typename boost::graph_traits<PolygonMesh>::face_descriptor f, const PolygonMesh& pm, const PointOf& point,
                const Surface& surface)
  {
    std::vector<std::decay_t<decltype(point(*vertices(pm).begin()))> > p;
    for(auto v : vertices_around_face(halfedge(f, pm), pm)) p.push_back(point(v));
    add(p, surface.normal_near(polygon_centroid(p)));
  }

  double mean_scaled_jacobian() const { return corners > 0 ? sum_scaled_jacobian / double(corners) : 0.; }
  double mean_aspect_ratio() const { return polygons > 0 ? sum_aspect_ratio / double(polygons) : 0.; }
};

} // namespace internal
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_INTERNAL_QUAD_SHAPE_H
