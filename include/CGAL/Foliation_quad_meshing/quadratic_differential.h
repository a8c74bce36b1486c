// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 6 of the method: the holomorphic quadratic differential of the harmonic map, its
// zeros, the critical graph and the cylinders with their natural coordinates.

#ifndef CGAL_FOLIATION_QUAD_MESHING_QUADRATIC_DIFFERENTIAL_H
#define CGAL_FOLIATION_QUAD_MESHING_QUADRATIC_DIFFERENTIAL_H

#include <CGAL/Foliation_quad_meshing/foliation_domain.h>
#include <CGAL/Foliation_quad_meshing/graph_valued_harmonic_map.h>
#include <CGAL/Foliation_quad_meshing/metric_star_graph.h>
#include <CGAL/Foliation_quad_meshing/metric_tree.h>
#include <CGAL/Foliation_quad_meshing/parameters.h>
#include <CGAL/Foliation_quad_meshing/partial_double_cover.h>
#include <CGAL/Foliation_quad_meshing/status.h>
#include <CGAL/Foliation_quad_meshing/internal/foliation_structure_builder.h>
#include <CGAL/Foliation_quad_meshing/internal/indexed_union_find.h>
#include <CGAL/Foliation_quad_meshing/internal/quadratic_differential_cylinders.h>
#include <CGAL/Foliation_quad_meshing/internal/quadratic_differential_refinement.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstddef>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {

namespace fqm_np {
enum level_tolerance_t { level_tolerance };
} // namespace fqm_np

namespace parameters {
#ifndef DOXYGEN_RUNNING
CGAL_FQM_ADD_NAMED_PARAMETER(level_tolerance, level_tolerance)
#endif
} // namespace parameters

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the kind of a zero of the quadratic differential.
*/
enum class Zero_kind
{
  BRANCH_POINT, ///< a vertex of the zero level set (the preimage of the centre) where three or more critical leaves meet
  SADDLE        ///< a saddle of the height inside a region (a zero of even order, `2` for a simple saddle)
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the foliation structure of a graph-valued harmonic map (step 6 of the method): the
  holomorphic quadratic differential `Phi = (df + i *df)^2`, its zeros, the critical graph,
  the cylinders and, on each cylinder, the natural coordinate `zeta = g + i f` with
  `Phi = dzeta^2`.

  Everything refers to the <em>refined mesh</em> `refined_mesh`, a refinement of the base
  mesh `T` (the triangle mesh the map was given on: the input for the plain method, the
  partial double cover for the corner-preserving method) in which every critical leaf is a
  chain of edges and every triangle belongs to exactly one cylinder. Its vertices map back to
  `T` by `vertex_origins`, its faces by `face_origins`.

  A critical leaf is a level set of the height through a zero, or a closed level set
  separating two cylinders (the level between the two cylinders of an annulus).  The critical
  graph is the union of the critical leaves; its edges, the <em>critical edges</em>, are its
  maximal chains between zeros, or closed loops without a zero.

  \tparam Point_3 the point type of the refined mesh
*/
template <typename Point_3>
struct Foliation_structure
{
  /// the type of the refined mesh
  typedef CGAL::Surface_mesh<Point_3> Mesh;
  /// vertex of the refined mesh
  typedef typename Mesh::Vertex_index Vertex;
  /// halfedge of the refined mesh
  typedef typename Mesh::Halfedge_index Halfedge;
  /// face of the refined mesh
  typedef typename Mesh::Face_index Face;

  /// where a vertex of the refined mesh lies on the base mesh `T`
  struct Vertex_origin
  {
    /// the index of a face of `T` containing it
    std::size_t base_face;
    /// its barycentric coordinates in that face, for the face's vertices in the order of
    /// `halfedges_around_face(halfedge(f))` (targets), starting at `halfedge(f)`
    std::array<double, 3> barycentric;
    /// the index of the vertex of `T` it copies, or `-1` if it was inserted
    long base_vertex;
  };

  /// a zero of the quadratic differential
  struct Zero
  {
    /// its position
    Point_3 point;
    /// its vertex of the refined mesh
    Vertex vertex;
    /// its order `k`: `k + 2` critical leaves (prongs) leave it; `1` for a simple zero
    /// (three regions meet, a valence-6 vertex of the quad mesh), `2` for a simple saddle
    int order;
    /// how it was found
    Zero_kind kind;
    /// `true` iff it lies on the fixed-point set of the involution (a glued segment of the
    /// partial double cover); such a zero counts one half on the input's sheet
    bool on_fixed_point_set;
    /// `true` iff it lies on the boundary of `T`: a reflex corner on a boundary pinned at an
    /// internal node of a tree (`compute_cover_tree_foliation_structure()`). Its order is
    /// `2d - 4` for `d` critical leaves at it, the two boundary edges included (`4` at a
    /// right reflex corner: boundary angle `3 pi` in the natural coordinate), and it counts one
    /// half in `total_order()`
    bool on_boundary = false;
  };

