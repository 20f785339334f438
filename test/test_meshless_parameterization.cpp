// Tests of meshless_parameterize() (Floater-Reimers meshless parameterization of point clouds).

#include <CGAL/Data_dependent_triangulation/meshless_parameterization.h>

#include "test_random.h"

#include <gtest/gtest.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace meshless_parameterization_test {

namespace DDT = CGAL::Data_dependent_triangulation;
typedef CGAL::Simple_cartesian<double> SC;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Exact_predicates_exact_constructions_kernel Epeck;
typedef DDT::Meshless_parameterization_status Status;

/// A disk-like sample: `rim` points on the unit circle (ccw, slightly jittered angles) and
/// `inner` random points in the disk of radius 0.95, lifted by `height`, then shuffled.
/// `rim_order` receives the rim's indices in ccw order (in the shuffled array).
struct Cloud {
  std::vector<SC::Point_3> points;
  std::vector<std::size_t> rim_order;
  std::vector<std::array<double, 2>> xy;
};

Cloud make_disk_cloud(std::uint64_t seed, std::size_t rim, std::size_t inner,
                      const std::function<double(double, double)>& height) {
  Portable_rng rng(seed);
  const double pi = std::acos(-1.);
  std::vector<std::array<double, 2>> xy;
  for (std::size_t k = 0; k < rim; ++k) {
    const double angle = 2 * pi * (double(k) + rng.uniform(-0.25, 0.25)) / double(rim);
    xy.push_back({{std::cos(angle), std::sin(angle)}});
  }
  while (xy.size() < rim + inner) {
    const double x = rng.uniform(-0.95, 0.95), y = rng.uniform(-0.95, 0.95);
    if (x * x + y * y < 0.95 * 0.95)
      xy.push_back({{x, y}});
  }
  std::vector<std::size_t> permutation(xy.size());
  std::iota(permutation.begin(), permutation.end(), std::size_t(0));
  for (std::size_t i = permutation.size(); i > 1; --i)
    std::swap(permutation[i - 1], permutation[std::size_t(rng.integer(0, int(i) - 1))]);
  Cloud c;
  c.points.resize(xy.size());
  c.xy.resize(xy.size());
  std::vector<std::size_t> where(xy.size());
  for (std::size_t i = 0; i < xy.size(); ++i) {
    const std::size_t t = permutation[i]; // original index i goes to position t
    c.points[t] = SC::Point_3(xy[i][0], xy[i][1], height(xy[i][0], xy[i][1]));
    c.xy[t] = xy[i];
    where[i] = t;
  }
  for (std::size_t k = 0; k < rim; ++k)
    c.rim_order.push_back(where[k]);
  return c;
}

double saddle(double x, double y) { return x * x - y * y; }
double cap(double x, double y) { return std::sqrt(2.25 - x * x - y * y); } // sphere radius 1.5
double tilted_plane(double x, double y) { return 0.3 * x - 0.2 * y + 0.1; }

/// `loop` equals `expected` as cyclic sequences with the same direction.
bool same_cycle(const std::vector<std::size_t>& loop, const std::vector<std::size_t>& expected) {
  if (loop.size() != expected.size() || loop.empty())
    return false;
  const auto start = std::find(expected.begin(), expected.end(), loop.front());
  if (start == expected.end())
    return false;
  const std::size_t offset = std::size_t(start - expected.begin());
  for (std::size_t a = 0; a < loop.size(); ++a)
    if (loop[a] != expected[(offset + a) % expected.size()])
      return false;
  return true;
}

// ---------------------------------------------------------------------------------------------
// Independent recomputation of the local ring and of the mean value / shape-preserving weights:
// brute-force k nearest neighbours, Eigen's PCA for the plane, an own DT insertion, angle-based
// mean value weights (atan2) and barycentric coordinates by a 3x3 solve.

struct Ring {
  std::vector<std::size_t> index;
  std::vector<Eigen::Vector2d> q;
  bool closed = true;
};

