// End-to-end tests of `ddt reconstruct` (Hormann's pipeline): synthetic surfaces with known ground
// truth, sampled irregularly, must give a disk with every sample a vertex and smooth surfaces
// that approach the truth as the sampling densifies; real scans reconstruct; separate pieces are
// reconstructed one by one into one output; bad input (closed surfaces, holes, NaN, duplicates,
// too few points) exits with status 2 and a message naming the problem.
#include "ddt_cli_fixture.h"
#include "test_random.h"
#include "test_working_directory.h"

#include <CGAL/Data_dependent_triangulation/Surface_reconstruction_options.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/iterator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace reconstruct_cli_test {

using namespace ddt_test;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;

class Reconstruct_cli : public DdtCli {
protected:
  void write_xyz(const std::string& name, const std::vector<Point_3>& points) const {
    std::ofstream out(path(name));
    out.precision(17);
    for (const Point_3& p : points)
      out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
};

/// n samples of the saddle z = (x^2 - y^2) / 2 over the unit disk, uniform in area.
std::vector<Point_3> saddle(std::size_t n, std::uint64_t seed, double noise = 0) {
  Portable_rng rng(seed);
  std::vector<Point_3> points;
  while (points.size() < n) {
    const double x = rng.uniform(-1, 1), y = rng.uniform(-1, 1);
    if (x * x + y * y > 1)
      continue;
    points.emplace_back(x, y, 0.5 * (x * x - y * y) + noise * rng.uniform(-1, 1));
  }
  return points;
}

/// The saddle as a fine polar mesh of the unit disk (the ground truth for --reference): a centre
/// vertex and `rings` rings of `sectors` vertices.
void write_saddle_truth(const std::string& file) {
  const int rings = 60, sectors = 240;
  auto z = [](double x, double y) { return 0.5 * (x * x - y * y); };
  std::ofstream out(file);
  out.precision(17);
  out << "OFF\n" << 1 + rings * sectors << ' ' << sectors * (2 * rings - 1) << " 0\n0 0 0\n";
  for (int i = 1; i <= rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      const double r = double(i) / rings, a = 2 * M_PI * double(j) / sectors;
      out << r * std::cos(a) << ' ' << r * std::sin(a) << ' ' << z(r * std::cos(a), r * std::sin(a))
          << '\n';
    }
  auto vertex = [&](int ring, int sector) { return 1 + (ring - 1) * sectors + sector % sectors; };
  for (int j = 0; j < sectors; ++j)
    out << "3 0 " << vertex(1, j) << ' ' << vertex(1, j + 1) << '\n';
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < sectors; ++j)
      out << "3 " << vertex(i, j) << ' ' << vertex(i + 1, j) << ' ' << vertex(i + 1, j + 1)
          << "\n3 " << vertex(i, j) << ' ' << vertex(i + 1, j + 1) << ' ' << vertex(i, j + 1)
          << '\n';
}

/// Whether `mesh` is a topological disk: one component, one border cycle, Euler characteristic 1.
bool is_disk(Mesh& mesh) {
  auto component = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:component", 0).first;
  if (CGAL::Polygon_mesh_processing::connected_components(mesh, component) != 1)
    return false;
  std::size_t cycles = 0;
  std::set<Mesh::Halfedge_index> seen;
  for (Mesh::Halfedge_index h : mesh.halfedges())
    if (mesh.is_border(h) && seen.insert(h).second) {
      ++cycles;
      for (Mesh::Halfedge_index g = mesh.next(h); g != h; g = mesh.next(g))
        seen.insert(g);
    }
  return cycles == 1 && long(mesh.number_of_vertices()) - long(mesh.number_of_edges()) +
                                long(mesh.number_of_faces()) ==
                            1;
}

TEST_F(Reconstruct_cli, help_names_every_choice) {
  namespace DDT = CGAL::Data_dependent_triangulation;
  const Ddt_result run = ddt({"reconstruct", "--help"});
  ASSERT_EQ(run.status, 0);
  expect_help_names_choices(run.out, DDT::Meshless_weights());
  expect_help_names_choices(run.out, DDT::Sample_denoising());
  expect_help_names_choices(run.out, DDT::Parameter_domain_border());
  expect_help_names_choices(run.out, DDT::Reconstruction_swaps());
  expect_help_names_choices(run.out, DDT::Mesh_parameterization_method());
  expect_help_names_choices(run.out, DDT::Remesh_pattern());
  expect_help_names_choices(run.out, DDT::Reconstructed_surface());
  expect_help_layout(run.out);
}

