// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The surface a foliation is computed on (the concept FoliationDomain; user manual, section
// "One Surface, Two Methods"): the input itself for the plain method, the partial double cover
// for the corner-preserving one. Steps 4 to 7 have one overload set on it, so that a caller,
// and the entry points' one step runner, write each step once for both methods.

#ifndef CGAL_FOLIATION_QUAD_MESHING_FOLIATION_DOMAIN_H
#define CGAL_FOLIATION_QUAD_MESHING_FOLIATION_DOMAIN_H

#include <CGAL/Foliation_quad_meshing/feasibility.h>
#include <CGAL/Foliation_quad_meshing/partial_double_cover.h>
#include <CGAL/Foliation_quad_meshing/status.h>

#include <cstddef>
#include <numeric>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {

namespace internal {
// The sheet-swap pairing of a surface without a swap (the plain method's input): every one of
// its `n` boundaries is its own partner.
inline std::vector<std::size_t> identity_partners(std::size_t n)
{
  std::vector<std::size_t> p(n);
  std::iota(p.begin(), p.end(), std::size_t(0));
  return p;
}
} // namespace internal

/*!
  \ingroup PkgFoliationQuadMeshingRef
  \brief the surface of the plain method (the paper's section 3.1): the input mesh itself, with
  the boundary loops of its feasibility analysis. Boundary `i` is loop `i` of the report, and the
  sheet swap is the identity (no boundary has another partner).

  The domain refers to the mesh and to the report: both must outlive it.

  \cgalModels `FoliationDomain`

  \tparam TriangleMesh a model of `FaceListGraph`
*/
template <typename TriangleMesh>
class Plain_foliation_domain
{
public:
  /// the type of the surface the map is computed on: the input's
  typedef TriangleMesh Mesh;

  /// the domain of `tm`, with the loops of `report` (`analyze_plain_foliation_feasibility()` on `tm`)
  Plain_foliation_domain(const TriangleMesh& tm, const Feasibility_report<TriangleMesh>& report)
    : m_tm(&tm), m_report(&report)
  {}

  /// the input mesh
  const Mesh& mesh() const { return *m_tm; }
  /// the feasibility analysis the domain was made with
  const Feasibility_report<TriangleMesh>& feasibility() const { return *m_report; }
  /// the status of the feasibility analysis
  Status status() const { return m_report->status; }
  /// its message
  const std::string& message() const { return m_report->message; }
  /// the number of boundaries: the report's boundary loops
  std::size_t number_of_boundaries() const { return m_report->boundary_loops.size(); }
  /// the partner of each boundary: itself
  std::vector<std::size_t> boundary_partners() const { return internal::identity_partners(number_of_boundaries()); }

private:
  const TriangleMesh* m_tm;
  const Feasibility_report<TriangleMesh>* m_report;
};

namespace internal {

// `true` for the models of FoliationDomain: the steps' domain overloads take them, their
// forms on a bare mesh do not.
template <typename T>
struct Is_foliation_domain : std::false_type {};
template <typename TriangleMesh>
struct Is_foliation_domain<Plain_foliation_domain<TriangleMesh> > : std::true_type {};
template <typename TriangleMesh, typename GeomTraits>
struct Is_foliation_domain<Partial_double_cover<TriangleMesh, GeomTraits> > : std::true_type {};

} // namespace internal

} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_FOLIATION_DOMAIN_H
