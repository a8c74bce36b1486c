// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Internals of the automatic star-graph weights: the per-face size measure and the
// coordinate search on the log-weights.

#ifndef CGAL_FOLIATION_QUAD_MESHING_INTERNAL_STAR_WEIGHTS_OBJECTIVE_H
#define CGAL_FOLIATION_QUAD_MESHING_INTERNAL_STAR_WEIGHTS_OBJECTIVE_H

#include <CGAL/Foliation_quad_meshing/graph_valued_harmonic_map.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {
namespace internal {

// One face: its area and the norm of the gradient of the signed PL height, i.e. the height
// `t` with its sign flipped on the vertices that are not on the leg of the face's highest vertex.
struct Sw_face_sample
{
  double area = 0;
  double gradient = 0;
};

inline Sw_face_sample sw_face_sample(const double p[3][3], const Star_point phi[3])
{
  std::size_t best = 0;
  for(std::size_t k = 1; k < 3; ++k)
    if(phi[k].t > phi[best].t || (phi[k].t == phi[best].t && phi[k].edge < phi[best].edge)) best = k;
  const std::size_t leg = phi[best].edge;
  double x[3];
  for(std::size_t k = 0; k < 3; ++k) x[k] = phi[k].is_center() ? 0. : (phi[k].edge == leg ? phi[k].t : -phi[k].t);
  double e1[3], e2[3];
  for(int c = 0; c < 3; ++c) { e1[c] = p[1][c] - p[0][c]; e2[c] = p[2][c] - p[0][c]; }
  const double a = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2];
  const double b = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2];
  const double c = e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2];
  const double det = a * c - b * b;
  Sw_face_sample s;
  if(!(det > 0)) return s;
  s.area = 0.5 * std::sqrt(det);
  const double d1 = x[1] - x[0], d2 = x[2] - x[0];
  // |grad|^2 = d^T G^{-1} d with the Gram matrix G = [[a b][b c]]
  const double g2 = (c * d1 * d1 - 2 * b * d1 * d2 + a * d2 * d2) / det;
  s.gradient = std::sqrt((std::max)(0., g2));
  return s;
}

// Area-weighted variance of log(max(|grad f|, floor * mean)); `clamped` counts the faces at the floor.
inline double sw_log_variance(const std::vector<Sw_face_sample>& samples, double floor_ratio, std::size_t& clamped)
{
  double A = 0, G = 0;
  for(const Sw_face_sample& s : samples) { A += s.area; G += s.area * s.gradient; }
  clamped = 0;
  if(!(A > 0) || !(G > 0)) return std::numeric_limits<double>::infinity();
  const double floor = floor_ratio * G / A;
  double m = 0;
  std::vector<double> lg(samples.size());
  for(std::size_t i = 0; i < samples.size(); ++i) {
    double g = samples[i].gradient;
    if(g < floor) { g = floor; if(samples[i].area > 0) ++clamped; }
    lg[i] = std::log(g);
    m += samples[i].area * lg[i];
  }
  m /= A;
  double v = 0;
  for(std::size_t i = 0; i < samples.size(); ++i) v += samples[i].area * (lg[i] - m) * (lg[i] - m);
  return v / A;
}

// The faces of the surface foliated, as triples of problem vertex indices with the corners'
// coordinates, read once for all the evaluations.
struct Sw_geometry
{
  std::vector<std::array<std::size_t, 3> > face;
  std::vector<std::array<std::array<double, 3>, 3> > point;
  // with a sizing field, the wanted edge length at each face: the quad size in a face is
  // proportional to 1 / |grad f|, so the objective measures |grad f| s (empty: s uniform)
  std::vector<double> size;

  double objective(const std::vector<Star_point>& phi, std::size_t& floored) const
  {
    std::vector<Sw_face_sample> samples(face.size());
    for(std::size_t f = 0; f < face.size(); ++f) {
      double p[3][3];
      Star_point s[3];
      for(int k = 0; k < 3; ++k) {
        for(int c = 0; c < 3; ++c) p[k][c] = point[f][std::size_t(k)][std::size_t(c)];
        s[k] = phi[face[f][std::size_t(k)]];
      }
      samples[f] = sw_face_sample(p, s);
      if(!size.empty()) samples[f].gradient *= size[f];
    }
    return sw_log_variance(samples, 1e-3, floored);
  }
};

// `index(v)` is the problem index of vertex v; faces with other than three vertices are skipped.
template <typename Mesh, typename PointMap, typename IndexOf>
Sw_geometry sw_geometry(const Mesh& m, PointMap vpm, IndexOf index)
{
  Sw_geometry g;
  g.face.reserve(faces(m).size());
  g.point.reserve(faces(m).size());
  for(auto f : faces(m)) {
    std::array<std::size_t, 3> idx;
    std::array<std::array<double, 3>, 3> pts;
    int k = 0;
    for(auto v : vertices_around_face(halfedge(f, m), m)) {
      if(k == 3) { k = 4; break; }
      const auto& q = get(vpm, v);
      idx[std::size_t(k)] = index(v);
      pts[std::size_t(k)] = {{CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())}};
      ++k;
    }
    if(k != 3) continue;
    g.face.push_back(idx);
    g.point.push_back(pts);
  }
  return g;
}

