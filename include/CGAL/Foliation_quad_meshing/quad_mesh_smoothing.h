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
#include <CGAL/Foliation_quad_meshing/internal/mesh_checks.h>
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

namespace internal {

// see smooth_quad_mesh(): a move may lower the worst scaled Jacobian around a vertex down to this
// value, and raise the worst aspect ratio up to this one
constexpr double smoothing_scaled_jacobian_floor = 0.9;
constexpr double smoothing_aspect_ratio_ceiling = 2;
// see smooth_quad_mesh(): the sweeps stop when one improves no measure by this much (relative)
constexpr double smoothing_relative_progress = 2e-3;

// The border loops of the input as closed polylines parametrised by arc length, and the point
// and the parameter of any point on them: boundary vertices slide in this parameter.
template <typename TriangleMesh, typename Surface>
class Qs_boundary
{
public:
  typedef typename Surface::Point_3 Point_3;
  typedef typename Surface::Vector_3 Vector_3;

  template <typename VPM, typename VIM>
  Qs_boundary(const TriangleMesh& tm, VPM vpm, VIM vim, const Surface& surface)
    : tm_(tm), surface_(surface), position_(get(CGAL::dynamic_halfedge_property_t<std::pair<std::size_t, std::size_t> >(), tm))
  {
    for(const auto& loop : ordered_boundary_loops(tm, vim)) {
      Polyline l;
      l.arc.push_back(0);
      for(auto h : loop) {
        put(position_, h, std::make_pair(loops_.size(), l.points.size()));
        l.points.push_back(get(vpm, source(h, tm)));
      }
      for(std::size_t i = 0; i < l.points.size(); ++i)
        l.arc.push_back(l.arc.back() + std::sqrt(CGAL::to_double(
                                         CGAL::squared_distance(l.points[i], l.points[(i + 1) % l.points.size()]))));
      loops_.push_back(std::move(l));
    }
  }

  // the loop and the arc length parameter of the boundary point nearest to `p`, and its distance
  std::pair<std::size_t, double> locate(const Point_3& p, double& distance) const
  {
    const auto cp = surface_.nearest_on_border(p);
    auto h = halfedge(cp.second, tm_);
    if(!is_border(h, tm_)) h = opposite(h, tm_);
    const std::pair<std::size_t, std::size_t> at = get(position_, h);
    distance = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, cp.first)));
    const Polyline& l = loops_[at.first];
    return std::make_pair(at.first, l.arc[at.second] + std::sqrt(CGAL::to_double(CGAL::squared_distance(cp.first, l.points[at.second]))));
  }

  double length(std::size_t loop) const { return loops_[loop].arc.back(); }

  // the point at parameter `t` (taken modulo the length) of `loop`
  Point_3 point(std::size_t loop, double t) const
  {
    const Polyline& l = loops_[loop];
    t = wrap(loop, t);
    const std::size_t n = l.points.size();
    const std::size_t i = std::min<std::size_t>(n - 1, std::size_t(std::upper_bound(l.arc.begin(), l.arc.end(), t) - l.arc.begin()) - 1);
    const double len = l.arc[i + 1] - l.arc[i];
    const Point_3& a = l.points[i];
    const Point_3& b = l.points[(i + 1) % n];
    return len > 0 ? a + ((t - l.arc[i]) / len) * (b - a) : a;
  }

  // the parameter, in `[from, from + span]` (not reduced modulo the length), of the point of that
  // arc of `loop` nearest to `p`
  double nearest_on_arc(std::size_t loop, double from, double span, const Point_3& p) const
  {
    const Polyline& l = loops_[loop];
    const std::size_t n = l.points.size();
    const double L = l.arc.back();
    std::size_t i = std::min<std::size_t>(n - 1, std::size_t(std::upper_bound(l.arc.begin(), l.arc.end(), from) - l.arc.begin()) - 1);
    double offset = 0, best = from, best_d = std::numeric_limits<double>::infinity();
    for(std::size_t visited = 0; visited <= n && l.arc[i] + offset < from + span; ++visited) {
      const double s0 = l.arc[i] + offset, len = l.arc[i + 1] - l.arc[i];
      if(len > 0) {
        const Point_3& a = l.points[i];
        const Vector_3 ab = l.points[(i + 1) % n] - a;
        const double u = CGAL::to_double((p - a) * ab) / (len * len);
        const double t = (std::min)((std::max)(s0 + u * len, (std::max)(s0, from)), (std::min)(s0 + len, from + span));
        const double d = CGAL::to_double(CGAL::squared_distance(p, a + ((t - s0) / len) * ab));
        if(d < best_d) { best_d = d; best = t; }
      }
      if(++i == n) { i = 0; offset += L; }
    }
    return best;
  }

  double wrap(std::size_t loop, double t) const
  {
    const double L = length(loop);
    t = std::fmod(t, L);
    return t < 0 ? t + L : t;
  }

