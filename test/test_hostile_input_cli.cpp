// Hostile and careless input through the `ddt` program, one test per kind of finding of the fuzzing
// campaign of issue 11: PLY and OFF files that crashed CGAL's reader or were read wrongly, absurd
// counts, numbers that were read as something else, messages that echoed megabytes, line endings,
// and outputs too large to be asked for by accident. Every bad input must end with exit status 2
// and a message naming the problem; every good one must be read exactly.
#include "ddt_cli_fixture.h"
#include "test_random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace hostile_input_cli_test {

using namespace ddt_test;

struct Point {
  double x, y, z;
};

/// A gently curved sheet z = 0.2 (x^2 - y^2) sampled on a jittered grid of the unit square.
std::vector<Point> sheet(std::size_t side, std::uint64_t seed) {
  Portable_rng rng(seed);
  std::vector<Point> points;
  for (std::size_t i = 0; i < side; ++i)
    for (std::size_t j = 0; j < side; ++j) {
      const double x = (i + 0.3 * rng.uniform(-1, 1)) / (side - 1);
      const double y = (j + 0.3 * rng.uniform(-1, 1)) / (side - 1);
      points.push_back({x, y, 0.2 * (x * x - y * y)});
    }
  return points;
}

std::string xyz_text(const std::vector<Point>& points) {
  std::ostringstream out;
  out.precision(17);
  for (const Point& p : points)
    out << p.x << ' ' << p.y << ' ' << p.z << '\n';
  return out.str();
}

template <class T> void put(std::string& out, T value, bool big_endian) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  const std::uint16_t one = 1;
  const bool machine_big = *reinterpret_cast<const unsigned char*>(&one) == 0;
  if (big_endian != machine_big)
    std::reverse(b, b + sizeof(T));
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

/// A binary PLY of the points with x, y, z of type T and a colour property before them.
template <class T>
std::string binary_ply(const std::vector<Point>& points, bool big_endian, const char* type) {
  std::string out =
      std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
      " 1.0\ncomment written by the test\nelement vertex " + std::to_string(points.size()) +
      "\nproperty uchar red\nproperty " + type + " x\nproperty " + type + " y\nproperty " + type +
      " z\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Point& p : points) {
    put<std::uint8_t>(out, 200, big_endian);
    put<T>(out, T(p.x), big_endian);
    put<T>(out, T(p.y), big_endian);
    put<T>(out, T(p.z), big_endian);
  }
  return out;
}

class Hostile_input : public DdtCli {
protected:
  void write_binary(const std::string& name, const std::string& bytes) const {
    std::ofstream out(path(name), std::ios::binary);
    out << bytes;
  }
  /// `ddt reconstruct` on a file; its report (when it succeeds) in `report_name`.
  Ddt_result reconstruct(const std::string& input, const std::string& report_name) const {
    return ddt({"reconstruct", "--quiet", "--input", path(input), "--report", path(report_name)});
  }
  void expect_input_error(const Ddt_result& run, const std::string& part) const {
    EXPECT_EQ(run.status, 2) << run.err;
    // the error is the last line; notes (an ignored column, an estimator chosen) may come first
    const std::size_t last_line = run.err.rfind('\n', run.err.size() - 2);
    EXPECT_EQ(run.err.compare(last_line == std::string::npos ? 0 : last_line + 1, 7, "error: "), 0)
        << run.err;
    EXPECT_NE(run.err.find(part), std::string::npos) << run.err;
    EXPECT_LT(run.err.size(), 600u) << "messages stay readable";
  }
  /// The samples and the distances of two reconstructions agree exactly.
  void expect_same_reconstruction(const std::string& a, const std::string& b) const {
    const auto ra = report(path(a)), rb = report(path(b));
    EXPECT_EQ(ra.get<std::size_t>("samples"), rb.get<std::size_t>("samples"));
    EXPECT_EQ(ra.get<double>("rms_distance"), rb.get<double>("rms_distance"));
    EXPECT_EQ(ra.get<double>("max_distance"), rb.get<double>("max_distance"));
  }
};

// ---------------------------------------------------------------------------------------------
// PLY: every scalar type for coordinates, binary of both byte orders, and the headers that made
// CGAL 5.5's reader crash.

TEST_F(Hostile_input, integer_ply_coordinates_read_as_the_same_points_as_xyz) {
  // integer-typed x/y/z: a segmentation fault in CGAL 5.5's reader
  std::vector<Point> grid;
  std::string ply = "ply\nformat ascii 1.0\nelement vertex 400\nproperty int x\nproperty short "
                    "y\nproperty int z\nend_header\n";
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      // the saddle z = (x^2 - y^2) / 10^4 on a grid of spacing 100: integers throughout
      const int x = 100 * i, y = 100 * j, z = i * i - j * j;
      grid.push_back({double(x), double(y), double(z)});
      ply += std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + "\n";
    }
  write_text(path("grid.ply"), ply);
  write_text(path("grid.xyz"), xyz_text(grid));
  const Ddt_result from_ply = reconstruct("grid.ply", "ply.json");
  const Ddt_result from_xyz = reconstruct("grid.xyz", "xyz.json");
  ASSERT_EQ(from_xyz.status, 0) << from_xyz.err;
  ASSERT_EQ(from_ply.status, 0) << from_ply.err;
  expect_same_reconstruction("ply.json", "xyz.json");
}

TEST_F(Hostile_input, binary_ply_of_either_byte_order_reads_the_same_points_as_xyz) {
  const std::vector<Point> points = sheet(24, 11);
  write_text(path("sheet.xyz"), xyz_text(points));
  write_binary("big.ply", binary_ply<double>(points, true, "double"));
  write_binary("little.ply", binary_ply<double>(points, false, "float64"));
  ASSERT_EQ(reconstruct("sheet.xyz", "xyz.json").status, 0);
  for (const char* file : {"big.ply", "little.ply"}) {
    SCOPED_TRACE(file);
    const Ddt_result run = reconstruct(file, std::string(file) + ".json");
    ASSERT_EQ(run.status, 0) << run.err;
    expect_same_reconstruction(std::string(file) + ".json", "xyz.json");
  }
  // float coordinates: the same as the XYZ of the points rounded to float
  std::vector<Point> rounded = points;
  for (Point& p : rounded)
    p = {double(float(p.x)), double(float(p.y)), double(float(p.z))};
  write_text(path("rounded.xyz"), xyz_text(rounded));
  write_binary("float.ply", binary_ply<float>(points, false, "float"));
  ASSERT_EQ(reconstruct("rounded.xyz", "rounded.json").status, 0);
  ASSERT_EQ(reconstruct("float.ply", "float.json").status, 0);
  expect_same_reconstruction("float.json", "rounded.json");
}

