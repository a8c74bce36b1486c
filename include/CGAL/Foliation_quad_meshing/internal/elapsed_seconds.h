// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one clock of the package's reports and visitor calls: wall seconds on the steady clock.

#ifndef CGAL_FOLIATION_QUAD_MESHING_INTERNAL_ELAPSED_SECONDS_H
#define CGAL_FOLIATION_QUAD_MESHING_INTERNAL_ELAPSED_SECONDS_H

#include <chrono>

namespace CGAL {
namespace Foliation_quad_meshing {
namespace internal {

// the wall seconds since `t0`
inline double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace internal
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_INTERNAL_ELAPSED_SECONDS_H
