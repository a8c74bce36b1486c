// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 2 internals: the feasibility analysis, one member per group of conditions (the
// structural checks, the topology, the corner classes of the boundary loops, the method's
// conditions) and one for the message.
//
// The analysis fills a report `Report` (Feasibility_report of the public header) by field
// name and takes the public `Method` and `Boundary_loop` types from it, so that this header
// does not depend on the public one.

#ifndef CGAL_FOLIATION_QUAD_MESHING_INTERNAL_FEASIBILITY_ANALYSIS_H
#define CGAL_FOLIATION_QUAD_MESHING_INTERNAL_FEASIBILITY_ANALYSIS_H

#include <CGAL/Foliation_quad_meshing/boundary_corners.h>
#include <CGAL/Foliation_quad_meshing/parameters.h>
#include <CGAL/Foliation_quad_meshing/status.h>
#include <CGAL/Foliation_quad_meshing/internal/boundary_loops.h>
#include <CGAL/Foliation_quad_meshing/internal/mesh_checks.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Dynamic_property_map.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {
namespace internal {

// The analysis of `tm` (points already normalised by analyze_feasibility()) for `method`.
// The structural and topological checks stop at the first failure (nothing later can be
// evaluated safely); the method's conditions are all evaluated, so that the report says
// every reason at once.
template <typename TriangleMesh, typename NamedParameters, typename Report>
class Feasibility_analysis
{
  typedef decltype(Report::method) Method;
  typedef typename decltype(Report::boundary_loops)::value_type Boundary_loop;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor Halfedge;
  typedef typename Get_traits<TriangleMesh, NamedParameters>::type GT;

public:
  Feasibility_analysis(const TriangleMesh& tm, Method method, const NamedParameters& np)
    : m_tm(tm), m_np(np), m_method(method),
      m_gt(parameters::choose_parameter<GT>(parameters::get_parameter(np, internal_np::geom_traits))),
      m_vpm(parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                         get_const_property_map(vertex_point, tm))),
      m_vim(get_initialized_vertex_index_map(tm, np))
  {}

  Report run()
  {
    m_r.method = m_method;
    m_r.number_of_vertices = vertices(m_tm).size();
    m_r.number_of_edges = edges(m_tm).size();
    m_r.number_of_faces = faces(m_tm).size();
    m_r.euler_characteristic = int(m_r.number_of_vertices) - int(m_r.number_of_edges) + int(m_r.number_of_faces);
    if(check_structure() && check_coordinates() && check_faces() && check_topology() && classify_loops())
      check_conditions();
    return finish();
  }

private:
  // the first failed condition decides the status
  Report finish()
  {
    m_r.status = m_r.failed_conditions.empty() ? Status::OK : m_r.failed_conditions.front();
    m_r.message = m_msg.str();
    return m_r;
  }

  // records a failed structural or topological condition; its sentence goes to the message
  std::ostream& fail_check(Status s)
  {
    m_r.failed_conditions.push_back(s);
    return m_msg;
  }

  // records a failed condition of the method; its sentence joins the others'
  std::ostream& fail_condition(Status s)
  {
    m_r.failed_conditions.push_back(s);
    if(!m_details.str().empty()) m_details << "; ";
    return m_details;
  }

  bool check_structure()
  {
    if(!all_faces_are_triangles(m_tm)) {
      fail_check(Status::NOT_TRIANGLE_MESH) << "not a triangle mesh: a face has more than three sides";
      return false;
    }
    // an isolated vertex is a component of its own (CGAL's validity check would call the mesh
    // invalid, which hides the reason)
    for(auto v : vertices(m_tm))
      if(halfedge(v, m_tm) == boost::graph_traits<TriangleMesh>::null_halfedge()) {
        fail_check(Status::NOT_CONNECTED) << "vertex " << get(m_vim, v)
                                    << " is isolated (in no face): the mesh has more than one connected component";
        return false;
      }
    if(!is_valid_polygon_mesh(m_tm) || !all_vertices_are_manifold(m_tm)) {
      fail_check(Status::INVALID_MESH) << "not a valid manifold triangle mesh (broken halfedge structure or a non-manifold vertex)";
      return false;
    }
    return true;
  }

  bool check_coordinates()
  {
    for(auto v : vertices(m_tm)) {
      const auto& p = get(m_vpm, v);
      if(!(std::isfinite)(CGAL::to_double(p.x())) || !(std::isfinite)(CGAL::to_double(p.y())) ||
         !(std::isfinite)(CGAL::to_double(p.z()))) {
        fail_check(Status::NON_FINITE_COORDINATES) << "vertex " << get(m_vim, v) << " has a non-finite coordinate";
        return false;
      }
    }
    return true;
  }

