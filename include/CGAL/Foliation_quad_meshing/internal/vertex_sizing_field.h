// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The named parameter `vertex_sizing_map` (a wanted edge length per input vertex) as a sizing
// field: the entry points turn the map, once, into a callable that the rest of the pipeline
// uses exactly as a user's `sizing_field` (user manual, section "Size Control"). At a point `p`
// (the stages call the field on points of their own meshes: the cover, its refinement, the
// quads, all on the input surface up to rounding) the field is the piecewise-linear
// interpolation of the vertex values on the input: the closest point of the input (an AABB
// tree) and the barycentric combination of its face's three values. Piecewise linear and
// continuous, so which of two faces sharing an edge the tree returns does not matter.

#ifndef CGAL_FOLIATION_QUAD_MESHING_INTERNAL_VERTEX_SIZING_FIELD_H
#define CGAL_FOLIATION_QUAD_MESHING_INTERNAL_VERTEX_SIZING_FIELD_H

#include <CGAL/Foliation_quad_meshing/parameters.h>
#include <CGAL/Foliation_quad_meshing/quad_extraction.h> // the tag target_edge_length
#include <CGAL/Foliation_quad_meshing/status.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {

namespace internal {

// The interpolated vertex sizes in the normalised frame. The named-parameter pack holds the
// field by value and copies it (into every stage's pack), so the field is a shared pointer to
// immutable data: a copy costs one reference count.
//
// The tree is over a triangle soup of the input's faces in double coordinates (Epick), not over
// the input mesh itself: the field then does not depend on the input's lifetime, and an input
// with an exact kernel (Epeck) does not put lazy-exact numbers in the tree, whose evaluation on a
// query would write to shared nodes from several threads.
class Vertex_sizing_field
{
public:
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef K::Point_3 Point_3;
  typedef K::Triangle_3 Triangle_3;
  typedef std::vector<Triangle_3>::const_iterator Triangle_iterator;
  typedef CGAL::AABB_triangle_primitive<K, Triangle_iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;

  struct Data
  {
    std::vector<Triangle_3> triangles;            // the input's faces (fanned), normalised frame
    std::vector<std::array<double, 3> > values;   // their vertices' sizes, times `scale`
    Tree tree;

    Data() = default;
    Data(const Data&) = delete; // the tree holds iterators into `triangles`
    Data& operator=(const Data&) = delete;
  };

  Vertex_sizing_field() = default;
  explicit Vertex_sizing_field(std::shared_ptr<const Data> d) : data_(std::move(d)) {}

