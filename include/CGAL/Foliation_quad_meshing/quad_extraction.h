// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 7 of the method: the horizontal and vertical trajectories of the quadratic
// differential, quantised into rows and columns, traced into a quad mesh.

#ifndef CGAL_FOLIATION_QUAD_MESHING_QUAD_EXTRACTION_H
#define CGAL_FOLIATION_QUAD_MESHING_QUAD_EXTRACTION_H

#include <CGAL/Foliation_quad_meshing/foliation_domain.h>
#include <CGAL/Foliation_quad_meshing/parameters.h>
#include <CGAL/Foliation_quad_meshing/partial_double_cover.h>
#include <CGAL/Foliation_quad_meshing/quadratic_differential.h>
#include <CGAL/Foliation_quad_meshing/status.h>
#include <CGAL/Foliation_quad_meshing/internal/quad_extraction_builder.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <array>
#include <chrono>
#include <cstddef>
#include <iostream>
#include <cmath>
#include <sstream>
#include <string>
#include <map>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {

namespace fqm_np {
enum target_edge_length_t { target_edge_length };
enum number_of_quads_t { number_of_quads };
enum merge_threshold_t { merge_threshold };
enum layer_merge_threshold_t { layer_merge_threshold };
enum local_grid_steps_t { local_grid_steps };
enum quad_cylinder_map_t { quad_cylinder_map };
enum quad_vertex_kind_map_t { quad_vertex_kind_map };
} // namespace fqm_np

namespace parameters {
#ifndef DOXYGEN_RUNNING
CGAL_FQM_ADD_NAMED_PARAMETER(target_edge_length, target_edge_length)
CGAL_FQM_ADD_NAMED_PARAMETER(number_of_quads, number_of_quads)
CGAL_FQM_ADD_NAMED_PARAMETER(merge_threshold, merge_threshold)
CGAL_FQM_ADD_NAMED_PARAMETER(layer_merge_threshold, layer_merge_threshold)
CGAL_FQM_ADD_NAMED_PARAMETER(local_grid_steps, local_grid_steps)
CGAL_FQM_ADD_NAMED_PARAMETER(quad_cylinder_map, quad_cylinder_map)
CGAL_FQM_ADD_NAMED_PARAMETER(quad_vertex_kind_map, quad_vertex_kind_map)
#endif
} // namespace parameters

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief what a vertex of a produced quad mesh is, written to the `quad_vertex_kind_map` named
  parameter of `extract_quad_mesh()`, `extract_corner_preserving_quad_mesh()` and the entry points.
  The first kind that applies is given, in the order `CORNER`, `ZERO`, `BOUNDARY`, `REGULAR`.
*/
enum class Quad_vertex_kind : unsigned char
{
  /// an interior vertex of valence 4 by construction
  REGULAR = internal::QX_REGULAR,
  /// a zero of the quadratic differential, or a cluster of merged zeros: a singular vertex (valence
  /// 6, 8, ... inside, 3 or more quads on a glued segment)
  ZERO = internal::QX_ZERO,
  /// an input corner (corner-preserving method): the end of a glued segment on the cover's boundary,
  /// or a zero there (a concave corner)
  CORNER = internal::QX_CORNER,
  /// another vertex on the input's boundary: on a boundary of the surface or, for the corner method,
  /// on a glued segment
  BOUNDARY = internal::QX_BOUNDARY
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the report of `extract_quad_mesh()` and `extract_corner_preserving_quad_mesh()`:
  the quantisation chosen and what was built.

