// Issue 11, parts 3 and 4: a finite accepted input never gives NaN, inf or null reported as
// success, and the reported thin-plate energy is right to 1e-9 relative on every input (needles,
// large offsets, extreme scales), never negative. The expected energies are computed
// independently: a quadratic's energy density times the exact (rational) area of the convex hull,
// or the exact-kernel spline (Epeck) on the same doubles.

#include "ddt_cli_fixture.h"
#include "test_random.h"

#include <CGAL/Data_dependent_triangulation/Clough_tocher_interpolant_2.h>
#include <CGAL/Data_dependent_triangulation/Clough_tocher_interpolant_3.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/Data_dependent_triangulation/estimate_vertex_gradients.h>

#include <boost/property_map/function_property_map.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace test_finite_results_test {

namespace DDT = CGAL::Data_dependent_triangulation;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Exact_predicates_exact_constructions_kernel Epeck;
typedef CGAL::Exact_rational Rational;

/// Planar samples: sites, values and gradients (by row).
template <class K> struct Samples {
  std::vector<typename K::Point_2> points;
  std::vector<typename K::FT> values;
  std::vector<typename K::Vector_2> gradients;
};

template <class K>
using Row_triangulation = CGAL::Delaunay_triangulation_2<
    K, CGAL::Triangulation_data_structure_2<
           CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K>>>;

template <class K> void triangulate(const Samples<K>& s, Row_triangulation<K>& tr) {
  for (std::size_t i = 0; i < s.points.size(); ++i)
    tr.insert(s.points[i])->info() = i;
}

/// The library's energy of the planar spline over the Delaunay triangulation.
template <class K> typename K::FT planar_energy(const Samples<K>& s) {
  typedef Row_triangulation<K> Tr;
  Tr tr;
  triangulate(s, tr);
  auto values = boost::make_function_property_map<typename Tr::Vertex_handle>(
      [&](typename Tr::Vertex_handle v) { return s.values[v->info()]; });
  auto gradients = boost::make_function_property_map<typename Tr::Vertex_handle>(
      [&](typename Tr::Vertex_handle v) { return s.gradients[v->info()]; });
  return DDT::Clough_tocher_interpolant_2<Tr, decltype(values), decltype(gradients)>(tr, values,
                                                                                     gradients)
      .thin_plate_energy();
}

/// The same data on the same triangles as a mesh in R^3: in the plane z = 0, or (`xz`) in the
/// plane y = 0; the energy of the 3D element equals the planar one.
double spatial_energy(const Samples<Epick>& s, bool xz) {
  typedef CGAL::Surface_mesh<Epick::Point_3> Mesh;
  Row_triangulation<Epick> tr;
  triangulate(s, tr);
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vertex(s.points.size());
  std::vector<double> values(s.points.size());
  std::vector<Epick::Vector_3> gradients(s.points.size());
  for (auto v : tr.finite_vertex_handles()) {
    const std::size_t i = v->info();
    const Epick::Point_2& p = s.points[i];
    const Epick::Vector_2& g = s.gradients[i];
    vertex[i] =
        mesh.add_vertex(xz ? Epick::Point_3(p.x(), 0, p.y()) : Epick::Point_3(p.x(), p.y(), 0));
    values[std::size_t(vertex[i])] = s.values[i];
    gradients[std::size_t(vertex[i])] =
        xz ? Epick::Vector_3(g.x(), 0, g.y()) : Epick::Vector_3(g.x(), g.y(), 0);
  }
  for (auto f : tr.finite_face_handles())
    mesh.add_face(vertex[f->vertex(0)->info()], vertex[f->vertex(1)->info()],
                  vertex[f->vertex(2)->info()]);
  values.resize(mesh.number_of_vertices());
  gradients.resize(mesh.number_of_vertices());
  auto value_map = boost::make_function_property_map<Mesh::Vertex_index>(
      [&](Mesh::Vertex_index v) { return values[std::size_t(v)]; });
  auto gradient_map = boost::make_function_property_map<Mesh::Vertex_index>(
      [&](Mesh::Vertex_index v) { return gradients[std::size_t(v)]; });
  return DDT::Clough_tocher_interpolant_3<Mesh, decltype(value_map), decltype(gradient_map)>(
             mesh, value_map, gradient_map)
      .thin_plate_energy();
}

