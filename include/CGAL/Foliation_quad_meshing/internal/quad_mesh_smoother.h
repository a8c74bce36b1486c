// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The smoothing pass of smooth_quad_mesh() (quad_mesh_smoothing.h, which documents its rules):
// the input's boundary as arc-length polylines (Qs_boundary), and the pass itself with one member
// per operation (Quad_mesh_smoother): the vertices' roles, the quads' shapes, a vertex's move,
// the sweeps, and writing the moved points back.

#ifndef CGAL_FOLIATION_QUAD_MESHING_INTERNAL_QUAD_MESH_SMOOTHER_H
#define CGAL_FOLIATION_QUAD_MESHING_INTERNAL_QUAD_MESH_SMOOTHER_H

#include <CGAL/Foliation_quad_meshing/quad_extraction.h> // Quad_vertex_kind
#include <CGAL/Foliation_quad_meshing/internal/boundary_loops.h>
#include <CGAL/Foliation_quad_meshing/internal/quad_shape.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {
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


// The pass on `quads`, a quad mesh of the input surface `surface` whose border is `boundary`,
// in the input's normalised frame (`scale`, internal/scale_normalisation.h). `Report` is
// Quad_mesh_smoothing_report, filled by field name.
template <typename QuadMesh, typename GeomTraits, typename Surface, typename Boundary, typename Report>
class Quad_mesh_smoother
{
public:
  typedef typename boost::graph_traits<QuadMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<QuadMesh>::face_descriptor face_descriptor;
  typedef typename GeomTraits::Point_3 Point_3;
  typedef typename GeomTraits::Vector_3 Vector_3;
  typedef typename Surface::Nearest Nearest;

  Quad_mesh_smoother(QuadMesh& quads, const Surface& surface, const Boundary& boundary, double scale, Report& r)
    : quads_(quads), surface_(surface), boundary_(boundary), scale_(scale), r_(r),
      index_(get(CGAL::dynamic_vertex_property_t<std::size_t>(), quads)),
      face_index_(get(CGAL::dynamic_face_property_t<std::size_t>(), quads))
  {}

  // The working copy (positions in the normalised frame; for boundary vertices their loop and
  // parameter) and each vertex's role, counted in the report: FREE relaxes on the surface,
  // SLIDING along its boundary arc, FIXED stays (see smooth_quad_mesh()).
  template <typename QuadPointMap, typename KindMap, typename ConstrainedMap>
  void assign_roles(QuadPointMap vpm_q, KindMap kind, ConstrainedMap constrained)
  {
    verts_.assign(vertices(quads_).begin(), vertices(quads_).end());
    role_.assign(verts_.size(), FIXED);
    loop_.assign(verts_.size(), std::size_t(-1));
    param_.assign(verts_.size(), 0);
    const double tolerance = 1e-6 * surface_.diagonal; // of the output contract: farther is not on the boundary
    for(std::size_t i = 0; i < verts_.size(); ++i) {
      const vertex_descriptor v = verts_[i];
      put(index_, v, i);
      const auto& p = get(vpm_q, v);
      pos_.emplace_back(scale_ * CGAL::to_double(p.x()), scale_ * CGAL::to_double(p.y()), scale_ * CGAL::to_double(p.z()));
      const Quad_vertex_kind k = get(kind, v);
      const bool pinned = get(constrained, v) || k == Quad_vertex_kind::CORNER || k == Quad_vertex_kind::ZERO;
      if(is_border(v, quads_)) {
        double d = 0;
        const auto at = boundary_.locate(pos_.back(), d);
        if(d <= tolerance) { loop_[i] = at.first; param_[i] = at.second; }
        std::size_t n = 0;
        for(face_descriptor f : faces_around_target(halfedge(v, quads_), quads_))
          if(f != boost::graph_traits<QuadMesh>::null_face()) ++n;
        if(!pinned && n == 2 && d <= tolerance) role_[i] = SLIDING;
      } else if(!pinned && degree(v, quads_) == 4) {
        role_[i] = FREE;
      }
    }
    // a sliding vertex needs its two boundary neighbours on its loop
    for(std::size_t i = 0; i < verts_.size(); ++i) {
      if(role_[i] != SLIDING) continue;
      const auto h = *is_border(verts_[i], quads_);
      const std::size_t a = get(index_, source(h, quads_)), b = get(index_, target(next(h, quads_), quads_));
      if(a == b || loop_[a] != loop_[i] || loop_[b] != loop_[i]) role_[i] = FIXED;
    }
    for(Role x : role_) {
      if(x == FREE) ++r_.number_of_free_vertices;
      else if(x == SLIDING) ++r_.number_of_sliding_vertices;
      else ++r_.number_of_fixed_vertices;
    }
    start_ = pos_;
  }

