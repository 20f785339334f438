// Tests of parameterize_disk_mesh() (CGAL's Surface_mesh_parameterization behind a topology check,
// normalisation and distortion measures) and of remesh_in_parameter_domain().

#include <CGAL/Data_dependent_triangulation/parameterize_disk_mesh.h>
#include <CGAL/Data_dependent_triangulation/remesh_in_parameter_domain.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <gtest/gtest.h>

#include "test_random.h"
#include "test_working_directory.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace DDT = CGAL::Data_dependent_triangulation;

namespace mesh_parameterization_test {

typedef CGAL::Epick K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef Mesh::Property_map<Vertex, Point_2> UV_map;

// The repository's copy (test/data; the build defines DDT_TEST_DATA_DIR).
std::string nefertiti_path() { return std::string(DDT_TEST_DATA_DIR) + "/nefertiti.off"; }

// n x n grid on [0,1]^2 (x = i/(n-1), y = j/(n-1)) lifted by z = f(x, y), each cell split along the
// diagonal (i,j)-(i+1,j+1), faces counterclockwise seen from +z. `warp` moves x and y.
Mesh grid_mesh(
    int n, const std::function<double(double, double)>& f,
    const std::function<double(double)>& warp = [](double t) { return t; }) {
  Mesh m;
  std::vector<Vertex> v(std::size_t(n * n));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = warp(double(i) / (n - 1)), y = warp(double(j) / (n - 1));
      v[std::size_t(j * n + i)] = m.add_vertex(Point_3(x, y, f(x, y)));
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const Vertex a = v[std::size_t(j * n + i)], b = v[std::size_t(j * n + i + 1)],
                   c = v[std::size_t((j + 1) * n + i + 1)], d = v[std::size_t((j + 1) * n + i)];
      m.add_face(a, b, c);
      m.add_face(a, c, d);
    }
  return m;
}

// Polar disk of radius 1: a centre (unless `annulus`) and `rings` rings of 6k (or `sectors`)
// vertices, mapped by `lift` from (x, y) in the unit disk.
Mesh polar_mesh(int rings, int sectors, bool annulus,
                const std::function<Point_3(double, double)>& lift) {
  Mesh m;
  std::vector<std::vector<Vertex>> ring(std::size_t(rings + 1));
  const int first = annulus ? 1 : 0;
  for (int r = first; r <= rings; ++r) {
    const int count = r == 0 ? 1 : sectors;
    const double radius = double(r) / rings;
    for (int s = 0; s < count; ++s) {
      const double a = 2 * CGAL_PI * (s + 0.5 * (r % 2)) / count;
      ring[std::size_t(r)].push_back(
          m.add_vertex(lift(radius * std::cos(a), radius * std::sin(a))));
    }
  }
  for (int r = first; r < rings; ++r) {
    const auto& in = ring[std::size_t(r)];
    const auto& out = ring[std::size_t(r + 1)];
    for (int s = 0; s < sectors; ++s) {
      const std::size_t s0 = std::size_t(s), s1 = std::size_t((s + 1) % sectors);
      if (r == 0) {
        m.add_face(in[0], out[s0], out[s1]);
      } else {
        m.add_face(in[s0], out[s0], out[s1]);
        m.add_face(in[s0], out[s1], in[s1]);
      }
    }
  }
  return m;
}

Point_3 flat(double x, double y) { return Point_3(x, y, 0); }
Point_3 saddle(double x, double y) { return Point_3(x, y, 0.5 * (x * x - y * y)); }
// Hemisphere cap: radius r in the disk -> polar angle r * 80 degrees on the unit sphere.
Point_3 cap(double x, double y) {
  const double r = std::sqrt(x * x + y * y), theta = r * 80.0 * CGAL_PI / 180.0;
  const double s = r > 0 ? std::sin(theta) / r : 1.0;
  return Point_3(x * s, y * s, std::cos(theta));
}

UV_map add_uv(Mesh& m) { return m.add_property_map<Vertex, Point_2>("v:uv", Point_2(0, 0)).first; }

const DDT::Mesh_parameterization_method all_methods[] = {
    DDT::Mesh_parameterization_method::tutte_barycentric,
    DDT::Mesh_parameterization_method::mean_value,
    DDT::Mesh_parameterization_method::discrete_conformal,
    DDT::Mesh_parameterization_method::discrete_authalic,
    DDT::Mesh_parameterization_method::lscm,
    DDT::Mesh_parameterization_method::arap,
    DDT::Mesh_parameterization_method::iterative_authalic};

// Largest distance from the vertices of `remesh` to the triangles of `mesh`.
double distance_to_mesh(const Mesh& remesh, const Mesh& mesh) {
  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> Tree;
  Tree tree(faces(mesh).first, faces(mesh).second, mesh);
  double d = 0;
  for (Vertex v : remesh.vertices())
    d = std::max(d, std::sqrt(tree.squared_distance(remesh.point(v))));
  return d;
}

std::size_t faces_of_degree(const Mesh& m, std::size_t degree) {
  std::size_t count = 0;
  for (auto f : m.faces())
    if (CGAL::halfedges_around_face(m.halfedge(f), m).size() == degree)
      ++count;
  return count;
}

TEST(Mesh_parameterization, every_method_has_a_name_that_reads_back) {
  std::set<std::string> names;
  for (auto m : all_methods) {
    const std::string name = DDT::choice_name(m);
    EXPECT_FALSE(name.empty());
    names.insert(name);
    DDT::Mesh_parameterization_method back = DDT::Mesh_parameterization_method::arap;
    if (m == back)
      back = DDT::Mesh_parameterization_method::lscm;
    EXPECT_TRUE(DDT::parse_choice(name, back));
    EXPECT_EQ(back, m);
  }
  EXPECT_EQ(names.size(), std::size(all_methods));
  DDT::Mesh_parameterization_method m = DDT::Mesh_parameterization_method::lscm;
  EXPECT_FALSE(DDT::parse_choice("harmonic", m));
  EXPECT_EQ(m, DDT::Mesh_parameterization_method::lscm);
  EXPECT_STREQ(DDT::choice_name(DDT::Mesh_parameterization_method::mean_value), "mean-value");
}

