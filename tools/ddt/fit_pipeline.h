// The stages shared by `ddt fit` and `ddt optimize`: options (fit_options.cpp), reading and
// checking the sites, gradient estimation, and the output stage that fits the spline on a
// triangulation and writes the report, grid, queries and sampled surface. `ddt optimize`
// (optimize.cpp) only adds the optimization of the triangulation between these stages.
#ifndef DDT_TOOL_FIT_PIPELINE_H
#define DDT_TOOL_FIT_PIPELINE_H

#include "errors.h"
#include "json_report.h"
#include "mesh_output.h"
#include "output_files.h"
#include "stopwatch.h"
#include "triangles.h"

#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Data_dependent_triangulation/Choice_names.h>
#include <CGAL/Data_dependent_triangulation/Dyn_levin_rippa_criterion_2.h>
#include <CGAL/Data_dependent_triangulation/Gradient_estimation.h>
#include <CGAL/Data_dependent_triangulation/parameters.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace ddt {

namespace DDT = CGAL::Data_dependent_triangulation;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef K::Vector_2 Vector_2;
typedef K::Vector_3 Vector_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef Mesh::Vertex_index Vertex_index;
// Vertices carry their input row. The constrained face base lets a user-given planar
// triangulation be rebuilt as a constrained triangulation and then copied into a plain
// Triangulation_2 of the same data structure (optimize.cpp); the flags are unused otherwise.
typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K> Vertex_base;
typedef CGAL::Constrained_triangulation_face_base_2<K> Face_base;
typedef CGAL::Triangulation_data_structure_2<Vertex_base, Face_base> Tds;
typedef CGAL::Delaunay_triangulation_2<K, Tds> Delaunay;
/// What the planar spline and the planar flipper work on (Delaunay derives from it).
typedef CGAL::Triangulation_2<K, Tds> Planar_triangulation;

/// Vertex data stored by row: the row of a planar vertex is its info, that of a mesh vertex its
/// index.
template <class Key, class T> struct Row_map {
  typedef Key key_type;
  typedef T value_type;
  typedef const T& reference;
  typedef boost::readable_property_map_tag category;
  const std::vector<T>* data;
  friend reference get(const Row_map& map, key_type v) { return (*map.data)[row_of(v)]; }
  static std::size_t row_of(Planar_triangulation::Vertex_handle v) { return v->info(); }
  static std::size_t row_of(Vertex_index v) { return std::size_t(v); }
};

template <class T> using Planar_row_map = Row_map<Planar_triangulation::Vertex_handle, T>;
template <class T> using Mesh_row_map = Row_map<Vertex_index, T>;

enum class Mode { planar, surface, parametric };

enum class Gradient_mode { given, local, global_energy, global_curvature, tangent_plane };

/// The swap criteria of `ddt optimize --criterion`.
enum class Criterion {
  energy,
  delaunay,
  angle_between_normals,
  jump_in_normal_derivatives,
  deviation_from_linear_polynomials,
  smoothness_of_contours,
  mean_curvature,
  gaussian_curvature
};

/// The names of the program's own choices (options and report), by the library's convention
/// (CGAL/Data_dependent_triangulation/Choice_names.h; fit_options.cpp).
const std::array<DDT::Choice_name<Mode>, 3>& choice_names(Mode);
const std::array<DDT::Choice_name<Gradient_mode>, 5>& choice_names(Gradient_mode);
const std::array<DDT::Choice_name<Criterion>, 8>& choice_names(Criterion);
/// Whether the criterion is one of the Dyn-Levin-Rippa costs (the ones with --aggregation).
bool is_dyn_levin_rippa(Criterion criterion);

/// The options of `ddt optimize` (and of `ddt fit --triangulation ddt`).
struct Optimization_options {
  bool enabled = false;
  Criterion criterion = Criterion::energy;
  DDT::Aggregation aggregation = DDT::Aggregation::l1;
  DDT::Flip_order order = DDT::Flip_order::priority_queue;
  std::optional<std::size_t> max_swaps;
  std::size_t rounds = 1;         // --reestimate
  bool reestimate_option = false; // --reestimate given
  std::optional<double> maximum_normal_angle;
};

