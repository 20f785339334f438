// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The extension module `ddt._ddt`: NumPy arrays to and from Planar_fit. The SciPy calling
// conventions (shapes, broadcasting, keyword names) live in ddt/__init__.py; here every array
// is already float64 or int64 and C-contiguous. The GIL is released for all the work; the caller's
// arrays are read (copied into the fit, or as queries), never written.
#include "Planar_fit.h"
#include "Reconstruction.h"
#include "Surface_fit.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <utility>

namespace py = pybind11;
namespace DDT = CGAL::Data_dependent_triangulation;
using ddt_python::Components;
using ddt_python::Fit_settings;
using ddt_python::Planar_fit;
using ddt_python::Reconstruction;
using ddt_python::Reconstruction_settings;
using ddt_python::Surface_fit;

namespace {

typedef py::array_t<double, py::array::c_style | py::array::forcecast> Doubles;
typedef py::array_t<std::int64_t, py::array::c_style | py::array::forcecast> Indices;

std::vector<std::array<std::size_t, 3>> triangle_rows(const std::optional<Indices>& triangles) {
  std::vector<std::array<std::size_t, 3>> rows;
  if (!triangles)
    return rows;
  const Indices& t = *triangles;
  if (t.ndim() != 2 || t.shape(1) != 3)
    throw ddt_python::Planar_fit_error("triangles must have shape (t, 3)");
  if (t.shape(0) == 0)
    throw ddt_python::Planar_fit_error("triangles is empty");
  for (py::ssize_t i = 0; i < t.shape(0); ++i) {
    std::array<std::size_t, 3> row;
    for (int k = 0; k < 3; ++k) {
      if (t.at(i, k) < 0)
        throw ddt_python::Planar_fit_error("triangle " + std::to_string(i) +
                                           " has a negative point index");
      row[k] = std::size_t(t.at(i, k));
    }
    rows.push_back(row);
  }
  return rows;
}

/// points (n, 2), values (n, m), gradients (n, m, 2) or None; shapes were checked in Python.
std::unique_ptr<Planar_fit> make_fit(const Doubles& points, const Doubles& values,
                                     const std::optional<Doubles>& gradients, Fit_settings settings,
                                     const std::optional<Indices>& triangles) {
  settings.triangles = triangle_rows(triangles);
  const std::size_t n = std::size_t(points.shape(0)), m = std::size_t(values.shape(1));
  const double* g = gradients ? gradients->data() : nullptr;
  const double* xy = points.data();
  const double* f = values.data();
  py::gil_scoped_release release;
  return std::make_unique<Planar_fit>(ddt_python::make_planar_samples(xy, n, f, m, g), settings);
}

py::array_t<double> evaluate(const Planar_fit& fit, const Doubles& xi, double fill) {
  const std::size_t k = std::size_t(xi.shape(0)), m = fit.number_of_columns();
  py::array_t<double> out({k, m});
  const double* xy = xi.data();
  double* result = out.mutable_data();
  {
    py::gil_scoped_release release;
    fit.evaluate(xy, k, fill, result);
  }
  return out;
}

py::tuple evaluate_jets(const Planar_fit& fit, const Doubles& xi, double fill) {
  const std::size_t k = std::size_t(xi.shape(0)), m = fit.number_of_columns();
  py::array_t<double> values({k, m}), gradients({k, m, std::size_t(2)}),
      hessians({k, m, std::size_t(2), std::size_t(2)});
  const double* xy = xi.data();
  double* v = values.mutable_data();
  double* g = gradients.mutable_data();
  double* h = hessians.mutable_data();
  {
    py::gil_scoped_release release;
    fit.evaluate_jets(xy, k, fill, v, g, h);
  }
  return py::make_tuple(values, gradients, hessians);
}

py::array_t<std::int64_t> triangles(const Planar_fit& fit) {
  const auto rows = fit.triangles();
  py::array_t<std::int64_t> out({rows.size(), std::size_t(3)});
  auto t = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (int k = 0; k < 3; ++k)
      t(i, k) = std::int64_t(rows[i][k]);
  return out;
}

py::array_t<double> vertex_gradients(const Planar_fit& fit) {
  const std::vector<double> g = fit.vertex_gradients();
  py::array_t<double> out({fit.number_of_points(), fit.number_of_columns(), std::size_t(2)});
  std::copy(g.begin(), g.end(), out.mutable_data());
  return out;
}

py::dict flip_statistics(const DDT::Flip_statistics& s) {
  py::dict d;
  d["swaps"] = s.number_of_swaps;
  d["passes"] = s.number_of_passes;
  d["evaluations"] = s.number_of_evaluations;
  d["filter_failures"] = s.number_of_filter_failures;
  d["invalid_candidates"] = s.number_of_invalid_candidates;
  d["stopped_early"] = s.stopped_early;
  return d;
}

/// What the optimization did, or None for a triangulation that was not optimized.
py::object statistics(const Planar_fit& fit) {
  if (fit.settings().triangulation != "ddt")
    return py::none();
  py::dict total;
  py::list rounds;
  DDT::Flip_statistics sum;
  for (const auto& round : fit.flip_rounds()) {
    py::dict r = flip_statistics(round.statistics);
    r["energy_before"] = round.energy_before;
    r["energy_after"] = round.energy_after;
    rounds.append(r);
    sum += round.statistics;
  }
  total = flip_statistics(sum);
  total["criterion"] = fit.settings().criterion;
  total["initial_triangulation"] = fit.settings().triangles.empty() ? "delaunay" : "given";
  total["energy_before"] = fit.flip_rounds().front().energy_before;
  total["energy_after"] = fit.flip_rounds()[fit.kept_round()].energy_after;
  total["kept_round"] = fit.kept_round() + 1;
  total["rounds"] = rounds;
  return std::move(total);
}

/// The estimators' status per value column, by name (Planar_fit or Surface_fit).
template <class Fit> std::vector<std::string> gradient_status(const Fit& fit) {
  std::vector<std::string> names;
  for (DDT::Gradient_estimation_status s : fit.gradient_status())
    names.push_back(DDT::status_name(s));
  return names;
}

/// points (n, 3), triangles (t, 3), values (n, m) or None, gradients (n, m, 3) or None.
std::unique_ptr<Surface_fit> make_surface_fit(const Doubles& points, const Indices& triangles,
                                              const std::optional<Doubles>& values,
                                              const std::optional<Doubles>& gradients) {
  const auto rows = triangle_rows(triangles);
  const std::size_t n = std::size_t(points.shape(0));
  const std::size_t m = values ? std::size_t(values->shape(1)) : 0;
  const double* xyz = points.data();
  const double* f = values ? values->data() : nullptr;
  const double* g = gradients ? gradients->data() : nullptr;
  py::gil_scoped_release release;
  return std::make_unique<Surface_fit>(xyz, n, rows, f, m, g);
}

py::tuple evaluate_surface(const Surface_fit& fit, const Doubles& xi) {
  const std::size_t k = std::size_t(xi.shape(0)), m = fit.number_of_columns();
  py::array_t<double> values({k, m}), distances(k);
  const double* xyz = xi.data();
  double* v = values.mutable_data();
  double* d = distances.mutable_data();
  {
    py::gil_scoped_release release;
    fit.evaluate(xyz, k, v, d);
  }
  return py::make_tuple(values, distances);
}

py::tuple sample_surface(const Surface_fit& fit, std::size_t subdivisions) {
  if (subdivisions < 1 || subdivisions > 1000)
    throw ddt_python::Planar_fit_error("subdivisions must be between 1 and 1000");
  std::vector<double> points, values;
  std::vector<std::array<std::size_t, 3>> triangles;
  {
    py::gil_scoped_release release;
    fit.sample(subdivisions, points, triangles, values);
  }
  const std::size_t count = points.size() / 3;
  py::array_t<double> p({count, std::size_t(3)});
  std::copy(points.begin(), points.end(), p.mutable_data());
  py::array_t<std::int64_t> t({triangles.size(), std::size_t(3)});
  for (std::size_t i = 0; i < triangles.size(); ++i)
    for (int c = 0; c < 3; ++c)
      t.mutable_at(i, c) = std::int64_t(triangles[i][c]);
  if (fit.parametric())
    return py::make_tuple(p, t, py::none());
  py::array_t<double> v({count, fit.number_of_columns()});
  std::copy(values.begin(), values.end(), v.mutable_data());
  return py::make_tuple(p, t, v);
}

/// The faces of a mesh of the reconstruction as (F, d) vertex indices: d = 3, or 4 for a quad
/// remesh.
py::array_t<std::int64_t> face_array(const Reconstruction::Mesh& mesh) {
  const std::size_t degree = mesh.is_empty() ? 3 : mesh.degree(*mesh.faces().begin());
  py::array_t<std::int64_t> faces({std::size_t(mesh.number_of_faces()), degree});
  auto f = faces.mutable_unchecked<2>();
  std::size_t row = 0;
  for (auto face : mesh.faces()) {
    std::size_t k = 0;
    for (auto vertex : CGAL::vertices_around_face(mesh.halfedge(face), mesh)) {
      if (k == degree)
        throw std::logic_error("a reconstructed mesh mixes face degrees");
      f(row, k++) = std::int64_t(std::size_t(vertex));
    }
    ++row;
  }
  return faces;
}

/// A mesh of the reconstruction as {"vertices": (V, 3), "faces": face_array()}.
py::dict mesh_arrays(const Reconstruction::Mesh& mesh) {
  py::array_t<double> vertices({std::size_t(mesh.number_of_vertices()), std::size_t(3)});
  auto v = vertices.mutable_unchecked<2>();
  for (auto vertex : mesh.vertices())
    for (int c = 0; c < 3; ++c)
      v(std::size_t(vertex), c) = mesh.point(vertex)[c];
  py::dict d;
  d["vertices"] = vertices;
  d["faces"] = face_array(mesh);
  return d;
}

// The numbers of each stage, named as in the report of `ddt reconstruct`.

py::dict triangulation_report(const Reconstruction& r,
                              const DDT::Surface_reconstruction_options& o) {
  py::dict swaps = flip_statistics(r.swaps), triangulation;
  swaps["criterion"] = DDT::choice_name(o.swaps);
  swaps["cost_before"] = r.cost_before_swaps;
  swaps["cost_after"] = r.cost_after_swaps;
  swaps["degenerate_triangles_flipped"] = r.degenerate_triangles.flipped;
  swaps["degenerate_triangles_left"] = r.degenerate_triangles.left;
  swaps["border_chords_left"] = r.border_chords_left;
  swaps["min_angle_deg_before"] = r.min_angle_before_swaps;
  swaps["min_angle_deg_after"] = r.min_angle_after_swaps;
  triangulation["vertices"] = r.triangulation.number_of_vertices();
  triangulation["triangles"] = r.triangulation.number_of_faces();
  triangulation["border_vertices"] = r.border_vertices;
  triangulation["edge_swaps"] = swaps;
  return triangulation;
}

py::dict parameterization_report(const Reconstruction& r,
                                 const DDT::Surface_reconstruction_options& o) {
  const auto& distortion = r.parameterization.distortion;
  py::dict parameterization;
  parameterization["method"] = DDT::choice_name(o.parameterization);
  parameterization["mean_angle_distortion_deg"] = distortion.mean_angle_distortion_deg;
  parameterization["max_angle_distortion_deg"] = distortion.max_angle_distortion_deg;
  parameterization["mean_area_distortion"] = distortion.mean_area_distortion;
  parameterization["max_area_distortion"] = distortion.max_area_distortion;
  parameterization["l2_stretch"] = distortion.l2_stretch;
  parameterization["flipped_triangles"] = distortion.flipped_triangles;
  parameterization["chords_on_one_side"] = r.parameterization.chords_on_one_side;
  return parameterization;
}

py::dict surface_report(const Reconstruction& r, const DDT::Surface_reconstruction_options& o) {
  py::dict surface;
  surface["kind"] = DDT::choice_name(o.surface);
  surface["thin_plate_energy"] = r.surface_energy;
  surface[r.bspline ? "samples_per_side" : "subdivisions"] = r.surface_samples;
  if (r.bspline) {
    surface["control_points_u"] = r.bspline->number_of_control_points_u();
    surface["control_points_v"] = r.bspline->number_of_control_points_v();
  }
  if (o.surface == DDT::Reconstructed_surface::bspline_fit) {
    surface["relative_smoothing"] = r.relative_smoothing;
    surface["smoothing_weight"] = r.smoothing_weight;
    surface["rms_residual"] = r.rms_residual;
    surface["max_residual"] = r.max_residual;
  }
  return surface;
}

py::dict reconstruction_report(const Reconstruction& r,
                               const DDT::Surface_reconstruction_options& o) {
  py::dict denoising, meshless, remesh, report;
  denoising["method"] = DDT::choice_name(o.denoising);
  denoising["smoothed"] = !r.denoised_samples.empty();
  if (o.denoising != DDT::Sample_denoising::none) {
    denoising["neighbours"] = o.denoising_neighbours;
    denoising["probes"] = r.noise.probes;
    denoising["noise_estimate"] = r.noise.noise;
    denoising["average_spacing"] = r.noise.spacing;
    denoising["noise_to_spacing"] = r.noise.ratio();
    denoising["threshold"] = DDT::automatic_denoising_threshold;
  }
  meshless["boundary_points"] = r.meshless.boundary.size();
  meshless["local_triangles"] = r.meshless.number_of_local_triangles;
  meshless["flipped_local_triangles"] = r.meshless.number_of_flipped_local_triangles;
  remesh["pattern"] = DDT::choice_name(r.remesh_pattern);
  remesh["resolution"] = r.remesh_resolution;
  remesh["degenerate_uv_triangles"] = r.remesh_result.degenerate_triangles;
  remesh["area_ratio_before"] = r.remesh_result.area_ratio_before;
  remesh["area_ratio_after"] = r.remesh_result.area_ratio_after;
  report["denoising"] = denoising;
  report["meshless_parameterization"] = meshless;
  report["triangulation"] = triangulation_report(r, o);
  report["mesh_parameterization"] = parameterization_report(r, o);
  report["remesh"] = remesh;
  report["surface"] = surface_report(r, o);
  report["rms_distance"] = r.sample_distances.rms;
  report["max_distance"] = r.sample_distances.max;
  return report;
}

/// The control points (nu, nv, 3) of a B-spline surface, or None.
py::object control_points(const Reconstruction& r) {
  if (!r.bspline)
    return py::none();
  const std::size_t nu = r.bspline->number_of_control_points_u(),
                    nv = r.bspline->number_of_control_points_v();
  py::array_t<double> net({nu, nv, std::size_t(3)});
  for (std::size_t i = 0; i < nu; ++i)
    for (std::size_t j = 0; j < nv; ++j)
      for (int c = 0; c < 3; ++c)
        net.mutable_at(i, j, c) = r.bspline->control_point(i, j)[c];
  return std::move(net);
}

/// The report of a reconstruction: that of its one component, or the joined distances and one
/// report per component.
py::dict components_report(const Components& c, const DDT::Surface_reconstruction_options& o) {
  const std::size_t count = c.components.size();
  if (count == 1) {
    py::dict report = reconstruction_report(c.reconstructions[0], o);
    report["components"] = 1;
    return report;
  }
  py::list parts;
  for (std::size_t k = 0; k < count; ++k) {
    py::dict part = reconstruction_report(c.reconstructions[k], o);
    part["samples"] = c.components.samples[k].size();
    part["first_sample"] = c.components.samples[k].front();
    part["parameter_offset_u"] = c.parameter_offsets[k].x();
    parts.append(part);
  }
  const DDT::Point_set_distances d = c.sample_distances();
  py::dict report;
  report["components"] = count;
  report["rms_distance"] = d.rms;
  report["max_distance"] = d.max;
  report["component_reports"] = parts;
  return report;
}

/// ddt.reconstruct: points (n, 3); the result as a dict of arrays and the report.
py::dict reconstruct(const Doubles& points, const Reconstruction_settings& settings) {
  const DDT::Surface_reconstruction_options options = ddt_python::reconstruction_options(settings);
  const std::size_t n = std::size_t(points.shape(0));
  const double* xyz = points.data();
  std::optional<Components> c;
  {
    py::gil_scoped_release release;
    c.emplace(ddt_python::reconstruct(xyz, n, options));
  }
  py::dict out;
  if (c->reconstructions.size() == 1) { // its own meshes, not copies (10^6 samples: large)
    const Reconstruction& r = c->reconstructions[0];
    out["triangles"] = face_array(r.triangulation);
    out["remesh"] = mesh_arrays(r.remesh);
    out["surface"] = mesh_arrays(r.surface);
    out["control_points"] = control_points(r);
  } else {
    out["triangles"] = face_array(c->triangulation());
    out["remesh"] = mesh_arrays(c->remesh());
    out["surface"] = mesh_arrays(c->surface());
    py::list nets;
    for (const Reconstruction& r : c->reconstructions)
      nets.append(control_points(r));
    out["control_points"] = nets;
  }
  const std::vector<Components::Point_2> uv = c->parameters();
  py::array_t<double> parameters({n, std::size_t(2)});
  py::array_t<std::int64_t> component(n);
  for (std::size_t i = 0; i < n; ++i) {
    parameters.mutable_at(i, 0) = uv[i].x();
    parameters.mutable_at(i, 1) = uv[i].y();
    component.mutable_at(i) = std::int64_t(c->components.component[i]);
  }
  out["parameters"] = parameters;
  out["components"] = component;
  out["report"] = components_report(*c, options);
  return out;
}

} // namespace

