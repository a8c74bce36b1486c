// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of IO/quad_mesh_io.h (issue 14): the boundary tagging, the Gmsh 4.1 and 2.2 writers and
// the VTU writer on the real entry point's output, read back by an independent parser written
// here; the Gmsh triangle mesh reader on valid and malformed files.
// The files written go to $FQM_IO_OUTPUT_DIR (set by CTest, read by the gmsh and meshio checks
// in check_io_files.py), else to the system's temporary directory.

#define BOOST_TEST_MODULE test_io
#include <boost/test/unit_test.hpp>

#include <CGAL/corner_preserving_foliation_quad_mesh.h>
#include <CGAL/Foliation_quad_meshing/IO/quad_mesh_io.h>

#include "fqm_test_meshes.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace FQM = CGAL::Foliation_quad_meshing;
namespace FQMP = CGAL::Foliation_quad_meshing::parameters;
using fqm_test::Point_3;
using fqm_test::Polyhedron;
using fqm_test::Surface_mesh;

namespace {

std::string output_dir()
{
  const char* env = std::getenv("FQM_IO_OUTPUT_DIR");
  std::filesystem::path p = env && *env ? std::filesystem::path(env) : std::filesystem::temp_directory_path() / "fqm_test_io";
  std::filesystem::create_directories(p);
  return p.string();
}

std::string read_file(const std::string& name)
{
  std::ifstream is(name, std::ios::binary);
  std::ostringstream s;
  s << is.rdbuf();
  return s.str();
}

// ---- an independent, minimal parser of what the writers produce ----

struct Msh
{
  std::string version;
  std::map<std::pair<int, int>, std::string> names; // (dim, tag) -> name
  std::map<long, std::array<double, 3> > nodes;
  struct Element { int type; std::vector<int> tags; std::vector<long> nodes; int entity_dim = -1, entity = -1; };
  std::vector<Element> elements;
  // 4.1 entities: tag -> physical tags, per dimension
  std::map<std::pair<int, int>, std::vector<int> > entity_physicals;
  std::map<int, std::size_t> count_of_type() const
  {
    std::map<int, std::size_t> c;
    for(const auto& e : elements) ++c[e.type];
    return c;
  }
  // number of elements in each named physical group
  std::map<std::string, std::size_t> group_sizes() const
  {
    std::map<std::string, std::size_t> g;
    const int dim_of_type[16] = {-1, 1, 2, 2, 3, 3, 3, 3, 1, 2, 2, 3, 3, 3, 3, 0};
    for(const auto& e : elements) {
      const int dim = dim_of_type[e.type];
      std::vector<int> phys;
      if(version == "4.1") phys = entity_physicals.at({e.entity_dim, e.entity});
      else phys = {e.tags.at(0)};
      for(int p : phys) ++g[names.at({dim, p})];
    }
    return g;
  }
};

// The test's own reader of the files the writer makes (2.2 and 4.1), independent of the package's:
// one pass over the sections in file order (about 100 lines on purpose: it reads as the format
// description it checks against).
Msh parse_msh(const std::string& file)
{
  std::istringstream is(read_file(file));
  Msh m;
  std::string w;
  while(is >> w) {
    if(w == "$MeshFormat") {
      int ft, ds;
      is >> m.version >> ft >> ds >> w;
    } else if(w == "$PhysicalNames") {
      int n;
      is >> n;
      for(int i = 0; i < n; ++i) {
        int d, t;
        std::string name;
        is >> d >> t >> name;
        m.names[{d, t}] = name.substr(1, name.size() - 2);
      }
      is >> w;
    } else if(w == "$Entities") {
      int np, nc, ns, nv;
      is >> np >> nc >> ns >> nv;
      for(int i = 0; i < np; ++i) {
        int tag, nphys;
        double x, y, z;
        is >> tag >> x >> y >> z >> nphys;
        std::vector<int> ph(nphys);
        for(int& p : ph) is >> p;
        m.entity_physicals[{0, tag}] = ph;
      }
      for(int d = 1; d <= 2; ++d)
        for(int i = 0; i < (d == 1 ? nc : ns); ++i) {
          int tag, nphys, nb;
          double b[6];
          is >> tag;
          for(double& x : b) is >> x;
          is >> nphys;
          std::vector<int> ph(nphys);
          for(int& p : ph) is >> p;
          m.entity_physicals[{d, tag}] = ph;
          is >> nb;
          for(int k = 0; k < nb; ++k) is >> w;
        }
      is >> w;
    } else if(w == "$Nodes") {
      if(m.version == "4.1") {
        long blocks, n, mn, mx;
        is >> blocks >> n >> mn >> mx;
        for(long b = 0; b < blocks; ++b) {
          int dim, tag, par;
          long k;
          is >> dim >> tag >> par >> k;
          std::vector<long> tags(k);
          for(long& t : tags) is >> t;
          for(long t : tags) is >> m.nodes[t][0] >> m.nodes[t][1] >> m.nodes[t][2];
        }
      } else {
        long n;
        is >> n;
        for(long i = 0; i < n; ++i) {
          long t;
          is >> t;
          is >> m.nodes[t][0] >> m.nodes[t][1] >> m.nodes[t][2];
        }
      }
      is >> w;
    } else if(w == "$Elements") {
      const std::map<int, int> nn = {{1, 2}, {3, 4}, {15, 1}, {2, 3}};
      if(m.version == "4.1") {
        long blocks, n, mn, mx;
        is >> blocks >> n >> mn >> mx;
        for(long b = 0; b < blocks; ++b) {
          int dim, tag, type;
          long k;
          is >> dim >> tag >> type >> k;
          for(long i = 0; i < k; ++i) {
            Msh::Element e;
            e.type = type;
            e.entity_dim = dim;
            e.entity = tag;
            long id;
            is >> id;
            e.nodes.resize(nn.at(type));
            for(long& x : e.nodes) is >> x;
            m.elements.push_back(e);
          }
        }
      } else {
        long n;
        is >> n;
        for(long i = 0; i < n; ++i) {
          Msh::Element e;
          long id;
          int nt;
          is >> id >> e.type >> nt;
          e.tags.resize(nt);
          for(int& t : e.tags) is >> t;
          e.nodes.resize(nn.at(e.type));
          for(long& x : e.nodes) is >> x;
          m.elements.push_back(e);
        }
      }
      is >> w;
    }
  }
  return m;
}

// The content of <DataArray Name="name"> as numbers, and the names of all data arrays.
std::vector<double> vtu_array(const std::string& xml, const std::string& name)
{
  std::vector<double> v;
  const std::size_t at = xml.find("Name=\"" + name + "\"");
  if(at == std::string::npos) return v;
  const std::size_t begin = xml.find('>', at) + 1, end = xml.find("</DataArray>", begin);
  std::istringstream is(xml.substr(begin, end - begin));
  double x;
  while(is >> x) v.push_back(x);
  return v;
}
std::vector<double> vtu_points(const std::string& xml)
{
  const std::size_t at = xml.find("<Points>");
  const std::size_t begin = xml.find('>', xml.find("<DataArray", at)) + 1, end = xml.find("</DataArray>", begin);
  std::istringstream is(xml.substr(begin, end - begin));
  std::vector<double> v;
  double x;
  while(is >> x) v.push_back(x);
  return v;
}

// What check_io_files.py compares the reading of gmsh and meshio with: FILE.expected.
void write_expected(const std::string& file, const FQM::Quad_mesh_write_report& w)
{
  std::ofstream expect(file + ".expected");
  expect << "nodes " << w.number_of_nodes << "\nquads " << w.number_of_quads << "\nboundary_edges "
         << w.number_of_boundary_edges << "\ncorners " << w.number_of_corners << "\ngroups";
  for(const auto& name : w.physical_groups) expect << ' ' << name;
  expect << "\n";
}

fqm_test::Soup plate_soup() { return fqm_test::rectangle_with_holes(3, 2, {{1.5, 1.0, 0.45}}, 0.1); }

struct Plate
{
  Surface_mesh tm, quads;
  // std::map-based output maps (Surface_mesh properties of `quads` would do as well)
  std::map<Surface_mesh::Face_index, std::size_t> cylinder_of;
  std::map<Surface_mesh::Vertex_index, FQM::Quad_vertex_kind> kind_of;
  boost::associative_property_map<std::map<Surface_mesh::Face_index, std::size_t> > cylinder{cylinder_of};
  boost::associative_property_map<std::map<Surface_mesh::Vertex_index, FQM::Quad_vertex_kind> > kind{kind_of};
  FQM::Foliation_quad_mesh_result<Surface_mesh> r;
  Plate()
  {
    tm = fqm_test::to_mesh<Surface_mesh>(plate_soup());
    r = CGAL::corner_preserving_foliation_quad_mesh(
      tm, quads, FQMP::default_values(), FQMP::combine(FQMP::quad_cylinder_map(cylinder), FQMP::quad_vertex_kind_map(kind)));
  }
};

const Plate& plate()
{
  static const Plate p;
  return p;
}

std::vector<Point_3> points_of(const Surface_mesh& m)
{
  std::vector<Point_3> p;
  for(auto v : vertices(m)) p.push_back(m.point(v));
  return p;
}

} // namespace

