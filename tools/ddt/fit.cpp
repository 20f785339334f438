// `ddt fit`: reads sites with values and gradients (given or estimated), builds the Clough-Tocher
// spline over the Delaunay triangulation (planar data) or over a given triangulation (planar data
// or data on a surface in R^3), and writes its energy, evaluations and sampled surface. The stages
// are shared with `ddt optimize` (fit_pipeline.h), which `ddt fit --triangulation ddt` runs.
#include "fit.h"

#include "csv.h"
#include "errors.h"
#include "fit_pipeline.h"
#include "json_report.h"
#include "optimize.h"
#include "options.h"
#include "progress.h"
#include "threads.h"
#include "triangles.h"

#include <CGAL/Data_dependent_triangulation/Clough_tocher_interpolant_2.h>
#include <CGAL/Data_dependent_triangulation/Clough_tocher_interpolant_3.h>
#include <CGAL/Data_dependent_triangulation/estimate_vertex_gradients.h>
#include <CGAL/Data_dependent_triangulation/internal/Duplicate_points.h>
#include <CGAL/Data_dependent_triangulation/vertex_tangent_projectors.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>
#endif

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <limits>
#include <numeric>
#include <tuple>

namespace ddt {

namespace {

bool is_mesh_criterion(Criterion criterion) {
  return criterion == Criterion::mean_curvature || criterion == Criterion::gaussian_curvature;
}

/// The checks of the optimization options that need the mode of the data.
void check_optimization_for_mode(const Fit_options& o, const Sites& sites) {
  const Optimization_options& p = o.optimization;
  if (!p.enabled)
    return;
  const std::string criterion = DDT::choice_name(p.criterion);
  if (sites.mode == Mode::planar) {
    if (is_mesh_criterion(p.criterion))
      throw Input_error(o.input, sites.header_line,
                        "--criterion " + criterion +
                            " is for data on a surface (x,y,z...); for planar data use energy, "
                            "delaunay, abn, jnd, dlp or sco");
    if (p.maximum_normal_angle)
      throw Input_error(o.input, sites.header_line,
                        "--maximum-normal-angle is for data on a surface (x,y,z...): swaps in the "
                        "plane never bend the triangulation");
  } else if (p.criterion == Criterion::delaunay || is_dyn_levin_rippa(p.criterion)) {
    throw Input_error(o.input, sites.header_line,
                      "--criterion " + criterion +
                          " is for planar data (x,y,f...); for data on a surface use energy, "
                          "mean-curvature or gaussian-curvature");
  }
  if (p.reestimate_option && sites.mode != Mode::parametric && o.gradients == Gradient_mode::given)
    throw Input_error("--reestimate re-estimates the gradients on each new triangulation: it "
                      "needs estimated gradients (--gradients local, global-energy, "
                      "global-curvature or tangent-plane; x,y,z data: the vertex normals)");
}

} // namespace

namespace {

/// The column of the values: --value-column, else f, else z of x,y,z data without --triangles (a
/// height field); "f" when there is none (parametric x,y,z data, or an error later).
std::string value_column_of(const Fit_options& o, const Csv_reader& csv) {
  if (o.value_column.empty())
    return csv.has("f") || !csv.has("z") || !o.triangles.empty() ? "f" : "z";
  const std::string name = lower_case(o.value_column);
  if (name == "x" || name == "y")
    throw Input_error("--value-column " + name + " names a coordinate, not the values");
  if (!csv.has(name))
    throw Input_error(o.input, csv.header_line(),
                      "no column " + quote_input(name) + " (--value-column); the header has " +
                          quote_input(join(csv.columns(), ","), 80));
  return name;
}

/// Without --gradients and without gradient columns the gradients are estimated: as SciPy does on
/// the Delaunay triangulation, by local fits on given triangles, in the tangent planes on a
/// surface.
void choose_default_gradients(Fit_options& o, Mode mode, const std::string& input_name) {
  o.gradients = mode == Mode::surface ? Gradient_mode::tangent_plane
                : o.triangles.empty() ? Gradient_mode::global_curvature
                                      : Gradient_mode::local;
  std::cerr << "note: " << input_name
            << ": no gradient columns: estimating the gradients (--gradients "
            << DDT::choice_name(o.gradients) << ")\n";
}

void check_gradient_options(const Fit_options& o, const Sites& sites,
                            const std::vector<std::string>& present,
                            const std::vector<std::string>& missing,
                            const std::function<void(const std::string&)>& fail) {
  const std::string gradients = DDT::choice_name(o.gradients);
  const bool planar_estimator = o.gradients == Gradient_mode::local ||
                                o.gradients == Gradient_mode::global_energy ||
                                o.gradients == Gradient_mode::global_curvature;
  if (sites.mode == Mode::parametric) {
    if (!present.empty())
      fail("x,y,z data (parametric surface mode) takes its gradients from the vertex normals; "
           "unexpected column '" +
           present[0] + "'");
    if (o.gradients_option)
      throw Input_error("--gradients " + gradients +
                        " does not apply to x,y,z data (parametric surface mode), whose "
                        "gradients come from the vertex normals");
    return;
  }
  if (sites.mode == Mode::planar && o.gradients == Gradient_mode::tangent_plane)
    throw Input_error("--gradients tangent-plane is for data on a surface (x,y,z,f); for "
                      "planar data use local, global-energy or global-curvature");
  if (sites.mode == Mode::surface && planar_estimator)
    throw Input_error("--gradients " + gradients +
                      " is for planar data (x,y,f); for data on a surface (x,y,z,f) use "
                      "tangent-plane");
  if (planar_estimator && o.gradients != Gradient_mode::local && !o.triangles.empty())
    throw Input_error("--gradients " + gradients +
                      " needs the Delaunay triangulation (no --triangles); --gradients local "
                      "works with --triangles too");
  if (present.empty() && o.gradients == Gradient_mode::given)
    fail("no gradient columns (" + join(missing, ",") +
         "): give them, or estimate the gradients with " +
         (sites.mode == Mode::planar ? "--gradients local (or global-energy, global-curvature)"
                                     : "--gradients tangent-plane"));
  if (!present.empty() && !missing.empty())
    fail("column '" + present[0] + "' needs column '" + missing[0] + "'");
}

} // namespace

Sites read_sites(Fit_options& o) {
  Csv_reader csv(o.input, o.columns);
  auto fail = [&](const std::string& message) {
    throw Input_error(o.input, csv.header_line(), message);
  };
  for (const char* name : {"x", "y"})
    if (!csv.has(name))
      fail(std::string("no column '") + name +
           "' (expected x,y,f,fx,fy or x,y,z,f,fx,fy,fz or x,y,z)");
  Sites sites;
  sites.origin.path = csv.path(); // "standard input" for "-"
  sites.header_line = csv.header_line();
  const std::string value = value_column_of(o, csv);
  const bool z_coordinate = csv.has("z") && value != "z";
  sites.mode = !z_coordinate ? Mode::planar : csv.has(value) ? Mode::surface : Mode::parametric;
  if (sites.mode != Mode::parametric)
    sites.value_column = value;
  if (sites.mode == Mode::planar && !csv.has(value))
    fail("no column 'f' (expected x,y,f,fx,fy or x,y,z,f,fx,fy,fz or x,y,z)");

  std::vector<std::string> gradient_columns = {"fx", "fy"};
  if (sites.mode != Mode::planar)
    gradient_columns.push_back("fz");
  std::vector<std::string> present, missing;
  for (const std::string& c : gradient_columns)
    (csv.has(c) ? present : missing).push_back(c);
  std::vector<std::string> used = {"x", "y"};
  if (z_coordinate)
    used.push_back("z");
  if (sites.mode != Mode::parametric) {
    used.push_back(value);
    used.insert(used.end(), present.begin(), present.end());
  }
  csv.note_unused_columns({used.begin(), used.end()}, join(used, ","));
  if (!o.gradients_option && present.empty() && sites.mode != Mode::parametric)
    choose_default_gradients(o, sites.mode, csv.path());
  check_gradient_options(o, sites, present, missing, fail);
  check_optimization_for_mode(o, sites);

  // index_of() of an absent column is columns().size(): such a column reads as 0
  const std::size_t none = csv.columns().size();
  const std::size_t ix = csv.index_of("x"), iy = csv.index_of("y"),
                    iz = z_coordinate ? csv.index_of("z") : none, jf = csv.index_of(value),
                    jx = csv.index_of("fx"), jy = csv.index_of("fy"),
                    jz = sites.mode == Mode::planar ? none : csv.index_of("fz");
  // planar data on the Delaunay triangulation whose gradients are estimated never read given
  // ones: keep no zeros (24 bytes a site); the mesh paths (--triangles) start from this vector
  const bool keep_gradients =
      sites.mode != Mode::parametric &&
      (sites.mode != Mode::planar || o.gradients == Gradient_mode::given || !o.triangles.empty());
  std::vector<double> row;
  while (csv.next_row(row)) {
    auto at = [&](std::size_t i) { return i == none ? 0.0 : row[i]; };
    sites.points.emplace_back(at(ix), at(iy), at(iz));
    if (sites.mode != Mode::parametric)
      sites.values.push_back(at(jf));
    if (keep_gradients)
      sites.gradients.emplace_back(at(jx), at(jy), at(jz));
    sites.origin.lines.push_back(csv.line_number());
  }
  if (sites.points.size() < 3)
    throw Input_error(o.input, csv.line_number(),
                      "the data ends after " + std::to_string(sites.points.size()) +
                          " row(s): at least 3 sites are needed");
  return sites;
}

namespace {

std::string format_point(const Point_3& p, Mode mode) {
  std::string s = "(" + format_double(p.x()) + ", " + format_double(p.y());
  if (mode != Mode::planar)
    s += ", " + format_double(p.z());
  return s + ")";
}

/// Exact duplicates would give two values at one point; report them instead of merging.
void check_distinct_sites(const Sites& sites) {
  const std::optional<DDT::internal::Duplicate_points> d =
      DDT::internal::find_duplicate_points(sites.points);
  if (!d)
    return;
  throw Input_error(sites.origin.line(d->second), 0,
                    "site " + format_point(sites.points[d->second], sites.mode) +
                        " is an exact duplicate of the site on line " +
                        std::to_string(sites.origin.lines[d->first]) +
                        "; duplicates are never merged: remove or perturb one (" +
                        std::to_string(d->count) + " duplicate(s) in all)");
}

/// The extent of the bounding box, halved (the full difference of two doubles may overflow).
double half_extent(const std::vector<Point_3>& points) {
  const CGAL::Bbox_3 box = CGAL::bbox_3(points.begin(), points.end());
  double half = 0;
  for (int i = 0; i < 3; ++i)
    half = std::max(half, box.max(i) / 2 - box.min(i) / 2);
  return half;
}

/// x * 2^exponent, or nothing if that is not exact (overflow or underflow).
std::optional<double> exactly_scaled(double x, int exponent) {
  const double scaled = std::ldexp(x, exponent);
  if (!std::isfinite(scaled) || std::ldexp(scaled, -exponent) != x)
    return std::nullopt;
  return scaled;
}

/// Whether every value scales exactly by 2^exponent.
bool values_scale_exactly(const std::vector<double>& values, int exponent) {
  for (double f : values)
    if (!exactly_scaled(f, exponent))
      return false;
  return true;
}

[[noreturn]] void refuse_scaling(const Sites& sites, std::size_t row, const std::string& what,
                                 double x, int exponent, double extent) {
  throw Input_error(sites.origin.line(row), 0,
                    what + " " + format_double(x) + " cannot be scaled exactly by 2^" +
                        std::to_string(exponent) + ", which the extent of the sites (" +
                        format_double(extent) +
                        ") needs to keep the arithmetic in the range of double precision: the "
                        "data span too many orders of magnitude");
}

/// The spline at a batch of queries (input units): `evaluate(queries, s, outcomes)` writes the
/// value(s) at query i to s[i * columns...] and its outcome to outcomes[i].
struct Query_outcome {
  bool inside = false;         // false: outside the triangulation, no value
  double squared_distance = 0; // from the query to the triangulation (data on a surface)
};
typedef std::function<void(const std::vector<Point_3>&, double*, std::vector<Query_outcome>&)>
    Batch_evaluation;

/// What every mode provides to the common output stage.
struct Fitted {
  std::string triangulation, gradients;
  std::optional<DDT::Gradient_estimation_status> gradient_status; // none for given gradients
  std::size_t number_of_triangles = 0;
  /// Calls its argument on every triangle (row indices, in the orientation used), in a fixed
  /// order: no copy of the triangles is kept (48 MB for 10^6 sites).
  std::function<void(const std::function<void(const Triangle&)>&)> for_each_triangle;
  std::vector<std::string> value_columns;
  std::function<double()> energy;
  Batch_evaluation evaluate;
  /// Values and gradients (columns jet_columns), where they are offered (planar data).
  std::vector<std::string> jet_columns;
  Batch_evaluation evaluate_jets;
  std::function<void(Mesh&, std::size_t)> sample;
};

/// A spline value at the input point q, in input units; a value that is not finite is an error.
double input_value(const Sites& sites, double value, const Point_3& q) {
  const double f = sites.scaling.value_to_input(value);
  if (!std::isfinite(f))
    throw Input_error(sites.origin.path, 0,
                      "the spline's value at " + format_point(q, sites.mode) +
                          " is not a finite double (the data overflow double precision there)");
  return f;
}

/// A query point in the units of the scaled sites; nothing if it is not finite there (a query
/// so far from the sites that it is outside the triangulation whatever the data).
std::optional<Point_3> scaled_query(const Sites& sites, const Point_3& q) {
  const Scaling& s = sites.scaling;
  const Point_3 scaled(s.coordinate_from_input(q.x()), s.coordinate_from_input(q.y()),
                       s.coordinate_from_input(q.z()));
  if (!std::isfinite(scaled.x()) || !std::isfinite(scaled.y()) || !std::isfinite(scaled.z()))
    return std::nullopt;
  return scaled;
}

/// Brings a sampled mesh back to input units; `height_field`: z is a value (planar data).
void sampled_mesh_to_input(const Sites& sites, bool height_field, Mesh& mesh) {
  const Scaling& s = sites.scaling;
  for (Vertex_index v : mesh.vertices()) {
    const Point_3& p = mesh.point(v);
    const Point_3 input(s.coordinate_to_input(p.x()), s.coordinate_to_input(p.y()),
                        height_field ? s.value_to_input(p.z()) : s.coordinate_to_input(p.z()));
    if (!std::isfinite(input.x()) || !std::isfinite(input.y()) || !std::isfinite(input.z()))
      throw Input_error(sites.origin.path, 0,
                        "the sampled spline surface is not finite (the data overflow double "
                        "precision)");
    mesh.point(v) = input;
  }
}

double grid_coordinate(double low, double high, std::size_t i, std::size_t n) {
  return i + 1 == n ? high
                    : low + (high - low) * static_cast<double>(i) / static_cast<double>(n - 1);
}

/// Grid points evaluated in one batch (whole rows).
constexpr std::size_t grid_band_points = std::size_t(1) << 20;

Json_object evaluate_grid(const Fit_options& o, const Sites& sites, const Fitted& fitted,
                          std::size_t& outside, Timings& timings) {
  const CGAL::Bbox_3 box = CGAL::bbox_3(sites.points.begin(), sites.points.end());
  const std::size_t n = o.grid;
  // the grid of the scaled sites' box, in input units (the same grid when nothing is scaled)
  const Scaling& scaling = sites.scaling;
  auto grid_x = [&](std::size_t i) {
    return scaling.coordinate_to_input(grid_coordinate(box.xmin(), box.xmax(), i, n));
  };
  auto grid_y = [&](std::size_t j) {
    return scaling.coordinate_to_input(grid_coordinate(box.ymin(), box.ymax(), j, n));
  };
  Csv_writer out(o.grid_out, {"x", "y", "s"});
  std::size_t grid_outside = 0;
  // bands of whole rows, about a million points each: batch evaluation in bounded memory
  const std::size_t band = std::max<std::size_t>(1, grid_band_points / n);
  std::vector<Point_3> queries;
  std::vector<double> values;
  std::vector<Query_outcome> outcomes;
  for (std::size_t j0 = 0; j0 < n; j0 += band) {
    const std::size_t j1 = std::min(n, j0 + band);
    queries.clear();
    for (std::size_t j = j0; j < j1; ++j)
      for (std::size_t i = 0; i < n; ++i)
        queries.emplace_back(grid_x(i), grid_y(j), 0);
    values.assign(queries.size(), 0);
    outcomes.assign(queries.size(), Query_outcome());
    const Stopwatch watch;
    fitted.evaluate(queries, values.data(), outcomes);
    timings.evaluation += watch.seconds();
    for (std::size_t k = 0; k < queries.size(); ++k) {
      if (!outcomes[k].inside) {
        values[k] = std::numeric_limits<double>::quiet_NaN();
        ++grid_outside;
      }
      out.write_row({queries[k].x(), queries[k].y(), values[k]});
    }
  }
  out.close();
  outside += grid_outside;
  return Json_object()
      .add("n", n)
      .add("points", n * n)
      .add("outside", grid_outside)
      .add("xmin", scaling.coordinate_to_input(box.xmin()))
      .add("xmax", scaling.coordinate_to_input(box.xmax()))
      .add("ymin", scaling.coordinate_to_input(box.ymin()))
      .add("ymax", scaling.coordinate_to_input(box.ymax()))
      .add("file", o.grid_out);
}

Json_object evaluate_queries(const Fit_options& o, const Sites& sites, const Fitted& fitted,
                             std::size_t& outside, Timings& timings) {
  Csv_reader csv(o.query);
  const std::vector<std::string> columns = sites.mode == Mode::planar
                                               ? std::vector<std::string>{"x", "y"}
                                               : std::vector<std::string>{"x", "y", "z"};
  const std::string expected =
      join(columns, ",") + " for " + DDT::choice_name(sites.mode) + " data";
  csv.note_unused_columns({columns.begin(), columns.end()}, expected);
  for (const std::string& c : columns)
    if (!csv.has(c))
      throw Input_error(o.query, csv.header_line(),
                        "no column '" + c + "' (expected " + expected + ")");
  std::vector<Point_3> queries;
  std::vector<double> row;
  while (csv.next_row(row))
    queries.emplace_back(row[csv.index_of("x")], row[csv.index_of("y")],
                         columns.size() == 3 ? row[csv.index_of("z")] : 0.0);

  const std::vector<std::string>& value_columns =
      o.query_gradients ? fitted.jet_columns : fitted.value_columns;
  const std::size_t m = value_columns.size();
  std::vector<double> values(queries.size() * m);
  std::vector<Query_outcome> outcomes(queries.size());
  Timed_stage evaluation("evaluation at " + std::to_string(queries.size()) + " queries",
                         timings.evaluation);
  (o.query_gradients ? fitted.evaluate_jets : fitted.evaluate)(queries, values.data(), outcomes);
  evaluation.done();
  std::size_t query_outside = 0;
  double max_squared_distance = 0;
  for (std::size_t q = 0; q < queries.size(); ++q) {
    if (!outcomes[q].inside) {
      std::fill_n(&values[q * m], m, std::numeric_limits<double>::quiet_NaN());
      ++query_outside;
    } else {
      max_squared_distance = std::max(max_squared_distance, outcomes[q].squared_distance);
    }
  }

  std::vector<std::string> header = columns;
  header.insert(header.end(), value_columns.begin(), value_columns.end());
  Csv_writer out(o.query_out, header);
  for (std::size_t q = 0; q < queries.size(); ++q) {
    std::vector<double> line = {queries[q].x(), queries[q].y()};
    if (columns.size() == 3)
      line.push_back(queries[q].z());
    line.insert(line.end(), values.begin() + q * m, values.begin() + (q + 1) * m);
    out.write_row(line);
  }
  out.close();
  outside += query_outside;
  Json_object report;
  report.add("points", queries.size()).add("outside", query_outside);
  // on a surface every query is evaluated at its closest point of the mesh: say how far that was
  if (sites.mode != Mode::planar)
    report.add("max_distance", std::sqrt(max_squared_distance));
  return report.add("file", o.query).add("output", o.query_out);
}

/// Calls `f` on every finite face of `tr` as a triangle of row indices, in the iteration order.
template <class F> void for_each_planar_triangle(const Planar_triangulation& tr, const F& f) {
  for (Planar_triangulation::Face_handle face : tr.finite_face_handles())
    f(Triangle{{face->vertex(0)->info(), face->vertex(1)->info(), face->vertex(2)->info()}});
}

/// The smallest angle of the triangles that `for_each_triangle` visits, in pieces of 2^16
/// triangles: the minimum of the pieces' minima is the same number, without a copy of all of them.
template <class ForEachTriangle>
double min_angle_in_pieces(const Sites& sites, const ForEachTriangle& for_each_triangle) {
  const std::size_t piece = std::size_t(1) << 16;
  std::vector<Triangle> triangles;
  triangles.reserve(piece);
  double min_angle = 180;
  for_each_triangle([&](const Triangle& t) {
    triangles.push_back(t);
    if (triangles.size() == piece) {
      min_angle = std::min(min_angle, min_angle_degrees(sites, triangles));
      triangles.clear();
    }
  });
  return std::min(min_angle, min_angle_degrees(sites, triangles));
}

void write_triangles(const std::string& path, const Fitted& fitted) {
  // in pieces of about 1 MB: a whole file of 2 x 10^6 triangles would take 44 MB at the peak
  write_text_file_with(path, [&](std::ostream& out) {
    std::string text;
    fitted.for_each_triangle([&](const Triangle& t) {
      text += std::to_string(t[0]) + ' ' + std::to_string(t[1]) + ' ' + std::to_string(t[2]) + '\n';
      if (text.size() >= (std::size_t(1) << 20)) {
        out << text;
        text.clear();
      }
    });
    out << text;
  });
}

/// The output stage shared by all modes: energy, grid, queries, sampled mesh, report.
void finish(const Fit_options& o, const Sites& sites, const Fitted& fitted, Timings& timings,
            const Optimization_report& optimization) {
  Json_object report;
  report.add("command", o.command).add("input", o.input);
  if (o.triangles.empty())
    report.add_null("triangles_file");
  else
    report.add("triangles_file", o.triangles);
  report.add("mode", DDT::choice_name(sites.mode));
  if (sites.value_column.empty())
    report.add_null("value_column");
  else
    report.add("value_column", sites.value_column);
  report.add("triangulation", fitted.triangulation).add("gradients", fitted.gradients);
  if (fitted.gradient_status)
    report.add("gradient_status", status_name(*fitted.gradient_status));
  else
    report.add_null("gradient_status");
  if (o.gradients == Gradient_mode::global_energy)
    report.add("sliver_circle_ratio", o.sliver_circle_ratio);
  report.add("extrapolation", DDT::choice_name(o.extrapolation))
      .add("vertices", sites.points.size())
      .add("triangles", fitted.number_of_triangles);

  double energy = 0;
  if (optimization.energy_after) {
    energy = *optimization.energy_after;
  } else {
    Timed_stage stage("thin-plate energy", timings.energy);
    energy = fitted.energy();
    stage.done();
  }
  report.add("energy", energy)
      .add("min_angle_deg", optimization.min_angle_after
                                ? *optimization.min_angle_after
                                : min_angle_in_pieces(sites, fitted.for_each_triangle));
  if (optimization.present)
    report.add_members(optimization.members);

  std::size_t outside = 0;
  if (o.grid > 0)
    report.add("grid", evaluate_grid(o, sites, fitted, outside, timings));
  if (!o.query.empty())
    report.add("query", evaluate_queries(o, sites, fitted, outside, timings));
  report.add("outside_queries", outside);

  if (!o.mesh_out.empty()) {
    check_output_size(std::uint64_t(fitted.number_of_triangles) * o.subdivisions * o.subdivisions,
                      "triangles",
                      "--subdivisions " + std::to_string(o.subdivisions) + " on " +
                          std::to_string(fitted.number_of_triangles) + " triangles",
                      o.allow_large_output);
    Mesh sampled;
    Timed_stage sampling("sampling the surface", timings.sampling);
    fitted.sample(sampled, o.subdivisions);
    sampling.done(std::to_string(sampled.number_of_faces()) + " triangles");
    write_mesh(o.mesh_out, sampled);
    report.add("mesh_out", Json_object()
                               .add("file", o.mesh_out)
                               .add("subdivisions", o.subdivisions)
                               .add("vertices", std::size_t(sampled.number_of_vertices()))
                               .add("triangles", std::size_t(sampled.number_of_faces())));
  }
  if (!o.triangles_out.empty())
    write_triangles(o.triangles_out, fitted);

  Json_object seconds;
  seconds.add("triangulation", timings.triangulation).add("gradients", timings.gradients);
  if (optimization.present)
    seconds.add("optimization", timings.optimization);
  seconds.add("energy", timings.energy)
      .add("evaluation", timings.evaluation)
      .add("sampling", timings.sampling);
  report.add("seconds", seconds);
  const std::string text = report.str() + "\n";
  if (o.report.empty()) {
    std::cout << text;
    return;
  }
  write_text_file(o.report, text);
}

/// Receives the estimated gradients of the planar vertices, stored by row.
struct Row_gradient_map {
  typedef Planar_triangulation::Vertex_handle key_type;
  typedef Vector_2 value_type;
  typedef Vector_2& reference;
  typedef boost::writable_property_map_tag category;
  std::vector<Vector_2>* data;
  friend void put(const Row_gradient_map& map, key_type v, const Vector_2& g) {
    (*map.data)[v->info()] = g;
  }
};

typedef DDT::Clough_tocher_interpolant_2<Planar_triangulation, Planar_row_map<double>,
                                         Planar_row_map<Vector_2>>
    Planar_interpolant;

} // namespace

void scale_sites(Sites& sites) {
  const double half = half_extent(sites.points), extent = 2 * half; // may be inf
  if (!(half > 0) || (half >= std::ldexp(1.0, -41) && half <= std::ldexp(1.0, 39)))
    return;
  // scaled extent in [1, 4); an even exponent keeps square roots exact images too:
  // sqrt(4^k x) = 2^k sqrt(x)
  int c = std::ilogb(half) + 1;
  if (c % 2 != 0)
    --c;
  std::vector<Point_3> points;
  for (std::size_t i = 0; i < sites.points.size(); ++i) {
    double x[3];
    for (int k = 0; k < 3; ++k) {
      const std::optional<double> scaled = exactly_scaled(sites.points[i][k], -c);
      if (!scaled)
        refuse_scaling(sites, i, std::string("coordinate ") + "xyz"[k], sites.points[i][k], -c,
                       extent);
      x[k] = *scaled;
    }
    points.emplace_back(x[0], x[1], x[2]);
  }
  // Values scale with the coordinates when they can (gradients, angles and energies are then
  // unchanged); otherwise the gradients take the whole factor.
  const int v = sites.mode == Mode::parametric || values_scale_exactly(sites.values, -c) ? c : 0;
  for (std::size_t i = 0; i < sites.values.size(); ++i) {
    sites.values[i] = *exactly_scaled(sites.values[i], -v);
    if (sites.gradients.empty()) // estimated later, from the scaled data
      continue;
    double g[3];
    for (int k = 0; k < 3; ++k) {
      const std::optional<double> scaled = exactly_scaled(sites.gradients[i][k], c - v);
      if (!scaled)
        refuse_scaling(sites, i, std::string("gradient component f") + "xyz"[k],
                       sites.gradients[i][k], c - v, extent);
      g[k] = *scaled;
    }
    sites.gradients[i] = Vector_3(g[0], g[1], g[2]);
  }
  sites.points = std::move(points);
  sites.scaling.coordinate_exponent = c;
  sites.scaling.value_exponent = v;
}

double input_energy(const Sites& sites, double energy) {
  const double e = sites.scaling.energy_to_input(energy);
  if (std::isfinite(e))
    return e;
  const std::string message = "the thin-plate energy of the spline exceeds the largest double (" +
                              format_double(std::numeric_limits<double>::max()) +
                              "): the values or gradients are too large for the extent of the "
                              "sites";
  if (sites.origin.path.empty())
    throw Input_error(message);
  throw Input_error(sites.origin.path, 0, message);
}

namespace {

bool is_finite(const Vector_2& g) { return std::isfinite(g.x()) && std::isfinite(g.y()); }
bool is_finite(const Vector_3& g) {
  return std::isfinite(g.x()) && std::isfinite(g.y()) && std::isfinite(g.z());
}

/// Whatever an estimator reports, a gradient that is not finite is never `ok`: all gradients
/// become zero and the status says so (the fallback documented for `non_finite_result`).
template <class Vector>
DDT::Gradient_estimation_status finite_or_zero(DDT::Gradient_estimation_status status,
                                               std::vector<Vector>& gradients) {
  for (const Vector& g : gradients)
    if (!is_finite(g)) {
      std::fill(gradients.begin(), gradients.end(), CGAL::NULL_VECTOR);
      return DDT::Gradient_estimation_status::non_finite_result;
    }
  return status;
}

} // namespace

void warn_about_status(Gradient_mode mode, DDT::Gradient_estimation_status status) {
  if (status == DDT::Gradient_estimation_status::ok ||
      status == DDT::Gradient_estimation_status::stabilized)
    return;
  std::cerr << "warning: --gradients " << DDT::choice_name(mode) << ": " << status_name(status)
            << " (" << DDT::status_message(status)
            << "); a gradient was still written for every vertex\n";
}

DDT::Gradient_estimation_status estimate_planar_gradients(const Fit_options& o,
                                                          const Planar_triangulation& tr,
                                                          const Sites& sites,
                                                          std::vector<Vector_2>& gradients) {
  gradients.assign(sites.points.size(), Vector_2(0, 0));
  const Planar_row_map<double> values{&sites.values};
  const Row_gradient_map out{&gradients};
  DDT::Gradient_estimation_status status = DDT::Gradient_estimation_status::ok;
  // on all cores (--threads): the estimators' results do not depend on the threads
  const Gradient_mode mode = o.gradients;
  switch (mode) {
  case Gradient_mode::local:
    status = DDT::estimate_gradients_local_fit<CGAL::Parallel_if_available_tag>(tr, values, out);
    break;
  case Gradient_mode::global_energy:
    status = DDT::estimate_gradients_global_energy<CGAL::Parallel_if_available_tag>(
        tr, values, out, DDT::parameters::sliver_circle_ratio(o.sliver_circle_ratio));
    break;
  case Gradient_mode::global_curvature:
    status =
        DDT::estimate_gradients_minimum_curvature<CGAL::Parallel_if_available_tag>(tr, values, out);
    break;
  case Gradient_mode::given:
  case Gradient_mode::tangent_plane:
    CGAL_assertion(false); // rejected by read_sites()
    break;
  }
  status = finite_or_zero(status, gradients);
  warn_about_status(mode, status);
  return status;
}

void build_delaunay(const Sites& sites, Delaunay& dt) {
  std::vector<std::pair<Point_2, std::size_t>> points;
  for (std::size_t i = 0; i < sites.points.size(); ++i)
    points.emplace_back(Point_2(sites.points[i].x(), sites.points[i].y()), i);
  dt.insert(points.begin(), points.end());
  const std::size_t n = sites.points.size();
  if (dt.dimension() < 2)
    throw Input_error(sites.origin.line(0), 0,
                      "all " + std::to_string(n) + " sites (lines " +
                          std::to_string(sites.origin.lines.front()) + " to " +
                          std::to_string(sites.origin.lines.back()) +
                          ") are collinear: there is no triangle to fit on");
}

Triangle_list read_checked_triangles(const Fit_options& o, const Sites& sites, Mesh& mesh) {
  Triangle_list triangles = read_triangles(o.triangles, sites.points.size());
  check_triangles(triangles, sites.origin, [&](const Triangle& t) {
    return CGAL::collinear(sites.points[t[0]], sites.points[t[1]], sites.points[t[2]]);
  });
  mesh = build_mesh(sites.points, triangles);
  if (sites.mode == Mode::planar)
    check_planar_embedding(mesh, triangles);
  return triangles;
}

double min_angle_degrees(const Sites& sites, const std::vector<Triangle>& triangles) {
  auto min_angle_of = [&](std::size_t begin, std::size_t end, double min_angle) {
    for (std::size_t i = begin; i < end; ++i)
      for (int k = 0; k < 3; ++k) {
        const Triangle& t = triangles[i];
        const Vector_3 u = sites.points[t[(k + 1) % 3]] - sites.points[t[k]];
        const Vector_3 v = sites.points[t[(k + 2) % 3]] - sites.points[t[k]];
        // atan2 stays accurate for angles near 0 and 180 degrees, unlike acos
        const double angle =
            std::atan2(std::sqrt(CGAL::cross_product(u, v).squared_length()), u * v);
        min_angle = std::min(min_angle, angle * 180 / CGAL_PI);
      }
    return min_angle;
  };
#ifdef CGAL_LINKED_WITH_TBB
  // The minimum does not depend on the order: the threads give the sequential result.
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, triangles.size(), 4096), 180.0,
      [&](const tbb::blocked_range<std::size_t>& r, double m) {
        return min_angle_of(r.begin(), r.end(), m);
      },
      [](double x, double y) { return std::min(x, y); });
