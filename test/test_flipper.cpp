// Tests of the edge-swap flippers (Algorithms 1 and 2 of Sharma and Sha (2006), Section 4):
// optimize_triangulation_2 (Algorithm 1 on a Triangulation_2), insert_with_swap_legalization_2
// (Algorithm 2) and optimize_triangle_mesh (Algorithm 1 on a FaceGraph), with the thin-plate energy
// and Delaunay criteria.
//
// Independent references:
// * the total thin-plate energy of a triangulation, summed face by face with the spline traits
//   (certified intervals, exact rationals when they overlap), not through the swap predicate;
// * CGAL's Delaunay_triangulation_2 for the Delaunay criterion;
// * brute force over the two triangulations of a convex quadrilateral.

#include <gtest/gtest.h>

#include "test_random.h"

#include <CGAL/Data_dependent_triangulation/Clough_tocher_interpolant_3.h>
#include <CGAL/Data_dependent_triangulation/Clough_tocher_spline_traits_2.h>
#include <CGAL/Constrained_triangulation_2.h>
#include <CGAL/Data_dependent_triangulation/Delaunay_criterion_2.h>
#include <CGAL/Data_dependent_triangulation/Thin_plate_energy_criterion_2.h>
#include <CGAL/Data_dependent_triangulation/Thin_plate_energy_criterion_3.h>
#include <CGAL/Data_dependent_triangulation/optimize_with_reestimation.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Projection_traits_xy_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Data_dependent_triangulation/insert_with_swap_legalization_2.h>
#include <CGAL/Data_dependent_triangulation/optimize_triangle_mesh.h>
#include <CGAL/Data_dependent_triangulation/optimize_triangulation_2.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace flipper_test {

namespace DDT = CGAL::Data_dependent_triangulation;
typedef CGAL::Simple_cartesian<double> SC;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Exact_predicates_exact_constructions_kernel Epeck;
typedef CGAL::Simple_cartesian<CGAL::Exact_rational> SC_rational;

// Sites with values and gradients in doubles; the triangulations store the site index as info.
struct Planar_data {
  std::vector<std::array<double, 2>> points;
  std::vector<double> f;
  std::vector<std::array<double, 2>> g;
};

typedef std::set<std::array<std::size_t, 3>> Triangle_set;

template <class K> struct Planar_types {
  typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K> Vb;
  typedef CGAL::Triangulation_data_structure_2<Vb> Tds;
  typedef CGAL::Triangulation_2<K, Tds> Triangulation;
  typedef CGAL::Delaunay_triangulation_2<K, Tds> Delaunay;
  typedef typename Triangulation::Vertex_handle Vertex_handle;
  typedef typename K::Point_2 Point;
  typedef typename K::Vector_2 Vector;

  static std::vector<std::pair<Point, std::size_t>> sites(const Planar_data& d) {
    std::vector<std::pair<Point, std::size_t>> s;
    for (std::size_t i = 0; i < d.points.size(); ++i)
      s.emplace_back(Point(d.points[i][0], d.points[i][1]), i);
    return s;
  }
  static Triangulation delaunay(const Planar_data& d) {
    const auto s = sites(d);
    Delaunay dt(s.begin(), s.end());
    return Triangulation(dt);
  }
  // A triangulation that is in general far from Delaunay: plain insertion (no flips) in the
  // given order.
  static Triangulation plain(const Planar_data& d) {
    Triangulation t;
    for (const auto& [p, i] : sites(d))
      t.insert(p)->info() = i;
    return t;
  }
  static auto value_map(const Planar_data& d) {
    return boost::make_function_property_map<Vertex_handle>(
        [&d](Vertex_handle v) { return typename K::FT(d.f[v->info()]); });
  }
  static auto gradient_map(const Planar_data& d) {
    return boost::make_function_property_map<Vertex_handle>(
        [&d](Vertex_handle v) { return Vector(d.g[v->info()][0], d.g[v->info()][1]); });
  }
  static auto energy_criterion(const Planar_data& d) {
    return DDT::make_thin_plate_energy_criterion_2<K>(value_map(d), gradient_map(d));
  }
};

template <class Triangulation> Triangle_set triangles(const Triangulation& t) {
  Triangle_set s;
  for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f) {
    std::array<std::size_t, 3> v = {f->vertex(0)->info(), f->vertex(1)->info(),
                                    f->vertex(2)->info()};
    std::sort(v.begin(), v.end());
    s.insert(v);
  }
  return s;
}

// The total energy, face by face, with the spline traits on kernel K (an interval or an exact
// rational kernel).
template <class K> typename K::FT total_energy(const Planar_data& d, const Triangle_set& tris) {
  typedef CGAL::Data_dependent_triangulation::Clough_tocher_spline_traits_2<K> Traits;
  const Traits traits;
  typename K::FT total = 0;
  for (const auto& t : tris) {
    std::array<typename K::Point_2, 3> p;
    std::array<typename K::FT, 3> f;
    std::array<typename K::Vector_2, 3> g;
    for (int k = 0; k < 3; ++k) {
      p[k] = typename K::Point_2(d.points[t[k]][0], d.points[t[k]][1]);
      f[k] = d.f[t[k]];
      g[k] = typename K::Vector_2(d.g[t[k]][0], d.g[t[k]][1]);
    }
    const auto c = traits.construct_bezier_coefficients_object()(p[0], p[1], p[2], f[0], f[1], f[2],
                                                                 g[0], g[1], g[2]);
    total += traits.compute_thin_plate_energy_object()(p[0], p[1], p[2], c);
  }
  return total;
}

// compare(E(first), E(second)) for two triangulations of the same data, decided exactly: with
// certified intervals, and exact rationals when they overlap (ties).
CGAL::Comparison_result compare_energies(const Planar_data& d, const Triangle_set& first_set,
                                         const Triangle_set& second_set) {
  // The triangles common to both cancel (and large common terms would only widen the intervals).
  Triangle_set first, second;
  std::set_difference(first_set.begin(), first_set.end(), second_set.begin(), second_set.end(),
                      std::inserter(first, first.begin()));
  std::set_difference(second_set.begin(), second_set.end(), first_set.begin(), first_set.end(),
                      std::inserter(second, second.begin()));
  typedef CGAL::Simple_cartesian<CGAL::Interval_nt_advanced> SC_interval;
  {
    CGAL::Protect_FPU_rounding<true> protection;
    try {
      const auto r =
          CGAL::compare(total_energy<SC_interval>(d, first), total_energy<SC_interval>(d, second));
      if (CGAL::is_certain(r))
        return CGAL::get_certain(r);
    } catch (CGAL::Uncertain_conversion_exception&) {
    }
  }
  return CGAL::compare(total_energy<SC_rational>(d, first), total_energy<SC_rational>(d, second));
}