struct Fit_options {
  std::string command; // "fit" or "optimize", for messages and the report
  std::string input, triangles, report, grid_out, query, query_out, mesh_out, triangles_out;
  std::string value_column;         // --value-column, lower case; empty: f, or z of a height field
  std::vector<std::string> columns; // --columns: the input's column names; empty: its header
  bool gradients_option = false;
  Gradient_mode gradients = Gradient_mode::given;
  double sliver_circle_ratio = DDT::default_sliver_circle_ratio; // --sliver-circle-ratio
  DDT::Extrapolation extrapolation = DDT::Extrapolation::none;
  std::size_t grid = 0, subdivisions = 8;
  bool allow_large_output = false; // outputs beyond default_output_limit
  bool query_gradients = false;    // --query-gradients: s,sx,sy at the queries
  std::size_t threads = 0;         // --threads; 0: all cores
  Optimization_options optimization;
};

/// The options of `ddt <command>` ("fit" or "optimize"); bad usage throws Input_error.
Fit_options parse_fit_options(const std::string& command, const std::vector<std::string>& args);
/// The --help text of `ddt <command>`.
std::string fit_usage(const std::string& command);

/// How the stored sites relate to the input: coordinates times 2^-coordinate_exponent, values
/// times 2^-value_exponent, gradients times 2^(coordinate_exponent - value_exponent). Both are
/// zero unless the extent of the sites is far from 1 (see scale_sites()). A product with a power
/// of two is exact in binary floating point, so every orientation, in-circle and energy
/// comparison is the same as on the input; with equal exponents (the rule) gradients, angles and
/// energies are unchanged too, and the double computations are exact images of the unscaled ones.
struct Scaling {
  int coordinate_exponent = 0;
  int value_exponent = 0;
  double coordinate_to_input(double x) const { return std::ldexp(x, coordinate_exponent); }
  double coordinate_from_input(double x) const { return std::ldexp(x, -coordinate_exponent); }
  double value_to_input(double f) const { return std::ldexp(f, value_exponent); }
  /// E = integral of squared second derivatives over the area: E_input = E x 2^(2 (v - c)).
  double energy_to_input(double e) const { return std::ldexp(e, energy_exponent()); }
  int energy_exponent() const { return 2 * (value_exponent - coordinate_exponent); }
};

/// The sites and their data. Planar sites have z = 0 and gradients (fx, fy, 0), so that the
/// same points serve the Delaunay triangulation and a mesh in the plane z = 0.
struct Sites {
  Mode mode = Mode::planar;
  Row_origin origin;
  std::size_t header_line = 0;
  std::vector<Point_3> points;
  std::vector<double> values;      // empty in parametric mode
  std::vector<Vector_3> gradients; // empty in parametric mode and for estimated planar gradients
  std::string value_column;        // the input column of the values; empty in parametric mode
  Scaling scaling;                 // identity unless scale_sites() changed the data
};

/// Reads the sites and checks them against the options (mode, gradients, criterion, ...). Without
/// --gradients and without gradient columns it chooses an estimator (in `o.gradients`).
Sites read_sites(Fit_options& o);

/// Scales the sites by powers of two when the extent of their bounding box is outside
/// [2^-40, 2^40] (squared distances and the energy's fourth powers would overflow or underflow
/// there): to an extent in [1, 4). A range that cannot be scaled exactly is an Input_error.
void scale_sites(Sites& sites);

/// The energy of the scaled spline in input units; an energy that is not a finite double (it
/// exceeds the largest double) is an Input_error.
double input_energy(const Sites& sites, double energy);

struct Timings {
  double triangulation = 0, gradients = 0, optimization = 0, energy = 0, evaluation = 0,
         sampling = 0;
};

/// What `ddt optimize` adds to the report (after "energy" and "min_angle_deg").
struct Optimization_report {
  bool present = false;
  Json_object members;
  /// The energy and the smallest angle of the final triangulation with the final gradients: the
  /// output stage reports them instead of computing them a second time.
  std::optional<double> energy_after, min_angle_after;
};

/// Estimation problems are warnings, not errors: every vertex still gets a gradient.
void warn_about_status(Gradient_mode mode, DDT::Gradient_estimation_status status);

