// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 6 internals: the foliation structure of a map to a star on its refined mesh, one
// member per operation (check the map, insert the level sets, mark the critical graph,
// collect the cylinders, solve their conjugates, trace the critical edges, find the zeros).
//
// Like the driver pieces it uses, the builder fills a result object `Result`
// (Foliation_structure of the public header) by field name, so that this header does not
// depend on the public one.

#ifndef CGAL_FOLIATION_QUAD_MESHING_INTERNAL_FOLIATION_STRUCTURE_BUILDER_H
#define CGAL_FOLIATION_QUAD_MESHING_INTERNAL_FOLIATION_STRUCTURE_BUILDER_H

#include <CGAL/Foliation_quad_meshing/metric_star_graph.h>
#include <CGAL/Foliation_quad_meshing/status.h>
#include <CGAL/Foliation_quad_meshing/internal/elapsed_seconds.h>
#include <CGAL/Foliation_quad_meshing/internal/indexed_union_find.h>
#include <CGAL/Foliation_quad_meshing/internal/quadratic_differential_cylinders.h>
#include <CGAL/Foliation_quad_meshing/internal/quadratic_differential_refinement.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstddef>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {
namespace internal {

// The stages of build_foliation_structure() (quadratic_differential.h, which describes
// `pinned` and `pinned_levels`) on W, already holding R = T with the map's values.
template <typename Point_3, typename Result>
class Foliation_structure_builder
{
  typedef typename Refined_foliation<Point_3>::Mesh Mesh;
  typedef typename Mesh::Vertex_index Vertex;
  typedef typename Mesh::Halfedge_index Halfedge;
  typedef typename Mesh::Face_index Face;
  typedef typename Mesh::Edge_index Edge;
  typedef typename Result::Cylinder Cylinder;
  typedef typename Result::Critical_edge Critical_edge;
  typedef typename Result::Zero Zero;
  typedef decltype(Result::Zero::kind) Zero_kind;

public:
  Foliation_structure_builder(Refined_foliation<Point_3>& W, const Metric_star_graph& star, double level_tol,
                              bool verbose, Result& out, const std::vector<char>* pinned,
                              const std::vector<std::pair<int, double> >& pinned_levels)
    : W(W), R(W.R), m_star(star), m_level_tol(level_tol), m_verbose(verbose), m_out(out), m_pinned(pinned),
      m_pinned_levels(pinned_levels), m_t0(std::chrono::steady_clock::now())
  {}

  // Runs every operation in order; on failure `out` has the status and the message, and the
  // other fields are partial.
  void build()
  {
    if(!check_map() || !insert_level_sets()) return;
    m_out.time_refinement = seconds_since(m_t0);
    m_t1 = std::chrono::steady_clock::now();
    mark_critical_graph();
    collect_cylinders();
    if(!compute_conjugates()) return;
    trace_critical_edges();
    attach_cylinder_sides();
    find_zeros();
    fill_vertex_maps();
  }

private:
  bool fail(Status s, const std::string& m)
  {
    m_out.status = s;
    m_out.message = m;
    m_out.time_total = seconds_since(m_t0);
    if(m_verbose) std::cerr << "[quadratic differential] " << m << std::endl;
    return false;
  }

  bool is_pinned(std::size_t i) const { return m_pinned != nullptr && i < m_pinned->size() && (*m_pinned)[i]; }
  bool is_critical(Halfedge h) const { return m_critical[std::size_t(edge(h, R))] != 0; }

  // (0) Every vertex on the star, (e, 0) written as the centre, no boundary vertex at the
  // centre unless pinned.
  bool check_map()
  {
    const std::size_t m = m_star.number_of_edges();
    for(std::size_t e = 0; e < m; ++e) m_max_weight = (std::max)(m_max_weight, m_star.weight(e));
    for(Vertex v : vertices(R)) {
      const std::size_t i = std::size_t(v);
      if(W.leg[i] >= int(m) || !(std::isfinite)(W.t[i]) || W.t[i] < 0) {
        m_msg << "vertex " << i << " is not mapped to a point of the star";
        return fail(Status::INVALID_PARAMETER, m_msg.str());
      }
      if(W.leg[i] >= 0 && !(W.t[i] > 0)) W.leg[i] = -1; // (e, 0) is the centre
      if(W.leg[i] < 0) W.t[i] = 0;
      if(W.leg[i] < 0 && is_border(v, R) && !is_pinned(i)) {
        m_msg << "boundary vertex " << i << " is mapped to the centre; every boundary must be a leaf (t > 0)";
        return fail(Status::INVALID_PARAMETER, m_msg.str());
      }
    }
    return true;
  }

