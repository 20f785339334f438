// The triangulation of samples through their parameter points (triangulate_parameterized_points):
// every sample a vertex, a disk, the parameter domain's orientation; bad input reported.
#include "test_random.h"

#include <CGAL/Data_dependent_triangulation/Discrete_curvature_criterion_3.h>
#include <CGAL/Data_dependent_triangulation/flip_border_chords.h>
#include <CGAL/Data_dependent_triangulation/flip_degenerate_triangles.h>
#include <CGAL/Data_dependent_triangulation/internal/Duplicate_points.h>
#include <CGAL/Data_dependent_triangulation/optimize_triangle_mesh.h>
#include <CGAL/Data_dependent_triangulation/triangulate_parameterized_points.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/convex_hull_2.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

namespace point_cloud_triangulation_test {

namespace DDT = CGAL::Data_dependent_triangulation;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef DDT::Parameter_triangulation_status Status;

struct Saddle_samples {
  std::vector<K::Point_3> points;
  std::vector<K::Point_2> uv;
};

Saddle_samples saddle(std::size_t n, std::uint64_t seed) {
  Portable_rng rng(seed);
  Saddle_samples s;
  while (s.points.size() < n) {
    const double x = rng.uniform(-1, 1), y = rng.uniform(-1, 1);
    if (x * x + y * y > 1)
      continue;
    s.points.emplace_back(x, y, x * x - y * y);
    s.uv.emplace_back(0.5 + 0.5 * x, 0.5 + 0.5 * y); // a similarity of (x, y)
  }
  return s;
}

double signed_area(const K::Point_2& a, const K::Point_2& b, const K::Point_2& c) {
  return 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
}

TEST(Point_cloud_triangulation, every_sample_is_a_vertex_of_a_disk) {
  const Saddle_samples s = saddle(400, 11);
  Mesh mesh;
  const DDT::Parameter_triangulation_result r =
      DDT::triangulate_parameterized_points(s.points, s.uv, mesh);
  ASSERT_EQ(r.status, Status::success) << r.message;
  ASSERT_EQ(mesh.number_of_vertices(), s.points.size());
  for (std::size_t i = 0; i < s.points.size(); ++i)
    EXPECT_EQ(mesh.point(Mesh::Vertex_index(Mesh::size_type(i))), s.points[i]);

  // The border found by the triangulation is the convex hull of the parameter points, computed
  // independently, in the same cyclic order (counterclockwise).
  std::vector<K::Point_2> hull;
  CGAL::convex_hull_2(s.uv.begin(), s.uv.end(), std::back_inserter(hull));
  ASSERT_EQ(r.border.size(), hull.size());
  std::size_t start = 0;
  while (start < hull.size() && hull[start] != s.uv[r.border[0]])
    ++start;
  ASSERT_LT(start, hull.size());
  for (std::size_t k = 0; k < hull.size(); ++k)
    EXPECT_EQ(s.uv[r.border[k]], hull[(start + k) % hull.size()]);

  // Euler's formula for a triangulated polygon with h hull vertices: 2n - h - 2 triangles; one
  // component, one border cycle: a disk.
  const std::size_t n = s.points.size(), h = hull.size();
  EXPECT_EQ(mesh.number_of_faces(), 2 * n - h - 2);
  EXPECT_EQ(r.triangles.size(), mesh.number_of_faces());
  EXPECT_EQ(CGAL::Polygon_mesh_processing::connected_components(
                mesh, mesh.add_property_map<Mesh::Face_index, std::size_t>("f:c", 0).first),
            1u);
  std::size_t border_halfedges = 0;
  for (Mesh::Halfedge_index hd : mesh.halfedges())
    border_halfedges += mesh.is_border(hd) ? 1 : 0;
  EXPECT_EQ(border_halfedges, h);
  EXPECT_EQ(long(n) - long(mesh.number_of_edges()) + long(mesh.number_of_faces()), 1);

  // The mesh keeps the parameter domain's orientation: every face is counterclockwise in uv.
  for (Mesh::Face_index f : mesh.faces()) {
    std::vector<std::size_t> v;
    for (Mesh::Vertex_index w : vertices_around_face(mesh.halfedge(f), mesh))
      v.push_back(std::size_t(w));
    EXPECT_GT(signed_area(s.uv[v[0]], s.uv[v[1]], s.uv[v[2]]), 0);
  }
}

TEST(Point_cloud_triangulation, cocircular_grid_gets_a_valid_triangulation) {
  // A square grid: every cell is cocircular; all samples stay vertices, 2 (m-1)^2 triangles.
  const std::size_t m = 12;
  std::vector<K::Point_3> points;
  std::vector<K::Point_2> uv;
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = 0; j < m; ++j) {
      points.emplace_back(double(i), double(j), std::sin(double(i + j)));
      uv.emplace_back(double(i) / (m - 1), double(j) / (m - 1));
    }
  Mesh mesh;
  const auto r = DDT::triangulate_parameterized_points(points, uv, mesh);
  ASSERT_EQ(r.status, Status::success) << r.message;
  EXPECT_EQ(mesh.number_of_vertices(), m * m);
  EXPECT_EQ(mesh.number_of_faces(), 2 * (m - 1) * (m - 1));
  EXPECT_EQ(r.border.size(), 4 * (m - 1)); // collinear border points stay on the border
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(mesh));
}