  // The shapes of every quad for the current positions (kept per quad, so that a trial move
  // recomputes only the quads around the vertex), and their summary.
  Polygon_shape measure()
  {
    Polygon_shape all;
    const std::size_t n = faces(quads_).size();
    face_normal_.resize(n);
    face_min_.resize(n);
    face_aspect_.resize(n);
    face_nearest_.resize(n);
    std::size_t k = 0;
    for(face_descriptor f : faces(quads_)) {
      put(face_index_, f, k);
      std::tie(face_min_[k], face_aspect_[k]) = shape(f, face_nearest_[k], face_normal_[k], nullptr, &all);
      ++k;
    }
    return all;
  }

  // The sweeps: each visits the vertices that moved in the previous one and their neighbours
  // only (around the others nothing moved by more than the stopping tolerance), and they stop
  // after `max_iterations`, when no vertex moved, or when a sweep improved no measure noticeably.
  void sweep(std::size_t max_iterations)
  {
    const double mean_edge = edge_lengths().first;
    std::array<double, 3> last = progress();
    const double still = 1e-4 * mean_edge;
    std::vector<char> active(verts_.size(), 1), next_active(verts_.size(), 0);
    while(r_.iterations < max_iterations) {
      ++r_.iterations;
      bool moved = false;
      for(std::size_t i = 0; i < verts_.size(); ++i) {
        if(role_[i] == FIXED || !active[i]) continue;
        const Point_3 p = pos_[i];
        if(!move_vertex(i, mean_edge)) continue;
        if(std::sqrt(CGAL::to_double(CGAL::squared_distance(p, pos_[i]))) > still) {
          moved = true;
          next_active[i] = 1;
          for(vertex_descriptor w : vertices_around_target(halfedge(verts_[i], quads_), quads_)) next_active[get(index_, w)] = 1;
        }
      }
      if(!moved) break;
      // The sweeps converge slowly (on a plate with a hole: edge-length variation 0.240 -> 0.227
      // in 5 sweeps, -> 0.226 in 31), so they stop once one improves no measure noticeably.
      const std::array<double, 3> now = progress();
      const bool improved = now[0] < (1 - smoothing_relative_progress) * last[0] ||
                            now[1] > last[1] + smoothing_relative_progress ||
                            now[2] < (1 - smoothing_relative_progress) * last[2];
      last = now;
      if(!improved) break;
      active.swap(next_active);
      std::fill(next_active.begin(), next_active.end(), 0);
    }
  }

  // Writes the points back in the user's frame. Only the vertices that moved are written: the
  // others keep their exact coordinates.
  template <typename QuadPointMap>
  void write_back(QuadPointMap vpm_q)
  {
    typedef typename boost::property_traits<QuadPointMap>::value_type Quad_point;
    const double back = 1. / scale_;
    for(std::size_t i = 0; i < verts_.size(); ++i) {
      r_.max_distance_to_surface = (std::max)(r_.max_distance_to_surface,
                                              std::sqrt(surface_.squared_distance(pos_[i])) / surface_.diagonal);
      if(pos_[i] == start_[i]) continue;
      r_.max_displacement = (std::max)(r_.max_displacement,
                                       std::sqrt(CGAL::to_double(CGAL::squared_distance(pos_[i], start_[i]))) / surface_.diagonal);
      put(vpm_q, verts_[i], Quad_point(back * CGAL::to_double(pos_[i].x()), back * CGAL::to_double(pos_[i].y()),
                                       back * CGAL::to_double(pos_[i].z())));
    }
  }

private:
  enum Role { FIXED, FREE, SLIDING };

  // Where a vertex goes: in the tangent plane (FREE), or from `s_now` to `s_goal` on the arc of
  // its loop from `from` of length `span` (SLIDING).
  struct Move
  {
    Vector_3 tangent = NULL_VECTOR;
    double from = 0, span = 0, s_now = 0, s_goal = 0;
  };

  Point_3 point(vertex_descriptor v) const { return pos_[get(index_, v)]; }

  // the smallest scaled Jacobian and the aspect ratio of `f`, with the input's normal at its
  // centroid (found from `hint` if not null); `f` is also added to `all` if not null
  std::pair<double, double> shape(face_descriptor f, Nearest& nearest, Vector_3& normal, const Nearest* hint,
                                  Polygon_shape* all)
  {
    corners_.clear();
    for(vertex_descriptor w : vertices_around_face(halfedge(f, quads_), quads_)) corners_.push_back(point(w));
    const Point_3 c = polygon_centroid(corners_);
    nearest = hint ? surface_.nearest(c, *hint) : surface_.nearest(c);
    normal = surface_.normal_of(nearest.second);
    Polygon_shape s;
    const double sj = s.add(corners_, normal);
    if(all) all->add(corners_, normal);
    return std::make_pair(sj, s.max_aspect_ratio);
  }