private:
  struct Polyline
  {
    std::vector<Point_3> points;
    std::vector<double> arc; // arc[i]: the parameter of points[i]; arc.back(): the length
  };
  const TriangleMesh& tm_;
  const Surface& surface_;
  decltype(get(CGAL::dynamic_halfedge_property_t<std::pair<std::size_t, std::size_t> >(), std::declval<const TriangleMesh&>())) position_;
  std::vector<Polyline> loops_;
};

} // namespace internal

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
  typedef typename GT::Point_3 Point_3;
  typedef typename GT::Vector_3 Vector_3;
  typedef internal::Input_surface_of<TriangleMesh, NamedParametersT> Input_of;
  typedef typename Input_of::Point_map VPM_T;
  typedef typename Input_of::type Surface;
  const auto t0 = std::chrono::steady_clock::now();
  Quad_mesh_smoothing_report r;
  auto finish = [&]() {
    r.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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
  const internal::Qs_boundary<TriangleMesh, Surface> boundary(tm, vpm_t, get_initialized_vertex_index_map(tm, np_tm), surface);
  auto vpm_q = choose_parameter(get_parameter(np_quads, internal_np::vertex_point), get_property_map(vertex_point, quads));
  typedef typename boost::property_traits<decltype(vpm_q)>::value_type Quad_point;
  const auto kind = internal::quad_vertex_kind_map_of<QuadMesh>(np_quads);
  const auto constrained = choose_parameter(get_parameter(np_quads, internal_np::vertex_is_constrained),
                                            CGAL::Constant_property_map<vertex_descriptor, bool>(false));
  const std::size_t max_iterations =
    std::size_t(choose_parameter(get_parameter(np_quads, internal_np::number_of_iterations), std::size_t(20)));

  // The working copy: positions (normalised), and for boundary vertices their loop and parameter.
  enum Role { FIXED, FREE, SLIDING };
  std::vector<vertex_descriptor> verts(vertices(quads).begin(), vertices(quads).end());
  auto index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), quads);
  std::vector<Point_3> pos, start;
  std::vector<Role> role(verts.size(), FIXED);
  std::vector<std::size_t> loop(verts.size(), std::size_t(-1));
  std::vector<double> param(verts.size(), 0);
  const double tolerance = 1e-6 * surface.diagonal; // of the output contract: farther is not on the boundary
  for(std::size_t i = 0; i < verts.size(); ++i) {
    const vertex_descriptor v = verts[i];
    put(index, v, i);
    const auto& p = get(vpm_q, v);
    pos.emplace_back(scale * CGAL::to_double(p.x()), scale * CGAL::to_double(p.y()), scale * CGAL::to_double(p.z()));
    const Quad_vertex_kind k = get(kind, v);
    const bool pinned = get(constrained, v) || k == Quad_vertex_kind::CORNER || k == Quad_vertex_kind::ZERO;
    if(is_border(v, quads)) {
      double d = 0;
      const auto at = boundary.locate(pos.back(), d);
      if(d <= tolerance) { loop[i] = at.first; param[i] = at.second; }
      std::size_t n = 0;
      for(face_descriptor f : faces_around_target(halfedge(v, quads), quads))
        if(f != boost::graph_traits<QuadMesh>::null_face()) ++n;
      if(!pinned && n == 2 && d <= tolerance) role[i] = SLIDING;
    } else if(!pinned && degree(v, quads) == 4) {
      role[i] = FREE;
    }
  }
  // a sliding vertex needs its two boundary neighbours on its loop
  for(std::size_t i = 0; i < verts.size(); ++i) {
    if(role[i] != SLIDING) continue;
    const auto h = *is_border(verts[i], quads);
    const std::size_t a = get(index, source(h, quads)), b = get(index, target(next(h, quads), quads));
    if(a == b || loop[a] != loop[i] || loop[b] != loop[i]) role[i] = FIXED;
  }
  for(Role x : role) {
    if(x == FREE) ++r.number_of_free_vertices;
    else if(x == SLIDING) ++r.number_of_sliding_vertices;
    else ++r.number_of_fixed_vertices;
  }
  start = pos;

  // Per quad, the input's normal at its centroid and its smallest scaled Jacobian, for the
  // current positions: a trial move then recomputes only the quads around the vertex.
  auto point = [&](vertex_descriptor v) { return pos[get(index, v)]; };
  auto face_index = get(CGAL::dynamic_face_property_t<std::size_t>(), quads);
  typedef typename Surface::Nearest Nearest;
  std::vector<Vector_3> face_normal;
  std::vector<double> face_min, face_aspect;
  std::vector<Nearest> face_nearest; // the input point nearest to the quad's centroid
  std::vector<Point_3> corners;
  // the smallest scaled Jacobian and the aspect ratio of `f`, with the input's normal at its
  // centroid (found from `hint` if not null); `f` is also added to `all` if not null
  auto shape = [&](face_descriptor f, Nearest& nearest, Vector_3& normal, const Nearest* hint, internal::Polygon_shape* all) {
    corners.clear();
    for(vertex_descriptor w : vertices_around_face(halfedge(f, quads), quads)) corners.push_back(point(w));
    const Point_3 c = internal::polygon_centroid(corners);
    nearest = hint ? surface.nearest(c, *hint) : surface.nearest(c);
    normal = surface.normal_of(nearest.second);
    internal::Polygon_shape s;
    const double sj = s.add(corners, normal);
    if(all) all->add(corners, normal);
    return std::make_pair(sj, s.max_aspect_ratio);
  };
  auto measure = [&]() {
    internal::Polygon_shape all;
    const std::size_t n = faces(quads).size();
    face_normal.resize(n);
    face_min.resize(n);
    face_aspect.resize(n);
    face_nearest.resize(n);
    std::size_t k = 0;
    for(face_descriptor f : faces(quads)) {
      put(face_index, f, k);
      std::tie(face_min[k], face_aspect[k]) = shape(f, face_nearest[k], face_normal[k], nullptr, &all);
      ++k;
    }
    return all;
  };
  // the spread of the lengths of the edges at `v`: the sum of their squared deviations from their mean
  std::vector<double> lengths;
  auto edge_spread = [&](vertex_descriptor v) {
    lengths.clear();
    for(vertex_descriptor w : vertices_around_target(halfedge(v, quads), quads))
      lengths.push_back(std::sqrt(CGAL::to_double(CGAL::squared_distance(point(v), point(w)))));
    double mean = 0, sum = 0;
    for(double l : lengths) mean += l;
    mean /= double(lengths.size());
    for(double l : lengths) sum += (l - mean) * (l - mean);
    return sum;
  };
  std::vector<face_descriptor> around;
  std::vector<Vector_3> trial_normal;
  std::vector<double> trial_min, trial_aspect;
  std::vector<Nearest> trial_nearest;
  {
    const internal::Polygon_shape s = measure();
    r.min_scaled_jacobian_before = s.min_scaled_jacobian;
    r.mean_scaled_jacobian_before = s.mean_scaled_jacobian();
    r.max_aspect_ratio_before = s.max_aspect_ratio;
    r.edge_length_variation_before = edge_length_variation(quads, np_quads);
  }
  // The mean and the coefficient of variation of the edge lengths, for the current positions.
  auto edge_lengths = [&]() {
    double sum = 0, sum2 = 0;
    for(auto e : edges(quads)) {
      const double l = std::sqrt(CGAL::to_double(CGAL::squared_distance(point(source(e, quads)), point(target(e, quads)))));
      sum += l;
      sum2 += l * l;
    }
    const double n = double(edges(quads).size()), mean = sum / n;
    return std::make_pair(mean, std::sqrt((std::max)(0., sum2 / n - mean * mean)) / mean);
  };
  const double mean_edge = edge_lengths().first;
  // The measures the stopping rule watches: edge-length variation, worst scaled Jacobian and aspect ratio.
  auto progress = [&]() {
    return std::array<double, 3>{{edge_lengths().second, *std::min_element(face_min.begin(), face_min.end()),
                                  *std::max_element(face_aspect.begin(), face_aspect.end())}};
  };
  std::array<double, 3> last = progress();

  // A sweep visits the vertices that moved in the previous one and their neighbours only: around
  // the others nothing moved by more than the stopping tolerance.
  const double still = 1e-4 * mean_edge;
  std::vector<char> active(verts.size(), 1), next_active(verts.size(), 0);
  while(r.iterations < max_iterations) {
    ++r.iterations;
    bool moved = false;
    for(std::size_t i = 0; i < verts.size(); ++i) {
      if(role[i] == FIXED || !active[i]) continue;
      const vertex_descriptor v = verts[i];
      const Point_3 p = pos[i];
      double cx = 0, cy = 0, cz = 0;
      std::size_t n = 0;
      for(vertex_descriptor w : vertices_around_target(halfedge(v, quads), quads)) {
        const Point_3& q = pos[get(index, w)];
        cx += CGAL::to_double(q.x()); cy += CGAL::to_double(q.y()); cz += CGAL::to_double(q.z());
        ++n;
      }
      const Point_3 centroid(cx / n, cy / n, cz / n);
      around.clear();
      for(face_descriptor f : faces_around_target(halfedge(v, quads), quads))
        if(f != boost::graph_traits<QuadMesh>::null_face()) around.push_back(f);
      // the move at step `lambda` in [0, 1]: in the tangent plane then onto the surface, or along the boundary arc
      Vector_3 tangent = NULL_VECTOR;
      double from = 0, span = 0, s_now = 0, s_goal = 0;
      if(role[i] == FREE) {
        Vector_3 normal = NULL_VECTOR; // the mean of the quads' normals: the surface's around the vertex
        for(face_descriptor f : around) normal = normal + face_normal[get(face_index, f)];
        const Vector_3 d = centroid - p;
        tangent = d - ((d * normal) / normal.squared_length()) * normal;
        if(!(std::sqrt(CGAL::to_double(tangent.squared_length())) > 1e-12 * mean_edge)) continue;
      } else {
        const auto h = *is_border(v, quads);
        const std::size_t a = get(index, source(h, quads)), b = get(index, target(next(h, quads), quads));
        // the arc between the two neighbours that holds the vertex
        const double L = boundary.length(loop[i]);
        from = param[a];
        span = boundary.wrap(loop[i], param[b] - param[a]);
        if(boundary.wrap(loop[i], param[i] - param[a]) > span) {
          from = param[b];
          span = L - span;
        }
        s_now = boundary.wrap(loop[i], param[i] - from);
        s_goal = boundary.nearest_on_arc(loop[i], from, span, centroid) - from;
        s_goal = (std::min)((std::max)(s_goal, 0.05 * span), 0.95 * span); // never onto a neighbour
        if(!(std::abs(s_goal - s_now) > 1e-12 * mean_edge)) continue;
      }
      // quads at least this good may trade their angles for even sizes (a graded grid of
      // rectangles has scaled Jacobian 1 everywhere: no move of one vertex keeps that)
      double worst = std::numeric_limits<double>::infinity(), worst_aspect = 0;
      for(face_descriptor f : around) {
        worst = (std::min)(worst, face_min[get(face_index, f)]);
        worst_aspect = (std::max)(worst_aspect, face_aspect[get(face_index, f)]);
      }
      const double floor = (std::min)(worst, internal::smoothing_scaled_jacobian_floor);
      // and quads at most this elongated may get more elongated, up to the ceiling
      const double ceiling = (std::max)(worst_aspect, internal::smoothing_aspect_ratio_ceiling);
      const double spread = edge_spread(v);
      // only a move around a quad below the floor or above the ceiling may repair it
      const bool may_repair =
        worst < internal::smoothing_scaled_jacobian_floor || worst_aspect > internal::smoothing_aspect_ratio_ceiling;
      bool accepted = false;
      for(double lambda : {1., 0.5, 0.25}) {
        if(role[i] == FREE) pos[i] = surface.closest_point(p + lambda * tangent, p);
        else pos[i] = boundary.point(loop[i], from + s_now + lambda * (s_goal - s_now));
        // kept if no quad around drops below the floor or rises above the ceiling, and the edges
        // at the vertex get more even (or, for bad quads, the worst one gets better): the centroid
        // is only an approximation of the even position on a curved, faceted input, and an exact
        // grid of it must not drift. The cheap tests come first, and the quads' shapes (a nearest
        // point query each) stop at the first one out of bounds: the outcome is the same.
        const bool evens = edge_spread(v) <= spread;
        if(!evens && !may_repair) continue;
        trial_normal.resize(around.size());
        trial_min.resize(around.size());
        trial_aspect.resize(around.size());
        trial_nearest.resize(around.size());
        bool within = true;
        for(std::size_t k = 0; k < around.size() && within; ++k) {
          const std::size_t fk = get(face_index, around[k]);
          std::tie(trial_min[k], trial_aspect[k]) = shape(around[k], trial_nearest[k], trial_normal[k], &face_nearest[fk], nullptr);
          within = trial_min[k] >= floor && trial_aspect[k] <= ceiling;
        }
        if(!within) continue;
        const double trial_worst = *std::min_element(trial_min.begin(), trial_min.end());
        const double trial_worst_aspect = *std::max_element(trial_aspect.begin(), trial_aspect.end());
        const bool repairs = (worst < internal::smoothing_scaled_jacobian_floor && trial_worst > worst) ||
                             (worst_aspect > internal::smoothing_aspect_ratio_ceiling && trial_worst_aspect < worst_aspect);
        if(evens || repairs) {
          accepted = true;
          if(lambda == 1.) ++r.accepted_moves;
          else ++r.shortened_moves;
          if(role[i] == SLIDING) param[i] = boundary.wrap(loop[i], from + s_now + lambda * (s_goal - s_now));
          for(std::size_t k = 0; k < around.size(); ++k) {
            const std::size_t fk = get(face_index, around[k]);
            face_normal[fk] = trial_normal[k];
            face_min[fk] = trial_min[k];
            face_aspect[fk] = trial_aspect[k];
            face_nearest[fk] = trial_nearest[k];
          }
          if(std::sqrt(CGAL::to_double(CGAL::squared_distance(p, pos[i]))) > still) {
            moved = true;
            next_active[i] = 1;
            for(vertex_descriptor w : vertices_around_target(halfedge(v, quads), quads)) next_active[get(index, w)] = 1;
          }
          break;
        }
      }
      if(!accepted) {
        pos[i] = p;
        ++r.rejected_moves;
      }
    }
    if(!moved) break;
    // The sweeps converge slowly (on a plate with a hole: edge-length variation 0.240 -> 0.227
    // in 5 sweeps, -> 0.226 in 31), so they stop once one improves no measure noticeably.
    const std::array<double, 3> now = progress();
    const bool improved = now[0] < (1 - internal::smoothing_relative_progress) * last[0] ||
                          now[1] > last[1] + internal::smoothing_relative_progress ||
                          now[2] < (1 - internal::smoothing_relative_progress) * last[2];
    last = now;
    if(!improved) break;
    active.swap(next_active);
    std::fill(next_active.begin(), next_active.end(), 0);
  }

  // Only the vertices that moved are written: the others keep their exact coordinates.
  const double back = 1. / scale;
  for(std::size_t i = 0; i < verts.size(); ++i) {
    r.max_distance_to_surface = (std::max)(r.max_distance_to_surface,
                                           std::sqrt(surface.squared_distance(pos[i])) / surface.diagonal);
    if(pos[i] == start[i]) continue;
    r.max_displacement = (std::max)(r.max_displacement,
                                    std::sqrt(CGAL::to_double(CGAL::squared_distance(pos[i], start[i]))) / surface.diagonal);
    put(vpm_q, verts[i], Quad_point(back * CGAL::to_double(pos[i].x()), back * CGAL::to_double(pos[i].y()),
                                    back * CGAL::to_double(pos[i].z())));
  }
  {
    const internal::Polygon_shape s = measure();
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
