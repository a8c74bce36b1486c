// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 7 internals: quantisation of a foliation structure into rows and columns, and the
// combinatorial construction of the quad mesh, cylinder by cylinder.

#ifndef CGAL_FOLIATION_QUAD_MESHING_INTERNAL_QUAD_EXTRACTION_BUILDER_H
#define CGAL_FOLIATION_QUAD_MESHING_INTERNAL_QUAD_EXTRACTION_BUILDER_H

#include <CGAL/Foliation_quad_meshing/quadratic_differential.h>
#include <CGAL/Foliation_quad_meshing/status.h>
#include <CGAL/Foliation_quad_meshing/internal/elapsed_seconds.h>
#include <CGAL/Foliation_quad_meshing/internal/indexed_union_find.h>
#include <CGAL/Foliation_quad_meshing/internal/quad_extraction_locator.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {
namespace internal {

// The kinds of quad mesh vertices (the values of the public Quad_vertex_kind).
enum : unsigned char { QX_REGULAR = 0, QX_ZERO = 1, QX_CORNER = 2, QX_BOUNDARY = 3 };

// The options of the extraction, already resolved from the named parameters.
struct Quad_extraction_options
{
  double target_edge_length = -1; // <= 0: from number_of_quads or the default
  double number_of_quads = -1;    // <= 0: unused
  double merge_threshold = 0.35;
  double layer_merge_threshold = 0.45;
  double default_length_factor = 3;
  bool verbose = false;
  // the wanted edge length near each face of the refined mesh (`sizing_field`); empty: uniform
  std::vector<double> face_size;
  // a step per cylinder also for a uniform size (`local_grid_steps`)
  bool local_steps = false;
};

// What the extraction produces before it is written into the user's mesh: a quad soup on the
// base mesh T, each quad with the sheet of T its centre lies on (-1 without a sheet map).
template <typename Point_3>
struct Quad_extraction_soup
{
  std::vector<Point_3> points;
  std::vector<std::array<std::size_t, 4> > quads;
  std::vector<int> quad_sheet;
  std::vector<std::size_t> quad_cylinder;
  std::vector<unsigned char> point_kind; // a Quad_vertex_kind per point
};

// The numbers the public report exposes.
struct Quad_extraction_numbers
{
  double target_edge_length = 0, delta = 0, flat_area = 0, surface_area = 0;
  std::vector<std::size_t> rows;
  std::vector<std::size_t> columns;
  std::vector<long> twists;
  std::size_t merged_edges = 0, merged_zeros = 0, adjusted_edges = 0, merged_layers = 0;
  std::size_t glued_columns = 0, invariant_cylinders = 0;
  double max_closure_error = 0;
  double worst_location = 0;
  std::size_t unlocated_points = 0;
  double time_quantization = 0, time_construction = 0, time_placement = 0;
};

// The extraction proper. `face_sheet` (empty for the plain method) gives the sheet of each
// face of the base mesh T; with it, the quantisation respects the sheet swap and every quad is
// labelled with the sheet of its centre.
template <typename Point_3>
class Quad_extractor
{
public:
  typedef Foliation_structure<Point_3> FS;
  typedef typename FS::Mesh Mesh;
  typedef typename FS::Vertex Vertex;
  typedef typename FS::Halfedge Halfedge;
  typedef typename FS::Face Face;
  typedef std::complex<double> Complex;

  Quad_extractor(const FS& fs, const Quad_extraction_options& o, const std::vector<int>& face_sheet)
    : fs(fs), R(fs.refined_mesh), opt(o), base_face_sheet(face_sheet), corner(!face_sheet.empty())
  {}

  // Success, or QUAD_EXTRACTION_FAILED with the reason.
  Step_outcome run(Quad_extraction_soup<Point_3>& soup, Quad_extraction_numbers& num)
  {
    out = &soup;
    nums = &num;
    auto t0 = std::chrono::steady_clock::now();
    Step_outcome e = prepare();
    if(e.ok()) e = measure_sizes();
    if(e.ok()) e = quantize();
    num.time_quantization = seconds_since(t0);
    if(!e.ok()) return e;
    t0 = std::chrono::steady_clock::now();
    e = build();
    if(layers_not_merged) {
      layers_not_merged = false;
      // identifying the two sides of the thin layers does not give a manifold: one row each
      for(std::size_t& r : rows) r = (std::max)(r, std::size_t(1));
      num.rows = rows;
      num.merged_layers = 0;
      e = build();
    }
    num.time_construction = seconds_since(t0) - num.time_placement;
    return e;
  }

private:
  // ------------------------------------------------------------------ data
  const FS& fs;
  const Mesh& R;
  Quad_extraction_options opt;
  const std::vector<int>& base_face_sheet;
  bool corner;
  Quad_extraction_soup<Point_3>* out = nullptr;
  Quad_extraction_numbers* nums = nullptr;

  double delta = 0, diag = 0;
  std::vector<std::size_t> face_local;     // refined face -> index in its cylinder's `faces`
  std::vector<Complex> hz;                 // halfedge -> zeta at its target in its face
  std::vector<int> rface_sheet;            // refined face -> sheet (corner method)
  std::vector<char> vfixed;                // refined vertex on the fixed-point set
  std::vector<long> zero_of_vertex;        // refined vertex -> zero index or -1

  struct Edge_profile
  {
    std::size_t nh = 0;                    // number of halfedges; nh + 1 polyline points
    std::vector<Point_3> pts;              // nh + 1 points (closed: last == first)
    std::vector<Vertex> vs;                // nh + 1 vertices
    std::array<std::vector<double>, 2> G;  // g along the edge in each side's cylinder
    std::vector<double> u;                 // mean normalised flat arc length, 0 .. 1
    double length = 0;                     // mean flat length
    long start_zero = -1, end_zero = -1;
    // swap: partner edge, `true` if the partner runs in the same direction, kind
    std::size_t partner = 0;
    bool same_direction = true;
    int kind = 0;                          // 0: swapped pair or plain, 1: invariant and crossed, 2: on the fixed set
    std::size_t fixed_index = 0;           // for kind 1: the polyline vertex on the fixed set
    std::size_t fixed_index2 = 0;          // for a closed loop of kind 1: the second one
  };
  std::vector<Edge_profile> prof;
  std::vector<long> m;                     // columns per critical edge
  std::vector<double> loop_phase;          // closed loop of the plain method: U of its first node
  std::vector<std::size_t> rows;           // rows per cylinder
  std::vector<std::size_t> cyl_swap;       // swap of cylinders
  std::vector<double> cylinder_step;       // local steps: the flat step of each cylinder
  std::vector<double> column_density;      // local steps: the columns per flat length of each critical edge
  Indexed_union_find zuf;                  // clusters of zeros, each represented by its smallest zero
  bool layers_not_merged = false;          // build() failed at merging the thin layers (run() retries)

  // every step of the extraction fails with the status quad_extraction() reports for it
  static Step_outcome failure(std::string message)
  {
    return step_failure(Status::QUAD_EXTRACTION_FAILED, std::move(message));
  }

  // quad vertices
  struct Node
  {
    Point_3 p;
    bool fixed = false;
    unsigned char kind = QX_REGULAR;
  };
  std::vector<Node> nodes;
  std::vector<std::size_t> cluster_node;          // zero -> node
  std::vector<std::vector<std::size_t> > edge_nodes; // per edge, in polyline order (open: m + 1, closed: m)
  struct Layer_merge { std::size_t a, b; Point_3 p; }; // node a (lower side) is node b (upper side), at p
  std::vector<Layer_merge> layer_merges;
  std::array<std::vector<std::vector<double> >, 2> edge_node_g; // per side, g of each entry

  // ------------------------------------------------------------------ helpers
  static double wrap(double x, double P) // into [-P/2, P/2)
  {
    if(!(P > 0)) return x;
    x = std::fmod(x + 0.5 * P, P);
    if(x < 0) x += P;
    return x - 0.5 * P;
  }
  static double modp(double x, double P)
  {
    if(!(P > 0)) return x;
    x = std::fmod(x, P);
    return x < 0 ? x + P : x;
  }
  Complex zeta_at(Halfedge h) const { return hz[std::size_t(h)]; }
  double circumference(std::size_t c) const { return fs.cylinders[c].circumference; }
  Point_3 lerp(const Point_3& a, const Point_3& b, double t) const
  {
    return Point_3(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()), a.z() + t * (b.z() - a.z()));
  }
  static double sqdist(const Point_3& a, const Point_3& b)
  {
    const double x = CGAL::to_double(a.x() - b.x()), y = CGAL::to_double(a.y() - b.y()), z = CGAL::to_double(a.z() - b.z());
    return x * x + y * y + z * z;
  }
  std::size_t add_node(const Point_3& p, bool fixed, unsigned char kind)
  {
    nodes.push_back(Node{p, fixed, kind});
    return nodes.size() - 1;
  }
  // side of cylinder c on edge e: 0 (left) or 1 (right)
  int side_of(std::size_t e, std::size_t c) const { return fs.critical_edges[e].cylinders[0] == c ? 0 : 1; }

