// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 2 of the method: the Gauss-Bonnet criterion and the further conditions the pipeline
// needs (user manual, "Feasibility"), each reported separately.

#ifndef CGAL_FOLIATION_QUAD_MESHING_FEASIBILITY_H
#define CGAL_FOLIATION_QUAD_MESHING_FEASIBILITY_H

#include <CGAL/Foliation_quad_meshing/boundary_corners.h>
#include <CGAL/Foliation_quad_meshing/parameters.h>
#include <CGAL/Foliation_quad_meshing/status.h>
#include <CGAL/Foliation_quad_meshing/internal/boundary_loops.h>
#include <CGAL/Foliation_quad_meshing/internal/feasibility_analysis.h>
#include <CGAL/Foliation_quad_meshing/internal/scale_normalisation.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {

/// \ingroup PkgFoliationQuadMeshingRef
/// which of the two methods a stage works for
enum class Method
{
  CORNER_PRESERVING, ///< the paper's section 3.2: corners classified, partial double cover
  PLAIN              ///< the paper's section 3.1: no corners, every boundary loop is a leaf
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief a boundary loop of the input with its corners.

  `halfedges[i]` is a border halfedge (`is_border(halfedges[i], tm)`) whose source is
  `vertices[i]`; the halfedges follow `next()`. The loop starts at its vertex of smallest
  index, so the description does not depend on the mesh data structure.
*/
template <typename TriangleMesh>
struct Boundary_loop
{
  /// the border halfedges of the loop, in `next()` order
  std::vector<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor> halfedges;
  /// `vertices[i] == source(halfedges[i], tm)`
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> vertices;
  /// the curvature of each vertex of the loop (see `boundary_vertex_curvature()`)
  std::vector<double> curvatures;
  /// the target class `n` of each vertex of the loop
  std::vector<int> targets;
  /// the positions in `vertices` of the corners (`targets[i] != 0`), increasing
  std::vector<std::size_t> corners;
  /// the sum of `targets`
  int sum_of_targets = 0;
  /// the number of corners with `n < 0`
  std::size_t number_of_concave_corners = 0;
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the result of the feasibility analysis (step 2): the topology of the input, its
  corners, the Gauss-Bonnet quantity `Q`, and every condition the method needs.

  `Q = (2 pi chi - C_b)/pi = 2 chi - (sum n)/2` is the total target curvature of the interior
  in units of `pi`; the method creates `-Q` simple zeros (curvature `-pi` each).
  `Q` is stored doubled, so that it stays an exact integer.
*/
template <typename TriangleMesh>
struct Feasibility_report
{
  /// the first failed condition, in the order of `Status`; `Status::OK` if none failed
  Status status = Status::OK;
  /// every failed condition, in the order of `Status` (only the structural one if the mesh
  /// is not a valid triangle mesh: the later conditions are then not evaluated)
  std::vector<Status> failed_conditions;
  /// a human-readable sentence naming the first failed condition, or describing success
  std::string message;
  /// the method analysed
  Method method = Method::CORNER_PRESERVING;

  /// number of vertices
  std::size_t number_of_vertices = 0;
  /// number of edges
  std::size_t number_of_edges = 0;
  /// number of faces
  std::size_t number_of_faces = 0;
  /// `V - E + F`
  int euler_characteristic = 0;
  /// number of connected components (an isolated vertex is a component)
  std::size_t number_of_components = 0;
  /// the genus, `(2 - b - chi)/2` (meaningful for a connected mesh)
  int genus = 0;
  /// the boundary loops, sorted by their first vertex's index
  std::vector<Boundary_loop<TriangleMesh> > boundary_loops;
  /// the sum of `n` over all boundary vertices (always 0 for the plain method)
  int sum_of_targets = 0;
  /// `2 Q = 4 chi - sum n`
  int twice_Q = 0;
  /// number of loops with at least one corner
  std::size_t number_of_cornered_loops = 0;
  /// the index in `boundary_loops` of the (first) loop with corners, or `-1`
  int cornered_loop = -1;
  /// total number of corners with `n > 0`
  std::size_t number_of_convex_corners = 0;
  /// total number of corners with `n < 0`
  std::size_t number_of_concave_corners = 0;

