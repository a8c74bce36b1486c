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
#include <CGAL/Foliation_quad_meshing/internal/partial_double_cover_builder.h>

#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <string>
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

  \cgalModels `FoliationDomain` (the surface `mesh()` is `D`)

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
  Status status() const { return m_data.status; }
  /// a sentence describing the construction or why it failed
  const std::string& message() const { return m_data.message; }

  /// `S`: the input, copied and refined as described above
  const Mesh& sheet() const { return m_data.sheet; }
  /// `D`: the partial double cover
  const Mesh& mesh() const { return m_data.cover; }

  /// the tagging used, in `[0, 2^k)` for `k` cornered loops
  int tagging() const { return m_data.tagging; }
  /// the indices of the cornered loops in the feasibility report, in increasing order
  const std::vector<std::size_t>& cornered_loops() const { return m_data.cornered_loops; }
  /// the segments of the cornered loops, loop after loop; those of a loop start at its first corner
  const std::vector<Segment>& segments() const { return m_data.segments; }
  /// the number `a` of glued (tagged) segments
  std::size_t number_of_glued_arcs() const { return m_data.glued_arcs; }
  /// the number of halfedge pairs glued by `stitch_borders()` (one per glued edge of `S`)
  std::size_t number_of_stitched_pairs() const { return m_data.stitched_pairs; }
  /// the number of edges split to avoid duplicate edges after gluing
  std::size_t number_of_split_chords() const { return m_data.split_chords; }
  /// the number of glued edges split because their opposite angle was obtuse
  std::size_t number_of_split_obtuse_edges() const { return m_data.split_obtuse; }
  /// the number of glued edges of `S` still with an obtuse opposite angle (after 8 rounds)
  std::size_t number_of_obtuse_glued_edges() const { return m_data.remaining_obtuse; }

  /// the boundaries of `D`
  const std::vector<Boundary>& boundaries() const { return m_data.boundaries; }
  /// the number of boundaries of `D`
  std::size_t number_of_boundaries() const { return m_data.boundaries.size(); }
  /// the partner of each boundary, in boundary order (the input of `make_metric_star_graph()`)
  std::vector<std::size_t> boundary_partners() const
  {
    std::vector<std::size_t> p;
    for(const Boundary& b : m_data.boundaries) p.push_back(b.partner);
    return p;
  }
  /// the index of the boundary of `D` containing `d`, or `-1` if `d` is interior
  int boundary_of(Vertex d) const { return m_data.cover_boundary[std::size_t(d)]; }

  /// the input vertex that `s` copies, or `boost::graph_traits<TriangleMesh>::null_vertex()` if
  /// `s` was inserted by a split (it then lies on an edge or in a face of the input)
  Input_vertex input_vertex(Vertex s) const { return m_data.sheet_origin[std::size_t(s)]; }
  /// the vertex of `S` for each input vertex
  Vertex sheet_vertex_of_input(Input_vertex v) const { return get(m_data.input_to_sheet, v); }
  /// `true` iff the vertex `s` of `S` lies on a tagged segment (corners included)
  bool is_glued_sheet_vertex(Vertex s) const { return m_data.glued[std::size_t(s)]; }
  /// for a vertex `s` of `S`: the boundary of `D` whose sheet-0 copy contains it (its Dirichlet
  /// boundary in the one-sheet problem), or `-1` if `s` is interior or on a tagged segment
  /// (corners excepted: they belong to their untagged segment's boundary)
  int sheet_boundary_of(Vertex s) const { return m_data.sheet_boundary[std::size_t(s)]; }

  /// the vertex of `S` that `d` covers
  Vertex sheet_vertex(Vertex d) const { return m_data.cover_to_sheet[std::size_t(d)]; }
  /// the sheet of `d`: `0` (the input's orientation) or `1`; `0` for glued vertices
  int sheet_of(Vertex d) const { return m_data.cover_sheet[std::size_t(d)]; }
  /// the vertex of `D` covering `s` on sheet `k`
  Vertex cover_vertex(Vertex s, int k) const { return m_data.sheet_to_cover[2 * std::size_t(s) + std::size_t(k)]; }
  /// `true` iff `d` is a fixed point of the sheet swap, i.e. lies on a glued segment
  bool is_glued(Vertex d) const { return m_data.glued[std::size_t(sheet_vertex(d))]; }
  /// the sheet swap (an orientation-reversing involution of `D`)
  Vertex swap(Vertex d) const { return cover_vertex(sheet_vertex(d), 1 - sheet_of(d)); }

  /// the face of `S` that `f` covers
  Face sheet_face(Face f) const { return m_data.face_to_sheet[std::size_t(f)]; }
  /// the sheet of `f`
  int sheet_of(Face f) const { return m_data.face_sheet[std::size_t(f)]; }
  /// the face of `D` covering `s` on sheet `k`
  Face cover_face(Face s, int k) const { return m_data.sheet_to_face[2 * std::size_t(s) + std::size_t(k)]; }
  /// the sheet swap on faces
  Face swap(Face f) const { return cover_face(sheet_face(f), 1 - sheet_of(f)); }

private:
  // The builder (internal/partial_double_cover_builder.h) fills this plain struct; the only
  // friend, the public function, hands it this cover's, so the construction code never
  // writes the cover's private members itself.
  template <typename TM, typename GT, typename NP>
  friend Status make_partial_double_cover(const TM&, const Feasibility_report<TM>&, Partial_double_cover<TM, GT>&,
                                          const NP&);

  internal::Partial_double_cover_data<TriangleMesh, Mesh, Segment, Boundary> m_data;
};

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
  cover = Cover();
  internal::Partial_double_cover_builder<TriangleMesh, GeomTraits, Cover> builder(tm, report, cover.m_data);
  return builder.build(choose_parameter(get_parameter(np, fqm_np::tagging), 0),
                       choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, tm)));
}

} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_PARTIAL_DOUBLE_COVER_H
