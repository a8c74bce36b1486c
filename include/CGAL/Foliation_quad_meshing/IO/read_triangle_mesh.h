// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A reader that says what is wrong with a mesh file instead of failing silently or taking the
// machine's memory: the file's counts are screened against its size before CGAL's reader sees
// it, the polygon soup is checked (indices, coordinates, triangles, duplicate faces,
// non-manifold edges and vertices, orientability), inconsistent orientations are repaired with
// PMP::orient_polygon_soup, and only then is the mesh built.

#ifndef CGAL_FOLIATION_QUAD_MESHING_IO_READ_TRIANGLE_MESH_H
#define CGAL_FOLIATION_QUAD_MESHING_IO_READ_TRIANGLE_MESH_H

#include <CGAL/Foliation_quad_meshing/status.h>

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/OFF/File_scanner_OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <boost/functional/hash.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <unordered_map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief what `read_triangle_mesh()` found.
*/
enum class Mesh_file_status
{
  OK = 0,              ///< the mesh was read (`mesh_status` may still refuse it, see `Mesh_file_report`)
  CANNOT_OPEN,         ///< the file does not exist or cannot be read
  UNSUPPORTED_FORMAT,  ///< the extension is not one of `.off`, `.obj`, `.ply`, `.stl`
  IMPLAUSIBLE_COUNTS,  ///< the file announces more elements than its size can hold, or an entry no reader can take
  UNREADABLE           ///< CGAL's reader for the format refused the file
};

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the report of `read_triangle_mesh()`.

  A file that was read but does not describe a valid triangle mesh has `file_status == OK` and a
  `mesh_status` of the package's `Status`: `NON_FINITE_COORDINATES`, `NOT_TRIANGLE_MESH` or
  `INVALID_MESH` (an index out of range, a face using a vertex twice, two faces on the same
  vertices, an edge in more than two faces, a vertex whose faces form several fans, a surface
  that cannot be oriented); the message names the elements at fault.
*/
struct Mesh_file_report
{
  /// whether the file could be read
  Mesh_file_status file_status = Mesh_file_status::CANNOT_OPEN;
  /// whether what was read is a valid triangle mesh (`Status::OK`), else why not
  Status mesh_status = Status::INVALID_MESH;
  /// the format, from the extension: `"OFF"`, `"OBJ"`, `"PLY"` or `"STL"`
  std::string format;
  /// one sentence: what was read, or what is wrong
  std::string message;
  /// numbers of points and polygons of the file's polygon soup
  std::size_t number_of_points = 0;
  /// number of polygons
  std::size_t number_of_polygons = 0;
  /// number of faces whose orientation was reversed to agree with their neighbours
  std::size_t number_of_reoriented_faces = 0;
  /// `true` iff the mesh was read and is a valid triangle mesh
  bool ok() const { return file_status == Mesh_file_status::OK && mesh_status == Status::OK; }
};