// Distortion measures against hand computations on one triangle.
TEST(Mesh_parameterization, distortion_of_a_hand_computed_triangle) {
  Mesh m;
  const Vertex a = m.add_vertex(Point_3(0, 0, 0)), b = m.add_vertex(Point_3(2, 0, 0)),
               c = m.add_vertex(Point_3(0, 1, 0));
  m.add_face(a, b, c);
  UV_map uv = add_uv(m);
  uv[a] = Point_2(0, 0);
  uv[b] = Point_2(1, 0);
  uv[c] = Point_2(0, 1);
  const auto d = DDT::compute_mesh_parameterization_distortion(m, uv);
  // Angles 3D: 90, atan(1/2), atan(2) degrees; uv: 90, 45, 45.
  const double e1 = 45.0 - std::atan(0.5) * 180 / CGAL_PI,
               e2 = std::atan(2.0) * 180 / CGAL_PI - 45.0;
  EXPECT_NEAR(d.mean_angle_distortion_deg, (e1 + e2) / 3, 1e-12);
  EXPECT_NEAR(d.max_angle_distortion_deg, std::max(e1, e2), 1e-12);
  EXPECT_NEAR(d.max_area_distortion, 0.0, 1e-15); // one triangle: normalised ratio 1
  // Sander: S_s = (2,0,0), S_t = (0,1,0): L2^2 = (4 + 1) / 2; times A_uv / A_3d = 1/2.
  EXPECT_NEAR(d.l2_stretch, std::sqrt(2.5 * 0.5), 1e-14);
  // Second way: singular values of the Jacobian (Eigen SVD), L2^2 = (s1^2 + s2^2) / 2.
  Eigen::Matrix<double, 3, 2> jacobian;
  jacobian << 2, 0, 0, 1, 0, 0;
  const Eigen::Vector2d s = jacobian.jacobiSvd().singularValues();
  EXPECT_NEAR(d.l2_stretch, std::sqrt(0.5 * s.squaredNorm() * 0.5), 1e-14);
  EXPECT_EQ(d.flipped_triangles, 0u);
  // Mirror one vertex through the opposite edge: the triangle flips, angles are unchanged.
  Mesh two = m;
  const Vertex e = two.add_vertex(Point_3(2, 1, 0));
  two.add_face(b, e, c);
  UV_map uv2 = two.property_map<Vertex, Point_2>("v:uv").first;
  uv2[a] = Point_2(0, 0);
  uv2[b] = Point_2(1, 0);
  uv2[c] = Point_2(0, 1);
  uv2[e] = Point_2(-1, 1.5); // flips (b, e, c)
  EXPECT_EQ(CGAL::orientation(uv2[b], uv2[e], uv2[c]), CGAL::NEGATIVE);
  EXPECT_EQ(DDT::compute_mesh_parameterization_distortion(two, uv2).flipped_triangles, 1u);
}

// A similarity (rotation, scale 3, translation) of a planar mesh: no angle or area distortion,
// stretch 1; a non-uniform scale gives the closed-form stretch.
TEST(Mesh_parameterization, distortion_of_similarities_and_affine_maps) {
  Mesh m = polar_mesh(4, 12, false, &flat);
  UV_map uv = add_uv(m);
  const double c = std::cos(0.3), s = std::sin(0.3);
  for (Vertex v : m.vertices()) {
    const Point_3& p = m.point(v);
    uv[v] = Point_2(3 * (c * p.x() - s * p.y()) + 1, 3 * (s * p.x() + c * p.y()) - 2);
  }
  auto d = DDT::compute_mesh_parameterization_distortion(m, uv);
  EXPECT_LT(d.max_angle_distortion_deg, 1e-10);
  EXPECT_LT(d.max_area_distortion, 1e-12);
  EXPECT_NEAR(d.l2_stretch, 1.0, 1e-12);
  EXPECT_EQ(d.flipped_triangles, 0u);
  // uv = (2x, y): every triangle area doubles (area distortion 0 after normalisation); the map
  // uv -> 3D has singular values 1/2, 1: L2 = sqrt((1/4 + 1)/2) times sqrt(A_uv/A_3d) = sqrt(2).
  for (Vertex v : m.vertices())
    uv[v] = Point_2(2 * m.point(v).x(), m.point(v).y());
  d = DDT::compute_mesh_parameterization_distortion(m, uv);
  EXPECT_LT(d.max_area_distortion, 1e-12);
  EXPECT_NEAR(d.l2_stretch, std::sqrt(0.625 * 2.0), 1e-12);
  EXPECT_GT(d.max_angle_distortion_deg, 5.0);
}

// Tutte with the square border on a regular planar grid: the grid itself solves the barycentric
// equations (neighbours in symmetric pairs), so uv == (x, y).
TEST(Mesh_parameterization, tutte_square_border_on_a_grid_reproduces_the_grid) {
  Mesh m = grid_mesh(9, [](double, double) { return 0.0; });
  UV_map uv = add_uv(m);
  const auto r = DDT::parameterize_disk_mesh(
      m, uv, DDT::Mesh_parameterization_method::tutte_barycentric,
      DDT::parameters::parameter_domain_border(DDT::Parameter_domain_border::square));
  ASSERT_EQ(r.status, DDT::Mesh_parameterization_status::success) << r.message;
  // The first corner is a mesh corner, but which one is CGAL's: compare up to the square's
  // symmetries that keep the orientation (rotations by multiples of 90 degrees).
  double best = 1e300;
  for (int rot = 0; rot < 4; ++rot) {
    double err = 0;
    for (Vertex v : m.vertices()) {
      double x = m.point(v).x(), y = m.point(v).y();
      for (int k = 0; k < rot; ++k) {
        const double t = x;
        x = 1 - y;
        y = t;
      }
      err = std::max(err, std::hypot(uv[v].x() - x, uv[v].y() - y));
    }
    best = std::min(best, err);
  }
  EXPECT_LT(best, 1e-12);
  EXPECT_LT(r.distortion.max_angle_distortion_deg, 1e-9);
  EXPECT_EQ(r.distortion.flipped_triangles, 0u);
  // Square border: the uv domain is exactly [0,1]^2.
  double umin = 1, umax = 0, vmin = 1, vmax = 0;
  for (Vertex v : m.vertices()) {
    umin = std::min(umin, uv[v].x());
    umax = std::max(umax, uv[v].x());
    vmin = std::min(vmin, uv[v].y());
    vmax = std::max(vmax, uv[v].y());
  }
  EXPECT_EQ(umin, 0.0);
  EXPECT_EQ(vmin, 0.0);
  EXPECT_EQ(umax, 1.0);
  EXPECT_EQ(vmax, 1.0);
}

