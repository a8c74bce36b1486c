// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Computes the foliation of a mesh (steps 1-6 of the method) and writes it as pictures:
//  - PREFIX.svg: the surface projected onto its best-fit plane, each cylinder in its own colour,
//    the leaves (iso-lines of f) and the vertical trajectories (iso-lines of the conjugate g) in
//    thin lines, the critical graph in thick black, the zeros as red discs (saddles as squares);
//  - PREFIX.ply: the refined mesh of the input's sheet with one colour per cylinder.
//
//   foliation_picture [INPUT] [--plain] [--tagging T] [--weights w0,w1,...] [--output PREFIX]
//
// The weights are given per boundary of the surface being foliated (the cover's boundaries for
// the corner-preserving method, in the order printed); default: all 1. An input with reflex
// corners (L, U, plates with rectangular holes) is foliated through its metric graph
// (compute_reflex_corner_foliation(), or compute_reflex_corner_foliation_with_holes() next to round
// holes: the pinned boundaries are critical leaves), without weights.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/IO/Color.h>

#include <CGAL/Foliation_quad_meshing/feasibility.h>
#include <CGAL/Foliation_quad_meshing/graph_valued_harmonic_map.h>
#include <CGAL/Foliation_quad_meshing/metric_star_graph.h>
#include <CGAL/Foliation_quad_meshing/partial_double_cover.h>
#include <CGAL/Foliation_quad_meshing/quadratic_differential.h>
#include <CGAL/Foliation_quad_meshing/tree_valued_harmonic_map.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
namespace FQM = CGAL::Foliation_quad_meshing;
typedef FQM::Foliation_structure<Point_3> Structure;

namespace {

int usage(const char* program)
{
  std::cerr << "usage: " << program << " [INPUT] [--plain] [--tagging T] [--weights w0,w1,...] [--output PREFIX]\n";
  return EXIT_FAILURE;
}

std::array<int, 3> palette(std::size_t i)
{
  static const int c[10][3] = {{141, 211, 199}, {255, 255, 179}, {190, 186, 218}, {251, 128, 114}, {128, 177, 211},
                               {253, 180, 98},  {179, 222, 105}, {252, 205, 229}, {217, 217, 217}, {188, 128, 189}};
  return {{c[i % 10][0], c[i % 10][1], c[i % 10][2]}};
}

// The segment of a triangle where a linear function with corner values v equals `level`.
bool contour(const std::array<double, 3>& v, const std::array<Eigen::Vector2d, 3>& p, double level, Eigen::Vector2d& a,
             Eigen::Vector2d& b)
{
  std::vector<Eigen::Vector2d> hits;
  for(int k = 0; k < 3; ++k) {
    const double x = v[std::size_t(k)] - level, y = v[std::size_t((k + 1) % 3)] - level;
    if((x < 0) != (y < 0)) {
      const double s = x / (x - y);
      hits.push_back(p[std::size_t(k)] + s * (p[std::size_t((k + 1) % 3)] - p[std::size_t(k)]));
    }
  }
  if(hits.size() != 2) return false;
  a = hits[0];
  b = hits[1];
  return true;
}

// Writes the picture of the faces `shown` of the refined mesh.
// The picture's plane: the best-fit plane of the shown part of the refined mesh, oriented like
// the input (SVG's y axis points down), 1000 px wide with a 20 px margin.
struct Svg_view
{
  Eigen::Vector3d c, e1, e2;
  Eigen::Vector2d lo;
  double width = 1000, margin = 20, scale = 1, height = 0;

