// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The intrinsic Delaunay triangulation of a triangle mesh (edge flips on edge lengths) and
// its cotangent Laplacian, whose interior edge weights are non-negative by construction.
//
// Why our own and not CGAL::Heat_method_3::Intrinsic_Delaunay_triangulation_3:
// - that class is undocumented (an internal header), so its API may change between releases;
// - its edge lengths and cotangent weights are private: the weights must be rebuilt from its
//   per-halfedge 2D layouts, and it mollifies (perturbs) lengths of degenerate faces;
// - it copies the mesh into a CGAL halfedge structure and needs an internal `vertex_point`
//   map of the same point type, which costs time and memory at 10^6 faces;
// - we need control of the flip test: flip only on a *strict* violation with a small
//   tolerance, so that cocircular ties (right triangles of regular grids) never flip, the
//   result is deterministic, and the two sheets of a double cover (built as mirror images of
//   one sheet) stay mirror images.
// The structure below is a flat array of 3 halfedges per face (halfedge 3f+k), with twin
// indices and one length per halfedge; a flip is O(1). The flip algorithm (queue of edges,
// flip while cot(alpha) + cot(beta) < -tolerance) terminates (Bobenko & Springborn 2007;
// Fisher, Springborn, Schroeder, Bobenko 2007): every non-Delaunay edge is flippable, since
// its quadrilateral is convex at both endpoints.

#ifndef CGAL_FOLIATION_QUAD_MESHING_INTERNAL_INTRINSIC_DELAUNAY_LAPLACIAN_H
#define CGAL_FOLIATION_QUAD_MESHING_INTERNAL_INTRINSIC_DELAUNAY_LAPLACIAN_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {
namespace internal {

// An undirected weighted edge of a Laplacian: w * (u_i - u_j)^2 is its energy.
struct Weighted_edge
{
  std::size_t i, j;
  double w;
  bool on_border; // a border edge of the triangulation (one triangle)
};

class Intrinsic_triangulation
{
public:
  // src[h]: source vertex of halfedge h; twin[h]: opposite halfedge or -1 on the border;
  // len[h]: the intrinsic length of its edge.
  std::vector<std::size_t> src;
  std::vector<long> twin;
  std::vector<double> len;
  std::size_t number_of_vertices = 0;

  static std::size_t next(std::size_t h) { return 3 * (h / 3) + (h % 3 + 1) % 3; }
  static std::size_t prev(std::size_t h) { return 3 * (h / 3) + (h % 3 + 2) % 3; }
  std::size_t number_of_faces() const { return src.size() / 3; }

  // Builds the triangulation of a triangle mesh; `vim` maps vertices to 0..n-1 and `squared
  // length(p, q)` gives squared distances.
  template <typename TriangleMesh, typename VertexPointMap, typename VertexIndexMap, typename SquaredDistance>
  void build(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim, SquaredDistance sqd)
  {
    typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
    number_of_vertices = vertices(tm).size();
    const std::size_t nf = faces(tm).size();
    src.assign(3 * nf, 0);
    twin.assign(3 * nf, -1);
    len.assign(3 * nf, 0.);
    auto hid = get(CGAL::dynamic_halfedge_property_t<long>(), tm);
    for(halfedge_descriptor h : halfedges(tm)) put(hid, h, -1L);
    std::size_t f = 0;
    for(auto fd : faces(tm)) {
      std::size_t k = 0;
      for(halfedge_descriptor h : halfedges_around_face(halfedge(fd, tm), tm)) {
        CGAL_precondition(k < 3);
        const std::size_t id = 3 * f + k;
        put(hid, h, long(id));
        src[id] = std::size_t(get(vim, source(h, tm)));
        len[id] = std::sqrt(CGAL::to_double(sqd(get(vpm, source(h, tm)), get(vpm, target(h, tm)))));
        ++k;
      }
      CGAL_precondition(k == 3);
      ++f;
    }
    for(auto fd : faces(tm))
      for(halfedge_descriptor h : halfedges_around_face(halfedge(fd, tm), tm)) {
        const halfedge_descriptor o = opposite(h, tm);
        if(!is_border(o, tm)) twin[std::size_t(get(hid, h))] = get(hid, o);
      }
  }

  // The cotangent of the angle opposite halfedge h in its face.
  double cot_opposite(std::size_t h) const
  {
    const double a = len[h], b = len[next(h)], c = len[prev(h)];
    return cotangent(a, b, c);
  }

  // cot of the angle opposite side a in a triangle with sides a, b, c (from the lengths:
  // (b^2 + c^2 - a^2) / (4 area), area by Kahan's stable Heron formula).
  static double cotangent(double a, double b, double c)
  {
    const double area = triangle_area(a, b, c);
    const double num = b * b + c * c - a * a;
    if(!(area > 0)) return num >= 0 ? std::numeric_limits<double>::max() : -std::numeric_limits<double>::max();
    return num / (4 * area);
  }

  static double triangle_area(double a, double b, double c)
  {
    std::array<double, 3> s = {a, b, c};
    std::sort(s.begin(), s.end(), [](double x, double y) { return x > y; });
    const double x = s[0], y = s[1], z = s[2];
    const double p = (x + (y + z)) * (z - (x - y)) * (z + (x - y)) * (x + (y - z));
    return p > 0 ? 0.25 * std::sqrt(p) : 0.;
  }

