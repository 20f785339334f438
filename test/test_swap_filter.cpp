// Tests of the double stage of the filtered swap-energy predicates (internal/
// Swap_energy_double_stage.h) and of the certified energy decrease of the flipper
// (Flip_statistics::certified_decrease_lower/upper).
//
// * The straight-line energy program (Clough_tocher_energy_numerator) equals the element's
//   energy exactly, with exact rationals (2D and 3D).
// * Randomized differential property: whenever the double stage decides, it agrees with the
//   exact decision, over random quadrilaterals and over near-ties built on purpose (exact ties
//   from quadratic data, perturbed by a few ulps), huge and tiny scales, needles, cancelling data
//   (a large linear part), far translations and non-convex quadrilaterals. The reference is the
//   previous path (interval stage, certified, then Exact_rational), and for a subset the exact
//   stage alone. DDT_SWAP_FILTER_CASES sets the number of cases (default 200000).
// * The certified decrease contains the exact decrease: per swap (exact rational energies) and over
//   a whole optimization (exact energies of the initial and final triangulations).
// * The filtered-decision pattern that every filtered criterion uses
// (internal/Filtered_decision.h).

#include <gtest/gtest.h>

#include "test_random.h"

#include <CGAL/Data_dependent_triangulation/Clough_tocher_interpolant_2.h>
#include <CGAL/Data_dependent_triangulation/Clough_tocher_spline_traits_2.h>
#include <CGAL/Data_dependent_triangulation/Clough_tocher_spline_traits_3.h>
#include <CGAL/Data_dependent_triangulation/Compare_swap_energy.h>
#include <CGAL/Data_dependent_triangulation/Delaunay_criterion_2.h>
#include <CGAL/Data_dependent_triangulation/Thin_plate_energy_criterion_2.h>
#include <CGAL/Data_dependent_triangulation/internal/Clough_tocher_energy_numerator.h>
#include <CGAL/Data_dependent_triangulation/internal/Filtered_decision.h>
#include <CGAL/Data_dependent_triangulation/internal/Swap_energy_double_stage.h>
#include <CGAL/Data_dependent_triangulation/optimize_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Triangulation_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace swap_filter_test {

namespace DDT = CGAL::Data_dependent_triangulation;
namespace DDTI = CGAL::Data_dependent_triangulation::internal;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Exact_rational Q;
typedef CGAL::Simple_cartesian<Q> SC_rational;
using CGAL::Comparison_result;
using CGAL::EQUAL;
using CGAL::LARGER;
using CGAL::SMALLER;

std::size_t number_of_cases() {
  const char* env = std::getenv("DDT_SWAP_FILTER_CASES");
  return env ? std::size_t(std::strtoull(env, nullptr, 10)) : std::size_t(200000);
}

// A quadrilateral a, b, c, d with scalar data, in doubles.
template <int D> struct Quad {
  std::array<std::array<double, D>, 4> p;
  std::array<double, 4> f;
  std::array<std::array<double, D>, 4> g;
};

template <int D> struct Types;
template <> struct Types<2> {
  typedef Epick::Point_2 Point;
  typedef Epick::Vector_2 Vector;
  typedef SC_rational::Point_2 EPoint;
  typedef SC_rational::Vector_2 EVector;
  typedef DDT::Compare_swap_energy_2<Epick, false> Reference;
  typedef DDT::Compare_swap_energy_2_impl<SC_rational> Exact;
  typedef DDT::Clough_tocher_spline_traits_2<SC_rational> Exact_traits;
  static Point point(const std::array<double, 2>& x) { return Point(x[0], x[1]); }
  static Vector vector(const std::array<double, 2>& x) { return Vector(x[0], x[1]); }
  static EPoint epoint(const std::array<double, 2>& x) { return EPoint(x[0], x[1]); }
  static EVector evector(const std::array<double, 2>& x) { return EVector(x[0], x[1]); }
  static bool degenerate(const Quad<2>& q, int i, int j, int k) {
    return Epick::Orientation_2()(point(q.p[i]), point(q.p[j]), point(q.p[k])) == CGAL::COLLINEAR;
  }
};
template <> struct Types<3> {
  typedef Epick::Point_3 Point;
  typedef Epick::Vector_3 Vector;
  typedef SC_rational::Point_3 EPoint;
  typedef SC_rational::Vector_3 EVector;
  typedef DDT::Compare_swap_energy_3<Epick, false> Reference;
  typedef DDT::Compare_swap_energy_3_impl<SC_rational> Exact;
  typedef DDT::Clough_tocher_spline_traits_3<SC_rational> Exact_traits;
  static Point point(const std::array<double, 3>& x) { return Point(x[0], x[1], x[2]); }
  static Vector vector(const std::array<double, 3>& x) { return Vector(x[0], x[1], x[2]); }
  static EPoint epoint(const std::array<double, 3>& x) { return EPoint(x[0], x[1], x[2]); }
  static EVector evector(const std::array<double, 3>& x) { return EVector(x[0], x[1], x[2]); }
  static bool degenerate(const Quad<3>& q, int i, int j, int k) {
    return Epick::Collinear_3()(point(q.p[i]), point(q.p[j]), point(q.p[k]));
  }
};

