// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Decodes a fuzz input (a selector byte, then the text of a mesh file) the way a user would
// load a mesh, and runs the pipeline checks on it. Used by the libFuzzer harness and, on the
// committed corpus and regressions, by test_robustness.
//
// Selector byte b: mode = b % 8, allow_concave_corners = (b / 8) % 2.
//   mode & 1 : 0 = OFF, 1 = OBJ
//   mode >> 1: 0 = CGAL::IO::read_OFF / read_OBJ into a CGAL::Surface_mesh
//              1 = the same into a CGAL::Polyhedron_3
//              2 = polygon soup -> PMP::repair_polygon_soup -> PMP::orient_polygon_soup ->
//                  PMP::polygon_soup_to_polygon_mesh into a Surface_mesh
//              3 = the same into a Polyhedron_3
// So '0' is OFF into a Surface_mesh, '1' OBJ into a Surface_mesh, '4' OFF via the repaired
// soup, '8' OFF into a Surface_mesh with concave corners allowed.

#ifndef FQM_FUZZ_INPUT_H
#define FQM_FUZZ_INPUT_H

#include "fqm_pipeline_check.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OBJ.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/OFF/File_scanner_OFF.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace fqm_check {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Fuzz_kernel;
typedef CGAL::Surface_mesh<Fuzz_kernel::Point_3> Fuzz_surface_mesh;
typedef CGAL::Polyhedron_3<Fuzz_kernel> Fuzz_polyhedron;

struct Fuzz_outcome
{
  bool loaded = false;        // the file was read into a mesh
  bool skipped = false;       // rejected before reading (see input_is_plausible)
  std::string how;            // the loading path
  Pipeline_result result;     // the pipeline run, when loaded
};

/// Inputs that would only exercise known properties of CGAL 5.5's OFF reader, not the
/// package, are skipped (the harness's job is the pipeline):
/// - the reader sizes its arrays from the header and from each face's vertex count before
///   reading them, so a 20-byte file can ask for gigabytes: counts beyond what the file could
///   hold are skipped;
/// - its header parser itself computes `int(2.1 * (vertices + facets + 10))` when the file
///   gives no edge count, undefined behaviour for counts near 2^31 (found by this harness;
///   regressions/cgal_off_header_count_overflow.off): the header's counts are screened from the
///   text before CGAL's scanner sees them;
/// - it converts every entry of a face line, read as a double, to an integer or a colour
///   channel with a plain cast, which is undefined behaviour for negative, huge or NaN values:
///   face lines must hold non-negative integers below 1e15 and no face colour;
/// - the binary and coloured variants (more such casts) are skipped; and anything over 1 MB;
/// - OBJ: a face index equal to the vertex count, or 0 (unchecked by CGAL 5.5's read_OBJ()).
///
/// Reading into a Polyhedron_3 directly: CGAL 5.5's Polyhedron_incremental_builder_3 loops
/// forever on some soups that are not polygon meshes (18 triangles, one of them repeated with
/// the opposite orientation; regressions/cgal_polyhedron_builder_loops.off), so that path first
/// reads the polygon soup and skips it unless it is read and PMP::is_polygon_soup_a_polygon_mesh()
/// holds (that input is not even a valid soup: a face line ends in a stray byte).
/// The scan mirrors CGAL's reader (CGAL/IO/OFF.h, File_scanner_OFF) with the same scanner.
///
/// Header screen: the first tokens of the file (comments skipped as skip_comment_OFF does)
/// hold the keyword and the counts; each integer prefix CGAL would read with `in >> int` must
/// not exceed the file's size, and the binary variant is refused before its counts are read.
inline bool off_header_is_plausible(const std::string& text)
{
  std::istringstream is(text);
  std::string token;
  for(int read = 0; read < 6 && (is >> token); ) {
    if(token[0] == '#') { std::getline(is, token); continue; }
    ++read;
    if(token.find("BINARY") != std::string::npos) return false;
    std::size_t i = (token[0] == '-' || token[0] == '+') ? 1 : 0;
    double value = 0;
    for(; i < token.size() && std::isdigit(static_cast<unsigned char>(token[i])); ++i)
      value = 10 * value + (token[i] - '0');
    if(value > double(text.size())) return false;
  }
  return true;
}

