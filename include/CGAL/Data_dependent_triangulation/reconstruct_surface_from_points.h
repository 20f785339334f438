// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_RECONSTRUCT_SURFACE_FROM_POINTS_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_RECONSTRUCT_SURFACE_FROM_POINTS_H

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Data_dependent_triangulation/Clough_tocher_interpolant_3.h>
#include <CGAL/Data_dependent_triangulation/Discrete_curvature_criterion_3.h>
#include <CGAL/Data_dependent_triangulation/Flip_statistics.h>
#include <CGAL/Data_dependent_triangulation/Surface_reconstruction_options.h>
#include <CGAL/Data_dependent_triangulation/Tensor_product_bspline_surface_3.h>
#include <CGAL/Data_dependent_triangulation/Thin_plate_energy_criterion_3.h>
#include <CGAL/Data_dependent_triangulation/fit_bspline_surface.h>
#include <CGAL/Data_dependent_triangulation/flip_border_chords.h>
#include <CGAL/Data_dependent_triangulation/flip_degenerate_triangles.h>
#include <CGAL/Data_dependent_triangulation/meshless_parameterization.h>
#include <CGAL/Data_dependent_triangulation/optimize_triangle_mesh.h>
#include <CGAL/Data_dependent_triangulation/parameterize_disk_mesh.h>
#include <CGAL/Data_dependent_triangulation/remesh_in_parameter_domain.h>
#include <CGAL/Data_dependent_triangulation/triangulate_parameterized_points.h>
#include <CGAL/Data_dependent_triangulation/vertex_tangent_projectors.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/tags.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Data_dependent_triangulation {

/// \ingroup PkgDataDependentTriangulationPipeline
/// The stages of `reconstruct_surface_from_points()`, in their order.
enum class Reconstruction_stage {
  denoising,                 ///< (0) `estimate_sample_noise()`, `CGAL::jet_smooth_point_set()`
  meshless_parameterization, ///< (1) `meshless_parameterize()`
  triangulation,             ///< (2) `triangulate_parameterized_points()`
  edge_swaps,                ///< (3) `flip_degenerate_triangles()`, `optimize_triangle_mesh()`,
                             ///< `flip_border_chords()`
  mesh_parameterization,     ///< (4) `parameterize_disk_mesh()`
  remeshing,                 ///< (5) `remesh_in_parameter_domain()`
  smooth_surface,            ///< (6) the B-spline or Clough-Tocher surface, sampled
  distances                  ///< (7) the distances of the samples to the sampled surface
};

/// \ingroup PkgDataDependentTriangulationPipeline
/// The stage's name, e.g. "meshless parameterization".
inline const char* stage_name(Reconstruction_stage stage) {
  switch (stage) {
  case Reconstruction_stage::denoising:
    return "denoising";
  case Reconstruction_stage::meshless_parameterization:
    return "meshless parameterization";
  case Reconstruction_stage::triangulation:
    return "triangulation";
  case Reconstruction_stage::edge_swaps:
    return "edge swaps";
  case Reconstruction_stage::mesh_parameterization:
    return "mesh parameterization";
  case Reconstruction_stage::remeshing:
    return "remeshing";
  case Reconstruction_stage::smooth_surface:
    return "smooth surface";
  case Reconstruction_stage::distances:
    return "distances";
  }
  return "";
}

/// \ingroup PkgDataDependentTriangulationPipeline
/// The outcome of `reconstruct_surface_from_points()`.
enum class Surface_reconstruction_status {
  success,                          ///< every stage ran
  invalid_options,                  ///< `check_options()` refused the options
  meshless_parameterization_failed, ///< see `Surface_reconstruction::meshless`
  triangulation_failed,             ///< the parameter points do not triangulate
  degenerate_triangles,             ///< the Clough-Tocher energy or surface met collinear samples
  mesh_parameterization_failed,     ///< see `Surface_reconstruction::parameterization`
  remeshing_failed,                 ///< see `Surface_reconstruction::remesh_result`
  bspline_fit_failed,               ///< the least-squares system could not be solved
  non_finite_energy,                ///< the thin-plate energy overflows double precision
  non_finite_surface                ///< the sampled surface has a non-finite point
};