  /// a critical edge: a chain of refined-mesh edges between two zeros, or a closed loop
  struct Critical_edge
  {
    /// its halfedges in order; the <em>left</em> side is the side of their faces
    std::vector<Halfedge> halfedges;
    /// its vertices in order (for a closed loop the first vertex is not repeated)
    std::vector<Vertex> vertices;
    /// its polyline (for a closed loop the first point is not repeated)
    std::vector<Point_3> points;
    /// `true` iff it is a closed loop (no zero on it)
    bool closed;
    /// its level: the centre (`Star_point::center_edge`) or a point `(leg, t)` on a leg (a
    /// saddle's critical level)
    Star_point level;
    /// the cylinders on its left (`0`) and right (`1`) sides (indices in `cylinders`)
    std::array<std::size_t, 2> cylinders;
    /// its flat length measured in each of the two cylinders: the extent of the conjugate
    /// height `g` of that cylinder along it.  The two values agree up to discretisation error.
    std::array<double, 2> lengths;
  };

  /// a cylinder: an edge of the leaf space, foliated by closed leaves `f = const`
  struct Cylinder
  {
    /// the leg of the star its height lies on
    std::size_t leg;
    /// the smallest height realised on it
    double t_min;
    /// the largest height realised on it
    double t_max;
    /// the realised height `t_max - t_min` (not necessarily the star's weight: saddles split legs)
    double height() const { return t_max - t_min; }
    /// the period `L` of the conjugate (signed as computed, see `corner_zeta`)
    double period;
    /// the circumference `|L|`: the flux of `grad f` through any leaf
    double circumference;
    /// the relative least-squares residual of the conjugate,
    /// `sum_faces A |grad g - grad f x n|^2 / sum_faces A |grad f|^2`
    double conjugate_residual;
    /// its faces in the refined mesh
    std::vector<Face> faces;
    /// for each face of `faces`, the natural coordinate `zeta = g + i f` at its three corners (in
    /// the order of `halfedges_around_face(halfedge(f))`, targets), continuous on the cylinder
    /// cut open along `seam`: `g` jumps by `period` across the seam
    std::vector<std::array<std::complex<double>, 3> > corner_zeta;
    /// the vertices of the cylinder, one per refined vertex and face fan (a vertex that the
    /// cylinder's boundary visits twice has two entries)
    std::vector<Vertex> vertices;
    /// `zeta` at each entry of `vertices` (on one side of the seam)
    std::vector<std::complex<double> > zeta;
    /// the halfedges of the refined mesh along the seam, from the lower to the upper side or conversely
    std::vector<Halfedge> seam;
    /// the critical edges (indices in `critical_edges`) on its lower side (`t = t_min`)
    std::vector<std::size_t> lower_edges;
    /// the critical edges on its upper side (`t = t_max`); empty if that side is a boundary of `T`
    std::vector<std::size_t> upper_edges;
    /// the leg of the boundary of `T` forming its upper side, or `-1`
    long boundary;
  };

  /// `Status::OK`; `Status::INVALID_PARAMETER` (the map is not a map to `star` with every boundary
  /// vertex off the centre); `Status::INVALID_FOLIATION` (the critical graph does not cut the
  /// surface into annuli, or a conjugate solve failed); the other fields are then partial
  Status status = Status::INVALID_PARAMETER;
  /// a sentence describing the result or the failure
  std::string message;
  /// the refined mesh (no garbage)
  Mesh refined_mesh;
  /// the value of the map at each refined vertex
  std::vector<Star_point> vertex_values;
  /// where each refined vertex lies on `T`
  std::vector<Vertex_origin> vertex_origins;
  /// the face of `T` containing each refined face
  std::vector<std::size_t> face_origins;
  /// the cylinder of each refined face
  std::vector<std::size_t> face_cylinder;
  /// `true` for each refined edge on the critical graph
  std::vector<bool> edge_is_critical;
  /// the zeros
  std::vector<Zero> zeros;
  /// the critical edges
  std::vector<Critical_edge> critical_edges;
  /// the cylinders
  std::vector<Cylinder> cylinders;
  /// the saddle levels inserted, as points of the star
  std::vector<Star_point> saddle_levels;
  /// the number of critical-graph vertices of degree `0` or `1` (an isolated or dangling
  /// critical leaf: a pole, which a harmonic map to a star does not have; `0` expected)
  std::size_t number_of_poles = 0;
  /// the number of edges split (at the zero level set and at the saddles' levels)
  std::size_t number_of_split_edges = 0;
  /// the number of junction vertices inserted (in triangles whose vertices lie on three legs)
  std::size_t number_of_junction_vertices = 0;
  /// the number of faces with three vertices at the centre (given the region of a neighbouring face)
  std::size_t number_of_center_faces = 0;
  /// seconds spent refining (zero level set, saddles, saddle levels)
  double time_refinement = 0;
  /// seconds spent on the critical graph and the cylinders
  double time_cylinders = 0;
  /// seconds spent computing the conjugates
  double time_conjugate = 0;
  /// total seconds
  double time_total = 0;

