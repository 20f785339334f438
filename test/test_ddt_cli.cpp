// End-to-end tests of the `ddt` program: runs the built executable (env DDT_EXE) on the bundled
// data and on malformed files, and checks its reports and outputs against the library used
// directly.
#include "ddt_cli_fixture.h"

#include <gtest/gtest.h>

#include <CGAL/Data_dependent_triangulation/Clough_tocher_interpolant_2.h>
#include <CGAL/Data_dependent_triangulation/Clough_tocher_interpolant_3.h>
#include <CGAL/Data_dependent_triangulation/Dyn_levin_rippa_criterion_2.h>
#include <CGAL/Data_dependent_triangulation/Thin_plate_energy_criterion_2.h>
#include <CGAL/Data_dependent_triangulation/optimize_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/version_macros.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace ddt_cli_test {

namespace fs = std::filesystem;
using namespace ddt_test;
namespace DDT = CGAL::Data_dependent_triangulation;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name)
        return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

Csv read_csv(const std::string& file) {
  Csv csv;
  std::ifstream in(file);
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#')
      continue;
    std::vector<std::string> fields;
    std::stringstream s(line);
    std::string field;
    while (std::getline(s, field, ','))
      fields.push_back(field);
    if (first) {
      csv.header = fields;
      first = false;
      continue;
    }
    std::vector<double> row;
    for (const std::string& f : fields)
      row.push_back(std::stod(f)); // stod reads "nan"
    csv.rows.push_back(row);
  }
  return csv;
}

// ---------------------------------------------------------------------------------------------
// The library used directly, as the independent reference for the reports.

typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K> Vb;
typedef CGAL::Triangulation_data_structure_2<Vb, CGAL::Triangulation_face_base_2<K>> Tds;
typedef CGAL::Delaunay_triangulation_2<K, Tds> Delaunay;
typedef CGAL::Triangulation_2<K, Tds> Plain_triangulation;

template <class T> struct Info_map {
  typedef Delaunay::Vertex_handle key_type;
  typedef T value_type;
  typedef const T& reference;
  typedef boost::readable_property_map_tag category;
  const std::vector<T>* data;
  friend reference get(const Info_map& m, key_type v) { return (*m.data)[v->info()]; }
};

/// The planar data of a file with columns x, y, f, fx, fy: sites numbered by row.
struct Csv_planar_data {
  std::vector<std::pair<K::Point_2, std::size_t>> points;
  std::vector<double> values;
  std::vector<K::Vector_2> gradients;
};
Csv_planar_data read_planar_data(const std::string& file) {
  const Csv csv = read_csv(file);
  Csv_planar_data d;
  for (const auto& r : csv.rows) {
    d.points.emplace_back(K::Point_2(r[csv.column("x")], r[csv.column("y")]), d.points.size());
    d.values.push_back(r[csv.column("f")]);
    d.gradients.emplace_back(r[csv.column("fx")], r[csv.column("fy")]);
  }
  return d;
}

double library_energy_planar_delaunay(const std::string& file) {
  const Csv_planar_data d = read_planar_data(file);
  Delaunay dt(d.points.begin(), d.points.end());
  DDT::Clough_tocher_interpolant_2<Delaunay, Info_map<double>, Info_map<K::Vector_2>> spline(
      dt, Info_map<double>{&d.values}, Info_map<K::Vector_2>{&d.gradients});
  return spline.thin_plate_energy();
}

/// The number of vertices on the convex hull of the planar sites of `file`.
std::size_t hull_size(const std::string& file) {
  const Csv csv = read_csv(file);
  std::vector<K::Point_2> points;
  for (const auto& r : csv.rows)
    points.emplace_back(r[csv.column("x")], r[csv.column("y")]);
  const Delaunay dt(points.begin(), points.end());
  std::size_t h = 0;
  auto v = dt.incident_vertices(dt.infinite_vertex()), done = v;
  do
    ++h;
  while (++v != done);
  return h;
}

/// The triangles of CGAL's Delaunay triangulation of the planar sites of `file` (rows).
std::vector<std::array<std::size_t, 3>> library_delaunay_triangles(const std::string& file) {
  const Csv_planar_data d = read_planar_data(file);
  const Delaunay dt(d.points.begin(), d.points.end());
  std::vector<std::array<std::size_t, 3>> triangles;
  for (auto f : dt.finite_face_handles())
    triangles.push_back({{f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()}});
  return triangles;
}

/// The library's energy optimization of the planar data of `file` (given gradients) from its
/// Delaunay triangulation: the statistics and the triangles (rows of the file, counter-clockwise).
std::pair<DDT::Flip_statistics, std::vector<std::array<std::size_t, 3>>>
library_energy_optimization(const std::string& file) {
  const Csv_planar_data d = read_planar_data(file);
  const Delaunay dt(d.points.begin(), d.points.end());
  Plain_triangulation t(dt);
  auto criterion = DDT::make_thin_plate_energy_criterion_2<K>(Info_map<double>{&d.values},
                                                              Info_map<K::Vector_2>{&d.gradients});
  const DDT::Flip_statistics stats = DDT::optimize_triangulation_2(t, criterion);
  std::vector<std::array<std::size_t, 3>> triangles;
  for (auto f : t.finite_face_handles())
    triangles.push_back({{f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()}});
  return {stats, triangles};
}

/// The smallest angle, in degrees, of the triangles (rows of the planar sites of `file`).
double smallest_angle_degrees(const std::string& file,
                              const std::vector<std::array<std::size_t, 3>>& triangles) {
  const Csv csv = read_csv(file);
  double smallest = 180;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const auto& p = csv.rows[t[k]];
      const auto& q = csv.rows[t[(k + 1) % 3]];
      const auto& r = csv.rows[t[(k + 2) % 3]];
      const double ux = q[csv.column("x")] - p[csv.column("x")],
                   uy = q[csv.column("y")] - p[csv.column("y")];
      const double vx = r[csv.column("x")] - p[csv.column("x")],
                   vy = r[csv.column("y")] - p[csv.column("y")];
      smallest = std::min(smallest,
                          std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180 / M_PI);
    }
  return smallest;
}

double library_energy_parametric(const std::string& file, const std::string& triangles) {
  typedef CGAL::Surface_mesh<K::Point_3> Mesh;
  const Csv csv = read_csv(file);
  Mesh mesh;
  for (const auto& r : csv.rows)
    mesh.add_vertex(K::Point_3(r[0], r[1], r[2]));
  std::ifstream in(triangles);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#')
      continue;
    std::stringstream s(line);
    unsigned a, b, c;
    s >> a >> b >> c;
    EXPECT_NE(mesh.add_face(Mesh::Vertex_index(a), Mesh::Vertex_index(b), Mesh::Vertex_index(c)),
              Mesh::null_face());
  }
  auto normals = mesh.add_property_map<Mesh::Vertex_index, K::Vector_3>("v:n").first;
  CGAL::Polygon_mesh_processing::compute_vertex_normals(mesh, normals);
  auto values = mesh.add_property_map<Mesh::Vertex_index, std::array<double, 3>>("v:f").first;
  auto gradients =
      mesh.add_property_map<Mesh::Vertex_index, std::array<K::Vector_3, 3>>("v:g").first;
  for (Mesh::Vertex_index v : mesh.vertices()) {
    const K::Point_3 p = mesh.point(v);
    const K::Vector_3 n = normals[v];
    values[v] = {{p.x(), p.y(), p.z()}};
    const double nc[3] = {n.x(), n.y(), n.z()};
    for (int c = 0; c < 3; ++c)
      gradients[v][c] = K::Vector_3(c == 0, c == 1, c == 2) - nc[c] * n;
  }
  DDT::Clough_tocher_interpolant_3<Mesh, decltype(values), decltype(gradients)> spline(mesh, values,
                                                                                       gradients);
  return spline.thin_plate_energy();
}

void expect_relative(double actual, double expected, double tolerance) {
  EXPECT_LE(std::abs(actual - expected), tolerance * std::abs(expected))
      << "actual " << actual << " expected " << expected;
}

// ---------------------------------------------------------------------------------------------

TEST_F(DdtCli, HelpAndUsage) {
  Ddt_result run = ddt({"--help"});
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("fit"), std::string::npos);
  EXPECT_NE(run.out.find("optimize"), std::string::npos);
  run = ddt({"fit", "--help"});
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("--triangles"), std::string::npos);
  EXPECT_NE(run.out.find("I - n n^T"), std::string::npos); // the parametric mode is documented
  for (const char* mode : {"local", "global-energy", "global-curvature", "tangent-plane"})
    EXPECT_NE(run.out.find(mode), std::string::npos) << mode; // the gradient estimators too
  EXPECT_NE(run.out.find("--triangulation delaunay|ddt"), std::string::npos);
  run = ddt({"optimize", "--help"});
  EXPECT_EQ(run.status, 0);
  for (const char* option :
       {"--criterion", "--aggregation", "--flip-order", "--max-swaps", "--reestimate",
        "--maximum-normal-angle", "--triangles-out", "energy_before"})
    EXPECT_NE(run.out.find(option), std::string::npos) << option;
  EXPECT_EQ(run.out.find("--triangulation delaunay|ddt"), std::string::npos);
  EXPECT_EQ(ddt({}).status, 2);
  run = ddt({"frobnicate"});
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("frobnicate"), std::string::npos);
  EXPECT_EQ(run.err.find("did you mean"), std::string::npos); // nothing is near it
  run = ddt({"optimise", "--help"});
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("unknown command 'optimise' (did you mean optimize?)"), std::string::npos)
      << run.err;
  run = ddt({"fit", "--input", "x.csv", "--gradient", "local"});
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("(did you mean --gradients?)"), std::string::npos) << run.err;
}

TEST_F(DdtCli, HelpNamesEveryChoice) {
  // the names the parser reads (the library's lists and the program's), and a help of at most 96
  // columns without trailing blanks (see also Reconstruct_cli.help_names_every_choice)
  const Ddt_result optimize = ddt({"optimize", "--help"});
  ASSERT_EQ(optimize.status, 0);
  expect_help_names_choices(optimize.out, DDT::Extrapolation());
  expect_help_names_choices(optimize.out, DDT::Flip_order());
  expect_help_names_choices(optimize.out, DDT::Aggregation());
  expect_help_names_choices(optimize.out, DDT::Dyn_levin_rippa_cost());
  for (const char* name : {"energy", "delaunay", "mean-curvature", "gaussian-curvature", "given",
                           "local", "global-energy", "global-curvature", "tangent-plane"})
    EXPECT_NE(optimize.out.find(name), std::string::npos) << name;
  expect_help_layout(optimize.out);
}

