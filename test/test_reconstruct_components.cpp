// Clouds of several pieces: point_cloud_components() against the pieces the samples were drawn
// from (shuffled together), and reconstruct_surface_components(): each piece reconstructed as it
// would be alone (bit for bit), the joined meshes (sample i stays vertex i, the smooth surfaces
// near the analytic ones), a failing piece named with its input samples, and one piece passed on
// unchanged.
#include "test_random.h"

#include <ddt_instantiations/reconstruct_surface_from_points_epick.h>

#include <CGAL/Data_dependent_triangulation/point_cloud_components.h>
#include <CGAL/Data_dependent_triangulation/reconstruct_surface_components.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace reconstruct_components_test {

namespace DDT = CGAL::Data_dependent_triangulation;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef DDT::Surface_reconstruction<K>::Mesh Mesh;

/// A piece of the test clouds: z = height(x - dx, y - dy) over the k x k jittered grid of the
/// square [dx, dx + 1] x [dy, dy + 1].
struct Piece {
  std::function<double(double, double)> height;
  double dx = 0, dy = 0;
  int k = 12;
};

double saddle(double x, double y) { return (x - 0.5) * (x - 0.5) - (y - 0.5) * (y - 0.5); }
double cap(double x, double y) { return -0.6 * ((x - 0.4) * (x - 0.4) + (y - 0.5) * (y - 0.5)); }
double plane(double x, double y) { return 0.3 * x - 0.2 * y; }

/// The samples of the pieces, shuffled together; `label[i]` is the piece of sample i.
struct Cloud {
  std::vector<Point_3> points;
  std::vector<std::size_t> label;
};

Cloud shuffled(const std::vector<Piece>& pieces, std::uint64_t seed) {
  Portable_rng rng(seed);
  Cloud cloud;
  for (std::size_t l = 0; l < pieces.size(); ++l) {
    const Piece& p = pieces[l];
    for (int j = 0; j < p.k; ++j)
      for (int i = 0; i < p.k; ++i) {
        const double x = (i + 0.5 + rng.uniform(-1. / 3, 1. / 3)) / p.k;
        const double y = (j + 0.5 + rng.uniform(-1. / 3, 1. / 3)) / p.k;
        cloud.points.emplace_back(x + p.dx, y + p.dy, p.height(x, y));
        cloud.label.push_back(l);
      }
  }
  for (std::size_t i = cloud.points.size(); i > 1; --i) { // Fisher-Yates
    const std::size_t j = std::size_t(rng.integer(0, int(i - 1)));
    std::swap(cloud.points[i - 1], cloud.points[j]);
    std::swap(cloud.label[i - 1], cloud.label[j]);
  }
  return cloud;
}

const std::vector<Piece> three_pieces = {{saddle, 0, 0, 16}, {cap, 3, 0, 14}, {plane, 0, 3, 12}};

/// The samples of one component, in increasing order.
std::vector<Point_3> component_points(const Cloud& cloud, const std::vector<std::size_t>& samples) {
  std::vector<Point_3> own;
  for (std::size_t i : samples)
    own.push_back(cloud.points[i]);
  return own;
}

TEST(Point_cloud_components, are_the_pieces_numbered_by_their_first_sample) {
  const Cloud cloud = shuffled(three_pieces, 1);
  const DDT::Point_cloud_components c = DDT::point_cloud_components(cloud.points, 16);
  ASSERT_EQ(c.size(), 3u);
  ASSERT_EQ(c.component.size(), cloud.points.size());
  std::set<std::size_t> labels;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const std::vector<std::size_t>& s = c.samples[k];
    ASSERT_FALSE(s.empty());
    EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
    if (k > 0) {
      EXPECT_LT(c.samples[k - 1].front(), s.front()) << "components ordered by first sample";
    }
    for (std::size_t i : s) {
      EXPECT_EQ(cloud.label[i], cloud.label[s.front()]) << "one piece per component";
      EXPECT_EQ(c.component[i], k);
    }
    EXPECT_EQ(s.size(), std::size_t(three_pieces[cloud.label[s.front()]].k *
                                    three_pieces[cloud.label[s.front()]].k))
        << "the whole piece";
    labels.insert(cloud.label[s.front()]);
  }
  EXPECT_EQ(labels.size(), 3u);
  EXPECT_EQ(c.samples[0].front(), 0u);
  const DDT::Point_cloud_components parallel =
      DDT::point_cloud_components<CGAL::Parallel_if_available_tag>(cloud.points, 16);
  EXPECT_EQ(parallel.component, c.component);
  EXPECT_EQ(parallel.samples, c.samples);
}