Ring independent_ring(const std::vector<SC::Point_3>& pts, std::size_t i, std::size_t k) {
  std::vector<std::pair<double, std::size_t>> d;
  for (std::size_t j = 0; j < pts.size(); ++j)
    if (j != i)
      d.emplace_back(CGAL::squared_distance(pts[i], pts[j]), j);
  std::sort(d.begin(), d.end());
  d.resize(k);
  auto vec = [&](std::size_t j) { return Eigen::Vector3d(pts[j].x(), pts[j].y(), pts[j].z()); };
  Eigen::Vector3d mean = vec(i);
  for (const auto& e : d)
    mean += vec(e.second);
  mean /= double(k + 1);
  Eigen::Matrix3d cov = (vec(i) - mean) * (vec(i) - mean).transpose();
  for (const auto& e : d)
    cov += (vec(e.second) - mean) * (vec(e.second) - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d e1 = eig.eigenvectors().col(2), e2 = eig.eigenvectors().col(1);
  typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, Epick> Vb;
  typedef CGAL::Delaunay_triangulation_2<Epick, CGAL::Triangulation_data_structure_2<Vb>> Dt;
  std::vector<std::pair<Epick::Point_2, std::size_t>> input;
  input.emplace_back(Epick::Point_2(0, 0), i);
  for (const auto& e : d) {
    const Eigen::Vector3d r = vec(e.second) - vec(i);
    input.emplace_back(Epick::Point_2(r.dot(e1), r.dot(e2)), e.second);
  }
  Dt dt(input.begin(), input.end());
  Dt::Vertex_handle center;
  for (auto v : dt.finite_vertex_handles())
    if (v->info() == i)
      center = v;
  Ring ring;
  auto c = dt.incident_vertices(center), done = c;
  do {
    if (dt.is_infinite(c)) {
      ring.closed = false;
    } else {
      ring.index.push_back(c->info());
      ring.q.emplace_back(c->point().x(), c->point().y());
    }
  } while (++c != done);
  return ring;
}

std::vector<double> independent_mean_value(const Ring& r) {
  const std::size_t d = r.q.size();
  std::vector<double> angle(d), w(d);
  for (std::size_t j = 0; j < d; ++j) {
    const Eigen::Vector2d a = r.q[j], b = r.q[(j + 1) % d];
    angle[j] = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
  }
  double sum = 0;
  for (std::size_t j = 0; j < d; ++j) {
    w[j] = (std::tan(angle[(j + d - 1) % d] / 2) + std::tan(angle[j] / 2)) / r.q[j].norm();
    sum += w[j];
  }
  for (double& x : w)
    x /= sum;
  return w;
}

std::vector<double> independent_shape_preserving(const Ring& r) {
  const std::size_t d = r.q.size();
  std::vector<double> w(d, 0.);
  for (std::size_t l = 0; l < d; ++l)
    for (std::size_t a = 0; a < d; ++a) {
      const std::size_t b = (a + 1) % d;
      if (a == l || b == l)
        continue;
      Eigen::Matrix3d m;
      m << r.q[l].x(), r.q[a].x(), r.q[b].x(), r.q[l].y(), r.q[a].y(), r.q[b].y(), 1, 1, 1;
      const Eigen::Vector3d t = m.fullPivLu().solve(Eigen::Vector3d(0, 0, 1));
      if (t.minCoeff() < -1e-12)
        continue;
      w[l] += t[0] / double(d);
      w[a] += t[1] / double(d);
      w[b] += t[2] / double(d);
      break;
    }
  return w;
}

template <class P2>
double max_combination_residual(const Cloud& c, const std::vector<P2>& uv,
                                const std::vector<std::size_t>& boundary, bool mean_value) {
  std::vector<char> on_boundary(c.points.size(), 0);
  for (std::size_t i : boundary)
    on_boundary[i] = 1;
  double worst = 0;
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    if (on_boundary[i])
      continue;
    // An open ring is recomputed from 24, 48, 96 neighbours (as documented).
    Ring r = independent_ring(c.points, i, 12);
    for (std::size_t k = 24; !r.closed && k <= 96; k *= 2)
      r = independent_ring(c.points, i, k);
    EXPECT_TRUE(r.closed) << "point " << i;
    const std::vector<double> w =
        mean_value ? independent_mean_value(r) : independent_shape_preserving(r);
    double u = 0, v = 0, sum = 0;
    for (std::size_t a = 0; a < r.index.size(); ++a) {
      u += w[a] * uv[r.index[a]].x();
      v += w[a] * uv[r.index[a]].y();
      sum += w[a];
    }
    EXPECT_NEAR(sum, 1., 1e-12);
    worst = std::max(worst, std::max(std::abs(u - uv[i].x()), std::abs(v - uv[i].y())));
  }
  return worst;
}

// ---------------------------------------------------------------------------------------------

TEST(Meshless_parameterization, planar_cloud_linear_precision) {
  const Cloud c = make_disk_cloud(11, 40, 300, tilted_plane);
  // Boundary parameters: an affine image of (x, y).
  auto affine = [](const std::array<double, 2>& q) {
    return std::make_pair(0.8 * q[0] + 0.3 * q[1] + 0.1, -0.2 * q[0] + 1.1 * q[1] - 0.3);
  };
  std::vector<std::pair<double, double>> rim_uv;
  for (std::size_t i : c.rim_order)
    rim_uv.push_back(affine(c.xy[i]));
  auto error = [&](DDT::Meshless_weights weights) {
    std::vector<SC::Point_2> uv;
    const auto r = DDT::meshless_parameterize(
        c.points, uv,
        DDT::parameters::meshless_weights(
            weights, DDT::parameters::boundary_points(
                         c.rim_order, DDT::parameters::boundary_parameters(rim_uv))));
    EXPECT_EQ(r.status, Status::success) << r.message;
    double worst = 0;
    for (std::size_t i = 0; i < uv.size(); ++i) {
      const auto e = affine(c.xy[i]);
      worst = std::max(worst, std::hypot(uv[i].x() - e.first, uv[i].y() - e.second));
    }
    return worst;
  };
  EXPECT_LT(error(DDT::Meshless_weights::shape_preserving), 1e-10);
  EXPECT_LT(error(DDT::Meshless_weights::mean_value), 1e-10);
  // Distance weights have no linear precision: the same test fails for them.
  EXPECT_GT(error(DDT::Meshless_weights::uniform), 1e-3);
  EXPECT_GT(error(DDT::Meshless_weights::inverse_distance), 1e-3);
}