  // the spread of the lengths of the edges at `v`: the sum of their squared deviations from their mean
  double edge_spread(vertex_descriptor v)
  {
    lengths_.clear();
    for(vertex_descriptor w : vertices_around_target(halfedge(v, quads_), quads_))
      lengths_.push_back(std::sqrt(CGAL::to_double(CGAL::squared_distance(point(v), point(w)))));
    double mean = 0, sum = 0;
    for(double l : lengths_) mean += l;
    mean /= double(lengths_.size());
    for(double l : lengths_) sum += (l - mean) * (l - mean);
    return sum;
  }

  // the mean and the coefficient of variation of the edge lengths, for the current positions
  std::pair<double, double> edge_lengths() const
  {
    double sum = 0, sum2 = 0;
    for(auto e : edges(quads_)) {
      const double l = std::sqrt(CGAL::to_double(CGAL::squared_distance(point(source(e, quads_)), point(target(e, quads_)))));
      sum += l;
      sum2 += l * l;
    }
    const double n = double(edges(quads_).size()), mean = sum / n;
    return std::make_pair(mean, std::sqrt((std::max)(0., sum2 / n - mean * mean)) / mean);
  }

  // the measures the stopping rule watches: edge-length variation, worst scaled Jacobian and aspect ratio
  std::array<double, 3> progress() const
  {
    return std::array<double, 3>{{edge_lengths().second, *std::min_element(face_min_.begin(), face_min_.end()),
                                  *std::max_element(face_aspect_.begin(), face_aspect_.end())}};
  }

  // The move of vertex `i` towards `centroid`; false if it would not move it noticeably.
  bool plan_move(std::size_t i, const Point_3& centroid, double mean_edge, Move& m) const
  {
    const vertex_descriptor v = verts_[i];
    const Point_3& p = pos_[i];
    if(role_[i] == FREE) {
      Vector_3 normal = NULL_VECTOR; // the mean of the quads' normals: the surface's around the vertex
      for(face_descriptor f : around_) normal = normal + face_normal_[get(face_index_, f)];
      const Vector_3 d = centroid - p;
      m.tangent = d - ((d * normal) / normal.squared_length()) * normal;
      return std::sqrt(CGAL::to_double(m.tangent.squared_length())) > 1e-12 * mean_edge;
    }
    const auto h = *is_border(v, quads_);
    const std::size_t a = get(index_, source(h, quads_)), b = get(index_, target(next(h, quads_), quads_));
    // the arc between the two neighbours that holds the vertex
    const double L = boundary_.length(loop_[i]);
    m.from = param_[a];
    m.span = boundary_.wrap(loop_[i], param_[b] - param_[a]);
    if(boundary_.wrap(loop_[i], param_[i] - param_[a]) > m.span) {
      m.from = param_[b];
      m.span = L - m.span;
    }
    m.s_now = boundary_.wrap(loop_[i], param_[i] - m.from);
    m.s_goal = boundary_.nearest_on_arc(loop_[i], m.from, m.span, centroid) - m.from;
    m.s_goal = (std::min)((std::max)(m.s_goal, 0.05 * m.span), 0.95 * m.span); // never onto a neighbour
    return std::abs(m.s_goal - m.s_now) > 1e-12 * mean_edge;
  }