  // The interpolated size at `p` (any point type with x(), y(), z()); NaN on an empty input.
  template <typename Point>
  double operator()(const Point& p) const
  {
    if(!data_ || data_->triangles.empty()) return std::numeric_limits<double>::quiet_NaN();
    const Point_3 q(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    const auto hit = data_->tree.closest_point_and_primitive(q);
    const std::size_t i = std::size_t(hit.second - data_->triangles.begin());
    return interpolate(data_->triangles[i], data_->values[i], hit.first);
  }

  // The barycentric combination of `v` at `x` in `t` (`x` on `t` up to rounding): each
  // coordinate clamped to [0, 1] and the three renormalised, so that the value stays between
  // the three vertex values; the mean on a degenerate triangle.
  static double interpolate(const Triangle_3& t, const std::array<double, 3>& v, const Point_3& x)
  {
    const K::Vector_3 n = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
    const double nn = n.squared_length();
    std::array<double, 3> w;
    for(int k = 0; k < 3; ++k) {
      const Point_3& b = t[(k + 1) % 3];
      const Point_3& c = t[(k + 2) % 3];
      w[std::size_t(k)] = nn > 0 ? (std::max)(0., CGAL::cross_product(b - x, c - x) * n / nn) : 0.;
    }
    const double sum = w[0] + w[1] + w[2];
    if(!(sum > 0) || !std::isfinite(sum)) return (v[0] + v[1] + v[2]) / 3;
    return (w[0] * v[0] + w[1] * v[1] + w[2] * v[2]) / sum;
  }

private:
  std::shared_ptr<const Data> data_;
};

// The field of `sizes` (a readable map from `g`'s vertices to a length in the user's units) on
// `g` with the normalised points `vpm` (points x `scale`), values x `scale` (as
// Normalised_sizing_field scales a callable's). The values are checked beforehand by
// check_vertex_sizing_map(); faces with a non-finite point are left out (the feasibility
// analysis refuses such an input before the field is called).
template <typename Graph, typename VPM, typename SizingMap>
Vertex_sizing_field make_vertex_sizing_field(const Graph& g, const VPM& vpm, const SizingMap& sizes, double scale)
{
  typedef Vertex_sizing_field::Point_3 Point_3;
  auto data = std::make_shared<Vertex_sizing_field::Data>();
  data->triangles.reserve(std::size_t(num_faces(g)));
  data->values.reserve(std::size_t(num_faces(g)));
  std::vector<Point_3> p;
  std::vector<double> s;
  for(auto f : faces(g)) {
    p.clear();
    s.clear();
    bool finite = true;
    for(auto v : vertices_around_face(halfedge(f, g), g)) {
      const auto& q = get(vpm, v);
      const double x = CGAL::to_double(q.x()), y = CGAL::to_double(q.y()), z = CGAL::to_double(q.z());
      finite = finite && std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
      p.emplace_back(x, y, z);
      s.push_back(scale * CGAL::to_double(get(sizes, v)));
    }
    if(!finite) continue;
    for(std::size_t k = 1; k + 1 < p.size(); ++k) { // a fan, should a face not be a triangle
      data->triangles.emplace_back(p[0], p[k], p[k + 1]);
      data->values.push_back({s[0], s[k], s[k + 1]});
    }
  }
  if(!data->triangles.empty()) {
    // Everything an AABB_tree does lazily on its first query, done now: the hierarchy (build())
    // and the KD-tree of hints for distance queries (accelerate_distance_queries(); its Kd_tree
    // is itself built on its first search, hence the query). After this, queries only read, so
    // the candidates that parallel_taggings runs on several threads may query at once.
    data->tree.insert(data->triangles.cbegin(), data->triangles.cend());
    data->tree.build();
    data->tree.accelerate_distance_queries();
    data->tree.closest_point(data->triangles.front()[0]);
  }
  return Vertex_sizing_field(std::move(data));
}

// Success if `np`'s vertex_sizing_map (if any) can be used on `g`, else INVALID_PARAMETER and why
// not: it is given with sizing_field or target_edge_length, or a vertex's value is not positive
// and finite (every vertex is checked, once; the first bad one is named by its index in
// `vertex_index_map`).
template <typename Graph, typename NamedParameters>
Step_outcome check_vertex_sizing_map(const Graph& g, const NamedParameters& np)
{
  if constexpr(parameters::is_default_parameter<NamedParameters, fqm_np::vertex_sizing_map_t>::value)
    return Step_outcome();
  else {
    if(!parameters::is_default_parameter<NamedParameters, fqm_np::sizing_field_t>::value)
      return step_failure(Status::INVALID_PARAMETER, "give vertex_sizing_map or sizing_field, not both");
    if(!parameters::is_default_parameter<NamedParameters, fqm_np::target_edge_length_t>::value)
      return step_failure(Status::INVALID_PARAMETER, "give vertex_sizing_map or target_edge_length, not both");
    const auto sizes = parameters::get_parameter(np, fqm_np::vertex_sizing_map);
    const auto vim = get_initialized_vertex_index_map(g, np);
    const auto vpm = parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                                  get_const_property_map(vertex_point, g));
    for(auto v : vertices(g)) {
      const double s = CGAL::to_double(get(sizes, v));
      if(s > 0 && std::isfinite(s)) continue;
      const auto& p = get(vpm, v);
      std::ostringstream m;
      m << "vertex_sizing_map is " << s << " at vertex " << get(vim, v) << " (" << CGAL::to_double(p.x()) << ", "
        << CGAL::to_double(p.y()) << ", " << CGAL::to_double(p.z()) << "), not positive and finite";
      return step_failure(Status::INVALID_PARAMETER, m.str());
    }
    return Step_outcome();
  }
}

// `snp` (the entry point's pack, with the normalised points of with_normalised_points()) with,
// if it holds a vertex_sizing_map, that map as its sizing_field: built here, once per call of an
// entry point, and from then on the pipeline's ordinary sizing field (validation in
// ep_check_size(), scaling by number_of_quads, quantisation, weights, ranking). The map itself
// is read only here and in check_vertex_sizing_map(), on the calling thread.
template <typename Graph, typename NamedParameters>
auto with_vertex_sizing_field(const Graph& g, const NamedParameters& snp, double scale)
{
  if constexpr(parameters::is_default_parameter<NamedParameters, fqm_np::vertex_sizing_map_t>::value)
    return snp;
  else
    return parameters::sizing_field(
      snp, make_vertex_sizing_field(g, parameters::get_parameter(snp, internal_np::vertex_point),
                                    parameters::get_parameter(snp, fqm_np::vertex_sizing_map), scale));
}

} // namespace internal
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_INTERNAL_VERTEX_SIZING_FIELD_H