template <int D> bool has_degenerate_triangle(const Quad<D>& q) {
  return Types<D>::degenerate(q, 0, 1, 2) || Types<D>::degenerate(q, 1, 0, 3) ||
         Types<D>::degenerate(q, 0, 3, 2) || Types<D>::degenerate(q, 1, 2, 3);
}

template <int D> DDTI::Double_stage_result double_stage(const Quad<D>& q) {
  DDTI::Double_swap_input<D, 1> in;
  for (int i = 0; i < 4; ++i) {
    in.p[i] = q.p[i];
    in.f[i][0] = q.f[i];
    in.g[i][0] = q.g[i];
  }
  return DDTI::Swap_energy_double_stage<D>::evaluate(in);
}

template <int D> Comparison_result reference(const Quad<D>& q) {
  typedef Types<D> T;
  const typename T::Reference predicate;
  return predicate(T::point(q.p[0]), T::point(q.p[1]), T::point(q.p[2]), T::point(q.p[3]), q.f[0],
                   q.f[1], q.f[2], q.f[3], T::vector(q.g[0]), T::vector(q.g[1]), T::vector(q.g[2]),
                   T::vector(q.g[3]));
}

template <int D> Comparison_result exact(const Quad<D>& q) {
  typedef Types<D> T;
  return typename T::Exact()(T::epoint(q.p[0]), T::epoint(q.p[1]), T::epoint(q.p[2]),
                             T::epoint(q.p[3]), Q(q.f[0]), Q(q.f[1]), Q(q.f[2]), Q(q.f[3]),
                             T::evector(q.g[0]), T::evector(q.g[1]), T::evector(q.g[2]),
                             T::evector(q.g[3]));
}

// E(old pair) - E(new pair), exact (planar energies are rational).
Q exact_decrease(const Quad<2>& q) {
  typedef Types<2> T;
  const T::Exact_traits traits;
  auto energy = [&](int i, int j, int k) {
    const auto a = T::epoint(q.p[i]), b = T::epoint(q.p[j]), c = T::epoint(q.p[k]);
    return traits.compute_thin_plate_energy_object()(
        a, b, c,
        traits.construct_bezier_coefficients_object()(a, b, c, Q(q.f[i]), Q(q.f[j]), Q(q.f[k]),
                                                      T::evector(q.g[i]), T::evector(q.g[j]),
                                                      T::evector(q.g[k])));
  };
  return (energy(0, 1, 2) + energy(1, 0, 3)) - (energy(0, 3, 2) + energy(1, 2, 3));
}

// -------------------------------------------------------------------------------------------------
// Generators.
typedef Portable_rng Rng;

template <int D> std::array<double, D> random_vector(Rng& rng, double lo, double hi) {
  std::array<double, D> x;
  for (int k = 0; k < D; ++k)
    x[k] = rng.uniform(lo, hi);
  return x;
}

template <int D> Quad<D> random_quad(Rng& rng) {
  Quad<D> q;
  for (int i = 0; i < 4; ++i) {
    q.p[i] = random_vector<D>(rng, -1, 1);
    q.f[i] = rng.uniform(-1, 1);
    q.g[i] = random_vector<D>(rng, -1, 1);
  }
  return q;
}

// A convex planar quadrilateral a, b, c, d (diagonal a-b, c and d on either side), in 3D lifted
// to a plane z = alpha x + beta y with dyadic alpha, beta when D = 3.
template <int D> void convex_positions(Rng& rng, Quad<D>& q, int bits) {
  const double cx = rng.dyadic(-1, 1, bits), cy = rng.dyadic(-1, 1, bits);
  const double s = std::ldexp(1.0, -rng.integer(0, 3));
  // a and b on a horizontal line, c above, d below, all dyadic.
  const double xs[4] = {cx - s, cx + s, cx + rng.dyadic(-s / 2, s / 2, bits),
                        cx + rng.dyadic(-s / 2, s / 2, bits)};
  const double ys[4] = {cy, cy + rng.dyadic(-s / 4, s / 4, bits),
                        cy + s * (0.5 + rng.dyadic(0, 1, bits)),
                        cy - s * (0.5 + rng.dyadic(0, 1, bits))};
  const double alpha = rng.dyadic(-1, 1, 3), beta = rng.dyadic(-1, 1, 3);
  for (int i = 0; i < 4; ++i) {
    q.p[i][0] = xs[i];
    q.p[i][1] = ys[i];
    if constexpr (D == 3)
      q.p[i][2] = alpha * xs[i] + beta * ys[i];
  }
}

// Quadratic data with exact gradients on a convex quadrilateral: the element reproduces the
// quadratic, whose energy density is constant, and both pairs cover the same area: an exact tie.
// Dyadic positions and small integer coefficients keep every input exact. (In 3D: a quadratic of
// x and y on a plane; its tangential Hessian is constant too.)
template <int D> Quad<D> exact_tie(Rng& rng) {
  Quad<D> q;
  convex_positions(rng, q, 6);
  const double A = rng.integer(-4, 4), B = rng.integer(-4, 4), C = rng.integer(-4, 4),
               Dx = rng.integer(-4, 4), Ey = rng.integer(-4, 4);
  for (int i = 0; i < 4; ++i) {
    const double x = q.p[i][0], y = q.p[i][1];
    q.f[i] = A * x * x + B * x * y + C * y * y + Dx * x + Ey * y;
    q.g[i][0] = 2 * A * x + B * y + Dx;
    q.g[i][1] = B * x + 2 * C * y + Ey;
    if constexpr (D == 3)
      q.g[i][2] = 0;
  }
  return q;
}

