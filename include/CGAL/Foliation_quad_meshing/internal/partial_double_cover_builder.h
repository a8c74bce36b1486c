// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 3 internals: the construction of the partial double cover, one member per operation
// (copy the input, tag the segments, refine the sheet, stitch the two sheets, build the maps
// between them, number the boundaries), as CGAL's remeshers split their stages.

#ifndef CGAL_FOLIATION_QUAD_MESHING_INTERNAL_PARTIAL_DOUBLE_COVER_BUILDER_H
#define CGAL_FOLIATION_QUAD_MESHING_INTERNAL_PARTIAL_DOUBLE_COVER_BUILDER_H

#include <CGAL/Foliation_quad_meshing/feasibility.h>
#include <CGAL/Foliation_quad_meshing/status.h>
#include <CGAL/Foliation_quad_meshing/internal/boundary_loops.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>

#include <boost/math/constants/constants.hpp>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {
namespace internal {

// Everything a `Partial_double_cover` holds: the builder below fills it, the cover only
// reads it (see the accessors of the public class for the meaning of each field). A plain
// struct, so that the builder needs no access to the cover's private members.
template <typename TriangleMesh, typename Mesh, typename Segment, typename Boundary>
struct Partial_double_cover_data
{
  typedef typename Mesh::Vertex_index Vertex;
  typedef typename Mesh::Face_index Face;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor Input_vertex;

  Status status = Status::INVALID_PARAMETER;
  std::string message = "not built";
  Mesh sheet, cover;
  int tagging = 0;
  std::vector<std::size_t> cornered_loops;
  std::size_t glued_arcs = 0, stitched_pairs = 0;
  std::size_t split_chords = 0, split_obtuse = 0, remaining_obtuse = 0;
  std::vector<Segment> segments;
  std::vector<Boundary> boundaries;
  std::vector<int> cover_boundary, sheet_boundary, cover_sheet, face_sheet;
  std::vector<bool> glued; // per vertex of the sheet
  std::vector<Input_vertex> sheet_origin;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<Vertex> >::const_type input_to_sheet;
  std::vector<Vertex> cover_to_sheet, sheet_to_cover;
  std::vector<Face> face_to_sheet, sheet_to_face;
};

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

// Builds the partial double cover of `tm` into a `Partial_double_cover_data`. `Cover` is the
// public class, for its types only.
template <typename TriangleMesh, typename GeomTraits, typename Cover>
class Partial_double_cover_builder
{
public:
  typedef typename Cover::Mesh Mesh;
  typedef typename Cover::Vertex Vertex;
  typedef typename Cover::Face Face;
  typedef typename Cover::Halfedge Halfedge;
  typedef typename Cover::Input_vertex Input_vertex;
  typedef typename Cover::Segment Segment;
  typedef typename Cover::Boundary Boundary;
  typedef typename Cover::Boundary_kind Boundary_kind;
  typedef Partial_double_cover_data<TriangleMesh, Mesh, Segment, Boundary> Data;

  Partial_double_cover_builder(const TriangleMesh& tm, const Feasibility_report<TriangleMesh>& report, Data& out)
    : m_tm(tm), m_report(report), m_out(out), S(out.sheet), D(out.cover)
  {}

  // Runs every operation in order; the returned status is also `out.status`, and on failure
  // `out` keeps what was built so far.
  template <typename VertexPointMap>
  Status build(int tagging, const VertexPointMap& vpm)
  {
    if(!choose_tagging(tagging)) return m_out.status;
    copy_input(vpm);
    tag_segments();
    refine_sheet();
    walk_segments();
    if(!stitch_sheets()) return finish(Status::STITCHING_FAILED);
    map_cover_to_sheets();
    if(!number_boundaries()) return finish(Status::STITCHING_FAILED);
    m_msg << "partial double cover (tagging " << tagging << "): " << m_out.glued_arcs << " glued arc(s), "
          << m_out.boundaries.size() << " boundaries, " << D.number_of_vertices() << " vertices, "
          << D.number_of_faces() << " faces; " << m_out.split_chords << " chord(s) and " << m_out.split_obtuse
          << " obtuse glued edge(s) split";
    return finish(Status::OK);
  }

private:
  typedef typename Mesh::Edge_index Edge;
  static constexpr int refinement_rounds = 8;

  Status finish(Status s)
  {
    m_out.status = s;
    m_out.message = m_msg.str();
    return s;
  }