/// \ingroup PkgDataDependentTriangulationPipeline
/// Root mean square and largest distance of a set of points to a triangle mesh.
struct Point_set_distances {
  double rms = 0; ///< root mean square distance (0 for no points)
  double max = 0; ///< largest distance (0 for no points)
};

/// \ingroup PkgDataDependentTriangulationPipeline
/// The distances of `points` to the triangles of `mesh`: exact closest points of an AABB tree,
/// converted to double. A non-finite point gives a non-finite result.
template <class PointRange, class TriangleMesh>
Point_set_distances distances_to_mesh(const PointRange& points, const TriangleMesh& mesh) {
  typedef AABB_face_graph_triangle_primitive<TriangleMesh> Primitive;
  typedef typename Kernel_traits<typename boost::property_traits<
      typename boost::property_map<TriangleMesh, vertex_point_t>::const_type>::value_type>::Kernel
      Kernel;
  typedef AABB_tree<AABB_traits<Kernel, Primitive>> Tree;
  Tree tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.accelerate_distance_queries();
  Point_set_distances d;
  double sum = 0;
  std::size_t n = 0;
  for (const auto& p : points) {
    const double s = CGAL::to_double(tree.squared_distance(p));
    sum += s;
    d.max = (std::max)(d.max, std::sqrt(s));
    ++n;
  }
  d.rms = n ? std::sqrt(sum / double(n)) : 0;
  return d;
}

/// \ingroup PkgDataDependentTriangulationPipeline
/// What `reconstruct_surface_from_points()` computed, stage by stage. On failure the stages
/// before the failing one are filled in.
template <class Kernel> struct Surface_reconstruction {
  typedef typename Kernel::Point_2 Point_2;                 ///< a parameter point
  typedef typename Kernel::Point_3 Point_3;                 ///< a sample or a surface point
  typedef Surface_mesh<Point_3> Mesh;                       ///< the meshes
  typedef Tensor_product_bspline_surface_3<Kernel> Bspline; ///< the B-spline surface

  Surface_reconstruction_status status = Surface_reconstruction_status::success; ///< outcome
  std::string message; ///< why it failed (naming samples where it can); empty on success

  /// \name (0) The noise pre-pass
  /// @{
  Sample_noise_estimate noise; ///< what `estimate_sample_noise()` found (zeros if not run)
  /// the jet-smoothed samples, which stages 1 to 6 used; empty if the samples were not smoothed
  /// (the distances of stage 7 are those of the input samples in either case)
  std::vector<Point_3> denoised_samples;
  /// @}

  /// \name (1) Meshless parameterization
  /// @{
  Meshless_parameterization_result meshless; ///< what `meshless_parameterize()` reported
  /// @}

  /// \name (2, 3) The triangulation of the samples, and its edge swaps
  /// @{
  Mesh triangulation;                ///< vertex i is sample i; swapped in stage 3
  std::size_t border_vertices = 0;   ///< samples on the border of `triangulation`
  double min_angle_before_swaps = 0; ///< smallest angle of a triangle in R^3 (degrees)
  double min_angle_after_swaps = 0;  ///< the same after stage 3
  Flip_statistics swaps;             ///< what `optimize_triangle_mesh()` did
  double cost_before_swaps = std::numeric_limits<double>::quiet_NaN(); ///< the global cost
  double cost_after_swaps = std::numeric_limits<double>::quiet_NaN();  ///< the global cost
  std::size_t border_chords_left = 0; ///< returned by `flip_border_chords()`
  /// what `flip_degenerate_triangles()` did before the swaps
  Degenerate_triangle_flips degenerate_triangles;
  /// @}

  /// \name (4) Mesh parameterization
  /// @{
  std::vector<Point_2> parameters; ///< the parameter point of each vertex of `triangulation`
  Mesh_parameterization_result parameterization; ///< what `parameterize_disk_mesh()` reported
  /// @}

  /// \name (5) Remeshing
  /// @{
  Remesh_pattern remesh_pattern = Remesh_pattern::quad_grid; ///< the pattern used
  std::size_t remesh_resolution = 0;                         ///< grid size or levels used
  Mesh remesh;                                               ///< the regular remesh
  Remesh_result<Point_3> remesh_result; ///< what `remesh_in_parameter_domain()` reported
  /// @}

  /// \name (6) Smooth surface
  /// @{
  std::optional<Bspline> bspline; ///< the B-spline surface (empty for Clough-Tocher)
  std::size_t control_points = 0; ///< control points per side of the fit (0 if not fitted)
  double relative_smoothing = std::numeric_limits<double>::quiet_NaN(); ///< lambda of the fit
  double smoothing_weight = std::numeric_limits<double>::quiet_NaN();   ///< mu of the fit
  double rms_residual = std::numeric_limits<double>::quiet_NaN(); ///< of the fit, at the samples
  double max_residual = std::numeric_limits<double>::quiet_NaN(); ///< of the fit, at the samples
  /// the thin-plate energy: `simplified_thin_plate_energy()` of the B-spline, or the exact
  /// energy of the Clough-Tocher surface
  double surface_energy = std::numeric_limits<double>::quiet_NaN();
  std::size_t surface_samples = 0; ///< samples per side, or subdivisions per triangle
  Mesh surface;                    ///< the smooth surface, sampled
  /// @}

  /// \name (7) Distances
  /// @{
  Point_set_distances sample_distances; ///< of the samples to `surface`
  /// @}

  /// Whether every stage ran.
  bool success() const { return status == Surface_reconstruction_status::success; }
};

