// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Output for solvers (issue 14): the boundary tagging of a quad mesh against its input, the
// Gmsh .msh (4.1 and 2.2 ASCII) and VTK .vtu writers, and a robust Gmsh triangle mesh reader.

#ifndef CGAL_FOLIATION_QUAD_MESHING_IO_QUAD_MESH_IO_H
#define CGAL_FOLIATION_QUAD_MESHING_IO_QUAD_MESH_IO_H

#include <CGAL/Foliation_quad_meshing/feasibility.h>
#include <CGAL/Foliation_quad_meshing/parameters.h>
#include <CGAL/Foliation_quad_meshing/quad_extraction.h>
#include <CGAL/Foliation_quad_meshing/status.h>
#include <CGAL/Foliation_quad_meshing/internal/boundary_loops.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_halfedge_graph_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief a boundary edge of a quad mesh and the part of the input's boundary it lies on
  (see `tag_quad_mesh_boundary()`).
*/
struct Quad_mesh_boundary_edge
{
  /// the positions of the edge's end vertices in `vertices(quads)`, in the order of the quad
  /// that contains the edge (the surface is on the left)
  std::size_t source = 0;
  /// see `source`
  std::size_t target = 0;
  /// the index of the input boundary loop in `Feasibility_report::boundary_loops`
  std::size_t loop = 0;
  /// the corner-to-corner segment of that loop (see `Quad_mesh_boundary_tagging`)
  std::size_t segment = 0;
  /// the distance of the edge's midpoint to the input boundary, relative to the input's
  /// bounding box diagonal
  double distance = 0;
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief an input corner and the quad mesh vertex at it (see `tag_quad_mesh_boundary()`).
*/
struct Quad_mesh_corner
{
  /// the index of the corner's loop in `Feasibility_report::boundary_loops`
  std::size_t loop = 0;
  /// the index of the corner in that loop's `corners` (segment `rank` starts at this corner)
  std::size_t rank = 0;
  /// the position of the corner's input vertex in `vertices(tm)`
  std::size_t input_vertex = 0;
  /// the corner's target class `n`
  int target = 0;
  /// `true` iff a boundary vertex of the quad mesh lies at the corner (within `1e-6` of the
  /// input's bounding box diagonal)
  bool found = false;
  /// the position of that vertex in `vertices(quads)` (meaningful if `found`)
  std::size_t quad_vertex = 0;
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the result of `tag_quad_mesh_boundary()`: which input boundary loop and which
  corner-to-corner segment each boundary edge of a quad mesh lies on, and which quad mesh
  vertices are input corners.

  The segments of loop `l` are numbered between consecutive corners of
  `Feasibility_report::boundary_loops[l].corners`: segment `s` runs from corner `s` to corner
  `s + 1` (the last one back to corner `0`), in the order of the loop; a loop without corners
  is one segment, `0`. Vertices are referred to by their position in `vertices(quads)`.
*/
struct Quad_mesh_boundary_tagging
{
  /// `true` iff the tagging could be computed
  bool ok = false;
  /// what went wrong, or a summary
  std::string message;
  /// the number of boundary loops of the input
  std::size_t number_of_loops = 0;
  /// for each input loop, its number of segments (at least 1)
  std::vector<std::size_t> segments_per_loop;
  /// the boundary edges of the quad mesh, sorted by loop, then segment, then along the boundary
  std::vector<Quad_mesh_boundary_edge> edges;
  /// the input corners, in the order of the loops and of their `corners`
  std::vector<Quad_mesh_corner> corners;
  /// for each vertex of the quad mesh, the index in `corners` of the corner it is at, or `-1`
  std::vector<long> vertex_corner;
  /// the largest `Quad_mesh_boundary_edge::distance`
  double max_distance = 0;