  // No zero-area and no numerically flat triangle.
  bool check_faces()
  {
    const auto collinear = m_gt.collinear_3_object();
    for(auto f : faces(m_tm)) {
      const Halfedge h = halfedge(f, m_tm);
      if(collinear(get(m_vpm, source(h, m_tm)), get(m_vpm, target(h, m_tm)), get(m_vpm, target(next(h, m_tm), m_tm)))) {
        fail_check(Status::DEGENERATE_FACES) << "a triangle has zero area (" << face_vertices(h)
                                       << "): its angles, hence the corner classification and the Laplacian, are undefined";
        return false;
      }
      const std::pair<double, double> flatness = relative_height(h);
      // (scale-free: height / longest edge = twice_area / longest^2; squares that under- or
      // overflow make the test fail, a status rather than a garbage Laplacian)
      if(!(flatness.first > 1e-10 * flatness.second) || !(std::isfinite)(flatness.second)) {
        const double ratio = flatness.first / flatness.second;
        std::ostream& out = fail_check(Status::DEGENERATE_FACES);
        if((std::isfinite)(ratio))
          out << "a triangle is numerically flat (" << face_vertices(h) << "; height / longest edge " << ratio
              << " < 1e-10): its cotangent weights would swamp the Laplacian";
        else  // 0/0 or inf/inf: the triangle is too small or too large against the mesh's extent
          out << "a triangle's squared edge lengths under- or overflow double precision (" << face_vertices(h)
              << "): the triangle is too small or too large against the mesh's extent for cotangent weights";
        return false;
      }
    }
    return true;
  }

  // "vertices a, b, c" for the face of h
  std::string face_vertices(Halfedge h) const
  {
    std::ostringstream s;
    s << "vertices " << get(m_vim, source(h, m_tm)) << ", " << get(m_vim, target(h, m_tm)) << ", "
      << get(m_vim, target(next(h, m_tm), m_tm));
    return s.str();
  }