  Lengths in the flat metric `|Phi|` of the quadratic differential (the metric in which every
  cylinder is a flat annulus `H x L`) are in the units of the natural coordinate `zeta`.
*/
struct Quad_extraction_report
{
  /// `Status::OK`; `Status::INVALID_PARAMETER` (unusable named parameter, or a cover that does not
  /// match the foliation structure); `Status::INVALID_FOLIATION` (the foliation structure is not
  /// valid or not consistent); `Status::QUAD_EXTRACTION_FAILED` (the quantisation or the
  /// construction failed: see `message`). `out` is then left empty.
  Status status = Status::INVALID_PARAMETER;
  /// a sentence describing the result or the failure
  std::string message;
  /// the target edge length `h` used, on the surface (with a `sizing_field`: the uniform length that
  /// gives as many quads, `sqrt(A / N)` with `N` the integral of `1 / s^2` over the input)
  double target_edge_length = 0;
  /// the flat grid size `delta = h sqrt(A_flat / A)`
  double delta = 0;
  /// the flat area `A_flat`: the sum over the cylinders of height times circumference
  double flat_area = 0;
  /// the area `A` of the surface the foliation structure lives on (the cover for the corner method)
  double surface_area = 0;
  /// the number of rows of each cylinder (in the order of `Foliation_structure::cylinders`)
  std::vector<std::size_t> rows_per_cylinder;
  /// the number of columns of each critical edge (in the order of `Foliation_structure::critical_edges`);
  /// `0` for a merged edge
  std::vector<std::size_t> columns_per_critical_edge;
  /// the twist `k` of each cylinder with critical edges on both sides: upper column `j + k` (modulo the
  /// number of columns) continues lower column `j`, the columns of each side being numbered in the
  /// order of increasing `g` from the critical edge starting at the smallest `g` modulo the period;
  /// `0` for a cylinder whose upper side is a boundary
  std::vector<long> twists;
  /// the number of quads of `out`
  std::size_t number_of_quads = 0;
  /// the number of vertices of `out`
  std::size_t number_of_vertices = 0;
  /// the number of quads built on the whole surface of the foliation structure (for the corner
  /// method: on both sheets of the cover, before keeping the half on the input's sheet)
  std::size_t number_of_built_quads = 0;
  /// the number of critical edges given `0` columns (their end zeros merged)
  std::size_t number_of_merged_edges = 0;
  /// the number of zeros merged into another one (a cluster of `k` zeros counts `k - 1`)
  std::size_t number_of_merged_zeros = 0;
  /// the number of cylinders given `0` rows (thin layers whose two sides became one row of vertices)
  std::size_t number_of_merged_layers = 0;
  /// the number of column counts changed after rounding (duplicate edges, balance of the cylinders
  /// with critical edges on both sides)
  std::size_t number_of_adjusted_edges = 0;
  /// the number of vertices placed on a glued segment inside a cylinder (corner method)
  std::size_t number_of_glued_vertices = 0;
  /// the number of points of the grids (and, for the corner method, quad centres) that were not
  /// inside a triangle of their cylinder's flattening and were placed at the nearest one
  std::size_t number_of_unlocated_points = 0;
  /// the largest relative mismatch between a cylinder's circumference and the sum of the flat
  /// lengths along one of its critical sides
  double max_closure_error = 0;
  /// seconds spent on the quantisation
  double time_quantization = 0;
  /// seconds spent on the combinatorial construction
  double time_construction = 0;
  /// seconds spent placing the grid vertices on the surface (inverting `zeta`)
  double time_placement = 0;
  /// seconds spent writing `out`
  double time_output = 0;
  /// total seconds
  double time_total = 0;