TEST(Point_cloud_components, pieces_closer_than_the_spacing_are_one_component) {
  // a gap of a fifth of the spacing between two squares: the neighbourhoods cross it
  const double spacing = 1. / 12;
  const Cloud touching = shuffled({{plane, 0, 0, 12}, {plane, 1 + spacing / 5, 0, 12}}, 2);
  EXPECT_EQ(DDT::point_cloud_components(touching.points, 16).size(), 1u);
  // the same squares 20 spacings apart are two
  const Cloud apart = shuffled({{plane, 0, 0, 12}, {plane, 1 + 20 * spacing, 0, 12}}, 2);
  EXPECT_EQ(DDT::point_cloud_components(apart.points, 16).size(), 2u);
}

TEST(Point_cloud_components, clouds_the_meshless_stage_refuses_first_are_not_split) {
  Cloud cloud = shuffled(three_pieces, 3);
  cloud.points[5] = Point_3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  const DDT::Point_cloud_components with_nan = DDT::point_cloud_components(cloud.points, 16);
  ASSERT_EQ(with_nan.size(), 1u);
  EXPECT_EQ(with_nan.samples[0].size(), cloud.points.size());
  const std::vector<Point_3> three = {Point_3(0, 0, 0), Point_3(5, 0, 0), Point_3(0, 5, 0)};
  const DDT::Point_cloud_components few = DDT::point_cloud_components(three, 16);
  ASSERT_EQ(few.size(), 1u);
  EXPECT_EQ(few.samples[0], (std::vector<std::size_t>{0, 1, 2}));
  // with a NaN the pipeline fails where it always did, naming the sample
  const auto r =
      DDT::reconstruct_surface_components(cloud.points, DDT::Surface_reconstruction_options());
  EXPECT_EQ(r.status, DDT::Surface_reconstruction_status::meshless_parameterization_failed);
  EXPECT_NE(r.message.find("point 5 has a NaN"), std::string::npos) << r.message;
}

TEST(Reconstruct_surface_components, one_piece_is_reconstructed_as_before_bit_for_bit) {
  const Cloud cloud = shuffled({{cap, 0, 0, 16}}, 4);
  const DDT::Surface_reconstruction_options options;
  const auto alone = DDT::reconstruct_surface_from_points(cloud.points, options);
  const auto joined = DDT::reconstruct_surface_components(cloud.points, options);
  ASSERT_TRUE(alone.success()) << alone.message;
  ASSERT_TRUE(joined.success()) << joined.message;
  ASSERT_EQ(joined.reconstructions.size(), 1u);
  const Mesh a = alone.surface, b = joined.surface();
  ASSERT_EQ(a.number_of_vertices(), b.number_of_vertices());
  for (auto v : a.vertices())
    EXPECT_EQ(a.point(v), b.point(v));
  EXPECT_EQ(joined.sample_distances().rms, alone.sample_distances.rms);
  EXPECT_EQ(joined.parameters(), alone.parameters);
}

TEST(Reconstruct_surface_components, one_piece_takes_the_neighbours_the_search_found) {
  // The meshless stage of a one-component cloud takes the neighbour lists of
  // point_cloud_components() instead of querying them again: lists changed on purpose (each
  // sample's neighbours replaced by the 16 samples after it in the shuffled file) change the
  // parameterization (or make it fail), and lists of another k are not taken.
  const Cloud cloud = shuffled({{cap, 0, 0, 16}}, 4);
  const DDT::Surface_reconstruction_options options;
  const auto plain = DDT::reconstruct_surface_from_points(cloud.points, options);
  DDT::Point_cloud_components changed = DDT::point_cloud_components(cloud.points, 16);
  ASSERT_EQ(changed.neighbours.size(), cloud.points.size());
  const std::size_t n = cloud.points.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < 16; ++j)
      changed.neighbours.items[16 * i + j] = (i + 1 + j) % n;
  DDT::Point_cloud_components other_k = DDT::point_cloud_components(cloud.points, 15);
  for (std::size_t& j : other_k.neighbours.items)
    j = 0;
  const auto with_changed = DDT::reconstruct_surface_components(cloud.points, changed, options);
  const auto with_other_k = DDT::reconstruct_surface_components(cloud.points, other_k, options);
  ASSERT_TRUE(plain.success()) << plain.message;
  ASSERT_TRUE(with_other_k.success()) << with_other_k.message;
  EXPECT_EQ(with_other_k.parameters(), plain.parameters);
  EXPECT_TRUE(!with_changed.success() || with_changed.parameters() != plain.parameters);
}