  static Input_vertex null_input_vertex() { return boost::graph_traits<TriangleMesh>::null_vertex(); }
  int loop_tagging(std::size_t i) const { return (m_out.tagging >> i) & 1; }
  std::size_t number_of_cornered_loops() const { return m_out.cornered_loops.size(); }
  const Boundary_loop<TriangleMesh>& cornered_loop(std::size_t li) const
  {
    return m_report.boundary_loops[m_out.cornered_loops[li]];
  }
  // the vertex of S at position i (modulo the loop's length) of an input loop
  Vertex sheet_of_loop_vertex(const Boundary_loop<TriangleMesh>& loop, std::size_t i) const
  {
    return get(m_out.input_to_sheet, loop.vertices[i % loop.vertices.size()]);
  }

  // The report's verdict, the cornered loops and the tagging; `false` (with the status set)
  // if the cover cannot be built.
  bool choose_tagging(int tagging)
  {
    if(!m_report.ok()) {
      m_msg << "the input is not feasible: " << m_report.message;
      finish(m_report.status);
      return false;
    }
    if(m_report.cornered_loop < 0) {
      m_msg << "no boundary loop has corners: the corner-preserving method is the plain method here";
      finish(Status::NO_CORNERS);
      return false;
    }
    for(std::size_t l = 0; l < m_report.boundary_loops.size(); ++l)
      if(!m_report.boundary_loops[l].corners.empty()) m_out.cornered_loops.push_back(l);
    const std::size_t k = number_of_cornered_loops();
    if(k > 16 || tagging < 0 || tagging >= (1 << k)) {
      m_msg << "tagging must be in [0, " << (k > 16 ? 0 : (1 << k)) << ") for " << k << " cornered loop(s), not " << tagging;
      finish(Status::INVALID_PARAMETER);
      return false;
    }
    m_out.tagging = tagging;
    return true;
  }

  // S: the input copied into a Surface_mesh, with the maps between their vertices.
  template <typename VertexPointMap>
  void copy_input(const VertexPointMap& vpm)
  {
    std::vector<std::pair<Input_vertex, Vertex> > v2v;
    CGAL::copy_face_graph(m_tm, S, CGAL::parameters::vertex_point_map(vpm).vertex_to_vertex_output_iterator(std::back_inserter(v2v)));
    m_out.input_to_sheet = get(CGAL::dynamic_vertex_property_t<Vertex>(), m_tm);
    m_out.sheet_origin.assign(S.number_of_vertices(), null_input_vertex());
    for(const auto& p : v2v) {
      put(m_out.input_to_sheet, p.first, p.second);
      m_out.sheet_origin[std::size_t(p.second)] = p.first;
    }
  }

  // The glued vertices of S and its tagged border halfedges (kept up to date by the splits).
  // On each cornered loop, corners at loop positions c_0 < ... < c_{2m-1}; segment j joins
  // c_j to c_{j+1}.
  void tag_segments()
  {
    m_out.glued.assign(S.number_of_vertices(), false);
    m_is_glued_edge = S.template add_property_map<Edge, bool>("e:fqm_glued", false).first;
    for(std::size_t li = 0; li < number_of_cornered_loops(); ++li) {
      const auto& loop = cornered_loop(li);
      const std::size_t nc = loop.corners.size(), nl = loop.vertices.size();
      for(std::size_t j = 0; j < nc; ++j) {
        if(int(j % 2) != loop_tagging(li)) continue;
        const std::size_t a = loop.corners[j], b = loop.corners[(j + 1) % nc];
        for(std::size_t i = a; i != (b > a ? b : b + nl); ++i) {
          const Vertex s = sheet_of_loop_vertex(loop, i), t = sheet_of_loop_vertex(loop, i + 1);
          m_out.glued[std::size_t(s)] = m_out.glued[std::size_t(t)] = true;
          const Halfedge h = halfedge(s, t, S).first;
          CGAL_assertion(is_border(h, S));
          m_glued_halfedges.push_back(h);
          m_is_glued_edge[edge(h, S)] = true;
        }
      }
    }
  }

  // The refinement of S (see the class documentation of the cover). Each round first splits
  // the chords (which only appear next to new glued vertices), then the obtuse glued edges.
  void refine_sheet()
  {
    for(int round = 0; round < refinement_rounds; ++round) {
      const std::size_t chords = split_chords();
      const std::vector<std::size_t> obtuse = obtuse_glued_edges();
      m_out.remaining_obtuse = obtuse.size();
      if(obtuse.empty() || round == refinement_rounds - 1) {
        if(chords == 0) break;
        continue;
      }
      split_glued_edges(obtuse);
    }
    S.remove_property_map(m_is_glued_edge);
  }

  Vertex split(Halfedge h)
  {
    const Vertex w = split_edge_at_midpoint(h, S);
    m_out.sheet_origin.resize(S.number_of_vertices(), null_input_vertex());
    m_out.glued.resize(S.number_of_vertices(), false);
    return w;
  }

  // Splits every unglued edge with both endpoints glued (after gluing it would duplicate its
  // mirror image); returns their number.
  std::size_t split_chords()
  {
    std::vector<Halfedge> chords;
    for(Edge e : edges(S)) {
      const Halfedge h = halfedge(e, S);
      if(m_out.glued[std::size_t(source(h, S))] && m_out.glued[std::size_t(target(h, S))] && !m_is_glued_edge[e])
        chords.push_back(h);
    }
    for(Halfedge h : chords) split(h);
    m_out.split_chords += chords.size();
    return chords.size();
  }

  // The indices in m_glued_halfedges of the glued edges whose opposite angle is obtuse.
  std::vector<std::size_t> obtuse_glued_edges() const
  {
    const double right_angle = boost::math::constants::pi<double>() / 2;
    const auto angle = GeomTraits().compute_interior_angle_3_object();
    std::vector<std::size_t> obtuse;
    for(std::size_t k = 0; k < m_glued_halfedges.size(); ++k) {
      const Halfedge h = opposite(m_glued_halfedges[k], S); // the interior side
      const Vertex x = target(next(h, S), S);
      if(angle(S.point(source(h, S)), S.point(x), S.point(target(h, S))) > right_angle + 1e-9) obtuse.push_back(k);
    }
    return obtuse;
  }

  void split_glued_edges(const std::vector<std::size_t>& obtuse)
  {
    for(std::size_t k : obtuse) {
      const Halfedge h = m_glued_halfedges[k];
      const Vertex w = split(h);
      m_out.glued[std::size_t(w)] = true;
      // h now runs from w to its old target; the new border halfedge before it is the other half
      m_glued_halfedges.push_back(prev(h, S));
      m_is_glued_edge[edge(prev(h, S), S)] = true;
    }
    m_out.split_obtuse += obtuse.size();
  }

  // The segments, walked on the refined S.
  void walk_segments()
  {
    m_out.sheet_boundary.assign(S.number_of_vertices(), -1);
    for(std::size_t li = 0; li < number_of_cornered_loops(); ++li) {
      const auto& loop = cornered_loop(li);
      const std::size_t nc = loop.corners.size();
      for(std::size_t j = 0; j < nc; ++j) {
        Segment seg;
        seg.input_loop = m_out.cornered_loops[li];
        seg.first_corner = loop.corners[j];
        seg.last_corner = loop.corners[(j + 1) % nc];
        seg.tagged = int(j % 2) == loop_tagging(li);
        const Vertex end = sheet_of_loop_vertex(loop, seg.last_corner);
        Halfedge h = outgoing_border_halfedge(sheet_of_loop_vertex(loop, seg.first_corner), S);
        do {
          seg.halfedges.push_back(h);
          h = next(h, S);
        } while(source(h, S) != end);
        m_out.segments.push_back(std::move(seg));
      }
      m_out.glued_arcs += nc / 2;
    }
  }

  // D: S, then S reversed, stitched along the glued halfedges; the vertices and faces of D
  // remember their origin in S and their sheet in property maps until
  // map_cover_to_sheets(). `false` (with the message) if stitch_borders() missed a pair.
  bool stitch_sheets()
  {
    Mesh B;
    const Copy_maps a = copy_into(S, D), b = copy_into(S, B);
    CGAL::Polygon_mesh_processing::reverse_face_orientations(B);
    const Copy_maps bd = copy_into(B, D);
    std::vector<Halfedge> a_of_h(S.number_of_halfedges()), b_of_h(S.number_of_halfedges());
    record_origins(a, b, bd, B, a_of_h, b_of_h);
    // After reversal the copy of a border halfedge u -> v runs v -> u, so each pair merges
    // the two copies of u and the two copies of v.
    std::vector<std::pair<Halfedge, Halfedge> > pairs;
    for(Halfedge h : m_glued_halfedges) pairs.emplace_back(a_of_h[std::size_t(h)], b_of_h[std::size_t(h)]);
    m_out.stitched_pairs = CGAL::Polygon_mesh_processing::stitch_borders(D, pairs);
    if(m_out.stitched_pairs != pairs.size()) {
      m_msg << "stitch_borders glued " << m_out.stitched_pairs << " of " << pairs.size() << " pairs";
      return false;
    }
    D.collect_garbage();
    return true;
  }

  // what copy_face_graph() reports: (source, copy) pairs
  struct Copy_maps
  {
    std::vector<std::pair<Vertex, Vertex> > v;
    std::vector<std::pair<Halfedge, Halfedge> > h;
    std::vector<std::pair<Face, Face> > f;
  };

  static Copy_maps copy_into(const Mesh& from, Mesh& to)
  {
    Copy_maps c;
    CGAL::copy_face_graph(from, to, CGAL::parameters::vertex_to_vertex_output_iterator(std::back_inserter(c.v))
                                      .halfedge_to_halfedge_output_iterator(std::back_inserter(c.h))
                                      .face_to_face_output_iterator(std::back_inserter(c.f)));
    return c;
  }

  // The origin (element of S, sheet) of every vertex and face of D, from the copies S -> D
  // (`a`), S -> B and B -> D (`b`, `bd`); the copies in D of S's halfedges on each sheet.
  void record_origins(const Copy_maps& a, const Copy_maps& b, const Copy_maps& bd, const Mesh& B,
                      std::vector<Halfedge>& a_of_h, std::vector<Halfedge>& b_of_h)
  {
    m_origin_vertex = D.template add_property_map<Vertex, Vertex>("v:fqm_sheet_vertex").first;
    m_origin_vertex_sheet = D.template add_property_map<Vertex, int>("v:fqm_sheet").first;
    m_origin_face = D.template add_property_map<Face, Face>("f:fqm_sheet_face").first;
    m_origin_face_sheet = D.template add_property_map<Face, int>("f:fqm_sheet").first;
    std::vector<Vertex> d_of_b(B.number_of_vertices());
    std::vector<Halfedge> d_of_bh(B.number_of_halfedges());
    std::vector<Face> d_of_bf(B.number_of_faces());
    for(const auto& p : bd.v) d_of_b[std::size_t(p.first)] = p.second;
    for(const auto& p : bd.h) d_of_bh[std::size_t(p.first)] = p.second;
    for(const auto& p : bd.f) d_of_bf[std::size_t(p.first)] = p.second;
    for(const auto& p : a.v) { m_origin_vertex[p.second] = p.first; m_origin_vertex_sheet[p.second] = 0; }
    for(const auto& p : b.v) {
      m_origin_vertex[d_of_b[std::size_t(p.second)]] = p.first;
      m_origin_vertex_sheet[d_of_b[std::size_t(p.second)]] = 1;
    }
    for(const auto& p : a.h) a_of_h[std::size_t(p.first)] = p.second;
    for(const auto& p : b.h) b_of_h[std::size_t(p.first)] = d_of_bh[std::size_t(p.second)];
    for(const auto& p : a.f) { m_origin_face[p.second] = p.first; m_origin_face_sheet[p.second] = 0; }
    for(const auto& p : b.f) {
      m_origin_face[d_of_bf[std::size_t(p.second)]] = p.first;
      m_origin_face_sheet[d_of_bf[std::size_t(p.second)]] = 1;
    }
  }

  // The maps between D and (S, sheet); a glued vertex is on sheet 0 and covers both copies.
  void map_cover_to_sheets()
  {
    const std::size_t nd = D.number_of_vertices();
    m_out.cover_to_sheet.resize(nd);
    m_out.cover_sheet.resize(nd);
    m_out.sheet_to_cover.assign(2 * S.number_of_vertices(), Mesh::null_vertex());
    for(Vertex d : vertices(D)) {
      const Vertex s = m_origin_vertex[d];
      const int k = m_out.glued[std::size_t(s)] ? 0 : m_origin_vertex_sheet[d];
      m_out.cover_to_sheet[std::size_t(d)] = s;
      m_out.cover_sheet[std::size_t(d)] = k;
      m_out.sheet_to_cover[2 * std::size_t(s) + std::size_t(k)] = d;
      if(m_out.glued[std::size_t(s)]) m_out.sheet_to_cover[2 * std::size_t(s) + 1] = d;
    }
    m_out.face_to_sheet.resize(D.number_of_faces());
    m_out.face_sheet.resize(D.number_of_faces());
    m_out.sheet_to_face.assign(2 * S.number_of_faces(), Mesh::null_face());
    for(Face f : faces(D)) {
      m_out.face_to_sheet[std::size_t(f)] = m_origin_face[f];
      m_out.face_sheet[std::size_t(f)] = m_origin_face_sheet[f];
      m_out.sheet_to_face[2 * std::size_t(m_origin_face[f]) + std::size_t(m_origin_face_sheet[f])] = f;
    }
    D.remove_property_map(m_origin_vertex);
    D.remove_property_map(m_origin_vertex_sheet);
    D.remove_property_map(m_origin_face);
    D.remove_property_map(m_origin_face_sheet);
  }