  /// `true` iff `status == Status::OK`
  bool ok() const { return status == Status::OK; }
};

namespace internal {

template <typename Point_3, typename NamedParameters>
Quad_extraction_options quad_extraction_options(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Quad_extraction_options o;
  o.target_edge_length = choose_parameter(get_parameter(np, fqm_np::target_edge_length), -1.);
  o.number_of_quads = double(choose_parameter(get_parameter(np, fqm_np::number_of_quads), 0.));
  o.merge_threshold = choose_parameter(get_parameter(np, fqm_np::merge_threshold), 0.35);
  o.layer_merge_threshold = choose_parameter(get_parameter(np, fqm_np::layer_merge_threshold), 0.45);
  o.verbose = choose_parameter(get_parameter(np, internal_np::verbose), false);
  return o;
}

// The output maps `quad_cylinder_map` and `quad_vertex_kind_map` of `np`, or maps that ignore
// what is written (for the extraction and for the entry points).
template <typename QuadMesh, typename NamedParameters>
auto quad_cylinder_map_of(const NamedParameters& np)
{
  typedef typename boost::graph_traits<QuadMesh>::face_descriptor face_descriptor;
  return parameters::choose_parameter(parameters::get_parameter(np, fqm_np::quad_cylinder_map),
                                      CGAL::Constant_property_map<face_descriptor, std::size_t>(0));
}
template <typename QuadMesh, typename NamedParameters>
auto quad_vertex_kind_map_of(const NamedParameters& np)
{
  typedef typename boost::graph_traits<QuadMesh>::vertex_descriptor vertex_descriptor;
  return parameters::choose_parameter(parameters::get_parameter(np, fqm_np::quad_vertex_kind_map),
                                      CGAL::Constant_property_map<vertex_descriptor, Quad_vertex_kind>(Quad_vertex_kind::REGULAR));
}

// The sizing field `size(p)` at the centroid of each face of `mesh` (a Surface_mesh), converted
// to double, into `s`; INVALID_PARAMETER and why if a value is not positive and finite.
template <typename Mesh, typename SizingField>
Step_outcome sizes_at_face_centroids(const Mesh& mesh, const SizingField& size, std::vector<double>& s)
{
  typedef typename Mesh::Point Point;
  s.assign(mesh.number_of_faces(), 0.);
  for(auto f : faces(mesh)) {
    double c[3] = {0, 0, 0};
    int n = 0;
    for(auto v : vertices_around_face(halfedge(f, mesh), mesh)) {
      const Point& p = mesh.point(v);
      c[0] += CGAL::to_double(p.x()); c[1] += CGAL::to_double(p.y()); c[2] += CGAL::to_double(p.z());
      ++n;
    }
    const double value = CGAL::to_double(size(Point(c[0] / n, c[1] / n, c[2] / n)));
    if(!(value > 0) || !std::isfinite(value)) {
      std::ostringstream m;
      m << "sizing_field must be positive and finite; it is " << value << " at (" << c[0] / n << ", " << c[1] / n << ", "
        << c[2] / n << ")";
      s.clear();
      return step_failure(Status::INVALID_PARAMETER, m.str());
    }
    s[std::size_t(f)] = value;
  }
  return Step_outcome();
}

// The numbers of the extraction, into the report.
inline void copy_extraction_numbers(const Quad_extraction_numbers& num, Quad_extraction_report& r)
{
  r.target_edge_length = num.target_edge_length;
  r.delta = num.delta;
  r.flat_area = num.flat_area;
  r.surface_area = num.surface_area;
  r.rows_per_cylinder = num.rows;
  r.columns_per_critical_edge = num.columns;
  r.twists = num.twists;
  r.number_of_merged_edges = num.merged_edges;
  r.number_of_merged_zeros = num.merged_zeros;
  r.number_of_merged_layers = num.merged_layers;
  r.number_of_adjusted_edges = num.adjusted_edges;
  r.number_of_glued_vertices = num.glued_columns;
  r.number_of_unlocated_points = num.unlocated_points;
  r.max_closure_error = num.max_closure_error;
  r.time_quantization = num.time_quantization;
  r.time_construction = num.time_construction;
  r.time_placement = num.time_placement;
}

// Adds to `out` the quads of `soup` with `keep_sheet` (or all if -1) and the vertices they use
// (`image`: soup point -> vertex of `out`, null until used), counted in `r`; returns the number
// of quads that could not be added.
template <typename Point_3, typename QuadMesh, typename NamedParameters>
std::size_t add_kept_quads(const Quad_extraction_soup<Point_3>& soup, int keep_sheet, QuadMesh& out, const NamedParameters& np,
                           std::vector<typename boost::graph_traits<QuadMesh>::vertex_descriptor>& image,
                           Quad_extraction_report& r)
{
  typedef typename boost::graph_traits<QuadMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<QuadMesh>::face_descriptor face_descriptor;
  typedef typename GetVertexPointMap<QuadMesh, NamedParameters>::type VPM;
  typedef typename boost::property_traits<VPM>::value_type Out_point;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  VPM vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_property_map(CGAL::vertex_point, out));
  auto cylinder_map = quad_cylinder_map_of<QuadMesh>(np);
  const vertex_descriptor null_v = boost::graph_traits<QuadMesh>::null_vertex();
  std::size_t failed = 0;
  for(std::size_t q = 0; q < soup.quads.size(); ++q) {
    if(keep_sheet >= 0 && soup.quad_sheet[q] != keep_sheet) continue;
    std::array<vertex_descriptor, 4> vs;
    for(int k = 0; k < 4; ++k) {
      const std::size_t i = soup.quads[q][std::size_t(k)];
      if(image[i] == null_v) {
        image[i] = add_vertex(out);
        const Point_3& p = soup.points[i];
        put(vpm, image[i], Out_point(p.x(), p.y(), p.z()));
        ++r.number_of_vertices;
      }
      vs[std::size_t(k)] = image[i];
    }
    const face_descriptor f = CGAL::Euler::add_face(vs, out);
    if(f == boost::graph_traits<QuadMesh>::null_face()) ++failed;
    else {
      put(cylinder_map, f, soup.quad_cylinder[q]);
      ++r.number_of_quads;
    }
  }
  return failed;
}

// Writes the kinds of the vertices of `out` (`image`) into `kind_map`, checked against the
// output's combinatorics: a vertex on the output's border is never REGULAR, and one with other
// than two quads there that the construction did not mark (a reflex corner: a zero of the cover
// on its boundary, with its three quads) is a CORNER.
template <typename QuadMesh, typename Point_3, typename KindMap>
void put_vertex_kinds(const Quad_extraction_soup<Point_3>& soup, int keep_sheet,
                      const std::vector<typename boost::graph_traits<QuadMesh>::vertex_descriptor>& image, KindMap kind_map)
{
  const typename boost::graph_traits<QuadMesh>::vertex_descriptor null_v = boost::graph_traits<QuadMesh>::null_vertex();
  std::vector<std::size_t> quads_at(soup.points.size(), 0);
  std::map<std::pair<std::size_t, std::size_t>, int> edge_use;
  for(std::size_t q = 0; q < soup.quads.size(); ++q) {
    if(keep_sheet >= 0 && soup.quad_sheet[q] != keep_sheet) continue;
    for(int k = 0; k < 4; ++k) {
      const std::size_t a = soup.quads[q][std::size_t(k)], b = soup.quads[q][std::size_t((k + 1) % 4)];
      ++quads_at[a];
      ++edge_use[std::make_pair((std::min)(a, b), (std::max)(a, b))];
    }
  }
  std::vector<char> border(soup.points.size(), 0);
  for(const auto& eu : edge_use)
    if(eu.second == 1) border[eu.first.first] = border[eu.first.second] = 1;
  for(std::size_t i = 0; i < image.size(); ++i) {
    if(image[i] == null_v) continue;
    unsigned char k = soup.point_kind[i];
    if(border[i] && k == QX_REGULAR) k = QX_BOUNDARY;
    if(border[i] && k == QX_BOUNDARY && quads_at[i] != 2) k = QX_CORNER;
    put(kind_map, image[i], Quad_vertex_kind(k));
  }
}

// Runs the extractor and writes the quads with `keep_sheet` (or all if -1) into `out`.
template <typename Point_3, typename QuadMesh, typename NamedParameters>
Quad_extraction_report extract_quads_impl(const Foliation_structure<Point_3>& fs, const std::vector<int>& face_sheet,
                                          int keep_sheet, QuadMesh& out, const NamedParameters& np)
{
  typedef typename boost::graph_traits<QuadMesh>::vertex_descriptor vertex_descriptor;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto t0 = std::chrono::steady_clock::now();
  Quad_extraction_report r;
  const Quad_extraction_options o = quad_extraction_options<Point_3>(np);
  CGAL::clear(out);
  auto finish = [&](Status s, const std::string& m) {
    r.status = s;
    r.message = m;
    r.time_total = seconds_since(t0);
    if(o.verbose) std::cerr << "[quad extraction] " << m << std::endl;
    return r;
  };
  if(!(o.merge_threshold >= 0 && o.merge_threshold < 1))
    return finish(Status::INVALID_PARAMETER, "merge_threshold must be in [0, 1)");
  if(!(o.layer_merge_threshold >= 0 && o.layer_merge_threshold < 1))
    return finish(Status::INVALID_PARAMETER, "layer_merge_threshold must be in [0, 1)");
  if(!CGAL::parameters::is_default_parameter<NamedParameters, fqm_np::target_edge_length_t>::value && !(o.target_edge_length > 0))
    return finish(Status::INVALID_PARAMETER, "target_edge_length must be positive");
  if(!CGAL::parameters::is_default_parameter<NamedParameters, fqm_np::number_of_quads_t>::value && !(o.number_of_quads > 0))
    return finish(Status::INVALID_PARAMETER, "number_of_quads must be positive");
  if(!fs.ok()) return finish(Status::INVALID_FOLIATION, "the foliation structure is not valid: " + fs.message);
  Quad_extraction_options opt = o;
  opt.local_steps = choose_parameter(get_parameter(np, fqm_np::local_grid_steps), false);
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, fqm_np::sizing_field_t>::value) {
    if(!CGAL::parameters::is_default_parameter<NamedParameters, fqm_np::target_edge_length_t>::value)
      return finish(Status::INVALID_PARAMETER, "give sizing_field or target_edge_length, not both");
    const Step_outcome sized = sizes_at_face_centroids(fs.refined_mesh, get_parameter(np, fqm_np::sizing_field), opt.face_size);
    if(!sized.ok()) return finish(sized.status, sized.message);
  }