TEST(Meshless_parameterization, planar_cloud_exact_kernels_and_point_map) {
  // Same reproduction with Epeck input points (through a point map) and Epeck output points.
  const Cloud c = make_disk_cloud(12, 30, 150, tilted_plane);
  std::vector<std::pair<Epeck::Point_3, int>> items;
  for (const auto& q : c.points)
    items.emplace_back(Epeck::Point_3(q.x(), q.y(), q.z()), 0);
  std::vector<std::pair<double, double>> rim_uv;
  for (std::size_t i : c.rim_order)
    rim_uv.emplace_back(c.xy[i][0], c.xy[i][1]);
  std::vector<Epeck::Point_2> uv;
  const auto r = DDT::meshless_parameterize(
      items, uv,
      DDT::parameters::meshless_weights(
          DDT::Meshless_weights::mean_value,
          DDT::parameters::boundary_points(c.rim_order,
                                           DDT::parameters::boundary_parameters(rim_uv)))
          .point_map(CGAL::First_of_pair_property_map<std::pair<Epeck::Point_3, int>>())
          .geom_traits(Epeck()));
  ASSERT_EQ(r.status, Status::success) << r.message;
  ASSERT_EQ(uv.size(), c.points.size());
  double worst = 0;
  for (std::size_t i = 0; i < uv.size(); ++i)
    worst = std::max(worst, std::abs(CGAL::to_double(uv[i].x()) - c.xy[i][0]) +
                                std::abs(CGAL::to_double(uv[i].y()) - c.xy[i][1]));
  EXPECT_LT(worst, 1e-10);
  EXPECT_EQ(r.number_of_flipped_local_triangles, 0u);
  EXPECT_EQ(r.boundary, c.rim_order);
}

void check_automatic_disk(const Cloud& c, DDT::Meshless_weights weights, bool expect_no_flips) {
  std::vector<Epick::Point_2> uv;
  const auto r =
      DDT::meshless_parameterize(c.points, uv, DDT::parameters::meshless_weights(weights));
  ASSERT_EQ(r.status, Status::success) << r.message;
  ASSERT_EQ(uv.size(), c.points.size());
  EXPECT_TRUE(same_cycle(r.boundary, c.rim_order)) << "boundary of " << r.boundary.size();
  EXPECT_EQ(r.number_of_fallback_points, 0u);
  std::vector<char> on_boundary(c.points.size(), 0);
  for (std::size_t i : r.boundary) {
    on_boundary[i] = 1;
    EXPECT_NEAR(std::hypot(uv[i].x() - 0.5, uv[i].y() - 0.5), 0.5, 1e-14);
  }
  for (std::size_t i = 0; i < uv.size(); ++i)
    if (!on_boundary[i]) {
      EXPECT_LT(std::hypot(uv[i].x() - 0.5, uv[i].y() - 0.5), 0.5 - 1e-9) << i;
    }
  // Counterclockwise in uv.
  double area = 0;
  for (std::size_t a = 0; a < r.boundary.size(); ++a) {
    const auto& p = uv[r.boundary[a]];
    const auto& q = uv[r.boundary[(a + 1) % r.boundary.size()]];
    area += p.x() * q.y() - p.y() * q.x();
  }
  EXPECT_GT(area, 0.);
  EXPECT_GT(r.number_of_local_triangles, 5 * (c.points.size() - r.boundary.size()));
  if (expect_no_flips) {
    EXPECT_EQ(r.number_of_flipped_local_triangles, 0u);
  }
}

TEST(Meshless_parameterization, saddle_automatic_boundary) {
  const Cloud c = make_disk_cloud(21, 80, 420, saddle);
  check_automatic_disk(c, DDT::Meshless_weights::shape_preserving, true);
  check_automatic_disk(c, DDT::Meshless_weights::mean_value, true);
  check_automatic_disk(c, DDT::Meshless_weights::uniform, false);
}

TEST(Meshless_parameterization, spherical_cap_automatic_boundary) {
  const Cloud c = make_disk_cloud(22, 80, 420, cap);
  check_automatic_disk(c, DDT::Meshless_weights::shape_preserving, true);
  check_automatic_disk(c, DDT::Meshless_weights::mean_value, true);
}

TEST(Meshless_parameterization, uniform_random_samples_without_a_rim) {
  // Uniform random samples of a saddle over the unit disk, no points placed on the rim: the
  // boundary loop is found, runs near the rim, and the map has no flipped local triangle.
  Portable_rng rng(5);
  std::vector<SC::Point_3> p;
  while (p.size() < 1500) {
    const double x = rng.uniform(-1, 1), y = rng.uniform(-1, 1);
    if (x * x + y * y < 1)
      p.emplace_back(x, y, 0.5 * (x * x - y * y));
  }
  std::vector<SC::Point_2> uv;
  const auto r = DDT::meshless_parameterize(p, uv);
  ASSERT_EQ(r.status, Status::success) << r.message;
  EXPECT_GT(r.boundary.size(), 40u);
  // The loop stays within about two sample spacings (0.046) of the rim and goes once around it.
  double turn = 0;
  for (std::size_t k = 0; k < r.boundary.size(); ++k) {
    const SC::Point_3 &a = p[r.boundary[k]], &b = p[r.boundary[(k + 1) % r.boundary.size()]];
    EXPECT_GT(std::hypot(a.x(), a.y()), 0.85) << r.boundary[k];
    const double step = std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y());
    EXPECT_LT(std::abs(step), 0.5);
    turn += step;
  }
  EXPECT_NEAR(turn, 2 * std::acos(-1.), 1e-9);
  EXPECT_EQ(r.number_of_flipped_local_triangles, 0u);
}