// The tagging on the plate with a hole: the outer loop has 4 corners (4 segments, each on one
// side of the rectangle), the hole none (1 segment); every boundary edge lies on the input boundary.
BOOST_AUTO_TEST_CASE(boundary_tagging_of_a_plate)
{
  const Plate& p = plate();
  BOOST_REQUIRE_MESSAGE(p.r.ok(), p.r.message);
  const auto t = FQM::tag_quad_mesh_boundary(p.quads, p.tm);
  BOOST_REQUIRE_MESSAGE(t.ok, t.message);
  BOOST_TEST_MESSAGE(t.message);
  BOOST_CHECK_EQUAL(t.number_of_loops, 2u);
  BOOST_CHECK_EQUAL(t.number_of_segments(), 5u);
  BOOST_CHECK_EQUAL(t.corners.size(), 4u);
  BOOST_CHECK_EQUAL(t.number_of_found_corners(), 4u);
  BOOST_CHECK_LT(t.max_distance, 1e-2); // chords of the circular hole
  std::size_t border_halfedges = 0;
  for(auto h : halfedges(p.quads))
    if(is_border(h, p.quads)) ++border_halfedges;
  BOOST_CHECK_EQUAL(t.edges.size(), border_halfedges);
  // each segment of the cornered loop lies on one side: constant x or constant y
  const std::vector<Point_3> pts = points_of(p.quads);
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t> > seg_nodes;
  for(const auto& e : t.edges) {
    BOOST_REQUIRE_LT(e.loop, 2u);
    BOOST_REQUIRE_LT(e.segment, t.segments_per_loop[e.loop]);
    seg_nodes[{e.loop, e.segment}].push_back(e.source);
    seg_nodes[{e.loop, e.segment}].push_back(e.target);
  }
  BOOST_CHECK_EQUAL(seg_nodes.size(), 5u);
  for(const auto& sn : seg_nodes) {
    if(t.segments_per_loop[sn.first.first] == 1) continue; // the hole
    bool const_x = true, const_y = true;
    for(std::size_t n : sn.second) {
      const_x = const_x && std::abs(pts[n].x() - pts[sn.second[0]].x()) < 1e-9;
      const_y = const_y && std::abs(pts[n].y() - pts[sn.second[0]].y()) < 1e-9;
    }
    BOOST_CHECK_MESSAGE(const_x != const_y, "segment " << sn.first.second << " is not one side of the rectangle");
  }
  for(const auto& c : t.corners) BOOST_CHECK_EQUAL(t.vertex_corner[c.quad_vertex], long(&c - &t.corners[0]));
  // the plain method's view: no corners, one segment per loop
  const auto tp = FQM::tag_quad_mesh_boundary(p.quads, p.tm, FQM::Method::PLAIN);
  BOOST_REQUIRE(tp.ok);
  BOOST_CHECK_EQUAL(tp.number_of_segments(), 2u);
  BOOST_CHECK(tp.corners.empty());
}

