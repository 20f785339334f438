// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Surface_fit.h"

#include <CGAL/Data_dependent_triangulation/estimate_gradients_tangent_plane.h>
#include <CGAL/Data_dependent_triangulation/vertex_tangent_projectors.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

namespace ddt_python {

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;

/// Vertex i is point i; the triangles must make a manifold, consistently oriented mesh of proper
/// triangles that uses every point.
Surface_mesh checked_mesh(const std::vector<Point_3>& points,
                          const std::vector<std::array<std::size_t, 3>>& triangles) {
  if (triangles.empty())
    throw Planar_fit_error("no triangles");
  std::vector<bool> used(points.size(), false);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& v = triangles[t];
    for (std::size_t row : v) {
      if (row >= points.size())
        throw Planar_fit_error("triangle " + std::to_string(t) + " names point " +
                               std::to_string(row) + ", but there are " +
                               std::to_string(points.size()) + " points");
      used[row] = true;
    }
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2])
      throw Planar_fit_error("triangle " + std::to_string(t) + " repeats a point");
    if (CGAL::collinear(points[v[0]], points[v[1]], points[v[2]]))
      throw Planar_fit_error("triangle " + std::to_string(t) +
                             " has collinear vertices: the Clough-Tocher element needs proper "
                             "triangles");
  }
  const auto unused = std::find(used.begin(), used.end(), false);
  if (unused != used.end())
    throw Planar_fit_error("point " + std::to_string(unused - used.begin()) +
                           " is in no triangle: every point must be a vertex of the mesh");
  if (!PMP::is_polygon_soup_a_polygon_mesh(triangles))
    throw Planar_fit_error("the triangles are not a manifold, consistently oriented mesh (an "
                           "edge with more than two triangles, two triangles that traverse an "
                           "edge the same way, or a vertex where two fans meet)");
  Surface_mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, triangles, mesh);
  return mesh;
}

void check_finite_result(double value, std::size_t query) {
  if (!std::isfinite(value))
    throw Planar_fit_error("the spline at query " + std::to_string(query) +
                           " is not a finite double (the data overflow double precision there)");
}

} // namespace

std::vector<Point_3> make_surface_points(const double* xyz, std::size_t n) {
  if (n < 3)
    throw Planar_fit_error("at least 3 points are needed for a triangle, got " + std::to_string(n));
  check_finite(xyz, n, 3, "a coordinate");
  std::vector<Point_3> points;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    points.emplace_back(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  if (const std::optional<Duplicate_points> d = find_duplicate_points(points))
    throw Planar_fit_error("point " + std::to_string(d->second) +
                           " is an exact duplicate of point " + std::to_string(d->first) +
                           "; duplicates are never merged: remove or perturb one");
  return points;
}

Surface_fit::Surface_fit(const double* xyz, std::size_t n,
                         const std::vector<std::array<std::size_t, 3>>& triangles,
                         const double* values, std::size_t m, const double* gradients)
    : mesh_(checked_mesh(make_surface_points(xyz, n), triangles)) {
  if (m == 0) { // the surface itself: coordinates as data, vertex-normal projectors as gradients
    projectors_ = CGAL::Data_dependent_triangulation::vertex_tangent_projectors<Vector_3>(mesh_);
    for (Vertex v : mesh_.vertices()) {
      const Point_3& p = mesh_.point(v);
      coordinates_.push_back({{p.x(), p.y(), p.z()}});
    }
    surface_ = std::make_unique<Surface_interpolant>(mesh_, Row_map<Coordinates>{&coordinates_},
                                                     Row_map<Projector>{&projectors_});
  } else {
    check_finite(values, n, m, "a value");
    if (gradients)
      check_finite(gradients, n, 3 * m, "a gradient component");
    columns_.assign(m, std::vector<double>(n));
    gradients_.assign(m, std::vector<Vector_3>(n, CGAL::NULL_VECTOR));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < m; ++j) {
        columns_[j][i] = values[i * m + j];
        if (gradients) {
          const double* g = gradients + 3 * (i * m + j);
          gradients_[j][i] = Vector_3(g[0], g[1], g[2]);
        }
      }
    for (std::size_t j = 0; !gradients && j < m; ++j)
      status_.push_back(
          finite_or_zero(DDT::estimate_gradients_tangent_plane<CGAL::Parallel_if_available_tag>(
                             mesh_, Row_map<double>{&columns_[j]},
                             boost::make_iterator_property_map(gradients_[j].begin(),
                                                               get(CGAL::vertex_index, mesh_))),
                         gradients_[j]));
    scalar_.reserve(m);
    for (std::size_t j = 0; j < m; ++j)
      scalar_.emplace_back(mesh_, Row_map<double>{&columns_[j]}, Row_map<Vector_3>{&gradients_[j]});
  }
}

