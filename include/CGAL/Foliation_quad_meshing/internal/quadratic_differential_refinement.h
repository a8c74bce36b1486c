// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 6, part 1: the refined mesh.  A copy R of the base mesh T (the cover D, or the input)
// with a star-valued map is refined so that
//  - the zero level set (the preimage of the centre) is a union of edges of R: every edge
//    whose endpoints lie on two different legs is split where the star geodesic between its
//    endpoint values crosses the centre, and a triangle whose three vertices lie on three
//    different legs gets a junction vertex at the centre (the centroid of its three split
//    points), connected to its corners and split points;
//  - after that, every triangle has all its non-centre vertices on one leg (its region), and
//    on each region the height f = t is piecewise linear;
//  - the PL saddles of f inside the regions are found (sign changes of f(n) - f(v) around v,
//    ties broken by vertex index) and each saddle's level t = t_s is inserted in its region
//    the same way, so that the level set through a saddle is a union of edges too.
// The retriangulation of a split triangle depends only on the geometry and the values (the
// diagonal of a quadrilateral piece is the shorter one), so that on a double cover the two
// sheets are refined as mirror images.

#ifndef CGAL_FOLIATION_QUAD_MESHING_INTERNAL_QUADRATIC_DIFFERENTIAL_REFINEMENT_H
#define CGAL_FOLIATION_QUAD_MESHING_INTERNAL_QUADRATIC_DIFFERENTIAL_REFINEMENT_H

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {
namespace internal {

// Where a vertex of R lies on the base mesh T: barycentric coordinates in a face of T (in
// the order of the face's halfedges from halfedge(f)), and the vertex of T it copies or -1.
struct Base_location
{
  std::size_t face = 0;
  std::array<double, 3> b = {{0., 0., 0.}};
  long vertex = -1;
};

template <typename Point_3>
struct Refined_foliation
{
  typedef CGAL::Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::Vertex_index Vertex;
  typedef typename Mesh::Halfedge_index Halfedge;
  typedef typename Mesh::Face_index Face;

  // the base mesh T (points and the corners of each face)
  std::vector<Point_3> base_points;
  std::vector<std::array<std::size_t, 3> > base_faces;
  std::vector<char> base_fixed; // per vertex of T: a fixed point of the involution

  Mesh R;
  std::vector<int> leg;              // per vertex: the leg, -1 at the centre
  std::vector<double> t;             // per vertex: the height (0 at the centre)
  std::vector<Base_location> loc;    // per vertex
  std::vector<char> fixed;           // per vertex: a fixed point of the involution (glued)
  std::vector<char> is_new;          // per vertex: inserted in the current batch
  std::vector<char> junction;        // per vertex: a junction vertex
  std::vector<std::size_t> parent;   // per face: the face of T containing it
  std::vector<int> region;           // per face: its leg

  std::size_t split_edges = 0, junctions = 0, center_faces = 0;

  std::size_t nv() const { return R.number_of_vertices(); }

  // The barycentric coordinates of `l` in the base face `f` (which must contain its support).
  std::array<double, 3> express(const Base_location& l, std::size_t f) const
  {
    std::array<double, 3> r = {{0., 0., 0.}};
    if(l.face == f) return l.b;
    for(int j = 0; j < 3; ++j) {
      if(l.b[j] == 0) continue;
      for(int k = 0; k < 3; ++k)
        if(base_faces[f][k] == base_faces[l.face][j]) r[k] += l.b[j];
    }
    return r;
  }

  // A point of T is a fixed point if it lies on a vertex or an edge of T whose vertices are
  // fixed points (on a cover every edge of T between two glued vertices is glued: the cover
  // builder splits the other ones).
  char is_fixed_location(const Base_location& l) const
  {
    int support = 0;
    for(int k = 0; k < 3; ++k)
      if(std::abs(l.b[k]) > 1e-14) {
        ++support;
        if(!base_fixed[base_faces[l.face][k]]) return 0;
      }
    return support <= 2 ? 1 : 0;
  }

  Point_3 point_of(std::size_t f, const std::array<double, 3>& b) const
  {
    const Point_3& p = base_points[base_faces[f][0]];
    const Point_3& q = base_points[base_faces[f][1]];
    const Point_3& r = base_points[base_faces[f][2]];
    return Point_3(b[0] * p.x() + b[1] * q.x() + b[2] * r.x(), b[0] * p.y() + b[1] * q.y() + b[2] * r.y(),
                   b[0] * p.z() + b[1] * q.z() + b[2] * r.z());
  }

  Vertex add_vertex_data(Vertex v, int l, double tv, const Base_location& bl, char fx)
  {
    const std::size_t i = std::size_t(v);
    if(leg.size() <= i) {
      leg.resize(i + 1, -1);
      t.resize(i + 1, 0.);
      loc.resize(i + 1);
      fixed.resize(i + 1, 0);
      is_new.resize(i + 1, 0);
      junction.resize(i + 1, 0);
    }
    leg[i] = l;
    t[i] = tv;
    loc[i] = bl;
    fixed[i] = fx;
    is_new[i] = 1;
    R.point(v) = point_of(bl.face, bl.b);
    return v;
  }

  void inherit_new_faces(std::size_t p)
  {
    parent.resize(R.number_of_faces(), p);
  }

  // Splits the edge of h at fraction `lambda` from source(h); the new vertex gets (l, tv).
  void split(Halfedge h, double lambda, int l, double tv)
  {
    const Vertex u = source(h, R), v = target(h, R);
    const Face f = is_border(h, R) ? face(opposite(h, R), R) : face(h, R);
    const std::size_t F = parent[std::size_t(f)];
    const std::array<double, 3> bu = express(loc[std::size_t(u)], F), bv = express(loc[std::size_t(v)], F);
    Base_location bl;
    bl.face = F;
    for(int k = 0; k < 3; ++k) bl.b[k] = (1 - lambda) * bu[k] + lambda * bv[k];
    const char fx = is_fixed_location(bl);
    const Halfedge hn = CGAL::Euler::split_edge(h, R);
    add_vertex_data(target(hn, R), l, tv, bl, fx);
    ++split_edges;
  }

  static bool shorter(const Point_3& a, const Point_3& b, const Point_3& c, const Point_3& d)
  {
    const double l1 = CGAL::to_double(CGAL::squared_distance(a, b)), l2 = CGAL::to_double(CGAL::squared_distance(c, d));
    if(l1 != l2) return l1 < l2;
    // tie: compare the lexicographically smallest endpoints (geometric, hence mirror-invariant)
    const Point_3 m1 = (std::min)(a, b), m2 = (std::min)(c, d);
    return m1 < m2;
  }

  Halfedge halfedge_to(Face f, Vertex v) const
  {
    for(Halfedge h : halfedges_around_face(halfedge(f, R), R))
      if(target(h, R) == v) return h;
    return Mesh::null_halfedge();
  }

  // Retriangulates face f, a triangle whose edges were split at most once in this batch.
  void retriangulate(Face f)
  {
    const std::size_t p = parent[std::size_t(f)];
    std::vector<Halfedge> hs;
    for(Halfedge h : halfedges_around_face(halfedge(f, R), R)) hs.push_back(h);
    const std::size_t n = hs.size();
    if(n == 3) return;
    std::vector<std::size_t> nw;
    for(std::size_t k = 0; k < n; ++k)
      if(is_new[std::size_t(target(hs[k], R))]) nw.push_back(k);
    if(nw.size() == 1) {
      // (a, P, b, c): connect P to the opposite corner
      CGAL::Euler::split_face(hs[nw[0]], hs[(nw[0] + 2) % 4], R);
    } else if(nw.size() == 2) {
      // (.., P, b, Q, ..): cut off the corner b between P and Q, then split the quadrilateral
      std::size_t kp = nw[0], kq = nw[1];
      if((kq + 5 - kp) % 5 != 2) std::swap(kp, kq);
      const Vertex P = target(hs[kp], R), Q = target(hs[kq], R);
      const Vertex C = target(hs[(kq + 1) % 5], R), A = target(hs[(kq + 2) % 5], R); // quad (Q, C, A, P)
      CGAL::Euler::split_face(hs[kp], hs[kq], R);
      // the quadrilateral is the face of the halfedge into C
      const Face fq = face(hs[(kq + 1) % 5], R);
      if(shorter(R.point(P), R.point(C), R.point(Q), R.point(A)))
        CGAL::Euler::split_face(halfedge_to(fq, P), halfedge_to(fq, C), R);
      else
        CGAL::Euler::split_face(halfedge_to(fq, Q), halfedge_to(fq, A), R);
    } else if(nw.size() == 3) {
      // three legs: a junction vertex at the centroid of the three split points
      Base_location bl;
      bl.face = p;
      for(std::size_t k : nw) {
        const std::array<double, 3> b = express(loc[std::size_t(target(hs[k], R))], p);
        for(int j = 0; j < 3; ++j) bl.b[j] += b[j] / 3;
      }
      const Halfedge hc = CGAL::Euler::add_center_vertex(hs[0], R);
      add_vertex_data(target(hc, R), -1, 0., bl, 0);
      junction[std::size_t(target(hc, R))] = 1;
      ++junctions;
    } else {
      CGAL_assertion_msg(false, "unexpected split pattern");
    }
    inherit_new_faces(p);
  }

  // Splits every listed edge (halfedge, fraction from its source, leg and height of the new
  // vertex), then retriangulates the faces they bound.
  struct Split_request
  {
    Halfedge h;
    double lambda;
    int leg;
    double t;
  };

  void split_batch(const std::vector<Split_request>& req)
  {
    std::fill(is_new.begin(), is_new.end(), 0);
    std::vector<Face> touched;
    for(const Split_request& r : req) {
      if(!is_border(r.h, R)) touched.push_back(face(r.h, R));
      if(!is_border(opposite(r.h, R), R)) touched.push_back(face(opposite(r.h, R), R));
    }
    for(const Split_request& r : req) split(r.h, r.lambda, r.leg, r.t);
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    for(Face f : touched) retriangulate(f);
  }

  // Step (1): the zero level set.
  void insert_zero_level()
  {
    std::vector<Split_request> req;
    for(auto e : edges(R)) {
      const Halfedge h = halfedge(e, R);
      const std::size_t u = std::size_t(source(h, R)), v = std::size_t(target(h, R));
      if(leg[u] < 0 || leg[v] < 0 || leg[u] == leg[v]) continue;
      // canonical direction (mirror-invariant): from the lexicographically smaller point
      const bool flip = R.point(target(h, R)) < R.point(source(h, R));
      const Halfedge g = flip ? opposite(h, R) : h;
      const std::size_t a = std::size_t(source(g, R)), b = std::size_t(target(g, R));
      req.push_back(Split_request{g, t[a] / (t[a] + t[b]), -1, 0.});
    }
    split_batch(req);
  }

  int leg_of_face(Face f) const
  {
    int l = -1;
    for(Halfedge h : halfedges_around_face(halfedge(f, R), R)) {
      const int lv = leg[std::size_t(target(h, R))];
      if(lv < 0) continue;
      if(l >= 0 && lv != l) return -2;
      l = lv;
    }
    return l;
  }

  // The region of every face; faces with three centre vertices take the region of a
  // neighbouring face (breadth-first, smallest neighbouring face index first), or leg 0 if
  // the whole component is at the centre. Returns false if a face has two legs.
  bool compute_regions()
  {
    region.assign(R.number_of_faces(), -1);
    std::vector<Face> pending;
    for(Face f : faces(R)) {
      const int l = leg_of_face(f);
      if(l == -2) return false;
      region[std::size_t(f)] = l;
      if(l < 0) pending.push_back(f);
    }
    center_faces = pending.size();
    while(!pending.empty()) {
      std::vector<Face> still;
      std::vector<std::pair<Face, int> > set;
      for(Face f : pending) {
        int best = -1;
        std::size_t best_face = std::size_t(-1);
        for(Halfedge h : halfedges_around_face(halfedge(f, R), R)) {
          const Halfedge o = opposite(h, R);
          if(is_border(o, R)) continue;
          const std::size_t g = std::size_t(face(o, R));
          if(region[g] >= 0 && g < best_face) { best_face = g; best = region[g]; }
        }
        if(best >= 0) set.emplace_back(f, best);
        else still.push_back(f);
      }
      if(set.empty()) {
        for(Face f : still) region[std::size_t(f)] = 0;
        break;
      }
      for(const auto& s : set) region[std::size_t(s.first)] = s.second;
      pending.swap(still);
    }
    return true;
  }

  // The value of f = t at a vertex, as seen from region `a` (centre vertices are at 0).
  double height(std::size_t v) const { return leg[v] < 0 ? 0. : t[v]; }

  // PL saddles of the height inside the regions: (vertex, number of sign changes / 2 - 1).
  std::vector<std::pair<std::size_t, int> > find_saddles() const
  {
    std::vector<std::pair<std::size_t, int> > out;
    for(Vertex v : vertices(R)) {
      const std::size_t i = std::size_t(v);
      if(leg[i] < 0 || is_border(v, R)) continue;
      std::vector<int> above;
      for(Halfedge h : halfedges_around_target(halfedge(v, R), R)) {
        const std::size_t n = std::size_t(source(h, R));
        const double hn = height(n);
        above.push_back(hn > t[i] || (hn == t[i] && n > i) ? 1 : 0);
      }
      int changes = 0;
      for(std::size_t k = 0; k < above.size(); ++k) changes += above[k] != above[(k + 1) % above.size()];
      if(changes >= 4) out.emplace_back(i, changes / 2 - 1);
    }
    return out;
  }

  // Inserts the level t = s in region `a`: vertices of leg `a` within `tol` of `s` are moved
  // to `s`, then edges of that region crossing `s` are split.  Returns the number of splits.
  std::size_t insert_level(int a, double s, double tol)
  {
    for(std::size_t i = 0; i < leg.size(); ++i)
      if(leg[i] == a && std::abs(t[i] - s) <= tol) t[i] = s;
    std::vector<Split_request> req;
    for(auto e : edges(R)) {
      const Halfedge h = halfedge(e, R);
      const std::size_t u = std::size_t(source(h, R)), v = std::size_t(target(h, R));
      if(!((leg[u] == a || leg[u] < 0) && (leg[v] == a || leg[v] < 0))) continue;
      if(leg[u] < 0 && leg[v] < 0) continue;
      const double hu = height(u), hv = height(v);
      if(!((hu - s) * (hv - s) < 0)) continue;
      const bool flip = R.point(target(h, R)) < R.point(source(h, R));
      const Halfedge g = flip ? opposite(h, R) : h;
      const double ha = height(std::size_t(source(g, R))), hb = height(std::size_t(target(g, R)));
      req.push_back(Split_request{g, (s - ha) / (hb - ha), a, s});
    }
    split_batch(req);
    return req.size();
  }
};

} // namespace internal
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_INTERNAL_QUADRATIC_DIFFERENTIAL_REFINEMENT_H