TEST(Meshless_parameterization, square_domain) {
  const Cloud c = make_disk_cloud(23, 80, 420, saddle);
  std::vector<SC::Point_2> uv;
  const auto r = DDT::meshless_parameterize(
      c.points, uv, DDT::parameters::parameter_domain_border(DDT::Parameter_domain_border::square));
  ASSERT_EQ(r.status, Status::success) << r.message;
  EXPECT_TRUE(same_cycle(r.boundary, c.rim_order));
  EXPECT_EQ(r.number_of_flipped_local_triangles, 0u);
  std::vector<char> on_boundary(c.points.size(), 0);
  std::size_t corners = 0;
  for (std::size_t i : r.boundary) {
    on_boundary[i] = 1;
    const double x = uv[i].x(), y = uv[i].y();
    const bool on_side = x == 0 || x == 1 || y == 0 || y == 1;
    EXPECT_TRUE(on_side && x >= 0 && x <= 1 && y >= 0 && y <= 1) << x << " " << y;
    corners += ((x == 0 || x == 1) && (y == 0 || y == 1)) ? 1 : 0;
  }
  EXPECT_EQ(corners, 4u);
  for (std::size_t i = 0; i < uv.size(); ++i)
    if (!on_boundary[i]) {
      EXPECT_GT(std::min(uv[i].x(), uv[i].y()), 0.);
      EXPECT_LT(std::max(uv[i].x(), uv[i].y()), 1.);
    }
}

TEST(Meshless_parameterization, interior_points_are_convex_combinations) {
  const Cloud c = make_disk_cloud(31, 60, 240, saddle);
  for (bool mean_value : {true, false}) {
    std::vector<SC::Point_2> uv;
    const auto r = DDT::meshless_parameterize(
        c.points, uv,
        DDT::parameters::meshless_weights(mean_value ? DDT::Meshless_weights::mean_value
                                                     : DDT::Meshless_weights::shape_preserving));
    ASSERT_EQ(r.status, Status::success) << r.message;
    EXPECT_LT(max_combination_residual(c, uv, r.boundary, mean_value), 1e-12);
    // The other weights do not fit this uv: the check discriminates.
    EXPECT_GT(max_combination_residual(c, uv, r.boundary, !mean_value), 1e-6);
  }
}

TEST(Meshless_parameterization, inverse_distance_power_zero_is_uniform) {
  const Cloud c = make_disk_cloud(41, 50, 200, saddle);
  std::vector<SC::Point_2> a, b, d;
  DDT::meshless_parameterize(c.points, a,
                             DDT::parameters::meshless_weights(DDT::Meshless_weights::uniform));
  DDT::meshless_parameterize(
      c.points, b,
      DDT::parameters::meshless_weights(DDT::Meshless_weights::inverse_distance,
                                        DDT::parameters::inverse_distance_power(0.)));
  DDT::meshless_parameterize(
      c.points, d,
      DDT::parameters::meshless_weights(DDT::Meshless_weights::inverse_distance,
                                        DDT::parameters::inverse_distance_power(0.5)));
  ASSERT_EQ(a.size(), c.points.size());
  ASSERT_EQ(b.size(), a.size());
  ASSERT_EQ(d.size(), a.size());
  double same = 0, differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    same = std::max(same, CGAL::squared_distance(a[i], b[i]));
    differ = std::max(differ, CGAL::squared_distance(a[i], d[i]));
  }
  EXPECT_LT(same, 1e-24);
  EXPECT_GT(differ, 1e-8);
}

TEST(Meshless_parameterization, neighbor_radius_and_determinism) {
  const Cloud c = make_disk_cloud(51, 80, 420, cap);
  std::vector<SC::Point_2> a, b;
  const auto ra = DDT::meshless_parameterize(c.points, a, CGAL::parameters::neighbor_radius(0.25));
  const auto rb = DDT::meshless_parameterize(c.points, b, CGAL::parameters::neighbor_radius(0.25));
  ASSERT_EQ(ra.status, Status::success) << ra.message;
  EXPECT_TRUE(same_cycle(ra.boundary, c.rim_order));
  EXPECT_EQ(ra.number_of_flipped_local_triangles, 0u);
  EXPECT_EQ(ra.boundary, rb.boundary);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(a[i], b[i]);
  // A radius so small that some point has fewer than 3 neighbours.
  const auto rc = DDT::meshless_parameterize(c.points, b, CGAL::parameters::neighbor_radius(0.02));
  EXPECT_EQ(rc.status, Status::too_few_neighbours) << rc.message;
  EXPECT_TRUE(b.empty());
}