// Moves one input by a few ulps.
template <int D> void perturb(Rng& rng, Quad<D>& q) {
  const int i = rng.integer(0, 3), what = rng.integer(0, 2), k = rng.integer(0, D - 1);
  double& x = what == 0 ? q.f[i] : (what == 1 ? q.g[i][k] : q.p[i][k]);
  const int steps = rng.integer(1, 4);
  const double towards = rng.integer(0, 1) ? HUGE_VAL : -HUGE_VAL;
  for (int s = 0; s < steps; ++s)
    x = std::nextafter(x, towards);
}

template <int D> void scale(Quad<D>& q, int position_exponent, int value_exponent) {
  for (int i = 0; i < 4; ++i) {
    for (int k = 0; k < D; ++k) {
      q.p[i][k] = std::ldexp(q.p[i][k], position_exponent);
      q.g[i][k] = std::ldexp(q.g[i][k], value_exponent - position_exponent);
    }
    q.f[i] = std::ldexp(q.f[i], value_exponent);
  }
}

// c and d very close to the line a-b: the old pair is made of needles.
template <int D> Quad<D> needle(Rng& rng) {
  Quad<D> q = random_quad<D>(rng);
  const double h = std::ldexp(1.0, -rng.integer(8, 40));
  const double t1 = rng.uniform(0.2, 0.8), t2 = rng.uniform(0.2, 0.8);
  for (int k = 0; k < D; ++k) {
    q.p[2][k] = q.p[0][k] + t1 * (q.p[1][k] - q.p[0][k]);
    q.p[3][k] = q.p[0][k] + t2 * (q.p[1][k] - q.p[0][k]);
  }
  q.p[2][1] += h;
  q.p[3][1] -= h;
  return q;
}

// A large linear part on top of small random data: the filter must see through the cancellation.
template <int D> Quad<D> cancelling(Rng& rng) {
  Quad<D> q = random_quad<D>(rng);
  const double big = std::ldexp(1.0, rng.integer(10, 40));
  const std::array<double, D> slope = random_vector<D>(rng, -big, big);
  const double offset = rng.uniform(-big, big);
  for (int i = 0; i < 4; ++i) {
    double l = offset;
    for (int k = 0; k < D; ++k) {
      l += slope[k] * q.p[i][k];
      q.g[i][k] += slope[k];
    }
    q.f[i] += l;
  }
  return q;
}

template <int D> Quad<D> far_translation(Rng& rng) {
  Quad<D> q = random_quad<D>(rng);
  const std::array<double, D> t = random_vector<D>(rng, -1e8, 1e8);
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < D; ++k)
      q.p[i][k] += t[k];
  return q;
}

// Random data from a cubic (smooth data, not ties) on a random convex quad.
template <int D> Quad<D> cubic_data(Rng& rng) {
  Quad<D> q;
  convex_positions(rng, q, 20);
  const std::array<double, 4> c = {
      {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)}};
  for (int i = 0; i < 4; ++i) {
    const double x = q.p[i][0], y = q.p[i][1];
    q.f[i] = c[0] * x * x * x + c[1] * x * x * y + c[2] * y * y + c[3] * x * y * y;
    q.g[i][0] = 3 * c[0] * x * x + 2 * c[1] * x * y + c[3] * y * y;
    q.g[i][1] = c[1] * x * x + 2 * c[2] * y + 2 * c[3] * x * y;
    if constexpr (D == 3)
      q.g[i][2] = 0;
  }
  return q;
}

enum Family { random_family, tie, near_tie, scaled, needles, cancel, translated, cubic, families };
const char* family_name(int f) {
  static const char* names[] = {"random", "exact tie",  "near tie",   "scaled",
                                "needle", "cancelling", "translated", "cubic"};
  return names[f];
}

// Ties are costly for the reference (its exact stage decides them): 1 case in 64 each.
int family_of(std::size_t i) {
  if (i % 64 == 0)
    return tie;
  if (i % 64 == 32)
    return near_tie;
  switch (i % 16) {
  case 0:
    return scaled;
  case 1:
    return needles;
  case 2:
  case 3:
    return scaled;
  case 4:
  case 5:
    return needles;
  case 6:
  case 7:
    return cancel;
  case 8:
  case 9:
    return translated;
  case 10:
  case 11:
    return cubic;
  default:
    return random_family;
  }
}

template <int D> Quad<D> make_case(Rng& rng, int family) {
  switch (family) {
  case tie:
    return exact_tie<D>(rng);
  case near_tie: {
    Quad<D> q = exact_tie<D>(rng);
    perturb(rng, q);
    return q;
  }
  case scaled: {
    Quad<D> q = rng.integer(0, 7) == 0 ? exact_tie<D>(rng) : random_quad<D>(rng);
    if (rng.integer(0, 1))
      perturb(rng, q);
    scale(q, rng.integer(-300, 300), rng.integer(-300, 300));
    return q;
  }
  case needles:
    return needle<D>(rng);
  case cancel:
    return cancelling<D>(rng);
  case translated:
    return far_translation<D>(rng);
  case cubic:
    return cubic_data<D>(rng);
  default:
    return random_quad<D>(rng);
  }
}