  // (1) the zero level set, (2) the saddles and their levels (merged within the tolerance),
  // with the pinned levels, inserted into the refined mesh.
  bool insert_level_sets()
  {
    W.insert_zero_level();
    if(!W.compute_regions()) return fail(Status::INVALID_FOLIATION, "a refined face has vertices on two legs");
    m_saddles = W.find_saddles();
    const double tol = m_level_tol * m_max_weight;
    m_saddle_level.resize(m_saddles.size());
    for(std::size_t k = 0; k < m_saddles.size(); ++k) {
      const std::size_t v = m_saddles[k].first;
      std::size_t j = 0;
      for(; j < m_levels.size(); ++j)
        if(m_levels[j].first == W.leg[v] && std::abs(m_levels[j].second - W.t[v]) <= tol) break;
      if(j == m_levels.size()) m_levels.emplace_back(W.leg[v], W.t[v]);
      m_saddle_level[k] = j;
    }
    for(std::size_t k = 0; k < m_saddles.size(); ++k) W.t[m_saddles[k].first] = m_levels[m_saddle_level[k]].second;
    for(const auto& l : m_pinned_levels) {
      bool known = false;
      for(const auto& x : m_levels) known = known || (x.first == l.first && x.second == l.second);
      if(!known) m_levels.push_back(l);
    }
    for(const auto& l : m_levels) W.insert_level(l.first, l.second, tol);
    if(!W.compute_regions()) return fail(Status::INVALID_FOLIATION, "a refined face has vertices on two legs");
    return true;
  }

  // (3) the critical graph: the centre's edges between two regions (or not inside a face at
  // the centre), the saddle levels' components through their saddles, the pinned
  // boundaries; then the degree of each vertex in it.
  void mark_critical_graph()
  {
    m_nv = R.number_of_vertices();
    m_nf = R.number_of_faces();
    m_ne = R.number_of_edges();
    m_critical.assign(m_ne, 0);
    mark_center_edges();
    for(std::size_t j = 0; j < m_levels.size(); ++j) mark_level(j);
    if(m_pinned != nullptr) mark_pinned_boundaries();
    m_degree.assign(m_nv, 0);
    for(Edge e : edges(R))
      if(m_critical[std::size_t(e)]) {
        ++m_degree[std::size_t(source(halfedge(e, R), R))];
        ++m_degree[std::size_t(target(halfedge(e, R), R))];
      }
  }

  void mark_center_edges()
  {
    std::vector<char> all_center(m_nf, 0);
    for(Face f : faces(R)) {
      bool c = true;
      for(Halfedge h : halfedges_around_face(halfedge(f, R), R)) c = c && W.leg[std::size_t(target(h, R))] < 0;
      all_center[std::size_t(f)] = c;
    }
    for(Edge e : edges(R)) {
      if(is_border(e, R)) continue;
      const Halfedge h = halfedge(e, R);
      const std::size_t u = std::size_t(source(h, R)), v = std::size_t(target(h, R));
      if(W.leg[u] >= 0 || W.leg[v] >= 0) continue;
      const std::size_t f = std::size_t(face(h, R)), g = std::size_t(face(opposite(h, R), R));
      if(W.region[f] != W.region[g] || (!all_center[f] && !all_center[g])) m_critical[std::size_t(e)] = 1;
    }
  }

  // the components of level j's interior edges through a saddle or a pinned vertex on it
  void mark_level(std::size_t j)
  {
    const int a = m_levels[j].first;
    const double s = m_levels[j].second;
    Indexed_union_find uf(m_nv);
    std::vector<std::size_t> cand;
    for(Edge e : edges(R)) {
      if(is_border(e, R)) continue;
      const Halfedge h = halfedge(e, R);
      const std::size_t u = std::size_t(source(h, R)), v = std::size_t(target(h, R));
      if(W.leg[u] == a && W.leg[v] == a && W.t[u] == s && W.t[v] == s) {
        cand.push_back(std::size_t(e));
        uf.unite(u, v);
      }
    }
    std::set<std::size_t> roots;
    for(std::size_t k = 0; k < m_saddles.size(); ++k)
      if(m_saddle_level[k] == j) roots.insert(uf.find(m_saddles[k].first));
    if(m_pinned != nullptr)
      for(std::size_t i = 0; i < m_pinned->size() && i < m_nv; ++i)
        if((*m_pinned)[i] && W.leg[i] == a && W.t[i] == s) roots.insert(uf.find(i));
    for(std::size_t e : cand)
      if(roots.count(uf.find(std::size_t(source(halfedge(Edge(typename Mesh::size_type(e)), R), R)))))
        m_critical[e] = 1;
    m_out.saddle_levels.push_back(Star_point{std::size_t(a), s});
  }

