// `ddt reconstruct`: a point cloud of a disk-like surface becomes (1) a meshless
// parameterization, (2) a triangulation of the samples (the Delaunay triangulation of the
// parameter points, lifted), (3) a fairer triangulation by edge swaps, (4) a mesh
// parameterization through CGAL, (5) a regular remesh in the parameter domain and (6) a smooth
// surface: a cubic B-spline fitted variationally or interpolating the quad remesh, or the C1
// Clough-Tocher surface over the optimized triangulation. Each stage is timed and reported.
#include "reconstruct.h"

#include "errors.h"
#include "fit_pipeline.h"
#include "json_report.h"
#include "options.h"
#include "point_cloud_io.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Clough_tocher_interpolant_3.h>
#include <CGAL/Data_dependent_triangulation/Discrete_curvature_criterion_3.h>
#include <CGAL/Data_dependent_triangulation/Thin_plate_energy_criterion_3.h>
#include <CGAL/Tensor_product_bspline_surface_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/fit_bspline_surface.h>
#include <CGAL/flip_border_chords.h>
#include <CGAL/meshless_parameterization.h>
#include <CGAL/optimize_triangle_mesh.h>
#include <CGAL/parameterize_disk_mesh.h>
#include <CGAL/remesh_in_parameter_domain.h>
#include <CGAL/triangulate_parameterized_points.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

