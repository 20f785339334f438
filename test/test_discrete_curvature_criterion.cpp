// Discrete_curvature_criterion_3: the local change of cost against an independent brute-force
// global cost, certified angle enclosures against MPFR, and optimize_triangle_mesh() on planar,
// lifted, sphere and cylinder meshes.

#include <CGAL/Data_dependent_triangulation/Discrete_curvature_criterion_3.h>
#include <CGAL/Data_dependent_triangulation/internal/Mean_curvature_double_stage.h>
#include <CGAL/Data_dependent_triangulation/optimize_triangle_mesh.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/convex_hull_3.h>

#include <gtest/gtest.h>
#include <mpfr.h>

#include "test_random.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <vector>

namespace discrete_curvature_criterion_test {

namespace DDT = CGAL::Data_dependent_triangulation;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Exact_predicates_exact_constructions_kernel Epeck;
typedef CGAL::Simple_cartesian<double> Sc;
typedef DDT::Discrete_curvature_cost Cost;

const std::array<Cost, 4> all_costs = {{Cost::absolute_mean_curvature,
                                        Cost::absolute_gaussian_curvature, Cost::absolute_curvature,
                                        Cost::total_curvature}};

const char* name(Cost cost) {
  switch (cost) {
  case Cost::absolute_mean_curvature:
    return "absolute_mean_curvature";
  case Cost::absolute_gaussian_curvature:
    return "absolute_gaussian_curvature";
  case Cost::absolute_curvature:
    return "absolute_curvature";
  case Cost::total_curvature:
    return "total_curvature";
  }
  return "";
}

// ------------------------------------------------------------------------------------------------
// Meshes

// The Delaunay triangulation (Epick) of random points in the unit square, lifted to z = f(x, y).
template <class K>
CGAL::Surface_mesh<typename K::Point_3>
lifted_delaunay_mesh(int n, std::uint64_t seed, const std::function<double(double, double)>& f) {
  typedef CGAL::Delaunay_triangulation_2<Epick> Dt;
  Portable_rng rng(seed);
  std::vector<Epick::Point_2> points;
  for (int i = 0; i < n; ++i)
    points.emplace_back(rng.uniform(0, 1), rng.uniform(0, 1));
  Dt dt(points.begin(), points.end());
  CGAL::Surface_mesh<typename K::Point_3> mesh;
  std::map<Dt::Vertex_handle, typename CGAL::Surface_mesh<typename K::Point_3>::Vertex_index> index;
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) {
    const double x = v->point().x(), y = v->point().y();
    index[v] = mesh.add_vertex(typename K::Point_3(x, y, f(x, y)));
  }
  for (auto fit = dt.finite_faces_begin(); fit != dt.finite_faces_end(); ++fit)
    mesh.add_face(index[fit->vertex(0)], index[fit->vertex(1)], index[fit->vertex(2)]);
  return mesh;
}

double bumps(double x, double y) { return 0.3 * std::sin(3 * x) * std::cos(4 * y) + 0.4 * x * y; }
double saddle(double x, double y) { return (x - 0.5) * (x - 0.5) - (y - 0.4) * (y - 0.4); }

// The convex hull of random points on the unit sphere: a closed mesh.
CGAL::Surface_mesh<Epick::Point_3> sphere_mesh(int n, std::uint64_t seed) {
  Portable_rng rng(seed);
  std::vector<Epick::Point_3> points;
  while (int(points.size()) < n) {
    const double x = rng.uniform(-1, 1), y = rng.uniform(-1, 1), z = rng.uniform(-1, 1);
    const double r = std::sqrt(x * x + y * y + z * z);
    if (r > 0.1 && r < 1)
      points.emplace_back(x / r, y / r, z / r);
  }
  CGAL::Surface_mesh<Epick::Point_3> mesh;
  CGAL::convex_hull_3(points.begin(), points.end(), mesh);
  return mesh;
}

