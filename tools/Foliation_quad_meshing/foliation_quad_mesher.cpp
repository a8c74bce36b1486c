// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's command-line tool: meshes a triangle surface with quads by the
// corner-preserving foliation method (or the plain one with --plain). `--help` prints the
// synopsis and the exit statuses:
//   0  a quad mesh that passes the package's output contract was written;
//   2  the input was refused, or the mesh failed the contract (one line on stderr with the
//      status and the reason; a mesh that failed its check is still written, for inspection);
//   1  unreadable input, unwritable output, or a bad argument (one line on stderr: why).
// A run that lasts more than a second shows the stage it is in on stderr (not with --quiet);
// stdout carries the summary only.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Foliation_quad_meshing/IO/quad_mesh_io.h>
#include <CGAL/Foliation_quad_meshing/IO/read_triangle_mesh.h>

#include <boost/property_map/property_map.hpp>

#include <CGAL/corner_preserving_foliation_quad_mesh.h>

#include <Eigen/Dense>

#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#ifdef _WIN32
#include <io.h>
#define FQM_ISATTY _isatty
#else
#include <unistd.h>
#define FQM_ISATTY isatty
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace FQM = CGAL::Foliation_quad_meshing;
namespace FQMP = CGAL::Foliation_quad_meshing::parameters;
typedef FQM::Foliation_quad_mesh_result<Mesh> Result;

