// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_FOLIATION_QUAD_MESHING_FOLIATION_QUAD_MESH_TRAITS_3_H
#define CGAL_FOLIATION_QUAD_MESHING_FOLIATION_QUAD_MESH_TRAITS_3_H

#include <CGAL/number_utils.h>

#include <cmath>
#include <limits>

namespace CGAL {
namespace Foliation_quad_meshing {

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the default model of `FoliationQuadMeshTraits_3`: a kernel `K` plus a robust
  angle functor.

  `CGAL::approximate_angle()` uses `acos` of a normalised dot product, which loses half the
  digits near `0` and `pi`; corner classification sums such angles, so the traits compute
  every angle as `atan2(|u x v|, u . v)` in double precision instead.

  \tparam K a model of `Kernel`
  \cgalModels `FoliationQuadMeshTraits_3`
*/
template <typename K>
class Foliation_quad_mesh_traits_3 : public K
{
public:
  /// the kernel
  typedef K Kernel;
  /// the point type
  typedef typename K::Point_3 Point_3;
  /// the vector type
  typedef typename K::Vector_3 Vector_3;

  /// functor returning, in radians, the angle at `q` of the triangle `(p, q, r)`;
  /// `NaN` when `p` or `r` coincides with `q`
  class Compute_interior_angle_3
  {
  public:
    /// returns the angle at `q`, in `[0, pi]`
    double operator()(const Point_3& p, const Point_3& q, const Point_3& r) const
    {
      const double ux = CGAL::to_double(p.x() - q.x()), uy = CGAL::to_double(p.y() - q.y()),
                   uz = CGAL::to_double(p.z() - q.z());
      const double vx = CGAL::to_double(r.x() - q.x()), vy = CGAL::to_double(r.y() - q.y()),
                   vz = CGAL::to_double(r.z() - q.z());
      const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
      const double sine = std::sqrt(cx * cx + cy * cy + cz * cz);
      const double cosine = ux * vx + uy * vy + uz * vz;
      if ((ux == 0 && uy == 0 && uz == 0) || (vx == 0 && vy == 0 && vz == 0))
        return std::numeric_limits<double>::quiet_NaN();
      return std::atan2(sine, cosine);
    }
  };

  Foliation_quad_mesh_traits_3() = default;
  /// constructs the traits from a kernel object
  explicit Foliation_quad_mesh_traits_3(const K& k) : K(k) {}

  /// returns the angle functor
  Compute_interior_angle_3 compute_interior_angle_3_object() const { return Compute_interior_angle_3(); }
};

} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_FOLIATION_QUAD_MESH_TRAITS_3_H