namespace internal {

/// The smallest angle (degrees) of a triangle of `mesh`; atan2 stays accurate near 0 and 180
/// degrees, unlike acos.
template <class Mesh> double min_angle_degrees(const Mesh& mesh) {
  double min_angle = 180;
  for (auto f : mesh.faces()) {
    auto h = mesh.halfedge(f);
    for (int k = 0; k < 3; ++k, h = mesh.next(h)) {
      const auto& a = mesh.point(mesh.source(h));
      const auto u = mesh.point(mesh.target(h)) - a;
      const auto v = mesh.point(mesh.source(mesh.prev(h))) - a;
      const double angle =
          std::atan2(std::sqrt(CGAL::to_double(CGAL::cross_product(u, v).squared_length())),
                     CGAL::to_double(u * v));
      min_angle = (std::min)(min_angle, angle * 180 / CGAL_PI);
    }
  }
  return min_angle;
}

/// Whether a triangle of `mesh` has collinear vertices (then `message` says how many).
template <class Mesh> bool has_degenerate_triangles(const Mesh& mesh, std::string& message) {
  std::size_t degenerate = 0;
  for (auto f : mesh.faces())
    degenerate += Polygon_mesh_processing::is_degenerate_triangle_face(f, mesh) ? 1 : 0;
  if (degenerate > 0)
    message = std::to_string(degenerate) + " of " + std::to_string(mesh.number_of_faces()) +
              " triangles are degenerate (collinear samples): the Clough-Tocher surface and its "
              "energy need proper triangles";
  return degenerate > 0;
}

/// The vertex data of the Clough-Tocher surface through the vertices of a mesh: the coordinates
/// as vector-valued data with the tangent-plane projectors as their gradients.
template <class Kernel, class Mesh> class Parametric_vertex_data {
  typedef std::array<double, 3> Coordinates;
  typedef std::array<typename Kernel::Vector_3, 3> Projector;
  typedef typename boost::property_map<Mesh, CGAL::vertex_index_t>::const_type Vertex_index_map;
  template <class T>
  using By_index =
      boost::iterator_property_map<typename std::vector<T>::const_iterator, Vertex_index_map>;

public:
  typedef By_index<Coordinates> Value_map;
  typedef By_index<Projector> Gradient_map;
  typedef Clough_tocher_interpolant_3<Mesh, Value_map, Gradient_map> Interpolant;

  explicit Parametric_vertex_data(const Mesh& mesh)
      : index_(get(CGAL::vertex_index, mesh)),
        projectors_(vertex_tangent_projectors<typename Kernel::Vector_3>(mesh)) {
    for (auto v : mesh.vertices()) {
      const auto& p = mesh.point(v);
      coordinates_.push_back(
          {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}});
    }
  }
  Value_map values() const { return Value_map(coordinates_.cbegin(), index_); }
  Gradient_map gradients() const { return Gradient_map(projectors_.cbegin(), index_); }

