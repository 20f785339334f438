// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// ddt.reconstruct(): the library's reconstruct_surface_components() on checked samples (each piece
// of the cloud reconstructed on its own), with the choices named as the `ddt reconstruct` program
// names them. Bad samples, unknown names, choices
// that do not go together and a failed stage throw Planar_fit_error (ValueError in Python) with
// the library's message.
#ifndef DDT_PYTHON_RECONSTRUCTION_H
#define DDT_PYTHON_RECONSTRUCTION_H

#include "Surface_fit.h" // the kernel, Point_3, Planar_fit_error

#include <CGAL/Data_dependent_triangulation/reconstruct_surface_components.h>
#include <ddt_instantiations/reconstruct_surface_from_points_epick.h>

#include <cstddef>
#include <optional>
#include <string>

namespace ddt_python {

typedef DDT::Surface_reconstruction<K> Reconstruction;
typedef DDT::Surface_component_reconstruction<K> Components;

/// The choices by name, and the numbers; 0 and empty mean the library's defaults.
struct Reconstruction_settings {
  std::string denoise = "auto";
  std::size_t denoise_neighbours = 24;
  std::size_t neighbours = 16;
  std::string weights = "shape-preserving";
  double power = 1;
  std::string border = "square";
  std::string flips = "mean-curvature";
  std::string parameterization = "mean-value";
  std::string remesh; // empty: chosen from the border and the parameterization
  std::size_t remesh_resolution = 0;
  std::size_t area_smoothing = 0;
  std::string surface = "bspline-fit";
  std::size_t control_points = 0;
  std::optional<double> smoothing, relative_smoothing;
  std::size_t surface_samples = 0;
};

/// The library's options for `settings`; throws on an unknown name or a refused combination.
DDT::Surface_reconstruction_options reconstruction_options(const Reconstruction_settings& settings);

/// The pipeline on each component of the n x 3 row-major samples `xyz`; throws unless every stage
/// of every component succeeds.
Components reconstruct(const double* xyz, std::size_t n,
                       const DDT::Surface_reconstruction_options& options);

} // namespace ddt_python

#endif