namespace ddt {

namespace {

// The independent per-sample work of the pipeline (neighbourhoods, local rings) uses all cores
// when oneTBB is linked; the results are those of the sequential run bit for bit.
typedef CGAL::Parallel_if_available_tag Concurrency;

enum class Flip_criterion {
  none,
  mean_curvature,
  gaussian_curvature,
  absolute_curvature,
  total_curvature,
  energy
};
enum class Surface_kind { bspline_fit, bspline_interpolation, clough_tocher };

template <class E> struct Named {
  const char* name;
  E value;
};

const Named<DDT::Meshless_weights> weight_names[] = {
    {"shape-preserving", DDT::Meshless_weights::shape_preserving},
    {"mean-value", DDT::Meshless_weights::mean_value},
    {"uniform", DDT::Meshless_weights::uniform},
    {"inverse-distance", DDT::Meshless_weights::inverse_distance}};
const Named<Flip_criterion> flip_names[] = {
    {"mean-curvature", Flip_criterion::mean_curvature},
    {"gaussian-curvature", Flip_criterion::gaussian_curvature},
    {"absolute-curvature", Flip_criterion::absolute_curvature},
    {"total-curvature", Flip_criterion::total_curvature},
    {"energy", Flip_criterion::energy},
    {"none", Flip_criterion::none}};
const Named<DDT::Mesh_parameterization_method> method_names[] = {
    {"mean-value", DDT::Mesh_parameterization_method::mean_value},
    {"tutte", DDT::Mesh_parameterization_method::tutte_barycentric},
    {"conformal", DDT::Mesh_parameterization_method::discrete_conformal},
    {"authalic", DDT::Mesh_parameterization_method::discrete_authalic},
    {"iterative-authalic", DDT::Mesh_parameterization_method::iterative_authalic},
    {"lscm", DDT::Mesh_parameterization_method::lscm},
    {"arap", DDT::Mesh_parameterization_method::arap}};
const Named<DDT::Remesh_pattern> remesh_names[] = {
    {"grid", DDT::Remesh_pattern::quad_grid},
    {"subdivision", DDT::Remesh_pattern::triangle_subdivision},
    {"triangle", DDT::Remesh_pattern::inscribed_triangle_subdivision}};
const Named<Surface_kind> surface_names[] = {
    {"bspline-fit", Surface_kind::bspline_fit},
    {"bspline-interpolation", Surface_kind::bspline_interpolation},
    {"clough-tocher", Surface_kind::clough_tocher}};

template <class E, std::size_t N>
E parse_choice(const Options& options, const std::string& option, const Named<E> (&names)[N]) {
  const std::string value = options.get(option, names[0].name);
  std::string all;
  for (const Named<E>& n : names) {
    if (value == n.name)
      return n.value;
    all += (all.empty() ? "" : ", ") + std::string(n.name);
  }
  throw Input_error("unknown value '" + value + "' for " + option + ": expected " + all);
}

template <class E, std::size_t N> const char* name_of(E value, const Named<E> (&names)[N]) {
  for (const Named<E>& n : names)
    if (n.value == value)
      return n.name;
  return "";
}

double parse_number(const Options& options, const std::string& option, double fallback, double low,
                    double high) {
  if (!options.has(option))
    return fallback;
  double x;
  if (!parse_double(options.get(option), x) || !std::isfinite(x) || x < low || x > high)
    throw Input_error("option " + option + " needs a number between " + format_double(low) +
                      " and " + format_double(high) + ", got '" + options.get(option) + "'");
  return x;
}

struct Reconstruct_options {
  std::string input, mesh_out, uv_out, remesh_out, surface_out, control_net_out, report, reference;
  std::size_t neighbours = 16;
  DDT::Meshless_weights weights = DDT::Meshless_weights::shape_preserving;
  double power = 1;
  DDT::Parameter_domain_border border = DDT::Parameter_domain_border::square;
  Flip_criterion flips = Flip_criterion::mean_curvature;
  DDT::Mesh_parameterization_method method = DDT::Mesh_parameterization_method::mean_value;
  DDT::Remesh_pattern remesh = DDT::Remesh_pattern::quad_grid;
  std::size_t remesh_resolution = 0; // 0: chosen from the number of samples
  std::size_t area_smoothing = 0;
  Surface_kind surface = Surface_kind::bspline_fit;
  std::size_t control_points = 0; // 0: chosen from the number of samples
  std::optional<double> smoothing, relative_smoothing;
  std::size_t surface_samples = 65;
  bool allow_large_output = false; // outputs beyond default_output_limit
  bool quiet = false;
};

const char* const reconstruct_usage_text =
    "usage: ddt reconstruct --input CLOUD [options]\n"
    "\n"
    "From a point cloud sampled on a disk-like surface to a triangulation of the samples, a\n"
    "regular remesh and a smooth surface (Hormann's pipeline): meshless parameterization\n"
    "(Floater-Reimers), Delaunay triangulation of the parameter points lifted to the samples,\n"
    "edge swaps that lower a discrete curvature (or the Clough-Tocher energy), mesh\n"
    "parameterization through CGAL, remeshing in the parameter domain, and a cubic B-spline\n"
    "surface (or the C1 Clough-Tocher surface of the triangulation).\n"
    "\n"
    "input and output:\n"
    "  --input FILE            the samples: .xyz (x y z [nx ny nz] per line), .csv (header "
    "x,y,z),\n"
    "                          or the vertices of an .off / .ply file (faces are not used)\n"
    "  --mesh-out FILE         the optimized triangulation of the samples (every sample a vertex)\n"
    "  --uv-out FILE           the optimized triangulation in the parameter domain (x = u,\n"
    "                          y = v, z = 0), after the mesh parameterization\n"
    "  --remesh-out FILE       the regular remesh\n"
    "  --surface-out FILE      the smooth surface, sampled\n"
    "  --control-net-out FILE  the B-spline control net (quads)\n"
    "                          (every mesh as .off, .ply, .obj, .stl or .vtk, by the extension)\n"
    "  --report FILE.json      measures and timings of every stage\n"
    "  --reference MESH        a mesh of the true surface: distances of the result to it\n"
    "  --quiet                 no progress display on stderr\n"
    "\n"
    "meshless parameterization:\n"
    "  --neighbours K          nearest neighbours per sample (default 16, at least 3)\n"
    "  --weights W             shape-preserving (default), mean-value, uniform, inverse-distance\n"
    "  --power P               inverse-distance power (default 1: chord length; 0.5 centripetal)\n"
    "\n"
    "triangulation and mesh parameterization:\n"
    "  --flips C               mean-curvature (default), gaussian-curvature, absolute-curvature,\n"
    "                          total-curvature, energy (Clough-Tocher thin-plate), none\n"
    "  --parameterization M    mean-value (default), tutte, conformal, authalic,\n"
    "                          iterative-authalic (fixed border), lscm, arap (free border)\n"
    "  --border B              square (default) or circle: the parameter domain of the\n"
    "                          meshless and of the fixed-border mesh parameterizations\n"
    "\n"
    "remeshing:\n"
    "  --remesh R              grid (quads on the unit square), subdivision (1-to-4 splits of\n"
    "                          the two triangles of the unit square), both for a square border\n"
    "                          (default grid), or triangle (1-to-4 splits of a triangle\n"
    "                          inscribed in the domain; default for --border circle, lscm, arap)\n"
    "  --remesh-resolution N   grid vertices per side (default from the number of samples) or\n"
    "                          subdivision levels (default 5)\n"
    "  --area-smoothing N      iterations of area-equalizing smoothing of the planar remesh\n"
    "\n"
    "smooth surface:\n"
    "  --surface S             bspline-fit (default: least squares + mu * thin-plate energy),\n"
    "                          bspline-interpolation (of the quad remesh), clough-tocher\n"
    "  --control-points N      control points per side of the B-spline fit (default from the\n"
    "                          number of samples)\n"
    "  --smoothing MU          mu of the fit (default: from --relative-smoothing)\n"
    "  --relative-smoothing L  mu = L m for m samples: the mean squared residual plus L times\n"
    "                          the thin-plate energy (default 1e-6 (8 h)^4, h = 1/(N - 3) the\n"
    "                          knot spacing of the N x N net: less smoothing on finer nets, so\n"
    "                          that the surface converges as the samples densify)\n"
    "  --surface-samples N     samples per side of the output B-spline surface (default 65); for\n"
    "                          clough-tocher, subdivisions of each triangle (default 4)\n"
    "  --allow-large-output    write a remesh or surface of more than 10^7 vertices or\n"
    "                          triangles (refused by default: a typo should not fill the disk)\n"
    "\n"
    "Exit status: 0 on success, 2 on bad usage or input (closed or several surfaces, too few\n"
    "points, NaN, duplicates, ...), 1 on an internal error.\n";

Reconstruct_options parse_reconstruct_options(const std::vector<std::string>& args) {
  const std::string program = "ddt reconstruct";
  const Options options(program, args,
                        {"--input",
                         "--mesh-out",
                         "--uv-out",
                         "--remesh-out",
                         "--surface-out",
                         "--control-net-out",
                         "--report",
                         "--reference",
                         "--neighbours",
                         "--weights",
                         "--power",
                         "--border",
                         "--flips",
                         "--parameterization",
                         "--remesh",
                         "--remesh-resolution",
                         "--area-smoothing",
                         "--surface",
                         "--control-points",
                         "--smoothing",
                         "--relative-smoothing",
                         "--surface-samples"},
                        {"--quiet", "--allow-large-output"});
  Reconstruct_options o;
  if (!options.has("--input"))
    throw Input_error(program + " needs --input FILE (see " + program + " --help)");
  o.input = options.get("--input");
  o.mesh_out = options.get("--mesh-out");
  o.uv_out = options.get("--uv-out");
  o.remesh_out = options.get("--remesh-out");
  o.surface_out = options.get("--surface-out");
  o.control_net_out = options.get("--control-net-out");
  o.report = options.get("--report");
  o.reference = options.get("--reference");
  o.quiet = options.has("--quiet");
  o.allow_large_output = options.has("--allow-large-output");
  o.neighbours = options.get_integer("--neighbours", 3, 200, 16);
  o.weights = parse_choice(options, "--weights", weight_names);
  o.power = parse_number(options, "--power", 1, 0, 10);
  if (options.has("--power") && o.weights != DDT::Meshless_weights::inverse_distance)
    throw Input_error("--power applies to --weights inverse-distance only");
  const std::string border = options.get("--border", "square");
  if (border == "circle")
    o.border = DDT::Parameter_domain_border::circle;
  else if (border != "square")
    throw Input_error("unknown value '" + border + "' for --border: expected square, circle");
  o.flips = parse_choice(options, "--flips", flip_names);
  o.method = parse_choice(options, "--parameterization", method_names);
  // The grid and the subdivision of the square need a parameterization onto the whole unit
  // square; a circle border or a free border (lscm, arap) takes the inscribed triangle.
  const bool free_border = o.method == DDT::Mesh_parameterization_method::lscm ||
                           o.method == DDT::Mesh_parameterization_method::arap;
  const bool covers_square = !free_border && o.border == DDT::Parameter_domain_border::square;
  o.remesh = options.has("--remesh") || covers_square
                 ? parse_choice(options, "--remesh", remesh_names)
                 : DDT::Remesh_pattern::inscribed_triangle_subdivision;
  if (!covers_square && o.remesh != DDT::Remesh_pattern::inscribed_triangle_subdivision)
    throw Input_error(std::string("--remesh ") + name_of(o.remesh, remesh_names) +
                      " covers the unit square: it needs --border square and a fixed-border "
                      "--parameterization (use --remesh triangle)");
  o.remesh_resolution = options.get_integer(
      "--remesh-resolution", 1, o.remesh == DDT::Remesh_pattern::quad_grid ? 4097 : 11, 0);
  if (o.remesh == DDT::Remesh_pattern::quad_grid && options.has("--remesh-resolution") &&
      o.remesh_resolution < 2)
    throw Input_error("--remesh grid needs --remesh-resolution 2 or more");
  o.area_smoothing = options.get_integer("--area-smoothing", 0, 10000, 0);
  o.surface = parse_choice(options, "--surface", surface_names);
  if (o.surface == Surface_kind::bspline_interpolation &&
      o.remesh != DDT::Remesh_pattern::quad_grid)
    throw Input_error("--surface bspline-interpolation interpolates the quad remesh: it needs "
                      "--remesh grid");
  o.control_points = options.get_integer("--control-points", 4, 1024, 0);
  if (options.has("--control-points") && o.surface != Surface_kind::bspline_fit)
    throw Input_error("--control-points applies to --surface bspline-fit only");
  if (options.has("--smoothing") && options.has("--relative-smoothing"))
    throw Input_error("give --smoothing or --relative-smoothing, not both");
  if ((options.has("--smoothing") || options.has("--relative-smoothing")) &&
      o.surface != Surface_kind::bspline_fit)
    throw Input_error("--smoothing and --relative-smoothing apply to --surface bspline-fit only");
  if (options.has("--smoothing"))
    o.smoothing = parse_number(options, "--smoothing", 0, 0, 1e300);
  if (options.has("--relative-smoothing"))
    o.relative_smoothing = parse_number(options, "--relative-smoothing", 0, 0, 1e300);
  o.surface_samples =
      options.get_integer("--surface-samples", o.surface == Surface_kind::clough_tocher ? 1 : 2,
                          4097, o.surface == Surface_kind::clough_tocher ? 4 : 65);
  if (o.remesh == DDT::Remesh_pattern::quad_grid)
    check_output_size(std::uint64_t(o.remesh_resolution) * o.remesh_resolution, "grid vertices",
                      "--remesh-resolution " + std::to_string(o.remesh_resolution),
                      o.allow_large_output);
  if (o.surface != Surface_kind::clough_tocher)
    check_output_size(std::uint64_t(o.surface_samples) * o.surface_samples, "surface vertices",
                      "--surface-samples " + std::to_string(o.surface_samples),
                      o.allow_large_output);
  const std::pair<const char*, const std::string*> outputs[] = {
      {"--mesh-out", &o.mesh_out},
      {"--uv-out", &o.uv_out},
      {"--remesh-out", &o.remesh_out},
      {"--surface-out", &o.surface_out},
      {"--control-net-out", &o.control_net_out}};
  for (const auto& out : outputs)
    if (!out.second->empty())
      check_mesh_output_name(out.first, *out.second);
  if (!o.control_net_out.empty() && o.surface == Surface_kind::clough_tocher)
    throw Input_error("--control-net-out needs a B-spline --surface");
  return o;
}

/// Progress on stderr and the report's timings and memory, stage by stage.
class Stages {
public:
  explicit Stages(bool quiet) : quiet_(quiet) {}
  Stages(const Stages&) = delete;
  Stages& operator=(const Stages&) = delete;
  // A stage left by an exception ends its progress line: the error then starts a line of its own.
  ~Stages() {
    if (open_ && !quiet_)
      std::cerr << " failed\n";
  }
  void begin(const std::string& name) {
    name_ = name;
    open_ = true;
    watch_ = Stopwatch();
    if (!quiet_)
      std::cerr << "[" << ++count_ << "] " << name << " ..." << std::flush;
  }
  void end() {
    open_ = false;
    const double s = watch_.seconds();
    seconds_.add(name_, s);
    memory_.add(name_, peak_memory_megabytes());
    total_ += s;
    if (!quiet_)
      std::cerr << " " << format_double(std::round(s * 1000) / 1000) << " s\n";
  }
  Json_object seconds() const {
    Json_object out = seconds_;
    out.add("total", total_);
    return out;
  }
  const Json_object& memory() const { return memory_; }