  /// returns `Q` (may be a half-integer)
  double Q() const { return 0.5 * twice_Q; }
  /// the paper's test
  bool Q_is_integral() const { return twice_Q % 2 == 0; }
  /// `true` iff the status is `Status::OK`
  bool ok() const { return status == Status::OK; }
  /// `true` iff `condition` is among `failed_conditions`
  bool failed(Status condition) const
  {
    return std::find(failed_conditions.begin(), failed_conditions.end(), condition) != failed_conditions.end();
  }
};

namespace internal {

// Every length the analysis compares is relative, so it runs on the points scaled by a power
// of two into the unit range (exact; see internal/scale_normalisation.h): the same statuses
// from 1e-300 to 1e300.
template <typename TriangleMesh, typename NamedParameters>
Feasibility_report<TriangleMesh> analyze_feasibility(const TriangleMesh& tm, Method method, const NamedParameters& np)
{
  double scale = 1;
  const auto normalised_np = with_normalised_points(tm, np, scale);
  typedef typename std::remove_const<decltype(normalised_np)>::type Normalised_parameters;
  return Feasibility_analysis<TriangleMesh, Normalised_parameters, Feasibility_report<TriangleMesh> >(tm, method, normalised_np)
    .run();
}

} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief analyses whether the corner-preserving method (the paper's section 3.2) applies to
  `tm`: steps 1 and 2 of the method plus the conditions the paper leaves implicit.

  The conditions are tested in the order of `Status`: a valid manifold triangle mesh with
  finite coordinates and no zero-area face, connected, with boundary, of genus 0; then the
  paper's test (`Q` integral), `Q <= 0`, an even number of corners on every loop, and, unless
  `allow_concave_corners(true)` (the analysis for the metric-graph targets), at most one loop with
  corners and no concave corner.
  If no boundary vertex is a corner, the analysis is that of the plain method (`Q = 2 chi`).

  \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
  \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  \param tm the input mesh
  \param np an optional sequence of \ref bgl_namedparameters "Named Parameters": all those of
     `classify_boundary_corners()`, and
  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_index_map}
      \cgalParamDescription{a property map associating to each vertex of `tm` a unique index between `0` and `num_vertices(tm) - 1`}
      \cgalParamType{a model of `ReadablePropertyMap` with vertex descriptors as key and `std::size_t` as value}
      \cgalParamDefault{an automatically indexed internal map}
      \cgalParamExtra{loops start at, and are sorted by, their vertex of smallest index}
    \cgalParamNEnd
    \cgalParamNBegin{allow_concave_corners}
      \cgalParamDescription{if `true`, concave corners (`n < 0`) and corners on several loops are not
        failed conditions (the metric-graph targets of the entry point serve reflex corners on any number
        of loops)}
      \cgalParamType{`bool`}
      \cgalParamDefault{`false`}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \return the report; it never throws on bad input.
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Feasibility_report<TriangleMesh>
analyze_corner_preserving_feasibility(const TriangleMesh& tm,
                                      const NamedParameters& np = parameters::default_values())
{
  return internal::analyze_feasibility(tm, Method::CORNER_PRESERVING, np);
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief analyses whether the plain foliation method (the paper's section 3.1, every boundary
  loop a leaf, no corners) applies to `tm`.

  Same structural and topological conditions as `analyze_corner_preserving_feasibility()`;
  every target is `0`, so `Q = 2 chi = 4 - 2b`, and the only further condition is `Q <= 0`,
  i.e. at least two boundary loops. Curvatures are still reported per loop.

  \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
  \param tm the input mesh
  \param np optional named parameters: `vertex_point_map`, `geom_traits`, `vertex_index_map`,
     as for `analyze_corner_preserving_feasibility()`
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Feasibility_report<TriangleMesh>
analyze_plain_foliation_feasibility(const TriangleMesh& tm,
                                    const NamedParameters& np = parameters::default_values())
{
  return internal::analyze_feasibility(tm, Method::PLAIN, np);
}

} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_FEASIBILITY_H