TEST(Point_cloud_triangulation, bad_input_is_named_and_leaves_the_mesh_empty) {
  const Saddle_samples s = saddle(20, 3);
  auto run = [](const std::vector<K::Point_3>& p, const std::vector<K::Point_2>& q) {
    Mesh mesh;
    const auto r = DDT::triangulate_parameterized_points(p, q, mesh);
    if (r.status != Status::success) {
      EXPECT_TRUE(CGAL::is_empty(mesh));
      EXPECT_FALSE(r.message.empty());
    }
    return r;
  };
  std::vector<K::Point_2> uv = s.uv;
  uv.pop_back();
  EXPECT_EQ(run(s.points, uv).status, Status::size_mismatch);

  uv = s.uv;
  uv[7] = K::Point_2(std::numeric_limits<double>::quiet_NaN(), 0.5);
  const auto nan = run(s.points, uv);
  EXPECT_EQ(nan.status, Status::invalid_parameter);
  EXPECT_NE(nan.message.find("7"), std::string::npos);

  uv = s.uv;
  uv[12] = uv[4];
  const auto duplicate = run(s.points, uv);
  EXPECT_EQ(duplicate.status, Status::duplicate_parameters);
  EXPECT_NE(duplicate.message.find("4 and 12"), std::string::npos) << duplicate.message;

  std::vector<K::Point_2> line;
  for (std::size_t i = 0; i < s.points.size(); ++i)
    line.emplace_back(0.125 * double(i), 0.375 * double(i)); // exactly collinear
  EXPECT_EQ(run(s.points, line).status, Status::collinear_parameters);

  const std::vector<K::Point_3> two(s.points.begin(), s.points.begin() + 2);
  const std::vector<K::Point_2> two_uv(s.uv.begin(), s.uv.begin() + 2);
  EXPECT_EQ(run(two, two_uv).status, Status::too_few_points);
}

