// reconstruct_surface_from_points(): the stages in order, a plane reproduced by the B-spline fit,
// the Clough-Tocher surface through the samples, the parallel run equal to the sequential one bit
// for bit, and failures that stop at the failing stage with a message; the noise pre-pass
// (estimate_sample_noise() against the noise put in, smoothing of noisy samples only).
#include "test_random.h"

#include <ddt_instantiations/reconstruct_surface_from_points_epick.h>

#include <CGAL/Data_dependent_triangulation/Dyn_levin_rippa_criterion_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace reconstruct_surface_test {

namespace DDT = CGAL::Data_dependent_triangulation;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef DDT::Reconstruction_stage Stage;
typedef DDT::Surface_reconstruction_status Status;

/// k x k jittered grid points of the unit square lifted to z = height(x, y).
template <class Height> std::vector<Point_3> patch(int k, std::uint64_t seed, Height height) {
  Portable_rng rng(seed);
  std::vector<Point_3> points;
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < k; ++i) {
      const double x = (i + 0.5 + rng.uniform(-1. / 3, 1. / 3)) / k;
      const double y = (j + 0.5 + rng.uniform(-1. / 3, 1. / 3)) / k;
      points.emplace_back(x, y, height(x, y));
    }
  return points;
}

double paraboloid(double x, double y) {
  return 0.5 * (x - 0.4) * (x - 0.4) + 0.3 * (y - 0.6) * (y - 0.6);
}
double plane(double x, double y) { return 0.3 * x - 0.2 * y + 0.1; }

/// Records the observer's calls.
struct Stage_log {
  std::vector<std::pair<Stage, bool>>* calls;
  void operator()(Stage stage, bool done, const DDT::Surface_reconstruction<K>&) const {
    calls->emplace_back(stage, done);
  }
};

TEST(Reconstruct_surface, runs_the_stages_in_order_and_fills_each_result) {
  const std::vector<Point_3> points = patch(14, 1, paraboloid);
  std::vector<std::pair<Stage, bool>> calls;
  DDT::Surface_reconstruction_options options;
  options.remesh_resolution = 9;
  const auto r = DDT::reconstruct_surface_from_points(points, options, Stage_log{&calls});
  ASSERT_TRUE(r.success()) << r.message;
  const Stage order[] = {Stage::denoising,
                         Stage::meshless_parameterization,
                         Stage::triangulation,
                         Stage::edge_swaps,
                         Stage::mesh_parameterization,
                         Stage::remeshing,
                         Stage::smooth_surface,
                         Stage::distances};
  ASSERT_EQ(calls.size(), 2 * std::size(order));
  for (std::size_t i = 0; i < std::size(order); ++i) {
    EXPECT_EQ(calls[2 * i], std::make_pair(order[i], false));
    EXPECT_EQ(calls[2 * i + 1], std::make_pair(order[i], true));
  }
  const std::size_t n = points.size();
  EXPECT_EQ(r.triangulation.number_of_vertices(), n);
  // a disk triangulation of n vertices, b of them on the border, has 2n - b - 2 triangles
  EXPECT_EQ(r.triangulation.number_of_faces(), 2 * n - r.border_vertices - 2);
  EXPECT_LE(r.cost_after_swaps, r.cost_before_swaps);
  ASSERT_EQ(r.parameters.size(), n);
  for (const K::Point_2& q : r.parameters)
    EXPECT_TRUE(q.x() >= 0 && q.x() <= 1 && q.y() >= 0 && q.y() <= 1);
  EXPECT_EQ(r.remesh.number_of_vertices(), 81u);
  EXPECT_EQ(r.surface.number_of_vertices(), 65u * 65u);
  EXPECT_TRUE(r.bspline.has_value());
  EXPECT_LT(r.sample_distances.max, 1e-2);
}

TEST(Reconstruct_surface, the_bspline_fit_reproduces_a_plane) {
  // The fit is linear in the data and reproduces constants: samples of a plane give control
  // points, hence a surface, on that plane.
  const std::vector<Point_3> points = patch(12, 2, plane);
  const auto r =
      DDT::reconstruct_surface_from_points(points, DDT::Surface_reconstruction_options());
  ASSERT_TRUE(r.success()) << r.message;
  for (const Point_3& p : r.surface.points())
    EXPECT_NEAR(p.z(), plane(p.x(), p.y()), 1e-12);
}

