// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Runs every pipeline stage that exists on one mesh and checks the invariants that must hold
// whatever the input: each stage returns a status, and an OK status always comes with a valid
// result. Shared by the libFuzzer harness (fuzz_mesh_io.cpp) and the Boost.Test robustness
// suite (test_robustness.cpp), so a fuzz finding replays in the ordinary test suite.
//
// The checks are written from the documentation of each stage and from topology (Euler
// characteristics, boundary counts), not from the implementation. A new stage plugs in at the
// single place marked "NEW STAGES PLUG IN HERE" in run_pipeline().

#ifndef FQM_PIPELINE_CHECK_H
#define FQM_PIPELINE_CHECK_H

#include <CGAL/Foliation_quad_meshing/feasibility.h>
#include <CGAL/Foliation_quad_meshing/graph_valued_harmonic_map.h>
#include <CGAL/Foliation_quad_meshing/metric_star_graph.h>
#include <CGAL/Foliation_quad_meshing/partial_double_cover.h>
#include <CGAL/corner_preserving_foliation_quad_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <iomanip>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fqm_check {

namespace FQM = CGAL::Foliation_quad_meshing;
using FQM::Status;

struct Pipeline_options
{
  /// the cover, star graph and harmonic maps run only on inputs with at most this many faces
  std::size_t max_faces = 2000;
  /// pass allow_concave_corners(true) to the corner-preserving analysis and the cover
  bool allow_concave = false;
  /// run step 5 (the graph-valued harmonic maps)
  bool harmonic_map = true;
  /// solver budget of step 5 (small, so a fuzz input cannot run for long)
  std::size_t max_factorizations = 12;
  std::size_t max_sweeps = 4000;
  /// a cover status other than OK on a feasible input with corners is a violation
  bool strict_cover = true;
  /// run the entry points (equal weights, to keep a fuzz run short; sequential, see below) on inputs with at most
  /// this many faces, and check the output contract: OK only with a mesh the independent
  /// checker passes, finite numbers in every message
  std::size_t entry_point_max_faces = 400;
  /// the most quads the entry points are let make: a larger size is refused through their
  /// `memory_limit` (Status::MEMORY_LIMIT_EXCEEDED, a path worth fuzzing too). Instrumented, a
  /// run costs about 10 ms per quad, so `number_of_quads(1e6)` or `target_edge_length(0.05)`
  /// on a 2 x 2 plate would otherwise outlast libFuzzer's 10 s timeout (it did, once, in CI).
  /// The default size (about one quad per triangle) is never refused by this bound.
  double entry_point_max_quads = 300;
  /// the size asked of the entry points: 0 the default, 1 `number_of_quads(size)`,
  /// 2 `target_edge_length(size)` (absolute)
  int size_kind = 0;
  double size = 0;
};

/// what one run did; `violations` is empty iff every invariant held
struct Pipeline_result
{
  Status corner_status = Status::OK, plain_status = Status::OK;
  std::vector<Status> cover_status;     // per tagging run (0, 1)
  std::vector<Status> harmonic_status;  // cover maps per tagging, then the plain map
  std::vector<double> harmonic_energy;  // idem (NaN when not run or failed)
  std::vector<Status> entry_status;     // the plain, then the corner-preserving entry point
  std::size_t stages_run = 0;           // number of stage calls made
  std::vector<std::string> violations;
  /// every output that must not depend on the run or on the input's data structure:
  /// statuses, counts, loops (vertex indices), targets, the covers as OFF text, the star
  /// weights, and the harmonic map values (hexadecimal floats)
  std::string canonical;
  /// outputs that may depend on the data structure through summation order (curvatures,
  /// in hexadecimal floats); identical across runs on the same type
  std::string details;

  bool ok() const { return violations.empty(); }
  std::string violation_text() const
  {
    std::string s;
    for(const std::string& v : violations) s += v + "\n";
    return s;
  }
};

namespace detail {

inline std::string hex(double x)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%a", x);
  return buf;
}

class Checker
{
public:
  explicit Checker(Pipeline_result& r) : m_r(r) {}
  void check(bool c, const std::string& what)
  {
    if(!c) m_r.violations.push_back(m_context + what);
  }
  void context(const std::string& c) { m_context = c.empty() ? std::string() : c + ": "; }

private:
  Pipeline_result& m_r;
  std::string m_context;
};

template <typename Mesh>
int chi(const Mesh& m)
{
  return int(vertices(m).size()) - int(edges(m).size()) + int(faces(m).size());
}

template <typename Mesh>
std::size_t border_cycles(const Mesh& m)
{
  std::vector<typename boost::graph_traits<Mesh>::halfedge_descriptor> c;
  CGAL::Polygon_mesh_processing::extract_boundary_cycles(m, std::back_inserter(c));
  return c.size();
}