  /// `true` iff `status == Status::OK`
  bool ok() const { return status == Status::OK; }
  /// the sum of the orders of the zeros, a boundary zero counting one half (`2 beta - 4` on a
  /// genus-0 surface with `beta` boundaries)
  int total_order() const
  {
    int s = 0;
    for(const Zero& z : zeros) s += z.on_boundary ? z.order / 2 : z.order;
    return s;
  }
};

namespace internal {

// Steps (1)-(5) on W (already holding R = T with values), filling `out`.
// `pinned`, if given, marks the base vertices on pinned boundaries (at a tree's internal
// node): they may be at the centre, and their border edges are critical. `pinned_levels`
// are the levels (leg, t) of the pinned boundaries off the centre: inserted like a saddle's
// level, the critical part being the level's component through the pinned vertices.
template <typename Point_3>
void build_foliation_structure(Refined_foliation<Point_3>& W, const Metric_star_graph& star, double level_tol,
                               bool verbose, Foliation_structure<Point_3>& out,
                               const std::vector<char>* pinned = nullptr,
                               const std::vector<std::pair<int, double> >& pinned_levels = {})
{
  Foliation_structure_builder<Point_3, Foliation_structure<Point_3> >(W, star, level_tol, verbose, out, pinned,
                                                                       pinned_levels).build();
}

template <typename Point_3, typename GetPoint>
void setup_base(Refined_foliation<Point_3>& W, std::size_t nv, GetPoint point)
{
  W.base_points.resize(nv);
  for(std::size_t i = 0; i < nv; ++i) W.base_points[i] = point(i);
  W.base_fixed.assign(nv, 0);
}

// Fills W.R = T (a Surface_mesh with the base indices), the values and the locations.
template <typename Point_3>
void finish_base(Refined_foliation<Point_3>& W)
{
  typedef typename Refined_foliation<Point_3>::Mesh Mesh;
  Mesh& R = W.R;
  W.parent.resize(R.number_of_faces());
  W.base_faces.resize(R.number_of_faces());
  W.loc.resize(R.number_of_vertices());
  W.is_new.assign(R.number_of_vertices(), 0);
  W.junction.assign(R.number_of_vertices(), 0);
  W.fixed.resize(R.number_of_vertices(), 0);
  for(auto f : faces(R)) {
    W.parent[std::size_t(f)] = std::size_t(f);
    int k = 0;
    for(auto h : halfedges_around_face(halfedge(f, R), R)) {
      const std::size_t v = std::size_t(target(h, R));
      W.base_faces[std::size_t(f)][std::size_t(k)] = v;
      Base_location& l = W.loc[v];
      if(l.vertex < 0) {
        l.vertex = long(v);
        l.face = std::size_t(f);
        l.b = {{0., 0., 0.}};
        l.b[std::size_t(k)] = 1;
      }
      ++k;
    }
  }
  for(std::size_t i = 0; i < W.fixed.size(); ++i) W.fixed[i] = W.base_fixed[i];
}

// For compute_cover_tree_foliation_structure(): the graph `tree` read as a star centred at its
// node c: `branch` (the leg of every edge: the components of the graph without c) and
// `branch_length` (the largest height difference to c on every leg); false if a leg does not lie
// on one side of c's height.
inline bool read_tree_as_star(const Metric_tree& tree, std::size_t c, std::vector<long>& branch,
                              std::vector<double>& branch_length)
{
  const std::size_t ne_tree = tree.number_of_edges(), nn_tree = tree.number_of_nodes();
  Indexed_union_find uf(ne_tree); // the edges, joined at every node but c
  for(std::size_t a = 0; a < nn_tree; ++a) {
    if(a == c) continue;
    long first = -1;
    for(std::size_t e = 0; e < ne_tree; ++e)
      if(tree.edge_nodes[e][0] == a || tree.edge_nodes[e][1] == a) {
        if(first < 0) first = long(e);
        else uf.unite(std::size_t(first), e);
      }
  }
  std::vector<std::size_t> root_branch(ne_tree, std::size_t(-1));
  std::vector<int> side;
  branch_length.clear();
  for(std::size_t e = 0; e < ne_tree; ++e) {
    const std::size_t root = uf.find(e);
    if(root_branch[root] == std::size_t(-1)) {
      root_branch[root] = branch_length.size();
      branch_length.push_back(0);
      side.push_back(0);
    }
    const std::size_t b = root_branch[root];
    branch[e] = long(b);
    for(std::size_t a : tree.edge_nodes[e]) {
      const double dh = tree.node_height[a] - tree.node_height[c];
      if(a == c) continue;
      const int sd = dh > 0 ? 1 : -1;
      if(side[b] != 0 && side[b] != sd) return false;
      side[b] = sd;
      branch_length[b] = (std::max)(branch_length[b], std::abs(dh));
    }
  }
  return true;
}

// For compute_cover_tree_foliation_structure(): the centre, an internal node such that every
// component of the graph without it (a leg of the star read off the graph) lies on one side of
// its height, the one of largest degree (first one), with its star (read_tree_as_star()); the
// number of nodes if there is none. The coordinate on a leg is then the height difference to the
// centre, and the other internal nodes are critical levels on their leg.
inline std::size_t tree_star_centre(const Metric_tree& tree, std::vector<long>& branch, std::vector<double>& branch_length)
{
  const std::size_t nn_tree = tree.number_of_nodes();
  std::size_t centre = nn_tree;
  for(std::size_t a = 0; a < nn_tree; ++a)
    if(tree.degree(a) >= 2 && (centre == nn_tree || tree.degree(a) > tree.degree(centre)) &&
       read_tree_as_star(tree, a, branch, branch_length))
      centre = a;
  if(centre != nn_tree) read_tree_as_star(tree, centre, branch, branch_length);
  return centre;
}

// For compute_cover_tree_foliation_structure(): the star point (leg, t) of every vertex of D in
// W (`range`: the longest leg), its glued flag and, in `pinned`, whether it is on a pinned
// boundary; false if a vertex is mapped to an edge outside the tree.
template <typename TriangleMesh, typename GeomTraits, typename Point_3>
bool set_tree_star_values(const Partial_double_cover<TriangleMesh, GeomTraits>& cover, const Metric_tree& tree,
                          const std::vector<Tree_point>& phi, std::size_t centre, const std::vector<long>& branch,
                          double range, Refined_foliation<Point_3>& W, std::vector<char>& pinned)
{
  for(auto d : vertices(cover.mesh())) {
    const Tree_point& p = phi[std::size_t(d)];
    if(p.edge >= tree.number_of_edges()) return false;
    const int b = cover.boundary_of(d);
    const bool on_pinned = b >= 0 && tree.is_pinned(std::size_t(b));
    // a pinned boundary's vertices are exactly at their node
    const double dist = std::abs((on_pinned ? tree.node_height[tree.boundary_node[std::size_t(b)]] : tree.height(p)) -
                                 tree.node_height[centre]);
    const bool at_centre = dist <= 1e-12 * range;
    W.leg.push_back(at_centre ? -1 : int(branch[p.edge]));
    W.t.push_back(at_centre ? 0. : dist);
    W.base_fixed[std::size_t(d)] = cover.is_glued(d) ? 1 : 0;
    pinned[std::size_t(d)] = on_pinned ? 1 : 0;
  }
  return true;
}

// For compute_cover_tree_foliation_structure(): the levels (leg, t) of the internal nodes but
// the centre.
inline std::vector<std::pair<int, double> > tree_pinned_levels(const Metric_tree& tree, std::size_t centre,
                                                               const std::vector<long>& branch)
{
  std::vector<std::pair<int, double> > pinned_levels;
  for(std::size_t a = 0; a < tree.number_of_nodes(); ++a) {
    if(a == centre || tree.degree(a) < 2) continue;
    const Tree_point q = tree.point_at_node(a);
    pinned_levels.emplace_back(int(branch[q.edge]), std::abs(tree.node_height[a] - tree.node_height[centre]));
  }
  return pinned_levels;
}

} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief computes the foliation structure (step 6 of the method) of a map `phi` from a triangle
  mesh `tm` to a metric star graph, normally the harmonic map of `compute_plain_harmonic_map()`
  or `compute_graph_valued_harmonic_map()`.

  On each region `R_e` (the vertices mapped into leg `e`) the height `f = t` is harmonic, and
  `Phi = (df + i *df)^2` is the Hopf differential of the map. The function
  -# refines `tm` so that the zero level set (the preimage of the centre) is a union of edges:
     every edge between two legs is split where the star geodesic between its values crosses
     the centre, and a triangle whose vertices lie on three legs gets a junction vertex at the
     centroid of its three split points. A triangle with its three vertices at the centre is
     given the region of a neighbouring face (`number_of_center_faces` counts them).
  -# finds the piecewise-linear saddles of `f` inside the regions (`2k >= 4` sign changes of
     `f(n) - f(v)` around a vertex, ties broken by vertex index) and inserts each saddle's level
     in its region (splitting the edges that cross it), so that the regions between two critical
     levels ("bridges") are cylinders of their own; a saddle with `2k` sign changes is a zero of
     order `2k - 2`. The leaf space is therefore computed, not assumed to be the star.
  -# takes as critical graph the edges at the centre separating two regions (or inside one) and
     the edges of the level sets through the saddles; the zeros are its vertices of degree
     `d >= 3`, of order `d - 2`.
  -# takes as cylinders the components of faces after cutting along the critical graph, with
     one vertex per face fan where a cylinder's boundary visits a vertex twice (a pinch), and on
     each computes the conjugate height `g`: the least-squares solution of
     `grad g = grad f x n` (so that `zeta = g + i f` is holomorphic for the orientation of `tm`)
     on the cylinder cut open along a seam (a `CGAL::Seam_mesh`), the period `L` across the
     seam being an unknown. `|L|` is the circumference, the flux of `grad f` through the
     cylinder.
  -# measures each critical edge's flat length as the extent of `g` along it, in each of the two
     cylinders it bounds.

  Base indices (see `Foliation_structure::Vertex_origin`) are positions in `vertices(tm)` and
  `faces(tm)`.

  \tparam TriangleMesh a model of `FaceListGraph`
  \tparam StarPointMap a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
          as key type and `Star_point` as value type
  \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  \param tm the triangle mesh the map is defined on
  \param star the star graph
  \param phi the map
  \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below
  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `tm`}
      \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                     as key type and `%Point_3` as value type}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{an instance of a geometric traits class}
      \cgalParamType{a model of `FoliationQuadMeshTraits_3`}
      \cgalParamDefault{a \cgal kernel deduced from the point type}
    \cgalParamNEnd
    \cgalParamNBegin{level_tolerance}
      \cgalParamDescription{relative to the largest star weight: saddles whose heights differ by less are put
        on one level, and vertices of the saddle's region that close to the level are moved onto it
        (instead of splitting an edge next to its endpoint)}
      \cgalParamType{`double`}
      \cgalParamDefault{`1e-9`}
    \cgalParamNEnd
    \cgalParamNBegin{verbose}
      \cgalParamDescription{if `true`, a summary is written to `std::cerr`}
      \cgalParamType{`bool`}
      \cgalParamDefault{`false`}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \pre `tm` is a triangle mesh; every vertex is mapped to a point of `star`, and no boundary vertex to the centre
    (`Status::INVALID_PARAMETER` otherwise).
  \return the foliation structure, with its status