  // the pinned boundaries are critical leaves
  void mark_pinned_boundaries()
  {
    for(Edge e : edges(R)) {
      if(!is_border(e, R)) continue;
      const Halfedge h = halfedge(e, R);
      const std::size_t u = std::size_t(source(h, R)), v = std::size_t(target(h, R));
      if(u < m_pinned->size() && v < m_pinned->size() && (*m_pinned)[u] && (*m_pinned)[v] && W.leg[u] == W.leg[v] &&
         W.t[u] == W.t[v])
        m_critical[std::size_t(e)] = 1;
    }
  }

  // (4) the cylinders: faces connected across non-critical edges, numbered in the order of
  // their first face; the corners (halfedges) of a face fan get one class, the cylinder's
  // vertex copy.
  void collect_cylinders()
  {
    Indexed_union_find fuf(m_nf);
    Indexed_union_find corner(R.number_of_halfedges()); // classes of the corners of one cylinder vertex
    for(Edge e : edges(R)) {
      if(is_border(e, R) || m_critical[std::size_t(e)]) continue;
      const Halfedge h = halfedge(e, R), o = opposite(h, R);
      fuf.unite(std::size_t(face(h, R)), std::size_t(face(o, R)));
      corner.unite(std::size_t(h), std::size_t(prev(o, R)));
      corner.unite(std::size_t(prev(h, R)), std::size_t(o));
    }
    // (vectors indexed by representative, not maps: this runs on every face and corner)
    const std::size_t none = (std::numeric_limits<std::size_t>::max)();
    std::vector<std::size_t> cyl_of_root(m_nf, none);
    std::size_t number_of_cylinders = 0;
    m_out.face_cylinder.assign(m_nf, 0);
    for(Face f : faces(R)) {
      std::size_t& c = cyl_of_root[fuf.find(std::size_t(f))];
      if(c == none) c = number_of_cylinders++;
      m_out.face_cylinder[std::size_t(f)] = c;
    }
    m_out.cylinders.assign(number_of_cylinders, Cylinder());
    for(Face f : faces(R)) m_out.cylinders[m_out.face_cylinder[std::size_t(f)]].faces.push_back(f);
    m_corner_class.resize(R.number_of_halfedges());
    for(std::size_t h = 0; h < m_corner_class.size(); ++h) m_corner_class[h] = corner.find(h);
    m_local_vertex.assign(m_corner_class.size(), Vertex());
    m_face_g.assign(m_nf, std::array<double, 3>{{0., 0., 0.}});
  }

  // The conjugate of the height on each cylinder, and its natural coordinate; `false` (with
  // the status) at the first cylinder that is not a manifold or whose solve fails.
  bool compute_conjugates()
  {
    for(std::size_t c = 0; c < m_out.cylinders.size(); ++c) {
      const Step_outcome conjugate = conjugate_on_cylinder(c);
      if(!conjugate.ok()) {
        m_out.refined_mesh = R;
        return fail(conjugate.status, conjugate.message);
      }
    }
    return true;
  }

  // the cylinder as a mesh of its own: one local vertex per corner class (m_local_vertex)
  struct Local_cylinder
  {
    Mesh L;
    std::vector<double> f; // the height at each local vertex
  };

  // the local vertex of the corner (halfedge) h of a face of the current cylinder
  Vertex local_vertex(Halfedge h) const { return m_local_vertex[m_corner_class[std::size_t(h)]]; }