template <typename Mesh>
std::size_t face_components(const Mesh& m)
{
  auto fcc = get(CGAL::dynamic_face_property_t<std::size_t>(), m);
  return CGAL::Polygon_mesh_processing::connected_components(m, fcc);
}

template <typename Mesh>
bool finite_points(const Mesh& m)
{
  for(auto v : vertices(m)) {
    const auto& p = get(CGAL::vertex_point, m, v);
    if(!(std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y())) &&
         std::isfinite(CGAL::to_double(p.z()))))
      return false;
  }
  return true;
}

// A read-write property map from the vertices of any mesh into a vector, through an index map.
template <typename Key, typename IndexMap>
struct Indexed_star_map
{
  typedef Key key_type;
  typedef FQM::Star_point value_type;
  typedef FQM::Star_point& reference;
  typedef boost::read_write_property_map_tag category;
  IndexMap index;
  std::vector<FQM::Star_point>* values;
  friend FQM::Star_point get(const Indexed_star_map& m, const Key& k) { return (*m.values)[std::size_t(get(m.index, k))]; }
  friend void put(const Indexed_star_map& m, const Key& k, const FQM::Star_point& p) { (*m.values)[std::size_t(get(m.index, k))] = p; }
};

// Cover vertex -> vector slot (Surface_mesh indices convert to integers).
template <typename Vertex>
struct Sm_index_map
{
  typedef Vertex key_type;
  typedef std::size_t value_type;
  typedef std::size_t reference;
  typedef boost::readable_property_map_tag category;
  friend std::size_t get(const Sm_index_map&, const Vertex& v) { return std::size_t(v); }
};

// Checks a harmonic map written to `values` (one per vertex): finite, t in [0, w_e], centre
// canonical; `fixed_leg(i)` is the leg vertex i is fixed to, or -1.
template <typename FixedLeg>
void check_star_values(Checker& c, const FQM::Metric_star_graph& star, const std::vector<FQM::Star_point>& values,
                       FixedLeg fixed_leg)
{
  std::size_t bad_range = 0, bad_center = 0, bad_fixed = 0;
  for(std::size_t i = 0; i < values.size(); ++i) {
    const FQM::Star_point& p = values[i];
    if(p.is_center()) {
      if(p.t != 0) ++bad_center;
    } else if(p.edge >= star.number_of_edges() || !std::isfinite(p.t) || !(p.t >= 0) ||
              !(p.t <= star.weight(p.edge) * (1 + 1e-12))) {
      ++bad_range;
    }
    const int f = fixed_leg(i);
    if(f >= 0 && (p.is_center() || p.edge != std::size_t(f) || !(std::abs(p.t - star.weight(std::size_t(f))) <= 1e-12 * star.weight(std::size_t(f)))))
      ++bad_fixed;
  }
  c.check(bad_range == 0, std::to_string(bad_range) + " map value(s) off the star or non-finite (t outside [0, w_e])");
  c.check(bad_center == 0, std::to_string(bad_center) + " centre value(s) with t != 0");
  c.check(bad_fixed == 0, std::to_string(bad_fixed) + " Dirichlet vertex value(s) not at the end of their leg");
}

inline void check_harmonic_report(Checker& c, const FQM::Harmonic_map_report& h)
{
  const bool written = h.status == Status::OK || h.status == Status::NOT_CONVERGED;
  c.check(h.status == Status::OK || h.status == Status::NOT_CONVERGED || h.status == Status::SOLVER_FAILED ||
            h.status == Status::INVALID_PARAMETER,
          std::string("unexpected harmonic map status ") + FQM::status_name(h.status));
  c.check(h.ok() == (h.status == Status::OK), "Harmonic_map_report::ok() disagrees with its status");
  if(h.status == Status::OK) {
    c.check(std::isfinite(h.energy) && h.energy >= 0, "OK harmonic map with a non-finite or negative energy " + hex(h.energy));
    c.check(h.residual <= 1e-10 * (1 + 1e-9), "OK harmonic map with residual " + hex(h.residual) + " above the default tolerance");
  }
  if(written) {
    for(std::size_t k = 1; k < h.energy_history.size(); ++k)
      if(std::isfinite(h.energy_history[k - 1]))
        c.check(h.energy_history[k] <= h.energy_history[k - 1] * (1 + 1e-12) + 1e-300,
                "the energy history increases at step " + std::to_string(k));
    c.check(h.number_of_free_vertices <= h.number_of_vertices && h.number_of_center_vertices <= h.number_of_free_vertices,
            "inconsistent vertex counts in the harmonic map report");
  }
}

