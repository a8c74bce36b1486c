// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Point location in the flattened triangles of one cylinder (its natural coordinate
// zeta = g + i f, the cylinder cut open along its seam), with a uniform bucket grid.

#ifndef CGAL_FOLIATION_QUAD_MESHING_INTERNAL_QUAD_EXTRACTION_LOCATOR_H
#define CGAL_FOLIATION_QUAD_MESHING_INTERNAL_QUAD_EXTRACTION_LOCATOR_H

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {
namespace internal {

// Locates points (g, f) in a set of triangles of the plane given by their corners as complex
// numbers `g + i f`. The triangles are those of one cylinder cut open along a seam, so a
// query is tried at g, g - P, g + P, ... (P the circumference). A point inside a triangle
// (barycentric coordinates >= -1e-10) is found through the bucket grid; otherwise the
// triangle with the largest smallest barycentric coordinate among the buckets nearby (then
// among all triangles) is returned, with the coordinates clamped to the triangle.
class Cylinder_locator
{
public:
  typedef std::complex<double> Complex;

  void build(const std::vector<std::array<Complex, 3> >& triangles, double circumference)
  {
    m_tri = &triangles;
    m_period = circumference;
    m_xmin = m_ymin = std::numeric_limits<double>::infinity();
    m_xmax = m_ymax = -m_xmin;
    for(const auto& t : triangles)
      for(const Complex& z : t) {
        m_xmin = (std::min)(m_xmin, z.real()); m_xmax = (std::max)(m_xmax, z.real());
        m_ymin = (std::min)(m_ymin, z.imag()); m_ymax = (std::max)(m_ymax, z.imag());
      }
    const double w = (std::max)(m_xmax - m_xmin, 1e-300), h = (std::max)(m_ymax - m_ymin, 1e-300);
    // about two triangles per bucket, cells roughly square
    const double n = (std::max)(1., double(triangles.size()) / 2.);
    const double cell = std::sqrt(w * h / n);
    m_nx = (std::max)(1, (std::min)(4096, int(std::ceil(w / cell))));
    m_ny = (std::max)(1, (std::min)(4096, int(std::ceil(h / cell))));
    m_cells.assign(std::size_t(m_nx) * std::size_t(m_ny), std::vector<std::size_t>());
    for(std::size_t k = 0; k < triangles.size(); ++k) {
      const auto& t = triangles[k];
      double x0 = t[0].real(), x1 = x0, y0 = t[0].imag(), y1 = y0;
      for(const Complex& z : t) {
        x0 = (std::min)(x0, z.real()); x1 = (std::max)(x1, z.real());
        y0 = (std::min)(y0, z.imag()); y1 = (std::max)(y1, z.imag());
      }
      const int i0 = cx(x0), i1 = cx(x1), j0 = cy(y0), j1 = cy(y1);
      for(int j = j0; j <= j1; ++j)
        for(int i = i0; i <= i1; ++i) m_cells[std::size_t(j) * std::size_t(m_nx) + std::size_t(i)].push_back(k);
    }
  }

  // Returns the index of the triangle and the barycentric coordinates of (g, f) in it, the
  // smallest one in `quality` (>= -1e-10 when the point is inside); false if there are no triangles.
  bool locate(double g, double f, std::size_t& triangle, std::array<double, 3>& b, double* quality = nullptr) const
  {
    if(m_tri == nullptr || m_tri->empty()) return false;
    double best = -std::numeric_limits<double>::infinity();
    std::size_t best_t = 0;
    std::array<double, 3> best_b{{1., 0., 0.}};
    auto test_cell = [&](int i, int j, double x, double y) {
      if(i < 0 || j < 0 || i >= m_nx || j >= m_ny) return;
      for(std::size_t k : m_cells[std::size_t(j) * std::size_t(m_nx) + std::size_t(i)]) {
        std::array<double, 3> c;
        const double q = barycentric((*m_tri)[k], x, y, c);
        if(q > best || (q == best && k < best_t)) { best = q; best_t = k; best_b = c; }
      }
    };
    const double eps = -1e-10;
    std::vector<double> shifts{0.};
    if(m_period > 0)
      for(int s = 1; s <= 2; ++s) { shifts.push_back(-s * m_period); shifts.push_back(s * m_period); }
    // pass 1: the bucket of each shifted point; pass 2: the 3 x 3 neighbourhoods
    for(int ring = 0; ring <= 1 && best < eps; ++ring)
      for(double s : shifts) {
        const double x = g + s;
        if(x < m_xmin - (m_xmax - m_xmin) || x > m_xmax + (m_xmax - m_xmin)) continue;
        const int i = cxu(x), j = cyu(f);
        for(int dj = -ring; dj <= ring; ++dj)
          for(int di = -ring; di <= ring; ++di)
            if(ring == 0 || std::abs(di) == ring || std::abs(dj) == ring) test_cell(i + di, j + dj, x, f);
        if(best >= eps) break;
      }
    if(best < eps) // pass 3: all triangles
      for(double s : shifts)
        for(std::size_t k = 0; k < m_tri->size(); ++k) {
          std::array<double, 3> c;
          const double q = barycentric((*m_tri)[k], g + s, f, c);
          if(q > best) { best = q; best_t = k; best_b = c; }
        }
    if(!(best > -std::numeric_limits<double>::infinity())) return false;
    // clamp
    double sum = 0;
    for(double& x : best_b) { x = (std::max)(0., x); sum += x; }
    if(sum > 0) for(double& x : best_b) x /= sum;
    else best_b = {{1. / 3, 1. / 3, 1. / 3}};
    triangle = best_t;
    b = best_b;
    if(quality != nullptr) *quality = best;
    return true;
  }

  double xmin() const { return m_xmin; }
  double xmax() const { return m_xmax; }

private:
  // barycentric coordinates of (x, y); returns the smallest (-inf for a degenerate triangle)
  static double barycentric(const std::array<Complex, 3>& t, double x, double y, std::array<double, 3>& c)
  {
    const double ax = t[0].real(), ay = t[0].imag(), bx = t[1].real(), by = t[1].imag();
    const double qx = t[2].real(), qy = t[2].imag();
    const double det = (bx - ax) * (qy - ay) - (qx - ax) * (by - ay);
    const double scale = std::abs(bx - ax) + std::abs(by - ay) + std::abs(qx - ax) + std::abs(qy - ay);
    if(!(std::abs(det) > 1e-14 * scale * scale)) return -std::numeric_limits<double>::infinity();
    c[1] = ((x - ax) * (qy - ay) - (qx - ax) * (y - ay)) / det;
    c[2] = ((bx - ax) * (y - ay) - (x - ax) * (by - ay)) / det;
    c[0] = 1 - c[1] - c[2];
    return (std::min)(c[0], (std::min)(c[1], c[2]));
  }
  int cx(double x) const { return (std::max)(0, (std::min)(m_nx - 1, int((x - m_xmin) / (m_xmax - m_xmin + 1e-300) * m_nx))); }
  int cy(double y) const { return (std::max)(0, (std::min)(m_ny - 1, int((y - m_ymin) / (m_ymax - m_ymin + 1e-300) * m_ny))); }
  // unclamped versions for queries (may fall outside the grid)
  int cxu(double x) const
  {
    const double u = (x - m_xmin) / (m_xmax - m_xmin + 1e-300) * m_nx;
    return u < 0 ? (u > -1 ? 0 : -2) : (u >= m_nx ? (u < m_nx + 1 ? m_nx - 1 : m_nx + 1) : int(u));
  }
  int cyu(double y) const
  {
    const double u = (y - m_ymin) / (m_ymax - m_ymin + 1e-300) * m_ny;
    return u < 0 ? 0 : (u >= m_ny ? m_ny - 1 : int(u));
  }

  const std::vector<std::array<Complex, 3> >* m_tri = nullptr;
  double m_period = 0;
  double m_xmin = 0, m_xmax = 0, m_ymin = 0, m_ymax = 0;
  int m_nx = 1, m_ny = 1;
  std::vector<std::vector<std::size_t> > m_cells;
};

} // namespace internal
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_INTERNAL_QUAD_EXTRACTION_LOCATOR_H