*/
#ifdef DOXYGEN_RUNNING
template <typename TriangleMesh, typename StarPointMap, typename NamedParameters = parameters::Default_named_parameters>
Foliation_structure<Point_3>
#else
// (not for a FoliationDomain, which has its own overloads below)
template <typename TriangleMesh, typename StarPointMap, typename NamedParameters = parameters::Default_named_parameters,
          typename = std::enable_if_t<!internal::Is_foliation_domain<TriangleMesh>::value> >
Foliation_structure<typename internal::Get_traits<TriangleMesh, NamedParameters>::type::Point_3>
#endif
compute_foliation_structure(const TriangleMesh& tm, const Metric_star_graph& star, StarPointMap phi,
                            const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename internal::Get_traits<TriangleMesh, NamedParameters>::type GT;
  typedef typename GT::Point_3 Point_3;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  const auto t0 = std::chrono::steady_clock::now();
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, tm));
  const double tol = choose_parameter(get_parameter(np, fqm_np::level_tolerance), 1e-9);
  const bool verbose = choose_parameter(get_parameter(np, internal_np::verbose), false);
  Foliation_structure<Point_3> out;
  if(star.status != Status::OK || star.number_of_edges() == 0) {
    out.message = "the star graph is not usable";
    return out;
  }
  if(!is_triangle_mesh(tm)) {
    out.message = "the mesh is not a triangle mesh";
    return out;
  }
  internal::Refined_foliation<Point_3> W;
  auto index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  std::vector<vertex_descriptor> vs;
  for(vertex_descriptor v : vertices(tm)) {
    put(index, v, vs.size());
    vs.push_back(v);
  }
  internal::setup_base(W, vs.size(), [&](std::size_t i) { return Point_3(get(vpm, vs[i])); });
  typedef typename internal::Refined_foliation<Point_3>::Mesh Mesh;
  for(std::size_t i = 0; i < vs.size(); ++i) {
    W.R.add_vertex(W.base_points[i]);
    const Star_point p = get(phi, vs[i]);
    W.leg.push_back(p.is_center() ? -1 : int(p.edge));
    W.t.push_back(p.is_center() ? 0. : p.t);
  }
  for(auto f : faces(tm)) {
    std::array<typename Mesh::Vertex_index, 3> t;
    int k = 0;
    for(auto h : halfedges_around_face(halfedge(f, tm), tm))
      t[std::size_t(k++)] = typename Mesh::Vertex_index(typename Mesh::size_type(get(index, target(h, tm))));
    if(W.R.add_face(t[0], t[1], t[2]) == Mesh::null_face()) {
      out.message = "the mesh could not be copied (not a manifold oriented mesh)";
      return out;
    }
  }
  internal::finish_base(W);
  internal::build_foliation_structure(W, star, tol, verbose, out);
  out.time_total = internal::seconds_since(t0);
  return out;
}