namespace internal {

inline std::string lower_extension(const std::string& file)
{
  const std::size_t dot = file.find_last_of('.');
  std::string e = dot == std::string::npos ? "" : file.substr(dot + 1);
  for(char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// OFF header: the keyword and the counts are the first tokens (comments skipped as CGAL's
// skip_comment_OFF does); each integer prefix CGAL reads with `in >> int` must not exceed the
// file's size (CGAL 5.5 sizes its arrays from them, and computes `int(2.1 * (v + f + 10))`
// when the edge count is missing: undefined behaviour near 2^31).
inline bool off_header_counts_are_plausible(const std::string& text, std::string& why)
{
  std::istringstream is(text);
  std::string token;
  for(int read = 0; read < 6 && (is >> token);) {
    if(token[0] == '#') {
      std::getline(is, token);
      continue;
    }
    ++read;
    if(token.find("BINARY") != std::string::npos) {
      why = "binary OFF is not supported (CGAL 5.5 reads its counts unchecked)";
      return false;
    }
    std::size_t i = (token[0] == '-' || token[0] == '+') ? 1 : 0;
    double value = 0;
    for(; i < token.size() && std::isdigit(static_cast<unsigned char>(token[i])); ++i) value = 10 * value + (token[i] - '0');
    if(value > double(text.size())) {
      why = "the header announces " + token + " elements, more than the file's " + std::to_string(text.size()) + " bytes can hold";
      return false;
    }
  }
  return true;
}

// The whole OFF text as CGAL 5.5's reader will see it: counts against the size, then every
// face line of non-negative integers below 1e15 with as many indices as announced (the reader
// casts every entry to an integer with a plain cast, undefined for negative, huge or NaN values),
// and no colours (more such casts).
inline bool off_text_is_plausible(const std::string& text, std::string& why)
{
  if(!off_header_counts_are_plausible(text, why)) return false;
  std::istringstream is(text);
  CGAL::File_scanner_OFF scanner(is, false);
  if(is.fail()) return true; // the reader will refuse it
  if(scanner.binary()) {
    why = "binary OFF is not supported";
    return false;
  }
  if(scanner.has_colors()) {
    why = "coloured OFF is not supported";
    return false;
  }
  // a vertex takes at least 6 bytes ("0 0 0\n"), a face at least 8 ("3 0 1 2\n")
  if(double(scanner.size_of_vertices()) * 6 + double(scanner.size_of_facets()) * 8 > double(text.size())) {
    why = "the header announces " + std::to_string(scanner.size_of_vertices()) + " vertices and " +
          std::to_string(scanner.size_of_facets()) + " faces, more than the file's " + std::to_string(text.size()) +
          " bytes can hold";
    return false;
  }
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
      if(!(e >= 0 && e < 1e15 && e == std::floor(e))) {
        why = "face " + std::to_string(i) + " has the entry '" + line + "': not a list of non-negative integers";
        return false;
      }
    if(!(entries[0] <= limit) || entries.size() != std::size_t(entries[0]) + 1) {
      why = "face " + std::to_string(i) + " announces " + std::to_string(std::size_t(entries[0])) + " vertices but lists " +
            std::to_string(entries.size() - 1) + " (colours are not supported)";
      return false;
    }
    if(!is.good() && !is.eof()) return true;
  }
  return true;
}

// OBJ: CGAL 5.5's read_OBJ() checks face indices with `maxi > points.size()` instead of `>=`
// and reads index 0 as "points.size() + 0": both reach the builder out of bounds. Relative
// (negative) indices must point to a vertex read before the face.
inline bool obj_text_is_plausible(const std::string& text, std::string& why)
{
  std::istringstream is(text);
  std::string line, s;
  long nv = 0, maxi = 0, face = 0;
  while(std::getline(is, line)) {
    std::istringstream iss(line);
    if(!(iss >> s)) continue;
    if(s == "v") ++nv;
    else if(s == "f") {
      int i;
      while(iss >> i) {
        if(i == 0 || (i < 0 && -long(i) > nv)) {
          why = "face " + std::to_string(face) + " has the index " + std::to_string(i) + " (OBJ indices start at 1)";
          return false;
        }
        maxi = (std::max)(maxi, long(i));
        iss.ignore(256, ' ');
      }
      ++face;
    }
  }
  if(maxi > nv) {
    why = "a face uses vertex " + std::to_string(maxi) + " of " + std::to_string(nv);
    return false;
  }
  return true;
}

// PLY: the element counts of the header against the size (a vertex takes at least 6 bytes in
// ASCII, 12 in binary; a face at least 8 and 13).
inline bool ply_text_is_plausible(const std::string& text, std::string& why)
{
  std::istringstream is(text);
  std::string line;
  bool binary = false;
  double bytes = 0;
  while(std::getline(is, line) && line.rfind("end_header", 0) != 0) {
    std::istringstream ls(line);
    std::string key, name, count;
    ls >> key;
    if(key == "format") binary = line.find("binary") != std::string::npos;
    if(key != "element") continue;
    ls >> name >> count;
    const double n = std::strtod(count.c_str(), nullptr);
    if(!(n >= 0)) {
      why = "the header's element '" + name + "' has the count '" + count + "'";
      return false;
    }
    bytes += n * (name == "vertex" ? (binary ? 12 : 6) : (binary ? 13 : 8));
  }
  if(bytes > double(text.size())) {
    why = "the header announces more elements than the file's " + std::to_string(text.size()) + " bytes can hold";
    return false;
  }
  return true;
}

// STL: a binary file holds 84 + 50 n bytes for n triangles.
inline bool stl_text_is_plausible(const std::string& text, std::string& why)
{
  if(text.compare(0, 5, "solid") == 0 && text.find("facet") != std::string::npos) return true; // ASCII
  if(text.size() < 84) {
    why = "a binary STL file needs at least 84 bytes";
    return false;
  }
  std::uint32_t n = 0;
  for(int i = 3; i >= 0; --i) n = (n << 8) | static_cast<unsigned char>(text[80 + i]);
  if(84. + 50. * double(n) != double(text.size())) {
    why = "the binary header announces " + std::to_string(n) + " triangles, which need " +
          std::to_string(84 + 50 * std::uint64_t(n)) + " bytes; the file has " + std::to_string(text.size());
    return false;
  }
  return true;
}

// The faces on each edge of a soup of triangles, the edge keyed by its sorted vertex pair.
typedef std::unordered_map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>,
                           boost::hash<std::pair<std::size_t, std::size_t> > >
  Soup_edge_faces;

inline std::pair<std::size_t, std::size_t> soup_edge(std::size_t a, std::size_t b)
{
  return std::make_pair((std::min)(a, b), (std::max)(a, b));
}

// `true` iff the triangle `p` traverses the edge from `a` to `b`.
inline bool soup_face_has_directed_edge(const std::vector<std::size_t>& p, std::size_t a, std::size_t b)
{
  for(int i = 0; i < 3; ++i)
    if(p[i] == a && p[(i + 1) % 3] == b) return true;
  return false;
}

template <typename Point>
bool soup_coordinates_are_finite(const std::vector<Point>& points, std::string& why)
{
  for(std::size_t i = 0; i < points.size(); ++i)
    for(int c = 0; c < 3; ++c)
      if(!(std::isfinite)(CGAL::to_double(points[i][c]))) {
        std::ostringstream o;
        o << "vertex " << i << " has a non-finite coordinate";
        why = o.str();
        return false;
      }
  return true;
}

// Each face in turn: its indices, its size, its vertices, not a repeat of an earlier face; the
// faces of each edge are collected on the way (the checks that follow need them).
template <typename Point>
Status check_soup_faces(const std::vector<Point>& points, const std::vector<std::vector<std::size_t> >& polygons,
                        Soup_edge_faces& edge_faces, std::string& why)
{
  std::ostringstream o;
  std::unordered_map<std::array<std::size_t, 3>, std::size_t, boost::hash<std::array<std::size_t, 3> > > seen;
  for(std::size_t f = 0; f < polygons.size(); ++f) {
    const auto& p = polygons[f];
    for(std::size_t i : p)
      if(i >= points.size()) {
        o << "face " << f << " uses vertex " << i << " of " << points.size();
        why = o.str();
        return Status::INVALID_MESH;
      }
    if(p.size() != 3) {
      o << "face " << f << " has " << p.size() << " vertices: the method needs a triangle mesh";
      why = o.str();
      return Status::NOT_TRIANGLE_MESH;
    }
    if(p[0] == p[1] || p[1] == p[2] || p[2] == p[0]) {
      o << "face " << f << " uses a vertex twice (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
      why = o.str();
      return Status::INVALID_MESH;
    }
    std::array<std::size_t, 3> key = {{p[0], p[1], p[2]}};
    std::sort(key.begin(), key.end());
    const auto ins = seen.emplace(key, f);
    if(!ins.second) {
      o << "faces " << ins.first->second << " and " << f << " have the same vertices " << key[0] << ", " << key[1] << ", "
        << key[2];
      why = o.str();
      return Status::INVALID_MESH;
    }
    for(int i = 0; i < 3; ++i) edge_faces[soup_edge(p[i], p[(i + 1) % 3])].push_back(f);
  }
  return Status::OK;
}

inline bool soup_edges_are_manifold(const Soup_edge_faces& edge_faces, std::string& why)
{
  for(const auto& ef : edge_faces)
    if(ef.second.size() > 2) {
      std::ostringstream o;
      o << "the edge between vertices " << ef.first.first << " and " << ef.first.second << " is in " << ef.second.size()
        << " faces (" << ef.second[0] << ", " << ef.second[1] << ", " << ef.second[2] << (ef.second.size() > 3 ? ", ..." : "")
        << "): not a manifold";
      why = o.str();
      return false;
    }
  return true;
}

// Orientability: a breadth-first walk across the manifold edges gives each face a parity
// relative to its component's first face; a face reached with both parities means there is
// no consistent orientation (a Moebius strip).
inline bool soup_is_orientable(const std::vector<std::vector<std::size_t> >& polygons, const Soup_edge_faces& edge_faces,
                               std::string& why)
{
  std::vector<int> flip(polygons.size(), -1);
  for(std::size_t start = 0; start < polygons.size(); ++start) {
    if(flip[start] >= 0) continue;
    flip[start] = 0;
    std::vector<std::size_t> queue(1, start);
    for(std::size_t q = 0; q < queue.size(); ++q) {
      const std::size_t f = queue[q];
      const auto& p = polygons[f];
      for(int i = 0; i < 3; ++i) {
        const std::size_t a = p[i], b = p[(i + 1) % 3];
        for(std::size_t g : edge_faces.at(soup_edge(a, b))) {
          if(g == f) continue;
          // consistent neighbours traverse the shared edge in opposite directions
          const int wanted = flip[f] ^ (soup_face_has_directed_edge(polygons[g], a, b) ? 1 : 0);
          if(flip[g] < 0) {
            flip[g] = wanted;
            queue.push_back(g);
          } else if(flip[g] != wanted) {
            std::ostringstream o;
            o << "the surface cannot be oriented (a Moebius strip?): faces " << f << " and " << g
              << " cannot agree across the edge between vertices " << a << " and " << b;
            why = o.str();
            return false;
          }
        }
      }
    }
  }
  return true;
}

// Non-manifold vertices: the faces around a vertex must form one fan (faces joined by the
// edges at the vertex).
inline bool soup_vertices_are_manifold(std::size_t number_of_points, const std::vector<std::vector<std::size_t> >& polygons,
                                       const Soup_edge_faces& edge_faces, std::string& why)
{
  std::vector<std::vector<std::size_t> > vertex_faces(number_of_points);
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(std::size_t i : polygons[f]) vertex_faces[i].push_back(f);
  for(std::size_t v = 0; v < number_of_points; ++v) {
    const auto& fs = vertex_faces[v];
    if(fs.empty()) continue; // an isolated vertex: the feasibility analysis says NOT_CONNECTED
    std::vector<std::size_t> fan(1, fs[0]);
    std::vector<char> in_fan(fs.size(), 0);
    in_fan[0] = 1;
    for(std::size_t q = 0; q < fan.size(); ++q) {
      const auto& p = polygons[fan[q]];
      for(std::size_t w : p) {
        if(w == v) continue;
        for(std::size_t g : edge_faces.at(soup_edge(v, w))) {
          const std::size_t k = std::size_t(std::find(fs.begin(), fs.end(), g) - fs.begin());
          if(k < fs.size() && !in_fan[k]) {
            in_fan[k] = 1;
            fan.push_back(g);
          }
        }
      }
    }
    if(fan.size() != fs.size()) {
      std::ostringstream o;
      o << "vertex " << v << " is not manifold: its " << fs.size() << " faces form more than one fan";
      why = o.str();
      return false;
    }
  }
  return true;
}

// Consistent orientation by CGAL (it succeeds without duplicating a point once the checks above
// hold); a face is reoriented if its vertex cycle was reversed.
template <typename Point>
Status orient_soup(std::vector<Point>& points, std::vector<std::vector<std::size_t> >& polygons, std::size_t& reoriented,
                   std::string& why)
{
  const std::vector<std::vector<std::size_t> > before = polygons;
  if(!Polygon_mesh_processing::orient_polygon_soup(points, polygons)) {
    why = "the polygon soup could not be oriented without duplicating vertices";
    return Status::INVALID_MESH;
  }
  reoriented = 0;
  for(std::size_t f = 0; f < polygons.size(); ++f)
    if(!soup_face_has_directed_edge(polygons[f], before[f][0], before[f][1])) ++reoriented;
  return Status::OK;
}

// Checks the soup and says what is wrong with it, naming the elements; orients it consistently.
template <typename Point>
Status check_and_orient_soup(std::vector<Point>& points, std::vector<std::vector<std::size_t> >& polygons,
                             std::size_t& reoriented, std::string& why)
{
  if(!soup_coordinates_are_finite(points, why)) return Status::NON_FINITE_COORDINATES;
  if(polygons.empty()) {
    why = "the file has no face";
    return Status::INVALID_MESH;
  }
  Soup_edge_faces edge_faces;
  const Status faces_status = check_soup_faces(points, polygons, edge_faces, why);
  if(faces_status != Status::OK) return faces_status;
  if(!soup_edges_are_manifold(edge_faces, why) || !soup_is_orientable(polygons, edge_faces, why) ||
     !soup_vertices_are_manifold(points.size(), polygons, edge_faces, why))
    return Status::INVALID_MESH;
  return orient_soup(points, polygons, reoriented, why);
}

} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief reads a triangle mesh from an OFF, OBJ, PLY or STL file and says exactly what is wrong
  with it when it is not a valid triangle mesh.

