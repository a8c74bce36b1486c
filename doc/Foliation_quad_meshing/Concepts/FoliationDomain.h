// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Documentation only: this file describes a concept for Doxygen and is never compiled
// (doc/ is not on any include path; the class below exists only when DOXYGEN_RUNNING is
// defined, as it is in Doxyfile.in).

#ifdef DOXYGEN_RUNNING

/*!
\ingroup PkgFoliationQuadMeshingConcepts
\cgalConcept

The concept `FoliationDomain` describes the surface that steps 4 to 7 foliate: a triangle mesh
with boundaries, each boundary fixed at the end of one leg of the metric star graph, and an
involution of the boundaries (the sheet swap) that pairs the legs that must have equal lengths.
The plain method foliates the input itself; the corner-preserving method foliates the partial
double cover (the input glued to its reversed copy along the tagged segments), and keeps the
quads of the input's sheet (user manual, section "One Surface, Two Methods").

Each step has one function, overloaded on the models:
- step 4: `CGAL::Foliation_quad_meshing::make_metric_star_graph(domain, np)`, and the automatic
  weights `CGAL::Foliation_quad_meshing::choose_star_weights(domain, np)`;
- step 5: `CGAL::Foliation_quad_meshing::compute_harmonic_map(domain, star, out, np)`;
- step 6: `CGAL::Foliation_quad_meshing::compute_foliation_structure(domain, star, phi, np)`
  (on a partial double cover also for a map into a metric tree or graph);
- step 7: `CGAL::Foliation_quad_meshing::extract_quad_mesh(domain, fs, out, np)`.

The star graph is made from the operations below only; what else a step needs (the Dirichlet
legs of the vertices, the swap-invariant vertices, the one-sheet restriction and the half of the
quads kept) is each model's own and is used by that model's overload.

\cgalHasModel `CGAL::Foliation_quad_meshing::Plain_foliation_domain<TriangleMesh>`
\cgalHasModel `CGAL::Foliation_quad_meshing::Partial_double_cover<TriangleMesh,GeomTraits>`
*/
class FoliationDomain
{
public:
  /// \name Types
  /// @{

  /// the triangle mesh the map is computed on, a model of `FaceListGraph`; the maps of steps 5
  /// and 6 are keyed by its vertex descriptors
  typedef unspecified_type Mesh;

  /// @}

  /// \name Operations
  /// @{

  /// the surface
  const Mesh& mesh() const;

  /// `CGAL::Foliation_quad_meshing::Status::OK` iff the domain is usable
  CGAL::Foliation_quad_meshing::Status status() const;

  /// what was made, or why it is not usable
  const std::string& message() const;

  /// the number of boundaries of `mesh()`, one star leg each
  std::size_t number_of_boundaries() const;

  /// the boundary the sheet swap maps boundary `i` to, for each `i` (an involution)
  std::vector<std::size_t> boundary_partners() const;

  /// @}
};

#endif // DOXYGEN_RUNNING