TEST_F(Reconstruct_cli, saddle_gives_a_disk_of_all_samples_and_a_close_smooth_surface) {
  const std::vector<Point_3> points = saddle(800, 5);
  write_xyz("saddle.xyz", points);
  write_saddle_truth(path("truth.off"));
  const Ddt_result run = ddt({"reconstruct", "--input", path("saddle.xyz"), "--mesh-out",
                              path("mesh.off"), "--remesh-out", path("remesh.off"), "--surface-out",
                              path("surface.ply"), "--control-net-out", path("net.obj"), "--report",
                              path("report.json"), "--reference", path("truth.off")});
  ASSERT_EQ(run.status, 0) << run.err;
  // progress only on a terminal (python/tests/test_ddt_program.py): a pipe gets the messages
  EXPECT_EQ(run.err.find("[2] denoising"), std::string::npos) << run.err;

  Mesh mesh;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(path("mesh.off"), mesh));
  ASSERT_EQ(mesh.number_of_vertices(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    EXPECT_EQ(mesh.point(Mesh::Vertex_index(Mesh::size_type(i))), points[i]) << i;
  EXPECT_TRUE(is_disk(mesh));

  Mesh surface, remesh, net;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(path("surface.ply"), surface));
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(path("remesh.off"), remesh));
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(path("net.obj"), net));
  EXPECT_TRUE(is_disk(surface));
  EXPECT_TRUE(is_disk(remesh));

  const auto r = report(path("report.json"));
  EXPECT_EQ(r.get<std::size_t>("samples"), points.size());
  EXPECT_EQ(r.get<std::size_t>("triangulation.vertices"), points.size());
  EXPECT_EQ(r.get<std::size_t>("surface.vertices"), surface.number_of_vertices());
  const double rms = r.get<double>("rms_distance"), max = r.get<double>("max_distance");
  EXPECT_GT(rms, 0);
  EXPECT_LE(rms, max);
  EXPECT_LT(max, 0.05) << "the surface stays near every sample";
  EXPECT_LT(r.get<double>("reference.surface_to_reference.rms"), 0.01);
  // the truth reaches the rim, the samples (and so the surface) stop up to a spacing before it
  EXPECT_LT(r.get<double>("reference.reference_to_surface.max"), 0.2);
  // the edge swaps lower the mean curvature of the triangulation
  EXPECT_GT(r.get<std::size_t>("triangulation.edge_swaps.swaps"), 0u);
  EXPECT_LT(r.get<double>("triangulation.edge_swaps.cost_after"),
            r.get<double>("triangulation.edge_swaps.cost_before"));
  expect_stage_seconds(r, run,
                       {"meshless parameterization", "triangulation", "edge swaps",
                        "mesh parameterization", "remeshing", "smooth surface", "total"});
}

