// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's own named parameters.  CGAL 5.5 has a closed list of chaining
// members, so the package's tags are free functions that either start a pack or
// append to an existing one, and `combine()` merges two packs.

#ifndef CGAL_FOLIATION_QUAD_MESHING_PARAMETERS_H
#define CGAL_FOLIATION_QUAD_MESHING_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <type_traits>

namespace CGAL {
namespace Foliation_quad_meshing {

/// Tags of the package's named parameters (not `internal_np`, which would hide CGAL's).
namespace fqm_np {
enum convex_corner_threshold_t { convex_corner_threshold };
enum concave_corner_threshold_t { concave_corner_threshold };
enum reflex_corner_threshold_t { reflex_corner_threshold };
enum corner_target_map_t { corner_target_map };
enum boundary_curvature_map_t { boundary_curvature_map };
enum allow_concave_corners_t { allow_concave_corners };
enum tagging_t { tagging };
enum boundary_weights_t { boundary_weights };
// the wanted edge length at a point (step 7 and the automatic star weights)
enum sizing_field_t { sizing_field };
// the wanted edge length per input vertex (the entry points turn it into a sizing field:
// internal/vertex_sizing_field.h)
enum vertex_sizing_map_t { vertex_sizing_map };
} // namespace fqm_np

namespace parameters {

// Re-export CGAL's named parameters: `parameters::vertex_point_map()` etc. keep working.
using namespace CGAL::parameters;

#ifndef DOXYGEN_RUNNING
// CGAL_FQM_ADD_NAMED_PARAMETER(tag, name): `name(value)` starts a pack holding the tag
// `fqm_np::tag`, `name(np, value)` appends it to the pack `np`.
#define CGAL_FQM_ADD_NAMED_PARAMETER(TAG, FNAME)                                            \
  template <typename K>                                                                      \
  CGAL::Named_function_parameters<K, fqm_np::TAG##_t> FNAME(const K& k)                      \
  {                                                                                          \
    return CGAL::Named_function_parameters<K, fqm_np::TAG##_t>(k);                           \
  }                                                                                          \
  template <typename K, typename T, typename Tag, typename Base>                             \
  CGAL::Named_function_parameters<K, fqm_np::TAG##_t, CGAL::Named_function_parameters<T, Tag, Base> > \
  FNAME(const CGAL::Named_function_parameters<T, Tag, Base>& np, const K& k)                 \
  {                                                                                          \
    return CGAL::Named_function_parameters<K, fqm_np::TAG##_t,                               \
                                           CGAL::Named_function_parameters<T, Tag, Base> >(k, np); \
  }

CGAL_FQM_ADD_NAMED_PARAMETER(convex_corner_threshold, convex_corner_threshold)
CGAL_FQM_ADD_NAMED_PARAMETER(concave_corner_threshold, concave_corner_threshold)
CGAL_FQM_ADD_NAMED_PARAMETER(reflex_corner_threshold, reflex_corner_threshold)
CGAL_FQM_ADD_NAMED_PARAMETER(corner_target_map, corner_target_map)
CGAL_FQM_ADD_NAMED_PARAMETER(boundary_curvature_map, boundary_curvature_map)
CGAL_FQM_ADD_NAMED_PARAMETER(allow_concave_corners, allow_concave_corners)
CGAL_FQM_ADD_NAMED_PARAMETER(tagging, tagging)
CGAL_FQM_ADD_NAMED_PARAMETER(boundary_weights, boundary_weights)
CGAL_FQM_ADD_NAMED_PARAMETER(sizing_field, sizing_field)
CGAL_FQM_ADD_NAMED_PARAMETER(vertex_sizing_map, vertex_sizing_map)
// The macro stays defined: the header of each later stage declares its own tags in
// `fqm_np` and their functions here, in `Foliation_quad_meshing::parameters`.

namespace internal {
// Re-appends the links of `b` (innermost first) onto `a`, so `b`'s values win.
template <typename A>
const A& combine_impl(const A& a, const CGAL::parameters::Default_named_parameters&) { return a; }

template <typename A, typename T, typename Tag>
CGAL::Named_function_parameters<T, Tag, A>
combine_impl(const A& a, const CGAL::Named_function_parameters<T, Tag, CGAL::internal_np::No_property>& b)
{
  return CGAL::Named_function_parameters<T, Tag, A>(b.v, a);
}

template <typename A, typename T, typename Tag, typename Base>
auto combine_impl(const A& a, const CGAL::Named_function_parameters<T, Tag, Base>& b)
{
  auto inner = combine_impl(a, static_cast<const Base&>(b));
  return CGAL::Named_function_parameters<T, Tag, decltype(inner)>(b.v, inner);
}
} // namespace internal
#endif // DOXYGEN_RUNNING

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief returns a named parameter pack holding every parameter of `a` and of `b`;
  where both hold the same parameter, the value of `b` is used.

  CGAL 5.5 lets only its own parameters chain as members (`.vertex_point_map(...)`),
  so the package's parameters are combined with this function:
  \code
  namespace FQM = CGAL::Foliation_quad_meshing;
  auto np = FQM::parameters::combine(FQM::parameters::tagging(1),
                                     CGAL::parameters::vertex_point_map(vpm));
  \endcode
  Every package parameter also has a two-argument form `name(np, value)` that appends to `np`.
*/
template <typename NP1, typename NP2>
#ifdef DOXYGEN_RUNNING
unspecified_type
#else
auto
#endif
combine(const NP1& a, const NP2& b)
{
  return internal::combine_impl(a, b);
}

} // namespace parameters
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_PARAMETERS_H
