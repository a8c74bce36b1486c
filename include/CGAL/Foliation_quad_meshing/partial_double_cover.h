// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 3 of the method: boundary segments, alternating taggings, and the partial double
// cover (the input glued to its reversed copy along the tagged segments).

#ifndef CGAL_FOLIATION_QUAD_MESHING_PARTIAL_DOUBLE_COVER_H
#define CGAL_FOLIATION_QUAD_MESHING_PARTIAL_DOUBLE_COVER_H

#include <CGAL/Foliation_quad_meshing/feasibility.h>
#include <CGAL/Foliation_quad_meshing/parameters.h>
#include <CGAL/Foliation_quad_meshing/status.h>
#include <CGAL/Foliation_quad_meshing/internal/boundary_loops.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>

#include <boost/math/constants/constants.hpp>

#include <cstddef>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {

template <typename TriangleMesh, typename GeomTraits>
class Partial_double_cover;

template <typename TriangleMesh, typename GeomTraits,
          typename NamedParameters = parameters::Default_named_parameters>
Status make_partial_double_cover(const TriangleMesh& tm, const Feasibility_report<TriangleMesh>& report,
                                 Partial_double_cover<TriangleMesh, GeomTraits>& cover,
                                 const NamedParameters& np = parameters::default_values());

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the partial double cover `D` of an input mesh `M` (step 3 of the method): `M` glued
  to its orientation-reversed copy <code>M'</code> along the *tagged* boundary segments.

  The corners cut each cornered boundary loop into segments; every other segment of a loop is
  tagged. A loop has two alternating taggings; with `k` cornered loops a tagging is a number in
  `[0, 2^k)` whose bit `i` is the tagging of the `i`-th cornered loop (in the report's loop order),
  so with one cornered loop the taggings are `0` and `1`. `D` is built on `S`, a copy of `M` in a
  `Surface_mesh` in which a few edges are split at their midpoint (so every vertex of `S` lies
  on `M`):
  - every edge, other than a glued one, whose two endpoints lie on tagged segments: after
    gluing it would duplicate its mirror image (CGAL's `stitch_borders()` silently skips such
    pairs);
  - every glued boundary edge whose opposite angle is obtuse, for up to 8 rounds: in `D` such
    an edge has cotangent weight `2 cot(alpha) < 0`.

  With `a` glued arcs (half the corners of the cornered loops), `k` cornered loops and `b0`
  corner-free loops, `D` has Euler characteristic `2 chi - a`, `a + 2 b0` boundaries, and genus
  `k - 1` (genus 0 with one cornered loop; a plate with one rectangular hole gives a torus).
  The boundaries of `D` are numbered: first one per untagged segment, in segment order
  (each made of the segment on both sheets, swap-invariant), then one per corner-free loop and
  sheet, in loop order, sheet 0 before sheet 1 (partners of each other).

  Vertices of `D` and of `S` are `Surface_mesh` indices; `D` is garbage-collected.

  \tparam TriangleMesh the input mesh type, a model of `FaceListGraph`
  \tparam GeomTraits a model of `FoliationQuadMeshTraits_3`
*/
template <typename TriangleMesh,
          typename GeomTraits = typename internal::Get_traits<TriangleMesh, parameters::Default_named_parameters>::type>
class Partial_double_cover
{
public:
  /// the point type
  typedef typename GeomTraits::Point_3 Point_3;
  /// the type of `S` and `D`
  typedef CGAL::Surface_mesh<Point_3> Mesh;
  /// vertex of `S` or `D`
  typedef typename Mesh::Vertex_index Vertex;
  /// face of `S` or `D`
  typedef typename Mesh::Face_index Face;
  /// halfedge of `S` or `D`
  typedef typename Mesh::Halfedge_index Halfedge;
  /// vertex of the input
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor Input_vertex;

  /// a boundary segment of a cornered loop, between two consecutive corners
  struct Segment
  {
    /// the index of its loop in the feasibility report
    std::size_t input_loop;
    /// the position, in the input loop's `vertices`, of the corner where it starts
    std::size_t first_corner;
    /// the position, in the input loop's `vertices`, of the corner where it ends
    std::size_t last_corner;
    /// its border halfedges in `S`, in `next()` order
    std::vector<Halfedge> halfedges;
    /// `true` iff glued
    bool tagged;
  };

  /// what a boundary of `D` is made of
  enum class Boundary_kind
  {
    UNTAGGED_SEGMENT, ///< an untagged segment of a cornered loop on both sheets (swap-invariant)
    CORNER_FREE_LOOP  ///< a corner-free loop of the input, on one sheet
  };

  /// a boundary of `D`
  struct Boundary
  {
    /// its kind
    Boundary_kind kind;
    /// the index of the input loop (in the feasibility report) it comes from
    std::size_t input_loop;
    /// for `UNTAGGED_SEGMENT`: the index in `segments()`; unused otherwise
    std::size_t segment;
    /// for `CORNER_FREE_LOOP`: the sheet, `0` or `1`; `-1` otherwise
    int sheet;
    /// the index of the boundary the sheet swap maps this one to
    std::size_t partner;
    /// its border halfedges in `D`, in `next()` order
    std::vector<Halfedge> halfedges;
  };

  /// the status of the construction
  Status status() const { return m_status; }
  /// a sentence describing the construction or why it failed
  const std::string& message() const { return m_message; }

  /// `S`: the input, copied and refined as described above
  const Mesh& sheet() const { return m_sheet; }
  /// `D`: the partial double cover
  const Mesh& mesh() const { return m_cover; }

  /// the tagging used, in `[0, 2^k)` for `k` cornered loops
  int tagging() const { return m_tagging; }
  /// the indices of the cornered loops in the feasibility report, in increasing order
  const std::vector<std::size_t>& cornered_loops() const { return m_cornered_loops; }
  /// the segments of the cornered loops, loop after loop; those of a loop start at its first corner
  const std::vector<Segment>& segments() const { return m_segments; }
  /// the number `a` of glued (tagged) segments
  std::size_t number_of_glued_arcs() const { return m_glued_arcs; }
  /// the number of halfedge pairs glued by `stitch_borders()` (one per glued edge of `S`)
  std::size_t number_of_stitched_pairs() const { return m_stitched_pairs; }
  /// the number of edges split to avoid duplicate edges after gluing
  std::size_t number_of_split_chords() const { return m_split_chords; }
  /// the number of glued edges split because their opposite angle was obtuse
  std::size_t number_of_split_obtuse_edges() const { return m_split_obtuse; }
  /// the number of glued edges of `S` still with an obtuse opposite angle (after 8 rounds)
  std::size_t number_of_obtuse_glued_edges() const { return m_remaining_obtuse; }

  /// the boundaries of `D`
  const std::vector<Boundary>& boundaries() const { return m_boundaries; }
  /// the number of boundaries of `D`
  std::size_t number_of_boundaries() const { return m_boundaries.size(); }
  /// the partner of each boundary, in boundary order (the input of `make_metric_star_graph()`)
  std::vector<std::size_t> boundary_partners() const
  {
    std::vector<std::size_t> p;
    for(const Boundary& b : m_boundaries) p.push_back(b.partner);
    return p;
  }
  /// the index of the boundary of `D` containing `d`, or `-1` if `d` is interior
  int boundary_of(Vertex d) const { return m_cover_boundary[std::size_t(d)]; }

  /// the input vertex that `s` copies, or `boost::graph_traits<TriangleMesh>::null_vertex()` if
  /// `s` was inserted by a split (it then lies on an edge or in a face of the input)
  Input_vertex input_vertex(Vertex s) const { return m_sheet_origin[std::size_t(s)]; }
  /// the vertex of `S` for each input vertex
  Vertex sheet_vertex_of_input(Input_vertex v) const { return get(m_input_to_sheet, v); }
  /// `true` iff the vertex `s` of `S` lies on a tagged segment (corners included)
  bool is_glued_sheet_vertex(Vertex s) const { return m_glued[std::size_t(s)]; }
  /// for a vertex `s` of `S`: the boundary of `D` whose sheet-0 copy contains it (its Dirichlet
  /// boundary in the one-sheet problem), or `-1` if `s` is interior or on a tagged segment
  /// (corners excepted: they belong to their untagged segment's boundary)
  int sheet_boundary_of(Vertex s) const { return m_sheet_boundary[std::size_t(s)]; }

  /// the vertex of `S` that `d` covers
  Vertex sheet_vertex(Vertex d) const { return m_cover_to_sheet[std::size_t(d)]; }
  /// the sheet of `d`: `0` (the input's orientation) or `1`; `0` for glued vertices
  int sheet_of(Vertex d) const { return m_cover_sheet[std::size_t(d)]; }
  /// the vertex of `D` covering `s` on sheet `k`
  Vertex cover_vertex(Vertex s, int k) const { return m_sheet_to_cover[2 * std::size_t(s) + std::size_t(k)]; }
  /// `true` iff `d` is a fixed point of the sheet swap, i.e. lies on a glued segment
  bool is_glued(Vertex d) const { return m_glued[std::size_t(sheet_vertex(d))]; }
  /// the sheet swap (an orientation-reversing involution of `D`)
  Vertex swap(Vertex d) const { return cover_vertex(sheet_vertex(d), 1 - sheet_of(d)); }

  /// the face of `S` that `f` covers
  Face sheet_face(Face f) const { return m_face_to_sheet[std::size_t(f)]; }
  /// the sheet of `f`
  int sheet_of(Face f) const { return m_face_sheet[std::size_t(f)]; }
  /// the face of `D` covering `s` on sheet `k`
  Face cover_face(Face s, int k) const { return m_sheet_to_face[2 * std::size_t(s) + std::size_t(k)]; }
  /// the sheet swap on faces
  Face swap(Face f) const { return cover_face(sheet_face(f), 1 - sheet_of(f)); }

private:
  template <typename TM, typename GT, typename NP>
  friend Status make_partial_double_cover(const TM&, const Feasibility_report<TM>&, Partial_double_cover<TM, GT>&,
                                          const NP&);

  static Input_vertex null_input_vertex() { return boost::graph_traits<TriangleMesh>::null_vertex(); }

  Status m_status = Status::INVALID_PARAMETER;
  std::string m_message = "not built";
  Mesh m_sheet, m_cover;
  int m_tagging = 0;
  std::vector<std::size_t> m_cornered_loops;
  std::size_t m_glued_arcs = 0, m_stitched_pairs = 0;
  std::size_t m_split_chords = 0, m_split_obtuse = 0, m_remaining_obtuse = 0;
  std::vector<Segment> m_segments;
  std::vector<Boundary> m_boundaries;
  std::vector<int> m_cover_boundary, m_sheet_boundary, m_cover_sheet, m_face_sheet;
  std::vector<bool> m_glued;
  std::vector<Input_vertex> m_sheet_origin;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<Vertex> >::const_type m_input_to_sheet;
  std::vector<Vertex> m_cover_to_sheet, m_sheet_to_cover;
  std::vector<Face> m_face_to_sheet, m_sheet_to_face;
};

namespace internal {

// Splits edge `h` of a triangle mesh at its midpoint and re-triangulates the incident faces;
// returns the new vertex.
template <typename Mesh>
typename Mesh::Vertex_index split_edge_at_midpoint(typename Mesh::Halfedge_index h, Mesh& m)
{
  const auto p = m.point(source(h, m)), q = m.point(target(h, m));
  const auto hnew = CGAL::Euler::split_edge(h, m);
  const auto w = target(hnew, m);
  m.point(w) = CGAL::midpoint(p, q);
  for(auto hh : {hnew, opposite(h, m)}) {
    if(is_border(hh, m)) continue;
    // the face of hh is a quad w -> ... ; connect w to the vertex opposite it
    const auto g = target(hh, m) == w ? hh : prev(hh, m);
    CGAL::Euler::split_face(g, next(next(g, m), m), m);
  }
  return w;
}

// The border halfedge of a Surface_mesh leaving the boundary vertex `v`.
template <typename Mesh>
typename Mesh::Halfedge_index outgoing_border_halfedge(typename Mesh::Vertex_index v, const Mesh& m)
{
  for(auto h : halfedges_around_target(v, m))
    if(is_border(h, m)) return next(h, m);
  return Mesh::null_halfedge();
}

} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief builds the partial double cover of `tm` (step 3 of the method) for the tagging chosen
  by the named parameter `tagging`.

  Segment `j` of a cornered loop goes from its `j`-th corner to the next one (in the order of
  the loop's `corners`, i.e. along `next()` from the loop's vertex of smallest index); tagging `t`
  glues the segments of the `i`-th cornered loop with `j % 2 == (t >> i) % 2`.

  The construction reuses CGAL: `copy_face_graph()` twice, `reverse_face_orientations()` on
  the second copy, and `stitch_borders()` on the tagged halfedge pairs, whose return value is
  checked against the number of pairs (`Status::STITCHING_FAILED` otherwise).

  \tparam TriangleMesh a model of `FaceListGraph`
  \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  \param tm the input mesh
  \param report the result of `analyze_corner_preserving_feasibility(tm, np)`, with the same
     named parameters
  \param cover receives the cover
  \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below
  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `tm`}
      \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `%Point_3` as value type}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamNEnd
    \cgalParamNBegin{tagging}
      \cgalParamDescription{which alternating tagging to glue: bit `i` is `0` if the segment leaving
        the first corner of the `i`-th cornered loop is glued, `1` if the next one is}
      \cgalParamType{`int`}
      \cgalParamDefault{`0`}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \return `Status::OK`; `report.status` if the report is not feasible; `Status::NO_CORNERS` if
    no loop has corners; `Status::INVALID_PARAMETER` for a tagging outside `[0, 2^k)`;
    `Status::STITCHING_FAILED` if `stitch_borders()` did not glue every pair. The same value is
    in `cover.status()`.