  Quad_extraction_soup<Point_3> soup;
  Quad_extraction_numbers num;
  Quad_extractor<Point_3> x(fs, opt, face_sheet);
  const Step_outcome extracted = x.run(soup, num);
  copy_extraction_numbers(num, r);
  if(!extracted.ok()) return finish(extracted.status, extracted.message);
  r.number_of_built_quads = soup.quads.size();

  // output: the kept quads and the vertices they use
  const auto t1 = std::chrono::steady_clock::now();
  const vertex_descriptor null_v = boost::graph_traits<QuadMesh>::null_vertex();
  std::vector<vertex_descriptor> image(soup.points.size(), null_v);
  const std::size_t failed = add_kept_quads(soup, keep_sheet, out, np, image, r);
  put_vertex_kinds<QuadMesh>(soup, keep_sheet, image, quad_vertex_kind_map_of<QuadMesh>(np));
  r.time_output = seconds_since(t1);
  if(failed > 0) {
    std::ostringstream s;
    s << failed << " of " << (failed + r.number_of_quads) << " quads could not be added (the quads do not form a manifold mesh)";
    CGAL::clear(out);
    r.number_of_quads = r.number_of_vertices = 0;
    return finish(Status::QUAD_EXTRACTION_FAILED, s.str());
  }
  std::ostringstream s;
  s << r.number_of_quads << " quads, " << r.number_of_vertices << " vertices (delta " << r.delta << ", "
    << r.number_of_merged_edges << " merged critical edges, " << r.number_of_merged_layers << " merged layers, "
    << r.number_of_adjusted_edges << " adjusted counts)";
  if(r.number_of_unlocated_points) s << "; " << r.number_of_unlocated_points << " points outside their cylinder's flattening";
  return finish(Status::OK, s.str());
}

} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief builds the quad mesh of a foliation structure (step 7 of the method, plain form): the
  horizontal trajectories (leaves `f = const`) and vertical trajectories (`g = const`) of the
  quadratic differential, quantised on a flat grid of size `delta`.

  -# <b>Grid size.</b> `delta = h sqrt(A_flat / A)`, with `h` the target edge length, `A` the area
     of the surface and `A_flat` its flat area `sum_C H_C L_C`: then `A / h^2` quads of flat size
     `delta x delta` cover the surface. With `local_grid_steps` or a `sizing_field`, each cylinder
     `C` has its own step instead, `sqrt(H_C L_C / N_C)` with `N_C` the quads asked for in it (its
     area over `h^2`, or the integral of `1 / s^2`), which replaces `delta` in the rules below; a
     critical edge takes the mean of the column counts of the cylinders on its two sides.
  -# <b>Rows.</b> A cylinder of height `H` gets `max(1, round(H / delta))` rows, except that a
     cylinder with critical edges on both sides (a bridge) lower than `layer_merge_threshold * delta`
     gets `0`: its lower column `j` and upper column `j + k` (`k` the twist) become one vertex,
     placed at mid-height, so that no row of slivers appears between two close critical levels.
     If identifying the two sides would not give a manifold quad mesh (a side visiting a vertex
     twice), every such layer gets `1` row instead.
  -# <b>Columns.</b> A critical edge of flat length `l` (the mean of its lengths measured from its two
     sides) gets `round(l / delta)` columns, at least `1`, except that an edge shorter than
     `merge_threshold * delta` (not a closed loop) gets `0`: its two end zeros become one vertex of
     the quad mesh (of higher valence). Merges are transitive (clusters of close zeros). A closed
     critical loop, or an edge whose two ends are one vertex after merging, gets at least `3`;
     of two one-column edges joining the same two vertices, the one with the larger rounding error
     gets `2` (they would otherwise be one quad edge). The nodes of a closed critical loop (the
     level between the two cylinders of an annulus) have a free phase, and its count may move by
     one from the rounding: among the three counts and 32 phases each, the one maximising the
     smallest ratio chord / surface arc of consecutive nodes, minus `0.5` times the relative rounding
     error, is taken, so that no straight quad edge cuts across a sharp fold of the surface (on
     `blade.off`, a thin airfoil tube, this moved the max aspect ratio from `6.86` to `2.02`). On a cylinder with critical edges on both
     sides (a bridge between two critical levels) the totals of both sides are made equal by
     changing, one at a time, the count whose rounding error grows least; its upper column
     `j + k` continues lower column `j`, `k` (the twist) minimising the shear.
  -# <b>Construction.</b> On each cylinder, a grid of rows times columns (columns cyclic): row `0`
     (and the last row of a bridge) is made of the zeros and of `m_e - 1` points on each critical
     edge (at fractions `i / m_e` of its flat length, shared by the two cylinders on its sides);
     a grid vertex of row `r` of `n` has height `f = t_min + (r / n) H` and `g` blended between its
     column's values on the lower and upper sides; the upper row of a cylinder ending on a
     boundary lies on that boundary, straight above the lower row. Each grid vertex is placed on
     the surface by inverting `zeta = g + i f` in the cylinder's flattened triangles (a bucket grid
     locates the triangle, the position is interpolated barycentrically), so every vertex lies on
     the refined mesh, hence on the base mesh.

  Quads are oriented as the base mesh (`zeta` preserves orientation). No T-junction arises: the
  columns of the two cylinders along a critical edge meet at the same points.

  \tparam Point_3 the point type of the foliation structure
  \tparam QuadMesh a model of `MutableFaceGraph`
  \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  \param fs the foliation structure, from `compute_foliation_structure()`
  \param out receives the quad mesh; it is cleared first
  \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below
  \cgalNamedParamsBegin
    \cgalParamNBegin{target_edge_length}
      \cgalParamDescription{the target edge length `h` of the quads, on the surface}
      \cgalParamType{`double`}
      \cgalParamDefault{from `number_of_quads` if given, else `3` times the mean edge length of `fs.refined_mesh`}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_quads}
      \cgalParamDescription{the target number `N` of quads, used if `target_edge_length` is not given:
        `h = sqrt(A / N)`; the number obtained differs by the roundings}
      \cgalParamType{`double` (or any arithmetic type)}
      \cgalParamDefault{unused}
    \cgalParamNEnd
    \cgalParamNBegin{sizing_field}
      \cgalParamDescription{a callable `s`, `CGAL::to_double(s(p))` the wanted edge length at a point `p` of type `Point_3`
        (evaluated at the centroids of the faces of `fs.refined_mesh`); each cylinder then gets the rows and columns
        of the quads the field asks for in it, with `number_of_quads` the field scaled to that count (user manual,
        \ref sec_FQM_sizes); not with `target_edge_length`; a value that is not positive and finite gives
        `Status::INVALID_PARAMETER`}
      \cgalParamType{a callable}
      \cgalParamDefault{unused}
    \cgalParamNEnd
    \cgalParamNBegin{local_grid_steps}
      \cgalParamDescription{if `true`, each cylinder gets the flat step that gives it the quads of its own area,
        `h sqrt(H L / A_c)` (height `H`, circumference `L`, area `A_c`), instead of `delta` for all (user manual,
        \ref sec_FQM_sizes); always `true` with a `sizing_field`}
      \cgalParamType{`bool`}
      \cgalParamDefault{`false`}
    \cgalParamNEnd
    \cgalParamNBegin{merge_threshold}
      \cgalParamDescription{in units of `delta`: a critical edge whose flat length is smaller gets no column,
        its end zeros being merged (the default is the compromise measured in the user manual, section
        "The Quad Mesh: Quantisation and Construction")}
      \cgalParamType{`double` in `[0, 1)`}
      \cgalParamDefault{`0.35`}
    \cgalParamNEnd
    \cgalParamNBegin{layer_merge_threshold}
      \cgalParamDescription{in units of `delta`: a bridge cylinder whose height is smaller gets no row (the
        default is measured in the user manual, section "The Quad Mesh: Quantisation and Construction")}
      \cgalParamType{`double` in `[0, 1)`}
      \cgalParamDefault{`0.45`}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `out`}
      \cgalParamType{a class model of `WritablePropertyMap` with `boost::graph_traits<QuadMesh>::%vertex_descriptor`
                     as key type and a point type constructible from three `double`s as value type}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, out)`}
    \cgalParamNEnd
    \cgalParamNBegin{quad_cylinder_map}
      \cgalParamDescription{receives, for each quad of `out`, the index of its cylinder in `fs.cylinders`}
      \cgalParamType{a class model of `WritablePropertyMap` with `boost::graph_traits<QuadMesh>::%face_descriptor`
                     as key type and `std::size_t` as value type}
      \cgalParamDefault{unused}
    \cgalParamNEnd
    \cgalParamNBegin{quad_vertex_kind_map}
      \cgalParamDescription{receives, for each vertex of `out`, its `Quad_vertex_kind`}
      \cgalParamType{a class model of `WritablePropertyMap` with `boost::graph_traits<QuadMesh>::%vertex_descriptor`
                     as key type and `Quad_vertex_kind` as value type}
      \cgalParamDefault{unused}
    \cgalParamNEnd
    \cgalParamNBegin{verbose}
      \cgalParamDescription{if `true`, a summary is written to `std::cerr`}
      \cgalParamType{`bool`}
      \cgalParamDefault{`false`}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \pre `fs.ok()` (`Status::INVALID_FOLIATION` otherwise)
  \return the report; on failure `out` is empty
  \sa `extract_corner_preserving_quad_mesh()`, `evaluate_quad_mesh_quality()`
*/
template <typename Point_3, typename QuadMesh, typename NamedParameters = parameters::Default_named_parameters>
Quad_extraction_report extract_quad_mesh(const Foliation_structure<Point_3>& fs, QuadMesh& out,
                                         const NamedParameters& np = parameters::default_values())
{
  return internal::extract_quads_impl(fs, std::vector<int>(), -1, out, np);
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief builds the quad mesh of the corner-preserving method (the paper's step 7): the quad
  mesh of the foliation structure of the partial double cover `D`, restricted to the input's
  sheet.

  The construction is that of `extract_quad_mesh()`, with a quantisation that respects the sheet
  swap, so that the glued segments are grid lines:
  - two critical edges swapped by the sheet swap (found geometrically: the swap preserves
    positions, so their polylines coincide) get the same number of columns, and two swapped
    cylinders the same number of rows;
  - a swap-invariant critical edge crossed by a glued segment gets an even number of columns (the
    crossing point, a fixed point of the swap, is a vertex, the two halves get half each);
    merging it joins a zero and its mirror image into one vertex on the glued segment;
  - in a swap-invariant cylinder, each column starting at a fixed point is placed exactly on the
    glued polyline (at the height of each row), and a twist maps such columns to such columns.

  The quads kept are those whose centre, located in its cylinder, lies in a face of `D` on sheet
  `0` (`cover.sheet_of()`). The boundary of the result runs along the input's boundary: the
  glued segments and the untagged boundary; every convex corner is a vertex with one quad.
  Vertices lie on `D`'s refinement, hence on the input.

  \tparam TriangleMesh, GeomTraits the cover's template parameters
  \tparam Point_3 the point type of the foliation structure
  \tparam QuadMesh a model of `MutableFaceGraph`
  \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  \param cover the partial double cover the foliation structure was computed on
  \param fs the foliation structure, from `compute_cover_foliation_structure()`
  \param out receives the quad mesh of the input; it is cleared first
  \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below
  \cgalNamedParamsBegin
    \cgalParamNBegin{target_edge_length}
      \cgalParamDescription{the target edge length `h` of the quads, on the input}
      \cgalParamType{`double`}
      \cgalParamDefault{from `number_of_quads` if given, else `3` times the mean edge length of `fs.refined_mesh`}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_quads}
      \cgalParamDescription{the target number `N` of quads of the result (on the input's sheet), used if
        `target_edge_length` is not given: `h = sqrt(A / N)`, `A` the area of the input (half the area of `D`)}
      \cgalParamType{`double` (or any arithmetic type)}
      \cgalParamDefault{unused}
    \cgalParamNEnd
    \cgalParamNBegin{sizing_field}
      \cgalParamDescription{as for `extract_quad_mesh()`; the field is averaged over swapped cylinders and edges}
      \cgalParamType{a callable}
      \cgalParamDefault{unused}
    \cgalParamNEnd
    \cgalParamNBegin{local_grid_steps}
      \cgalParamDescription{as for `extract_quad_mesh()`}
      \cgalParamType{`bool`}
      \cgalParamDefault{`false`}
    \cgalParamNEnd
    \cgalParamNBegin{merge_threshold}
      \cgalParamDescription{in units of `delta`: a critical edge whose flat length is smaller gets no column
        (see `extract_quad_mesh()`); a swap-invariant edge crossed by a glued segment then joins a zero and its
        mirror image into one vertex on the glued segment}
      \cgalParamType{`double` in `[0, 1)`}
      \cgalParamDefault{`0.35`}
    \cgalParamNEnd
    \cgalParamNBegin{layer_merge_threshold}
      \cgalParamDescription{in units of `delta`: a bridge cylinder whose height is smaller gets no row (see
        `extract_quad_mesh()`)}
      \cgalParamType{`double` in `[0, 1)`}
      \cgalParamDefault{`0.45`}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `out`}
      \cgalParamType{a class model of `WritablePropertyMap` with `boost::graph_traits<QuadMesh>::%vertex_descriptor`
                     as key type and a point type constructible from three `double`s as value type}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, out)`}
    \cgalParamNEnd
    \cgalParamNBegin{quad_cylinder_map}
      \cgalParamDescription{as for `extract_quad_mesh()`: each quad's cylinder in `fs.cylinders`}
      \cgalParamType{a `WritablePropertyMap`, face descriptors of `QuadMesh` to `std::size_t`}
      \cgalParamDefault{unused}
    \cgalParamNEnd
    \cgalParamNBegin{quad_vertex_kind_map}
      \cgalParamDescription{as for `extract_quad_mesh()`: each vertex's `Quad_vertex_kind` (the input's corners are `CORNER`)}
      \cgalParamType{a `WritablePropertyMap`, vertex descriptors of `QuadMesh` to `Quad_vertex_kind`}
      \cgalParamDefault{unused}
    \cgalParamNEnd
    \cgalParamNBegin{verbose}
      \cgalParamDescription{if `true`, a summary is written to `std::cerr`}
      \cgalParamType{`bool`}
      \cgalParamDefault{`false`}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \pre `fs.ok()`, and `fs` was computed on `cover.mesh()` (`Status::INVALID_PARAMETER` if its base
    faces do not fit)
  \return the report; `number_of_built_quads` counts the quads on both sheets
