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

The concept `FoliationQuadMeshVisitor` describes what the entry points
`CGAL::corner_preserving_foliation_quad_mesh()` and `CGAL::foliation_quad_mesh()` tell the object
passed with the named parameter `visitor` while they run: when each stage of the pipeline
(`CGAL::Foliation_quad_meshing::Stage`) starts and ends, and what each configuration they try
(a tagging and its star weights) gave. A visitor observes: nothing it does changes the output.

The calls, in the order they come:
- `stage_started(Stage::FEASIBILITY, -1)` and `stage_finished(Stage::FEASIBILITY, -1, s)` first;
- for each configuration tried, its stages in pipeline order, each as a `stage_started()`,
  `stage_finished()` pair (stages never nest): `Stage::COVER` (corner-preserving method only),
  `Stage::STAR_WEIGHTS` (automatic weights only; for the plain method once, before the first
  configuration), `Stage::STAR_GRAPH`, `Stage::HARMONIC_MAP`, `Stage::FOLIATION`, then
  `Stage::QUAD_EXTRACTION` followed by `Stage::QUALITY`, `Stage::SMOOTHING` and `Stage::QUALITY`
  again (no smoothing with `smooth_quad_mesh(false)`, or when the mesh's connectivity fails the
  output contract), the extraction repeated when the
  default quad size is refined; a configuration that fails stops after the failing stage;
- `candidate_finished(c)` after each configuration, `c` the entry of
  `Foliation_quad_mesh_result::tagging_candidates` it becomes, in the same order (but see
  Threads below).

With reflex corners there is no star graph: the metric graph is made with the map, under
`Stage::HARMONIC_MAP`, and the graph's stages may run again (sometimes on a configuration tried
aside and not kept) when the entry point retries it. On an input without corners, the
corner-preserving entry point runs the plain method: its calls follow the first feasibility pair.

The tagging is that of the configuration (`0`, `1`, or with `k` cornered loops up to `2^k - 1`),
`-1` for the plain method and for the feasibility analysis. The seconds of `stage_finished()` are
the stage's wall clock, in the thread that ran it; the result holds no timings, and
`CGAL::Foliation_quad_meshing::Foliation_quad_mesh_stage_timer` adds these seconds up.

<b>Threads.</b> With `parallel_taggings(true)`, the default of
`CGAL::corner_preserving_foliation_quad_mesh()`, the configurations of a round (the taggings,
then, if the automatic weights missed the quality bar, those with equal weights) run at once on
worker threads. The visitor is then called from those threads, but never from two at once: the
entry point serialises the calls, so a visitor needs no lock of its own (it must not assume the
thread that called the entry point, nor call back into it). Each configuration's calls still come
in the order above, its `candidate_finished()` after its last stage; the configurations' calls
interleave, and `candidate_finished()` comes in the order they end, not in the order of
`Foliation_quad_mesh_result::tagging_candidates` (the tagging, and the round, tell them apart:
a round tries each tagging once, and a round starts when the previous one has ended). With
`CGAL::foliation_quad_mesh()`, on an input with three or more boundary loops, runs its
equal-weight configuration on a second thread alongside the weight search and the automatic
configuration, but keeps that configuration's calls and makes them after the automatic one's
has ended (one call at a time, not necessarily from the calling thread): its visitor sees the
calls of the sequential run, in that order. With `parallel_taggings(false)`, and for mesh types other than `CGAL::Surface_mesh` and
`CGAL::Polyhedron_3`, every call comes from the calling thread, one configuration after the
other.

The entry point takes the visitor out of the named parameters once, by copy, and calls the copy;
a `std::reference_wrapper` (`std::ref(v)`) makes the calls reach `v` itself.

\cgalRefines `CopyConstructible`

\cgalHasModel `CGAL::Foliation_quad_meshing::Default_foliation_quad_mesh_visitor`
\cgalHasModel `CGAL::Foliation_quad_meshing::Foliation_quad_mesh_stage_timer`
*/
class FoliationQuadMeshVisitor
{
public:
  /// \name Operations
  /// @{

  /// called when stage `s` of the configuration `tagging` starts
  void stage_started(CGAL::Foliation_quad_meshing::Stage s, int tagging);

  /// called when stage `s` of the configuration `tagging` ends (also when it failed), with the
  /// seconds it took
  void stage_finished(CGAL::Foliation_quad_meshing::Stage s, int tagging, double seconds);

  /// called when a configuration has run, with what it gave
  void candidate_finished(const CGAL::Foliation_quad_meshing::Tagging_candidate& c);

  /// @}
};

#endif // DOXYGEN_RUNNING