  /// The thin-plate energy of the surface over `mesh` (proper triangles).
  template <class ConcurrencyTag> double energy(const Mesh& mesh) const {
    return CGAL::to_double(
        Interpolant(mesh, values(), gradients()).template thin_plate_energy<ConcurrencyTag>());
  }

private:
  Vertex_index_map index_;
  std::vector<Coordinates> coordinates_;
  std::vector<Projector> projectors_;
};

/// The noise pre-pass: the estimate (unless `none`), then jet smoothing if asked or if the
/// estimate is at least `automatic_denoising_threshold` of the spacing. Samples with a non-finite
/// coordinate are left to the meshless stage's checks (no estimate, no smoothing).
template <class ConcurrencyTag, class Kernel>
bool denoising_stage(const std::vector<typename Kernel::Point_3>& points,
                     const Surface_reconstruction_options& o, Surface_reconstruction<Kernel>& r) {
  if (o.denoising == Sample_denoising::none)
    return true;
  for (const typename Kernel::Point_3& p : points)
    if (!(std::isfinite(to_double(p.x())) && std::isfinite(to_double(p.y())) &&
          std::isfinite(to_double(p.z()))))
      return true;
  r.noise = estimate_sample_noise(points, o.denoising_neighbours);
  const bool smooth = o.denoising == Sample_denoising::jet_smoothing ||
                      (r.noise.probes > 0 && r.noise.ratio() >= automatic_denoising_threshold);
  if (smooth && points.size() > o.denoising_neighbours) {
    r.denoised_samples = points;
    CGAL::jet_smooth_point_set<ConcurrencyTag>(r.denoised_samples,
                                               unsigned(o.denoising_neighbours));
  }
  return true;
}

/// The meshless parameterization of `points`; `known`, if not null, holds their k nearest
/// neighbours (moved into the stage instead of queried again).
template <class ConcurrencyTag, class Kernel>
bool meshless_stage(const std::vector<typename Kernel::Point_3>& points,
                    const Surface_reconstruction_options& o, Meshless_index_lists* known,
                    std::vector<typename Kernel::Point_2>& uv, Surface_reconstruction<Kernel>& r) {
  const auto np = parameters::number_of_neighbours(
      o.neighbours,
      parameters::meshless_weights(
          o.weights, parameters::inverse_distance_power(
                         o.inverse_distance_power, parameters::parameter_domain_border(o.border))));
  r.meshless = meshless_parameterize<ConcurrencyTag>(
      points, uv,
      CGAL::Named_function_parameters<Meshless_index_lists*,
                                      internal_np::meshless_neighbour_lists_t,
                                      std::decay_t<decltype(np)>>(known, np));
  if (r.meshless.status == Meshless_parameterization_status::success)
    return true;
  r.status = Surface_reconstruction_status::meshless_parameterization_failed;
  r.message = std::string("meshless parameterization failed (") +
              status_message(r.meshless.status) + "): " + r.meshless.message;
  switch (r.meshless.status) {
  case Meshless_parameterization_status::boundary_not_found:
    r.message += " (is the surface closed, or does it have holes? the pipeline needs one "
                 "disk-like surface)";
    break;
  case Meshless_parameterization_status::disconnected_neighbourhood_graph:
    r.message += " (several surfaces, or too few neighbours for the sampling)";
    break;
  case Meshless_parameterization_status::too_few_neighbours:
    r.message += " (raise the number of neighbours)";
    break;
  default:
    break;
  }
  return false;
}

template <class Kernel>
bool triangulation_stage(const std::vector<typename Kernel::Point_3>& points,
                         const std::vector<typename Kernel::Point_2>& uv,
                         Surface_reconstruction<Kernel>& r) {
  const Parameter_triangulation_result t =
      triangulate_parameterized_points(points, uv, r.triangulation);
  r.border_vertices = t.border.size();
  if (t.status == Parameter_triangulation_status::success)
    return true;
  r.status = Surface_reconstruction_status::triangulation_failed;
  r.message = std::string("triangulation of the parameter points failed (") +
              status_name(t.status) + "): " + t.message;
  return false;
}

