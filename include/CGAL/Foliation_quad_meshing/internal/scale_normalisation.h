// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Scale normalisation at entry (user manual, section "The Output Contract"): the stages see
// the input's points multiplied by the power of two 2^-e that brings the largest absolute
// coordinate into [0.5, 1). Multiplying a double by a power of two is exact (away from the
// subnormal range), so the stages compute on the same digits at every scale, squares of
// lengths neither overflow (input at 1e100) nor underflow (input at 1e-100), and a result
// scaled back by 2^e is the one the unscaled input would give where the range allows it.

#ifndef CGAL_FOLIATION_QUAD_MESHING_INTERNAL_SCALE_NORMALISATION_H
#define CGAL_FOLIATION_QUAD_MESHING_INTERNAL_SCALE_NORMALISATION_H

#include <CGAL/Foliation_quad_meshing/parameters.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <type_traits>

namespace CGAL {
namespace Foliation_quad_meshing {
namespace internal {

// A readable vertex point map returning the points of `vpm` multiplied by `scale`.
template <typename VPM>
struct Scaled_point_map
{
  typedef typename boost::property_traits<VPM>::key_type key_type;
  typedef typename boost::remove_cv<typename boost::remove_reference<typename boost::property_traits<VPM>::reference>::type>::type
    value_type;
  typedef value_type reference;
  typedef boost::readable_property_map_tag category;

  VPM vpm;
  double scale = 1;

  Scaled_point_map() = default;
  Scaled_point_map(VPM m, double s) : vpm(m), scale(s) {}

  friend value_type get(const Scaled_point_map& m, const key_type& k)
  {
    typedef typename CGAL::Kernel_traits<value_type>::Kernel::FT FT;
    const value_type& p = get(m.vpm, k);
    if(m.scale == 1) return p;
    const FT s(m.scale);
    return value_type(p.x() * s, p.y() * s, p.z() * s);
  }
};

// The power of two 2^-e that brings the largest finite absolute coordinate of `g`'s points
// into [0.5, 1); 1 for an empty mesh, all-zero coordinates, or when that factor would not be
// a normal double.
template <typename Graph, typename VPM>
double normalising_scale(const Graph& g, const VPM& vpm)
{
  double largest = 0;
  for(auto v : vertices(g)) {
    const auto& p = get(vpm, v);
    for(double c : {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())})
      if((std::isfinite)(c)) largest = (std::max)(largest, std::abs(c));
  }
  if(!(largest > 0)) return 1.;
  int e = 0;
  std::frexp(largest, &e);
  const double s = std::ldexp(1., -e);
  return std::isnormal(s) ? s : 1.;
}

// `np` with its vertex point map replaced by the normalised one (`scale` receives 2^-e).
// The user's `sizing_field` in the normalised frame: called at the point scaled back (as a point
// of the user's type), its length scaled like the points. Any point type with x(), y(), z() can
// be passed, since the stages call it on their own meshes' points.
template <typename UserPoint, typename SizingField>
struct Normalised_sizing_field
{
  SizingField field;
  double scale = 1;

  template <typename Point>
  double operator()(const Point& p) const
  {
    const double back = 1. / scale;
    return scale * CGAL::to_double(field(UserPoint(back * CGAL::to_double(p.x()), back * CGAL::to_double(p.y()),
                                          back * CGAL::to_double(p.z()))));
  }
};

template <typename Graph, typename NamedParameters>
auto with_normalised_points(const Graph& g, const NamedParameters& np, double& scale)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetVertexPointMap<Graph, NamedParameters>::const_type VPM;
  const VPM vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, g));
  scale = normalising_scale(g, vpm);
  const auto snp = np.vertex_point_map(Scaled_point_map<VPM>(vpm, scale));
  if constexpr(parameters::is_default_parameter<NamedParameters, fqm_np::sizing_field_t>::value)
    return snp;
  else {
    typedef typename boost::property_traits<VPM>::value_type User_point;
    typedef std::decay_t<decltype(get_parameter(np, fqm_np::sizing_field))> Field;
    return parameters::sizing_field(snp, Normalised_sizing_field<User_point, Field>{get_parameter(np, fqm_np::sizing_field), scale});
  }
}

} // namespace internal
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_INTERNAL_SCALE_NORMALISATION_H