struct Tally {
  std::array<std::size_t, families> cases{}, decided{};
  std::size_t disagreements = 0;
};

template <int D> Tally differential(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  Tally t;
  for (std::size_t i = 0; i < n; ++i) {
    const int family = family_of(i);
    const Quad<D> q = make_case<D>(rng, family);
    if (has_degenerate_triangle(q))
      continue;
    ++t.cases[family];
    const DDTI::Double_stage_result r = double_stage(q);
    if (!r.decided)
      continue;
    ++t.decided[family];
    const Comparison_result expected = reference(q);
    if (r.comparison != expected) {
      ++t.disagreements;
      if (t.disagreements <= 5)
        ADD_FAILURE() << "case " << i << " (" << family_name(family) << "): double stage "
                      << int(r.comparison) << ", exact " << int(expected);
    }
  }
  return t;
}

void report(const char* what, const Tally& t) {
  std::size_t cases = 0, decided = 0;
  for (int f = 0; f < families; ++f) {
    std::printf("  %s %-10s: %8zu cases, double stage decided %8zu\n", what, family_name(f),
                t.cases[f], t.decided[f]);
    cases += t.cases[f];
    decided += t.decided[f];
  }
  std::printf("  %s total     : %8zu cases, double stage decided %8zu, disagreements %zu\n", what,
              cases, decided, t.disagreements);
}

// -------------------------------------------------------------------------------------------------

TEST(SwapFilter, EnergyNumeratorEqualsTheElementExactly) {
  Rng rng(5);
  for (int n = 0; n < 40; ++n) {
    // 2D and 3D triangles with dyadic data: every input exact.
    std::array<std::array<Q, 3>, 3> p3;
    std::array<Q, 3> f;
    std::array<std::array<Q, 3>, 3> g3;
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) {
        p3[i][k] = Q(rng.dyadic(-1, 1, 10));
        g3[i][k] = Q(rng.dyadic(-1, 1, 10));
      }
      f[i] = Q(rng.dyadic(-1, 1, 10));
    }
    {
      typedef DDTI::Clough_tocher_energy_numerator<Q, 2> N;
      std::array<N::Vector, 3> E, g;
      for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        E[i] = {{p3[j][0] - p3[i][0], p3[j][1] - p3[i][1]}};
        g[i] = {{g3[i][0], g3[i][1]}};
      }
      const Q w = N::w(E, N::geometry(E), f, g);
      const Q nn = N::squared_normal(E);
      const DDT::Clough_tocher_spline_traits_2<SC_rational> traits;
      SC_rational::Point_2 P[3];
      SC_rational::Vector_2 G[3];
      for (int i = 0; i < 3; ++i) {
        P[i] = SC_rational::Point_2(p3[i][0], p3[i][1]);
        G[i] = SC_rational::Vector_2(g3[i][0], g3[i][1]);
      }
      if (nn == 0)
        continue;
      const auto t = traits.compute_thin_plate_energy_terms_object()(
          P[0], P[1], P[2],
          traits.construct_bezier_coefficients_object()(P[0], P[1], P[2], f[0], f[1], f[2], G[0],
                                                        G[1], G[2]));
      EXPECT_EQ(Q(81) * w / Q(2), t.energy_times_area * nn);
      EXPECT_EQ(nn, Q(4) * t.squared_area);
    }
    {
      typedef DDTI::Clough_tocher_energy_numerator<Q, 3> N;
      std::array<N::Vector, 3> E;
      for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        E[i] = {{p3[j][0] - p3[i][0], p3[j][1] - p3[i][1], p3[j][2] - p3[i][2]}};
      }
      const Q w = N::w(E, N::geometry(E), f, g3);
      const Q nn = N::squared_normal(E);
      const DDT::Clough_tocher_spline_traits_3<SC_rational> traits;
      SC_rational::Point_3 P[3];
      SC_rational::Vector_3 G[3];
      for (int i = 0; i < 3; ++i) {
        P[i] = SC_rational::Point_3(p3[i][0], p3[i][1], p3[i][2]);
        G[i] = SC_rational::Vector_3(g3[i][0], g3[i][1], g3[i][2]);
      }
      const auto t = traits.compute_thin_plate_energy_terms_object()(
          P[0], P[1], P[2],
          traits.construct_bezier_coefficients_object()(P[0], P[1], P[2], f[0], f[1], f[2], G[0],
                                                        G[1], G[2]));
      EXPECT_EQ(Q(81) * w / Q(2), t.energy_times_area * nn);
      EXPECT_EQ(nn, Q(4) * t.squared_area);
    }
  }
}

TEST(SwapFilter, DoubleStageAgreesWithExactOnRandomAndAdversarialQuadrilaterals2) {
  const std::size_t n = number_of_cases();
  const Tally t = differential<2>(n, 20261218);
  report("2D", t);
  EXPECT_EQ(t.disagreements, 0u);
  // The stage must be useful where it should be. It decides an exact tie only as EQUAL, from a
  // zero-width enclosure: when the quadratic is linear (all energies zero), about 1 tie in 729.
  EXPECT_GT(t.decided[random_family], t.cases[random_family] * 99 / 100);
  EXPECT_LT(t.decided[tie], t.cases[tie] / 100 + 2);
}

