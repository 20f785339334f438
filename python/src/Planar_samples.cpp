// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Planar_samples.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <tuple>

namespace ddt_python {

namespace {

std::string format_double(double x) {
  char buffer[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
    if (std::strtod(buffer, nullptr) == x)
      break;
  }
  return buffer;
}

/// Exact duplicates would give two values at one point; they are reported, never merged.
void check_distinct(const std::vector<Point_2>& points) {
  if (const std::optional<Duplicate_points> d = find_duplicate_points(points))
    throw Planar_fit_error("point " + std::to_string(d->second) + " " +
                           format_point(points[d->second]) + " is an exact duplicate of point " +
                           std::to_string(d->first) +
                           "; duplicates are never merged: remove or perturb one (" +
                           std::to_string(d->count) + " duplicate(s) in all)");
}

/// Squared distances and the energy's fourth powers of coordinate differences stay normal
/// doubles between these extents (the `ddt` program rescales outside them; here the caller does).
void check_extent(const std::vector<Point_2>& points) {
  double low[2] = {points[0].x(), points[0].y()}, high[2] = {low[0], low[1]};
  for (const Point_2& p : points)
    for (int k = 0; k < 2; ++k) {
      low[k] = std::min(low[k], p[k]);
      high[k] = std::max(high[k], p[k]);
    }
  const double half = std::max(high[0] / 2 - low[0] / 2, high[1] / 2 - low[1] / 2);
  if (half < std::ldexp(1.0, -41) || half > std::ldexp(1.0, 39))
    throw Planar_fit_error("the points span " + format_double(2 * half) +
                           ", outside [2^-40, 2^40] where squared distances and the thin-plate "
                           "energy could overflow or underflow: scale the coordinates first");
}

} // namespace

void check_finite(const double* data, std::size_t n, std::size_t per_row, const char* what) {
  for (std::size_t i = 0; i < n * per_row; ++i)
    if (!std::isfinite(data[i]))
      throw Planar_fit_error(std::string(what) + " of point " + std::to_string(i / per_row) +
                             " is " + format_double(data[i]) +
                             ": every coordinate, value and gradient must be finite");
}

std::string format_point(const Point_2& p) {
  return "(" + format_double(p.x()) + ", " + format_double(p.y()) + ")";
}

Planar_samples make_planar_samples(const double* xy, std::size_t n, const double* values,
                                   std::size_t m, const double* gradients) {
  if (n < 3)
    throw Planar_fit_error("at least 3 points are needed for a triangle, got " + std::to_string(n));
  if (m == 0)
    throw Planar_fit_error("no value column: values must have at least one column");
  check_finite(xy, n, 2, "a coordinate");
  check_finite(values, n, m, "a value");
  if (gradients)
    check_finite(gradients, n, 2 * m, "a gradient component");
  Planar_samples samples;
  samples.points.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    samples.points.emplace_back(xy[2 * i], xy[2 * i + 1]);
  check_distinct(samples.points);
  check_extent(samples.points);
  samples.columns.assign(m, std::vector<double>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j)
      samples.columns[j][i] = values[i * m + j];
  if (gradients) {
    samples.gradients.assign(m, std::vector<Vector_2>(n));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < m; ++j)
        samples.gradients[j][i] =
            Vector_2(gradients[2 * (i * m + j)], gradients[2 * (i * m + j) + 1]);
  }
  return samples;
}

} // namespace ddt_python