  // fails with INVALID_FOLIATION
  Step_outcome conjugate_on_cylinder(std::size_t c)
  {
    Cylinder& C = m_out.cylinders[c];
    Local_cylinder lc;
    if(!make_local_cylinder(C, lc)) return step_failure(Status::INVALID_FOLIATION, "a cylinder is not a manifold surface");
    const auto tc = std::chrono::steady_clock::now();
    Cylinder_conjugate<Point_3> cc;
    const Step_outcome conjugate = cc.compute(lc.L, lc.f);
    m_time_conjugate += seconds_since(tc);
    if(!conjugate.ok()) {
      std::ostringstream e;
      e << conjugate.message << " (cylinder " << c << ", " << C.faces.size() << " faces, leg " << C.leg << ")";
      return step_failure(conjugate.status, e.str());
    }
    C.period = cc.period;
    C.circumference = std::abs(cc.period);
    C.conjugate_residual = cc.residual;
    for(std::size_t k = 0; k < C.vertices.size(); ++k) C.zeta.emplace_back(cc.g[k], lc.f[k]);
    store_corner_zeta(C, lc, cc);
    // the seam in the refined mesh: the face of each local seam halfedge is a refined face
    for(typename Mesh::Halfedge_index hl : cc.seam) {
      const Face fr = C.faces[std::size_t(face(hl, lc.L))];
      for(Halfedge h : halfedges_around_face(halfedge(fr, R), R))
        if(local_vertex(h) == target(hl, lc.L) && local_vertex(prev(h, R)) == source(hl, lc.L))
          C.seam.push_back(h);
    }
    return Step_outcome();
  }

  // builds `lc` and the cylinder's leg, height range, boundary and vertices; `false` if a
  // face cannot be added (the cylinder is not a manifold)
  bool make_local_cylinder(Cylinder& C, Local_cylinder& lc)
  {
    C.leg = std::size_t(W.region[std::size_t(C.faces.front())]);
    C.t_min = std::numeric_limits<double>::infinity();
    C.t_max = -C.t_min;
    C.boundary = -1;
    for(Face fr : C.faces) {
      std::array<Vertex, 3> lv;
      int k = 0;
      for(Halfedge h : halfedges_around_face(halfedge(fr, R), R)) {
        Vertex& local = m_local_vertex[m_corner_class[std::size_t(h)]];
        if(local == Vertex()) {  // (classes are disjoint between cylinders: no reset needed)
          const Vertex v = target(h, R);
          local = lc.L.add_vertex(R.point(v));
          C.vertices.push_back(v);
          lc.f.push_back(W.height(std::size_t(v)));
          C.t_min = (std::min)(C.t_min, lc.f.back());
          C.t_max = (std::max)(C.t_max, lc.f.back());
        }
        lv[std::size_t(k++)] = local;
        if(is_border(opposite(h, R), R) && W.leg[std::size_t(target(h, R))] >= 0) C.boundary = W.leg[std::size_t(target(h, R))];
      }
      if(lc.L.add_face(lv[0], lv[1], lv[2]) == Mesh::null_face()) return false;
    }
    return true;
  }

  // zeta at the corners of each face, in the refined face's order (and g in m_face_g)
  void store_corner_zeta(Cylinder& C, Local_cylinder& lc, const Cylinder_conjugate<Point_3>& cc)
  {
    C.corner_zeta.resize(C.faces.size());
    for(std::size_t lf = 0; lf < C.faces.size(); ++lf) {
      const Face fr = C.faces[lf];
      const Face fl{typename Mesh::size_type(lf)};
      std::array<Vertex, 3> lverts;
      int k = 0;
      for(Halfedge h : halfedges_around_face(halfedge(fl, lc.L), lc.L)) lverts[std::size_t(k++)] = target(h, lc.L);
      k = 0;
      for(Halfedge h : halfedges_around_face(halfedge(fr, R), R)) {
        const Vertex lvx = local_vertex(h);
        int j = 0;
        while(lverts[std::size_t(j)] != lvx) ++j;
        const double g = cc.corner_g[lf][std::size_t(j)];
        m_face_g[std::size_t(fr)][std::size_t(k)] = g;
        C.corner_zeta[lf][std::size_t(k)] = std::complex<double>(g, W.height(std::size_t(target(h, R))));
        ++k;
      }
    }
  }

  // g at target(h) in face(h)
  double corner_g(Halfedge h) const
  {
    const Face f = face(h, R);
    int k = 0;
    for(Halfedge g : halfedges_around_face(halfedge(f, R), R)) {
      if(g == h) return m_face_g[std::size_t(f)][std::size_t(k)];
      ++k;
    }
    return 0.;
  }

  // (5) the critical edges: maximal chains between vertices of degree != 2, then the loops
  void trace_critical_edges()
  {
    m_visited.assign(m_ne, 0);
    for(Vertex v : vertices(R))
      if(m_degree[std::size_t(v)] != 2 && m_degree[std::size_t(v)] > 0)
        for(Halfedge g : halfedges_around_source(v, R))
          if(is_critical(g) && !m_visited[std::size_t(edge(g, R))]) trace_critical_edge(g);
    for(Edge e : edges(R))
      if(m_critical[std::size_t(e)] && !m_visited[std::size_t(e)]) trace_critical_edge(halfedge(e, R));
  }

