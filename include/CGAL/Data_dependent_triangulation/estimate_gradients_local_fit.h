// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_ESTIMATE_GRADIENTS_LOCAL_FIT_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_ESTIMATE_GRADIENTS_LOCAL_FIT_H

#include <CGAL/Data_dependent_triangulation/Gradient_estimation.h>
#include <CGAL/Data_dependent_triangulation/internal/Gradient_estimation_helpers.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_2.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Data_dependent_triangulation {

/*!
\ingroup PkgDataDependentTriangulationRef

Estimates the gradient at every finite vertex of a planar triangulation by Renka's local weighted
least-squares quadratic fit, the nodal functions of the modified quadratic Shepard method
(R. J. Renka, *Multivariate interpolation of large sets of scattered data*, ACM TOMS 14 (1988)
139-148, and Algorithm 660, QSHEP2D, subroutine QSHEP2): at node k, the quadratic
Q(x, y) = f_k + a4 dx + a5 dy + a1 dx^2 + a2 dx dy + a3 dy^2 that interpolates f_k and fits the
values at the NQ nearest other nodes with least-squares weights [(R - d_i)_+ / (R d_i)]^2, R the
distance to the (NQ + 1)-th nearest node; the gradient is (a4, a5). Ill-conditioned fits follow
QSHEP2: more neighbours (up to 40), then damping of the second partials (status
`Gradient_estimation_status::stabilized`); see `internal::renka_quadratic_fit()` for the rules.

Neighbours are the Euclidean nearest vertices found with `CGAL::Orthogonal_k_neighbor_search`
(a kd-tree over all vertices), not the triangulation's rings: the fit is the same for the Delaunay
and for a data-dependent triangulation of the same points. Only the vertex positions are used.

Reproduces every quadratic polynomial to round-off (tested), whenever no fit was damped.
Deterministic: vertices are processed in the triangulation's iteration order, neighbours sorted by
(distance, that order); equidistant neighbours at the radius R have weight zero, so ties do not
matter. Computed in double precision (with an exact kernel the result is converted to `FT`).

\tparam Triangulation a `CGAL::Triangulation_2` (points `Point_2`, or `Point_3` with projection
        traits: `x, y` are used)
\tparam ValueMap a `ReadablePropertyMap` from `Vertex_handle` to a number type
\tparam GradientMap a `WritablePropertyMap` from `Vertex_handle` to `K::Vector_2`
\param tr the triangulation
\param values the data values
\param gradients receives one gradient per finite vertex
\param np optional named parameters:
  - `number_of_neighbours` (`Data_dependent_triangulation::parameters::number_of_neighbours()`):
    NQ, default 13 (Renka's recommended value); clamped to [5, 40], and to the number of other
    vertices.

\return `ok`; `stabilized` if some fit was damped; `degenerate_neighbourhood` if some vertex's
        neighbours are all collinear with it (its gradient is then the minimum-norm weighted linear
        fit: the derivative along the line, zero across it); `too_few_neighbours` with fewer than
        three vertices (zero gradients are written).

Complexity: O(n log n) for the kd-tree, then O(NQ) per vertex (O(40) when stabilising).
*/
template <class Triangulation, class ValueMap, class GradientMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Gradient_estimation_status
estimate_gradients_local_fit(const Triangulation& tr, const ValueMap& values,
                             GradientMap gradients,
                             const NamedParameters& np = CGAL::parameters::default_values()) {
  const std::size_t requested = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::number_of_neighbours_t()), std::size_t(13));
  const std::size_t lmax_absolute = 40; // QSHEP2's LMAX

  const internal::Indexed_vertices<Triangulation> data(tr, values);
  const std::size_t n = data.size();
  if (n < 3) {
    for (auto v : data.vertices) internal::put_gradient_2(gradients, v, 0.0, 0.0);
    return Gradient_estimation_status::too_few_neighbours;
  }
  const std::size_t lmax = std::min(lmax_absolute, n - 1);
  const std::size_t nq = std::min(std::max<std::size_t>(requested, 5), lmax);

  // kd-tree over vertex indices.
  typedef CGAL::Simple_cartesian<double> DK;
  typedef DK::Point_2 DPoint;
  std::vector<DPoint> points;
  points.reserve(n);
  for (const auto& p : data.points) points.emplace_back(p[0], p[1]);
  typedef CGAL::Pointer_property_map<DPoint>::type Point_map;
  const Point_map point_map = CGAL::make_property_map(points);
  typedef CGAL::Search_traits_adapter<std::size_t, Point_map, CGAL::Search_traits_2<DK>> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<
      Traits, CGAL::Distance_adapter<std::size_t, Point_map, CGAL::Euclidean_distance<
                                                                 CGAL::Search_traits_2<DK>>>>
      Search;
  std::vector<std::size_t> ids(n);
  for (std::size_t i = 0; i < n; ++i) ids[i] = i;
  typename Search::Tree tree(ids.begin(), ids.end(), typename Search::Splitter(),
                             Traits(point_map));
  tree.build();
  typename Search::Distance distance(point_map);

  Gradient_estimation_status status = Gradient_estimation_status::ok;
  std::vector<std::pair<double, std::size_t>> found;
  std::vector<internal::Fit_neighbour> neighbours;
  for (std::size_t k = 0; k < n; ++k) {
    found.clear();
    Search search(tree, points[k], unsigned(lmax + 1), 0, true, distance);
    for (const auto& hit : search)
      if (hit.first != k) {
        const double dx = data.points[hit.first][0] - data.points[k][0];
        const double dy = data.points[hit.first][1] - data.points[k][1];
        found.emplace_back(dx * dx + dy * dy, hit.first);
      }
    std::sort(found.begin(), found.end());
    if (found.size() > lmax) found.resize(lmax);
    neighbours.clear();
    for (const auto& hit : found) {
      const std::size_t j = hit.second;
      const double dx = data.points[j][0] - data.points[k][0];
      const double dy = data.points[j][1] - data.points[k][1];
      neighbours.push_back({dx, dy, data.values[j] - data.values[k], dx * dx + dy * dy});
    }
    const internal::Quadratic_fit_result fit = internal::renka_quadratic_fit(neighbours, nq);
    status = internal::worse(status, fit.status);
    internal::put_gradient_2(gradients, data.vertices[k], fit.gx, fit.gy);
  }
  return status;
}

} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif
