// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Machinery of the filtered swap-energy predicates (Compare_swap_energy.h): the four thin-plate
// energy terms of a quadrilateral, the final comparison of sums of square roots (two ways), the
// choice of the approximate (interval) and exact kernels for an input kernel with the conversions
// between them, and the two-stage evaluation with its statistics.

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_COMPARE_SWAP_ENERGY_IMPL_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_COMPARE_SWAP_ENERGY_IMPL_H

#include <CGAL/Algebraic_structure_traits.h>
#include <CGAL/Cartesian_converter.h>
#include <CGAL/Data_dependent_triangulation/internal/Filtered_decision.h>
#include <CGAL/Data_dependent_triangulation/internal/Swap_energy_double_stage.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Uncertain.h>
#include <CGAL/enum.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cstddef>
#include <limits>
#include <type_traits>

namespace CGAL {

template <class ET> class Lazy_exact_nt;

namespace Data_dependent_triangulation {

/// \ingroup PkgDataDependentTriangulationRef
/// Counters of a filtered swap-energy predicate (`Compare_swap_energy_2`, `Compare_swap_energy_3`).
struct Compare_swap_energy_statistics {
  /// Number of comparisons asked for.
  std::size_t number_of_calls = 0;
  /// Number of comparisons decided by the double stage (plain double with a certified error
  /// bound; input kernels whose `FT` is `double` only).
  std::size_t number_of_double_stage_decisions = 0;
  /// Number of comparisons decided by the interval stage.
  std::size_t number_of_interval_stage_decisions = 0;
  /// Number of comparisons that neither the double nor the interval stage could certify and that
  /// were therefore evaluated again with exact rationals.
  std::size_t number_of_filter_failures = 0;