TEST(SwapFilter, DoubleStageAgreesWithExactOnRandomAndAdversarialQuadrilaterals3) {
  const std::size_t n = number_of_cases() / 4;
  const Tally t = differential<3>(n, 20261219);
  report("3D", t);
  EXPECT_EQ(t.disagreements, 0u);
  EXPECT_GT(t.decided[random_family], t.cases[random_family] * 99 / 100);
  EXPECT_LT(t.decided[tie], t.cases[tie] / 100 + 2);
}

// The reference above is the certified interval-then-exact path; here the exact stage alone, on
// the cases that the interval stage finds hardest plus random ones, and the decrease enclosure
// against the exact rational decrease.
TEST(SwapFilter, DoubleStageAgreesWithExactStageAndEnclosesTheExactDecrease) {
  Rng rng(77);
  std::size_t decided = 0;
  for (int i = 0; i < 300; ++i) {
    const int family = i % 3 == 0 ? near_tie : (i % 3 == 1 ? cancel : random_family);
    const Quad<2> q = make_case<2>(rng, family);
    if (has_degenerate_triangle(q))
      continue;
    const DDTI::Double_stage_result r = double_stage(q);
    if (!r.decided)
      continue;
    ++decided;
    ASSERT_EQ(r.comparison, exact(q)) << "case " << i << " (" << family_name(family) << ")";
    const Q d = exact_decrease(q);
    EXPECT_LE(Q(r.decrease_lower), d) << "case " << i;
    EXPECT_GE(Q(r.decrease_upper), d) << "case " << i;
  }
  EXPECT_GT(decided, 90u); // the random third at least
}