/// False, with the status and message, for an energy that overflowed.
template <class Kernel> bool finite_energy(double energy, Surface_reconstruction<Kernel>& r) {
  if (std::isfinite(energy))
    return true;
  r.status = Surface_reconstruction_status::non_finite_energy;
  r.message = "the thin-plate energy of the Clough-Tocher surface exceeds the largest double: "
              "the coordinates are too large (rescale the samples)";
  return false;
}

inline Discrete_curvature_cost curvature_cost(Reconstruction_swaps swaps) {
  switch (swaps) {
  case Reconstruction_swaps::gaussian_curvature:
    return Discrete_curvature_cost::absolute_gaussian_curvature;
  case Reconstruction_swaps::absolute_curvature:
    return Discrete_curvature_cost::absolute_curvature;
  case Reconstruction_swaps::total_curvature:
    return Discrete_curvature_cost::total_curvature;
  default:
    return Discrete_curvature_cost::absolute_mean_curvature;
  }
}

template <class ConcurrencyTag, class Kernel>
bool edge_swap_stage(const Surface_reconstruction_options& o, Surface_reconstruction<Kernel>& r) {
  typedef typename Surface_reconstruction<Kernel>::Mesh Mesh;
  Mesh& mesh = r.triangulation;
  // Collinear samples make triangles that no criterion can judge: swap them away first.
  r.degenerate_triangles = flip_degenerate_triangles(mesh);
  if (o.swaps == Reconstruction_swaps::thin_plate_energy) {
    if (has_degenerate_triangles(mesh, r.message)) {
      r.status = Surface_reconstruction_status::degenerate_triangles;
      return false;
    }
    // The data stay those of the lifted Delaunay triangulation: the vertex normals (and with
    // them the projectors) are not re-estimated after the swaps.
    const Parametric_vertex_data<Kernel, Mesh> data(mesh);
    Thin_plate_energy_criterion_3<Kernel, typename Parametric_vertex_data<Kernel, Mesh>::Value_map,
                                  typename Parametric_vertex_data<Kernel, Mesh>::Gradient_map>
        criterion(data.values(), data.gradients());
    r.cost_before_swaps = data.template energy<ConcurrencyTag>(mesh);
    if (!finite_energy(r.cost_before_swaps, r))
      return false;
    r.swaps = optimize_triangle_mesh(mesh, criterion, parameters::avoid_border_chords(true));
    r.cost_after_swaps = data.template energy<ConcurrencyTag>(mesh);
  } else if (o.swaps != Reconstruction_swaps::none) {
    Discrete_curvature_criterion_3<Mesh> criterion(mesh, curvature_cost(o.swaps));
    r.cost_before_swaps = criterion.global_cost();
    r.swaps = optimize_triangle_mesh(mesh, criterion, parameters::avoid_border_chords(true));
    r.cost_after_swaps = criterion.global_cost();
  }
  // Chords (interior edges joining two border vertices) would give degenerate triangles on the
  // straight sides of a square border: the swaps add none, and those of the lifted Delaunay
  // triangulation (ears at the corners of the meshless parameterization's square) are swapped
  // away.
  r.border_chords_left = flip_border_chords(mesh);
  r.min_angle_after_swaps = min_angle_degrees(mesh);
  return true;
}

template <class Kernel>
bool mesh_parameterization_stage(const Surface_reconstruction_options& o,
                                 Surface_reconstruction<Kernel>& r) {
  typedef typename Surface_reconstruction<Kernel>::Point_2 Point_2;
  r.parameters.assign(r.triangulation.number_of_vertices(), Point_2(0, 0));
  auto uv_map = boost::make_iterator_property_map(r.parameters.begin(),
                                                  get(CGAL::vertex_index, r.triangulation));
  r.parameterization = parameterize_disk_mesh(r.triangulation, uv_map, o.parameterization,
                                              parameters::parameter_domain_border(o.border));
  // Folded triangles are not fatal: the remesh still lifts through the uv triangles.
  if (r.parameterization.status == Mesh_parameterization_status::success ||
      r.parameterization.status == Mesh_parameterization_status::flipped_triangles)
    return true;
  r.status = Surface_reconstruction_status::mesh_parameterization_failed;
  r.message = std::string("mesh parameterization (") + choice_name(o.parameterization) +
              ") failed: " + r.parameterization.message;
  return false;
}

/// The default grid remesh resolution: about as many grid vertices as samples, within [9, 257].
inline std::size_t default_grid_resolution(std::size_t samples) {
  return std::size_t(std::clamp(std::round(std::sqrt(double(samples))), 9., 257.));
}

template <class Kernel>
bool remesh_stage(const Surface_reconstruction_options& o, Surface_reconstruction<Kernel>& r) {
  r.remesh_pattern = remesh_pattern(o);
  r.remesh_resolution = o.remesh_resolution > 0 ? o.remesh_resolution
                        : r.remesh_pattern == Remesh_pattern::quad_grid
                            ? default_grid_resolution(r.triangulation.number_of_vertices())
                            : 5;
  auto uv_map = boost::make_iterator_property_map(r.parameters.begin(),
                                                  get(CGAL::vertex_index, r.triangulation));
  r.remesh_result = remesh_in_parameter_domain(
      r.triangulation, uv_map, r.remesh, r.remesh_pattern, r.remesh_resolution,
      parameters::area_equalizing_iterations(o.area_smoothing));
  if (r.remesh_result.status == Remesh_status::success)
    return true;
  r.status = Surface_reconstruction_status::remeshing_failed;
  r.message = "remeshing failed: " + r.remesh_result.message;
  return false;
}

/// The default number of B-spline control points per side: about one per two samples, within
/// [4, 128].
inline std::size_t default_control_points(std::size_t samples) {
  return std::size_t(std::clamp(std::round(std::sqrt(double(samples) / 2.)), 4., 128.));
}