TEST_F(Reconstruct_cli, separate_pieces_give_one_output_and_a_report_per_piece) {
  // Two saddles far apart, their samples interleaved: piece 0 at even lines, piece 1 at odd.
  const std::vector<Point_3> first = saddle(500, 21), second = saddle(300, 22);
  std::vector<Point_3> points;
  for (std::size_t i = 0; i < first.size(); ++i) {
    points.push_back(first[i]);
    if (i < second.size())
      points.emplace_back(second[i].x() + 10, second[i].y(), second[i].z());
  }
  write_xyz("two.xyz", points);
  const Ddt_result run =
      ddt({"reconstruct", "--input", path("two.xyz"), "--mesh-out", path("mesh.off"), "--uv-out",
           path("uv.off"), "--surface-out", path("surface.off"), "--report", path("report.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("(2 components)"), std::string::npos) << run.err;

  // sample i is vertex i; every triangle within one piece; two disks side by side in uv
  Mesh mesh, uv, surface;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(path("mesh.off"), mesh));
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(path("uv.off"), uv));
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(path("surface.off"), surface));
  ASSERT_EQ(mesh.number_of_vertices(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    EXPECT_EQ(mesh.point(Mesh::Vertex_index(Mesh::size_type(i))), points[i]) << i;
  auto second_piece = [&](Mesh::Vertex_index v) { return mesh.point(v).x() > 5; };
  double first_u_max = -1e300, second_u_min = 1e300;
  for (Mesh::Vertex_index v : mesh.vertices()) {
    if (second_piece(v))
      second_u_min = std::min(second_u_min, uv.point(v).x());
    else
      first_u_max = std::max(first_u_max, uv.point(v).x());
  }
  EXPECT_LT(first_u_max, second_u_min);
  for (Mesh::Face_index f : mesh.faces()) {
    std::set<bool> pieces;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      pieces.insert(second_piece(v));
    EXPECT_EQ(pieces.size(), 1u);
  }
  // the surface follows both saddles (the vertical offset bounds the distance)
  for (Mesh::Vertex_index v : surface.vertices()) {
    const Point_3& p = surface.point(v);
    const double x = p.x() > 5 ? p.x() - 10 : p.x();
    EXPECT_LT(std::abs(p.z() - 0.5 * (x * x - p.y() * p.y())), 0.02) << p;
  }

  const auto r = report(path("report.json"));
  EXPECT_EQ(r.get<std::size_t>("components"), 2u);
  std::vector<std::size_t> samples, first_samples;
  double sum_of_squares = 0;
  for (const auto& part : r.get_child("component_reports")) {
    samples.push_back(part.second.get<std::size_t>("samples"));
    first_samples.push_back(part.second.get<std::size_t>("first_sample"));
    EXPECT_EQ(part.second.get<std::size_t>("triangulation.vertices"), samples.back());
    EXPECT_EQ(part.second.get<std::size_t>("mesh_parameterization.flipped_triangles"), 0u);
    sum_of_squares += std::pow(part.second.get<double>("rms_distance"), 2) * double(samples.back());
  }
  EXPECT_EQ(samples, (std::vector<std::size_t>{500, 300}));
  EXPECT_EQ(first_samples, (std::vector<std::size_t>{0, 1}));
  EXPECT_NEAR(r.get<double>("rms_distance"), std::sqrt(sum_of_squares / 800), 1e-12);
  expect_stage_seconds(r, run, {"components", "meshless parameterization", "total"});

  // Each piece has its own sampled surface: 2 x 2500^2 vertices pass the limit of 10^7 (one piece
  // would not), refused before the pieces run.
  const Ddt_result large =
      ddt({"reconstruct", "--input", path("two.xyz"), "--surface-samples", "2500"});
  EXPECT_EQ(large.status, 2) << large.err;
  EXPECT_NE(large.err.find("--surface-samples 2500 on 2 pieces asks for 12500000 surface vertices"),
            std::string::npos)
      << large.err;
}

TEST_F(Reconstruct_cli, smooth_surfaces_approach_the_truth_as_the_sampling_densifies) {
  write_saddle_truth(path("truth.off"));
  for (const char* surface : {"bspline-fit", "bspline-interpolation"}) {
    std::vector<double> errors;
    for (std::size_t n : {250, 1000, 4000}) {
      write_xyz("saddle.xyz", saddle(n, 17 + n));
      const Ddt_result run =
          ddt({"reconstruct", "--input", path("saddle.xyz"), "--surface", surface, "--report",
               path("report.json"), "--reference", path("truth.off"), "--quiet"});
      ASSERT_EQ(run.status, 0) << surface << " " << n << ": " << run.err;
      errors.push_back(
          report(path("report.json")).get<double>("reference.surface_to_reference.rms"));
    }
    // four times the samples halves the spacing h: at least first order (a factor of 2)
    EXPECT_LT(errors[1], 0.5 * errors[0]) << surface << " " << errors[0] << " " << errors[1];
    EXPECT_LT(errors[2], 0.5 * errors[1]) << surface << " " << errors[1] << " " << errors[2];
  }
}

TEST_F(Reconstruct_cli, clough_tocher_surface_interpolates_the_samples) {
  write_xyz("saddle.xyz", saddle(300, 3));
  const Ddt_result run = ddt({"reconstruct", "--input", path("saddle.xyz"), "--surface",
                              "clough-tocher", "--report", path("report.json"), "--quiet"});
  ASSERT_EQ(run.status, 0) << run.err;
  // every sample is a vertex of the sampled Clough-Tocher surface
  EXPECT_LT(report(path("report.json")).get<double>("max_distance"), 1e-12);
}

TEST_F(Reconstruct_cli, every_mesh_parameterization_method_runs_and_reports_distortion) {
  // the ddt processes inherit the directory
  const Private_working_directory cwd("every_mesh_parameterization_method_runs");
  write_xyz("saddle.xyz", saddle(400, 9));
  for (const char* method :
       {"tutte", "mean-value", "conformal", "authalic", "iterative-authalic", "lscm", "arap"}) {
    const Ddt_result run = ddt({"reconstruct", "--input", path("saddle.xyz"), "--parameterization",
                                method, "--report", path("report.json"), "--quiet"});
    // Tutte's and Floater's theorem: the convex-combination maps with positive weights onto a
    // convex border never fold. The others may fold a few triangles; the remesh then refuses
    // the ambiguous point location with a message.
    const std::string m = method;
    if (m != "tutte" && m != "mean-value" && run.status == 2) {
      EXPECT_NE(run.err.find("flipped triangles"), std::string::npos) << method << run.err;
      continue;
    }
    ASSERT_EQ(run.status, 0) << method << ": " << run.err;
    const auto r = report(path("report.json"));
    EXPECT_EQ(r.get<std::string>("mesh_parameterization.method"), method);
    const double angle = r.get<double>("mesh_parameterization.mean_angle_distortion_deg");
    EXPECT_TRUE(std::isfinite(angle) && angle >= 0) << method;
    EXPECT_LT(r.get<double>("rms_distance"), 0.05) << method;
  }
}

TEST_F(Reconstruct_cli, real_scan_reconstructs_to_a_disk_near_the_original_mesh) {
  const std::string scan = data("nefertiti.off");
  const Ddt_result run = ddt({"reconstruct", "--input", scan, "--mesh-out", path("mesh.off"),
                              "--report", path("report.json"), "--reference", scan});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("faces not used"), std::string::npos);
  Mesh mesh, original;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(path("mesh.off"), mesh));
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(scan, original));
  EXPECT_EQ(mesh.number_of_vertices(), original.number_of_vertices());
  EXPECT_TRUE(is_disk(mesh));
  const auto r = report(path("report.json"));
  // The scan spans about 4 units; the smooth surface stays within a few percent of it.
  EXPECT_LT(r.get<double>("reference.surface_to_reference.rms"), 0.1);
  // Mean value weights and a convex border: one-to-one (its one ear was a folded sliver, which
  // used to be a degenerate uv triangle).
  EXPECT_EQ(r.get<std::size_t>("mesh_parameterization.flipped_triangles"), 0u);
}