TEST(SwapFilter, NonFiniteAndSubnormalInputFallThrough) {
  Rng rng(3);
  Quad<2> q = random_quad<2>(rng);
  ASSERT_TRUE(double_stage(q).decided);
  Quad<2> r = q;
  r.f[2] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(double_stage(r).decided);
  r = q;
  r.g[1][0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(double_stage(r).decided);
  // Subnormal data: the flags report the denormal operand.
  r = q;
  scale(r, 0, -1060);
  EXPECT_FALSE(double_stage(r).decided);
  // Products that overflow.
  r = q;
  scale(r, 0, 900);
  EXPECT_FALSE(double_stage(r).decided);
  // The caller's floating-point flags are left as they were.
  std::feclearexcept(FE_ALL_EXCEPT);
  volatile double tiny = 1e-300;
  volatile double underflow = tiny * tiny;
  (void)underflow;
  ASSERT_TRUE(std::fetestexcept(FE_UNDERFLOW));
  double_stage(q);
  EXPECT_TRUE(std::fetestexcept(FE_UNDERFLOW));
  std::feclearexcept(FE_ALL_EXCEPT);
  double_stage(q);
  EXPECT_FALSE(std::fetestexcept(FE_UNDERFLOW | FE_OVERFLOW | FE_INVALID));
}

TEST(SwapFilter, PredicateCountsTheStages) {
  Rng rng(9);
  DDT::Compare_swap_energy_2<Epick> predicate;
  typedef Types<2> T;
  int calls = 0;
  for (int i = 0; i < 200; ++i) {
    const Quad<2> q = make_case<2>(rng, i % 2 ? tie : random_family);
    if (has_degenerate_triangle(q))
      continue;
    ++calls;
    predicate(T::point(q.p[0]), T::point(q.p[1]), T::point(q.p[2]), T::point(q.p[3]), q.f[0],
              q.f[1], q.f[2], q.f[3], T::vector(q.g[0]), T::vector(q.g[1]), T::vector(q.g[2]),
              T::vector(q.g[3]));
  }
  EXPECT_EQ(predicate.number_of_calls(), std::size_t(calls));
  EXPECT_EQ(predicate.number_of_double_stage_decisions() +
                predicate.number_of_interval_stage_decisions() +
                predicate.number_of_filter_failures(),
            std::size_t(calls));
  EXPECT_GT(predicate.number_of_double_stage_decisions(), std::size_t(calls) / 3);
  EXPECT_GT(predicate.number_of_filter_failures(), std::size_t(calls) / 3); // the ties
}

// -------------------------------------------------------------------------------------------------
// The certified total decrease of a real optimization.
typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, Epick> Vb;
typedef CGAL::Triangulation_data_structure_2<Vb> Tds;
typedef CGAL::Triangulation_2<Epick, Tds> Triangulation;
typedef CGAL::Delaunay_triangulation_2<Epick, Tds> Delaunay;

double franke(double x, double y) {
  return 0.75 * std::exp(-(std::pow(9 * x - 2, 2) + std::pow(9 * y - 2, 2)) / 4) +
         0.75 * std::exp(-std::pow(9 * x + 1, 2) / 49 - (9 * y + 1) / 10) +
         0.5 * std::exp(-(std::pow(9 * x - 7, 2) + std::pow(9 * y - 3, 2)) / 4) -
         0.2 * std::exp(-std::pow(9 * x - 4, 2) - std::pow(9 * y - 7, 2));
}

Q exact_total_energy(const Triangulation& t, const std::vector<double>& f,
                     const std::vector<std::array<double, 2>>& g) {
  const DDT::Clough_tocher_spline_traits_2<SC_rational> traits;
  Q total = 0;
  for (auto face = t.finite_faces_begin(); face != t.finite_faces_end(); ++face) {
    SC_rational::Point_2 P[3];
    Q F[3];
    SC_rational::Vector_2 G[3];
    for (int i = 0; i < 3; ++i) {
      const auto v = face->vertex(i);
      P[i] = SC_rational::Point_2(v->point().x(), v->point().y());
      F[i] = Q(f[v->info()]);
      G[i] = SC_rational::Vector_2(g[v->info()][0], g[v->info()][1]);
    }
    total += traits.compute_thin_plate_energy_object()(
        P[0], P[1], P[2],
        traits.construct_bezier_coefficients_object()(P[0], P[1], P[2], F[0], F[1], F[2], G[0],
                                                      G[1], G[2]));
  }
  return total;
}

TEST(SwapFilter, CertifiedDecreaseOfAnOptimizationContainsTheExactDecrease) {
  Rng rng(2026);
  const std::size_t n = 300;
  std::vector<std::pair<Epick::Point_2, std::size_t>> sites;
  std::vector<double> f(n);
  std::vector<std::array<double, 2>> g(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = rng.uniform(0, 1), y = rng.uniform(0, 1);
    sites.emplace_back(Epick::Point_2(x, y), i);
    f[i] = franke(x, y);
    // A rough gradient (central differences): any data will do, the energy is of these data.
    const double h = 1e-3;
    g[i] = {{(franke(x + h, y) - franke(x - h, y)) / (2 * h),
             (franke(x, y + h) - franke(x, y - h)) / (2 * h)}};
  }
  const Delaunay dt(sites.begin(), sites.end());
  Triangulation t(dt);
  const Q before = exact_total_energy(t, f, g);
  typedef Triangulation::Vertex_handle Vh;
  auto values = boost::make_function_property_map<Vh>([&](Vh v) { return f[v->info()]; });
  auto gradients = boost::make_function_property_map<Vh>(
      [&](Vh v) { return Epick::Vector_2(g[v->info()][0], g[v->info()][1]); });
  auto criterion = DDT::make_thin_plate_energy_criterion_2<Epick>(values, gradients);
  const DDT::Flip_statistics stats = DDT::optimize_triangulation_2(t, criterion);
  ASSERT_GT(stats.number_of_swaps, 20u);
  const Q after = exact_total_energy(t, f, g);
  const Q decrease = before - after;
  ASSERT_TRUE(std::isfinite(stats.certified_decrease_lower));
  ASSERT_TRUE(std::isfinite(stats.certified_decrease_upper));
  EXPECT_LE(Q(stats.certified_decrease_lower), decrease);
  EXPECT_GE(Q(stats.certified_decrease_upper), decrease);
  // And the enclosure of the cost after, from an enclosure of the cost before.
  const auto b = CGAL::to_interval(before);
  double lo, hi;
  ASSERT_TRUE(stats.certified_cost_after(b.first, b.second, lo, hi));
  EXPECT_LE(Q(lo), after);
  EXPECT_GE(Q(hi), after);
}

// -------------------------------------------------------------------------------------------------
// optimize_triangulation_2 with Parallel_tag: the first evaluation of every edge on all cores must
// give the sequential run bit for bit (triangles, statistics, the criterion's counters), also when
// the triangulation was built in another order.

typedef std::vector<std::array<std::size_t, 3>> Triangle_set;
Triangle_set triangles_of(const Triangulation& t) {
  Triangle_set r;
  for (auto face = t.finite_faces_begin(); face != t.finite_faces_end(); ++face) {
    std::array<std::size_t, 3> v = {
        {face->vertex(0)->info(), face->vertex(1)->info(), face->vertex(2)->info()}};
    std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());
    r.push_back(v);
  }
  std::sort(r.begin(), r.end());
  return r;
}

bool same_bits(double x, double y) { return std::memcmp(&x, &y, sizeof(double)) == 0; }

void expect_same_statistics(const DDT::Flip_statistics& x, const DDT::Flip_statistics& y) {
  EXPECT_EQ(x.number_of_swaps, y.number_of_swaps);
  EXPECT_EQ(x.number_of_evaluations, y.number_of_evaluations);
  EXPECT_EQ(x.number_of_invalid_candidates, y.number_of_invalid_candidates);
  EXPECT_EQ(x.number_of_filter_failures, y.number_of_filter_failures);
  EXPECT_TRUE(same_bits(x.approximate_decrease, y.approximate_decrease));
  EXPECT_TRUE(same_bits(x.certified_decrease_lower, y.certified_decrease_lower));
  EXPECT_TRUE(same_bits(x.certified_decrease_upper, y.certified_decrease_upper));
}

// Sites: random (`grid` = false) or a square grid (cocircular in fours), with
// quadratic data and exact gradients (exact energy ties, decided by the exact stage).
struct Planar_data {
  std::vector<std::pair<Epick::Point_2, std::size_t>> sites;
  std::vector<double> f;
  std::vector<std::array<double, 2>> g;
};