// Structural validity after an optimization: CGAL's own check, the vertex set, the number of
// faces (2n - h - 2, Euler) and no finite face that is not strictly counter-clockwise (exactly).
template <class Triangulation>
void expect_valid(const Triangulation& t, std::size_t number_of_points) {
  EXPECT_TRUE(t.is_valid());
  EXPECT_EQ(t.number_of_vertices(), number_of_points);
  std::size_t hull = 0;
  auto c = t.incident_vertices(t.infinite_vertex()), done = c;
  do
    ++hull;
  while (++c != done);
  EXPECT_EQ(t.number_of_faces(), 2 * number_of_points - hull - 2);
  for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f) {
    const auto& p = f->vertex(0)->point();
    const auto& q = f->vertex(1)->point();
    const auto& r = f->vertex(2)->point();
    EXPECT_EQ(
        Epick::Orientation_2()(Epick::Point_2(CGAL::to_double(p.x()), CGAL::to_double(p.y())),
                               Epick::Point_2(CGAL::to_double(q.x()), CGAL::to_double(q.y())),
                               Epick::Point_2(CGAL::to_double(r.x()), CGAL::to_double(r.y()))),
        CGAL::LEFT_TURN);
  }
}

// Franke-like smooth data with its exact gradient.
// The function is that of the local coordinates (p - offset) / scale, so that moving and scaling
// the sites keeps the data as rich (the gradient scales by 1 / scale).
void smooth_data(Planar_data& d, double scale = 1, double offset = 0) {
  d.f.clear();
  d.g.clear();
  for (const auto& p : d.points) {
    const double x = (p[0] - offset) / scale, y = (p[1] - offset) / scale;
    const double t = std::tanh(9 * (y - x)), s = 9 * (1 - t * t);
    d.f.push_back(t + 0.5 * x * x);
    d.g.push_back({{(-s + x) / scale, s / scale}});
  }
}

// A quadratic: the Clough-Tocher spline reproduces it, so every triangulation of the same points
// has the same energy (the integrand is constant): all swaps are exact ties.
void quadratic_data(Planar_data& d) {
  d.f.clear();
  d.g.clear();
  for (const auto& p : d.points) {
    const double x = p[0], y = p[1];
    d.f.push_back(x * x + x * y - y * y);
    d.g.push_back({{2 * x + y, x - 2 * y}});
  }
}

Planar_data random_points(Portable_rng& rng, std::size_t n, double scale = 1, double offset = 0) {
  Planar_data d;
  for (std::size_t i = 0; i < n; ++i)
    d.points.push_back({{offset + scale * rng.uniform(0, 1), offset + scale * rng.uniform(0, 1)}});
  smooth_data(d, scale, offset);
  return d;
}

// -------------------------------------------------------------------------------------------------

TEST(Flipper_2, energy_optimization_terminates_and_lowers_the_exact_energy) {
  Portable_rng rng(11);
  typedef Planar_types<Epick> T;
  for (int trial = 0; trial < 16; ++trial) {
    const Planar_data d = random_points(rng, 10 + 2 * trial);
    auto t = T::delaunay(d);
    const Triangle_set before = triangles(t);
    auto criterion = T::energy_criterion(d);
    const DDT::Flip_statistics stats = DDT::optimize_triangulation_2(t, criterion);
    expect_valid(t, d.points.size());
    EXPECT_EQ(compare_energies(d, triangles(t), before),
              stats.number_of_swaps > 0 ? CGAL::SMALLER : CGAL::EQUAL);
    EXPECT_FALSE(stats.stopped_early);
    // A local optimum: no valid swap lowers the energy any more.
    const DDT::Flip_statistics again = DDT::optimize_triangulation_2(t, criterion);
    EXPECT_EQ(again.number_of_swaps, 0u);
  }
}

TEST(Flipper_2, sweep_and_priority_queue_both_reach_local_optima) {
  Portable_rng rng(12);
  typedef Planar_types<Epick> T;
  const Planar_data d = random_points(rng, 120);
  auto t1 = T::delaunay(d), t2 = T::delaunay(d);
  auto criterion = T::energy_criterion(d);
  const auto s1 = DDT::optimize_triangulation_2(t1, criterion);
  const auto s2 = DDT::optimize_triangulation_2(
      t2, criterion, DDT::parameters::flip_order(DDT::Flip_order::sweep));
  EXPECT_GT(s1.number_of_swaps, 0u);
  EXPECT_GT(s2.number_of_swaps, 0u);
  EXPECT_EQ(s1.number_of_passes, 1u);
  EXPECT_GE(s2.number_of_passes, 2u); // the last sweep swaps nothing
  for (auto* t : {&t1, &t2}) {
    expect_valid(*t, d.points.size());
    EXPECT_EQ(DDT::optimize_triangulation_2(*t, criterion).number_of_swaps, 0u);
  }
  const Triangle_set start = triangles(T::delaunay(d));
  EXPECT_EQ(compare_energies(d, triangles(t1), start), CGAL::SMALLER);
  EXPECT_EQ(compare_energies(d, triangles(t2), start), CGAL::SMALLER);
}

TEST(Flipper_2, delaunay_criterion_reproduces_delaunay_triangulation) {
  Portable_rng rng(13);
  for (int trial = 0; trial < 20; ++trial) {
    const Planar_data d = random_points(rng, 30 + 10 * trial);
    auto check = [&](auto kernel_tag, DDT::Flip_order order) {
      typedef Planar_types<decltype(kernel_tag)> T;
      auto t = T::plain(d); // far from Delaunay
      DDT::Delaunay_criterion_2<decltype(kernel_tag)> criterion;
      const auto stats =
          DDT::optimize_triangulation_2(t, criterion, DDT::parameters::flip_order(order));
      expect_valid(t, d.points.size());
      EXPECT_EQ(triangles(t), triangles(T::delaunay(d)));
      return stats.number_of_swaps;
    };
    EXPECT_GT(check(Epick(), DDT::Flip_order::priority_queue), 0u);
    check(Epick(), DDT::Flip_order::sweep);
    check(SC(), DDT::Flip_order::priority_queue);
    if (trial < 3)
      check(Epeck(), DDT::Flip_order::priority_queue);
  }
}