// Mean value and discrete conformal on a planar disk with a circular border: reproduce the
// (similar) disk, so the angle distortion vanishes.
TEST(Mesh_parameterization, planar_disk_has_no_angle_distortion) {
  for (auto method : {DDT::Mesh_parameterization_method::mean_value,
                      DDT::Mesh_parameterization_method::discrete_conformal,
                      DDT::Mesh_parameterization_method::lscm}) {
    Mesh m = polar_mesh(5, 16, false, &flat);
    UV_map uv = add_uv(m);
    const auto r = DDT::parameterize_disk_mesh(m, uv, method);
    ASSERT_EQ(r.status, DDT::Mesh_parameterization_status::success) << r.message;
    EXPECT_LT(r.distortion.max_angle_distortion_deg, 1e-6) << DDT::choice_name(method);
    EXPECT_LT(r.distortion.max_area_distortion, 1e-6) << DDT::choice_name(method);
    EXPECT_NEAR(r.distortion.l2_stretch, 1.0, 1e-6) << DDT::choice_name(method);
  }
  // Tutte's uniform weights do not reproduce an irregular planar mesh.
  Mesh m = polar_mesh(5, 16, false, &flat);
  UV_map uv = add_uv(m);
  const auto r =
      DDT::parameterize_disk_mesh(m, uv, DDT::Mesh_parameterization_method::tutte_barycentric);
  ASSERT_EQ(r.status, DDT::Mesh_parameterization_status::success);
  EXPECT_GT(r.distortion.max_angle_distortion_deg, 1.0);
}

// Every method on curved disks (saddle height field, hemisphere cap), both borders.
TEST(Mesh_parameterization, every_method_on_curved_disks) {
  const Private_working_directory cwd("every_method_on_curved_disks");
  for (auto lift : {&saddle, &cap})
    for (auto method : all_methods)
      for (auto border :
           {DDT::Parameter_domain_border::circle, DDT::Parameter_domain_border::square}) {
        Mesh m = polar_mesh(6, 18, false, lift);
        UV_map uv = add_uv(m);
        const auto r = DDT::parameterize_disk_mesh(
            m, uv, method, DDT::parameters::parameter_domain_border(border));
        const std::string what =
            std::string(DDT::choice_name(method)) +
            (border == DDT::Parameter_domain_border::square ? " square" : " circle");
        ASSERT_EQ(r.status, DDT::Mesh_parameterization_status::success)
            << what << ": " << r.message;
        EXPECT_EQ(r.distortion.flipped_triangles, 0u) << what;
        EXPECT_TRUE(std::isfinite(r.distortion.l2_stretch)) << what;
        EXPECT_GE(r.distortion.l2_stretch, 1.0 - 1e-12) << what; // Sander: >= 1 after normalisation
        // Normalised into [0,1]^2, touching it on both sides of one direction at least.
        double umin = 1e9, umax = -1e9, vmin = 1e9, vmax = -1e9;
        for (Vertex v : m.vertices()) {
          umin = std::min(umin, uv[v].x());
          umax = std::max(umax, uv[v].x());
          vmin = std::min(vmin, uv[v].y());
          vmax = std::max(vmax, uv[v].y());
        }
        EXPECT_GE(umin, -1e-12) << what;
        EXPECT_GE(vmin, -1e-12) << what;
        EXPECT_LE(umax, 1 + 1e-12) << what;
        EXPECT_LE(vmax, 1 + 1e-12) << what;
        EXPECT_NEAR(std::max(umax - umin, vmax - vmin), 1.0, 1e-9) << what;
      }
}

// A vertex_point_map different from the internal points: the copy path.
TEST(Mesh_parameterization, vertex_point_map_is_used) {
  Mesh m = polar_mesh(5, 16, false, &cap);
  auto other = m.add_property_map<Vertex, Point_3>("v:flat").first;
  for (Vertex v : m.vertices())
    other[v] = Point_3(m.point(v).x(), m.point(v).y(), 0);
  UV_map uv = add_uv(m);
  const auto r = DDT::parameterize_disk_mesh(m, uv, DDT::Mesh_parameterization_method::mean_value,
                                             CGAL::parameters::vertex_point_map(other));
  ASSERT_EQ(r.status, DDT::Mesh_parameterization_status::success) << r.message;
  // Flattened points: mean value reproduces them (the cap's points would not be).
  EXPECT_LT(r.distortion.max_angle_distortion_deg, 1e-6);
  const auto d = DDT::compute_mesh_parameterization_distortion(
      m, uv, CGAL::parameters::vertex_point_map(other));
  EXPECT_NEAR(d.max_angle_distortion_deg, r.distortion.max_angle_distortion_deg, 1e-12);
  EXPECT_GT(DDT::compute_mesh_parameterization_distortion(m, uv).max_angle_distortion_deg, 1.0);
}