template <typename Mesh>
void check_report(Checker& c, const Mesh& m, const FQM::Feasibility_report<Mesh>& r, FQM::Method method,
                  bool allow_concave)
{
  typedef FQM::Feasibility_report<Mesh> Report;
  c.check(r.method == method, "wrong method recorded");
  c.check(r.ok() == (r.status == Status::OK), "ok() disagrees with status");
  c.check(r.status == Status::OK ? r.failed_conditions.empty()
                                 : (!r.failed_conditions.empty() && r.failed_conditions.front() == r.status),
          "status is not the first failed condition");
  for(std::size_t k = 1; k < r.failed_conditions.size(); ++k)
    c.check(int(r.failed_conditions[k - 1]) < int(r.failed_conditions[k]), "failed_conditions not in Status order");
  for(Status s : r.failed_conditions) c.check(r.failed(s), "failed() disagrees with failed_conditions");
  c.check(!r.message.empty(), "empty message");
  c.check(r.number_of_vertices == vertices(m).size() && r.number_of_edges == edges(m).size() &&
            r.number_of_faces == faces(m).size(),
          "element counts differ from the mesh");
  c.check(r.euler_characteristic == chi(m), "euler_characteristic != V - E + F");

  // Structural claims that an OK status (or a later failed condition) implies.
  // (an isolated vertex is reported as NOT_CONNECTED before the halfedge structure is checked)
  bool isolated = false;
  for(auto v : vertices(m)) isolated = isolated || halfedge(v, m) == boost::graph_traits<Mesh>::null_halfedge();
  if(isolated && r.status != Status::NOT_TRIANGLE_MESH)
    c.check(r.status == Status::NOT_CONNECTED, "a mesh with an isolated vertex not reported as NOT_CONNECTED");
  const bool structural_ok = !isolated && (r.status == Status::OK || int(r.status) > int(Status::DEGENERATE_FACES));
  if(structural_ok) {
    c.check(CGAL::is_valid_polygon_mesh(m) && CGAL::is_triangle_mesh(m), "passed structure checks but is not a valid triangle mesh");
    c.check(finite_points(m), "passed structure checks with a non-finite coordinate");
  }
  const bool topology_ok = r.status == Status::OK || int(r.status) > int(Status::POSITIVE_GENUS);
  if(!topology_ok) return;

  // Topology, recomputed with PMP.
  const std::size_t b = border_cycles(m);
  c.check(r.number_of_components == 1 && face_components(m) == 1, "passed the connectivity check with several components");
  c.check(b >= 1 && r.boundary_loops.size() == b, "boundary loop count differs from PMP's border cycles");
  c.check(r.genus == 0 && 2 - int(b) - r.euler_characteristic == 0, "passed the genus check but chi + b != 2");

  // Loops: documented structure and order.
  const auto vim = CGAL::get_initialized_vertex_index_map(m);
  int sum = 0;
  std::size_t cornered = 0, convex = 0, concave = 0;
  int first_cornered = -1;
  std::size_t previous_first = 0;
  for(std::size_t l = 0; l < r.boundary_loops.size(); ++l) {
    const auto& L = r.boundary_loops[l];
    const std::size_t n = L.halfedges.size();
    c.check(n >= 3 && L.vertices.size() == n && L.curvatures.size() == n && L.targets.size() == n,
            "loop " + std::to_string(l) + ": inconsistent array sizes");
    if(!(L.vertices.size() == n && L.curvatures.size() == n && L.targets.size() == n) || n == 0) continue;
    int lsum = 0;
    std::size_t lconcave = 0;
    std::vector<std::size_t> corners;
    for(std::size_t i = 0; i < n; ++i) {
      c.check(CGAL::is_border(L.halfedges[i], m), "loop halfedge not on the border");
      c.check(source(L.halfedges[i], m) == L.vertices[i], "vertices[i] != source(halfedges[i])");
      c.check(next(L.halfedges[i], m) == L.halfedges[(i + 1) % n], "loop halfedges do not follow next()");
      c.check(std::size_t(get(vim, L.vertices[i])) >= std::size_t(get(vim, L.vertices[0])),
              "loop does not start at its vertex of smallest index");
      const int t = L.targets[i];
      if(method == FQM::Method::PLAIN) c.check(t == 0, "plain method with a non-zero target");
      if(t != 0) corners.push_back(i);
      if(t < 0) ++lconcave;
      if(t > 0) ++convex;
      lsum += t;
    }
    c.check(corners == L.corners, "loop " + std::to_string(l) + ": corners are not the positions of the non-zero targets");
    c.check(lsum == L.sum_of_targets, "loop sum_of_targets wrong");
    c.check(lconcave == L.number_of_concave_corners, "loop concave count wrong");
    if(l > 0) c.check(std::size_t(get(vim, L.vertices[0])) > previous_first, "loops not sorted by first vertex index");
    previous_first = std::size_t(get(vim, L.vertices[0]));
    sum += lsum;
    concave += lconcave;
    if(!corners.empty()) {
      ++cornered;
      if(first_cornered < 0) first_cornered = int(l);
    }
  }
  c.check(sum == r.sum_of_targets, "sum_of_targets != sum over the loops");
  c.check(r.twice_Q == 4 * r.euler_characteristic - r.sum_of_targets, "twice_Q != 4 chi - sum of targets");
  c.check(r.Q() == 0.5 * r.twice_Q && r.Q_is_integral() == (r.twice_Q % 2 == 0), "Q()/Q_is_integral() inconsistent");
  c.check(cornered == r.number_of_cornered_loops && first_cornered == r.cornered_loop, "cornered loop count/index wrong");
  c.check(convex == r.number_of_convex_corners && concave == r.number_of_concave_corners, "corner totals wrong");
  if(r.failed(Status::INVALID_PARAMETER)) return;
  // The method's conditions, each recomputed.
  bool odd = false;
  for(const auto& L : r.boundary_loops) odd = odd || L.corners.size() % 2 != 0;
  c.check(r.failed(Status::Q_NOT_INTEGRAL) == (r.twice_Q % 2 != 0), "Q_NOT_INTEGRAL flag wrong");
  c.check(r.failed(Status::Q_POSITIVE) == (r.twice_Q > 0), "Q_POSITIVE flag wrong");
  c.check(r.failed(Status::ODD_CORNER_COUNT) == odd, "ODD_CORNER_COUNT flag wrong");
  // with allow_concave_corners(true) several cornered loops are served (the metric graph with cycles)
  c.check(r.failed(Status::SEVERAL_CORNERED_LOOPS) == (cornered > 1 && !allow_concave), "SEVERAL_CORNERED_LOOPS flag wrong");
  c.check(r.failed(Status::CONCAVE_CORNERS) == (concave > 0 && !allow_concave), "CONCAVE_CORNERS flag wrong");
  if(method == FQM::Method::PLAIN) c.check(r.ok() == (b >= 2), "plain method: OK iff at least two boundary loops");
  (void)sizeof(Report);
}

