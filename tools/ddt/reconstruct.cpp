// `ddt reconstruct`: a point cloud of a disk-like surface becomes (1) a meshless
// parameterization, (2) a triangulation of the samples (the Delaunay triangulation of the
// parameter points, lifted), (3) a fairer triangulation by edge swaps, (4) a mesh
// parameterization through CGAL, (5) a regular remesh in the parameter domain and (6) a smooth
// surface: a cubic B-spline fitted variationally or interpolating the quad remesh, or the C1
// Clough-Tocher surface over the optimized triangulation. The stages are those of the library's
// reconstruct_surface_from_points(); this file reads the options and the cloud, shows progress,
// writes the meshes and the report.
#include "reconstruct.h"

#include "errors.h"
#include "fit_pipeline.h"
#include "json_report.h"
#include "options.h"
#include "point_cloud_io.h"
#include "progress.h"
#include "threads.h"

#include <CGAL/Data_dependent_triangulation/reconstruct_surface_components.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <ddt_instantiations/reconstruct_surface_from_points_epick.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <utility>

namespace ddt {

namespace {

// The independent per-sample work of the pipeline (neighbourhoods, local rings) uses all cores
// when oneTBB is linked; the results are those of the sequential run bit for bit.
typedef CGAL::Parallel_if_available_tag Concurrency;
typedef DDT::Surface_reconstruction<K> Reconstruction;
typedef DDT::Surface_component_reconstruction<K> Components;

/// The choice named by `option`; the default is the first name of the library's list.
template <class Choice> Choice parse_choice(const Options& options, const std::string& option) {
  return options.get_choice(option, DDT::choice_names(Choice())[0].value);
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
  DDT::Surface_reconstruction_options pipeline;
  bool allow_large_output = false; // outputs beyond default_output_limit
  bool quiet = false;
  std::size_t threads = 0; // --threads; 0: all cores
};

const char* const reconstruct_usage_text =
    "usage: ddt reconstruct --input CLOUD [options]\n"
    "\n"
    "From a point cloud sampled on a disk-like surface to a triangulation of the samples, a\n"
    "regular remesh and a smooth surface (Hormann's pipeline): jet smoothing of noisy samples\n"
    "(CGAL), meshless parameterization (Floater-Reimers), Delaunay triangulation of the\n"
    "parameter points lifted to the samples, edge swaps that lower a discrete curvature (or the\n"
    "Clough-Tocher energy), mesh parameterization through CGAL, remeshing in the parameter\n"
    "domain, and a cubic B-spline surface (or the C1 Clough-Tocher surface of the\n"
    "triangulation). A cloud of several separate pieces (the connected components of the\n"
    "k-nearest-neighbour graph of --neighbours) is reconstructed piece by piece into one file of\n"
    "each kind: sample i stays vertex i of --mesh-out and --uv-out (the pieces' parameter domains\n"
    "side by side along u), and the report has one entry per piece (component_reports).\n";

const char* const reconstruct_exit_text =
    "\n"
    "Exit status: 0 on success, 2 on bad usage or input (a closed surface or one with holes, too\n"
    "few points, NaN, duplicates, ...), 1 on an internal error.\n";

// clang-format off
po::options_description input_output_options() {
  po::options_description options = option_group("input and output");
  options.add_options()
    ("input", value("FILE"),
     "the samples: .xyz, .pts or .txt (x y z [nx ny nz] per line, or under a header), .csv (a "
     "header naming x,y,z), or the vertices of an .off / .ply file (faces are not used)")
    ("mesh-out", value("FILE"), "the optimized triangulation of the samples (every sample a vertex)")
    ("uv-out", value("FILE"),
     "the optimized triangulation in the parameter domain (x = u, y = v, z = 0), after the mesh "
     "parameterization")
    ("remesh-out", value("FILE"), "the regular remesh")
    ("surface-out", value("FILE"), "the smooth surface, sampled")
    ("control-net-out", value("FILE"),
     "the B-spline control net (quads)\n(every mesh as .off, .ply, .obj, .stl or .vtk, by the "
     "extension)")
    ("report", value("FILE.json"), "measures and timings of every stage")
    ("reference", value("MESH"), "a mesh of the true surface: distances of the result to it")
    ("allow-large-output",
     "write a remesh or surface of more than 10^7 vertices or triangles (refused by default: a "
     "typo should not fill the disk)");
  add_common_options(options);
  return options;
}

po::options_description meshless_options() {
  po::options_description options = option_group("noise pre-pass and meshless parameterization");
  options.add_options()
    ("denoise", value("D"),
     "auto (default: CGAL's jet smoothing of the samples when local jet fits find noise of at "
     "least 0.1 of the sample spacing), jet (always), none")
    ("denoise-neighbours", value("K"),
     "nearest neighbours of the jet fits (default 24, 6 to 200)")
    ("neighbours", value("K"),
     "nearest neighbours per sample (default 16, at least 3); samples joined by neighbourhoods "
     "form one piece (component) of the cloud")
    ("weights", value("W"), "shape-preserving (default), mean-value, uniform, inverse-distance")
    ("power", value("P"), "inverse-distance power (default 1: chord length; 0.5 centripetal)");
  return options;
}

po::options_description triangulation_options() {
  po::options_description options = option_group("triangulation and mesh parameterization");
  options.add_options()
    ("flips", value("C"),
     "mean-curvature (default), gaussian-curvature, absolute-curvature, total-curvature, energy "
     "(Clough-Tocher thin-plate), none")
    ("parameterization", value("M"),
     "mean-value (default), tutte, conformal, authalic, iterative-authalic (fixed border), lscm, "
     "arap (free border)")
    ("border", value("B"),
     "square (default) or circle: the parameter domain of the meshless and of the fixed-border "
     "mesh parameterizations");
  return options;
}

po::options_description remesh_options() {
  po::options_description options = option_group("remeshing");
  options.add_options()
    ("remesh", value("R"),
     "grid (quads on the unit square), subdivision (1-to-4 splits of the two triangles of the "
     "unit square), both for a square border (default grid), or triangle (1-to-4 splits of a "
     "triangle inscribed in the domain; default for --border circle, lscm, arap)")
    ("remesh-resolution", value("N"),
     "grid vertices per side (default from the number of samples) or subdivision levels "
     "(default 5)")
    ("area-smoothing", value("N"), "iterations of area-equalizing smoothing of the planar remesh");
  return options;
}

po::options_description surface_options() {
  po::options_description options = option_group("smooth surface");
  options.add_options()
    ("surface", value("S"),
     "bspline-fit (default: least squares + mu * thin-plate energy), bspline-interpolation (of "
     "the quad remesh), clough-tocher")
    ("control-points", value("N"),
     "control points per side of the B-spline fit (default from the number of samples)")
    ("smoothing", value("MU"), "mu of the fit (default: from --relative-smoothing)")
    ("relative-smoothing", value("L"),
     "mu = L m for m samples: the mean squared residual plus L times the thin-plate energy "
     "(default 1e-6 (8 h)^4, h = 1/(N - 3) the knot spacing of the N x N net: less smoothing on "
     "finer nets, so that the surface converges as the samples densify)")
    ("surface-samples", value("N"),
     "samples per side of the output B-spline surface (default 65); for clough-tocher, "
     "subdivisions of each triangle (default 4)");
  return options;
}
// clang-format on

/// The groups of options in the order of the help.
std::vector<po::options_description> reconstruct_option_groups() {
  return {input_output_options(), meshless_options(), triangulation_options(), remesh_options(),
          surface_options()};
}

std::string reconstruct_usage() {
  std::string s = reconstruct_usage_text;
  for (const po::options_description& group : reconstruct_option_groups())
    s += "\n" + help_text(group);
  return s + reconstruct_exit_text;
}

/// The options of the noise pre-pass, the meshless parameterization and the edge swaps.
void parse_triangulation_options(const Options& options, DDT::Surface_reconstruction_options& p) {
  p.denoising = parse_choice<DDT::Sample_denoising>(options, "--denoise");
  p.denoising_neighbours = options.get_integer("--denoise-neighbours", 6, 200, 24);
  if (options.has("--denoise-neighbours") && p.denoising == DDT::Sample_denoising::none)
    throw Input_error("--denoise-neighbours applies to --denoise auto or jet only");
  p.neighbours = options.get_integer("--neighbours", 3, 200, 16);
  p.weights = parse_choice<DDT::Meshless_weights>(options, "--weights");
  p.inverse_distance_power = parse_number(options, "--power", 1, 0, 10);
  if (options.has("--power") && p.weights != DDT::Meshless_weights::inverse_distance)
    throw Input_error("--power applies to --weights inverse-distance only");
  p.border = parse_choice<DDT::Parameter_domain_border>(options, "--border");
  p.swaps = parse_choice<DDT::Reconstruction_swaps>(options, "--flips");
  p.parameterization =
      parse_choice<DDT::Mesh_parameterization_method>(options, "--parameterization");
}

/// The options of the remesh; the grid and the subdivision of the square need a
/// parameterization onto the whole unit square.
void parse_remesh_options(const Options& options, DDT::Surface_reconstruction_options& p) {
  if (options.has("--remesh") || DDT::covers_unit_square(p))
    p.remesh = parse_choice<DDT::Remesh_pattern>(options, "--remesh");
  const DDT::Remesh_pattern remesh = DDT::remesh_pattern(p);
  if (!DDT::covers_unit_square(p) && remesh != DDT::Remesh_pattern::inscribed_triangle_subdivision)
    throw Input_error(std::string("--remesh ") + DDT::choice_name(remesh) +
                      " covers the unit square: it needs --border square and a fixed-border "
                      "--parameterization (use --remesh triangle)");
  const bool grid = remesh == DDT::Remesh_pattern::quad_grid;
  p.remesh_resolution = options.get_integer("--remesh-resolution", 1, grid ? 4097 : 11, 0);
  if (grid && options.has("--remesh-resolution") && p.remesh_resolution < 2)
    throw Input_error("--remesh grid needs --remesh-resolution 2 or more");
  p.area_smoothing = options.get_integer("--area-smoothing", 0, 10000, 0);
}

/// The options of the smooth surface.
void parse_surface_options(const Options& options, DDT::Surface_reconstruction_options& p) {
  p.surface = parse_choice<DDT::Reconstructed_surface>(options, "--surface");
  const bool fit = p.surface == DDT::Reconstructed_surface::bspline_fit;
  const bool clough_tocher = p.surface == DDT::Reconstructed_surface::clough_tocher;
  if (p.surface == DDT::Reconstructed_surface::bspline_interpolation &&
      DDT::remesh_pattern(p) != DDT::Remesh_pattern::quad_grid)
    throw Input_error("--surface bspline-interpolation interpolates the quad remesh: it needs "
                      "--remesh grid");
  p.control_points = options.get_integer("--control-points", 4, 1024, 0);
  if (options.has("--control-points") && !fit)
    throw Input_error("--control-points applies to --surface bspline-fit only");
  if (options.has("--smoothing") && options.has("--relative-smoothing"))
    throw Input_error("give --smoothing or --relative-smoothing, not both");
  if ((options.has("--smoothing") || options.has("--relative-smoothing")) && !fit)
    throw Input_error("--smoothing and --relative-smoothing apply to --surface bspline-fit only");
  if (options.has("--smoothing"))
    p.smoothing_weight = parse_number(options, "--smoothing", 0, 0, 1e300);
  if (options.has("--relative-smoothing"))
    p.relative_smoothing = parse_number(options, "--relative-smoothing", 0, 0, 1e300);
  p.surface_samples =
      options.get_integer("--surface-samples", clough_tocher ? 1 : 2, 4097, clough_tocher ? 4 : 65);
}

/// Refuses outputs beyond the limit and output names of no known mesh format.
void check_outputs(const Reconstruct_options& o) {
  const DDT::Surface_reconstruction_options& p = o.pipeline;
  if (DDT::remesh_pattern(p) == DDT::Remesh_pattern::quad_grid)
    check_output_size(std::uint64_t(p.remesh_resolution) * p.remesh_resolution, "grid vertices",
                      "--remesh-resolution " + std::to_string(p.remesh_resolution),
                      o.allow_large_output);
  if (p.surface != DDT::Reconstructed_surface::clough_tocher)
    check_output_size(std::uint64_t(p.surface_samples) * p.surface_samples, "surface vertices",
                      "--surface-samples " + std::to_string(p.surface_samples),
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
  if (!o.control_net_out.empty() && p.surface == DDT::Reconstructed_surface::clough_tocher)
    throw Input_error("--control-net-out needs a B-spline --surface");
}

Reconstruct_options parse_reconstruct_options(const std::vector<std::string>& args) {
  const std::string program = "ddt reconstruct";
  po::options_description all;
  for (const po::options_description& group : reconstruct_option_groups())
    all.add(group);
  const Options options(program, args, all);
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
  o.threads = options.get_integer("--threads", 1, maximum_threads, 0);
  o.allow_large_output = options.has("--allow-large-output");
  parse_triangulation_options(options, o.pipeline);
  parse_remesh_options(options, o.pipeline);
  parse_surface_options(options, o.pipeline);
  check_outputs(o);
  // the library's own check, for what the program's messages above do not cover
  const std::string problem = DDT::check_options(o.pipeline);
  if (!problem.empty())
    throw Input_error(problem);
  return o;
}

/// The report's timings and memory, stage by stage (summed over the components), with progress
/// on stderr (Timed_stage: on a terminal, not with --quiet).
class Stages {
public:
  /// Starts the stage `name`; the progress line shows `label` (default: the name).
  void begin(const std::string& name, const std::string& label = std::string()) {
    name_ = name;
    seconds_now_ = 0;
    stage_.emplace(label.empty() ? name : label, seconds_now_);
  }
  void end() {
    stage_->done();
    stage_.reset();
    Totals& t = totals(name_);
    t.seconds += seconds_now_;
    const double memory = peak_memory_megabytes(); // NaN stays NaN: the report says null
    if (!(memory <= t.memory))
      t.memory = memory;
    total_ += seconds_now_;
  }
  Json_object seconds() const {
    Json_object out;
    for (const Totals& t : totals_)
      out.add(t.name, t.seconds);
    out.add("total", total_);
    return out;
  }
  Json_object memory() const {
    Json_object out;
    for (const Totals& t : totals_)
      out.add(t.name, t.memory);
    return out;
  }

  /// The peak resident memory of the process so far (Linux' VmHWM), in MB; NaN elsewhere.
  static double peak_memory_megabytes() {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
      if (line.compare(0, 6, "VmHWM:") == 0)
        return std::strtod(line.c_str() + 6, nullptr) / 1024.;
    return std::nan("");
  }

private:
  struct Totals {
    std::string name;
    double seconds = 0, memory = 0;
  };
  Totals& totals(const std::string& name) {
    for (Totals& t : totals_)
      if (t.name == name)
        return t;
    totals_.push_back({name, 0, 0});
    return totals_.back();
  }

  std::string name_;
  double seconds_now_ = 0;
  std::optional<Timed_stage> stage_; // a stage left by an exception ends its line " failed"
  std::vector<Totals> totals_;       // in the order the stages first ran
  double total_ = 0;
};

Json_object distances_json(const DDT::Point_set_distances& d) {
  return Json_object().add("rms", d.rms).add("max", d.max);
}

/// Tells the user what the input holds that the pipeline does not use (faces, normals, ...).
void note_unused_input(const std::string& input, const Point_cloud<Point_3>& cloud) {
  if (cloud.ignored_faces > 0)
    std::cerr << "note: " << input << ": " << cloud.ignored_faces
              << " faces not used (the samples are the vertices)\n";
  if (cloud.ignored_normals)
    std::cerr << "note: " << input << ": normals not used\n";
  if (!cloud.ignored.empty())
    std::cerr << "note: " << input << ": not used: " << join(cloud.ignored, ", ") << "\n";
}

/// Refuses a Clough-Tocher surface beyond the output limit before the pipeline runs: a disk
/// triangulation of n vertices has fewer than 2n triangles, each sampled as K^2.
void check_clough_tocher_surface_size(const Reconstruct_options& o, std::size_t n) {
  const DDT::Surface_reconstruction_options& p = o.pipeline;
  if (p.surface == DDT::Reconstructed_surface::clough_tocher)
    check_output_size(2 * std::uint64_t(n) * p.surface_samples * p.surface_samples,
                      "surface triangles (up to)",
                      "--surface-samples " + std::to_string(p.surface_samples) + " on " +
                          std::to_string(n) + " samples",
                      o.allow_large_output);
}

/// Refuses joined outputs beyond the limit before the pieces run: each piece of a cloud of
/// several has its own remesh and sampled surface (one piece was checked with the options).
void check_joined_output_size(const Reconstruct_options& o,
                              const DDT::Point_cloud_components& pieces) {
  const DDT::Surface_reconstruction_options& p = o.pipeline;
  const std::size_t count = pieces.size();
  if (count < 2)
    return;
  const std::string on_pieces = " on " + std::to_string(count) + " pieces";
  if (p.surface != DDT::Reconstructed_surface::clough_tocher)
    check_output_size(
        std::uint64_t(count) * p.surface_samples * p.surface_samples, "surface vertices",
        "--surface-samples " + std::to_string(p.surface_samples) + on_pieces, o.allow_large_output);
  std::uint64_t remesh = 0; // vertices of the joined remesh (a bound for the subdivisions)
  for (const std::vector<std::size_t>& samples : pieces.samples) {
    const std::uint64_t side =
        DDT::remesh_pattern(p) == DDT::Remesh_pattern::quad_grid
            ? (p.remesh_resolution > 0 ? p.remesh_resolution
                                       : DDT::internal::default_grid_resolution(samples.size()))
            : (std::uint64_t(1) << (p.remesh_resolution > 0 ? p.remesh_resolution : 5)) + 1;
    remesh += side * side;
  }
  check_output_size(remesh, "remesh vertices (up to)", "the remesh" + on_pieces,
                    o.allow_large_output);
}

/// The warnings of a finished stage: results that may be poor, though not failures. `where`
/// names the component ("component 2 of 3: ") when there are several.
void warn_after(DDT::Reconstruction_stage stage, const Reconstruction& r,
                const std::string& where) {
  if (stage == DDT::Reconstruction_stage::meshless_parameterization &&
      100 * r.meshless.number_of_flipped_local_triangles > r.meshless.number_of_local_triangles)
    // Folded local rings: the neighbourhoods do not see one sheet of surface (noise comparable
    // to the sample spacing, or too few neighbours).
    std::cerr << "warning: " << where << "the parameterization folds "
              << r.meshless.number_of_flipped_local_triangles << " of "
              << r.meshless.number_of_local_triangles
              << " local triangles: is the noise comparable to the sample spacing? (smooth or "
                 "thin out the samples, or raise --neighbours)\n";
  // Not fatal: the remesh still lifts through the uv triangles; the report says how many fold.
  if (stage == DDT::Reconstruction_stage::mesh_parameterization &&
      r.parameterization.status == DDT::Mesh_parameterization_status::flipped_triangles)
    std::cerr << "warning: " << where << r.parameterization.message << "\n";
}

/// A triangulation flattened onto its parameters (x = u, y = v, z = 0), vertex i at uv[i].
Mesh parameter_domain_mesh(const Mesh& triangulation, const std::vector<Point_2>& uv) {
  Mesh planar = triangulation;
  for (Vertex_index v : planar.vertices()) {
    const Point_2& q = uv[std::size_t(v)];
    planar.point(v) = Point_3(q.x(), q.y(), 0);
  }
  return planar;
}

/// The control nets of the B-spline surfaces, one after the other.
Mesh control_nets(const Components& c) {
  Mesh nets;
  for (const Reconstruction& r : c.reconstructions) {
    Mesh net;
    r.bspline->control_net(net);
    nets += net;
  }
  return nets;
}

/// Writes the meshes a finished stage of a one-component cloud made, as the options ask: a later
/// failure keeps them.
void write_outputs_after(DDT::Reconstruction_stage stage, const Reconstruct_options& o,
                         const Reconstruction& r) {
  typedef DDT::Reconstruction_stage Stage;
  if (stage == Stage::edge_swaps && !o.mesh_out.empty())
    write_mesh(o.mesh_out, r.triangulation);
  if (stage == Stage::mesh_parameterization && !o.uv_out.empty())
    write_mesh(o.uv_out, parameter_domain_mesh(r.triangulation, r.parameters));
  if (stage == Stage::remeshing && !o.remesh_out.empty())
    write_mesh(o.remesh_out, r.remesh);
  if (stage == Stage::smooth_surface && !o.surface_out.empty())
    write_mesh(o.surface_out, r.surface);
  if (stage == Stage::smooth_surface && !o.control_net_out.empty()) {
    Mesh net;
    r.bspline->control_net(net);
    write_mesh(o.control_net_out, net);
  }
}

/// Writes the joined meshes of a cloud of several components, once all are reconstructed.
void write_joined_outputs(const Reconstruct_options& o, const Components& c) {
  if (!o.mesh_out.empty() || !o.uv_out.empty()) {
    const Mesh triangulation = c.triangulation();
    if (!o.mesh_out.empty())
      write_mesh(o.mesh_out, triangulation);
    if (!o.uv_out.empty())
      write_mesh(o.uv_out, parameter_domain_mesh(triangulation, c.parameters()));
  }
  if (!o.remesh_out.empty())
    write_mesh(o.remesh_out, c.remesh());
  if (!o.surface_out.empty())
    write_mesh(o.surface_out, c.surface());
  if (!o.control_net_out.empty())
    write_mesh(o.control_net_out, control_nets(c));
}

/// "component 2 of 3: " for a cloud of several components, else nothing.
std::string component_prefix(std::size_t c, std::size_t count) {
  return count > 1 ? "component " + std::to_string(c + 1) + " of " + std::to_string(count) + ": "
                   : std::string();
}

/// Runs the library's pipeline on each component with progress, warnings and outputs after each
/// stage (one component) or after all (several); a failed stage is an input error.
Components run_pipeline(const Reconstruct_options& o, const std::vector<Point_3>& points,
                        DDT::Point_cloud_components components, Stages& stages) {
  const std::size_t count = components.size();
  auto observer = [&](std::size_t c, DDT::Reconstruction_stage stage, bool done,
                      const Reconstruction& r) {
    if (!done) {
      stages.begin(DDT::stage_name(stage), component_prefix(c, count) + DDT::stage_name(stage));
      return;
    }
    stages.end();
    if (!o.quiet)
      warn_after(stage, r, component_prefix(c, count));
    if (count == 1)
      write_outputs_after(stage, o, r);
  };
  Components c = DDT::reconstruct_surface_components<Concurrency>(points, std::move(components),
                                                                  o.pipeline, observer);
  // A bad cloud fails in the first two stages: those messages name the input file.
  if (c.status == DDT::Surface_reconstruction_status::meshless_parameterization_failed ||
      c.status == DDT::Surface_reconstruction_status::triangulation_failed)
    throw Input_error(o.input, 0, c.message);
  if (!c.success())
    throw Input_error(c.message);
  if (count > 1)
    write_joined_outputs(o, c);
  return c;
}

Json_object denoising_json(const Reconstruct_options& o, const Reconstruction& r) {
  Json_object denoising;
  denoising.add("method", DDT::choice_name(o.pipeline.denoising))
      .add("smoothed", !r.denoised_samples.empty());
  if (o.pipeline.denoising != DDT::Sample_denoising::none)
    denoising.add("neighbours", o.pipeline.denoising_neighbours)
        .add("probes", r.noise.probes)
        .add("noise_estimate", r.noise.noise)
        .add("average_spacing", r.noise.spacing)
        .add("noise_to_spacing", r.noise.ratio())
        .add("threshold", DDT::automatic_denoising_threshold);
  return denoising;
}

Json_object meshless_json(const Reconstruct_options& o, const Reconstruction& r) {
  const DDT::Surface_reconstruction_options& p = o.pipeline;
  return Json_object()
      .add("neighbours", p.neighbours)
      .add("weights", DDT::choice_name(p.weights))
      .add("power", p.inverse_distance_power)
      .add("border", DDT::choice_name(p.border))
      .add("boundary_points", r.meshless.boundary.size())
      .add("local_triangles", r.meshless.number_of_local_triangles)
      .add("flipped_local_triangles", r.meshless.number_of_flipped_local_triangles);
}

Json_object triangulation_json(const Reconstruct_options& o, const Reconstruction& r) {
  Json_object swaps;
  swaps.add("criterion", DDT::choice_name(o.pipeline.swaps));
  if (o.pipeline.swaps != DDT::Reconstruction_swaps::none)
    swaps.add("swaps", r.swaps.number_of_swaps)
        .add("cost_before", r.cost_before_swaps)
        .add("cost_after", r.cost_after_swaps)
        .add("invalid_candidates", r.swaps.number_of_invalid_candidates);
  swaps.add("degenerate_triangles_flipped", r.degenerate_triangles.flipped)
      .add("degenerate_triangles_left", r.degenerate_triangles.left)
      .add("border_chords_left", r.border_chords_left)
      .add("min_angle_deg_before", r.min_angle_before_swaps)
      .add("min_angle_deg_after", r.min_angle_after_swaps);
  return Json_object()
      .add("vertices", std::size_t(r.triangulation.number_of_vertices()))
      .add("triangles", std::size_t(r.triangulation.number_of_faces()))
      .add("border_vertices", r.border_vertices)
      .add("edge_swaps", swaps);
}

Json_object parameterization_json(const Reconstruct_options& o, const Reconstruction& r) {
  const auto& distortion = r.parameterization.distortion;
  return Json_object()
      .add("method", DDT::choice_name(o.pipeline.parameterization))
      .add("mean_angle_distortion_deg", distortion.mean_angle_distortion_deg)
      .add("max_angle_distortion_deg", distortion.max_angle_distortion_deg)
      .add("mean_area_distortion", distortion.mean_area_distortion)
      .add("max_area_distortion", distortion.max_area_distortion)
      .add("l2_stretch", distortion.l2_stretch)
      .add("flipped_triangles", distortion.flipped_triangles)
      .add("chords_on_one_side", r.parameterization.chords_on_one_side);
}

Json_object remesh_json(const Reconstruct_options& o, const Reconstruction& r) {
  return Json_object()
      .add("pattern", DDT::choice_name(r.remesh_pattern))
      .add("resolution", r.remesh_resolution)
      .add("vertices", std::size_t(r.remesh.number_of_vertices()))
      .add("faces", std::size_t(r.remesh.number_of_faces()))
      .add("degenerate_uv_triangles", r.remesh_result.degenerate_triangles)
      .add("area_smoothing_iterations", o.pipeline.area_smoothing)
      .add("area_ratio_before", r.remesh_result.area_ratio_before)
      .add("area_ratio_after", r.remesh_result.area_ratio_after)
      .add("distance_to_triangulation",
           distances_json(DDT::distances_to_mesh(r.remesh.points(), r.triangulation)));
}

Json_object surface_json(const Reconstruct_options& o, const Reconstruction& r) {
  Json_object surface;
  surface.add("kind", DDT::choice_name(o.pipeline.surface));
  if (o.pipeline.surface == DDT::Reconstructed_surface::bspline_fit)
    surface.add("control_points_u", r.control_points)
        .add("control_points_v", r.control_points)
        .add("relative_smoothing", r.relative_smoothing)
        .add("smoothing_weight", r.smoothing_weight)
        .add("rms_residual", r.rms_residual)
        .add("max_residual", r.max_residual);
  if (o.pipeline.surface == DDT::Reconstructed_surface::bspline_interpolation)
    surface.add("control_points_u", r.bspline->number_of_control_points_u())
        .add("control_points_v", r.bspline->number_of_control_points_v());
  surface.add("thin_plate_energy", r.surface_energy)
      .add(r.bspline ? "samples_per_side" : "subdivisions", r.surface_samples)
      .add("vertices", std::size_t(r.surface.number_of_vertices()))
      .add("triangles", std::size_t(r.surface.number_of_faces()));
  return surface;
}

Json_object reference_json(const std::string& file, const Mesh& reference, const Mesh& surface) {
  return Json_object()
      .add("file", file)
      .add("surface_to_reference",
           distances_json(DDT::distances_to_mesh(surface.points(), reference)))
      .add("reference_to_surface",
           distances_json(DDT::distances_to_mesh(reference.points(), surface)));
}

/// The numbers of every stage of one reconstruction, in the report's order.
void add_reconstruction(Json_object& report, const Reconstruct_options& o,
                        const Reconstruction& r) {
  report.add("denoising", denoising_json(o, r))
      .add("meshless_parameterization", meshless_json(o, r))
      .add("triangulation", triangulation_json(o, r))
      .add("mesh_parameterization", parameterization_json(o, r))
      .add("remesh", remesh_json(o, r))
      .add("rms_distance", r.sample_distances.rms)
      .add("max_distance", r.sample_distances.max)
      .add("surface", surface_json(o, r));
}

/// The results: those of the one component, or the joined distances and one report per
/// component.
void add_results(Json_object& report, const Reconstruct_options& o, const Components& c) {
  if (c.reconstructions.size() == 1) {
    add_reconstruction(report, o, c.reconstructions[0]);
    return;
  }
  std::vector<Json_object> parts;
  for (std::size_t k = 0; k < c.reconstructions.size(); ++k) {
    Json_object part;
    part.add("samples", c.components.samples[k].size())
        .add("first_sample", c.components.samples[k].front())
        .add("parameter_offset_u", c.parameter_offsets[k].x());
    add_reconstruction(part, o, c.reconstructions[k]);
    parts.push_back(part);
  }
  const DDT::Point_set_distances distances = c.sample_distances();
  report.add("rms_distance", distances.rms)
      .add("max_distance", distances.max)
      .add("component_reports", parts);
}

} // namespace

int reconstruct_command(const std::vector<std::string>& args) {
  if (asks_for_help(args)) {
    std::cout << reconstruct_usage();
    return 0;
  }
  const Reconstruct_options o = parse_reconstruct_options(args);
  const Thread_limit threads(o.threads);
  if (o.quiet)
    Timed_stage::shown() = false;
  Stages stages;
  Json_object report;
  report.add("command", "reconstruct").add("input", o.input);

  stages.begin("read");
  const Point_cloud<Point_3> cloud = read_point_cloud<Point_3>(o.input);
  const std::vector<Point_3>& points = cloud.points;
  check_clough_tocher_surface_size(o, points.size());
  // read before the pipeline runs, so that a bad reference fails in seconds, not after minutes
  const std::optional<Mesh> reference =
      o.reference.empty() ? std::nullopt
                          : std::optional<Mesh>(read_reference_mesh<Mesh>(o.reference));
  stages.end();
  if (!o.quiet) // after the stage's line, never glued to it
    note_unused_input(o.input, cloud);
  const CGAL::Bbox_3 box = CGAL::bbox_3(points.begin(), points.end());
  report.add("samples", points.size())
      .add("ignored_faces", cloud.ignored_faces)
      .add("bounding_box_diagonal",
           std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                     CGAL::square(box.zmax() - box.zmin())));

  stages.begin("components");
  DDT::Point_cloud_components found =
      DDT::point_cloud_components<Concurrency>(points, o.pipeline.neighbours);
  stages.end();
  report.add("components", found.size());
  check_joined_output_size(o, found);
  const Components c = run_pipeline(o, points, std::move(found), stages);
  const DDT::Point_cloud_components& components = c.components;
  const DDT::Point_set_distances distances = c.sample_distances();
  add_results(report, o, c);
  if (reference) {
    stages.begin("reference distances");
    report.add("reference", reference_json(o.reference, *reference, c.surface()));
    stages.end();
  }
  report.add("seconds", stages.seconds()).add("peak_memory_mb", stages.memory());

  if (!o.report.empty())
    write_text_file(o.report, report.str() + "\n");
  if (!o.quiet)
    std::cerr << "rms distance of the samples to the surface " << format_double(distances.rms)
              << ", max " << format_double(distances.max)
              << (components.size() > 1 ? " (" + std::to_string(components.size()) + " components)"
                                        : std::string())
              << "\n";
  return 0;
}

} // namespace ddt
