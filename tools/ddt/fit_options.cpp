// The options of `ddt fit` and `ddt optimize`: declared once (Boost.Program_options, options.h),
// read from that declaration and printed from it by --help; the names of the program's choices.
#include "csv.h"
#include "errors.h"
#include "fit_pipeline.h"
#include "numbers.h"
#include "options.h"
#include "progress.h"
#include "threads.h"

#include <string>
#include <vector>

namespace ddt {

const std::array<DDT::Choice_name<Criterion>, 8>& choice_names(Criterion) {
  // the Dyn-Levin-Rippa costs under the library's names
  static const std::array<DDT::Choice_name<Criterion>, 8> names{
      {{"energy", Criterion::energy},
       {"delaunay", Criterion::delaunay},
       {DDT::choice_name(DDT::Dyn_levin_rippa_cost::angle_between_normals),
        Criterion::angle_between_normals},
       {DDT::choice_name(DDT::Dyn_levin_rippa_cost::jump_in_normal_derivatives),
        Criterion::jump_in_normal_derivatives},
       {DDT::choice_name(DDT::Dyn_levin_rippa_cost::deviation_from_linear_polynomials),
        Criterion::deviation_from_linear_polynomials},
       {DDT::choice_name(DDT::Dyn_levin_rippa_cost::smoothness_of_contours),
        Criterion::smoothness_of_contours},
       {"mean-curvature", Criterion::mean_curvature},
       {"gaussian-curvature", Criterion::gaussian_curvature}}};
  return names;
}

const std::array<DDT::Choice_name<Gradient_mode>, 5>& choice_names(Gradient_mode) {
  static const std::array<DDT::Choice_name<Gradient_mode>, 5> names{
      {{"given", Gradient_mode::given},
       {"local", Gradient_mode::local},
       {"global-energy", Gradient_mode::global_energy},
       {"global-curvature", Gradient_mode::global_curvature},
       {"tangent-plane", Gradient_mode::tangent_plane}}};
  return names;
}

const std::array<DDT::Choice_name<Mode>, 3>& choice_names(Mode) {
  static const std::array<DDT::Choice_name<Mode>, 3> names{
      {{"planar", Mode::planar}, {"surface", Mode::surface}, {"parametric", Mode::parametric}}};
  return names;
}

bool is_dyn_levin_rippa(Criterion criterion) {
  return criterion == Criterion::angle_between_normals ||
         criterion == Criterion::jump_in_normal_derivatives ||
         criterion == Criterion::deviation_from_linear_polynomials ||
         criterion == Criterion::smoothness_of_contours;
}

namespace {

const char* const input_text =
    "Input (--input FILE.csv): a header naming the columns (any order, any case), then one site\n"
    "a line, separated by commas, semicolons, tabs or blanks (as the header is); blank lines and\n"
    "lines starting with '#' are skipped; other columns are ignored with a note. A .xyz or .txt\n"
    "point file may leave the header out: its columns are then x y z (or x y z nx ny nz). The\n"
    "columns choose the mode:\n"
    "  x,y,f,fx,fy         planar data: values f and gradients (fx, fy) at sites (x, y)\n"
    "  x,y,z               without --triangles: a height field, z is the value (as f)\n"
    "  x,y,z,f,fx,fy,fz    data on a surface in R^3 (needs --triangles): values of f(x, y, z) and\n"
    "                      3D gradients; each triangle carries the element in its own plane\n"
    "  x,y,z               with --triangles: parametric surface mode; the three coordinates are\n"
    "                      interpolated as vector-valued data (Sharma and Sha), so the spline is\n"
    "                      a C1 surface through the points. The gradient of coordinate c at a\n"
    "                      vertex is row c of the tangent-plane projector I - n n^T, n the unit\n"
    "                      vertex normal (CGAL::Polygon_mesh_processing::compute_vertex_normals);\n"
    "                      the energy is the sum of the three coordinates' energies.\n"
    "  --value-column NAME reads the values from column NAME instead of f (or z); --columns\n"
    "  x,y,f (say) names the columns when the file has no header or other names.\n"
    "  Without fx,fy(,fz) the gradients are estimated: by default global-curvature (planar data;\n"
    "  local with --triangles) or tangent-plane (data on a surface); see --gradients. Exact\n"
    "  duplicate sites are an error (never merged).\n"
    "  Sites whose extent is outside [2^-40, 2^40] are scaled internally by a power of two\n"
    "  (exact: every decision is the same); all outputs are in input units. Data that cannot be\n"
    "  scaled exactly, an energy above the largest double and non-finite spline values are\n"
    "  errors.\n"
    "\n";

const char* const optimization_text =
    "\n"
    "Optimization (ddt optimize, or ddt fit --triangulation ddt). The flipper swaps interior\n"
    "edges while a swap strictly lowers the criterion, decided exactly (ties never swap), until\n"
    "no swap does: a local optimum. Planar data start from the Delaunay triangulation, or from\n"
    "--triangles, which must then triangulate the convex hull of the sites (for another domain,\n"
    "give the sites as surface data x,y,z,f,... with z = 0). Data on a surface start from\n"
    "--triangles; its points never move.\n"
    "\n";

const char* const optimization_report_text =
    "\n"
    "The report adds energy_before (the spline on the initial triangulation, with the gradients "
    "of\n"
    "the first round) and energy_after (on the result, with the gradients used for the output),\n"
    "swaps, passes, filter_failures, invalid_candidates, min_angle_deg_before, "
    "min_angle_deg_after,\n"
    "the criterion and one entry per round. With the energy criterion a round's energy_after is\n"
    "its energy_before minus the certified decrease of its swaps when that is as tight as a new\n"
    "certified sum (energy_after_from_decreases).\n";

const char* const exit_text =
    "\n"
    "Exit status: 0 on success, 2 on bad usage or input (the message names the file and line),\n"
    "1 on an internal error.\n";

// clang-format off
/// The options of the input, the spline and the outputs.
po::options_description fit_options(const std::string& command) {
  po::options_description options = option_group("Options");
  options.add_options()
    ("input", value("FILE.csv"),
     "the data (required); '-' reads standard input, and '-' for one of the CSV or triangle "
     "outputs writes standard output (then give --report FILE)")
    ("value-column", value("NAME"),
     "the column of the values (default f; z for x,y,z data without --triangles)")
    ("columns", value("A,B,..."),
     "the names of the input's columns, in order: replaces its header line, or names the "
     "columns of a file without one")
    ("triangles", value("FILE"),
     "use this triangulation instead of Delaunay: one triangle a line, three 0-based row "
     "indices of the input (commas or spaces); it must be a manifold, consistently oriented mesh "
     "of non-degenerate triangles using every row (planar: not folded or overlapping)")
    ("gradients", value("MODE"),
     "the vertex gradients (not for x,y,z surfaces with --triangles, whose gradients come from "
     "the vertex normals):\n"
     "  given: \tthe columns fx,fy(,fz) (default if the input has them)\n"
     "  local: \tRenka's local weighted quadratic fits to the 13 nearest sites (planar data; "
     "reproduces quadratics; with --triangles too, since it uses nearest neighbours, not the "
     "triangles)\n"
     "  global-energy: \tminimum total thin-plate energy of the spline over the Delaunay "
     "triangulation (planar data, no --triangles)\n"
     "  global-curvature: \tminimum curvature along the Delaunay edges (Nielson / Renka, as "
     "SciPy; planar data, no --triangles)\n"
     "  tangent-plane: \tquadratic fits in the tangent plane of the mesh's 2-rings (x,y,z,f "
     "data)\n"
     "An estimator makes the gradient columns optional and ignores them if present; the report "
     "gives 'gradient_status' (a status other than ok or stabilized is also a warning on "
     "standard error)")
    ("sliver-circle-ratio", value("R"),
     "with --gradients global-energy: a triangle whose circle ratio (inradius over circumradius, "
     "1/2 for an equilateral one) is below R enters the energy that chooses the gradients with "
     "the weight (ratio / R)^3, so that hull slivers do not steer it (default 0.01; 0: every "
     "triangle with weight 1, the plain minimum-energy gradients, matplotlib's min_E)")
    ("extrapolation", value("none|linear"),
     "none (default): 'nan' outside the triangulation; linear: the linear Taylor polynomial at "
     "the nearest boundary point (planar Delaunay only)")
    ("report", value("FILE.json"),
     "write the run report there (default: standard output): vertices, triangles, energy, "
     "min_angle_deg, outside_queries, seconds, ...")
    ("grid", value("N"),
     "evaluate on an N x N grid over the bounding box of the sites (planar data), written to "
     "--grid-out with the columns x,y,s")
    ("grid-out", value("FILE.csv"), "where --grid writes")
    ("query", value("FILE.csv"),
     "evaluate at the points of FILE.csv (columns x,y; x,y,z for data on a surface, evaluated at "
     "the closest point of the mesh), written to --query-out: the query columns and s (sx,sy,sz "
     "in parametric mode)")
    ("query-out", value("FILE.csv"), "where --query writes")
    ("query-gradients", "planar data: also the spline's gradient, columns s,sx,sy")
    ("mesh-out", value("FILE"),
     "write the sampled spline surface (.off, .ply, .obj, .stl or .vtk): planar data as the "
     "height field (x, y, s); surface data as points of the mesh with the vertex property "
     "'value' (kept by .ply only); parametric mode as the spline surface itself")
    ("subdivisions", value("K"), "each triangle is sampled as K^2 triangles (default 8)")
    ("allow-large-output",
     "write a grid or sampled mesh of more than 10^7 points or triangles (refused by default: a "
     "typo should not fill the disk)")
    ("triangles-out", value("FILE"),
     "write the triangulation used, in the --triangles format (counter-clockwise in the plane; "
     "a given triangulation that ddt fit keeps, and meshes in R^3, in the orientation given)");
  if (command == "fit")
    options.add_options()("triangulation", value("delaunay|ddt"),
                          "delaunay (default; the given triangles with --triangles): fit on that "
                          "triangulation; ddt: optimize it first, as ddt optimize does, with the "
                          "options below");
  add_common_options(options);
  return options;
}

/// The options of the optimization (ddt optimize, ddt fit --triangulation ddt).
po::options_description optimization_options() {
  po::options_description options = option_group("Optimization options");
  options.add_options()
    ("criterion", value("NAME"),
     "the cost a swap must lower:\n"
     "  energy (default): \tthin-plate energy of the spline (Sharma-Sha)\n"
     "  delaunay: \tmax-min angle (planar data; from the Delaunay triangulation it makes no "
     "swap)\n"
     "  abn, jnd, dlp, sco: \tDyn-Levin-Rippa costs of the piecewise linear interpolant: angle "
     "between normals, jump in normal derivatives, deviation from linear polynomials, "
     "smoothness of contours (planar data)\n"
     "  mean-curvature, gaussian-curvature: \tdiscrete absolute curvature of the mesh (data on "
     "a surface)")
    ("aggregation", value("l1|l2|minimax"),
     "how abn, jnd, dlp, sco add up their edge costs (default l1)")
    ("flip-order", value("priority|sweep"),
     "largest decrease first (default) or sweeps over all edges")
    ("max-swaps", value("N"), "stop after N swaps")
    ("reestimate", value("N"),
     "up to N rounds (default 1): after a round that swapped, estimate the gradients again on "
     "the new triangulation (same --gradients; x,y,z data: new vertex normals) and optimize "
     "again; needs estimated gradients")
    ("maximum-normal-angle", value("DEG"),
     "data on a surface: never swap an edge, nor create one, across which the triangle normals "
     "differ by more than DEG degrees");
  return options;
}
// clang-format on

/// Every option of `ddt <command>`, for the parser.
po::options_description all_options(const std::string& command) {
  po::options_description all;
  all.add(fit_options(command)).add(optimization_options());
  return all;
}

void parse_optimization_options(const Options& options, Optimization_options& p) {
  p.criterion = options.get_choice("--criterion", Criterion::energy);
  p.aggregation = options.get_choice("--aggregation", DDT::Aggregation::l1);
  if (options.has("--aggregation") && !is_dyn_levin_rippa(p.criterion))
    throw Input_error("--aggregation is for the Dyn-Levin-Rippa criteria (--criterion abn, jnd, "
                      "dlp or sco), not for --criterion " +
                      std::string(DDT::choice_name(p.criterion)));
  p.order = options.get_choice("--flip-order", DDT::Flip_order::priority_queue);
  if (options.has("--max-swaps"))
    p.max_swaps = options.get_integer("--max-swaps", 1, 999999999, 1);
  p.reestimate_option = options.has("--reestimate");
  p.rounds = options.get_integer("--reestimate", 1, 1000, 1);
  if (options.has("--maximum-normal-angle")) {
    const std::string text = options.get("--maximum-normal-angle");
    double degrees = 0;
    if (!parse_double(text, degrees) || !(degrees > 0 && degrees <= 180))
      throw Input_error("option --maximum-normal-angle needs an angle in degrees in (0, 180], "
                        "got '" +
                        text + "'");
    p.maximum_normal_angle = degrees;
  }
}

/// --triangulation delaunay|ddt of ddt fit; the optimization options need ddt (or ddt optimize).
void parse_triangulation_choice(const Options& options, Fit_options& o) {
  o.optimization.enabled = o.command == "optimize";
  if (options.has("--triangulation")) {
    const std::string name = options.get("--triangulation");
    if (name == "ddt")
      o.optimization.enabled = true;
    else if (name != "delaunay")
      throw Input_error("unknown value '" + name +
                        "' for --triangulation: expected delaunay or ddt");
    else if (!o.triangles.empty())
      throw Input_error("--triangulation delaunay contradicts --triangles (the given "
                        "triangulation); drop one of them");
  }
  if (o.optimization.enabled)
    return;
  const po::options_description optimization = optimization_options();
  for (const auto& declared : optimization.options())
    if (options.has("--" + declared->long_name()))
      throw Input_error("option --" + declared->long_name() +
                        " controls the optimization: it needs --triangulation ddt (or use "
                        "ddt optimize)");
}

/// "-" is standard input for one of the inputs and standard output for one of the outputs, which
/// the report leaves free only when it goes to a file (--report FILE).
void check_standard_streams(const Fit_options& o) {
  std::vector<std::string> readers, writers;
  const std::pair<const char*, const std::string*> inputs[] = {
      {"--input", &o.input}, {"--triangles", &o.triangles}, {"--query", &o.query}};
  const std::pair<const char*, const std::string*> outputs[] = {
      {"--report", &o.report},
      {"--grid-out", &o.grid_out},
      {"--query-out", &o.query_out},
      {"--triangles-out", &o.triangles_out}};
  for (const auto& in : inputs)
    if (*in.second == "-")
      readers.push_back(in.first);
  for (const auto& out : outputs)
    if (*out.second == "-")
      writers.push_back(out.first);
  if (readers.size() > 1)
    throw Input_error(join(readers, " and ") + " cannot both read standard input ('-')");
  if (writers.size() > 1)
    throw Input_error(join(writers, " and ") + " cannot both write standard output ('-')");
  if (!writers.empty() && writers[0] != "--report" && o.report.empty())
    throw Input_error(writers[0] +
                      " - writes standard output, where the report goes by default: give "
                      "--report FILE");
}

/// The input, its columns and the gradients.
void parse_input_options(const Options& options, const std::string& program, Fit_options& o) {
  if (!options.has("--input"))
    throw Input_error(program + " needs --input FILE (see " + program + " --help)");
  o.input = options.get("--input");
  o.triangles = options.get("--triangles");
  o.value_column = options.get("--value-column");
  if (options.has("--columns")) {
    o.columns = split(options.get("--columns"), ',');
    if (o.columns.size() < 2)
      throw Input_error("--columns needs the input's column names separated by commas, e.g. "
                        "--columns x,y,f");
  }
  o.gradients_option = options.has("--gradients");
  o.gradients = options.get_choice("--gradients", Gradient_mode::given);
  if (options.has("--sliver-circle-ratio")) {
    const std::string text = options.get("--sliver-circle-ratio");
    if (o.gradients != Gradient_mode::global_energy)
      throw Input_error("option --sliver-circle-ratio is for --gradients global-energy");
    if (!parse_double(text, o.sliver_circle_ratio) ||
        !(o.sliver_circle_ratio >= 0 && o.sliver_circle_ratio <= DDT::largest_circle_ratio))
      throw Input_error("option --sliver-circle-ratio needs a circle ratio in [0, 0.5], got '" +
                        text + "'");
  }
  o.extrapolation = options.get_choice("--extrapolation", DDT::Extrapolation::none);
  if (o.extrapolation != DDT::Extrapolation::none && !o.triangles.empty())
    throw Input_error("linear extrapolation needs the Delaunay triangulation (drop --triangles)");
}

/// The evaluations, the files written and their sizes.
void parse_output_options(const Options& options, Fit_options& o) {
  o.report = options.get("--report");
  o.mesh_out = options.get("--mesh-out");
  o.triangles_out = options.get("--triangles-out");
  options.require_together("--grid", "--grid-out");
  options.require_together("--query", "--query-out");
  o.grid = options.get_integer("--grid", 2, 100000, 0);
  o.allow_large_output = options.has("--allow-large-output");
  check_output_size(std::uint64_t(o.grid) * o.grid, "grid points",
                    "--grid " + std::to_string(o.grid), o.allow_large_output);
  o.grid_out = options.get("--grid-out");
  o.query = options.get("--query");
  o.query_out = options.get("--query-out");
  o.query_gradients = options.has("--query-gradients");
  if (o.query_gradients && o.query.empty())
    throw Input_error("option --query-gradients needs --query and --query-out");
  if (options.has("--subdivisions") && o.mesh_out.empty())
    throw Input_error("option --subdivisions needs --mesh-out");
  o.subdivisions = options.get_integer("--subdivisions", 1, 1000, 8);
  if (!o.mesh_out.empty())
    check_mesh_output_name("--mesh-out", o.mesh_out);
  check_standard_streams(o);
}

} // namespace

std::string fit_usage(const std::string& command) {
  std::string s;
  if (command == "fit")
    s = "usage: ddt fit --input FILE.csv [options]\n"
        "\n"
        "Fits the C1 Clough-Tocher spline (cubic on the three micro-triangles of every\n"
        "triangle) to values and gradients at the sites (given or estimated) and reports its\n"
        "thin-plate energy.\n"
        "\n";
  else
    s = "usage: ddt optimize --input FILE.csv [options]\n"
        "\n"
        "Data-dependent triangulation (Sharma and Sha): optimizes the triangulation of the\n"
        "sites for their data by edge swaps (by default: lowest thin-plate energy of the C1\n"
        "Clough-Tocher spline), then fits the spline on it and writes what ddt fit writes.\n"
        "The same as ddt fit --triangulation ddt; input and output options are those of ddt\n"
        "fit.\n"
        "\n";
  return s + input_text + help_text(fit_options(command)) + optimization_text +
         help_text(optimization_options()) + optimization_report_text + exit_text;
}

Fit_options parse_fit_options(const std::string& command, const std::vector<std::string>& args) {
  const std::string program = "ddt " + command;
  const Options options(program, args, all_options(command));
  Fit_options o;
  o.command = command;
  o.threads = options.get_integer("--threads", 1, maximum_threads, 0);
  if (options.has("--quiet"))
    Timed_stage::shown() = false;
  parse_input_options(options, program, o);
  parse_output_options(options, o);
  parse_triangulation_choice(options, o);
  parse_optimization_options(options, o.optimization);
  return o;
}

} // namespace ddt