TEST(Reconstruct_surface, the_clough_tocher_surface_passes_through_the_samples) {
  const std::vector<Point_3> points = patch(10, 3, paraboloid);
  DDT::Surface_reconstruction_options options;
  options.surface = DDT::Reconstructed_surface::clough_tocher;
  options.swaps = DDT::Reconstruction_swaps::thin_plate_energy;
  const auto r = DDT::reconstruct_surface_from_points(points, options);
  ASSERT_TRUE(r.success()) << r.message;
  EXPECT_FALSE(r.bspline.has_value());
  EXPECT_LT(r.sample_distances.max, 1e-12); // the corners of the sampled triangles
  EXPECT_LE(r.cost_after_swaps, r.cost_before_swaps);
  EXPECT_GT(r.surface_energy, 0);
}

TEST(Reconstruct_surface, the_parallel_run_is_the_sequential_one_bit_for_bit) {
  const std::vector<Point_3> points = patch(20, 4, paraboloid);
  DDT::Surface_reconstruction_options options;
  options.swaps = DDT::Reconstruction_swaps::thin_plate_energy;
  const auto sequential =
      DDT::reconstruct_surface_from_points<CGAL::Sequential_tag>(points, options);
  const auto parallel =
      DDT::reconstruct_surface_from_points<CGAL::Parallel_if_available_tag>(points, options);
  ASSERT_TRUE(sequential.success() && parallel.success());
  EXPECT_EQ(sequential.cost_after_swaps, parallel.cost_after_swaps);
  ASSERT_EQ(sequential.surface.number_of_vertices(), parallel.surface.number_of_vertices());
  for (auto v : sequential.surface.vertices())
    EXPECT_EQ(sequential.surface.point(v), parallel.surface.point(v));
}

/// The paraboloid patch with Gaussian noise of deviation sigma on z (Box-Muller).
std::vector<Point_3> noisy_patch(int k, std::uint64_t seed, double sigma) {
  Portable_rng rng(seed + 100);
  std::vector<Point_3> points = patch(k, seed, paraboloid);
  for (Point_3& p : points) {
    const double u = rng.uniform(1e-12, 1), v = rng.uniform(0, 1);
    p = Point_3(p.x(), p.y(), p.z() + sigma * std::sqrt(-2 * std::log(u)) * std::cos(2 * M_PI * v));
  }
  return points;
}

double rms_off_the_paraboloid(const std::vector<Point_3>& points) {
  double sum = 0;
  for (const Point_3& p : points)
    sum += CGAL::square(p.z() - paraboloid(p.x(), p.y()));
  return std::sqrt(sum / double(points.size()));
}

TEST(Reconstruct_surface, the_noise_estimate_finds_the_noise_not_the_curvature) {
  // Spacing of a 40 x 40 jittered grid: about 1/40. Clean: the jets, quadratic over a tilted
  // plane, fit the paraboloid to its third-order terms. Noisy: the estimate is the noise's
  // deviation, a little less (the jet follows part of it; the patch is almost normal to z).
  const DDT::Sample_noise_estimate clean = DDT::estimate_sample_noise(patch(40, 7, paraboloid));
  EXPECT_EQ(clean.probes, 1600u);
  EXPECT_LT(clean.ratio(), 1e-3);
  EXPECT_NEAR(clean.spacing, 1. / 40, 0.3 / 40);
  for (double sigma : {0.0005, 0.002, 0.006}) {
    const DDT::Sample_noise_estimate noisy = DDT::estimate_sample_noise(noisy_patch(40, 7, sigma));
    EXPECT_GT(noisy.noise, 0.8 * sigma) << sigma;
    EXPECT_LT(noisy.noise, 1.05 * sigma) << sigma;
    EXPECT_NEAR(noisy.ratio(), noisy.noise / noisy.spacing, 1e-15);
  }
  // probes spread over the input: every 20th sample, every 3rd (ceil(1600 / 700))
  EXPECT_EQ(DDT::estimate_sample_noise(patch(40, 7, paraboloid), 24, 80).probes, 80u);
  EXPECT_EQ(DDT::estimate_sample_noise(patch(40, 7, paraboloid), 24, 700).probes, 534u);
  EXPECT_EQ(DDT::estimate_sample_noise(patch(2, 7, paraboloid)).probes, 0u); // too few samples
}