TEST(Mesh_parameterization, bad_input_gets_the_right_status) {
  {
    Mesh m;
    CGAL::make_icosahedron(m, Point_3(0, 0, 0), 1.0);
    UV_map uv = add_uv(m);
    const auto r =
        DDT::parameterize_disk_mesh(m, uv, DDT::Mesh_parameterization_method::mean_value);
    EXPECT_EQ(r.status, DDT::Mesh_parameterization_status::not_a_topological_disk);
    EXPECT_NE(r.message.find("0 border cycle"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("Euler characteristic 2"), std::string::npos) << r.message;
  }
  {
    Mesh m = polar_mesh(4, 12, true, &flat); // annulus
    UV_map uv = add_uv(m);
    const auto r = DDT::parameterize_disk_mesh(m, uv, DDT::Mesh_parameterization_method::lscm);
    EXPECT_EQ(r.status, DDT::Mesh_parameterization_status::not_a_topological_disk);
    EXPECT_NE(r.message.find("2 border cycle"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("Euler characteristic 0"), std::string::npos) << r.message;
  }
  {
    Mesh m = grid_mesh(3, [](double, double) { return 0.0; });
    Mesh second = grid_mesh(3, [](double, double) { return 5.0; });
    m.join(second);
    UV_map uv = add_uv(m);
    const auto r = DDT::parameterize_disk_mesh(m, uv, DDT::Mesh_parameterization_method::arap);
    EXPECT_EQ(r.status, DDT::Mesh_parameterization_status::not_a_topological_disk);
    EXPECT_NE(r.message.find("2 connected component"), std::string::npos) << r.message;
  }
  {
    Mesh m; // quad grid 3 x 3 vertices
    std::vector<Vertex> v;
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        v.push_back(m.add_vertex(Point_3(i, j, 0)));
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        m.add_face(v[std::size_t(3 * j + i)], v[std::size_t(3 * j + i + 1)],
                   v[std::size_t(3 * j + i + 4)], v[std::size_t(3 * j + i + 3)]);
    UV_map uv = add_uv(m);
    const auto r =
        DDT::parameterize_disk_mesh(m, uv, DDT::Mesh_parameterization_method::tutte_barycentric);
    EXPECT_EQ(r.status, DDT::Mesh_parameterization_status::not_a_triangle_mesh);
  }
  {
    Mesh m;
    UV_map uv = add_uv(m);
    const auto r =
        DDT::parameterize_disk_mesh(m, uv, DDT::Mesh_parameterization_method::tutte_barycentric);
    EXPECT_EQ(r.status, DDT::Mesh_parameterization_status::empty_mesh);
  }
}

TEST(Mesh_parameterization, nefertiti_every_method) {
  const Private_working_directory cwd("nefertiti_every_method");
  Mesh m;
  const std::string path = nefertiti_path();
  std::ifstream in(path);
  if (!in || !CGAL::IO::read_OFF(in, m))
    GTEST_SKIP() << path << " not readable";
  for (auto method : all_methods) {
    Mesh copy = m;
    UV_map uv = add_uv(copy);
    const auto r = DDT::parameterize_disk_mesh(copy, uv, method);
    const char* what = DDT::choice_name(method);
    ASSERT_EQ(r.status, DDT::Mesh_parameterization_status::success) << what << ": " << r.message;
    EXPECT_EQ(r.distortion.flipped_triangles, 0u) << what;
    EXPECT_TRUE(std::isfinite(r.distortion.mean_angle_distortion_deg)) << what;
    EXPECT_TRUE(std::isfinite(r.distortion.max_area_distortion)) << what;
    EXPECT_TRUE(std::isfinite(r.distortion.l2_stretch)) << what;
    EXPECT_GE(r.distortion.l2_stretch, 1.0) << what;
  }
}

// --- Square corners that separate the border chords (Floater's condition).

// The sides of the loop of n positions cut at the sorted `corners`: whether p and q are both in
// one closed side [c_k, c_k+1] (cyclic). Written from the definition, apart from the library's
// count of corners inside the arcs.
bool on_one_side(const std::array<std::size_t, 4>& corners, std::size_t n, std::size_t p,
                 std::size_t q) {
  for (std::size_t k = 0; k < 4; ++k) {
    const std::size_t from = corners[k], length = (corners[(k + 1) % 4] + n - from) % n;
    auto in_side = [&](std::size_t x) { return (x + n - from) % n <= length; };
    if (in_side(p) && in_side(q))
      return true;
  }
  return false;
}

TEST(Mesh_parameterization, square_corners_separate_every_chord_when_any_corners_can) {
  typedef DDT::internal::Border_chord Chord;
  Portable_rng rng(2026);
  std::size_t solved = 0, unsolvable = 0, moved = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const std::size_t n = std::size_t(rng.integer(4, 11));
    std::vector<double> arc(1, 0.);
    for (std::size_t k = 0; k < n; ++k)
      arc.push_back(arc.back() + rng.uniform(0.1, 1.));
    // Random chords, half of them the third edges of ears (i, i + 2): five ears need five corners.
    std::vector<Chord> chords;
    const int count = rng.integer(0, 6);
    for (int c = 0; c < count; ++c) {
      const std::size_t i = std::size_t(rng.integer(0, int(n) - 1));
      const std::size_t j =
          rng.integer(0, 1) == 0 ? (i + 2) % n : std::size_t(rng.integer(0, int(n) - 1));
      const std::size_t lo = (std::min)(i, j), hi = (std::max)(i, j);
      if (lo + 1 < hi && !(lo == 0 && hi == n - 1)) // not a border edge
        chords.emplace_back(lo, hi);
    }
    const std::array<std::size_t, 4> defaults{{0, n / 4, n / 2, (3 * n) / 4}}; // distinct: n >= 4
    // Brute force over every set of four positions.
    bool possible = false;
    for (std::size_t a = 0; a < n && !possible; ++a)
      for (std::size_t b = a + 1; b < n && !possible; ++b)
        for (std::size_t c = b + 1; c < n && !possible; ++c)
          for (std::size_t d = c + 1; d < n && !possible; ++d)
            possible = std::none_of(chords.begin(), chords.end(), [&](const Chord& h) {
              return on_one_side({{a, b, c, d}}, n, h.first, h.second);
            });
    const auto corners = DDT::internal::square_corners_separating_chords(arc, chords, defaults);
    ASSERT_EQ(corners.has_value(), possible) << "trial " << trial;
    if (!corners) {
      ++unsolvable;
      continue;
    }
    ++solved;
    EXPECT_TRUE(std::is_sorted(corners->begin(), corners->end()));
    EXPECT_EQ(std::set<std::size_t>(corners->begin(), corners->end()).size(), 4u);
    for (const Chord& h : chords)
      EXPECT_FALSE(on_one_side(*corners, n, h.first, h.second)) << "trial " << trial;
    const bool defaults_separate = std::none_of(chords.begin(), chords.end(), [&](const Chord& h) {
      return on_one_side(defaults, n, h.first, h.second);
    });
    if (defaults_separate)
      EXPECT_EQ(*corners, defaults) << "trial " << trial; // nothing to move
    else
      ++moved;
  }
  // The trials cover all three outcomes.
  EXPECT_GT(solved, 100u);
  EXPECT_GT(unsolvable, 10u);
  EXPECT_GT(moved, 100u);
}

// A planar disk of 16 border vertices on a circle around a centre, with an ear at b2 (chord
// b1-b3). Every border vertex has the same angle sum, so CGAL's corners are b0, b4, b8, b12, and
// b1, b2, b3 would lie on one side: the ear would be degenerate in uv. With
// `separate_border_chords` the corners move so that the tip b2 is one.
TEST(Mesh_parameterization, an_ear_on_a_side_moves_a_corner_to_its_tip_when_asked) {
  Mesh m;
  std::vector<Vertex> b;
  for (int k = 0; k < 16; ++k)
    b.push_back(m.add_vertex(Point_3(std::cos(k * M_PI / 8), std::sin(k * M_PI / 8), 0)));
  const Vertex x = m.add_vertex(Point_3(0, 0, 0));
  m.add_face(b[1], b[2], b[3]);
  m.add_face(b[1], b[3], x);
  for (int k = 3; k < 17; ++k)
    if (k % 16 != 1)
      m.add_face(b[k % 16], b[(k + 1) % 16], x);
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(m));
  ASSERT_EQ(m.number_of_faces(), 16u);
  for (auto method : {DDT::Mesh_parameterization_method::mean_value,
                      DDT::Mesh_parameterization_method::tutte_barycentric,
                      DDT::Mesh_parameterization_method::discrete_conformal}) {
    Mesh copy = m;
    UV_map uv = add_uv(copy);
    const auto r = DDT::parameterize_disk_mesh(
        copy, uv, method,
        DDT::parameters::separate_border_chords(
            true, DDT::parameters::parameter_domain_border(DDT::Parameter_domain_border::square)));
    const char* what = DDT::choice_name(method);
    ASSERT_EQ(r.status, DDT::Mesh_parameterization_status::success) << what << ": " << r.message;
    EXPECT_EQ(r.chords_on_one_side, 1u) << what;
    EXPECT_TRUE(r.corners_moved) << what;
    EXPECT_EQ(r.distortion.flipped_triangles, 0u) << what;
    const Point_2 tip = get(uv, b[2]);
    EXPECT_TRUE((tip.x() == 0 || tip.x() == 1) && (tip.y() == 0 || tip.y() == 1))
        << what << ": the tip is at " << tip;
    // Every uv triangle counterclockwise, every border vertex on the square.
    for (auto f : faces(copy)) {
      const auto h = halfedge(f, copy);
      EXPECT_EQ(CGAL::orientation(get(uv, source(h, copy)), get(uv, target(h, copy)),
                                  get(uv, target(next(h, copy), copy))),
                CGAL::LEFT_TURN)
          << what;
    }
    for (int k = 0; k < 16; ++k) {
      const Point_2 p = get(uv, b[k]);
      EXPECT_TRUE(p.x() == 0 || p.x() == 1 || p.y() == 0 || p.y() == 1) << what << ", b" << k;
    }
  }
  // By default CGAL's corners stay: the chord is counted, the ear is degenerate in uv.
  Mesh copy = m;
  UV_map uv = add_uv(copy);
  auto r = DDT::parameterize_disk_mesh(
      copy, uv, DDT::Mesh_parameterization_method::mean_value,
      DDT::parameters::parameter_domain_border(DDT::Parameter_domain_border::square));
  EXPECT_EQ(r.chords_on_one_side, 1u);
  EXPECT_FALSE(r.corners_moved);
  EXPECT_EQ(r.distortion.flipped_triangles, 1u);
  // The circle border has no side: nothing to count or move.
  r = DDT::parameterize_disk_mesh(copy, uv, DDT::Mesh_parameterization_method::mean_value,
                                  DDT::parameters::separate_border_chords(true));
  EXPECT_EQ(r.chords_on_one_side, 0u);
  EXPECT_FALSE(r.corners_moved);
  EXPECT_EQ(r.distortion.flipped_triangles, 0u);
}

// A planar mesh with irregular interior vertices and uv = (x, y): the lift is the identity.
TEST(Parameter_domain_remeshing, planar_mesh_is_reproduced_exactly) {
  Mesh m = grid_mesh(8, [](double, double) { return 0.0; });
  Portable_rng rng(7);
  for (Vertex v : m.vertices()) {
    const Point_3 p = m.point(v);
    if (p.x() > 0 && p.x() < 1 && p.y() > 0 && p.y() < 1)
      m.point(v) = Point_3(p.x() + rng.uniform(-0.04, 0.04), p.y() + rng.uniform(-0.04, 0.04), 0);
  }
  UV_map uv = add_uv(m);
  for (Vertex v : m.vertices())
    uv[v] = Point_2(m.point(v).x(), m.point(v).y());
  {
    Mesh out;
    const auto r = DDT::remesh_in_parameter_domain(m, uv, out, DDT::Remesh_pattern::quad_grid, 11);
    ASSERT_EQ(r.status, DDT::Remesh_status::success) << r.message;
    EXPECT_EQ(out.number_of_vertices(), 121u);
    EXPECT_EQ(out.number_of_faces(), 100u);
    EXPECT_EQ(faces_of_degree(out, 4), 100u);
    ASSERT_EQ(r.rows, 11u);
    ASSERT_EQ(r.cols, 11u);
    ASSERT_EQ(r.grid.size(), 121u);
    double err = 0;
    for (std::size_t j = 0; j < 11; ++j)
      for (std::size_t i = 0; i < 11; ++i) {
        const Point_3& p = r.grid[j * 11 + i];
        err = std::max({err, std::abs(p.x() - double(i) / 10), std::abs(p.y() - double(j) / 10),
                        std::abs(p.z())});
      }
    EXPECT_LT(err, 1e-15);
    EXPECT_EQ(r.snapped_points, 0u);
  }
  {
    Mesh out;
    const auto r = DDT::remesh_in_parameter_domain(m, uv, out, DDT::Remesh_pattern::quad_grid, 6,
                                                   DDT::parameters::output_triangles(true));
    ASSERT_EQ(r.status, DDT::Remesh_status::success) << r.message;
    EXPECT_EQ(out.number_of_vertices(), 36u);
    EXPECT_EQ(faces_of_degree(out, 3), 50u); // 2 (n-1)^2
    EXPECT_EQ(out.number_of_faces(), 50u);
  }
  for (std::size_t levels = 0; levels <= 4; ++levels) {
    Mesh out;
    const auto r = DDT::remesh_in_parameter_domain(
        m, uv, out, DDT::Remesh_pattern::triangle_subdivision, levels);
    ASSERT_EQ(r.status, DDT::Remesh_status::success) << r.message;
    const std::size_t side = (std::size_t(1) << levels) + 1;
    EXPECT_EQ(out.number_of_vertices(), side * side);
    EXPECT_EQ(faces_of_degree(out, 3), 2u << (2 * levels)); // 2 * 4^L
    EXPECT_EQ(out.number_of_faces(), 2u << (2 * levels));
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(out));
    // Regular connectivity: every interior vertex has valence 6.
    for (Vertex v : out.vertices()) {
      if (!out.is_border(v)) {
        EXPECT_EQ(out.degree(v), 6u);
      }
    }
    for (Vertex v : out.vertices())
      EXPECT_LT(std::abs(out.point(v).z()), 1e-15);
    // Same orientation as the input: counterclockwise seen from +z.
    for (auto f : out.faces()) {
      const auto h = out.halfedge(f);
      const Point_3 &a = out.point(out.source(h)), &b = out.point(out.target(h)),
                    &c = out.point(out.target(out.next(h)));
      EXPECT_EQ(
          CGAL::orientation(Point_2(a.x(), a.y()), Point_2(b.x(), b.y()), Point_2(c.x(), c.y())),
          CGAL::POSITIVE);
    }
  }
}

