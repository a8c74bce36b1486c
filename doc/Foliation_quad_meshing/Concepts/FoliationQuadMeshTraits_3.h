// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Documentation only: this file describes a concept for Doxygen and is never compiled
// (doc/ is not on any include path; the class below exists only when DOXYGEN_RUNNING is
// defined, as it is in Doxyfile.in).

#ifdef DOXYGEN_RUNNING

/*!
\ingroup PkgFoliationQuadMeshingConcepts
\cgalConcept

The concept `FoliationQuadMeshTraits_3` describes the geometric types and operations that the
functions and classes of the package need: the kernel types and predicates used on the input
mesh, and a robust interior angle of a triangle, from which the discrete geodesic curvature of
the boundary (step 1 of the method) is computed.

Each functor is obtained from the traits object, in the usual \cgal way:
\code
const auto angle = traits.compute_interior_angle_3_object();
double a = angle(p, q, r); // the angle at q, in radians
\endcode

A traits object is passed to the functions of the package with the named parameter
`geom_traits`; by default the package uses
`CGAL::Foliation_quad_meshing::Foliation_quad_mesh_traits_3<K>`, `K` being the kernel of the
points of the mesh.

The functions of the package copy and default-construct traits objects.

\cgalRefines `DefaultConstructible`, `CopyConstructible`

\cgalHasModel `CGAL::Foliation_quad_meshing::Foliation_quad_mesh_traits_3<K>`, for every \cgal kernel `K`
*/
class FoliationQuadMeshTraits_3
{
public:
  /// \name Types
  /// @{

  /// the number type; a model of `FieldNumberType`
  typedef unspecified_type FT;

  /// the point type
  typedef unspecified_type Point_3;

  /// the vector type
  typedef unspecified_type Vector_3;

  /// @}

  /// \name Functors
  /// @{

  /// a model of `Kernel::Collinear_3` (detects zero-area triangles)
  typedef unspecified_type Collinear_3;

  /// a model of `Kernel::ConstructVector_3`
  typedef unspecified_type Construct_vector_3;

  /// a model of `Kernel::ComputeScalarProduct_3`
  typedef unspecified_type Compute_scalar_product_3;

  /// a model of `Kernel::ConstructCrossProductVector_3`
  typedef unspecified_type Construct_cross_product_vector_3;

  /// a model of `Kernel::ComputeSquaredLength_3`
  typedef unspecified_type Compute_squared_length_3;

  /// a functor computing the interior angle of a triangle at one of its vertices
  class Compute_interior_angle_3
  {
  public:
    /// returns, in radians, the angle at `q` of the triangle `(p, q, r)`, in `[0, pi]`.
    /// If `p` or `r` coincides with `q` the angle is undefined and a NaN is returned.
    /// The result must be accurate near `0` and `pi` too (the default model computes
    /// `atan2(|u x v|, u . v)` in double precision, `u = p - q`, `v = r - q`), because the
    /// curvature of a boundary vertex is `pi` minus a sum of such angles.
    double operator()(const Point_3& p, const Point_3& q, const Point_3& r) const;
  };

  /// @}

  /// \name Operations
  /// @{

  /// returns a `Collinear_3` functor
  Collinear_3 collinear_3_object() const;

  /// returns a `Construct_vector_3` functor
  Construct_vector_3 construct_vector_3_object() const;

  /// returns a `Compute_scalar_product_3` functor
  Compute_scalar_product_3 compute_scalar_product_3_object() const;

  /// returns a `Construct_cross_product_vector_3` functor
  Construct_cross_product_vector_3 construct_cross_product_vector_3_object() const;

  /// returns a `Compute_squared_length_3` functor
  Compute_squared_length_3 compute_squared_length_3_object() const;

  /// returns a `Compute_interior_angle_3` functor
  Compute_interior_angle_3 compute_interior_angle_3_object() const;

  /// @}
};

#endif // DOXYGEN_RUNNING