  // the critical halfedge after `h` at its target (of degree 2), or the null halfedge
  Halfedge next_critical(Halfedge h) const
  {
    Halfedge next_h = Mesh::null_halfedge();
    for(Halfedge g : halfedges_around_source(target(h, R), R))
      if(is_critical(g) && edge(g, R) != edge(h, R)) next_h = g;
    return next_h;
  }

  // A chain on the boundary (a pinned boundary) is walked from its other end, with the
  // surface on its left, so that the critical edge's `halfedges` are interior halfedges.
  Halfedge interior_start(Halfedge h0) const
  {
    Halfedge g = h0;
    for(std::size_t guard = 0; guard < m_ne; ++guard) {
      if(m_degree[std::size_t(target(g, R))] != 2) break;
      const Halfedge next_g = next_critical(g);
      if(next_g == h0 || next_g == Mesh::null_halfedge()) break;
      g = next_g;
    }
    return opposite(g, R);
  }

  void trace_critical_edge(Halfedge h0)
  {
    Critical_edge E;
    E.closed = false;
    if(is_border(h0, R)) h0 = interior_start(h0);
    for(Halfedge h = h0;;) {
      m_visited[std::size_t(edge(h, R))] = 1;
      E.halfedges.push_back(h);
      if(m_degree[std::size_t(target(h, R))] != 2) break;
      const Halfedge next_h = next_critical(h);
      if(m_visited[std::size_t(edge(next_h, R))]) { E.closed = true; break; } // back at the start of a loop
      h = next_h;
    }
    for(Halfedge g : E.halfedges) E.vertices.push_back(source(g, R));
    if(!E.closed) E.vertices.push_back(target(E.halfedges.back(), R));
    for(Vertex v : E.vertices) E.points.push_back(R.point(v));
    // the level: of an interior vertex of the chain if any, else of an endpoint off the centre
    E.level = Star_point();
    for(Vertex v : E.vertices)
      if(W.leg[std::size_t(v)] >= 0) E.level = Star_point{std::size_t(W.leg[std::size_t(v)]), W.t[std::size_t(v)]};
    measure_sides(E, h0);
    m_out.critical_edges.push_back(E);
  }

  // The cylinders on both sides of E and E's flat length in each. A critical edge on the
  // boundary (a pinned boundary) has one side: both entries are that side.
  void measure_sides(Critical_edge& E, Halfedge h0) const
  {
    double len[2] = {0., 0.};
    const bool left_open = !is_border(h0, R), right_open = !is_border(opposite(h0, R), R);
    for(Halfedge g : E.halfedges) {
      const Halfedge o = opposite(g, R);
      if(left_open) len[0] += corner_g(g) - corner_g(prev(g, R));  // left: face(g)
      if(right_open) len[1] += corner_g(prev(o, R)) - corner_g(o); // right: face(o), from source(g) to target(g)
    }
    if(!left_open) len[0] = len[1];
    if(!right_open) len[1] = len[0];
    const std::size_t c_left = left_open ? m_out.face_cylinder[std::size_t(face(h0, R))] : m_out.face_cylinder[std::size_t(face(opposite(h0, R), R))];
    const std::size_t c_right = right_open ? m_out.face_cylinder[std::size_t(face(opposite(h0, R), R))] : c_left;
    E.cylinders = {{c_left, c_right}};
    E.lengths = {{std::abs(len[0]), std::abs(len[1])}};
  }

  // each critical edge on the lower or upper side of its cylinders, whichever its level is nearer
  void attach_cylinder_sides()
  {
    for(std::size_t k = 0; k < m_out.critical_edges.size(); ++k) {
      const Critical_edge& E = m_out.critical_edges[k];
      const double h = E.level.is_center() ? 0. : E.level.t;
      for(int s = 0; s < 2; ++s) {
        Cylinder& C = m_out.cylinders[E.cylinders[std::size_t(s)]];
        if(s == 1 && E.cylinders[0] == E.cylinders[1]) break;
        (std::abs(h - C.t_min) <= std::abs(h - C.t_max) ? C.lower_edges : C.upper_edges).push_back(k);
      }
    }
  }