// The sizing field at the faces' centroids, for points of type `Point`; false (and no sizes)
// if a value is not positive and finite.
template <typename Point, typename SizingField>
bool sw_set_sizes(Sw_geometry& g, const SizingField& size)
{
  g.size.resize(g.face.size());
  for(std::size_t f = 0; f < g.face.size(); ++f) {
    double c[3] = {0, 0, 0};
    for(int k = 0; k < 3; ++k)
      for(int i = 0; i < 3; ++i) c[i] += g.point[f][std::size_t(k)][std::size_t(i)] / 3;
    g.size[f] = CGAL::to_double(size(Point(c[0], c[1], c[2])));
    if(!(g.size[f] > 0) || !std::isfinite(g.size[f])) {
      g.size.clear();
      return false;
    }
  }
  return true;
}

// Coordinate descent by golden section on the free log-weights x[1..K-1] (x[0] = 0 fixed),
// keeping every pair of weights within a factor exp(L): coordinate k moves in
// [max_{j != k} x_j - L, min_{j != k} x_j + L]. `f` returns the objective (inf if unusable).
// `half_width[k]` (may be infinite) limits coordinate k to [x_k - half_width, x_k + half_width] as well.
// `v` improves on `best` by more than rounding (a flat objective keeps the start).
inline bool sw_improves(double v, double best) { return v < best - 1e-9 * std::abs(best) - 1e-14; }

inline double sw_coordinate_search(std::vector<double>& x, double L, std::size_t passes, double tol,
                                   const std::function<double(const std::vector<double>&)>& f, double f0,
                                   const std::vector<double>& half_width)
{
  const std::size_t K = x.size();
  double best = f0;
  const double invphi = (std::sqrt(5.) - 1) / 2;
  for(std::size_t pass = 0; pass < passes; ++pass) {
    const double before = best;
    for(std::size_t k = 1; k < K; ++k) {
      double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
      for(std::size_t j = 0; j < K; ++j)
        if(j != k) { lo = (std::max)(lo, x[j] - L); hi = (std::min)(hi, x[j] + L); }
      if(pass == 0 && k < half_width.size()) { lo = (std::max)(lo, x[k] - half_width[k]); hi = (std::min)(hi, x[k] + half_width[k]); }
      if(!(hi > lo + tol)) continue;
      std::vector<double> y = x;
      auto eval = [&](double v) { y[k] = v; return f(y); };
      double a = lo, b = hi;
      double c = b - invphi * (b - a), d = a + invphi * (b - a);
      double fc = eval(c), fd = eval(d);
      double xbest = x[k], fbest = best;
      if(sw_improves(fc, fbest)) { fbest = fc; xbest = c; }
      if(sw_improves(fd, fbest)) { fbest = fd; xbest = d; }
      while(b - a > tol) {
        if(fc < fd || (fc == fd && std::isinf(fd))) {
          b = d; d = c; fd = fc; c = b - invphi * (b - a); fc = eval(c);
          if(sw_improves(fc, fbest)) { fbest = fc; xbest = c; }
        } else {
          a = c; c = d; fc = fd; d = a + invphi * (b - a); fd = eval(d);
          if(sw_improves(fd, fbest)) { fbest = fd; xbest = d; }
        }
      }
      x[k] = xbest;
      best = fbest;
    }
    if(!(best < before - 1e-9 * (std::abs(before) + 1e-300))) break; // no progress in a pass
  }
  return best;
}

// Stage A: a common log-offset s for the coordinates in `group` (the others stay), on a grid of
// `n` values over [-L, L] (s = 0, the start, is not re-evaluated). Returns the best value; x is updated.
inline double sw_group_scan(std::vector<double>& x, const std::vector<std::size_t>& group, double L, std::size_t n,
                            const std::function<double(const std::vector<double>&)>& f, double f0)
{
  double best = f0, best_s = 0;
  if(group.empty() || n < 2) return best;
  for(std::size_t i = 0; i < n; ++i) {
    const double s = -L + 2 * L * double(i) / double(n - 1);
    if(std::abs(s) < 1e-12) continue;
    std::vector<double> y = x;
    for(std::size_t k : group) y[k] = s;
    const double v = f(y);
    if(sw_improves(v, best)) { best = v; best_s = s; }
  }
  for(std::size_t k : group) x[k] = best_s;
  return best;
}

} // namespace internal
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_INTERNAL_STAR_WEIGHTS_OBJECTIVE_H