  // ------------------------------------------------------------------ (1) preparation
  Step_outcome prepare()
  {
    if(!fs.ok()) return failure("the foliation structure is not valid: " + fs.message);
    Step_outcome err = index_faces();
    if(err.ok()) err = choose_delta();
    if(err.ok()) err = mark_fixed_set();
    if(!err.ok()) return err;
    zero_of_vertex.assign(R.number_of_vertices(), -1);
    for(std::size_t z = 0; z < fs.zeros.size(); ++z) zero_of_vertex[std::size_t(fs.zeros[z].vertex)] = long(z);
    prof.resize(fs.critical_edges.size());
    for(std::size_t e = 0; e < fs.critical_edges.size(); ++e) {
      err = profile_edge(e);
      if(!err.ok()) return err;
    }
    if(corner) return match_swapped_edges();
    return Step_outcome();
  }

  // Checks the cylinders; the index of each face in its cylinder and zeta at each halfedge.
  Step_outcome index_faces()
  {
    const std::size_t nf = R.number_of_faces(), nv = R.number_of_vertices();
    if(R.has_garbage() || fs.face_cylinder.size() != nf || fs.vertex_origins.size() != nv)
      return failure("the foliation structure is inconsistent (refined mesh and its maps differ in size)");
    if(fs.cylinders.empty()) return failure("the foliation structure has no cylinder");
    face_local.assign(nf, 0);
    for(std::size_t c = 0; c < fs.cylinders.size(); ++c) {
      const auto& C = fs.cylinders[c];
      if(C.corner_zeta.size() != C.faces.size()) return failure("a cylinder has no natural coordinate");
      if(!(C.circumference > 0) || !(C.height() > 0)) return failure("a cylinder has zero circumference or height");
      for(std::size_t k = 0; k < C.faces.size(); ++k) face_local[std::size_t(C.faces[k])] = k;
      if(C.lower_edges.empty()) return failure("a cylinder has no critical edge on its lower side");
      if(C.upper_edges.empty() && C.boundary < 0) return failure("a cylinder has neither critical edges nor a boundary on its upper side");
    }
    hz.assign(R.number_of_halfedges(), Complex(0, 0));
    for(Face f : faces(R)) {
      const auto& C = fs.cylinders[fs.face_cylinder[std::size_t(f)]];
      const auto& cz = C.corner_zeta[face_local[std::size_t(f)]];
      int k = 0;
      for(Halfedge h : halfedges_around_face(halfedge(f, R), R)) hz[std::size_t(h)] = cz[std::size_t(k++)];
    }
    return Step_outcome();
  }

  // The bounding box diagonal, the surface and flat areas, the target edge length and delta.
  Step_outcome choose_delta()
  {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for(Vertex v : vertices(R)) {
      const Point_3& p = R.point(v);
      const double c[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
      for(int i = 0; i < 3; ++i) { lo[i] = (std::min)(lo[i], c[i]); hi[i] = (std::max)(hi[i], c[i]); }
    }
    diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
    double area = 0;
    for(Face f : faces(R)) {
      const Halfedge h = halfedge(f, R);
      area += triangle_area(R.point(source(h, R)), R.point(target(h, R)), R.point(target(next(h, R), R)));
    }
    double flat = 0;
    for(const auto& C : fs.cylinders) flat += C.height() * C.circumference;
    nums->surface_area = area;
    nums->flat_area = flat;
    // the target edge length h, on the surface being meshed (half of T for the corner method)
    const double meshed_area = corner ? 0.5 * area : area;
    double h = opt.target_edge_length;
    if(!(h > 0) && opt.number_of_quads > 0) h = std::sqrt(meshed_area / opt.number_of_quads);
    if(!(h > 0)) {
      double sum = 0;
      std::size_t n = 0;
      for(auto e : edges(R)) {
        sum += std::sqrt(sqdist(R.point(source(halfedge(e, R), R)), R.point(target(halfedge(e, R), R))));
        ++n;
      }
      h = opt.default_length_factor * sum / double((std::max)(n, std::size_t(1)));
    }
    if(!(h > 0) || !(area > 0) || !(flat > 0)) return failure("the target edge length or an area is not positive");
    nums->target_edge_length = h;
    delta = h * std::sqrt(flat / area);
    nums->delta = delta;
    return Step_outcome();
  }

  // The sheets and the fixed-point set (corner method).
  Step_outcome mark_fixed_set()
  {
    const std::size_t nf = R.number_of_faces(), nv = R.number_of_vertices();
    vfixed.assign(nv, 0);
    if(corner) {
      rface_sheet.assign(nf, 0);
      for(Face f : faces(R)) {
        const std::size_t b = fs.face_origins[std::size_t(f)];
        if(b >= base_face_sheet.size()) return failure("the foliation structure does not belong to this partial double cover");
        rface_sheet[std::size_t(f)] = base_face_sheet[b];
      }
      for(Vertex v : vertices(R)) {
        bool s0 = false, s1 = false;
        for(Face f : faces_around_target(halfedge(v, R), R)) {
          if(f == Mesh::null_face()) continue;
          (rface_sheet[std::size_t(f)] == 0 ? s0 : s1) = true;
        }
        vfixed[std::size_t(v)] = s0 && s1;
      }
    }
    return Step_outcome();
  }

  // The profile of critical edge e: its polyline, g on both sides, the normalised flat arc
  // length and its end zeros.
  Step_outcome profile_edge(std::size_t e)
  {
    const auto& E = fs.critical_edges[e];
    Edge_profile& P = prof[e];
    if(E.halfedges.empty()) return failure("a critical edge has no halfedge");
    // a critical edge on the boundary of T (a pinned boundary, at a reflex corner) has one
    // side: its halfedges are interior, the cylinder on their left, read for both sides
    const bool one_sided = is_border(opposite(E.halfedges.front(), R), R);
    if(E.cylinders[0] == E.cylinders[1] && !one_sided) return failure("a critical edge has the same cylinder on both sides");
    if(one_sided && is_border(E.halfedges.front(), R)) return failure("a boundary critical edge is not oriented with its cylinder on the left");
    P.nh = E.halfedges.size();
    for(Halfedge g : E.halfedges) P.vs.push_back(source(g, R));
    P.vs.push_back(target(E.halfedges.back(), R));
    for(Vertex v : P.vs) P.pts.push_back(R.point(v));
    for(int s = 0; s < 2; ++s) {
      std::vector<double>& G = P.G[std::size_t(s)];
      G.assign(P.nh + 1, 0.);
      for(std::size_t i = 0; i < P.nh; ++i) {
        const Halfedge g = E.halfedges[i];
        double gs, gt; // g at source(g) and target(g), in the side's face
        if(s == 0 || one_sided) { gs = zeta_at(prev(g, R)).real(); gt = zeta_at(g).real(); }
        else { const Halfedge o = opposite(g, R); gs = zeta_at(o).real(); gt = zeta_at(prev(o, R)).real(); }
        if(i == 0) G[0] = gs;
        G[i + 1] = G[i] + (gt - gs);
      }
    }
    std::vector<double> u(P.nh + 1, 0.);
    double tot[2] = {0, 0};
    std::array<std::vector<double>, 2> U;
    for(int s = 0; s < 2; ++s) {
      U[std::size_t(s)].assign(P.nh + 1, 0.);
      for(std::size_t i = 0; i < P.nh; ++i)
        U[std::size_t(s)][i + 1] = U[std::size_t(s)][i] + std::abs(P.G[std::size_t(s)][i + 1] - P.G[std::size_t(s)][i]);
      tot[s] = U[std::size_t(s)][P.nh];
    }
    for(std::size_t i = 0; i <= P.nh; ++i) {
      double a = 0, n = 0;
      for(int s = 0; s < 2; ++s)
        if(tot[s] > 0) { a += U[std::size_t(s)][i] / tot[s]; n += 1; }
      u[i] = n > 0 ? a / n : double(i) / double(P.nh);
    }
    P.u = u;
    P.length = 0.5 * (E.lengths[0] + E.lengths[1]);
    if(!E.closed) {
      P.start_zero = zero_of_vertex[std::size_t(P.vs.front())];
      P.end_zero = zero_of_vertex[std::size_t(P.vs.back())];
      if(P.start_zero < 0 || P.end_zero < 0) return failure("a critical edge does not end at zeros");
    }
    P.partner = e;
    return Step_outcome();
  }

  // The sheet swap preserves positions: swapped critical edges have coinciding polylines
  // (closed loops up to a cyclic shift).
  bool polylines_coincide(std::size_t e, std::size_t f, bool& same_direction) const
  {
    const double tol2 = 1e-18 * diag * diag;
    const Edge_profile &P = prof[e], &Q = prof[f];
    if(P.nh != Q.nh) return false;
    const bool closed = fs.critical_edges[e].closed;
    if(closed != fs.critical_edges[f].closed) return false;
    const std::size_t n = P.nh;
    for(std::size_t shift = 0; shift < (closed ? n : 1); ++shift) {
      if(closed && sqdist(P.pts[0], Q.pts[shift]) > tol2) continue;
      for(int dir = 0; dir < 2; ++dir) {
        bool same = true;
        for(std::size_t i = 0; i <= n && same; ++i) {
          std::size_t j = dir == 0 ? i : n - i;
          if(closed) j = dir == 0 ? (shift + i) % n : (shift + n - i % n) % n;
          same = sqdist(P.pts[i], Q.pts[j]) <= tol2;
        }
        if(same) { same_direction = (dir == 0); return true; }
      }
    }
    return false;
  }

  Step_outcome match_swapped_edges()
  {
    const std::size_t ne = prof.size();
    std::vector<char> done(ne, 0);
    for(std::size_t e = 0; e < ne; ++e) {
      if(done[e]) continue;
      Edge_profile& P = prof[e];
      bool found = false;
      for(std::size_t f = e + 1; f < ne && !found; ++f) {
        bool dir = true;
        if(done[f] || !polylines_coincide(e, f, dir)) continue;
        found = true;
        P.partner = f; prof[f].partner = e;
        P.same_direction = prof[f].same_direction = dir;
        P.kind = prof[f].kind = 0;
        done[e] = done[f] = 1;
      }
      if(found) continue;
      done[e] = 1;
      P.partner = e;
      // invariant: on the fixed set (every vertex fixed), or crossed by glued segments
      bool all_fixed = true;
      for(Vertex v : P.vs) all_fixed = all_fixed && vfixed[std::size_t(v)];
      if(all_fixed) { P.kind = 2; P.same_direction = true; continue; }
      P.kind = 1;
      P.same_direction = false;
      const bool closed = fs.critical_edges[e].closed;
      std::vector<std::size_t> fixed;
      for(std::size_t i = closed ? 0 : 1; i < P.nh; ++i)
        if(vfixed[std::size_t(P.vs[i])]) fixed.push_back(i);
      if(fixed.empty() || (closed && fixed.size() < 2))
        return failure("a critical edge is neither swapped with another nor crossed by a glued segment");
      if(!closed) {
        std::size_t best = fixed.front();
        for(std::size_t i : fixed)
          if(std::abs(P.u[i] - 0.5) < std::abs(P.u[best] - 0.5)) best = i;
        P.fixed_index = best;
      }
      else {
        // two fixed vertices half a loop apart
        std::size_t bi = fixed[0], bj = fixed[1];
        double bd = std::numeric_limits<double>::infinity();
        for(std::size_t i : fixed)
          for(std::size_t j : fixed)
            if(i < j && std::abs(P.u[j] - P.u[i] - 0.5) < bd) { bd = std::abs(P.u[j] - P.u[i] - 0.5); bi = i; bj = j; }
        P.fixed_index = bi;
        P.fixed_index2 = bj;
      }
    }
    // the swap on cylinders, through the first lower edge of each
    cyl_swap.resize(fs.cylinders.size());
    for(std::size_t c = 0; c < fs.cylinders.size(); ++c) {
      const std::size_t e = fs.cylinders[c].lower_edges.front();
      const int s = side_of(e, c);
      const Edge_profile& P = prof[e];
      const auto& Ep = fs.critical_edges[P.partner];
      // an orientation-reversing map sends the left side of an edge to the right side of its image
      // when it keeps the direction, to the left side when it reverses it
      cyl_swap[c] = Ep.cylinders[std::size_t(P.same_direction ? 1 - s : s)];
    }
    for(std::size_t c = 0; c < fs.cylinders.size(); ++c)
      if(cyl_swap[cyl_swap[c]] != c) return failure("the cylinders are not swapped consistently by the sheet swap");
    return Step_outcome();
  }

  // ------------------------------------------------------------------ (2) quantisation
  // The class of an edge under the swap: its smallest index; the unit of change; minimum.
  std::size_t edge_class(std::size_t e) const { return corner ? (std::min)(e, prof[e].partner) : e; }
  long unit(std::size_t e) const { return corner && prof[e].kind == 1 ? 2 : 1; }
  long minimum_columns(std::size_t e) const
  {
    // a closed loop, or an edge whose ends are one vertex, needs 3 columns (4 if even)
    const auto& E = fs.critical_edges[e];
    const bool loop = E.closed || zuf.find(std::size_t(prof[e].start_zero)) == zuf.find(std::size_t(prof[e].end_zero));
    const long u = unit(e);
    if(loop) return u == 2 ? 4 : 3;
    return u;
  }
  void set_class(std::size_t e, long value)
  {
    m[e] = value;
    if(corner) m[prof[e].partner] = value;
  }

  // ------------------------------------------------------------------ (1b) sizes
  // With a sizing field `s`, or local steps for a uniform `s = h` (user manual, "Size Control"),
  // each cylinder gets its own flat step
  // `d = sqrt(H L / N)`, `N` the integral of `1 / s^2` over it (height `H`, circumference `L`): its
  // `H L / d^2` quads are the number the field asks for there, as the uniform step
  // `delta = h sqrt(A_flat / A)` gives the whole surface `A / h^2` quads. A critical edge's columns are
  // shared by both of its sides (consistent_column_densities()); two swapped cylinders or edges
  // get the mean of both, as their heights and lengths do.
  Step_outcome measure_sizes()
  {
    if(opt.face_size.empty() && !opt.local_steps) return Step_outcome();
    if(opt.face_size.empty()) opt.face_size.assign(R.number_of_faces(), nums->target_edge_length); // h everywhere
    const std::size_t nf = R.number_of_faces(), nc = fs.cylinders.size();
    if(opt.face_size.size() != nf) return failure("the sizing field was not evaluated on the refined mesh");
    std::vector<double> wanted(nf, 0.); // quads wanted in each face: its area / s^2
    double expected = 0, area = 0;
    for(Face f : faces(R)) {
      const Halfedge h = halfedge(f, R);
      const double a = triangle_area(R.point(source(h, R)), R.point(target(h, R)), R.point(target(next(h, R), R)));
      const double s = opt.face_size[std::size_t(f)];
      wanted[std::size_t(f)] = a / (s * s);
      area += a;
      expected += wanted[std::size_t(f)];
    }
    if(corner) { area *= 0.5; expected *= 0.5; } // the input's half of the cover
    if(!(expected > 0) || !std::isfinite(expected)) return failure("the sizing field gives no quad count");
    // number_of_quads scales the field by one factor
    const double k = opt.number_of_quads > 0 ? opt.number_of_quads / expected : 1.;
    // the uniform size with the same number of quads, reported as the target edge length
    const double h = std::sqrt(area / (k * expected));
    nums->target_edge_length = h;
    delta = h * std::sqrt(nums->flat_area / nums->surface_area);
    nums->delta = delta;
    cylinder_step.assign(nc, delta);
    for(std::size_t c = 0; c < nc; ++c) {
      const auto& C = fs.cylinders[c];
      double N = 0;
      for(Face f : C.faces) N += k * wanted[std::size_t(f)];
      if(N > 0) cylinder_step[c] = std::sqrt(C.height() * C.circumference / N);
    }
    consistent_column_densities();
    return Step_outcome();
  }
  // The columns per unit of flat length of each critical edge: the mean of the densities `1 / d`
  // its two cylinders ask for, then moved as little as possible (least squares weighted by the
  // flat lengths) so that every bridge gets as many columns on its lower side as on its upper side
  // before rounding, as one step for all gives by construction; without that the rounding's
  // balancing has to move counts by many units (on a dumbbell-shaped cover it made inverted quads).
  void consistent_column_densities()
  {
    const std::size_t ne = prof.size(), nc = fs.cylinders.size();
    auto wanted = [&](std::size_t k) {
      const auto& E = fs.critical_edges[k];
      return 0.5 * (1 / row_step(E.cylinders[0]) + 1 / row_step(E.cylinders[1]));
    };
    Eigen::VectorXd rho(ne), w(ne);
    for(std::size_t e = 0; e < ne; ++e) {
      rho[Eigen::Index(e)] = corner ? 0.5 * (wanted(e) + wanted(prof[e].partner)) : wanted(e);
      w[Eigen::Index(e)] = (std::max)(corner ? 0.5 * (prof[e].length + prof[prof[e].partner].length) : prof[e].length, 1e-300);
    }
    std::vector<std::size_t> bridges;
    for(std::size_t c = 0; c < nc; ++c)
      if(!fs.cylinders[c].upper_edges.empty()) bridges.push_back(c);
    if(!bridges.empty()) {
      // A rho = 0: per bridge, the flat length times density of its lower side minus its upper side
      Eigen::MatrixXd A = Eigen::MatrixXd::Zero(Eigen::Index(bridges.size()), Eigen::Index(ne));
      for(std::size_t i = 0; i < bridges.size(); ++i) {
        const auto& C = fs.cylinders[bridges[i]];
        for(std::size_t e : C.lower_edges) A(Eigen::Index(i), Eigen::Index(e)) += w[Eigen::Index(e)];
        for(std::size_t e : C.upper_edges) A(Eigen::Index(i), Eigen::Index(e)) -= w[Eigen::Index(e)];
      }
      // min sum w (rho - rho0)^2 subject to A rho = 0: rho = rho0 - W^-1 A^T lambda
      const Eigen::MatrixXd AWi = A * w.cwiseInverse().asDiagonal();
      const Eigen::VectorXd lambda = (AWi * A.transpose()).completeOrthogonalDecomposition().solve(A * rho);
      const Eigen::VectorXd moved = rho - AWi.transpose() * lambda;
      for(std::size_t e = 0; e < ne; ++e) // never below a fifth of what the cylinders ask for
        rho[Eigen::Index(e)] = (std::max)(moved[Eigen::Index(e)], 0.2 * rho[Eigen::Index(e)]);
    }
    column_density.assign(rho.data(), rho.data() + ne);
  }
  // The flat step of a cylinder's rows and of an edge's columns: `delta`, or with a sizing field
  // the steps measured above.
  double row_step(std::size_t c) const
  {
    if(cylinder_step.empty()) return delta;
    return corner ? 0.5 * (cylinder_step[c] + cylinder_step[cyl_swap[c]]) : cylinder_step[c];
  }
  double column_step(std::size_t e) const { return column_density.empty() ? delta : 1 / column_density[e]; }
  static double triangle_area(const Point_3& a, const Point_3& b, const Point_3& c)
  {
    const double ux = CGAL::to_double(b.x() - a.x()), uy = CGAL::to_double(b.y() - a.y()), uz = CGAL::to_double(b.z() - a.z());
    const double vx = CGAL::to_double(c.x() - a.x()), vy = CGAL::to_double(c.y() - a.y()), vz = CGAL::to_double(c.z() - a.z());
    const double x = uy * vz - uz * vy, y = uz * vx - ux * vz, z = ux * vy - uy * vx;
    return 0.5 * std::sqrt(x * x + y * y + z * z);
  }
  Step_outcome quantize()
  {
    const std::size_t ne = prof.size(), nc = fs.cylinders.size();
    // rows
    rows.assign(nc, 1);
    for(std::size_t c = 0; c < nc; ++c) {
      double H = fs.cylinders[c].height();
      if(corner) H = 0.5 * (H + fs.cylinders[cyl_swap[c]].height());
      const double d = row_step(c);
      rows[c] = std::size_t((std::max)(1., std::floor(H / d + 0.5)));
      // a bridge much thinner than a row: its two sides become one row of vertices (a boundary
      // cylinder keeps a row, its upper side being the surface's boundary)
      if(!fs.cylinders[c].upper_edges.empty() && H < opt.layer_merge_threshold * d) {
        rows[c] = 0;
        ++nums->merged_layers;
      }
    }
    // columns, merges
    m.assign(ne, 1);
    std::vector<double> raw(ne, 0.);
    zuf.reset(fs.zeros.size());
    for(std::size_t e = 0; e < ne; ++e) {
      if(edge_class(e) != e) continue;
      double l = prof[e].length;
      if(corner) l = 0.5 * (l + prof[prof[e].partner].length);
      const double d = column_step(e);
      raw[e] = raw[prof[e].partner] = l / d;
      const long u = unit(e);
      long v = u * long(std::floor(l / (u * d) + 0.5));
      if(!fs.critical_edges[e].closed && prof[e].start_zero != prof[e].end_zero && l < opt.merge_threshold * d) {
        v = 0;
        zuf.unite(std::size_t(prof[e].start_zero), std::size_t(prof[e].end_zero));
        if(corner) zuf.unite(std::size_t(prof[prof[e].partner].start_zero), std::size_t(prof[prof[e].partner].end_zero));
      }
      else v = (std::max)(v, u);
      set_class(e, v);
    }
    // every non-merged edge: at least its minimum (after the merges are known)
    for(std::size_t e = 0; e < ne; ++e)
      if(edge_class(e) == e && m[e] != 0) set_class(e, (std::max)(m[e], minimum_columns(e)));
    // closed loops of the plain method: the phase of the nodes is free, and the count may move by one
    loop_phase.assign(ne, 0.);
    for(std::size_t e = 0; e < ne; ++e)
      if(!corner && fs.critical_edges[e].closed) choose_loop_columns(e, raw[e]);
    // an edge with both ends merged into one vertex by other merges keeps >= 3 columns, even if short
    for(std::size_t e = 0; e < ne; ++e)
      if(edge_class(e) == e && m[e] == 0 && zuf.find(std::size_t(prof[e].start_zero)) != zuf.find(std::size_t(prof[e].end_zero)))
        return failure("internal error: a merged edge joins two clusters");
    // no two one-column edges between the same pair of clusters (they would be one quad edge)
    for(bool changed = true; changed;) {
      changed = false;
      for(std::size_t e = 0; e < ne && !changed; ++e) {
        if(m[e] != 1 || fs.critical_edges[e].closed) continue;
        const std::size_t a = zuf.find(std::size_t(prof[e].start_zero)), b = zuf.find(std::size_t(prof[e].end_zero));
        for(std::size_t f = e + 1; f < ne && !changed; ++f) {
          if(m[f] != 1 || fs.critical_edges[f].closed) continue;
          const std::size_t c = zuf.find(std::size_t(prof[f].start_zero)), d = zuf.find(std::size_t(prof[f].end_zero));
          if((a == c && b == d) || (a == d && b == c)) {
            const std::size_t bump = raw[e] - 1 >= raw[f] - 1 ? e : f;
            set_class(bump, 2);
            ++nums->adjusted_edges;
            changed = true;
          }
        }
      }
    }
    // bridges: equal column totals on both sides
    const Step_outcome balanced = balance_bridges(raw);
    if(!balanced.ok()) return balanced;
    for(std::size_t z = 0; z < fs.zeros.size(); ++z)
      if(zuf.find(z) != z) ++nums->merged_zeros;
    for(std::size_t e = 0; e < ne; ++e) nums->merged_edges += (m[e] == 0);
    nums->rows = rows;
    nums->columns.assign(m.begin(), m.end());
    return Step_outcome();
  }

  // The nodes of a closed loop are straight-line (chordal) quad edges on the surface. On a thin
  // part (a blade's trailing edge) a node pair straddling the sharp fold has a chord much shorter
  // than its arc and makes needle quads along the whole loop's columns; a node on the fold avoids
  // it. Score of (M nodes, phase): the smallest chord / arc ratio of consecutive nodes.
  // `s`: the surface arc length along the polyline at each of its points.
  double loop_chord_score(std::size_t e, const std::vector<double>& s, long M, double phase) const
  {
    const Edge_profile& P = prof[e];
    std::vector<Point_3> q(static_cast<std::size_t>(M));
    std::vector<double> a(static_cast<std::size_t>(M));
    std::size_t i = 0;
    for(long k = 0; k < M; ++k) { // U increasing: one sweep along the polyline
      const double U = phase + double(k) / double(M);
      while(i + 1 < P.nh && P.u[i + 1] < U) ++i;
      const double du = P.u[i + 1] - P.u[i];
      const double t = du > 0 ? (std::min)(1., (std::max)(0., (U - P.u[i]) / du)) : 0.5;
      q[std::size_t(k)] = lerp(P.pts[i], P.pts[i + 1], t);
      a[std::size_t(k)] = s[i] + t * (s[i + 1] - s[i]);
    }
    double worst = 1;
    for(long k = 0; k < M; ++k) {
      const std::size_t j = std::size_t((k + 1) % M);
      const double arc = j == 0 ? s[P.nh] - a[std::size_t(k)] + a[0] : a[j] - a[std::size_t(k)];
      if(arc > 0) worst = (std::min)(worst, std::sqrt(sqdist(q[std::size_t(k)], q[j])) / arc);
    }
    return worst;
  }

  // Count and phase of a closed loop: among the rounded count and its two neighbours (at least the
  // minimum), and 32 phases each, the best chord score minus 0.5 x the relative rounding error.
  void choose_loop_columns(std::size_t e, double raw_columns)
  {
    const Edge_profile& P = prof[e];
    std::vector<double> s(P.nh + 1, 0.);
    for(std::size_t i = 0; i < P.nh; ++i) s[i + 1] = s[i] + std::sqrt(sqdist(P.pts[i], P.pts[i + 1]));
    const long lo = (std::max)(minimum_columns(e), m[e] - 1);
    double best = -std::numeric_limits<double>::infinity();
    long best_m = m[e];
    double best_phase = 0;
    for(long M = lo; M <= m[e] + 1; ++M) {
      const double penalty = 0.5 * std::abs(double(M) - raw_columns) / (std::max)(raw_columns, 1.);
      for(int k = 0; k < 32; ++k) {
        const double phase = double(k) / (32. * double(M));
        const double score = loop_chord_score(e, s, M, phase) - penalty;
        if(score > best + 1e-12) { best = score; best_m = M; best_phase = phase; }
      }
    }
    if(best_m != m[e]) ++nums->adjusted_edges;
    m[e] = best_m;
    loop_phase[e] = best_phase;
  }

  long side_total(const std::vector<std::size_t>& side) const
  {
    long t = 0;
    for(std::size_t e : side) t += m[e];
    return t;
  }

  Step_outcome balance_bridges(const std::vector<double>& raw)
  {
    const std::size_t nc = fs.cylinders.size();
    auto imbalance = [&](std::size_t c) -> long {
      const auto& C = fs.cylinders[c];
      if(C.upper_edges.empty()) return 0;
      return side_total(C.lower_edges) - side_total(C.upper_edges);
    };
    for(int iter = 0; iter < 100000; ++iter) {
      std::size_t c = nc;
      for(std::size_t k = 0; k < nc && c == nc; ++k)
        if(imbalance(k) != 0) c = k;
      if(c == nc) return Step_outcome();
      const long D = imbalance(c);
      const auto& C = fs.cylinders[c];
      // candidate changes: one class, by one unit up or down
      double best_cost = std::numeric_limits<double>::infinity();
      std::size_t best_e = 0;
      long best_value = 0;
      std::vector<std::size_t> cand(C.lower_edges);
      cand.insert(cand.end(), C.upper_edges.begin(), C.upper_edges.end());
      std::sort(cand.begin(), cand.end());
      cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
      for(std::size_t e0 : cand) {
        const std::size_t e = edge_class(e0);
        if(m[e] == 0) continue; // a merge stays a merge
        for(int sign = -1; sign <= 1; sign += 2) {
          const long v = m[e] + sign * unit(e);
          if(v < minimum_columns(e)) continue;
          const long old = m[e];
          set_class(e, v);
          const long Dn = imbalance(c);
          long others = 0;
          for(std::size_t k = 0; k < nc; ++k) others += std::abs(imbalance(k));
          set_class(e, old);
          if(std::abs(Dn) >= std::abs(D)) continue;
          // cost: the growth of the rounding error, plus the imbalance left anywhere
          const double cost = std::abs(double(v) - raw[e]) - std::abs(double(old) - raw[e]) + 10. * double(others);
          if(cost < best_cost) { best_cost = cost; best_e = e; best_value = v; }
        }
      }
      if(!(best_cost < std::numeric_limits<double>::infinity())) {
        std::ostringstream s;
        s << "the column counts of cylinder " << c << " (critical edges on both sides) cannot be balanced";
        return failure(s.str());
      }
      set_class(best_e, best_value);
      ++nums->adjusted_edges;
    }
    return failure("the column counts of the bridges could not be balanced");
  }

  // ------------------------------------------------------------------ (3) construction
  // The point of edge e at normalised flat length U in [0, 1], its g on both sides and its
  // position along the polyline (index + fraction).
  void point_at(std::size_t e, double U, Point_3& p, double g[2], double& pos) const
  {
    const Edge_profile& P = prof[e];
    std::size_t i = 0;
    while(i + 1 < P.nh && P.u[i + 1] < U) ++i;
    const double du = P.u[i + 1] - P.u[i];
    const double s = du > 0 ? (std::min)(1., (std::max)(0., (U - P.u[i]) / du)) : 0.5;
    p = lerp(P.pts[i], P.pts[i + 1], s);
    for(int k = 0; k < 2; ++k) g[k] = P.G[std::size_t(k)][i] + s * (P.G[std::size_t(k)][i + 1] - P.G[std::size_t(k)][i]);
    pos = double(i) + s;
  }

  // The nodes of the critical graph: the clusters of zeros first, as the edges end at them.
  void build_critical_nodes()
  {
    build_zero_nodes();
    build_edge_nodes();
  }

  // Clusters of zeros: one node each.
  void build_zero_nodes()
  {
    const std::size_t nz = fs.zeros.size();
    cluster_node.assign(nz, std::size_t(-1));
    std::vector<std::vector<std::size_t> > members(nz);
    for(std::size_t z = 0; z < nz; ++z) members[zuf.find(z)].push_back(z);
    for(std::size_t r = 0; r < nz; ++r) {
      if(members[r].empty()) continue;
      Point_3 p = fs.zeros[r].point;
      bool fixed = corner && vfixed[std::size_t(fs.zeros[r].vertex)];
      if(members[r].size() > 1) {
        // candidates: the zeros and the middles of the merged edges; a fixed point if there is one,
        // else the candidate nearest to the centroid of the zeros
        double cx = 0, cy = 0, cz = 0;
        for(std::size_t z : members[r]) {
          cx += CGAL::to_double(fs.zeros[z].point.x());
          cy += CGAL::to_double(fs.zeros[z].point.y());
          cz += CGAL::to_double(fs.zeros[z].point.z());
        }
        const double n = double(members[r].size());
        const Point_3 centroid(cx / n, cy / n, cz / n);
        std::vector<std::pair<Point_3, bool> > cand;
        for(std::size_t z : members[r]) cand.emplace_back(fs.zeros[z].point, corner && vfixed[std::size_t(fs.zeros[z].vertex)]);
        for(std::size_t e = 0; e < prof.size(); ++e) {
          if(m[e] != 0 || zuf.find(std::size_t(prof[e].start_zero)) != r) continue;
          if(corner && prof[e].kind == 1) cand.emplace_back(prof[e].pts[prof[e].fixed_index], true);
          else {
            Point_3 q; double g[2]; double pos;
            point_at(e, 0.5, q, g, pos);
            cand.emplace_back(q, corner && prof[e].kind == 2);
          }
        }
        double best = std::numeric_limits<double>::infinity();
        for(const auto& c : cand) {
          const double d = sqdist(c.first, centroid) - (c.second ? 1e300 : 0.);
          if(d < best) { best = d; p = c.first; fixed = c.second; }
        }
      }
      // a zero of the cover on the fixed set and on D's boundary is an input corner (concave)
      const bool corner_zero = fixed && is_border(fs.zeros[r].vertex, R);
      const std::size_t id = add_node(p, fixed, corner_zero ? QX_CORNER : QX_ZERO);
      for(std::size_t z : members[r]) cluster_node[z] = id;
    }
  }

  // The points on the critical edges, in polyline order.
  void build_edge_nodes()
  {
    edge_nodes.assign(prof.size(), std::vector<std::size_t>());
    for(int s = 0; s < 2; ++s) edge_node_g[std::size_t(s)].assign(prof.size(), std::vector<double>());
    struct Entry { double pos; std::size_t node; double g0, g1; };
    for(std::size_t e = 0; e < prof.size(); ++e) {
      const Edge_profile& P = prof[e];
      const bool closed = fs.critical_edges[e].closed;
      const long M = m[e];
      std::vector<Entry> en;
      auto add_at = [&](double U, bool fixed) {
        Point_3 p; double g[2]; double pos;
        point_at(e, U, p, g, pos);
        en.push_back(Entry{pos, add_node(p, fixed, fixed ? QX_BOUNDARY : QX_REGULAR), g[0], g[1]});
      };
      auto add_vertex_node = [&](std::size_t i, bool fixed) {
        en.push_back(Entry{double(i), add_node(P.pts[i], fixed, fixed ? QX_BOUNDARY : QX_REGULAR), P.G[0][i], P.G[1][i]});
      };
      if(!closed) en.push_back(Entry{0., cluster_node[std::size_t(P.start_zero)], P.G[0][0], P.G[1][0]});
      if(M > 0) {
        if(corner && P.kind == 1 && !closed) {
          // M/2 columns on each side of the fixed vertex, which is a node
          const long half = M / 2;
          const double uf = P.u[P.fixed_index];
          for(long k = 1; k < M; ++k) {
            if(k == half) add_vertex_node(P.fixed_index, true);
            else if(k < half) add_at(uf * double(k) / double(half), false);
            else add_at(uf + (1 - uf) * double(k - half) / double(M - half), false);
          }
        }
        else if(corner && P.kind == 1 && closed) {
          // a loop crossed twice: M/2 columns on each arc between the two fixed vertices
          const long half = M / 2;
          const double u1 = P.u[P.fixed_index], u2 = P.u[P.fixed_index2];
          add_vertex_node(P.fixed_index, true);
          add_vertex_node(P.fixed_index2, true);
          for(long k = 1; k < half; ++k) add_at(u1 + (u2 - u1) * double(k) / double(half), false);
          for(long k = 1; k < half; ++k) {
            double U = u2 + (1 - u2 + u1) * double(k) / double(half);
            if(U >= 1) U -= 1;
            add_at(U, false);
          }
        }
        else
          for(long k = closed ? 0 : 1; k < M; ++k) {
            // the phase was chosen for the count before the bridges' balance: wrap
            const double U = loop_phase[e] + double(k) / double(M);
            add_at(U < 1 ? U : U - 1, corner && P.kind == 2);
          }
      }
      if(!closed) en.push_back(Entry{double(P.nh), cluster_node[std::size_t(P.end_zero)], P.G[0][P.nh], P.G[1][P.nh]});
      std::stable_sort(en.begin(), en.end(), [](const Entry& a, const Entry& b) { return a.pos < b.pos; });
      for(const Entry& x : en) {
        edge_nodes[e].push_back(x.node);
        edge_node_g[0][e].push_back(x.g0);
        edge_node_g[1][e].push_back(x.g1);
      }
    }
  }

  // A side of a cylinder as a cyclic row of nodes with increasing g (one branch, unwrapped).
  struct Row
  {
    std::vector<std::size_t> nodes;
    std::vector<double> g;
    double period = 0;
  };

  Step_outcome make_row(std::size_t c, bool lower, Row& row)
  {
    const auto& C = fs.cylinders[c];
    const std::vector<std::size_t>& side = lower ? C.lower_edges : C.upper_edges;
    const double P = circumference(c);
    row.period = P;
    // per edge: forward (+g along the polyline) iff (lower and left) or (upper and right)
    struct Item { std::size_t e; int s; bool fwd; double g0, g1; long v0, v1; };
    std::vector<Item> items;
    for(std::size_t e : side) {
      Item it;
      it.e = e;
      it.s = side_of(e, c);
      it.fwd = lower ? (it.s == 0) : (it.s == 1);
      const auto& G = prof[e].G[std::size_t(it.s)];
      it.g0 = it.fwd ? G.front() : G.back();
      it.g1 = it.fwd ? G.back() : G.front();
      const Vertex a = prof[e].vs.front(), b = prof[e].vs.back();
      it.v0 = long(std::size_t(it.fwd ? a : b));
      it.v1 = long(std::size_t(it.fwd ? b : a));
      items.push_back(it);
    }
    for(const Item& it : items) // a merged edge has no node, its noise does not matter
      if(m[it.e] > 0 && it.g1 - it.g0 < -1e-6 * P) {
        std::ostringstream s;
        s << "the conjugate decreases along critical edge " << it.e << " seen from cylinder " << c
          << " (natural coordinate not orientation-preserving)";
        return failure(s.str());
      }
    if(items.size() == 1 && fs.critical_edges[items[0].e].closed) {
      // entries in polyline order, g monotone along them (one branch of the unwrapped profile)
      const Item& it = items[0];
      const auto& N = edge_nodes[it.e];
      const auto& NG = edge_node_g[std::size_t(it.s)][it.e];
      const std::size_t M = N.size();
      for(std::size_t k = 0; k < M; ++k) {
        const std::size_t j = it.fwd ? k : M - 1 - k;
        row.nodes.push_back(N[j]);
        row.g.push_back(NG[j]);
      }
      const double shift = modp(row.g[0], P) - row.g[0];
      for(double& g : row.g) g += shift;
      return Step_outcome();
    }
    for(const Item& it : items)
      if(fs.critical_edges[it.e].closed) return failure("a cylinder side mixes a closed critical loop with other critical edges");
    std::vector<char> used(items.size(), 0);
    std::size_t cur = 0;
    for(std::size_t k = 1; k < items.size(); ++k)
      if(modp(items[k].g0, P) < modp(items[cur].g0, P)) cur = k;
    double gcur = modp(items[cur].g0, P);
    const double gstart = gcur;
    const long vstart = items[cur].v0;
    for(std::size_t count = 0; count < items.size(); ++count) {
      const Item& it = items[cur];
      used[cur] = 1;
      const double offset = gcur - it.g0;
      const auto& N = edge_nodes[it.e];
      const auto& NG = edge_node_g[std::size_t(it.s)][it.e];
      const std::size_t n = N.size(); // m + 1
      for(std::size_t k = 0; k + 1 < n; ++k) {
        const std::size_t j = it.fwd ? k : n - 1 - k;
        row.nodes.push_back(N[j]);
        row.g.push_back(NG[j] + offset);
      }
      gcur = it.g1 + offset;
      // next: an unused edge starting at this end vertex, the nearest in g
      if(count + 1 == items.size()) {
        if(it.v1 != vstart) return failure("the critical edges of a cylinder side do not form a closed chain");
        break;
      }
      std::size_t next = items.size();
      double bd = std::numeric_limits<double>::infinity();
      for(std::size_t k = 0; k < items.size(); ++k) {
        if(used[k] || items[k].v0 != it.v1) continue;
        const double d = std::abs(wrap(items[k].g0 - gcur, P));
        if(d < bd) { bd = d; next = k; }
      }
      if(next == items.size()) return failure("the critical edges of a cylinder side do not form a closed chain");
      cur = next;
    }
    nums->max_closure_error = (std::max)(nums->max_closure_error, std::abs(gcur - gstart - P) / P);
    // merged edges contribute no node: consecutive equal nodes collapse
    Row r2;
    r2.period = P;
    for(std::size_t k = 0; k < row.nodes.size(); ++k) {
      const std::size_t prevk = (k + row.nodes.size() - 1) % row.nodes.size();
      if(row.nodes.size() > 1 && row.nodes[k] == row.nodes[prevk]) {
        // keep the first occurrence in cyclic order: skip this one
        if(k != 0) continue;
      }
      r2.nodes.push_back(row.nodes[k]);
      r2.g.push_back(row.g[k]);
    }
    // the first entry might duplicate the last one (a merged edge at the end of the chain)
    while(r2.nodes.size() > 1 && r2.nodes.back() == r2.nodes.front()) { r2.nodes.pop_back(); r2.g.pop_back(); }
    row = r2;
    return Step_outcome();
  }

  // Glued polyline inside an invariant cylinder: the refined edges with both faces in it and on
  // different sheets, with (g, f) at their ends.
  struct Glued_piece { Point_3 a, b; Complex za, zb; };
  std::vector<std::vector<Glued_piece> > glued_pieces;

  void collect_glued_pieces()
  {
    glued_pieces.assign(fs.cylinders.size(), std::vector<Glued_piece>());
    if(!corner) return;
    for(auto e : edges(R)) {
      if(is_border(e, R)) continue;
      const Halfedge h = halfedge(e, R), o = opposite(h, R);
      const std::size_t f = std::size_t(face(h, R)), g = std::size_t(face(o, R));
      if(fs.face_cylinder[f] != fs.face_cylinder[g] || rface_sheet[f] == rface_sheet[g]) continue;
      Glued_piece p;
      p.a = R.point(source(h, R));
      p.b = R.point(target(h, R));
      p.za = zeta_at(prev(h, R));
      p.zb = zeta_at(h);
      glued_pieces[fs.face_cylinder[f]].push_back(p);
    }
  }

  // `true` iff a glued polyline of cylinder c passes through p (a reflex corner is a fixed point
  // of the swap, but its columns run along a glued segment only in the cylinder above it)
  bool touches_glued(std::size_t c, const Point_3& p) const
  {
    const double tol2 = 1e-18 * diag * diag;
    for(const Glued_piece& q : glued_pieces[c])
      if(sqdist(q.a, p) <= tol2 || sqdist(q.b, p) <= tol2) return true;
    return false;
  }

  // The point of the glued polyline of cylinder c at height f nearest (in g) to g0.
  bool glued_point(std::size_t c, double g0, double f, Point_3& p) const
  {
    const double P = circumference(c), H = fs.cylinders[c].height();
    double best = std::numeric_limits<double>::infinity();
    for(const Glued_piece& q : glued_pieces[c]) {
      const double fa = q.za.imag(), fb = q.zb.imag();
      const double lo = (std::min)(fa, fb), hi = (std::max)(fa, fb);
      if(f < lo - 1e-12 * H || f > hi + 1e-12 * H) continue;
      const double t = hi - lo > 0 ? (std::min)(1., (std::max)(0., (f - fa) / (fb - fa))) : 0.;
      const double g = q.za.real() + t * (q.zb.real() - q.za.real());
      const double d = std::abs(wrap(g - g0, P));
      if(d < best) { best = d; p = lerp(q.a, q.b, t); }
    }
    return best < 0.25 * P;
  }

  // The boundary side of each cylinder: its refined border edges with (g, f) at their ends.
  std::vector<std::vector<Glued_piece> > boundary_pieces;

  void collect_boundary_pieces()
  {
    boundary_pieces.assign(fs.cylinders.size(), std::vector<Glued_piece>());
    for(Halfedge h : halfedges(R)) {
      if(is_border(h, R) || !is_border(opposite(h, R), R)) continue;
      // a pinned boundary is a critical side of its cylinder, not its boundary side
      if(std::size_t(edge(h, R)) < fs.edge_is_critical.size() && fs.edge_is_critical[std::size_t(edge(h, R))]) continue;
      Glued_piece p;
      p.a = R.point(source(h, R));
      p.b = R.point(target(h, R));
      p.za = zeta_at(prev(h, R));
      p.zb = zeta_at(h);
      boundary_pieces[fs.face_cylinder[std::size_t(face(h, R))]].push_back(p);
    }
  }

  // The point of the boundary side of cylinder c with conjugate g (modulo the period). The
  // triangles of a boundary corner have their three vertices on the boundary, hence no area in
  // the flattening: boundary points are located on the boundary polyline itself.
  bool boundary_point(std::size_t c, double g, Point_3& p) const
  {
    const double P = circumference(c);
    double best = std::numeric_limits<double>::infinity();
    for(const Glued_piece& q : boundary_pieces[c]) {
      const double ga = q.za.real(), gb = q.zb.real();
      const double lo = (std::min)(ga, gb), hi = (std::max)(ga, gb);
      for(int k = -2; k <= 2; ++k) {
        const double x = g + k * P;
        const double d = x < lo ? lo - x : (x > hi ? x - hi : 0.);
        if(d < best) {
          best = d;
          const double t = hi - lo > 0 ? (std::min)(1., (std::max)(0., (x - ga) / (gb - ga))) : 0.5;
          p = lerp(q.a, q.b, t);
        }
      }
    }
    return best < 0.25 * P;
  }


  bool locate(const Cylinder_locator& L, std::size_t c, double g, double f, Point_3& p, int* sheet = nullptr)
  {
    std::size_t t;
    std::array<double, 3> b;
    double q = 0;
    if(!L.locate(g, f, t, b, &q)) { ++nums->unlocated_points; return false; }
    if(q < -1e-6) { ++nums->unlocated_points; nums->worst_location = (std::min)(nums->worst_location, q); }
    const Face fr = fs.cylinders[c].faces[t];
    double x = 0, y = 0, z = 0;
    int k = 0;
    for(Halfedge h : halfedges_around_face(halfedge(fr, R), R)) {
      const Point_3& v = R.point(target(h, R));
      x += b[std::size_t(k)] * CGAL::to_double(v.x());
      y += b[std::size_t(k)] * CGAL::to_double(v.y());
      z += b[std::size_t(k)] * CGAL::to_double(v.z());
      ++k;
    }
    p = Point_3(x, y, z);
    if(sheet != nullptr) *sheet = corner ? rface_sheet[std::size_t(fr)] : -1;
    return true;
  }

  // Identifies the nodes of the merged layers (transitively: adjacent thin layers collapse
  // together) and renumbers the quads; `false` if the result is not a manifold quad soup.
  bool merge_layers()
  {
    Indexed_union_find uf(nodes.size()); // a merged node takes the data of its smallest member
    for(const Layer_merge& lm : layer_merges) uf.unite(lm.a, lm.b);
    auto rank = [](unsigned char k) { return k == QX_CORNER ? 3 : k == QX_ZERO ? 2 : k == QX_BOUNDARY ? 1 : 0; };
    std::vector<std::size_t> id(nodes.size(), std::size_t(-1));
    std::vector<Node> merged;
    for(std::size_t i = 0; i < nodes.size(); ++i) {
      const std::size_t r = uf.find(i);
      if(id[r] == std::size_t(-1)) { id[r] = merged.size(); merged.push_back(nodes[r]); }
      Node& m = merged[id[r]];
      m.fixed = m.fixed || nodes[i].fixed;
      if(rank(nodes[i].kind) > rank(m.kind)) m.kind = nodes[i].kind;
    }
    std::vector<char> placed(merged.size(), 0);
    for(const Layer_merge& lm : layer_merges) {
      const std::size_t k = id[uf.find(lm.a)];
      if(!placed[k]) { merged[k].p = lm.p; placed[k] = 1; }
    }
    for(auto& q : out->quads)
      for(std::size_t& v : q) v = id[uf.find(v)];
    nodes.swap(merged);
    for(const auto& q : out->quads)
      for(int i = 0; i < 4; ++i)
        for(int k = i + 1; k < 4; ++k)
          if(q[std::size_t(i)] == q[std::size_t(k)]) return false;
    return CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(out->quads);
  }

  // The columns of a cylinder: its lower row, the upper end of each column (g, and on a bridge
  // the node of the upper row) and whether the column runs along a glued polyline.
  struct Columns
  {
    Row low;
    std::vector<double> gup;
    std::vector<std::size_t> upnodes;
    std::vector<char> glued;
    bool bridge = false;
  };

  // The upper row of a bridge cylinder c, shifted by the twist onto the lower row.
  Step_outcome match_upper_row(std::size_t c, bool invariant, Columns& col)
  {
    const double P = circumference(c);
    const Row& low = col.low;
    const std::size_t M = low.nodes.size();
    Row up;
    Step_outcome err = make_row(c, false, up);
    if(!err.ok()) return err;
    if(up.nodes.size() != M) {
      std::ostringstream s;
      s << "cylinder " << c << " has " << M << " columns below and " << up.nodes.size() << " above";
      return failure(s.str());
    }
    // the twist: shift k minimising the shear, fixed columns onto fixed columns if invariant
    long twist = 0;
    double best = std::numeric_limits<double>::infinity();
    for(std::size_t k = 0; k < M; ++k) {
      double cost = 0;
      bool admissible = true;
      for(std::size_t j = 0; j < M; ++j) {
        const std::size_t i = (j + k) % M;
        const double d = wrap(up.g[i] - low.g[j], P);
        cost += d * d;
        if(invariant && nodes[low.nodes[j]].fixed != nodes[up.nodes[i]].fixed) admissible = false;
      }
      if(!admissible) cost += 1e6 * P * P;
      if(cost < best) { best = cost; twist = long(k); }
    }
    for(std::size_t j = 0; j < M; ++j) {
      const std::size_t i = (j + std::size_t(twist)) % M;
      col.upnodes[j] = up.nodes[i];
      col.gup[j] = low.g[j] + wrap(up.g[i] - low.g[j], P);
    }
    nums->twists[c] = twist;
    return Step_outcome();
  }

  // Cylinder c has no upper row: its columns end on the boundary, where they are spread evenly
  // (in g) between the glued columns, or all around with the phase closest to the lower side.
  void spread_boundary_columns(std::size_t c, Columns& col) const
  {
    const double P = circumference(c);
    const Row& low = col.low;
    const std::size_t M = low.nodes.size();
    std::vector<double>& gup = col.gup;
    std::vector<std::size_t> anchors;
    for(std::size_t j = 0; j < M; ++j)
      if(col.glued[j]) anchors.push_back(j);
    if(anchors.empty()) {
      double phase = 0;
      for(std::size_t j = 0; j < M; ++j) phase += low.g[j] - double(j) * P / double(M);
      phase /= double(M);
      for(std::size_t j = 0; j < M; ++j) gup[j] = phase + double(j) * P / double(M);
    }
    else
      for(std::size_t a = 0; a < anchors.size(); ++a) {
        const std::size_t ja = anchors[a], jb = a + 1 < anchors.size() ? anchors[a + 1] : anchors[0] + M;
        const double ga = low.g[ja], gb = jb < M ? low.g[jb] : low.g[jb - M] + P;
        for(std::size_t i = ja; i < jb; ++i) {
          const double g = ga + (gb - ga) * double(i - ja) / double(jb - ja);
          gup[i % M] = i < M ? g : g - P;
        }
      }
  }

  // The columns of cylinder c, from its lower row to its upper row or its boundary.
  Step_outcome make_columns(std::size_t c, Columns& col)
  {
    const bool invariant = corner && cyl_swap[c] == c;
    nums->invariant_cylinders += invariant;
    Step_outcome err = make_row(c, true, col.low);
    if(!err.ok()) return err;
    const Row& low = col.low;
    const std::size_t M = low.nodes.size();
    if(M < 3) {
      std::ostringstream s;
      s << "cylinder " << c << " has " << M << " columns (at least 3 needed)";
      return failure(s.str());
    }
    col.bridge = !fs.cylinders[c].upper_edges.empty();
    col.gup.assign(M, 0.);
    col.upnodes.assign(M, 0);
    if(col.bridge) {
      err = match_upper_row(c, invariant, col);
      if(!err.ok()) return err;
    }
    col.glued.assign(M, 0);
    if(invariant)
      for(std::size_t j = 0; j < M; ++j)
        col.glued[j] = nodes[low.nodes[j]].fixed && (!col.bridge || nodes[col.upnodes[j]].fixed) &&
                       (nodes[low.nodes[j]].kind != QX_CORNER || touches_glued(c, nodes[low.nodes[j]].p));
    if(!col.bridge) spread_boundary_columns(c, col);
    return Step_outcome();
  }

  // A merged layer: lower column j is upper column j + twist, placed at mid-height.
  Step_outcome place_merged_layer(std::size_t c, const Cylinder_locator& L, const Columns& col)
  {
    const auto& C = fs.cylinders[c];
    const double f = C.t_min + 0.5 * C.height();
    for(std::size_t j = 0; j < col.low.nodes.size(); ++j) {
      const double g = 0.5 * (col.low.g[j] + col.gup[j]);
      Point_3 p;
      if(!(col.glued[j] && glued_point(c, g, f, p)) && !locate(L, c, g, f, p))
        return failure("a point of a merged layer could not be located in its cylinder");
      layer_merges.push_back(Layer_merge{col.low.nodes[j], col.upnodes[j], p});
    }
    return Step_outcome();
  }

  // The grid of cylinder c: grid[r][j] the node ids, gg[r][j] their g; rows 0 and n from the sides.
  Step_outcome place_grid(std::size_t c, const Cylinder_locator& L, const Columns& col,
                          std::vector<std::vector<std::size_t> >& grid, std::vector<std::vector<double> >& gg)
  {
    const auto& C = fs.cylinders[c];
    const Row& low = col.low;
    const std::vector<double>& gup = col.gup;
    const std::size_t M = low.nodes.size(), n = rows[c];
    grid.assign(n + 1, std::vector<std::size_t>(M));
    gg.assign(n + 1, std::vector<double>(M));
    for(std::size_t j = 0; j < M; ++j) { grid[0][j] = low.nodes[j]; gg[0][j] = low.g[j]; }
    const std::size_t last = col.bridge ? n : n + 1;
    for(std::size_t r = 1; r < last; ++r) {
      const double s = double(r) / double(n);
      const double f = r == n ? C.t_max : C.t_min + s * C.height();
      for(std::size_t j = 0; j < M; ++j) {
        const double g = (1 - s) * low.g[j] + s * gup[j];
        gg[r][j] = g;
        Point_3 p;
        bool fixed = false;
        if(col.glued[j] && glued_point(c, g, f, p)) { fixed = true; ++nums->glued_columns; }
        else if(r == n) {
          if(!boundary_point(c, g, p)) return failure("a boundary point could not be located on its cylinder's boundary");
        }
        else if(!locate(L, c, g, f, p)) return failure("a grid point could not be located in its cylinder");
        // on the input: a glued segment is boundary, its end on D's boundary a corner
        const unsigned char kind = fixed ? (r == n ? QX_CORNER : QX_BOUNDARY) : (r == n ? QX_BOUNDARY : QX_REGULAR);
        grid[r][j] = add_node(p, fixed, kind);
      }
    }
    if(col.bridge)
      for(std::size_t j = 0; j < M; ++j) { grid[n][j] = col.upnodes[j]; gg[n][j] = gup[j]; }
    return Step_outcome();
  }

  // The quads of cylinder c, counter-clockwise in (g, f), each with the sheet of its centre.
  Step_outcome add_quads(std::size_t c, const Cylinder_locator& L, const std::vector<std::vector<std::size_t> >& grid,
                         const std::vector<std::vector<double> >& gg)
  {
    const auto& C = fs.cylinders[c];
    const double P = circumference(c);
    const std::size_t M = grid[0].size(), n = rows[c];
    for(std::size_t r = 0; r < n; ++r)
      for(std::size_t j = 0; j < M; ++j) {
        const std::size_t j1 = (j + 1) % M;
        std::array<std::size_t, 4> q{{grid[r][j], grid[r][j1], grid[r + 1][j1], grid[r + 1][j]}};
        // the sheet of the quad's centre
        double g1a = gg[r][j1], g1b = gg[r + 1][j1];
        if(j1 == 0) { g1a += P; g1b += P; }
        const double gc = 0.25 * (gg[r][j] + g1a + g1b + gg[r + 1][j]);
        const double fc = C.t_min + (double(r) + 0.5) / double(n) * C.height();
        int sheet = -1;
        if(corner) {
          Point_3 dummy;
          if(!locate(L, c, gc, fc, dummy, &sheet)) return failure("a quad centre could not be located in its cylinder");
        }
        out->quads.push_back(q);
        out->quad_sheet.push_back(sheet);
        out->quad_cylinder.push_back(c);
      }
    return Step_outcome();
  }

  // The nodes and quads of cylinder c, or the identified nodes of a merged layer.
  Step_outcome build_cylinder(std::size_t c)
  {
    Columns col;
    Step_outcome err = make_columns(c, col);
    if(!err.ok()) return err;
    // the locator of the cylinder
    Cylinder_locator L;
    L.build(fs.cylinders[c].corner_zeta, circumference(c));
    const auto tp = std::chrono::steady_clock::now();
    if(rows[c] == 0) err = place_merged_layer(c, L, col);
    else {
      std::vector<std::vector<std::size_t> > grid;
      std::vector<std::vector<double> > gg;
      err = place_grid(c, L, col, grid, gg);
      if(err.ok()) err = add_quads(c, L, grid, gg);
    }
    if(!err.ok()) return err;
    nums->time_placement += seconds_since(tp);
    return Step_outcome();
  }

  Step_outcome build()
  {
    nodes.clear();
    layer_merges.clear();
    *out = Quad_extraction_soup<Point_3>();
    nums->glued_columns = nums->invariant_cylinders = 0;
    build_critical_nodes();
    collect_glued_pieces();
    collect_boundary_pieces();
    const std::size_t nc = fs.cylinders.size();
    nums->twists.assign(nc, 0);
    for(std::size_t c = 0; c < nc; ++c) {
      const Step_outcome err = build_cylinder(c);
      if(!err.ok()) return err;
    }
    if(!layer_merges.empty() && !merge_layers()) {
      layers_not_merged = true;
      return failure("merged layers make a non-manifold mesh");
    }
    out->points.reserve(nodes.size());
    for(const Node& v : nodes) {
      out->points.push_back(v.p);
      out->point_kind.push_back(v.kind);
    }
    return Step_outcome();
  }
};

} // namespace internal
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_INTERNAL_QUAD_EXTRACTION_BUILDER_H