// Both Gmsh versions, read back here: element counts, group names and sizes, coordinates.
BOOST_AUTO_TEST_CASE(gmsh_writers)
{
  const Plate& p = plate();
  BOOST_REQUIRE(p.r.ok());
  const auto t = FQM::tag_quad_mesh_boundary(p.quads, p.tm);
  const std::vector<Point_3> pts = points_of(p.quads);
  for(const auto format : {FQM::Gmsh_format::ASCII_4_1, FQM::Gmsh_format::ASCII_2_2}) {
    const bool v4 = format == FQM::Gmsh_format::ASCII_4_1;
    const std::string file = output_dir() + (v4 ? "/plate_with_hole_4_1.msh" : "/plate_with_hole_2_2.msh");
    const auto w = FQM::write_gmsh(file, p.quads, p.tm, format);
    BOOST_REQUIRE_MESSAGE(w.ok, w.message);
    BOOST_TEST_MESSAGE(w.message);
    const Msh m = parse_msh(file);
    BOOST_CHECK_EQUAL(m.version, v4 ? "4.1" : "2.2");
    const auto types = m.count_of_type();
    BOOST_CHECK_EQUAL(types.at(3), faces(p.quads).size());
    BOOST_CHECK_EQUAL(types.at(1), (v4 ? 1 : 2) * t.edges.size());
    BOOST_CHECK_EQUAL(types.at(15), 4u);
    BOOST_CHECK_EQUAL(m.nodes.size(), vertices(p.quads).size());
    double err = 0;
    for(std::size_t i = 0; i < pts.size(); ++i) {
      const auto& x = m.nodes.at(long(i + 1));
      err = (std::max)({err, std::abs(x[0] - pts[i].x()), std::abs(x[1] - pts[i].y()), std::abs(x[2] - pts[i].z())});
    }
    BOOST_CHECK_LE(err, 1e-12);
    // the quads, node by node
    std::size_t f = 0, wrong = 0;
    std::vector<std::vector<long> > quads;
    for(auto fd : faces(p.quads)) {
      std::vector<long> q;
      for(auto v : vertices_around_face(halfedge(fd, p.quads), p.quads)) q.push_back(long(v.idx()) + 1);
      quads.push_back(q);
    }
    for(const auto& e : m.elements)
      if(e.type == 3 && e.nodes != quads[f++]) ++wrong;
    BOOST_CHECK_EQUAL(wrong, 0u);
    const auto g = m.group_sizes();
    std::set<std::string> names;
    for(const auto& n : m.names) names.insert(n.second);
    const std::set<std::string> expected = {"surface", "corners", "loop_0", "loop_1", "loop_0_segment_0", "loop_0_segment_1",
                                            "loop_0_segment_2", "loop_0_segment_3", "loop_1_segment_0"};
    BOOST_CHECK(names == expected);
    BOOST_CHECK_EQUAL(g.at("surface"), faces(p.quads).size());
    BOOST_CHECK_EQUAL(g.at("corners"), 4u);
    std::size_t on_loops = 0, on_segments = 0;
    for(const auto& n : g) {
      if(n.first.rfind("loop_", 0) != 0) continue;
      if(n.first.find("segment") == std::string::npos) on_loops += n.second;
      else on_segments += n.second;
      BOOST_CHECK_GT(n.second, 0u);
    }
    BOOST_CHECK_EQUAL(on_loops, t.edges.size());
    BOOST_CHECK_EQUAL(on_segments, t.edges.size());
    std::size_t seg0 = 0;
    for(const auto& e : t.edges) seg0 += (e.loop == 0 && e.segment == 0) ? 1 : 0;
    BOOST_CHECK_EQUAL(g.at("loop_0_segment_0"), seg0);
    BOOST_CHECK_EQUAL(w.physical_groups.size(), expected.size());
    write_expected(file, w);
  }
  // the plain method's tagging: no corners, so no point entity, closed curves, no "corners" group
  const auto tp = FQM::tag_quad_mesh_boundary(p.quads, p.tm, FQM::Method::PLAIN);
  for(const auto format : {FQM::Gmsh_format::ASCII_4_1, FQM::Gmsh_format::ASCII_2_2}) {
    const bool v4 = format == FQM::Gmsh_format::ASCII_4_1;
    const std::string file = output_dir() + (v4 ? "/plate_plain_4_1.msh" : "/plate_plain_2_2.msh");
    const auto w = FQM::write_gmsh(file, p.quads, p.tm, format, FQM::Method::PLAIN);
    BOOST_REQUIRE_MESSAGE(w.ok, w.message);
    write_expected(file, w);
    const Msh m = parse_msh(file);
    BOOST_CHECK_EQUAL(m.count_of_type().count(15), 0u);
    const auto g = m.group_sizes();
    BOOST_CHECK_EQUAL(g.size(), 5u);
    BOOST_CHECK_EQUAL(g.count("corners"), 0u);
    BOOST_CHECK_EQUAL(g.at("loop_0") + g.at("loop_1"), tp.edges.size());
    BOOST_CHECK_EQUAL(g.at("loop_0"), g.at("loop_0_segment_0"));
    BOOST_CHECK_EQUAL(g.at("surface"), faces(p.quads).size());
  }
}