  Svg_view(const Mesh& R, const std::vector<bool>& shown)
  {
    // the best-fit plane of the shown vertices
    c = Eigen::Vector3d::Zero();
    std::size_t n = 0;
    for(auto f : faces(R))
      if(shown[std::size_t(f)])
        for(auto v : vertices_around_face(halfedge(f, R), R)) {
          c += Eigen::Vector3d(R.point(v).x(), R.point(v).y(), R.point(v).z());
          ++n;
        }
    c /= double(n);
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    for(auto v : vertices(R)) {
      const Eigen::Vector3d d = Eigen::Vector3d(R.point(v).x(), R.point(v).y(), R.point(v).z()) - c;
      M += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(M);
    e1 = es.eigenvectors().col(2);
    e2 = es.eigenvectors().col(1);
    // keep the input's orientation: e1 x e2 along the mean face normal
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    for(auto f : faces(R)) {
      if(!shown[std::size_t(f)]) continue;
      std::vector<Eigen::Vector3d> q;
      for(auto v : vertices_around_face(halfedge(f, R), R)) q.emplace_back(R.point(v).x(), R.point(v).y(), R.point(v).z());
      normal += (q[1] - q[0]).cross(q[2] - q[0]);
    }
    if(e1.cross(e2).dot(normal) < 0) e2 = -e2;
    lo = Eigen::Vector2d(1e300, 1e300);
    Eigen::Vector2d hi(-1e300, -1e300);
    for(auto v : vertices(R)) {
      const Eigen::Vector2d q = project(R.point(v));
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    scale = width / (hi - lo).x();
    height = (hi - lo).y() * scale;
  }
  // the plane's coordinates of `p`
  Eigen::Vector2d project(const Point_3& p) const
  {
    const Eigen::Vector3d d = Eigen::Vector3d(p.x(), p.y(), p.z()) - c;
    return Eigen::Vector2d(d.dot(e1), -d.dot(e2)); // SVG's y axis points down
  }
  // the pixel of `p`
  Eigen::Vector2d operator()(const Point_3& p) const
  {
    const Eigen::Vector2d q = project(p);
    return Eigen::Vector2d(margin + (q.x() - lo.x()) * scale, margin + (q.y() - lo.y()) * scale);
  }
};

// Each cylinder's faces in its colour, its leaves (blue) and its trajectories (red), at spacings
// near the flat grid size that close up around the cylinder and fit its height.
void write_cylinders(std::ostream& os, const Structure& fs, const std::vector<bool>& shown, const Svg_view& px)
{
  const Mesh& R = fs.refined_mesh;
  // flat grid size: about 1500 squares over the flat area
  double flat_area = 0;
  for(const auto& C : fs.cylinders) flat_area += C.height() * C.circumference;
  const double delta = std::sqrt(flat_area / 1500);

  std::ostringstream fill, leaves, trajectories;
  for(std::size_t ci = 0; ci < fs.cylinders.size(); ++ci) {
    const auto& C = fs.cylinders[ci];
    const std::array<int, 3> col = palette(ci);
    // per cylinder: spacings that close up (g) and fit the height (f)
    const double dg = C.circumference / std::max(1., std::round(C.circumference / delta));
    const double df = C.height() / std::max(1., std::round(C.height() / delta));
    for(std::size_t k = 0; k < C.faces.size(); ++k) {
      const auto f = C.faces[k];
      if(!shown[std::size_t(f)]) continue;
      std::array<Eigen::Vector2d, 3> p;
      std::array<double, 3> g, h;
      int j = 0;
      for(auto hd : halfedges_around_face(halfedge(f, R), R)) {
        p[std::size_t(j)] = px(R.point(target(hd, R)));
        g[std::size_t(j)] = C.corner_zeta[k][std::size_t(j)].real();
        h[std::size_t(j)] = C.corner_zeta[k][std::size_t(j)].imag();
        ++j;
      }
      fill << "<polygon points=\"";
      for(const auto& q : p) fill << q.x() << "," << q.y() << " ";
      fill << "\" fill=\"rgb(" << col[0] << "," << col[1] << "," << col[2] << ")\" stroke=\"rgb(" << col[0] << "," << col[1]
           << "," << col[2] << ")\" stroke-width=\"0.5\"/>\n";
      Eigen::Vector2d a, b;
      const double gmin = std::min({g[0], g[1], g[2]}), gmax = std::max({g[0], g[1], g[2]});
      for(double l = std::ceil(gmin / dg) * dg; l < gmax; l += dg)
        if(contour(g, p, l, a, b))
          trajectories << "M" << a.x() << " " << a.y() << "L" << b.x() << " " << b.y();
      const double hmin = std::min({h[0], h[1], h[2]}), hmax = std::max({h[0], h[1], h[2]});
      for(double l = C.t_min + std::ceil((hmin - C.t_min) / df) * df; l < hmax; l += df)
        if(contour(h, p, l, a, b))
          leaves << "M" << a.x() << " " << a.y() << "L" << b.x() << " " << b.y();
    }
  }
  os << fill.str();
  os << "<path d=\"" << leaves.str() << "\" stroke=\"rgb(40,40,160)\" stroke-width=\"0.7\" fill=\"none\"/>\n";
  os << "<path d=\"" << trajectories.str() << "\" stroke=\"rgb(160,40,40)\" stroke-width=\"0.7\" fill=\"none\"/>\n";
}

// The boundary of the shown part, the critical graph and the zeros (squares: saddles).
void write_critical_graph(std::ostream& os, const Structure& fs, const std::vector<bool>& shown, const Svg_view& px)
{
  const Mesh& R = fs.refined_mesh;
  // the boundary of the shown part
  std::ostringstream border;
  for(auto h : halfedges(R)) {
    const bool in = !is_border(h, R) && shown[std::size_t(face(h, R))];
    const bool out = is_border(opposite(h, R), R) || !shown[std::size_t(face(opposite(h, R), R))];
    if(in && out) {
      const Eigen::Vector2d a = px(R.point(source(h, R))), b = px(R.point(target(h, R)));
      border << "M" << a.x() << " " << a.y() << "L" << b.x() << " " << b.y();
    }
  }
  os << "<path d=\"" << border.str() << "\" stroke=\"black\" stroke-width=\"1.5\" fill=\"none\"/>\n";
  // the critical graph
  std::ostringstream crit;
  for(const auto& E : fs.critical_edges)
    for(auto h : E.halfedges) {
      // a pinned boundary's critical edges are border edges: one side has no face
      const auto visible = [&](Mesh::Face_index f) { return f != Mesh::null_face() && shown[std::size_t(f)]; };
      const bool vis = visible(face(h, R)) || visible(face(opposite(h, R), R));
      if(!vis) continue;
      const Eigen::Vector2d a = px(R.point(source(h, R))), b = px(R.point(target(h, R)));
      crit << "M" << a.x() << " " << a.y() << "L" << b.x() << " " << b.y();
    }
  os << "<path d=\"" << crit.str() << "\" stroke=\"black\" stroke-width=\"3\" fill=\"none\" stroke-linecap=\"round\"/>\n";
  for(const auto& z : fs.zeros) {
    bool vis = false;
    for(auto f : faces_around_target(halfedge(z.vertex, R), R))
      if(f != Mesh::null_face() && shown[std::size_t(f)]) vis = true;
    if(!vis) continue;
    const Eigen::Vector2d q = px(z.point);
    const double r = 5 + 2 * z.order;
    if(z.kind == FQM::Zero_kind::SADDLE)
      os << "<rect x=\"" << q.x() - r << "\" y=\"" << q.y() - r << "\" width=\"" << 2 * r << "\" height=\"" << 2 * r
         << "\" fill=\"rgb(220,0,0)\" stroke=\"black\"/>\n";
    else
      os << "<circle cx=\"" << q.x() << "\" cy=\"" << q.y() << "\" r=\"" << r << "\" fill=\"rgb(220,0,0)\" stroke=\"black\"/>\n";
  }
}

void write_svg(const std::string& file, const Structure& fs, const std::vector<bool>& shown)
{
  const Svg_view view(fs.refined_mesh, shown);
  const double width = view.width, height = view.height, margin = view.margin;
  std::ofstream os(file);
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width + 2 * margin << "\" height=\"" << height + 2 * margin
     << "\" viewBox=\"0 0 " << width + 2 * margin << " " << height + 2 * margin << "\">\n";
  os << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  write_cylinders(os, fs, shown, view);
  write_critical_graph(os, fs, shown, view);
  os << "</svg>\n";
}

void write_ply(const std::string& file, const Structure& fs, const std::vector<bool>& shown)
{
  const Mesh& R = fs.refined_mesh;
  Mesh out;
  std::vector<Mesh::Vertex_index> map(R.number_of_vertices(), Mesh::null_vertex());
  auto color = out.add_property_map<Mesh::Face_index, CGAL::IO::Color>("f:color").first;
  for(auto f : faces(R)) {
    if(!shown[std::size_t(f)]) continue;
    std::vector<Mesh::Vertex_index> vs;
    for(auto v : vertices_around_face(halfedge(f, R), R)) {
      if(map[std::size_t(v)] == Mesh::null_vertex()) map[std::size_t(v)] = out.add_vertex(R.point(v));
      vs.push_back(map[std::size_t(v)]);
    }
    const auto nf = out.add_face(vs);
    if(nf == Mesh::null_face()) continue;
    const std::array<int, 3> c = palette(fs.face_cylinder[std::size_t(f)]);
    color[nf] = CGAL::IO::Color((unsigned char)c[0], (unsigned char)c[1], (unsigned char)c[2]);
  }
  CGAL::IO::write_polygon_mesh(file, out, CGAL::parameters::stream_precision(17));
}

void print_structure(const Structure& fs, const std::vector<double>& weights)
{
  std::cout << "  step 6: " << FQM::status_name(fs.status) << ": " << fs.message << "\n";
  for(const auto& z : fs.zeros)
    std::cout << "    zero of order " << z.order << (z.kind == FQM::Zero_kind::SADDLE ? " (saddle)" : "")
              << (z.on_fixed_point_set ? " on a glued segment" : "") << " at " << z.point << "\n";
  for(std::size_t i = 0; i < fs.cylinders.size(); ++i) {
    const auto& C = fs.cylinders[i];
    std::cout << "    cylinder " << i << ": leg " << C.leg;
    if(C.leg < weights.size()) std::cout << " (weight " << weights[C.leg] << ")";
    std::cout << ", height " << C.height()
              << ", circumference " << C.circumference << (C.boundary >= 0 ? ", on a boundary" : "") << "\n";
  }
  for(const auto& E : fs.critical_edges)
    std::cout << "    critical edge " << (E.closed ? "(closed) " : "") << "between cylinders " << E.cylinders[0] << " and "
              << E.cylinders[1] << ": length " << E.lengths[0] << " / " << E.lengths[1] << "\n";
}

} // namespace

int main(int argc, char** argv)
{
  std::string input = std::string(FQM_EXAMPLE_DATA_DIR) + "/plate_with_hole.off", prefix = "foliation";
  bool plain = false;
  int tagging = 0;
  std::vector<double> weights;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--plain") plain = true;
    else if(a == "--tagging" && i + 1 < argc) tagging = std::atoi(argv[++i]);
    else if(a == "--output" && i + 1 < argc) prefix = argv[++i];
    else if(a == "--weights" && i + 1 < argc) {
      std::stringstream ss(argv[++i]);
      std::string w;
      while(std::getline(ss, w, ',')) weights.push_back(std::atof(w.c_str()));
    } else if(!a.empty() && a[0] == '-') return usage(argv[0]);
    else input = a;
  }
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(input, mesh) || mesh.is_empty()) {
    std::cerr << "error: cannot read a polygon mesh from " << input << "\n";
    return EXIT_FAILURE;
  }
  std::cout << input << "\n";