  The file's text is screened first: counts announced by a header must fit in the file's size
  (a 60-byte file cannot ask for gigabytes), and entries that CGAL 5.5's readers convert
  unchecked (negative or non-integral face indices in OFF, index 0 in OBJ, binary OFF) are
  refused. The polygon soup is then checked for non-finite coordinates, out-of-range indices,
  faces that are not triangles or use a vertex twice, duplicate faces, edges in more than two
  faces, non-manifold vertices and non-orientable surfaces; faces oriented against their
  neighbours are reversed (`Polygon_mesh_processing::orient_polygon_soup()`); finally the mesh is
  built with `Polygon_mesh_processing::polygon_soup_to_polygon_mesh()`. Nothing throws.

  \tparam PolygonMesh a model of `MutableFaceGraph` with an internal vertex point map
  \param filename the file; its extension selects the format
  \param pm receives the mesh when the report is `ok()`; it is cleared otherwise
  \return the report
*/
template <typename PolygonMesh>
Mesh_file_report read_triangle_mesh(const std::string& filename, PolygonMesh& pm)
{
  typedef typename boost::property_traits<typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type
    Point;
  Mesh_file_report r;
  CGAL::clear(pm);
  const std::string ext = internal::lower_extension(filename);
  r.format = ext == "off" ? "OFF" : ext == "obj" ? "OBJ" : ext == "ply" ? "PLY" : ext == "stl" ? "STL" : "";
  std::ifstream in(filename, std::ios::binary);
  if(!in) {
    r.file_status = Mesh_file_status::CANNOT_OPEN;
    r.message = "cannot open " + filename;
    return r;
  }
  if(r.format.empty()) {
    r.file_status = Mesh_file_status::UNSUPPORTED_FORMAT;
    r.message = filename + ": unsupported format '." + ext + "' (supported: .off, .obj, .ply, .stl)";
    return r;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::string why;
  const bool plausible = ext == "off" ? internal::off_text_is_plausible(text, why)
                       : ext == "obj" ? internal::obj_text_is_plausible(text, why)
                       : ext == "ply" ? internal::ply_text_is_plausible(text, why)
                                      : internal::stl_text_is_plausible(text, why);
  if(!plausible) {
    r.file_status = Mesh_file_status::IMPLAUSIBLE_COUNTS;
    r.message = filename + " (" + r.format + "): " + why;
    return r;
  }
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  bool read = false;
  {
    std::istringstream is(text, std::ios::binary);
    if(ext == "off") read = CGAL::IO::read_OFF(is, points, polygons);
    else if(ext == "obj") read = CGAL::IO::read_OBJ(is, points, polygons);
    else if(ext == "ply") read = CGAL::IO::read_PLY(is, points, polygons);
    else read = CGAL::IO::read_STL(is, points, polygons);
  }
  r.number_of_points = points.size();
  r.number_of_polygons = polygons.size();
  if(!read && ext != "stl") {
    // CGAL's text readers stop at a coordinate that does not parse as a finite double ("nan",
    // "inf", "1e400"): say so rather than "unreadable"
    std::istringstream is(text);
    std::string line;
    for(std::size_t number = 1; std::getline(is, line); ++number) {
      std::istringstream ls(line);
      std::string token;
      while(ls >> token) {
        char* end = nullptr;
        const double x = std::strtod(token.c_str(), &end);
        if(end != token.c_str() && *end == '\0' && !(std::isfinite)(x)) {
          r.file_status = Mesh_file_status::OK;
          r.mesh_status = Status::NON_FINITE_COORDINATES;
          r.message = filename + " (" + r.format + "): line " + std::to_string(number) + " has the non-finite number '" + token + "'";
          return r;
        }
      }
    }
  }
  if(!read) {
    r.file_status = Mesh_file_status::UNREADABLE;
    r.message = filename + ": CGAL's " + r.format + " reader cannot read it (truncated, or not " + r.format + ")";
    return r;
  }
  r.file_status = Mesh_file_status::OK;
  r.mesh_status = internal::check_and_orient_soup(points, polygons, r.number_of_reoriented_faces, why);
  if(r.mesh_status != Status::OK) {
    r.message = filename + " (" + r.format + "): " + why;
    return r;
  }
  Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, pm);
  std::ostringstream o;
  o << filename << " (" << r.format << "): " << points.size() << " vertices, " << polygons.size() << " triangles";
  if(r.number_of_reoriented_faces > 0) o << ", " << r.number_of_reoriented_faces << " faces reoriented to agree with their neighbours";
  r.message = o.str();
  return r;
}

} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_IO_READ_TRIANGLE_MESH_H