namespace {

struct Options
{
  std::string input = std::string(FQM_EXAMPLE_DATA_DIR) + "/plate_with_hole.off";
  std::string output;
  std::string report;
  std::string svg;
  double edge_length = 0;
  double quads = 0;
  double memory_limit_mib = 8192;
  std::size_t weight_search_faces = 20000;
  bool plain = false, allow_concave = false, equal_weights = false, msh22 = false, no_smoothing = false, quiet = false,
       sequential = false;
  int tagging = -1;
};

const char* synopsis =
  " [INPUT] [OUTPUT] [--edge-length H | --quads N] [--plain] [--tagging T] [--equal-weights]"
  " [--no-smoothing] [--sequential] [--weight-search-faces N]"
  " [--allow-concave] [--memory-limit MIB] [--msh22] [--report FILE.json] [--svg FILE.svg] [--quiet] [--help]";

void help(const char* program)
{
  std::cout << "usage: " << program << synopsis << "\n\n"
            << "Meshes a triangulated genus-0 surface with boundary (INPUT: .off, .obj, .ply, .stl or Gmsh .msh;\n"
            << "default: the bundled plate_with_hole.off) with quads by the corner-preserving foliation method,\n"
            << "or the plain one with --plain, and writes OUTPUT (.off, .obj, .ply, Gmsh .msh with the boundary\n"
            << "loops, segments and corners as physical groups, or VTK .vtu with cylinder, scaled Jacobian,\n"
            << "aspect ratio and vertex kind; default: INPUT's name with _quads.off) and a picture (.svg).\n\n"
            << "  --edge-length H   target quad edge length, in [1e-6, 1] x the input's bounding box diagonal\n"
            << "  --quads N         target number of quads, at least 1\n"
            << "  --plain           the plain method: every boundary loop a leaf, no corner kept\n"
            << "  --tagging T       force one alternating tagging of the corner segments: 0 or 1; with k loops\n"
            << "                    with corners (reflex corners), 0 to 2^k - 1, bit i for the i-th loop\n"
            << "  --equal-weights   all star weights 1 instead of the automatic choice\n"
            << "  --no-smoothing    keep the extracted vertex positions (no smoothing post-pass)\n"
            << "  --sequential      run the taggings (with --plain: the two weight choices) one after the other\n"
            << "                    instead of at once on several threads (same output; less memory, more time)\n"
            << "  --weight-search-faces N\n"
            << "                    with 3 or more boundary loops, search the star weights on a simplified copy\n"
            << "                    of about N faces when the surface has more (default 20000; 0: on the surface)\n"
            << "  --allow-concave   mesh an input with concave corners anyway, for inspection (exit 2)\n"
            << "  --memory-limit M  refuse a run whose memory estimate exceeds M MiB (default 8192)\n"
            << "  --msh22           write .msh in Gmsh format 2.2 instead of 4.1\n"
            << "  --report F.json   write every number of the run to F.json\n"
            << "  --svg F.svg       the picture's file (default: OUTPUT's name with .svg)\n"
            << "  --quiet           no progress on stderr (by default a run that lasts more than 1 s shows\n"
            << "                    its current stage: one line overwritten on a terminal, else a line per stage)\n\n"
            << "Exit status: 0 a quad mesh that passes the output contract (pure quads, manifold, the input's\n"
            << "topology, every corner with its 2 - n quads, no inverted quad, vertices on the input) was\n"
            << "written; 2 the input was refused or the mesh failed the contract (the status and the reason on\n"
            << "stderr; a mesh that failed its check is written anyway, for inspection); 1 unreadable input,\n"
            << "unwritable output or a bad argument (the reason on stderr).\n";
}

int bad_usage(const char* program, const std::string& why)
{
  std::cerr << "error: " << why << "\nusage: " << program << synopsis << "\n";
  return EXIT_FAILURE;
}

// a count of at most `digits` decimal digits, no sign
bool parse_count(const std::string& s, std::size_t digits, std::size_t& x)
{
  if(s.empty() || s.size() > digits || s.find_first_not_of("0123456789") != std::string::npos) return false;
  x = std::size_t(std::stoull(s));
  return true;
}

bool parse_positive(const char* s, double& x)
{
  char* end = nullptr;
  x = std::strtod(s, &end);
  return end != s && *end == '\0' && std::isfinite(x) && x > 0;
}

// true iff `file` can be written; checked before the run, and leaves no file behind.
bool writable(const std::string& file)
{
  const bool existed = bool(std::ifstream(file));
  const bool ok = bool(std::ofstream(file, std::ios::app));
  if(ok && !existed) std::remove(file.c_str());
  return ok;
}

// "dir/name.off" -> "name_quads.off"
std::string default_output(const std::string& input)
{
  std::string name = input.substr(input.find_last_of("/\\") == std::string::npos ? 0 : input.find_last_of("/\\") + 1);
  const std::size_t dot = name.find_last_of('.');
  if(dot != std::string::npos && dot > 0) name = name.substr(0, dot);
  return name + "_quads.off";
}

std::string extension(const std::string& f)
{
  const std::size_t dot = f.find_last_of('.');
  std::string e = dot == std::string::npos ? "" : f.substr(dot + 1);
  for(char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// ---- JSON, by hand ----------------------------------------------------------------------

std::string js(const std::string& s)
{
  std::ostringstream o;
  o << '"';
  for(char c : s) {
    switch(c) {
      case '"': o << "\\\""; break;
      case '\\': o << "\\\\"; break;
      case '\n': o << "\\n"; break;
      case '\t': o << "\\t"; break;
      default:
        if(static_cast<unsigned char>(c) < 0x20) o << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec;
        else o << c;
    }
  }
  o << '"';
  return o.str();
}

std::string jn(double x)
{
  if(!std::isfinite(x)) return "null";
  std::ostringstream o;
  o << std::setprecision(17) << x;
  return o.str();
}

template <typename T>
std::string jarray(const std::vector<T>& v)
{
  std::ostringstream o;
  o << '[';
  for(std::size_t i = 0; i < v.size(); ++i) o << (i ? ", " : "") << jn(double(v[i]));
  o << ']';
  return o.str();
}

std::string jhistogram(const std::map<int, std::size_t>& h)
{
  std::ostringstream o;
  o << '{';
  bool first = true;
  for(const auto& kv : h) {
    o << (first ? "" : ", ") << '"' << kv.first << "\": " << kv.second;
    first = false;
  }
  o << '}';
  return o.str();
}

std::string jquality(const FQM::Quad_mesh_quality& q)
{
  std::ostringstream o;
  o << "{\"output_contract\": " << (q.satisfies_output_contract() ? "true" : "false")
    << ", \"failed_checks\": " << js(q.failed_checks())
    << ", \"structurally_valid\": " << (q.is_structurally_valid() ? "true" : "false")
    << ", \"vertices\": " << q.number_of_vertices << ", \"faces\": " << q.number_of_faces
    << ", \"pure_quads\": " << (q.pure_quads ? "true" : "false") << ", \"manifold\": " << (q.manifold ? "true" : "false")
    << ", \"components\": " << q.number_of_components << ", \"euler_characteristic\": " << q.euler_characteristic
    << ", \"input_euler_characteristic\": " << q.input_euler_characteristic
    << ", \"boundary_loops\": " << q.number_of_boundary_loops
    << ", \"input_boundary_loops\": " << q.input_number_of_boundary_loops
    << ", \"interior_valences\": " << jhistogram(q.interior_valences)
    << ", \"boundary_quad_counts\": " << jhistogram(q.boundary_quad_counts)
    << ", \"odd_interior_vertices\": " << q.odd_interior_vertices << ", \"interior_defect\": " << q.interior_defect
    << ", \"boundary_defect\": " << q.boundary_defect << ", \"expected_defect\": " << q.expected_defect
    << ", \"corners\": " << q.number_of_corners << ", \"preserved_corners\": " << q.preserved_corners
    << ", \"missing_corners\": " << q.missing_corners << ", \"min_scaled_jacobian\": " << jn(q.min_scaled_jacobian)
    << ", \"mean_scaled_jacobian\": " << jn(q.mean_scaled_jacobian) << ", \"inverted_corners\": " << q.inverted_corners
    << ", \"max_aspect_ratio\": " << jn(q.max_aspect_ratio) << ", \"mean_aspect_ratio\": " << jn(q.mean_aspect_ratio)
    << ", \"max_distance_to_surface\": " << jn(q.max_distance_to_surface)
    << ", \"max_boundary_distance\": " << jn(q.max_boundary_distance) << '}';
  return o.str();
}

bool write_json(const std::string& file, const Options& opt, const Result& r, const FQM::Foliation_quad_mesh_timings& t)
{
  std::ofstream o(file);
  if(!o) return false;
  const auto& f = r.feasibility;
  o << "{\n  \"input\": " << js(opt.input) << ",\n  \"output\": "
    << js(r.ok() || r.status == FQM::Status::QUAD_MESH_CHECK_FAILED ? opt.output : std::string()) << ",\n"
    << "  \"method\": " << js(r.method == FQM::Method::PLAIN ? "plain" : "corner_preserving") << ",\n"
    << "  \"ran_plain_method_without_corners\": " << (r.ran_plain_method_without_corners ? "true" : "false") << ",\n"
    << "  \"status\": " << js(FQM::status_name(r.status)) << ",\n  \"message\": " << js(r.message) << ",\n";
  o << "  \"feasibility\": {\"status\": " << js(FQM::status_name(f.status)) << ", \"message\": " << js(f.message)
    << ", \"failed_conditions\": [";
  for(std::size_t i = 0; i < f.failed_conditions.size(); ++i) o << (i ? ", " : "") << js(FQM::status_name(f.failed_conditions[i]));
  o << "], \"vertices\": " << f.number_of_vertices << ", \"edges\": " << f.number_of_edges << ", \"faces\": "
    << f.number_of_faces << ", \"euler_characteristic\": " << f.euler_characteristic << ", \"genus\": " << f.genus
    << ", \"Q\": " << jn(f.Q()) << ", \"convex_corners\": " << f.number_of_convex_corners
    << ", \"concave_corners\": " << f.number_of_concave_corners << ", \"boundary_loops\": [";
  for(std::size_t l = 0; l < f.boundary_loops.size(); ++l) {
    const auto& loop = f.boundary_loops[l];
    o << (l ? ", " : "") << "{\"vertices\": " << loop.vertices.size() << ", \"corners\": " << loop.corners.size()
      << ", \"sum_of_targets\": " << loop.sum_of_targets << "}";
  }
  o << "]},\n";
  o << "  \"tagging\": {\"used\": " << r.tagging << ", \"forced\": " << (r.tagging_forced ? "true" : "false")
    << ", \"reason\": " << js(r.tagging_reason) << ", \"candidates\": [";
  for(std::size_t i = 0; i < r.tagging_candidates.size(); ++i) {
    const auto& c = r.tagging_candidates[i];
    o << (i ? "," : "") << "\n    {\"tagging\": " << c.tagging << ", \"status\": " << js(FQM::status_name(c.status))
      << ", \"message\": " << js(c.message) << ", \"star_weights\": " << jarray(c.star_weights)
      << ", \"automatic_weights\": " << (c.automatic_weights ? "true" : "false") << ", \"objective\": " << jn(c.objective)
      << ", \"equal_weights_objective\": " << jn(c.equal_weights_objective)
      << ", \"weight_search_evaluations\": " << c.number_of_weight_evaluations
      << ", \"weight_search_maps\": " << c.number_of_weight_maps
      << ", \"size_refinements\": " << c.number_of_size_refinements
      << ", \"local_grid_steps\": " << (c.local_grid_steps ? "true" : "false")
      << ", \"edge_length_variation\": " << jn(c.edge_length_variation) << ", \"quads\": " << c.number_of_quads
      << ", \"target_quads\": " << jn(c.target_number_of_quads) << ", \"quality\": " << jquality(c.quality) << "}";
  }
  o << "]},\n";
  o << "  \"reflex_corners\": " << (r.reflex_corners ? "true" : "false") << ",\n  \"target_graph\": " << js(r.target_graph)
    << ",\n  \"max_abs_c1\": " << jn(r.tree_harmonic_map.max_abs_c1) << ",\n  \"initial_max_abs_c1\": "
    << jn(r.tree_harmonic_map.initial_max_abs_c1) << ",\n";
  o << "  \"cover_boundaries\": " << r.number_of_cover_boundaries << ",\n  \"star_weights\": " << jarray(r.star_weights)
    << ",\n  \"automatic_star_weights\": " << (r.automatic_star_weights ? "true" : "false")
    << ",\n  \"star_weight_objective\": " << jn(r.star_weight_objective)
    << ",\n  \"edge_length_variation\": " << jn(r.edge_length_variation) << ",\n";
  const auto& s = r.smoothing;
  o << "  \"smoothing\": {\"ran\": " << (s.ran ? "true" : "false") << ", \"sweeps\": " << s.iterations
    << ", \"free_vertices\": " << s.number_of_free_vertices << ", \"sliding_vertices\": " << s.number_of_sliding_vertices
    << ", \"fixed_vertices\": " << s.number_of_fixed_vertices << ", \"rejected_moves\": " << s.rejected_moves
    << ", \"edge_length_variation\": [" << jn(s.edge_length_variation_before) << ", " << jn(s.edge_length_variation_after)
    << "], \"min_scaled_jacobian\": [" << jn(s.min_scaled_jacobian_before) << ", " << jn(s.min_scaled_jacobian_after)
    << "], \"mean_scaled_jacobian\": [" << jn(s.mean_scaled_jacobian_before) << ", " << jn(s.mean_scaled_jacobian_after)
    << "], \"max_aspect_ratio\": [" << jn(s.max_aspect_ratio_before) << ", " << jn(s.max_aspect_ratio_after)
    << "], \"max_displacement\": " << jn(s.max_displacement) << ", \"seconds\": " << jn(s.time) << "},\n";
  const auto& h = r.harmonic_map;
  o << "  \"harmonic_map\": {\"status\": " << js(FQM::status_name(h.status)) << ", \"message\": " << js(h.message)
    << ", \"energy\": " << jn(h.energy) << ", \"residual\": " << jn(h.residual) << ", \"iterations\": " << h.iterations
    << ", \"sweeps\": " << h.sweeps << ", \"factorizations\": " << h.factorizations << ", \"solves\": " << h.solves
    << ", \"seconds\": " << jn(h.time_total) << "},\n";
  o << "  \"foliation\": {\"message\": " << js(r.foliation_message) << ", \"cylinder_heights\": " << jarray(r.cylinder_heights)
    << ", \"cylinder_circumferences\": " << jarray(r.cylinder_circumferences)
    << ", \"zeros\": " << r.number_of_zeros() << ", \"zero_orders\": " << jarray(r.zero_orders)
    << ", \"zeros_on_glued_segments\": " << r.number_of_zeros_on_glued_segments
    << ", \"critical_edges\": " << r.number_of_critical_edges << "},\n";
  const auto& x = r.quad_extraction;
  o << "  \"quad_extraction\": {\"status\": " << js(FQM::status_name(x.status)) << ", \"message\": " << js(x.message)
    << ", \"target_edge_length\": " << jn(x.target_edge_length) << ", \"delta\": " << jn(x.delta)
    << ", \"flat_area\": " << jn(x.flat_area) << ", \"surface_area\": " << jn(x.surface_area)
    << ", \"rows_per_cylinder\": " << jarray(x.rows_per_cylinder)
    << ", \"columns_per_critical_edge\": " << jarray(x.columns_per_critical_edge) << ", \"twists\": " << jarray(x.twists)
    << ", \"quads\": " << x.number_of_quads << ", \"built_quads\": " << x.number_of_built_quads
    << ", \"merged_edges\": " << x.number_of_merged_edges << ", \"merged_zeros\": " << x.number_of_merged_zeros
    << ", \"merged_layers\": " << x.number_of_merged_layers
    << ", \"adjusted_edges\": " << x.number_of_adjusted_edges << ", \"unlocated_points\": " << x.number_of_unlocated_points
    << ", \"max_closure_error\": " << jn(x.max_closure_error) << "},\n";
  o << "  \"quality\": " << jquality(r.quality) << ",\n";
  o << "  \"quads\": " << r.number_of_quads << ", \"singularities\": " << r.number_of_singularities << ",\n";
  o << "  \"corners\": [";
  for(std::size_t i = 0; i < r.corners.size(); ++i) {
    const auto& c = r.corners[i];
    o << (i ? ", " : "") << "{\"loop\": " << c.loop << ", \"vertex\": " << c.vertex_index << ", \"point\": ["
      << jn(c.point[0]) << ", " << jn(c.point[1]) << ", " << jn(c.point[2]) << "], \"target\": " << c.target
      << ", \"expected_quads\": " << c.expected_quads << ", \"quads\": " << c.quads
      << ", \"preserved\": " << (c.preserved ? "true" : "false") << "}";
  }
  o << "],\n  \"all_corners_preserved\": " << (r.all_corners_preserved ? "true" : "false") << ",\n";
  o << "  \"seconds\": {\"feasibility\": " << jn(t.feasibility) << ", \"cover\": " << jn(t.cover)
    << ", \"star_weights\": " << jn(t.star_weights) << ", \"star_graph\": " << jn(t.star_graph) << ", \"harmonic_map\": " << jn(t.harmonic_map)
    << ", \"foliation\": " << jn(t.foliation) << ", \"quad_extraction\": " << jn(t.quad_extraction)
    << ", \"smoothing\": " << jn(t.smoothing) << ", \"quality\": " << jn(t.quality) << ", \"total\": " << jn(t.total) << "}\n}\n";
  return bool(o);
}

// ---- the run -----------------------------------------------------------------------------

// The entry points' visitor (FoliationQuadMeshVisitor): once the run has lasted a second, the
// stage that starts, on stderr, so that a long run does not look hung; quick runs print nothing.
// On a terminal one line is overwritten ('\r'), elsewhere (a log) each stage gets its own line.
// Every call also goes to the package's stage timer, for the summary's and the report's seconds.
class Progress
{
public:
  Progress(bool enabled, bool terminal) : enabled_(enabled), terminal_(terminal) {}
  void stage_started(FQM::Stage s, int tagging)
  {
    timer_.stage_started(s, tagging);
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if(!enabled_ || t <= 1) return;
    std::ostringstream line;
    line << "[" << std::fixed << std::setprecision(1) << std::setw(5) << t << " s] ";
    if(tagging >= 0) line << "tagging " << tagging << ": ";
    line << FQM::stage_name(s);
    if(terminal_) {
      std::string text = line.str();
      const std::size_t length = text.size();
      if(text.size() < width_) text.append(width_ - text.size(), ' '); // blank out a longer previous line
      width_ = length;
      std::cerr << '\r' << text << std::flush;
      open_line_ = true;
    } else {
      std::cerr << line.str() << std::endl;
    }
  }
  void stage_finished(FQM::Stage s, int tagging, double seconds) { timer_.stage_finished(s, tagging, seconds); }
  void candidate_finished(const FQM::Tagging_candidate& c) { timer_.candidate_finished(c); }
  const FQM::Foliation_quad_mesh_timings& timings() const { return timer_.timings(); }
  // ends the overwritten line, before anything else goes to stderr
  void finish()
  {
    if(open_line_) std::cerr << '\n' << std::flush;
    open_line_ = false;
  }

private:
  bool enabled_, terminal_;
  bool open_line_ = false;
  std::size_t width_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  FQM::Foliation_quad_mesh_stage_timer timer_;
};

// Calls the entry point with the size parameter the user chose (each choice is a different
// parameter pack type).
template <typename NP, typename NPOut>
Result run_with_size(const Mesh& mesh, Mesh& quads, const Options& opt, const NP& np, const NPOut& np_out)
{
  auto call = [&](const auto& p) {
    return opt.plain ? CGAL::foliation_quad_mesh(mesh, quads, p, np_out)
                     : CGAL::corner_preserving_foliation_quad_mesh(mesh, quads, p, np_out);
  };
  if(opt.edge_length > 0) return call(FQMP::target_edge_length(np, opt.edge_length));
  if(opt.quads > 0) return call(FQMP::number_of_quads(np, opt.quads));
  return call(np);
}

void print_summary(const Options& opt, const Result& r, const FQM::Foliation_quad_mesh_timings& t)
{
  std::cout << "input:          " << opt.input << " (" << r.feasibility.number_of_vertices << " vertices, "
            << r.feasibility.number_of_faces << " faces, " << r.feasibility.boundary_loops.size() << " boundary loop(s))\n";
  std::cout << "method:         "
            << (r.method == FQM::Method::PLAIN ? "plain foliation (every boundary loop a leaf)" : "corner-preserving foliation")
            << (r.ran_plain_method_without_corners ? " (no corners found)" : "") << "\n";
  std::cout << "feasibility:    " << FQM::status_name(r.feasibility.status);
  if(!r.feasibility.ok()) {
    std::cout << "\n";
    return; // the reason follows on one line
  }
  std::cout << ": " << r.feasibility.message << "\n";
  if(!r.ok() && r.status != FQM::Status::QUAD_MESH_CHECK_FAILED) return;
  std::cout << "kept:           " << r.tagging_reason << "\n";
  for(const auto& c : r.tagging_candidates) {
    std::cout << "                " << FQM::internal::ep_candidate_name(c) << ": " << FQM::status_name(c.status);
    if(c.number_of_quads == 0) { // failed before a mesh was made: no measures to show
      std::cout << ": " << c.message << "\n";
      continue;
    }
    std::cout << ", " << c.number_of_quads << " quads, contract " << (c.quality.satisfies_output_contract() ? "passed" : "failed")
              << ", min SJ " << c.quality.min_scaled_jacobian << ", max aspect " << c.quality.max_aspect_ratio
              << ", edge CV " << c.edge_length_variation << (c.local_grid_steps ? ", a grid step per cylinder" : "")
              << ", weights";
    for(double w : c.star_weights) std::cout << " " << w;
    std::cout << "\n";
  }
  if(r.method == FQM::Method::CORNER_PRESERVING) {
    std::size_t kept = 0;
    for(const auto& c : r.corners)
      if(c.preserved) ++kept;
    std::cout << "corners:        " << kept << " of " << r.corners.size() << " with their 2 - n quads\n";
  }
  std::cout << "quads:          " << r.number_of_quads << " (output contract: "
            << (r.quality.satisfies_output_contract() ? "passed" : "FAILED: " + r.quality.failed_checks()) << ")\n";
  if(r.reflex_corners) {
    const bool cycles = r.target_graph.find("cycle") != std::string::npos; // several cornered loops
    std::cout << "target graph:   metric " << (cycles ? "graph" : "tree") << " of the reflex corners, |c1| "
              << r.tree_harmonic_map.initial_max_abs_c1 << " (first heights) -> " << r.tree_harmonic_map.max_abs_c1 << "; "
              << r.target_graph << "\n";
  }
  std::cout << "singularities:  " << r.number_of_singularities << " (" << r.number_of_zeros() << " zero(s) of the differential)\n";
  std::cout << "scaled Jacobian: min " << r.quality.min_scaled_jacobian << ", mean " << r.quality.mean_scaled_jacobian << "\n";
  std::cout << "max aspect:     " << r.quality.max_aspect_ratio << "\n";
  const auto& s = r.smoothing;
  if(s.ran)
    std::cout << "smoothing:      edge CV " << s.edge_length_variation_before << " -> " << s.edge_length_variation_after
              << ", min SJ " << s.min_scaled_jacobian_before << " -> " << s.min_scaled_jacobian_after << ", mean SJ "
              << s.mean_scaled_jacobian_before << " -> " << s.mean_scaled_jacobian_after << ", max aspect "
              << s.max_aspect_ratio_before << " -> " << s.max_aspect_ratio_after << " (" << s.iterations << " sweeps, "
              << s.rejected_moves << " moves rejected, " << s.time << " s)\n";
  else
    std::cout << "smoothing:      off\n";
  std::cout << "time:           " << t.total << " s\n";
}

// The quad mesh seen from the normal of its best-fit plane: quads in grey, interior vertices
// of valence other than 4 in red, boundary vertices with other than 2 quads in blue.
bool write_svg(const std::string& file, const Mesh& quads)
{
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for(auto v : vertices(quads)) {
    const auto& p = quads.point(v);
    centroid += Eigen::Vector3d(p.x(), p.y(), p.z());
  }
  centroid /= double(quads.number_of_vertices());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for(auto v : vertices(quads)) {
    const auto& p = quads.point(v);
    const Eigen::Vector3d d = Eigen::Vector3d(p.x(), p.y(), p.z()) - centroid;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  const Eigen::Vector3d u = eigen.eigenvectors().col(2), w = eigen.eigenvectors().col(1);
  std::vector<std::array<double, 2> > xy(quads.number_of_vertices());
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for(auto v : vertices(quads)) {
    const auto& p = quads.point(v);
    const Eigen::Vector3d d = Eigen::Vector3d(p.x(), p.y(), p.z()) - centroid;
    xy[std::size_t(v)] = {d.dot(u), -d.dot(w)};
    xmin = (std::min)(xmin, d.dot(u)); xmax = (std::max)(xmax, d.dot(u));
    ymin = (std::min)(ymin, -d.dot(w)); ymax = (std::max)(ymax, -d.dot(w));
  }
  const double width = 800, scale = width / (std::max)(xmax - xmin, 1e-300), margin = 10;
  const double height = (ymax - ymin) * scale;
  auto X = [&](std::size_t i) { return margin + (xy[i][0] - xmin) * scale; };
  auto Y = [&](std::size_t i) { return margin + (xy[i][1] - ymin) * scale; };
  std::ofstream out(file);
  if(!out) return false;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width + 2 * margin << "\" height=\""
      << height + 2 * margin << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for(auto f : faces(quads)) {
    out << "<polygon fill=\"#dde6f0\" stroke=\"#334\" stroke-width=\"0.8\" points=\"";
    for(auto v : vertices_around_face(halfedge(f, quads), quads)) out << X(std::size_t(v)) << "," << Y(std::size_t(v)) << " ";
    out << "\"/>\n";
  }
  for(auto v : vertices(quads)) {
    std::size_t incident = 0;
    for(auto f : faces_around_target(halfedge(v, quads), quads))
      if(f != Mesh::null_face()) ++incident;
    const bool border = bool(CGAL::is_border(v, quads));
    if((!border && incident != 4) || (border && incident != 2))
      out << "<circle cx=\"" << X(std::size_t(v)) << "\" cy=\"" << Y(std::size_t(v)) << "\" r=\"4\" fill=\""
          << (border ? "#1f5fbf" : "#d42020") << "\"/>\n";
  }
  out << "</svg>\n";
  return bool(out);
}

} // namespace

// The options of the command line into `opt`, and the output files checked: -1 to go on, else
// the exit code (after --help, or with a message on stderr).
int parse_options(int argc, char** argv, Options& opt)
{
  std::vector<std::string> positional;
  auto value = [&](int& i, const std::string& name) -> const char* {
    if(i + 1 >= argc) return nullptr;
    (void)name;
    return argv[++i];
  };
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--help" || a == "-h") {
      help(argv[0]);
      return EXIT_SUCCESS;
    } else if(a == "--plain") opt.plain = true;
    else if(a == "--allow-concave") opt.allow_concave = true;
    else if(a == "--equal-weights") opt.equal_weights = true;
    else if(a == "--no-smoothing") opt.no_smoothing = true;
    else if(a == "--sequential") opt.sequential = true;
    else if(a == "--msh22") opt.msh22 = true;
    else if(a == "--quiet") opt.quiet = true;
    else if(a == "--tagging" || a == "--edge-length" || a == "--quads" || a == "--report" || a == "--svg" ||
            a == "--memory-limit" || a == "--weight-search-faces") {
      const char* v = value(i, a);
      if(!v) return bad_usage(argv[0], a + " needs a value");
      const std::string t = v;
      std::size_t count = 0;
      if(a == "--tagging") {
        if(!parse_count(t, 2, count))
          return bad_usage(argv[0], "--tagging takes 0 or 1 (0 to 2^k - 1 with k cornered loops), not '" + t + "'");
        opt.tagging = int(count);
      } else if(a == "--edge-length") {
        if(!parse_positive(v, opt.edge_length)) return bad_usage(argv[0], "--edge-length takes a positive finite number, not '" + t + "'");
      } else if(a == "--quads") {
        if(!parse_positive(v, opt.quads)) return bad_usage(argv[0], "--quads takes a positive finite number, not '" + t + "'");
      } else if(a == "--memory-limit") {
        if(!parse_positive(v, opt.memory_limit_mib))
          return bad_usage(argv[0], "--memory-limit takes a positive number of MiB, not '" + t + "'");
      } else if(a == "--weight-search-faces") {
        if(!parse_count(t, 9, opt.weight_search_faces))
          return bad_usage(argv[0], "--weight-search-faces takes a number of faces from 0 to 999999999, not '" + t + "'");
      } else if(a == "--report") opt.report = t;
      else opt.svg = t;
    } else if(!a.empty() && a[0] == '-') return bad_usage(argv[0], "unknown option '" + a + "'");
    else positional.push_back(a);
  }
  if(positional.size() > 2) return bad_usage(argv[0], "at most two file names (INPUT and OUTPUT)");
  if(opt.edge_length > 0 && opt.quads > 0) return bad_usage(argv[0], "--edge-length and --quads exclude each other");
  if(positional.size() >= 1) opt.input = positional[0];
  opt.output = positional.size() == 2 ? positional[1] : default_output(opt.input);
  const std::string ext = extension(opt.output);
  if(ext != "off" && ext != "obj" && ext != "ply" && ext != "msh" && ext != "vtu")
    return bad_usage(argv[0], "the output must be .off, .obj, .ply, .msh or .vtu: " + opt.output);
  if(opt.svg.empty()) opt.svg = opt.output.substr(0, opt.output.size() - ext.size()) + "svg";
  // every output file is checked before the run, not after it
  for(const std::string& f : {opt.output, opt.svg, opt.report})
    if(!f.empty() && !writable(f)) {
      std::cerr << "error: cannot write " << f << "\n";
      return EXIT_FAILURE;
    }

  return -1;
}

// The quad mesh in the output's format (with the cylinder and vertex-kind maps for .vtu, the
// boundary tags for .msh) and its picture: -1 if both were written, else the exit code.
template <typename Maps>
int write_outputs(const Options& opt, const std::string& ext, const Mesh& mesh, const Mesh& quads, const Result& r,
                  const Maps& maps, bool inspect)
{
  if(ext == "msh" || ext == "vtu") {
    // r.method, not opt.plain: the corner entry point runs the plain method on an input without corners
    const FQM::Quad_mesh_write_report w =
      ext == "msh" ? FQM::write_gmsh(opt.output, quads, mesh, opt.msh22 ? FQM::Gmsh_format::ASCII_2_2 : FQM::Gmsh_format::ASCII_4_1,
                                     r.method, CGAL::parameters::default_values(), FQMP::allow_concave_corners(opt.allow_concave))
                   : FQM::write_vtu(opt.output, quads, mesh, maps);
    if(!w.ok) {
      std::cerr << "error: " << w.message << "\n";
      return EXIT_FAILURE;
    }
  } else if(!CGAL::IO::write_polygon_mesh(opt.output, quads, CGAL::parameters::stream_precision(17))) {
    std::cerr << "error: cannot write " << opt.output << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "output:         " << opt.output << (inspect ? " (fails the output contract; for inspection only)" : "") << "\n";
  if(!write_svg(opt.svg, quads)) {
    std::cerr << "error: cannot write " << opt.svg << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "picture:        " << opt.svg << "\n";
  return -1;
}

int main(int argc, char** argv)
{
  Options opt;
  const int parsed = parse_options(argc, argv, opt);
  if(parsed >= 0) return parsed;
  const std::string ext = extension(opt.output);

  Mesh mesh;
  if(extension(opt.input) == "msh") {
    const FQM::Gmsh_read_report gr = FQM::read_gmsh_triangle_mesh(opt.input, mesh);
    if(!gr.ok) {
      std::cerr << "error: " << gr.message << "\n";
      return EXIT_FAILURE;
    }
  }
  const FQM::Mesh_file_report read =
    extension(opt.input) == "msh" ? FQM::Mesh_file_report{FQM::Mesh_file_status::OK, FQM::Status::OK, "MSH", opt.input}
                                  : FQM::read_triangle_mesh(opt.input, mesh);
  if(read.file_status != FQM::Mesh_file_status::OK) {
    std::cerr << "error: " << read.message << "\n";
    return EXIT_FAILURE;
  }
  if(read.mesh_status != FQM::Status::OK) {
    std::cerr << "refused: " << FQM::status_name(read.mesh_status) << ": " << read.message << "\n";
    return 2;
  }
  if(read.number_of_reoriented_faces > 0) std::cout << "note:           " << read.message << "\n";

  Mesh quads;
  // the output maps for .vtu, in the output's pack
  std::map<Mesh::Face_index, std::size_t> cylinder;
  std::map<Mesh::Vertex_index, FQM::Quad_vertex_kind> kind;
  const auto maps = FQMP::quad_cylinder_map(FQMP::quad_vertex_kind_map(boost::make_assoc_property_map(kind)),
                                            boost::make_assoc_property_map(cylinder));
  // (with --quiet the visitor is passed anyway, disabled: one parameter pack type, one pipeline compiled)
  Progress progress(!opt.quiet, FQM_ISATTY(2) != 0);
  const auto base = FQMP::weight_search_face_limit(FQMP::parallel_taggings(
    FQMP::visitor(
      FQMP::smooth_quad_mesh(
        FQMP::memory_limit(FQMP::automatic_star_weights(FQMP::allow_concave_corners(opt.allow_concave), !opt.equal_weights),
                           opt.memory_limit_mib * 1024. * 1024.),
        !opt.no_smoothing),
      std::ref(progress)),
    !opt.sequential), opt.weight_search_faces);
  const Result r = opt.tagging >= 0 ? run_with_size(mesh, quads, opt, FQMP::tagging(base, opt.tagging), maps)
                                    : run_with_size(mesh, quads, opt, base, maps);
  progress.finish();
  print_summary(opt, r, progress.timings());

  if(!opt.report.empty() && !write_json(opt.report, opt, r, progress.timings())) {
    std::cerr << "error: cannot write the report " << opt.report << "\n";
    return EXIT_FAILURE;
  }
  const bool inspect = r.status == FQM::Status::QUAD_MESH_CHECK_FAILED;
  if(!r.ok() && !inspect) {
    const bool refused = !r.feasibility.ok() || r.status == FQM::Status::INVALID_PARAMETER ||
                         r.status == FQM::Status::MEMORY_LIMIT_EXCEEDED;
    std::cerr << (refused ? "refused: " : "failed: ") << FQM::status_name(r.status) << ": " << r.message << "\n";
    return 2;
  }
  const int written = write_outputs(opt, ext, mesh, quads, r, maps, inspect);
  if(written >= 0) return written;
  if(inspect) {
    std::cerr << "failed: " << FQM::status_name(r.status) << ": " << r.message << "\n";
    return 2;
  }
  return EXIT_SUCCESS;
}
