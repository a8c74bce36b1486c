// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The input surface as the quad measures see it (its normalised points and its AABB trees),
// built once by an entry point and shared by every smoothing pass and quality check of the run:
// the entry points evaluate several candidates, each once or twice, and building the trees was a
// fifth of that work (benchmark notes, "Quantisation by cylinder, shared input trees").

#ifndef CGAL_FOLIATION_QUAD_MESHING_INTERNAL_SHARED_INPUT_SURFACE_H
#define CGAL_FOLIATION_QUAD_MESHING_INTERNAL_SHARED_INPUT_SURFACE_H

#include <CGAL/Foliation_quad_meshing/boundary_corners.h>
#include <CGAL/Foliation_quad_meshing/parameters.h>
#include <CGAL/Foliation_quad_meshing/internal/quad_shape.h>
#include <CGAL/Foliation_quad_meshing/internal/scale_normalisation.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <memory>

namespace CGAL {
namespace Foliation_quad_meshing {

namespace fqm_np {
// internal: a `const Input_surface_of<TriangleMesh, NP>::type*` built by the entry point
enum input_surface_t { input_surface };
} // namespace fqm_np

namespace internal {

// internal named parameter: kept out of `parameters`, users never pass it
CGAL_FQM_ADD_NAMED_PARAMETER(input_surface, with_input_surface)

// The input `tm` with the named parameters `np` (point map, traits) as the quality check and the
// smoothing pass measure it: its points scaled by the normalising power of two (exact; see
// scale_normalisation.h), and its Input_surface over those points.
template <typename TriangleMesh, typename NamedParameters>
struct Input_surface_of
{
  typedef typename Get_traits<TriangleMesh, NamedParameters>::type GT;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type User_point_map;
  typedef Scaled_point_map<User_point_map> Point_map;
  typedef Input_surface<TriangleMesh, Point_map, GT> type;

  // the normalised point map; `scale` receives the factor
  static Point_map point_map(const TriangleMesh& tm, const NamedParameters& np, double& scale)
  {
    const User_point_map user = parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                                             get_const_property_map(vertex_point, tm));
    scale = normalising_scale(tm, user);
    return Point_map(user, scale);
  }
};

// The Input_surface of the pack (`input_surface`, which must have been built from the same `tm`
// and point map), or one built into `own`.
template <typename TriangleMesh, typename NamedParameters>
const typename Input_surface_of<TriangleMesh, NamedParameters>::type&
input_surface_from(const TriangleMesh& tm, const typename Input_surface_of<TriangleMesh, NamedParameters>::Point_map& points,
                   const NamedParameters& np,
                   std::unique_ptr<const typename Input_surface_of<TriangleMesh, NamedParameters>::type>& own)
{
  typedef typename Input_surface_of<TriangleMesh, NamedParameters>::type Surface;
  if constexpr(!parameters::is_default_parameter<NamedParameters, fqm_np::input_surface_t>::value) {
    const Surface* shared = parameters::get_parameter(np, fqm_np::input_surface);
    return *shared;
  } else {
    own.reset(new Surface(tm, points));
    return *own;
  }
}

// The input surface of one entry-point call, built once (after the checks that may refuse the
// input), and the named parameters that hand it to every quality check and smoothing pass.
template <typename TriangleMesh, typename NamedParameters>
class Shared_input_surface
{
public:
  typedef Input_surface_of<TriangleMesh, NamedParameters> Of;

  // `np`'s points are already normalised, so the scale found for them is 1
  Shared_input_surface(const TriangleMesh& tm, const NamedParameters& np) : surface_(tm, Of::point_map(tm, np, scale_)) {}

  auto parameters(const NamedParameters& np) const { return with_input_surface(np, &surface_); }

private:
  double scale_ = 1; // (declared before surface_, which is built with it)
  typename Of::type surface_;
};

} // namespace internal
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_INTERNAL_SHARED_INPUT_SURFACE_H