  // The boundaries of D, in the documented order; `false` (with the message) if the border
  // cycles of D do not match the untagged segments and the corner-free loops one to one.
  bool number_boundaries()
  {
    const std::size_t ns = S.number_of_vertices();
    // each border vertex of S belongs to an untagged segment or to a corner-free loop
    std::vector<int> segment_of(ns, -1), loop_of(ns, -1);
    std::vector<std::size_t> untagged, corner_free;
    for(std::size_t j = 0; j < m_out.segments.size(); ++j)
      if(!m_out.segments[j].tagged) {
        untagged.push_back(j);
        for(Halfedge h : m_out.segments[j].halfedges)
          segment_of[std::size_t(source(h, S))] = segment_of[std::size_t(target(h, S))] = int(j);
      }
    for(std::size_t l = 0; l < m_report.boundary_loops.size(); ++l)
      if(m_report.boundary_loops[l].corners.empty()) {
        corner_free.push_back(l);
        for(auto v : m_report.boundary_loops[l].vertices) loop_of[std::size_t(get(m_out.input_to_sheet, v))] = int(l);
      }
    const std::size_t nb = untagged.size() + 2 * corner_free.size();
    m_out.boundaries.resize(nb);
    std::vector<bool> seen(nb, false);
    const auto d_index = get(CGAL::vertex_index, D);
    for(const auto& cycle : ordered_boundary_loops(D, d_index)) {
      // An untagged segment's boundary always has a non-corner vertex (single-edge segments
      // were split), which tells which segment it is.
      std::size_t index = nb;
      Boundary b;
      for(Halfedge h : cycle) {
        const Vertex d = source(h, D), s = m_out.cover_to_sheet[std::size_t(d)];
        if(m_out.glued[std::size_t(s)]) continue;
        if(loop_of[std::size_t(s)] >= 0) {
          const std::size_t l = std::size_t(loop_of[std::size_t(s)]);
          const std::size_t r = std::size_t(std::find(corner_free.begin(), corner_free.end(), l) - corner_free.begin());
          const int k = m_out.cover_sheet[std::size_t(d)];
          index = untagged.size() + 2 * r + std::size_t(k);
          b = {Boundary_kind::CORNER_FREE_LOOP, l, 0, k, untagged.size() + 2 * r + std::size_t(1 - k), cycle};
        } else if(segment_of[std::size_t(s)] >= 0) {
          const std::size_t j = std::size_t(segment_of[std::size_t(s)]);
          index = std::size_t(std::find(untagged.begin(), untagged.end(), j) - untagged.begin());
          b = {Boundary_kind::UNTAGGED_SEGMENT, m_out.segments[j].input_loop, j, -1, index, cycle};
        }
        break;
      }
      if(index >= nb || seen[index]) {
        m_msg << "internal error: a boundary cycle of the cover matches no segment or loop";
        return false;
      }
      seen[index] = true;
      m_out.boundaries[index] = std::move(b);
    }
    if(std::find(seen.begin(), seen.end(), false) != seen.end()) {
      m_msg << "internal error: the cover has fewer boundary cycles than expected";
      return false;
    }
    mark_boundary_vertices();
    return true;
  }

  // The boundary of each vertex of D, and of each vertex of S on sheet 0.
  void mark_boundary_vertices()
  {
    m_out.cover_boundary.assign(D.number_of_vertices(), -1);
    for(std::size_t i = 0; i < m_out.boundaries.size(); ++i)
      for(Halfedge h : m_out.boundaries[i].halfedges) {
        const Vertex d = source(h, D);
        m_out.cover_boundary[std::size_t(d)] = int(i);
        const Vertex s = m_out.cover_to_sheet[std::size_t(d)];
        if(m_out.cover_sheet[std::size_t(d)] == 0) m_out.sheet_boundary[std::size_t(s)] = int(i);
      }
  }

  const TriangleMesh& m_tm;
  const Feasibility_report<TriangleMesh>& m_report;
  Data& m_out;
  Mesh& S; // the sheet
  Mesh& D; // the cover
  std::ostringstream m_msg;
  std::vector<Halfedge> m_glued_halfedges;
  typename Mesh::template Property_map<Edge, bool> m_is_glued_edge;
  typename Mesh::template Property_map<Vertex, Vertex> m_origin_vertex;
  typename Mesh::template Property_map<Vertex, int> m_origin_vertex_sheet;
  typename Mesh::template Property_map<Face, Face> m_origin_face;
  typename Mesh::template Property_map<Face, int> m_origin_face_sheet;
};

} // namespace internal
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_INTERNAL_PARTIAL_DOUBLE_COVER_BUILDER_H