TEST_F(Hostile_input, malformed_ply_headers_are_input_errors) {
  const std::string head = "ply\nformat ascii 1.0\n";
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  const struct {
    const char* name;
    std::string text;
    const char* expected;
  } cases[] = {
      {"property before element", head + "property float x\nelement vertex 1\nend_header\n0\n",
       "a property before any element"},
      {"list-typed coordinate",
       head + "element vertex 1\nproperty list uchar float x\nproperty float y\nproperty float "
              "z\nend_header\n1 0 0 0\n",
       "'x' is a list"},
      {"misspelt element", head + "elemnt vertex 1\n" + xyz + "end_header\n0 0 0\n",
       "unknown header line 'elemnt vertex 1'"},
      {"no x/y/z",
       head + "element vertex 2\nproperty float a\nproperty float b\nend_header\n0 "
              "0\n1 1\n",
       "no property 'x'"},
      {"absurd vertex count", head + "element vertex 4000000000\n" + xyz + "end_header\n0 0 0\n",
       "declares 4000000000 'vertex' elements"},
      {"absurd list count",
       head + "element vertex 3\n" + xyz +
           "element face 1\nproperty list uint int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 "
           "0\n4000000000 0 1 2\n",
       "a list of 4000000000 items"},
      {"data past the declared count",
       head + "element vertex 1\n" + xyz + "end_header\n0 0 0\n1 1 1\n",
       "data after the declared elements"},
      {"no end_header", head + "element vertex 1\n" + xyz, "no end_header"},
      {"float face indices",
       head + "element vertex 3\n" + xyz +
           "element face 1\nproperty list uchar float vertex_indices\nend_header\n",
       "must be a list of integers"},
      {"non-finite coordinate", head + "element vertex 1\n" + xyz + "end_header\n0 nan 0\n",
       "vertex 0: a coordinate is not a finite number"},
      {"integer out of its type's range",
       head +
           "element vertex 1\nproperty uchar x\nproperty uchar y\nproperty uchar z\nend_header\n0 "
           "300 0\n",
       "'300' is not an integer from 0 to 255"},
      {"unknown format", "ply\nformat binary_middle_endian 1.0\nend_header\n",
       "unknown PLY format"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    write_text(path("bad.ply"), c.text);
    expect_input_error(reconstruct("bad.ply", "r.json"), c.expected);
  }
}

TEST_F(Hostile_input, truncated_binary_ply_is_an_input_error) {
  const std::vector<Point> points = sheet(10, 3);
  const std::string whole = binary_ply<double>(points, false, "double");
  write_binary("cut.ply", whole.substr(0, whole.size() - 5));
  expect_input_error(reconstruct("cut.ply", "r.json"), "declares 100 'vertex' elements");
  write_binary("long.ply", whole + "garbage");
  expect_input_error(reconstruct("long.ply", "r.json"), "after the declared elements");
}

// ---------------------------------------------------------------------------------------------
// OFF: counts are checked, nothing after them is ignored, binary is refused.

TEST_F(Hostile_input, off_files_with_wrong_counts_are_input_errors) {
  std::string many = "OFF\n100 0 0\n";
  for (int i = 0; i < 400; ++i)
    many += std::to_string(i) + " " + std::to_string(i % 7) + " 0.5\n";
  const struct {
    const char* name;
    std::string text;
    const char* expected;
  } cases[] = {
      {"400 vertex lines, 100 declared", many, "data after the declared 100 vertices and 0 faces"},
      {"absurd vertex count", "OFF\n2000000000 0 0\n0 0 0\n", "declares 2000000000 vertices"},
      {"absurd face count", "OFF\n3 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       "declares 2000000000 faces"},
      {"binary OFF", std::string("OFF BINARY\n\x01\x02\x03\x04garbage", 22), "binary OFF"},
      {"too few vertex lines",
       "OFF\n4 0 0\n0.000000 0.000000 0.000000\n1.000000 0.000000 0.000000\n",
       "ends after 2 of the declared 4"},
      {"face index out of range", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
       "'3' is not a vertex index"},
      {"hexadecimal coordinate", "OFF\n3 0 0\n0 0 0\n0x10 0 0\n0 1 0\n",
       "'0x10' is not a decimal number"},
      {"not OFF", "COFFEE\n3 0 0\n", "not an OFF file"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    write_text(path("bad.off"), c.text);
    expect_input_error(reconstruct("bad.off", "r.json"), c.expected);
  }
}

TEST_F(Hostile_input, bundled_scan_reads_with_its_comments_and_faces) {
  // the same samples through OFF and through XYZ give the same reconstruction
  std::ifstream in(data("nefertiti.off"));
  ASSERT_TRUE(in) << data("nefertiti.off");
  std::string keyword;
  std::size_t vertices = 0, faces = 0, edges = 0;
  in >> keyword >> vertices >> faces >> edges;
  std::vector<Point> points(vertices);
  for (Point& p : points)
    in >> p.x >> p.y >> p.z;
  ASSERT_TRUE(in);
  write_text(path("nefertiti.xyz"), xyz_text(points));
  // an OFF with a comment, a colour prefix and colours, and the faces on lines of their own
  std::string coff = "COFF # with colours\n" + std::to_string(vertices) + " 0 0\n";
  for (const Point& p : points) {
    std::ostringstream line;
    line.precision(17);
    line << p.x << ' ' << p.y << ' ' << p.z << " 0.5 0.5 0.5 1 # a vertex\n";
    coff += line.str();
  }
  write_text(path("coloured.off"), coff);
  const Ddt_result off = ddt(
      {"reconstruct", "--quiet", "--input", data("nefertiti.off"), "--report", path("off.json")});
  ASSERT_EQ(off.status, 0) << off.err;
  ASSERT_EQ(reconstruct("nefertiti.xyz", "xyz.json").status, 0);
  ASSERT_EQ(reconstruct("coloured.off", "coloured.json").status, 0);
  expect_same_reconstruction("off.json", "xyz.json");
  expect_same_reconstruction("coloured.json", "xyz.json");
  EXPECT_EQ(report(path("off.json")).get<std::size_t>("ignored_faces"), faces);
}

TEST_F(Hostile_input, bad_reference_mesh_is_refused_before_the_pipeline_runs) {
  write_text(path("sheet.xyz"), xyz_text(sheet(16, 4)));
  write_text(path("int.ply"), "ply\nformat ascii 1.0\nelement vertex 5\nproperty int x\nproperty "
                              "int y\nproperty int z\nend_header\n0 0 0\n1 0 0\n0 1 0\n1 1 1\n2 "
                              "2 0\n");
  write_text(path("quads.off"), "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  for (const auto& [file, expected] : {std::pair<std::string, std::string>{"int.ply", "no faces"},
                                       {"quads.off", "a reference must be a triangle mesh"},
                                       {"missing.off", "missing.off"}}) {
    SCOPED_TRACE(file);
    const Ddt_result run = ddt({"reconstruct", "--input", path("sheet.xyz"), "--reference",
                                path(file), "--report", path("r.json")});
    const std::size_t error = run.err.find("error: ");
    ASSERT_NE(error, std::string::npos) << run.err;
    EXPECT_TRUE(error == 0 || run.err[error - 1] == '\n')
        << "glued to a progress line: " << run.err;
    expect_input_error(Ddt_result{run.status, run.out, run.err.substr(error)}, expected);
    EXPECT_EQ(run.err.find("meshless parameterization"), std::string::npos)
        << "the pipeline must not run before the reference is read";
  }
}

// ---------------------------------------------------------------------------------------------
// Numbers are decimal and within a double's range; messages are short; line endings of every
// convention read the same.

TEST_F(Hostile_input, numbers_are_decimal_and_in_range) {
  const char* head = "x,y,f,fx,fy\n0,0,1,0,0\n1,0,1,0,0\n0,1,1,0,0\n";
  const struct {
    const char* field;
    const char* expected;
  } cases[] = {{"0x10", "'0x10' is not a decimal number (column 1, 'x')"},
               {"1e-400", "'1e-400' is too small for a double"},
               {"1e400", "'1e400' is too large for a double"},
               {"1,5", "6 fields, expected 5"},
               {"1.5.2", "'1.5.2' is not a decimal number"},
               {"infinity", "'infinity' is not a finite number"},
               {"1e", "'1e' is not a decimal number"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.field);
    write_text(path("bad.csv"), std::string(head) + c.field + ",1,1,0,0\n");
    const Ddt_result run = ddt({"fit", "--input", path("bad.csv")});
    expect_input_error(run, c.expected);
    EXPECT_NE(run.err.find("bad.csv:5"), std::string::npos) << run.err;
  }
  // what strtod reads leniently and a decimal reader must read the same: signs, no leading digit
  write_text(path("ok.csv"), std::string(head) + "+.5,5.,1,-0,0\n");
  const Ddt_result ok = ddt({"fit", "--input", path("ok.csv"), "--report", path("r.json")});
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(report(path("r.json")).get<int>("vertices"), 4);
}

TEST_F(Hostile_input, messages_about_huge_fields_stay_short) {
  const std::string huge(1 << 20, '7');
  const std::string junk = std::string(1 << 20, 'a');
  const std::string long_option = std::string(100000, 'a'); // an argument may have up to 128 KiB
  write_text(path("field.csv"), "x,y,f,fx,fy\n0,0,1,0,0\n" + junk + ",0,1,0,0\n");
  write_text(path("header.csv"), "x,y,f,fx," + junk + "\n0,0,1,0,0\n");
  write_text(path("numbers.csv"), huge + "," + huge + "\n");
  write_text(path("cloud.xyz"), "0 0 0\n" + junk + " 0 0\n");
  for (const char* file : {"field.csv", "header.csv", "numbers.csv"}) {
    SCOPED_TRACE(file);
    const Ddt_result run = ddt({"fit", "--input", path(file)});
    expect_input_error(run, file);
    EXPECT_NE(run.err.find("characters)"), std::string::npos) << "says the field was cut";
  }
  expect_input_error(reconstruct("cloud.xyz", "r.json"), "cloud.xyz:2");
  std::string many = "x,y,z";
  for (int i = 0; i < 1000; ++i)
    many += ",c" + std::to_string(i);
  write_text(path("many.csv"), many + "\n");
  const Ddt_result many_columns = reconstruct("many.csv", "r.json");
  expect_input_error(many_columns, "many.csv");
  EXPECT_NE(many_columns.err.find("ignoring columns 'c0', 'c1', 'c2', 'c3', 'c4', and 995 more"),
            std::string::npos)
      << many_columns.err;
  expect_input_error(ddt({"fit", "--input", path("field.csv"), "--" + long_option}),
                     "unknown option");
}

TEST_F(Hostile_input, every_line_ending_convention_reads_the_same) {
  const std::string rows[] = {"x,y,f,fx,fy", "0,0,1,0,0", "1,0,2,1,0", "0,1,3,0,2", "1,1,4,1,2"};
  for (const char* ending : {"\n", "\r\n", "\r"}) {
    SCOPED_TRACE(std::string(ending) == "\r" ? "CR" : std::string(ending) == "\n" ? "LF" : "CRLF");
    std::string text;
    for (const std::string& r : rows)
      text += r + ending;
    write_text(path("data.csv"), text);
    const Ddt_result run = ddt({"fit", "--input", path("data.csv"), "--report", path("r.json")});
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(report(path("r.json")).get<int>("vertices"), 4);
  }
  // and a bad row is named by its line in a CR-only file
  write_text(path("bad.csv"), "x,y,f,fx,fy\r0,0,1,0,0\r1,0,oops,0,0\r0,1,1,0,0\r");
  expect_input_error(ddt({"fit", "--input", path("bad.csv")}), "bad.csv:3: 'oops'");
}

// ---------------------------------------------------------------------------------------------
// Outputs whose size is known up front are bounded; failures leave no partial file.

bool has_partial_files(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename().string().find(".partial-") != std::string::npos)
      return true;
  return false;
}

TEST_F(Hostile_input, outputs_beyond_the_limit_are_refused_unless_asked_for) {
  const std::string franke = data("franke_100.csv");
  const Ddt_result grid =
      ddt({"fit", "--input", franke, "--grid", "10000", "--grid-out", path("grid.csv")});
  expect_input_error(grid, "--grid 10000 asks for 100000000 grid points");
  EXPECT_NE(grid.err.find("--allow-large-output"), std::string::npos);
  const Ddt_result mesh =
      ddt({"fit", "--input", franke, "--subdivisions", "1000", "--mesh-out", path("mesh.off")});
  expect_input_error(mesh, "--subdivisions 1000 on");
  write_text(path("sheet.xyz"), xyz_text(sheet(16, 4)));
  const Ddt_result surface =
      ddt({"reconstruct", "--quiet", "--input", path("sheet.xyz"), "--surface-samples", "4097",
           "--surface-out", path("surface.off")});
  expect_input_error(surface, "--surface-samples 4097 asks for 16785409 surface vertices");
  const Ddt_result ct =
      ddt({"reconstruct", "--quiet", "--input", path("sheet.xyz"), "--surface", "clough-tocher",
           "--surface-samples", "1000", "--surface-out", path("surface.off")});
  expect_input_error(ct, "--surface-samples 1000 on 256 samples");
  for (const char* file : {"grid.csv", "mesh.off", "surface.off"})
    EXPECT_FALSE(fs::exists(path(file))) << file;
  // within the limit, and past it when asked for explicitly (a size that is still quick)
  const Ddt_result small =
      ddt({"fit", "--input", franke, "--grid", "300", "--grid-out", path("grid.csv"),
           "--allow-large-output", "--report", path("r.json")});
  ASSERT_EQ(small.status, 0) << small.err;
  EXPECT_EQ(report(path("r.json")).get<std::size_t>("grid.points"), 90000u);
  EXPECT_FALSE(has_partial_files(dir_));
}

// GCC defines __SANITIZE_ADDRESS__ under -fsanitize=address, Clang has __has_feature instead.
#if defined(__SANITIZE_ADDRESS__)
#define DDT_TEST_UNDER_ADDRESS_SANITIZER
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DDT_TEST_UNDER_ADDRESS_SANITIZER
#endif
#endif

TEST_F(Hostile_input, out_of_memory_is_an_input_error_that_leaves_no_partial_output) {
#if defined(DDT_TEST_UNDER_ADDRESS_SANITIZER)
  GTEST_SKIP() << "AddressSanitizer reserves more address space than the limit this test sets";
#else
  // 400 MB of address space cannot hold a mesh of 10^8 triangles: std::bad_alloc in the sampling
  const std::string command =
      "ulimit -v 400000; '" + exe_ + "' fit --input '" + data("franke_100.csv") +
      "' --subdivisions 700 --allow-large-output --grid 50 --grid-out '" + path("grid.csv") +
      "' --mesh-out '" + path("mesh.off") + "' 2> '" + path("err.txt") + "'";
  const int raw = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  const std::string err = read_text(path("err.txt"));
  EXPECT_EQ(WEXITSTATUS(raw), 2) << err;
  EXPECT_NE(err.find("error: out of memory"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(path("mesh.off")));
  EXPECT_TRUE(fs::exists(path("grid.csv"))) << "the grid was complete before the mesh failed";
  EXPECT_FALSE(has_partial_files(dir_));
#endif
}

TEST_F(Hostile_input, unwritable_output_leaves_no_partial_file) {
  fs::create_directories(path("readonly"));
  const Ddt_result run = ddt({"fit", "--input", data("franke_100.csv"), "--mesh-out",
                              path("readonly/missing_dir/mesh.off")});
  expect_input_error(run, "cannot write");
  EXPECT_FALSE(has_partial_files(path("readonly")));
  EXPECT_FALSE(has_partial_files(dir_));
}

// Outputs are renamed into place when complete; a link or a pipe (`--report /dev/stdout`, a link
// on Linux) must be written in place instead: renaming over a link replaces the link (as root,
// /dev/stdout itself). Tested on a link and a pipe of the test's own, never on /dev/stdout.
TEST_F(Hostile_input, links_and_pipes_are_written_in_place) {
  write_text(path("target.json"), "old");
  fs::create_symlink(path("target.json"), path("link.json"));
  const Ddt_result run =
      ddt({"fit", "--input", data("franke_100.csv"), "--report", path("link.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(fs::is_symlink(path("link.json")));
  EXPECT_NE(read_text(path("target.json")).find("\"vertices\": 100"), std::string::npos);

  ASSERT_EQ(std::system(("mkfifo '" + path("pipe") + "'").c_str()), 0);
  const std::string command = "cat '" + path("pipe") + "' > '" + path("from_pipe.json") + "' & '" +
                              exe_ + "' fit --input '" + data("franke_100.csv") + "' --report '" +
                              path("pipe") + "'; status=$?; wait; exit $status";
  const int raw = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 0);
  EXPECT_FALSE(fs::is_regular_file(path("pipe"))) << "the pipe was replaced by a file";
  EXPECT_NE(read_text(path("from_pipe.json")).find("\"vertices\": 100"), std::string::npos);
}

} // namespace hostile_input_cli_test