BOOST_AUTO_TEST_CASE(vtu_writer)
{
  const Plate& p = plate();
  BOOST_REQUIRE(p.r.ok());
  const std::string file = output_dir() + "/plate_with_hole.vtu";
  const auto w = FQM::write_vtu(file, p.quads, p.tm, FQMP::combine(FQMP::quad_cylinder_map(p.cylinder), FQMP::quad_vertex_kind_map(p.kind)));
  BOOST_REQUIRE_MESSAGE(w.ok, w.message);
  const std::string xml = read_file(file);
  const std::size_t nv = vertices(p.quads).size(), nf = faces(p.quads).size();
  BOOST_CHECK(xml.find("NumberOfPoints=\"" + std::to_string(nv) + "\" NumberOfCells=\"" + std::to_string(nf) + "\"") != std::string::npos);
  const auto sj = vtu_array(xml, "scaled_jacobian"), ar = vtu_array(xml, "aspect_ratio"), cyl = vtu_array(xml, "cylinder");
  const auto kind = vtu_array(xml, "vertex_kind"), types = vtu_array(xml, "types"), conn = vtu_array(xml, "connectivity");
  BOOST_REQUIRE_EQUAL(sj.size(), nf);
  BOOST_REQUIRE_EQUAL(ar.size(), nf);
  BOOST_REQUIRE_EQUAL(cyl.size(), nf);
  BOOST_REQUIRE_EQUAL(kind.size(), nv);
  BOOST_REQUIRE_EQUAL(conn.size(), 4 * nf);
  BOOST_CHECK(std::all_of(types.begin(), types.end(), [](double x) { return x == 9; }));
  // the per-quad values agree with the checker's extremes
  BOOST_CHECK_CLOSE(*std::min_element(sj.begin(), sj.end()), p.r.quality.min_scaled_jacobian, 1e-9);
  BOOST_CHECK_CLOSE(*std::max_element(ar.begin(), ar.end()), p.r.quality.max_aspect_ratio, 1e-9);
  std::size_t i = 0, corners = 0;
  for(auto f : faces(p.quads)) BOOST_CHECK_EQUAL(cyl[i++], double(p.cylinder[f]));
  i = 0;
  for(auto v : vertices(p.quads)) {
    BOOST_CHECK_EQUAL(kind[i++], double(int(p.kind[v])));
    corners += p.kind[v] == FQM::Quad_vertex_kind::CORNER ? 1 : 0;
  }
  BOOST_CHECK_EQUAL(corners, 4u);
  FQM::Quad_mesh_write_report expected = w;
  expected.number_of_corners = corners;
  write_expected(file, expected);
  const auto xyz = vtu_points(xml);
  BOOST_REQUIRE_EQUAL(xyz.size(), 3 * nv);
  i = 0;
  double err = 0;
  for(const auto& q : points_of(p.quads)) {
    err = (std::max)({err, std::abs(xyz[i] - q.x()), std::abs(xyz[i + 1] - q.y()), std::abs(xyz[i + 2] - q.z())});
    i += 3;
  }
  BOOST_CHECK_LE(err, 1e-12);
  // without the maps: no cylinder, no vertex kind
  const std::string bare = output_dir() + "/plate_with_hole_bare.vtu";
  const auto wb = FQM::write_vtu(bare, p.quads, p.tm);
  BOOST_REQUIRE(wb.ok);
  write_expected(bare, wb);
  const std::string xml2 = read_file(bare);
  BOOST_CHECK(xml2.find("\"cylinder\"") == std::string::npos);
  BOOST_CHECK(xml2.find("\"vertex_kind\"") == std::string::npos);
  BOOST_CHECK(xml2.find("\"scaled_jacobian\"") != std::string::npos);
}