// On curved meshes the lifted vertices lie on the input mesh.
TEST(Parameter_domain_remeshing, lifted_vertices_lie_on_the_curved_mesh) {
  {
    Mesh m = polar_mesh(8, 24, false, &saddle);
    UV_map uv = add_uv(m);
    const auto p = DDT::parameterize_disk_mesh(
        m, uv, DDT::Mesh_parameterization_method::mean_value,
        DDT::parameters::parameter_domain_border(DDT::Parameter_domain_border::square));
    ASSERT_EQ(p.status, DDT::Mesh_parameterization_status::success) << p.message;
    Mesh out;
    const auto r = DDT::remesh_in_parameter_domain(m, uv, out, DDT::Remesh_pattern::quad_grid, 25);
    ASSERT_EQ(r.status, DDT::Remesh_status::success) << r.message;
    EXPECT_EQ(out.number_of_vertices(), 625u);
    EXPECT_LT(distance_to_mesh(out, m), 1e-12);
    // Second way: brute-force point location (every uv triangle) and barycentric lifting.
    ASSERT_EQ(r.grid.size(), 625u);
    double worst = 0;
    for (std::size_t k = 0; k < r.grid.size(); ++k) {
      const double u = double(k % 25) / 24, w = double(k / 25) / 24;
      bool found = false;
      for (auto f : m.faces()) {
        const auto h = m.halfedge(f);
        const Vertex a = m.source(h), b = m.target(h), c = m.target(m.next(h));
        const double area = CGAL::area(uv[a], uv[b], uv[c]);
        const Point_2 q(u, w);
        const double la = CGAL::area(q, uv[b], uv[c]) / area,
                     lb = CGAL::area(uv[a], q, uv[c]) / area;
        const double lc = 1 - la - lb;
        if (la < -1e-12 || lb < -1e-12 || lc < -1e-12)
          continue;
        const Point_3 p(la * m.point(a).x() + lb * m.point(b).x() + lc * m.point(c).x(),
                        la * m.point(a).y() + lb * m.point(b).y() + lc * m.point(c).y(),
                        la * m.point(a).z() + lb * m.point(b).z() + lc * m.point(c).z());
        worst = std::max(worst, std::sqrt(CGAL::squared_distance(p, r.grid[k])));
        found = true;
        break;
      }
      EXPECT_TRUE(found) << u << " " << w;
    }
    EXPECT_LT(worst, 1e-12);
    // A circle border does not cover the square.
    UV_map uv2 = m.add_property_map<Vertex, Point_2>("v:uv2").first;
    ASSERT_EQ(
        DDT::parameterize_disk_mesh(m, uv2, DDT::Mesh_parameterization_method::mean_value).status,
        DDT::Mesh_parameterization_status::success);
    Mesh out2;
    const auto bad =
        DDT::remesh_in_parameter_domain(m, uv2, out2, DDT::Remesh_pattern::quad_grid, 9);
    EXPECT_EQ(bad.status, DDT::Remesh_status::point_outside_domain);
    EXPECT_NE(bad.message.find("vertices"), std::string::npos) << bad.message;
    EXPECT_EQ(out2.number_of_vertices(), 0u);
    // ... but contains the inscribed triangle.
    for (std::size_t levels : {0u, 1u, 3u}) {
      Mesh out3;
      const auto t = DDT::remesh_in_parameter_domain(
          m, uv2, out3, DDT::Remesh_pattern::inscribed_triangle_subdivision, levels);
      ASSERT_EQ(t.status, DDT::Remesh_status::success) << t.message;
      const std::size_t k = std::size_t(1) << levels;
      EXPECT_EQ(out3.number_of_vertices(), (k + 1) * (k + 2) / 2);
      EXPECT_EQ(out3.number_of_faces(), k * k);
      EXPECT_TRUE(t.grid.empty());
      EXPECT_LT(distance_to_mesh(out3, m), 1e-12);
    }
  }
  {
    Mesh m = polar_mesh(8, 24, false, &cap);
    UV_map uv = add_uv(m);
    ASSERT_EQ(DDT::parameterize_disk_mesh(
                  m, uv, DDT::Mesh_parameterization_method::discrete_conformal,
                  DDT::parameters::parameter_domain_border(DDT::Parameter_domain_border::square))
                  .status,
              DDT::Mesh_parameterization_status::success);
    Mesh out;
    const auto r =
        DDT::remesh_in_parameter_domain(m, uv, out, DDT::Remesh_pattern::triangle_subdivision, 4,
                                        DDT::parameters::area_equalizing_iterations(5));
    ASSERT_EQ(r.status, DDT::Remesh_status::success) << r.message;
    EXPECT_LT(distance_to_mesh(out, m), 1e-12);
    EXPECT_GT(r.accepted_moves, 0u);
  }
}