TEST(Point_cloud_triangulation, border_chords_are_swapped_away) {
  // A hexagon around a centre, triangulated with the ear (b0, b1, b2): its edge b0-b2 joins two
  // border vertices. The swap to b1-x removes it; the mesh stays a valid disk of the same size.
  Mesh mesh;
  std::vector<Mesh::Vertex_index> b;
  for (int k = 0; k < 6; ++k)
    b.push_back(
        mesh.add_vertex(K::Point_3(std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0.1 * k)));
  const Mesh::Vertex_index x = mesh.add_vertex(K::Point_3(0, 0, 0.2));
  mesh.add_face(b[0], b[1], b[2]);
  mesh.add_face(b[0], b[2], x);
  for (int k = 2; k < 6; ++k)
    mesh.add_face(b[k], b[(k + 1) % 6], x);
  auto chords = [&]() {
    std::size_t count = 0;
    for (Mesh::Edge_index e : mesh.edges()) {
      const auto h = mesh.halfedge(e);
      count +=
          !mesh.is_border(e) && mesh.is_border(mesh.source(h)) && mesh.is_border(mesh.target(h))
              ? 1
              : 0;
    }
    return count;
  };
  ASSERT_EQ(chords(), 1u);
  EXPECT_EQ(DDT::flip_border_chords(mesh), 0u);
  EXPECT_EQ(chords(), 0u);
  EXPECT_EQ(mesh.number_of_faces(), 6u);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(mesh));
  EXPECT_TRUE(CGAL::halfedge(b[1], x, mesh).second);

  // A triangle alone is all chords-free border; a fan whose centre is on the border keeps its
  // chords when every swap would create another one (a mesh with no interior vertex).
  Mesh quad;
  const auto p0 = quad.add_vertex(K::Point_3(0, 0, 0)), p1 = quad.add_vertex(K::Point_3(1, 0, 0)),
             p2 = quad.add_vertex(K::Point_3(1, 1, 0)), p3 = quad.add_vertex(K::Point_3(0, 1, 0));
  quad.add_face(p0, p1, p2);
  quad.add_face(p0, p2, p3);
  EXPECT_EQ(DDT::flip_border_chords(quad), 1u); // p0-p2 cannot go: p1-p3 is a chord too
}

// The hexagon of the test above, planar (z = 0), with its ear's tip b1 folded back over the face
// across (b0, b2, x): at distance t from the chord's midpoint, at `fold` degrees from the outward
// direction in the plane (0: a flat ear; 180: flat on the face across).
Mesh hexagon_with_folded_ear(double t, double fold, std::vector<Mesh::Vertex_index>& b,
                             Mesh::Vertex_index& x) {
  Mesh mesh;
  b.clear();
  for (int k = 0; k < 6; ++k)
    b.push_back(mesh.add_vertex(K::Point_3(std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0)));
  const K::Point_3 p0 = mesh.point(b[0]), p2 = mesh.point(b[2]);
  const double mx = (p0.x() + p2.x()) / 2, my = (p0.y() + p2.y()) / 2, r = std::hypot(mx, my);
  const double angle = fold * M_PI / 180;
  mesh.point(b[1]) = K::Point_3(mx + t * std::cos(angle) * mx / r,
                                my + t * std::cos(angle) * my / r, t * std::sin(angle));
  x = mesh.add_vertex(K::Point_3(0, 0, 0));
  mesh.add_face(b[0], b[1], b[2]);
  mesh.add_face(b[0], b[2], x);
  for (int k = 2; k < 6; ++k)
    mesh.add_face(b[k], b[(k + 1) % 6], x);
  return mesh;
}

K::Vector_3 face_normal(const Mesh& mesh, Mesh::Face_index f) {
  const auto h = mesh.halfedge(f);
  const K::Point_3 p = mesh.point(mesh.source(h)), q = mesh.point(mesh.target(h)),
                   r = mesh.point(mesh.target(mesh.next(h)));
  return CGAL::cross_product(q - p, r - p);
}

TEST(Point_cloud_triangulation, a_sliver_ear_folded_onto_its_neighbour_is_swapped_away) {
  std::vector<Mesh::Vertex_index> b;
  Mesh::Vertex_index x;
  // Folded by 140 degrees (the ear's normal 140 degrees from its neighbour's, as measured on
  // nefertiti.off): each new normal disagrees with the ear's, so the general test refuses; the
  // swap is made since both agree with the face across and with each other.
  Mesh mesh = hexagon_with_folded_ear(0.1, 140, b, x);
  const K::Vector_3 up(0, 0, 1);
  ASSERT_LT(face_normal(mesh, mesh.face(mesh.halfedge(b[0], b[1]))) * up, 0); // folded
  EXPECT_EQ(DDT::flip_border_chords(mesh), 0u);
  EXPECT_TRUE(CGAL::halfedge(b[1], x, mesh).second);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(mesh));
  for (Mesh::Face_index f : mesh.faces())
    EXPECT_GT(face_normal(mesh, f) * up, 0) << "the fold is gone";

  // Folded so far that the tip lies beyond the centre: one new face would be upside down.
  Mesh far = hexagon_with_folded_ear(1.0, 170, b, x);
  EXPECT_EQ(DDT::flip_border_chords(far), 1u);
  EXPECT_FALSE(CGAL::halfedge(b[1], x, far).second);
}

