// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Named parameters of this package. CGAL 5.5's list of tags is closed, so a package tag is a free
// function here that starts a parameter chain; CGAL's own tags can follow it
// (`parameters::extrapolation(e).geom_traits(gt)`).

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_PARAMETERS_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Data_dependent_triangulation {

/// \ingroup PkgDataDependentTriangulationRef
/// What an interpolant returns for a query point outside its triangulation.
enum class Extrapolation {
  /// No value: the query reports "outside" (the `ddt` program writes `nan`).
  none,
  /// The linear Taylor polynomial of the spline at the nearest point of the triangulation's
  /// boundary (as ACM TOMS Algorithm 624 does).
  linear_from_nearest_boundary_point
};

namespace internal_np {
struct extrapolation_t {};
} // namespace internal_np

namespace parameters {

/// \ingroup PkgDataDependentTriangulationRef
/// Named parameter: the `Extrapolation` rule of an interpolant (default `Extrapolation::none`).
/// \param e the rule
/// \return a named-parameter object for the interpolant's constructor
inline CGAL::Named_function_parameters<Extrapolation, internal_np::extrapolation_t>
extrapolation(Extrapolation e) {
  return CGAL::Named_function_parameters<Extrapolation, internal_np::extrapolation_t>(e);
}

} // namespace parameters
} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif
