// Tests of the vertex-gradient estimators,
// include/CGAL/Data_dependent_triangulation/estimate_vertex_gradients.h:
// * local fit (Renka, QSHEP2): exact gradients of quadratics, kernels Simple_cartesian<double>,
//   Epick, Epeck; degenerate inputs; its QR equals Eigen's HouseholderQR bit for bit, its
//   minimum-norm fallback Eigen's JacobiSVD of the whole system;
// * global energy (min_E): the estimate minimises the total Clough-Tocher energy, evaluated
//   independently by Clough_tocher_interpolant_2::thin_plate_energy() (exact gradients, local-fit
//   gradients, random perturbations of both signs all give more); linear data exact; the
//   per-face energy form (polarisation) agrees with the element's energy;
// * minimum curvature (GRADG / SciPy): linear data exact, convergence, the estimate minimises an
//   independently coded network functional, optional cross-check with SciPy;
// * tangent plane: linear ambient functions on a hemisphere cap to round-off, quadratics with
//   second-order convergence under refinement.

#include <gtest/gtest.h>

#include "test_random.h"

#include <CGAL/Data_dependent_triangulation/Clough_tocher_interpolant_2.h>
#include <CGAL/Data_dependent_triangulation/estimate_vertex_gradients.h>
#include <CGAL/Data_dependent_triangulation/internal/Renka_quadratic_fit.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Dense>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace gradient_estimation_test {

namespace DDT = CGAL::Data_dependent_triangulation;
typedef CGAL::Simple_cartesian<double> SC;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Exact_predicates_exact_constructions_kernel Epeck;
using DDT::Gradient_estimation_status;

typedef Portable_rng Rng;

// f = c0 + c1 x + c2 y + c3 x^2 + c4 x y + c5 y^2
struct Quadratic {
  std::array<double, 6> c;
  double value(double x, double y) const {
    return c[0] + c[1] * x + c[2] * y + c[3] * x * x + c[4] * x * y + c[5] * y * y;
  }
  std::array<double, 2> gradient(double x, double y) const {
    return {{c[1] + 2 * c[3] * x + c[4] * y, c[2] + c[4] * x + 2 * c[5] * y}};
  }
};
const Quadratic quadratic{{{0.3, -1.2, 0.7, 2.5, -1.75, 0.8}}};
const Quadratic linear{{{0.3, -1.2, 0.7, 0, 0, 0}}};

template <class K>
struct Planar_data {
  typedef CGAL::Delaunay_triangulation_2<K> Triangulation;
  typedef typename Triangulation::Vertex_handle Vertex_handle;
  typedef typename K::Vector_2 Vector_2;
  Triangulation tr;
  std::map<Vertex_handle, typename K::FT> value_storage;
  std::map<Vertex_handle, Vector_2> gradient_storage;
  boost::associative_property_map<std::map<Vertex_handle, typename K::FT>> values{value_storage};
  boost::associative_property_map<std::map<Vertex_handle, Vector_2>> gradients{gradient_storage};

  Planar_data(std::size_t n, std::uint64_t seed, const Quadratic& f) {
    Rng rng(seed);
    for (std::size_t i = 0; i < n; ++i) {
      const double x = rng.uniform(0, 1), y = rng.uniform(0, 1);
      tr.insert(typename K::Point_2(x, y));
    }
    set_values(f);
  }
  explicit Planar_data(const std::vector<std::array<double, 2>>& points, const Quadratic& f) {
    for (const auto& p : points) tr.insert(typename K::Point_2(p[0], p[1]));
    set_values(f);
  }
  void set_values(const Quadratic& f) {
    value_storage.clear();
    for (Vertex_handle v : tr.finite_vertex_handles())
      value_storage[v] = f.value(x(v), y(v));
  }
  static double x(Vertex_handle v) { return CGAL::to_double(v->point().x()); }
  static double y(Vertex_handle v) { return CGAL::to_double(v->point().y()); }

  double max_gradient_error(const Quadratic& f) const {
    double e = 0;
    for (Vertex_handle v : tr.finite_vertex_handles()) {
      const auto g = f.gradient(x(v), y(v));
      const Vector_2& h = gradient_storage.at(v);
      e = std::max(e, std::max(std::abs(CGAL::to_double(h.x()) - g[0]),
                               std::abs(CGAL::to_double(h.y()) - g[1])));
    }
    return e;
  }
  std::map<Vertex_handle, Vector_2> exact_gradients(const Quadratic& f) const {
    std::map<Vertex_handle, Vector_2> result;
    for (Vertex_handle v : tr.finite_vertex_handles()) {
      const auto g = f.gradient(x(v), y(v));
      result[v] = Vector_2(g[0], g[1]);
    }
    return result;
  }
  double energy(const std::map<Vertex_handle, Vector_2>& g) const {
    typedef boost::associative_property_map<std::map<Vertex_handle, Vector_2>> Map;
    std::map<Vertex_handle, Vector_2> copy = g;
    DDT::Clough_tocher_interpolant_2<Triangulation, decltype(values), Map> s(tr, values,
                                                                              Map(copy));
    return CGAL::to_double(s.thin_plate_energy());
  }
};

// ------------------------------------------------------------------------------------------------
// Status messages

TEST(GradientEstimationStatus, EveryStatusHasADistinctMessage) {
  const Gradient_estimation_status all[] = {
      Gradient_estimation_status::ok, Gradient_estimation_status::stabilized,
      Gradient_estimation_status::not_converged, Gradient_estimation_status::too_few_neighbours,
      Gradient_estimation_status::degenerate_neighbourhood,
      Gradient_estimation_status::singular_system, Gradient_estimation_status::non_finite_result};
  std::vector<std::string> messages;
  for (auto s : all)
    messages.push_back(DDT::status_message(s));
  for (std::size_t i = 0; i < messages.size(); ++i)
    for (std::size_t j = i + 1; j < messages.size(); ++j) EXPECT_NE(messages[i], messages[j]);
  EXPECT_EQ(std::string(DDT::status_message(Gradient_estimation_status::ok)), "ok");
}

// ------------------------------------------------------------------------------------------------
// Local fit

template <class K>
void check_local_fit_reproduces_quadratics(std::size_t n) {
  Planar_data<K> d(n, 11, quadratic);
  const auto status = DDT::estimate_gradients_local_fit(d.tr, d.values, d.gradients);
  EXPECT_EQ(status, Gradient_estimation_status::ok) << DDT::status_message(status);
  EXPECT_EQ(d.gradient_storage.size(), d.tr.number_of_vertices());
  EXPECT_LT(d.max_gradient_error(quadratic), 1e-11);
}

TEST(GradientLocalFit, ReproducesQuadraticsSimpleCartesian) {
  check_local_fit_reproduces_quadratics<SC>(300);
}
TEST(GradientLocalFit, ReproducesQuadraticsEpick) { check_local_fit_reproduces_quadratics<Epick>(300); }
TEST(GradientLocalFit, ReproducesQuadraticsEpeck) { check_local_fit_reproduces_quadratics<Epeck>(40); }

TEST(GradientLocalFit, NumberOfNeighboursIsUsed) {
  // Any NQ >= 5 reproduces quadratics; for non-polynomial data NQ changes the estimate.
  Planar_data<Epick> d(200, 12, quadratic);
  EXPECT_EQ(DDT::estimate_gradients_local_fit(d.tr, d.values, d.gradients,
                                              DDT::parameters::number_of_neighbours(5)),
            Gradient_estimation_status::ok);
  EXPECT_LT(d.max_gradient_error(quadratic), 1e-10);
  for (auto v : d.tr.finite_vertex_handles())
    d.value_storage[v] = std::sin(3 * d.x(v)) * std::cos(2 * d.y(v));
  DDT::estimate_gradients_local_fit(d.tr, d.values, d.gradients);
  const auto g13 = d.gradient_storage;
  DDT::estimate_gradients_local_fit(d.tr, d.values, d.gradients,
                                    DDT::parameters::number_of_neighbours(25));
  double difference = 0, error13 = 0;
  for (auto v : d.tr.finite_vertex_handles()) {
    difference = std::max(difference, std::abs(g13.at(v).x() - d.gradient_storage.at(v).x()));
    const double gx = 3 * std::cos(3 * d.x(v)) * std::cos(2 * d.y(v));
    error13 = std::max(error13, std::abs(g13.at(v).x() - gx));
  }
  EXPECT_GT(difference, 1e-8);
  EXPECT_LT(error13, 0.2); // a sane estimate of a smooth function's gradient
}

TEST(GradientLocalFit, DeterministicAcrossRuns) {
  Planar_data<Epick> d(150, 13, quadratic);
  for (auto v : d.tr.finite_vertex_handles()) d.value_storage[v] = std::exp(d.x(v) - d.y(v));
  DDT::estimate_gradients_local_fit(d.tr, d.values, d.gradients);
  const auto first = d.gradient_storage;
  DDT::estimate_gradients_local_fit(d.tr, d.values, d.gradients);
  for (auto v : d.tr.finite_vertex_handles()) {
    EXPECT_EQ(first.at(v).x(), d.gradient_storage.at(v).x());
    EXPECT_EQ(first.at(v).y(), d.gradient_storage.at(v).y());
  }
}

TEST(GradientLocalFit, TooFewPoints) {
  Planar_data<Epick> d(std::vector<std::array<double, 2>>{{{0, 0}}, {{1, 0.5}}}, linear);
  EXPECT_EQ(DDT::estimate_gradients_local_fit(d.tr, d.values, d.gradients),
            Gradient_estimation_status::too_few_neighbours);
  EXPECT_EQ(d.gradient_storage.size(), 2u);
  for (const auto& g : d.gradient_storage) EXPECT_EQ(g.second, Epick::Vector_2(0, 0));
}

TEST(GradientLocalFit, CollinearPointsGiveTheDerivativeAlongTheLine) {
  std::vector<std::array<double, 2>> points;
  for (int i = 0; i < 12; ++i) points.push_back({{0.5 * i, 0.25 * i}});
  Planar_data<Epick> d(points, linear);
  ASSERT_EQ(d.tr.dimension(), 1);
  EXPECT_EQ(DDT::estimate_gradients_local_fit(d.tr, d.values, d.gradients),
            Gradient_estimation_status::degenerate_neighbourhood);
  // minimum norm: the projection of the true gradient (-1.2, 0.7) onto the direction (2, 1)
  const double t = (-1.2 * 2 + 0.7 * 1) / 5.0;
  for (const auto& g : d.gradient_storage) {
    EXPECT_NEAR(g.second.x(), 2 * t, 1e-12);
    EXPECT_NEAR(g.second.y(), t, 1e-12);
  }
}

TEST(GradientLocalFit, FewPointsAreDampedNotGarbage) {
  // Four points: fewer than 5 neighbours per node, so QSHEP2's damping is used; linear data are
  // still reproduced (the damped quadratic terms are zero for them).
  Planar_data<Epick> d(std::vector<std::array<double, 2>>{{{0, 0}}, {{1, 0}}, {{0, 1}}, {{1, 1.2}}},
                       linear);
  EXPECT_EQ(DDT::estimate_gradients_local_fit(d.tr, d.values, d.gradients),
            Gradient_estimation_status::stabilized);
  EXPECT_LT(d.max_gradient_error(linear), 1e-12);
}

// Systems shaped as the fit's: rows of five columns with weights of mixed magnitude, some rows
// zero (neighbours at or beyond the radius), optionally the three damping rows e_1, e_2, e_3.
Eigen::Matrix<double, Eigen::Dynamic, 5> random_fit_system(Rng& random, int rows, bool damped) {
  Eigen::Matrix<double, Eigen::Dynamic, 5> a(rows + (damped ? 3 : 0), 5);
  a.setZero();
  for (int i = 0; i < rows; ++i) {
    if (i % 7 == 3)
      continue;
    const double w = std::pow(10.0, random.uniform(-6, 2));
    for (int j = 0; j < 5; ++j)
      a(i, j) = w * random.uniform(-1, 1);
  }
  for (int j = 0; damped && j < 3; ++j)
    a(rows + j, j) = 1;
  return a;
}

TEST(RenkaQuadraticFit, QrIsEigensHouseholderQrBitForBit) {
  Rng random(20261225);
  for (int trial = 0; trial < 3000; ++trial) {
    const int rows = 5 + trial % 40;
    Eigen::Matrix<double, Eigen::Dynamic, 5> a = random_fit_system(random, rows, trial % 3 == 0);
    Eigen::VectorXd b(a.rows());
    for (Eigen::Index i = 0; i < b.size(); ++i)
      b(i) = random.uniform(-1, 1) * std::abs(a.row(i).sum());
    const Eigen::HouseholderQR<Eigen::Matrix<double, Eigen::Dynamic, 5>> reference(a);
    const Eigen::Matrix<double, 5, 1> expected = reference.solve(b);
    DDT::internal::householder_triangularize<5>(a, b);
    ASSERT_TRUE((a.array() == reference.matrixQR().array()).all()) << "trial " << trial;
    const Eigen::Matrix<double, 5, 1> x = DDT::internal::solve_triangularized<5>(a, b);
    ASSERT_TRUE((x.array() == expected.array()).all()) << "trial " << trial;
  }
}

// Full rank, rank one (rows along one direction, with and without round-off), a zero column, all
// zero, one row: the Givens R factor's SVD against Eigen's Jacobi SVD of the whole system, and
// the normal equations a^T (a x - b) = 0 on the numerical range.
TEST(RenkaQuadraticFit, MinimumNormSolutionIsTheSvdSolution) {
  Rng random(20261226);
  auto entry = [&](Rng& r) { return r.uniform(-1, 1); };
  for (int trial = 0; trial < 2000; ++trial) {
    const int rows = 1 + trial % 17, kind = trial % 5;
    const double direction[2] = {entry(random), kind == 3 ? 0.0 : entry(random)};
    Eigen::Matrix<double, Eigen::Dynamic, 2> a(rows, 2);
    Eigen::VectorXd b(rows);
    for (int i = 0; i < rows; ++i) {
      const double t = kind == 4 ? 0.0 : entry(random);
      a(i, 0) = kind == 0 ? entry(random) : t * direction[0];
      a(i, 1) = kind == 0   ? entry(random)
                : kind == 1 ? t * direction[1] * (1 + 1e-13 * i)
                            : t * direction[1];
      b(i) = entry(random);
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(Eigen::MatrixXd(a),
                                          Eigen::ComputeThinU | Eigen::ComputeThinV);
    svd.setThreshold(1e-8);
    const Eigen::Vector2d expected = svd.solve(b);
    const Eigen::Vector2d x = DDT::internal::minimum_norm_solution(a, b, 1e-8);
    const double scale = 1 + expected.norm();
    ASSERT_NEAR(x(0), expected(0), 1e-10 * scale) << "trial " << trial << " kind " << kind;
    ASSERT_NEAR(x(1), expected(1), 1e-10 * scale) << "trial " << trial << " kind " << kind;
    if (kind != 1) {
      const Eigen::Vector2d normal = a.transpose() * (a * x - b);
      EXPECT_LE(normal.norm(), 1e-12 * (1 + a.norm() * a.norm() * x.norm() + a.norm() * b.norm()));
    }
    if (kind >= 2 && kind <= 3) { // rank one: x along the direction (minimum norm)
      EXPECT_NEAR(x(0) * direction[1] - x(1) * direction[0], 0.0, 1e-12 * scale);
    }
    if (kind == 4) {
      EXPECT_EQ(x, Eigen::Vector2d::Zero());
    }
  }
}

// ------------------------------------------------------------------------------------------------
// Global energy

TEST(GradientGlobalEnergy, EnergyFormMatchesTheElement) {
  // (g - a)^T Q (g - a) from the polarised zero-value form and the linear interpolant's gradient a
  // equals the element's energy for random values and gradients.
  Rng rng(21);
  typedef DDT::Clough_tocher_spline_traits_2<SC> Traits;
  const Traits traits;
  for (int trial = 0; trial < 20; ++trial) {
    std::array<std::array<double, 2>, 3> p;
    for (auto& q : p) q = {{rng.uniform(-2, 2), rng.uniform(-2, 2)}};
    const Eigen::Matrix<double, 6, 6> form = DDT::internal::clough_tocher_energy_form(p);
    std::array<double, 3> f;
    for (double& v : f) v = rng.uniform(-1, 1);
    Eigen::Matrix<double, 6, 1> g;
    for (int i = 0; i < 6; ++i) g(i) = rng.uniform(-1, 1);
    const std::array<double, 2> a = DDT::internal::linear_interpolant_gradient(p, f);
    Eigen::Matrix<double, 6, 1> x = g;
    for (int i = 0; i < 6; ++i) x(i) -= a[i % 2];
    const SC::Point_2 p0(p[0][0], p[0][1]), p1(p[1][0], p[1][1]), p2(p[2][0], p[2][1]);
    const double e = traits.compute_thin_plate_energy_object()(
        p0, p1, p2,
        traits.construct_bezier_coefficients_object()(p0, p1, p2, f[0], f[1], f[2],
                                                       SC::Vector_2(g(0), g(1)),
                                                       SC::Vector_2(g(2), g(3)),
                                                       SC::Vector_2(g(4), g(5))));
    EXPECT_NEAR(x.dot(form * x), e, 1e-10 * (1 + std::abs(e)));
    EXPECT_LT((form - form.transpose()).norm(), 1e-14 * form.norm());
    EXPECT_GT(form.ldlt().vectorD().minCoeff(), 0.0); // positive definite per face
  }
}

std::vector<std::array<double, 2>> jittered_grid(int m, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<std::array<double, 2>> points;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      points.push_back({{(i + rng.uniform(-0.3, 0.3)) / m, (j + rng.uniform(-0.3, 0.3)) / m}});
  return points;
}

TEST(GradientGlobalEnergy, ReproducesLinearFunctions) {
  // No slivers: exact to round-off.
  Planar_data<Epick> d(jittered_grid(17, 31), linear);
  EXPECT_EQ(DDT::estimate_gradients_global_energy(d.tr, d.values, d.gradients),
            Gradient_estimation_status::ok);
  EXPECT_LT(d.max_gradient_error(linear), 1e-10); // observed 1.4e-11
  EXPECT_LT(d.energy(d.gradient_storage), 1e-18);  // observed 3.6e-20
}

TEST(GradientGlobalEnergy, LinearDataOnHullSlivers) {
  // 300 random points: the Delaunay hull has slivers whose energy forms reach 1e17 (pivots from 5
  // to 1e17). In double, the polarised entries of such a form carry absolute errors of about
  // eps x 1e17 = 10, as large as the soft part of the system, so reproduction is no longer to
  // round-off (observed: 1.1e-3). A documented limitation; the estimate stays finite and close.
  Planar_data<Epick> d(300, 31, linear);
  EXPECT_EQ(DDT::estimate_gradients_global_energy(d.tr, d.values, d.gradients),
            Gradient_estimation_status::ok);
  EXPECT_LT(d.max_gradient_error(linear), 1e-2);
}

// The plain estimate (every face with weight 1) minimises the spline's thin-plate energy.
template <class K>
void check_global_energy_is_minimal(std::size_t n, int perturbations) {
  Planar_data<K> d(n, 32, quadratic);
  for (auto v : d.tr.finite_vertex_handles())
    d.value_storage[v] = quadratic.value(d.x(v), d.y(v)) + 0.3 * std::sin(5 * d.x(v) * d.y(v));
  ASSERT_EQ(DDT::estimate_gradients_global_energy(d.tr, d.values, d.gradients,
                                                  DDT::parameters::sliver_circle_ratio(0)),
            Gradient_estimation_status::ok);
  const auto best = d.gradient_storage;
  const double e_best = d.energy(best);
  EXPECT_GT(e_best, 0.0);

  const double e_exact = d.energy(d.exact_gradients(quadratic));
  EXPECT_LT(e_best, e_exact);
  ASSERT_EQ(DDT::estimate_gradients_local_fit(d.tr, d.values, d.gradients),
            Gradient_estimation_status::ok);
  const double e_local = d.energy(d.gradient_storage);
  EXPECT_LT(e_best, e_local);

  // E(g* + t u) - E(g*) = t^2 u^T A u > 0 for both signs of t (no linear term: stationarity).
  Rng rng(33);
  for (int trial = 0; trial < perturbations; ++trial) {
    std::map<typename Planar_data<K>::Vertex_handle, typename K::Vector_2> u;
    for (auto v : d.tr.finite_vertex_handles())
      u[v] = typename K::Vector_2(rng.uniform(-1, 1), rng.uniform(-1, 1));
    for (double t : {1e-3, -1e-3, 0.1, -0.1}) {
      auto g = best;
      for (auto& entry : g) entry.second = entry.second + u.at(entry.first) * typename K::FT(t);
      const double e = d.energy(g);
      EXPECT_GT(e, e_best) << "t = " << t;
    }
    // the quadratic growth: E(g* + t u) - E(g*) scales as t^2 (ratio 100 between t = 0.1 and 0.01)
    auto g1 = best, g2 = best;
    for (auto& entry : g1) entry.second = entry.second + u.at(entry.first) * typename K::FT(0.1);
    for (auto& entry : g2) entry.second = entry.second + u.at(entry.first) * typename K::FT(0.01);
    const double ratio = (d.energy(g1) - e_best) / (d.energy(g2) - e_best);
    EXPECT_NEAR(ratio, 100.0, 1e-3);
  }
}

TEST(GradientGlobalEnergy, MinimisesTheEnergySimpleCartesian) {
  check_global_energy_is_minimal<SC>(200, 3);
}
TEST(GradientGlobalEnergy, MinimisesTheEnergyEpick) { check_global_energy_is_minimal<Epick>(200, 3); }
TEST(GradientGlobalEnergy, MinimisesTheEnergyEpeck) { check_global_energy_is_minimal<Epeck>(25, 1); }

TEST(GradientGlobalEnergy, DoesNotReproduceQuadraticsButLowersTheirEnergy) {
  // What holds for quadratic data: the minimiser has natural boundary conditions, so it is not
  // the quadratic's gradient field, and its energy is strictly below the quadratic's own
  // (q_xx^2 + 2 q_xy^2 + q_yy^2) x area, which the exact gradients attain (CT reproduces
  // quadratics).
  Planar_data<Epick> d(200, 34, quadratic);
  ASSERT_EQ(DDT::estimate_gradients_global_energy(d.tr, d.values, d.gradients,
                                                  DDT::parameters::sliver_circle_ratio(0)),
            Gradient_estimation_status::ok);
  double area = 0;
  for (auto f : d.tr.finite_face_handles()) area += CGAL::to_double(d.tr.triangle(f).area());
  const double qxx = 2 * quadratic.c[3], qxy = quadratic.c[4], qyy = 2 * quadratic.c[5];
  const double analytic = (qxx * qxx + 2 * qxy * qxy + qyy * qyy) * area;
  EXPECT_NEAR(d.energy(d.exact_gradients(quadratic)), analytic, 1e-9 * analytic);
  EXPECT_LT(d.energy(d.gradient_storage), analytic * (1 - 1e-6));
  EXPECT_GT(d.max_gradient_error(quadratic), 1e-3);
}

TEST(GradientGlobalEnergy, CircleRatioOfKnownTriangles) {
  namespace I = DDT::internal;
  EXPECT_NEAR(I::circle_ratio({{{{0, 0}}, {{1, 0}}, {{0.5, std::sqrt(3.0) / 2}}}}), 0.5, 1e-15);
  // right isosceles: r = (2 - sqrt 2) / 2, R = sqrt 2 / 2
  EXPECT_NEAR(I::circle_ratio({{{{0, 0}}, {{1, 0}}, {{0, 1}}}}), std::sqrt(2.0) - 1, 1e-15);
  // the ratio does not depend on the size or the position
  EXPECT_NEAR(I::circle_ratio({{{{1e6, 3}}, {{1e6 + 1e-3, 3}}, {{1e6, 3 + 1e-3}}}}),
              std::sqrt(2.0) - 1, 1e-9);
  EXPECT_EQ(I::circle_ratio({{{{0, 0}}, {{1, 0}}, {{2, 0}}}}), 0.0);
}

/// The energy with every face of circle ratio below `threshold` weighted by (ratio / threshold)^3,
/// summed from the spline's own per-face energies (not from the estimator's energy forms).
template <class Data, class Gradients>
double weighted_energy(const Data& d, const Gradients& g, double threshold) {
  typedef boost::associative_property_map<std::map<typename Data::Vertex_handle, Epick::Vector_2>>
      Map;
  Gradients copy = g;
  DDT::Clough_tocher_interpolant_2<typename Data::Triangulation, decltype(d.values), Map> s(
      d.tr, d.values, Map(copy));
  const DDT::Clough_tocher_spline_traits_2<Epick> traits;
  double e = 0;
  for (auto f : d.tr.finite_face_handles()) {
    std::array<std::array<double, 2>, 3> p;
    for (int i = 0; i < 3; ++i)
      p[i] = {{Data::x(f->vertex(i)), Data::y(f->vertex(i))}};
    const double ratio = DDT::internal::circle_ratio(p);
    const double w = ratio < threshold ? std::pow(ratio / threshold, 3) : 1.0;
    e += w * traits.compute_thin_plate_energy_object()(f->vertex(0)->point(), f->vertex(1)->point(),
                                                       f->vertex(2)->point(), s.coefficients(f));
  }
  return e;
}

TEST(GradientGlobalEnergy, SliverWeightedEstimateMinimisesTheWeightedEnergy) {
  Planar_data<Epick> d(300, 35, quadratic);
  for (auto v : d.tr.finite_vertex_handles())
    d.value_storage[v] = quadratic.value(d.x(v), d.y(v)) + 0.3 * std::sin(5 * d.x(v) * d.y(v));
  ASSERT_EQ(DDT::estimate_gradients_global_energy(d.tr, d.values, d.gradients),
            Gradient_estimation_status::ok); // default threshold 0.01
  const auto best = d.gradient_storage;
  const double e_best = weighted_energy(d, best, 0.01);
  Rng rng(36);
  for (int trial = 0; trial < 3; ++trial)
    for (double t : {1e-2, -1e-2}) {
      auto g = best;
      for (auto& entry : g)
        entry.second = entry.second + Epick::Vector_2(rng.uniform(-1, 1), rng.uniform(-1, 1)) * t;
      EXPECT_GT(weighted_energy(d, g, 0.01), e_best) << "t = " << t;
    }
  // the plain estimate has a lower plain energy and a higher weighted one
  Planar_data<Epick> plain(300, 35, quadratic);
  plain.value_storage.clear();
  for (auto v : plain.tr.finite_vertex_handles())
    plain.value_storage[v] =
        quadratic.value(plain.x(v), plain.y(v)) + 0.3 * std::sin(5 * plain.x(v) * plain.y(v));
  ASSERT_EQ(DDT::estimate_gradients_global_energy(plain.tr, plain.values, plain.gradients,
                                                  DDT::parameters::sliver_circle_ratio(0)),
            Gradient_estimation_status::ok);
  EXPECT_LT(plain.energy(plain.gradient_storage), d.energy(best));
  EXPECT_GT(weighted_energy(plain, plain.gradient_storage, 0.01), e_best);
}

/// Whether the default sliver weights change the estimate of `d` (they must iff `d` has a face of
/// circle ratio below 0.01): the number of vertices whose gradient is the same bit for bit.
void expect_weights_change_gradients_iff_slivers(Planar_data<Epick>& d, bool has_slivers) {
  double smallest_ratio = 1;
  for (auto f : d.tr.finite_face_handles()) {
    std::array<std::array<double, 2>, 3> p;
    for (int i = 0; i < 3; ++i)
      p[i] = {{d.x(f->vertex(i)), d.y(f->vertex(i))}};
    smallest_ratio = std::min(smallest_ratio, DDT::internal::circle_ratio(p));
  }
  ASSERT_EQ(smallest_ratio < 0.01, has_slivers) << smallest_ratio;
  ASSERT_EQ(DDT::estimate_gradients_global_energy(d.tr, d.values, d.gradients),
            Gradient_estimation_status::ok);
  const auto weighted = d.gradient_storage;
  ASSERT_EQ(DDT::estimate_gradients_global_energy(d.tr, d.values, d.gradients,
                                                  DDT::parameters::sliver_circle_ratio(0)),
            Gradient_estimation_status::ok);
  std::size_t same = 0;
  for (const auto& [v, g] : weighted)
    same += (g == d.gradient_storage.at(v));
  if (has_slivers)
    EXPECT_LT(same, weighted.size());
  else
    EXPECT_EQ(same, weighted.size());
}

TEST(GradientGlobalEnergy, SliverWeightsChangeNothingWithoutSlivers) {
  // a grid (right isosceles triangles, circle ratio sqrt 2 - 1): every weight is 1; 1000 random
  // nodes have hull slivers
  std::vector<std::array<double, 2>> points;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      points.push_back({{i / 11.0, j / 11.0}});
  Planar_data<Epick> grid(points, quadratic);
  expect_weights_change_gradients_iff_slivers(grid, false);
  Planar_data<Epick> scattered(1000, 37, quadratic);
  expect_weights_change_gradients_iff_slivers(scattered, true);
}

TEST(GradientGlobalEnergy, DegenerateInputs) {
  Planar_data<Epick> two(std::vector<std::array<double, 2>>{{{0, 0}}, {{1, 0}}}, linear);
  EXPECT_EQ(DDT::estimate_gradients_global_energy(two.tr, two.values, two.gradients),
            Gradient_estimation_status::too_few_neighbours);
  EXPECT_EQ(two.gradient_storage.size(), 2u);
  std::vector<std::array<double, 2>> points;
  for (int i = 0; i < 5; ++i) points.push_back({{double(i), 2.0 * i}});
  Planar_data<Epick> collinear(points, linear);
  EXPECT_EQ(DDT::estimate_gradients_global_energy(collinear.tr, collinear.values,
                                                  collinear.gradients),
            Gradient_estimation_status::too_few_neighbours);
  for (const auto& g : collinear.gradient_storage) EXPECT_EQ(g.second, Epick::Vector_2(0, 0));
  // a single triangle: 6 unknowns, well posed
  Planar_data<Epick> one(std::vector<std::array<double, 2>>{{{0, 0}}, {{1, 0}}, {{0.2, 1}}},
                         linear);
  EXPECT_EQ(DDT::estimate_gradients_global_energy(one.tr, one.values, one.gradients),
            Gradient_estimation_status::ok);
  EXPECT_LT(one.max_gradient_error(linear), 1e-12);
}

// ------------------------------------------------------------------------------------------------
// Minimum curvature

// The network functional, coded independently: sum over edges of int_0^L h''(s)^2 ds of the cubic
// Hermite interpolant, with h''(s) sampled exactly by 3-point Gauss quadrature (h''^2 is a
// quadratic polynomial).
template <class Data, class Gradients>
double network_functional(const Data& d, const Gradients& g) {
  double total = 0;
  for (auto e : d.tr.finite_edges()) {
    auto a = e.first->vertex(d.tr.cw(e.second)), b = e.first->vertex(d.tr.ccw(e.second));
    const double ex = d.x(b) - d.x(a), ey = d.y(b) - d.y(a), l = std::sqrt(ex * ex + ey * ey);
    const double f0 = CGAL::to_double(d.value_storage.at(a));
    const double f1 = CGAL::to_double(d.value_storage.at(b));
    const double d0 = (CGAL::to_double(g.at(a).x()) * ex + CGAL::to_double(g.at(a).y()) * ey) / l;
    const double d1 = (CGAL::to_double(g.at(b).x()) * ex + CGAL::to_double(g.at(b).y()) * ey) / l;
    // h(t) on t in [0, 1] with h'(s) = h_t / l: second derivative of the Hermite basis
    auto second = [&](double t) {
      const double h00 = 12 * t - 6, h10 = 6 * t - 4, h01 = 6 - 12 * t, h11 = 6 * t - 2;
      return (h00 * f0 + h10 * l * d0 + h01 * f1 + h11 * l * d1) / (l * l);
    };
    const double r = std::sqrt(0.6);
    const double nodes[3] = {0.5 - 0.5 * r, 0.5, 0.5 + 0.5 * r};
    const double weights[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
    for (int i = 0; i < 3; ++i) total += weights[i] * l * second(nodes[i]) * second(nodes[i]);
  }
  return total;
}

TEST(GradientMinimumCurvature, ReproducesLinearFunctions) {
  Planar_data<Epick> d(300, 41, linear);
  EXPECT_EQ(DDT::estimate_gradients_minimum_curvature(
                d.tr, d.values, d.gradients,
                DDT::parameters::convergence_tolerance(1e-13).number_of_iterations(5000)),
            Gradient_estimation_status::ok);
  EXPECT_LT(d.max_gradient_error(linear), 1e-10);
}

TEST(GradientMinimumCurvature, ConvergesAndMinimisesTheNetworkFunctional) {
  Planar_data<Epick> d(200, 42, quadratic);
  EXPECT_EQ(DDT::estimate_gradients_minimum_curvature(d.tr, d.values, d.gradients),
            Gradient_estimation_status::ok); // SciPy's defaults: 400 sweeps, 1e-6
  const auto loose = d.gradient_storage;
  ASSERT_EQ(DDT::estimate_gradients_minimum_curvature(
                d.tr, d.values, d.gradients,
                DDT::parameters::convergence_tolerance(1e-12).number_of_iterations(10000)),
            Gradient_estimation_status::ok);
  const auto best = d.gradient_storage;
  double change = 0;
  for (auto v : d.tr.finite_vertex_handles())
    change = std::max(change, std::abs(best.at(v).x() - loose.at(v).x()));
  EXPECT_LT(change, 1e-4); // the default tolerance is meaningful
  const double f_best = network_functional(d, best);
  EXPECT_LT(f_best, network_functional(d, d.exact_gradients(quadratic)));
  Rng rng(43);
  for (double t : {1e-3, -1e-3, 0.1}) {
    auto g = best;
    for (auto& entry : g)
      entry.second = entry.second + Epick::Vector_2(rng.uniform(-t, t), rng.uniform(-t, t));
    EXPECT_GT(network_functional(d, g), f_best);
  }
}

TEST(GradientMinimumCurvature, ReportsNonConvergence) {
  Planar_data<Epick> d(100, 44, quadratic);
  EXPECT_EQ(DDT::estimate_gradients_minimum_curvature(d.tr, d.values, d.gradients,
                                                      CGAL::parameters::number_of_iterations(2)),
            Gradient_estimation_status::not_converged);
  EXPECT_EQ(d.gradient_storage.size(), d.tr.number_of_vertices());
  Planar_data<Epick> two(std::vector<std::array<double, 2>>{{{0, 0}}, {{1, 0}}}, linear);
  EXPECT_EQ(DDT::estimate_gradients_minimum_curvature(two.tr, two.values, two.gradients),
            Gradient_estimation_status::too_few_neighbours);
}

// Optional peer: SciPy's CloughTocher2DInterpolator(...).grad on the same points. The Delaunay
// triangulation of random points is unique, so both minimise the same functional; with tight
// tolerances they agree closely. Skipped when /usr/bin/python3 with SciPy is absent.
TEST(GradientMinimumCurvature, AgreesWithScipy) {
  if (std::system("/usr/bin/python3 -c 'import scipy.interpolate' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3 with scipy not available";
  Planar_data<Epick> d(60, 45, quadratic);
  for (auto v : d.tr.finite_vertex_handles())
    d.value_storage[v] = std::sin(3 * d.x(v)) + d.y(v) * d.y(v);
  ASSERT_EQ(DDT::estimate_gradients_minimum_curvature(
                d.tr, d.values, d.gradients,
                DDT::parameters::convergence_tolerance(1e-13).number_of_iterations(100000)),
            Gradient_estimation_status::ok);
  const std::string base = ::testing::TempDir() + "ddt_gradient_scipy_" +
                           std::to_string(static_cast<long>(std::rand()));
  {
    std::ofstream out(base + ".in");
    out.precision(17);
    for (auto v : d.tr.finite_vertex_handles())
      out << d.x(v) << ' ' << d.y(v) << ' ' << CGAL::to_double(d.value_storage.at(v)) << '\n';
  }
  const std::string script =
      "import numpy as np, sys\n"
      "from scipy.interpolate import CloughTocher2DInterpolator\n"
      "a = np.loadtxt(sys.argv[1])\n"
      "ip = CloughTocher2DInterpolator(a[:, :2], a[:, 2], tol=1e-13, maxiter=100000)\n"
      "np.savetxt(sys.argv[2], ip.grad.reshape(-1, 2), fmt='%.17g')\n";
  {
    std::ofstream out(base + ".py");
    out << script;
  }
  const std::string command = "/usr/bin/python3 " + base + ".py " + base + ".in " + base + ".out";
  if (std::system(command.c_str()) != 0) GTEST_SKIP() << "scipy run failed (no .grad?)";
  std::ifstream in(base + ".out");
  double worst = 0;
  std::size_t count = 0;
  for (auto v : d.tr.finite_vertex_handles()) {
    double gx, gy;
    ASSERT_TRUE(static_cast<bool>(in >> gx >> gy));
    worst = std::max(worst, std::max(std::abs(gx - d.gradient_storage.at(v).x()),
                                     std::abs(gy - d.gradient_storage.at(v).y())));
    ++count;
  }
  EXPECT_EQ(count, d.tr.number_of_vertices());
  EXPECT_LT(worst, 1e-8);
  std::remove((base + ".in").c_str());
  std::remove((base + ".py").c_str());
  std::remove((base + ".out").c_str());
}

// ------------------------------------------------------------------------------------------------
// Tangent plane

typedef CGAL::Surface_mesh<Epick::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;

// A cap of the unit sphere over the disk of radius 0.7 (z > 0): concentric rings of points
// (ring i at radius 0.7 i / rings, 6 i points, rotated by i), Delaunay in the plane, lifted.
Mesh hemisphere_cap(int rings) {
  CGAL::Delaunay_triangulation_2<Epick> dt;
  dt.insert(Epick::Point_2(0, 0));
  for (int i = 1; i <= rings; ++i)
    for (int j = 0; j < 6 * i; ++j) {
      const double r = 0.7 * i / rings, a = 2 * M_PI * j / (6 * i) + 0.1 * i;
      dt.insert(Epick::Point_2(r * std::cos(a), r * std::sin(a)));
    }
  Mesh mesh;
  std::map<CGAL::Delaunay_triangulation_2<Epick>::Vertex_handle, Vertex> index;
  for (auto v : dt.finite_vertex_handles()) {
    const double x = v->point().x(), y = v->point().y();
    index[v] = mesh.add_vertex(Epick::Point_3(x, y, std::sqrt(1 - x * x - y * y)));
  }
  for (auto f : dt.finite_face_handles())
    mesh.add_face(index[f->vertex(0)], index[f->vertex(1)], index[f->vertex(2)]);
  return mesh;
}

// F(p) = b . p + p^T A p (A symmetric) and its tangential gradient with the normal n.
struct Ambient {
  Eigen::Vector3d b;
  Eigen::Matrix3d a;
  double value(const Eigen::Vector3d& p) const { return b.dot(p) + p.dot(a * p); }
  Eigen::Vector3d tangential_gradient(const Eigen::Vector3d& p, Eigen::Vector3d n) const {
    n.normalize();
    const Eigen::Vector3d g = b + 2 * a * p;
    return g - g.dot(n) * n;
  }
};

Eigen::Vector3d eigen(const Epick::Point_3& p) { return {p.x(), p.y(), p.z()}; }
Eigen::Vector3d eigen(const Epick::Vector_3& p) { return {p.x(), p.y(), p.z()}; }

struct Tangent_result {
  double max_error = 0;
  Gradient_estimation_status status;
};

template <class NamedParameters>
Tangent_result tangent_errors(const Mesh& mesh, const Ambient& f, bool exact_normals,
                              double inner_radius, const NamedParameters& np_extra) {
  Mesh& m = const_cast<Mesh&>(mesh);
  auto vmap = m.add_property_map<Vertex, double>("v:value", 0).first;
  auto gmap = m.add_property_map<Vertex, Epick::Vector_3>("v:gradient").first;
  auto nmap = m.add_property_map<Vertex, Epick::Vector_3>("v:exact_normal").first;
  for (Vertex v : vertices(m)) {
    vmap[v] = f.value(eigen(m.point(v)));
    nmap[v] = m.point(v) - CGAL::ORIGIN;
  }
  Tangent_result r;
  if (exact_normals)
    r.status = DDT::estimate_gradients_tangent_plane(m, vmap, gmap, np_extra.vertex_normal_map(nmap));
  else
    r.status = DDT::estimate_gradients_tangent_plane(m, vmap, gmap, np_extra);
  for (Vertex v : vertices(m)) {
    const Eigen::Vector3d p = eigen(m.point(v));
    if (std::hypot(p(0), p(1)) > inner_radius) continue;
    const Eigen::Vector3d n =
        exact_normals ? p : eigen(CGAL::Polygon_mesh_processing::compute_vertex_normal(v, m));
    const Eigen::Vector3d g = eigen(gmap[v]);
    r.max_error = std::max(r.max_error, (g - f.tangential_gradient(p, n)).norm());
    EXPECT_LT(std::abs(g.dot(n.normalized())), 1e-12); // the estimate is tangential
  }
  m.remove_property_map(vmap);
  m.remove_property_map(gmap);
  m.remove_property_map(nmap);
  return r;
}

const Ambient linear_ambient{Eigen::Vector3d(0.4, -1.3, 0.9), Eigen::Matrix3d::Zero()};
Ambient quadratic_ambient() {
  Eigen::Matrix3d a;
  a << 0.8, -0.3, 0.2, -0.3, -0.5, 0.45, 0.2, 0.45, 0.6;
  return {Eigen::Vector3d(0.4, -1.3, 0.9), a};
}

TEST(GradientTangentPlane, LinearAmbientFunctionsToRoundOff) {
  const Mesh mesh = hemisphere_cap(6);
  const auto linear_fit = DDT::parameters::tangent_plane_fit(DDT::Tangent_plane_fit::linear);
  // with the exact sphere normals and with the mesh's own vertex normals (PMP's), each compared
  // with the projection of the ambient gradient to its own tangent plane; all vertices
  for (bool exact : {true, false}) {
    const Tangent_result r = tangent_errors(mesh, linear_ambient, exact, 1.0, linear_fit);
    EXPECT_EQ(r.status, Gradient_estimation_status::ok);
    EXPECT_LT(r.max_error, 1e-11) << "exact normals: " << exact;
  }
  // the 1-ring suffices for the 3-unknown linear fit
  const Tangent_result r1 = tangent_errors(
      mesh, linear_ambient, true, 1.0,
      DDT::parameters::number_of_rings(1, DDT::parameters::tangent_plane_fit(
                                              DDT::Tangent_plane_fit::linear)));
  EXPECT_EQ(r1.status, Gradient_estimation_status::ok);
  EXPECT_LT(r1.max_error, 1e-11);
}

TEST(GradientTangentPlane, QuadraticFitIsExactOnAPlaneForQuadratics) {
  // planar mesh z = 0, f quadratic in (x, y): the quadratic tangent-plane fit is exact.
  Mesh mesh;
  Rng rng(51);
  CGAL::Delaunay_triangulation_2<Epick> dt;
  for (int i = 0; i < 150; ++i) dt.insert(Epick::Point_2(rng.uniform(0, 1), rng.uniform(0, 1)));
  std::map<CGAL::Delaunay_triangulation_2<Epick>::Vertex_handle, Vertex> index;
  for (auto v : dt.finite_vertex_handles())
    index[v] = mesh.add_vertex(Epick::Point_3(v->point().x(), v->point().y(), 0));
  for (auto f : dt.finite_face_handles())
    mesh.add_face(index[f->vertex(0)], index[f->vertex(1)], index[f->vertex(2)]);
  auto vmap = mesh.add_property_map<Vertex, double>("v:value", 0).first;
  auto gmap = mesh.add_property_map<Vertex, Epick::Vector_3>("v:gradient").first;
  for (Vertex v : vertices(mesh)) vmap[v] = quadratic.value(mesh.point(v).x(), mesh.point(v).y());
  EXPECT_EQ(DDT::estimate_gradients_tangent_plane(mesh, vmap, gmap),
            Gradient_estimation_status::ok);
  double worst = 0;
  for (Vertex v : vertices(mesh)) {
    const auto g = quadratic.gradient(mesh.point(v).x(), mesh.point(v).y());
    worst = std::max({worst, std::abs(gmap[v].x() - g[0]), std::abs(gmap[v].y() - g[1]),
                      std::abs(gmap[v].z())});
  }
  EXPECT_LT(worst, 1e-11);
}

TEST(GradientTangentPlane, QuadraticsConvergeUnderRefinement) {
  // Interior vertices (|(x, y)| <= 0.5, away from the rim), exact normals: the quadratic fit is
  // second order (observed ratios 4.2, 4.1 per halving), the linear one first order.
  const Ambient f = quadratic_ambient();
  const Mesh coarse = hemisphere_cap(8), fine = hemisphere_cap(16), finest = hemisphere_cap(32);
  const auto quadratic_fit = DDT::parameters::tangent_plane_fit(DDT::Tangent_plane_fit::quadratic);
  const Tangent_result qc = tangent_errors(coarse, f, true, 0.5, quadratic_fit);
  const Tangent_result qf = tangent_errors(fine, f, true, 0.5, quadratic_fit);
  EXPECT_EQ(qc.status, Gradient_estimation_status::ok);
  EXPECT_EQ(qf.status, Gradient_estimation_status::ok);
  EXPECT_LT(qc.max_error, 0.05);
  EXPECT_GT(qc.max_error / qf.max_error, 3.0) << qc.max_error << " " << qf.max_error;
  const auto linear_fit = DDT::parameters::tangent_plane_fit(DDT::Tangent_plane_fit::linear);
  const Tangent_result lc = tangent_errors(coarse, f, true, 0.5, linear_fit);
  const Tangent_result lf = tangent_errors(fine, f, true, 0.5, linear_fit);
  const Tangent_result lff = tangent_errors(finest, f, true, 0.5, linear_fit);
  const Tangent_result qff = tangent_errors(finest, f, true, 0.5, quadratic_fit);
  // observed 0.033, 0.023, 0.012: first order, reached after the first refinement
  EXPECT_GT(lf.max_error / lff.max_error, 1.6) << lf.max_error << " " << lff.max_error;
  EXPECT_GT(lc.max_error, lf.max_error);
  EXPECT_GT(qf.max_error / qff.max_error, 3.0) << qf.max_error << " " << qff.max_error;
  // with the mesh's own normals too (PMP), still converging
  const Tangent_result pc = tangent_errors(coarse, f, false, 0.5, quadratic_fit);
  const Tangent_result pf = tangent_errors(fine, f, false, 0.5, quadratic_fit);
  EXPECT_GT(pc.max_error / pf.max_error, 1.7) << pc.max_error << " " << pf.max_error;
}

TEST(GradientTangentPlane, DegenerateNeighbourhoods) {
  // A lone triangle with the 1-ring and the quadratic model: 2 neighbours, linear fallback.
  Mesh mesh;
  const Vertex a = mesh.add_vertex(Epick::Point_3(0, 0, 0));
  const Vertex b = mesh.add_vertex(Epick::Point_3(1, 0, 0));
  const Vertex c = mesh.add_vertex(Epick::Point_3(0, 1, 0));
  mesh.add_face(a, b, c);
  const Vertex isolated = mesh.add_vertex(Epick::Point_3(5, 5, 5));
  auto vmap = mesh.add_property_map<Vertex, double>("v:value", 0).first;
  auto gmap = mesh.add_property_map<Vertex, Epick::Vector_3>("v:gradient").first;
  for (Vertex v : vertices(mesh)) vmap[v] = 2 * mesh.point(v).x() - mesh.point(v).y();
  const auto status = DDT::estimate_gradients_tangent_plane(mesh, vmap, gmap);
  EXPECT_EQ(status, Gradient_estimation_status::too_few_neighbours); // the isolated vertex
  EXPECT_EQ(gmap[isolated], Epick::Vector_3(0, 0, 0));
  for (Vertex v : {a, b, c}) {
    EXPECT_NEAR(gmap[v].x(), 2.0, 1e-12);
    EXPECT_NEAR(gmap[v].y(), -1.0, 1e-12);
  }
}

} // namespace gradient_estimation_test
