// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An independent check of a quad mesh against the triangle mesh it claims to mesh: the
// quality bar of the method (user manual, "The Output Contract"), usable on quad meshes from any source.

#ifndef CGAL_FOLIATION_QUAD_MESHING_QUAD_MESH_QUALITY_H
#define CGAL_FOLIATION_QUAD_MESHING_QUAD_MESH_QUALITY_H

#include <CGAL/Foliation_quad_meshing/feasibility.h>
#include <CGAL/Foliation_quad_meshing/parameters.h>
#include <CGAL/Foliation_quad_meshing/internal/boundary_loops.h>
#include <CGAL/Foliation_quad_meshing/internal/mesh_checks.h>
#include <CGAL/Foliation_quad_meshing/internal/quad_shape.h>
#include <CGAL/Foliation_quad_meshing/internal/scale_normalisation.h>
#include <CGAL/Foliation_quad_meshing/internal/shared_input_surface.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the result of `evaluate_quad_mesh_quality()`: every structural and geometric check of
  the method's quality bar, as numbers a user can inspect.

  Distances are relative to the diagonal of the input's bounding box.
*/
struct Quad_mesh_quality
{
  /// numbers of vertices and faces of the quad mesh
  std::size_t number_of_vertices = 0;
  /// number of faces of the quad mesh
  std::size_t number_of_faces = 0;
  /// `true` iff every face has four sides
  bool pure_quads = false;
  /// `true` iff the mesh is a valid polygon mesh whose vertices are all manifold
  bool manifold = false;
  /// number of connected components
  std::size_t number_of_components = 0;
  /// `V - E + F` of the quad mesh
  int euler_characteristic = 0;
  /// `V - E + F` of the input
  int input_euler_characteristic = 0;
  /// number of boundary loops of the quad mesh
  std::size_t number_of_boundary_loops = 0;
  /// number of boundary loops of the input
  std::size_t input_number_of_boundary_loops = 0;

  /// number of interior vertices of each valence (number of incident edges)
  std::map<int, std::size_t> interior_valences;
  /// number of non-corner boundary vertices with each number of incident quads
  std::map<int, std::size_t> boundary_quad_counts;
  /// number of interior vertices of odd valence (3, 5, ...), which the method never creates
  std::size_t odd_interior_vertices = 0;
  /// `sum(valence - 4)` over interior vertices
  int interior_defect = 0;
  /// `sum(q - 2)` over boundary vertices that are not input corners, `q` their quad count
  int boundary_defect = 0;
  /// `-2 Q` of the input (the value `interior_defect + boundary_defect` must have)
  int expected_defect = 0;

  /// number of input corners (boundary vertices with target `n != 0`) considered
  std::size_t number_of_corners = 0;
  /// number of input corners that are a quad mesh vertex with `2 - n` incident quads
  std::size_t preserved_corners = 0;
  /// number of input corners that no quad mesh vertex matches (within `1e-6` relative)
  std::size_t missing_corners = 0;

  /// smallest scaled Jacobian over all quad corners (`1` for a rectangle, `<= 0` inverted)
  double min_scaled_jacobian = std::numeric_limits<double>::infinity();
  /// mean scaled Jacobian over all quad corners
  double mean_scaled_jacobian = 0;
  /// number of quad corners with scaled Jacobian `<= 0`
  std::size_t inverted_corners = 0;
  /// largest ratio, over the quads, of the longest to the shortest edge
  double max_aspect_ratio = 0;
  /// mean of that ratio
  double mean_aspect_ratio = 0;
  /// largest distance of a quad mesh vertex to the input surface
  double max_distance_to_surface = 0;
  /// largest distance of a boundary vertex of the quad mesh to the input boundary
  double max_boundary_distance = 0;

  /// `true` iff the structural checks that depend on the connectivity alone hold (moving vertices
  /// changes none of them): pure quads, manifold, one component, the input's Euler characteristic
  /// and boundary loop count, no odd interior valence, defects summing to `expected_defect`,
  /// every corner preserved
  bool has_valid_connectivity() const
  {
    return pure_quads && manifold && number_of_components == 1 && euler_characteristic == input_euler_characteristic &&
           number_of_boundary_loops == input_number_of_boundary_loops && odd_interior_vertices == 0 &&
           interior_defect + boundary_defect == expected_defect && preserved_corners == number_of_corners;
  }

  /// `true` iff the structural checks hold: `has_valid_connectivity()` and no inverted corner
  bool is_structurally_valid() const { return has_valid_connectivity() && inverted_corners == 0; }

