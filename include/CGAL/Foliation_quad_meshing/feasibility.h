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
#include <CGAL/Foliation_quad_meshing/internal/mesh_checks.h>
#include <CGAL/Foliation_quad_meshing/internal/scale_normalisation.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Dynamic_property_map.h>

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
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

// The analysis proper, on points normalised by analyze_feasibility() below.
template <typename TriangleMesh, typename NamedParameters>
Feasibility_report<TriangleMesh> analyze_normalised_feasibility(const TriangleMesh& tm, Method method,
                                                                const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename Get_traits<TriangleMesh, NamedParameters>::type GT;
  const GT gt = choose_parameter<GT>(get_parameter(np, internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(vertex_point, tm));
  const auto vim = get_initialized_vertex_index_map(tm, np);
  const bool allow_concave = choose_parameter(get_parameter(np, fqm_np::allow_concave_corners), false);

  Feasibility_report<TriangleMesh> r;
  r.method = method;
  std::ostringstream msg;
  auto fail = [&r](Status s) { r.failed_conditions.push_back(s); };
  auto finish = [&r, &msg]() {
    r.status = r.failed_conditions.empty() ? Status::OK : r.failed_conditions.front();
    r.message = msg.str();
    return r;
  };

  r.number_of_vertices = vertices(tm).size();
  r.number_of_edges = edges(tm).size();
  r.number_of_faces = faces(tm).size();
  r.euler_characteristic = int(r.number_of_vertices) - int(r.number_of_edges) + int(r.number_of_faces);

  // Structural conditions: when one fails, nothing later can be evaluated safely.
  if(!all_faces_are_triangles(tm)) {
    fail(Status::NOT_TRIANGLE_MESH);
    msg << "not a triangle mesh: a face has more than three sides";
    return finish();
  }
  // an isolated vertex is a component of its own (CGAL's validity check would call the mesh
  // invalid, which hides the reason)
  for(auto v : vertices(tm))
    if(halfedge(v, tm) == boost::graph_traits<TriangleMesh>::null_halfedge()) {
      fail(Status::NOT_CONNECTED);
      msg << "vertex " << get(vim, v) << " is isolated (in no face): the mesh has more than one connected component";
      return finish();
    }
  if(!is_valid_polygon_mesh(tm) || !all_vertices_are_manifold(tm)) {
    fail(Status::INVALID_MESH);
    msg << "not a valid manifold triangle mesh (broken halfedge structure or a non-manifold vertex)";
    return finish();
  }
  for(auto v : vertices(tm)) {
    const auto& p = get(vpm, v);
    if(!(std::isfinite)(CGAL::to_double(p.x())) || !(std::isfinite)(CGAL::to_double(p.y())) ||
       !(std::isfinite)(CGAL::to_double(p.z()))) {
      fail(Status::NON_FINITE_COORDINATES);
      msg << "vertex " << get(vim, v) << " has a non-finite coordinate";
      return finish();
    }
  }
  const auto collinear = gt.collinear_3_object();
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    if(collinear(get(vpm, source(h, tm)), get(vpm, target(h, tm)), get(vpm, target(next(h, tm), tm)))) {
      fail(Status::DEGENERATE_FACES);
      msg << "a triangle has zero area (vertices " << get(vim, source(h, tm)) << ", "
          << get(vim, target(h, tm)) << ", " << get(vim, target(next(h, tm), tm))
          << "): its angles, hence the corner classification and the Laplacian, are undefined";
      return finish();
    }
    // Numerically flat: height below 1e-10 times the longest edge. Its cotangent weights reach
    // about 1e10 and the double-precision Laplacian loses the other weights' digits (found by
    // the fuzz harness: a triangle of relative height 2e-13 gave a harmonic map whose energy
    // grew during the solve).
    const auto& pa = get(vpm, source(h, tm));
    const auto& pb = get(vpm, target(h, tm));
    const auto& pc = get(vpm, target(next(h, tm), tm));
    const double u[3] = {CGAL::to_double(pb.x()) - CGAL::to_double(pa.x()), CGAL::to_double(pb.y()) - CGAL::to_double(pa.y()),
                         CGAL::to_double(pb.z()) - CGAL::to_double(pa.z())};
    const double w[3] = {CGAL::to_double(pc.x()) - CGAL::to_double(pa.x()), CGAL::to_double(pc.y()) - CGAL::to_double(pa.y()),
                         CGAL::to_double(pc.z()) - CGAL::to_double(pa.z())};
    const double c[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const double l2[3] = {u[0] * u[0] + u[1] * u[1] + u[2] * u[2], w[0] * w[0] + w[1] * w[1] + w[2] * w[2],
                          (u[0] - w[0]) * (u[0] - w[0]) + (u[1] - w[1]) * (u[1] - w[1]) + (u[2] - w[2]) * (u[2] - w[2])};
    const double longest2 = (std::max)(l2[0], (std::max)(l2[1], l2[2]));
    const double twice_area = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    // (scale-free: height / longest edge = twice_area / longest^2; squares that under- or
    // overflow make the test fail, a status rather than a garbage Laplacian)
    if(!(twice_area > 1e-10 * longest2) || !(std::isfinite)(longest2)) {
      fail(Status::DEGENERATE_FACES);
      msg << "a triangle is numerically flat (vertices " << get(vim, source(h, tm)) << ", " << get(vim, target(h, tm))
          << ", " << get(vim, target(next(h, tm), tm)) << "; height / longest edge " << twice_area / longest2
          << " < 1e-10): its cotangent weights would swamp the Laplacian";
      return finish();
    }
  }

  // Topology.
  r.number_of_components = number_of_vertex_components(tm, vim);
  const auto loops = ordered_boundary_loops(tm, vim);
  const int b = int(loops.size());
  r.genus = (2 - b - r.euler_characteristic) / 2;
  if(r.number_of_components != 1) {
    fail(Status::NOT_CONNECTED);
    msg << "the mesh has " << r.number_of_components << " connected components, not 1";
    return finish();
  }
  if(b == 0) {
    fail(Status::CLOSED_SURFACE);
    msg << "the surface is closed: the method needs at least one boundary loop";
    return finish();
  }
  if(r.genus != 0) {
    fail(Status::POSITIVE_GENUS);
    msg << "the surface has genus " << r.genus << " (chi = " << r.euler_characteristic << ", "
        << b << " boundary loops); the method needs genus 0";
    return finish();
  }

  // Step 1 and the Gauss-Bonnet quantity.
  auto targets = get(CGAL::dynamic_vertex_property_t<int>(), tm);
  auto curvatures = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  if(method == Method::CORNER_PRESERVING)
    classify_boundary_corners(tm, targets, parameters::boundary_curvature_map(np, curvatures));
  else
    for(auto v : vertices(tm)) {
      put(targets, v, 0);
      if(is_border(v, tm)) put(curvatures, v, boundary_vertex_curvature(v, tm, np));
    }

  bool bad_user_target = false;
  for(const auto& hs : loops) {
    Boundary_loop<TriangleMesh> loop;
    loop.halfedges = hs;
    for(std::size_t i = 0; i < hs.size(); ++i) {
      const auto v = source(hs[i], tm);
      const int n = get(targets, v);
      loop.vertices.push_back(v);
      loop.curvatures.push_back(get(curvatures, v));
      loop.targets.push_back(n);
      if(n < -2 || n > 1) bad_user_target = true;
      if(n != 0) loop.corners.push_back(i);
      if(n < 0) ++loop.number_of_concave_corners;
      if(n > 0) ++r.number_of_convex_corners;
      loop.sum_of_targets += n;
    }
    r.sum_of_targets += loop.sum_of_targets;
    r.number_of_concave_corners += loop.number_of_concave_corners;
    if(!loop.corners.empty()) {
      if(r.cornered_loop < 0) r.cornered_loop = int(r.boundary_loops.size());
      ++r.number_of_cornered_loops;
    }
    r.boundary_loops.push_back(std::move(loop));
  }
  r.twice_Q = 4 * r.euler_characteristic - r.sum_of_targets;

  if(bad_user_target) {
    fail(Status::INVALID_PARAMETER);
    msg << "corner_target_map gives a value outside {1, 0, -1, -2}";
    return finish();
  }

  // The method's conditions, all evaluated so the report says every reason at once.
  std::ostringstream details;
  if(!r.Q_is_integral()) {
    fail(Status::Q_NOT_INTEGRAL);
    details << "Q = 2 chi - (sum n)/2 = " << r.Q() << " is not an integer (the paper's Gauss-Bonnet test)";
  }
  if(r.twice_Q > 0) {
    fail(Status::Q_POSITIVE);
    if(!details.str().empty()) details << "; ";
    details << "Q = " << r.Q() << " > 0: the interior would need positive curvature, but the method only creates zeros";
  }
  for(std::size_t l = 0; l < r.boundary_loops.size(); ++l)
    if(r.boundary_loops[l].corners.size() % 2 != 0) {
      fail(Status::ODD_CORNER_COUNT);
      if(!details.str().empty()) details << "; ";
      details << "boundary loop " << l << " has " << r.boundary_loops[l].corners.size()
              << " corners, an odd number, so its segments cannot be tagged alternately";
      break;
    }
  // Several cornered loops give a cover of positive genus, whose leaf space has cycles: the
  // metric-graph path (the one analysed with concave corners allowed) serves them, the star does not.
  if(r.number_of_cornered_loops > 1 && !allow_concave) {
    fail(Status::SEVERAL_CORNERED_LOOPS);
    if(!details.str().empty()) details << "; ";
    details << r.number_of_cornered_loops << " boundary loops have corners: the partial double cover is not of genus 0 "
            << "(the star cannot be its target)";
  }
  if(r.number_of_concave_corners > 0 && !allow_concave) {
    fail(Status::CONCAVE_CORNERS);
    if(!details.str().empty()) details << "; ";
    details << r.number_of_concave_corners << " concave corner(s) (n < 0): a generic quadratic differential gives "
            << "them one quad, not 2 - n; allow_concave_corners(true) builds that mesh for inspection (it fails the output contract)";
  }
  if(r.failed_conditions.empty()) {
    msg << "feasible: chi = " << r.euler_characteristic << ", " << b << " boundary loop(s), "
        << (r.number_of_convex_corners + r.number_of_concave_corners) << " corner(s), Q = " << r.Q()
        << " (" << -r.twice_Q / 2 << " simple zero(s) expected)";
  } else {
    msg << details.str();
  }
  return finish();
}

// Every length the analysis compares is relative, so it runs on the points scaled by a power
// of two into the unit range (exact; see internal/scale_normalisation.h): the same statuses
// from 1e-300 to 1e300.
template <typename TriangleMesh, typename NamedParameters>
Feasibility_report<TriangleMesh> analyze_feasibility(const TriangleMesh& tm, Method method, const NamedParameters& np)
{
  double scale = 1;
  return analyze_normalised_feasibility(tm, method, with_normalised_points(tm, np, scale));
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
