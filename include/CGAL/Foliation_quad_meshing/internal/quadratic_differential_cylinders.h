// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 6, part 2: on the refined mesh, the critical graph (edges at the centre level or on
// the level set through a saddle), the zeros (its vertices of degree != 2), the cylinders
// (components of faces after cutting along the critical graph) and, on each cylinder, the
// conjugate height g (least squares grad g ~ grad f x n on the cylinder cut open along a
// seam with CGAL::Seam_mesh, the period L being an unknown), and the two-sided flat lengths
// of the critical edges.
//
// The driver fills a result object `Result` (Foliation_structure of the public header) by
// field name, so that this header does not depend on the public one.

#ifndef CGAL_FOLIATION_QUAD_MESHING_INTERNAL_QUADRATIC_DIFFERENTIAL_CYLINDERS_H
#define CGAL_FOLIATION_QUAD_MESHING_INTERNAL_QUADRATIC_DIFFERENTIAL_CYLINDERS_H

#include <CGAL/Foliation_quad_meshing/status.h>
#include <CGAL/Foliation_quad_meshing/internal/quadratic_differential_refinement.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Seam_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Polygon_mesh_processing/border.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <deque>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {
namespace internal {

// Per-face 2D-free geometry: the gradients of the three barycentric functions, the area and
// the unit normal of a triangle in 3D.
struct Face_gradients
{
  std::array<std::array<double, 3>, 3> grad; // grad[k] = gradient of the k-th hat function
  std::array<double, 3> normal;
  double area = 0;
};

template <typename Point_3>
Face_gradients face_gradients(const Point_3& p0, const Point_3& p1, const Point_3& p2)
{
  Face_gradients G;
  const std::array<std::array<double, 3>, 3> P = {{{{CGAL::to_double(p0.x()), CGAL::to_double(p0.y()), CGAL::to_double(p0.z())}},
                                                   {{CGAL::to_double(p1.x()), CGAL::to_double(p1.y()), CGAL::to_double(p1.z())}},
                                                   {{CGAL::to_double(p2.x()), CGAL::to_double(p2.y()), CGAL::to_double(p2.z())}}}};
  auto sub = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::array<double, 3>{{a[0] - b[0], a[1] - b[1], a[2] - b[2]}};
  };
  auto cross = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::array<double, 3>{{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
  };
  const std::array<double, 3> n = cross(sub(P[1], P[0]), sub(P[2], P[0]));
  const double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  G.area = 0.5 * nn;
  if(!(nn > 0)) return G;
  for(int k = 0; k < 3; ++k) G.normal[k] = n[k] / nn;
  for(int k = 0; k < 3; ++k) {
    // grad phi_k = (n x e_k) / (2 A), e_k the edge opposite vertex k, counterclockwise
    const std::array<double, 3> e = sub(P[(k + 2) % 3], P[(k + 1) % 3]);
    const std::array<double, 3> c = cross(G.normal, e);
    for(int j = 0; j < 3; ++j) G.grad[k][j] = c[j] / nn;
  }
  return G;
}

inline double dot3(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// The least-squares conjugate of a cylinder. Input: a local triangle mesh C (an annulus; two
// temporary seam property maps are attached to it and removed),
// the height f per vertex of C; output: g per vertex of C (gauge g = 0 at vertex 0), the
// period L and, per face of C, the corner values of g (continuous on C cut along the seam).
template <typename Point_3>
struct Cylinder_conjugate
{
  typedef CGAL::Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::Vertex_index Vertex;
  typedef typename Mesh::Halfedge_index Halfedge;
  typedef typename Mesh::Face_index Face;
  typedef typename Mesh::Edge_index Edge;

  std::vector<double> g;
  std::vector<std::array<double, 3> > corner_g; // per face of C, in the order of halfedges_around_face(halfedge(f))
  std::vector<Halfedge> seam;                   // halfedges of C along the seam
  double period = 0;
  double residual = 0; // sum A |grad g - grad f x n|^2 / sum A |grad f|^2

  Step_outcome compute(Mesh& C, const std::vector<double>& f)
  {
    const std::size_t nv = C.number_of_vertices();
    std::vector<std::size_t> path;
    const Step_outcome found = seam_path(C, path);
    if(!found.ok()) return found;

    Seam_edge_map sem = C.template add_property_map<Edge, bool>("e:fqm_seam", false).first;
    Seam_vertex_map svm = C.template add_property_map<Vertex, bool>("v:fqm_seam", false).first;
    Seam sm(C, sem, svm);
    std::set<Seam_vertex> plus;
    bool seam_ok = true;
    for(std::size_t k = 0; k + 1 < path.size(); ++k) {
      const Vertex a = Vertex(typename Mesh::size_type(path[k])), b = Vertex(typename Mesh::size_type(path[k + 1]));
      seam_ok = seam_ok && sm.add_seam(a, b);
      const Halfedge h = CGAL::halfedge(a, b, C).first;
      seam.push_back(h);
    }
    if(!seam_ok) {
      C.remove_property_map(sem);
      C.remove_property_map(svm);
      return step_failure(Status::INVALID_FOLIATION, "the seam could not be added");
    }
    for(Halfedge h : seam) {
      // the corners of face(h) at both ends of the seam edge are on the "+" side
      plus.insert(target(Seam_halfedge(h), sm));
      plus.insert(target(Seam_halfedge(prev(h, C)), sm));
    }

    Conjugate_system sys(C);
    sys.assemble(C, f, sm, plus);
    C.remove_property_map(sem);
    C.remove_property_map(svm);
    return solve(nv, sys);
  }

private:
  typedef typename Mesh::template Property_map<Edge, bool> Seam_edge_map;
  typedef typename Mesh::template Property_map<Vertex, bool> Seam_vertex_map;
  typedef CGAL::Seam_mesh<Mesh, Seam_edge_map, Seam_vertex_map> Seam;
  typedef typename boost::graph_traits<Seam>::vertex_descriptor Seam_vertex;
  typedef typename boost::graph_traits<Seam>::halfedge_descriptor Seam_halfedge;

  // unknowns: g at vertices 1..nv-1 (index v - 1), and the period L (index nv - 1)
  static long var(std::size_t v) { return long(v) - 1; }

  // The least-squares system on C cut open along the seam, and per face what the residual needs.
  struct Conjugate_system
  {
    std::vector<Eigen::Triplet<double> > trip;
    Eigen::VectorXd rhs;
    double norm_f = 0;
    std::vector<std::array<std::size_t, 3> > fv;
    std::vector<std::array<int, 3> > fs; // 1 for the corners on the "+" side of the seam
    std::vector<Face_gradients> fg;
    std::vector<std::array<double, 3> > target_grad;

    explicit Conjugate_system(const Mesh& C)
      : rhs(Eigen::VectorXd::Zero(long(C.number_of_vertices()))), fv(C.number_of_faces()), fs(C.number_of_faces()),
        fg(C.number_of_faces()), target_grad(C.number_of_faces())
    {}

    // the normal equations of min sum A |grad g - grad f x n|^2, the corners in `plus` taking g + L
    void assemble(const Mesh& C, const std::vector<double>& f, const Seam& sm, const std::set<Seam_vertex>& plus)
    {
      const long nL = long(C.number_of_vertices()) - 1;
      for(Face fc : faces(C)) {
        const std::size_t fi = std::size_t(fc);
        int k = 0;
        std::array<Point_3, 3> P;
        for(Halfedge h : halfedges_around_face(halfedge(fc, C), C)) {
          fv[fi][std::size_t(k)] = std::size_t(target(h, C));
          fs[fi][std::size_t(k)] = plus.count(target(Seam_halfedge(h), sm)) ? 1 : 0;
          P[std::size_t(k)] = C.point(target(h, C));
          ++k;
        }
        const Face_gradients G = face_gradients(P[0], P[1], P[2]);
        fg[fi] = G;
        if(!(G.area > 0)) continue;
        std::array<double, 3> gf = {{0., 0., 0.}};
        for(int c = 0; c < 3; ++c)
          for(int j = 0; j < 3; ++j) gf[std::size_t(j)] += f[fv[fi][std::size_t(c)]] * G.grad[std::size_t(c)][std::size_t(j)];
        // grad f rotated by -90 degrees about the normal: grad f x n (zeta = g + i f holomorphic)
        const std::array<double, 3> X = {{gf[1] * G.normal[2] - gf[2] * G.normal[1], gf[2] * G.normal[0] - gf[0] * G.normal[2],
                                          gf[0] * G.normal[1] - gf[1] * G.normal[0]}};
        target_grad[fi] = X;
        norm_f += G.area * dot3(X, X);
        for(int a = 0; a < 3; ++a) {
          const double r = G.area * dot3(G.grad[std::size_t(a)], X);
          const std::size_t va = fv[fi][std::size_t(a)];
          const int sa = fs[fi][std::size_t(a)];
          if(va != 0) rhs[var(va)] += r;
          if(sa) rhs[nL] += r;
          for(int b = 0; b < 3; ++b) {
            const double kab = G.area * dot3(G.grad[std::size_t(a)], G.grad[std::size_t(b)]);
            const std::size_t vb = fv[fi][std::size_t(b)];
            const int sb = fs[fi][std::size_t(b)];
            if(va != 0 && vb != 0) trip.emplace_back(var(va), var(vb), kab);
            if(va != 0 && sb) trip.emplace_back(var(va), nL, kab);
            if(sa && vb != 0) trip.emplace_back(nL, var(vb), kab);
            if(sa && sb) trip.emplace_back(nL, nL, kab);
          }
        }
      }
    }

    // the corner values of g (`period` added on the "+" side); returns the relative residual
    double corner_values(const std::vector<double>& g, double period, std::vector<std::array<double, 3> >& corner_g) const
    {
      corner_g.assign(fv.size(), std::array<double, 3>{{0., 0., 0.}});
      double res = 0;
      for(std::size_t fi = 0; fi < fv.size(); ++fi) {
        std::array<double, 3> gg = {{0., 0., 0.}};
        for(int c = 0; c < 3; ++c) {
          corner_g[fi][std::size_t(c)] = g[fv[fi][std::size_t(c)]] + (fs[fi][std::size_t(c)] ? period : 0.);
          for(int j = 0; j < 3; ++j) gg[std::size_t(j)] += corner_g[fi][std::size_t(c)] * fg[fi].grad[std::size_t(c)][std::size_t(j)];
        }
        if(!(fg[fi].area > 0)) continue;
        const std::array<double, 3> d = {{gg[0] - target_grad[fi][0], gg[1] - target_grad[fi][1], gg[2] - target_grad[fi][2]}};
        res += fg[fi].area * dot3(d, d);
      }
      return norm_f > 0 ? res / norm_f : 0.;
    }
  };

  // Checks that C is an annulus, and finds the seam: a shortest path (in edges) from boundary
  // cycle 0 to cycle 1 through interior vertices.
  static Step_outcome seam_path(const Mesh& C, std::vector<std::size_t>& path)
  {
    const std::size_t nv = C.number_of_vertices();
    std::vector<Halfedge> cycles;
    CGAL::Polygon_mesh_processing::extract_boundary_cycles(C, std::back_inserter(cycles));
    const long chi = long(nv) - long(C.number_of_edges()) + long(C.number_of_faces());
    if(cycles.size() != 2 || chi != 0) {
      std::ostringstream m;
      m << "a cylinder is not an annulus (Euler characteristic " << chi << ", " << cycles.size() << " boundary cycles)";
      return step_failure(Status::INVALID_FOLIATION, m.str());
    }
    std::vector<int> side(nv, -1);
    for(int c = 0; c < 2; ++c)
      for(Halfedge h : halfedges_around_face(cycles[std::size_t(c)], C)) side[std::size_t(target(h, C))] = c;
    std::vector<long> pred(nv, -2);
    std::deque<std::size_t> queue;
    for(std::size_t v = 0; v < nv; ++v)
      if(side[v] == 0) { pred[v] = -1; queue.push_back(v); }
    long end = -1;
    while(!queue.empty() && end < 0) {
      const std::size_t v = queue.front();
      queue.pop_front();
      for(Halfedge h : halfedges_around_target(halfedge(Vertex(typename Mesh::size_type(v)), C), C)) {
        if(is_border_edge(h, C)) continue;
        const std::size_t w = std::size_t(source(h, C));
        if(pred[w] != -2) continue;
        if(side[w] == 0) continue;
        pred[w] = long(v);
        if(side[w] == 1) { end = long(w); break; }
        queue.push_back(w);
      }
    }
    if(end < 0) {
      return step_failure(Status::INVALID_FOLIATION, "no seam path across a cylinder");
    }
    for(long v = end; v >= 0; v = pred[std::size_t(v)]) path.push_back(std::size_t(v));
    std::reverse(path.begin(), path.end()); // from cycle 0 to cycle 1
    return Step_outcome();
  }

  // g, its period and its corner values, and the residual, from the system on the nv vertices of C
  Step_outcome solve(std::size_t nv, Conjugate_system& sys)
  {
    const long nL = long(nv) - 1;
    // (the triplets, then the matrix, are freed as soon as they are used: the largest cylinder's
    // factorisation is its tagging's memory high-water mark, benchmark notes)
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > solver;
    {
      Eigen::SparseMatrix<double> A{Eigen::Index(nv), Eigen::Index(nv)};
      A.setFromTriplets(sys.trip.begin(), sys.trip.end());
      std::vector<Eigen::Triplet<double> >().swap(sys.trip);
      solver.compute(A);
    }
    if(solver.info() != Eigen::Success) {
      return step_failure(Status::INVALID_FOLIATION, "the conjugate's factorisation failed");
    }
    const Eigen::VectorXd x = solver.solve(sys.rhs);
    if(solver.info() != Eigen::Success || !x.allFinite()) {
      return step_failure(Status::INVALID_FOLIATION, "the conjugate's solve failed");
    }
    g.assign(nv, 0.);
    for(std::size_t v = 1; v < nv; ++v) g[v] = x[var(v)];
    period = x[nL];
    residual = sys.corner_values(g, period, corner_g);
    return Step_outcome();
  }
};

} // namespace internal
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_INTERNAL_QUADRATIC_DIFFERENTIAL_CYLINDERS_H