Samples<Epeck> to_exact(const Samples<Epick>& s) {
  Samples<Epeck> e;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    e.points.emplace_back(s.points[i].x(), s.points[i].y());
    e.values.push_back(s.values[i]);
    e.gradients.emplace_back(s.gradients[i].x(), s.gradients[i].y());
  }
  return e;
}

/// The exact area of the convex hull (shoelace formula in rationals).
Rational hull_area(const std::vector<Epick::Point_2>& points) {
  std::vector<Epick::Point_2> hull;
  CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
  Rational twice(0);
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Epick::Point_2& a = hull[i];
    const Epick::Point_2& b = hull[(i + 1) % hull.size()];
    twice += Rational(a.x()) * Rational(b.y()) - Rational(b.x()) * Rational(a.y());
  }
  return CGAL::abs(twice) / Rational(2);
}

double relative_error(double computed, double expected) {
  return std::abs(computed - expected) / std::abs(expected);
}

/// Samples of a quadratic whose data are exact doubles. With local coordinates (u, t) in [0, 1]^2
/// (multiples of 2^-10), the sites are s (O + (u, w t)) with s = 2^scale_exponent, w =
/// 2^-width_exponent (a needle of aspect ratio up to 1/w) and the offset O; the quadratic is
/// Q(u, t) = a + b u + c t + d u^2 + e u t + f t^2 with dyadic coefficients, so values and
/// gradients are exact and its energy density is rational.
struct Quadratic_case {
  double offset_x = 0, offset_y = 0;
  int width_exponent = 0, scale_exponent = 0;
  bool along_long_axis_only = false; // e = f = 0: curvature only along the needle (fuzz finding)
  bool swap_axes = false;
};

struct Exact_quadratic_samples {
  Samples<Epick> samples;
  Rational expected_energy;
};

Exact_quadratic_samples quadratic_samples(const Quadratic_case& c, Portable_rng& rng, int n) {
  double q[6];
  for (double& x : q)
    x = rng.dyadic(-4, 4, 3);
  if (c.along_long_axis_only)
    q[4] = q[5] = 0;
  if (q[3] == 0 && q[4] == 0 && q[5] == 0)
    q[3] = 1;
  const double s = std::ldexp(1.0, c.scale_exponent), w = std::ldexp(1.0, -c.width_exponent);
  Exact_quadratic_samples result;
  Samples<Epick>& out = result.samples;
  for (int i = 0; i < n; ++i) {
    const double u = rng.dyadic(0, 1, 10), t = rng.dyadic(0, 1, 10);
    double x = s * (c.offset_x + u), y = s * (c.offset_y + w * t);
    const double value = q[0] + q[1] * u + q[2] * t + q[3] * u * u + q[4] * u * t + q[5] * t * t;
    double gx = (q[1] + 2 * q[3] * u + q[4] * t) / s;
    double gy = (q[2] + q[4] * u + 2 * q[5] * t) / (w * s);
    if (c.swap_axes) {
      std::swap(x, y);
      std::swap(gx, gy);
    }
    out.points.emplace_back(x, y);
    out.values.push_back(value);
    out.gradients.emplace_back(gx, gy);
  }
  // q(x, y) = Q(x / s - O_x, (y / s - O_y) / w): q_xx = 2d / s^2, q_xy = e / (w s^2),
  // q_yy = 2f / (w s)^2 (swapping the axes exchanges q_xx and q_yy: the density is the same)
  const Rational rs(s), rw(w);
  const Rational qxx = Rational(2) * Rational(q[3]) / (rs * rs);
  const Rational qxy = Rational(q[4]) / (rw * rs * rs);
  const Rational qyy = Rational(2) * Rational(q[5]) / (rw * rw * rs * rs);
  result.expected_energy =
      (qxx * qxx + Rational(2) * qxy * qxy + qyy * qyy) * hull_area(out.points);
  return result;
}