// A planar mesh warped by x -> x^2 with the regular grid as uv: the uniform planar remesh lifts to
// very uneven areas; the smoothing evens them out and never flips a planar triangle (the lift of
// this planar mesh preserves orientation, so a flipped planar triangle would show in 3D).
TEST(Parameter_domain_remeshing, area_equalizing_smoothing_evens_areas_without_flips) {
  const int n = 12;
  Mesh m = grid_mesh(
      n, [](double, double) { return 0.0; }, [](double t) { return 0.05 + t * t; });
  UV_map uv = add_uv(m);
  {
    std::size_t k = 0;
    for (Vertex v : m.vertices()) { // vertices in creation order: row-major
      uv[v] = Point_2(double(k % n) / (n - 1), double(k / n) / (n - 1));
      ++k;
    }
  }
  Mesh plain, smooth;
  const auto r0 =
      DDT::remesh_in_parameter_domain(m, uv, plain, DDT::Remesh_pattern::triangle_subdivision, 3);
  const auto r1 =
      DDT::remesh_in_parameter_domain(m, uv, smooth, DDT::Remesh_pattern::triangle_subdivision, 3,
                                      DDT::parameters::area_equalizing_iterations(30));
  ASSERT_EQ(r0.status, DDT::Remesh_status::success) << r0.message;
  ASSERT_EQ(r1.status, DDT::Remesh_status::success) << r1.message;
  EXPECT_EQ(r0.area_ratio_before, r0.area_ratio_after);
  EXPECT_EQ(r0.area_ratio_before, r1.area_ratio_before);
  EXPECT_GT(r1.area_ratio_before, 10.0);
  // Measured: max/min 175 -> 1.94, coefficient of variation 0.87 -> 0.14.
  EXPECT_LT(r1.area_ratio_after, 0.05 * r1.area_ratio_before);
  EXPECT_LT(r1.area_variation_after, 0.25 * r1.area_variation_before);
  EXPECT_GT(r1.accepted_moves, 0u);
  // Recompute the ratio from the output mesh (second way).
  double mn = 1e300, mx = 0;
  for (auto f : smooth.faces()) {
    const auto h = smooth.halfedge(f);
    const Point_3 &a = smooth.point(smooth.source(h)), &b = smooth.point(smooth.target(h)),
                  &c = smooth.point(smooth.target(smooth.next(h)));
    const CGAL::Orientation o =
        CGAL::orientation(Point_2(a.x(), a.y()), Point_2(b.x(), b.y()), Point_2(c.x(), c.y()));
    EXPECT_EQ(o, CGAL::POSITIVE);
    const double area = std::sqrt(CGAL::squared_area(a, b, c));
    mn = std::min(mn, area);
    mx = std::max(mx, area);
  }
  EXPECT_NEAR(mx / mn, r1.area_ratio_after, 1e-9 * r1.area_ratio_after);
  EXPECT_LT(distance_to_mesh(smooth, m), 1e-12);
}

TEST(Parameter_domain_remeshing, bad_input_gets_the_right_status) {
  Mesh m = grid_mesh(4, [](double, double) { return 0.0; });
  UV_map uv = add_uv(m);
  for (Vertex v : m.vertices())
    uv[v] = Point_2(m.point(v).x(), m.point(v).y());
  Mesh out;
  EXPECT_EQ(DDT::remesh_in_parameter_domain(m, uv, out, DDT::Remesh_pattern::quad_grid, 1).status,
            DDT::Remesh_status::invalid_resolution);
  EXPECT_EQ(
      DDT::remesh_in_parameter_domain(m, uv, out, DDT::Remesh_pattern::triangle_subdivision, 16)
          .status,
      DDT::Remesh_status::invalid_resolution);
  // Fold one interior vertex over its neighbours.
  Vertex inner = *std::next(m.vertices().begin(), 5);
  uv[inner] = Point_2(0.9, 0.9);
  const auto r = DDT::remesh_in_parameter_domain(m, uv, out, DDT::Remesh_pattern::quad_grid, 5);
  EXPECT_EQ(r.status, DDT::Remesh_status::flipped_parameterization);
  EXPECT_EQ(out.number_of_vertices(), 0u);
  Mesh empty;
  UV_map uv_empty = add_uv(empty);
  EXPECT_EQ(DDT::remesh_in_parameter_domain(empty, uv_empty, out, DDT::Remesh_pattern::quad_grid, 5)
                .status,
            DDT::Remesh_status::empty_mesh);
  // Clockwise uv (mirrored) is accepted; the output keeps the input orientation.
  for (Vertex v : m.vertices())
    uv[v] = Point_2(m.point(v).x(), 1 - m.point(v).y());
  const auto mirrored =
      DDT::remesh_in_parameter_domain(m, uv, out, DDT::Remesh_pattern::triangle_subdivision, 2);
  ASSERT_EQ(mirrored.status, DDT::Remesh_status::success) << mirrored.message;
  for (auto f : out.faces()) {
    const auto h = out.halfedge(f);
    const Point_3 &a = out.point(out.source(h)), &b = out.point(out.target(h)),
                  &c = out.point(out.target(out.next(h)));
    EXPECT_EQ(
        CGAL::orientation(Point_2(a.x(), a.y()), Point_2(b.x(), b.y()), Point_2(c.x(), c.y())),
        CGAL::POSITIVE);
  }
}