template <typename Mesh>
void serialize_report(std::ostringstream& canon, std::ostringstream& det, const Mesh& m,
                      const FQM::Feasibility_report<Mesh>& r)
{
  const auto vim = CGAL::get_initialized_vertex_index_map(m);
  canon << "report " << FQM::status_name(r.status) << " failed";
  for(Status s : r.failed_conditions) canon << ' ' << FQM::status_name(s);
  canon << "\n V " << r.number_of_vertices << " E " << r.number_of_edges << " F " << r.number_of_faces << " chi "
        << r.euler_characteristic << " comp " << r.number_of_components << " genus " << r.genus << " sum_n "
        << r.sum_of_targets << " 2Q " << r.twice_Q << " cornered " << r.number_of_cornered_loops << " first "
        << r.cornered_loop << " convex " << r.number_of_convex_corners << " concave " << r.number_of_concave_corners
        << "\n message " << r.message << "\n";
  for(const auto& L : r.boundary_loops) {
    canon << " loop";
    for(std::size_t i = 0; i < L.vertices.size() && i < L.targets.size(); ++i)
      canon << ' ' << get(vim, L.vertices[i]) << ':' << L.targets[i];
    canon << "\n";
    det << " curvatures";
    for(double k : L.curvatures) det << ' ' << hex(k);
    det << "\n";
  }
}

