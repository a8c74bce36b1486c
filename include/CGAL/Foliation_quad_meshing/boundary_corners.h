// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 1 of the method: boundary curvature and target corner classes.

#ifndef CGAL_FOLIATION_QUAD_MESHING_BOUNDARY_CORNERS_H
#define CGAL_FOLIATION_QUAD_MESHING_BOUNDARY_CORNERS_H

#include <CGAL/Foliation_quad_meshing/Foliation_quad_mesh_traits_3.h>
#include <CGAL/Foliation_quad_meshing/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Dynamic_property_map.h>

#include <boost/math/constants/constants.hpp>

#include <cmath>
#include <type_traits>

namespace CGAL {
namespace Foliation_quad_meshing {

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief a boundary vertex with its discrete geodesic curvature and its target class.

  A quad-mesh boundary vertex with `q` incident quads has curvature `pi - q pi/2`, so a corner
  with target `n` wants `2 - n` quads.
*/
template <typename TriangleMesh>
struct Boundary_corner
{
  /// the vertex
  typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex;
  /// `pi` minus the sum of the triangle angles at `vertex`
  double curvature;
  /// the target curvature is `target * pi/2`, `target` in `{1, 0, -1, -2}`
  int target;
};

namespace internal {

// The traits of a mesh: the user's `geom_traits`, else Foliation_quad_mesh_traits_3 of the
// kernel of the vertex points.
template <typename TriangleMesh, typename NamedParameters>
struct Get_traits
{
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type VPM;
  typedef typename boost::property_traits<VPM>::value_type Point;
  typedef Foliation_quad_mesh_traits_3<typename Kernel_traits<Point>::Kernel> Default_traits;
  typedef typename internal_np::Lookup_named_param_def<internal_np::geom_traits_t, NamedParameters,
                                                       Default_traits>::type type;
};

// Maps a curvature to its class with the paper's thresholds; at a threshold the class
// nearer to 0 wins (the paper's inequalities are strict and leave ties open).
struct Corner_classifier
{
  double convex = boost::math::constants::pi<double>() / 3;
  double concave = boost::math::constants::pi<double>() / 3;
  double reflex = 2 * boost::math::constants::pi<double>() / 3;

  template <typename NamedParameters>
  explicit Corner_classifier(const NamedParameters& np)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    convex = choose_parameter(get_parameter(np, fqm_np::convex_corner_threshold), convex);
    concave = choose_parameter(get_parameter(np, fqm_np::concave_corner_threshold), concave);
    reflex = choose_parameter(get_parameter(np, fqm_np::reflex_corner_threshold), reflex);
  }

  int operator()(double k) const
  {
    if(!(std::isfinite)(k)) return 0;
    if(k > convex) return 1;
    if(k >= -concave) return 0;
    if(k >= -reflex) return -1;
    return -2;
  }

  // For a vertex the user declared a corner: the nearest non-zero class of k/(pi/2).
  static int nearest_nonzero(double k)
  {
    if(!(std::isfinite)(k)) return 1;
    const double r = std::round(k / (boost::math::constants::pi<double>() / 2));
    const int n = int((std::max)(-2., (std::min)(1., r)));
    return n != 0 ? n : (k >= 0 ? 1 : -1);
  }
};

} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief returns the discrete geodesic curvature `pi - (sum of the triangle angles at v)` of a
  boundary vertex.

  \tparam TriangleMesh a model of `FaceGraph`
  \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  \param v a vertex of `tm`
  \param tm the mesh
  \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below
  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `tm`}
      \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `%Point_3` as value type}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{an instance of a geometric traits class}
      \cgalParamType{a model of `FoliationQuadMeshTraits_3`}
      \cgalParamDefault{`Foliation_quad_mesh_traits_3<K>`, `K` the kernel of the point type}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \return the curvature in radians; `NaN` if an incident triangle is degenerate.
  \pre `v` is a boundary vertex and every face around `v` is a triangle
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
double boundary_vertex_curvature(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                                 const TriangleMesh& tm,
                                 const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename internal::Get_traits<TriangleMesh, NamedParameters>::type GT;
  const GT gt = choose_parameter<GT>(get_parameter(np, internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(vertex_point, tm));
  const auto angle = gt.compute_interior_angle_3_object();

  double sum = 0;
  for(auto h : halfedges_around_target(v, tm)) {
    if(is_border(h, tm)) continue;
    sum += angle(get(vpm, source(h, tm)), get(vpm, v), get(vpm, target(next(h, tm), tm)));
  }
  return boost::math::constants::pi<double>() - sum;
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief classifies every boundary vertex of `tm` by the target curvature `n pi/2` its quad-mesh
  vertex should have (step 1 of the method) and writes `n` into `corner_targets`.

  With the default thresholds (the paper's), a boundary vertex of curvature `k` gets
  `n = 1` if `k > pi/3`, `n = 0` if `-pi/3 <= k <= pi/3`, `n = -1` if `-2pi/3 <= k < -pi/3`
  and `n = -2` if `k < -2pi/3`. The paper leaves the thresholds themselves open; here a value
  exactly at a threshold gets the class nearer to `0`. A vertex with `n != 0` is a *corner*.
  Interior vertices get `0`.

  Real meshes have noisy boundaries; the user can override the classification: with
  `corner_target_map` every boundary vertex takes the user's value, with
  `vertex_is_constrained_map` exactly the marked boundary vertices are corners, each with the
  non-zero class nearest to `k/(pi/2)` (clamped to `[-2, 1]`).

  \tparam TriangleMesh a model of `FaceListGraph`
  \tparam CornerTargetMap a model of `WritablePropertyMap` with vertex descriptors as key and `int` as value
  \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  \param tm the mesh
  \param corner_targets receives `n(v)` for every vertex `v`
  \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below
  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `tm`}
      \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `%Point_3` as value type}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{an instance of a geometric traits class}
      \cgalParamType{a model of `FoliationQuadMeshTraits_3`}
      \cgalParamDefault{`Foliation_quad_mesh_traits_3<K>`, `K` the kernel of the point type}
    \cgalParamNEnd
    \cgalParamNBegin{convex_corner_threshold}
      \cgalParamDescription{`n = 1` where the curvature exceeds this value (radians); a package parameter, `Foliation_quad_meshing::parameters::convex_corner_threshold()`}
      \cgalParamType{`double`}
      \cgalParamDefault{`pi/3`}
    \cgalParamNEnd
    \cgalParamNBegin{concave_corner_threshold}
      \cgalParamDescription{`n <= -1` where the curvature is below minus this value (radians)}
      \cgalParamType{`double`}
      \cgalParamDefault{`pi/3`}
    \cgalParamNEnd
    \cgalParamNBegin{reflex_corner_threshold}
      \cgalParamDescription{`n = -2` where the curvature is below minus this value (radians)}
      \cgalParamType{`double`}
      \cgalParamDefault{`2 pi/3`}
    \cgalParamNEnd
    \cgalParamNBegin{corner_target_map}
      \cgalParamDescription{the user's classification: the value read for each boundary vertex is used as its `n`; values outside `{1, 0, -1, -2}` make the feasibility analysis return `Status::INVALID_PARAMETER`}
      \cgalParamType{a model of `ReadablePropertyMap` with vertex descriptors as key and `int` as value}
      \cgalParamDefault{unused}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_is_constrained_map}
      \cgalParamDescription{the boundary vertices mapped to `true` are the corners, all others are not; ignored if `corner_target_map` is given}
      \cgalParamType{a model of `ReadablePropertyMap` with vertex descriptors as key and `bool` as value}
      \cgalParamDefault{unused}
    \cgalParamNEnd
    \cgalParamNBegin{boundary_curvature_map}
      \cgalParamDescription{an output map receiving the curvature of every boundary vertex (interior vertices are not written)}
      \cgalParamType{a model of `WritablePropertyMap` with vertex descriptors as key and `double` as value}
      \cgalParamDefault{unused}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \return the number of corners.
  \pre `tm` is a triangle mesh.
*/
template <typename TriangleMesh, typename CornerTargetMap,
          typename NamedParameters = parameters::Default_named_parameters>
std::size_t classify_boundary_corners(const TriangleMesh& tm, CornerTargetMap corner_targets,
                                      const NamedParameters& np = parameters::default_values())
{
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  const internal::Corner_classifier classify(np);
  const auto user_targets = get_parameter(np, fqm_np::corner_target_map);
  const auto user_corners = get_parameter(np, internal_np::vertex_is_constrained);
  const auto curvature_out = get_parameter(np, fqm_np::boundary_curvature_map);
  constexpr bool has_targets = !is_default_parameter<NamedParameters, fqm_np::corner_target_map_t>::value;
  constexpr bool has_corners = !is_default_parameter<NamedParameters, internal_np::vertex_is_constrained_t>::value;
  constexpr bool has_curvature_out = !is_default_parameter<NamedParameters, fqm_np::boundary_curvature_map_t>::value;

  std::size_t corners = 0;
  for(auto v : vertices(tm)) {
    if(!is_border(v, tm)) {
      put(corner_targets, v, 0);
      continue;
    }
    const double k = boundary_vertex_curvature(v, tm, np);
    int n = 0;
    if constexpr(has_targets) n = int(get(user_targets, v));
    else if constexpr(has_corners) n = get(user_corners, v) ? internal::Corner_classifier::nearest_nonzero(k) : 0;
    else n = classify(k);
    if constexpr(has_curvature_out) put(curvature_out, v, k);
    (void)user_targets; (void)user_corners; (void)curvature_out;
    put(corner_targets, v, n);
    if(n != 0) ++corners;
  }
  return corners;
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief writes a `Boundary_corner` record for every corner (boundary vertex with `n != 0`)
  of `tm` to `out`, in the order of `vertices(tm)`.

  Same classification and named parameters as `classify_boundary_corners()`.
  \tparam OutputIterator an output iterator accepting `Boundary_corner<TriangleMesh>`
  \return the past-the-end output iterator
*/
template <typename TriangleMesh, typename OutputIterator,
          typename NamedParameters = parameters::Default_named_parameters>
OutputIterator boundary_corners(const TriangleMesh& tm, OutputIterator out,
                                const NamedParameters& np = parameters::default_values())
{
  auto targets = get(CGAL::dynamic_vertex_property_t<int>(), tm);
  classify_boundary_corners(tm, targets, np);
  for(auto v : vertices(tm)) {
    const int n = get(targets, v);
    if(n != 0) *out++ = Boundary_corner<TriangleMesh>{v, boundary_vertex_curvature(v, tm, np), n};
  }
  return out;
}

} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_BOUNDARY_CORNERS_H