TEST(Meshless_parameterization, bad_input) {
  const Cloud c = make_disk_cloud(61, 40, 160, saddle);
  std::vector<SC::Point_2> uv;
  {
    std::vector<SC::Point_3> p = c.points;
    p[5] = SC::Point_3(std::nan(""), 0, 0);
    const auto r = DDT::meshless_parameterize(p, uv);
    EXPECT_EQ(r.status, Status::invalid_point);
    EXPECT_NE(r.message.find("point 5 "), std::string::npos) << r.message;
    p[5] = SC::Point_3(0, std::numeric_limits<double>::infinity(), 0);
    EXPECT_EQ(DDT::meshless_parameterize(p, uv).status, Status::invalid_point);
  }
  {
    std::vector<SC::Point_3> p = c.points;
    p[17] = p[3];
    const auto r = DDT::meshless_parameterize(p, uv);
    EXPECT_EQ(r.status, Status::duplicate_points);
    EXPECT_NE(r.message.find("point 3 "), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("point 17 "), std::string::npos) << r.message;
    EXPECT_TRUE(uv.empty());
  }
  {
    std::vector<SC::Point_3> p(c.points.begin(), c.points.begin() + 3);
    EXPECT_EQ(DDT::meshless_parameterize(p, uv).status, Status::too_few_points);
    std::vector<SC::Point_3> none;
    EXPECT_EQ(DDT::meshless_parameterize(none, uv).status, Status::too_few_points);
  }
  {
    std::vector<SC::Point_3> line;
    for (int i = 0; i < 20; ++i)
      line.emplace_back(0.5 * i, 1 + 0.25 * i, -0.125 * i);
    EXPECT_EQ(DDT::meshless_parameterize(line, uv).status, Status::collinear_points);
  }
  {
    // Two clusters far apart: the k-nearest-neighbour graph has two components.
    const Cloud d = make_disk_cloud(62, 20, 80, saddle);
    std::vector<SC::Point_3> p = c.points;
    for (const auto& q : d.points)
      p.emplace_back(q.x() + 100, q.y(), q.z());
    const auto r = DDT::meshless_parameterize(p, uv);
    EXPECT_EQ(r.status, Status::disconnected_neighbourhood_graph) << r.message;
    EXPECT_TRUE(uv.empty());
  }
  {
    const auto r =
        DDT::meshless_parameterize(c.points, uv, DDT::parameters::number_of_neighbours(2));
    EXPECT_EQ(r.status, Status::too_few_neighbours);
  }
  {
    // A straight line of points inside a cloud: their neighbourhoods are collinear.
    std::vector<SC::Point_3> p;
    for (int i = 0; i < 30; ++i)
      p.emplace_back(i, 0, 0);
    p.emplace_back(1000, 1000, 0);
    const auto r = DDT::meshless_parameterize(p, uv, DDT::parameters::number_of_neighbours(4));
    EXPECT_EQ(r.status, Status::degenerate_neighbourhood) << r.message;
  }
  {
    std::vector<std::size_t> loop = c.rim_order;
    loop.push_back(c.points.size());
    auto r = DDT::meshless_parameterize(c.points, uv, DDT::parameters::boundary_points(loop));
    EXPECT_EQ(r.status, Status::invalid_boundary) << r.message;
    loop.back() = loop.front();
    r = DDT::meshless_parameterize(c.points, uv, DDT::parameters::boundary_points(loop));
    EXPECT_EQ(r.status, Status::invalid_boundary) << r.message;
    loop.pop_back();
    r = DDT::meshless_parameterize(
        c.points, uv,
        DDT::parameters::boundary_points(
            loop, DDT::parameters::boundary_parameters({{0., 0.}, {1., 0.}, {0., 1.}})));
    EXPECT_EQ(r.status, Status::invalid_boundary) << r.message;
  }
  for (auto s : {Status::success, Status::too_few_points, Status::invalid_point,
                 Status::duplicate_points, Status::collinear_points, Status::too_few_neighbours,
                 Status::degenerate_neighbourhood, Status::disconnected_neighbourhood_graph,
                 Status::boundary_not_found, Status::invalid_boundary, Status::singular_system})
    EXPECT_GT(std::string(DDT::status_message(s)).size(), 5u);
}

TEST(Meshless_parameterization, no_closed_boundary_loop) {
  // Points on a closed surface (a sphere) have no boundary: every ring is closed.
  Portable_rng rng(71);
  std::vector<SC::Point_3> p;
  while (p.size() < 400) {
    const double x = rng.uniform(-1, 1), y = rng.uniform(-1, 1), z = rng.uniform(-1, 1);
    const double r = std::sqrt(x * x + y * y + z * z);
    if (r > 0.1 && r < 1)
      p.emplace_back(x / r, y / r, z / r);
  }
  std::vector<SC::Point_2> uv;
  const auto r = DDT::meshless_parameterize(p, uv);
  EXPECT_EQ(r.status, Status::boundary_not_found) << r.message;
}