*/
template <typename TriangleMesh, typename GeomTraits, typename NamedParameters>
Status make_partial_double_cover(const TriangleMesh& tm, const Feasibility_report<TriangleMesh>& report,
                                 Partial_double_cover<TriangleMesh, GeomTraits>& cover,
                                 const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef Partial_double_cover<TriangleMesh, GeomTraits> Cover;
  typedef typename Cover::Mesh Mesh;
  typedef typename Cover::Vertex Vertex;
  typedef typename Cover::Face Face;
  typedef typename Cover::Halfedge Halfedge;
  typedef typename Cover::Input_vertex Input_vertex;
  namespace PMP = CGAL::Polygon_mesh_processing;

  cover = Cover();
  std::ostringstream msg;
  auto fail = [&cover, &msg](Status s) {
    cover.m_status = s;
    cover.m_message = msg.str();
    return s;
  };
  if(!report.ok()) {
    msg << "the input is not feasible: " << report.message;
    return fail(report.status);
  }
  if(report.cornered_loop < 0) {
    msg << "no boundary loop has corners: the corner-preserving method is the plain method here";
    return fail(Status::NO_CORNERS);
  }
  for(std::size_t l = 0; l < report.boundary_loops.size(); ++l)
    if(!report.boundary_loops[l].corners.empty()) cover.m_cornered_loops.push_back(l);
  const std::size_t k = cover.m_cornered_loops.size();
  const int tagging = choose_parameter(get_parameter(np, fqm_np::tagging), 0);
  if(k > 16 || tagging < 0 || tagging >= (1 << k)) {
    msg << "tagging must be in [0, " << (k > 16 ? 0 : (1 << k)) << ") for " << k << " cornered loop(s), not " << tagging;
    return fail(Status::INVALID_PARAMETER);
  }
  cover.m_tagging = tagging;
  auto loop_tagging = [&](std::size_t i) { return (tagging >> i) & 1; };

  // --- S: the input copied into a Surface_mesh.
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(vertex_point, tm));
  Mesh& S = cover.m_sheet;
  std::vector<std::pair<Input_vertex, Vertex> > v2v;
  CGAL::copy_face_graph(tm, S, CGAL::parameters::vertex_point_map(vpm).vertex_to_vertex_output_iterator(std::back_inserter(v2v)));
  cover.m_input_to_sheet = get(CGAL::dynamic_vertex_property_t<Vertex>(), tm);
  auto& input_to_sheet = cover.m_input_to_sheet;
  cover.m_sheet_origin.assign(S.number_of_vertices(), Cover::null_input_vertex());
  for(const auto& p : v2v) {
    put(input_to_sheet, p.first, p.second);
    cover.m_sheet_origin[std::size_t(p.second)] = p.first;
  }

  // Glued vertices of S, and the tagged border halfedges of S (kept up to date by the splits).
  // On each cornered loop, corners at loop positions c_0 < ... < c_{2m-1}; segment j joins c_j to c_{j+1}.
  auto sheet_of_loop_vertex = [&](const Boundary_loop<TriangleMesh>& loop, std::size_t i) {
    return get(input_to_sheet, loop.vertices[i % loop.vertices.size()]);
  };
  std::vector<bool>& glued = cover.m_glued;
  glued.assign(S.number_of_vertices(), false);
  auto is_glued_edge = S.template add_property_map<typename Mesh::Edge_index, bool>("e:fqm_glued", false).first;
  std::vector<Halfedge> glued_halfedges;
  for(std::size_t li = 0; li < k; ++li) {
    const auto& loop = report.boundary_loops[cover.m_cornered_loops[li]];
    const std::size_t nc = loop.corners.size(), nl = loop.vertices.size();
    for(std::size_t j = 0; j < nc; ++j) {
      if(int(j % 2) != loop_tagging(li)) continue;
      const std::size_t a = loop.corners[j], b = loop.corners[(j + 1) % nc];
      for(std::size_t i = a; i != (b > a ? b : b + nl); ++i) {
        const Vertex s = sheet_of_loop_vertex(loop, i), t = sheet_of_loop_vertex(loop, i + 1);
        glued[std::size_t(s)] = glued[std::size_t(t)] = true;
        const Halfedge h = halfedge(s, t, S).first;
        CGAL_assertion(is_border(h, S));
        glued_halfedges.push_back(h);
        is_glued_edge[edge(h, S)] = true;
      }
    }
  }

  // --- Refinement of S (see the class documentation). Each round first splits the chords
  // (which only appear next to new glued vertices), then the obtuse glued edges.
  const double right_angle = boost::math::constants::pi<double>() / 2;
  const auto angle = GeomTraits().compute_interior_angle_3_object();
  auto split = [&](Halfedge h) {
    const Vertex w = internal::split_edge_at_midpoint(h, S);
    cover.m_sheet_origin.resize(S.number_of_vertices(), Cover::null_input_vertex());
    glued.resize(S.number_of_vertices(), false);
    return w;
  };
  const int rounds = 8;
  for(int round = 0; round < rounds; ++round) {
    std::vector<Halfedge> chords;
    for(auto e : edges(S)) {
      const Halfedge h = halfedge(e, S);
      if(glued[std::size_t(source(h, S))] && glued[std::size_t(target(h, S))] && !is_glued_edge[e])
        chords.push_back(h);
    }
    for(Halfedge h : chords) split(h);
    cover.m_split_chords += chords.size();

    std::vector<std::size_t> obtuse;
    for(std::size_t k = 0; k < glued_halfedges.size(); ++k) {
      const Halfedge h = opposite(glued_halfedges[k], S); // the interior side
      const Vertex x = target(next(h, S), S);
      if(angle(S.point(source(h, S)), S.point(x), S.point(target(h, S))) > right_angle + 1e-9) obtuse.push_back(k);
    }
    cover.m_remaining_obtuse = obtuse.size();
    if(obtuse.empty() || round == rounds - 1) {
      if(chords.empty()) break;
      continue;
    }
    for(std::size_t k : obtuse) {
      const Halfedge h = glued_halfedges[k];
      const Vertex w = split(h);
      glued[std::size_t(w)] = true;
      // h now runs from w to its old target; the new border halfedge before it is the other half
      glued_halfedges.push_back(prev(h, S));
      is_glued_edge[edge(prev(h, S), S)] = true;
    }
    cover.m_split_obtuse += obtuse.size();
  }
  S.remove_property_map(is_glued_edge);

  // --- The segments, walked on the refined S.
  const std::size_t ns = S.number_of_vertices();
  cover.m_sheet_boundary.assign(ns, -1);
  for(std::size_t li = 0; li < k; ++li) {
    const auto& loop = report.boundary_loops[cover.m_cornered_loops[li]];
    const std::size_t nc = loop.corners.size();
    for(std::size_t j = 0; j < nc; ++j) {
      typename Cover::Segment seg;
      seg.input_loop = cover.m_cornered_loops[li];
      seg.first_corner = loop.corners[j];
      seg.last_corner = loop.corners[(j + 1) % nc];
      seg.tagged = int(j % 2) == loop_tagging(li);
      const Vertex end = sheet_of_loop_vertex(loop, seg.last_corner);
      Halfedge h = internal::outgoing_border_halfedge(sheet_of_loop_vertex(loop, seg.first_corner), S);
      do {
        seg.halfedges.push_back(h);
        h = next(h, S);
      } while(source(h, S) != end);
      cover.m_segments.push_back(std::move(seg));
    }
    cover.m_glued_arcs += nc / 2;
  }

  // --- D: S, then S reversed, stitched along the glued halfedges.
  Mesh& D = cover.m_cover;
  std::vector<std::pair<Vertex, Vertex> > a_v, b_v, bd_v;
  std::vector<std::pair<Halfedge, Halfedge> > a_h, b_h, bd_h;
  std::vector<std::pair<Face, Face> > a_f, b_f, bd_f;
  CGAL::copy_face_graph(S, D, CGAL::parameters::vertex_to_vertex_output_iterator(std::back_inserter(a_v))
                                .halfedge_to_halfedge_output_iterator(std::back_inserter(a_h))
                                .face_to_face_output_iterator(std::back_inserter(a_f)));
  Mesh B;
  CGAL::copy_face_graph(S, B, CGAL::parameters::vertex_to_vertex_output_iterator(std::back_inserter(b_v))
                                .halfedge_to_halfedge_output_iterator(std::back_inserter(b_h))
                                .face_to_face_output_iterator(std::back_inserter(b_f)));
  PMP::reverse_face_orientations(B);
  CGAL::copy_face_graph(B, D, CGAL::parameters::vertex_to_vertex_output_iterator(std::back_inserter(bd_v))
                                .halfedge_to_halfedge_output_iterator(std::back_inserter(bd_h))
                                .face_to_face_output_iterator(std::back_inserter(bd_f)));

  auto origin_vertex = D.template add_property_map<Vertex, Vertex>("v:fqm_sheet_vertex").first;
  auto origin_vertex_sheet = D.template add_property_map<Vertex, int>("v:fqm_sheet").first;
  auto origin_face = D.template add_property_map<Face, Face>("f:fqm_sheet_face").first;
  auto origin_face_sheet = D.template add_property_map<Face, int>("f:fqm_sheet").first;
  std::vector<Vertex> b_of_s(ns);
  std::vector<Halfedge> a_of_h(S.number_of_halfedges()), b_of_h(S.number_of_halfedges());
  {
    std::vector<Vertex> d_of_b(B.number_of_vertices());
    std::vector<Halfedge> d_of_bh(B.number_of_halfedges());
    std::vector<Face> d_of_bf(B.number_of_faces());
    for(const auto& p : bd_v) d_of_b[std::size_t(p.first)] = p.second;
    for(const auto& p : bd_h) d_of_bh[std::size_t(p.first)] = p.second;
    for(const auto& p : bd_f) d_of_bf[std::size_t(p.first)] = p.second;
    for(const auto& p : a_v) { origin_vertex[p.second] = p.first; origin_vertex_sheet[p.second] = 0; }
    for(const auto& p : b_v) {
      b_of_s[std::size_t(p.first)] = d_of_b[std::size_t(p.second)];
      origin_vertex[d_of_b[std::size_t(p.second)]] = p.first;
      origin_vertex_sheet[d_of_b[std::size_t(p.second)]] = 1;
    }
    for(const auto& p : a_h) a_of_h[std::size_t(p.first)] = p.second;
    for(const auto& p : b_h) b_of_h[std::size_t(p.first)] = d_of_bh[std::size_t(p.second)];
    for(const auto& p : a_f) { origin_face[p.second] = p.first; origin_face_sheet[p.second] = 0; }
    for(const auto& p : b_f) {
      origin_face[d_of_bf[std::size_t(p.second)]] = p.first;
      origin_face_sheet[d_of_bf[std::size_t(p.second)]] = 1;
    }
  }

  // After reversal the copy of a border halfedge u -> v runs v -> u, so each pair merges
  // the two copies of u and the two copies of v.
  std::vector<std::pair<Halfedge, Halfedge> > pairs;
  for(Halfedge h : glued_halfedges) pairs.emplace_back(a_of_h[std::size_t(h)], b_of_h[std::size_t(h)]);
  cover.m_stitched_pairs = PMP::stitch_borders(D, pairs);
  if(cover.m_stitched_pairs != pairs.size()) {
    msg << "stitch_borders glued " << cover.m_stitched_pairs << " of " << pairs.size() << " pairs";
    return fail(Status::STITCHING_FAILED);
  }
  D.collect_garbage();

  // --- Maps between D and (S, sheet).
  const std::size_t nd = D.number_of_vertices();
  cover.m_cover_to_sheet.resize(nd);
  cover.m_cover_sheet.resize(nd);
  cover.m_sheet_to_cover.assign(2 * ns, Mesh::null_vertex());
  for(Vertex d : vertices(D)) {
    const Vertex s = origin_vertex[d];
    const int k = glued[std::size_t(s)] ? 0 : origin_vertex_sheet[d];
    cover.m_cover_to_sheet[std::size_t(d)] = s;
    cover.m_cover_sheet[std::size_t(d)] = k;
    cover.m_sheet_to_cover[2 * std::size_t(s) + std::size_t(k)] = d;
    if(glued[std::size_t(s)]) cover.m_sheet_to_cover[2 * std::size_t(s) + 1] = d;
  }
  cover.m_face_to_sheet.resize(D.number_of_faces());
  cover.m_face_sheet.resize(D.number_of_faces());
  cover.m_sheet_to_face.assign(2 * S.number_of_faces(), Mesh::null_face());
  for(Face f : faces(D)) {
    cover.m_face_to_sheet[std::size_t(f)] = origin_face[f];
    cover.m_face_sheet[std::size_t(f)] = origin_face_sheet[f];
    cover.m_sheet_to_face[2 * std::size_t(origin_face[f]) + std::size_t(origin_face_sheet[f])] = f;
  }
  D.remove_property_map(origin_vertex);
  D.remove_property_map(origin_vertex_sheet);
  D.remove_property_map(origin_face);
  D.remove_property_map(origin_face_sheet);

  // --- Boundaries of D, in the documented order.
  // Each sheet border vertex belongs to an untagged segment or to a corner-free loop.
  std::vector<int> segment_of(ns, -1), loop_of(ns, -1);
  for(std::size_t j = 0; j < cover.m_segments.size(); ++j)
    if(!cover.m_segments[j].tagged)
      for(Halfedge h : cover.m_segments[j].halfedges) {
        segment_of[std::size_t(source(h, S))] = int(j);
        segment_of[std::size_t(target(h, S))] = int(j);
      }
  for(std::size_t l = 0; l < report.boundary_loops.size(); ++l)
    if(report.boundary_loops[l].corners.empty())
      for(auto v : report.boundary_loops[l].vertices) loop_of[std::size_t(get(input_to_sheet, v))] = int(l);

  std::vector<std::size_t> untagged;
  for(std::size_t j = 0; j < cover.m_segments.size(); ++j)
    if(!cover.m_segments[j].tagged) untagged.push_back(j);
  std::vector<std::size_t> corner_free;
  for(std::size_t l = 0; l < report.boundary_loops.size(); ++l)
    if(report.boundary_loops[l].corners.empty()) corner_free.push_back(l);
  const std::size_t nb = untagged.size() + 2 * corner_free.size();
  cover.m_boundaries.resize(nb);
  std::vector<bool> seen(nb, false);
  auto d_index = get(CGAL::vertex_index, D);
  for(const auto& cycle : internal::ordered_boundary_loops(D, d_index)) {
    // An untagged segment's boundary always has a non-corner vertex (single-edge segments
    // were split), which tells which segment it is.
    std::size_t index = nb;
    typename Cover::Boundary b;
    for(Halfedge h : cycle) {
      const Vertex d = source(h, D), s = cover.m_cover_to_sheet[std::size_t(d)];
      if(glued[std::size_t(s)]) continue;
      if(loop_of[std::size_t(s)] >= 0) {
        const std::size_t l = std::size_t(loop_of[std::size_t(s)]);
        const std::size_t r = std::size_t(std::find(corner_free.begin(), corner_free.end(), l) - corner_free.begin());
        const int k = cover.m_cover_sheet[std::size_t(d)];
        index = untagged.size() + 2 * r + std::size_t(k);
        b = {Cover::Boundary_kind::CORNER_FREE_LOOP, l, 0, k, untagged.size() + 2 * r + std::size_t(1 - k), cycle};
      } else if(segment_of[std::size_t(s)] >= 0) {
        const std::size_t j = std::size_t(segment_of[std::size_t(s)]);
        index = std::size_t(std::find(untagged.begin(), untagged.end(), j) - untagged.begin());
        b = {Cover::Boundary_kind::UNTAGGED_SEGMENT, cover.m_segments[j].input_loop, j, -1, index, cycle};
      }
      break;
    }
    if(index >= nb || seen[index]) {
      msg << "internal error: a boundary cycle of the cover matches no segment or loop";
      return fail(Status::STITCHING_FAILED);
    }
    seen[index] = true;
    cover.m_boundaries[index] = std::move(b);
  }
  if(std::find(seen.begin(), seen.end(), false) != seen.end()) {
    msg << "internal error: the cover has fewer boundary cycles than expected";
    return fail(Status::STITCHING_FAILED);
  }
  cover.m_cover_boundary.assign(nd, -1);
  for(std::size_t i = 0; i < nb; ++i)
    for(Halfedge h : cover.m_boundaries[i].halfedges) {
      const Vertex d = source(h, D);
      cover.m_cover_boundary[std::size_t(d)] = int(i);
      const Vertex s = cover.m_cover_to_sheet[std::size_t(d)];
      if(cover.m_cover_sheet[std::size_t(d)] == 0) cover.m_sheet_boundary[std::size_t(s)] = int(i);
    }

  msg << "partial double cover (tagging " << tagging << "): " << cover.m_glued_arcs << " glued arc(s), "
      << nb << " boundaries, " << D.number_of_vertices() << " vertices, " << D.number_of_faces() << " faces; "
      << cover.m_split_chords << " chord(s) and " << cover.m_split_obtuse << " obtuse glued edge(s) split";
  cover.m_status = Status::OK;
  cover.m_message = msg.str();
  return Status::OK;
}

} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_PARTIAL_DOUBLE_COVER_H