namespace internal {
// What the foliations of a map on a cover (to the star, to a metric tree) start with: the level
// tolerance and verbosity of `np`, and `false`, the reason in `out`, if the cover is not usable.
template <typename TriangleMesh, typename GeomTraits, typename NamedParameters, typename Point_3>
bool cover_foliation_inputs(const Partial_double_cover<TriangleMesh, GeomTraits>& cover, const NamedParameters& np,
                            double& tol, bool& verbose, Foliation_structure<Point_3>& out)
{
  tol = parameters::choose_parameter(parameters::get_parameter(np, fqm_np::level_tolerance), 1e-9);
  verbose = parameters::choose_parameter(parameters::get_parameter(np, internal_np::verbose), false);
  if(cover.status() == Status::OK) return true;
  out.message = "the partial double cover is not usable: " + cover.message();
  return false;
}

// The refinement's base mesh: the cover's mesh `D`, base indices its Surface_mesh indices.
template <typename TriangleMesh, typename GeomTraits, typename Point_3>
void set_cover_base(const Partial_double_cover<TriangleMesh, GeomTraits>& cover, Refined_foliation<Point_3>& W)
{
  typedef typename Partial_double_cover<TriangleMesh, GeomTraits>::Vertex Vertex;
  const auto& D = cover.mesh();
  setup_base(W, D.number_of_vertices(),
             [&](std::size_t i) { return D.point(Vertex(typename CGAL::Surface_mesh<Point_3>::size_type(i))); });
  W.R = D;
}
} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief computes the foliation structure of a map on a partial double cover (the
  corner-preserving method), e.g. the map of `compute_cover_harmonic_map()`.

  This is `compute_foliation_structure()` on `T = cover.mesh()` (base indices are the cover's
  `Surface_mesh` indices), with the sheet swap's fixed points (the glued segments) marked: a
  zero on a glued segment has `on_fixed_point_set == true`. Where a corner-free loop's region
  reaches a glued segment, that part of the segment lies at the centre and is a critical leaf
  between the loop's regions on the two sheets, ending in zeros on the glued segment.
  The refinement depends only on the geometry and the values, so that the structure is symmetric
  under the sheet swap when the map is (zeros come in swapped pairs or lie on glued segments).
  A zero of order `k` on `D` off the glued segments has a mirror image; one on a glued segment
  counts one half on the input's sheet (it is its own mirror image).

  \tparam TriangleMesh, GeomTraits the cover's template parameters
  \tparam StarPointMap a model of `ReadablePropertyMap` with `Partial_double_cover<TriangleMesh, GeomTraits>::Vertex`
          as key type and `Star_point` as value type
  \param cover the partial double cover
  \param star its star
  \param phi the map on the vertices of `cover.mesh()`
  \param np the named parameters `level_tolerance` and `verbose` of `compute_foliation_structure()`
  \return the foliation structure, with its status
