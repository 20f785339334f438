// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The first stage of the absolute-mean-curvature swap test of Discrete_curvature_criterion_3 for
// points whose coordinates are doubles: the change of sum |e| beta over the six edges a swap
// changes, computed once in plain double with a certified error bound. It decides one answer
// only, "the cost certainly rises" (no swap: the common answer near a local optimum). Every other
// case goes on to the interval stage, whose midpoint orders the flipper's queue; so the swaps
// made, and their order, are those of the interval stage alone.
//
// Why the bound holds. Model: u = 2^-53, round-to-nearest (set here), no underflow, overflow or
// invalid operation (Floating_point_exception_guard; otherwise this stage gives up), and libm's
// atan2 within a relative 2^-40 of the correctly rounded value (the interval stage's assumption;
// test_discrete_curvature_criterion.cpp measures it against MPFR).
// 1. Normals. n = (q - p) x (r - p) in Relative_bounded_double: each computed component is within
//    gamma_4 m_i of the exact one, so the computed vector n~ is within E = gamma_4 (m_x + m_y +
//    m_z) of n. With rho = E / |n~| < 1 the angle between n and n~ is arcsin(rho) at most (its sine
//    is at most rho, and n . n~ > 0), and arcsin(rho) <= 1.05 rho for rho <= 1/2 (arcsin(x) / x
//    increases, pi/3 at 1/2). The stage gives up above rho = 1/4 (nearly degenerate triangles).
// 2. Angle. From the computed normals x, y (exact doubles from here on), S = fl(|x x y|) and
//    C = fl(x . y) are within 5.6 u |x||y| and 3.01 u |x||y| of |x x y| and x . y (Higham's
//    bounds for the products, the sum of squares and the square root), so (C, S) is within
//    6.4 u |x||y| of (x . y, |x x y|), a point of norm |x||y|: their polar angles differ by at
//    most 6.5 u. By the triangle inequality of angles, the computed atan2(S, C) = theta~ is within
//    E_theta = 1.05 (rho_1 + rho_2) + 6.5 u + 2^-40 theta~ of the angle between the exact normals.
// 3. Length and product: the rounded differences are within u of each component, so
//    |L~ - L| <= 4 u L~ (sum of squares and square root as above), and
//    |fl(L~ theta~) - L theta| <= 5 u L~ theta~ + (1 + 4 u) L~ E_theta.
// 4. Sums: the ten bendings are summed and halved with an error of at most gamma_5 times half the
//    sum of their magnitudes.
// The bound itself is computed in round-to-nearest with fewer than a hundred roundings and then
// multiplied by 1 + 2^-30, which covers them (and the factors 1 + O(u) left out above).

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_MEAN_CURVATURE_DOUBLE_STAGE_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_MEAN_CURVATURE_DOUBLE_STAGE_H

#include <CGAL/Data_dependent_triangulation/internal/Discrete_curvature.h>
#include <CGAL/Data_dependent_triangulation/internal/Relative_bounded_double.h>
#include <CGAL/FPU.h>

#include <array>
#include <cmath>