TEST(Reconstruct_surface, automatic_denoising_smooths_noisy_samples_only) {
  DDT::Surface_reconstruction_options automatic, none;
  none.denoising = DDT::Sample_denoising::none;
  // Clean samples: no smoothing, the same surface as without the pre-pass.
  const std::vector<Point_3> clean = patch(30, 8, paraboloid);
  const auto a = DDT::reconstruct_surface_from_points(clean, automatic);
  const auto b = DDT::reconstruct_surface_from_points(clean, none);
  ASSERT_TRUE(a.success() && b.success()) << a.message << b.message;
  EXPECT_TRUE(a.denoised_samples.empty());
  EXPECT_LT(a.noise.ratio(), DDT::automatic_denoising_threshold / 100);
  EXPECT_EQ(b.noise.probes, 0u);
  ASSERT_EQ(a.surface.number_of_vertices(), b.surface.number_of_vertices());
  for (auto v : a.surface.vertices())
    EXPECT_EQ(a.surface.point(v), b.surface.point(v));
  // Noise of 0.3 of the spacing (sigma = 0.01, spacing 1/30): smoothed, closer to the true
  // surface than the input, each sample still a vertex.
  const std::vector<Point_3> noisy = noisy_patch(30, 8, 0.01);
  const auto c = DDT::reconstruct_surface_from_points(noisy, automatic);
  ASSERT_TRUE(c.success()) << c.message;
  EXPECT_GT(c.noise.ratio(), DDT::automatic_denoising_threshold);
  ASSERT_EQ(c.denoised_samples.size(), noisy.size());
  EXPECT_LT(rms_off_the_paraboloid(c.denoised_samples), 0.5 * rms_off_the_paraboloid(noisy));
  ASSERT_EQ(c.triangulation.number_of_vertices(), noisy.size());
  for (std::size_t i = 0; i < noisy.size(); ++i)
    EXPECT_EQ(c.triangulation.point(DDT::Surface_reconstruction<K>::Mesh::Vertex_index(
                  DDT::Surface_reconstruction<K>::Mesh::size_type(i))),
              c.denoised_samples[i]);
  // the distances are those of the input samples
  EXPECT_EQ(c.sample_distances.rms, DDT::distances_to_mesh(noisy, c.surface).rms);
  // jet smoothing asked for: smoothed even when clean, and moved by third-order terms only
  DDT::Surface_reconstruction_options jet;
  jet.denoising = DDT::Sample_denoising::jet_smoothing;
  const auto d = DDT::reconstruct_surface_from_points(clean, jet);
  ASSERT_TRUE(d.success()) << d.message;
  ASSERT_EQ(d.denoised_samples.size(), clean.size());
  EXPECT_NE(d.denoised_samples, clean);
  EXPECT_LT(rms_off_the_paraboloid(d.denoised_samples), 1e-3 / 30);
}

TEST(Reconstruct_surface, refused_options_run_no_stage) {
  DDT::Surface_reconstruction_options options;
  options.border = DDT::Parameter_domain_border::circle;
  options.remesh = DDT::Remesh_pattern::quad_grid;
  std::vector<std::pair<Stage, bool>> calls;
  const auto r =
      DDT::reconstruct_surface_from_points(patch(8, 5, plane), options, Stage_log{&calls});
  EXPECT_EQ(r.status, Status::invalid_options);
  EXPECT_NE(r.message.find("unit square"), std::string::npos) << r.message;
  EXPECT_TRUE(calls.empty());
  options = DDT::Surface_reconstruction_options();
  options.surface = DDT::Reconstructed_surface::clough_tocher;
  options.control_points = 8;
  EXPECT_FALSE(DDT::check_options(options).empty());
}

