// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Decodes a fuzz input (a selector byte, then the text of a mesh file) the way a user would
// load a mesh, and runs the pipeline checks on it. Used by the libFuzzer harness and, on the
// committed corpus and regressions, by test_robustness.
//
// Selector byte b: mode = b % 8, allow_concave_corners = (b / 8) % 2, the entry points' size
// option from the table in run_fuzz_input() at b / 16 (the digits '0'-'9': the default size).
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
#include <CGAL/Foliation_quad_meshing/IO/read_triangle_mesh.h>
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

/// Inputs that would only exercise known defects of CGAL 5.5's readers, not the package, are
/// skipped (the harness's job is the pipeline): the screens of the package's own reader
/// (CGAL/Foliation_quad_meshing/IO/read_triangle_mesh.h: counts beyond the file's size, face
/// entries CGAL casts unchecked, binary and coloured OFF, OBJ index 0 or past the end), and
/// anything over 1 MB.
///
/// Reading into a Polyhedron_3 directly: CGAL 5.5's Polyhedron_incremental_builder_3 loops
/// forever on some soups that are not polygon meshes (18 triangles, one of them repeated with
/// the opposite orientation; regressions/cgal_polyhedron_builder_loops.off), so that path first
/// reads the polygon soup and skips it unless it is read and PMP::is_polygon_soup_a_polygon_mesh()
/// holds (that input is not even a valid soup: a face line ends in a stray byte).
inline bool input_is_plausible(const std::string& text, bool obj)
{
  if(text.size() > (1u << 20)) return false;
  std::string why;
  return obj ? CGAL::Foliation_quad_meshing::internal::obj_text_is_plausible(text, why)
             : CGAL::Foliation_quad_meshing::internal::off_text_is_plausible(text, why);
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
  // the size asked of the entry points: the table is indexed by the selector's high nibble,
  // the ASCII digits (high nibble 3, the committed corpus) asking for the default size
  struct Size { int kind; double value; };
  static const Size sizes[16] = {{1, 1e100}, {1, 0.5}, {1, 3}, {0, 0}, {1, 1e9}, {2, 1e-100}, {2, 1e-4}, {2, 0.3},
                                 {2, 1e3}, {1, 1e45}, {1, 7}, {2, 1.5}, {1, 40}, {2, 0.05}, {1, 1e6}, {2, 1e300}};
  opt.size_kind = sizes[data[0] / 16].kind;
  opt.size = sizes[data[0] / 16].value;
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