  Compare_swap_energy_statistics& operator+=(const Compare_swap_energy_statistics& other) {
    number_of_calls += other.number_of_calls;
    number_of_double_stage_decisions += other.number_of_double_stage_decisions;
    number_of_interval_stage_decisions += other.number_of_interval_stage_decisions;
    number_of_filter_failures += other.number_of_filter_failures;
    return *this;
  }
};

/// \ingroup PkgDataDependentTriangulationRef
/// A certified enclosure `[lower, upper]` of `E(old pair) - E(new pair)`, from the stage that
/// decided the comparison (`Compare_swap_energy_2::compare_with_decrease`).
struct Certified_swap_decrease {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

namespace internal {

// -------------------------------------------------------------------------------------------------
// The energy terms (eta_i = energy x area, S_i = squared area) of the four triangles, in the order
// old (a, b, c), old (b, a, d), new (a, d, c), new (b, c, d). `Value` and `Gradient` are FT and
// Vector, or std::array of them for vector-valued data (the components' energies add up).
template <class Traits, class Point, class Value, class Gradient>
void swap_energy_terms(const Point& a, const Point& b, const Point& c, const Point& d,
                       const Value& fa, const Value& fb, const Value& fc, const Value& fd,
                       const Gradient& ga, const Gradient& gb, const Gradient& gc,
                       const Gradient& gd, std::array<typename Traits::FT, 4>& eta,
                       std::array<typename Traits::FT, 4>& squared_area) {
  const Traits traits;
  const auto coefficients = traits.construct_bezier_coefficients_object();
  const auto terms = traits.compute_thin_plate_energy_terms_object();
  auto one = [&](int i, const Point& p, const Point& q, const Point& r, const Value& fp,
                 const Value& fq, const Value& fr, const Gradient& gp, const Gradient& gq,
                 const Gradient& gr) {
    const typename Traits::Energy_terms t =
        terms(p, q, r, coefficients(p, q, r, fp, fq, fr, gp, gq, gr));
    eta[i] = t.energy_times_area;
    squared_area[i] = t.squared_area;
  };
  one(0, a, b, c, fa, fb, fc, ga, gb, gc);
  one(1, b, a, d, fb, fa, fd, gb, ga, gd);
  one(2, a, d, c, fa, fd, fc, ga, gd, gc);
  one(3, b, c, d, fb, fc, fd, gb, gc, gd);
}

// -------------------------------------------------------------------------------------------------
// compare(E_2 + E_3, E_0 + E_1) with E_i = eta_i / sqrt(S_i), eta_i >= 0, S_i > 0.

/// Direct evaluation, for number types with a square root: certified with `Interval_nt` (the
/// result is then uncertain when the intervals overlap), exact with `CORE::Expr`.
template <class FT>
typename Same_uncertainty_nt<Comparison_result, FT>::type
compare_energy_sums_with_square_roots(const std::array<FT, 4>& eta,
                                      const std::array<FT, 4>& squared_area) {
  const FT new_energy = eta[2] / CGAL::sqrt(squared_area[2]) + eta[3] / CGAL::sqrt(squared_area[3]);
  const FT old_energy = eta[0] / CGAL::sqrt(squared_area[0]) + eta[1] / CGAL::sqrt(squared_area[1]);
  return CGAL::compare(new_energy, old_energy);
}

/// The same comparison without square roots or divisions, for any ordered field (exact with
/// exact rationals). Derivation, with S_i > 0 and eta_i >= 0 (an energy is an integral of squares):
///
///   D = (E_2 + E_3) - (E_0 + E_1).  Both sums are >= 0, so sign(D) = sign(L^2 - R^2) with
///   L = E_2 + E_3, R = E_0 + E_1 (if L + R = 0 then L = R = 0). Multiply L^2 - R^2 by
///   sigma = S_0 S_1 S_2 S_3 > 0; with s01 = S_0 S_1, s23 = S_2 S_3, p = eta_2 eta_3 and
///   q = eta_0 eta_1:
///     sigma (L^2 - R^2) = Q + alpha - beta,
///     Q     = s01 (eta_2^2 S_3 + eta_3^2 S_2) - s23 (eta_0^2 S_1 + eta_1^2 S_0)   (rational),
///     alpha = 2 p s01 sqrt(s23) >= 0,   beta = 2 q s23 sqrt(s01) >= 0.
///   (i)  gamma = alpha - beta. As alpha, beta >= 0, sign(gamma) = sign(alpha^2 - beta^2), and
///        alpha^2 - beta^2 = 4 sigma G with G = p^2 s01 - q^2 s23, so sign(gamma) = sign(G).
///   (ii) If sign(Q) = 0 the result is sign(G); if sign(G) is 0 or sign(Q), it is sign(Q).
///   (iii) Otherwise Q and gamma have opposite (nonzero) signs and
///        sign(Q + gamma) = sign(Q) sign(Q^2 - gamma^2), where
///        Q^2 - gamma^2 = T + C,  T = Q^2 - 4 sigma (p^2 s01 + q^2 s23)  (rational),
///        C = 2 alpha beta = 8 p q sigma sqrt(sigma) >= 0.
///   (iv) sign(T + C): positive if T > 0; sign(p q) if T = 0; and if T < 0, since C >= 0,
///        sign(C^2 - T^2) = sign(64 (p q)^2 sigma^3 - T^2).
/// Every step is a sign of a polynomial in eta_i and S_i, so the comparison is exact with exact
/// rationals, and an exact tie (even sqrt(S_0) + sqrt(S_1) = sqrt(S_2) + sqrt(S_3) with different
/// radicands, as for quadratic data on a planar quadrilateral in R^3) gives EQUAL.
/// With an interval number type a sign that is not certain throws `Uncertain_conversion_exception`
/// (the predicates' interval stage uses `compare_energy_sums_with_square_roots` instead: one sign
/// instead of up to four, on less amplified quantities).
template <class FT>
Comparison_result compare_energy_sums_by_squaring(const std::array<FT, 4>& eta,
                                                  const std::array<FT, 4>& squared_area) {
  const std::array<FT, 4>& S = squared_area;
  const FT s01 = S[0] * S[1];
  const FT s23 = S[2] * S[3];
  const FT p = eta[2] * eta[3];
  const FT q = eta[0] * eta[1];
  const FT Q = s01 * (eta[2] * eta[2] * S[3] + eta[3] * eta[3] * S[2]) -
               s23 * (eta[0] * eta[0] * S[1] + eta[1] * eta[1] * S[0]);
  const FT p2s01 = p * p * s01;
  const FT q2s23 = q * q * s23;
  const FT G = p2s01 - q2s23;
  const Sign sign_Q = make_certain(CGAL::sign(Q));
  const Sign sign_G = make_certain(CGAL::sign(G));
  Sign result;
  if (sign_Q == ZERO)
    result = sign_G;
  else if (sign_G == ZERO || sign_G == sign_Q)
    result = sign_Q;
  else {
    const FT sigma = s01 * s23;
    const FT T = Q * Q - FT(4) * sigma * (p2s01 + q2s23);
    const Sign sign_T = make_certain(CGAL::sign(T));
    Sign sign_T_plus_C;
    if (sign_T == POSITIVE)
      sign_T_plus_C = POSITIVE;
    else if (sign_T == ZERO)
      sign_T_plus_C = make_certain(CGAL::sign(p * q));
    else {
      const FT pq = p * q;
      sign_T_plus_C = make_certain(CGAL::sign(FT(64) * pq * pq * sigma * sigma * sigma - T * T));
    }
    result = sign_Q * sign_T_plus_C;
  }
  return Comparison_result(int(result));
}

/// compare(E_2 + E_3, E_0 + E_1): with square roots where `FT` has them (intervals, CORE::Expr),
/// by squaring otherwise (exact rationals, `Lazy_exact_nt`).
template <class FT>
typename Same_uncertainty_nt<Comparison_result, FT>::type
compare_energy_sums(const std::array<FT, 4>& eta, const std::array<FT, 4>& squared_area) {
  typedef typename Algebraic_structure_traits<FT>::Algebraic_category Category;
  if constexpr (std::is_base_of<Field_with_sqrt_tag, Category>::value)
    return compare_energy_sums_with_square_roots(eta, squared_area);
  else
    return compare_energy_sums_by_squaring(eta, squared_area);
}

// -------------------------------------------------------------------------------------------------
// The two stages for an input kernel K: an interval kernel and an exact rational kernel, and how
// objects of K get there. A lazy kernel (Epeck) already carries both: use its own approximation
// and exact value instead of re-converting coordinates.

template <class K, class = void> struct Is_lazy_kernel : std::false_type {};
template <class K>
struct Is_lazy_kernel<K, std::void_t<typename K::Approximate_kernel, typename K::Exact_kernel>>
    : std::is_same<typename K::FT, Lazy_exact_nt<typename K::Exact_kernel::FT>> {};

template <class Converter> struct Swap_energy_array_converter : Converter {
  using Converter::operator();
  template <class T, std::size_t M> auto operator()(const std::array<T, M>& a) const {
    std::array<std::decay_t<decltype(std::declval<const Converter&>()(a[0]))>, M> r;
    for (std::size_t i = 0; i < M; ++i)
      r[i] = Converter::operator()(a[i]);
    return r;
  }
};

// Unqualified calls: CGAL::approx and CGAL::exact of lazy objects (CGAL/Lazy.h, included with the
// lazy kernel) are found by argument-dependent lookup when instantiated.
struct Lazy_to_approximate {
  template <class T> decltype(auto) operator()(const T& t) const { return approx(t); }
};
struct Lazy_to_exact {
  template <class T> decltype(auto) operator()(const T& t) const { return exact(t); }
};

template <class K, bool lazy = Is_lazy_kernel<K>::value> struct Swap_energy_stages {
  typedef Simple_cartesian<Interval_nt_advanced> Approximate_kernel;
  typedef Simple_cartesian<Exact_rational> Exact_kernel;
  typedef Swap_energy_array_converter<Cartesian_converter<K, Approximate_kernel>> To_approximate;
  typedef Swap_energy_array_converter<Cartesian_converter<K, Exact_kernel>> To_exact;
};

template <class K> struct Swap_energy_stages<K, true> {
  typedef typename K::Approximate_kernel Approximate_kernel;
  typedef typename K::Exact_kernel Exact_kernel;
  typedef Swap_energy_array_converter<Lazy_to_approximate> To_approximate;
  typedef Swap_energy_array_converter<Lazy_to_exact> To_exact;
};

// -------------------------------------------------------------------------------------------------
// The data of a quadrilateral moved to `a` and with the linear Taylor polynomial of `a`,
// L(x) = f_a + g_a . (x - a), subtracted: the points become a + (p - a) with a at the origin, the
// values f - L(p), the gradients g - g_a. The spline reproduces linear functions (in 3D: on each
// triangle's plane, whose in-plane gradient of L is the tangential part of g_a), and the energy
// only sees second derivatives and is invariant under translation, so every energy is unchanged.
// What changes is the size of the numbers: the Bezier coefficients no longer carry |f| and |g|, of
// which the energy sees only second differences, so interval widths shrink from the round-off of
// |f| to that of the quadrilateral's own curvature.
template <class Point> Point translated_to_origin(const Point& p, const Point& a) {
  return ORIGIN + (p - a);
}

template <class FT, class Vector, class Point>
void remove_linear_part(const Point& a, const Point& p, const FT& fa, const Vector& ga, FT& f,
                        Vector& g) {
  f = f - fa - ga * (p - a);
  g = g - ga;
}

template <class FT, class Vector, class Point, std::size_t M>
void remove_linear_part(const Point& a, const Point& p, const std::array<FT, M>& fa,
                        const std::array<Vector, M>& ga, std::array<FT, M>& f,
                        std::array<Vector, M>& g) {
  for (std::size_t i = 0; i < M; ++i)
    remove_linear_part(a, p, fa[i], ga[i], f[i], g[i]);
}

// -------------------------------------------------------------------------------------------------
// The double stage applies to input kernels whose FT is double (Epick, Simple_cartesian<double>):
// their coordinates are the exact input of the stage.
template <class K> constexpr bool has_double_stage = std::is_same<typename K::FT, double>::value;

template <class Point> constexpr int point_dimension() { return Point::Ambient_dimension::value; }

template <int D, class Point> std::array<double, D> double_coordinates(const Point& p) {
  std::array<double, D> r;
  for (int k = 0; k < D; ++k)
    r[k] = p.cartesian(k);
  return r;
}

template <int D, std::size_t M, class Point, class Value, class Gradient>
void fill_double_input(Double_swap_input<D, M>& in, int i, const Point& p, const Value& f,
                       const Gradient& g) {
  in.p[i] = double_coordinates<D>(p);
  if constexpr (std::is_same<Value, double>::value) {
    in.f[i][0] = f;
    in.g[i][0] = double_coordinates<D>(g);
  } else {
    for (std::size_t c = 0; c < M; ++c) {
      in.f[i][c] = f[c];
      in.g[i][c] = double_coordinates<D>(g[c]);
    }
  }
}

template <class Value> struct Number_of_components : std::integral_constant<std::size_t, 1> {};
template <class T, std::size_t M>
struct Number_of_components<std::array<T, M>> : std::integral_constant<std::size_t, M> {};

// Enclosure of E(old) - E(new) from the terms eta_i, S_i of any stage (E_i = eta_i / sqrt(S_i)),
// in interval arithmetic; call under Protect_FPU_rounding.
template <class FT>
Certified_swap_decrease decrease_enclosure(const std::array<FT, 4>& eta,
                                           const std::array<FT, 4>& squared_area) {
  typedef Interval_nt_advanced I;
  I e[4];
  for (int i = 0; i < 4; ++i) {
    const I s(CGAL::to_interval(squared_area[i]));
    e[i] = s.inf() > 0 ? I(CGAL::to_interval(eta[i])) / CGAL::sqrt(s) : I::largest();
  }
  const I d = (e[0] + e[1]) - (e[2] + e[3]);
  Certified_swap_decrease r;
  r.lower = d.inf();
  r.upper = d.sup();
  return r;
}

// -------------------------------------------------------------------------------------------------
// Three-stage evaluation as in CGAL::Filtered_predicate, plus the counters:
// 1. for kernels with FT = double and `WithDoubleStage`, the double stage
//    (Swap_energy_double_stage.h: plain double with a certified error bound);
// 2. the interval stage, on the data localized as above, and if it cannot decide
// 3. the exact stage, on the data as given (2 and 3 through filtered_decision()).
// `WithDoubleStage = false` keeps the previous interval-first path (benchmarks compare both).
template <class K, template <class> class Impl, bool WithDoubleStage = true>
class Filtered_swap_energy_predicate {
public:
  typedef Swap_energy_stages<K> Stages;
  typedef typename Stages::Approximate_kernel Approximate_kernel;
  typedef typename Stages::Exact_kernel Exact_kernel;
  typedef Impl<Approximate_kernel> Approximate_predicate;
  typedef Impl<Exact_kernel> Exact_predicate;
  typedef Comparison_result result_type;
  static constexpr bool with_double_stage = WithDoubleStage && has_double_stage<K>;