// Longer diagonals first, in space (the cost is minus the squared length; exact with Epick): a
// criterion that wants every valid swap to a longer edge, chords included.
struct Longer_diagonal_3 {
  template <class V>
  DDT::Swap_evaluation evaluate(const DDT::Swap_configuration<V, K::Point_3>& q) const {
    const auto& p = q.points; // a, b, c, d
    DDT::Swap_evaluation result;
    result.comparison = K::Compare_squared_distance_3()(p[0], p[1], p[2], p[3]);
    result.approximate_decrease =
        CGAL::squared_distance(p[2], p[3]) - CGAL::squared_distance(p[0], p[1]);
    return result;
  }
};

// A square p0 p1 p2 p3 with an interior vertex x near p3: the swap of x-p1 to the longer p0-p2 is
// valid and wanted, and p0-p2 joins two border vertices. With avoid_border_chords it is refused.
TEST(Point_cloud_triangulation, swaps_can_be_kept_from_making_border_chords) {
  auto square = [](Mesh& mesh, std::array<Mesh::Vertex_index, 5>& v) {
    v = {{mesh.add_vertex(K::Point_3(0, 0, 0)), mesh.add_vertex(K::Point_3(1, 0, 0)),
          mesh.add_vertex(K::Point_3(1, 1, 0)), mesh.add_vertex(K::Point_3(0, 1, 0)),
          mesh.add_vertex(K::Point_3(0.2, 0.8, 0))}};
    for (int k = 0; k < 4; ++k)
      mesh.add_face(v[std::size_t(k)], v[std::size_t((k + 1) % 4)], v[4]);
  };
  Longer_diagonal_3 criterion;
  Mesh free, kept;
  std::array<Mesh::Vertex_index, 5> v;
  square(free, v);
  auto chords = [&v](const Mesh& mesh) {
    return int(CGAL::halfedge(v[0], v[2], mesh).second) +
           int(CGAL::halfedge(v[1], v[3], mesh).second);
  };
  const DDT::Flip_statistics made = DDT::optimize_triangle_mesh(free, criterion);
  EXPECT_GE(made.number_of_swaps, 1u);
  EXPECT_EQ(chords(free), 1);
  square(kept, v);
  const DDT::Flip_statistics refused =
      DDT::optimize_triangle_mesh(kept, criterion, DDT::parameters::avoid_border_chords(true));
  EXPECT_EQ(refused.number_of_swaps, 0u);
  EXPECT_GT(refused.number_of_invalid_candidates, 0u);
  EXPECT_EQ(chords(kept), 0);
  EXPECT_TRUE(CGAL::halfedge(v[1], v[4], kept).second);

  // Without an interior vertex every interior edge is a chord: swapping one for another does not
  // add one, so it is still made (p0-p2 -> the longer p1-p3 of a rhombus).
  Mesh rhombus;
  const auto r0 = rhombus.add_vertex(K::Point_3(0, 0, 0)),
             r1 = rhombus.add_vertex(K::Point_3(2, -1, 0)),
             r2 = rhombus.add_vertex(K::Point_3(1, 0, 0)),
             r3 = rhombus.add_vertex(K::Point_3(-1, 1, 0));
  rhombus.add_face(r0, r1, r2);
  rhombus.add_face(r0, r2, r3);
  EXPECT_EQ(
      DDT::optimize_triangle_mesh(rhombus, criterion, DDT::parameters::avoid_border_chords(true))
          .number_of_swaps,
      1u);
  EXPECT_TRUE(CGAL::halfedge(r1, r3, rhombus).second);
}

// Collinear triples decided with exact rationals, apart from the library's filtered predicates.
std::size_t collinear_faces(const Mesh& mesh) {
  typedef CGAL::Exact_rational Q;
  std::size_t count = 0;
  for (Mesh::Face_index f : mesh.faces()) {
    std::array<std::array<Q, 3>, 3> p;
    int i = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      p[i++] = {{Q(mesh.point(v).x()), Q(mesh.point(v).y()), Q(mesh.point(v).z())}};
    std::array<Q, 3> u, w;
    for (int c = 0; c < 3; ++c) {
      u[c] = p[1][c] - p[0][c];
      w[c] = p[2][c] - p[0][c];
    }
    const bool degenerate =
        u[1] * w[2] == u[2] * w[1] && u[2] * w[0] == u[0] * w[2] && u[0] * w[1] == u[1] * w[0];
    count += degenerate ? 1 : 0;
  }
  return count;
}