inline bool input_is_plausible(const std::string& text, bool obj)
{
  if(text.size() > (1u << 20)) return false;
  if(obj) {
    // CGAL 5.5's read_OBJ() checks its face indices with `maxi > points.size()` instead of
    // `>=`, and reads index 0 as the relative index "points.size() + 0", so a face index equal
    // to the vertex count, or 0, reaches the mesh builder as an out-of-bounds read (both found
    // by this harness; regressions/cgal_read_obj_index_*). Same parse as CGAL/IO/OBJ.h;
    // relative (negative) indices must point to a vertex read before the face.
    std::istringstream is(text);
    std::string line, s;
    long nv = 0, maxi = 0;
    while(std::getline(is, line)) {
      std::istringstream iss(line);
      if(!(iss >> s)) continue;
      if(s == "v") ++nv;
      else if(s == "f") {
        int i;
        while(iss >> i) {
          if(i == 0 || (i < 0 && -long(i) > nv)) return false;
          maxi = (std::max)(maxi, long(i));
          iss.ignore(256, ' ');
        }
      }
    }
    return maxi <= nv;
  }
  if(!off_header_is_plausible(text)) return false;
  std::istringstream is(text);
  CGAL::File_scanner_OFF scanner(is, false);
  if(is.fail()) return true; // the reader will refuse it
  if(scanner.binary() || scanner.has_colors() || scanner.size_of_vertices() > text.size() ||
     scanner.size_of_facets() > text.size())
    return false;
  for(std::size_t i = 0; i < scanner.size_of_vertices(); ++i) {
    double x(0), y(0), z(0), w(0);
    scanner.scan_vertex(x, y, z, w);
    if(scanner.has_normals()) { double a, b, c; scanner.scan_normal(a, b, c); }
    if(scanner.has_textures()) { double a, b; scanner.scan_texture(a, b); }
    if(!is.good()) return true;
  }
  const double limit = double(text.size());
  for(std::size_t i = 0; i < scanner.size_of_facets(); ++i) {
    CGAL::skip_comment_OFF(is);
    std::string line;
    std::getline(is, line);
    const std::size_t pos = line.find('#');
    if(pos != std::string::npos) line = line.substr(0, pos);
    std::istringstream ls(line);
    std::vector<double> entries;
    double d;
    while(ls >> CGAL::IO::iformat(d)) entries.push_back(d);
    if(entries.empty()) return true; // the reader stops here
    for(double e : entries)
      if(!(e >= 0 && e < 1e15)) return false;
    if(!(entries[0] <= limit) || entries.size() != std::size_t(entries[0]) + 1) return false;
    if(!is.good() && !is.eof()) return true;
  }
  return true;
}

inline bool soup_is_a_polygon_mesh(const std::string& text, bool obj)
{
  std::vector<Fuzz_kernel::Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  std::istringstream is(text);
  const bool read = obj ? CGAL::IO::read_OBJ(is, points, polygons) : CGAL::IO::read_OFF(is, points, polygons);
  if(!read) return false; // not even a soup (the Polyhedron reader may still take it, and hang)
  for(const auto& f : polygons)
    for(std::size_t i : f)
      if(i >= points.size()) return false;
  return CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons);
}

template <typename Mesh>
bool read_direct(const std::string& text, bool obj, Mesh& m)
{
  std::istringstream is(text);
  return obj ? CGAL::IO::read_OBJ(is, m) : CGAL::IO::read_OFF(is, m);
}

template <typename Mesh>
bool read_repaired_soup(const std::string& text, bool obj, Mesh& m)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<Fuzz_kernel::Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  std::istringstream is(text);
  const bool read = obj ? CGAL::IO::read_OBJ(is, points, polygons) : CGAL::IO::read_OFF(is, points, polygons);
  if(!read) return false;
  for(const auto& f : polygons)
    for(std::size_t i : f)
      if(i >= points.size()) return false; // the reader should have refused: not our business
  PMP::repair_polygon_soup(points, polygons);
  PMP::orient_polygon_soup(points, polygons);
  if(!PMP::is_polygon_soup_a_polygon_mesh(polygons)) return false;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, m);
  return true;
}

inline Fuzz_outcome run_fuzz_input(const std::uint8_t* data, std::size_t size,
                                   Pipeline_options opt = Pipeline_options())
{
  Fuzz_outcome out;
  if(size == 0) { out.skipped = true; return out; }
  const unsigned mode = data[0] % 8;
  opt.allow_concave = (data[0] / 8) % 2 == 1;
  const bool obj = (mode & 1) != 0;
  const unsigned path = mode >> 1;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  out.how = std::string(obj ? "OBJ" : "OFF") +
            (path == 0 ? " read into Surface_mesh" : path == 1 ? " read into Polyhedron_3"
             : path == 2 ? " soup repaired into Surface_mesh" : " soup repaired into Polyhedron_3") +
            (opt.allow_concave ? ", concave corners allowed" : "");
  if(!input_is_plausible(text, obj)) { out.skipped = true; return out; }
  if(path == 0 || path == 2) {
    Fuzz_surface_mesh m;
    out.loaded = path == 0 ? read_direct(text, obj, m) : read_repaired_soup(text, obj, m);
    if(out.loaded) out.result = run_pipeline(m, opt);
  } else {
    if(path == 1 && !soup_is_a_polygon_mesh(text, obj)) { out.skipped = true; return out; }
    Fuzz_polyhedron m;
    out.loaded = path == 1 ? read_direct(text, obj, m) : read_repaired_soup(text, obj, m);
    if(out.loaded) out.result = run_pipeline(m, opt);
  }
  return out;
}

} // namespace fqm_check

#endif // FQM_FUZZ_INPUT_H