/// The finest needle whose data stay exact: O_y + w t needs the bits of O_y and of w 2^-10.
int clamped_width_exponent(double offset_y, int wanted) {
  const int offset_bits = offset_y == 0 ? 0 : std::ilogb(offset_y) + 1;
  return std::min(wanted, 52 - 10 - offset_bits);
}

std::vector<Quadratic_case> quadratic_cases() {
  std::vector<Quadratic_case> cases;
  const double offsets[][2] = {{0, 0}, {1e6, 0}, {1e9, 0}, {1e6, 1e9}, {1e9, 1e6}};
  for (const auto& offset : offsets)
    for (int width : {0, 13, 27})             // aspect ratios 1, 8e3, 1.3e8
      for (int scale : {-30, -15, 0, 15, 30}) // 2^30 = 1.07e9
        for (bool swap : {false, true}) {
          Quadratic_case c;
          c.offset_x = offset[0];
          c.offset_y = offset[1];
          c.width_exponent = clamped_width_exponent(offset[1], width);
          c.scale_exponent = scale;
          c.swap_axes = swap;
          c.along_long_axis_only = (width + scale / 15) % 2 == 1;
          cases.push_back(c);
        }
  return cases;
}

std::string describe(const Quadratic_case& c) {
  std::ostringstream s;
  s << "offset (" << c.offset_x << ", " << c.offset_y << "), width 2^-" << c.width_exponent
    << ", scale 2^" << c.scale_exponent << (c.swap_axes ? ", axes swapped" : "")
    << (c.along_long_axis_only ? ", curvature along the needle only" : "");
  return s.str();
}

// -------------------------------------------------------------------------------------------------
// The property: energy = (q_xx^2 + 2 q_xy^2 + q_yy^2) x hull area, to 1e-9.

TEST(FiniteResults, QuadraticEnergyIsExactOnNeedlesOffsetsAndScales) {
  Portable_rng rng(11);
  for (const Quadratic_case& c : quadratic_cases()) {
    const Exact_quadratic_samples data = quadratic_samples(c, rng, 24);
    const double expected = CGAL::to_double(data.expected_energy);
    ASSERT_TRUE(std::isfinite(expected) && expected > 0) << describe(c);
    const double planar = planar_energy(data.samples);
    EXPECT_GE(planar, 0) << describe(c);
    EXPECT_LE(relative_error(planar, expected), 1e-9)
        << describe(c) << ": " << planar << " instead of " << expected;
    for (bool xz : {false, true}) {
      const double spatial = spatial_energy(data.samples, xz);
      EXPECT_GE(spatial, 0) << describe(c);
      EXPECT_LE(relative_error(spatial, expected), 1e-9)
          << describe(c) << (xz ? " (plane y = 0)" : " (plane z = 0)") << ": " << spatial
          << " instead of " << expected;
    }
  }
}

// Random (non-polynomial) data on needles: the exact-kernel spline is the reference.
TEST(FiniteResults, EnergyOfRandomDataMatchesTheExactKernel) {
  Portable_rng rng(1111);
  for (int trial = 0; trial < 30; ++trial) {
    Samples<Epick> s;
    const double offset = trial % 3 == 0 ? 0 : trial % 3 == 1 ? 1e6 : 1e9;
    const double width = std::ldexp(1.0, -rng.integer(0, 20));
    for (int i = 0; i < 20; ++i) {
      s.points.emplace_back(offset + rng.uniform(0, 1000), rng.uniform(0, width));
      s.values.push_back(rng.uniform(-1e3, 1e3));
      s.gradients.emplace_back(rng.uniform(-1e3, 1e3), rng.uniform(-1e3, 1e3));
    }
    const double expected = CGAL::to_double(planar_energy(to_exact(s)).exact());
    const double computed = planar_energy(s);
    EXPECT_GE(computed, 0) << trial;
    EXPECT_LE(relative_error(computed, expected), 1e-9)
        << "trial " << trial << ": " << computed << " instead of " << expected;
  }
}