TEST_F(DdtCli, VersionNamesTheProgramAndTheLibraries) {
  const Ddt_result run = ddt({"--version"});
  EXPECT_EQ(run.status, 0);
  EXPECT_EQ(run.out.rfind("ddt " DDT_VERSION " (Data_dependent_triangulation; CGAL " +
                              std::string(CGAL_VERSION_STR),
                          0),
            0u)
      << run.out;
  EXPECT_NE(run.out.find("Boost 1."), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("Eigen 3."), std::string::npos) << run.out;
}

// '-' reads the data from standard input and writes one output to standard output; the results
// are those of the same run on files, and conflicting uses of the streams are refused.
TEST_F(DdtCli, DashIsStandardInputAndOutput) {
  const std::string input = data("franke_100.csv");
  Ddt_result run = ddt({"optimize", "--input", input, "--triangles-out", path("t.txt"), "--report",
                        path("files.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  run = ddt({"optimize", "--input", "-", "--triangles-out", "-", "--report", path("streams.json")},
            input);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, read_text(path("t.txt")));
  const auto files = report(path("files.json")), streams = report(path("streams.json"));
  EXPECT_EQ(streams.get<std::string>("energy"), files.get<std::string>("energy"));
  EXPECT_EQ(streams.get<std::string>("input"), "-");

  write_text(path("bad.csv"), "x,y,f\n0,0,1\n1,0,nan\n0,1,1\n");
  run = ddt({"fit", "--input", "-"}, path("bad.csv"));
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("error: standard input:3:"), std::string::npos) << run.err;

  const struct {
    std::vector<std::string> args;
    const char* expected;
  } refused[] = {
      {{"fit", "--input", "-", "--query", "-", "--query-out", path("q.csv")},
       "--input and --query cannot both read standard input"},
      {{"fit", "--input", input, "--triangles-out", "-"},
       "--triangles-out - writes standard output, where the report goes by default"},
      {{"fit", "--input", input, "--triangles-out", "-", "--report", "-"},
       "--report and --triangles-out cannot both write standard output"},
      {{"fit", "--input", input, "--mesh-out", "-", "--report", path("r.json")},
       "--mesh-out needs a file name ending in"},
  };
  for (const auto& r : refused) {
    run = ddt(r.args, input);
    EXPECT_EQ(run.status, 2) << r.expected;
    EXPECT_NE(run.err.find(r.expected), std::string::npos) << run.err;
  }
}

// The sampled surface in every mesh format: CGAL reads back the OFF, OBJ and STL files as the
// same mesh, and the legacy VTK file (our writer) has the OFF file's points, faces and values.
TEST_F(DdtCli, MeshOutputInEveryFormatIsTheSameMesh) {
  const std::string input = data("franke_100.csv");
  for (const char* name : {"s.off", "s.obj", "s.stl", "s.vtk"}) {
    const Ddt_result run = ddt({"fit", "--input", input, "--mesh-out", path(name), "--subdivisions",
                                "2", "--report", path("r.json")});
    ASSERT_EQ(run.status, 0) << name << run.err;
  }
  CGAL::Surface_mesh<K::Point_3> off, obj, stl;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(path("s.off"), off));
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(path("s.obj"), obj));
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(path("s.stl"), stl));
  EXPECT_EQ(off.number_of_faces(), 4 * report(path("r.json")).get<std::size_t>("triangles"));
  for (const auto* other : {&obj, &stl}) {
    EXPECT_EQ(other->number_of_vertices(), off.number_of_vertices());
    EXPECT_EQ(other->number_of_faces(), off.number_of_faces());
  }
  EXPECT_TRUE(std::equal(off.points().begin(), off.points().end(), obj.points().begin()));

  std::istringstream vtk(read_text(path("s.vtk")));
  std::string line, word;
  for (int i = 0; i < 4; ++i)
    std::getline(vtk, line);
  EXPECT_EQ(line, "DATASET POLYDATA");
  std::size_t count = 0, entries = 0;
  vtk >> word >> count >> line;
  ASSERT_EQ(word, "POINTS");
  ASSERT_EQ(count, off.number_of_vertices());
  for (const K::Point_3& p : off.points()) {
    double x, y, z;
    vtk >> x >> y >> z;
    EXPECT_EQ(K::Point_3(x, y, z), p);
  }
  vtk >> word >> count >> entries;
  ASSERT_EQ(word, "POLYGONS");
  ASSERT_EQ(count, off.number_of_faces());
  EXPECT_EQ(entries, 4 * count);
  for (auto f : off.faces()) {
    std::size_t degree;
    vtk >> degree;
    ASSERT_EQ(degree, 3u);
    for (auto v : off.vertices_around_face(off.halfedge(f))) {
      std::size_t index;
      vtk >> index;
      EXPECT_EQ(index, std::size_t(v));
    }
  }
  ASSERT_TRUE(bool(vtk));
}