  // the zeros: the critical graph's vertices of degree > 2 (on the boundary, > 2 as well,
  // with the boundary's two edges counted); degrees 0 and 1 are counted as poles
  void find_zeros()
  {
    for(Vertex v : vertices(R)) {
      const std::size_t i = std::size_t(v);
      if(m_degree[i] == 2) continue;
      if(m_degree[i] < 2) {
        if(m_degree[i] == 1 || W.leg[i] < 0) ++m_out.number_of_poles;
        if(m_degree[i] == 1 || W.leg[i] < 0)
          if(m_verbose) std::cerr << "[quadratic differential] pole-like critical vertex " << i << std::endl;
        continue;
      }
      Zero z;
      z.point = R.point(v);
      z.vertex = v;
      z.on_boundary = static_cast<bool>(is_border(v, R));
      if(z.on_boundary && m_degree[i] <= 2) continue; // a pinned boundary's regular vertex (or a convex corner)
      z.order = z.on_boundary ? 2 * m_degree[i] - 4 : m_degree[i] - 2;
      z.kind = W.leg[i] < 0 ? Zero_kind::BRANCH_POINT : Zero_kind::SADDLE;
      z.on_fixed_point_set = W.fixed[i] != 0;
      m_out.zeros.push_back(z);
    }
  }

  // the maps from the refined mesh to the star and to T, the counts, the times, the message
  void fill_vertex_maps()
  {
    m_out.vertex_values.resize(m_nv);
    m_out.vertex_origins.resize(m_nv);
    for(std::size_t i = 0; i < m_nv; ++i) {
      Star_point p;
      if(W.leg[i] >= 0) { p.edge = std::size_t(W.leg[i]); p.t = W.t[i]; }
      m_out.vertex_values[i] = p;
      m_out.vertex_origins[i] = typename Result::Vertex_origin{W.loc[i].face, W.loc[i].b, W.loc[i].vertex};
    }
    m_out.face_origins = W.parent;
    m_out.edge_is_critical.assign(m_critical.begin(), m_critical.end());
    m_out.number_of_split_edges = W.split_edges;
    m_out.number_of_junction_vertices = W.junctions;
    m_out.number_of_center_faces = W.center_faces;
    m_out.refined_mesh = R;
    m_out.time_conjugate = m_time_conjugate;
    m_out.time_cylinders = seconds_since(m_t1) - m_time_conjugate;
    m_out.time_total = seconds_since(m_t0);
    m_out.status = Status::OK;
    m_msg << m_out.zeros.size() << " zeros (total order " << m_out.total_order() << "), " << m_out.critical_edges.size()
          << " critical edges, " << m_out.cylinders.size() << " cylinders, " << m_levels.size() << " saddle levels; refined mesh "
          << m_nv << " vertices, " << m_nf << " faces";
    if(m_out.number_of_poles) m_msg << "; " << m_out.number_of_poles << " pole-like critical vertices";
    m_out.message = m_msg.str();
    if(m_verbose) std::cerr << "[quadratic differential] " << m_out.message << std::endl;
  }

  Refined_foliation<Point_3>& W;
  Mesh& R; // the refined mesh, W.R
  const Metric_star_graph& m_star;
  const double m_level_tol;
  const bool m_verbose;
  Result& m_out;
  const std::vector<char>* m_pinned;
  const std::vector<std::pair<int, double> >& m_pinned_levels;
  const std::chrono::steady_clock::time_point m_t0;
  std::chrono::steady_clock::time_point m_t1;
  std::ostringstream m_msg;
  double m_max_weight = 0;
  std::vector<std::pair<std::size_t, int> > m_saddles;
  std::vector<std::pair<int, double> > m_levels; // (leg, t), merged within the tolerance
  std::vector<std::size_t> m_saddle_level;       // the level of each saddle
  std::size_t m_nv = 0, m_nf = 0, m_ne = 0;
  std::vector<char> m_critical; // per edge
  std::vector<int> m_degree;    // per vertex, in the critical graph
  std::vector<std::size_t> m_corner_class; // per halfedge (face corner), its class: one class per cylinder vertex
  std::vector<Vertex> m_local_vertex;      // per class representative, its vertex in its cylinder's local mesh
  std::vector<std::array<double, 3> > m_face_g; // g at each face's corners
  double m_time_conjugate = 0;
  std::vector<char> m_visited; // per edge, by trace_critical_edges()
};

} // namespace internal
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_INTERNAL_FOLIATION_STRUCTURE_BUILDER_H
