// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A smoothing post-pass for quad meshes of a triangle mesh (issue 16): vertices move on the
// input surface, the connectivity, the corners and the singular vertices never change.

#ifndef CGAL_FOLIATION_QUAD_MESHING_QUAD_MESH_SMOOTHING_H
#define CGAL_FOLIATION_QUAD_MESHING_QUAD_MESH_SMOOTHING_H

#include <CGAL/Foliation_quad_meshing/boundary_corners.h>
#include <CGAL/Foliation_quad_meshing/parameters.h>
#include <CGAL/Foliation_quad_meshing/quad_extraction.h>
#include <CGAL/Foliation_quad_meshing/star_weights.h>
#include <CGAL/Foliation_quad_meshing/internal/boundary_loops.h>
#include <CGAL/Foliation_quad_meshing/internal/elapsed_seconds.h>
#include <CGAL/Foliation_quad_meshing/internal/mesh_checks.h>
#include <CGAL/Foliation_quad_meshing/internal/quad_mesh_smoother.h>
#include <CGAL/Foliation_quad_meshing/internal/quad_shape.h>
#include <CGAL/Foliation_quad_meshing/internal/scale_normalisation.h>
#include <CGAL/Foliation_quad_meshing/internal/shared_input_surface.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <memory>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {

namespace fqm_np {
enum smooth_quad_mesh_t { smooth_quad_mesh };
} // namespace fqm_np

namespace parameters {
#ifndef DOXYGEN_RUNNING
CGAL_FQM_ADD_NAMED_PARAMETER(smooth_quad_mesh, smooth_quad_mesh)
#endif
} // namespace parameters

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the report of `smooth_quad_mesh()`: what moved, and the quad measures before and after.

  The measures are those of `evaluate_quad_mesh_quality()` (scaled Jacobian against the input's
  normal, aspect ratio) and `edge_length_variation()`.
*/
struct Quad_mesh_smoothing_report
{
  /// `true` iff the pass ran: the quad mesh is a valid, manifold polygon mesh of quads; `false`
  /// (and the mesh untouched) otherwise, or when the entry points were told not to smooth
  bool ran = false;
  /// why the pass did not run (empty if it ran)
  std::string message;
  /// the number of sweeps over the vertices (each visits the vertices whose neighbourhood changed;
  /// see `smooth_quad_mesh()` for when they stop)
  std::size_t iterations = 0;
  /// interior vertices that relax on the surface (valence 4, not constrained)
  std::size_t number_of_free_vertices = 0;
  /// boundary vertices that slide along the input boundary (two quads, not constrained)
  std::size_t number_of_sliding_vertices = 0;
  /// vertices that stay where they are: corners, zeros and other singular vertices, constrained vertices
  std::size_t number_of_fixed_vertices = 0;
  /// moves accepted at the full step
  std::size_t accepted_moves = 0;
  /// moves accepted at a halved or quartered step only
  std::size_t shortened_moves = 0;
  /// moves rejected at every step (see `smooth_quad_mesh()`)
  std::size_t rejected_moves = 0;
  /// the coefficient of variation of the edge lengths before the pass
  double edge_length_variation_before = std::numeric_limits<double>::quiet_NaN();
  /// ... and after
  double edge_length_variation_after = std::numeric_limits<double>::quiet_NaN();
  /// the smallest scaled Jacobian over the quad corners before the pass
  double min_scaled_jacobian_before = std::numeric_limits<double>::quiet_NaN();
  /// ... and after (at least the smaller of `min_scaled_jacobian_before` and `0.9`, see `smooth_quad_mesh()`)
  double min_scaled_jacobian_after = std::numeric_limits<double>::quiet_NaN();
  /// the mean scaled Jacobian over the quad corners before the pass
  double mean_scaled_jacobian_before = std::numeric_limits<double>::quiet_NaN();
  /// ... and after
  double mean_scaled_jacobian_after = std::numeric_limits<double>::quiet_NaN();
  /// the largest ratio of longest to shortest edge of a quad before the pass
  double max_aspect_ratio_before = std::numeric_limits<double>::quiet_NaN();
  /// ... and after
  double max_aspect_ratio_after = std::numeric_limits<double>::quiet_NaN();
  /// the largest distance a vertex moved, relative to the input's bounding box diagonal
  double max_displacement = 0;
  /// the largest distance of a quad mesh vertex to the input surface after the pass, relative to the diagonal
  double max_distance_to_surface = 0;
  /// seconds spent
  double time = 0;
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief moves the vertices of a quad mesh of `tm` to make its quads more even, without changing
  its connectivity, its corners or its singular vertices.

  Every sweep visits the vertices in the order of `vertices(quads)` (the pass is deterministic)
  and moves each movable vertex towards the centroid of its neighbours:
  - an interior vertex of valence 4 moves in the tangent plane of the input there, and is then
    projected onto the input surface (the closest point of an AABB tree of `tm`);
  - a boundary vertex with two quads slides along the input's boundary: it stays on the same
    boundary loop, strictly between its two boundary neighbours (so it never passes a corner or
    another vertex), at the point of that arc nearest to the centroid;
  - every other vertex stays: boundary vertices with other than two quads (the corners, the zeros
    on glued segments), interior vertices of valence other than 4 (the zeros), the vertices of
    kind `Quad_vertex_kind::CORNER` or `Quad_vertex_kind::ZERO` in `quad_vertex_kind_map`, and
    those `vertex_is_constrained_map` marks.

  A move is accepted only if
  - the smallest scaled Jacobian (as in `evaluate_quad_mesh_quality()`) of the quads around the
    vertex does not decrease, or stays at least `0.9` (quads that good may trade some of their
    angle for even sizes: on a graded grid of rectangles, whose scaled Jacobians are all `1`,
    every single move lowers one),
  - the largest aspect ratio of the quads around the vertex does not increase, or stays at most
    `2` (without this rule the pass made the worst quad of a plate with a hole more elongated,
    1.75 -> 1.89, while evening the sizes), and
  - the lengths of the edges at the vertex get more even (their squared deviations from their
    mean sum to no more than before), unless the move repairs a bad quad: a quad around it is
    below `0.9` and the move raises the smallest scaled Jacobian there, or above aspect ratio `2`
    and the move lowers the largest aspect ratio there (on a curved input the centroid only
    approximates the even position: without this rule an exact grid bent onto a cylinder
    drifted by 2%);

  otherwise half the step, then a quarter, are tried, and the vertex stays if neither is accepted.
  Hence no quad gets inverted, the minimum scaled Jacobian of the mesh never decreases below the
  smaller of its value before the pass and `0.9`, and the maximum aspect ratio never increases
  above the larger of its value before and `2`. After the first sweep, only the vertices that
  moved (by more than `1e-4` times the mean edge length) in the previous sweep and their
  neighbours are visited. The sweeps stop after `number_of_iterations`, when no vertex moved, or
  when a sweep improved no measure by more than `0.2%`: the edge-length variation and the
  maximum aspect ratio (relative), the minimum scaled Jacobian (by `0.002`). The sweeps converge
  slowly: on a plate with a hole the edge-length variation went from 0.240 to 0.227 in the
  5 sweeps this rule runs, and to 0.226 in the 31 sweeps until no vertex moved, at six times
  the cost.

  The centroid of the neighbours is the position that evens the lengths of the edges at the
  vertex: the edge length variation and the aspect ratios go down where the quantisation made
  rows or columns uneven. A regular grid of a rectangle is a fixed point (each vertex already is
  the centroid of its neighbours, each boundary vertex the nearest boundary point to it).

  \tparam QuadMesh a model of `FaceListGraph` whose vertex point map is writable and whose points
          are constructible from three `double`s
  \tparam TriangleMesh a model of `FaceListGraph`
  \param quads the quad mesh, whose vertices lie on `tm` and whose boundary vertices lie on the
     boundary of `tm` (as the entry points make them); its points are updated
  \param tm the input triangle mesh
  \param np_quads optional named parameters for `quads`:
     `vertex_point_map` (default `boost::get(CGAL::vertex_point, quads)`),
     `quad_vertex_kind_map` (a `ReadablePropertyMap` from vertices to `Quad_vertex_kind`, e.g. the one
     the extraction filled; default: none),
     `vertex_is_constrained_map` (a `ReadablePropertyMap` from vertices to `bool`; default: none),
     `number_of_iterations` (the most sweeps, default `20`)
  \param np_tm optional named parameters for `tm`: `vertex_point_map`, `geom_traits`
  \return the report; the mesh is left untouched if it is not a valid, manifold mesh of quads
  \pre `tm` is a valid triangle mesh
*/
template <typename QuadMesh, typename TriangleMesh,
          typename NamedParametersQ = parameters::Default_named_parameters,
          typename NamedParametersT = parameters::Default_named_parameters>
Quad_mesh_smoothing_report smooth_quad_mesh(QuadMesh& quads, const TriangleMesh& tm,
                                            const NamedParametersQ& np_quads = parameters::default_values(),
                                            const NamedParametersT& np_tm = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename boost::graph_traits<QuadMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<QuadMesh>::face_descriptor face_descriptor;
  typedef typename internal::Get_traits<TriangleMesh, NamedParametersT>::type GT;
  typedef internal::Input_surface_of<TriangleMesh, NamedParametersT> Input_of;
  typedef typename Input_of::Point_map VPM_T;
  typedef typename Input_of::type Surface;
  typedef internal::Qs_boundary<TriangleMesh, Surface> Boundary;
  const auto t0 = std::chrono::steady_clock::now();
  Quad_mesh_smoothing_report r;
  auto finish = [&]() {
    r.time = internal::seconds_since(t0);
    return r;
  };

  if(!is_valid_polygon_mesh(quads) || !internal::all_vertices_are_manifold(quads) || faces(quads).empty()) {
    r.message = "not a valid manifold polygon mesh";
    return finish();
  }
  for(face_descriptor f : faces(quads))
    if(halfedges_around_face(halfedge(f, quads), quads).size() != 4) {
      r.message = "a face is not a quad";
      return finish();
    }

  // Both meshes in the input's normalised frame (internal/scale_normalisation.h), as the checker sees them.
  double scale = 1;
  const VPM_T vpm_t = Input_of::point_map(tm, np_tm, scale);
  std::unique_ptr<const Surface> own_surface;
  const Surface& surface = internal::input_surface_from(tm, vpm_t, np_tm, own_surface);
  const Boundary boundary(tm, vpm_t, get_initialized_vertex_index_map(tm, np_tm), surface);
  auto vpm_q = choose_parameter(get_parameter(np_quads, internal_np::vertex_point), get_property_map(vertex_point, quads));
  const std::size_t max_iterations =
    std::size_t(choose_parameter(get_parameter(np_quads, internal_np::number_of_iterations), std::size_t(20)));

  internal::Quad_mesh_smoother<QuadMesh, GT, Surface, Boundary, Quad_mesh_smoothing_report> smoother(quads, surface, boundary,
                                                                                                   scale, r);
  smoother.assign_roles(vpm_q, internal::quad_vertex_kind_map_of<QuadMesh>(np_quads),
                        choose_parameter(get_parameter(np_quads, internal_np::vertex_is_constrained),
                                         CGAL::Constant_property_map<vertex_descriptor, bool>(false)));
  {
    const internal::Polygon_shape s = smoother.measure();
    r.min_scaled_jacobian_before = s.min_scaled_jacobian;
    r.mean_scaled_jacobian_before = s.mean_scaled_jacobian();
    r.max_aspect_ratio_before = s.max_aspect_ratio;
    r.edge_length_variation_before = edge_length_variation(quads, np_quads);
  }
  smoother.sweep(max_iterations);
  smoother.write_back(vpm_q);
  {
    const internal::Polygon_shape s = smoother.measure();
    r.min_scaled_jacobian_after = s.min_scaled_jacobian;
    r.mean_scaled_jacobian_after = s.mean_scaled_jacobian();
    r.max_aspect_ratio_after = s.max_aspect_ratio;
    r.edge_length_variation_after = edge_length_variation(quads, np_quads);
  }
  r.ran = true;
  return finish();
}

} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_QUAD_MESH_SMOOTHING_H