  /// The peak resident memory of the process so far (Linux' VmHWM), in MB; NaN elsewhere.
  static double peak_memory_megabytes() {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
      if (line.compare(0, 6, "VmHWM:") == 0)
        return std::strtod(line.c_str() + 6, nullptr) / 1024.;
    return std::nan("");
  }

private:
  bool quiet_;
  bool open_ = false;
  std::size_t count_ = 0;
  std::string name_;
  Stopwatch watch_;
  Json_object seconds_, memory_;
  double total_ = 0;
};

struct Distances {
  double rms = 0, max = 0;
};

/// Distances from `points` to the triangles of `mesh` (exact closest points of an AABB tree).
template <class PointRange> Distances distances_to(const PointRange& points, const Mesh& mesh) {
  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> Tree;
  Tree tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.accelerate_distance_queries();
  Distances d;
  double sum = 0;
  std::size_t n = 0;
  for (const Point_3& p : points) {
    const double s = CGAL::to_double(tree.squared_distance(p));
    sum += s;
    d.max = (std::max)(d.max, std::sqrt(s));
    ++n;
  }
  d.rms = n ? std::sqrt(sum / double(n)) : 0;
  return d;
}

Json_object distances_json(const Distances& d) {
  return Json_object().add("rms", d.rms).add("max", d.max);
}

std::string meshless_hint(DDT::Meshless_parameterization_status status) {
  switch (status) {
  case DDT::Meshless_parameterization_status::boundary_not_found:
    return " (is the surface closed, or does it have holes? the pipeline needs one disk-like "
           "surface)";
  case DDT::Meshless_parameterization_status::disconnected_neighbourhood_graph:
    return " (several surfaces, or too few --neighbours for the sampling)";
  case DDT::Meshless_parameterization_status::too_few_neighbours:
    return " (raise --neighbours)";
  default:
    return "";
  }
}

/// The default number of B-spline control points per side: about one per two samples, within
/// [4, 128].
std::size_t default_control_points(std::size_t samples) {
  const double c = std::round(std::sqrt(double(samples) / 2.));
  return std::size_t(std::clamp(c, 4., 128.));
}

/// The default grid remesh resolution: about as many grid vertices as samples, within [9, 257].
std::size_t default_grid_resolution(std::size_t samples) {
  return std::size_t(std::clamp(std::round(std::sqrt(double(samples))), 9., 257.));
}

/// Tells the user what the input holds that the pipeline does not use (faces, normals, ...).
void note_unused_input(const std::string& input, const Point_cloud<Point_3>& cloud) {
  if (cloud.ignored_faces > 0)
    std::cerr << "\nnote: " << input << ": " << cloud.ignored_faces
              << " faces not used (the samples are the vertices)";
  if (cloud.ignored_normals)
    std::cerr << "\nnote: " << input << ": normals not used";
  if (!cloud.ignored.empty())
    std::cerr << "\nnote: " << input << ": not used: " << join(cloud.ignored, ", ");
}

/// Refuses a Clough-Tocher surface beyond the output limit before the pipeline runs: a disk
/// triangulation of n vertices has fewer than 2n triangles, each sampled as K^2.
void check_clough_tocher_surface_size(const Reconstruct_options& o, std::size_t n) {
  if (o.surface == Surface_kind::clough_tocher)
    check_output_size(2 * std::uint64_t(n) * o.surface_samples * o.surface_samples,
                      "surface triangles (up to)",
                      "--surface-samples " + std::to_string(o.surface_samples) + " on " +
                          std::to_string(n) + " samples",
                      o.allow_large_output);
}

typedef Mesh::Property_map<Vertex_index, Point_2> UV_map;

/// (1) The meshless parameterization of the samples, reported.
std::vector<Point_2> meshless_stage(const Reconstruct_options& o, Stages& stages,
                                    const std::vector<Point_3>& points, Json_object& report) {
  stages.begin("meshless parameterization");
  std::vector<Point_2> uv;
  const auto meshless = DDT::meshless_parameterize<Concurrency>(
      points, uv,
      DDT::parameters::number_of_neighbours(
          o.neighbours,
          DDT::parameters::meshless_weights(
              o.weights, DDT::parameters::inverse_distance_power(
                             o.power, DDT::parameters::parameter_domain_border(o.border)))));
  if (meshless.status != DDT::Meshless_parameterization_status::success)
    throw Input_error(o.input, 0,
                      std::string("meshless parameterization failed (") +
                          DDT::to_string(meshless.status) + "): " + meshless.message +
                          meshless_hint(meshless.status));
  stages.end();
  // Folded local rings mean that the neighbourhoods do not see one sheet of surface (noise
  // comparable to the sample spacing, or too few neighbours): say so, the result may be poor.
  if (!o.quiet &&
      100 * meshless.number_of_flipped_local_triangles > meshless.number_of_local_triangles)
    std::cerr << "warning: the parameterization folds "
              << meshless.number_of_flipped_local_triangles << " of "
              << meshless.number_of_local_triangles
              << " local triangles: is the noise comparable to the sample spacing? (smooth or "
                 "thin out the samples, or raise --neighbours)\n";
  report.add(
      "meshless_parameterization",
      Json_object()
          .add("neighbours", o.neighbours)
          .add("weights", name_of(o.weights, weight_names))
          .add("power", o.power)
          .add("border", o.border == DDT::Parameter_domain_border::square ? "square" : "circle")
          .add("boundary_points", meshless.boundary.size())
          .add("local_triangles", meshless.number_of_local_triangles)
          .add("flipped_local_triangles", meshless.number_of_flipped_local_triangles));
  return uv;
}

/// (3) Edge swaps of the chosen criterion on `mesh`, then the border chords swapped away: what
/// goes into the report's `edge_swaps`. `projectors` receives the vertex normal projectors when
/// the energy criterion computes them.
Json_object edge_swap_stage(const Reconstruct_options& o, Stages& stages, Mesh& mesh,
                            const std::vector<Point_3>& points,
                            std::vector<std::array<Vector_3, 3>>& projectors) {
  Sites sites; // the samples as parametric data (for the energy and the angle measures)
  sites.mode = Mode::parametric;
  sites.points = points;
  const double min_angle_before = min_angle_degrees(sites, triangles_of(mesh));
  Json_object flips;
  flips.add("criterion", name_of(o.flips, flip_names));
  if (o.flips != Flip_criterion::none) {
    stages.begin("edge swaps");
    DDT::Flip_statistics statistics;
    double cost_before = 0, cost_after = 0;
    if (o.flips == Flip_criterion::energy) {
      vertex_normal_projectors(mesh, projectors);
      const std::vector<std::array<double, 3>> coordinates = coordinates_of(points);
      const Mesh_row_map<std::array<double, 3>> values{&coordinates};
      const Mesh_row_map<std::array<Vector_3, 3>> gradients{&projectors};
      DDT::Thin_plate_energy_criterion_3<K, decltype(values), decltype(gradients)> criterion(
          values, gradients);
      cost_before = parametric_mesh_energy(mesh, projectors);
      statistics = DDT::optimize_triangle_mesh(mesh, criterion);
      cost_after = parametric_mesh_energy(mesh, projectors);
    } else {
      const DDT::Discrete_curvature_cost cost =
          o.flips == Flip_criterion::mean_curvature
              ? DDT::Discrete_curvature_cost::absolute_mean_curvature
          : o.flips == Flip_criterion::gaussian_curvature
              ? DDT::Discrete_curvature_cost::absolute_gaussian_curvature
          : o.flips == Flip_criterion::absolute_curvature
              ? DDT::Discrete_curvature_cost::absolute_curvature
              : DDT::Discrete_curvature_cost::total_curvature;
      DDT::Discrete_curvature_criterion_3<Mesh> criterion(mesh, cost);
      cost_before = criterion.global_cost();
      statistics = DDT::optimize_triangle_mesh(mesh, criterion);
      cost_after = criterion.global_cost();
    }
    stages.end();
    flips.add("swaps", statistics.number_of_swaps)
        .add("cost_before", cost_before)
        .add("cost_after", cost_after)
        .add("invalid_candidates", statistics.number_of_invalid_candidates);
  }
  // Chords (interior edges joining two border vertices) would give degenerate triangles on the
  // straight sides of a square border: swap them away.
  const std::size_t chords_left = DDT::flip_border_chords(mesh);
  if (chords_left > 0 && !o.quiet)
    std::cerr << "warning: " << chords_left
              << " interior edges join two border samples and cannot be swapped\n";
  flips.add("border_chords_left", chords_left);
  flips.add("min_angle_deg_before", min_angle_before)
      .add("min_angle_deg_after", min_angle_degrees(sites, triangles_of(mesh)));
  return flips;
}

/// (4) The mesh parameterization through CGAL, reported (and written with --uv-out).
UV_map mesh_parameterization_stage(const Reconstruct_options& o, Stages& stages, Mesh& mesh,
                                   Json_object& report) {
  stages.begin("mesh parameterization");
  UV_map uv_map = mesh.add_property_map<Vertex_index, Point_2>("v:uv", Point_2(0, 0)).first;
  const auto parameterization = DDT::parameterize_disk_mesh(
      mesh, uv_map, o.method, DDT::parameters::parameter_domain_border(o.border));
  if (parameterization.status != DDT::Mesh_parameterization_status::success &&
      parameterization.status != DDT::Mesh_parameterization_status::flipped_triangles)
    throw Input_error(std::string("mesh parameterization (") + name_of(o.method, method_names) +
                      ") failed: " + parameterization.message);
  stages.end();
  // Not fatal: the remesh still lifts through the uv triangles; the report says how many fold.
  if (parameterization.status == DDT::Mesh_parameterization_status::flipped_triangles)
    std::cerr << "warning: " << parameterization.message << "\n";
  const auto& distortion = parameterization.distortion;
  report.add("mesh_parameterization",
             Json_object()
                 .add("method", name_of(o.method, method_names))
                 .add("mean_angle_distortion_deg", distortion.mean_angle_distortion_deg)
                 .add("max_angle_distortion_deg", distortion.max_angle_distortion_deg)
                 .add("mean_area_distortion", distortion.mean_area_distortion)
                 .add("max_area_distortion", distortion.max_area_distortion)
                 .add("l2_stretch", distortion.l2_stretch)
                 .add("flipped_triangles", distortion.flipped_triangles));
  if (!o.uv_out.empty()) {
    Mesh planar = mesh;
    for (Vertex_index v : planar.vertices())
      planar.point(v) = Point_3(get(uv_map, v).x(), get(uv_map, v).y(), 0);
    write_mesh(o.uv_out, planar);
  }
  return uv_map;
}

/// (5) The regular remesh in the parameter domain, reported (and written with --remesh-out).
DDT::Remesh_result<Point_3> remesh_stage(const Reconstruct_options& o, Stages& stages,
                                         const Mesh& mesh, const UV_map& uv_map, std::size_t n,
                                         Json_object& report) {
  stages.begin("remeshing");
  const std::size_t resolution = o.remesh_resolution > 0 ? o.remesh_resolution
                                 : o.remesh == DDT::Remesh_pattern::quad_grid
                                     ? default_grid_resolution(n)
                                     : 5;
  Mesh remesh;
  DDT::Remesh_result<Point_3> remeshed = DDT::remesh_in_parameter_domain(
      mesh, uv_map, remesh, o.remesh, resolution,
      DDT::parameters::area_equalizing_iterations(o.area_smoothing));
  if (remeshed.status != DDT::Remesh_status::success)
    throw Input_error("remeshing failed: " + remeshed.message);
  stages.end();
  report.add("remesh", Json_object()
                           .add("pattern", name_of(o.remesh, remesh_names))
                           .add("resolution", resolution)
                           .add("vertices", std::size_t(remesh.number_of_vertices()))
                           .add("faces", std::size_t(remesh.number_of_faces()))
                           .add("degenerate_uv_triangles", remeshed.degenerate_triangles)
                           .add("area_smoothing_iterations", o.area_smoothing)
                           .add("area_ratio_before", remeshed.area_ratio_before)
                           .add("area_ratio_after", remeshed.area_ratio_after)
                           .add("distance_to_triangulation",
                                distances_json(distances_to(remesh.points(), mesh))));
  if (!o.remesh_out.empty())
    write_mesh(o.remesh_out, remesh);
  return remeshed;
}

typedef DDT::Tensor_product_bspline_surface_3<K> Bspline;

/// The least-squares B-spline through the samples at their mesh parameters.
Bspline fitted_bspline(const Reconstruct_options& o, const std::vector<Point_3>& points,
                       const UV_map& uv_map, Json_object& surface_report) {
  const std::size_t n = points.size();
  std::vector<std::pair<double, double>> parameters(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point_2& q = get(uv_map, Vertex_index(Mesh::size_type(i)));
    parameters[i] = {q.x(), q.y()};
  }
  const std::size_t c = o.control_points > 0 ? o.control_points : default_control_points(n);
  // Default: lambda = 1e-6 (8 h)^4 for the knot spacing h = 1 / (c - 3), i.e. 1e-6 on an
  // 11 x 11 net and less on finer nets, so that the smoothing bias vanishes as the samples (and
  // with them the net) densify: the surface converges to the sampled one. A fixed lambda would
  // converge to the thin-plate smoothing spline of that lambda instead. lambda is a pure
  // number: the residuals and the energy (over the unit parameter square) both scale like the
  // square of the coordinates, so the fit does not depend on the extent of the cloud.
  const double lambda =
      o.relative_smoothing ? *o.relative_smoothing : 1e-6 * std::pow(8. / double(c - 3), 4);
  const auto fit =
      o.smoothing ? DDT::fit_bspline_surface<K>(parameters, points, c, c,
                                                DDT::parameters::smoothing_weight(*o.smoothing))
                  : DDT::fit_bspline_surface<K>(parameters, points, c, c,
                                                DDT::parameters::relative_smoothing(lambda));
  if (fit.status != DDT::Bspline_fit_status::success)
    throw Input_error("B-spline fit failed: " + fit.message);
  surface_report.add("control_points_u", c)
      .add("control_points_v", c)
      .add("relative_smoothing", o.smoothing ? std::nan("") : lambda)
      .add("smoothing_weight", fit.smoothing_weight)
      .add("rms_residual", fit.rms_residual)
      .add("max_residual", fit.max_residual);
  return fit.surface;
}

/// The B-spline interpolating the remesh grid.
Bspline interpolated_bspline(const DDT::Remesh_result<Point_3>& remeshed,
                             Json_object& surface_report) {
  // The remesh grid is stored by rows of equal v; the spline's first parameter is u.
  std::vector<Point_3> by_u(remeshed.grid.size());
  for (std::size_t j = 0; j < remeshed.rows; ++j)
    for (std::size_t i = 0; i < remeshed.cols; ++i)
      by_u[i * remeshed.rows + j] = remeshed.grid[j * remeshed.cols + i];
  Bspline bspline = DDT::interpolate_bspline_surface<K>(by_u, remeshed.cols, remeshed.rows);
  surface_report.add("control_points_u", bspline.number_of_control_points_u())
      .add("control_points_v", bspline.number_of_control_points_v());
  return bspline;
}

/// The C1 Clough-Tocher surface of the triangulation, sampled into `surface`: the coordinates as
/// vector-valued data whose gradients are the tangent-plane projectors of the vertex normals (as
/// `ddt fit` does for x,y,z data).
void clough_tocher_surface(const Reconstruct_options& o, const Mesh& mesh,
                           const std::vector<Point_3>& points,
                           std::vector<std::array<Vector_3, 3>>& projectors, Mesh& surface,
                           Json_object& surface_report) {
  check_no_degenerate_triangles(mesh);
  vertex_normal_projectors(mesh, projectors);
  const std::vector<std::array<double, 3>> coordinates = coordinates_of(points);
  typedef DDT::Clough_tocher_interpolant_3<Mesh, Mesh_row_map<std::array<double, 3>>,
                                           Mesh_row_map<std::array<Vector_3, 3>>>
      Interpolant;
  const Interpolant interpolant(mesh, Mesh_row_map<std::array<double, 3>>{&coordinates},
                                Mesh_row_map<std::array<Vector_3, 3>>{&projectors});
  interpolant.sample(surface, o.surface_samples);
  surface_report.add("thin_plate_energy", parametric_mesh_energy(mesh, projectors))
      .add("subdivisions", o.surface_samples);
}

/// (6) The smooth surface, sampled into `surface` (written with --surface-out, its control net
/// with --control-net-out).
Mesh smooth_surface_stage(const Reconstruct_options& o, Stages& stages, const Mesh& mesh,
                          const std::vector<Point_3>& points, const UV_map& uv_map,
                          const DDT::Remesh_result<Point_3>& remeshed,
                          std::vector<std::array<Vector_3, 3>>& projectors,
                          Json_object& surface_report) {
  stages.begin("smooth surface");
  Mesh surface;
  surface_report.add("kind", name_of(o.surface, surface_names));
  std::optional<Bspline> bspline;
  if (o.surface == Surface_kind::bspline_fit)
    bspline = fitted_bspline(o, points, uv_map, surface_report);
  else if (o.surface == Surface_kind::bspline_interpolation)
    bspline = interpolated_bspline(remeshed, surface_report);
  if (bspline) {
    bspline->sample(surface, o.surface_samples, o.surface_samples);
    surface_report.add("thin_plate_energy", bspline->simplified_thin_plate_energy())
        .add("samples_per_side", o.surface_samples);
  } else {
    clough_tocher_surface(o, mesh, points, projectors, surface, surface_report);
  }
  stages.end();
  surface_report.add("vertices", std::size_t(surface.number_of_vertices()))
      .add("triangles", std::size_t(surface.number_of_faces()));
  if (!o.surface_out.empty())
    write_mesh(o.surface_out, surface);
  if (!o.control_net_out.empty()) {
    Mesh net;
    bspline->control_net(net);
    write_mesh(o.control_net_out, net);
  }
  return surface;
}

/// Distances of the samples to the (sampled) smooth surface, and to and from a reference
/// surface; a non-finite distance is an error.
Distances distances_stage(const Reconstruct_options& o, Stages& stages,
                          const std::vector<Point_3>& points, const Mesh& surface,
                          const std::optional<Mesh>& reference, Json_object& surface_report,
                          Json_object& report) {
  stages.begin("distances");
  const Distances to_surface = distances_to(points, surface);
  // success means finite: a surface with a non-finite point is a failure, not a result
  if (!std::isfinite(to_surface.rms) || !std::isfinite(to_surface.max))
    throw Input_error("the smooth surface has non-finite points (distances to the samples: rms " +
                      format_double(to_surface.rms) + ", max " + format_double(to_surface.max) +
                      "); the input is too degenerate for the chosen --surface");
  report.add("rms_distance", to_surface.rms).add("max_distance", to_surface.max);
  report.add("surface", surface_report);
  if (reference) {
    report.add("reference", Json_object()
                                .add("file", o.reference)
                                .add("surface_to_reference",
                                     distances_json(distances_to(surface.points(), *reference)))
                                .add("reference_to_surface",
                                     distances_json(distances_to(reference->points(), surface))));
  }
  stages.end();
  return to_surface;
}

} // namespace

int reconstruct_command(const std::vector<std::string>& args) {
  for (const std::string& arg : args)
    if (arg == "--help" || arg == "-h") {
      std::cout << reconstruct_usage_text;
      return 0;
    }
  const Reconstruct_options o = parse_reconstruct_options(args);
  Stages stages(o.quiet);
  Json_object report;
  report.add("command", "reconstruct").add("input", o.input);

  stages.begin("read");
  const Point_cloud<Point_3> cloud = read_point_cloud<Point_3>(o.input);
  const std::vector<Point_3>& points = cloud.points;
  const std::size_t n = points.size();
  if (!o.quiet)
    note_unused_input(o.input, cloud);
  check_clough_tocher_surface_size(o, n);
  // read before the pipeline runs, so that a bad reference fails in seconds, not after minutes
  const std::optional<Mesh> reference =
      o.reference.empty() ? std::nullopt
                          : std::optional<Mesh>(read_reference_mesh<Mesh>(o.reference));
  stages.end();
  const CGAL::Bbox_3 box = CGAL::bbox_3(points.begin(), points.end());
  report.add("samples", n)
      .add("ignored_faces", cloud.ignored_faces)
      .add("bounding_box_diagonal",
           std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                     CGAL::square(box.zmax() - box.zmin())));