  // cot(alpha) + cot(beta) for an interior edge.
  double cot_sum(std::size_t h) const { return cot_opposite(h) + cot_opposite(std::size_t(twin[h])); }

  // Flips every edge with cot(alpha) + cot(beta) < -tolerance (border edges are never
  // flipped). Returns the number of flips, or -1 if
  // `max_flips` was reached (the triangulation is then valid but maybe not Delaunay).
  long make_delaunay(double tolerance, std::size_t max_flips)
  {
    const std::size_t nh = src.size();
    std::vector<std::size_t> stack;
    std::vector<char> queued(nh, 0);
    auto push = [&](std::size_t h) {
      if(twin[h] < 0) return;
      const std::size_t e = std::min(h, std::size_t(twin[h]));
      if(queued[e]) return;
      queued[e] = 1;
      stack.push_back(e);
    };
    // A flip moves edge data between slots, so a queued slot may hold another edge (even a
    // border one) when it is popped, and an edge may lose its queued mark: passes repeat until
    // one of them flips nothing.
    std::size_t flips = 0;
    for(bool flipped = true; flipped;) {
      flipped = false;
      for(std::size_t h = nh; h-- > 0;) push(h);
      while(!stack.empty()) {
        const std::size_t h = stack.back();
        stack.pop_back();
        queued[h] = 0;
        if(twin[h] < 0) continue;
        if(!(cot_sum(h) < -tolerance)) continue;
        if(flips == max_flips) return -1;
        if(!flip(h)) continue;
        ++flips;
        flipped = true;
        const std::size_t o = std::size_t(twin[h]);
        for(std::size_t g : {next(h), prev(h), next(o), prev(o)}) push(g);
      }
    }
    return long(flips);
  }

  // Flips the interior edge of halfedge h; returns false (and does nothing) when the two
  // triangles share their third vertex too (the new edge would be a loop).
  bool flip(std::size_t h)
  {
    const std::size_t o = std::size_t(twin[h]);
    const std::size_t h1 = next(h), h2 = prev(h), o1 = next(o), o2 = prev(o);
    // h: i -> j, h1: j -> k, h2: k -> i; o: j -> i, o1: i -> l, o2: l -> j
    const std::size_t i = src[h], j = src[h1], k = src[h2], l = src[o2];
    if(k == l) return false;
    // The new length: lay out both triangles around i; the angle at i is the sum of theirs.
    const double a_i = angle(len[h2], len[h], len[h1]);   // angle at i in (i, j, k): between ik and ij
    const double b_i = angle(len[o1], len[o], len[o2]);   // angle at i in (j, i, l): between il and ij
    const double lk = len[h2], ll = len[o1];
    const double new_len = std::sqrt(std::max(0., lk * lk + ll * ll - 2 * lk * ll * std::cos(a_i + b_i)));

    // Old slots and where their data moves: h1 -> o2, h2 -> h1, o1 -> h2, o2 -> o1.
    const std::array<std::size_t, 4> from = {h1, h2, o1, o2};
    const std::array<std::size_t, 4> to = {o2, h1, h2, o1};
    auto moved = [&](long s) -> long {
      if(s < 0) return s;
      for(int q = 0; q < 4; ++q)
        if(std::size_t(s) == from[q]) return long(to[q]);
      return s;
    };
    std::array<long, 4> old_twin;
    std::array<double, 4> old_len;
    for(int q = 0; q < 4; ++q) { old_twin[q] = twin[from[q]]; old_len[q] = len[from[q]]; }
    // New faces: (h: l -> k, h1: k -> i, h2: i -> l) and (o: k -> l, o1: l -> j, o2: j -> k).
    src[h] = l; src[h1] = k; src[h2] = i;
    src[o] = k; src[o1] = l; src[o2] = j;
    len[h] = len[o] = new_len;
    for(int q = 0; q < 4; ++q) {
      len[to[q]] = old_len[q];
      const long t = moved(old_twin[q]);
      twin[to[q]] = t;
      if(t >= 0) twin[std::size_t(t)] = long(to[q]);
    }
    return true;
  }

  // The angle between the sides b and c of a triangle with sides a (opposite), b, c.
  static double angle(double b, double c, double a)
  {
    // atan2(4 area, b^2 + c^2 - a^2) is accurate near 0 and pi.
    return std::atan2(4 * triangle_area(a, b, c), b * b + c * c - a * a);
  }

  // The cotangent Laplacian: one Weighted_edge per edge, w = (cot alpha + cot beta) / 2 for
  // an interior edge and cot(alpha) / 2 for a border edge, so that for a piecewise-linear u,
  // sum_edges w (u_i - u_j)^2 = integral of |grad u|^2.
  std::vector<Weighted_edge> cotangent_weights() const
  {
    std::vector<Weighted_edge> out;
    out.reserve(src.size() / 2 + 1);
    for(std::size_t h = 0; h < src.size(); ++h) {
      if(twin[h] >= 0 && std::size_t(twin[h]) < h) continue;
      const double w = twin[h] >= 0 ? 0.5 * cot_sum(h) : 0.5 * cot_opposite(h);
      out.push_back(Weighted_edge{src[h], src[next(h)], w, twin[h] < 0});
    }
    return out;
  }
};

} // namespace internal
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_INTERNAL_INTRINSIC_DELAUNAY_LAPLACIAN_H