template <typename Cover>
void check_cover(Checker& c, const Cover& cover, int input_chi, std::size_t input_vertices, std::size_t input_faces,
                 std::size_t input_loops, std::size_t cornered_loops, std::size_t corners_on_loops)
{
  typedef typename Cover::Vertex Vertex;
  typedef typename Cover::Face Face;
  const auto& S = cover.sheet();
  const auto& D = cover.mesh();
  const std::size_t a = cover.number_of_glued_arcs();
  const std::size_t b0 = input_loops - cornered_loops; // corner-free loops: one boundary per sheet

  c.check(a == corners_on_loops / 2 && a >= 1, "number_of_glued_arcs != corners / 2");
  c.check(CGAL::is_valid_polygon_mesh(S) && CGAL::is_triangle_mesh(S), "the sheet S is not a valid triangle mesh");
  c.check(chi(S) == input_chi && border_cycles(S) == input_loops, "the sheet S does not have the input's topology");
  c.check(S.number_of_vertices() >= input_vertices && S.number_of_faces() >= input_faces, "the sheet S lost elements");
  c.check(!S.has_garbage() && !D.has_garbage(), "S or D has garbage");
  c.check(CGAL::is_valid_polygon_mesh(D) && CGAL::is_triangle_mesh(D), "the cover D is not a valid triangle mesh");
  c.check(finite_points(D), "the cover D has a non-finite point");
  c.check(chi(D) == 2 * input_chi - int(a), "chi_D != 2 chi - a (chi_D = " + std::to_string(chi(D)) + ", chi = " +
                                               std::to_string(input_chi) + ", a = " + std::to_string(a) + ")");
  const std::size_t nb = border_cycles(D);
  c.check(nb == a + 2 * b0 && cover.number_of_boundaries() == nb, "the cover does not have a + 2 b0 boundaries");
  c.check(2 - int(nb) - chi(D) == 2 * (int(cornered_loops) - 1), "the cover's genus is not the number of cornered loops - 1");
  c.check(face_components(D) == 1, "the cover is not connected");
  c.check(D.number_of_faces() == 2 * S.number_of_faces(), "the cover does not have twice the faces of S");

  // Vertex maps and the sheet swap.
  std::size_t glued = 0, bad = 0, bad_point = 0, bad_swap = 0;
  for(Vertex s : vertices(S))
    if(cover.is_glued_sheet_vertex(s)) ++glued;
  for(Vertex d : vertices(D)) {
    const Vertex s = cover.sheet_vertex(d);
    if(std::size_t(s) >= S.number_of_vertices()) { ++bad; continue; }
    const int k = cover.sheet_of(d);
    if((k != 0 && k != 1) || cover.cover_vertex(s, k) != d) ++bad;
    if(D.point(d) != S.point(s)) ++bad_point;
    const Vertex sw = cover.swap(d);
    if(std::size_t(sw) >= D.number_of_vertices() || cover.swap(sw) != d || ((sw == d) != cover.is_glued(d)) ||
       D.point(sw) != D.point(d))
      ++bad_swap;
  }
  c.check(bad == 0, std::to_string(bad) + " cover vertices with inconsistent (sheet vertex, sheet) maps");
  c.check(bad_point == 0, std::to_string(bad_point) + " cover vertices not at their sheet vertex's point");
  c.check(bad_swap == 0, std::to_string(bad_swap) + " cover vertices where the sheet swap is not an involution fixing exactly the glued vertices");
  c.check(D.number_of_vertices() == 2 * S.number_of_vertices() - glued, "V_D != 2 V_S - glued vertices");
  std::size_t bad_face = 0;
  for(Face f : faces(D)) {
    const Face g = cover.swap(f);
    if(std::size_t(g) >= D.number_of_faces() || g == f || cover.swap(g) != f || cover.sheet_face(f) != cover.sheet_face(g))
      ++bad_face;
  }
  c.check(bad_face == 0, std::to_string(bad_face) + " cover faces where the face swap is wrong");

  // Boundaries.
  const auto& B = cover.boundaries();
  std::size_t untagged = 0;
  for(const auto& seg : cover.segments()) untagged += seg.tagged ? 0 : 1;
  c.check(cover.segments().size() == corners_on_loops && untagged == a, "segment count or tagging wrong");
  for(std::size_t i = 0; i < B.size(); ++i) {
    const auto& bd = B[i];
    c.check(bd.partner < B.size() && B[bd.partner].partner == i, "boundary partners are not an involution");
    c.check((bd.kind == Cover::Boundary_kind::UNTAGGED_SEGMENT) == (i < a), "boundaries not in the documented order");
    if(bd.kind == Cover::Boundary_kind::UNTAGGED_SEGMENT) c.check(bd.partner == i, "an untagged segment boundary is not swap-invariant");
    else c.check(bd.partner != i, "a corner-free loop boundary is its own partner");
    bool cycle = !bd.halfedges.empty();
    for(std::size_t k = 0; k < bd.halfedges.size() && cycle; ++k) {
      const auto h = bd.halfedges[k];
      cycle = CGAL::is_border(h, D) && next(h, D) == bd.halfedges[(k + 1) % bd.halfedges.size()] &&
              cover.boundary_of(source(h, D)) == int(i);
    }
    c.check(cycle, "boundary " + std::to_string(i) + " is not a border cycle of D labelled with its index");
  }
}

template <typename Cover, typename Input>
void check_cover_input_maps(Checker& c, const Cover& cover, const Input& tm)
{
  std::size_t bad = 0;
  for(auto v : vertices(tm)) {
    const auto s = cover.sheet_vertex_of_input(v);
    if(std::size_t(s) >= cover.sheet().number_of_vertices() || cover.input_vertex(s) != v ||
       cover.sheet().point(s) != get(CGAL::vertex_point, tm, v))
      ++bad;
  }
  c.check(bad == 0, std::to_string(bad) + " input vertices with a wrong sheet vertex");
}

