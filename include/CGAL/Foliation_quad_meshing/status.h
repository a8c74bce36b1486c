// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_FOLIATION_QUAD_MESHING_STATUS_H
#define CGAL_FOLIATION_QUAD_MESHING_STATUS_H

#include <string>
#include <utility>

namespace CGAL {
namespace Foliation_quad_meshing {

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the outcome of a stage of the pipeline.

  The feasibility analysis tests the conditions in the order of this enumeration and
  reports the first one that fails; `OK` means all of them hold.
  The user manual lists, for each value, its cause and what the user can do.
*/
enum class Status
{
  OK = 0,                    ///< every condition holds
  NOT_TRIANGLE_MESH,         ///< a face is not a triangle
  INVALID_MESH,              ///< the halfedge structure is not a valid manifold polygon mesh
  NON_FINITE_COORDINATES,    ///< a vertex has an infinite or NaN coordinate
  DEGENERATE_FACES,          ///< a face has zero area, or height below `1e-10` times its longest edge: its angles are undefined or numerically meaningless
  NOT_CONNECTED,             ///< the mesh has more than one connected component
  CLOSED_SURFACE,            ///< the mesh has no boundary
  POSITIVE_GENUS,            ///< the surface is not of genus 0
  Q_NOT_INTEGRAL,            ///< the paper's Gauss-Bonnet test: `Q = 2 chi - (sum n)/2` is not an integer
  Q_POSITIVE,                ///< `Q > 0`: the method only creates zeros (curvature `-pi` each)
  ODD_CORNER_COUNT,          ///< a boundary loop has an odd number of corners, so no alternating tagging exists
  SEVERAL_CORNERED_LOOPS,    ///< more than one loop carries corners: the partial double cover is not of genus 0 (the star method; the metric-graph path serves it)
  CONCAVE_CORNERS,           ///< a corner has `n < 0`; refused unless `allow_concave_corners(true)`
  INVALID_PARAMETER,         ///< a named parameter has an unusable value (tagging, weights, corner map)
  NO_CORNERS,                ///< the corner-preserving cover needs a loop with corners; without corners use the plain method
  STITCHING_FAILED,          ///< internal check: the partial double cover could not be glued as required
  SOLVER_FAILED,             ///< the sparse linear solver failed (factorisation or solve) in the harmonic map
  NOT_CONVERGED,             ///< the harmonic map did not reach its tolerance within the iteration limits
  INVALID_FOLIATION,         ///< step 6: the critical graph does not cut the surface into annuli (cylinders), or a conjugate solve failed
  QUAD_EXTRACTION_FAILED,    ///< step 7: the quantisation or the construction of the quad mesh failed (see the report's message)
  QUAD_MESH_CHECK_FAILED,    ///< the quad mesh was built but fails the output contract (`Quad_mesh_quality::satisfies_output_contract()`); it is returned for inspection
  MEMORY_LIMIT_EXCEEDED      ///< the estimated memory of the run exceeds the named parameter `memory_limit`: refused before any allocation
};

/// \ingroup PkgFoliationQuadMeshingRef
/// returns the name of a status value, e.g. `"Q_NOT_INTEGRAL"`.
inline const char* status_name(Status s)
{
  switch(s) {
    case Status::OK: return "OK";
    case Status::NOT_TRIANGLE_MESH: return "NOT_TRIANGLE_MESH";
    case Status::INVALID_MESH: return "INVALID_MESH";
    case Status::NON_FINITE_COORDINATES: return "NON_FINITE_COORDINATES";
    case Status::DEGENERATE_FACES: return "DEGENERATE_FACES";
    case Status::NOT_CONNECTED: return "NOT_CONNECTED";
    case Status::CLOSED_SURFACE: return "CLOSED_SURFACE";
    case Status::POSITIVE_GENUS: return "POSITIVE_GENUS";
    case Status::Q_NOT_INTEGRAL: return "Q_NOT_INTEGRAL";
    case Status::Q_POSITIVE: return "Q_POSITIVE";
    case Status::ODD_CORNER_COUNT: return "ODD_CORNER_COUNT";
    case Status::SEVERAL_CORNERED_LOOPS: return "SEVERAL_CORNERED_LOOPS";
    case Status::CONCAVE_CORNERS: return "CONCAVE_CORNERS";
    case Status::INVALID_PARAMETER: return "INVALID_PARAMETER";
    case Status::NO_CORNERS: return "NO_CORNERS";
    case Status::STITCHING_FAILED: return "STITCHING_FAILED";
    case Status::SOLVER_FAILED: return "SOLVER_FAILED";
    case Status::NOT_CONVERGED: return "NOT_CONVERGED";
    case Status::INVALID_FOLIATION: return "INVALID_FOLIATION";
    case Status::QUAD_EXTRACTION_FAILED: return "QUAD_EXTRACTION_FAILED";
    case Status::QUAD_MESH_CHECK_FAILED: return "QUAD_MESH_CHECK_FAILED";
    case Status::MEMORY_LIMIT_EXCEEDED: return "MEMORY_LIMIT_EXCEEDED";
  }
  return "UNKNOWN";
}

namespace internal {

// The outcome of an internal step: success, or the status and message of the failure. Each
// step fails with the status its caller reports, so the caller forwards the pair unchanged
// and internal steps speak the same convention as the public reports.
struct Step_outcome
{
  Status status = Status::OK;
  std::string message;
  bool ok() const { return status == Status::OK; }
};

inline Step_outcome step_failure(Status s, std::string message) { return Step_outcome{s, std::move(message)}; }

} // namespace internal

} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_STATUS_H
