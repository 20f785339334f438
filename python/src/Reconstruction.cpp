// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Reconstruction.h"

#include <CGAL/tags.h>

namespace ddt_python {

namespace {

template <class Choice> Choice named(const std::string& option, const std::string& name) {
  Choice choice{};
  if (!DDT::parse_choice(name, choice))
    throw Planar_fit_error("unknown " + option + " '" + name + "': expected one of " +
                           DDT::choice_list<Choice>());
  return choice;
}

} // namespace

DDT::Surface_reconstruction_options reconstruction_options(const Reconstruction_settings& s) {
  DDT::Surface_reconstruction_options o;
  o.denoising = named<DDT::Sample_denoising>("denoise", s.denoise);
  o.denoising_neighbours = s.denoise_neighbours;
  o.neighbours = s.neighbours;
  o.weights = named<DDT::Meshless_weights>("weights", s.weights);
  o.inverse_distance_power = s.power;
  if (s.power != 1 && o.weights != DDT::Meshless_weights::inverse_distance)
    throw Planar_fit_error("power applies to weights='inverse-distance' only");
  o.border = named<DDT::Parameter_domain_border>("border", s.border);
  o.swaps = named<DDT::Reconstruction_swaps>("flips", s.flips);
  o.parameterization =
      named<DDT::Mesh_parameterization_method>("parameterization", s.parameterization);
  if (!s.remesh.empty())
    o.remesh = named<DDT::Remesh_pattern>("remesh", s.remesh);
  o.remesh_resolution = s.remesh_resolution;
  o.area_smoothing = s.area_smoothing;
  o.surface = named<DDT::Reconstructed_surface>("surface", s.surface);
  o.control_points = s.control_points;
  if (s.smoothing && s.relative_smoothing)
    throw Planar_fit_error("give smoothing or relative_smoothing, not both");
  o.smoothing_weight = s.smoothing;
  o.relative_smoothing = s.relative_smoothing;
  o.surface_samples = s.surface_samples;
  const std::string problem = DDT::check_options(o);
  if (!problem.empty())
    throw Planar_fit_error(problem);
  return o;
}

Components reconstruct(const double* xyz, std::size_t n,
                       const DDT::Surface_reconstruction_options& options) {
  const std::vector<Point_3> points = make_surface_points(xyz, n);
  Components r =
      DDT::reconstruct_surface_components<CGAL::Parallel_if_available_tag>(points, options);
  if (!r.success())
    throw Planar_fit_error(r.message);
  return r;
}

} // namespace ddt_python