namespace CGAL {
namespace Data_dependent_triangulation {
namespace internal {

/// The four sides of the quadrilateral (a, b, c, d) of a swap of the edge (a, b) for (c, d), in
/// the order of `Outer_edge` (c -> a, b -> c, a -> d, d -> b): each as (p, q, apex before, apex
/// after), (p, q, apex) being the face (a, b, c) or (b, a, d) before the swap and (a, d, c) or
/// (b, c, d) after it.
template <class C>
std::array<std::array<const C*, 4>, 4> swap_sides(const C& a, const C& b, const C& c, const C& d) {
  return {{{{&c, &a, &b, &d}}, {{&b, &c, &a, &d}}, {{&a, &d, &b, &c}}, {{&d, &b, &a, &c}}}};
}

inline double rounding_gamma(int k) {
  const double u = 0x1p-53;
  return k * u / (1 - k * u);
}

/// The normal (q - p) x (r - p) of exact inputs, computed in double; `error` receives a bound on
/// the distance of the computed vector to the exact normal (step 1 above).
CGAL_DDT_FILTER_INLINE Coordinates_3<double> bounded_normal(const Coordinates_3<double>& p,
                                                            const Coordinates_3<double>& q,
                                                            const Coordinates_3<double>& r,
                                                            double& error) {
  typedef Relative_bounded_double R;
  const R a[3] = {R::difference_of_inputs(q[0], p[0]), R::difference_of_inputs(q[1], p[1]),
                  R::difference_of_inputs(q[2], p[2])};
  const R b[3] = {R::difference_of_inputs(r[0], p[0]), R::difference_of_inputs(r[1], p[1]),
                  R::difference_of_inputs(r[2], p[2])};
  const R x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2],
          z = a[0] * b[1] - a[1] * b[0];
  error = rounding_gamma(x.k) * (x.m + y.m + z.m); // the three counts are equal (4)
  return {{x.v, y.v, z.v}};
}

/// |q - p| times the angle between the normals of (p, q, r) and (q, p, s), in double, and a bound
/// on its distance to the exact value (steps 1 to 3 above, before the final inflation); false if
/// a normal's direction is too uncertain (rho > 1/4, a nearly degenerate triangle).
CGAL_DDT_FILTER_INLINE bool bounded_edge_bending(const Coordinates_3<double>& p,
                                                 const Coordinates_3<double>& q,
                                                 const Coordinates_3<double>& r,
                                                 const Coordinates_3<double>& s, double& value,
                                                 double& error) {
  const double u = 0x1p-53;
  double e1, e2;
  const Coordinates_3<double> n1 = bounded_normal(p, q, r, e1), n2 = bounded_normal(q, p, s, e2);
  const double rho1 = e1 / std::sqrt(squared_norm(n1)), rho2 = e2 / std::sqrt(squared_norm(n2));
  if (!(rho1 <= 0.25 && rho2 <= 0.25)) // also a zero normal (NaN)
    return false;
  const double theta = angle_between(n1, n2);
  const double length = distance(p, q);
  const double angle_error = 1.05 * (rho1 + rho2) + 6.5 * u + 0x1p-40 * theta;
  value = length * theta;
  error = 5 * u * value + (1 + 4 * u) * length * angle_error;
  return true;
}

/// The change of sum |e| beta over the six edges that the swap of (a, b) for (c, d) changes, after
/// minus before, halved (the change of the absolute mean curvature cost), in double: `change`,
/// and `bound` such that the exact change lies in [change - bound, change + bound]. `outer[i]` is
/// the apex of the face across side i (`swap_sides()` order) or null on a border side (no
/// bending). False (no bound) on a floating-point exception or a nearly degenerate triangle.
inline bool bounded_mean_curvature_change(const Coordinates_3<double>& a,
                                          const Coordinates_3<double>& b,
                                          const Coordinates_3<double>& c,
                                          const Coordinates_3<double>& d,
                                          const std::array<const Coordinates_3<double>*, 4>& outer,
                                          double& change, double& bound) {
  Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
  Floating_point_exception_guard guard;
  double before = 0, after = 0, before_error = 0, after_error = 0;
  if (!bounded_edge_bending(a, b, c, d, before, before_error) ||
      !bounded_edge_bending(d, c, a, b, after, after_error))
    return false;
  double magnitudes = before + after;
  const auto sides = swap_sides(a, b, c, d);
  for (int i = 0; i < 4; ++i) {
    if (outer[i] == nullptr)
      continue; // a border side bends nowhere, before and after
    const Coordinates_3<double>& p = *sides[i][0];
    const Coordinates_3<double>& q = *sides[i][1];
    double side_before = 0, side_after = 0, side_before_error = 0, side_after_error = 0;
    if (!bounded_edge_bending(p, q, *sides[i][2], *outer[i], side_before, side_before_error) ||
        !bounded_edge_bending(p, q, *sides[i][3], *outer[i], side_after, side_after_error))
      return false;
    before += side_before;
    after += side_after;
    before_error += side_before_error;
    after_error += side_after_error;
    magnitudes += side_before + side_after;
  }
  change = (after - before) / 2;
  bound = (before_error + after_error + rounding_gamma(5) * magnitudes) / 2 * (1 + 0x1p-30);
  Floating_point_exception_guard::materialize(change);
  Floating_point_exception_guard::materialize(bound);
  return guard.clean();
}

/// Whether the exact change of `bounded_mean_curvature_change()` is certainly positive (the
/// cost rises: no swap); `change` receives its double value.
inline bool mean_curvature_certainly_rises(const Coordinates_3<double>& a,
                                           const Coordinates_3<double>& b,
                                           const Coordinates_3<double>& c,
                                           const Coordinates_3<double>& d,
                                           const std::array<const Coordinates_3<double>*, 4>& outer,
                                           double& change) {
  double bound;
  return bounded_mean_curvature_change(a, b, c, d, outer, change, bound) && change > bound;
}

} // namespace internal
} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_MEAN_CURVATURE_DOUBLE_STAGE_H