  /// the largest distance, relative to the input's bounding box diagonal, at which a quad mesh
  /// vertex still counts as on the input surface (and a boundary vertex as on its boundary)
  static constexpr double surface_tolerance() { return 1e-6; }

  /// `true` iff the quad mesh meets the entry points' output contract: at least one quad,
  /// `is_structurally_valid()`, and every vertex within `surface_tolerance()` of the input
  /// surface, every boundary vertex within it of the input boundary. The entry points return
  /// `Status::OK` only for a mesh that satisfies it.
  bool satisfies_output_contract() const
  {
    return number_of_faces > 0 && is_structurally_valid() && max_distance_to_surface <= surface_tolerance() &&
           max_boundary_distance <= surface_tolerance();
  }

  /// the checks of `satisfies_output_contract()` that fail, as one sentence (empty if none)
  std::string failed_checks() const
  {
    std::ostringstream o;
    const char* sep = "";
    auto say = [&](const auto&... parts) {
      o << sep;
      (o << ... << parts);
      sep = "; ";
    };
    if(number_of_faces == 0) say("no quad");
    if(!manifold) say("not a manifold polygon mesh");
    if(manifold && !pure_quads) say("a face is not a quad");
    if(manifold && number_of_components != 1) say(number_of_components, " connected components instead of 1");
    if(manifold && euler_characteristic != input_euler_characteristic)
      say("Euler characteristic ", euler_characteristic, " instead of the input's ", input_euler_characteristic);
    if(manifold && number_of_boundary_loops != input_number_of_boundary_loops)
      say(number_of_boundary_loops, " boundary loops instead of the input's ", input_number_of_boundary_loops);
    if(odd_interior_vertices > 0) say(odd_interior_vertices, " interior vertices of odd valence");
    if(manifold && interior_defect + boundary_defect != expected_defect)
      say("valence defect ", interior_defect + boundary_defect, " instead of -2Q = ", expected_defect);
    if(preserved_corners != number_of_corners)
      say(number_of_corners - preserved_corners, " of ", number_of_corners, " corners without their 2 - n quads");
    if(inverted_corners > 0) say(inverted_corners, " inverted quad corners (scaled Jacobian <= 0)");
    if(!(max_distance_to_surface <= surface_tolerance()))
      say("a vertex at ", max_distance_to_surface, " x the diagonal from the input surface");
    if(!(max_boundary_distance <= surface_tolerance()))
      say("a boundary vertex at ", max_boundary_distance, " x the diagonal from the input boundary");
    return o.str();
  }
};

namespace internal {

// The number of quads around vertex v.
template <typename QuadMesh>
int quads_around(typename boost::graph_traits<QuadMesh>::vertex_descriptor v, const QuadMesh& quads)
{
  int n = 0;
  for(auto f : faces_around_target(halfedge(v, quads), quads))
    if(f != boost::graph_traits<QuadMesh>::null_face()) ++n;
  return n;
}

// The connectivity of a valid polygon mesh: pure quads, components and boundary loops.
template <typename QuadMesh, typename NamedParametersQ>
void measure_connectivity(const QuadMesh& quads, const NamedParametersQ& np_quads, Quad_mesh_quality& q)
{
  q.pure_quads = true;
  for(auto f : faces(quads)) {
    std::size_t sides = 0;
    for(auto h : halfedges_around_face(halfedge(f, quads), quads)) { (void)h; ++sides; }
    if(sides != 4) q.pure_quads = false;
  }
  const auto vim = get_initialized_vertex_index_map(quads, np_quads);
  q.number_of_components = internal::number_of_vertex_components(quads, vim);
  q.number_of_boundary_loops = internal::ordered_boundary_loops(quads, vim).size();
}

// The largest distances of the quad mesh vertices to the input surface, and of its boundary
// vertices to the input boundary.
template <typename QuadMesh, typename QuadPoint, typename Surface>
void measure_distances(const QuadMesh& quads, const QuadPoint& point_q, const Surface& surface, Quad_mesh_quality& q)
{
  const double diagonal = surface.diagonal;
  for(auto v : vertices(quads)) {
    const auto p = point_q(v);
    q.max_distance_to_surface = (std::max)(q.max_distance_to_surface,
      std::sqrt(surface.squared_distance(p)) / diagonal);
    if(is_border(v, quads))
      q.max_boundary_distance = (std::max)(q.max_boundary_distance,
        std::sqrt(surface.squared_border_distance(p)) / diagonal);
  }
}

// Corners: the quad mesh vertex nearest to each input corner, which takes the corner's target in
// `corner_target`. A linear scan per corner: corners x quad vertices (at 1M input triangles, 8
// corners and about 10^5 quad vertices, under 1 ms), cheaper than building a tree per evaluation.
template <typename Point_3, typename QuadMesh, typename TriangleMesh, typename InputPointMap, typename QuadPoint,
          typename CornerTargetMap>
void match_input_corners(const QuadMesh& quads, const Feasibility_report<TriangleMesh>& report, const InputPointMap& vpm_t,
                         const QuadPoint& point_q, double diagonal, CornerTargetMap& corner_target, Quad_mesh_quality& q)
{
  std::vector<std::pair<Point_3, typename boost::graph_traits<QuadMesh>::vertex_descriptor> > quad_points;
  for(auto v : vertices(quads)) quad_points.emplace_back(point_q(v), v);
  for(const auto& loop : report.boundary_loops)
    for(std::size_t i : loop.corners) {
      ++q.number_of_corners;
      const Point_3 c = get(vpm_t, loop.vertices[i]);
      auto best = quad_points.end();
      double best_d = std::numeric_limits<double>::infinity();
      for(auto it = quad_points.begin(); it != quad_points.end(); ++it) {
        const double d = CGAL::to_double(CGAL::squared_distance(it->first, c));
        if(d < best_d) { best_d = d; best = it; }
      }
      if(best == quad_points.end() || std::sqrt(best_d) > 1e-6 * diagonal || !is_border(best->second, quads)) {
        ++q.missing_corners;
        continue;
      }
      put(corner_target, best->second, loop.targets[i]);
      if(quads_around(best->second, quads) == 2 - loop.targets[i]) ++q.preserved_corners;
    }
}

// Valences and boundary quad counts of the vertices that are not input corners.
template <typename QuadMesh, typename CornerTargetMap>
void count_valences(const QuadMesh& quads, const CornerTargetMap& corner_target, int not_a_corner, Quad_mesh_quality& q)
{
  for(auto v : vertices(quads)) {
    if(is_border(v, quads)) {
      if(get(corner_target, v) != not_a_corner) continue;
      const int n = quads_around(v, quads);
      ++q.boundary_quad_counts[n];
      q.boundary_defect += n - 2;
    } else {
      const int valence = int(degree(v, quads));
      ++q.interior_valences[valence];
      q.interior_defect += valence - 4;
      if(valence % 2 != 0) ++q.odd_interior_vertices;
    }
  }
}

// Scaled Jacobians and aspect ratios.
template <typename QuadMesh, typename QuadPoint, typename Surface>
void measure_shapes(const QuadMesh& quads, const QuadPoint& point_q, const Surface& surface, Quad_mesh_quality& q)
{
  internal::Polygon_shape shape;
  for(auto f : faces(quads)) shape.add_face(f, quads, point_q, surface);
  q.min_scaled_jacobian = shape.min_scaled_jacobian;
  q.inverted_corners = shape.inverted_corners;
  q.max_aspect_ratio = shape.max_aspect_ratio;
  if(shape.corners > 0) q.mean_scaled_jacobian = shape.mean_scaled_jacobian();
  else q.min_scaled_jacobian = -std::numeric_limits<double>::infinity(); // no quad: nothing to rank it by
  q.mean_aspect_ratio = shape.mean_aspect_ratio();
}

// evaluate_quad_mesh_quality() against the feasibility report of `tm` the caller already has
// (the entry points evaluate every candidate against the report of their own analysis).
template <typename QuadMesh, typename TriangleMesh, typename NamedParametersQ, typename NamedParametersT>
Quad_mesh_quality evaluate_quad_mesh_quality_against(const QuadMesh& quads, const TriangleMesh& tm,
                                                     const Feasibility_report<TriangleMesh>& report,
                                                     const NamedParametersQ& np_quads, const NamedParametersT& np_tm)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename internal::Get_traits<TriangleMesh, NamedParametersT>::type GT;
  typedef typename GT::Point_3 Point_3;
  // both meshes scaled by the input's normalising power of two (exact, see
  // internal/scale_normalisation.h), so that no square over- or underflows at any scale
  typedef internal::Input_surface_of<TriangleMesh, NamedParametersT> Input_of;
  double scale = 1;
  const typename Input_of::Point_map vpm_t = Input_of::point_map(tm, np_tm, scale);
  const auto vpm_q = choose_parameter(get_parameter(np_quads, internal_np::vertex_point),
                                      get_const_property_map(vertex_point, quads));
  auto point_q = [&](typename boost::graph_traits<QuadMesh>::vertex_descriptor v) {
    const auto& p = get(vpm_q, v);
    return Point_3(scale * CGAL::to_double(p.x()), scale * CGAL::to_double(p.y()), scale * CGAL::to_double(p.z()));
  };

  Quad_mesh_quality q;
  q.number_of_vertices = vertices(quads).size();
  q.number_of_faces = faces(quads).size();
  q.euler_characteristic = int(q.number_of_vertices) - int(edges(quads).size()) + int(q.number_of_faces);

  q.input_euler_characteristic = report.euler_characteristic;
  q.input_number_of_boundary_loops = report.boundary_loops.size();
  q.expected_defect = -report.twice_Q;

  // A broken halfedge structure cannot be traversed: only the counts, and the worst values of
  // the measures, so that no ranking prefers such a mesh. A valid one with non-manifold
  // vertices is measured in full.
  const bool valid = is_valid_polygon_mesh(quads);
  q.manifold = valid && internal::all_vertices_are_manifold(quads);
  if(!valid) {
    q.min_scaled_jacobian = -std::numeric_limits<double>::infinity();
    q.max_aspect_ratio = std::numeric_limits<double>::infinity();
    q.max_distance_to_surface = q.max_boundary_distance = std::numeric_limits<double>::infinity();
    return q;
  }
  measure_connectivity(quads, np_quads, q);

  // Geometry of the input: the diagonal, the surface and the boundary as AABB trees.
  std::unique_ptr<const typename Input_of::type> own_surface;
  const auto& surface = internal::input_surface_from(tm, vpm_t, np_tm, own_surface);
  measure_distances(quads, point_q, surface, q);

  // Corners: the target of each input corner at the quad mesh vertex matching it.
  const int not_a_corner = std::numeric_limits<int>::min();
  auto corner_target = get(CGAL::dynamic_vertex_property_t<int>(), quads);
  for(auto v : vertices(quads)) put(corner_target, v, not_a_corner);
  match_input_corners<Point_3>(quads, report, vpm_t, point_q, surface.diagonal, corner_target, q);
  count_valences(quads, corner_target, not_a_corner, q);
  measure_shapes(quads, point_q, surface, q);
  return q;
}

} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief checks a quad mesh against the triangle mesh it meshes, independently of how it was made.

  The input's corners and `Q` come from `analyze_corner_preserving_feasibility(tm, np_tm)`
  (or `analyze_plain_foliation_feasibility()` when `method == Method::PLAIN`, so that every
  boundary vertex is expected to have two quads). A corner with target `n` is preserved if a
  quad mesh vertex lies at it (within `1e-6` of the bounding box diagonal) with `2 - n` quads.

  The scaled Jacobian at a quad corner `p` with neighbours `a` (next) and `b` (previous) is
  `((a - p) x (b - p)) . N / (|a - p| |b - p|)`, `N` the unit normal of the input face nearest
  to the quad's centroid: it is `1` at a right angle and not positive where the quad folds
  over or turns against the input's orientation.

  \tparam QuadMesh a model of `FaceListGraph`
  \tparam TriangleMesh a model of `FaceListGraph`
  \param quads the quad mesh
  \param tm the input triangle mesh
  \param method which method's boundary expectations apply
  \param np_quads optional named parameters for `quads`: `vertex_point_map`
  \param np_tm optional named parameters for `tm`: `vertex_point_map`, `geom_traits`, and
     the corner classification parameters of `classify_boundary_corners()`
  \return the measures; if `quads` is not a valid polygon mesh (its halfedge structure is
     broken), only the counts, `manifold == false`, and the worst value of every measure
     (minimum scaled Jacobian `-inf`, aspect ratio and distances `+inf`); an empty mesh has
     minimum scaled Jacobian `-inf`. Both meshes are measured with their points scaled by the
     same power of two, exactly, so the measures are scale-invariant over the whole
     floating-point range.
  \pre `tm` is a valid triangle mesh (see `analyze_corner_preserving_feasibility()`)
*/
template <typename QuadMesh, typename TriangleMesh,
          typename NamedParametersQ = parameters::Default_named_parameters,
          typename NamedParametersT = parameters::Default_named_parameters>
Quad_mesh_quality evaluate_quad_mesh_quality(const QuadMesh& quads, const TriangleMesh& tm,
                                             Method method = Method::CORNER_PRESERVING,
                                             const NamedParametersQ& np_quads = parameters::default_values(),
                                             const NamedParametersT& np_tm = parameters::default_values())
{
  return internal::evaluate_quad_mesh_quality_against(quads, tm,
                                                      method == Method::PLAIN ? analyze_plain_foliation_feasibility(tm, np_tm)
                                                                              : analyze_corner_preserving_feasibility(tm, np_tm),
                                                      np_quads, np_tm);
}

} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_QUAD_MESH_QUALITY_H