void Surface_fit::evaluate(const double* xyz, std::size_t k, double* values,
                           double* squared_distances) const {
  const std::size_t m = number_of_columns();
  const std::lock_guard<std::mutex> lock(locate_mutex_);
  for (std::size_t i = 0; i < k; ++i) {
    const Point_3 q(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    double* out = values + i * m;
    if (!(std::isfinite(q.x()) && std::isfinite(q.y()) && std::isfinite(q.z()))) {
      std::fill(out, out + m, std::numeric_limits<double>::quiet_NaN());
      squared_distances[i] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    if (surface_) {
      const Surface_interpolant::Location l = surface_->locate(q);
      const Coordinates c = surface_->value(l.face, l.point);
      std::copy(c.begin(), c.end(), out);
      squared_distances[i] = l.squared_distance;
    } else {
      // the same closest point for every column: located once
      const Scalar_interpolant::Location l = scalar_.front().locate(q);
      for (std::size_t j = 0; j < m; ++j)
        out[j] = scalar_[j].value(l.face, l.point);
      squared_distances[i] = l.squared_distance;
    }
    for (std::size_t j = 0; j < m; ++j)
      check_finite_result(out[j], i);
  }
}

std::vector<double> Surface_fit::energies() const {
  if (surface_)
    return {surface_->thin_plate_energy<CGAL::Parallel_if_available_tag>()};
  std::vector<double> result;
  for (const Scalar_interpolant& s : scalar_)
    result.push_back(s.thin_plate_energy<CGAL::Parallel_if_available_tag>());
  return result;
}

void Surface_fit::sample(std::size_t k, std::vector<double>& points,
                         std::vector<std::array<std::size_t, 3>>& triangles,
                         std::vector<double>& values) const {
  std::vector<Surface_mesh> sampled(surface_ ? 1 : scalar_.size());
  if (surface_)
    surface_->sample(sampled[0], k);
  for (std::size_t j = 0; j < scalar_.size(); ++j)
    scalar_[j].sample(sampled[j], k);
  const Surface_mesh& first = sampled[0];
  points.clear();
  for (Vertex v : first.vertices())
    points.insert(points.end(), {first.point(v).x(), first.point(v).y(), first.point(v).z()});
  triangles.clear();
  for (auto f : first.faces()) {
    std::array<std::size_t, 3> t;
    std::size_t c = 0;
    for (Vertex v : first.vertices_around_face(first.halfedge(f)))
      t[c++] = std::size_t(v);
    triangles.push_back(t);
  }
  values.clear();
  if (surface_)
    return;
  const std::size_t m = scalar_.size(), count = first.number_of_vertices();
  values.resize(count * m);
  for (std::size_t j = 0; j < m; ++j) {
    const auto value = sampled[j].property_map<Vertex, double>("v:value").first;
    for (Vertex v : sampled[j].vertices())
      values[std::size_t(v) * m + j] = value[v];
  }
}

std::vector<double> Surface_fit::vertex_gradients() const {
  const std::size_t n = number_of_points(), m = columns_.size();
  std::vector<double> result(3 * n * m);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j)
      for (int c = 0; c < 3; ++c)
        result[3 * (i * m + j) + c] = gradients_[j][i][c];
  return result;
}

} // namespace ddt_python