TEST(Reconstruct_surface, a_closed_surface_stops_at_the_meshless_stage) {
  Portable_rng rng(6);
  std::vector<Point_3> sphere;
  while (sphere.size() < 400) {
    const double x = rng.uniform(-1, 1), y = rng.uniform(-1, 1), z = rng.uniform(-1, 1);
    const double r = std::sqrt(x * x + y * y + z * z);
    if (r > 0.1 && r < 1)
      sphere.emplace_back(x / r, y / r, z / r);
  }
  std::vector<std::pair<Stage, bool>> calls;
  const auto r = DDT::reconstruct_surface_from_points(sphere, DDT::Surface_reconstruction_options(),
                                                      Stage_log{&calls});
  EXPECT_EQ(r.status, Status::meshless_parameterization_failed);
  EXPECT_NE(r.message.find("meshless parameterization failed"), std::string::npos);
  ASSERT_EQ(calls.size(), 3u); // the pre-pass done, the meshless stage begun, never finished
  EXPECT_EQ(calls[1], std::make_pair(Stage::denoising, true));
  EXPECT_EQ(calls[2], std::make_pair(Stage::meshless_parameterization, false));
}

// Every list of names: names and enumerators distinct, each name read back as its enumerator.
template <class Choice> void expect_names_round_trip() {
  std::set<std::string> names;
  std::set<Choice> values;
  for (const auto& n : DDT::choice_names(Choice())) {
    names.insert(n.name);
    values.insert(n.value);
    Choice parsed = DDT::choice_names(Choice()).back().value;
    EXPECT_TRUE(DDT::parse_choice(n.name, parsed)) << n.name;
    EXPECT_EQ(parsed, n.value) << n.name;
    EXPECT_STREQ(DDT::choice_name(n.value), n.name);
  }
  EXPECT_EQ(names.size(), DDT::choice_names(Choice()).size());
  EXPECT_EQ(values.size(), DDT::choice_names(Choice()).size());
}

// A collinear triangle whose longest edge is on the border: no swap removes it, so the energy
// swaps, which need proper triangles, are refused with the count in the message.
TEST(Reconstruct_surface, a_collinear_triangle_on_the_border_refuses_the_energy_swaps) {
  DDT::Surface_reconstruction<K> r;
  auto& mesh = r.triangulation;
  const auto a = mesh.add_vertex(Point_3(0, 0, 0)), b = mesh.add_vertex(Point_3(2, 0, 0)),
             c = mesh.add_vertex(Point_3(1, 0, 0)), e = mesh.add_vertex(Point_3(1, 1, 0.5));
  mesh.add_face(a, b, c); // c between a and b, a-b on the border
  mesh.add_face(a, c, e);
  mesh.add_face(c, b, e);
  DDT::Surface_reconstruction_options o;
  o.swaps = DDT::Reconstruction_swaps::thin_plate_energy;
  EXPECT_FALSE(DDT::internal::edge_swap_stage<CGAL::Sequential_tag>(o, r));
  EXPECT_EQ(r.status, Status::degenerate_triangles);
  EXPECT_EQ(r.degenerate_triangles.left, 1u);
  EXPECT_EQ(r.degenerate_triangles.flipped, 0u);
  EXPECT_NE(r.message.find("1 of 3 triangles are degenerate"), std::string::npos) << r.message;
}

TEST(Reconstruct_surface, choice_names_round_trip) {
  expect_names_round_trip<DDT::Reconstruction_swaps>();
  expect_names_round_trip<DDT::Sample_denoising>();
  expect_names_round_trip<DDT::Reconstructed_surface>();
  expect_names_round_trip<DDT::Remesh_pattern>();
  expect_names_round_trip<DDT::Mesh_parameterization_method>();
  expect_names_round_trip<DDT::Meshless_weights>();
  expect_names_round_trip<DDT::Parameter_domain_border>();
  expect_names_round_trip<DDT::Flip_order>();
  expect_names_round_trip<DDT::Extrapolation>();
  expect_names_round_trip<DDT::Dyn_levin_rippa_cost>();
  expect_names_round_trip<DDT::Aggregation>();
  DDT::Remesh_pattern remesh = DDT::Remesh_pattern::triangle_subdivision;
  EXPECT_FALSE(DDT::parse_choice("hexagons", remesh));
  EXPECT_EQ(remesh, DDT::Remesh_pattern::triangle_subdivision);
  EXPECT_EQ(DDT::choice_list<DDT::Remesh_pattern>(), "grid, subdivision, triangle");
  EXPECT_EQ(DDT::choice_list<DDT::Flip_order>(), "priority, sweep");
}

} // namespace reconstruct_surface_test