  Structure fs;
  std::vector<bool> shown;
  if(plain) {
    const auto report = FQM::analyze_plain_foliation_feasibility(mesh);
    std::cout << "plain method: " << FQM::status_name(report.status) << ": " << report.message << "\n";
    if(!report.ok()) return 2;
    if(weights.empty()) weights.assign(report.boundary_loops.size(), 1.);
    const FQM::Metric_star_graph star = FQM::make_plain_metric_star_graph(report, FQM::parameters::boundary_weights(weights));
    if(star.status != FQM::Status::OK) { std::cerr << star.message << "\n"; return EXIT_FAILURE; }
    auto phi = mesh.add_property_map<Mesh::Vertex_index, FQM::Star_point>("v:phi").first;
    const auto hm = FQM::compute_plain_harmonic_map(mesh, report, star, phi);
    std::cout << "  harmonic map: " << hm.message << "\n";
    if(!hm.ok()) return 2;
    fs = FQM::compute_foliation_structure(mesh, star, phi);
    shown.assign(fs.refined_mesh.number_of_faces(), true);
  } else {
    auto report = FQM::analyze_corner_preserving_feasibility(mesh);
    // reflex corners (and corners on several loops): the metric-graph target
    const bool reflex = !report.ok() && std::all_of(report.failed_conditions.begin(), report.failed_conditions.end(),
                                                   [](FQM::Status c) { return c == FQM::Status::CONCAVE_CORNERS ||
                                                                              c == FQM::Status::SEVERAL_CORNERED_LOOPS; });
    if(reflex) report = FQM::analyze_corner_preserving_feasibility(mesh, FQM::parameters::allow_concave_corners(true));
    std::cout << "corner-preserving method" << (reflex ? " (reflex corners: metric graph)" : "") << ": "
              << FQM::status_name(report.status) << ": " << report.message << "\n";
    if(!report.ok()) return 2;
    FQM::Partial_double_cover<Mesh> cover;
    if(FQM::make_partial_double_cover(mesh, report, cover, FQM::parameters::tagging(tagging)) != FQM::Status::OK) {
      std::cout << "  partial double cover: " << cover.message() << "\n";
      return 2;
    }
    std::cout << "  cover boundaries:";
    for(const auto& b : cover.boundaries())
      std::cout << " [" << (b.kind == FQM::Partial_double_cover<Mesh>::Boundary_kind::UNTAGGED_SEGMENT
                              ? "untagged segment " + std::to_string(b.segment)
                              : "loop " + std::to_string(b.input_loop) + " sheet " + std::to_string(b.sheet))
                << "]";
    std::cout << "\n";
    if(reflex) {
      FQM::Metric_tree graph;
      std::vector<FQM::Tree_point> sheet_map, cover_map;
      std::vector<double> heights;
      // a corner-free loop (a round hole) has partnered legs: the map is solved on the star read off the tree
      const bool holes = std::any_of(cover.boundaries().begin(), cover.boundaries().end(), [](const auto& b) {
        return b.kind == FQM::Partial_double_cover<Mesh>::Boundary_kind::CORNER_FREE_LOOP;
      });
      const auto tm = holes ? FQM::compute_reflex_corner_foliation_with_holes(report, cover, graph, cover_map)
                            : FQM::compute_reflex_corner_foliation(report, cover, graph, sheet_map);
      std::cout << "  metric graph: " << tm.message << "\n";
      if(!tm.ok()) return 2;
      if(!holes && !FQM::compute_cover_tree_harmonic_map(cover, graph, sheet_map, cover_map, heights).ok()) return 2;
      fs = FQM::compute_cover_tree_foliation_structure(cover, graph, cover_map);
      weights.clear(); // no weights: the lengths come from the reflex-corner conditions
    } else {
      if(weights.empty()) weights.assign(cover.number_of_boundaries(), 1.);
      const FQM::Metric_star_graph star = FQM::make_metric_star_graph(cover, FQM::parameters::boundary_weights(weights));
      if(star.status != FQM::Status::OK) { std::cerr << star.message << "\n"; return EXIT_FAILURE; }
      std::vector<FQM::Star_point> phi(cover.mesh().number_of_vertices());
      const auto hm = FQM::compute_cover_harmonic_map(cover, star, CGAL::make_property_map(phi));
      std::cout << "  harmonic map: " << hm.message << "\n";
      if(!hm.ok()) return 2;
      fs = FQM::compute_cover_foliation_structure(cover, star, CGAL::make_property_map(phi));
    }
    // show the input's sheet
    shown.assign(fs.refined_mesh.number_of_faces(), false);
    for(auto f : faces(fs.refined_mesh))
      shown[std::size_t(f)] =
        cover.sheet_of(Mesh::Face_index(Mesh::size_type(fs.face_origins[std::size_t(f)]))) == 0;
  }
  print_structure(fs, weights);
  if(!fs.ok()) return 2;
  write_svg(prefix + ".svg", fs, shown);
  write_ply(prefix + ".ply", fs, shown);
  std::cout << "wrote " << prefix << ".svg and " << prefix << ".ply\n";
  return EXIT_SUCCESS;
}