  /// the index of segment `s` of loop `l` among all segments, loop by loop
  std::size_t global_segment(std::size_t l, std::size_t s) const
  {
    std::size_t g = 0;
    for(std::size_t i = 0; i < l && i < segments_per_loop.size(); ++i) g += segments_per_loop[i];
    return g + s;
  }
  /// the total number of segments
  std::size_t number_of_segments() const
  {
    std::size_t g = 0;
    for(std::size_t n : segments_per_loop) g += n;
    return g;
  }
  /// the number of corners with a quad mesh vertex
  std::size_t number_of_found_corners() const
  {
    return std::size_t(std::count_if(corners.begin(), corners.end(), [](const Quad_mesh_corner& c) { return c.found; }));
  }
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the result of `write_gmsh()` and `write_vtu()`.
*/
struct Quad_mesh_write_report
{
  /// `true` iff the file was written completely
  bool ok = false;
  /// what went wrong, or a summary of what was written
  std::string message;
  /// number of nodes (points) written
  std::size_t number_of_nodes = 0;
  /// number of quads written
  std::size_t number_of_quads = 0;
  /// number of boundary edges (each written once per physical group in the 2.2 format)
  std::size_t number_of_boundary_edges = 0;
  /// number of corners written as point elements
  std::size_t number_of_corners = 0;
  /// the names of the physical groups written (Gmsh), in the order of their tags
  std::vector<std::string> physical_groups;
  /// returns `ok`
  explicit operator bool() const { return ok; }
};

/// \ingroup PkgFoliationQuadMeshingRef
/// the version of the Gmsh file format written by `write_gmsh()`
enum class Gmsh_format
{
  ASCII_4_1, ///< MSH 4.1 ASCII (Gmsh 4)
  ASCII_2_2  ///< MSH 2.2 ASCII (legacy, read by most solvers)
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the result of `read_gmsh_triangle_mesh()`.
*/
struct Gmsh_read_report
{
  /// `true` iff the mesh was read
  bool ok = false;
  /// on failure a sentence `"Gmsh <format> reader, line <n>: <what is wrong>"`; on success a summary
  std::string message;
  /// the format version read from `$MeshFormat` (`"2.2"`, `"4.1"`), empty if unknown
  std::string format;
  /// the line (from 1) where the error was found, `0` if none or not line-specific
  std::size_t line = 0;
  /// number of nodes in the file
  std::size_t number_of_nodes = 0;
  /// number of triangles (element type 2) read
  std::size_t number_of_triangles = 0;
  /// number of other elements (lines, points, quads, ...), ignored
  std::size_t number_of_ignored_elements = 0;
  /// number of nodes used by no triangle (not put in the mesh)
  std::size_t number_of_unused_nodes = 0;
  /// `true` iff the triangles had to be reoriented (`Polygon_mesh_processing::orient_polygon_soup()`)
  bool reoriented = false;
  /// `true` iff that reorientation duplicated non-manifold points
  bool duplicated_points = false;
  /// returns `ok`
  explicit operator bool() const { return ok; }
};

namespace internal {

template <typename P>
std::array<double, 3> io_point(const P& p)
{
  return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
}

// Positions of the vertices in `vertices(g)`.
template <typename Graph>
auto io_vertex_positions(const Graph& g)
{
  auto pos = get(CGAL::dynamic_vertex_property_t<std::size_t>(), g);
  std::size_t i = 0;
  for(auto v : vertices(g)) put(pos, v, i++);
  return pos;
}

inline std::string io_write_double(double x)
{
  std::ostringstream o;
  o << std::setprecision(17) << x;
  return o.str();
}

// The loop and the corner-to-corner segment of every border halfedge of the input (0 on the
// other halfedges): segment `s` of a loop starts at its corner `s`.
template <typename TriangleMesh, typename Loops>
auto io_border_segments(const TriangleMesh& tm, const Loops& loops)
{
  auto h_loop = get(CGAL::dynamic_halfedge_property_t<std::size_t>(), tm);
  auto h_segment = get(CGAL::dynamic_halfedge_property_t<std::size_t>(), tm);
  for(auto h : halfedges(tm)) { put(h_loop, h, 0); put(h_segment, h, 0); }
  for(std::size_t l = 0; l < loops.size(); ++l) {
    const auto& loop = loops[l];
    const std::size_t k = loop.corners.size();
    for(std::size_t i = 0; i < loop.halfedges.size(); ++i) {
      std::size_t s = 0;
      if(k > 0) {
        const auto it = std::upper_bound(loop.corners.begin(), loop.corners.end(), i);
        s = it == loop.corners.begin() ? k - 1 : std::size_t(it - loop.corners.begin()) - 1;
      }
      put(h_loop, loop.halfedges[i], l);
      put(h_segment, loop.halfedges[i], s);
    }
  }
  return std::make_pair(h_loop, h_segment);
}

// The unit of the tagging's distances: the input's bounding box diagonal (1 if it is 0).
template <typename Point_3, typename TriangleMesh, typename VPM>
double io_length_unit(const TriangleMesh& tm, const VPM& vpm)
{
  CGAL::Bbox_3 box;
  for(auto v : vertices(tm)) {
    const Point_3 p = get(vpm, v);
    box += p.bbox();
  }
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  return diagonal > 0 ? diagonal : 1.;
}

// The input corners of `loops`, each matched to the nearest boundary vertex of the quad mesh if
// that vertex is within `1e-6 * unit` and not already at another corner.
template <typename Point_3, typename QuadMesh, typename TriangleMesh, typename Loops, typename VPM_T, typename PointQ,
          typename QPos>
void io_match_corners(const QuadMesh& quads, const TriangleMesh& tm, const Loops& loops, const VPM_T& vpm_t,
                      const PointQ& point_q, const QPos& qpos, double unit, Quad_mesh_boundary_tagging& t)
{
  typedef typename boost::graph_traits<QuadMesh>::vertex_descriptor q_vertex;
  t.vertex_corner.assign(vertices(quads).size(), -1);
  const auto tpos = io_vertex_positions(tm);
  for(std::size_t l = 0; l < loops.size(); ++l) {
    const auto& loop = loops[l];
    for(std::size_t r = 0; r < loop.corners.size(); ++r) {
      Quad_mesh_corner c;
      c.loop = l;
      c.rank = r;
      c.input_vertex = get(tpos, loop.vertices[loop.corners[r]]);
      c.target = loop.targets[loop.corners[r]];
      const Point_3 p = get(vpm_t, loop.vertices[loop.corners[r]]);
      double best = std::numeric_limits<double>::infinity();
      q_vertex best_v = boost::graph_traits<QuadMesh>::null_vertex();
      for(auto v : vertices(quads)) {
        if(!is_border(v, quads)) continue;
        const double d = CGAL::to_double(CGAL::squared_distance(point_q(v), p));
        if(d < best) { best = d; best_v = v; }
      }
      if(best_v != boost::graph_traits<QuadMesh>::null_vertex() && std::sqrt(best) <= 1e-6 * unit &&
         t.vertex_corner[get(qpos, best_v)] < 0) {
        c.found = true;
        c.quad_vertex = get(qpos, best_v);
        t.vertex_corner[c.quad_vertex] = long(t.corners.size());
      }
      t.corners.push_back(c);
    }
  }
}

// The boundary edges of the quad mesh, each with the loop and segment of the input border edge
// nearest to its midpoint (in `edge_tree`); taken loop by loop of the quad mesh, each loop
// started at a corner if it has one, so that the stable sort by (loop, segment) keeps every
// segment in the order of the boundary.
template <typename QuadMesh, typename TriangleMesh, typename PointQ, typename QPos, typename EdgeTree, typename HalfedgeMap>
void io_tag_boundary_edges(const QuadMesh& quads, const TriangleMesh& tm, const PointQ& point_q, const QPos& qpos,
                           const EdgeTree& edge_tree, const HalfedgeMap& h_loop, const HalfedgeMap& h_segment, double unit,
                           Quad_mesh_boundary_tagging& t)
{
  const auto loops = ordered_boundary_loops(quads, qpos);
  for(auto loop : loops) {
    const auto first = std::find_if(loop.begin(), loop.end(), [&](auto h) { return t.vertex_corner[get(qpos, source(h, quads))] >= 0; });
    if(first != loop.end()) std::rotate(loop.begin(), first, loop.end());
    for(auto h : loop) {
      const auto fh = opposite(h, quads); // the quad's halfedge
      Quad_mesh_boundary_edge e;
      e.source = get(qpos, source(fh, quads));
      e.target = get(qpos, target(fh, quads));
      const auto a = point_q(source(fh, quads)), b = point_q(target(fh, quads));
      const auto m = CGAL::midpoint(a, b);
      const auto closest = edge_tree.closest_point_and_primitive(m);
      auto th = halfedge(closest.second, tm);
      if(!is_border(th, tm)) th = opposite(th, tm);
      e.loop = get(h_loop, th);
      e.segment = get(h_segment, th);
      e.distance = std::sqrt(CGAL::to_double(CGAL::squared_distance(m, closest.first))) / unit;
      t.max_distance = (std::max)(t.max_distance, e.distance);
      t.edges.push_back(e);
    }
  }
  std::stable_sort(t.edges.begin(), t.edges.end(), [](const Quad_mesh_boundary_edge& a, const Quad_mesh_boundary_edge& b) {
    return a.loop != b.loop ? a.loop < b.loop : a.segment < b.segment;
  });
}

} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief computes, for each boundary edge of a quad mesh, the input boundary loop and the
  corner-to-corner segment it lies on, and which quad mesh vertices are input corners.

