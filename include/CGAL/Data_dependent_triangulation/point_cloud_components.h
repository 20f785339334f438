// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The pieces of a point cloud as the meshless parameterization sees them: the connected
// components of the symmetrized k-nearest-neighbour graph, so that
// `reconstruct_surface_components()` can reconstruct each piece of a scan on its own.

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_POINT_CLOUD_COMPONENTS_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_POINT_CLOUD_COMPONENTS_H

#include <CGAL/Data_dependent_triangulation/internal/Meshless_neighbourhoods.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/number_utils.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Data_dependent_triangulation {

/// \ingroup PkgDataDependentTriangulationPipeline
/// The connected components of a point cloud, found by `point_cloud_components()`.
struct Point_cloud_components {
  /// `component[i]` is the component of sample i
  std::vector<std::size_t> component;
  /// the samples of each component, in increasing order; the components are ordered by their
  /// smallest sample (component 0 holds sample 0)
  std::vector<std::vector<std::size_t>> samples;

  /// The number of components.
  std::size_t size() const { return samples.size(); }

  /// \cond SKIP_IN_MANUAL
  // The k nearest neighbours of every sample that the search found (empty if it did not search):
  // those the meshless stage would find on the same samples, so that
  // `reconstruct_surface_components()` moves them into that stage of a one-component cloud.
  internal::Meshless_index_lists neighbours;
  /// \endcond
};

namespace internal {

/// The root of i's set, halving the paths on the way.
inline std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

/// Every sample in one component: the answer for clouds that the meshless stage refuses anyway.
inline Point_cloud_components single_component(std::size_t n) {
  Point_cloud_components c;
  c.component.assign(n, 0);
  c.samples.emplace_back(n);
  std::iota(c.samples[0].begin(), c.samples[0].end(), std::size_t(0));
  return c;
}

} // namespace internal

/*!
\ingroup PkgDataDependentTriangulationPipeline

The connected components of the graph in which sample i and sample j are adjacent when j is one of
the `k` nearest other samples of i or i one of j's: the neighbourhood rule of
`meshless_parameterize()` (its symmetrized graph, which that function needs connected). A component
of a cloud of more than `k` samples has at least `k` + 1 of them, and the k nearest neighbours of
each of its samples all lie in it: a component's meshless parameterization sees the neighbourhoods
that the whole cloud's would.

The neighbours are those of `meshless_parameterize()` (a kd-tree,
`CGAL::Orthogonal_k_neighbor_search`, ties broken by index); the components are numbered by their
smallest sample, so the result does not depend on the schedule. A cloud that the meshless stage
refuses before it looks at neighbourhoods (fewer than 4 samples, a non-finite coordinate) is one
component, so that its error stays that stage's.

\tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
        `CGAL::Parallel_if_available_tag`: the neighbour queries run on all cores
\tparam Point_3 the point type of a CGAL kernel
\param points the samples
\param k the number of neighbours (at least 1; clamped to the number of samples minus 1)

Complexity: O(n log n) for the kd-tree, O(n k log n) for the queries, O(n k) for the union-find.
*/
template <class ConcurrencyTag = Sequential_tag, class Point_3>
Point_cloud_components point_cloud_components(const std::vector<Point_3>& points, std::size_t k) {
  const std::size_t n = points.size();
  std::vector<internal::Meshless_kernel::Point_3> p;
  p.reserve(n);
  for (const Point_3& q : points) {
    const double x = to_double(q.x()), y = to_double(q.y()), z = to_double(q.z());
    if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z)))
      return internal::single_component(n);
    p.emplace_back(x, y, z);
  }
  if (n < 4 || k < 1)
    return internal::single_component(n);
  Point_cloud_components c;
  c.neighbours = internal::meshless_neighbours<ConcurrencyTag>(internal::Meshless_point_search(p),
                                                               n, (std::min)(k, n - 1), 0.);
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  for (std::size_t i = 0; i < n; ++i)
    for (const std::size_t* j = c.neighbours.begin(i); j != c.neighbours.end(i); ++j) {
      const std::size_t a = internal::find_root(parent, i), b = internal::find_root(parent, *j);
      if (a != b)
        parent[(std::max)(a, b)] = (std::min)(a, b); // the root is the smallest sample
    }
  c.component.resize(n);
  std::vector<std::size_t> label(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t root = internal::find_root(parent, i);
    if (label[root] == n) {
      label[root] = c.samples.size();
      c.samples.emplace_back();
    }
    c.component[i] = label[root];
    c.samples[label[root]].push_back(i);
  }
  return c;
}

} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_POINT_CLOUD_COMPONENTS_H