Planar_data planar_data(std::size_t n, bool grid, std::uint64_t seed) {
  Rng rng(seed);
  Planar_data d;
  const std::size_t side = std::size_t(std::sqrt(double(n)));
  for (std::size_t i = 0; i < n; ++i) {
    double x, y;
    if (grid) {
      x = double(i % side) / 64;
      y = double(i / side) / 64;
      d.f.push_back(x * x - 2 * x * y + 3 * y * y);
      d.g.push_back({{2 * x - 2 * y, -2 * x + 6 * y}});
    } else {
      x = rng.uniform(0, 1);
      y = rng.uniform(0, 1);
      d.f.push_back(franke(x, y));
      const double h = 1e-3;
      d.g.push_back({{(franke(x + h, y) - franke(x - h, y)) / (2 * h),
                      (franke(x, y + h) - franke(x, y - h)) / (2 * h)}});
    }
    d.sites.emplace_back(Epick::Point_2(x, y), i);
  }
  return d;
}

template <class C> std::size_t criterion_comparisons(const C& c) {
  return c.number_of_comparisons() * 1000003 + c.number_of_double_stage_decisions() * 1009 +
         c.number_of_interval_stage_decisions() * 7 + c.number_of_filter_failures();
}
std::size_t criterion_comparisons(const DDT::Delaunay_criterion_2<Epick>&) { return 0; }

template <class Tag, class MakeCriterion>
std::pair<Triangle_set, DDT::Flip_statistics>
optimized(const Planar_data& d, const MakeCriterion& make_criterion, std::size_t& comparisons,
          bool reversed_insertion = false) {
  // Reversed: another history, hence storage, of the same triangulation.
  const Delaunay dt = reversed_insertion ? Delaunay(d.sites.rbegin(), d.sites.rend())
                                         : Delaunay(d.sites.begin(), d.sites.end());
  Triangulation t(dt);
  auto criterion = make_criterion(d);
  const DDT::Flip_statistics stats = DDT::optimize_triangulation_2<Tag>(t, criterion);
  comparisons = criterion_comparisons(criterion);
  return {triangles_of(t), stats};
}

auto make_energy_criterion = [](const Planar_data& d) {
  typedef Triangulation::Vertex_handle Vh;
  auto values = boost::make_function_property_map<Vh>([&d](Vh v) { return d.f[v->info()]; });
  auto gradients = boost::make_function_property_map<Vh>(
      [&d](Vh v) { return Epick::Vector_2(d.g[v->info()][0], d.g[v->info()][1]); });
  return DDT::make_thin_plate_energy_criterion_2<Epick>(values, gradients);
};

TEST(SwapFilter, ParallelFirstPassIsTheSequentialRunBitForBit) {
  // 24000 random sites have about 72000 edges: two blocks of the first pass (2^16 edges each).
  for (const bool grid : {false, true}) {
    SCOPED_TRACE(grid ? "grid" : "random");
    const Planar_data d = planar_data(grid ? 2500 : 24000, grid, 17);
    std::size_t sequential_counts = 0, parallel_counts = 0;
    const auto sequential =
        optimized<CGAL::Sequential_tag>(d, make_energy_criterion, sequential_counts);
    const auto parallel =
        optimized<CGAL::Parallel_if_available_tag>(d, make_energy_criterion, parallel_counts, true);
    if (grid) { // exact ties never swap
      EXPECT_EQ(sequential.second.number_of_swaps, 0u);
    } else {
      EXPECT_GT(sequential.second.number_of_swaps, 2000u);
    }
    EXPECT_EQ(sequential.first, parallel.first) << (grid ? "grid" : "random");
    expect_same_statistics(sequential.second, parallel.second);
    EXPECT_EQ(sequential_counts, parallel_counts);
    if (grid) { // the ties reach the exact stage, in the copies of the criterion too
      EXPECT_GT(sequential.second.number_of_filter_failures, 500u);
    }
  }
  // The Delaunay criterion (stateless) from a non-Delaunay start: the parallel pass too.
  const Planar_data d = planar_data(12000, false, 5);
  std::size_t unused = 0;
  const auto energy = optimized<CGAL::Sequential_tag>(d, make_energy_criterion, unused);
  auto delaunay_from_energy = [&](auto tag) {
    Triangulation t;
    {
      const Delaunay dt(d.sites.begin(), d.sites.end());
      t = Triangulation(dt);
    }
    auto criterion = make_energy_criterion(d);
    DDT::optimize_triangulation_2(t, criterion);
    DDT::Delaunay_criterion_2<Epick> delaunay;
    const DDT::Flip_statistics s = DDT::optimize_triangulation_2<decltype(tag)>(t, delaunay);
    return std::make_pair(triangles_of(t), s);
  };
  SCOPED_TRACE("Delaunay criterion");
  const auto back_sequential = delaunay_from_energy(CGAL::Sequential_tag());
  const auto back_parallel = delaunay_from_energy(CGAL::Parallel_if_available_tag());
  EXPECT_GT(back_sequential.second.number_of_swaps, 500u);
  EXPECT_EQ(back_sequential.first, back_parallel.first);
  expect_same_statistics(back_sequential.second, back_parallel.second);
  const Delaunay dt(d.sites.begin(), d.sites.end());
  EXPECT_EQ(back_sequential.first, triangles_of(Triangulation(dt)));
  EXPECT_NE(energy.first, back_sequential.first);
}