// Linear data have zero energy exactly (the exact stage decides what intervals cannot).
TEST(FiniteResults, LinearDataHaveZeroEnergy) {
  Portable_rng rng(5);
  Samples<Epick> s;
  for (int i = 0; i < 30; ++i) { // exact data: a needle of aspect ratio 1e6 at offset 1e6
    const double x = 1e6 + rng.dyadic(0, 1, 8), y = std::ldexp(rng.dyadic(0, 1, 10), -20);
    s.points.emplace_back(x, y);
    s.values.push_back(3 * x + 4 * y + 7);
    s.gradients.emplace_back(3, 4);
  }
  EXPECT_EQ(planar_energy(s), 0.0);
}

/// The four sites of the fuzz finding: a quadratic (q_xx = 1, q_xy = 1, q_yy = -2, density 7),
/// values and gradients rounded to 17 digits.
Samples<Epick> fuzz_needle_sites() {
  Samples<Epick> s;
  const double rows[4][5] = {{11794.0, 0.37, 69577169.53310001, 11796.37, 11790.26},
                             {192402.0, 0.004, 18509650376.595985, 192404.004, 192398.992},
                             {692032.0, 0.83, 239456102960.3811, 692034.83, 692027.34},
                             {200607.0, 0.154, 20122016332.492283, 200609.154, 200603.692}};
  for (const auto& r : rows) {
    s.points.emplace_back(r[0], r[1]);
    s.values.push_back(r[2]);
    s.gradients.emplace_back(r[3], r[4]);
  }
  return s;
}

const char* const fuzz_needle_csv = "x,y,f,fx,fy\n"
                                    "11794.0,0.37,69577169.53310001,11796.37,11790.26\n"
                                    "192402.0,0.004,18509650376.595985,192404.004,192398.992\n"
                                    "692032.0,0.83,239456102960.3811,692034.83,692027.34\n"
                                    "200607.0,0.154,20122016332.492283,200609.154,200603.692\n";

TEST(FiniteResults, FuzzNeedleEnergyMatchesTheExactKernel) {
  const Samples<Epick> s = fuzz_needle_sites();
  const double exact = CGAL::to_double(planar_energy(to_exact(s)).exact());
  const double computed = planar_energy(s);
  EXPECT_GE(computed, 0);
  EXPECT_LE(relative_error(computed, exact), 1e-9) << computed << " instead of " << exact;
  // the rounded data are close to the quadratic: density 7 times the hull area
  EXPECT_LE(relative_error(exact, 7 * CGAL::to_double(hull_area(s.points))), 1e-3);
}

/// The four nearly collinear sites of the fuzz finding (x,y,f).
const double nearly_collinear[4][3] = {
    {0.14415961271963373, 0.1441596127192574, 0.8662313842512869},
    {0.5118216247002567, 0.5118216247001034, 0.6191590630556869},
    {0.9486494471372439, 0.9486494471378992, 0.5013184396370672},
    {0.9504636963259353, 0.9504636963257537, 0.5012269226915618}};

/// Receives estimated gradients by row.
struct Gradient_map {
  typedef Row_triangulation<Epick>::Vertex_handle key_type;
  typedef Epick::Vector_2 value_type;
  typedef Epick::Vector_2& reference;
  typedef boost::writable_property_map_tag category;
  std::vector<Epick::Vector_2>* g;
  friend void put(const Gradient_map& m, key_type v, const Epick::Vector_2& x) {
    (*m.g)[v->info()] = x;
  }
};

TEST(FiniteResults, MinimumCurvatureOnNearlyCollinearSitesIsNeverOkWithNaN) {
  Row_triangulation<Epick> tr;
  std::vector<double> values;
  for (const auto& r : nearly_collinear) {
    tr.insert(Epick::Point_2(r[0], r[1]))->info() = values.size();
    values.push_back(r[2]);
  }
  ASSERT_EQ(tr.dimension(), 2);
  typedef Row_triangulation<Epick>::Vertex_handle Vertex_handle;
  std::vector<Epick::Vector_2> gradients(values.size(), Epick::Vector_2(7, 7));
  auto value_map = boost::make_function_property_map<Vertex_handle>(
      [&](Vertex_handle v) { return values[v->info()]; });
  const DDT::Gradient_estimation_status status =
      DDT::estimate_gradients_minimum_curvature(tr, value_map, Gradient_map{&gradients});
  bool finite = true;
  for (const Epick::Vector_2& g : gradients)
    finite = finite && std::isfinite(g.x()) && std::isfinite(g.y());
  EXPECT_TRUE(finite);
  if (status == DDT::Gradient_estimation_status::non_finite_result) {
    for (const Epick::Vector_2& g : gradients)
      EXPECT_EQ(g, CGAL::NULL_VECTOR);
  }
  EXPECT_NE(std::string(DDT::status_message(DDT::Gradient_estimation_status::non_finite_result)),
            DDT::status_message(DDT::Gradient_estimation_status::singular_system));
}

