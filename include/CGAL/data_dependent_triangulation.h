// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

/// \file data_dependent_triangulation.h
/// \ingroup PkgDataDependentTriangulationRef
/// The whole package in one include: every public header of
/// `CGAL/Data_dependent_triangulation/` (the internals stay in its `internal/`). A program that
/// uses a few parts compiles faster by including only their headers. The reconstruction pipeline
/// needs Eigen (`CGAL_EIGEN3_ENABLED`, which the package's CMake target
/// `CGAL::Data_dependent_triangulation` sets through `CGAL::Eigen3_support`).
#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_H

#include <CGAL/Data_dependent_triangulation/Choice_names.h>
#include <CGAL/Data_dependent_triangulation/Clough_tocher_interpolant_2.h>
#include <CGAL/Data_dependent_triangulation/Clough_tocher_interpolant_3.h>
#include <CGAL/Data_dependent_triangulation/Clough_tocher_spline_traits_2.h>
#include <CGAL/Data_dependent_triangulation/Clough_tocher_spline_traits_3.h>
#include <CGAL/Data_dependent_triangulation/Clough_tocher_types.h>
#include <CGAL/Data_dependent_triangulation/Compare_swap_energy.h>
#include <CGAL/Data_dependent_triangulation/Delaunay_criterion_2.h>
#include <CGAL/Data_dependent_triangulation/Discrete_curvature_criterion_3.h>
#include <CGAL/Data_dependent_triangulation/Dyn_levin_rippa_criterion_2.h>
#include <CGAL/Data_dependent_triangulation/Flip_statistics.h>
#include <CGAL/Data_dependent_triangulation/Gradient_estimation.h>
#include <CGAL/Data_dependent_triangulation/Grid_point_locator_2.h>
#include <CGAL/Data_dependent_triangulation/Surface_reconstruction_options.h>
#include <CGAL/Data_dependent_triangulation/Swap_configuration.h>
#include <CGAL/Data_dependent_triangulation/Tensor_product_bspline_surface_3.h>
#include <CGAL/Data_dependent_triangulation/Thin_plate_energy_criterion_2.h>
#include <CGAL/Data_dependent_triangulation/Thin_plate_energy_criterion_3.h>
#include <CGAL/Data_dependent_triangulation/anneal_triangulation_2.h>
#include <CGAL/Data_dependent_triangulation/denoise_samples.h>
#include <CGAL/Data_dependent_triangulation/estimate_gradients_global_energy.h>
#include <CGAL/Data_dependent_triangulation/estimate_gradients_local_fit.h>
#include <CGAL/Data_dependent_triangulation/estimate_gradients_minimum_curvature.h>
#include <CGAL/Data_dependent_triangulation/estimate_gradients_tangent_plane.h>
#include <CGAL/Data_dependent_triangulation/estimate_vertex_gradients.h>
#include <CGAL/Data_dependent_triangulation/exhaustive_optimal_triangulation_2.h>
#include <CGAL/Data_dependent_triangulation/fit_bspline_surface.h>
#include <CGAL/Data_dependent_triangulation/flip_border_chords.h>
#include <CGAL/Data_dependent_triangulation/flip_degenerate_triangles.h>
#include <CGAL/Data_dependent_triangulation/insert_with_swap_legalization_2.h>
#include <CGAL/Data_dependent_triangulation/meshless_parameterization.h>
#include <CGAL/Data_dependent_triangulation/optimize_triangle_mesh.h>
#include <CGAL/Data_dependent_triangulation/optimize_triangulation_2.h>
#include <CGAL/Data_dependent_triangulation/optimize_with_reestimation.h>
#include <CGAL/Data_dependent_triangulation/parameterize_disk_mesh.h>
#include <CGAL/Data_dependent_triangulation/parameters.h>
#include <CGAL/Data_dependent_triangulation/point_cloud_components.h>
#include <CGAL/Data_dependent_triangulation/reconstruct_surface_components.h>
#include <CGAL/Data_dependent_triangulation/reconstruct_surface_from_points.h>
#include <CGAL/Data_dependent_triangulation/remesh_in_parameter_domain.h>
#include <CGAL/Data_dependent_triangulation/triangulate_parameterized_points.h>
#include <CGAL/Data_dependent_triangulation/vertex_tangent_projectors.h>

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_H