// On Polyhedron_3 too (any FaceGraph), and the writers refuse a face that is not a quad.
BOOST_AUTO_TEST_CASE(writers_on_polyhedron_and_refusals)
{
  const Plate& p = plate();
  Polyhedron tm = fqm_test::to_mesh<Polyhedron>(plate_soup()), quads;
  CGAL::copy_face_graph(p.quads, quads);
  std::ostringstream a, b;
  BOOST_CHECK(FQM::write_gmsh(a, quads, tm, FQM::Gmsh_format::ASCII_4_1).ok);
  BOOST_CHECK(FQM::write_gmsh(b, p.quads, p.tm, FQM::Gmsh_format::ASCII_4_1).ok);
  BOOST_CHECK_EQUAL(a.str().size(), b.str().size());
  std::ostringstream c;
  BOOST_CHECK(FQM::write_vtu(c, quads, tm).ok);
  std::ostringstream d;
  const auto r = FQM::write_gmsh(d, p.tm, p.tm);
  BOOST_CHECK(!r.ok);
  BOOST_CHECK(r.message.find("3 sides") != std::string::npos);
  const auto r2 = FQM::write_vtu(d, p.tm, p.tm);
  BOOST_CHECK(!r2.ok);
  BOOST_CHECK(!FQM::write_gmsh("/nonexistent-dir/x.msh", p.quads, p.tm).ok);
  // a closed input has no boundary to tag against
  const Surface_mesh closed = fqm_test::to_mesh<Surface_mesh>(fqm_test::tetrahedron());
  const auto t = FQM::tag_quad_mesh_boundary(p.quads, closed);
  BOOST_CHECK(!t.ok);
  BOOST_TEST_MESSAGE(t.message);
}

