// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_DYN_LEVIN_RIPPA_CRITERION_2_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_DYN_LEVIN_RIPPA_CRITERION_2_H

#include <CGAL/Data_dependent_triangulation/Choice_names.h>
#include <CGAL/Data_dependent_triangulation/Swap_configuration.h>
#include <CGAL/Data_dependent_triangulation/internal/Dyn_levin_rippa_costs.h>
#include <CGAL/Data_dependent_triangulation/internal/Filtered_decision.h>
#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Uncertain.h>
#include <CGAL/enum.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>

namespace CGAL {

template <class ET> class Lazy_exact_nt;

namespace Data_dependent_triangulation {

/*!
\ingroup PkgDataDependentTriangulationCriteria

The edge costs of the piecewise linear interpolant defined by Dyn, Levin and Rippa (N. Dyn, D.
Levin, S. Rippa, "Data dependent triangulations for piecewise linear interpolation", IMA Journal of
Numerical Analysis 10 (1990) 137-154), who define the cost of a triangulation from a cost `s(e)`
of each interior edge.

For an interior edge `e = (u, v)` with the triangles `T1 = (u, v, w1)` and `T2 = (v, u, w2)`, let
`P1(x, y) = a1 x + b1 y + c1` and `P2 = a2 x + b2 y + c2` be the linear interpolants of the data
`F` on `T1` and `T2`, and `g1 = (a1, b1)`, `g2 = (a2, b2)` their gradients.
*/
enum class Dyn_levin_rippa_cost {
  /// ABN: the angle `theta` in `[0, pi]` between the normals `(a1, b1, -1)` and `(a2, b2, -1)`
  /// of the two lifted triangles, `cos theta = (1 + g1.g2) / sqrt((1 + |g1|^2) (1 + |g2|^2))`
  /// (in radians). Transcendental.
  angle_between_normals,
  /// JND: the jump of the normal derivative across `e`, `|n . (g1 - g2)|` with `n` the unit
  /// normal of `e`. Since `P1 - P2` vanishes on `e`, `g1 - g2` is normal to `e` and the jump is
  /// `|g1 - g2|`: the square root of a rational.
  jump_in_normal_derivatives,
  /// DLP: the deviation of each triangle's linear polynomial from the data at the far vertex of
  /// the other one; how the two deviations are combined is our choice: their sum
  /// `|P1(w2) - F(w2)| + |P2(w1) - F(w1)|`, which keeps the cost rational. With `h1`, `h2` the
  /// distances of `w1`, `w2` to the line of `e`, DLP = JND x (`h1 + h2`). Rational.
  deviation_from_linear_polynomials,
  /// SCO: smoothness of contours, the angle `phi` between the gradients (the normals of the
  /// contour lines) weighted by their magnitudes, `|g1| |g2| (1 - cos phi) = |g1| |g2| - g1.g2`:
  /// zero where the contour lines cross `e` without a kink and where either piece is flat. The
  /// square root of a rational minus a rational.
  smoothness_of_contours
};

/// \ingroup PkgDataDependentTriangulationCriteria
/// The names of the `Dyn_levin_rippa_cost` choices, the default first (see `Choice_name`).
inline const std::array<Choice_name<Dyn_levin_rippa_cost>, 4>& choice_names(Dyn_levin_rippa_cost) {
  static const std::array<Choice_name<Dyn_levin_rippa_cost>, 4> names{
      {{"abn", Dyn_levin_rippa_cost::angle_between_normals},
       {"jnd", Dyn_levin_rippa_cost::jump_in_normal_derivatives},
       {"dlp", Dyn_levin_rippa_cost::deviation_from_linear_polynomials},
       {"sco", Dyn_levin_rippa_cost::smoothness_of_contours}}};
  return names;
}

/*!
\ingroup PkgDataDependentTriangulationCriteria

How the edge costs `c(e)` are combined into the cost of a triangulation (over its interior edges;
edges of the convex hull have no cost).
*/
enum class Aggregation {
  /// `sum |c(e)|`
  l1,
  /// `sum c(e)^2` (the square of the paper's l2 norm: the same comparisons)
  l2,
  /// `max c(e)`
  minimax
};

/// \ingroup PkgDataDependentTriangulationCriteria
/// The names of the `Aggregation` choices, the default first (see `Choice_name`).
inline const std::array<Choice_name<Aggregation>, 3>& choice_names(Aggregation) {
  static const std::array<Choice_name<Aggregation>, 3> names{
      {{"l1", Aggregation::l1}, {"l2", Aggregation::l2}, {"minimax", Aggregation::minimax}}};
  return names;
}

/*!
\ingroup PkgDataDependentTriangulationCriteria

The data-dependent swap criteria of Dyn, Levin and Rippa for piecewise linear interpolation in the
plane: the cost of a triangulation is the aggregation (`Aggregation`) of one of the edge costs
`Dyn_levin_rippa_cost` over its interior edges, for the heights given by `values`.

<b>Locality.</b> Swapping the diagonal `(a, b)` of the quadrilateral `a, d, b, c` into `(c, d)`
changes the two triangles of the quadrilateral, hence exactly the costs of the diagonal and of the
four quadrilateral edges `(c, a)`, `(b, c)`, `(a, d)`, `(d, b)`, whose outer triangles are given by
`Swap_configuration` (the criterion declares `uses_outer_vertices`); an edge of the convex hull has
no cost. For `l1` and `l2` the difference of the sums over these five edges is therefore exactly the
change of the global cost. For `minimax` the criterion compares the largest of the five costs after
the swap with the largest before: the global maximum never increases, and the optimization still
terminates because a swap answered `SMALLER` makes the vector of all edge costs sorted in
decreasing order decrease lexicographically (the costs above the old local maximum `M` belong to
untouched edges and stay; `M` occurs once less), and a point set has finitely many triangulations.

<b>Degenerate triangles.</b> An edge with a flat (zero-area) triangle on either side, which only a
triangulation built with inexact predicates contains, has no cost, like a hull edge (the gradient
is undefined); the flippers swap such triangles away first.

<b>Exactness.</b> `evaluate()` returns `compare(cost after the swap, cost before)`:
- Algebraic costs are compared exactly, as a filtered predicate: first with
  `Interval_nt_advanced` under `Protect_FPU_rounding`; when that cannot decide (near-ties, exact
  ties, nearly flat triangles), again with exact rationals. DLP (all aggregations) and JND with
  `l2` and `minimax` (compared through `JND^2`) are rational. JND with `l1`, SCO (all
  aggregations) and ABN with `minimax` (the largest angle has the smallest cosine
  `(n1 . n2) / sqrt(|n1|^2 |n2|^2)`) are signs of `r + sum c_i sqrt(q_i)` with rational `r`, `c_i`,
  `q_i`: radicals with the same square-free part are merged, after which the sum vanishes only if
  it is the rational `r = 0` (linear independence of square roots); one or two remaining radicals
  (every `minimax` comparison) are decided by squaring with sign bookkeeping, more by
  `CORE::Expr`. Exact ties answer `EQUAL`.
- ABN with `l1` or `l2` is a sum of arc tangents (transcendental): it is decided by certified
  enclosures, first in double (libm `atan2` widened by a relative 2^-40, far above its error), then
  with MPFR at 128 bits from the exact rational `|n1 x n2|^2` and `n1 . n2`, all roundings directed.
  `SMALLER` (or `LARGER`) is answered only when the enclosure certifies it; when it cannot
  (near-ties within the MPFR enclosure, and exact ties), the answer is `EQUAL`: such a swap is never
  made, so every swap made certainly lowers the cost and the optimization terminates.

`number_of_filter_failures()` counts the comparisons that the first (interval) stage could not
decide. `approximate_decrease()` is the decrease of the cost over the five edges computed in double
from the coordinates and values converted to double (the same number for every kernel on the same
input), for ordering the flipper's queue; it is never used for a decision.

Points of the triangulation may be `K::Point_2`, or `K::Point_3` with `Projection_traits_xy_3<K>`
(the plane is x, y; the heights stay in the value map).

A model of `SwapCriterion`.

Complexity: constant per evaluation; the exact stages run only when the interval stage fails.
The object is not thread-safe (its counters are not atomic); copies count separately.

\tparam K the kernel of the points (`Simple_cartesian<double>`, Epick, Epeck, ...), whose number
        type converts to `Interval_nt` and exactly to a GMP rational
\tparam ValueMap a `ReadablePropertyMap` from the vertex handle to a value convertible to `K::FT`
*/
template <class K, class ValueMap> class Dyn_levin_rippa_criterion_2 {
public:
  typedef K Kernel;          ///< the kernel
  typedef typename K::FT FT; ///< its number type

  /// The criterion looks at the triangles across the four quadrilateral edges.
  static constexpr bool uses_outer_vertices = true;

  /// \param values the heights at the vertices (fixed during a flip pass)
  /// \param cost the edge cost
  /// \param aggregation how the edge costs are combined
  Dyn_levin_rippa_criterion_2(ValueMap values, Dyn_levin_rippa_cost cost,
                              Aggregation aggregation = Aggregation::l1)
      : values_(values), cost_(cost), aggregation_(aggregation) {}

  /// The edge cost.
  Dyn_levin_rippa_cost cost() const { return cost_; }
  /// The aggregation.
  Aggregation aggregation() const { return aggregation_; }

  /// See `SwapCriterion`: the comparison as described above, and `approximate_decrease()`.
  template <class VertexHandle, class Point>
  Swap_evaluation evaluate(const Swap_configuration<VertexHandle, Point>& q) const {
    const Data<FT> data = gather(q);
    Swap_evaluation result;
    result.comparison = compare(data);
    result.approximate_decrease = decrease_in_double(data);
    return result;
  }

  /// The cost of the five edges before the swap minus after, in double (for `minimax`: the
  /// largest of the five costs before minus the largest after); also for uphill swaps
  /// (look-ahead, annealing).
  template <class VertexHandle, class Point>
  double approximate_decrease(const Swap_configuration<VertexHandle, Point>& q) const {
    return decrease_in_double(gather(q));
  }

  /// Comparisons that the interval stage could not decide (decided by the exact stage, or for ABN
  /// with `l1` / `l2` by the MPFR enclosure or answered `EQUAL`).
  std::size_t number_of_filter_failures() const { return filter_failures_; }
  /// Comparisons made so far.
  std::size_t number_of_comparisons() const { return comparisons_; }
  /// ABN with `l1` / `l2`: comparisons that no enclosure could certify, answered `EQUAL`.
  std::size_t number_of_uncertified_comparisons() const { return uncertified_; }

private:
  typedef Interval_nt_advanced Interval;
  typedef internal::Dlr_rational Rational;

  // Vertex indices: 0..3 = a, b, c, d; 4..7 = the outer vertices across CA, BC, AD, DB.
  template <class T> struct Data {
    std::array<T, 8> x, y, f;
    std::array<bool, 8> present;
  };

  // Triangles by vertex index: old (a, b, c), (b, a, d); new (a, d, c), (b, c, d); outer ones.
  static constexpr int triangle_vertices[8][3] = {{0, 1, 2}, {1, 0, 3}, {0, 3, 2}, {1, 2, 3},
                                                  {2, 0, 4}, {1, 2, 5}, {0, 3, 6}, {3, 1, 7}};
  // An edge: its triangles t1, t2 with their vertices w1, w2 off the edge, and an endpoint u.
  struct Edge_topology {
    int t1, w1, t2, w2, u;
  };
  // Edges 0..4 before the swap: ab, CA, BC, AD, DB; 5..9 after: cd, CA, BC, AD, DB.
  static constexpr Edge_topology edges[10] = {
      {0, 2, 1, 3, 0}, {0, 1, 4, 4, 2}, {0, 0, 5, 5, 1}, {1, 1, 6, 6, 0}, {1, 0, 7, 7, 3},
      {2, 0, 3, 1, 2}, {2, 3, 4, 4, 2}, {3, 3, 5, 5, 1}, {2, 2, 6, 6, 0}, {3, 2, 7, 7, 3}};

  // The piecewise linear interpolant on the eight triangles, and which edges have a cost.
  template <class T> struct Pieces {
    std::array<T, 8> gx, gy;
    std::array<bool, 8> valid; // the triangle exists and is not flat
    std::array<bool, 10> edge; // the edge has a cost
  };

  // c(e) (or a monotone function of it, for minimax) = rational + coefficient sqrt(radicand).
  template <class T> struct Term { T rational, coefficient, radicand; };

  template <class VertexHandle, class Point>
  Data<FT> gather(const Swap_configuration<VertexHandle, Point>& q) const {
    Data<FT> d;
    for (int i = 0; i < 4; ++i) {
      d.x[i] = q.points[i].x();
      d.y[i] = q.points[i].y();
      d.f[i] = FT(get(values_, q.vertices[i]));
      d.present[i] = true;
      const int o = 4 + i;
      d.present[o] = q.has_outer[i];
      if (d.present[o]) {
        d.x[o] = q.outer_points[i].x();
        d.y[o] = q.outer_points[i].y();
        d.f[o] = FT(get(values_, q.outer_vertices[i]));
      } else
        d.x[o] = d.y[o] = d.f[o] = FT(0);
    }
    return d;
  }

  template <class T, class Convert> static Data<T> convert(const Data<FT>& d, Convert c) {
    Data<T> r;
    r.present = d.present;
    for (int i = 0; i < 8; ++i) {
      r.x[i] = c(d.x[i]);
      r.y[i] = c(d.y[i]);
      r.f[i] = c(d.f[i]);
    }
    return r;
  }

  template <class T> struct Is_lazy : std::false_type {};
  template <class ET> struct Is_lazy<Lazy_exact_nt<ET>> : std::true_type {};

  static Data<Interval> to_interval_data(const Data<FT>& d) {
    return convert<Interval>(d, [](const FT& x) { return Interval(CGAL::to_interval(x)); });
  }
  static Data<Rational> to_exact_data(const Data<FT>& d) {
    return convert<Rational>(d, [](const FT& x) {
      if constexpr (Is_lazy<FT>::value)
        return internal::to_dlr_rational(x.exact());
      else
        return internal::to_dlr_rational(x);
    });
  }
  static Data<double> to_double_data(const Data<FT>& d) {
    return convert<double>(d, [](const FT& x) { return CGAL::to_double(x); });
  }

  // Gradients of the eight triangles (may throw Uncertain_conversion_exception with intervals).
  template <class T> static Pieces<T> pieces(const Data<T>& d) {
    Pieces<T> p;
    for (int t = 0; t < 8; ++t) {
      const int i = triangle_vertices[t][0], j = triangle_vertices[t][1],
                k = triangle_vertices[t][2];
      p.gx[t] = p.gy[t] = T(0);
      p.valid[t] = d.present[i] && d.present[j] && d.present[k] &&
                   internal::linear_gradient(d.x[i], d.y[i], d.x[j], d.y[j], d.x[k], d.y[k], d.f[i],
                                             d.f[j], d.f[k], p.gx[t], p.gy[t]);
    }
    for (int e = 0; e < 10; ++e)
      p.edge[e] = p.valid[edges[e].t1] && p.valid[edges[e].t2];
    return p;
  }

  // |n1 x n2|^2 and n1 . n2 for the normals n = (-gx, -gy, 1) of the two triangles of edge e.
  template <class T> static void normal_terms(const Pieces<T>& p, int e, T& cross2, T& dot) {
    const int s = edges[e].t1, t = edges[e].t2;
    cross2 = CGAL::square(T(p.gy[t] - p.gy[s])) + CGAL::square(T(p.gx[s] - p.gx[t])) +
             CGAL::square(T(p.gx[s] * p.gy[t] - p.gy[s] * p.gx[t]));
    dot = T(1) + p.gx[s] * p.gx[t] + p.gy[s] * p.gy[t];
  }

  // |P1(w2) - F(w2)| + |P2(w1) - F(w1)|.
  template <class T> static T deviation(const Data<T>& d, const Pieces<T>& p, int e) {
    const Edge_topology& g = edges[e];
    const T d1 = d.f[g.u] + p.gx[g.t1] * (d.x[g.w2] - d.x[g.u]) +
                 p.gy[g.t1] * (d.y[g.w2] - d.y[g.u]) - d.f[g.w2];
    const T d2 = d.f[g.u] + p.gx[g.t2] * (d.x[g.w1] - d.x[g.u]) +
                 p.gy[g.t2] * (d.y[g.w1] - d.y[g.u]) - d.f[g.w1];
    return T(CGAL::abs(d1) + CGAL::abs(d2));
  }

  // The term of edge e for every cost and aggregation but ABN with l1 / l2.
  template <class T> Term<T> term(const Data<T>& d, const Pieces<T>& p, int e) const {
    const int s = edges[e].t1, t = edges[e].t2;
    const T zero(0), one(1);
    switch (cost_) {
    case Dyn_levin_rippa_cost::angle_between_normals: { // minimax: -cos(theta), increasing
      T cross2, dot;
      normal_terms(p, e, cross2, dot);
      const T n = cross2 + CGAL::square(dot); // (1 + |g1|^2) (1 + |g2|^2) > 0
      return {zero, T(-dot / n), n};
    }
    case Dyn_levin_rippa_cost::jump_in_normal_derivatives: {
      const T jump2 = CGAL::square(T(p.gx[s] - p.gx[t])) + CGAL::square(T(p.gy[s] - p.gy[t]));
      if (aggregation_ == Aggregation::l1)
        return {zero, one, jump2};
      return {jump2, zero, zero}; // l2, and minimax (a monotone function of the jump)
    }
    case Dyn_levin_rippa_cost::deviation_from_linear_polynomials: {
      const T dev = deviation(d, p, e);
      if (aggregation_ == Aggregation::l2)
        return {T(CGAL::square(dev)), zero, zero};
      return {dev, zero, zero};
    }
    case Dyn_levin_rippa_cost::smoothness_of_contours: {
      const T dot = p.gx[s] * p.gx[t] + p.gy[s] * p.gy[t];
      const T product2 = (CGAL::square(p.gx[s]) + CGAL::square(p.gy[s])) *
                         (CGAL::square(p.gx[t]) + CGAL::square(p.gy[t]));
      if (aggregation_ == Aggregation::l2) // (sqrt(q) - dot)^2
        return {T(product2 + CGAL::square(dot)), T(-2 * dot), product2};
      return {T(-dot), one, product2};
    }
    }
    return {zero, zero, zero};
  }

  bool is_angle_sum() const {
    return cost_ == Dyn_levin_rippa_cost::angle_between_normals &&
           aggregation_ != Aggregation::minimax;
  }

  Comparison_result compare(const Data<FT>& data) const {
    ++comparisons_;
    return internal::filtered_decision(
        [&] {
          return is_angle_sum() ? compare_angle_sums_in_double(data) : compare_in_intervals(data);
        },
        [&] { return compare_exactly(data); }, &filter_failures_);
  }

  // The exact stage: rationals, and for ABN with l1 / l2 the MPFR enclosure of the angle sums
  // (answering EQUAL, counted in uncertified_, if it cannot certify).
  Comparison_result compare_exactly(const Data<FT>& data) const {
    const Data<Rational> d = to_exact_data(data);
    const Pieces<Rational> p = pieces(d);
    if (is_angle_sum()) {
      internal::Mpfr_angle_sum sum(aggregation_ == Aggregation::l2);
      for (int e = 0; e < 10; ++e)
        if (p.edge[e]) {
          Rational cross2, dot;
          normal_terms(p, e, cross2, dot);
          sum.add(cross2, dot, e < 5 ? -1 : 1);
        }
      const Sign s = sum.certified_sign();
      if (s == ZERO)
        ++uncertified_;
      return Comparison_result(int(s));
    }
    return compare_terms_exactly(d, p);
  }

  // The term of an edge without cost (hull edge, flat triangle): the term of c(e) = 0.
  template <class T> Term<T> zero_cost_term() const {
    const T zero(0);
    if (cost_ == Dyn_levin_rippa_cost::angle_between_normals) // -cos(0)
      return {T(-1), zero, zero};
    return {zero, zero, zero};
  }

  // The approximate stages, run by filtered_decision() under Protect_FPU_rounding (an uncertain
  // sign in the pieces throws there).
  // ABN with l1 / l2: sum (after) - sum (before) of the angle enclosures. The normals' terms are
  // computed with intervals, the arc tangents in round-to-nearest mode (angle_bounds_in_double),
  // the sums in Interval_nt<true> (which protects its own operations).
  Uncertain<Comparison_result> compare_angle_sums_in_double(const Data<FT>& data) const {
    const Data<Interval> d = to_interval_data(data);
    const Pieces<Interval> p = pieces(d);
    std::array<Interval, 10> cross2, dot;
    for (int e = 0; e < 10; ++e)
      if (p.edge[e])
        normal_terms(p, e, cross2[e], dot[e]);
    Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
    typedef Interval_nt<true> Protected_interval;
    Protected_interval after(0), before(0);
    for (int e = 0; e < 10; ++e) {
      if (!p.edge[e])
        continue;
      internal::Angle_bounds b;
      if (!internal::angle_bounds_in_double(cross2[e].inf(), cross2[e].sup(), dot[e].inf(),
                                            dot[e].sup(), b))
        return Uncertain<Comparison_result>::indeterminate();
      Protected_interval theta(b.lo, b.hi);
      if (aggregation_ == Aggregation::l2)
        theta = CGAL::square(theta);
      (e < 5 ? before : after) += theta;
    }
    return CGAL::compare(after, before);
  }

  Uncertain<Comparison_result> compare_in_intervals(const Data<FT>& data) const {
    const Data<Interval> d = to_interval_data(data);
    const Pieces<Interval> p = pieces(d);
    std::array<Interval, 10> value;
    for (int e = 0; e < 10; ++e) {
      const Term<Interval> t = p.edge[e] ? term(d, p, e) : zero_cost_term<Interval>();
      value[e] = t.rational + t.coefficient * CGAL::sqrt(t.radicand);
    }
    if (aggregation_ == Aggregation::minimax) {
      // The largest value lies in [largest lower bound, largest upper bound].
      auto largest = [&](int first) {
        double lo = value[first].inf(), hi = value[first].sup();
        for (int e = first + 1; e < first + 5; ++e) {
          lo = (std::max)(lo, value[e].inf());
          hi = (std::max)(hi, value[e].sup());
        }
        return Interval(lo, hi);
      };
      return CGAL::compare(largest(5), largest(0));
    }
    Interval after(0), before(0);
    for (int e = 0; e < 10; ++e)
      (e < 5 ? before : after) += value[e];
    return CGAL::compare(after, before);
  }

  // sign(x - y) for x = r + c sqrt(q), y = r' + c' sqrt(q').
  static Comparison_result compare_terms(const Term<Rational>& x, const Term<Rational>& y) {
    internal::Square_root_sum s;
    s.add_rational(Rational(x.rational - y.rational));
    s.add(x.coefficient, x.radicand);
    s.add(Rational(-y.coefficient), y.radicand);
    return Comparison_result(int(s.sign()));
  }

  Comparison_result compare_terms_exactly(const Data<Rational>& d,
                                          const Pieces<Rational>& p) const {
    std::array<Term<Rational>, 10> t;
    for (int e = 0; e < 10; ++e)
      t[e] = p.edge[e] ? term(d, p, e) : zero_cost_term<Rational>();
    if (aggregation_ == Aggregation::minimax) {
      auto largest = [&](int first) {
        int best = first;
        for (int e = first + 1; e < first + 5; ++e)
          if (compare_terms(t[e], t[best]) == LARGER)
            best = e;
        return best;
      };
      return compare_terms(t[largest(5)], t[largest(0)]);
    }
    internal::Square_root_sum s;
    for (int e = 0; e < 10; ++e)
      if (p.edge[e]) {
        const bool after = e >= 5;
        s.add_rational(after ? t[e].rational : Rational(-t[e].rational));
        s.add(after ? t[e].coefficient : Rational(-t[e].coefficient), t[e].radicand);
      }
    return Comparison_result(int(s.sign()));
  }

  // The edge cost c(e) in double.
  double cost_in_double(const Data<double>& d, const Pieces<double>& p, int e) const {
    const int s = edges[e].t1, t = edges[e].t2;
    switch (cost_) {
    case Dyn_levin_rippa_cost::angle_between_normals: {
      double cross2, dot;
      normal_terms(p, e, cross2, dot);
      return std::atan2(std::sqrt(cross2), dot);
    }
    case Dyn_levin_rippa_cost::jump_in_normal_derivatives:
      return std::hypot(p.gx[s] - p.gx[t], p.gy[s] - p.gy[t]);
    case Dyn_levin_rippa_cost::deviation_from_linear_polynomials:
      return deviation(d, p, e);
    case Dyn_levin_rippa_cost::smoothness_of_contours: {
      const double product = std::hypot(p.gx[s], p.gy[s]) * std::hypot(p.gx[t], p.gy[t]);
      return (std::max)(0.0, product - (p.gx[s] * p.gx[t] + p.gy[s] * p.gy[t]));
    }
    }
    return 0;
  }

  double decrease_in_double(const Data<FT>& data) const {
    const Data<double> d = to_double_data(data);
    const Pieces<double> p = pieces(d);
    double side[2] = {0, 0}; // before, after
    for (int e = 0; e < 10; ++e) {
      if (!p.edge[e])
        continue;
      const double c = cost_in_double(d, p, e);
      double& s = side[e < 5 ? 0 : 1];
      switch (aggregation_) {
      case Aggregation::l1:
        s += c;
        break;
      case Aggregation::l2:
        s += c * c;
        break;
      case Aggregation::minimax:
        s = (std::max)(s, c);
        break;
      }
    }
    return side[0] - side[1];
  }

  ValueMap values_;
  Dyn_levin_rippa_cost cost_;
  Aggregation aggregation_;
  mutable std::size_t comparisons_ = 0;
  mutable std::size_t filter_failures_ = 0;
  mutable std::size_t uncertified_ = 0;
};

/// \ingroup PkgDataDependentTriangulationCriteria
/// Makes a `Dyn_levin_rippa_criterion_2` (the kernel is named, the value map is deduced).
template <class K, class ValueMap>
Dyn_levin_rippa_criterion_2<K, ValueMap>
make_dyn_levin_rippa_criterion_2(ValueMap values, Dyn_levin_rippa_cost cost,
                                 Aggregation aggregation = Aggregation::l1) {
  return Dyn_levin_rippa_criterion_2<K, ValueMap>(values, cost, aggregation);
}

} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_DYN_LEVIN_RIPPA_CRITERION_2_H