/// The vertices of an OFF file and the set of its mesh-boundary vertices (on an edge of one face).
TEST(Meshless_parameterization, annulus_with_given_outer_boundary) {
  // An annulus: the inner rim (24 points on the circle of radius 0.4) is a second boundary loop.
  Portable_rng rng(81);
  const double pi = std::acos(-1.);
  std::vector<SC::Point_3> p;
  for (int k = 0; k < 80; ++k)
    p.emplace_back(std::cos(2 * pi * k / 80), std::sin(2 * pi * k / 80), 0);
  for (int k = 0; k < 24; ++k)
    p.emplace_back(0.4 * std::cos(2 * pi * k / 24), 0.4 * std::sin(2 * pi * k / 24), 0);
  while (p.size() < 500) {
    const double x = rng.uniform(-0.95, 0.95), y = rng.uniform(-0.95, 0.95);
    const double r = std::hypot(x, y);
    if (r < 0.95 && r > 0.45)
      p.emplace_back(x, y, 0.2 * x * y);
  }
  // Automatically, the inner rim is a second border loop: a hole, reported.
  std::vector<SC::Point_2> uv;
  const auto automatic = DDT::meshless_parameterize(p, uv);
  EXPECT_EQ(automatic.status, Status::boundary_not_found);
  EXPECT_NE(automatic.message.find("holes"), std::string::npos) << automatic.message;
  // With the outer loop given, the hole is parameterized over.
  std::vector<std::size_t> outer(80);
  std::iota(outer.begin(), outer.end(), std::size_t(0));
  const auto r = DDT::meshless_parameterize(p, uv, DDT::parameters::boundary_points(outer));
  EXPECT_EQ(r.status, Status::success) << r.message;
  EXPECT_EQ(r.boundary, outer);
  for (std::size_t i = 80; i < uv.size(); ++i)
    EXPECT_LT(std::hypot(uv[i].x() - 0.5, uv[i].y() - 0.5), 0.5);
}

std::vector<SC::Point_3> read_off_vertices(const std::string& file, std::vector<char>& boundary) {
  std::ifstream in(file);
  std::string header;
  std::size_t nv = 0, nf = 0, ne = 0;
  std::vector<SC::Point_3> p;
  if (!(in >> header) || header != "OFF" || !(in >> nv >> nf >> ne))
    return p;
  for (std::size_t i = 0; i < nv; ++i) {
    double x, y, z;
    if (!(in >> x >> y >> z))
      return {};
    p.emplace_back(x, y, z);
  }
  std::map<std::pair<std::size_t, std::size_t>, int> edges;
  for (std::size_t f = 0; f < nf; ++f) {
    std::size_t d = 0;
    in >> d;
    std::vector<std::size_t> v(d);
    for (auto& x : v)
      in >> x;
    for (std::size_t a = 0; a < d; ++a)
      ++edges[std::minmax(v[a], v[(a + 1) % d])];
  }
  boundary.assign(nv, 0);
  for (const auto& e : edges)
    if (e.second == 1)
      boundary[e.first.first] = boundary[e.first.second] = 1;
  return p;
}

TEST(Meshless_parameterization, nefertiti_vertices) {
  std::vector<char> mesh_boundary;
  const std::vector<SC::Point_3> p =
      read_off_vertices(DDT_TEST_DATA_DIR "/nefertiti.off", mesh_boundary);
  ASSERT_FALSE(p.empty()) << "test/data/nefertiti.off not found";
  ASSERT_EQ(std::count(mesh_boundary.begin(), mesh_boundary.end(), 1), 34);
  for (auto weights :
       {DDT::Meshless_weights::shape_preserving, DDT::Meshless_weights::mean_value}) {
    std::vector<SC::Point_2> uv;
    const auto r = DDT::meshless_parameterize(p, uv, DDT::parameters::meshless_weights(weights));
    ASSERT_EQ(r.status, Status::success) << r.message;
    // Measured: 28 of the 34 boundary vertices of the mesh are found (the reconstruction bridges
    // concave stretches of the boundary), and no local triangle is flipped.
    EXPECT_GE(r.boundary.size(), 28u);
    for (std::size_t i : r.boundary)
      EXPECT_TRUE(mesh_boundary[i]) << i;
    EXPECT_EQ(r.number_of_flipped_local_triangles, 0u);
    std::cout << "nefertiti: boundary " << r.boundary.size() << ", other candidates "
              << r.number_of_other_boundary_candidates << ", flipped "
              << r.number_of_flipped_local_triangles << " of " << r.number_of_local_triangles
              << "\n";
  }
}

// --- Scale work (issue 12): parallel runs, the iterative solve, the orientation heap.

/// The reconstruction default weights on `c` with the concurrency tag and linear solver given.
template <class ConcurrencyTag>
DDT::Meshless_parameterization_result
parameterize_with(const Cloud& c, std::vector<Epick::Point_2>& uv,
                  DDT::Meshless_linear_solver solver = DDT::Meshless_linear_solver::automatic) {
  return DDT::meshless_parameterize<ConcurrencyTag>(
      c.points, uv,
      DDT::parameters::number_of_neighbours(16,
                                            DDT::parameters::parameter_domain_border(
                                                DDT::Parameter_domain_border::square,
                                                DDT::parameters::meshless_linear_solver(solver))));
}

/// A cloud with noise of the order of the spacing: folded rings, fallback weights and enlarged
/// rings all occur.
Cloud noisy_saddle_cloud() {
  Portable_rng rng(77);
  Cloud c = make_disk_cloud(21, 80, 1500, saddle);
  for (SC::Point_3& q : c.points)
    q = SC::Point_3(q.x(), q.y(), q.z() + rng.uniform(-0.015, 0.015));
  return c;
}