*/
template <typename TriangleMesh, typename GeomTraits, typename Point_3, typename QuadMesh,
          typename NamedParameters = parameters::Default_named_parameters>
Quad_extraction_report extract_corner_preserving_quad_mesh(const Partial_double_cover<TriangleMesh, GeomTraits>& cover,
                                                           const Foliation_structure<Point_3>& fs, QuadMesh& out,
                                                           const NamedParameters& np = parameters::default_values())
{
  typedef typename Partial_double_cover<TriangleMesh, GeomTraits>::Face Cover_face;
  Quad_extraction_report r;
  if(cover.status() != Status::OK) {
    r.message = "the partial double cover is not usable: " + cover.message();
    CGAL::clear(out);
    return r;
  }
  const auto& D = cover.mesh();
  std::vector<int> sheet(D.number_of_faces(), 0);
  for(auto f : faces(D)) sheet[std::size_t(f)] = cover.sheet_of(Cover_face(f));
  for(std::size_t b : fs.face_origins)
    if(b >= sheet.size()) {
      r.message = "the foliation structure was not computed on this partial double cover";
      CGAL::clear(out);
      return r;
    }
  return internal::extract_quads_impl(fs, sheet, 0, out, np);
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief step 7 on the plain method's domain (`FoliationDomain`): the whole quad mesh of the
  foliation structure; this is `extract_quad_mesh(fs, out, np)`.

  \param domain the input with its feasibility analysis (the structure's surface)
  \param fs the foliation structure, e.g. from `compute_foliation_structure(domain, star, phi)`
  \param out receives the quad mesh
  \param np the named parameters of `extract_quad_mesh()`
*/
template <typename TriangleMesh, typename Point_3, typename QuadMesh,
          typename NamedParameters = parameters::Default_named_parameters>
Quad_extraction_report extract_quad_mesh(const Plain_foliation_domain<TriangleMesh>& domain,
                                         const Foliation_structure<Point_3>& fs, QuadMesh& out,
                                         const NamedParameters& np = parameters::default_values())
{
  (void)domain; // the plain method keeps every quad: the structure alone is enough
  return extract_quad_mesh(fs, out, np);
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief step 7 on the corner-preserving method's domain (`FoliationDomain`), the partial double
  cover: the quad mesh restricted to the input's sheet; this is
  `extract_corner_preserving_quad_mesh(cover, fs, out, np)`.

  \param cover the partial double cover (the structure's surface)
  \param fs the foliation structure computed on `cover.mesh()`
  \param out receives the quad mesh
  \param np the named parameters of `extract_corner_preserving_quad_mesh()`
*/
template <typename TriangleMesh, typename GeomTraits, typename Point_3, typename QuadMesh,
          typename NamedParameters = parameters::Default_named_parameters>
Quad_extraction_report extract_quad_mesh(const Partial_double_cover<TriangleMesh, GeomTraits>& cover,
                                         const Foliation_structure<Point_3>& fs, QuadMesh& out,
                                         const NamedParameters& np = parameters::default_values())
{
  return extract_corner_preserving_quad_mesh(cover, fs, out, np);
}

} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_QUAD_EXTRACTION_H