// The cylinder of radius 1 sampled on a "diamond" grid: the vertices (k, j), k + j even, at angle
// 2 pi k / n and height 0.35 j, for 0 <= k < n (n even) and 0 <= j <= rows. Each diamond with the
// centre (k, j), k + j odd, is split either along its vertical diagonal (k, j-1)-(k, j+1), a
// segment of a ruling (then every triangle spans two neighbouring rulings and the mesh is the
// inscribed prism), or along its horizontal diagonal (k-1, j)-(k+1, j), a chord across a ruling.
template <class K>
CGAL::Surface_mesh<typename K::Point_3> cylinder_mesh(int n, int rows, bool along_rulings,
                                                      std::vector<int>* ruling_of_vertex) {
  typedef CGAL::Surface_mesh<typename K::Point_3> Mesh;
  Mesh mesh;
  std::map<std::pair<int, int>, typename Mesh::Vertex_index> index;
  const double pi = 3.14159265358979323846;
  for (int j = 0; j <= rows; ++j)
    for (int k = 0; k < n; ++k)
      if ((k + j) % 2 == 0) {
        index[{k, j}] = mesh.add_vertex(
            typename K::Point_3(std::cos(2 * pi * k / n), std::sin(2 * pi * k / n), 0.35 * j));
        if (ruling_of_vertex)
          ruling_of_vertex->push_back(k);
      }
  auto v = [&](int k, int j) { return index.at({(k % n + n) % n, j}); };
  for (int j = 0; j <= rows; ++j)
    for (int k = 0; k < n; ++k) {
      if ((k + j) % 2 == 0)
        continue;
      if (j == 0)
        mesh.add_face(v(k - 1, 0), v(k + 1, 0), v(k, 1));
      else if (j == rows)
        mesh.add_face(v(k + 1, rows), v(k - 1, rows), v(k, rows - 1));
      else if (along_rulings) {
        mesh.add_face(v(k - 1, j), v(k, j - 1), v(k, j + 1));
        mesh.add_face(v(k + 1, j), v(k, j + 1), v(k, j - 1));
      } else {
        mesh.add_face(v(k - 1, j), v(k + 1, j), v(k, j + 1));
        mesh.add_face(v(k + 1, j), v(k - 1, j), v(k, j - 1));
      }
    }
  return mesh;
}

// ------------------------------------------------------------------------------------------------
// The brute-force global cost: every vertex's curvatures from scratch, with acos of normalized dot
// products (the criterion uses atan2 of cross and dot products, and local sums).

