// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// CGAL::Union_find on the integers 0, ..., n - 1, for the stages that number their elements
// (vertices, faces, halfedges, zeros, nodes) by index.

#ifndef CGAL_FOLIATION_QUAD_MESHING_INTERNAL_INDEXED_UNION_FIND_H
#define CGAL_FOLIATION_QUAD_MESHING_INTERNAL_INDEXED_UNION_FIND_H

#include <CGAL/Union_find.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Foliation_quad_meshing {
namespace internal {

// The sets of CGAL::Union_find, with one handle per index. CGAL links by size, so its root
// says nothing about the members; the callers, though, use a set's representative as an id
// (the point of a cluster of zeros, the height of a class of boundaries, an order of
// traversal). Each root therefore stores the representative as its value, chosen at each
// union as the integer union-finds this class replaces chose it: the smallest member
// (`unite()`), or the representative of the second argument's set (`join()`).
class Indexed_union_find
{
  typedef CGAL::Union_find<std::size_t> Sets;

public:
  explicit Indexed_union_find(std::size_t n = 0) { reset(n); }

  // n singletons again (CGAL::Union_find can be neither copied nor assigned)
  void reset(std::size_t n)
  {
    m_sets.clear();
    m_handles.clear();
    m_handles.reserve(n);
    for(std::size_t i = 0; i < n; ++i) m_handles.push_back(m_sets.make_set(i));
  }

  // the representative of the set of `x`
  std::size_t find(std::size_t x) const { return *m_sets.find(m_handles[x]); }

  // merges the sets of `a` and `b`; the smallest member represents the union
  void unite(std::size_t a, std::size_t b) { merge(a, b, (std::min)(find(a), find(b))); }

  // merges the set of `a` into that of `b`, whose representative represents the union
  void join(std::size_t a, std::size_t b) { merge(a, b, find(b)); }

private:
  void merge(std::size_t a, std::size_t b, std::size_t representative)
  {
    m_sets.unify_sets(m_handles[a], m_handles[b]);
    *m_sets.find(m_handles[a]) = representative;
  }

  Sets m_sets;
  std::vector<Sets::handle> m_handles;
};

} // namespace internal
} // namespace Foliation_quad_meshing
} // namespace CGAL

#endif // CGAL_FOLIATION_QUAD_MESHING_INTERNAL_INDEXED_UNION_FIND_H