// -------------------------------------------------------------------------------------------------
// Through the ddt program.

class FiniteResultsCli : public ddt_test::DdtCli {
protected:
  std::string csv_of(const Samples<Epick>& s) const {
    std::string text = "x,y,f,fx,fy\n";
    char line[200];
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g\n", s.points[i].x(),
                    s.points[i].y(), s.values[i], s.gradients[i].x(), s.gradients[i].y());
      text += line;
    }
    return text;
  }

  /// Rows of a CSV written by ddt (header skipped); "nan" reads as NaN.
  std::vector<std::vector<double>> read_rows(const std::string& file) const {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
      std::vector<double> row;
      std::stringstream cells(line);
      std::string cell;
      while (std::getline(cells, cell, ','))
        row.push_back(std::strtod(cell.c_str(), nullptr));
      rows.push_back(row);
    }
    return rows;
  }
};

TEST_F(FiniteResultsCli, FuzzNeedleEnergyIsRight) {
  ddt_test::write_text(path("needle.csv"), fuzz_needle_csv);
  const ddt_test::Ddt_result run =
      ddt({"fit", "--input", path("needle.csv"), "--report", path("r.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const double energy = report(path("r.json")).get<double>("energy");
  const double exact = CGAL::to_double(planar_energy(to_exact(fuzz_needle_sites())).exact());
  EXPECT_GE(energy, 0);
  EXPECT_LE(relative_error(energy, exact), 1e-9) << energy << " instead of " << exact;
}

TEST_F(FiniteResultsCli, ExactQuadraticNeedlesThroughTheTool) {
  Portable_rng rng(2026);
  Quadratic_case needle;
  needle.offset_x = 1e6;
  needle.width_exponent = 27;
  needle.along_long_axis_only = true;
  Quadratic_case scaled = needle;
  scaled.offset_x = 1e9;
  scaled.scale_exponent = -30;
  scaled.swap_axes = true;
  for (const Quadratic_case& c : {needle, scaled}) {
    const Exact_quadratic_samples data = quadratic_samples(c, rng, 16);
    ddt_test::write_text(path("q.csv"), csv_of(data.samples));
    const ddt_test::Ddt_result run =
        ddt({"fit", "--input", path("q.csv"), "--report", path("q.json")});
    ASSERT_EQ(run.status, 0) << describe(c) << ": " << run.err;
    const double energy = report(path("q.json")).get<double>("energy");
    const double expected = CGAL::to_double(data.expected_energy);
    EXPECT_LE(relative_error(energy, expected), 1e-9)
        << describe(c) << ": " << energy << " instead of " << expected;
  }
}

TEST_F(FiniteResultsCli, GlobalCurvatureOnNearlyCollinearSitesFallsBackVisibly) {
  std::string csv = "x,y,f\n", queries = "x,y\n";
  char line[200];
  for (const auto& r : nearly_collinear) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g\n", r[0], r[1], r[2]);
    csv += line;
    std::snprintf(line, sizeof line, "%.17g,%.17g\n", r[0], r[1]);
    queries += line;
  }
  ddt_test::write_text(path("c.csv"), csv);
  ddt_test::write_text(path("queries.csv"), queries);
  const ddt_test::Ddt_result run =
      ddt({"fit", "--input", path("c.csv"), "--gradients", "global-curvature", "--query",
           path("queries.csv"), "--query-out", path("values.csv"), "--report", path("c.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = report(path("c.json"));
  EXPECT_EQ(r.get<std::string>("gradient_status"), "non_finite_result");
  EXPECT_NE(run.err.find("warning"), std::string::npos) << run.err;
  const double energy = r.get<double>("energy"); // throws on null
  EXPECT_TRUE(std::isfinite(energy) && energy >= 0) << energy;
  const auto rows = read_rows(path("values.csv"));
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t i = 0; i < rows.size(); ++i) // the spline interpolates the values
    EXPECT_NEAR(rows[i][2], nearly_collinear[i][2], 1e-12) << "site " << i;
  EXPECT_EQ(r.get<std::size_t>("outside_queries"), 0u);
}

/// A quadratic on sites in a quadrilateral whose edges miss the grid points, every coordinate
/// multiplied by `scale` (the gradients divided by it).
Samples<Epick> scaled_quadratic_sites(double scale) {
  Portable_rng rng(77);
  const double corners[4][2] = {{0, 0}, {1, 0.1}, {0.3, 1}, {0.05, 0.9}};
  std::vector<std::array<double, 2>> local;
  for (const auto& c : corners)
    local.push_back({{c[0], c[1]}});
  for (int i = 0; i < 20; ++i) { // inside: convex combinations of the corners
    double w[4], sum = 0;
    for (double& x : w)
      sum += x = rng.uniform(0.1, 1);
    std::array<double, 2> p{{0, 0}};
    for (int k = 0; k < 4; ++k)
      for (int d = 0; d < 2; ++d)
        p[d] += w[k] / sum * corners[k][d];
    local.push_back(p);
  }
  Samples<Epick> s;
  for (const auto& p : local) {
    const double x = p[0], y = p[1];
    s.points.emplace_back(x * scale, y * scale);
    s.values.push_back(1 + x - 2 * y + 0.75 * x * x - 0.5 * x * y + 1.25 * y * y);
    s.gradients.emplace_back((1 + 1.5 * x - 0.5 * y) / scale, (-2 - 0.5 * x + 2.5 * y) / scale);
  }
  return s;
}

/// Energy density of the quadratic above: q_xx = 1.5, q_xy = -0.5, q_yy = 2.5.
constexpr double scaled_quadratic_density = 1.5 * 1.5 + 2 * 0.25 + 2.5 * 2.5;

TEST_F(FiniteResultsCli, ExtremeCoordinateScalesGiveFiniteResultsAndRightOutsideCounts) {
  for (double scale : {1e80, 1e-100, 1e-150, 1e306}) {
    const Samples<Epick> s = scaled_quadratic_sites(scale);
    ddt_test::write_text(path("s.csv"), csv_of(s));
    const ddt_test::Ddt_result run =
        ddt({"fit", "--input", path("s.csv"), "--grid", "9", "--grid-out", path("grid.csv"),
             "--report", path("s.json")});
    ASSERT_EQ(run.status, 0) << "scale " << scale << ": " << run.err;
    const auto r = report(path("s.json"));
    const double energy = r.get<double>("energy"); // throws on null
    EXPECT_GE(energy, 0) << scale;
    // energy scales as 1/scale^2 for fixed values; below the smallest double it is 0
    const double expected = scaled_quadratic_density *
                            CGAL::to_double(hull_area(scaled_quadratic_sites(1).points)) / scale /
                            scale;
    if (expected > 1e-300)
      EXPECT_LE(relative_error(energy, expected), 1e-6) << scale << ": " << energy;
    else
      EXPECT_LE(energy, 1e-300) << scale;

    // Every grid value is finite inside the hull and NaN outside, and the counts agree with an
    // independent exact point-in-hull test.
    std::vector<Epick::Point_2> hull;
    CGAL::convex_hull_2(s.points.begin(), s.points.end(), std::back_inserter(hull));
    std::size_t outside = 0;
    const auto rows = read_rows(path("grid.csv"));
    ASSERT_EQ(rows.size(), 81u);
    for (const auto& row : rows) {
      const Epick::Point_2 q(row[0], row[1]);
      const bool out =
          CGAL::bounded_side_2(hull.begin(), hull.end(), q, Epick()) == CGAL::ON_UNBOUNDED_SIDE;
      outside += out;
      EXPECT_EQ(out, std::isnan(row[2])) << "scale " << scale << " at " << q;
      if (!out) {
        const double x = row[0] / scale, y = row[1] / scale;
        const double f = 1 + x - 2 * y + 0.75 * x * x - 0.5 * x * y + 1.25 * y * y;
        EXPECT_NEAR(row[2], f, 1e-9) << "scale " << scale << " at " << q;
      }
    }
    EXPECT_GT(outside, 0u);
    EXPECT_EQ(r.get<std::size_t>("grid.outside"), outside) << scale;
    EXPECT_EQ(r.get<std::size_t>("outside_queries"), outside) << scale;
  }
}

// Coordinates near the largest double, whose differences overflow: constant data.
TEST_F(FiniteResultsCli, CoordinatesNearTheLargestDoubleGiveFiniteResults) {
  const double big = 1.7e308;
  const std::vector<Epick::Point_2> sites = {
      {-big, -big}, {big, -0.9 * big}, {0.1 * big, big}, {-0.8 * big, 0.7 * big}, {0, 0}};
  std::string csv = "x,y,f,fx,fy\n";
  char line[200];
  for (const Epick::Point_2& p : sites) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,2.5,0,0\n", p.x(), p.y());
    csv += line;
  }
  ddt_test::write_text(path("big.csv"), csv);
  const ddt_test::Ddt_result run =
      ddt({"fit", "--input", path("big.csv"), "--grid", "7", "--grid-out", path("grid.csv"),
           "--report", path("big.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = report(path("big.json"));
  EXPECT_EQ(r.get<double>("energy"), 0.0);
  std::vector<Epick::Point_2> hull;
  CGAL::convex_hull_2(sites.begin(), sites.end(), std::back_inserter(hull));
  std::size_t outside = 0;
  const auto rows = read_rows(path("grid.csv"));
  ASSERT_EQ(rows.size(), 49u);
  for (const auto& row : rows) {
    ASSERT_TRUE(std::isfinite(row[0]) && std::isfinite(row[1]));
    const bool out = CGAL::bounded_side_2(hull.begin(), hull.end(), Epick::Point_2(row[0], row[1]),
                                          Epick()) == CGAL::ON_UNBOUNDED_SIDE;
    outside += out;
    if (out)
      EXPECT_TRUE(std::isnan(row[2])) << row[0] << ", " << row[1];
    else
      EXPECT_NEAR(row[2], 2.5, 1e-12) << row[0] << ", " << row[1];
  }
  EXPECT_GT(outside, 0u);
  EXPECT_EQ(r.get<std::size_t>("outside_queries"), outside);
}

TEST_F(FiniteResultsCli, HugeGradientsAreRefusedWhenTheEnergyOverflows) {
  Samples<Epick> s = scaled_quadratic_sites(1);
  for (auto& g : s.gradients)
    g = g * 1e306;
  ddt_test::write_text(path("g.csv"), csv_of(s));
  const ddt_test::Ddt_result run =
      ddt({"fit", "--input", path("g.csv"), "--report", path("g.json")});
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find("exceeds the largest double"), std::string::npos) << run.err;
}

TEST_F(FiniteResultsCli, OptimizeReportsFiniteEnergiesAtExtremeScales) {
  for (double scale : {1e80, 1e-100}) {
    const Samples<Epick> s = scaled_quadratic_sites(scale);
    ddt_test::write_text(path("o.csv"), csv_of(s));
    const ddt_test::Ddt_result run =
        ddt({"optimize", "--input", path("o.csv"), "--report", path("o.json")});
    ASSERT_EQ(run.status, 0) << "scale " << scale << ": " << run.err;
    const auto r = report(path("o.json"));
    const double expected = scaled_quadratic_density *
                            CGAL::to_double(hull_area(scaled_quadratic_sites(1).points)) / scale /
                            scale;
    for (const char* key : {"energy", "energy_before", "energy_after"})
      EXPECT_LE(relative_error(r.get<double>(key), expected), 1e-6) << key << " at " << scale;
  }
}

} // namespace test_finite_results_test