// ---- the reader ----

namespace {

std::string triangle_msh(const Surface_mesh& m, bool v4)
{
  std::ostringstream o;
  o.precision(17);
  const std::size_t nv = vertices(m).size(), nf = faces(m).size();
  if(v4) {
    o << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n0 0 1 0\n1 0 0 0 3 2 0 0 0\n$EndEntities\n";
    o << "$Nodes\n1 " << nv << " 1 " << nv << "\n2 1 0 " << nv << "\n";
    for(std::size_t i = 1; i <= nv; ++i) o << i << "\n";
    for(auto v : vertices(m)) o << m.point(v) << "\n";
    o << "$EndNodes\n$Elements\n2 " << nf + 1 << " 1 " << nf + 1 << "\n0 1 15 1\n1 1\n2 1 2 " << nf << "\n";
    std::size_t id = 2;
    for(auto f : faces(m)) {
      o << id++;
      for(auto v : vertices_around_face(halfedge(f, m), m)) o << ' ' << v.idx() + 1;
      o << "\n";
    }
    o << "$EndElements\n";
  } else {
    o << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n2 1 \"s\"\n$EndPhysicalNames\n$Nodes\n" << nv << "\n";
    std::size_t i = 1;
    for(auto v : vertices(m)) o << i++ << ' ' << m.point(v) << "\n";
    o << "$EndNodes\n$Elements\n" << nf + 1 << "\n1 1 2 0 1 1 2\n";
    std::size_t id = 2;
    for(auto f : faces(m)) {
      o << id++ << " 2 2 1 1";
      for(auto v : vertices_around_face(halfedge(f, m), m)) o << ' ' << v.idx() + 1;
      o << "\n";
    }
    o << "$EndElements\n";
  }
  return o.str();
}

FQM::Gmsh_read_report read_string(const std::string& s, Surface_mesh& m)
{
  std::istringstream is(s);
  return FQM::read_gmsh_triangle_mesh(is, m);
}

} // namespace

BOOST_AUTO_TEST_CASE(reader_round_trip)
{
  const Surface_mesh tm = fqm_test::to_mesh<Surface_mesh>(plate_soup());
  for(bool v4 : {true, false}) {
    Surface_mesh m;
    const auto r = read_string(triangle_msh(tm, v4), m);
    BOOST_REQUIRE_MESSAGE(r.ok, r.message);
    BOOST_TEST_MESSAGE(r.message);
    BOOST_CHECK_EQUAL(r.format, v4 ? "4.1" : "2.2");
    BOOST_CHECK_EQUAL(vertices(m).size(), vertices(tm).size());
    BOOST_CHECK_EQUAL(faces(m).size(), faces(tm).size());
    BOOST_CHECK_EQUAL(r.number_of_ignored_elements, 1u);
    BOOST_CHECK(!r.reoriented);
    double err = 0;
    for(auto v : vertices(tm)) err = (std::max)(err, std::sqrt(CGAL::squared_distance(tm.point(v), m.point(v))));
    BOOST_CHECK_LE(err, 1e-12);
    // the read mesh is accepted by the pipeline like the original
    BOOST_CHECK(FQM::analyze_corner_preserving_feasibility(m).ok());
    Polyhedron ph;
    std::istringstream is(triangle_msh(tm, v4));
    BOOST_CHECK(FQM::read_gmsh_triangle_mesh(is, ph).ok);
    BOOST_CHECK_EQUAL(faces(ph).size(), faces(tm).size());
  }
  // inconsistently oriented triangles are reoriented
  Surface_mesh m;
  const auto r = read_string("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n"
                             "$EndNodes\n$Elements\n2\n1 2 0 1 2 3\n2 2 0 1 4 3\n$EndElements\n", m);
  BOOST_REQUIRE_MESSAGE(r.ok, r.message);
  BOOST_CHECK(r.reoriented);
  BOOST_CHECK_EQUAL(faces(m).size(), 2u);
  BOOST_CHECK(CGAL::is_valid_polygon_mesh(m));
}