  // Moves vertex `i` towards the centroid of its neighbours, at the full step, half of it or a
  // quarter, whichever is accepted first (smooth_quad_mesh() gives the rules); true iff one was.
  // A vertex that would not move noticeably is left alone (false, not counted).
  bool move_vertex(std::size_t i, double mean_edge)
  {
    const vertex_descriptor v = verts_[i];
    const Point_3 p = pos_[i];
    double cx = 0, cy = 0, cz = 0;
    std::size_t n = 0;
    for(vertex_descriptor w : vertices_around_target(halfedge(v, quads_), quads_)) {
      const Point_3& q = pos_[get(index_, w)];
      cx += CGAL::to_double(q.x()); cy += CGAL::to_double(q.y()); cz += CGAL::to_double(q.z());
      ++n;
    }
    const Point_3 centroid(cx / n, cy / n, cz / n);
    around_.clear();
    for(face_descriptor f : faces_around_target(halfedge(v, quads_), quads_))
      if(f != boost::graph_traits<QuadMesh>::null_face()) around_.push_back(f);
    Move m;
    if(!plan_move(i, centroid, mean_edge, m)) return false;
    // quads at least this good may trade their angles for even sizes (a graded grid of
    // rectangles has scaled Jacobian 1 everywhere: no move of one vertex keeps that)
    double worst = std::numeric_limits<double>::infinity(), worst_aspect = 0;
    for(face_descriptor f : around_) {
      worst = (std::min)(worst, face_min_[get(face_index_, f)]);
      worst_aspect = (std::max)(worst_aspect, face_aspect_[get(face_index_, f)]);
    }
    const double floor = (std::min)(worst, smoothing_scaled_jacobian_floor);
    // and quads at most this elongated may get more elongated, up to the ceiling
    const double ceiling = (std::max)(worst_aspect, smoothing_aspect_ratio_ceiling);
    const double spread = edge_spread(v);
    // only a move around a quad below the floor or above the ceiling may repair it
    const bool may_repair = worst < smoothing_scaled_jacobian_floor || worst_aspect > smoothing_aspect_ratio_ceiling;
    for(double lambda : {1., 0.5, 0.25}) {
      if(role_[i] == FREE) pos_[i] = surface_.closest_point(p + lambda * m.tangent, p);
      else pos_[i] = boundary_.point(loop_[i], m.from + m.s_now + lambda * (m.s_goal - m.s_now));
      // kept if no quad around drops below the floor or rises above the ceiling, and the edges
      // at the vertex get more even (or, for bad quads, the worst one gets better): the centroid
      // is only an approximation of the even position on a curved, faceted input, and an exact
      // grid of it must not drift. The cheap tests come first, and the quads' shapes (a nearest
      // point query each) stop at the first one out of bounds: the outcome is the same.
      const bool evens = edge_spread(v) <= spread;
      if(!evens && !may_repair) continue;
      trial_normal_.resize(around_.size());
      trial_min_.resize(around_.size());
      trial_aspect_.resize(around_.size());
      trial_nearest_.resize(around_.size());
      bool within = true;
      for(std::size_t k = 0; k < around_.size() && within; ++k) {
        const std::size_t fk = get(face_index_, around_[k]);
        std::tie(trial_min_[k], trial_aspect_[k]) = shape(around_[k], trial_nearest_[k], trial_normal_[k], &face_nearest_[fk], nullptr);
        within = trial_min_[k] >= floor && trial_aspect_[k] <= ceiling;
      }
      if(!within) continue;
      const double trial_worst = *std::min_element(trial_min_.begin(), trial_min_.end());
      const double trial_worst_aspect = *std::max_element(trial_aspect_.begin(), trial_aspect_.end());
      const bool repairs = (worst < smoothing_scaled_jacobian_floor && trial_worst > worst) ||
                           (worst_aspect > smoothing_aspect_ratio_ceiling && trial_worst_aspect < worst_aspect);
      if(!evens && !repairs) continue;
      if(lambda == 1.) ++r_.accepted_moves;
      else ++r_.shortened_moves;
      if(role_[i] == SLIDING) param_[i] = boundary_.wrap(loop_[i], m.from + m.s_now + lambda * (m.s_goal - m.s_now));
      for(std::size_t k = 0; k < around_.size(); ++k) {
        const std::size_t fk = get(face_index_, around_[k]);
        face_normal_[fk] = trial_normal_[k];
        face_min_[fk] = trial_min_[k];
        face_aspect_[fk] = trial_aspect_[k];
        face_nearest_[fk] = trial_nearest_[k];
      }
      return true;
    }
    pos_[i] = p;
    ++r_.rejected_moves;
    return false;
  }

  QuadMesh& quads_;
  const Surface& surface_;
  const Boundary& boundary_;
  const double scale_;
  Report& r_;
  typename boost::property_map<QuadMesh, CGAL::dynamic_vertex_property_t<std::size_t> >::type index_;
  typename boost::property_map<QuadMesh, CGAL::dynamic_face_property_t<std::size_t> >::type face_index_;
  std::vector<vertex_descriptor> verts_;
  std::vector<Point_3> pos_, start_;
  std::vector<Role> role_;
  std::vector<std::size_t> loop_;
  std::vector<double> param_;
  // per quad, for the current positions: the input's normal at its centroid, its smallest scaled
  // Jacobian and aspect ratio, and the input point nearest to its centroid
  std::vector<Vector_3> face_normal_;
  std::vector<double> face_min_, face_aspect_;
  std::vector<Nearest> face_nearest_;
  // scratch of one vertex's move
  std::vector<Point_3> corners_;
  std::vector<double> lengths_;
  std::vector<face_descriptor> around_;
  std::vector<Vector_3> trial_normal_;
  std::vector<double> trial_min_, trial_aspect_;
  std::vector<Nearest> trial_nearest_;
};

} // namespace internal
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_INTERNAL_QUAD_MESH_SMOOTHER_H