TEST(Point_cloud_triangulation, collinear_triangles_are_swapped_away) {
  // The cap (a, b, c) with c in the middle of a-b, the face (b, a, d) across, and two faces on
  // c's other side: c is an interior vertex.
  Mesh mesh;
  const auto a = mesh.add_vertex(K::Point_3(0, 0, 0)), b = mesh.add_vertex(K::Point_3(2, 0, 0)),
             c = mesh.add_vertex(K::Point_3(1, 0, 0)), d = mesh.add_vertex(K::Point_3(1, -1, 0)),
             e = mesh.add_vertex(K::Point_3(1, 1, 0.5));
  mesh.add_face(a, b, c);
  mesh.add_face(b, a, d);
  mesh.add_face(a, c, e);
  mesh.add_face(c, b, e);
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(mesh));
  ASSERT_EQ(collinear_faces(mesh), 1u);
  Mesh border_cap = mesh;
  const DDT::Degenerate_triangle_flips r = DDT::flip_degenerate_triangles(mesh);
  EXPECT_EQ(r.flipped, 1u);
  EXPECT_EQ(r.left, 0u);
  EXPECT_EQ(collinear_faces(mesh), 0u);
  EXPECT_TRUE(CGAL::halfedge(c, d, mesh).second);
  EXPECT_FALSE(CGAL::halfedge(a, b, mesh).second);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(mesh));
  EXPECT_EQ(mesh.number_of_faces(), 4u);

  // Without the face across, a-b is a border edge: nothing to swap with.
  CGAL::Euler::remove_face(border_cap.halfedge(b, a), border_cap);
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(border_cap));
  ASSERT_EQ(border_cap.number_of_faces(), 3u);
  const DDT::Degenerate_triangle_flips left = DDT::flip_degenerate_triangles(border_cap);
  EXPECT_EQ(left.flipped, 0u);
  EXPECT_EQ(left.left, 1u);
  EXPECT_EQ(collinear_faces(border_cap), 1u);
}

// Lifted Delaunay triangulations of a strongly jittered parameter grid onto the exact grid in
// space: rows of collinear samples, many collinear triangles. Each swap removes one and makes
// none: flipped + left is the number before, left the number after; nothing else changes.
TEST(Point_cloud_triangulation, collinear_triangle_swaps_remove_one_each_and_make_none) {
  std::size_t flipped = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    Portable_rng rng(seed);
    std::vector<K::Point_3> points;
    std::vector<K::Point_2> uv;
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 7; ++j) {
        points.emplace_back(i, j, (i * j) % 3);
        uv.emplace_back(i + rng.uniform(-0.45, 0.45), j + rng.uniform(-0.45, 0.45));
      }
    Mesh mesh;
    ASSERT_EQ(DDT::triangulate_parameterized_points(points, uv, mesh).status, Status::success);
    const std::size_t before = collinear_faces(mesh), faces = mesh.number_of_faces();
    const DDT::Degenerate_triangle_flips r = DDT::flip_degenerate_triangles(mesh);
    EXPECT_EQ(r.flipped + r.left, before) << "seed " << seed;
    EXPECT_EQ(collinear_faces(mesh), r.left) << "seed " << seed;
    EXPECT_EQ(mesh.number_of_faces(), faces);
    EXPECT_EQ(mesh.number_of_vertices(), points.size());
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(mesh));
    flipped += r.flipped;
  }
  EXPECT_GT(flipped, 10u); // the data exercise the swaps
}

// --- Scale work (issue 12): the memo of swap evaluations.