template <class Kernel>
bool fit_bspline_stage(const std::vector<typename Kernel::Point_3>& points,
                       const Surface_reconstruction_options& o, Surface_reconstruction<Kernel>& r) {
  std::vector<std::pair<double, double>> uv(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    uv[i] = {CGAL::to_double(r.parameters[i].x()), CGAL::to_double(r.parameters[i].y())};
  const std::size_t c =
      o.control_points > 0 ? o.control_points : default_control_points(points.size());
  r.control_points = c;
  // lambda = 1e-6 (8 h)^4 for the knot spacing h = 1 / (c - 3): 1e-6 on an 11 x 11 net and less
  // on finer nets, so that the smoothing bias vanishes as the samples (and the net) densify: the
  // surface converges to the sampled one (a fixed lambda would converge to the thin-plate
  // smoothing spline of that lambda). lambda is a pure number: the residuals and the energy over
  // the unit parameter square both scale like the square of the coordinates.
  if (!o.smoothing_weight)
    r.relative_smoothing =
        o.relative_smoothing ? *o.relative_smoothing : 1e-6 * std::pow(8. / double(c - 3), 4);
  const auto fit =
      o.smoothing_weight
          ? fit_bspline_surface<Kernel>(uv, points, c, c,
                                        parameters::smoothing_weight(*o.smoothing_weight))
          : fit_bspline_surface<Kernel>(uv, points, c, c,
                                        parameters::relative_smoothing(r.relative_smoothing));
  if (fit.status != Bspline_fit_status::success) {
    r.status = Surface_reconstruction_status::bspline_fit_failed;
    r.message = "B-spline fit failed: " + fit.message;
    return false;
  }
  r.smoothing_weight = fit.smoothing_weight;
  r.rms_residual = fit.rms_residual;
  r.max_residual = fit.max_residual;
  r.bspline = fit.surface;
  return true;
}

template <class Kernel> void interpolate_bspline_stage(Surface_reconstruction<Kernel>& r) {
  // The remesh grid is stored by rows of equal v; the spline's first parameter is u.
  const Remesh_result<typename Kernel::Point_3>& g = r.remesh_result;
  std::vector<typename Kernel::Point_3> by_u(g.grid.size());
  for (std::size_t j = 0; j < g.rows; ++j)
    for (std::size_t i = 0; i < g.cols; ++i)
      by_u[i * g.rows + j] = g.grid[j * g.cols + i];
  r.bspline = interpolate_bspline_surface<Kernel>(by_u, g.cols, g.rows);
}

template <class ConcurrencyTag, class Kernel>
bool smooth_surface_stage(const std::vector<typename Kernel::Point_3>& points,
                          const Surface_reconstruction_options& o,
                          Surface_reconstruction<Kernel>& r) {
  typedef typename Surface_reconstruction<Kernel>::Mesh Mesh;
  const bool clough_tocher = o.surface == Reconstructed_surface::clough_tocher;
  r.surface_samples = o.surface_samples > 0 ? o.surface_samples : clough_tocher ? 4 : 65;
  if (o.surface == Reconstructed_surface::bspline_fit && !fit_bspline_stage(points, o, r))
    return false;
  if (o.surface == Reconstructed_surface::bspline_interpolation)
    interpolate_bspline_stage(r);
  if (r.bspline) {
    r.bspline->sample(r.surface, r.surface_samples, r.surface_samples);
    r.surface_energy = CGAL::to_double(r.bspline->simplified_thin_plate_energy());
    return true;
  }
  if (has_degenerate_triangles(r.triangulation, r.message)) {
    r.status = Surface_reconstruction_status::degenerate_triangles;
    return false;
  }
  // The vertex normals of the optimized triangulation (those of the energy swaps belonged to
  // the triangulation before them).
  const Parametric_vertex_data<Kernel, Mesh> data(r.triangulation);
  const typename Parametric_vertex_data<Kernel, Mesh>::Interpolant interpolant(
      r.triangulation, data.values(), data.gradients());
  interpolant.sample(r.surface, r.surface_samples);
  r.surface_energy = CGAL::to_double(interpolant.template thin_plate_energy<ConcurrencyTag>());
  return finite_energy(r.surface_energy, r);
}

template <class Kernel>
bool distances_stage(const std::vector<typename Kernel::Point_3>& points,
                     Surface_reconstruction<Kernel>& r) {
  r.sample_distances = distances_to_mesh(points, r.surface);
  // success means finite: a surface with a non-finite point is a failure, not a result
  if (std::isfinite(r.sample_distances.rms) && std::isfinite(r.sample_distances.max))
    return true;
  r.status = Surface_reconstruction_status::non_finite_surface;
  std::ostringstream message;
  message << "the smooth surface has non-finite points (distances to the samples: rms "
          << r.sample_distances.rms << ", max " << r.sample_distances.max
          << "); the input is too degenerate for the chosen surface";
  r.message = message.str();
  return false;
}

/// An observer that ignores the stages.
struct Ignore_reconstruction_stages {
  template <class Reconstruction>
  void operator()(Reconstruction_stage, bool, const Reconstruction&) const {}
};

/// `reconstruct_surface_from_points()`; `known_neighbours`, if not null, holds the k nearest
/// neighbours of every sample (k = `neighbours` of the options, as `point_cloud_components()`
/// queried them): the meshless stage moves them in instead of querying them again, unless the
/// samples were smoothed (then they are freed).
template <class ConcurrencyTag, class Point_3, class StageObserver>
Surface_reconstruction<typename Kernel_traits<Point_3>::Kernel>
reconstruct_surface(const std::vector<Point_3>& points,
                    const Surface_reconstruction_options& options, StageObserver observer,
                    Meshless_index_lists* known_neighbours) {
  typedef typename Kernel_traits<Point_3>::Kernel Kernel;
  typedef Reconstruction_stage Stage;
  Surface_reconstruction<Kernel> r;
  r.message = check_options(options);
  if (!r.message.empty()) {
    r.status = Surface_reconstruction_status::invalid_options;
    return r;
  }
  // Runs `stage` between the observer's two calls; false when it failed.
  auto run = [&](Stage stage, auto&& body) {
    observer(stage, false, r);
    if (!body())
      return false;
    observer(stage, true, r);
    return true;
  };
  run(Stage::denoising, [&] { return denoising_stage<ConcurrencyTag>(points, options, r); });
  // Stages 1 to 6 see the smoothed samples if there are any; the distances are the input's.
  const std::vector<Point_3>& samples = r.denoised_samples.empty() ? points : r.denoised_samples;
  // Neighbours of the input samples are not those of the smoothed ones.
  Meshless_index_lists* known = r.denoised_samples.empty() ? known_neighbours : nullptr;
  if (known_neighbours && !known)
    *known_neighbours = Meshless_index_lists();
  std::vector<typename Kernel::Point_2> uv;
  if (!run(Stage::meshless_parameterization,
           [&] { return meshless_stage<ConcurrencyTag>(samples, options, known, uv, r); }) ||
      !run(Stage::triangulation, [&] { return triangulation_stage(samples, uv, r); }))
    return r;
  uv = std::vector<typename Kernel::Point_2>(); // free the memory before the swaps
  r.min_angle_before_swaps = min_angle_degrees(r.triangulation);
  if (!run(Stage::edge_swaps, [&] { return edge_swap_stage<ConcurrencyTag>(options, r); }) ||
      !run(Stage::mesh_parameterization, [&] { return mesh_parameterization_stage(options, r); }) ||
      !run(Stage::remeshing, [&] { return remesh_stage(options, r); }) ||
      !run(Stage::smooth_surface,
           [&] { return smooth_surface_stage<ConcurrencyTag>(samples, options, r); }))
    return r;
  run(Stage::distances, [&] { return distances_stage(points, r); });
  return r;
}

} // namespace internal

