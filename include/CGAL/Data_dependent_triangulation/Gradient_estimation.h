// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What the gradient estimators share: their status enum and their package named parameters.
// CGAL 5.5's list of tags is closed, so a package tag is a free function here. It starts a
// parameter chain that CGAL's own tags can follow (`number_of_neighbours(13).geom_traits(gt)`);
// to combine two package tags, pass the rest of the chain as second argument
// (`number_of_rings(2, tangent_plane_fit(Tangent_plane_fit::linear))`).

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_GRADIENT_ESTIMATION_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_GRADIENT_ESTIMATION_H

#include <CGAL/Data_dependent_triangulation/parameters.h>
#include <CGAL/Named_function_parameters.h>

#include <cstddef>

namespace CGAL {
namespace Data_dependent_triangulation {

/// \ingroup PkgDataDependentTriangulationGradients
/// Outcome of a gradient estimation. Every estimator writes a gradient for every vertex it is
/// given, also when it reports a problem; the documentation of each estimator says which value it
/// writes then. The order of the enumerators is the order of severity: an estimator that meets
/// several problems reports the last one in this list.
enum class Gradient_estimation_status {
  /// Every gradient was estimated as documented.
  ok,
  /// At least one local fit stayed ill-conditioned with all the neighbours it may use and was
  /// stabilised by damping its second-order terms (towards a linear fit); the gradients are well
  /// defined but of lower order of accuracy there.
  stabilized,
  /// The iteration stopped at its maximum number of iterations before reaching its tolerance; the
  /// gradients are the last iterate.
  not_converged,
  /// Too few data (fewer than three vertices, a triangulation of dimension below 2, a vertex with
  /// too few neighbours); the affected gradients are written as documented (zero or a fallback).
  too_few_neighbours,
  /// The neighbourhood of at least one vertex does not determine a gradient (e.g. all its
  /// neighbours collinear with it); its gradient is the minimum-norm least-squares solution (the
  /// component across the line is zero).
  degenerate_neighbourhood,
  /// The global linear system could not be factorised (not positive definite numerically); the
  /// gradients are zero.
  singular_system,
  /// The computation produced a number that is not finite (an overflow, or a division by a
  /// vanishing determinant, e.g. on nearly collinear sites); the gradients are zero.
  non_finite_result
};

/// \ingroup PkgDataDependentTriangulationGradients
/// The enumerator's name (`"ok"`, `"not_converged"`, ...), for reports; `status_message()` gives
/// the sentence.
inline const char* status_name(Gradient_estimation_status status) {
  switch (status) {
  case Gradient_estimation_status::ok:
    return "ok";
  case Gradient_estimation_status::stabilized:
    return "stabilized";
  case Gradient_estimation_status::not_converged:
    return "not_converged";
  case Gradient_estimation_status::too_few_neighbours:
    return "too_few_neighbours";
  case Gradient_estimation_status::degenerate_neighbourhood:
    return "degenerate_neighbourhood";
  case Gradient_estimation_status::singular_system:
    return "singular_system";
  case Gradient_estimation_status::non_finite_result:
    return "non_finite_result";
  }
  return "unknown"; // not reached: every enumerator is handled above
}

/// \ingroup PkgDataDependentTriangulationGradients
/// A human-readable message for `status`.
inline const char* status_message(Gradient_estimation_status status) {
  switch (status) {
  case Gradient_estimation_status::ok:
    return "ok";
  case Gradient_estimation_status::stabilized:
    return "some local fits were ill-conditioned and were stabilised";
  case Gradient_estimation_status::not_converged:
    return "the iteration did not reach its tolerance within the maximum number of iterations";
  case Gradient_estimation_status::too_few_neighbours:
    return "too few data points to estimate gradients";
  case Gradient_estimation_status::degenerate_neighbourhood:
    return "degenerate neighbourhood (e.g. collinear neighbours): a gradient is not determined";
  case Gradient_estimation_status::singular_system:
    return "the linear system for the gradients is singular";
  case Gradient_estimation_status::non_finite_result:
    return "the computation produced non-finite numbers (overflow or a vanishing determinant): "
           "the gradients are zero";
  }
  return "unknown gradient estimation status"; // not reached: every enumerator is handled above
}

/// \ingroup PkgDataDependentTriangulationGradients
/// The model fitted by `estimate_gradients_tangent_plane()`.
enum class Tangent_plane_fit {
  /// f(q) - f(p) ~ g . (q - p) with an ambient g in R^3 (3 unknowns), then projected to the
  /// tangent plane; exact for the restriction of every linear function of R^3.
  linear,
  /// f(q) - f(p) ~ linear + quadratic terms in the tangent-plane coordinates of q - p
  /// (5 unknowns): second order for smooth data on a smooth surface.
  quadratic
};

/// \ingroup PkgDataDependentTriangulationGradients
/// How `estimate_gradients_local_fit()` finds each vertex's nearest neighbours. Both give the same
/// neighbours in the same order, hence bit-identical gradients; they differ in speed only.
enum class Neighbour_search {
  /// A kd-tree search per vertex (`CGAL::Orthogonal_k_neighbor_search`): the default, measured
  /// faster than `delaunay_edges` on 10^5 and 10^6 random points (benchmark/bench_gradients.cpp).
  kd_tree,
  /// A search along the triangulation's edges when it is a Delaunay triangulation of its points
  /// rounded to double (checked exactly, O(n)), with the kd-tree for the vertices whose neighbours
  /// the edges cannot settle (distances tied within a relative 1e-10 across the cut-off, where
  /// the fit would read them) and for any other triangulation.
  delaunay_edges
};

/// \ingroup PkgDataDependentTriangulationGradients
/// The default of `parameters::sliver_circle_ratio()`: matplotlib's `TriAnalyzer` threshold.
constexpr double default_sliver_circle_ratio = 0.01;
/// \ingroup PkgDataDependentTriangulationGradients
/// The circle ratio of an equilateral triangle, the largest of any triangle: thresholds of
/// `parameters::sliver_circle_ratio()` above it weight every face down.
constexpr double largest_circle_ratio = 0.5;

namespace internal_np {
struct neighbour_search_t {};
struct convergence_tolerance_t {};
struct number_of_rings_t {};
struct tangent_plane_fit_t {};
struct sliver_circle_ratio_t {};
} // namespace internal_np

namespace parameters {

/// \ingroup PkgDataDependentTriangulationGradients
/// Named parameter of `estimate_gradients_minimum_curvature()`: the iteration stops when no
/// gradient component changes by more than this times max(1, |new component|) (default 1e-6, as
/// SciPy).
CGAL_DDT_PACKAGE_PARAMETER(convergence_tolerance, double)
/// \ingroup PkgDataDependentTriangulationGradients
/// Named parameter of `estimate_gradients_local_fit()`: the neighbour search (default
/// `Neighbour_search::kd_tree`).
CGAL_DDT_PACKAGE_PARAMETER(neighbour_search, Neighbour_search)
/// \ingroup PkgDataDependentTriangulationGradients
/// Named parameter of `estimate_gradients_tangent_plane()`: the neighbourhood of a vertex is its
/// k-ring (default 2).
CGAL_DDT_PACKAGE_PARAMETER(number_of_rings, std::size_t)
/// \ingroup PkgDataDependentTriangulationGradients
/// Named parameter of `estimate_gradients_tangent_plane()`: the fitted model (default
/// `Tangent_plane_fit::quadratic`).
CGAL_DDT_PACKAGE_PARAMETER(tangent_plane_fit, Tangent_plane_fit)
/// \ingroup PkgDataDependentTriangulationGradients
/// Named parameter of `estimate_gradients_global_energy()`: a face whose circle ratio (inradius
/// over circumradius, 1/2 for an equilateral triangle) is below this value enters the energy that
/// chooses the gradients with a weight that shrinks with its ratio, so that hull slivers no longer
/// dominate it (default 0.01, matplotlib's `TriAnalyzer` threshold; 0: every face with weight 1,
/// the plain minimum-energy estimate).
CGAL_DDT_PACKAGE_PARAMETER(sliver_circle_ratio, double)

} // namespace parameters

namespace internal {
/// The more severe of two statuses (the later enumerator).
inline Gradient_estimation_status worse(Gradient_estimation_status a,
                                        Gradient_estimation_status b) {
  return static_cast<int>(a) < static_cast<int>(b) ? b : a;
}
} // namespace internal

} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_GRADIENT_ESTIMATION_H