TEST_F(DdtCli, FrankeDelaunayReportMatchesLibrary) {
  const std::string input = data("franke_100.csv");
  const Ddt_result run =
      ddt({"fit", "--input", input, "--grid", "21", "--grid-out", path("grid.csv"), "--mesh-out",
           path("franke.off"), "--report", path("report.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = report(path("report.json"));
  EXPECT_EQ(r.get<std::string>("mode"), "planar");
  EXPECT_EQ(r.get<std::string>("triangulation"), "delaunay");
  EXPECT_EQ(r.get<std::string>("gradients"), "given");
  EXPECT_EQ(r.get<std::string>("extrapolation"), "none");
  EXPECT_EQ(r.get<std::string>("input"), input);
  EXPECT_EQ(r.get<int>("vertices"), 100);
  // Euler: a planar triangulation of n points with h on the hull has 2n - 2 - h triangles, with
  // h counted on the library's triangulation of the same sites
  EXPECT_EQ(r.get<std::size_t>("triangles"), 2 * 100 - 2 - hull_size(input));
  const double energy = r.get<double>("energy");
  EXPECT_GT(energy, 0);
  expect_relative(energy, library_energy_planar_delaunay(input), 1e-9);
  // the smallest angle of CGAL's Delaunay triangulation of the sites, measured here
  expect_relative(r.get<double>("min_angle_deg"),
                  smallest_angle_degrees(input, library_delaunay_triangles(input)), 1e-12);
  expect_stage_seconds(r, run, {"triangulation", "gradients", "evaluation"});
  const Csv grid = read_csv(path("grid.csv"));
  ASSERT_EQ(grid.header, (std::vector<std::string>{"x", "y", "s"}));
  ASSERT_EQ(grid.rows.size(), 21u * 21u);
  std::size_t nan = 0;
  for (const auto& row : grid.rows)
    nan += std::isnan(row[2]);
  EXPECT_EQ(r.get<std::size_t>("outside_queries"), nan);
  EXPECT_GT(nan, 0u); // the corners of the bounding box are outside the hull of these nodes
  EXPECT_EQ(read_text(path("franke.off")).compare(0, 3, "OFF"), 0);
}

TEST_F(DdtCli, PlateDelaunayHasTheEnergyOfTheBilinearSaddle) {
  // f = 1 - x - y + 2xy is quadratic: the spline reproduces it, E = 2 * (f_xy)^2 * area = 8.
  const std::string input = data("sharma_sha_plate.csv");
  const Ddt_result run = ddt({"fit", "--input", input, "--report", path("plate.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = report(path("plate.json"));
  EXPECT_EQ(r.get<int>("vertices"), 4);
  EXPECT_EQ(r.get<int>("triangles"), 2);
  expect_relative(r.get<double>("energy"), 8.0, 1e-12);
  expect_relative(r.get<double>("energy"), library_energy_planar_delaunay(input), 1e-9);
  EXPECT_NEAR(r.get<double>("min_angle_deg"), 45.0, 1e-9);
}

TEST_F(DdtCli, PlateSeedTriangulationFoldsInThePlaneButIsASurfaceInSpace) {
  const std::string triangles = data("sharma_sha_plate_triangles.txt");
  Ddt_result run = ddt({"fit", "--input", data("sharma_sha_plate.csv"), "--triangles", triangles});
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("sharma_sha_plate_triangles.txt:5"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("fold"), std::string::npos) << run.err;

  run = ddt({"fit", "--input", data("sharma_sha_plate_xyz.csv"), "--triangles", triangles,
             "--report", path("plate3.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = report(path("plate3.json"));
  EXPECT_EQ(r.get<std::string>("mode"), "parametric");
  expect_relative(r.get<double>("energy"),
                  library_energy_parametric(data("sharma_sha_plate_xyz.csv"), triangles), 1e-9);
}

TEST_F(DdtCli, ShipParametricInterpolatesItsPoints) {
  const std::string input = data("sharma_sha_ship.csv");
  const std::string triangles = data("sharma_sha_ship_triangles.txt");
  const Ddt_result run = ddt({"fit", "--input", input, "--triangles", triangles, "--query", input,
                              "--query-out", path("q.csv"), "--mesh-out", path("ship.off"),
                              "--subdivisions", "4", "--report", path("ship.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = report(path("ship.json"));
  EXPECT_EQ(r.get<std::string>("mode"), "parametric");
  EXPECT_EQ(r.get<std::string>("triangulation"), "given");
  EXPECT_EQ(r.get<std::string>("gradients"), "vertex-normal projectors");
  EXPECT_EQ(r.get<int>("vertices"), 9);
  EXPECT_EQ(r.get<int>("triangles"), 7);
  EXPECT_GT(r.get<double>("energy"), 0);
  expect_relative(r.get<double>("energy"), library_energy_parametric(input, triangles), 1e-9);
  EXPECT_EQ(r.get<int>("mesh_out.triangles"), 7 * 16);
  // queried at its own sites, the spline surface returns them
  const Csv q = read_csv(path("q.csv"));
  ASSERT_EQ(q.header, (std::vector<std::string>{"x", "y", "z", "sx", "sy", "sz"}));
  ASSERT_EQ(q.rows.size(), 9u);
  for (const auto& row : q.rows)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(row[3 + c], row[c], 1e-12);
}

bool inside_diamond(double x, double y, double margin) {
  return std::abs(x - 0.5) + std::abs(y - 0.5) < 0.5 - margin;
}
double quadratic(double x, double y) {
  return 0.3 + 1.1 * x - 0.7 * y + 0.9 * x * x - 1.3 * x * y + 0.6 * y * y;
}

void expect_quadratic_on_grid(const Csv& grid, bool nan_outside, double tolerance = 1e-10) {
  std::size_t inside = 0, outside = 0;
  for (const auto& row : grid.rows) {
    const double x = row[0], y = row[1], s = row[2];
    if (inside_diamond(x, y, 1e-9)) {
      ++inside;
      EXPECT_NEAR(s, quadratic(x, y), tolerance) << "at " << x << ", " << y;
    } else if (!inside_diamond(x, y, -1e-9)) {
      ++outside;
      if (nan_outside)
        EXPECT_TRUE(std::isnan(s)) << "at " << x << ", " << y;
      else
        EXPECT_TRUE(std::isfinite(s)) << "at " << x << ", " << y;
    }
  }
  EXPECT_GT(inside, 100u);
  EXPECT_GT(outside, 100u);
}

TEST_F(DdtCli, QuadraticIsReproducedInsideAndNanOutside) {
  const std::string input = data("quadratic_diamond.csv");
  Ddt_result run = ddt({"fit", "--input", input, "--grid", "41", "--grid-out", path("grid.csv"),
                        "--triangles-out", path("dt.txt"), "--report", path("r.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  expect_quadratic_on_grid(read_csv(path("grid.csv")), true);

  // the same triangles given explicitly go through the 3D element on z = 0: same spline
  run = ddt({"fit", "--input", input, "--triangles", path("dt.txt"), "--grid", "41", "--grid-out",
             path("grid_given.csv"), "--report", path("r_given.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  expect_quadratic_on_grid(read_csv(path("grid_given.csv")), true);
  const auto delaunay = report(path("r.json")), given = report(path("r_given.json"));
  EXPECT_EQ(given.get<std::string>("triangulation"), "given");
  expect_relative(given.get<double>("energy"), delaunay.get<double>("energy"), 1e-12);
  // the analytic energy of the quadratic: (q_xx^2 + 2 q_xy^2 + q_yy^2) * area, area = 1/2
  expect_relative(delaunay.get<double>("energy"), (1.8 * 1.8 + 2 * 1.3 * 1.3 + 1.2 * 1.2) * 0.5,
                  1e-9);

  // as data on a surface (z = 0, fz = 0) the same triangles give the same spline again
  {
    const Csv planar = read_csv(input);
    std::ofstream out(path("surface.csv"));
    out.precision(17);
    out << "x,y,z,f,fx,fy,fz\n";
    for (const auto& r : planar.rows)
      out << r[0] << ',' << r[1] << ",0," << r[2] << ',' << r[3] << ',' << r[4] << ",0\n";
  }
  write_text(path("q3.csv"), "x,y,z\n0.5,0.25,0\n0.5,0.25,2\n");
  run =
      ddt({"fit", "--input", path("surface.csv"), "--triangles", path("dt.txt"), "--query",
           path("q3.csv"), "--query-out", path("q3_out.csv"), "--report", path("r_surface.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto surface = report(path("r_surface.json"));
  EXPECT_EQ(surface.get<std::string>("mode"), "surface");
  expect_relative(surface.get<double>("energy"), delaunay.get<double>("energy"), 1e-12);
  EXPECT_NEAR(surface.get<double>("query.max_distance"), 2.0, 1e-12);
  const Csv q3 = read_csv(path("q3_out.csv"));
  ASSERT_EQ(q3.header, (std::vector<std::string>{"x", "y", "z", "s"}));
  ASSERT_EQ(q3.rows.size(), 2u);
  // a point off the surface is evaluated at its closest point
  for (const auto& row : q3.rows)
    EXPECT_NEAR(row[3], quadratic(0.5, 0.25), 1e-10);

  run = ddt({"fit", "--input", input, "--extrapolation", "linear", "--grid", "41", "--grid-out",
             path("grid_linear.csv"), "--report", path("r_linear.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  expect_quadratic_on_grid(read_csv(path("grid_linear.csv")), false);
  EXPECT_EQ(report(path("r_linear.json")).get<int>("outside_queries"), 0);
}

/// Writes `input` without its gradient columns (x,y,f), or as data on the plane z = 0 (x,y,z,f).
void write_without_gradients(const std::string& input, const std::string& output, bool surface) {
  const Csv csv = read_csv(input);
  std::ofstream out(output);
  out.precision(17);
  out << (surface ? "x,y,z,f\n" : "x,y,f\n");
  for (const auto& r : csv.rows)
    out << r[csv.column("x")] << ',' << r[csv.column("y")] << (surface ? ",0," : ",")
        << r[csv.column("f")] << '\n';
}

TEST_F(DdtCli, LocalGradientsReproduceTheQuadratic) {
  const std::string input = data("quadratic_diamond.csv");
  write_without_gradients(input, path("xyf.csv"), false);
  // without gradient columns, --gradients given is an error that names the estimators
  Ddt_result run = ddt({"fit", "--input", path("xyf.csv"), "--gradients", "given"});
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find("--gradients local"), std::string::npos) << run.err;

  // Renka's local quadratic fits reproduce quadratics, hence the spline reproduces the data's
  run =
      ddt({"fit", "--input", path("xyf.csv"), "--gradients", "local", "--grid", "41", "--grid-out",
           path("grid.csv"), "--triangles-out", path("dt.txt"), "--report", path("r.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "");
  expect_quadratic_on_grid(read_csv(path("grid.csv")), true, 1e-9);
  const auto r = report(path("r.json"));
  EXPECT_EQ(r.get<std::string>("gradients"), "local");
  EXPECT_EQ(r.get<std::string>("gradient_status"), "ok");
  expect_stage_seconds(r, run, {"gradients"});
  expect_relative(r.get<double>("energy"), (1.8 * 1.8 + 2 * 1.3 * 1.3 + 1.2 * 1.2) * 0.5, 1e-9);

  // with gradient columns present the estimator wins, and the report says so
  run = ddt({"fit", "--input", input, "--gradients", "local", "--report", path("r_cols.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto with_columns = report(path("r_cols.json"));
  EXPECT_EQ(with_columns.get<std::string>("gradients"), "local");
  expect_relative(with_columns.get<double>("energy"), r.get<double>("energy"), 1e-12);
  // given gradients: no estimation status
  run = ddt({"fit", "--input", input, "--report", path("r_given.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(report(path("r_given.json")).get<std::string>("gradient_status"), "null");

  // the same triangles given with --triangles (the mesh path, which keeps a gradient a site for
  // the estimates): the same spline, so the same energy, also for ddt optimize
  for (const char* command : {"fit", "optimize"}) {
    run = ddt({command, "--input", path("xyf.csv"), "--gradients", "local", "--triangles",
               path("dt.txt"), "--report", path("r_mesh.json")});
    ASSERT_EQ(run.status, 0) << command << ": " << run.err;
    const auto mesh = report(path("r_mesh.json"));
    expect_relative(mesh.get<double>(std::string(command) == "fit" ? "energy" : "energy_before"),
                    r.get<double>("energy"), 1e-12);
  }

  // a given triangulation: local fits use nearest neighbours, not the triangles
  run =
      ddt({"fit", "--input", path("xyf.csv"), "--triangles", path("dt.txt"), "--gradients", "local",
           "--grid", "41", "--grid-out", path("grid_given.csv"), "--report", path("r_tri.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  expect_quadratic_on_grid(read_csv(path("grid_given.csv")), true, 1e-9);
  EXPECT_EQ(report(path("r_tri.json")).get<std::string>("gradients"), "local");
  // the global estimators need a Triangulation_2: the Delaunay triangulation only
  for (const char* mode : {"global-energy", "global-curvature"}) {
    SCOPED_TRACE(mode);
    run = ddt(
        {"fit", "--input", path("xyf.csv"), "--triangles", path("dt.txt"), "--gradients", mode});
    EXPECT_EQ(run.status, 2) << run.err;
    EXPECT_NE(run.err.find("needs the Delaunay triangulation (no --triangles)"), std::string::npos)
        << run.err;
  }

  // data on the plane z = 0 without gradients: tangent-plane fits (quadratic in the plane)
  write_without_gradients(input, path("xyzf.csv"), true);
  run = ddt(
      {"fit", "--input", path("xyzf.csv"), "--triangles", path("dt.txt"), "--gradients", "given"});
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find("--gradients tangent-plane"), std::string::npos) << run.err;
  // without --gradients they are estimated by default, and the same as asked for explicitly
  run = ddt({"fit", "--input", path("xyzf.csv"), "--triangles", path("dt.txt"), "--report",
             path("r_default.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("estimating the gradients (--gradients tangent-plane)"), std::string::npos)
      << run.err;
  run = ddt({"fit", "--input", path("xyzf.csv"), "--triangles", path("dt.txt"), "--gradients",
             "tangent-plane", "--report", path("r_surface.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto surface = report(path("r_surface.json"));
  EXPECT_EQ(surface.get<std::string>("mode"), "surface");
  EXPECT_EQ(surface.get<std::string>("gradients"), "tangent-plane");
  const std::string status = surface.get<std::string>("gradient_status");
  EXPECT_TRUE(status == "ok" || status == "stabilized") << status;
  expect_relative(surface.get<double>("energy"), r.get<double>("energy"), 1e-8);
  EXPECT_EQ(report(path("r_default.json")).get<std::string>("energy"),
            surface.get<std::string>("energy"));
}

TEST_F(DdtCli, GlobalEnergyGradientsDoNotRaiseTheEnergy) {
  const std::string input = data("quadratic_diamond.csv");
  Ddt_result run = ddt({"fit", "--input", input, "--report", path("given.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  run = ddt(
      {"fit", "--input", input, "--gradients", "global-energy", "--report", path("energy.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto given = report(path("given.json")), minimum = report(path("energy.json"));
  EXPECT_EQ(minimum.get<std::string>("gradients"), "global-energy");
  EXPECT_EQ(minimum.get<std::string>("gradient_status"), "ok");
  // the minimiser over all gradients: at most the energy of the exact gradients
  EXPECT_LE(minimum.get<double>("energy"), given.get<double>("energy") * (1 + 1e-12));
  EXPECT_GT(minimum.get<double>("energy"), 0);

  run = ddt({"fit", "--input", input, "--gradients", "global-curvature", "--report",
             path("curvature.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto curvature = report(path("curvature.json"));
  EXPECT_EQ(curvature.get<std::string>("gradients"), "global-curvature");
  EXPECT_EQ(curvature.get<std::string>("gradient_status"), "ok");
  EXPECT_GE(curvature.get<double>("energy"), minimum.get<double>("energy") * (1 - 1e-12));
}

// --sliver-circle-ratio 0 gives the plain minimum-energy gradients: the lowest energy over all
// gradients, so at most that of the given (exact) ones, and below the default weighted estimate's
// on Franke's nodes, whose hull has slivers. The report gives the ratio; misuse is a usage error.
TEST_F(DdtCli, SliverCircleRatioWeighsTheMinimumEnergyGradients) {
  const std::string input = data("franke_100.csv");
  write_without_gradients(input, path("xyf.csv"), false);
  auto fit = [&](const std::vector<std::string>& extra, const std::string& name) {
    std::vector<std::string> a{"fit",           "--input",  path("xyf.csv"),     "--gradients",
                               "global-energy", "--report", path(name + ".json")};
    a.insert(a.end(), extra.begin(), extra.end());
    const Ddt_result run = ddt(a);
    EXPECT_EQ(run.status, 0) << run.err;
    return report(path(name + ".json"));
  };
  const auto weighted = fit({}, "weighted"), plain = fit({"--sliver-circle-ratio", "0"}, "plain"),
             same = fit({"--sliver-circle-ratio", "0.01"}, "same");
  EXPECT_EQ(weighted.get<double>("sliver_circle_ratio"), 0.01);
  EXPECT_EQ(plain.get<double>("sliver_circle_ratio"), 0);
  EXPECT_EQ(same.get<std::string>("energy"), weighted.get<std::string>("energy"));
  EXPECT_LT(plain.get<double>("energy"), weighted.get<double>("energy"));
  Ddt_result run = ddt({"fit", "--input", input, "--report", path("given.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_LE(plain.get<double>("energy"),
            report(path("given.json")).get<double>("energy") * (1 + 1e-12));

  for (const char* bad : {"-0.1", "0.6", "nan", "ratio"}) {
    run = ddt({"fit", "--input", path("xyf.csv"), "--gradients", "global-energy",
               "--sliver-circle-ratio", bad});
    EXPECT_EQ(run.status, 2) << bad;
    EXPECT_NE(run.err.find("--sliver-circle-ratio needs a circle ratio in [0, 0.5]"),
              std::string::npos)
        << run.err;
  }
  run = ddt(
      {"fit", "--input", path("xyf.csv"), "--gradients", "local", "--sliver-circle-ratio", "0.1"});
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("--sliver-circle-ratio is for --gradients global-energy"),
            std::string::npos)
      << run.err;
}

TEST_F(DdtCli, QueriesOnPlanarData) {
  write_text(path("q.csv"), "y,x\n0.5,0.5\n0.25,0.5\n0.01,0.01\n");
  const Ddt_result run =
      ddt({"fit", "--input", data("quadratic_diamond.csv"), "--query", path("q.csv"), "--query-out",
           path("out.csv"), "--report", path("r.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const Csv out = read_csv(path("out.csv"));
  ASSERT_EQ(out.header, (std::vector<std::string>{"x", "y", "s"}));
  ASSERT_EQ(out.rows.size(), 3u);
  EXPECT_NEAR(out.rows[1][0], 0.5, 0);
  EXPECT_NEAR(out.rows[1][1], 0.25, 0);
  EXPECT_NEAR(out.rows[1][2], quadratic(0.5, 0.25), 1e-10);
  EXPECT_TRUE(std::isnan(out.rows[2][2]));
  EXPECT_EQ(report(path("r.json")).get<int>("outside_queries"), 1);
}

// The quadratic is reproduced with its gradient: sx, sy are its partial derivatives; outside the
// hull all three are nan. Also with coordinates and values scaled by 2^50 (the tool rescales
// internally by a power of two): the same digits times 2^50, and the same gradients.
TEST_F(DdtCli, QueryGradientsAreThoseOfTheReproducedQuadratic) {
  write_text(path("q.csv"), "x,y\n0.5,0.5\n0.5,0.25\n0.01,0.01\n");
  const Ddt_result run =
      ddt({"fit", "--input", data("quadratic_diamond.csv"), "--query", path("q.csv"), "--query-out",
           path("out.csv"), "--query-gradients", "--report", path("r.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const Csv out = read_csv(path("out.csv"));
  ASSERT_EQ(out.header, (std::vector<std::string>{"x", "y", "s", "sx", "sy"}));
  ASSERT_EQ(out.rows.size(), 3u);
  for (std::size_t i = 0; i < 2; ++i) {
    const double x = out.rows[i][0], y = out.rows[i][1];
    EXPECT_NEAR(out.rows[i][2], quadratic(x, y), 1e-10);
    EXPECT_NEAR(out.rows[i][3], 1.1 + 1.8 * x - 1.3 * y, 1e-9);
    EXPECT_NEAR(out.rows[i][4], -0.7 - 1.3 * x + 1.2 * y, 1e-9);
  }
  for (std::size_t c = 2; c < 5; ++c)
    EXPECT_TRUE(std::isnan(out.rows[2][c]));

  const Csv input = read_csv(data("quadratic_diamond.csv"));
  ASSERT_EQ(input.header, (std::vector<std::string>{"x", "y", "f", "fx", "fy"}));
  std::ostringstream scaled, queries;
  scaled << std::setprecision(17) << "x,y,f,fx,fy\n";
  for (const auto& row : input.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) // x, y, f scale by 2^50, fx, fy stay
      scaled << (c ? "," : "") << (c < 3 ? std::ldexp(row[c], 50) : row[c]);
    scaled << '\n';
  }
  write_text(path("scaled.csv"), scaled.str());
  queries << std::setprecision(17) << "x,y\n";
  for (std::size_t i = 0; i < 3; ++i)
    queries << std::ldexp(out.rows[i][0], 50) << ',' << std::ldexp(out.rows[i][1], 50) << '\n';
  write_text(path("q_scaled.csv"), queries.str());
  const Ddt_result big = ddt({"fit", "--input", path("scaled.csv"), "--query", path("q_scaled.csv"),
                              "--query-out", path("out_scaled.csv"), "--query-gradients"});
  ASSERT_EQ(big.status, 0) << big.err;
  const Csv out_scaled = read_csv(path("out_scaled.csv"));
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(out_scaled.rows[i][2], std::ldexp(out.rows[i][2], 50));
    EXPECT_EQ(out_scaled.rows[i][3], out.rows[i][3]);
    EXPECT_EQ(out_scaled.rows[i][4], out.rows[i][4]);
  }
  const Ddt_result surface = ddt({"fit", "--input", data("sharma_sha_ship.csv"), "--triangles",
                                  data("sharma_sha_ship_triangles.txt"), "--query", path("q.csv"),
                                  "--query-out", path("o.csv"), "--query-gradients"});
  EXPECT_EQ(surface.status, 2);
  EXPECT_NE(surface.err.find("--query-gradients needs planar data"), std::string::npos)
      << surface.err;
}

// A .xyz or .txt point file may leave the header out: x y z is a height field (the same fit as
// the CSV with the header x,y,z), x y z nx ny nz ignores the normals with a note, a query file
// x y; other column counts and headerless .csv files are refused.
TEST_F(DdtCli, HeaderlessPointFilesImplyTheirColumns) {
  const Csv franke = read_csv(data("franke_100.csv"));
  std::ostringstream xyz, csv, normals;
  xyz << std::setprecision(17);
  csv << std::setprecision(17) << "x,y,z\n";
  normals << std::setprecision(17);
  for (const auto& row : franke.rows) {
    xyz << row[0] << ' ' << row[1] << '\t' << row[2] << '\n';
    csv << row[0] << ',' << row[1] << ',' << row[2] << '\n';
    normals << row[0] << ' ' << row[1] << ' ' << row[2] << " 0 0 1\n";
  }
  write_text(path("cloud.xyz"), xyz.str());
  write_text(path("cloud.csv"), csv.str());
  write_text(path("normals.txt"), normals.str());
  write_text(path("q.xyz"), "0.5 0.5\n0.25 0.75\n");
  const Ddt_result headerless = ddt({"fit", "--input", path("cloud.xyz"), "--query", path("q.xyz"),
                                     "--query-out", path("q1.csv"), "--report", path("a.json")});
  ASSERT_EQ(headerless.status, 0) << headerless.err;
  const Ddt_result with_header = ddt({"fit", "--input", path("cloud.csv"), "--query", path("q.xyz"),
                                      "--query-out", path("q2.csv"), "--report", path("b.json")});
  ASSERT_EQ(with_header.status, 0) << with_header.err;
  EXPECT_EQ(report(path("a.json")).get<std::string>("value_column"), "z");
  EXPECT_EQ(report(path("a.json")).get<double>("energy"),
            report(path("b.json")).get<double>("energy"));
  EXPECT_EQ(read_csv(path("q1.csv")).rows, read_csv(path("q2.csv")).rows);
  const Ddt_result six = ddt({"fit", "--input", path("normals.txt"), "--report", path("c.json")});
  ASSERT_EQ(six.status, 0) << six.err;
  EXPECT_NE(six.err.find("ignoring columns 'nx', 'ny', 'nz'"), std::string::npos) << six.err;
  EXPECT_EQ(report(path("c.json")).get<double>("energy"),
            report(path("b.json")).get<double>("energy"));
  write_text(path("four.xyz"), "0 0 1 2\n1 0 1 2\n0 1 1 2\n");
  const Ddt_result four = ddt({"fit", "--input", path("four.xyz")});
  EXPECT_EQ(four.status, 2);
  EXPECT_NE(four.err.find("four.xyz:1: 4 numbers on the first line"), std::string::npos)
      << four.err;
  write_text(path("numbers.csv"), "0 0 1\n1 0 1\n0 1 1\n");
  const Ddt_result csv_numbers = ddt({"fit", "--input", path("numbers.csv")});
  EXPECT_EQ(csv_numbers.status, 2);
  EXPECT_NE(csv_numbers.err.find("missing header"), std::string::npos) << csv_numbers.err;
}

// --columns names the input's columns: it replaces a header with other names, or names those of
// a file without one (any extension); the fit is that of the original file.
TEST_F(DdtCli, ColumnsOptionNamesTheInputColumns) {
  const Csv franke = read_csv(data("franke_100.csv"));
  std::ostringstream renamed, bare;
  renamed << std::setprecision(17) << "lon;lat;height;dx;dy\n";
  bare << std::setprecision(17);
  for (const auto& row : franke.rows) {
    renamed << row[0] << ';' << row[1] << ';' << row[2] << ';' << row[3] << ';' << row[4] << '\n';
    bare << row[0] << ',' << row[1] << ',' << row[2] << ',' << row[3] << ',' << row[4] << '\n';
  }
  write_text(path("renamed.csv"), renamed.str());
  write_text(path("bare.dat"), bare.str());
  const Ddt_result original =
      ddt({"fit", "--input", data("franke_100.csv"), "--report", path("a.json")});
  ASSERT_EQ(original.status, 0) << original.err;
  for (const char* file : {"renamed.csv", "bare.dat"}) {
    const Ddt_result run =
        ddt({"fit", "--input", path(file), "--columns", "X,y,f,fx,fy", "--report", path("b.json")});
    ASSERT_EQ(run.status, 0) << file << ": " << run.err;
    EXPECT_EQ(report(path("b.json")).get<double>("energy"),
              report(path("a.json")).get<double>("energy"))
        << file;
    EXPECT_EQ(report(path("b.json")).get<int>("vertices"), 100) << file;
  }
  const Ddt_result count = ddt({"fit", "--input", path("bare.dat"), "--columns", "x,y,f"});
  EXPECT_EQ(count.status, 2);
  EXPECT_NE(count.err.find("--columns names 3 columns, but line 1 has 5 fields"), std::string::npos)
      << count.err;
  const Ddt_result twice = ddt({"fit", "--input", path("bare.dat"), "--columns", "x,y,f,x,fy"});
  EXPECT_EQ(twice.status, 2);
  EXPECT_NE(twice.err.find("appears twice in --columns"), std::string::npos) << twice.err;
}

// Given triangles take another code path (a mesh in z = 0 and the 3D element) than the Delaunay
// triangulation (the planar element): given the Delaunay triangles back, both give the same
// values and gradients at the queries, to round-off; off the triangles all three are nan.
TEST_F(DdtCli, QueryGradientsOnGivenTrianglesEqualThoseOnTheDelaunayTriangulation) {
  write_text(path("q.csv"), "x,y\n0.5,0.5\n0.21,0.33\n0.8,0.15\n5,5\n");
  const Ddt_result delaunay =
      ddt({"fit", "--input", data("franke_100.csv"), "--query", path("q.csv"), "--query-out",
           path("d.csv"), "--query-gradients", "--triangles-out", path("t.txt")});
  ASSERT_EQ(delaunay.status, 0) << delaunay.err;
  const Ddt_result given =
      ddt({"fit", "--input", data("franke_100.csv"), "--triangles", path("t.txt"), "--query",
           path("q.csv"), "--query-out", path("g.csv"), "--query-gradients"});
  ASSERT_EQ(given.status, 0) << given.err;
  const Csv d = read_csv(path("d.csv")), g = read_csv(path("g.csv"));
  ASSERT_EQ(g.header, (std::vector<std::string>{"x", "y", "s", "sx", "sy"}));
  ASSERT_EQ(g.rows.size(), 4u);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t c = 2; c < 5; ++c)
      EXPECT_NEAR(g.rows[i][c], d.rows[i][c], 1e-9 * (1 + std::abs(d.rows[i][c]))) << i << c;
  for (std::size_t c = 2; c < 5; ++c)
    EXPECT_TRUE(std::isnan(g.rows[3][c]) && std::isnan(d.rows[3][c]));
}

// ---------------------------------------------------------------------------------------------
// Malformed input: exit status 2 and a message naming the file and the line.

struct Bad_case {
  const char* name;
  const char* data;      // contents of bad.csv
  const char* triangles; // contents of tri.txt, or nullptr for Delaunay
  const char* expected;  // must appear in the message ("FILE" = the path of the file)
  const char* detail;    // another part of the message
};

const char* const square = "x,y,f,fx,fy\n0,0,1,0,0\n1,0,1,0,0\n0,1,1,0,0\n1,1,1,0,0\n";

const Bad_case bad_cases[] = {
    {"not a number", "x,y,f,fx,fy\n0,0,1,0,0\n1,0,1,0,0\nabc,1,1,0,0\n", nullptr, "bad.csv:4",
     "'abc' is not a decimal number"},
    {"nan", "x,y,f,fx,fy\n0,0,1,0,0\n1,0,nan,0,0\n0,1,1,0,0\n", nullptr, "bad.csv:3", "'nan'"},
    {"inf", "x,y,f,fx,fy\n0,0,1,0,0\n1,0,1,0,0\n0,1,1,-inf,0\n", nullptr, "bad.csv:4", "'-inf'"},
    {"column count", "x,y,f,fx,fy\n0,0,1,0,0\n1,0,1,0\n0,1,1,0,0\n", nullptr, "bad.csv:3",
     "expected 5"},
    {"missing header", "0,0,1,0,0\n1,0,1,0,0\n0,1,1,0,0\n", nullptr, "bad.csv:1", "header"},
    {"too few sites", "x,y,f,fx,fy\n0,0,1,0,0\n1,0,1,0,0\n", nullptr, "bad.csv:3",
     "at least 3 sites"},
    {"collinear", "x,y,f,fx,fy\n0,0,1,0,0\n1,1,1,0,0\n3,3,1,0,0\n", nullptr, "bad.csv:2",
     "collinear"},
    {"duplicate", "x,y,f,fx,fy\n0,0,1,0,0\n1,0,1,0,0\n0,1,1,0,0\n1,0,2,0,0\n", nullptr, "bad.csv:5",
     "line 3"},
    {"surface without triangles", "x,y,z,f,fx,fy,fz\n0,0,0,1,0,0,0\n1,0,0,1,0,0,0\n0,1,0,1,0,0,0\n",
     nullptr, "bad.csv:1", "surface data needs --triangles FILE"},
    {"index out of range", square, "0 1 3\n0 3 7\n", "tri.txt:2", "out of range"},
    {"not an index", square, "0 1 3\n0 3 x\n", "tri.txt:2", "'x'"},
    {"two indices", square, "0 1 3\n0 3\n", "tri.txt:2", "expected 3"},
    {"repeated vertex", square, "0 1 3\n0 3 3\n", "tri.txt:2", "repeats a vertex"},
    {"degenerate", "x,y,f,fx,fy\n0,0,1,0,0\n1,0,1,0,0\n2,0,1,0,0\n0,1,1,0,0\n", "0 2 3\n0 1 2\n",
     "tri.txt:2", "collinear"},
    {"inconsistent orientation", square, "0 1 3\n0 1 2\n", "tri.txt:2", "orientation"},
    {"non-manifold edge",
     "x,y,f,fx,fy\n0,0,1,0,0\n1,0,1,0,0\n0,1,1,0,0\n0,-1,1,0,0\n0.5,-2,1,0,0\n",
     "0 1 2\n1 0 3\n1 0 4\n", "tri.txt:3", "non-manifold"},
    {"non-manifold vertex",
     "x,y,f,fx,fy\n0,0,1,0,0\n1,0,1,0,0\n0,1,1,0,0\n-1,0,1,0,0\n0,-1,1,0,0\n", "0 1 2\n0 3 4\n",
     "tri.txt:2", "non-manifold"},
    // consistent as a mesh, but the second triangle lies on the same side of edge 1-2 as the first
    {"folded", "x,y,f,fx,fy\n0,0,1,0,0\n1,0,1,0,0\n0,1,1,0,0\n0.2,0.2,1,0,0\n", "0 1 2\n2 1 3\n",
     "tri.txt:2", "fold"},
    {"reversed duplicate", square, "0 1 2\n2 1 0\n", "tri.txt:2", "repeats the triangle"},
    {"overlap",
     "x,y,f,fx,fy\n0,0,1,0,0\n2,0,1,0,0\n0,2,1,0,0\n0.5,0.5,1,0,0\n3,0.5,1,0,0\n0.5,3,1,0,0\n",
     "0 1 2\n3 4 5\n", "tri.txt:2", "overlaps the triangle on line 1"},
    {"unused row", square, "0 1 2\n", "bad.csv:5", "no triangle"},
    {"no triangles", square, "# nothing\n", "tri.txt", "no triangles"},
};

TEST_F(DdtCli, MalformedFilesGiveExitStatus2AndFileLine) {
  for (const Bad_case& c : bad_cases) {
    SCOPED_TRACE(c.name);
    write_text(path("bad.csv"), c.data);
    std::vector<std::string> args = {"fit", "--input", path("bad.csv")};
    if (c.triangles) {
      write_text(path("tri.txt"), c.triangles);
      args.insert(args.end(), {"--triangles", path("tri.txt")});
    }
    const Ddt_result run = ddt(args);
    EXPECT_EQ(run.status, 2) << run.err;
    EXPECT_NE(run.err.find(c.expected), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(c.detail), std::string::npos) << run.err;
    EXPECT_EQ(run.err.compare(0, 7, "error: "), 0) << run.err;
  }
}

TEST_F(DdtCli, AcceptsWindowsLineEndingsAndByteOrderMark) {
  write_text(path("bom.csv"), "\xEF\xBB\xBFx,y,f,fx,fy\r\n0,0,1,0,0\r\n1,0,1,0,0\r\n"
                              "0,1,1,0,0\r\n\r\n1,1,1,0,0\r\n");
  const Ddt_result run = ddt({"fit", "--input", path("bom.csv"), "--report", path("r.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(report(path("r.json")).get<int>("vertices"), 4);
}

TEST_F(DdtCli, BadUsageGivesExitStatus2) {
  write_text(path("ok.csv"), square);
  const std::string ok = path("ok.csv");
  write_text(path("tri.txt"), "0 1 3\n0 3 2\n");
  const struct {
    std::vector<std::string> args;
    const char* expected;
  } cases[] = {
      {{"fit", "--input", ok, "--bogus"}, "--bogus"},
      {{"fit", "--input"}, "--input needs a value"},
      {{"fit"}, "--input"},
      {{"fit", "--input", path("missing.csv")}, "missing.csv"},
      {{"fit", "--input", ok, "--triangles", path("missing.txt")}, "missing.txt"},
      {{"fit", "--input", ok, "--extrapolation", "linear", "--triangles", path("tri.txt")},
       "linear extrapolation needs the Delaunay triangulation"},
      {{"fit", "--input", ok, "--extrapolation", "cubic"}, "cubic"},
      {{"fit", "--input", ok, "--gradients", "estimated"},
       "unknown value 'estimated' for --gradients: expected given, local"},
      {{"fit", "--input", ok, "--gradients", "tangent-plane"}, "for data on a surface"},
      {{"fit", "--input", data("sharma_sha_plate_xyz.csv"), "--triangles",
        data("sharma_sha_plate_triangles.txt"), "--gradients", "local"},
       "does not apply to x,y,z data"},
      {{"fit", "--input", ok, "--grid", "ten", "--grid-out", path("g.csv")}, "--grid"},
      {{"fit", "--input", ok, "--grid", "10"}, "--grid-out"},
      {{"fit", "--input", ok, "--mesh-out", path("m.stla")}, ".off, .ply, .obj, .stl or .vtk"},
      {{"fit", "--input", ok, "--input", ok}, "twice"},
      {{"fit", "--input=", "--report", path("r.json")}, "option --input needs a value"},
      {{"fit", "--input", "", "--report", path("r.json")}, "option --input needs a value"},
      {{"fit", "--input", "--quiet"}, "option --input needs a value"},
      {{"fit", "--input", ok, "--quiet=yes"}, "option '--quiet' takes no value"},
      {{"fit", "--input", ok, "--quiet", "--quiet"}, "option --quiet is given twice"},
      {{"fit", "--inp", ok}, "unknown option '--inp'"}, // never abbreviated
      {{"fit", "--Input", ok}, "unknown option '--Input'"},
      {{"fit", "-i", ok}, "unexpected argument '-i'"},
      {{"fit", "--input", ok, "--", "x"}, "unexpected argument '--'"},
      {{"fit", "--input", ok, "stray"}, "unexpected argument 'stray'"},
      {{"optimize", "--input", ok, "--criterion", "abm"},
       "unknown value 'abm' for --criterion: expected energy, delaunay, abn, jnd, dlp, sco, "
       "mean-curvature, gaussian-curvature"},
      {{"fit", "--input", dir_.string()}, "Is a directory"},
      {{"fit", "--input", ok, "--mesh-out", path("no/such/dir/m.off")}, "cannot write"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.expected);
    const Ddt_result run = ddt(c.args);
    EXPECT_EQ(run.status, 2) << run.err;
    EXPECT_NE(run.err.find(c.expected), std::string::npos) << run.err;
  }
}

// ---------------------------------------------------------------------------------------------
// ddt optimize (and ddt fit --triangulation ddt): data-dependent triangulations.

typedef std::array<std::size_t, 3> Triangle;

std::vector<Triangle> read_triangles(const std::string& file) {
  std::vector<Triangle> triangles;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#')
      continue;
    std::stringstream s(line);
    Triangle t;
    s >> t[0] >> t[1] >> t[2];
    EXPECT_TRUE(bool(s)) << line;
    triangles.push_back(t);
  }
  return triangles;
}

/// The triangles as a set, each rotated to start at its smallest index (orientation kept).
std::set<Triangle> canonical(const std::vector<Triangle>& triangles) {
  std::set<Triangle> out;
  for (Triangle t : triangles) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    out.insert(t);
  }
  return out;
}

/// Checks that `triangles` is a counter-clockwise triangulation of the convex hull of the planar
/// sites of `file` using every row: compared with the library's Delaunay triangulation by the
/// count 2n - h - 2, by the area, and by the edges (each interior edge in two triangles with
/// opposite directions, h boundary edges).
void expect_triangulation_of_the_hull(const std::string& file,
                                      const std::vector<Triangle>& triangles) {
  const Csv csv = read_csv(file);
  std::vector<K::Point_2> points;
  for (const auto& r : csv.rows)
    points.emplace_back(r[csv.column("x")], r[csv.column("y")]);
  const std::size_t n = points.size();
  const Delaunay dt(points.begin(), points.end());
  const std::size_t h = hull_size(file);
  EXPECT_EQ(triangles.size(), 2 * n - h - 2);
  double hull_area = 0, area = 0;
  for (auto f : dt.finite_face_handles())
    hull_area += CGAL::area(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
  std::vector<bool> used(n, false);
  std::map<std::pair<std::size_t, std::size_t>, int> directed;
  for (const Triangle& t : triangles) {
    ASSERT_TRUE(t[0] < n && t[1] < n && t[2] < n);
    EXPECT_EQ(CGAL::orientation(points[t[0]], points[t[1]], points[t[2]]), CGAL::LEFT_TURN)
        << t[0] << " " << t[1] << " " << t[2];
    area += CGAL::area(points[t[0]], points[t[1]], points[t[2]]);
    for (int k = 0; k < 3; ++k) {
      used[t[k]] = true;
      const std::pair<std::size_t, std::size_t> edge(t[k], t[(k + 1) % 3]);
      EXPECT_EQ(++directed[edge], 1) << "edge used twice in one direction";
    }
  }
  std::size_t boundary = 0;
  for (const auto& e : directed)
    boundary += directed.count({e.first.second, e.first.first}) == 0;
  EXPECT_EQ(boundary, h);
  EXPECT_EQ(std::count(used.begin(), used.end(), true), static_cast<std::ptrdiff_t>(n));
  expect_relative(area, hull_area, 1e-12);
}

TEST_F(DdtCli, OptimizeLowersTheEnergyOfFranke100) {
  const std::string input = data("franke_100.csv");
  Ddt_result run = ddt({"optimize", "--input", input, "--triangles-out", path("ddt.txt"),
                        "--report", path("ddt.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = report(path("ddt.json"));
  EXPECT_EQ(r.get<std::string>("command"), "optimize");
  EXPECT_EQ(r.get<std::string>("triangulation"), "ddt");
  EXPECT_EQ(r.get<std::string>("initial_triangulation"), "delaunay");
  EXPECT_EQ(r.get<std::string>("criterion"), "energy");
  EXPECT_EQ(r.get<std::string>("gradients"), "given");
  const double before = r.get<double>("energy_before"), after = r.get<double>("energy_after");
  EXPECT_LT(after, before);
  EXPECT_GT(r.get<int>("swaps"), 0);
  EXPECT_EQ(r.get<int>("passes"), 1); // the priority queue
  // the counts and the triangles of the library's own run on the same data
  const auto [library, library_triangles] = library_energy_optimization(input);
  EXPECT_EQ(r.get<std::size_t>("swaps"), library.number_of_swaps);
  EXPECT_EQ(r.get<std::size_t>("evaluations"), library.number_of_evaluations);
  EXPECT_EQ(r.get<std::size_t>("filter_failures"), library.number_of_filter_failures);
  EXPECT_EQ(r.get<std::size_t>("invalid_candidates"), library.number_of_invalid_candidates);
  EXPECT_EQ(canonical(read_triangles(path("ddt.txt"))), canonical(library_triangles));
  EXPECT_EQ(r.get<double>("energy"), after);
  expect_relative(r.get<double>("min_angle_deg_after"),
                  smallest_angle_degrees(input, read_triangles(path("ddt.txt"))), 1e-12);
  EXPECT_EQ(r.get<double>("min_angle_deg"), r.get<double>("min_angle_deg_after"));
  expect_stage_seconds(r, run, {"triangulation", "gradients", "optimization"});
  ASSERT_EQ(r.get_child("rounds").size(), 1u);
  EXPECT_EQ(r.get_child("rounds").front().second.get<int>("swaps"), r.get<int>("swaps"));

  // energy_before: the library's spline on the Delaunay triangulation
  expect_relative(before, library_energy_planar_delaunay(input), 1e-9);
  // energy_after: the same triangles fitted as a given triangulation (the 3D element on z = 0)
  run = ddt(
      {"fit", "--input", input, "--triangles", path("ddt.txt"), "--report", path("given.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  expect_relative(report(path("given.json")).get<double>("energy"), after, 1e-9);

  const std::vector<Triangle> triangles = read_triangles(path("ddt.txt"));
  EXPECT_EQ(r.get<std::size_t>("triangles"), triangles.size());
  expect_triangulation_of_the_hull(input, triangles);

  // the energy criterion never raises the energy of the problems of Sharma and Sha (2006) either
  run = ddt({"optimize", "--input", data("sharma_sha_plate.csv"), "--report", path("plate.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto plate = report(path("plate.json"));
  // both diagonals reproduce the bilinear saddle: an exact tie, which never swaps
  EXPECT_EQ(plate.get<int>("swaps"), 0);
  expect_relative(plate.get<double>("energy_after"), 8.0, 1e-12);
}

// The same samples written the ways people write them: one canonical x,y,f file, then a height
// field x,y,z with semicolons, upper-case names and an extra column, tabs, and blanks with a value
// column of another name. Every spelling must give the canonical run's triangles and energy.
TEST_F(DdtCli, HeightFieldsSeparatorsCaseAndExtraColumnsReadAsTheCanonicalFile) {
  const Csv_planar_data franke = read_planar_data(data("franke_100.csv"));
  auto write = [&](const std::string& name, const std::string& header, char separator,
                   bool extra_column) {
    std::ostringstream out;
    out << std::setprecision(17) << header << '\n';
    for (std::size_t i = 0; i < franke.values.size(); ++i) {
      out << franke.points[i].first.x() << separator << franke.points[i].first.y() << separator
          << franke.values[i];
      if (extra_column)
        out << separator << 1000 + i;
      out << '\n';
    }
    write_text(path(name), out.str());
  };
  write("canonical.csv", "x,y,f", ',', false);
  write("semicolons.csv", "X;Y;Z;Id", ';', true);
  write("tabs.tsv", "x\ty\tz", '\t', false);
  write("blanks.txt", "x y elevation", ' ', false);
  const struct {
    const char* file;
    std::vector<std::string> more;
    const char* value_column;
    const char* note; // on standard error, or nullptr
  } spellings[] = {
      {"canonical.csv", {"--gradients", "global-curvature"}, "f", nullptr},
      {"semicolons.csv", {}, "z", "ignoring column 'id' (reading x,y,z)"},
      {"tabs.tsv", {}, "z", "estimating the gradients (--gradients global-curvature)"},
      {"blanks.txt", {"--value-column", "Elevation"}, "elevation", nullptr},
  };
  for (const auto& spelling : spellings) {
    SCOPED_TRACE(spelling.file);
    std::vector<std::string> args = {"optimize",        "--input",     path(spelling.file),
                                     "--triangles-out", path("t.txt"), "--report",
                                     path("r.json")};
    args.insert(args.end(), spelling.more.begin(), spelling.more.end());
    const Ddt_result run = ddt(args);
    ASSERT_EQ(run.status, 0) << run.err;
    if (spelling.note) {
      EXPECT_NE(run.err.find(spelling.note), std::string::npos) << run.err;
    }
    const auto r = report(path("r.json"));
    EXPECT_EQ(r.get<std::string>("mode"), "planar");
    EXPECT_EQ(r.get<std::string>("value_column"), spelling.value_column);
    EXPECT_EQ(r.get<std::string>("gradients"), "global-curvature");
    const std::string triangles = read_text(path("t.txt"));
    if (&spelling == &spellings[0]) {
      write_text(path("canonical_triangles.txt"), triangles);
      write_text(path("canonical_energy.txt"), r.get<std::string>("energy"));
      EXPECT_GT(r.get<std::size_t>("swaps"), 0u);
    } else {
      EXPECT_EQ(triangles, read_text(path("canonical_triangles.txt")));
      EXPECT_EQ(r.get<std::string>("energy"), read_text(path("canonical_energy.txt")));
    }
  }
  // what stays an error
  const struct {
    std::vector<std::string> args;
    const char* expected;
  } errors[] = {
      {{"fit", "--input", path("blanks.txt"), "--value-column", "x"}, "names a coordinate"},
      {{"fit", "--input", path("blanks.txt"), "--value-column", "height"}, "no column 'height'"},
      {{"fit", "--input", path("canonical.csv"), "--gradients", "given"}, "no gradient columns"},
      {{"fit", "--input", path("blanks.txt")}, "no column 'f'"},
  };
  for (const auto& e : errors) {
    const Ddt_result run = ddt(e.args);
    EXPECT_EQ(run.status, 2) << e.expected;
    EXPECT_NE(run.err.find(e.expected), std::string::npos) << run.err;
  }
}

TEST_F(DdtCli, OptimizeIsDeterministicAndFitTriangulationDdtIsTheSame) {
  const std::string input = data("franke_100.csv");
  for (const char* name : {"a.txt", "b.txt"}) {
    const Ddt_result run = ddt(
        {"optimize", "--input", input, "--triangles-out", path(name), "--report", path("r.json")});
    ASSERT_EQ(run.status, 0) << run.err;
  }
  const std::string a = read_text(path("a.txt"));
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, read_text(path("b.txt")));
  Ddt_result run = ddt({"fit", "--triangulation", "ddt", "--input", input, "--triangles-out",
                        path("c.txt"), "--report", path("c.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(a, read_text(path("c.txt")));
  EXPECT_EQ(report(path("c.json")).get<std::string>("command"), "fit");
  EXPECT_EQ(report(path("c.json")).get<std::string>("triangulation"), "ddt");
  // sweeps reach a local optimum too (not necessarily the same one)
  run = ddt({"optimize", "--input", input, "--flip-order", "sweep", "--triangles-out",
             path("s.txt"), "--report", path("s.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto sweep = report(path("s.json"));
  EXPECT_EQ(sweep.get<std::string>("flip_order"), "sweep");
  EXPECT_GE(sweep.get<int>("passes"), 2); // the last sweep swaps nothing
  EXPECT_LT(sweep.get<double>("energy_after"), sweep.get<double>("energy_before"));
  expect_triangulation_of_the_hull(input, read_triangles(path("s.txt")));
  // a swap limit is honoured and reported
  run = ddt({"optimize", "--input", input, "--max-swaps", "3", "--report", path("m.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto limited = report(path("m.json"));
  EXPECT_EQ(limited.get<int>("swaps"), 3);
  EXPECT_EQ(limited.get<std::string>("stopped_early"), "true");
  EXPECT_LT(limited.get<double>("energy_after"), limited.get<double>("energy_before"));
}

TEST_F(DdtCli, DelaunayCriterionKeepsDelaunayAndRestoresItFromTheOptimum) {
  const std::string input = data("franke_100.csv");
  Ddt_result run = ddt({"fit", "--input", input, "--triangles-out", path("delaunay.txt"),
                        "--report", path("fit.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  run = ddt({"optimize", "--input", input, "--criterion", "delaunay", "--triangles-out",
             path("same.txt"), "--report", path("same.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto same = report(path("same.json"));
  EXPECT_EQ(same.get<std::string>("criterion"), "delaunay");
  EXPECT_EQ(same.get<int>("swaps"), 0);
  EXPECT_EQ(same.get<double>("energy_after"), same.get<double>("energy_before"));
  const std::set<Triangle> delaunay = canonical(read_triangles(path("delaunay.txt")));
  EXPECT_EQ(canonical(read_triangles(path("same.txt"))), delaunay);

  // from the energy optimum, given as --triangles, the Delaunay criterion swaps back
  run = ddt({"optimize", "--input", input, "--triangles-out", path("ddt.txt"), "--report",
             path("ddt.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const int energy_swaps = report(path("ddt.json")).get<int>("swaps");
  ASSERT_GT(energy_swaps, 0);
  run = ddt({"optimize", "--input", input, "--triangles", path("ddt.txt"), "--criterion",
             "delaunay", "--triangles-out", path("back.txt"), "--report", path("back.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto back = report(path("back.json"));
  EXPECT_EQ(back.get<std::string>("initial_triangulation"), "given");
  EXPECT_GT(back.get<int>("swaps"), 0);
  EXPECT_EQ(canonical(read_triangles(path("back.txt"))), delaunay);
  // The energy criterion's energy_after comes from the certified decreases of its swaps (no
  // second pass); the Delaunay criterion's is computed again. Both agree with a full pass on the
  // same triangles (energy_before of the next run).
  EXPECT_TRUE(report(path("ddt.json"))
                  .get_child("rounds")
                  .front()
                  .second.get<bool>("energy_after_from_decreases"));
  EXPECT_FALSE(back.get_child("rounds").front().second.get<bool>("energy_after_from_decreases"));
  expect_relative(back.get<double>("energy_before"),
                  report(path("ddt.json")).get<double>("energy_after"), 1e-9);
  expect_relative(back.get<double>("energy_after"), report(path("fit.json")).get<double>("energy"),
                  1e-9);
}

TEST_F(DdtCli, OtherPlanarCriteriaRun) {
  const std::string input = data("franke_100.csv");
  // every cost once, every aggregation at least once (the library tests the combinations)
  const std::pair<const char*, const char*> cases[] = {
      {"abn", "l1"}, {"jnd", "l2"}, {"dlp", "minimax"}, {"sco", "l1"}};
  for (const auto& [criterion, aggregation] : cases) {
    SCOPED_TRACE(std::string(criterion) + " " + aggregation);
    const Ddt_result run =
        ddt({"optimize", "--input", input, "--criterion", criterion, "--aggregation", aggregation,
             "--triangles-out", path("t.txt"), "--report", path("r.json")});
    ASSERT_EQ(run.status, 0) << run.err;
    const auto r = report(path("r.json"));
    EXPECT_EQ(r.get<std::string>("criterion"), criterion);
    EXPECT_EQ(r.get<std::string>("aggregation"), aggregation);
    EXPECT_GT(r.get<int>("swaps"), 0); // Delaunay is not optimal for these costs here
    expect_triangulation_of_the_hull(input, read_triangles(path("t.txt")));
  }
  // the default aggregation is l1
  const Ddt_result run =
      ddt({"optimize", "--input", input, "--criterion", "sco", "--report", path("d.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(report(path("d.json")).get<std::string>("aggregation"), "l1");
}

// Minimum-curvature gradients re-estimated on Renka and Brown's set 1 raise the energy after the
// first round: the run keeps the round of lowest energy, and ends where a run stopped after that
// round ends.
TEST_F(DdtCli, ReestimationKeepsTheRoundOfLowestEnergy) {
  const std::string input = data("franke_100.csv");
  write_without_gradients(input, path("xyf.csv"), false);
  auto run = [&](int rounds, const std::string& name) {
    const Ddt_result r =
        ddt({"optimize", "--input", path("xyf.csv"), "--gradients", "global-curvature",
             "--reestimate", std::to_string(rounds), "--triangles-out", path(name + ".txt"),
             "--report", path(name + ".json")});
    EXPECT_EQ(r.status, 0) << r.err;
    return report(path(name + ".json"));
  };
  const auto r = run(4, "four");
  std::vector<double> after;
  for (const auto& item : r.get_child("rounds"))
    after.push_back(item.second.get<double>("energy_after"));
  ASSERT_GE(after.size(), 2u);
  const std::size_t lowest = std::min_element(after.begin(), after.end()) - after.begin();
  ASSERT_GT(*std::max_element(after.begin(), after.end()), after[lowest])
      << "the data no longer make a round worse than another";
  EXPECT_EQ(r.get<std::size_t>("kept_round"), lowest + 1);
  EXPECT_EQ(r.get<double>("energy_after"), after[lowest]);
  EXPECT_LE(r.get<double>("energy_after"), r.get<double>("energy_before"));
  // the spline written is the kept one: its energy, computed again by the output stage, and its
  // triangles are those of a run that stops after the kept round
  EXPECT_EQ(r.get<double>("energy"), after[lowest]);
  const auto shorter = run(int(lowest) + 1, "shorter");
  EXPECT_EQ(shorter.get<double>("energy"), r.get<double>("energy"));
  EXPECT_EQ(read_text(path("shorter.txt")), read_text(path("four.txt")));
}

TEST_F(DdtCli, ReestimatedGlobalEnergyGradientsNeverRaiseTheEnergy) {
  const std::string input = data("franke_100.csv");
  write_without_gradients(input, path("xyf.csv"), false);
  const Ddt_result run = ddt({"optimize", "--input", path("xyf.csv"), "--gradients",
                              "global-energy", "--reestimate", "6", "--report", path("r.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = report(path("r.json"));
  EXPECT_EQ(r.get<std::string>("gradients"), "global-energy");
  EXPECT_EQ(r.get<int>("reestimate"), 6);
  std::vector<boost::property_tree::ptree> rounds;
  for (const auto& item : r.get_child("rounds"))
    rounds.push_back(item.second);
  ASSERT_GE(rounds.size(), 2u);
  ASSERT_LE(rounds.size(), 6u);
  EXPECT_TRUE(rounds.size() == 6 || rounds.back().get<int>("swaps") == 0);
  EXPECT_EQ(rounds.front().get<double>("energy_before"), r.get<double>("energy_before"));
  // the gradients minimise an energy with slivers weighted down, not the reported one, so a round
  // can start above where the last one ended: the run keeps the lowest
  int swaps = 0;
  std::vector<double> after;
  for (std::size_t k = 0; k < rounds.size(); ++k) {
    swaps += rounds[k].get<int>("swaps");
    after.push_back(rounds[k].get<double>("energy_after"));
    EXPECT_LE(rounds[k].get<double>("energy_after"), rounds[k].get<double>("energy_before"));
  }
  const std::size_t lowest = std::min_element(after.begin(), after.end()) - after.begin();
  EXPECT_EQ(r.get<std::size_t>("kept_round"), lowest + 1);
  EXPECT_EQ(r.get<double>("energy_after"), after[lowest]);
  EXPECT_EQ(r.get<double>("energy"), r.get<double>("energy_after"));
  EXPECT_EQ(swaps, r.get<int>("swaps"));
  EXPECT_LT(r.get<double>("energy_after"), r.get<double>("energy_before"));
}

TEST_F(DdtCli, OptimizeShipMesh) {
  const std::string input = data("sharma_sha_ship.csv");
  const std::string triangles = data("sharma_sha_ship_triangles.txt");
  Ddt_result run = ddt({"optimize", "--input", input, "--triangles", triangles, "--triangles-out",
                        path("ship.txt"), "--mesh-out", path("ship.off"), "--subdivisions", "2",
                        "--report", path("ship.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = report(path("ship.json"));
  EXPECT_EQ(r.get<std::string>("mode"), "parametric");
  EXPECT_EQ(r.get<std::string>("initial_triangulation"), "given");
  EXPECT_EQ(r.get<std::string>("gradients"), "vertex-normal projectors");
  EXPECT_GT(r.get<int>("swaps"), 0);
  EXPECT_LT(r.get<double>("energy_after"), r.get<double>("energy_before"));
  expect_relative(r.get<double>("energy_before"), library_energy_parametric(input, triangles),
                  1e-9);
  const std::vector<Triangle> out = read_triangles(path("ship.txt"));
  ASSERT_EQ(out.size(), 7u);
  std::set<std::size_t> rows;
  for (const Triangle& t : out)
    rows.insert(t.begin(), t.end());
  EXPECT_EQ(rows.size(), 9u);
  EXPECT_EQ(r.get<int>("mesh_out.triangles"), 7 * 4);

  // re-estimated normals: the last round made no swap, so its triangles are the written ones and
  // its energy is the library's on them with their own normals; the run keeps the round of lowest
  // energy (an earlier one may be lower with the normals of the mesh before it)
  run = ddt({"optimize", "--input", input, "--triangles", triangles, "--reestimate", "4",
             "--triangles-out", path("ship4.txt"), "--report", path("ship4.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r4 = report(path("ship4.json"));
  std::vector<double> after;
  for (const auto& item : r4.get_child("rounds"))
    after.push_back(item.second.get<double>("energy_after"));
  ASSERT_GE(after.size(), 2u);
  EXPECT_EQ(r4.get_child("rounds").back().second.get<int>("swaps"), 0);
  expect_relative(after.back(), library_energy_parametric(input, path("ship4.txt")), 1e-9);
  EXPECT_EQ(r4.get<double>("energy_after"), *std::min_element(after.begin(), after.end()));
  EXPECT_EQ(r4.get<double>("energy_after"), after.at(r4.get<std::size_t>("kept_round") - 1));

  // a sharp-feature limit leaves fewer edges swappable
  run = ddt({"optimize", "--input", input, "--triangles", triangles, "--maximum-normal-angle", "10",
             "--report", path("sharp.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto sharp = report(path("sharp.json"));
  EXPECT_EQ(sharp.get<double>("maximum_normal_angle_deg"), 10.0);
  EXPECT_LT(sharp.get<int>("swaps"), r.get<int>("swaps"));
  EXPECT_GT(sharp.get<int>("invalid_candidates"), r.get<int>("invalid_candidates"));

  for (const char* criterion : {"mean-curvature", "gaussian-curvature"}) {
    SCOPED_TRACE(criterion);
    run = ddt({"optimize", "--input", input, "--triangles", triangles, "--criterion", criterion,
               "--triangles-out", path("c.txt"), "--report", path("c.json")});
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(report(path("c.json")).get<std::string>("criterion"), criterion);
    EXPECT_EQ(read_triangles(path("c.txt")).size(), 7u);
  }
}

TEST_F(DdtCli, OptimizeBadInputGivesExitStatus2) {
  const std::string franke = data("franke_100.csv");
  const std::string ship = data("sharma_sha_ship.csv");
  const std::string ship_triangles = data("sharma_sha_ship_triangles.txt");
  write_text(path("dup.csv"), "x,y,f,fx,fy\n0,0,1,0,0\n1,0,1,0,0\n0,1,1,0,0\n1,0,2,0,0\n");
  write_text(path("line.csv"), "x,y,f,fx,fy\n0,0,1,0,0\n1,1,1,0,0\n3,3,1,0,0\n");
  // an L-shaped domain: its triangles do not cover the convex hull
  write_text(path("l.csv"), "x,y,f,fx,fy\n0,0,0,0,0\n2,0,1,0,0\n2,1,0,0,0\n1,1,1,0,0\n1,2,0,0,0\n"
                            "0,2,1,0,0\n");
  write_text(path("l.txt"), "0 1 2\n0 2 3\n0 3 5\n3 4 5\n");
  const struct {
    std::vector<std::string> args;
    const char* expected;
  } cases[] = {
      {{"optimize", "--input", franke, "--criterion", "smoothest"},
       "unknown value 'smoothest' for --criterion: expected energy, delaunay"},
      {{"optimize", "--input", franke, "--maximum-normal-angle", "30"},
       "--maximum-normal-angle is for data on a surface"},
      {{"optimize", "--input", ship, "--triangles", ship_triangles, "--maximum-normal-angle",
        "200"},
       "(0, 180]"},
      {{"optimize", "--input", path("dup.csv")}, "exact duplicate"},
      {{"optimize", "--input", path("line.csv")}, "collinear"},
      {{"optimize", "--input", franke, "--criterion", "mean-curvature"},
       "--criterion mean-curvature is for data on a surface"},
      {{"optimize", "--input", ship, "--triangles", ship_triangles, "--criterion", "delaunay"},
       "--criterion delaunay is for planar data"},
      {{"optimize", "--input", ship, "--triangles", ship_triangles, "--criterion", "abn"},
       "--criterion abn is for planar data"},
      {{"optimize", "--input", franke, "--aggregation", "l2"}, "--aggregation is for the Dyn"},
      {{"optimize", "--input", franke, "--criterion", "sco", "--aggregation", "l3"}, "'l3'"},
      {{"optimize", "--input", franke, "--flip-order", "random"}, "expected priority, sweep"},
      {{"optimize", "--input", franke, "--max-swaps", "0"}, "--max-swaps"},
      {{"optimize", "--input", franke, "--reestimate", "3"}, "needs estimated gradients"},
      {{"optimize", "--input", franke, "--reestimate", "0", "--gradients", "local"},
       "--reestimate"},
      {{"optimize", "--input", franke, "--triangulation", "ddt"}, "unknown option"},
      {{"optimize", "--input", path("l.csv"), "--triangles", path("l.txt")},
       "do not cover the convex hull"},
      {{"optimize"}, "ddt optimize needs --input"},
      {{"fit", "--input", franke, "--criterion", "energy"}, "needs --triangulation ddt"},
      {{"fit", "--input", franke, "--triangulation", "best"}, "expected delaunay or ddt"},
      {{"fit", "--input", franke, "--triangulation", "delaunay", "--triangles", ship_triangles},
       "contradicts --triangles"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.expected);
    const Ddt_result run = ddt(c.args);
    EXPECT_EQ(run.status, 2) << run.err;
    EXPECT_NE(run.err.find(c.expected), std::string::npos) << run.err;
    EXPECT_EQ(run.err.compare(0, 7, "error: "), 0) << run.err;
  }
  // the L-shaped domain is accepted as data on the plane z = 0
  write_text(path("l3.csv"), "x,y,z,f,fx,fy,fz\n0,0,0,0,0,0,0\n2,0,0,1,0,0,0\n2,1,0,0,0,0,0\n"
                             "1,1,0,1,0,0,0\n1,2,0,0,0,0,0\n0,2,0,1,0,0,0\n");
  const Ddt_result run = ddt({"optimize", "--input", path("l3.csv"), "--triangles", path("l.txt"),
                              "--report", path("l3.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(report(path("l3.json")).get<std::string>("mode"), "surface");
}

} // namespace ddt_cli_test