// Files written by Gmsh 4.8.4 itself (data/gmsh_plate_with_hole.geo, both versions): the same
// mesh from both, with its lines and points ignored, accepted by the pipeline with 4 corners.
BOOST_AUTO_TEST_CASE(reader_on_gmsh_files)
{
  Surface_mesh a, b;
  const auto ra = FQM::read_gmsh_triangle_mesh(std::string("data/gmsh_plate_with_hole_4_1.msh"), a);
  const auto rb = FQM::read_gmsh_triangle_mesh(std::string("data/gmsh_plate_with_hole_2_2.msh"), b);
  BOOST_REQUIRE_MESSAGE(ra.ok, ra.message);
  BOOST_REQUIRE_MESSAGE(rb.ok, rb.message);
  BOOST_TEST_MESSAGE(ra.message);
  BOOST_TEST_MESSAGE(rb.message);
  BOOST_CHECK_EQUAL(ra.format, "4.1");
  BOOST_CHECK_EQUAL(rb.format, "2.2");
  BOOST_CHECK_EQUAL(vertices(a).size(), vertices(b).size());
  BOOST_CHECK_EQUAL(faces(a).size(), faces(b).size());
  BOOST_CHECK_GT(ra.number_of_ignored_elements, 0u);
  double err = 0;
  auto vb = vertices(b).begin();
  for(auto v : vertices(a)) err = (std::max)(err, std::sqrt(CGAL::squared_distance(a.point(v), b.point(*vb++))));
  BOOST_CHECK_LE(err, 1e-12);
  Surface_mesh quads;
  const auto r = CGAL::corner_preserving_foliation_quad_mesh(a, quads);
  BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
  BOOST_CHECK_EQUAL(r.corners.size(), 4u);
  BOOST_CHECK(r.all_corners_preserved);
  // and its quads go back out to Gmsh
  std::ostringstream os;
  BOOST_CHECK(FQM::write_gmsh(os, quads, a).ok);
}