template <class Mesh> double brute_force_cost(const Mesh& mesh, Cost cost) {
  typedef typename Mesh::Vertex_index V;
  const double pi = std::acos(-1.0);
  auto point = [&](V v) {
    const auto& p = mesh.point(v);
    return std::array<double, 3>{
        {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  };
  auto sub = [](const std::array<double, 3>& p, const std::array<double, 3>& q) {
    return std::array<double, 3>{{p[0] - q[0], p[1] - q[1], p[2] - q[2]}};
  };
  auto cross = [](const std::array<double, 3>& u, const std::array<double, 3>& v) {
    return std::array<double, 3>{
        {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]}};
  };
  auto dot = [](const std::array<double, 3>& u, const std::array<double, 3>& v) {
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  };
  auto norm = [&](const std::array<double, 3>& u) { return std::sqrt(dot(u, u)); };
  auto angle = [&](const std::array<double, 3>& u, const std::array<double, 3>& v) {
    return std::acos(std::clamp(dot(u, v) / (norm(u) * norm(v)), -1.0, 1.0));
  };
  std::vector<double> angle_sum(mesh.number_of_vertices(), 0), area(mesh.number_of_vertices(), 0),
      bending(mesh.number_of_vertices(), 0);
  std::vector<bool> border(mesh.number_of_vertices(), false);
  for (auto f : mesh.faces()) {
    std::array<V, 3> t;
    int i = 0;
    for (V v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      t[i++] = v;
    for (int k = 0; k < 3; ++k) {
      const auto p = point(t[k]), q = point(t[(k + 1) % 3]), r = point(t[(k + 2) % 3]);
      angle_sum[t[k]] += angle(sub(q, p), sub(r, p));
      area[t[k]] += norm(cross(sub(q, p), sub(r, p))) / 2;
    }
  }
  double edge_sum = 0;
  for (auto e : mesh.edges()) {
    const auto h = mesh.halfedge(e);
    if (mesh.is_border(e)) {
      border[mesh.source(h)] = border[mesh.target(h)] = true;
      continue;
    }
    const auto p = point(mesh.source(h)), q = point(mesh.target(h));
    const auto r = point(mesh.target(mesh.next(h)));
    const auto s = point(mesh.target(mesh.next(mesh.opposite(h))));
    const double beta = angle(cross(sub(q, p), sub(r, p)), cross(sub(s, p), sub(q, p)));
    const double b = norm(sub(q, p)) * beta;
    bending[mesh.source(h)] += b;
    bending[mesh.target(h)] += b;
    edge_sum += b / 2;
  }
  double sum = 0;
  for (V v : mesh.vertices()) {
    const double K = (border[v] ? pi : 2 * pi) - angle_sum[v]; // angle deficit
    const double H = bending[v] / 4;                           // integrated |H|
    const double a = area[v] / 3;
    switch (cost) {
    case Cost::absolute_mean_curvature:
      sum += H;
      break;
    case Cost::absolute_gaussian_curvature:
      sum += std::abs(K);
      break;
    case Cost::absolute_curvature: // a (|k1| + |k2|) with k1 k2 = K / a, (k1 + k2) / 2 = H / a
      sum += (K >= 0) ? 2 * H : 2 * a * std::sqrt(H * H / (a * a) - K / a);
      break;
    case Cost::total_curvature: // a (4 (H / a)^2 - 2 K / a)
      sum += a * (4 * (H / a) * (H / a) - 2 * K / a);
      break;
    }
  }
  if (cost == Cost::absolute_mean_curvature) {
    EXPECT_NEAR(sum, edge_sum, 1e-12 * (1 + edge_sum)); // vertex sum = edge sum
  }
  return sum;
}

template <class Mesh>
DDT::Swap_configuration<typename Mesh::Vertex_index, typename Mesh::Point>
configuration_of(const Mesh& mesh, typename Mesh::Halfedge_index h) {
  DDT::Swap_configuration<typename Mesh::Vertex_index, typename Mesh::Point> q;
  const auto o = mesh.opposite(h);
  q.vertices = {
      {mesh.source(h), mesh.target(h), mesh.target(mesh.next(h)), mesh.target(mesh.next(o))}};
  for (int i = 0; i < 4; ++i)
    q.points[i] = mesh.point(q.vertices[i]);
  return q;
}

// A random interior edge whose swap gives a valid mesh with non-degenerate new triangles.
template <class Mesh>
bool random_swappable_edge(const Mesh& mesh, Portable_rng& rng, typename Mesh::Halfedge_index& h) {
  typedef typename CGAL::Kernel_traits<typename Mesh::Point>::Kernel K;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const auto e =
        *std::next(mesh.edges().begin(), rng.integer(0, int(mesh.number_of_edges()) - 1));
    h = mesh.halfedge(e);
    if (mesh.is_border(e))
      continue;
    const auto q = configuration_of(mesh, h);
    if (CGAL::halfedge(q.vertices[2], q.vertices[3], mesh).second)
      continue;
    const auto& p = q.points;
    if (CGAL::collinear(p[0], p[3], p[2]) || CGAL::collinear(p[1], p[2], p[3]))
      continue;
    if (CGAL::cross_product(p[3] - p[0], p[2] - p[0]) *
            CGAL::cross_product(p[1] - p[0], p[2] - p[0]) <=
        typename K::FT(0)) // keep the surface roughly unfolded
      continue;
    return true;
  }
  return false;
}

// Random swaps of a mesh: compares, for each cost, the criterion's change with the brute-force
// global cost before and after the Euler::flip_edge, then keeps the flip.
template <class Mesh> void check_local_against_global(Mesh mesh, int swaps, std::uint64_t seed) {
  Portable_rng rng(seed);
  int decided = 0, equal = 0;
  for (int s = 0; s < swaps; ++s) {
    typename Mesh::Halfedge_index h;
    ASSERT_TRUE(random_swappable_edge(mesh, rng, h));
    const auto q = configuration_of(mesh, h);
    std::array<double, 4> before, predicted, predicted_in_evaluate;
    std::array<CGAL::Comparison_result, 4> comparison;
    for (int i = 0; i < 4; ++i) {
      const DDT::Discrete_curvature_criterion_3<Mesh> criterion(mesh, all_costs[i]);
      before[i] = brute_force_cost(mesh, all_costs[i]);
      EXPECT_NEAR(criterion.global_cost(), before[i], 1e-9 * (1 + std::abs(before[i])));
      const DDT::Swap_evaluation evaluation = criterion.evaluate(q);
      comparison[i] = evaluation.comparison;
      predicted_in_evaluate[i] = evaluation.approximate_decrease;
      predicted[i] = criterion.approximate_decrease(q);
    }
    CGAL::Euler::flip_edge(h, mesh);
    ASSERT_TRUE(CGAL::is_valid_polygon_mesh(mesh));
    for (int i = 0; i < 4; ++i) {
      const double after = brute_force_cost(mesh, all_costs[i]);
      const double decrease = before[i] - after;
      const double tolerance = 1e-9 * (1 + std::abs(before[i]));
      EXPECT_NEAR(predicted[i], decrease, tolerance) << name(all_costs[i]) << " swap " << s;
      EXPECT_NEAR(predicted_in_evaluate[i], decrease, tolerance) << name(all_costs[i]);
      if (decrease > tolerance) {
        EXPECT_EQ(comparison[i], CGAL::SMALLER) << name(all_costs[i]) << " swap " << s;
        ++decided;
      } else if (decrease < -tolerance) {
        EXPECT_EQ(comparison[i], CGAL::LARGER) << name(all_costs[i]) << " swap " << s;
        ++decided;
      } else
        ++equal;
    }
  }
  EXPECT_GT(decided, 3 * swaps); // the random swaps are not all near-ties
  (void)equal;
}

// ------------------------------------------------------------------------------------------------
// Certified angles

TEST(Discrete_curvature_criterion_3, angle_enclosures_contain_the_correctly_rounded_atan2) {
  namespace I = DDT::internal;
  Portable_rng rng(7);
  mpfr_t y, x, r;
  mpfr_inits2(200, y, x, r, static_cast<mpfr_ptr>(nullptr));
  double worst_ulps = 0;
  auto exact_atan2 = [&](double s, double c) {
    mpfr_set_d(y, s, MPFR_RNDN);
    mpfr_set_d(x, c, MPFR_RNDN);
    mpfr_atan2(r, y, x, MPFR_RNDN);
  };
  for (int i = 0; i < 4000; ++i) {
    // Cosines and sines over many magnitudes and both signs, point and wide intervals.
    const double s = std::ldexp(rng.uniform(0, 1), rng.integer(-60, 10));
    const double c =
        (rng.integer(0, 1) ? 1 : -1) * std::ldexp(rng.uniform(0, 1), rng.integer(-60, 10));
    const double ws = (i % 2) ? 0 : s * rng.uniform(0, 1e-3);
    const double wc = (i % 2) ? 0 : std::abs(c) * rng.uniform(0, 1e-3);
    const I::Curvature_interval S(std::max(0., s - ws), s + ws), C(c - wc, c + wc);
    I::Curvature_interval angle;
    {
      CGAL::Protect_FPU_rounding<true> upward; // as in the criterion
      angle = I::angle_from_sine_and_cosine(S, C);
    }
    for (double ts : {S.inf(), S.sup(), s})
      for (double tc : {C.inf(), C.sup(), c}) {
        if (ts == 0 && tc == 0)
          continue;
        exact_atan2(ts, tc);
        ASSERT_GE(mpfr_cmp_d(r, angle.inf()), 0) << ts << " " << tc;
        ASSERT_LE(mpfr_cmp_d(r, angle.sup()), 0) << ts << " " << tc;
      }
    // The libm error itself, in units of the last place.
    exact_atan2(s, c);
    const double libm = std::atan2(s, c);
    mpfr_sub_d(r, r, libm, MPFR_RNDN);
    const double error = std::abs(mpfr_get_d(r, MPFR_RNDN));
    if (libm != 0)
      worst_ulps = std::max(worst_ulps, error / (std::nextafter(libm, 4.) - libm));
  }
  mpfr_clears(y, x, r, static_cast<mpfr_ptr>(nullptr));
  std::cout << "largest libm atan2 error over the samples: " << worst_ulps << " ulp\n";
  EXPECT_LT(worst_ulps, 4096);
  CGAL::Protect_FPU_rounding<true> upward;
  // Degenerate vectors: anything in [0, pi].
  const I::Curvature_interval any = I::angle_from_sine_and_cosine(
      I::Curvature_interval(0, 1e-300), I::Curvature_interval(-1e-300, 1e-300));
  EXPECT_EQ(any.inf(), 0);
  EXPECT_GT(any.sup(), 3.14159);
  // Exactly coplanar normals: exactly zero.
  const I::Curvature_interval zero =
      I::angle_from_sine_and_cosine(I::Curvature_interval(0), I::Curvature_interval(2));
  EXPECT_EQ(zero.inf(), 0);
  EXPECT_EQ(zero.sup(), 0);
}

// ------------------------------------------------------------------------------------------------
// Local change = change of the global cost

TEST(Discrete_curvature_criterion_3, local_change_matches_brute_force_on_lifted_meshes) {
  check_local_against_global(lifted_delaunay_mesh<Epick>(60, 11, bumps), 40, 1);
  check_local_against_global(lifted_delaunay_mesh<Epick>(60, 12, saddle), 40, 2);
}

TEST(Discrete_curvature_criterion_3, local_change_matches_brute_force_on_a_sphere) {
  check_local_against_global(sphere_mesh(60, 13), 40, 3);
}

TEST(Discrete_curvature_criterion_3, local_change_matches_brute_force_with_simple_cartesian) {
  check_local_against_global(lifted_delaunay_mesh<Sc>(60, 14, bumps), 40, 4);
}

TEST(Discrete_curvature_criterion_3, epeck_and_epick_make_the_same_decisions) {
  const auto mesh_i = lifted_delaunay_mesh<Epick>(40, 15, saddle);
  const auto mesh_e = lifted_delaunay_mesh<Epeck>(40, 15, saddle);
  for (Cost cost : all_costs) {
    const DDT::Discrete_curvature_criterion_3<CGAL::Surface_mesh<Epick::Point_3>> ci(mesh_i, cost);
    const DDT::Discrete_curvature_criterion_3<CGAL::Surface_mesh<Epeck::Point_3>> ce(mesh_e, cost);
    int compared = 0;
    for (auto e : mesh_i.edges()) {
      const auto h = mesh_i.halfedge(e);
      if (mesh_i.is_border(e))
        continue;
      const auto qi = configuration_of(mesh_i, h);
      if (CGAL::halfedge(qi.vertices[2], qi.vertices[3], mesh_i).second)
        continue;
      const auto qe = configuration_of(mesh_e, h); // same indices, same connectivity
      EXPECT_EQ(ci.evaluate(qi).comparison, ce.evaluate(qe).comparison);
      EXPECT_NEAR(ci.approximate_decrease(qi), ce.approximate_decrease(qe), 1e-12);
      ++compared;
    }
    EXPECT_GT(compared, 50);
  }
}

// ------------------------------------------------------------------------------------------------
// The double stage of absolute_mean_curvature against MPFR

// A number of 300 bits: the differences and products of the doubles below are exact in it, the
// square roots and arc tangents within 2^-299 relative; the reference for the double stage,
// written independently of the package's templates.
struct Mp {
  mpfr_t v;
  Mp() {
    mpfr_init2(v, 300);
    mpfr_set_zero(v, 1);
  }
  explicit Mp(double x) : Mp() { mpfr_set_d(v, x, MPFR_RNDN); }
  Mp(const Mp& other) : Mp() { mpfr_set(v, other.v, MPFR_RNDN); }
  Mp& operator=(const Mp& other) {
    mpfr_set(v, other.v, MPFR_RNDN);
    return *this;
  }
  ~Mp() { mpfr_clear(v); }
};
Mp operator+(const Mp& x, const Mp& y) {
  Mp r;
  mpfr_add(r.v, x.v, y.v, MPFR_RNDN);
  return r;
}
Mp operator-(const Mp& x, const Mp& y) {
  Mp r;
  mpfr_sub(r.v, x.v, y.v, MPFR_RNDN);
  return r;
}
Mp operator*(const Mp& x, const Mp& y) {
  Mp r;
  mpfr_mul(r.v, x.v, y.v, MPFR_RNDN);
  return r;
}

typedef std::array<double, 3> D3;
typedef std::array<Mp, 3> M3;

M3 minus(const D3& q, const D3& p) {
  return {{Mp(q[0]) - Mp(p[0]), Mp(q[1]) - Mp(p[1]), Mp(q[2]) - Mp(p[2])}};
}
M3 cross(const M3& a, const M3& b) {
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
Mp dot(const M3& a, const M3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// |q - p| times the angle between the normals of (p, q, r) and (q, p, s).
Mp mp_bending(const D3& p, const D3& q, const D3& r, const D3& s) {
  const M3 n1 = cross(minus(q, p), minus(r, p)), n2 = cross(minus(p, q), minus(s, q));
  const M3 w = cross(n1, n2);
  Mp sine, angle, length;
  mpfr_sqrt(sine.v, dot(w, w).v, MPFR_RNDN);
  mpfr_atan2(angle.v, sine.v, dot(n1, n2).v, MPFR_RNDN);
  const M3 e = minus(q, p);
  mpfr_sqrt(length.v, dot(e, e).v, MPFR_RNDN);
  return length * angle;
}

// The change of the absolute mean curvature of the swap (a, b) -> (c, d), after minus before,
// halved; outer[i] null on a border side. Sides c->a, b->c, a->d, d->b.
double mp_mean_curvature_change(const D3& a, const D3& b, const D3& c, const D3& d,
                                const std::array<const D3*, 4>& outer, double& magnitude) {
  Mp before = mp_bending(a, b, c, d), after = mp_bending(d, c, a, b);
  const std::array<std::array<const D3*, 4>, 4> sides = {
      {{{&c, &a, &b, &d}}, {{&b, &c, &a, &d}}, {{&a, &d, &b, &c}}, {{&d, &b, &a, &c}}}};
  for (int i = 0; i < 4; ++i)
    if (outer[i] != nullptr) {
      before = before + mp_bending(*sides[i][0], *sides[i][1], *sides[i][2], *outer[i]);
      after = after + mp_bending(*sides[i][0], *sides[i][1], *sides[i][3], *outer[i]);
    }
  magnitude = mpfr_get_d((before + after).v, MPFR_RNDN);
  Mp change = after - before;
  mpfr_div_ui(change.v, change.v, 2, MPFR_RNDN);
  return mpfr_get_d(change.v, MPFR_RNDN);
}

// The eight points of a swap configuration: a, b, c, d and the outer apexes of the sides.
struct Double_swap {
  std::array<D3, 8> p;
  std::array<bool, 4> border = {{false, false, false, false}};
  std::array<const D3*, 4> outer() const {
    std::array<const D3*, 4> o;
    for (int i = 0; i < 4; ++i)
      o[i] = border[i] ? nullptr : &p[4 + i];
    return o;
  }
};

// A terrain-like quadrilateral around the unit square, heights of amplitude `height`.
Double_swap random_swap(Portable_rng& rng, double height) {
  const double corner[8][2] = {{1, 0},     {-1, 0},     {0, 1},      {0, -1},
                               {0.9, 0.9}, {-0.9, 0.9}, {0.9, -0.9}, {-0.9, -0.9}};
  Double_swap s;
  for (int i = 0; i < 8; ++i)
    s.p[i] = {{corner[i][0] * rng.uniform(0.5, 2) + rng.uniform(-0.2, 0.2),
               corner[i][1] * rng.uniform(0.5, 2) + rng.uniform(-0.2, 0.2),
               height * rng.uniform(-1, 1)}};
  for (int i = 0; i < 4; ++i)
    s.border[i] = rng.integer(0, 5) == 0;
  return s;
}

// Invariant under the quarter turn (x, y) -> (-y, x) (exact in double), which maps a -> c ->
// b -> d -> a and the faces before the swap to those after it: an exact tie.
Double_swap symmetric_swap(Portable_rng& rng) {
  const double x = rng.uniform(0.5, 1.5), y = rng.uniform(-0.3, 0.3), h = rng.uniform(-1, 1);
  const double ox = rng.uniform(0.8, 1.5), oy = rng.uniform(0.8, 1.5), t = rng.uniform(-1, 1);
  auto turn = [](const D3& q) { return D3{{-q[1], q[0], q[2]}}; };
  Double_swap s;
  s.p[0] = {{x, y, h}};
  s.p[2] = turn(s.p[0]);
  s.p[1] = turn(s.p[2]);
  s.p[3] = turn(s.p[1]);
  s.p[4] = {{ox, oy, t}}; // across c -> a
  s.p[5] = turn(s.p[4]);  // across b -> c
  s.p[7] = turn(s.p[5]);  // across d -> b
  s.p[6] = turn(s.p[7]);  // across a -> d
  return s;
}

// Every enclosure of the double stage contains the MPFR value; a decided rise is a rise.
// `slack` receives the largest |change - reference| / bound seen.
void check_double_stage(const Double_swap& s, int& enclosed, int& rises, int& undecided,
                        double* slack = nullptr) {
  namespace I = DDT::internal;
  const auto outer = s.outer();
  double magnitude;
  const double reference =
      mp_mean_curvature_change(s.p[0], s.p[1], s.p[2], s.p[3], outer, magnitude);
  double change, bound;
  if (!I::bounded_mean_curvature_change(s.p[0], s.p[1], s.p[2], s.p[3], outer, change, bound)) {
    ++undecided;
    return;
  }
  // The reference is within a relative 2^-290 of the exact value, far inside any bound here.
  ASSERT_LE(std::abs(change - reference), bound)
      << "change " << change << " reference " << reference << " bound " << bound;
  ++enclosed;
  if (slack != nullptr && bound > 0)
    *slack = std::max(*slack, std::abs(change - reference) / bound);
  double approximate;
  if (I::mean_curvature_certainly_rises(s.p[0], s.p[1], s.p[2], s.p[3], outer, approximate)) {
    ASSERT_GT(reference, std::ldexp(magnitude, -250)) << "a tie or a fall decided as a rise";
    EXPECT_EQ(approximate, change);
    ++rises;
  } else
    ++undecided;
}

TEST(Discrete_curvature_criterion_3, mean_curvature_double_stage_encloses_the_mpfr_value) {
  Portable_rng rng(31);
  int enclosed = 0, rises = 0, undecided = 0;
  double slack = 0;
  for (int i = 0; i < 6000; ++i) {
    Double_swap s = random_swap(rng, std::ldexp(1., rng.integer(-30, 2)));
    const int e = rng.integer(-60, 60); // the cost is homogeneous: signs do not change
    for (D3& p : s.p)
      for (double& x : p)
        x = std::ldexp(x, e);
    check_double_stage(s, enclosed, rises, undecided, &slack);
  }
  std::cout << "random swaps: " << enclosed << " enclosed (" << rises << " certain rises), "
            << undecided << " not certain rises; largest error / bound " << slack << "\n";
  EXPECT_GT(rises, 2000); // the stage decides most rises
  EXPECT_GT(enclosed, 5500);
}

TEST(Discrete_curvature_criterion_3, mean_curvature_double_stage_on_ties_and_near_ties) {
  Portable_rng rng(32);
  int enclosed = 0, rises = 0, undecided = 0;
  int tie_rises = 0;
  for (int i = 0; i < 3000; ++i) {
    Double_swap s = symmetric_swap(rng);
    // The exact tie: never a rise.
    int tie_enclosed = 0, tie_undecided = 0;
    check_double_stage(s, tie_enclosed, tie_rises, tie_undecided);
    // One coordinate moved by 1 to 2^20 units in the last place: near-ties of either sign.
    const int point = rng.integer(0, 7), axis = rng.integer(0, 2);
    double& x = s.p[std::size_t(point)][std::size_t(axis)];
    const double ulp = std::nextafter(x, std::numeric_limits<double>::infinity()) - x;
    const double ulps = double(rng.integer(1, 1 << rng.integer(0, 20)));
    x += (rng.integer(0, 1) ? ulps : -ulps) * ulp;
    check_double_stage(s, enclosed, rises, undecided);
  }
  EXPECT_EQ(tie_rises, 0);
  std::cout << "near-ties: " << enclosed << " enclosed (" << rises << " certain rises), "
            << undecided << " undecided\n";
  // Planar configurations (z = 0): the change is exactly zero, never a rise.
  for (int i = 0; i < 500; ++i) {
    Double_swap s = random_swap(rng, 0);
    check_double_stage(s, enclosed, tie_rises, undecided);
  }
  EXPECT_EQ(tie_rises, 0);
}

// Degenerate triangles (c on the line a b, or an outer apex on its side): no bound, or a correct
// one.
TEST(Discrete_curvature_criterion_3, mean_curvature_double_stage_on_degenerate_triangles) {
  Portable_rng rng(33);
  int enclosed = 0, rises = 0, undecided = 0;
  for (int i = 0; i < 2000; ++i) {
    Double_swap s = random_swap(rng, 0.5);
    const double t = rng.uniform(0, 1);
    D3& moved = i % 2 ? s.p[2] : s.p[4]; // c on a b, or the apex across c -> a on c a
    const D3& p = i % 2 ? s.p[0] : s.p[2];
    const D3& q = i % 2 ? s.p[1] : s.p[0];
    for (int k = 0; k < 3; ++k)
      moved[std::size_t(k)] = p[std::size_t(k)] + t * (q[std::size_t(k)] - p[std::size_t(k)]);
    check_double_stage(s, enclosed, rises, undecided);
  }
  EXPECT_GT(undecided, 0);
}

// ------------------------------------------------------------------------------------------------
// Optimization

// Planar meshes have zero curvature change under every swap: the certified criterion never swaps.
TEST(Discrete_curvature_criterion_3, planar_meshes_are_never_swapped) {
  for (std::uint64_t seed : {21, 22}) {
    for (Cost cost : all_costs) {
      auto mesh = lifted_delaunay_mesh<Epick>(80, seed, [](double, double) { return 0.; });
      // Scramble first (plane swaps that keep it a valid planar triangulation) so that the input
      // is not Delaunay: the swaps are then not all excluded by geometry alone.
      Portable_rng rng(seed);
      for (int i = 0; i < 60; ++i) {
        typename CGAL::Surface_mesh<Epick::Point_3>::Halfedge_index h;
        ASSERT_TRUE(random_swappable_edge(mesh, rng, h));
        const auto q = configuration_of(mesh, h);
        const auto& p = q.points;
        // convex quadrilateral in the plane: the new triangles are counter-clockwise
        auto ccw = [](const Epick::Point_3& a, const Epick::Point_3& b, const Epick::Point_3& c) {
          return CGAL::orientation(Epick::Point_2(a.x(), a.y()), Epick::Point_2(b.x(), b.y()),
                                   Epick::Point_2(c.x(), c.y())) == CGAL::LEFT_TURN;
        };
        if (ccw(p[0], p[3], p[2]) && ccw(p[1], p[2], p[3]))
          CGAL::Euler::flip_edge(h, mesh);
      }
      DDT::Discrete_curvature_criterion_3<CGAL::Surface_mesh<Epick::Point_3>> criterion(mesh, cost);
      const DDT::Flip_statistics stats = DDT::optimize_triangle_mesh(mesh, criterion);
      EXPECT_EQ(stats.number_of_swaps, 0u) << name(cost);
      EXPECT_GT(stats.number_of_evaluations, 100u) << name(cost);
      if (cost == Cost::absolute_mean_curvature) { // all normal angles are exactly zero
        EXPECT_EQ(criterion.number_of_filter_failures(), 0u);
      }
      EXPECT_EQ(brute_force_cost(mesh, Cost::absolute_mean_curvature), 0.);
    }
  }
}

// Runs the flipper, checks after every swap that the brute-force cost went down, and at the end
// that the mesh is valid and that no valid swap lowers the cost any more.
template <class Mesh>
DDT::Flip_statistics optimize_and_check(Mesh& mesh, Cost cost, DDT::Flip_order order,
                                        double& initial, double& final_cost) {
  DDT::Discrete_curvature_criterion_3<Mesh> criterion(mesh, cost);
  initial = brute_force_cost(mesh, cost);
  double previous = initial;
  int increases = 0;
  auto check = [&](const DDT::Flip_statistics&) {
    const double now = brute_force_cost(mesh, cost);
    if (!(now < previous + 1e-12 * (1 + std::abs(previous))))
      ++increases;
    previous = now;
    return increases == 0; // a broken criterion could cycle: stop at the first increase
  };
  const DDT::Flip_statistics stats = DDT::optimize_triangle_mesh(
      mesh, criterion,
      DDT::parameters::flip_order(order, CGAL::parameters::callback(check).number_of_iterations(
                                             20 * mesh.number_of_edges())));
  EXPECT_EQ(increases, 0) << name(cost);
  EXPECT_FALSE(stats.stopped_early);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(mesh));
  EXPECT_TRUE(CGAL::is_triangle_mesh(mesh));
  final_cost = brute_force_cost(mesh, cost);
  EXPECT_LE(final_cost, initial) << name(cost);
  // A local optimum in both orders: a second run (either order) finds nothing to swap.
  EXPECT_EQ(DDT::optimize_triangle_mesh(mesh, criterion).number_of_swaps, 0u) << name(cost);
  EXPECT_EQ(DDT::optimize_triangle_mesh(mesh, criterion,
                                        DDT::parameters::flip_order(DDT::Flip_order::sweep))
                .number_of_swaps,
            0u)
      << name(cost);
  return stats;
}

TEST(Discrete_curvature_criterion_3, optimization_lowers_the_global_cost_on_random_meshes) {
  for (Cost cost : all_costs)
    for (DDT::Flip_order order : {DDT::Flip_order::priority_queue, DDT::Flip_order::sweep}) {
      for (int m = 0; m < 3; ++m) {
        auto mesh = (m == 0)   ? lifted_delaunay_mesh<Epick>(120, 31, bumps)
                    : (m == 1) ? lifted_delaunay_mesh<Epick>(120, 32, saddle)
                               : sphere_mesh(100, 33);
        double initial, final_cost;
        const DDT::Flip_statistics stats =
            optimize_and_check(mesh, cost, order, initial, final_cost);
        std::cout << name(cost) << (order == DDT::Flip_order::sweep ? " sweep" : " queue")
                  << " mesh " << m << ": " << stats.number_of_swaps << " swaps, cost " << initial
                  << " -> " << final_cost << "\n";
        if (m == 2 && cost == Cost::absolute_gaussian_curvature) { // Gauss-Bonnet: 4 pi
          EXPECT_NEAR(initial, 4 * std::acos(-1.0), 1e-9);
          EXPECT_NEAR(final_cost, 4 * std::acos(-1.0), 1e-9);
        }
        if (m < 2) { // the lifted Delaunay triangulations are not optimal for these costs
          EXPECT_GT(stats.number_of_swaps, 0u) << name(cost);
        }
      }
    }
}

TEST(Discrete_curvature_criterion_3, optimization_lowers_the_cost_with_simple_cartesian) {
  for (Cost cost : all_costs) {
    auto mesh = lifted_delaunay_mesh<Sc>(100, 41, bumps);
    double initial, final_cost;
    const DDT::Flip_statistics stats =
        optimize_and_check(mesh, cost, DDT::Flip_order::priority_queue, initial, final_cost);
    EXPECT_GT(stats.number_of_swaps, 0u);
    EXPECT_LT(final_cost, initial);
  }
}

// On the diamond-grid cylinder started with every diagonal across a ruling, counts the diagonals
// along the rulings after the optimization.
template <class K> void check_cylinder(Cost cost, int n, int rows, int expected_minimum) {
  std::vector<int> ruling;
  auto mesh = cylinder_mesh<K>(n, rows, false, &ruling);
  auto optimal = cylinder_mesh<K>(n, rows, true, nullptr);
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(mesh));
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(optimal));
  auto along_rulings = [&](const CGAL::Surface_mesh<typename K::Point_3>& m) {
    int count = 0;
    for (auto e : m.edges())
      if (ruling[m.source(m.halfedge(e))] == ruling[m.target(m.halfedge(e))])
        ++count;
    return count;
  };
  const int diamonds = (rows - 1) * n / 2;
  EXPECT_EQ(along_rulings(mesh), 0);
  EXPECT_EQ(along_rulings(optimal), diamonds);
  double initial, final_cost;
  for (DDT::Flip_order order : {DDT::Flip_order::priority_queue, DDT::Flip_order::sweep}) {
    auto m = mesh;
    const DDT::Flip_statistics stats = optimize_and_check(m, cost, order, initial, final_cost);
    const int aligned = along_rulings(m);
    std::cout << "cylinder " << name(cost)
              << (order == DDT::Flip_order::sweep ? " sweep" : " queue") << ": "
              << stats.number_of_swaps << " swaps, " << aligned << " of " << diamonds
              << " diagonals along rulings, cost " << initial << " -> " << final_cost << " (prism "
              << brute_force_cost(optimal, cost) << ")\n";
    EXPECT_GE(aligned, expected_minimum) << name(cost);
  }
}

TEST(Discrete_curvature_criterion_3, absolute_mean_curvature_aligns_cylinder_edges_with_rulings) {
  check_cylinder<Epick>(Cost::absolute_mean_curvature, 12, 8, (8 - 1) * 12 / 2);
  check_cylinder<Sc>(Cost::absolute_mean_curvature, 16, 6, (6 - 1) * 16 / 2);
}

TEST(Discrete_curvature_criterion_3, other_costs_on_the_cylinder) {
  for (Cost cost :
       {Cost::absolute_gaussian_curvature, Cost::absolute_curvature, Cost::total_curvature})
    check_cylinder<Epick>(cost, 12, 8, 0);
}

} // namespace discrete_curvature_criterion_test