/// The criterion without its `evaluation_reads_only_configuration()`: the flipper then evaluates
/// every configuration afresh.
struct Without_memo {
  const DDT::Discrete_curvature_criterion_3<Mesh>& criterion;
  static constexpr bool uses_outer_vertices = true;
  static constexpr bool uses_vertex_rings = true;
  template <class Q> DDT::Swap_evaluation evaluate(const Q& q) const {
    return criterion.evaluate(q);
  }
  template <class Q> double approximate_decrease(const Q& q) const {
    return criterion.approximate_decrease(q);
  }
  std::size_t number_of_filter_failures() const { return criterion.number_of_filter_failures(); }
};

std::vector<std::array<std::size_t, 3>> faces_of(const Mesh& m) {
  std::vector<std::array<std::size_t, 3>> faces;
  for (auto f : m.faces()) {
    std::array<std::size_t, 3> t;
    int k = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      t[std::size_t(k++)] = std::size_t(v);
    faces.push_back(t);
  }
  return faces;
}

// The memo answers only configurations it has evaluated: the same swaps in the same order, the
// same statistics, the same mesh, as evaluating every configuration afresh.
TEST(Point_cloud_triangulation, swap_memo_makes_the_same_swaps) {
  const Saddle_samples s = saddle(3000, 17);
  std::vector<K::Point_2> jittered = s.uv;
  Portable_rng rng(3);
  for (K::Point_2& q : jittered) // a crinkly triangulation: many swaps
    q = K::Point_2(q.x() + rng.uniform(-4e-3, 4e-3), q.y() + rng.uniform(-4e-3, 4e-3));
  Mesh with_memo;
  ASSERT_EQ(DDT::triangulate_parameterized_points(s.points, jittered, with_memo).status,
            Status::success);
  Mesh without_memo = with_memo;
  const auto cost = DDT::Discrete_curvature_cost::absolute_mean_curvature;
  DDT::Discrete_curvature_criterion_3<Mesh> memoized(with_memo, cost), plain(without_memo, cost);
  ASSERT_TRUE(memoized.evaluation_reads_only_configuration());
  Without_memo fresh{plain};
  const DDT::Flip_statistics a = DDT::optimize_triangle_mesh(with_memo, memoized);
  const DDT::Flip_statistics b = DDT::optimize_triangle_mesh(without_memo, fresh);
  EXPECT_GT(a.number_of_swaps, 100u);
  EXPECT_EQ(a.number_of_swaps, b.number_of_swaps);
  EXPECT_EQ(a.number_of_evaluations, b.number_of_evaluations);
  EXPECT_EQ(a.number_of_invalid_candidates, b.number_of_invalid_candidates);
  EXPECT_EQ(a.number_of_filter_failures, b.number_of_filter_failures);
  EXPECT_EQ(a.approximate_decrease, b.approximate_decrease);
  EXPECT_EQ(faces_of(with_memo), faces_of(without_memo));
  // Vertex costs read the rings: no memo.
  EXPECT_FALSE(DDT::Discrete_curvature_criterion_3<Mesh>(
                   with_memo, DDT::Discrete_curvature_cost::total_curvature)
                   .evaluation_reads_only_configuration());
}

// The one duplicate check of the library, the program and the module, against the definition
// by pairs: `second` is the smallest index equal to an earlier point, `first` that earlier index
// (unique, or a smaller index would repeat), `count` the indices equal to some earlier point.
TEST(Point_cloud_triangulation, duplicate_points_are_those_of_the_pairwise_definition) {
  Portable_rng rng(17);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = std::size_t(rng.integer(0, 12));
    std::vector<K::Point_3> points;
    for (std::size_t i = 0; i < n; ++i) // few distinct values, so that repeats are common
      points.emplace_back(rng.integer(0, 2), rng.integer(0, 1), trial % 2 ? 0 : rng.integer(0, 1));
    std::size_t count = 0, first = 0, second = n;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (points[j] == points[i]) {
          ++count;
          if (second == n)
            std::tie(first, second) = std::make_pair(j, i);
          break;
        }
    const auto d = DDT::internal::find_duplicate_points(points);
    ASSERT_EQ(d.has_value(), count > 0) << "trial " << trial;
    if (d) {
      EXPECT_EQ(d->count, count) << "trial " << trial;
      EXPECT_EQ(d->first, first) << "trial " << trial;
      EXPECT_EQ(d->second, second) << "trial " << trial;
    }
  }
}

} // namespace point_cloud_triangulation_test