  const std::vector<Point_2> uv = meshless_stage(o, stages, points, report);

  // (2) The samples triangulated through their parameter points.
  stages.begin("triangulation");
  Mesh mesh;
  const auto triangulation = DDT::triangulate_parameterized_points(points, uv, mesh);
  if (triangulation.status != DDT::Parameter_triangulation_status::success)
    throw Input_error(o.input, 0,
                      std::string("triangulation of the parameter points failed (") +
                          DDT::status_name(triangulation.status) + "): " + triangulation.message);
  stages.end();

  std::vector<std::array<Vector_3, 3>> projectors;
  const Json_object flips = edge_swap_stage(o, stages, mesh, points, projectors);
  report.add("triangulation", Json_object()
                                  .add("vertices", std::size_t(mesh.number_of_vertices()))
                                  .add("triangles", std::size_t(mesh.number_of_faces()))
                                  .add("border_vertices", triangulation.border.size())
                                  .add("edge_swaps", flips));
  if (!o.mesh_out.empty())
    write_mesh(o.mesh_out, mesh);

  const UV_map uv_map = mesh_parameterization_stage(o, stages, mesh, report);
  const DDT::Remesh_result<Point_3> remeshed = remesh_stage(o, stages, mesh, uv_map, n, report);
  Json_object surface_report;
  const Mesh surface =
      smooth_surface_stage(o, stages, mesh, points, uv_map, remeshed, projectors, surface_report);
  const Distances to_surface =
      distances_stage(o, stages, points, surface, reference, surface_report, report);
  report.add("seconds", stages.seconds()).add("peak_memory_mb", stages.memory());

  if (!o.report.empty())
    write_text_file(o.report, report.str() + "\n");
  if (!o.quiet)
    std::cerr << "rms distance of the samples to the surface " << format_double(to_surface.rms)
              << ", max " << format_double(to_surface.max) << "\n";
  return 0;
}

} // namespace ddt