  The input's loops and corners are those of `analyze_corner_preserving_feasibility(tm, np_tm)`
  (or of `analyze_plain_foliation_feasibility()` for `Method::PLAIN`: no corners, one segment
  per loop). Each boundary edge of `quads` gets the loop and segment of the input boundary edge
  nearest to its midpoint (an AABB tree of the input's border edges); a corner is matched to
  the nearest boundary vertex of `quads` if it lies within `1e-6` of the input's bounding box
  diagonal. The input need not be accepted by the method, only be a valid triangle mesh with
  a boundary.

  \tparam QuadMesh a model of `FaceListGraph`
  \tparam TriangleMesh a model of `FaceListGraph`
  \param quads the quad mesh
  \param tm the input triangle mesh
  \param method whose corners apply
  \param np_quads optional named parameters for `quads`: `vertex_point_map`
  \param np_tm optional named parameters for `tm`: `vertex_point_map`, `geom_traits` and the
     corner classification parameters of `classify_boundary_corners()`
  \return the tagging; `ok == false` (with a message) if `quads` is not a valid polygon mesh,
     or `tm` is not a valid triangle mesh with a boundary
*/
template <typename QuadMesh, typename TriangleMesh,
          typename NamedParametersQ = parameters::Default_named_parameters,
          typename NamedParametersT = parameters::Default_named_parameters>
Quad_mesh_boundary_tagging tag_quad_mesh_boundary(const QuadMesh& quads, const TriangleMesh& tm,
                                                  Method method = Method::CORNER_PRESERVING,
                                                  const NamedParametersQ& np_quads = parameters::default_values(),
                                                  const NamedParametersT& np_tm = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename internal::Get_traits<TriangleMesh, NamedParametersT>::type GT;
  typedef typename GT::Point_3 Point_3;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParametersT>::const_type VPM_T;
  typedef typename boost::graph_traits<QuadMesh>::vertex_descriptor q_vertex;
  const VPM_T vpm_t = choose_parameter(get_parameter(np_tm, internal_np::vertex_point), get_const_property_map(vertex_point, tm));
  const auto vpm_q = choose_parameter(get_parameter(np_quads, internal_np::vertex_point), get_const_property_map(vertex_point, quads));
  auto point_q = [&](q_vertex v) {
    const auto p = internal::io_point(get(vpm_q, v));
    return Point_3(p[0], p[1], p[2]);
  };

  Quad_mesh_boundary_tagging t;
  if(!is_valid_polygon_mesh(quads)) {
    t.message = "the quad mesh is not a valid polygon mesh";
    return t;
  }
  const auto report = method == Method::PLAIN ? analyze_plain_foliation_feasibility(tm, np_tm)
                                              : analyze_corner_preserving_feasibility(tm, np_tm);
  if(report.failed(Status::NOT_TRIANGLE_MESH) || report.failed(Status::INVALID_MESH) ||
     report.failed(Status::NON_FINITE_COORDINATES) || report.failed(Status::NOT_CONNECTED)) {
    t.message = "the input is not usable for the tagging: " + report.message;
    return t;
  }
  if(report.boundary_loops.empty()) {
    t.message = "the input has no boundary";
    return t;
  }
  t.number_of_loops = report.boundary_loops.size();
  for(const auto& loop : report.boundary_loops) t.segments_per_loop.push_back((std::max)(std::size_t(1), loop.corners.size()));

  const auto [h_loop, h_segment] = internal::io_border_segments(tm, report.boundary_loops);
  const double unit = internal::io_length_unit<Point_3>(tm, vpm_t);

  std::vector<typename boost::graph_traits<TriangleMesh>::edge_descriptor> border_edges;
  for(auto e : edges(tm))
    if(is_border(e, tm)) border_edges.push_back(e);
  typedef CGAL::AABB_halfedge_graph_segment_primitive<TriangleMesh, VPM_T> Edge_primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<typename GT::Kernel, Edge_primitive> > Edge_tree;
  Edge_tree edge_tree(border_edges.begin(), border_edges.end(), tm, vpm_t);
  edge_tree.accelerate_distance_queries();

  const auto qpos = internal::io_vertex_positions(quads);
  internal::io_match_corners<Point_3>(quads, tm, report.boundary_loops, vpm_t, point_q, qpos, unit, t);
  internal::io_tag_boundary_edges(quads, tm, point_q, qpos, edge_tree, h_loop, h_segment, unit, t);
  t.ok = true;
  std::ostringstream msg;
  msg << t.edges.size() << " boundary edges on " << t.number_of_loops << " loop(s), " << t.number_of_segments()
      << " segment(s); " << t.number_of_found_corners() << " of " << t.corners.size() << " corner(s) found";
  t.message = msg.str();
  return t;
}

namespace internal {

// A physical group of the Gmsh file.
struct Io_gmsh_group
{
  int dim;
  std::size_t tag;
  std::string name;
};

// The entities of the Gmsh file, from the tagging, in the positions of `vertices(quads)`.
struct Io_gmsh_layout
{
  // curve entities: one per non-empty segment
  struct Curve { std::size_t loop, segment, global; std::vector<std::size_t> edges; long first_point = -1, last_point = -1; };
  std::vector<Curve> curves;
  // point entities: the found corners (indices in tagging.corners)
  std::vector<std::size_t> point_corners;
  // entity of each node: dimension and 1-based tag
  std::vector<std::pair<int, std::size_t> > node_entity;
};

template <typename QuadMesh, typename VPM>
Step_outcome io_collect_quads(const QuadMesh& quads, VPM vpm, std::vector<std::array<double, 3> >& points,
                              std::vector<std::array<std::size_t, 4> >& q)
{
  const auto pos = io_vertex_positions(quads);
  for(auto v : vertices(quads)) {
    points.push_back(io_point(get(vpm, v)));
    for(double x : points.back())
      if(!(std::isfinite)(x)) {
        return step_failure(Status::INVALID_PARAMETER,
                            "vertex " + std::to_string(points.size() - 1) + " has a non-finite coordinate");
      }
  }
  std::size_t fi = 0;
  for(auto f : faces(quads)) {
    std::array<std::size_t, 4> a{};
    std::size_t k = 0;
    for(auto v : vertices_around_face(halfedge(f, quads), quads)) {
      if(k < 4) a[k] = get(pos, v);
      ++k;
    }
    if(k != 4) {
      return step_failure(Status::INVALID_PARAMETER,
                          "face " + std::to_string(fi) + " has " + std::to_string(k) + " sides: only quads are written");
    }
    q.push_back(a);
    ++fi;
  }
  return Step_outcome();
}

inline void io_bbox(const std::vector<std::array<double, 3> >& pts, const std::vector<std::size_t>& nodes, std::ostream& os)
{
  std::array<double, 3> lo{{0, 0, 0}}, hi{{0, 0, 0}};
  bool first = true;
  for(std::size_t n : nodes)
    for(int c = 0; c < 3; ++c) {
      if(first || pts[n][c] < lo[c]) lo[c] = pts[n][c];
      if(first || pts[n][c] > hi[c]) hi[c] = pts[n][c];
      if(c == 2) first = false;
    }
  os << io_write_double(lo[0]) << ' ' << io_write_double(lo[1]) << ' ' << io_write_double(lo[2]) << ' '
     << io_write_double(hi[0]) << ' ' << io_write_double(hi[1]) << ' ' << io_write_double(hi[2]);
}

// The entities of the tagging of a mesh with `number_of_nodes` nodes.
inline Io_gmsh_layout io_gmsh_entities(std::size_t number_of_nodes, const Quad_mesh_boundary_tagging& t)
{
  typedef Io_gmsh_layout::Curve Curve;
  Io_gmsh_layout g;
  // Curve entities (non-empty segments), tags 1.. in the order of (loop, segment).
  for(std::size_t i = 0; i < t.edges.size(); ++i) {
    const auto& e = t.edges[i];
    if(g.curves.empty() || g.curves.back().loop != e.loop || g.curves.back().segment != e.segment)
      g.curves.push_back(Curve{e.loop, e.segment, t.global_segment(e.loop, e.segment), {}, -1, -1});
    g.curves.back().edges.push_back(i);
  }
  // Point entities: the found corners, tags 1..; the curve ends.
  std::vector<long> corner_point(t.corners.size(), -1);
  for(std::size_t c = 0; c < t.corners.size(); ++c)
    if(t.corners[c].found) {
      g.point_corners.push_back(c);
      corner_point[c] = long(g.point_corners.size());
    }
  auto corner_of = [&](std::size_t loop, std::size_t rank) -> long {
    for(std::size_t c = 0; c < t.corners.size(); ++c)
      if(t.corners[c].loop == loop && t.corners[c].rank == rank) return corner_point[c];
    return -1;
  };
  for(Curve& c : g.curves) {
    const std::size_t k = t.segments_per_loop[c.loop];
    c.first_point = corner_of(c.loop, c.segment);
    c.last_point = corner_of(c.loop, (c.segment + 1) % k);
  }
  // Entity of each node: a corner's point, else the curve of a boundary edge, else the surface.
  g.node_entity.assign(number_of_nodes, std::make_pair(2, std::size_t(1)));
  for(std::size_t ci = 0; ci < g.curves.size(); ++ci)
    for(std::size_t ei : g.curves[ci].edges)
      for(std::size_t n : {t.edges[ei].source, t.edges[ei].target})
        if(g.node_entity[n].first == 2) g.node_entity[n] = std::make_pair(1, ci + 1);
  for(std::size_t p = 0; p < g.point_corners.size(); ++p)
    g.node_entity[t.corners[g.point_corners[p]].quad_vertex] = std::make_pair(0, p + 1);
  return g;
}

// Physical groups: dimension 2 "surface" (1); dimension 1 "loop_l" (l + 1) and
// "loop_l_segment_s" (L + 1 + global segment); dimension 0 "corners" (1); only those with elements.
inline std::vector<Io_gmsh_group> io_gmsh_physical_groups(const Quad_mesh_boundary_tagging& t, const Io_gmsh_layout& g)
{
  const std::size_t L = t.number_of_loops;
  std::vector<Io_gmsh_group> groups;
  if(!g.point_corners.empty()) groups.push_back({0, 1, "corners"});
  std::vector<bool> loop_used(L, false);
  for(const auto& c : g.curves) loop_used[c.loop] = true;
  for(std::size_t l = 0; l < L; ++l)
    if(loop_used[l]) groups.push_back({1, l + 1, "loop_" + std::to_string(l)});
  for(const auto& c : g.curves)
    groups.push_back({1, L + 1 + c.global, "loop_" + std::to_string(c.loop) + "_segment_" + std::to_string(c.segment)});
  groups.push_back({2, 1, "surface"});
  return groups;
}

inline std::string io_gmsh_coords(const std::vector<std::array<double, 3> >& pts, std::size_t n)
{
  return io_write_double(pts[n][0]) + ' ' + io_write_double(pts[n][1]) + ' ' + io_write_double(pts[n][2]);
}

// `$MeshFormat` and `$PhysicalNames`, common to both versions.
inline void io_write_gmsh_header(std::ostream& os, const std::vector<Io_gmsh_group>& groups, bool v4)
{
  os << "$MeshFormat\n" << (v4 ? "4.1" : "2.2") << " 0 8\n$EndMeshFormat\n";
  os << "$PhysicalNames\n" << groups.size() << "\n";
  for(const Io_gmsh_group& g : groups) os << g.dim << ' ' << g.tag << " \"" << g.name << "\"\n";
  os << "$EndPhysicalNames\n";
}

// 4.1 `$Entities`: the corner points, the curves (bounded by their corners' points, with the
// physical tags of their loop and segment), the surface (bounded by every curve).
inline void io_write_gmsh_entities_4_1(std::ostream& os, const std::vector<std::array<double, 3> >& pts,
                                       const Quad_mesh_boundary_tagging& t, const Io_gmsh_layout& g)
{
  const std::size_t L = t.number_of_loops;
  os << "$Entities\n" << g.point_corners.size() << ' ' << g.curves.size() << " 1 0\n";
  for(std::size_t p = 0; p < g.point_corners.size(); ++p)
    os << p + 1 << ' ' << io_gmsh_coords(pts, t.corners[g.point_corners[p]].quad_vertex) << " 1 1\n";
  for(std::size_t ci = 0; ci < g.curves.size(); ++ci) {
    const auto& c = g.curves[ci];
    std::vector<std::size_t> nodes;
    for(std::size_t ei : c.edges) { nodes.push_back(t.edges[ei].source); nodes.push_back(t.edges[ei].target); }
    os << ci + 1 << ' ';
    io_bbox(pts, nodes, os);
    os << " 2 " << c.loop + 1 << ' ' << L + 1 + c.global;
    std::vector<long> ends;
    if(c.first_point > 0) ends.push_back(c.first_point);
    if(c.last_point > 0 && c.last_point != c.first_point) ends.push_back(-c.last_point);
    os << ' ' << ends.size();
    for(long e : ends) os << ' ' << e;
    os << "\n";
  }
  std::vector<std::size_t> all(pts.size());
  for(std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  os << "1 ";
  io_bbox(pts, all, os);
  os << " 1 1 " << g.curves.size();
  for(std::size_t ci = 0; ci < g.curves.size(); ++ci) os << ' ' << ci + 1;
  os << "\n$EndEntities\n";
}

// 4.1 `$Nodes`, by entity: points, curves, the surface.
inline void io_write_gmsh_nodes_4_1(std::ostream& os, const std::vector<std::array<double, 3> >& pts, const Io_gmsh_layout& g)
{
  std::vector<std::vector<std::size_t> > by_point(g.point_corners.size()), by_curve(g.curves.size());
  std::vector<std::size_t> inner;
  for(std::size_t n = 0; n < pts.size(); ++n) {
    const auto& ent = g.node_entity[n];
    if(ent.first == 0) by_point[ent.second - 1].push_back(n);
    else if(ent.first == 1) by_curve[ent.second - 1].push_back(n);
    else inner.push_back(n);
  }
  std::size_t blocks = (inner.empty() ? 0 : 1);
  for(const auto& b : by_point) blocks += b.empty() ? 0 : 1;
  for(const auto& b : by_curve) blocks += b.empty() ? 0 : 1;
  os << "$Nodes\n" << blocks << ' ' << pts.size() << ' ' << (pts.empty() ? 0 : 1) << ' ' << pts.size() << "\n";
  auto block = [&](int dim, std::size_t tag, const std::vector<std::size_t>& nodes) {
    if(nodes.empty()) return;
    os << dim << ' ' << tag << " 0 " << nodes.size() << "\n";
    for(std::size_t n : nodes) os << n + 1 << "\n";
    for(std::size_t n : nodes) os << io_gmsh_coords(pts, n) << "\n";
  };
  for(std::size_t p = 0; p < by_point.size(); ++p) block(0, p + 1, by_point[p]);
  for(std::size_t c = 0; c < by_curve.size(); ++c) block(1, c + 1, by_curve[c]);
  block(2, 1, inner);
  os << "$EndNodes\n";
}

// 4.1 `$Elements`: one block of quads, one of lines per curve, one point per corner.
inline void io_write_gmsh_elements_4_1(std::ostream& os, const std::vector<std::array<std::size_t, 4> >& quads,
                                       const Quad_mesh_boundary_tagging& t, const Io_gmsh_layout& g)
{
  const std::size_t n_quads = quads.size(), total = n_quads + t.edges.size() + g.point_corners.size();
  os << "$Elements\n" << (n_quads > 0 ? 1 : 0) + g.curves.size() + g.point_corners.size() << ' ' << total << ' '
     << (total > 0 ? 1 : 0) << ' ' << total << "\n";
  std::size_t id = 1;
  if(n_quads > 0) {
    os << "2 1 3 " << n_quads << "\n";
    for(const auto& q : quads) os << id++ << ' ' << q[0] + 1 << ' ' << q[1] + 1 << ' ' << q[2] + 1 << ' ' << q[3] + 1 << "\n";
  }
  for(std::size_t ci = 0; ci < g.curves.size(); ++ci) {
    os << "1 " << ci + 1 << " 1 " << g.curves[ci].edges.size() << "\n";
    for(std::size_t ei : g.curves[ci].edges) os << id++ << ' ' << t.edges[ei].source + 1 << ' ' << t.edges[ei].target + 1 << "\n";
  }
  for(std::size_t p = 0; p < g.point_corners.size(); ++p)
    os << "0 " << p + 1 << " 15 1\n" << id++ << ' ' << t.corners[g.point_corners[p]].quad_vertex + 1 << "\n";
  os << "$EndElements\n";
}

// 2.2 `$Nodes` and `$Elements`.
inline void io_write_gmsh_nodes_and_elements_2_2(std::ostream& os, const std::vector<std::array<double, 3> >& pts,
                                                 const std::vector<std::array<std::size_t, 4> >& quads,
                                                 const Quad_mesh_boundary_tagging& t, const Io_gmsh_layout& g)
{
  const std::size_t L = t.number_of_loops;
  os << "$Nodes\n" << pts.size() << "\n";
  for(std::size_t n = 0; n < pts.size(); ++n) os << n + 1 << ' ' << io_gmsh_coords(pts, n) << "\n";
  os << "$EndNodes\n";
  // MSH 2.2 gives an element one physical tag: a boundary line is written twice with the same
  // element number, once with its loop's group and once with its segment's group; Gmsh reads
  // the two records as one element in both groups (with distinct numbers it would see
  // duplicate elements).
  os << "$Elements\n" << quads.size() + 2 * t.edges.size() + g.point_corners.size() << "\n";
  std::size_t id = 1;
  for(const auto& q : quads) os << id++ << " 3 2 1 1 " << q[0] + 1 << ' ' << q[1] + 1 << ' ' << q[2] + 1 << ' ' << q[3] + 1 << "\n";
  for(std::size_t ci = 0; ci < g.curves.size(); ++ci)
    for(std::size_t ei : g.curves[ci].edges) {
      const std::size_t a = t.edges[ei].source + 1, b = t.edges[ei].target + 1;
      os << id << " 1 2 " << g.curves[ci].loop + 1 << ' ' << ci + 1 << ' ' << a << ' ' << b << "\n";
      os << id++ << " 1 2 " << L + 1 + g.curves[ci].global << ' ' << ci + 1 << ' ' << a << ' ' << b << "\n";
    }
  for(std::size_t p = 0; p < g.point_corners.size(); ++p)
    os << id++ << " 15 2 1 " << p + 1 << ' ' << t.corners[g.point_corners[p]].quad_vertex + 1 << "\n";
  os << "$EndElements\n";
}

inline void io_write_gmsh(std::ostream& os, const std::vector<std::array<double, 3> >& pts,
                          const std::vector<std::array<std::size_t, 4> >& quads, const Quad_mesh_boundary_tagging& t,
                          Gmsh_format format, Quad_mesh_write_report& r)
{
  const Io_gmsh_layout g = io_gmsh_entities(pts.size(), t);
  const std::vector<Io_gmsh_group> groups = io_gmsh_physical_groups(t, g);
  for(const Io_gmsh_group& group : groups) r.physical_groups.push_back(group.name);
  const bool v4 = format == Gmsh_format::ASCII_4_1;
  io_write_gmsh_header(os, groups, v4);
  if(v4) {
    io_write_gmsh_entities_4_1(os, pts, t, g);
    io_write_gmsh_nodes_4_1(os, pts, g);
    io_write_gmsh_elements_4_1(os, quads, t, g);
  } else {
    io_write_gmsh_nodes_and_elements_2_2(os, pts, quads, t, g);
  }
  r.number_of_nodes = pts.size();
  r.number_of_quads = quads.size();
  r.number_of_boundary_edges = t.edges.size();
  r.number_of_corners = g.point_corners.size();
}

// Per quad: the minimum over its corners of the scaled Jacobian against the unit normal of the
// input face nearest to its centroid, and the longest over the shortest edge.
template <typename GT, typename TriangleMesh, typename VPM_T>
void io_quad_quality(const TriangleMesh& tm, const VPM_T& vpm_t, const std::vector<std::array<double, 3> >& pts,
                     const std::vector<std::array<std::size_t, 4> >& q, std::vector<double>& sj, std::vector<double>& aspect)
{
  typedef typename GT::Point_3 Point_3;
  typedef typename GT::Vector_3 Vector_3;
  typedef CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, VPM_T> Face_primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<typename GT::Kernel, Face_primitive> > Face_tree;
  Face_tree face_tree(faces(tm).first, faces(tm).second, tm, vpm_t);
  face_tree.accelerate_distance_queries();
  sj.resize(q.size());
  aspect.resize(q.size());
  for(std::size_t f = 0; f < q.size(); ++f) {
    Point_3 p[4];
    double cx = 0, cy = 0, cz = 0;
    for(int i = 0; i < 4; ++i) {
      const auto& x = pts[q[f][i]];
      p[i] = Point_3(x[0], x[1], x[2]);
      cx += x[0]; cy += x[1]; cz += x[2];
    }
    const auto closest = face_tree.closest_point_and_primitive(Point_3(cx / 4, cy / 4, cz / 4));
    const auto th = halfedge(closest.second, tm);
    const Point_3 a = get(vpm_t, source(th, tm)), b = get(vpm_t, target(th, tm)), c = get(vpm_t, target(next(th, tm), tm));
    Vector_3 normal = CGAL::cross_product(b - a, c - a);
    const double nl = std::sqrt(CGAL::to_double(normal.squared_length()));
    if(nl > 0) normal = normal / nl;
    double min_sj = std::numeric_limits<double>::infinity(), shortest = std::numeric_limits<double>::infinity(), longest = 0;
    for(int i = 0; i < 4; ++i) {
      const Vector_3 e1 = p[(i + 1) % 4] - p[i], e2 = p[(i + 3) % 4] - p[i];
      const double l1 = std::sqrt(CGAL::to_double(e1.squared_length())), l2 = std::sqrt(CGAL::to_double(e2.squared_length()));
      const double s = (l1 > 0 && l2 > 0) ? CGAL::to_double(CGAL::cross_product(e1, e2) * normal) / (l1 * l2) : 0.;
      min_sj = (std::min)(min_sj, s);
      shortest = (std::min)(shortest, l1);
      longest = (std::max)(longest, l1);
    }
    sj[f] = min_sj;
    // VTK's ASCII reader accepts no "inf": a degenerate quad gets the largest double
    aspect[f] = shortest > 0 ? longest / shortest : std::numeric_limits<double>::max();
  }
}

// The `<PointData>` and `<CellData>` of the VTU file: the maps given in `np_quads`, the quality.
template <typename QuadMesh, typename NamedParametersQ>
void io_write_vtu_data(std::ostream& os, const QuadMesh& quads, const NamedParametersQ& np_quads,
                       const std::vector<double>& sj, const std::vector<double>& aspect)
{
  using parameters::get_parameter;
  constexpr bool has_kind = !parameters::is_default_parameter<NamedParametersQ, fqm_np::quad_vertex_kind_map_t>::value;
  constexpr bool has_cylinder = !parameters::is_default_parameter<NamedParametersQ, fqm_np::quad_cylinder_map_t>::value;
  if constexpr(has_kind) {
    const auto kind = get_parameter(np_quads, fqm_np::quad_vertex_kind_map);
    os << "      <PointData>\n        <DataArray type=\"Int32\" Name=\"vertex_kind\" format=\"ascii\">\n";
    for(auto v : vertices(quads)) os << "          " << int(get(kind, v)) << "\n";
    os << "        </DataArray>\n      </PointData>\n";
  } else {
    os << "      <PointData>\n      </PointData>\n";
  }
  os << "      <CellData>\n";
  if constexpr(has_cylinder) {
    const auto cylinder = get_parameter(np_quads, fqm_np::quad_cylinder_map);
    os << "        <DataArray type=\"Int64\" Name=\"cylinder\" format=\"ascii\">\n";
    for(auto f : faces(quads)) os << "          " << static_cast<long long>(get(cylinder, f)) << "\n";
    os << "        </DataArray>\n";
  }
  os << "        <DataArray type=\"Float64\" Name=\"scaled_jacobian\" format=\"ascii\">\n";
  for(double x : sj) os << "          " << io_write_double(x) << "\n";
  os << "        </DataArray>\n        <DataArray type=\"Float64\" Name=\"aspect_ratio\" format=\"ascii\">\n";
  for(double x : aspect) os << "          " << io_write_double(x) << "\n";
  os << "        </DataArray>\n      </CellData>\n";
}

// The `<Points>` and `<Cells>` of the VTU file.
inline void io_write_vtu_geometry(std::ostream& os, const std::vector<std::array<double, 3> >& pts,
                                  const std::vector<std::array<std::size_t, 4> >& q)
{
  os << "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for(const auto& p : pts)
    os << "          " << io_write_double(p[0]) << ' ' << io_write_double(p[1]) << ' ' << io_write_double(p[2]) << "\n";
  os << "        </DataArray>\n      </Points>\n      <Cells>\n"
     << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for(const auto& c : q) os << "          " << c[0] << ' ' << c[1] << ' ' << c[2] << ' ' << c[3] << "\n";
  os << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for(std::size_t f = 0; f < q.size(); ++f) os << "          " << 4 * (f + 1) << "\n";
  os << "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for(std::size_t f = 0; f < q.size(); ++f) os << "          9\n";
  os << "        </DataArray>\n      </Cells>\n";
}

} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief writes a quad mesh as a Gmsh `.msh` file (ASCII, format 4.1 or 2.2) with its boundary
  tagged against the input, ready for a finite element solver.

  The file holds the quads (element type 3), the boundary edges as lines (type 1) and the
  input corners as points (type 15), tagged by `tag_quad_mesh_boundary(quads, tm, method, np_quads, np_tm)`.
  Physical groups (their names in `$PhysicalNames`):
  - dimension 2: `"surface"` (tag 1), every quad;
  - dimension 1: `"loop_l"` (tag `l + 1`), the edges on input boundary loop `l`, and
    `"loop_l_segment_s"` (tag `L + 1 +` the segment's index among all segments, `L` the number
    of loops), the edges on its corner-to-corner segment `s`;
  - dimension 0: `"corners"` (tag 1), the input corners found in the quad mesh.
  Groups without elements are not written. In format 4.1 the `$Entities` section has one point
  entity per corner, one curve entity per segment (bounded by its corners' points, physical tags
  of its loop and of its segment) and one surface (bounded by every curve); each node is in the
  entity of lowest dimension that contains it. In format 2.2, where an element has a single
  physical tag, each boundary line is written twice, once per group, with the curve as
  elementary tag and the same element number (Gmsh reads the pair as one element in both
  groups; a reader that does not merge them sees each boundary edge twice). Nodes are numbered from 1 in the order of `vertices(quads)`; coordinates are
  written with 17 significant digits.

  \tparam QuadMesh a model of `FaceListGraph` whose faces are quads
  \tparam TriangleMesh a model of `FaceListGraph`
  \param os the output stream
  \param quads the quad mesh
  \param tm the input it meshes
  \param format the file format version
  \param method whose corners apply (see `tag_quad_mesh_boundary()`)
  \param np_quads optional named parameters for `quads`: `vertex_point_map`
  \param np_tm optional named parameters for `tm`, as for `tag_quad_mesh_boundary()`
  \return the report; `ok == false` with a message if a face is not a quad, a coordinate is not
     finite, the tagging fails or the stream fails. It never throws.
*/
template <typename QuadMesh, typename TriangleMesh,
          typename NamedParametersQ = parameters::Default_named_parameters,
          typename NamedParametersT = parameters::Default_named_parameters>
Quad_mesh_write_report write_gmsh(std::ostream& os, const QuadMesh& quads, const TriangleMesh& tm,
                                  Gmsh_format format = Gmsh_format::ASCII_4_1, Method method = Method::CORNER_PRESERVING,
                                  const NamedParametersQ& np_quads = parameters::default_values(),
                                  const NamedParametersT& np_tm = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Quad_mesh_write_report r;
  try {
    const auto vpm_q = choose_parameter(get_parameter(np_quads, internal_np::vertex_point), get_const_property_map(vertex_point, quads));
    std::vector<std::array<double, 3> > pts;
    std::vector<std::array<std::size_t, 4> > q;
    const internal::Step_outcome collected = internal::io_collect_quads(quads, vpm_q, pts, q);
    if(!collected.ok()) {
      r.message = "write_gmsh: " + collected.message;
      return r;
    }
    const Quad_mesh_boundary_tagging t = tag_quad_mesh_boundary(quads, tm, method, np_quads, np_tm);
    if(!t.ok) {
      r.message = "write_gmsh: boundary tagging failed: " + t.message;
      return r;
    }
    internal::io_write_gmsh(os, pts, q, t, format, r);
    os.flush();
    if(!os) {
      r.message = "write_gmsh: the stream failed while writing";
      return r;
    }
    r.ok = true;
    std::ostringstream msg;
    msg << "Gmsh " << (format == Gmsh_format::ASCII_4_1 ? "4.1" : "2.2") << ": " << r.number_of_nodes << " nodes, "
        << r.number_of_quads << " quads, " << r.number_of_boundary_edges << " boundary edges, " << r.number_of_corners
        << " corners, " << r.physical_groups.size() << " physical groups";
    r.message = msg.str();
  } catch(const std::exception& e) {
    r.ok = false;
    r.message = std::string("write_gmsh: ") + e.what();
  } catch(...) {
    r.ok = false;
    r.message = "write_gmsh: unknown error";
  }
  return r;
}

/// \ingroup PkgFoliationQuadMeshingRef
/// writes the file `filename`, see `write_gmsh(std::ostream&, const QuadMesh&, const TriangleMesh&, Gmsh_format, Method, const NamedParametersQ&, const NamedParametersT&)`
template <typename QuadMesh, typename TriangleMesh,
          typename NamedParametersQ = parameters::Default_named_parameters,
          typename NamedParametersT = parameters::Default_named_parameters>
Quad_mesh_write_report write_gmsh(const std::string& filename, const QuadMesh& quads, const TriangleMesh& tm,
                                  Gmsh_format format = Gmsh_format::ASCII_4_1, Method method = Method::CORNER_PRESERVING,
                                  const NamedParametersQ& np_quads = parameters::default_values(),
                                  const NamedParametersT& np_tm = parameters::default_values())
{
  std::ofstream os(filename);
  if(!os) {
    Quad_mesh_write_report r;
    r.message = "write_gmsh: cannot open " + filename + " for writing";
    return r;
  }
  return write_gmsh(os, quads, tm, format, method, np_quads, np_tm);
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief writes a quad mesh as a VTK XML unstructured grid (`.vtu`, ASCII) with per-quad
  quality and the pipeline's output maps, for ParaView and solvers that read VTK.

  The cells are the quads (`VTK_QUAD`, 9), points numbered in the order of `vertices(quads)`,
  coordinates with 17 significant digits. Cell data:
  - `"cylinder"` (`Int64`): the quad's cylinder, only if `np_quads` has a `quad_cylinder_map`;
  - `"scaled_jacobian"` (`Float64`): the minimum over the quad's corners of the scaled
    Jacobian as in `evaluate_quad_mesh_quality()` (normal of the input face nearest to the
    quad's centroid);
  - `"aspect_ratio"` (`Float64`): the longest over the shortest edge.

  Point data: `"vertex_kind"` (`Int32`, the value of `Quad_vertex_kind`: 0 regular, 1 zero,
  2 corner, 3 boundary), only if `np_quads` has a `quad_vertex_kind_map`.

  \tparam QuadMesh a model of `FaceListGraph` whose faces are quads
  \tparam TriangleMesh a model of `FaceListGraph` (the input, for the normals)
  \param os the output stream
  \param quads the quad mesh
  \param tm the input triangle mesh
  \param np_quads optional named parameters for `quads`: `vertex_point_map`, `quad_cylinder_map`
     (a `ReadablePropertyMap` from faces to `std::size_t`), `quad_vertex_kind_map` (a
     `ReadablePropertyMap` from vertices to `Quad_vertex_kind`): the maps filled by the entry points
  \param np_tm optional named parameters for `tm`: `vertex_point_map`, `geom_traits`
  \return the report; `ok == false` with a message if a face is not a quad, a coordinate is not
     finite, `tm` has no face or the stream fails. It never throws.
*/
template <typename QuadMesh, typename TriangleMesh,
          typename NamedParametersQ = parameters::Default_named_parameters,
          typename NamedParametersT = parameters::Default_named_parameters>
Quad_mesh_write_report write_vtu(std::ostream& os, const QuadMesh& quads, const TriangleMesh& tm,
                                 const NamedParametersQ& np_quads = parameters::default_values(),
                                 const NamedParametersT& np_tm = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename internal::Get_traits<TriangleMesh, NamedParametersT>::type GT;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParametersT>::const_type VPM_T;
  Quad_mesh_write_report r;
  try {
    const VPM_T vpm_t = choose_parameter(get_parameter(np_tm, internal_np::vertex_point), get_const_property_map(vertex_point, tm));
    const auto vpm_q = choose_parameter(get_parameter(np_quads, internal_np::vertex_point), get_const_property_map(vertex_point, quads));
    std::vector<std::array<double, 3> > pts;
    std::vector<std::array<std::size_t, 4> > q;
    const internal::Step_outcome collected = internal::io_collect_quads(quads, vpm_q, pts, q);
    if(!collected.ok()) {
      r.message = "write_vtu: " + collected.message;
      return r;
    }
    if(faces(tm).size() == 0) {
      r.message = "write_vtu: the input has no face (its normals define the scaled Jacobian)";
      return r;
    }
    std::vector<double> sj, aspect;
    internal::io_quad_quality<GT>(tm, vpm_t, pts, q, sj, aspect);

    os << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
       << "  <UnstructuredGrid>\n"
       << "    <Piece NumberOfPoints=\"" << pts.size() << "\" NumberOfCells=\"" << q.size() << "\">\n";
    internal::io_write_vtu_data(os, quads, np_quads, sj, aspect);
    internal::io_write_vtu_geometry(os, pts, q);
    os << "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
    os.flush();
    if(!os) {
      r.message = "write_vtu: the stream failed while writing";
      return r;
    }
    r.ok = true;
    r.number_of_nodes = pts.size();
    r.number_of_quads = q.size();
    std::ostringstream msg;
    msg << "VTU: " << r.number_of_nodes << " points, " << r.number_of_quads << " quads";
    r.message = msg.str();
  } catch(const std::exception& e) {
    r.ok = false;
    r.message = std::string("write_vtu: ") + e.what();
  } catch(...) {
    r.ok = false;
    r.message = "write_vtu: unknown error";
  }
  return r;
}

/// \ingroup PkgFoliationQuadMeshingRef
/// writes the file `filename`, see `write_vtu(std::ostream&, const QuadMesh&, const TriangleMesh&, const NamedParametersQ&, const NamedParametersT&)`
template <typename QuadMesh, typename TriangleMesh,
          typename NamedParametersQ = parameters::Default_named_parameters,
          typename NamedParametersT = parameters::Default_named_parameters>
Quad_mesh_write_report write_vtu(const std::string& filename, const QuadMesh& quads, const TriangleMesh& tm,
                                 const NamedParametersQ& np_quads = parameters::default_values(),
                                 const NamedParametersT& np_tm = parameters::default_values())
{
  std::ofstream os(filename);
  if(!os) {
    Quad_mesh_write_report r;
    r.message = "write_vtu: cannot open " + filename + " for writing";
    return r;
  }
  return write_vtu(os, quads, tm, np_quads, np_tm);
}

namespace internal {

struct Msh_error
{
  std::size_t line;
  std::string what;
};

// Whitespace-separated tokens of a text, with their line numbers.
class Msh_tokens
{
public:
  explicit Msh_tokens(const std::string& s) : s_(s) {}
  bool next(std::string_view& t)
  {
    while(pos_ < s_.size() && is_space(s_[pos_])) {
      if(s_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if(pos_ >= s_.size()) return false;
    const std::size_t start = pos_;
    while(pos_ < s_.size() && !is_space(s_[pos_])) ++pos_;
    token_line_ = line_;
    t = std::string_view(s_.data() + start, pos_ - start);
    return true;
  }
  // skips what is left of the current line
  void skip_line()
  {
    while(pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
  }
  std::size_t remaining() const { return s_.size() - pos_; }
  std::size_t line() const { return token_line_ ? token_line_ : line_; }

private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
  const std::string& s_;
  std::size_t pos_ = 0, line_ = 1, token_line_ = 0;
};

struct Msh_parser
{
  Msh_tokens tok;
  std::string format = "?";

  explicit Msh_parser(const std::string& s) : tok(s) {}

  [[noreturn]] void fail(const std::string& what) const { throw Msh_error{tok.line(), what}; }
  std::string_view token(const char* what)
  {
    std::string_view t;
    if(!tok.next(t)) fail(std::string("the file ends where ") + what + " was expected (truncated file?)");
    return t;
  }
  std::size_t size(const char* what)
  {
    const std::string_view t = token(what);
    unsigned long long v = 0;
    const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
    if(res.ec != std::errc() || res.ptr != t.data() + t.size())
      fail(std::string("expected ") + what + " (a non-negative integer), found \"" + std::string(t.substr(0, 40)) + "\"");
    if(v > (std::numeric_limits<std::size_t>::max)() / 4) fail("the value of " + std::string(what) + " is too large");
    return std::size_t(v);
  }
  long long integer(const char* what)
  {
    const std::string_view t = token(what);
    long long v = 0;
    const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
    if(res.ec != std::errc() || res.ptr != t.data() + t.size())
      fail(std::string("expected ") + what + " (an integer), found \"" + std::string(t.substr(0, 40)) + "\"");
    return v;
  }
  double real(const char* what)
  {
    const std::string_view t = token(what);
    double v = 0;
    const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
    if(res.ec != std::errc() || res.ptr != t.data() + t.size())
      fail(std::string("expected ") + what + " (a number), found \"" + std::string(t.substr(0, 40)) + "\"");
    if(!(std::isfinite)(v)) fail(std::string(what) + " is not a finite number (\"" + std::string(t.substr(0, 40)) + "\")");
    return v;
  }
  void expect(const char* word)
  {
    const std::string_view t = token(word);
    if(t != word) fail(std::string("expected ") + word + ", found \"" + std::string(t.substr(0, 40)) + "\"");
  }
  // a count of items of at least `min_bytes` each, checked against what is left of the file
  std::size_t count(const char* what, std::size_t min_bytes)
  {
    const std::size_t n = size(what);
    if(n > tok.remaining() / min_bytes + 1)
      fail("the file declares " + std::to_string(n) + " " + what + " but has only " + std::to_string(tok.remaining()) +
           " bytes left (truncated or corrupted file)");
    return n;
  }
};

// number of nodes of the Gmsh element types, 0 if unknown
inline std::size_t msh_nodes_of_type(long long type)
{
  static const std::size_t table[] = {0, 2, 3, 4, 4, 8, 6, 5, 3, 6, 9, 10, 27, 18, 14, 1, 8, 20, 15, 13,
                                      9, 10, 12, 15, 15, 21, 4, 5, 6, 20, 35, 56};
  return type >= 0 && type < 32 ? table[type] : 0;
}

// What the `$Nodes` and `$Elements` sections hold.
struct Msh_contents
{
  explicit Msh_contents(std::size_t& ignored) : ignored_elements(ignored) {}
  std::vector<std::array<double, 3> > nodes;
  std::unordered_map<unsigned long long, std::size_t> node_of_tag;
  // the triangles by node tag, and their lines: their nodes are checked once every node is read
  std::vector<std::array<unsigned long long, 3> > triangles_by_tag;
  std::vector<std::size_t> triangle_lines;
  // the report's count, kept current so that a report on error has the count so far
  std::size_t& ignored_elements;

  void reserve_nodes(std::size_t n)
  {
    nodes.reserve(n);
    node_of_tag.reserve(n);
  }
};

// The first line of a 4.1 `$Nodes` or `$Elements` section, and the items of its blocks counted
// against the total it declares.
struct Msh_blocks
{
  std::string item; // "node" or "element"
  std::size_t blocks = 0, total = 0, held = 0;

  Msh_blocks(Msh_parser& p, const std::string& what, std::size_t item_bytes) : item(what)
  {
    blocks = p.count((item + " blocks").c_str(), 8);
    total = p.count((item + "s").c_str(), item_bytes);
    p.size(("the minimum " + item + " tag").c_str());
    p.size(("the maximum " + item + " tag").c_str());
  }
  // a block of `n` items follows
  void add(const Msh_parser& p, std::size_t n)
  {
    held += n;
    if(held > total) p.fail("the " + item + " blocks hold more " + item + "s than the " + std::to_string(total) + " declared");
  }
  void check_total(const Msh_parser& p) const
  {
    if(held != total)
      p.fail("the " + item + " blocks hold " + std::to_string(held) + " " + item + "s, not the " + std::to_string(total) + " declared");
  }
};

// `$MeshFormat`: returns whether the version is 4.1 (else 2.x); `format` is set before the
// version is checked, for the error messages.
inline bool msh_read_format(Msh_parser& p, std::string& format)
{
  bool v4 = false;
  const std::string_view version = p.token("the format version");
  format = std::string(version.substr(0, 10));
  p.format = format;
  if(version == "4.1") v4 = true;
  else if(version == "2" || version == "2.0" || version == "2.1" || version == "2.2") v4 = false;
  else p.fail("format version " + format + " is not supported (only 2.2 and 4.1 ASCII)");
  const long long file_type = p.integer("the file type");
  if(file_type != 0) p.fail("binary .msh files are not supported (write ASCII: Mesh.Binary = 0)");
  const std::size_t data_size = p.size("the data size");
  (void)data_size;
  p.expect("$EndMeshFormat");
  return v4;
}

inline std::array<double, 3> msh_read_xyz(Msh_parser& p)
{
  std::array<double, 3> x;
  x[0] = p.real("an x coordinate");
  x[1] = p.real("a y coordinate");
  x[2] = p.real("a z coordinate");
  return x;
}

inline void msh_add_node(const Msh_parser& p, Msh_contents& c, unsigned long long tag, const std::array<double, 3>& x)
{
  if(tag == 0) p.fail("node tag 0 (tags start at 1)");
  if(!c.node_of_tag.emplace(tag, c.nodes.size()).second) p.fail("node tag " + std::to_string(tag) + " is defined twice");
  c.nodes.push_back(x);
}

inline void msh_read_nodes_2_2(Msh_parser& p, Msh_contents& c)
{
  const std::size_t n = p.count("nodes", 8);
  c.reserve_nodes(n);
  for(std::size_t i = 0; i < n; ++i) {
    const std::size_t tag = p.size("a node number");
    msh_add_node(p, c, tag, msh_read_xyz(p));
  }
}

inline void msh_read_nodes_4_1(Msh_parser& p, Msh_contents& c)
{
  Msh_blocks blocks(p, "node", 8);
  c.reserve_nodes(blocks.total);
  for(std::size_t b = 0; b < blocks.blocks; ++b) {
    const long long dim = p.integer("the entity dimension of a node block");
    if(dim < 0 || dim > 3) p.fail("entity dimension " + std::to_string(dim) + " of a node block is not 0 to 3");
    p.integer("the entity tag of a node block");
    const long long parametric = p.integer("the parametric flag of a node block");
    if(parametric != 0 && parametric != 1) p.fail("the parametric flag of a node block is not 0 or 1");
    const std::size_t n = p.count("nodes in a block", 8);
    blocks.add(p, n);
    std::vector<unsigned long long> tags(n);
    for(std::size_t i = 0; i < n; ++i) tags[i] = p.size("a node tag");
    for(std::size_t i = 0; i < n; ++i) {
      const auto x = msh_read_xyz(p);
      for(long long k = 0; k < (parametric ? dim : 0); ++k) p.real("a parametric coordinate");
      msh_add_node(p, c, tags[i], x);
    }
  }
  blocks.check_total(p);
}

// The node tags of one element of `type` (its tag already read): a triangle is kept, any other
// element counted as ignored.
inline void msh_read_element(Msh_parser& p, Msh_contents& c, long long type)
{
  const std::size_t n = msh_nodes_of_type(type);
  if(n == 0) {
    p.tok.skip_line(); // unknown type: one element per line
    ++c.ignored_elements;
    return;
  }
  std::array<unsigned long long, 3> tri{};
  for(std::size_t i = 0; i < n; ++i) {
    const std::size_t t = p.size("a node tag of an element");
    if(type == 2) tri[i] = t;
  }
  if(type == 2) {
    c.triangles_by_tag.push_back(tri);
    c.triangle_lines.push_back(p.tok.line());
  } else {
    ++c.ignored_elements;
  }
}

inline void msh_read_elements_2_2(Msh_parser& p, Msh_contents& c)
{
  const std::size_t n = p.count("elements", 8);
  for(std::size_t i = 0; i < n; ++i) {
    p.size("an element number");
    const long long type = p.integer("an element type");
    const std::size_t ntags = p.count("element tags", 2);
    for(std::size_t k = 0; k < ntags; ++k) p.integer("an element tag");
    msh_read_element(p, c, type);
  }
}

inline void msh_read_elements_4_1(Msh_parser& p, Msh_contents& c)
{
  Msh_blocks blocks(p, "element", 4);
  for(std::size_t b = 0; b < blocks.blocks; ++b) {
    p.integer("the entity dimension of an element block");
    p.integer("the entity tag of an element block");
    const long long type = p.integer("the element type of a block");
    const std::size_t n = p.count("elements in a block", 4);
    blocks.add(p, n);
    for(std::size_t i = 0; i < n; ++i) {
      p.size("an element tag");
      msh_read_element(p, c, type);
    }
  }
  blocks.check_total(p);
}

// Skips a section the reader does not use, up to its end marker.
inline void msh_skip_section(Msh_parser& p, const std::string& section)
{
  const std::string end = "$End" + section;
  std::string_view u;
  while(p.tok.next(u))
    if(u == end) return;
  p.fail("section $" + section + " is not closed by " + end + " (truncated file?)");
}

// Reads every section of the file into `c`; `format` as in `msh_read_format()`.
inline void msh_read_sections(Msh_parser& p, Msh_contents& c, std::string& format)
{
  bool have_format = false, have_nodes = false, have_elements = false;
  bool v4 = false;
  std::string_view t;
  while(p.tok.next(t)) {
    if(t.empty() || t[0] != '$') p.fail("expected a section ($MeshFormat, $Nodes, ...), found \"" + std::string(t.substr(0, 40)) + "\"");
    const std::string section(t.substr(1));
    if(section == "MeshFormat") {
      v4 = msh_read_format(p, format);
      have_format = true;
    } else if(section == "Nodes" || section == "Elements") {
      if(!have_format) p.fail("$" + section + " before $MeshFormat");
      if(section == "Nodes") {
        if(have_nodes) p.fail("a second $Nodes section");
        have_nodes = true;
        if(v4) msh_read_nodes_4_1(p, c);
        else msh_read_nodes_2_2(p, c);
        p.expect("$EndNodes");
      } else {
        if(have_elements) p.fail("a second $Elements section");
        have_elements = true;
        if(v4) msh_read_elements_4_1(p, c);
        else msh_read_elements_2_2(p, c);
        p.expect("$EndElements");
      }
    } else {
      msh_skip_section(p, section);
    }
  }
  if(!have_format) throw Msh_error{0, "no $MeshFormat section: not a Gmsh .msh file"};
  if(!have_nodes) throw Msh_error{0, "no $Nodes section"};
  if(!have_elements) throw Msh_error{0, "no $Elements section"};
  if(c.triangles_by_tag.empty()) throw Msh_error{0, "no triangle (element type 2) in the file"};
}

// The triangles as a polygon soup on the nodes they use, numbered in the order of first use.
template <typename Point>
void msh_triangle_soup(const Msh_contents& c, std::vector<Point>& points, std::vector<std::vector<std::size_t> >& polygons)
{
  std::vector<std::size_t> used(c.nodes.size(), std::size_t(-1));
  polygons.reserve(c.triangles_by_tag.size());
  for(std::size_t i = 0; i < c.triangles_by_tag.size(); ++i) {
    std::vector<std::size_t> poly(3);
    for(int k = 0; k < 3; ++k) {
      const auto it = c.node_of_tag.find(c.triangles_by_tag[i][k]);
      if(it == c.node_of_tag.end())
        throw Msh_error{c.triangle_lines[i], "a triangle references node " + std::to_string(c.triangles_by_tag[i][k]) +
                                               ", which is not defined in $Nodes"};
      if(used[it->second] == std::size_t(-1)) {
        used[it->second] = points.size();
        const auto& x = c.nodes[it->second];
        points.push_back(Point(x[0], x[1], x[2]));
      }
      poly[k] = used[it->second];
    }
    if(poly[0] == poly[1] || poly[1] == poly[2] || poly[0] == poly[2])
      throw Msh_error{c.triangle_lines[i], "a triangle repeats a node"};
    polygons.push_back(std::move(poly));
  }
}

} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief reads the triangles of a Gmsh `.msh` file (ASCII, format 2.2 or 4.1) into a mesh.

  Only `$MeshFormat`, `$Nodes` and `$Elements` are read; other sections are skipped. The
  triangles (element type 2) are kept, every other element (lines, points, quads, ...) is
  ignored, as are nodes used by no triangle. The triangles are oriented consistently with
  `Polygon_mesh_processing::orient_polygon_soup()` if needed (non-manifold points are then
  duplicated; both are reported) and built with `Polygon_mesh_processing::polygon_soup_to_polygon_mesh()`.

  The reader never throws and never trusts the file: counts are checked against the bytes left
  before anything is allocated, every node reference and tag is checked, coordinates must be
  finite. On error `ok` is `false` and `message` says `"Gmsh <format> reader, line <n>: ..."`,
  e.g. that the file is binary (not supported: write it with `-format msh22` or `msh41` and
  `Mesh.Binary = 0`), the version is neither 2.x nor 4.1, the file ends early, a count exceeds
  the file size, an element references an undefined node, a triangle repeats a node, a
  coordinate is NaN or infinite, or the file has no triangle.

  \tparam TriangleMesh a model of `MutableFaceGraph`
  \param is the input stream (read to its end)
  \param tm the output mesh; cleared first
  \param np optional named parameters for `tm`: `vertex_point_map`
  \return the report
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Gmsh_read_report read_gmsh_triangle_mesh(std::istream& is, TriangleMesh& tm,
                                         const NamedParameters& np = parameters::default_values())
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::type VPM;
  typedef typename boost::property_traits<VPM>::value_type Point;
  Gmsh_read_report r;
  std::string format = "?";
  try {
    std::string content((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
    internal::Msh_parser p(content);
    internal::Msh_contents c(r.number_of_ignored_elements);
    internal::msh_read_sections(p, c, format);
    std::vector<Point> points;
    std::vector<std::vector<std::size_t> > polygons;
    internal::msh_triangle_soup(c, points, polygons);
    r.number_of_nodes = c.nodes.size();
    r.number_of_triangles = polygons.size();
    r.number_of_unused_nodes = c.nodes.size() - points.size();

    if(!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
      r.reoriented = true;
      r.duplicated_points = !PMP::orient_polygon_soup(points, polygons);
      if(!PMP::is_polygon_soup_a_polygon_mesh(polygons))
        throw internal::Msh_error{0, "the triangles do not form a polygon mesh, even after orient_polygon_soup()"};
    }
    CGAL::clear(tm);
    PMP::polygon_soup_to_polygon_mesh(points, polygons, tm, parameters::default_values(), np);
    r.ok = true;
    r.format = format;
    std::ostringstream msg;
    msg << "Gmsh " << format << ": " << r.number_of_triangles << " triangles on " << points.size() << " nodes";
    if(r.number_of_unused_nodes > 0) msg << " (" << r.number_of_unused_nodes << " unused nodes dropped)";
    if(r.number_of_ignored_elements > 0) msg << ", " << r.number_of_ignored_elements << " other elements ignored";
    if(r.reoriented) msg << ", reoriented" << (r.duplicated_points ? " (non-manifold points duplicated)" : "");
    r.message = msg.str();
  } catch(const internal::Msh_error& e) {
    r.ok = false;
    r.line = e.line;
    r.format = format == "?" ? std::string() : format;
    r.message = (format == "?" ? std::string("Gmsh") : "Gmsh " + format) + " reader" + (e.line > 0 ? ", line " + std::to_string(e.line) : std::string()) + ": " + e.what;
  } catch(const std::bad_alloc&) {
    r.ok = false;
    r.message = "Gmsh " + format + " reader: out of memory";
  } catch(const std::exception& e) {
    r.ok = false;
    r.message = "Gmsh " + format + " reader: " + e.what();
  } catch(...) {
    r.ok = false;
    r.message = "Gmsh " + format + " reader: unknown error";
  }
  if(!r.ok) CGAL::clear(tm);
  return r;
}

/// \ingroup PkgFoliationQuadMeshingRef
/// reads the file `filename`, see `read_gmsh_triangle_mesh(std::istream&, TriangleMesh&, const NamedParameters&)`
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Gmsh_read_report read_gmsh_triangle_mesh(const std::string& filename, TriangleMesh& tm,
                                         const NamedParameters& np = parameters::default_values())
{
  std::ifstream is(filename, std::ios::binary);
  if(!is) {
    Gmsh_read_report r;
    r.message = "Gmsh reader: cannot open " + filename;
    return r;
  }
  return read_gmsh_triangle_mesh(is, tm, np);
}

} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_IO_QUAD_MESH_IO_H