// The interpolant's certified enclosure of the energy contains the exact energy (rational sum),
// is as narrow as promised and has thin_plate_energy() as its midpoint; after an optimization,
// the enclosure updated by the certified decrease contains the exact energy after.
TEST(SwapFilter, EnergyEnclosureCertifiesTheEnergyBeforeAndAfter) {
  const Planar_data d = planar_data(400, false, 23);
  const Delaunay dt(d.sites.begin(), d.sites.end());
  Triangulation t(dt);
  typedef Triangulation::Vertex_handle Vh;
  auto values = boost::make_function_property_map<Vh>([&d](Vh v) { return d.f[v->info()]; });
  auto gradients = boost::make_function_property_map<Vh>(
      [&d](Vh v) { return Epick::Vector_2(d.g[v->info()][0], d.g[v->info()][1]); });
  auto enclosure = [&]() {
    const DDT::Clough_tocher_interpolant_2<Triangulation, decltype(values), decltype(gradients)>
        spline(t, values, gradients);
    const CGAL::Interval_nt<> e = spline.thin_plate_energy_enclosure();
    const double mid = spline.thin_plate_energy<CGAL::Parallel_if_available_tag>();
    EXPECT_TRUE(same_bits(mid, e.inf() + (e.sup() - e.inf()) / 2));
    EXPECT_LE(e.sup() - e.inf(), 1e-10 * e.inf());
    return e;
  };
  const CGAL::Interval_nt<> before = enclosure();
  const Q exact_before = exact_total_energy(t, d.f, d.g);
  EXPECT_LE(Q(before.inf()), exact_before);
  EXPECT_GE(Q(before.sup()), exact_before);
  auto criterion = make_energy_criterion(d);
  const DDT::Flip_statistics stats =
      DDT::optimize_triangulation_2<CGAL::Parallel_if_available_tag>(t, criterion);
  ASSERT_GT(stats.number_of_swaps, 20u);
  double lo, hi;
  ASSERT_TRUE(stats.certified_cost_after(before.inf(), before.sup(), lo, hi));
  const Q exact_after = exact_total_energy(t, d.f, d.g);
  EXPECT_LE(Q(lo), exact_after);
  EXPECT_GE(Q(hi), exact_after);
  const CGAL::Interval_nt<> after = enclosure();
  EXPECT_LE(Q(after.inf()), exact_after);
  EXPECT_GE(Q(after.sup()), exact_after);
}

} // namespace swap_filter_test

// The one filtered-decision pattern (internal/Filtered_decision.h): a certain approximate answer
// is returned without the exact stage; an uncertain one, or an uncertain comparison thrown inside
// the stage, goes to the exact stage and is counted; the approximate stage runs rounding upward and
// the caller's rounding mode is restored.
TEST(FilteredDecision, ExactStageOnlyWhenTheApproximateStageCannotDecide) {
  using CGAL::Data_dependent_triangulation::internal::filtered_decision;
  typedef CGAL::Interval_nt_advanced I;
  std::size_t failures = 0, exact_calls = 0;
  int rounding_inside = -1;
  const auto exact = [&] {
    ++exact_calls;
    EXPECT_EQ(CGAL::FPU_get_cw(), CGAL_FE_TONEAREST);
    return CGAL::LARGER;
  };

  const auto certain = [&] {
    rounding_inside = CGAL::FPU_get_cw();
    return CGAL::compare(I(0, 1), I(2, 3)); // SMALLER, certainly
  };
  EXPECT_EQ(filtered_decision(certain, exact, &failures), CGAL::SMALLER);
  EXPECT_EQ(rounding_inside, CGAL_FE_UPWARD);
  EXPECT_EQ(CGAL::FPU_get_cw(), CGAL_FE_TONEAREST);
  EXPECT_EQ(exact_calls, 0u);
  EXPECT_EQ(failures, 0u);

  const auto uncertain = [] { return CGAL::compare(I(0, 1), I(0.5, 2)); };
  EXPECT_EQ(filtered_decision(uncertain, exact, &failures), CGAL::LARGER);
  EXPECT_EQ(exact_calls, 1u);
  EXPECT_EQ(failures, 1u);

  const auto throwing = [] { // an uncertain comparison converted to bool throws
    const bool below = I(0, 1) < I(0.5, 2);
    return below ? CGAL::SMALLER : CGAL::EQUAL;
  };
  EXPECT_EQ(filtered_decision(throwing, exact, &failures), CGAL::LARGER);
  EXPECT_EQ(exact_calls, 2u);
  EXPECT_EQ(failures, 2u);
  EXPECT_EQ(CGAL::FPU_get_cw(), CGAL_FE_TONEAREST);

  // A plain answer is certain; no counter is required.
  EXPECT_EQ(filtered_decision([] { return CGAL::EQUAL; }, exact), CGAL::EQUAL);
  EXPECT_EQ(filtered_decision(uncertain, exact), CGAL::LARGER);
  EXPECT_EQ(exact_calls, 3u);
  EXPECT_EQ(failures, 2u);
}