*/
template <typename TriangleMesh, typename GeomTraits, typename StarPointMap,
          typename NamedParameters = parameters::Default_named_parameters>
Foliation_structure<typename GeomTraits::Point_3>
compute_cover_foliation_structure(const Partial_double_cover<TriangleMesh, GeomTraits>& cover,
                                  const Metric_star_graph& star, StarPointMap phi,
                                  const NamedParameters& np = parameters::default_values())
{
  typedef typename GeomTraits::Point_3 Point_3;
  const auto t0 = std::chrono::steady_clock::now();
  double tol = 0;
  bool verbose = false;
  Foliation_structure<Point_3> out;
  if(!internal::cover_foliation_inputs(cover, np, tol, verbose, out)) return out;
  if(star.status != Status::OK || star.number_of_edges() != cover.number_of_boundaries()) {
    out.message = "the star graph does not have one edge per boundary of the cover";
    return out;
  }
  const auto& D = cover.mesh();
  internal::Refined_foliation<Point_3> W;
  internal::set_cover_base(cover, W);
  for(auto d : vertices(D)) {
    const Star_point p = get(phi, d);
    W.leg.push_back(p.is_center() ? -1 : int(p.edge));
    W.t.push_back(p.is_center() ? 0. : p.t);
    W.base_fixed[std::size_t(d)] = cover.is_glued(d) ? 1 : 0;
  }
  internal::finish_base(W);
  internal::build_foliation_structure(W, star, tol, verbose, out);
  out.time_total = internal::seconds_since(t0);
  return out;
}


/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief computes the foliation structure of a map from a partial double cover into a metric
  tree whose internal nodes carry pinned boundaries (reflex corners:
  `compute_reflex_corner_foliation()` and `compute_cover_tree_harmonic_map()`): trees (one
  cornered loop: L, T, U, staircases) and graphs with cycles (several cornered loops: plates
  with rectangular holes).

  The graph is read as a star centred at an internal node `c`: the components of the graph
  without `c` are the legs, and `c` is chosen (of largest degree, first one) so that each leg
  lies on one side of its height; a point of a leg is at the height difference to `c`, and the
  level of every other internal node is inserted like the critical level of a saddle, its
  critical part being the level's component through the pinned boundary. Left and right of a
  rectangular hole the two cylinders are then on the same leg, separated by the hole. The
  structure is then that of `compute_cover_foliation_structure()`, with these differences: the
  vertices of the pinned boundaries of `D` lie on critical levels, their border edges
  are critical edges (with one cylinder, on their only side), and a reflex corner is a zero on
  the boundary (`Foliation_structure::Zero::on_boundary`) with two critical leaves into the
  surface besides its two boundary edges: order `4`, counting `2` in
  `Foliation_structure::total_order()`, so that the total is `-2 chi(D)`. The cylinders are
  the regions between the critical levels: on an L, the two cylinders below and above the
  reflex level.

  \param cover the partial double cover, without corner-free loops
  \param tree the leaf-space graph, connected, with an internal node
  \param phi the map on the vertices of `cover.mesh()` (indexed by the vertex index)
  \param np the named parameters `level_tolerance` and `verbose` of `compute_foliation_structure()`
  \return the foliation structure; `Status::INVALID_PARAMETER` if no internal node has every leg
    on one side of its height, or the map does not fit the graph