BOOST_AUTO_TEST_CASE(reader_errors)
{
  const Surface_mesh tm = fqm_test::to_mesh<Surface_mesh>(fqm_test::rectangle_grid(1, 1, 3, 3));
  const std::string good4 = triangle_msh(tm, true), good2 = triangle_msh(tm, false);
  struct Case { std::string name, text, expected; std::size_t line; };
  const std::string head2 = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  const std::vector<Case> cases = {
    {"truncated 4.1", good4.substr(0, good4.size() / 2), "truncated", 0},
    {"truncated 2.2", good2.substr(0, good2.size() - 30), "truncated", 0},
    {"huge node count", head2 + "$Nodes\n99999999999999\n1 0 0 0\n", "declares 99999999999999 nodes", 5},
    {"huge element count", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 1 1 1\n2 1 0 1\n1\n0 0 0\n$EndNodes\n"
                           "$Elements\n1 18446744073709551615 1 1\n", "too large", 0},
    {"undefined node", head2 + "$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n$Elements\n1\n1 2 0 1 2 99\n$EndElements\n",
     "node 99, which is not defined", 12},
    {"negative node", head2 + "$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n$Elements\n1\n1 2 0 1 2 -3\n$EndElements\n",
     "non-negative integer", 12},
    {"NaN coordinate", head2 + "$Nodes\n3\n1 0 0 0\n2 nan 0 0\n3 0 1 0\n$EndNodes\n$Elements\n1\n1 2 0 1 2 3\n$EndElements\n",
     "not a finite number", 7},
    {"infinite coordinate", head2 + "$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1e999 0\n$EndNodes\n", "a number", 8},
    {"binary", "$MeshFormat\n4.1 1 8\n\x01\x00\x00\x00\n$EndMeshFormat\n", "binary", 2},
    {"version 3", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n", "version 3.0 is not supported", 2},
    {"not msh", "OFF\n3 1 0\n", "expected a section", 1},
    {"empty", "", "no $MeshFormat", 0},
    {"no triangle", head2 + "$Nodes\n2\n1 0 0 0\n2 1 0 0\n$EndNodes\n$Elements\n1\n1 1 0 1 2\n$EndElements\n", "no triangle", 0},
    {"repeated node", head2 + "$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n$Elements\n1\n1 2 0 1 1 2\n$EndElements\n",
     "repeats a node", 12},
    {"duplicate tag", head2 + "$Nodes\n2\n1 0 0 0\n1 1 0 0\n$EndNodes\n", "defined twice", 7},
    {"block overflow", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 1 1 1\n2 1 0 2\n1\n2\n0 0 0\n1 0 0\n$EndNodes\n",
     "more nodes than the 1 declared", 6},
    {"unclosed section", head2 + "$Comments\nhello\n", "not closed", 0},
    {"nodes before format", "$Nodes\n0\n$EndNodes\n", "before $MeshFormat", 1}};
  for(const Case& c : cases) {
    Surface_mesh m;
    const auto r = read_string(c.text, m);
    BOOST_TEST_MESSAGE(c.name << ": " << r.message);
    BOOST_CHECK_MESSAGE(!r.ok, c.name << " was accepted");
    BOOST_CHECK_MESSAGE(r.message.find(c.expected) != std::string::npos, c.name << ": unexpected message: " << r.message);
    BOOST_CHECK_MESSAGE(r.message.rfind("Gmsh ", 0) == 0, c.name << ": " << r.message);
    if(c.line > 0) BOOST_CHECK_MESSAGE(r.line == c.line, c.name << ": line " << r.line << " instead of " << c.line);
    BOOST_CHECK_EQUAL(vertices(m).size(), 0u);
  }
  // every prefix of a valid file: an error or (for the complete file) success, never a crash
  std::size_t refused = 0;
  for(std::size_t n = 0; n < good2.size(); n += 7) {
    Surface_mesh m;
    refused += read_string(good2.substr(0, n), m).ok ? 0 : 1;
  }
  BOOST_CHECK_GT(refused, 0u);
  // deterministic mutations of valid files (bytes replaced, deleted, inserted, huge numbers):
  // an error or a valid mesh, never a crash (the sanitizer pass runs this too)
  std::uint32_t seed = 12345;
  auto rnd = [&seed](std::uint32_t n) {
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) % n;
  };
  const std::string alphabet = "0123456789-+.eE $\n\t\rnaif", huge = "99999999999999999999";
  std::size_t accepted = 0, mutations = 0;
  for(const std::string* good : {&good2, &good4})
    for(int k = 0; k < 1500; ++k) {
      std::string text = *good;
      for(std::uint32_t m = 0, nm = 1 + rnd(4); m < nm; ++m) {
        const std::size_t at = rnd(std::uint32_t(text.size()));
        switch(rnd(5)) {
        case 0: text[at] = alphabet[rnd(std::uint32_t(alphabet.size()))]; break;
        case 1: text.erase(at, 1 + rnd(8)); break;
        case 2: text.insert(at, 1, alphabet[rnd(std::uint32_t(alphabet.size()))]); break;
        case 3: text.insert(at, huge.substr(0, 1 + rnd(std::uint32_t(huge.size())))); break;
        default: text[at] = char(rnd(256)); break;
        }
      }
      Surface_mesh m;
      const auto r = read_string(text, m);
      ++mutations;
      if(r.ok) {
        ++accepted;
        BOOST_CHECK(CGAL::is_valid_polygon_mesh(m));
        BOOST_CHECK_GT(faces(m).size(), 0u);
      } else {
        BOOST_CHECK(vertices(m).size() == 0 && !r.message.empty());
      }
    }
  BOOST_TEST_MESSAGE(mutations << " mutated files: " << accepted << " accepted, the others refused");
  // the written quad mesh has no triangle
  const Plate& p = plate();
  std::ostringstream q;
  BOOST_REQUIRE(FQM::write_gmsh(q, p.quads, p.tm).ok);
  Surface_mesh m;
  const auto r = read_string(q.str(), m);
  BOOST_CHECK(!r.ok);
  BOOST_CHECK(r.message.find("no triangle") != std::string::npos);
  // a file that does not exist
  BOOST_CHECK(!FQM::read_gmsh_triangle_mesh(std::string("/nonexistent/x.msh"), m).ok);
}