TEST(Flipper_2, energy_criterion_picks_the_brute_force_diagonal_of_a_quadrilateral) {
  Portable_rng rng(14);
  typedef Planar_types<Epick> T;
  int swapped = 0, kept = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Planar_data d;
    for (int k = 0; k < 4; ++k)
      d.points.push_back({{rng.uniform(0, 1), rng.uniform(0, 1)}});
    for (int k = 0; k < 4; ++k) {
      d.f.push_back(rng.uniform(-1, 1));
      d.g.push_back({{rng.uniform(-2, 2), rng.uniform(-2, 2)}});
    }
    auto t = T::delaunay(d);
    if (t.number_of_faces() != 2)
      continue; // not convex: a single triangulation
    const Triangle_set start = triangles(t);
    auto criterion = T::energy_criterion(d);
    DDT::optimize_triangulation_2(t, criterion);
    // Brute force: both diagonals, energies summed face by face.
    std::array<std::size_t, 2> diagonal;
    int k = 0;
    for (std::size_t v = 0; v < 4; ++v)
      if (std::all_of(start.begin(), start.end(), [&](const auto& tri) {
            return std::find(tri.begin(), tri.end(), v) != tri.end();
          }))
        diagonal[k++] = v;
    ASSERT_EQ(k, 2);
    std::array<std::size_t, 2> other;
    k = 0;
    for (std::size_t v = 0; v < 4; ++v)
      if (v != diagonal[0] && v != diagonal[1])
        other[k++] = v;
    Triangle_set flipped;
    for (std::size_t end : diagonal) {
      std::array<std::size_t, 3> tri = {other[0], other[1], end};
      std::sort(tri.begin(), tri.end());
      flipped.insert(tri);
    }
    const bool lower = compare_energies(d, flipped, start) == CGAL::SMALLER;
    EXPECT_EQ(triangles(t), lower ? flipped : start);
    (lower ? swapped : kept)++;
  }
  EXPECT_GT(swapped, 20);
  EXPECT_GT(kept, 20);
}

// Exact ties everywhere: quadratic data. The exact flipper never swaps; a flipper deciding with a
// naive double comparison of the same energies swaps on rounding noise, and with sweeps it cycles
// (here: until the swap limit) on the same input. This is the package's robustness claim.
template <class K> struct Naive_double_energy_criterion {
  const Planar_data* d;
  template <class V, class P>
  DDT::Swap_evaluation evaluate(const DDT::Swap_configuration<V, P>& q) const {
    typedef DDT::Clough_tocher_spline_traits_2<SC> Traits;
    const Traits traits;
    auto energy = [&](int i, int j, int k) {
      std::array<SC::Point_2, 3> p;
      std::array<double, 3> f;
      std::array<SC::Vector_2, 3> g;
      const int idx[3] = {i, j, k};
      for (int m = 0; m < 3; ++m) {
        const std::size_t s = q.vertices[idx[m]]->info();
        p[m] = SC::Point_2(d->points[s][0], d->points[s][1]);
        f[m] = d->f[s];
        g[m] = SC::Vector_2(d->g[s][0], d->g[s][1]);
      }
      const auto c = traits.construct_bezier_coefficients_object()(p[0], p[1], p[2], f[0], f[1],
                                                                   f[2], g[0], g[1], g[2]);
      return traits.compute_thin_plate_energy_object()(p[0], p[1], p[2], c);
    };
    const double e_old = energy(0, 1, 2) + energy(1, 0, 3);
    const double e_new = energy(0, 3, 2) + energy(1, 2, 3);
    DDT::Swap_evaluation r;
    r.comparison = e_new < e_old ? CGAL::SMALLER : (e_new > e_old ? CGAL::LARGER : CGAL::EQUAL);
    r.approximate_decrease = e_old - e_new;
    return r;
  }
};

TEST(Flipper_2, exact_flipper_never_swaps_on_ties_where_a_naive_double_flipper_cycles) {
  typedef Planar_types<SC> T;
  Planar_data d;
  Portable_rng rng(15);
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) // a perturbed grid: random shapes, no cocircularity
      // Dyadic with few bits, so that the quadratic's values and gradients are exact doubles.
      d.points.push_back({{i + rng.dyadic(-0.3, 0.3, 8), j + rng.dyadic(-0.3, 0.3, 8)}});
  quadratic_data(d);

  auto exact = T::delaunay(d);
  auto criterion = T::energy_criterion(d);
  const auto exact_stats = DDT::optimize_triangulation_2(
      exact, criterion, DDT::parameters::flip_order(DDT::Flip_order::sweep));
  EXPECT_EQ(exact_stats.number_of_swaps, 0u);
  EXPECT_GT(exact_stats.number_of_evaluations, 100u);
  EXPECT_EQ(exact_stats.number_of_filter_failures, exact_stats.number_of_evaluations)
      << "every comparison is a tie, so none can be decided by the interval filter";
  EXPECT_EQ(triangles(exact), triangles(T::delaunay(d)));

  auto naive = T::delaunay(d);
  Naive_double_energy_criterion<SC> naive_criterion{&d};
  const std::size_t limit = 5000;
  const auto naive_stats = DDT::optimize_triangulation_2(
      naive, naive_criterion,
      DDT::parameters::flip_order(DDT::Flip_order::sweep,
                                  CGAL::parameters::number_of_iterations(limit)));
  EXPECT_GT(naive_stats.number_of_swaps, 0u) << "rounding noise decides ties in double";
  EXPECT_TRUE(naive_stats.stopped_early) << "the naive flipper cycles until the swap limit";
  EXPECT_EQ(naive_stats.number_of_swaps, limit);
}

TEST(Flipper_2, adversarial_inputs_terminate_with_valid_triangulations) {
  Portable_rng rng(16);
  std::vector<Planar_data> inputs;
  // A cocircular grid (every quad of the grid is cocircular) with smooth and quadratic data.
  for (int variant = 0; variant < 2; ++variant) {
    Planar_data d;
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 7; ++j)
        d.points.push_back({{double(i), double(j)}});
    variant ? quadratic_data(d) : smooth_data(d);
    inputs.push_back(d);
  }
  // Points within 1e-12 of a line, and a few points off it.
  {
    Planar_data d;
    for (int i = 0; i < 40; ++i) {
      const double x = rng.uniform(0, 1);
      d.points.push_back({{x, 0.5 * x + 1e-12 * rng.uniform(-1, 1)}});
    }
    d.points.push_back({{0.5, 0.9}});
    d.points.push_back({{0.4, -0.3}});
    smooth_data(d);
    inputs.push_back(d);
  }
  // Offset by 1e8 and scaled by 1e-8 (values scaled by the same data function: still smooth).
  inputs.push_back(random_points(rng, 40, 1, 1e8));
  inputs.push_back(random_points(rng, 40, 1e-8));
  // Near-zero-area triangles: a steep surface sampled so that its projection has slivers.
  {
    Planar_data d;
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 6; ++j) {
        const double theta = 3.14159265358979 * (i + 0.5 * (j % 2)) / 10;
        d.points.push_back({{std::cos(theta), 0.2 * j}});
      }
    smooth_data(d);
    inputs.push_back(d);
  }
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    SCOPED_TRACE("input " + std::to_string(k));
    const Planar_data& d = inputs[k];
    auto run = [&](auto kernel_tag, bool check_energy) {
      typedef Planar_types<decltype(kernel_tag)> T;
      auto t = T::delaunay(d);
      const Triangle_set before = triangles(t);
      auto criterion = T::energy_criterion(d);
      const auto stats = DDT::optimize_triangulation_2(t, criterion);
      expect_valid(t, d.points.size());
      if (check_energy) {
        EXPECT_NE(compare_energies(d, triangles(t), before), CGAL::LARGER);
      }
      EXPECT_FALSE(stats.stopped_early);
      EXPECT_EQ(DDT::optimize_triangulation_2(t, criterion).number_of_swaps, 0u);
      return triangles(t);
    };
    const Triangle_set with_epick = run(Epick(), true);
    EXPECT_EQ(run(SC(), false), with_epick) << "the result does not depend on the kernel";
  }
}

// Many small inputs of every adversarial kind, each run to its end: valid, every site a vertex,
// never a higher energy (exact comparison), a local optimum.
TEST(Flipper_2, thousand_small_adversarial_inputs_terminate_monotonically) {
  Portable_rng rng(24);
  typedef Planar_types<Epick> T;
  std::size_t swaps = 0, exact = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const int kind = trial % 5;
    const std::size_t n = 5 + trial % 11;
    Planar_data d;
    if (kind == 0) { // uniform
      d = random_points(rng, n);
    } else if (kind == 1) { // within 1e-12 of a line, plus two points off it (fewer points: the
      // exact energy comparisons of such slivers are expensive)
      for (std::size_t i = 0; i < 3 + n / 5; ++i) {
        const double x = rng.uniform(0, 1);
        d.points.push_back({{x, 0.3 * x + 1e-12 * rng.uniform(-1, 1)}});
      }
      d.points.push_back({{0.5, 0.8}});
      d.points.push_back({{0.3, -0.6}});
      smooth_data(d);
    } else if (kind == 2) { // a subset of a grid: cocircular quadruples, exact ties
      std::set<std::array<double, 2>> chosen;
      while (chosen.size() < n)
        chosen.insert({{double(rng.integer(0, 4)), double(rng.integer(0, 4))}});
      d.points.assign(chosen.begin(), chosen.end());
      rng.integer(0, 1) ? quadratic_data(d) : smooth_data(d);
    } else if (kind == 3) { // offset by 1e8
      d = random_points(rng, n, 1, 1e8);
    } else { // scaled by 1e-8
      d = random_points(rng, n, 1e-8);
    }
    auto t = T::delaunay(d);
    if (t.dimension() < 2)
      continue; // a grid subset may be collinear: nothing to optimize
    const Triangle_set before = triangles(t);
    auto criterion = T::energy_criterion(d);
    const auto stats = DDT::optimize_triangulation_2(t, criterion);
    swaps += stats.number_of_swaps;
    exact += stats.number_of_filter_failures;
    ASSERT_FALSE(stats.stopped_early);
    expect_valid(t, d.points.size());
    ASSERT_EQ(compare_energies(d, triangles(t), before),
              stats.number_of_swaps ? CGAL::SMALLER : CGAL::EQUAL)
        << "trial " << trial;
    ASSERT_EQ(DDT::optimize_triangulation_2(t, criterion).number_of_swaps, 0u);
  }
  EXPECT_GT(swaps, 500u);
  EXPECT_GT(exact, 100u) << "the ties of the grids must reach the exact stage";
}

TEST(Flipper_2, deterministic_across_kernels_and_construction_orders) {
  Portable_rng rng(17);
  const Planar_data d = random_points(rng, 200);
  typedef Planar_types<Epick> T;
  auto t1 = T::delaunay(d);
  auto c1 = T::energy_criterion(d);
  const DDT::Flip_statistics s1 = DDT::optimize_triangulation_2(t1, c1);
  // Same triangulation built in the reverse order (another history of the data structure).
  Planar_data reversed = d;
  std::reverse(reversed.points.begin(), reversed.points.end());
  std::reverse(reversed.f.begin(), reversed.f.end());
  std::reverse(reversed.g.begin(), reversed.g.end());
  auto t2 = T::delaunay(reversed);
  auto c2 = T::energy_criterion(reversed);
  const DDT::Flip_statistics s2 = DDT::optimize_triangulation_2(t2, c2);
  // The same swaps in the same order, each evaluated from the same side of its edge: the sums in
  // double and the certified (interval) sums are the same bit for bit.
  ASSERT_GT(s1.number_of_swaps, 20u);
  EXPECT_EQ(s1.number_of_swaps, s2.number_of_swaps);
  EXPECT_EQ(s1.number_of_evaluations, s2.number_of_evaluations);
  const auto bits = [](double x) {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
  };
  EXPECT_EQ(bits(s1.approximate_decrease), bits(s2.approximate_decrease));
  EXPECT_EQ(bits(s1.certified_decrease_lower), bits(s2.certified_decrease_lower));
  EXPECT_EQ(bits(s1.certified_decrease_upper), bits(s2.certified_decrease_upper));
  Triangle_set mapped;
  const std::size_t n = d.points.size();
  for (auto tri : triangles(t2)) {
    for (auto& v : tri)
      v = n - 1 - v;
    std::sort(tri.begin(), tri.end());
    mapped.insert(tri);
  }
  EXPECT_EQ(mapped, triangles(t1));

  typedef Planar_types<Epeck> E;
  auto t3 = E::delaunay(d);
  auto c3 = E::energy_criterion(d);
  DDT::optimize_triangulation_2(t3, c3);
  EXPECT_EQ(triangles(t3), triangles(t1));
}

TEST(Flipper_2, callback_and_swap_limit_stop_with_a_valid_triangulation) {
  Portable_rng rng(18);
  typedef Planar_types<Epick> T;
  const Planar_data d = random_points(rng, 300);
  auto t = T::delaunay(d);
  auto criterion = T::energy_criterion(d);
  std::size_t calls = 0;
  const auto stats = DDT::optimize_triangulation_2(
      t, criterion, CGAL::parameters::callback([&](const DDT::Flip_statistics& s) {
        ++calls;
        return s.number_of_swaps < 7;
      }));
  EXPECT_EQ(stats.number_of_swaps, 7u);
  EXPECT_EQ(calls, 7u);
  EXPECT_TRUE(stats.stopped_early);
  expect_valid(t, d.points.size());
  auto t2 = T::delaunay(d);
  const auto limited =
      DDT::optimize_triangulation_2(t2, criterion, CGAL::parameters::number_of_iterations(3));
  EXPECT_EQ(limited.number_of_swaps, 3u);
  EXPECT_TRUE(limited.stopped_early);
}

TEST(Flipper_2, constrained_edges_are_never_swapped) {
  typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, Epick> Vb;
  typedef CGAL::Constrained_triangulation_face_base_2<Epick> Fb;
  typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
  typedef CGAL::Constrained_triangulation_2<Epick, Tds> CT;
  Portable_rng rng(19);
  const Planar_data d = random_points(rng, 120);
  CT ct;
  std::vector<CT::Vertex_handle> handle(d.points.size());
  for (std::size_t i = 0; i < d.points.size(); ++i) {
    handle[i] = ct.insert(Epick::Point_2(d.points[i][0], d.points[i][1]));
    handle[i]->info() = i;
  }
  std::vector<std::pair<std::size_t, std::size_t>> constrained;
  for (auto e = ct.finite_edges_begin(); e != ct.finite_edges_end() && constrained.size() < 40;
       ++e) {
    if (ct.is_infinite(e->first) || ct.is_infinite(e->first->neighbor(e->second)))
      continue;
    constrained.emplace_back(e->first->vertex(CT::ccw(e->second))->info(),
                             e->first->vertex(CT::cw(e->second))->info());
  }
  for (const auto& [i, j] : constrained)
    ct.insert_constraint(handle[i], handle[j]);
  auto ct_criterion = DDT::make_thin_plate_energy_criterion_2<Epick>(
      boost::make_function_property_map<CT::Vertex_handle>(
          [&d](CT::Vertex_handle v) { return d.f[v->info()]; }),
      boost::make_function_property_map<CT::Vertex_handle>([&d](CT::Vertex_handle v) {
        return Epick::Vector_2(d.g[v->info()][0], d.g[v->info()][1]);
      }));
  const auto stats = DDT::optimize_triangulation_2(ct, ct_criterion);
  EXPECT_GT(stats.number_of_swaps, 0u);
  EXPECT_TRUE(ct.is_valid());
  for (const auto& [i, j] : constrained) {
    CT::Face_handle f;
    int k;
    ASSERT_TRUE(ct.is_edge(handle[i], handle[j], f, k));
    EXPECT_TRUE(ct.is_constrained(CT::Edge(f, k)));
  }
}

TEST(Flipper_2, projection_traits_give_the_same_triangulation_as_planar_points) {
  Portable_rng rng(20);
  const Planar_data d = random_points(rng, 150);
  typedef Planar_types<Epick> T;
  auto planar = T::delaunay(d);
  auto criterion = T::energy_criterion(d);
  DDT::optimize_triangulation_2(planar, criterion);

  typedef CGAL::Projection_traits_xy_3<Epick> Gt;
  typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, Gt> Vb;
  typedef CGAL::Triangulation_data_structure_2<Vb> Tds;
  typedef CGAL::Delaunay_triangulation_2<Gt, Tds> DT3;
  typedef CGAL::Triangulation_2<Gt, Tds> T3;
  std::vector<std::pair<Epick::Point_3, std::size_t>> sites;
  for (std::size_t i = 0; i < d.points.size(); ++i)
    sites.emplace_back(Epick::Point_3(d.points[i][0], d.points[i][1], d.f[i]), i);
  DT3 dt(sites.begin(), sites.end());
  T3 lifted(dt);
  auto lifted_criterion = DDT::make_thin_plate_energy_criterion_2<Epick>(
      boost::make_function_property_map<T3::Vertex_handle>(
          [](T3::Vertex_handle v) { return v->point().z(); }),
      boost::make_function_property_map<T3::Vertex_handle>([&d](T3::Vertex_handle v) {
        return Epick::Vector_2(d.g[v->info()][0], d.g[v->info()][1]);
      }));
  DDT::optimize_triangulation_2(lifted, lifted_criterion);
  EXPECT_EQ(triangles(lifted), triangles(planar));
  // The Delaunay criterion through the projection traits undoes it.
  DDT::Delaunay_criterion_2<Gt> delaunay;
  DDT::optimize_triangulation_2(lifted, delaunay);
  EXPECT_EQ(triangles(lifted), triangles(dt));
}

TEST(Flipper_2, incremental_insertion_with_delaunay_legalization_is_delaunay) {
  Portable_rng rng(21);
  typedef Planar_types<Epick> T;
  for (int trial = 0; trial < 5; ++trial) {
    const Planar_data d = random_points(rng, 200);
    const auto sites = T::sites(d);
    T::Triangulation t;
    DDT::Delaunay_criterion_2<Epick> criterion;
    const auto stats =
        DDT::insert_with_swap_legalization_2(t, sites.begin(), sites.end(), criterion);
    EXPECT_EQ(stats.number_of_passes, d.points.size());
    EXPECT_EQ(stats.number_of_duplicate_points, 0u);
    EXPECT_GT(stats.number_of_swaps, 0u);
    expect_valid(t, d.points.size());
    EXPECT_EQ(triangles(t), triangles(T::delaunay(d)));
  }
}

TEST(Flipper_2, incremental_insertion_with_energy_legalization) {
  Portable_rng rng(22);
  typedef Planar_types<Epick> T;
  Planar_data d = random_points(rng, 80);
  // Exact duplicates are reported, not silently merged.
  d.points.push_back(d.points[5]);
  d.points.push_back(d.points[17]);
  smooth_data(d);
  const auto sites = T::sites(d);
  T::Triangulation t;
  auto criterion = T::energy_criterion(d);
  const auto stats = DDT::insert_with_swap_legalization_2(t, sites.begin(), sites.end(), criterion);
  EXPECT_EQ(stats.number_of_duplicate_points, 2u);
  EXPECT_EQ(stats.number_of_passes, d.points.size() - 2);
  EXPECT_GT(stats.number_of_swaps, 0u);
  expect_valid(t, d.points.size() - 2);
  for (auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v)
    EXPECT_LT(v->info(), d.points.size() - 2) << "the first of two duplicates is kept";
  // Its energy is below Delaunay's, and Algorithm 1 can only lower it further.
  const Triangle_set incremental = triangles(t);
  EXPECT_EQ(compare_energies(d, incremental, triangles(T::delaunay(d))), CGAL::SMALLER);
  DDT::optimize_triangulation_2(t, criterion);
  EXPECT_NE(compare_energies(d, triangles(t), incremental), CGAL::LARGER);
}

TEST(Flipper_2, outer_reestimation_loop_stops_when_no_swap_is_left) {
  Portable_rng rng(23);
  typedef Planar_types<Epick> T;
  Planar_data d = random_points(rng, 200);
  const Planar_data exact_gradients = d;
  auto t = T::delaunay(d);
  auto criterion = T::energy_criterion(d); // reads d.g, which the re-estimation overwrites
  int reestimations = 0;
  const auto rounds = DDT::optimize_with_reestimation(
      [&] { return DDT::optimize_triangulation_2(t, criterion); },
      [&] {
        // Stand-in estimator: perturb the gradients deterministically, less each round.
        ++reestimations;
        for (std::size_t i = 0; i < d.g.size(); ++i)
          for (double& c : d.g[i])
            c = c + std::ldexp(1.0, -2 * reestimations) * std::sin(double(i));
        return true;
      },
      4);
  ASSERT_FALSE(rounds.empty());
  EXPECT_LE(rounds.size(), 4u);
  EXPECT_GT(rounds[0].number_of_swaps, 0u);
  EXPECT_EQ(std::size_t(reestimations), rounds.size() - 1);
  if (rounds.size() < 4) {
    EXPECT_EQ(rounds.back().number_of_swaps, 0u);
  }
  expect_valid(t, d.points.size());
  const auto failing = DDT::optimize_with_reestimation(
      [&] { return DDT::optimize_triangulation_2(t, criterion); }, [] { return false; }, 4);
  EXPECT_EQ(failing.size(), 1u) << "a failed re-estimation ends the loop";
}

// The keeping-best loop on scripted rounds: the state is the number of the pass that made it, so
// what save() and restore() do is visible.
struct Scripted_rounds {
  std::vector<double> energies;        // after each pass
  std::size_t failing_reestimate = 99; // the re-estimation that fails (counted from 0)
  int state = -1, saved = -2, saves = 0, restores = 0, passes = 0, reestimations = 0;

  DDT::Reestimation_rounds run(std::size_t maximum_rounds) {
    return DDT::optimize_with_reestimation_keeping_best(
        [&] {
          state = passes++;
          DDT::Flip_statistics s;
          s.number_of_swaps = 1;
          return s;
        },
        [&] { return std::size_t(reestimations++) != failing_reestimate; },
        [&] { return energies.at(std::size_t(state)); },
        [&] {
          saved = state;
          ++saves;
        },
        [&] {
          state = saved;
          ++restores;
        },
        maximum_rounds);
  }
};

TEST(Flipper_2, saved_state_restores_the_objects_of_the_last_save) {
  std::vector<int> v{1, 2};
  std::string s = "a";
  DDT::Saved_state<std::vector<int>, std::string> kept(v, s);
  kept.save();
  v.push_back(3);
  s = "b";
  kept.restore();
  EXPECT_EQ(v, (std::vector<int>{1, 2}));
  EXPECT_EQ(s, "a");
  v = {4};
  kept.save();
  v.clear();
  kept.restore();
  EXPECT_EQ(v, std::vector<int>{4});
}

TEST(Flipper_2, reestimation_keeps_the_first_round_of_lowest_energy) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Scripted_rounds a{{5, 3, 4, 2, 6}};
  const DDT::Reestimation_rounds ra = a.run(5);
  EXPECT_EQ(ra.rounds.size(), 5u);
  EXPECT_EQ(ra.energies, a.energies);
  EXPECT_EQ(ra.kept_round, 3u);
  EXPECT_EQ(a.state, 3);
  EXPECT_EQ(a.saves, 3) << "passes 0, 1 and 3 were the best so far";
  EXPECT_EQ(a.restores, 1);

  Scripted_rounds tie{{3, 3, 4}};
  EXPECT_EQ(tie.run(3).kept_round, 0u);
  EXPECT_EQ(tie.state, 0);

  Scripted_rounds last_best{{3, 2, 1}};
  EXPECT_EQ(last_best.run(3).kept_round, 2u);
  EXPECT_EQ(last_best.restores, 0);
  EXPECT_EQ(last_best.saves, 2) << "never after the last pass";

  Scripted_rounds not_a_number{{nan, 7, 8}};
  EXPECT_EQ(not_a_number.run(3).kept_round, 1u);
  EXPECT_EQ(not_a_number.state, 1);

  Scripted_rounds one{{4}};
  EXPECT_EQ(one.run(1).kept_round, 0u);
  EXPECT_EQ(one.saves + one.restores, 0) << "one pass needs no copy";

  Scripted_rounds failing{{3, 5, 1}};
  failing.failing_reestimate = 1; // after the second pass
  const DDT::Reestimation_rounds rf = failing.run(3);
  EXPECT_EQ(rf.rounds.size(), 2u);
  EXPECT_EQ(rf.kept_round, 0u);
  EXPECT_EQ(failing.state, 0);

  Scripted_rounds none{{}};
  EXPECT_TRUE(none.run(0).rounds.empty());
  EXPECT_EQ(none.restores, 0);
}

// -------------------------------------------------------------------------------------------------
// Triangle meshes in R^3.

typedef CGAL::Surface_mesh<Epick::Point_3> Mesh;

// A lifted Delaunay triangulation of random points: z = f(x, y); gradients of the height field
// mapped to 3D tangent gradients of f on the surface are not needed: the data is the smooth
// function h(x, y, z) = x y + z^2 with its ambient gradient.
Mesh lifted_mesh(Portable_rng& rng, std::size_t n, double height = 0.3) {
  Planar_data d = random_points(rng, n);
  typedef Planar_types<Epick> T;
  const auto t = T::delaunay(d);
  Mesh m;
  std::vector<Mesh::Vertex_index> v(n);
  for (std::size_t i = 0; i < n; ++i)
    v[i] = m.add_vertex(Epick::Point_3(d.points[i][0], d.points[i][1], height * d.f[i]));
  for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f)
    m.add_face(v[f->vertex(0)->info()], v[f->vertex(1)->info()], v[f->vertex(2)->info()]);
  return m;
}

struct Mesh_data {
  Mesh::Property_map<Mesh::Vertex_index, double> f;
  Mesh::Property_map<Mesh::Vertex_index, Epick::Vector_3> g;
};

Mesh_data add_data(Mesh& m) {
  Mesh_data data{m.add_property_map<Mesh::Vertex_index, double>("v:f", 0).first,
                 m.add_property_map<Mesh::Vertex_index, Epick::Vector_3>("v:g").first};
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    data.f[v] = p.x() * p.y() + p.z() * p.z();
    data.g[v] = Epick::Vector_3(p.y(), p.x(), 2 * p.z());
  }
  return data;
}

double mesh_energy(const Mesh& m, const Mesh_data& data) {
  DDT::Clough_tocher_interpolant_3<Mesh, decltype(data.f), decltype(data.g)> spline(m, data.f,
                                                                                    data.g);
  return spline.thin_plate_energy();
}

void expect_valid_mesh(const Mesh& m, std::size_t vertices, std::size_t faces) {
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m));
  EXPECT_TRUE(CGAL::is_triangle_mesh(m));
  EXPECT_EQ(m.number_of_vertices(), vertices);
  EXPECT_EQ(m.number_of_faces(), faces);
  for (auto f : m.faces()) {
    const auto h = m.halfedge(f);
    EXPECT_FALSE(Epick::Collinear_3()(m.point(m.source(h)), m.point(m.target(h)),
                                      m.point(m.target(m.next(h)))));
  }
}

TEST(Flipper_3, energy_optimization_on_a_mesh_terminates_and_lowers_the_energy) {
  Portable_rng rng(31);
  for (int trial = 0; trial < 4; ++trial) {
    Mesh m = lifted_mesh(rng, 80 + 40 * trial);
    const Mesh_data data = add_data(m);
    const std::size_t nv = m.number_of_vertices(), nf = m.number_of_faces();
    const double before = mesh_energy(m, data);
    DDT::Thin_plate_energy_criterion_3<Epick, decltype(data.f), decltype(data.g)> criterion(data.f,
                                                                                            data.g);
    const auto stats = DDT::optimize_triangle_mesh(m, criterion);
    expect_valid_mesh(m, nv, nf);
    EXPECT_GT(stats.number_of_swaps, 0u);
    EXPECT_LT(mesh_energy(m, data), before);
    EXPECT_EQ(DDT::optimize_triangle_mesh(m, criterion).number_of_swaps, 0u);
  }
  // A gentle height field: every face still points up (no fold).
  Mesh m = lifted_mesh(rng, 200, 0.05);
  const Mesh_data data = add_data(m);
  DDT::Thin_plate_energy_criterion_3<Epick, decltype(data.f), decltype(data.g)> criterion(data.f,
                                                                                          data.g);
  EXPECT_GT(DDT::optimize_triangle_mesh(m, criterion).number_of_swaps, 0u);
  {
    for (auto f : m.faces()) {
      const auto h = m.halfedge(f);
      EXPECT_GT(
          CGAL::normal(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h))))
              .z(),
          0);
    }
  }
}

// Interior edges whose faces' normals make an angle above `limit` degrees.
std::set<std::pair<Mesh::Vertex_index, Mesh::Vertex_index>> bent_edges(const Mesh& m,
                                                                       double limit) {
  std::set<std::pair<Mesh::Vertex_index, Mesh::Vertex_index>> bent;
  for (auto e : m.edges()) {
    if (m.is_border(e))
      continue;
    const auto h = m.halfedge(e), o = m.opposite(h);
    const auto n0 =
        CGAL::normal(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h))));
    const auto n1 =
        CGAL::normal(m.point(m.source(o)), m.point(m.target(o)), m.point(m.target(m.next(o))));
    const double cosine = n0 * n1 / std::sqrt(n0.squared_length() * n1.squared_length());
    if (cosine < std::cos(limit * 3.14159265358979323846 / 180))
      bent.insert(std::minmax(m.vertex(e, 0), m.vertex(e, 1)));
  }
  return bent;
}