#ifdef CGAL_LINKED_WITH_TBB
TEST(Meshless_parameterization, parallel_equals_sequential_bit_for_bit) {
  for (const Cloud& c : {make_disk_cloud(31, 50, 1500, cap), noisy_saddle_cloud()}) {
    std::vector<Epick::Point_2> sequential, parallel;
    const auto s = parameterize_with<CGAL::Sequential_tag>(c, sequential);
    const auto p = parameterize_with<CGAL::Parallel_tag>(c, parallel);
    ASSERT_EQ(s.status, Status::success) << s.message;
    ASSERT_EQ(p.status, Status::success) << p.message;
    ASSERT_EQ(parallel.size(), sequential.size());
    for (std::size_t i = 0; i < sequential.size(); ++i)
      ASSERT_TRUE(parallel[i] == sequential[i]) << "point " << i;
    EXPECT_EQ(p.boundary, s.boundary);
    EXPECT_EQ(p.number_of_fallback_points, s.number_of_fallback_points);
    EXPECT_EQ(p.number_of_flipped_local_triangles, s.number_of_flipped_local_triangles);
    EXPECT_EQ(p.number_of_local_triangles, s.number_of_local_triangles);
  }
}
#endif

// With Parallel_tag the errors and messages are those of the sequential run, in its order (a
// disconnected or degenerate cloud reports that, not its boundary; a closed one reports its
// missing boundary).
#ifdef CGAL_LINKED_WITH_TBB
TEST(Meshless_parameterization, parallel_reports_the_errors_of_the_sequential_run) {
  std::vector<std::vector<SC::Point_3>> clouds;
  const Cloud disk = make_disk_cloud(63, 20, 80, saddle);
  clouds.push_back(disk.points);
  for (const auto& q : make_disk_cloud(64, 20, 80, saddle).points)
    clouds.back().emplace_back(q.x() + 100, q.y(), q.z()); // two components
  clouds.emplace_back();
  for (int i = 0; i < 30; ++i)
    clouds.back().emplace_back(i, 0, 0); // collinear neighbourhoods
  clouds.back().emplace_back(1000, 1000, 0);
  Portable_rng rng(72);
  clouds.emplace_back();
  while (clouds.back().size() < 400) { // a sphere: no border
    const double x = rng.uniform(-1, 1), y = rng.uniform(-1, 1), z = rng.uniform(-1, 1);
    const double r = std::sqrt(x * x + y * y + z * z);
    if (r > 0.1 && r < 1)
      clouds.back().emplace_back(x / r, y / r, z / r);
  }
  const std::array<Status, 3> expected = {{Status::disconnected_neighbourhood_graph,
                                           Status::degenerate_neighbourhood,
                                           Status::boundary_not_found}};
  for (std::size_t c = 0; c < clouds.size(); ++c) {
    std::vector<SC::Point_2> uv;
    const auto np = DDT::parameters::number_of_neighbours(c == 1 ? 4 : 12);
    const auto s = DDT::meshless_parameterize<CGAL::Sequential_tag>(clouds[c], uv, np);
    const auto p = DDT::meshless_parameterize<CGAL::Parallel_tag>(clouds[c], uv, np);
    EXPECT_EQ(s.status, expected[c]) << s.message;
    EXPECT_EQ(p.status, s.status);
    EXPECT_EQ(p.message, s.message);
    EXPECT_TRUE(uv.empty());
  }
}
#endif

// The iterative solve stops at a relative residual of 1e-12 (2-norm); the matrix is a
// well-conditioned M-matrix at this size, so the parameter points agree with the LU solve to
// 1e-9 (a thousandth of a millionth of the domain), and the quality counts are the same.
TEST(Meshless_parameterization, iterative_solve_equals_lu_within_its_tolerance) {
  const Cloud c = make_disk_cloud(41, 60, 2500, saddle);
  std::vector<Epick::Point_2> lu, iterative;
  const auto a =
      parameterize_with<CGAL::Sequential_tag>(c, lu, DDT::Meshless_linear_solver::sparse_lu);
  const auto b =
      parameterize_with<CGAL::Sequential_tag>(c, iterative, DDT::Meshless_linear_solver::iterative);
  ASSERT_EQ(a.status, Status::success) << a.message;
  ASSERT_EQ(b.status, Status::success) << b.message;
  double largest = 0;
  for (std::size_t i = 0; i < lu.size(); ++i)
    largest = std::max(largest, std::sqrt(CGAL::squared_distance(lu[i], iterative[i])));
  EXPECT_LT(largest, 1e-9);
  EXPECT_GT(largest, 0.); // it really iterated
  EXPECT_EQ(a.number_of_flipped_local_triangles, b.number_of_flipped_local_triangles);
}

// The default solve (nested dissection where METIS is linked) and the COLAMD-ordered LU are both
// direct solves of the same system: the parameter points agree to rounding (1e-12 of the
// domain), and the default is the named nested-dissection solve bit for bit.
TEST(Meshless_parameterization, default_solve_equals_colamd_lu_to_rounding) {
  const Cloud c = make_disk_cloud(41, 60, 2500, saddle);
  std::vector<Epick::Point_2> automatic, nested, colamd;
  const auto a = parameterize_with<CGAL::Sequential_tag>(c, automatic);
  const auto b = parameterize_with<CGAL::Sequential_tag>(
      c, nested, DDT::Meshless_linear_solver::nested_dissection_lu);
  const auto d =
      parameterize_with<CGAL::Sequential_tag>(c, colamd, DDT::Meshless_linear_solver::sparse_lu);
  ASSERT_EQ(a.status, Status::success) << a.message;
  ASSERT_EQ(b.status, Status::success) << b.message;
  ASSERT_EQ(d.status, Status::success) << d.message;
  ASSERT_EQ(automatic.size(), colamd.size());
  double largest = 0;
  for (std::size_t i = 0; i < automatic.size(); ++i) {
    ASSERT_TRUE(automatic[i] == nested[i]) << i;
    largest = std::max(largest, std::sqrt(CGAL::squared_distance(automatic[i], colamd[i])));
  }
  EXPECT_LT(largest, 1e-12);
  EXPECT_EQ(a.number_of_flipped_local_triangles, d.number_of_flipped_local_triangles);
}