  // Twice the area and the squared longest edge of the face of h. Numerically flat means a
  // height below 1e-10 times the longest edge: the cotangent weights reach about 1e10 and
  // the double-precision Laplacian loses the other weights' digits (found by the fuzz
  // harness: a triangle of relative height 2e-13 gave a harmonic map whose energy grew
  // during the solve).
  std::pair<double, double> relative_height(Halfedge h) const
  {
    const auto& pa = get(m_vpm, source(h, m_tm));
    const auto& pb = get(m_vpm, target(h, m_tm));
    const auto& pc = get(m_vpm, target(next(h, m_tm), m_tm));
    const double u[3] = {CGAL::to_double(pb.x()) - CGAL::to_double(pa.x()), CGAL::to_double(pb.y()) - CGAL::to_double(pa.y()),
                         CGAL::to_double(pb.z()) - CGAL::to_double(pa.z())};
    const double w[3] = {CGAL::to_double(pc.x()) - CGAL::to_double(pa.x()), CGAL::to_double(pc.y()) - CGAL::to_double(pa.y()),
                         CGAL::to_double(pc.z()) - CGAL::to_double(pa.z())};
    const double c[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const double l2[3] = {u[0] * u[0] + u[1] * u[1] + u[2] * u[2], w[0] * w[0] + w[1] * w[1] + w[2] * w[2],
                          (u[0] - w[0]) * (u[0] - w[0]) + (u[1] - w[1]) * (u[1] - w[1]) + (u[2] - w[2]) * (u[2] - w[2])};
    const double longest2 = (std::max)(l2[0], (std::max)(l2[1], l2[2]));
    return std::make_pair(std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]), longest2);
  }

  // connected, with boundary, genus 0
  bool check_topology()
  {
    m_r.number_of_components = number_of_vertex_components(m_tm, m_vim);
    m_loops = ordered_boundary_loops(m_tm, m_vim);
    const int b = int(m_loops.size());
    m_r.genus = (2 - b - m_r.euler_characteristic) / 2;
    if(m_r.number_of_components != 1) {
      fail_check(Status::NOT_CONNECTED) << "the mesh has " << m_r.number_of_components << " connected components, not 1";
      return false;
    }
    if(b == 0) {
      fail_check(Status::CLOSED_SURFACE) << "the surface is closed: the method needs at least one boundary loop";
      return false;
    }
    if(m_r.genus != 0) {
      fail_check(Status::POSITIVE_GENUS) << "the surface has genus " << m_r.genus << " (chi = " << m_r.euler_characteristic
                                   << ", " << b << " boundary loops); the method needs genus 0";
      return false;
    }
    return true;
  }

  // Step 1 (the corner classes n of the boundary vertices; all 0 for the plain method), the
  // boundary loops with their corners, and the Gauss-Bonnet quantity; `false` for a
  // user-given class outside {1, 0, -1, -2}.
  bool classify_loops()
  {
    auto targets = get(CGAL::dynamic_vertex_property_t<int>(), m_tm);
    auto curvatures = get(CGAL::dynamic_vertex_property_t<double>(), m_tm);
    if(m_method == Method::CORNER_PRESERVING)
      classify_boundary_corners(m_tm, targets, parameters::boundary_curvature_map(m_np, curvatures));
    else
      for(auto v : vertices(m_tm)) {
        put(targets, v, 0);
        if(is_border(v, m_tm)) put(curvatures, v, boundary_vertex_curvature(v, m_tm, m_np));
      }
    bool bad_user_target = false;
    for(const auto& hs : m_loops) {
      Boundary_loop loop;
      loop.halfedges = hs;
      for(std::size_t i = 0; i < hs.size(); ++i) {
        const auto v = source(hs[i], m_tm);
        const int n = get(targets, v);
        loop.vertices.push_back(v);
        loop.curvatures.push_back(get(curvatures, v));
        loop.targets.push_back(n);
        if(n < -2 || n > 1) bad_user_target = true;
        if(n != 0) loop.corners.push_back(i);
        if(n < 0) ++loop.number_of_concave_corners;
        if(n > 0) ++m_r.number_of_convex_corners;
        loop.sum_of_targets += n;
      }
      m_r.sum_of_targets += loop.sum_of_targets;
      m_r.number_of_concave_corners += loop.number_of_concave_corners;
      if(!loop.corners.empty()) {
        if(m_r.cornered_loop < 0) m_r.cornered_loop = int(m_r.boundary_loops.size());
        ++m_r.number_of_cornered_loops;
      }
      m_r.boundary_loops.push_back(std::move(loop));
    }
    m_r.twice_Q = 4 * m_r.euler_characteristic - m_r.sum_of_targets;
    if(bad_user_target) {
      fail_check(Status::INVALID_PARAMETER) << "corner_target_map gives a value outside {1, 0, -1, -2}";
      return false;
    }
    return true;
  }

  // The method's conditions, in the order of Status; then the message.
  void check_conditions()
  {
    const bool allow_concave =
      parameters::choose_parameter(parameters::get_parameter(m_np, fqm_np::allow_concave_corners), false);
    if(!m_r.Q_is_integral())
      fail_condition(Status::Q_NOT_INTEGRAL) << "Q = 2 chi - (sum n)/2 = " << m_r.Q() << " is not an integer (the paper's Gauss-Bonnet test)";
    if(m_r.twice_Q > 0)
      fail_condition(Status::Q_POSITIVE) << "Q = " << m_r.Q() << " > 0: the interior would need positive curvature, but the method only creates zeros";
    for(std::size_t l = 0; l < m_r.boundary_loops.size(); ++l)
      if(m_r.boundary_loops[l].corners.size() % 2 != 0) {
        fail_condition(Status::ODD_CORNER_COUNT) << "boundary loop " << l << " has " << m_r.boundary_loops[l].corners.size()
                                       << " corners, an odd number, so its segments cannot be tagged alternately";
        break;
      }
    // Several cornered loops give a cover of positive genus, whose leaf space has cycles: the
    // metric-graph path (the one analysed with concave corners allowed) serves them, the star does not.
    if(m_r.number_of_cornered_loops > 1 && !allow_concave)
      fail_condition(Status::SEVERAL_CORNERED_LOOPS) << m_r.number_of_cornered_loops
                                           << " boundary loops have corners: the partial double cover is not of genus 0 "
                                           << "(the star cannot be its target)";
    if(m_r.number_of_concave_corners > 0 && !allow_concave)
      fail_condition(Status::CONCAVE_CORNERS) << m_r.number_of_concave_corners << " concave corner(s) (n < 0): a generic quadratic differential gives "
                                    << "them one quad, not 2 - n; allow_concave_corners(true) builds that mesh for inspection (it fails the output contract)";
    write_message();
  }

  // the failed conditions' sentences, or the numbers of a feasible input
  void write_message()
  {
    if(m_r.failed_conditions.empty())
      m_msg << "feasible: chi = " << m_r.euler_characteristic << ", " << m_loops.size() << " boundary loop(s), "
            << (m_r.number_of_convex_corners + m_r.number_of_concave_corners) << " corner(s), Q = " << m_r.Q()
            << " (" << -m_r.twice_Q / 2 << " simple zero(s) expected)";
    else
      m_msg << m_details.str();
  }

  const TriangleMesh& m_tm;
  const NamedParameters& m_np;
  const Method m_method;
  const GT m_gt;
  const typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type m_vpm;
  const typename GetInitializedVertexIndexMap<TriangleMesh, NamedParameters>::const_type m_vim;
  Report m_r;
  std::ostringstream m_msg, m_details;
  std::vector<std::vector<Halfedge> > m_loops; // the border halfedges of each loop, ordered
};

} // namespace internal
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_INTERNAL_FEASIBILITY_ANALYSIS_H