template <typename Cover>
void serialize_cover(std::ostringstream& canon, const Cover& cover)
{
  canon << "cover " << FQM::status_name(cover.status()) << " tagging " << cover.tagging() << " arcs "
        << cover.number_of_glued_arcs() << " stitched " << cover.number_of_stitched_pairs() << " chords "
        << cover.number_of_split_chords() << " obtuse " << cover.number_of_split_obtuse_edges() << " remaining "
        << cover.number_of_obtuse_glued_edges() << " boundaries " << cover.number_of_boundaries() << "\n";
  if(cover.status() != Status::OK) return;
  CGAL::IO::write_OFF(canon, cover.mesh(), CGAL::parameters::stream_precision(17));
  for(const auto& b : cover.boundaries()) {
    canon << "boundary " << int(b.kind) << ' ' << b.input_loop << ' ' << b.segment << ' ' << b.sheet << ' ' << b.partner;
    for(auto h : b.halfedges) canon << ' ' << std::size_t(source(h, cover.mesh()));
    canon << "\n";
  }
  for(auto d : vertices(cover.mesh())) canon << std::size_t(cover.sheet_vertex(d)) << ':' << cover.sheet_of(d) << ' ';
  canon << "\n";
}

inline void serialize_map(std::ostringstream& canon, const FQM::Harmonic_map_report& h,
                          const std::vector<FQM::Star_point>& values)
{
  canon << "harmonic " << FQM::status_name(h.status) << " energy " << hex(h.energy) << " residual " << hex(h.residual)
        << " fact " << h.factorizations << " sweeps " << h.sweeps << " flips " << h.number_of_flips << " clamped "
        << h.number_of_clamped_weights << "\n";
  if(h.status != Status::OK && h.status != Status::NOT_CONVERGED) return;
  for(const auto& p : values) canon << (p.is_center() ? -1 : long(p.edge)) << ':' << hex(p.t) << ' ';
  canon << "\n";
}

} // namespace detail