*/
template <typename TriangleMesh, typename GeomTraits, typename NamedParameters = parameters::Default_named_parameters>
Foliation_structure<typename GeomTraits::Point_3>
compute_cover_tree_foliation_structure(const Partial_double_cover<TriangleMesh, GeomTraits>& cover,
                                       const Metric_tree& tree, const std::vector<Tree_point>& phi,
                                       const NamedParameters& np = parameters::default_values())
{
  typedef typename GeomTraits::Point_3 Point_3;
  const auto t0 = std::chrono::steady_clock::now();
  double tol = 0;
  bool verbose = false;
  Foliation_structure<Point_3> out;
  if(!internal::cover_foliation_inputs(cover, np, tol, verbose, out)) return out;
  const auto& D = cover.mesh();
  if(tree.status != Status::OK || !tree.is_connected() || tree.boundary_node.size() != cover.number_of_boundaries() ||
     phi.size() != D.number_of_vertices()) {
    out.message = "the tree does not fit the cover (one boundary node per boundary of the cover, one point per vertex of D)";
    return out;
  }
  std::vector<long> branch(tree.number_of_edges(), -1);
  std::vector<double> branch_length;
  const std::size_t centre = internal::tree_star_centre(tree, branch, branch_length);
  if(centre == tree.number_of_nodes()) {
    out.message = "the graph has no internal node whose legs each lie on one side of its height: " + tree.describe();
    return out;
  }
  const Metric_star_graph star =
    make_metric_star_graph(internal::identity_partners(branch_length.size()), parameters::boundary_weights(branch_length));
  if(star.status != Status::OK) {
    out.message = "the tree's edge lengths are unusable: " + star.message;
    return out;
  }
  double range = 0;
  for(double w : branch_length) range = (std::max)(range, w);
  internal::Refined_foliation<Point_3> W;
  internal::set_cover_base(cover, W);
  std::vector<char> pinned(D.number_of_vertices(), 0);
  if(!internal::set_tree_star_values(cover, tree, phi, centre, branch, range, W, pinned)) {
    out.message = "a vertex is mapped to an edge outside the tree";
    return out;
  }
  const std::vector<std::pair<int, double> > pinned_levels = internal::tree_pinned_levels(tree, centre, branch);
  internal::finish_base(W);
  internal::build_foliation_structure(W, star, tol, verbose, out, &pinned, pinned_levels);
  out.time_total = internal::seconds_since(t0);
  return out;
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief step 6 on the plain method's domain (`FoliationDomain`): the foliation structure of a
  map from the input to the star; this is `compute_foliation_structure(domain.mesh(), star, phi, np)`.

  \tparam StarPointMap a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
          as key type and `Star_point` as value type
  \param domain the input with its feasibility analysis
  \param star the star
  \param phi the map, e.g. from `compute_harmonic_map(domain, star, phi)`
  \param np the named parameters of `compute_foliation_structure()` on a mesh
*/
template <typename TriangleMesh, typename StarPointMap, typename NamedParameters = parameters::Default_named_parameters>
#ifdef DOXYGEN_RUNNING
Foliation_structure<Point_3>
#else
Foliation_structure<typename internal::Get_traits<TriangleMesh, NamedParameters>::type::Point_3>
#endif
compute_foliation_structure(const Plain_foliation_domain<TriangleMesh>& domain, const Metric_star_graph& star,
                            StarPointMap phi, const NamedParameters& np = parameters::default_values())
{
  return compute_foliation_structure(domain.mesh(), star, phi, np);
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief step 6 on the corner-preserving method's domain (`FoliationDomain`), the partial double
  cover, for a map into the star; this is `compute_cover_foliation_structure(cover, star, phi, np)`.

  \tparam StarPointMap a model of `ReadablePropertyMap` with `Partial_double_cover<TriangleMesh, GeomTraits>::Vertex`
          as key type and `Star_point` as value type
  \param cover the partial double cover
  \param star its star
  \param phi the map on the vertices of `cover.mesh()`
  \param np the named parameters `level_tolerance` and `verbose` of `compute_foliation_structure()`
*/
template <typename TriangleMesh, typename GeomTraits, typename StarPointMap,
          typename NamedParameters = parameters::Default_named_parameters>
Foliation_structure<typename GeomTraits::Point_3>
compute_foliation_structure(const Partial_double_cover<TriangleMesh, GeomTraits>& cover, const Metric_star_graph& star,
                            StarPointMap phi, const NamedParameters& np = parameters::default_values())
{
  return compute_cover_foliation_structure(cover, star, phi, np);
}

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief step 6 on the partial double cover for a map into a metric tree or graph (reflex corners,
  user manual section "Target Graphs beyond the Star"); this is
  `compute_cover_tree_foliation_structure(cover, tree, phi, np)`.

  \param cover the partial double cover, without corner-free loops
  \param tree the leaf-space graph
  \param phi the map on the vertices of `cover.mesh()` (indexed by the vertex index)
  \param np the named parameters `level_tolerance` and `verbose` of `compute_foliation_structure()`
*/
template <typename TriangleMesh, typename GeomTraits, typename NamedParameters = parameters::Default_named_parameters>
Foliation_structure<typename GeomTraits::Point_3>
compute_foliation_structure(const Partial_double_cover<TriangleMesh, GeomTraits>& cover, const Metric_tree& tree,
                            const std::vector<Tree_point>& phi, const NamedParameters& np = parameters::default_values())
{
  return compute_cover_tree_foliation_structure(cover, tree, phi, np);
}

} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_QUADRATIC_DIFFERENTIAL_H