  Filtered_swap_energy_predicate() = default;
  explicit Filtered_swap_energy_predicate(Compare_swap_energy_statistics& shared)
      : shared_(&shared) {}

  std::size_t number_of_calls() const { return statistics().number_of_calls; }
  std::size_t number_of_filter_failures() const { return statistics().number_of_filter_failures; }
  std::size_t number_of_double_stage_decisions() const {
    return statistics().number_of_double_stage_decisions;
  }
  std::size_t number_of_interval_stage_decisions() const {
    return statistics().number_of_interval_stage_decisions;
  }
  const Compare_swap_energy_statistics& statistics() const { return shared_ ? *shared_ : own_; }
  void reset_statistics() const { counters() = Compare_swap_energy_statistics(); }
  /// Adds counts made elsewhere (by copies that evaluated in other threads).
  void add_statistics(const Compare_swap_energy_statistics& other) const { counters() += other; }

protected:
  // The comparison; if `decrease` is not null, also a certified enclosure of E(old) - E(new)
  // from the stage that decided.
  template <class Point, class Value, class Gradient>
  result_type evaluate(const Point& a, const Point& b, const Point& c, const Point& d,
                       const Value& fa, const Value& fb, const Value& fc, const Value& fd,
                       const Gradient& ga, const Gradient& gb, const Gradient& gc,
                       const Gradient& gd, Certified_swap_decrease* decrease = nullptr) const {
    Compare_swap_energy_statistics& stats = counters();
    ++stats.number_of_calls;
    if constexpr (with_double_stage) {
      constexpr int D = point_dimension<Point>();
      constexpr std::size_t M = Number_of_components<Value>::value;
      Double_swap_input<D, M> in;
      fill_double_input(in, 0, a, fa, ga);
      fill_double_input(in, 1, b, fb, gb);
      fill_double_input(in, 2, c, fc, gc);
      fill_double_input(in, 3, d, fd, gd);
      const Double_stage_result r = Swap_energy_double_stage<D>::evaluate(in);
      if (r.decided) {
        ++stats.number_of_double_stage_decisions;
        if (decrease) {
          decrease->lower = r.decrease_lower;
          decrease->upper = r.decrease_upper;
        }
        return r.comparison;
      }
    }
    const auto interval_stage = [&]() -> Uncertain<result_type> {
      const Localized_approximation<Point, Value, Gradient> x(a, b, c, d, fa, fb, fc, fd, ga, gb,
                                                              gc, gd);
      typedef typename Approximate_predicate::Spline_traits Traits;
      std::array<typename Traits::FT, 4> eta, squared_area;
      swap_energy_terms<Traits>(x.a, x.b, x.c, x.d, x.fa, x.fb, x.fc, x.fd, x.ga, x.gb, x.gc, x.gd,
                                eta, squared_area);
      const auto result =
          Approximate_predicate::compare_terms(x.a, x.b, x.c, x.d, eta, squared_area);
      if (is_certain(result)) {
        ++stats.number_of_interval_stage_decisions;
        if (decrease)
          *decrease = decrease_enclosure(eta, squared_area);
      }
      return result;
    };
    const auto exact_stage = [&] {
      const typename Stages::To_exact to_exact;
      const auto ea = to_exact(a), eb = to_exact(b), ec = to_exact(c), ed = to_exact(d);
      const auto efa = to_exact(fa), efb = to_exact(fb), efc = to_exact(fc), efd = to_exact(fd);
      const auto ega = to_exact(ga), egb = to_exact(gb), egc = to_exact(gc), egd = to_exact(gd);
      typedef typename Exact_predicate::Spline_traits Traits;
      std::array<typename Traits::FT, 4> eta, squared_area;
      swap_energy_terms<Traits>(ea, eb, ec, ed, efa, efb, efc, efd, ega, egb, egc, egd, eta,
                                squared_area);
      const result_type result = Exact_predicate::compare_terms(ea, eb, ec, ed, eta, squared_area);
      if (decrease) {
        Protect_FPU_rounding<true> protection;
        *decrease = decrease_enclosure(eta, squared_area);
      }
      return result;
    };
    return filtered_decision(interval_stage, exact_stage, &stats.number_of_filter_failures);
  }

private:
  // The data of the interval stage: converted to intervals and localized (see above).
  template <class Point, class Value, class Gradient> struct Localized_approximation {
    typedef typename Stages::To_approximate To_approximate;
    typedef std::decay_t<decltype(std::declval<To_approximate>()(std::declval<Point>()))> IPoint;
    typedef std::decay_t<decltype(std::declval<To_approximate>()(std::declval<Value>()))> IValue;
    typedef std::decay_t<decltype(std::declval<To_approximate>()(std::declval<Gradient>()))>
        IGradient;
    IPoint a, b, c, d;
    IValue fa, fb, fc, fd;
    IGradient ga, gb, gc, gd;

    Localized_approximation(const Point& pa, const Point& pb, const Point& pc, const Point& pd,
                            const Value& va, const Value& vb, const Value& vc, const Value& vd,
                            const Gradient& wa, const Gradient& wb, const Gradient& wc,
                            const Gradient& wd) {
      const To_approximate to_approximate;
      const IPoint ia = to_approximate(pa), ib = to_approximate(pb), ic = to_approximate(pc),
                   id = to_approximate(pd);
      const IValue ifa = to_approximate(va);
      const IGradient iga = to_approximate(wa);
      fb = to_approximate(vb);
      fc = to_approximate(vc);
      fd = to_approximate(vd);
      gb = to_approximate(wb);
      gc = to_approximate(wc);
      gd = to_approximate(wd);
      remove_linear_part(ia, ib, ifa, iga, fb, gb);
      remove_linear_part(ia, ic, ifa, iga, fc, gc);
      remove_linear_part(ia, id, ifa, iga, fd, gd);
      fa = ifa;
      ga = iga;
      remove_linear_part(ia, ia, ifa, iga, fa, ga);
      a = translated_to_origin(ia, ia);
      b = translated_to_origin(ib, ia);
      c = translated_to_origin(ic, ia);
      d = translated_to_origin(id, ia);
    }
  };

  Compare_swap_energy_statistics& counters() const { return shared_ ? *shared_ : own_; }

  mutable Compare_swap_energy_statistics own_;
  Compare_swap_energy_statistics* shared_ = nullptr;
};

} // namespace internal
} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_COMPARE_SWAP_ENERGY_IMPL_H