/*!
  Runs the stages on `tm`: both feasibility analyses; when the corner-preserving one is OK and
  the mesh has at most `opt.max_faces` faces, the partial double cover for taggings 0 and 1,
  their star graphs and (step 5) the cover and one-sheet harmonic maps; when the plain one is
  OK, the plain star graph and harmonic map. Never throws on bad input (an exception escaping
  a stage is recorded as a violation).

  (One function of about 190 lines on purpose: the stages in pipeline order, each followed by
  its invariants, with the one place where new stages plug in; every check it makes is a
  helper above.)
*/
template <typename Mesh>
Pipeline_result run_pipeline(const Mesh& tm, const Pipeline_options& opt = Pipeline_options())
{
  namespace FQMP = FQM::parameters;
  Pipeline_result res;
  detail::Checker c(res);
  std::ostringstream canon, det;
  try {
    // ---- steps 1-2: feasibility, both methods
    c.context("corner-preserving feasibility");
    const auto np_corner = FQMP::allow_concave_corners(opt.allow_concave);
    const FQM::Feasibility_report<Mesh> rc = FQM::analyze_corner_preserving_feasibility(tm, np_corner);
    ++res.stages_run;
    res.corner_status = rc.status;
    detail::check_report(c, tm, rc, FQM::Method::CORNER_PRESERVING, opt.allow_concave);
    detail::serialize_report(canon, det, tm, rc);

    c.context("plain feasibility");
    const FQM::Feasibility_report<Mesh> rp = FQM::analyze_plain_foliation_feasibility(tm);
    ++res.stages_run;
    res.plain_status = rp.status;
    detail::check_report(c, tm, rp, FQM::Method::PLAIN, false);
    detail::serialize_report(canon, det, tm, rp);
    // The two methods share the structural and topological conditions.
    const bool rc_structural = int(rc.status) > int(Status::POSITIVE_GENUS) || rc.ok();
    const bool rp_structural = int(rp.status) > int(Status::POSITIVE_GENUS) || rp.ok();
    c.context("feasibility");
    c.check(rc_structural == rp_structural && (rc_structural || rc.status == rp.status),
            std::string("the two methods disagree on a structural condition: ") + FQM::status_name(rc.status) +
              " vs " + FQM::status_name(rp.status));

    const bool small = faces(tm).size() <= opt.max_faces;

    // ---- steps 3-4 (and 5) for the corner-preserving method
    if(small) {
      for(int tagging = 0; tagging < 2; ++tagging) {
        c.context("cover, tagging " + std::to_string(tagging));
        FQM::Partial_double_cover<Mesh> cover;
        const Status cs = FQM::make_partial_double_cover(
          tm, rc, cover, FQMP::tagging(FQMP::allow_concave_corners(opt.allow_concave), tagging));
        ++res.stages_run;
        res.cover_status.push_back(cs);
        c.check(cs == cover.status(), "returned status differs from cover.status()");
        c.check(!cover.message().empty(), "empty cover message");
        if(!rc.ok()) c.check(cs == rc.status, "an infeasible report did not give its own status");
        else if(rc.cornered_loop < 0) c.check(cs == Status::NO_CORNERS, "a report without corners did not give NO_CORNERS");
        else if(opt.strict_cover) c.check(cs == Status::OK, std::string("feasible input with corners gave ") + FQM::status_name(cs) + ": " + cover.message());
        detail::serialize_cover(canon, cover);
        if(cs != Status::OK) continue;
        c.check(rc.ok() && rc.cornered_loop >= 0, "OK cover from an infeasible report");
        if(!(rc.ok() && rc.cornered_loop >= 0)) continue;
        std::size_t cornered = 0, corners = 0; // several cornered loops with allow_concave_corners(true)
        for(const auto& loop : rc.boundary_loops)
          if(!loop.corners.empty()) { ++cornered; corners += loop.corners.size(); }
        detail::check_cover(c, cover, rc.euler_characteristic, rc.number_of_vertices, rc.number_of_faces,
                            rc.boundary_loops.size(), cornered, corners);
        detail::check_cover_input_maps(c, cover, tm);

        c.context("star graph, tagging " + std::to_string(tagging));
        const FQM::Metric_star_graph star = FQM::make_metric_star_graph(cover);
        ++res.stages_run;
        c.check(star.status == Status::OK, "default star graph not OK: " + star.message);
        c.check(star.number_of_edges() == cover.number_of_boundaries() && num_vertices(star.graph) == star.number_of_edges() + 1 &&
                  star.partner == cover.boundary_partners(),
                "star graph does not match the cover's boundaries");
        for(std::size_t i = 0; i < star.number_of_edges(); ++i) c.check(star.weight(i) == 1., "default weight is not 1");
        canon << "star " << star.number_of_edges() << "\n";

        // ---- step 5 on the cover
        if(opt.harmonic_map && star.status == Status::OK) {
          typedef typename FQM::Partial_double_cover<Mesh>::Vertex Vertex;
          const auto np_hm = FQMP::maximum_number_of_factorizations(CGAL::parameters::number_of_iterations(opt.max_sweeps),
                                                                     opt.max_factorizations);
          c.context("cover harmonic map, tagging " + std::to_string(tagging));
          std::vector<FQM::Star_point> dv(cover.mesh().number_of_vertices());
          const FQM::Harmonic_map_report h = FQM::compute_cover_harmonic_map(
            cover, star, detail::Indexed_star_map<Vertex, detail::Sm_index_map<Vertex> >{{}, &dv}, np_hm);
          ++res.stages_run;
          res.harmonic_status.push_back(h.status);
          res.harmonic_energy.push_back(h.energy);
          detail::check_harmonic_report(c, h);
          if(h.status == Status::OK || h.status == Status::NOT_CONVERGED) {
            detail::check_star_values(c, star, dv, [&](std::size_t i) { return cover.boundary_of(Vertex(typename Vertex::size_type(i))); });
            std::size_t asym = 0;
            for(Vertex d : vertices(cover.mesh())) {
              FQM::Star_point p = dv[std::size_t(d)], q = dv[std::size_t(cover.swap(d))];
              if(!p.is_center()) p.edge = star.partner[p.edge];
              if(p.edge != q.edge || p.t != q.t) ++asym;
            }
            c.check(asym == 0, std::to_string(asym) + " cover vertices where the map is not symmetric under the sheet swap");
          }
          detail::serialize_map(canon, h, dv);

          c.context("one-sheet harmonic map, tagging " + std::to_string(tagging));
          std::vector<FQM::Star_point> sv(cover.sheet().number_of_vertices());
          const FQM::Harmonic_map_report h1 = FQM::compute_one_sheet_harmonic_map(
            cover, star, detail::Indexed_star_map<Vertex, detail::Sm_index_map<Vertex> >{{}, &sv}, np_hm);
          ++res.stages_run;
          detail::check_harmonic_report(c, h1);
          c.check(h1.status == h.status, "one-sheet and cover harmonic maps have different statuses");
          if(h1.status == Status::OK && h.status == Status::OK)
            c.check(std::abs(h.energy - 2 * h1.energy) <= 1e-9 * (1 + std::abs(h.energy)),
                    "cover energy " + detail::hex(h.energy) + " != 2 x one-sheet energy " + detail::hex(h1.energy));
          if(h1.status == Status::OK || h1.status == Status::NOT_CONVERGED)
            detail::check_star_values(c, star, sv, [&](std::size_t i) { return cover.sheet_boundary_of(Vertex(typename Vertex::size_type(i))); });
        }
      }
    }

    // ---- step 4 (and 5) for the plain method
    if(small && rp.ok()) {
      c.context("plain star graph");
      const FQM::Metric_star_graph star = FQM::make_plain_metric_star_graph(rp);
      ++res.stages_run;
      c.check(star.status == Status::OK && star.number_of_edges() == rp.boundary_loops.size(), "plain star graph wrong: " + star.message);
      for(std::size_t i = 0; i < star.partner.size(); ++i) c.check(star.partner[i] == i, "plain star with a swapped leg");
      if(opt.harmonic_map && star.status == Status::OK) {
        c.context("plain harmonic map");
        const auto vim = CGAL::get_initialized_vertex_index_map(tm);
        typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
        std::vector<FQM::Star_point> values(vertices(tm).size());
        const auto np_hm = FQMP::maximum_number_of_factorizations(CGAL::parameters::number_of_iterations(opt.max_sweeps),
                                                                   opt.max_factorizations);
        const FQM::Harmonic_map_report h = FQM::compute_plain_harmonic_map(
          tm, rp, star, detail::Indexed_star_map<vertex_descriptor, decltype(vim)>{vim, &values}, np_hm);
        ++res.stages_run;
        res.harmonic_status.push_back(h.status);
        res.harmonic_energy.push_back(h.energy);
        detail::check_harmonic_report(c, h);
        if(h.status == Status::OK || h.status == Status::NOT_CONVERGED) {
          std::vector<int> fixed(values.size(), -1);
          for(std::size_t l = 0; l < rp.boundary_loops.size(); ++l)
            for(auto v : rp.boundary_loops[l].vertices) fixed[std::size_t(get(vim, v))] = int(l);
          detail::check_star_values(c, star, values, [&](std::size_t i) { return fixed[i]; });
        }
        detail::serialize_map(canon, h, values);
      }
    }

    // ---- the entry points and their output contract
    if(faces(tm).size() <= opt.entry_point_max_faces) {
      // sequential: libFuzzer's coverage counters are not atomic, and threads running the taggings
      // at once add their races to the coverage (a fixed-seed pass still differs from run to run,
      // measured: scripts/run_tests.sh); one core also gives 526 instead of 408 runs per second
      const double quads_bound = (std::max)(double(faces(tm).size()), opt.entry_point_max_quads);
      const auto base = FQMP::parallel_taggings(
        FQMP::memory_limit(FQMP::automatic_star_weights(FQMP::allow_concave_corners(opt.allow_concave), false),
                           FQM::internal::ep_estimated_memory(faces(tm).size(), quads_bound)),
        false);
      for(int corner = 0; corner < 2; ++corner) {
        c.context(std::string(corner ? "corner-preserving" : "plain") + " entry point, size " + std::to_string(opt.size_kind) +
                  " " + detail::hex(opt.size));
        CGAL::Surface_mesh<typename CGAL::Kernel_traits<
          typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::const_type>::value_type>::Kernel::Point_3>
          quads;
        auto call = [&](const auto& np) {
          return corner ? CGAL::corner_preserving_foliation_quad_mesh(tm, quads, np) : CGAL::foliation_quad_mesh(tm, quads, np);
        };
        const auto r = opt.size_kind == 1 ? call(FQMP::number_of_quads(base, opt.size))
                     : opt.size_kind == 2 ? call(FQMP::target_edge_length(base, opt.size))
                                          : call(base);
        ++res.stages_run;
        c.check(!r.message.empty(), "empty message");
        c.check(!std::regex_search(r.message, std::regex("(^|[^a-z])-?(nan|inf)([^a-z]|$)")),
                "a non-finite number in the message: " + r.message);
        if(r.ok()) {
          const FQM::Quad_mesh_quality q = FQM::evaluate_quad_mesh_quality(quads, tm, r.method, FQMP::default_values(),
                                                                           FQMP::allow_concave_corners(opt.allow_concave));
          c.check(q.satisfies_output_contract(), "OK with a mesh the checker refuses: " + q.failed_checks());
        } else if(r.status == Status::QUAD_MESH_CHECK_FAILED) {
          c.check(!r.quality.satisfies_output_contract(), "QUAD_MESH_CHECK_FAILED with a mesh that passes");
          c.check(faces(quads).size() == r.number_of_quads, "the failed mesh is not returned for inspection");
        }
        res.entry_status.push_back(r.status);
        canon << "entry " << corner << " " << FQM::status_name(r.status) << " " << faces(quads).size() << "\n";
      }
    }
  } catch(const std::exception& e) {
    c.context("");
    c.check(false, std::string("exception escaped a stage: ") + e.what());
  } catch(...) {
    c.context("");
    c.check(false, "non-standard exception escaped a stage");
  }
  res.canonical = canon.str();
  res.details = det.str();
  return res;
}

} // namespace fqm_check

#endif // FQM_PIPELINE_CHECK_H