#else
  return min_angle_of(0, triangles.size(), 180.0);
#endif
}

double min_angle_degrees(const Sites& sites, const Planar_triangulation& tr) {
  return min_angle_in_pieces(sites, [&](const auto& f) { for_each_planar_triangle(tr, f); });
}

std::vector<Triangle> triangles_of(const Planar_triangulation& tr) {
  std::vector<Triangle> triangles;
  for_each_planar_triangle(tr, [&](const Triangle& t) { triangles.push_back(t); });
  return triangles;
}

std::vector<Triangle> triangles_of(const Mesh& mesh) {
  std::vector<Triangle> triangles;
  for (Mesh::Face_index f : mesh.faces()) {
    Triangle t;
    int k = 0;
    for (Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      t[k++] = std::size_t(v);
    triangles.push_back(t);
  }
  return triangles;
}

void vertex_normal_projectors(const Mesh& mesh, std::vector<std::array<Vector_3, 3>>& projectors) {
  projectors = DDT::vertex_tangent_projectors<Vector_3>(mesh);
}

DDT::Gradient_estimation_status tangent_plane_gradients(const Mesh& mesh, const Sites& sites,
                                                        std::vector<Vector_3>& gradients) {
  gradients.assign(sites.points.size(), Vector_3(0, 0, 0));
  const DDT::Gradient_estimation_status status = finite_or_zero(
      DDT::estimate_gradients_tangent_plane<CGAL::Parallel_if_available_tag>(
          mesh, Mesh_row_map<double>{&sites.values},
          boost::make_iterator_property_map(gradients.begin(), get(CGAL::vertex_index, mesh))),
      gradients);
  warn_about_status(Gradient_mode::tangent_plane, status);
  return status;
}

Energy_value planar_energy_value(const Planar_triangulation& tr, const Sites& sites,
                                 const std::vector<Vector_2>& gradients) {
  const CGAL::Interval_nt<> e = Planar_interpolant(tr, Planar_row_map<double>{&sites.values},
                                                   Planar_row_map<Vector_2>{&gradients})
                                    .thin_plate_energy_enclosure<CGAL::Parallel_if_available_tag>();
  Energy_value r;
  r.lower = e.inf();
  r.upper = e.sup();
  // the midpoint, as thin_plate_energy() returns it
  r.reported = input_energy(
      sites, DDT::internal::energy_midpoint(CGAL::Interval_nt_advanced(e.inf(), e.sup())));
  r.to_input_exponent = sites.scaling.energy_exponent();
  return r;
}

double scalar_mesh_energy(const Mesh& mesh, const Sites& sites,
                          const std::vector<Vector_3>& gradients) {
  return input_energy(
      sites, DDT::Clough_tocher_interpolant_3<Mesh, Mesh_row_map<double>, Mesh_row_map<Vector_3>>(
                 mesh, Mesh_row_map<double>{&sites.values}, Mesh_row_map<Vector_3>{&gradients})
                 .thin_plate_energy<CGAL::Parallel_if_available_tag>());
}

std::vector<std::array<double, 3>> coordinates_of(const std::vector<Point_3>& points) {
  std::vector<std::array<double, 3>> coordinates;
  for (const Point_3& p : points)
    coordinates.push_back({{p.x(), p.y(), p.z()}});
  return coordinates;
}

namespace {

void store(double value, double* s) { *s = value; }
void store(const std::array<double, 3>& value, double* s) {
  std::copy(value.begin(), value.end(), s);
}

/// (s, sx, sy) in input units at the input point `q`, from a jet in scaled units; a gradient
/// that is not finite is an error.
void store_planar_jet(const Sites& sites, double value, double gx, double gy, const Point_3& q,
                      double* out) {
  // f_input(x) = 2^v f(2^-c x): gradients scale by 2^(v - c), exactly
  const int exponent = sites.scaling.value_exponent - sites.scaling.coordinate_exponent;
  out[0] = input_value(sites, value, q);
  out[1] = std::ldexp(gx, exponent);
  out[2] = std::ldexp(gy, exponent);
  if (!std::isfinite(out[1]) || !std::isfinite(out[2]))
    throw Input_error(sites.origin.path, 0,
                      "the spline's gradient at " + format_point(q, sites.mode) +
                          " is not a finite double");
}

/// Planar data on given triangles (a mesh in z = 0): the values and gradients (s, sx, sy) at
/// the queries, from the jets of the spline on each query's triangle.
template <class Interpolant>
void offer_planar_jets(const Fit_options& o, const Sites& sites, const Interpolant& interpolant,
                       Fitted& fitted) {
  fitted.jet_columns = {"s", "sx", "sy"};
  fitted.evaluate_jets = [&o, &sites, &interpolant](const std::vector<Point_3>& queries, double* s,
                                                    std::vector<Query_outcome>& outcomes) {
    for (std::size_t i = 0; i < queries.size(); ++i) {
      const std::optional<Point_3> scaled = scaled_query(sites, queries[i]);
      if (!scaled)
        throw Input_error(o.query, 0,
                          "query " + format_point(queries[i], sites.mode) +
                              " is too far from the sites for double precision");
      const typename Interpolant::Location location = interpolant.locate(*scaled);
      outcomes[i].inside = location.squared_distance == 0; // off the triangles: outside
      if (!outcomes[i].inside)
        continue;
      const typename Interpolant::Jet jet = interpolant.jet(location.face, location.point);
      store_planar_jet(sites, jet.value, jet.gradient.x(), jet.gradient.y(), queries[i], s + 3 * i);
    }
  };
}

/// The spline on a mesh whose vertex i is row i; Value is double (scalar data) or the three
/// coordinates (parametric mode).
template <class Value, class Gradient>
void fit_mesh(const Fit_options& o, const Sites& sites, const Mesh& mesh,
              const std::string& triangulation, const std::vector<Value>& values,
              const std::vector<Gradient>& gradients, const std::string& gradient_name,
              std::optional<DDT::Gradient_estimation_status> gradient_status, Timings& timings,
              const Optimization_report& optimization) {
  typedef DDT::Clough_tocher_interpolant_3<Mesh, Mesh_row_map<Value>, Mesh_row_map<Gradient>>
      Interpolant;
  const Interpolant interpolant(mesh, Mesh_row_map<Value>{&values},
                                Mesh_row_map<Gradient>{&gradients});

  Fitted fitted;
  fitted.triangulation = triangulation;
  fitted.gradients = gradient_name;
  fitted.gradient_status = gradient_status;
  const std::vector<Triangle> triangles = triangles_of(mesh);
  fitted.number_of_triangles = triangles.size();
  fitted.for_each_triangle = [&](const std::function<void(const Triangle&)>& f) {
    for (const Triangle& t : triangles)
      f(t);
  };
  fitted.value_columns = sites.mode == Mode::parametric ? std::vector<std::string>{"sx", "sy", "sz"}
                                                        : std::vector<std::string>{"s"};
  fitted.energy = [&] {
    return input_energy(sites,
                        interpolant.template thin_plate_energy<CGAL::Parallel_if_available_tag>());
  };
  auto evaluate_one = [&](const Point_3& q, double* s, Query_outcome& outcome) {
    const std::optional<Point_3> scaled = scaled_query(sites, q);
    if (!scaled)
      throw Input_error(o.query, 0,
                        "query " + format_point(q, sites.mode) +
                            " is too far from the sites for double precision");
    const typename Interpolant::Location location = interpolant.locate(*scaled);
    outcome.squared_distance = std::ldexp(CGAL::to_double(location.squared_distance),
                                          2 * sites.scaling.coordinate_exponent);
    // planar data: a query off the triangulation (its closest point is elsewhere) is outside;
    // decided in scaled units, where the distance cannot have underflowed to zero
    outcome.inside = !(sites.mode == Mode::planar && location.squared_distance != 0);
    if (!outcome.inside)
      return;
    store(interpolant.value(location.face, location.point), s);
    for (std::size_t k = 0; k < fitted.value_columns.size(); ++k)
      s[k] = input_value(sites, s[k], q);
  };
  // one query at a time: the closest-point search builds its tree on first use (not concurrent)
  fitted.evaluate = [&](const std::vector<Point_3>& queries, double* s,
                        std::vector<Query_outcome>& outcomes) {
    const std::size_t m = fitted.value_columns.size();
    for (std::size_t i = 0; i < queries.size(); ++i)
      evaluate_one(queries[i], s + i * m, outcomes[i]);
  };
  if constexpr (std::is_same<Value, double>::value)
    if (sites.mode == Mode::planar)
      offer_planar_jets(o, sites, interpolant, fitted);
  fitted.sample = [&](Mesh& out, std::size_t k) {
    interpolant.sample(out, k);
    if (sites.mode != Mode::planar) {
      sampled_mesh_to_input(sites, false, out);
      if (sites.mode == Mode::surface) {
        auto sampled = out.property_map<Vertex_index, double>("v:value").first;
        for (Vertex_index v : out.vertices())
          sampled[v] = input_value(sites, sampled[v], out.point(v));
      }
      return;
    }
    // planar data: the height field (x, y, s) instead of points of z = 0 carrying values
    auto sampled = out.property_map<Vertex_index, double>("v:value").first;
    for (Vertex_index v : out.vertices())
      out.point(v) = Point_3(out.point(v).x(), out.point(v).y(), sampled[v]);
    out.remove_property_map(sampled);
    sampled_mesh_to_input(sites, true, out);
  };
  finish(o, sites, fitted, timings, optimization);
}

} // namespace

void check_no_degenerate_triangles(const Mesh& mesh) {
  std::size_t degenerate = 0;
  for (auto f : mesh.faces()) {
    const auto h = mesh.halfedge(f);
    degenerate += CGAL::collinear(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                                  mesh.point(mesh.target(mesh.next(h))))
                      ? 1
                      : 0;
  }
  if (degenerate > 0)
    throw Input_error(std::to_string(degenerate) + " of " + std::to_string(mesh.number_of_faces()) +
                      " triangles have collinear vertices: the Clough-Tocher surface and its "
                      "thin-plate energy need proper triangles");
}

double parametric_mesh_energy(const Mesh& mesh,
                              const std::vector<std::array<Vector_3, 3>>& projectors) {
  check_no_degenerate_triangles(mesh);
  std::vector<std::array<double, 3>> coordinates;
  for (Vertex_index v : mesh.vertices())
    coordinates.push_back({{mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()}});
  typedef std::array<double, 3> Value;
  typedef std::array<Vector_3, 3> Gradient;
  // the values are the (scaled) coordinates themselves: the energy needs no unscaling
  return input_energy(
      Sites(), DDT::Clough_tocher_interpolant_3<Mesh, Mesh_row_map<Value>, Mesh_row_map<Gradient>>(
                   mesh, Mesh_row_map<Value>{&coordinates}, Mesh_row_map<Gradient>{&projectors})
                   .thin_plate_energy<CGAL::Parallel_if_available_tag>());
}

void fit_planar(const Fit_options& o, const Sites& sites, const Planar_triangulation& tr,
                const std::string& triangulation, const std::vector<Vector_2>& gradients,
                std::optional<DDT::Gradient_estimation_status> status, Timings& timings,
                const Optimization_report& optimization) {
  const Planar_interpolant interpolant(tr, Planar_row_map<double>{&sites.values},
                                       Planar_row_map<Vector_2>{&gradients},
                                       DDT::parameters::extrapolation(o.extrapolation));
  Fitted fitted;
  fitted.triangulation = triangulation;
  fitted.gradients = DDT::choice_name(o.gradients);
  fitted.gradient_status = status;
  fitted.number_of_triangles = tr.number_of_faces();
  fitted.for_each_triangle = [&](const std::function<void(const Triangle&)>& f) {
    for_each_planar_triangle(tr, f);
  };
  fitted.value_columns = {"s"};
  fitted.energy = [&] {
    return input_energy(sites, interpolant.thin_plate_energy<CGAL::Parallel_if_available_tag>());
  };
  // in Hilbert order on all cores (--threads); the results do not depend on the order
  auto scaled_queries = [&](const std::vector<Point_3>& queries, std::vector<Point_2>& scaled,
                            std::vector<std::size_t>& rows) {
    for (std::size_t i = 0; i < queries.size(); ++i) {
      const std::optional<Point_3> q = scaled_query(sites, queries[i]);
      if (q) {
        scaled.emplace_back(q->x(), q->y());
        rows.push_back(i);                                      // the query of each scaled point
      } else if (o.extrapolation != DDT::Extrapolation::none) { // far outside the convex hull
        throw Input_error(o.query, 0,
                          "query " + format_point(queries[i], sites.mode) +
                              " is too far from the sites to extrapolate in double precision");
      }
    }
  };
  fitted.evaluate = [&](const std::vector<Point_3>& queries, double* s,
                        std::vector<Query_outcome>& outcomes) {
    std::vector<Point_2> scaled;
    std::vector<std::size_t> rows;
    scaled_queries(queries, scaled, rows);
    std::vector<std::optional<double>> values;
    values.reserve(scaled.size());
    interpolant.values<CGAL::Parallel_if_available_tag>(scaled, std::back_inserter(values));
    for (std::size_t k = 0; k < rows.size(); ++k) {
      Query_outcome& outcome = outcomes[rows[k]];
      outcome.inside = bool(values[k]);
      if (values[k])
        s[rows[k]] = input_value(sites, *values[k], queries[rows[k]]);
    }
  };
  fitted.jet_columns = {"s", "sx", "sy"};
  fitted.evaluate_jets = [&](const std::vector<Point_3>& queries, double* s,
                             std::vector<Query_outcome>& outcomes) {
    std::vector<Point_2> scaled;
    std::vector<std::size_t> rows;
    scaled_queries(queries, scaled, rows);
    std::vector<std::optional<Planar_interpolant::Jet>> jets;
    jets.reserve(scaled.size());
    interpolant.jets<CGAL::Parallel_if_available_tag>(scaled, std::back_inserter(jets));
    for (std::size_t k = 0; k < rows.size(); ++k) {
      Query_outcome& outcome = outcomes[rows[k]];
      outcome.inside = bool(jets[k]);
      if (jets[k])
        store_planar_jet(sites, jets[k]->value, jets[k]->gradient.x(), jets[k]->gradient.y(),
                         queries[rows[k]], s + 3 * rows[k]);
    }
  };
  fitted.sample = [&](Mesh& mesh, std::size_t k) {
    interpolant.sample(mesh, k);
    sampled_mesh_to_input(sites, true, mesh);
  };
  finish(o, sites, fitted, timings, optimization);
}

void fit_scalar_mesh(const Fit_options& o, const Sites& sites, const Mesh& mesh,
                     const std::string& triangulation, const std::vector<Vector_3>& gradients,
                     std::optional<DDT::Gradient_estimation_status> status, Timings& timings,
                     const Optimization_report& optimization) {
  fit_mesh(o, sites, mesh, triangulation, sites.values, gradients, DDT::choice_name(o.gradients),
           status, timings, optimization);
}

void fit_parametric_mesh(const Fit_options& o, const Sites& sites, const Mesh& mesh,
                         const std::string& triangulation,
                         const std::vector<std::array<Vector_3, 3>>& projectors, Timings& timings,
                         const Optimization_report& optimization) {
  // Vector-valued data: the coordinates themselves, with the tangent-plane projector rows as
  // gradients, so that the spline reproduces the tangent planes given by the vertex normals.
  fit_mesh(o, sites, mesh, triangulation, coordinates_of(sites.points), projectors,
           "vertex-normal projectors", std::nullopt, timings, optimization);
}

namespace {

void fit_delaunay(const Fit_options& o, const Sites& sites) {
  Timings timings;
  Timed_stage triangulation("Delaunay triangulation", timings.triangulation);
  Delaunay dt;
  build_delaunay(sites, dt);
  triangulation.done(std::to_string(dt.number_of_faces()) + " triangles");

  std::vector<Vector_2> gradients;
  std::optional<DDT::Gradient_estimation_status> status;
  if (o.gradients == Gradient_mode::given) {
    for (const Vector_3& g : sites.gradients)
      gradients.emplace_back(g.x(), g.y());
  } else {
    Timed_stage stage("gradients (" + std::string(DDT::choice_name(o.gradients)) + ")",
                      timings.gradients);
    status = estimate_planar_gradients(o, dt, sites, gradients);
    stage.done();
  }
  fit_planar(o, sites, dt, "delaunay", gradients, status, timings, Optimization_report());
}

void fit_given_triangulation(const Fit_options& o, const Sites& sites) {
  Timings timings;
  Stopwatch watch;
  Mesh mesh;
  read_checked_triangles(o, sites, mesh);
  timings.triangulation = watch.seconds();

  watch = Stopwatch();
  if (sites.mode == Mode::parametric) {
    std::vector<std::array<Vector_3, 3>> projectors;
    vertex_normal_projectors(mesh, projectors);
    timings.gradients = watch.seconds();
    fit_parametric_mesh(o, sites, mesh, "given", projectors, timings, Optimization_report());
    return;
  }
  std::vector<Vector_3> gradients = sites.gradients;
  std::optional<DDT::Gradient_estimation_status> status;
  if (o.gradients == Gradient_mode::local) {
    // the planar estimators take a Triangulation_2; the local fit uses the nearest
    // neighbours, not the triangles, so the Delaunay triangulation of the sites serves
    Delaunay dt;
    build_delaunay(sites, dt);
    std::vector<Vector_2> planar;
    status = estimate_planar_gradients(o, dt, sites, planar);
    for (std::size_t i = 0; i < planar.size(); ++i)
      gradients[i] = Vector_3(planar[i].x(), planar[i].y(), 0);
  } else if (o.gradients == Gradient_mode::tangent_plane) {
    status = tangent_plane_gradients(mesh, sites, gradients);
  }
  timings.gradients = watch.seconds();
  fit_scalar_mesh(o, sites, mesh, "given", gradients, status, timings, Optimization_report());
}

} // namespace

int fit_command(const std::string& command, const std::vector<std::string>& args) {
  if (asks_for_help(args)) {
    std::cout << fit_usage(command);
    return 0;
  }
  Fit_options o = parse_fit_options(command, args);
  const Thread_limit threads(o.threads);
  Sites sites = read_sites(o);
  if (sites.mode != Mode::planar && o.triangles.empty())
    throw Input_error(o.input, sites.header_line,
                      "surface data needs --triangles FILE (the header has a column z)");
  if (sites.mode != Mode::planar && o.query_gradients)
    throw Input_error(o.input, sites.header_line,
                      "--query-gradients needs planar data (x,y,...), but the header has a "
                      "column z");
  if (sites.mode != Mode::planar && o.grid > 0)
    throw Input_error(o.input, sites.header_line,
                      "--grid needs planar data (x,y,...), but the header has a column z");
  check_distinct_sites(sites);
  scale_sites(sites);
  if (o.optimization.enabled)
    optimize_and_fit(o, sites);
  else if (o.triangles.empty())
    fit_delaunay(o, sites);
  else
    fit_given_triangulation(o, sites);
  return 0;
}

} // namespace ddt
