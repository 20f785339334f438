// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Named parameters of this package. CGAL 5.5's list of tags is closed, so a package tag is a free
// function here that starts a parameter chain; CGAL's own tags can follow it
// (`parameters::extrapolation(e).geom_traits(gt)`).

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_PARAMETERS_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_PARAMETERS_H

#include <CGAL/Data_dependent_triangulation/Choice_names.h>
#include <CGAL/Named_function_parameters.h>

#include <array>

// Defines the package named parameter NAME of type TYPE, whose tag internal_np::NAME_t must be
// declared: NAME(v) starts a parameter chain and NAME(v, more) puts v in front of the chain `more`
// (CGAL 5.5's list of tags is closed, so package tags cannot be chained as members).
#define CGAL_DDT_PACKAGE_PARAMETER(NAME, TYPE)                                                     \
  inline CGAL::Named_function_parameters<TYPE, internal_np::NAME##_t> NAME(TYPE v) {               \
    return CGAL::Named_function_parameters<TYPE, internal_np::NAME##_t>(v);                        \
  }                                                                                                \
  template <class T, class Tag, class Base>                                                        \
  CGAL::Named_function_parameters<TYPE, internal_np::NAME##_t,                                     \
                                  CGAL::Named_function_parameters<T, Tag, Base>>                   \
  NAME(TYPE v, const CGAL::Named_function_parameters<T, Tag, Base>& more) {                        \
    return CGAL::Named_function_parameters<TYPE, internal_np::NAME##_t,                            \
                                           CGAL::Named_function_parameters<T, Tag, Base>>(v,       \
                                                                                          more);   \
  }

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

/// \ingroup PkgDataDependentTriangulationRef
/// The names of the `Extrapolation` choices, the default first (see `Choice_name`).
inline const std::array<Choice_name<Extrapolation>, 2>& choice_names(Extrapolation) {
  static const std::array<Choice_name<Extrapolation>, 2> names{
      {{"none", Extrapolation::none},
       {"linear", Extrapolation::linear_from_nearest_boundary_point}}};
  return names;
}

/// \ingroup PkgDataDependentTriangulationFlipper
/// In which order the flipper tries the candidate swaps.
enum class Flip_order {
  /// Always the candidate with the largest (approximate) decrease of the cost first, with a
  /// priority queue updated locally after each swap (Algorithm 1 of Sharma and Sha). Ties are
  /// broken by vertex indices.
  priority_queue,
  /// Sweeps over all edges in the order of their vertex indices, swapping whenever the cost drops,
  /// until a sweep swaps nothing (Lawson's local optimization procedure).
  sweep
};

/// \ingroup PkgDataDependentTriangulationFlipper
/// The names of the `Flip_order` choices, the default first (see `Choice_name`).
inline const std::array<Choice_name<Flip_order>, 2>& choice_names(Flip_order) {
  static const std::array<Choice_name<Flip_order>, 2> names{
      {{"priority", Flip_order::priority_queue}, {"sweep", Flip_order::sweep}}};
  return names;
}

/// \ingroup PkgDataDependentTriangulationPipeline
/// The convex curve onto which a boundary is mapped, by chord length: the boundary loop of
/// `meshless_parameterize()` and the mesh border of the fixed-border methods of
/// `parameterize_disk_mesh()`. Both domains lie in the unit square.
enum class Parameter_domain_border {
  /// The circle of centre (1/2, 1/2) and radius 1/2, inscribed in the unit square (the first
  /// loop point of `meshless_parameterize()` goes to (1, 1/2)).
  circle,
  /// The boundary of the unit square [0,1]^2 (`meshless_parameterize()` puts the first loop point
  /// at (0,0) and the loop points closest to 1/4, 1/2 and 3/4 of the loop's length at the other
  /// corners).
  square
};

/// \ingroup PkgDataDependentTriangulationPipeline
/// The names of the `Parameter_domain_border` choices, the default first (see `Choice_name`).
inline const std::array<Choice_name<Parameter_domain_border>, 2>&
choice_names(Parameter_domain_border) {
  static const std::array<Choice_name<Parameter_domain_border>, 2> names{
      {{"square", Parameter_domain_border::square}, {"circle", Parameter_domain_border::circle}}};
  return names;
}

namespace internal_np {
struct number_of_neighbours_t {};
struct parameter_domain_border_t {};
struct extrapolation_t {};
struct flip_order_t {};
struct maximum_normal_angle_t {};
struct avoid_border_chords_t {};
} // namespace internal_np

namespace parameters {

/// \ingroup PkgDataDependentTriangulationRef
/// Named parameter: the `Extrapolation` rule of an interpolant (default `Extrapolation::none`).
/// `extrapolation(e, more)` puts it in front of the parameter chain `more`.
CGAL_DDT_PACKAGE_PARAMETER(extrapolation, Extrapolation)

/// \ingroup PkgDataDependentTriangulationFlipper
/// Named parameter: the `Flip_order` of the flipper (default `Flip_order::priority_queue`).
/// `flip_order(order, more)` puts it in front of the parameter chain `more`, e.g.
/// `flip_order(Flip_order::sweep, CGAL::parameters::callback(f))`.
CGAL_DDT_PACKAGE_PARAMETER(flip_order, Flip_order)

/// \ingroup PkgDataDependentTriangulationFlipper
/// Named parameter of the mesh flipper: the largest angle, in degrees, between the normals of two
/// triangles that share an edge (default 180: no limit). A swap is made only if the old diagonal,
/// the new one and the four sides of the quadrilateral all bend by at most this angle: edges across
/// which the surface bends more are sharp features, never removed nor created.
/// `maximum_normal_angle(degrees, more)` puts it in front of the parameter chain `more`.
CGAL_DDT_PACKAGE_PARAMETER(maximum_normal_angle, double)

/// \ingroup PkgDataDependentTriangulationFlipper
/// Named parameter of the mesh flipper: when `true`, a swap is not made if its new edge joins two
/// border vertices and the old one does not (default `false`): the number of such border chords
/// never grows. A chord makes its triangles degenerate when both ends land on one straight side of
/// a fixed-border parameterization (see `flip_border_chords()`), and the ear it closes can rarely
/// be swapped back.
/// `avoid_border_chords(b, more)` puts it in front of the parameter chain `more`.
CGAL_DDT_PACKAGE_PARAMETER(avoid_border_chords, bool)

/// \ingroup PkgDataDependentTriangulationRef
/// Named parameter: a number of nearest neighbours, the number NQ of the least-squares fits of
/// `estimate_gradients_local_fit()` (Renka's recommended value 13; at least 5) and the k of
/// `meshless_parameterize()` (default 12). `number_of_neighbours(k, rest)` prepends it to the
/// parameter chain `rest`.
CGAL_DDT_PACKAGE_PARAMETER(number_of_neighbours, std::size_t)

/// \ingroup PkgDataDependentTriangulationPipeline
/// Named parameter: the `Parameter_domain_border` of `meshless_parameterize()` and of the
/// fixed-border methods of `parameterize_disk_mesh()` (default `Parameter_domain_border::circle`).
/// `parameter_domain_border(b, more)` puts it in front of the parameter chain `more`.
CGAL_DDT_PACKAGE_PARAMETER(parameter_domain_border, Parameter_domain_border)

} // namespace parameters
} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_PARAMETERS_H
