// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Test inputs generated in the tests: planar domains (regular grids and Delaunay-refined
// domains from CGAL's Mesh_2), their images on curved surfaces, and broken meshes.

#ifndef FQM_TEST_MESHES_H
#define FQM_TEST_MESHES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <boost/mpl/list.hpp>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <vector>

namespace fqm_test {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef K::Point_2 Point_2;
typedef CGAL::Surface_mesh<Point_3> Surface_mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef boost::mpl::list<Surface_mesh, Polyhedron> Mesh_types;

const double pi = 3.14159265358979323846;

struct Soup
{
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t> > faces;
};

// A w x h rectangle split into nx x ny squares, each cut along alternating diagonals so that
// no corner triangle has an obtuse angle at a corner.
inline Soup rectangle_grid(double w, double h, int nx, int ny)
{
  Soup s;
  for(int j = 0; j <= ny; ++j)
    for(int i = 0; i <= nx; ++i) s.points.emplace_back(w * i / nx, h * j / ny, 0);
  auto id = [nx](int i, int j) { return std::size_t(j * (nx + 1) + i); };
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i) {
      const std::size_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if((i + j) % 2 == 0) { s.faces.push_back({a, b, c}); s.faces.push_back({a, c, d}); }
      else { s.faces.push_back({a, b, d}); s.faces.push_back({b, c, d}); }
    }
  return s;
}

// A regular polygon approximating a circle, counter-clockwise.
inline std::vector<Point_2> circle(double cx, double cy, double r, int segments)
{
  std::vector<Point_2> c;
  for(int k = 0; k < segments; ++k)
    c.emplace_back(cx + r * std::cos(2 * pi * k / segments), cy + r * std::sin(2 * pi * k / segments));
  return c;
}

inline std::vector<Point_2> rectangle(double w, double h) { return {Point_2(0, 0), Point_2(w, 0), Point_2(w, h), Point_2(0, h)}; }

// A Delaunay-refined triangulation (CGAL Mesh_2) of the polygon `outer` minus the polygons
// `holes`, with edges at most about `size` long.
inline Soup planar_domain(const std::vector<Point_2>& outer, const std::vector<std::vector<Point_2> >& holes,
                          double size)
{
  typedef CGAL::Delaunay_mesh_vertex_base_2<K> Vb;
  typedef CGAL::Delaunay_mesh_face_base_2<K> Fb;
  typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
  typedef CGAL::Constrained_Delaunay_triangulation_2<K, Tds> CDT;
  typedef CGAL::Delaunay_mesh_size_criteria_2<CDT> Criteria;

  CDT cdt;
  auto insert_polygon = [&cdt](const std::vector<Point_2>& poly) {
    for(std::size_t i = 0; i < poly.size(); ++i)
      cdt.insert_constraint(poly[i], poly[(i + 1) % poly.size()]);
  };
  insert_polygon(outer);
  std::vector<Point_2> seeds;
  for(const auto& hole : holes) {
    insert_polygon(hole);
    double x = 0, y = 0;
    for(const auto& p : hole) { x += p.x(); y += p.y(); }
    seeds.emplace_back(x / hole.size(), y / hole.size()); // holes are convex here
  }
  CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), Criteria(0.125, size));

  Soup s;
  std::map<CDT::Vertex_handle, std::size_t> index;
  for(auto f : cdt.finite_face_handles()) {
    if(!f->is_in_domain()) continue;
    std::vector<std::size_t> tri;
    for(int k = 0; k < 3; ++k) {
      auto v = f->vertex(k);
      auto it = index.find(v);
      if(it == index.end()) {
        it = index.emplace(v, s.points.size()).first;
        s.points.emplace_back(v->point().x(), v->point().y(), 0);
      }
      tri.push_back(it->second);
    }
    s.faces.push_back(tri);
  }
  return s;
}

inline Soup l_shape(double size)
{
  return planar_domain({Point_2(0, 0), Point_2(2, 0), Point_2(2, 1), Point_2(1, 1), Point_2(1, 2), Point_2(0, 2)}, {}, size);
}

inline Soup disk(double r, int segments, double size) { return planar_domain(circle(0, 0, r, segments), {}, size); }

inline Soup annulus(double r1, double r2, int segments, double size)
{
  auto inner = circle(0, 0, r1, segments);
  return planar_domain(circle(0, 0, r2, segments), {inner}, size);
}

// Maps every point of the soup by f.
inline Soup mapped(Soup s, const std::function<Point_3(const Point_3&)>& f)
{
  for(auto& p : s.points) p = f(p);
  return s;
}

// Isometric-ish images of a planar domain on curved surfaces.
inline Point_3 on_cylinder(const Point_3& p, double R) { return Point_3(R * std::sin(p.x() / R), p.y(), R * (1 - std::cos(p.x() / R))); }
inline Point_3 on_saddle(const Point_3& p, double a, double cx, double cy)
{
  const double x = p.x() - cx, y = p.y() - cy;
  return Point_3(p.x(), p.y(), a * (x * x - y * y));
}
inline Point_3 on_sphere(const Point_3& p, double R, double cx, double cy)
{
  // Vertical projection onto the sphere of radius R touching the plane at (cx, cy).
  const double x = p.x() - cx, y = p.y() - cy;
  return Point_3(p.x(), p.y(), std::sqrt(R * R - x * x - y * y) - R);
}

// Builds any MutableFaceGraph from a consistently oriented, manifold soup.
template <typename Mesh>
Mesh to_mesh(const Soup& s)
{
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(s.points, s.faces, m);
  return m;
}

// Builds the mesh face by face with Euler::add_face, which also accepts non-manifold vertices.
template <typename Mesh>
Mesh to_mesh_by_faces(const Soup& s)
{
  Mesh m;
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  std::vector<vertex_descriptor> vs;
  for(const auto& p : s.points) vs.push_back(add_vertex(p, m));
  for(const auto& f : s.faces) {
    std::vector<vertex_descriptor> fv;
    for(auto i : f) fv.push_back(vs[i]);
    CGAL::Euler::add_face(fv, m);
  }
  return m;
}

// ---- broken inputs ----

inline Soup quad_grid(int n)
{
  Soup s;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) s.points.emplace_back(i, j, 0);
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      const std::size_t a = j * (n + 1) + i;
      s.faces.push_back({a, a + 1, a + n + 2, a + n + 1});
    }
  return s;
}

// Two triangles sharing only a vertex.
inline Soup bow_tie()
{
  Soup s;
  s.points = {Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(1, 1, 0), Point_3(-1, 0, 0), Point_3(-1, -1, 0)};
  s.faces = {{0, 1, 2}, {0, 3, 4}};
  return s;
}

inline Soup two_components()
{
  Soup a = rectangle_grid(1, 1, 3, 3), b = rectangle_grid(1, 1, 3, 3);
  const std::size_t offset = a.points.size();
  for(const auto& p : b.points) a.points.emplace_back(p.x() + 5, p.y(), p.z());
  for(auto f : b.faces) {
    for(auto& i : f) i += offset;
    a.faces.push_back(f);
  }
  return a;
}

inline Soup tetrahedron()
{
  Soup s;
  s.points = {Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(0, 0, 1)};
  s.faces = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  return s;
}

// A triangulated torus with one face removed: genus 1, one boundary loop.
inline Soup torus_with_hole(int n, int m)
{
  Soup s;
  const double R = 2, r = 0.7;
  for(int j = 0; j < m; ++j)
    for(int i = 0; i < n; ++i) {
      const double u = 2 * pi * i / n, v = 2 * pi * j / m;
      s.points.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  auto id = [n, m](int i, int j) { return std::size_t(((j + m) % m) * n + (i + n) % n); };
  for(int j = 0; j < m; ++j)
    for(int i = 0; i < n; ++i) {
      s.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  s.faces.erase(s.faces.begin());
  return s;
}

// A grid with one triangle made exactly flat (three collinear vertices).
inline Soup grid_with_degenerate_triangle()
{
  Soup s = rectangle_grid(4, 4, 4, 4);
  // Triangle (0,0),(1,0),(1,1) exists ((i+j) even at (0,0)); move (1,0) onto the diagonal.
  s.points[1] = Point_3(0.5, 0.5, 0);
  return s;
}

inline Soup grid_with_nan()
{
  Soup s = rectangle_grid(1, 1, 4, 4);
  s.points[7] = Point_3(std::numeric_limits<double>::quiet_NaN(), 0.5, 0);
  return s;
}

// The mean length of the edges of the faces whose centroid has x in [x0, x1] (how the size of a
// mesh varies along x).
template <typename Mesh>
double mean_edge_length_in(const Mesh& q, double x0, double x1)
{
  double sum = 0;
  std::size_t n = 0;
  const auto vpm = get(CGAL::vertex_point, q);
  for(auto f : faces(q)) {
    double cx = 0;
    int k = 0;
    for(auto v : vertices_around_face(halfedge(f, q), q)) { cx += CGAL::to_double(get(vpm, v).x()); ++k; }
    cx /= k;
    if(cx < x0 || cx > x1) continue;
    for(auto h : halfedges_around_face(halfedge(f, q), q)) {
      sum += std::sqrt(CGAL::to_double(CGAL::squared_distance(get(vpm, source(h, q)), get(vpm, target(h, q)))));
      ++n;
    }
  }
  return n > 0 ? sum / double(n) : 0.;
}

} // namespace fqm_test

// ---- added for the harmonic map tests and benchmark ----

namespace fqm_test {

// A w x h rectangle minus circular holes (cx, cy, r), each a regular polygon with edges about
// `size` long (at least 12), Delaunay-refined with edges at most about `size`.
struct Circle_hole { double cx, cy, r; };
inline Soup rectangle_with_holes(double w, double h, const std::vector<Circle_hole>& holes, double size)
{
  std::vector<std::vector<Point_2> > polys;
  for(const Circle_hole& c : holes)
    polys.push_back(circle(c.cx, c.cy, c.r, (std::max)(12, int(std::ceil(2 * pi * c.r / size)))));
  // subdivide the rectangle's sides so that boundary edges are about `size` long as well
  std::vector<Point_2> outer;
  const std::vector<Point_2> corners = rectangle(w, h);
  for(std::size_t k = 0; k < 4; ++k) {
    const Point_2 a = corners[k], b = corners[(k + 1) % 4];
    const int n = (std::max)(1, int(std::ceil(std::sqrt(CGAL::squared_distance(a, b)) / size)));
    for(int i = 0; i < n; ++i) outer.emplace_back(a.x() + (b.x() - a.x()) * i / n, a.y() + (b.y() - a.y()) * i / n);
  }
  return planar_domain(outer, polys, size);
}

} // namespace fqm_test

#endif