// A real patch (data/patch-01.off, found from the test data directory) with straight rows of
// samples along its border: the triangulation of its parameter points joins collinear samples
// into triangles at two corners of the parameter domain (before they were swapped away, the
// Clough-Tocher surface and the energy criterion refused them with status 2; before that they
// were a division by zero in exact arithmetic, SIGFPE). The triangulation written has no
// collinear triangle (checked on the input's samples, vertex i being sample i, exactly), and the
// mesh parameterization folds none, with every surface and criterion.
TEST_F(Reconstruct_cli, collinear_samples_of_a_real_scan_leave_no_degenerate_triangle) {
  const std::string patch = data("../../data/patch-01.off");
  Mesh samples;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(patch, samples));
  for (const std::vector<std::string>& option :
       {std::vector<std::string>{}, std::vector<std::string>{"--surface", "clough-tocher"},
        std::vector<std::string>{"--flips", "energy"}}) {
    std::vector<std::string> args = {"reconstruct",      "--input",        patch,
                                     "--mesh-out",       path("mesh.off"), "--report",
                                     path("report.json")};
    args.insert(args.end(), option.begin(), option.end());
    const std::string what = option.empty() ? "defaults" : option[1];
    const Ddt_result run = ddt(args);
    ASSERT_EQ(run.status, 0) << what << ": " << run.err;
    Mesh mesh;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(path("mesh.off"), mesh));
    ASSERT_EQ(mesh.number_of_vertices(), samples.number_of_vertices());
    std::size_t collinear = 0;
    for (auto f : mesh.faces()) {
      std::vector<Point_3> p;
      for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        p.push_back(samples.point(v)); // the input's own coordinates
      collinear += CGAL::collinear(p[0], p[1], p[2]) ? 1 : 0;
    }
    EXPECT_EQ(collinear, 0u) << what;
    const auto r = report(path("report.json"));
    EXPECT_EQ(r.get<std::size_t>("triangulation.edge_swaps.degenerate_triangles_left"), 0u);
    EXPECT_EQ(r.get<std::size_t>("mesh_parameterization.flipped_triangles"), 0u) << what;
  }
}

// A point file may carry a header (any separator, extra columns noted), and .pts and .txt read as
// .xyz: the same samples give the same surface.
TEST_F(Reconstruct_cli, point_files_with_and_without_a_header_give_the_same_surface) {
  const std::vector<Point_3> points = saddle(300, 23);
  write_xyz("plain.xyz", points);
  std::ostringstream header;
  header << std::setprecision(17) << "id;X;Y;Z\n";
  for (std::size_t i = 0; i < points.size(); ++i)
    header << i << ';' << points[i].x() << ';' << points[i].y() << ';' << points[i].z() << '\n';
  write_text(path("header.txt"), header.str());
  const Ddt_result plain =
      ddt({"reconstruct", "--input", path("plain.xyz"), "--report", path("a.json"), "--quiet"});
  ASSERT_EQ(plain.status, 0) << plain.err;
  const Ddt_result named =
      ddt({"reconstruct", "--input", path("header.txt"), "--report", path("b.json")});
  ASSERT_EQ(named.status, 0) << named.err;
  EXPECT_NE(named.err.find("ignoring column 'id'"), std::string::npos) << named.err;
  EXPECT_EQ(report(path("a.json")).get<double>("rms_distance"),
            report(path("b.json")).get<double>("rms_distance"));
  EXPECT_EQ(report(path("b.json")).get<std::size_t>("samples"), points.size());
}

TEST_F(Reconstruct_cli, bad_input_exits_with_status_2_and_names_the_problem) {
  auto expect_error = [&](const std::vector<std::string>& args, const std::string& needle) {
    const Ddt_result run = ddt(args);
    EXPECT_EQ(run.status, 2) << needle << ": " << run.err;
    EXPECT_NE(run.err.find(needle), std::string::npos)
        << "expected '" << needle << "' in: " << run.err;
  };
  // A closed surface (a sphere) has no boundary.
  std::vector<Point_3> sphere;
  Portable_rng rng(1);
  while (sphere.size() < 500) {
    const double x = rng.uniform(-1, 1), y = rng.uniform(-1, 1), z = rng.uniform(-1, 1);
    const double r = std::sqrt(x * x + y * y + z * z);
    if (r > 0.1 && r < 1)
      sphere.emplace_back(x / r, y / r, z / r);
  }
  write_xyz("sphere.xyz", sphere);
  expect_error({"reconstruct", "--input", path("sphere.xyz")}, "meshless parameterization failed");

  // Two surfaces far apart, the second with a hole: refused, naming that piece.
  std::vector<Point_3> holed = saddle(300, 2);
  for (const Point_3& p : saddle(600, 3))
    if (p.x() * p.x() + p.y() * p.y() > 0.25)
      holed.emplace_back(p.x() + 10, p.y(), p.z());
  write_xyz("holed.xyz", holed);
  expect_error({"reconstruct", "--input", path("holed.xyz")},
               "holed.xyz: component 2 of 2 (" + std::to_string(holed.size() - 300) +
                   " samples, from sample 300): meshless parameterization failed");

  write_text(path("nan.xyz"), "0 0 0\n1 0 0\n0 1 nan\n1 1 1\n0.5 0.5 0\n");
  expect_error({"reconstruct", "--input", path("nan.xyz")}, "nan.xyz:3");
  write_text(path("few.xyz"), "0 0 0\n1 0 0\n0 1 0\n");
  expect_error({"reconstruct", "--input", path("few.xyz")}, "failed");
  std::vector<Point_3> duplicated = saddle(100, 4);
  duplicated.push_back(duplicated[10]);
  write_xyz("duplicate.xyz", duplicated);
  expect_error({"reconstruct", "--input", path("duplicate.xyz")}, "duplicate.xyz:101");
  write_text(path("line.xyz"), "0 0 0\n1 1 1\n2 2 2\n3 3 3\n4 4 4\n5 5 5\n");
  expect_error({"reconstruct", "--input", path("line.xyz")}, "failed");
  write_text(path("short.xyz"), "0 0\n");
  expect_error({"reconstruct", "--input", path("short.xyz")}, "short.xyz:1");
  write_text(path("cloud.las"), "x");
  expect_error({"reconstruct", "--input", path("cloud.las")}, "unknown point cloud format");
  expect_error({"reconstruct", "--input", path("missing.xyz")}, "cannot open");
  write_xyz("ok.xyz", saddle(100, 6));
  expect_error({"reconstruct", "--input", path("ok.xyz"), "--neighbours", "2"}, "--neighbours");
  expect_error({"reconstruct", "--input", path("ok.xyz"), "--denoise", "median"}, "--denoise");
  expect_error({"reconstruct", "--input", path("ok.xyz"), "--denoise-neighbours", "5"},
               "--denoise-neighbours");
  expect_error(
      {"reconstruct", "--input", path("ok.xyz"), "--denoise", "none", "--denoise-neighbours", "30"},
      "--denoise-neighbours applies to --denoise auto or jet only");
  expect_error({"reconstruct", "--input", path("ok.xyz"), "--surface", "nurbs"}, "--surface");
  expect_error({"reconstruct", "--input", path("ok.xyz"), "--surface", "clough-tocher",
                "--control-points", "8"},
               "--control-points");
  expect_error({"reconstruct", "--input", path("ok.xyz"), "--surface-out", path("s.txt")},
               "--surface-out needs a file name ending in .off, .ply, .obj, .stl or .vtk");
}

} // namespace reconstruct_cli_test
