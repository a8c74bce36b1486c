// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reliability (issue 6): a structured fuzzer over every stage that exists, determinism, and
// the fuzz corpus and crash reproducers replayed as regression tests.
//
// The structured fuzzer perturbs valid meshes deterministically (CGAL::Random, fixed seeds):
// jittered coordinates, flipped and deleted faces (rebuilt through Euler::add_face, which
// refuses what it cannot build), duplicated vertices, collapsed edges, merged points,
// non-finite and overflowing coordinates, similarity transforms at scales 1e-9 and 1e9, and
// translations far from the origin, on CGAL::Surface_mesh and CGAL::Polyhedron_3. Every run
// goes through fqm_check::run_pipeline (fuzz/fqm_pipeline_check.h), which asserts that each
// stage returns a status and that an OK status always comes with a valid result.

#define BOOST_TEST_MODULE test_robustness
#include <boost/test/unit_test.hpp>

#include "fqm_test_meshes.h"
#include "fuzz/fqm_fuzz_input.h"
#include "fuzz/fqm_pipeline_check.h"

#include <CGAL/Random.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {
// lets Boost.Test print statuses in failed assertions (found by ADL)
inline std::ostream& boost_test_print_type(std::ostream& os, Status s) { return os << status_name(s); }
} // namespace Foliation_quad_meshing
} // namespace CGAL

namespace FQM = CGAL::Foliation_quad_meshing;
using FQM::Status;
using fqm_check::Pipeline_result;
using namespace fqm_test;