/// The former orientation pass: lazy Prim with a heap of all candidate edges.
std::vector<int>
lazy_prim_signs(const DDT::internal::Meshless_index_lists& graph,
                const std::vector<DDT::internal::Meshless_kernel::Vector_3>& normals) {
  std::vector<int> sign(graph.size(), 0);
  std::priority_queue<std::pair<double, std::pair<std::size_t, std::size_t>>> queue;
  auto push = [&](std::size_t i) {
    for (const std::size_t* j = graph.begin(i); j != graph.end(i); ++j)
      if (sign[*j] == 0)
        queue.push({std::abs(normals[i] * normals[*j]), {i, *j}});
  };
  sign[0] = 1;
  push(0);
  while (!queue.empty()) {
    const auto top = queue.top();
    queue.pop();
    const std::size_t i = top.second.first, j = top.second.second;
    if (sign[j] != 0)
      continue;
    sign[j] = normals[i] * normals[j] >= 0 ? sign[i] : -sign[i];
    push(j);
  }
  return sign;
}

// The indexed heap picks the same tree edges as the lazy heap, ties included (normals drawn from
// a few directions, so that many |n_i . n_j| are equal).
TEST(Meshless_parameterization, normal_orientation_heap_equals_lazy_prim) {
  Portable_rng rng(5);
  for (int round = 0; round < 20; ++round) {
    const std::size_t n = 300;
    std::vector<std::vector<std::size_t>> lists(n);
    for (std::size_t i = 1; i < n; ++i)
      lists[i].push_back(std::size_t(rng.integer(0, int(i) - 1))); // connected
    for (int e = 0; e < 900; ++e)
      lists[std::size_t(rng.integer(0, int(n) - 1))].push_back(
          std::size_t(rng.integer(0, int(n) - 1)));
    DDT::internal::Meshless_index_lists neighbours;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j : lists[i])
        if (j != i)
          neighbours.items.push_back(j);
      neighbours.offsets.push_back(neighbours.items.size());
    }
    const DDT::internal::Meshless_index_lists graph = DDT::internal::symmetrized(neighbours);
    std::vector<DDT::internal::Meshless_kernel::Vector_3> normals(n);
    for (auto& v : normals) {
      const int d = rng.integer(0, 3);
      const double s = rng.integer(0, 1) ? 1 : -1;
      v = {s * (d == 0 ? 1. : 0.6), s * (d == 1 ? 0.8 : 0.), s * (d == 2 ? 0.8 : 0.)};
    }
    ASSERT_EQ(DDT::internal::propagated_normal_signs(graph, normals),
              lazy_prim_signs(graph, normals))
        << "round " << round;
  }
}

// The advancing front's priority depends on the facet's points only (CGAL 5.5 takes equal
// priorities in the order of heap addresses): the same facet seen from its two cells, with its
// points in another order, gets the same value, within a relative 2^-32 above the radius; two
// facets of equal radius get different values.
struct Fake_vertex {
  CGAL::Epick::Point_3 p;
  const CGAL::Epick::Point_3& point() const { return p; }
};
struct Fake_cell {
  std::array<const Fake_vertex*, 4> v;
  const Fake_vertex* vertex(int i) const { return v[std::size_t(i)]; }
};
struct Fake_front {
  double radius;
  double infinity() const { return std::numeric_limits<double>::infinity(); }
  double smallest_radius_delaunay_sphere(const Fake_cell*, int) const { return radius; }
};

TEST(Meshless_parameterization, front_priorities_depend_on_the_facet_not_on_addresses) {
  const Fake_vertex a{{0, 0, 0}}, b{{1, 0, 0}}, c{{0, 1, 0}}, d{{0, 0, 1}}, e{{0, 0, -1}};
  const Fake_cell first{{{&a, &b, &c, &d}}}, second{{{&e, &c, &a, &b}}}; // facet abc in both
  const DDT::internal::Bounded_perimeter_priority priority{100};
  const Fake_front front{0.75};
  const Fake_cell* one = &first;
  const Fake_cell* other = &second;
  const double p1 = priority(front, one, 3), p2 = priority(front, other, 0);
  EXPECT_EQ(p1, p2);
  EXPECT_GE(p1, 0.75);
  EXPECT_LE(p1, 0.75 * (1 + 0x1p-32));
  const double p3 = priority(front, one, 0); // facet bcd, the same radius
  EXPECT_NE(p1, p3);
  EXPECT_GE(p3, 0.75);
  // Facets longer than the bound are refused, whatever their radius.
  const DDT::internal::Bounded_perimeter_priority tight{1};
  EXPECT_EQ(tight(front, one, 3), front.infinity());
}

} // namespace meshless_parameterization_test