TEST(Flipper_3, constrained_edges_and_normal_angle_limit_are_respected) {
  Portable_rng rng(32);
  Mesh m = lifted_mesh(rng, 150);
  const Mesh_data data = add_data(m);
  auto constrained = m.add_property_map<Mesh::Edge_index, bool>("e:constrained", false).first;
  std::vector<std::pair<Mesh::Vertex_index, Mesh::Vertex_index>> kept;
  for (auto e : m.edges())
    if (!m.is_border(e) && kept.size() < 60 && (std::size_t(e) % 3 == 0)) {
      constrained[e] = true;
      kept.emplace_back(m.vertex(e, 0), m.vertex(e, 1));
    }
  const double limit = 20;
  const auto bent_before = bent_edges(m, limit);
  DDT::Thin_plate_energy_criterion_3<Epick, decltype(data.f), decltype(data.g)> criterion(data.f,
                                                                                          data.g);
  const auto stats = DDT::optimize_triangle_mesh(
      m, criterion,
      DDT::parameters::maximum_normal_angle(
          limit, CGAL::parameters::edge_is_constrained_map(constrained)));
  EXPECT_GT(stats.number_of_swaps, 0u);
  EXPECT_GT(stats.number_of_invalid_candidates, 0u);
  for (const auto& [u, v] : kept) {
    const auto h = CGAL::halfedge(u, v, m);
    ASSERT_TRUE(h.second);
    EXPECT_TRUE(constrained[m.edge(h.first)]);
  }
  // Every edge that bends more than the limit now bent more than it in the input already.
  const auto bends = bent_edges(m, limit);
  EXPECT_TRUE(std::includes(bent_before.begin(), bent_before.end(), bends.begin(), bends.end()));
  EXPECT_GT(bent_before.size(), 10u) << "the test surface must have edges over the limit";
}

TEST(Flipper_3, degenerate_and_duplicate_edge_swaps_are_rejected) {
  // A flat square split by a diagonal plus a vertex in the middle of an edge: a swap that would
  // make a collinear triangle is invalid. And a tetrahedron: every swap would duplicate an edge.
  Mesh tet;
  const auto a = tet.add_vertex(Epick::Point_3(0, 0, 0)),
             b = tet.add_vertex(Epick::Point_3(1, 0, 0)),
             c = tet.add_vertex(Epick::Point_3(0, 1, 0)),
             d = tet.add_vertex(Epick::Point_3(0, 0, 1));
  tet.add_face(a, c, b);
  tet.add_face(a, b, d);
  tet.add_face(b, c, d);
  tet.add_face(c, a, d);
  const Mesh_data data = add_data(tet);
  DDT::Thin_plate_energy_criterion_3<Epick, decltype(data.f), decltype(data.g)> criterion(data.f,
                                                                                          data.g);
  const auto stats = DDT::optimize_triangle_mesh(tet, criterion);
  EXPECT_EQ(stats.number_of_swaps, 0u);
  EXPECT_EQ(stats.number_of_invalid_candidates, 6u);
  EXPECT_EQ(stats.number_of_evaluations, 0u);

  Mesh fan; // two triangles on the x axis: swapping (1,0)-(1,1) would create (0,0) (1,0) (2,0)
  const auto p0 = fan.add_vertex(Epick::Point_3(0, 0, 0)),
             p1 = fan.add_vertex(Epick::Point_3(1, 0, 0)),
             p2 = fan.add_vertex(Epick::Point_3(2, 0, 0)),
             apex = fan.add_vertex(Epick::Point_3(1, 1, 0));
  fan.add_face(p0, p1, apex);
  fan.add_face(p1, p2, apex);
  const Mesh_data fan_data = add_data(fan);
  DDT::Thin_plate_energy_criterion_3<Epick, decltype(fan_data.f), decltype(fan_data.g)>
      fan_criterion(fan_data.f, fan_data.g);
  const auto fan_stats = DDT::optimize_triangle_mesh(fan, fan_criterion);
  EXPECT_EQ(fan_stats.number_of_swaps, 0u);
  EXPECT_EQ(fan_stats.number_of_invalid_candidates, 1u);
  expect_valid_mesh(fan, 4, 2);
  EXPECT_TRUE(CGAL::halfedge(p1, apex, fan).second);
}

// The statistics of two rounds add up field by field; the certified decrease of the sum encloses
// the exact sum of the rounds' decreases (outward rounding: 0.1 + 0.2 is not a double).
TEST(Flipper_2, statistics_of_rounds_add_up) {
  DDT::Flip_statistics first, second;
  first.number_of_swaps = 3;
  first.number_of_passes = 2;
  first.number_of_evaluations = 40;
  first.number_of_invalid_candidates = 1;
  first.number_of_filter_failures = 5;
  first.approximate_decrease = 0.1;
  first.certified_decrease_lower = 0.1;
  first.certified_decrease_upper = 0.1;
  second.number_of_swaps = 4;
  second.number_of_passes = 1;
  second.number_of_evaluations = 7;
  second.number_of_filter_failures = 2;
  second.number_of_duplicate_points = 6;
  second.approximate_decrease = 0.2;
  second.certified_decrease_lower = 0.2;
  second.certified_decrease_upper = 0.2;
  second.stopped_early = true;
  DDT::Flip_statistics sum = first;
  sum += second;
  EXPECT_EQ(sum.number_of_swaps, 7u);
  EXPECT_EQ(sum.number_of_passes, 3u);
  EXPECT_EQ(sum.number_of_evaluations, 47u);
  EXPECT_EQ(sum.number_of_invalid_candidates, 1u);
  EXPECT_EQ(sum.number_of_filter_failures, 7u);
  EXPECT_EQ(sum.number_of_duplicate_points, 6u);
  EXPECT_EQ(sum.approximate_decrease, 0.1 + 0.2);
  EXPECT_TRUE(sum.stopped_early);
  // 0.1 + 0.2 rounds up to 0.30000000000000004 in double: the exact sum lies strictly between
  const CGAL::Gmpq exact = CGAL::Gmpq(0.1) + CGAL::Gmpq(0.2);
  EXPECT_LT(CGAL::Gmpq(sum.certified_decrease_lower), exact);
  EXPECT_GT(CGAL::Gmpq(sum.certified_decrease_upper), exact);
  EXPECT_EQ(std::nextafter(sum.certified_decrease_lower, 1.0), sum.certified_decrease_upper);
}

} // namespace flipper_test