TEST(Reconstruct_surface_components, each_piece_is_reconstructed_as_it_would_be_alone) {
  const Cloud cloud = shuffled(three_pieces, 5);
  const std::size_t n = cloud.points.size();
  DDT::Surface_reconstruction_options options;
  std::vector<std::size_t> started;
  auto observer = [&](std::size_t c, DDT::Reconstruction_stage stage, bool done,
                      const DDT::Surface_reconstruction<K>&) {
    if (stage == DDT::Reconstruction_stage::denoising && !done)
      started.push_back(c);
  };
  const auto r = DDT::reconstruct_surface_components(cloud.points, options, observer);
  ASSERT_TRUE(r.success()) << r.message;
  ASSERT_EQ(r.reconstructions.size(), 3u);
  EXPECT_EQ(started, (std::vector<std::size_t>{0, 1, 2}));

  // Each piece: what reconstruct_surface_from_points() makes of its samples alone.
  std::size_t faces = 0, surface_vertices = 0;
  for (std::size_t c = 0; c < 3; ++c) {
    const auto alone = DDT::reconstruct_surface_from_points(
        component_points(cloud, r.components.samples[c]), options);
    ASSERT_TRUE(alone.success()) << alone.message;
    const Mesh& own = r.reconstructions[c].surface;
    ASSERT_EQ(own.number_of_vertices(), alone.surface.number_of_vertices());
    for (auto v : own.vertices())
      ASSERT_EQ(own.point(v), alone.surface.point(v)) << "component " << c;
    EXPECT_EQ(r.reconstructions[c].parameters, alone.parameters);
    faces += r.reconstructions[c].triangulation.number_of_faces();
    surface_vertices += own.number_of_vertices();
  }

  // The joined triangulation: sample i is vertex i, no triangle joins two pieces, three disks.
  Mesh triangulation = r.triangulation();
  ASSERT_EQ(triangulation.number_of_vertices(), n);
  EXPECT_EQ(triangulation.number_of_faces(), faces);
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_EQ(triangulation.point(Mesh::Vertex_index(Mesh::size_type(i))), cloud.points[i]);
  for (auto f : triangulation.faces()) {
    std::set<std::size_t> pieces;
    for (auto v : vertices_around_face(triangulation.halfedge(f), triangulation))
      pieces.insert(cloud.label[std::size_t(v)]);
    EXPECT_EQ(pieces.size(), 1u);
  }
  auto face_component =
      triangulation.add_property_map<Mesh::Face_index, std::size_t>("f:c", 0).first;
  EXPECT_EQ(CGAL::Polygon_mesh_processing::connected_components(triangulation, face_component), 3u);

  // The parameter domains side by side: the u ranges of the pieces do not overlap.
  const std::vector<K::Point_2> uv = r.parameters();
  ASSERT_EQ(uv.size(), n);
  std::vector<double> low(3, 1e300), high(3, -1e300);
  for (std::size_t i = 0; i < n; ++i) {
    low[r.components.component[i]] = std::min(low[r.components.component[i]], uv[i].x());
    high[r.components.component[i]] = std::max(high[r.components.component[i]], uv[i].x());
  }
  EXPECT_LT(high[0], low[1]);
  EXPECT_LT(high[1], low[2]);

  // The joined surface lies on the analytic pieces (the vertical offset bounds the distance).
  const Mesh surface = r.surface();
  EXPECT_EQ(surface.number_of_vertices(), surface_vertices);
  for (auto v : surface.vertices()) {
    const Point_3& p = surface.point(v);
    const Piece& piece = p.x() > 2   ? three_pieces[1]
                         : p.y() > 2 ? three_pieces[2]
                                     : three_pieces[0];
    EXPECT_LT(std::abs(p.z() - piece.height(p.x() - piece.dx, p.y() - piece.dy)), 2e-3) << p;
  }
  // The distances of all samples: the pieces' own, weighted by their samples.
  double sum = 0, max = 0;
  for (std::size_t c = 0; c < 3; ++c) {
    const DDT::Point_set_distances& d = r.reconstructions[c].sample_distances;
    sum += d.rms * d.rms * double(r.components.samples[c].size());
    max = std::max(max, d.max);
  }
  EXPECT_NEAR(r.sample_distances().rms, std::sqrt(sum / double(n)), 1e-15);
  EXPECT_EQ(r.sample_distances().max, max);
}

/// n samples of the annulus 0.25 <= r <= 0.5 around (dx + 0.5, 0.5) on a plane, uniform in area:
/// the inner border loop has about half the samples of the outer one.
std::vector<Point_3> annulus(std::size_t n, double dx, std::uint64_t seed) {
  Portable_rng rng(seed);
  std::vector<Point_3> points;
  while (points.size() < n) {
    const double x = rng.uniform(-0.5, 0.5), y = rng.uniform(-0.5, 0.5);
    const double r = std::hypot(x, y);
    if (r >= 0.25 && r <= 0.5)
      points.emplace_back(dx + 0.5 + x, 0.5 + y, 0.1 * x);
  }
  return points;
}

TEST(Reconstruct_surface_components, a_failing_piece_is_named_with_its_input_samples) {
  // A saddle and, far from it, an annulus (a hole: refused by the border rule).
  Cloud cloud = shuffled({{saddle, 0, 0, 14}}, 6);
  Portable_rng rng(7);
  for (const Point_3& p : annulus(600, 3, 8)) {
    const std::size_t at = std::size_t(rng.integer(0, int(cloud.points.size())));
    cloud.points.insert(cloud.points.begin() + std::ptrdiff_t(at), p);
    cloud.label.insert(cloud.label.begin() + std::ptrdiff_t(at), 1);
  }
  const auto r =
      DDT::reconstruct_surface_components(cloud.points, DDT::Surface_reconstruction_options());
  ASSERT_EQ(r.components.size(), 2u);
  EXPECT_EQ(r.status, DDT::Surface_reconstruction_status::meshless_parameterization_failed);
  const std::size_t holed = cloud.label[r.components.samples[0].front()] == 1 ? 0 : 1;
  const std::string prefix = "component " + std::to_string(holed + 1) + " of 2 (" +
                             std::to_string(r.components.samples[holed].size()) +
                             " samples, from sample " +
                             std::to_string(r.components.samples[holed].front()) + "): ";
  ASSERT_EQ(r.message.compare(0, prefix.size(), prefix), 0) << r.message;
  EXPECT_NE(r.message.find("holes or several components"), std::string::npos) << r.message;
  EXPECT_EQ(r.reconstructions.size(), holed + 1) << "the run stops at the failing piece";
  // The message names the inner loop by a sample: an input sample of the annulus on its inner rim.
  const std::size_t from = r.message.find("(from point ");
  ASSERT_NE(from, std::string::npos) << r.message;
  const std::size_t named = std::stoul(r.message.substr(from + 12));
  ASSERT_LT(named, cloud.points.size());
  EXPECT_EQ(cloud.label[named], 1u) << r.message;
  const Point_3& p = cloud.points[named];
  EXPECT_LT(std::hypot(p.x() - 3.5, p.y() - 0.5), 0.3) << r.message; // spacing about 0.03
}

TEST(Reconstruct_surface_components, messages_are_renumbered_at_sample_numbers_only) {
  const std::vector<std::size_t> samples = {10, 11, 12, 13};
  EXPECT_EQ(DDT::internal::with_input_sample_numbers(
                "the neighbours of point 3 are collinear; samples 1 and 2 are equal; sample 0 "
                "of 4 points (parameter point 2), point 9 stays, 3 points and 1, point "
                "123456789012345678901234567890",
                samples),
            "the neighbours of point 13 are collinear; samples 11 and 12 are equal; sample 10 "
            "of 4 points (parameter point 12), point 9 stays, 3 points and 1, point "
            "123456789012345678901234567890");
}

} // namespace reconstruct_components_test