// The same pipeline on another kernel (Simple_cartesian<double>).
TEST(Parameter_domain_remeshing, simple_cartesian_kernel) {
  typedef CGAL::Simple_cartesian<double> SC;
  typedef CGAL::Surface_mesh<SC::Point_3> SC_mesh;
  typedef SC_mesh::Vertex_index SC_vertex;
  const Mesh source = polar_mesh(6, 18, false, &saddle);
  SC_mesh m;
  std::map<Vertex, SC_vertex> to;
  for (Vertex v : source.vertices()) {
    const Point_3& p = source.point(v);
    to[v] = m.add_vertex(SC::Point_3(p.x(), p.y(), p.z()));
  }
  for (auto f : source.faces()) {
    std::vector<SC_vertex> face;
    for (Vertex v : CGAL::vertices_around_face(source.halfedge(f), source))
      face.push_back(to[v]);
    m.add_face(face);
  }
  auto uv = m.add_property_map<SC_vertex, SC::Point_2>("v:uv").first;
  const auto r = DDT::parameterize_disk_mesh(
      m, uv, DDT::Mesh_parameterization_method::mean_value,
      DDT::parameters::parameter_domain_border(DDT::Parameter_domain_border::square));
  ASSERT_EQ(r.status, DDT::Mesh_parameterization_status::success) << r.message;
  EXPECT_EQ(r.distortion.flipped_triangles, 0u);
  SC_mesh out;
  const auto q = DDT::remesh_in_parameter_domain(m, uv, out, DDT::Remesh_pattern::quad_grid, 8,
                                                 DDT::parameters::area_equalizing_iterations(3));
  ASSERT_EQ(q.status, DDT::Remesh_status::success) << q.message;
  EXPECT_EQ(out.number_of_vertices(), 64u);
  EXPECT_EQ(out.number_of_faces(), 49u);
  // The grid's corners are the square's corners, which are mesh vertices (border corners).
  for (const SC::Point_3& corner : {q.grid.front(), q.grid.back()}) {
    double best = 1e300;
    for (SC_vertex v : m.vertices())
      best = std::min(best, std::sqrt(CGAL::squared_distance(m.point(v), corner)));
    EXPECT_LT(best, 1e-12);
  }
}

// --- Scale work (issue 12): one preconditioner for the u and v solves.

/// CGAL's mean value parameterization of `m` (square border at its sharpest corner) with the
/// solver traits given.
template <class SolverTraits> std::vector<Point_2> mean_value_uv(Mesh& m) {
  namespace SMP = CGAL::Surface_mesh_parameterization;
  typedef SMP::Square_border_arc_length_parameterizer_3<Mesh> Border;
  UV_map uv = m.add_property_map<Vertex, Point_2>("v:test_uv", Point_2(0, 0)).first;
  const auto bhd = DDT::internal::sharpest_border_halfedge(m, m.points());
  const SMP::Error_code code = SMP::parameterize(
      m, SMP::Mean_value_coordinates_parameterizer_3<Mesh, Border, SolverTraits>(), bhd, uv);
  std::vector<Point_2> out;
  if (code == SMP::OK)
    for (Vertex v : m.vertices())
      out.push_back(uv[v]);
  m.remove_property_map(uv);
  return out;
}

// Factorizing once for u and v gives CGAL's default solution bit for bit.
TEST(Mesh_parameterization, one_factorization_equals_cgal_default_bit_for_bit) {
  Mesh m = grid_mesh(
      30, [](double x, double y) { return 0.3 * std::sin(3 * x) * std::cos(2 * y); },
      [](double t) { return t * t * (3 - 2 * t); });
  const std::vector<Point_2> once = mean_value_uv<DDT::internal::Factorize_once_solver_traits>(m);
  const std::vector<Point_2> twice =
      mean_value_uv<CGAL::Eigen_solver_traits<DDT::internal::BiCGSTAB_incomplete_lut>>(m);
  ASSERT_EQ(once.size(), m.number_of_vertices());
  ASSERT_EQ(once.size(), twice.size());
  for (std::size_t i = 0; i < once.size(); ++i)
    ASSERT_TRUE(once[i] == twice[i]) << "vertex " << i;
}

/// A solver traits' cache of factors: another matrix (even at the same address) is factorized
/// again.
template <class Traits> void expect_refactorization_of_another_matrix() {
  Traits traits;
  typename Traits::Matrix a(3); // the square constructor (see Square_eigen_sparse_matrix)
  for (int i = 0; i < 3; ++i)
    a.set_coef(i, i, 2.0, true);
  typename Traits::Vector b(3), x(3);
  for (int i = 0; i < 3; ++i)
    b[i] = 1;
  double d = 0;
  ASSERT_TRUE(traits.linear_solver(a, b, x, d));
  EXPECT_DOUBLE_EQ(x[0], 0.5);
  a.set_coef(0, 0, 4.0); // same object, new entries
  ASSERT_TRUE(traits.linear_solver(a, b, x, d));
  EXPECT_DOUBLE_EQ(x[0], 0.25);
  EXPECT_DOUBLE_EQ(x[1], 0.5);
}

// The direct solve (with METIS) and CGAL's BiCGSTAB solve the same systems: the parameter points
// agree to the iteration's tolerance, and the direct one factorizes another matrix again.
TEST(Mesh_parameterization, nested_dissection_solve_equals_cgal_default_to_its_tolerance) {
  if (!DDT::internal::nested_dissection_lu_available)
    GTEST_SKIP() << "METIS is not linked";
  Mesh m = grid_mesh(
      30, [](double x, double y) { return 0.3 * std::sin(3 * x) * std::cos(2 * y); },
      [](double t) { return t * t * (3 - 2 * t); });
  const std::vector<Point_2> direct =
      mean_value_uv<DDT::internal::Nested_dissection_solver_traits>(m);
  const std::vector<Point_2> iterative =
      mean_value_uv<CGAL::Eigen_solver_traits<DDT::internal::BiCGSTAB_incomplete_lut>>(m);
  ASSERT_EQ(direct.size(), m.number_of_vertices());
  ASSERT_EQ(direct.size(), iterative.size());
  double largest = 0;
  for (std::size_t i = 0; i < direct.size(); ++i)
    largest = std::max(largest, std::sqrt(CGAL::squared_distance(direct[i], iterative[i])));
  EXPECT_LT(largest, 1e-10);

  expect_refactorization_of_another_matrix<DDT::internal::Nested_dissection_solver_traits>();
}

// Another matrix (even at the same address) is factorized again.
TEST(Mesh_parameterization, one_factorization_refactorizes_another_matrix) {
  expect_refactorization_of_another_matrix<DDT::internal::Factorize_once_solver_traits>();
}

} // namespace mesh_parameterization_test