namespace {

// ------------------------------------------------------------------ inputs

struct Base
{
  std::string name;
  Soup soup;
};

// Small valid inputs covering every feasibility outcome of a valid mesh.
const std::vector<Base>& bases()
{
  static const std::vector<Base> b = [] {
    std::vector<Base> v;
    v.push_back({"grid", rectangle_grid(2, 1, 8, 4)});
    v.push_back({"one-hole plate", planar_domain(rectangle(2, 1), {circle(1, 0.5, 0.25, 16)}, 0.2)});
    v.push_back({"two-hole plate", planar_domain(rectangle(3, 1), {circle(0.8, 0.5, 0.25, 16), circle(2.2, 0.5, 0.2, 16)}, 0.25)});
    v.push_back({"L shape", l_shape(0.3)});
    v.push_back({"disk", disk(1, 16, 0.35)});
    v.push_back({"annulus", annulus(0.5, 1.2, 16, 0.3)});
    v.push_back({"saddle grid", mapped(rectangle_grid(2, 1, 8, 4), [](const Point_3& p) { return on_saddle(p, 0.4, 1, 0.5); })});
    v.push_back({"one-hole plate on a cylinder",
                 mapped(planar_domain(rectangle(2, 1), {circle(1, 0.5, 0.25, 16)}, 0.2), [](const Point_3& p) { return on_cylinder(p, 1.5); })});
    return v;
  }();
  return b;
}

double mean_edge_length(const Soup& s)
{
  double l = 0;
  std::size_t n = 0;
  for(const auto& f : s.faces)
    for(std::size_t k = 0; k < f.size(); ++k) {
      l += std::sqrt(CGAL::squared_distance(s.points[f[k]], s.points[f[(k + 1) % f.size()]]));
      ++n;
    }
  return n ? l / double(n) : 1;
}

// Builds the mesh face by face with Euler::add_face; a face it refuses (a non-manifold or
// inconsistently oriented combination) is left out.
template <typename Mesh>
Mesh build_by_faces(const Soup& s, std::size_t* refused = nullptr)
{
  Mesh m;
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  std::vector<vertex_descriptor> vs;
  for(const auto& p : s.points) vs.push_back(add_vertex(p, m));
  std::size_t r = 0;
  for(const auto& f : s.faces) {
    std::vector<vertex_descriptor> fv;
    for(auto i : f) fv.push_back(vs[i]);
    if(CGAL::Euler::add_face(fv, m) == boost::graph_traits<Mesh>::null_face()) ++r;
  }
  if(refused) *refused = r;
  return m;
}

// ------------------------------------------------------------------ perturbations

typedef std::function<Soup(const Soup&, CGAL::Random&)> Soup_perturbation;

Soup jitter(const Soup& s, CGAL::Random& rng, double xy, double z)
{
  Soup t = s;
  const double h = mean_edge_length(s);
  for(auto& p : t.points)
    p = Point_3(p.x() + xy * h * rng.get_double(-1, 1), p.y() + xy * h * rng.get_double(-1, 1), p.z() + z * h * rng.get_double(-1, 1));
  return t;
}

Soup flip_faces(const Soup& s, CGAL::Random& rng, int k)
{
  Soup t = s;
  for(int i = 0; i < k; ++i) {
    auto& f = t.faces[std::size_t(rng.get_int(0, int(t.faces.size())))];
    std::reverse(f.begin(), f.end());
  }
  return t;
}

Soup delete_faces(const Soup& s, CGAL::Random& rng, int k)
{
  Soup t = s;
  for(int i = 0; i < k && t.faces.size() > 1; ++i) t.faces.erase(t.faces.begin() + rng.get_int(0, int(t.faces.size())));
  return t;
}

// k vertices get a copy at the same point, used by a random subset of their faces: the mesh
// is cut open there (or gets a non-manifold configuration that add_face refuses).
Soup duplicate_vertices(const Soup& s, CGAL::Random& rng, int k)
{
  Soup t = s;
  for(int i = 0; i < k; ++i) {
    const std::size_t v = std::size_t(rng.get_int(0, int(s.points.size())));
    const std::size_t copy = t.points.size();
    t.points.push_back(t.points[v]);
    for(auto& f : t.faces)
      for(auto& j : f)
        if(j == v && rng.get_bool()) j = copy;
  }
  return t;
}

// A vertex moved onto a neighbour: the triangles they share become degenerate.
Soup merge_points(const Soup& s, CGAL::Random& rng)
{
  Soup t = s;
  const auto& f = t.faces[std::size_t(rng.get_int(0, int(t.faces.size())))];
  t.points[f[0]] = t.points[f[1]];
  return t;
}

Soup similarity(const Soup& s, CGAL::Random& rng, double scale, double offset)
{
  // a random rotation (unit quaternion), then scale, then a translation by `offset` along (1, 2, 3)
  double q[4];
  double n = 0;
  for(double& c : q) { c = rng.get_double(-1, 1); n += c * c; }
  n = std::sqrt(n);
  for(double& c : q) c /= n;
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double R[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                          {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                          {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
  Soup t = s;
  for(auto& p : t.points) {
    const double a[3] = {p.x(), p.y(), p.z()};
    double b[3];
    for(int i = 0; i < 3; ++i) b[i] = scale * (R[i][0] * a[0] + R[i][1] * a[1] + R[i][2] * a[2]) + offset * (i + 1);
    p = Point_3(b[0], b[1], b[2]);
  }
  return t;
}

Soup scaled(const Soup& s, double scale)
{
  return mapped(s, [scale](const Point_3& p) { return Point_3(scale * p.x(), scale * p.y(), scale * p.z()); });
}

template <typename Mesh>
std::string mesh_name();
template <> std::string mesh_name<Surface_mesh>() { return "Surface_mesh"; }
template <> std::string mesh_name<Polyhedron>() { return "Polyhedron_3"; }

template <typename Mesh>
Pipeline_result run_and_check(const Mesh& m, const std::string& what,
                              const fqm_check::Pipeline_options& opt = fqm_check::Pipeline_options())
{
  const Pipeline_result r = fqm_check::run_pipeline(m, opt);
  BOOST_TEST_INFO(what << " on " << mesh_name<Mesh>());
  BOOST_TEST(r.ok(), r.violation_text());
  BOOST_TEST(r.stages_run >= 2u);
  return r;
}

// Runs a soup built by add_face on both mesh types; the two must give the same outputs.
void run_both(const Soup& s, const std::string& what)
{
  const Pipeline_result a = run_and_check(build_by_faces<Surface_mesh>(s), what);
  const Pipeline_result b = run_and_check(build_by_faces<Polyhedron>(s), what);
  BOOST_TEST_INFO(what);
  BOOST_TEST((a.canonical == b.canonical), "Surface_mesh and Polyhedron_3 give different outputs");
}

std::string statuses(const Pipeline_result& r)
{
  std::ostringstream s;
  s << FQM::status_name(r.corner_status) << '/' << FQM::status_name(r.plain_status);
  for(Status c : r.cover_status) s << " cover:" << FQM::status_name(c);
  for(Status h : r.harmonic_status) s << " map:" << FQM::status_name(h);
  return s.str();
}

} // namespace

// ---------------------------------------------------------------- structured fuzzer

BOOST_AUTO_TEST_SUITE(structured_fuzzer)

// Every base mesh, unperturbed: valid results, and the same outputs on both mesh types.
BOOST_AUTO_TEST_CASE(valid_inputs)
{
  std::size_t covers = 0, maps = 0;
  for(const Base& b : bases()) {
    const Pipeline_result a = run_and_check(to_mesh<Surface_mesh>(b.soup), b.name);
    const Pipeline_result p = run_and_check(to_mesh<Polyhedron>(b.soup), b.name);
    BOOST_TEST_INFO(b.name);
    BOOST_TEST((a.canonical == p.canonical));
    for(Status c : a.cover_status) covers += c == Status::OK;
    for(Status h : a.harmonic_status) maps += h == Status::OK;
    BOOST_TEST_MESSAGE(b.name << ": " << statuses(a));
  }
  // the bases must exercise the later stages, or the perturbations below test little
  BOOST_TEST(covers >= 8u);
  BOOST_TEST(maps >= 10u);
}

BOOST_AUTO_TEST_CASE(jittered_coordinates)
{
  for(const Base& b : bases())
    for(unsigned seed = 1; seed <= 8; ++seed) {
      CGAL::Random rng(seed);
      run_both(jitter(b.soup, rng, 0.05, 0), b.name + " jitter xy 0.05, seed " + std::to_string(seed));
      run_both(jitter(b.soup, rng, 0, 0.3), b.name + " jitter z 0.3, seed " + std::to_string(seed));
      run_both(jitter(b.soup, rng, 0.45, 0.1), b.name + " jitter 0.45 (folds), seed " + std::to_string(seed));
    }
}

BOOST_AUTO_TEST_CASE(flipped_deleted_and_duplicated)
{
  for(const Base& b : bases())
    for(unsigned seed = 1; seed <= 8; ++seed) {
      CGAL::Random rng(100 + seed);
      const std::string tag = ", seed " + std::to_string(seed);
      run_both(flip_faces(b.soup, rng, 1), b.name + " one flipped face" + tag);
      run_both(flip_faces(b.soup, rng, 5), b.name + " five flipped faces" + tag);
      run_both(delete_faces(b.soup, rng, 1), b.name + " one deleted face" + tag);
      run_both(delete_faces(b.soup, rng, 8), b.name + " eight deleted faces" + tag);
      run_both(duplicate_vertices(b.soup, rng, 1), b.name + " one duplicated vertex" + tag);
      run_both(duplicate_vertices(b.soup, rng, 4), b.name + " four duplicated vertices" + tag);
    }
}

// Inputs whose status is known exactly: the first failed structural condition.
BOOST_AUTO_TEST_CASE(known_failures)
{
  for(const Base& b : bases()) {
    CGAL::Random rng(7);
    {
      Soup s = b.soup;
      s.points.push_back(s.points.front()); // an unreferenced duplicate: an isolated vertex
      // an isolated vertex is a component of its own
      for(const Pipeline_result& r : {run_and_check(build_by_faces<Surface_mesh>(s), b.name + " isolated duplicate"),
                                      run_and_check(build_by_faces<Polyhedron>(s), b.name + " isolated duplicate")})
        for(Status st : {r.corner_status, r.plain_status})
          BOOST_TEST((st == Status::NOT_CONNECTED), FQM::status_name(st));
    }
    {
      const Soup s = merge_points(b.soup, rng);
      for(const Pipeline_result& r : {run_and_check(to_mesh<Surface_mesh>(s), b.name + " merged points"),
                                      run_and_check(to_mesh<Polyhedron>(s), b.name + " merged points")}) {
        BOOST_TEST(r.corner_status == Status::DEGENERATE_FACES);
        BOOST_TEST(r.plain_status == Status::DEGENERATE_FACES);
      }
    }
    for(double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
      Soup s = b.soup;
      s.points[s.points.size() / 2] = Point_3(0.5, bad, 0);
      const auto r = run_and_check(to_mesh<Polyhedron>(s), b.name + " non-finite coordinate");
      BOOST_TEST(r.corner_status == Status::NON_FINITE_COORDINATES);
      BOOST_TEST(r.plain_status == Status::NON_FINITE_COORDINATES);
    }
  }
}

// Collapses up to k interior edges (both endpoints interior, link condition satisfied), the
// same ones (by vertex index) whatever the mesh type; returns the number collapsed.
template <typename Mesh>
std::size_t collapse_interior_edges(Mesh& m, const Soup& s, CGAL::Random& rng, int k)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  std::vector<vertex_descriptor> vs(vertices(m).begin(), vertices(m).end());
  std::vector<bool> removed(vs.size(), false);
  std::size_t collapsed = 0;
  for(int attempt = 0; attempt < 4 * k && collapsed < std::size_t(k); ++attempt) {
    const auto& f = s.faces[std::size_t(rng.get_int(0, int(s.faces.size())))];
    const std::size_t i = f[0], j = f[1];
    if(removed[i] || removed[j] || CGAL::is_border(vs[i], m) || CGAL::is_border(vs[j], m)) continue;
    const auto h = halfedge(vs[i], vs[j], m);
    if(!h.second || !CGAL::Euler::does_satisfy_link_condition(edge(h.first, m), m)) continue;
    const vertex_descriptor kept = CGAL::Euler::collapse_edge(edge(h.first, m), m);
    removed[kept == vs[i] ? j : i] = true;
    ++collapsed;
  }
  return collapsed;
}

BOOST_AUTO_TEST_CASE(collapsed_edges)
{
  // Euler::collapse_edge leaves flipped or sliver triangles around the kept vertex. On a
  // Surface_mesh the removed elements stay as garbage until collect_garbage(); the stages are
  // run after it (see the disabled reproducer BUG_surface_mesh_with_garbage below for before).
  for(const Base& b : bases())
    for(unsigned seed = 1; seed <= 4; ++seed) {
      const std::string tag = b.name + " collapsed edges, seed " + std::to_string(seed);
      CGAL::Random rng_s(200 + seed), rng_p(200 + seed);
      Surface_mesh sm = to_mesh<Surface_mesh>(b.soup);
      Polyhedron ph = to_mesh<Polyhedron>(b.soup);
      const std::size_t cs = collapse_interior_edges(sm, b.soup, rng_s, 6);
      const std::size_t cp = collapse_interior_edges(ph, b.soup, rng_p, 6);
      BOOST_TEST(cs == cp);
      BOOST_TEST(cs > 0u);
      sm.collect_garbage();
      run_and_check(ph, tag);
      run_and_check(sm, tag);
    }
}

// A similarity transform (rotation, uniform scale 1e-9 or 1e9) changes no status, and the
// harmonic map energies are scale-invariant (the Dirichlet energy of a map to a fixed star is
// invariant under a similarity of the domain).
BOOST_AUTO_TEST_CASE(extreme_scales_keep_statuses)
{
  for(const Base& b : bases()) {
    const Pipeline_result ref = run_and_check(to_mesh<Surface_mesh>(b.soup), b.name);
    for(double scale : {1e-9, 1e9}) {
      CGAL::Random rng(300);
      const std::string tag = b.name + " scale " + std::to_string(scale);
      std::vector<Pipeline_result> runs;
      runs.push_back(run_and_check(to_mesh<Surface_mesh>(scaled(b.soup, scale)), tag));
      runs.push_back(run_and_check(to_mesh<Polyhedron>(scaled(b.soup, scale)), tag));
      runs.push_back(run_and_check(to_mesh<Surface_mesh>(similarity(b.soup, rng, scale, 0)), tag + " rotated"));
      for(const Pipeline_result& r : runs) {
        BOOST_TEST_INFO(tag);
        BOOST_TEST(statuses(r) == statuses(ref));
        BOOST_TEST_REQUIRE(r.harmonic_energy.size() == ref.harmonic_energy.size());
        for(std::size_t k = 0; k < r.harmonic_energy.size(); ++k)
          if(ref.harmonic_status[k] == Status::OK)
            BOOST_TEST(std::abs(r.harmonic_energy[k] - ref.harmonic_energy[k]) <= 1e-7 * ref.harmonic_energy[k],
                       "energy " << r.harmonic_energy[k] << " vs " << ref.harmonic_energy[k]);
      }
    }
  }
}

// Far from the origin the coordinates lose digits (and corners may change class): only
// "a status, and OK means valid" is asserted. Scales whose squared lengths overflow (1e160) or
// underflow (1e-160) likewise.
BOOST_AUTO_TEST_CASE(far_translations_and_overflowing_scales)
{
  for(const Base& b : bases()) {
    CGAL::Random rng(400);
    for(double offset : {1e4, 1e8})
      run_both(similarity(b.soup, rng, 1, offset), b.name + " translated by " + std::to_string(offset));
    for(double scale : {1e160, 1e-160, 1e300})
      run_both(scaled(b.soup, scale), b.name + " scaled by " + std::to_string(scale));
  }
}

// Regression: a Surface_mesh with garbage (after Euler::collapse_edge, before collect_garbage())
// is a valid CGAL mesh whose vertex indices run up to num_vertices(sm), past the live count;
// index-keyed arrays sized by vertices(sm).size() overflowed (found by AddressSanitizer).
BOOST_AUTO_TEST_CASE(surface_mesh_with_garbage)
{
  Surface_mesh m = to_mesh<Surface_mesh>(rectangle_grid(2, 1, 8, 4));
  const auto h = halfedge(Surface_mesh::Vertex_index(10), Surface_mesh::Vertex_index(11), m);
  BOOST_TEST_REQUIRE(h.second);
  BOOST_TEST_REQUIRE(CGAL::Euler::does_satisfy_link_condition(edge(h.first, m), m));
  CGAL::Euler::collapse_edge(edge(h.first, m), m);
  BOOST_TEST_REQUIRE(m.has_garbage());
  const Pipeline_result with_garbage = run_and_check(m, "grid with garbage");
  Surface_mesh c = m;
  c.collect_garbage();
  const Pipeline_result collected = run_and_check(c, "grid, garbage collected");
  BOOST_TEST(statuses(with_garbage) == statuses(collected));
  BOOST_TEST(FQM::status_name(with_garbage.corner_status) == std::string("OK"));
}

// Regression: Intrinsic_triangulation::make_delaunay() queues halfedge slots, and flip()
// moves edge data between slots, so a popped slot could hold a border edge (then cot_sum()
// read len[SIZE_MAX], found by AddressSanitizer). The sheet of this grid's cover flips.
BOOST_AUTO_TEST_CASE(intrinsic_delaunay_survives_moved_slots)
{
  namespace I = CGAL::Foliation_quad_meshing::internal;
  const Surface_mesh m = to_mesh<Surface_mesh>(rectangle_grid(2, 1, 8, 4));
  const auto report = FQM::analyze_corner_preserving_feasibility(m);
  BOOST_TEST_REQUIRE(report.ok());
  FQM::Partial_double_cover<Surface_mesh> cover;
  BOOST_TEST_REQUIRE((FQM::make_partial_double_cover(m, report, cover) == Status::OK));
  const auto& S = cover.sheet();
  I::Intrinsic_triangulation it;
  it.build(S, get(CGAL::vertex_point, S), get(CGAL::vertex_index, S), K().compute_squared_distance_3_object());
  const long flips = it.make_delaunay(1e-10, 100000);
  BOOST_TEST(flips >= 0);
  for(std::size_t h = 0; h < it.twin.size(); ++h)
    if(it.twin[h] >= 0) BOOST_TEST(it.twin[std::size_t(it.twin[h])] == long(h));
  run_and_check(m, "grid");
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------- determinism

BOOST_AUTO_TEST_CASE(determinism_byte_identical_outputs)
{
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "fqm_test_robustness";
  std::filesystem::create_directories(dir);
  auto write = [&dir](const std::string& name, const std::string& content) {
    const std::filesystem::path p = dir / name;
    std::ofstream(p, std::ios::binary) << content;
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  std::size_t covers = 0, maps = 0;
  for(const Base& b : bases()) {
    BOOST_TEST_CONTEXT(b.name)
    {
      const Surface_mesh m = to_mesh<Surface_mesh>(b.soup);
      const Pipeline_result r1 = run_and_check(m, b.name);
      const Pipeline_result r2 = run_and_check(m, b.name);
      // the same input object twice, written to a file twice
      const std::string f1 = write("run1.txt", r1.canonical + r1.details);
      const std::string f2 = write("run2.txt", r2.canonical + r2.details);
      BOOST_TEST(!f1.empty());
      BOOST_TEST((f1 == f2));
      // an independent construction of the same input
      const Pipeline_result r3 = run_and_check(to_mesh<Surface_mesh>(b.soup), b.name);
      BOOST_TEST((r3.canonical + r3.details == r1.canonical + r1.details));
      // a Polyhedron_3 input: the cover is a Surface_mesh built in the input's vertex order
      const Pipeline_result r4 = run_and_check(to_mesh<Polyhedron>(b.soup), b.name);
      BOOST_TEST((r4.canonical == r1.canonical));
      for(Status s : r1.cover_status) covers += s == Status::OK;
      for(Status s : r1.harmonic_status) maps += s == Status::OK;
    }
  }
  BOOST_TEST(covers >= 8u);
  BOOST_TEST(maps >= 10u);
  std::filesystem::remove_all(dir);
}

// The cover alone, built twice from each input type with both taggings: byte-identical OFF.
BOOST_AUTO_TEST_CASE(determinism_cover_off_files)
{
  const Soup s = planar_domain(rectangle(2, 1), {circle(1, 0.5, 0.25, 16)}, 0.2);
  auto cover_off = [](const auto& mesh, int tagging) {
    typedef std::decay_t<decltype(mesh)> Mesh;
    const auto report = FQM::analyze_corner_preserving_feasibility(mesh);
    BOOST_TEST_REQUIRE(report.ok());
    FQM::Partial_double_cover<Mesh> cover;
    BOOST_TEST_REQUIRE((FQM::make_partial_double_cover(mesh, report, cover, FQM::parameters::tagging(tagging)) == Status::OK));
    std::ostringstream os;
    CGAL::IO::write_OFF(os, cover.mesh(), CGAL::parameters::stream_precision(17));
    return os.str();
  };
  for(int tagging = 0; tagging < 2; ++tagging) {
    const std::string a = cover_off(to_mesh<Surface_mesh>(s), tagging);
    BOOST_TEST(a.size() > 100u);
    BOOST_TEST((a == cover_off(to_mesh<Surface_mesh>(s), tagging)));
    BOOST_TEST((a == cover_off(to_mesh<Polyhedron>(s), tagging)));
    BOOST_TEST((a == cover_off(build_by_faces<Polyhedron>(s), tagging)));
  }
  BOOST_TEST((cover_off(to_mesh<Surface_mesh>(s), 0) != cover_off(to_mesh<Surface_mesh>(s), 1)));
}

// ---------------------------------------------------------------- fuzz corpus and regressions

namespace {

std::vector<std::filesystem::path> files_in(const std::string& dir)
{
  std::vector<std::filesystem::path> v;
  if(std::filesystem::is_directory(dir))
    for(const auto& e : std::filesystem::directory_iterator(dir))
      if(e.is_regular_file() && e.path().filename().string()[0] != '.') v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

fqm_check::Fuzz_outcome replay(const std::filesystem::path& p)
{
  std::ifstream in(p, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return fqm_check::run_fuzz_input(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

} // namespace

// Every seed of the fuzz corpus through the harness's own entry, with the expected outcome
// of the ones whose outcome is known (square_hole.off's first byte asks for allow_concave_corners:
// its two cornered loops are then served by the metric graph).
BOOST_AUTO_TEST_CASE(fuzz_corpus_replays)
{
  const auto files = files_in("fuzz/corpus");
  BOOST_TEST_REQUIRE(files.size() >= 10u);
  const std::map<std::string, Status> expected = {
    {"grid3x3.off", Status::OK},          {"grid3x3.obj", Status::OK},
    {"grid3x3_polyhedron.off", Status::OK}, {"grid3x3_soup.off", Status::OK},
    {"rectangle_with_hole.off", Status::OK}, {"annulus.off", Status::OK},
    {"l_shape.off", Status::CONCAVE_CORNERS}, {"l_shape_concave_allowed.off", Status::OK},
    {"square_hole.off", Status::OK}, {"tetrahedron.off", Status::CLOSED_SURFACE},
    {"quad.off", Status::NOT_TRIANGLE_MESH}, {"two_components.off", Status::NOT_CONNECTED},
    {"isolated_vertex.off", Status::NOT_CONNECTED}, {"degenerate_triangle.off", Status::DEGENERATE_FACES}};
  std::size_t loaded = 0;
  for(const auto& p : files) {
    const std::string name = p.filename().string();
    const auto out = replay(p);
    BOOST_TEST_INFO(name << " (" << out.how << ")");
    BOOST_TEST((!out.loaded || out.result.ok()), out.result.violation_text());
    loaded += out.loaded;
    const auto it = expected.find(name);
    if(it != expected.end()) {
      BOOST_TEST_INFO(name);
      BOOST_TEST_REQUIRE(out.loaded);
      BOOST_TEST(FQM::status_name(out.result.corner_status) == FQM::status_name(it->second));
    }
    BOOST_TEST_MESSAGE(name << ": " << (out.skipped ? "skipped" : out.loaded ? statuses(out.result) : "not loaded"));
  }
  BOOST_TEST(loaded >= 14u);
}

// Inputs found by the fuzzer (fuzz/regressions/, committed with the reproducer of each
// finding): each must replay without an invariant violation, a crash or a sanitizer report.
// The entry_point_* files ask the entry points (plain, then corner-preserving) for a size: above
// the harness's bound of 300 quads (Pipeline_options::entry_point_max_quads) it is refused by
// memory_limit, below it the run is made (a 1e6-quad request outlasted libFuzzer's timeout in CI).
BOOST_AUTO_TEST_CASE(fuzz_regressions_replay)
{
  const std::map<std::string, std::vector<Status> > expected_entry = {
    {"entry_point_1e6_quads_timed_out.off", {Status::MEMORY_LIMIT_EXCEEDED, Status::MEMORY_LIMIT_EXCEEDED}},
    {"entry_point_edge_0.05_took_21_s.off", {Status::MEMORY_LIMIT_EXCEEDED, Status::MEMORY_LIMIT_EXCEEDED}},
    {"entry_point_40_quads_within_bound.off", {Status::OK, Status::OK}}};
  std::size_t found = 0;
  for(const auto& p : files_in("fuzz/regressions")) {
    const auto out = replay(p);
    const std::string name = p.filename().string();
    BOOST_TEST_INFO(name << " (" << out.how << ")");
    BOOST_TEST((!out.loaded || out.result.ok()), out.result.violation_text());
    const auto it = expected_entry.find(name);
    if(it == expected_entry.end()) continue;
    ++found;
    BOOST_TEST_REQUIRE(out.loaded);
    BOOST_TEST_REQUIRE(out.result.entry_status.size() == 2u);
    for(std::size_t k = 0; k < 2; ++k) {
      BOOST_TEST_INFO(name << ", entry point " << k);
      BOOST_TEST(FQM::status_name(out.result.entry_status[k]) == FQM::status_name(it->second[k]));
    }
  }
  BOOST_TEST(found == expected_entry.size());
}


// The package's reader on the broken files (data/broken/README.md): the file status, the mesh
// status and the element named, on both mesh types; a repaired orientation reads as a mesh.
BOOST_AUTO_TEST_CASE_TEMPLATE(reader_says_what_is_wrong, Mesh, fqm_test::Mesh_types)
{
  struct Case
  {
    const char* file;
    FQM::Mesh_file_status file_status;
    Status mesh_status;
    const char* words;
  };
  typedef FQM::Mesh_file_status F;
  for(const Case& c : {Case{"nan_coordinate.off", F::OK, Status::NON_FINITE_COORDINATES, "line 6"},
                       Case{"flipped_face.off", F::OK, Status::OK, "1 faces reoriented"},
                       Case{"duplicate_face.off", F::OK, Status::INVALID_MESH, "faces 0 and 1"},
                       Case{"nonmanifold_edge.off", F::OK, Status::INVALID_MESH, "in 3 faces"},
                       Case{"moebius.off", F::OK, Status::INVALID_MESH, "cannot be oriented"},
                       Case{"huge_counts.off", F::IMPLAUSIBLE_COUNTS, Status::INVALID_MESH, "34 bytes"},
                       Case{"face_count_3e8.off", F::IMPLAUSIBLE_COUNTS, Status::INVALID_MESH, "300000000"},
                       Case{"negative_face_count.off", F::IMPLAUSIBLE_COUNTS, Status::INVALID_MESH, "face 0"},
                       Case{"binary_negative_counts.off", F::IMPLAUSIBLE_COUNTS, Status::INVALID_MESH, "binary"},
                       Case{"missing.off", F::CANNOT_OPEN, Status::INVALID_MESH, "cannot open"},
                       Case{"README.md", F::UNSUPPORTED_FORMAT, Status::INVALID_MESH, "unsupported format"}}) {
    Mesh m;
    const FQM::Mesh_file_report r = FQM::read_triangle_mesh(std::string("data/broken/") + c.file, m);
    BOOST_CHECK_MESSAGE(r.file_status == c.file_status && (r.file_status != F::OK || r.mesh_status == c.mesh_status),
                        c.file << ": " << int(r.file_status) << " " << FQM::status_name(r.mesh_status) << ": " << r.message);
    BOOST_CHECK_MESSAGE(r.message.find(c.words) != std::string::npos, c.file << ": " << r.message);
    BOOST_CHECK_EQUAL(r.ok(), c.mesh_status == Status::OK && c.file_status == F::OK);
    if(r.ok()) BOOST_CHECK_EQUAL(faces(m).size(), r.number_of_polygons);
    else BOOST_CHECK(CGAL::is_empty(m));
  }
  // a valid file reads unchanged
  Mesh m;
  const FQM::Mesh_file_report r = FQM::read_triangle_mesh("data/l_shape.off", m);
  BOOST_CHECK(r.ok());
  BOOST_CHECK_EQUAL(faces(m).size(), 384u);
  BOOST_CHECK_EQUAL(r.number_of_reoriented_faces, 0u);
}