/*!
\ingroup PkgDataDependentTriangulationPipeline

Hormann's pipeline from a point cloud sampled on a disk-like surface to a smooth surface:
(0) with noisy samples (`Sample_denoising::automatic`: the noise that `estimate_sample_noise()`
finds is at least `automatic_denoising_threshold` = 0.1 of the sample spacing),
`CGAL::jet_smooth_point_set()` of the samples, which stages 1 to 6 then use (sample i stays
vertex i, at its smoothed position), (1) the meshless parameterization of the samples
(Floater-Reimers), (2) the Delaunay triangulation of the parameter points lifted to the samples, (3)
edge swaps that lower a discrete curvature or the Clough-Tocher thin-plate energy (the degenerate
triangles of collinear samples swapped away before, the border chords after), (4) a mesh
parameterization through CGAL's `Surface_mesh_parameterization`, (5) a regular remesh in the
parameter domain, (6) a cubic B-spline surface (fitted to the samples or interpolating the quad
remesh) or the C<sup>1</sup> Clough-Tocher surface over the optimized triangulation, sampled into a
mesh, and (7) the distances of the (input) samples to that mesh.

Each stage is one of the package's functions; this one composes them with the choices of
`options` and stops at the first stage that fails, with a status and a message that names the
problem (a closed surface, several surfaces, duplicate or collinear parameter points, ...).

\tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
        `CGAL::Parallel_if_available_tag`: the independent per-sample work (neighbourhoods,
        local rings, energies) runs on all cores with oneTBB; the result is that of the
        sequential run bit for bit
\tparam Point_3 the point type of a CGAL kernel with exact predicates (e.g.
        `Exact_predicates_inexact_constructions_kernel::Point_3`)
\tparam StageObserver a callable `observer(Reconstruction_stage stage, bool done,
        const Surface_reconstruction<Kernel>& result)`, called when a stage starts (`done` =
        false) and when it ends successfully (`done` = true, with that stage's results filled
        in); for `Reconstruction_swaps::none` the edge-swap stage only swaps the border chords

\param points the samples (finite, pairwise distinct, at least 3)
\param options the choices of each stage (`check_options()` must accept them)
\param observer told of each stage (progress display, timing)
*/
template <class ConcurrencyTag = Sequential_tag, class Point_3,
          class StageObserver = internal::Ignore_reconstruction_stages>
Surface_reconstruction<typename Kernel_traits<Point_3>::Kernel>
reconstruct_surface_from_points(const std::vector<Point_3>& points,
                                const Surface_reconstruction_options& options,
                                StageObserver observer = StageObserver()) {
  return internal::reconstruct_surface<ConcurrencyTag>(points, options, observer, nullptr);
}

} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_RECONSTRUCT_SURFACE_FROM_POINTS_H
