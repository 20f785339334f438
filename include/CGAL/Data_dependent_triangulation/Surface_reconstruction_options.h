// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_SURFACE_RECONSTRUCTION_OPTIONS_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_SURFACE_RECONSTRUCTION_OPTIONS_H

#include <CGAL/Data_dependent_triangulation/Choice_names.h>
#include <CGAL/Data_dependent_triangulation/denoise_samples.h>
#include <CGAL/Data_dependent_triangulation/meshless_parameterization.h>
#include <CGAL/Data_dependent_triangulation/parameterize_disk_mesh.h>
#include <CGAL/Data_dependent_triangulation/remesh_in_parameter_domain.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>

namespace CGAL {
namespace Data_dependent_triangulation {

/// \ingroup PkgDataDependentTriangulationPipeline
/// The edge swaps of `reconstruct_surface_from_points()` on the lifted triangulation of the
/// samples.
enum class Reconstruction_swaps {
  /// none: the Delaunay triangulation of the parameter points, lifted
  none,
  /// `Discrete_curvature_criterion_3` with `absolute_mean_curvature`
  mean_curvature,
  /// `Discrete_curvature_criterion_3` with `absolute_gaussian_curvature`
  gaussian_curvature,
  /// `Discrete_curvature_criterion_3` with `absolute_curvature`
  absolute_curvature,
  /// `Discrete_curvature_criterion_3` with `total_curvature`
  total_curvature,
  /// `Thin_plate_energy_criterion_3` of the Clough-Tocher surface through the samples
  thin_plate_energy
};

/// \ingroup PkgDataDependentTriangulationPipeline
/// The smooth surface `reconstruct_surface_from_points()` ends with.
enum class Reconstructed_surface {
  /// a cubic B-spline fitted to the samples at their mesh parameters (least squares plus a
  /// thin-plate smoothing term, `fit_bspline_surface()`)
  bspline_fit,
  /// the cubic B-spline interpolating the quad remesh (`interpolate_bspline_surface()`)
  bspline_interpolation,
  /// the C<sup>1</sup> Clough-Tocher surface over the optimized triangulation of the samples
  clough_tocher
};

/// \ingroup PkgDataDependentTriangulationPipeline
/// The choices of `reconstruct_surface_from_points()`: what Hormann's pipeline does at each
/// stage. The defaults are those of the `ddt reconstruct` program.
struct Surface_reconstruction_options {
  /// (0) the noise pre-pass
  Sample_denoising denoising = Sample_denoising::automatic;
  /// (0) nearest neighbours of the jet fits of the noise estimate and of the smoothing (6 to 200)
  std::size_t denoising_neighbours = 24;
  /// (1) nearest neighbours per sample of the meshless parameterization, at least 3
  std::size_t neighbours = 16;
  /// (1) the meshless convex-combination weights
  Meshless_weights weights = Meshless_weights::shape_preserving;
  /// (1) the power of `Meshless_weights::inverse_distance` (1: chord length)
  double inverse_distance_power = 1;
  /// (1, 4) the convex border of the parameter domain
  Parameter_domain_border border = Parameter_domain_border::square;
  /// (3) the edge swaps
  Reconstruction_swaps swaps = Reconstruction_swaps::mean_curvature;
  /// (4) the mesh parameterization
  Mesh_parameterization_method parameterization = Mesh_parameterization_method::mean_value;
  /// (5) the remesh pattern; empty: `quad_grid` when the parameterization covers the unit
  /// square (`covers_unit_square()`), `inscribed_triangle_subdivision` otherwise
  std::optional<Remesh_pattern> remesh;
  /// (5) grid vertices per side (2 to 4097) or subdivision levels (1 to 11); 0: grid vertices
  /// about the square root of the number of samples within [9, 257], 5 levels
  std::size_t remesh_resolution = 0;
  /// (5) area-equalizing smoothing iterations of the planar remesh
  std::size_t area_smoothing = 0;
  /// (6) the smooth surface
  Reconstructed_surface surface = Reconstructed_surface::bspline_fit;
  /// (6) control points per side of the B-spline fit (4 to 1024); 0: about one per two samples
  /// within [4, 128]
  std::size_t control_points = 0;
  /// (6) the absolute smoothing weight mu of the B-spline fit (overrides `relative_smoothing`)
  std::optional<double> smoothing_weight;
  /// (6) lambda = mu / m of the fit; empty: 1e-6 (8 h)^4 for the knot spacing h = 1 / (c - 3)
  /// of c control points per side (less smoothing on finer nets: the surface converges as the
  /// samples densify)
  std::optional<double> relative_smoothing;
  /// (6) samples per side of the sampled B-spline surface (2 to 4097), or subdivisions of each
  /// triangle of the Clough-Tocher surface (1 to 4097); 0: 65, or 4 for Clough-Tocher
  std::size_t surface_samples = 0;
};

/// \ingroup PkgDataDependentTriangulationPipeline
/// Whether the parameterization of `options` maps the border onto the whole unit square, as the
/// `quad_grid` and `triangle_subdivision` remeshes need: a square border and a fixed-border
/// method (not `lscm` or `arap`).
inline bool covers_unit_square(const Surface_reconstruction_options& options) {
  const bool free_border = options.parameterization == Mesh_parameterization_method::lscm ||
                           options.parameterization == Mesh_parameterization_method::arap;
  return !free_border && options.border == Parameter_domain_border::square;
}

/// \ingroup PkgDataDependentTriangulationPipeline
/// The remesh pattern `options` asks for, its default filled in.
inline Remesh_pattern remesh_pattern(const Surface_reconstruction_options& options) {
  if (options.remesh)
    return *options.remesh;
  return covers_unit_square(options) ? Remesh_pattern::quad_grid
                                     : Remesh_pattern::inscribed_triangle_subdivision;
}

/// \ingroup PkgDataDependentTriangulationPipeline
/// Empty when `reconstruct_surface_from_points()` accepts `options`; otherwise what is wrong
/// with them (a value out of range, or choices that do not go together).
inline std::string check_options(const Surface_reconstruction_options& options) {
  const Remesh_pattern remesh = remesh_pattern(options);
  const bool grid = remesh == Remesh_pattern::quad_grid;
  const bool bspline = options.surface != Reconstructed_surface::clough_tocher;
  auto in = [](std::size_t x, std::size_t low, std::size_t high) {
    return x == 0 || (x >= low && x <= high);
  };
  if (options.denoising_neighbours < 6 || options.denoising_neighbours > 200)
    return "the number of neighbours of the noise pre-pass must be between 6 and 200";
  if (options.neighbours < 3 || options.neighbours > 200)
    return "the number of neighbours must be between 3 and 200";
  if (!(options.inverse_distance_power >= 0 && options.inverse_distance_power <= 10))
    return "the inverse-distance power must be between 0 and 10";
  if (remesh != Remesh_pattern::inscribed_triangle_subdivision && !covers_unit_square(options))
    return "the grid and subdivision remeshes cover the unit square: they need a square border "
           "and a fixed-border parameterization (use the triangle remesh)";
  if (!(grid ? in(options.remesh_resolution, 2, 4097) : in(options.remesh_resolution, 1, 11)))
    return grid ? "the grid remesh resolution must be between 2 and 4097"
                : "the subdivision levels must be between 1 and 11";
  if (options.surface == Reconstructed_surface::bspline_interpolation && !grid)
    return "the B-spline interpolation interpolates the quad remesh: it needs the grid remesh";
  if (options.control_points != 0 && (options.surface != Reconstructed_surface::bspline_fit ||
                                      !in(options.control_points, 4, 1024)))
    return "the number of control points applies to the B-spline fit, between 4 and 1024";
  if (options.surface != Reconstructed_surface::bspline_fit &&
      (options.smoothing_weight || options.relative_smoothing))
    return "the smoothing applies to the B-spline fit only";
  for (const std::optional<double>& s : {options.smoothing_weight, options.relative_smoothing})
    if (s && !(*s >= 0 && std::isfinite(*s)))
      return "the smoothing must be a finite number >= 0";
  if (!in(options.surface_samples, bspline ? 2 : 1, 4097))
    return bspline ? "the surface samples per side must be between 2 and 4097"
                   : "the subdivisions of each triangle must be between 1 and 4097";
  return std::string();
}

/// \ingroup PkgDataDependentTriangulationPipeline
/// \name Names of the reconstruction's choices
/// The first name of each list is the default (see `Choice_name`).
/// @{

/// the names of the `Reconstruction_swaps` choices, the default first
inline const std::array<Choice_name<Reconstruction_swaps>, 6>& choice_names(Reconstruction_swaps) {
  static const std::array<Choice_name<Reconstruction_swaps>, 6> names{
      {{"mean-curvature", Reconstruction_swaps::mean_curvature},
       {"gaussian-curvature", Reconstruction_swaps::gaussian_curvature},
       {"absolute-curvature", Reconstruction_swaps::absolute_curvature},
       {"total-curvature", Reconstruction_swaps::total_curvature},
       {"energy", Reconstruction_swaps::thin_plate_energy},
       {"none", Reconstruction_swaps::none}}};
  return names;
}
/// the names of the `Reconstructed_surface` choices, the default first
inline const std::array<Choice_name<Reconstructed_surface>, 3>&
choice_names(Reconstructed_surface) {
  static const std::array<Choice_name<Reconstructed_surface>, 3> names{
      {{"bspline-fit", Reconstructed_surface::bspline_fit},
       {"bspline-interpolation", Reconstructed_surface::bspline_interpolation},
       {"clough-tocher", Reconstructed_surface::clough_tocher}}};
  return names;
}
/// @}

} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_SURFACE_RECONSTRUCTION_OPTIONS_H