/// The planar estimators on a triangulation of the sites; gradients by row.
DDT::Gradient_estimation_status estimate_planar_gradients(const Fit_options& o,
                                                          const Planar_triangulation& tr,
                                                          const Sites& sites,
                                                          std::vector<Vector_2>& gradients);

/// The Delaunay triangulation of the sites; a collinear set is an Input_error.
void build_delaunay(const Sites& sites, Delaunay& dt);

/// Reads --triangles, checks it against the sites (manifold, oriented, every row used, planar
/// embedding for planar data) and builds the mesh (vertex i is row i).
Triangle_list read_checked_triangles(const Fit_options& o, const Sites& sites, Mesh& mesh);

/// The smallest angle of the triangles, in degrees, measured in R^3 (planar sites have z = 0).
double min_angle_degrees(const Sites& sites, const std::vector<Triangle>& triangles);
/// The same for the finite faces of `tr`, without a copy of all its triangles.
double min_angle_degrees(const Sites& sites, const Planar_triangulation& tr);

/// The finite faces of a planar triangulation as rows, counter-clockwise.
std::vector<Triangle> triangles_of(const Planar_triangulation& tr);
/// The faces of a mesh whose vertex i is row i, in the mesh's orientation.
std::vector<Triangle> triangles_of(const Mesh& mesh);

/// The gradients of the three coordinates in parametric mode: the rows of the tangent-plane
/// projector I - n n^T, n the unit vertex normal of the mesh (by row).
void vertex_normal_projectors(const Mesh& mesh, std::vector<std::array<Vector_3, 3>>& projectors);

/// Tangent-plane gradient estimates of the values on the mesh (by row).
DDT::Gradient_estimation_status tangent_plane_gradients(const Mesh& mesh, const Sites& sites,
                                                        std::vector<Vector_3>& gradients);

/// The planar spline on `tr`, then the output stage (energy, evaluations, mesh, report).
void fit_planar(const Fit_options& o, const Sites& sites, const Planar_triangulation& tr,
                const std::string& triangulation, const std::vector<Vector_2>& gradients,
                std::optional<DDT::Gradient_estimation_status> status, Timings& timings,
                const Optimization_report& optimization);

/// The spline of scalar data on a mesh, then the output stage.
void fit_scalar_mesh(const Fit_options& o, const Sites& sites, const Mesh& mesh,
                     const std::string& triangulation, const std::vector<Vector_3>& gradients,
                     std::optional<DDT::Gradient_estimation_status> status, Timings& timings,
                     const Optimization_report& optimization);

/// The parametric spline surface (the coordinates as data) on a mesh, then the output stage.
void fit_parametric_mesh(const Fit_options& o, const Sites& sites, const Mesh& mesh,
                         const std::string& triangulation,
                         const std::vector<std::array<Vector_3, 3>>& projectors, Timings& timings,
                         const Optimization_report& optimization);

/// The coordinates of the points as vector-valued data (by row).
std::vector<std::array<double, 3>> coordinates_of(const std::vector<Point_3>& points);

/// A thin-plate energy as reported (input units) and, where it is known, a certified enclosure
/// [lower, upper] of it in the units of the swap criterion (the scaled data), which
/// `ldexp(., to_input_exponent)` turns into input units.
struct Energy_value {
  double reported = 0;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  int to_input_exponent = 0;
};

/// The thin-plate energy of the planar spline on `tr` (gradients by row), with its certified
/// enclosure.
Energy_value planar_energy_value(const Planar_triangulation& tr, const Sites& sites,
                                 const std::vector<Vector_2>& gradients);
/// The thin-plate energy of the spline of scalar data on the mesh (gradients by row).
double scalar_mesh_energy(const Mesh& mesh, const Sites& sites,
                          const std::vector<Vector_3>& gradients);
/// Refuses (Input_error) a mesh with a degenerate triangle (three collinear vertices, decided
/// exactly): the Clough-Tocher element, hence its surface and energy, needs a proper triangle.
void check_no_degenerate_triangles(const Mesh& mesh);
/// The thin-plate energy of the parametric spline surface on the mesh (sum over coordinates);
/// an Input_error if the mesh has a degenerate triangle.
double parametric_mesh_energy(const Mesh& mesh,
                              const std::vector<std::array<Vector_3, 3>>& projectors);

} // namespace ddt

#endif // DDT_TOOL_FIT_PIPELINE_H