PYBIND11_MODULE(_ddt, m) {
  m.doc() = "C++ core of the ddt package (use the ddt module, not this one)";
  m.attr("__version__") = DDT_VERSION;
  py::register_exception<ddt_python::Planar_fit_error>(m, "InputError", PyExc_ValueError);

  py::class_<Fit_settings>(m, "FitSettings")
      .def(py::init<>())
      .def_readwrite("gradient_estimator", &Fit_settings::gradient_estimator)
      .def_readwrite("sliver_circle_ratio", &Fit_settings::sliver_circle_ratio)
      .def_readwrite("triangulation", &Fit_settings::triangulation)
      .def_readwrite("criterion", &Fit_settings::criterion)
      .def_readwrite("aggregation", &Fit_settings::aggregation)
      .def_readwrite("extrapolation", &Fit_settings::extrapolation)
      .def_readwrite("max_swaps", &Fit_settings::max_swaps)
      .def_readwrite("reestimate", &Fit_settings::reestimate);

  py::class_<Planar_fit>(m, "PlanarFit")
      .def(py::init(&make_fit), py::arg("points"), py::arg("values"), py::arg("gradients"),
           py::arg("settings"), py::arg("triangles"))
      .def("evaluate", &evaluate, py::arg("xi"), py::arg("fill_value"))
      .def("evaluate_jets", &evaluate_jets, py::arg("xi"), py::arg("fill_value"))
      .def_property_readonly("triangles", &triangles)
      .def_property_readonly("vertex_gradients", &vertex_gradients)
      .def_property_readonly("energies", &Planar_fit::energies,
                             py::call_guard<py::gil_scoped_release>())
      .def_property_readonly("gradient_status", &gradient_status<Planar_fit>)
      .def_property_readonly("statistics", &statistics);

  py::class_<Reconstruction_settings>(m, "ReconstructionSettings")
      .def(py::init<>())
      .def_readwrite("denoise", &Reconstruction_settings::denoise)
      .def_readwrite("denoise_neighbours", &Reconstruction_settings::denoise_neighbours)
      .def_readwrite("neighbours", &Reconstruction_settings::neighbours)
      .def_readwrite("weights", &Reconstruction_settings::weights)
      .def_readwrite("power", &Reconstruction_settings::power)
      .def_readwrite("border", &Reconstruction_settings::border)
      .def_readwrite("flips", &Reconstruction_settings::flips)
      .def_readwrite("parameterization", &Reconstruction_settings::parameterization)
      .def_readwrite("remesh", &Reconstruction_settings::remesh)
      .def_readwrite("remesh_resolution", &Reconstruction_settings::remesh_resolution)
      .def_readwrite("area_smoothing", &Reconstruction_settings::area_smoothing)
      .def_readwrite("surface", &Reconstruction_settings::surface)
      .def_readwrite("control_points", &Reconstruction_settings::control_points)
      .def_readwrite("smoothing", &Reconstruction_settings::smoothing)
      .def_readwrite("relative_smoothing", &Reconstruction_settings::relative_smoothing)
      .def_readwrite("surface_samples", &Reconstruction_settings::surface_samples);
  m.def("reconstruct", &reconstruct, py::arg("points"), py::arg("settings"));

  py::class_<Surface_fit>(m, "SurfaceFit")
      .def(py::init(&make_surface_fit), py::arg("points"), py::arg("triangles"), py::arg("values"),
           py::arg("gradients"))
      .def("evaluate", &evaluate_surface, py::arg("xi"))
      .def("sample", &sample_surface, py::arg("subdivisions"))
      .def_property_readonly("energies", &Surface_fit::energies,
                             py::call_guard<py::gil_scoped_release>())
      .def_property_readonly("vertex_gradients",
                             [](const Surface_fit& fit) {
                               const std::vector<double> g = fit.vertex_gradients();
                               py::array_t<double> out({fit.number_of_points(),
                                                        g.size() / 3 / fit.number_of_points(),
                                                        std::size_t(3)});
                               std::copy(g.begin(), g.end(), out.mutable_data());
                               return out;
                             })
      .def_property_readonly("gradient_status", &gradient_status<Surface_fit>);
}
