// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Planar_fit.h"

#include <CGAL/Data_dependent_triangulation/Delaunay_criterion_2.h>
#include <CGAL/Data_dependent_triangulation/Dyn_levin_rippa_criterion_2.h>
#include <CGAL/Data_dependent_triangulation/Thin_plate_energy_criterion_2.h>
#include <CGAL/Data_dependent_triangulation/estimate_gradients_global_energy.h>
#include <CGAL/Data_dependent_triangulation/estimate_gradients_local_fit.h>
#include <CGAL/Data_dependent_triangulation/estimate_gradients_minimum_curvature.h>
#include <CGAL/Data_dependent_triangulation/internal/Triangulation_from_triangles.h>
#include <CGAL/Data_dependent_triangulation/optimize_with_reestimation.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Data_dependent_triangulation/optimize_triangulation_2.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <utility>

namespace ddt_python {

namespace {

typedef CGAL::Delaunay_triangulation_2<K, Tds> Delaunay;

template <class T>
T parse_name(const std::string& option, const std::string& name,
             const std::vector<std::pair<const char*, T>>& table) {
  std::string names;
  for (const auto& entry : table) {
    if (name == entry.first)
      return entry.second;
    names += (names.empty() ? "'" : ", '") + std::string(entry.first) + "'";
  }
  throw Planar_fit_error(option + "='" + name + "' is not one of " + names);
}

/// A choice of the library by its name there (the program's names too).
template <class Choice> Choice parse_choice(const std::string& option, const std::string& name) {
  std::vector<std::pair<const char*, Choice>> table;
  for (const auto& n : DDT::choice_names(Choice()))
    table.emplace_back(n.name, n.value);
  return parse_name(option, name, table);
}

enum class Estimator { given, global_curvature, local, global_energy };
enum class Criterion_kind { energy, delaunay, dyn_levin_rippa };

DDT::Aggregation aggregation_of(const std::string& name) {
  return parse_choice<DDT::Aggregation>("aggregation", name);
}

Estimator estimator_of(const Fit_settings& s) {
  return parse_name<Estimator>("gradient_estimator", s.gradient_estimator,
                               {{"given", Estimator::given},
                                {"global-curvature", Estimator::global_curvature},
                                {"local", Estimator::local},
                                {"global-energy", Estimator::global_energy}});
}

DDT::Dyn_levin_rippa_cost dyn_levin_rippa_cost(const std::string& criterion) {
  return parse_choice<DDT::Dyn_levin_rippa_cost>("criterion", criterion);
}

Criterion_kind criterion_kind(const std::string& criterion) {
  if (criterion == "energy")
    return Criterion_kind::energy;
  if (criterion == "delaunay")
    return Criterion_kind::delaunay;
  DDT::Dyn_levin_rippa_cost cost;
  if (DDT::parse_choice(criterion, cost))
    return Criterion_kind::dyn_levin_rippa;
  throw Planar_fit_error("criterion='" + criterion +
                         "' is not one of 'energy', 'delaunay', 'abn', 'jnd', 'dlp', 'sco'");
}

void check_settings(const Fit_settings& s, const Planar_samples& samples) {
  const Estimator estimator = estimator_of(s);
  if ((estimator == Estimator::given) != !samples.gradients.empty())
    throw Planar_fit_error(samples.gradients.empty()
                               ? "gradient_estimator='given' needs gradients"
                               : "gradients are given: gradient_estimator must be 'given' (or "
                                 "omitted), not '" +
                                     s.gradient_estimator + "'");
  parse_name<bool>("triangulation", s.triangulation,
                   {{"delaunay", false}, {"ddt", true}, {"given", false}});
  if (s.triangulation == "given" && s.triangles.empty())
    throw Planar_fit_error("triangulation='given' needs the triangles");
  if (s.triangulation == "delaunay" && !s.triangles.empty())
    throw Planar_fit_error("triangles are given, but triangulation='delaunay'");
  parse_choice<DDT::Extrapolation>("extrapolation", s.extrapolation);
  aggregation_of(s.aggregation);
  if (criterion_kind(s.criterion) == Criterion_kind::dyn_levin_rippa)
    dyn_levin_rippa_cost(s.criterion);
  if (s.reestimate == 0)
    throw Planar_fit_error("reestimate must be at least 1 (the number of flip passes)");
  if (!(s.sliver_circle_ratio >= 0 && s.sliver_circle_ratio <= DDT::largest_circle_ratio))
    throw Planar_fit_error("sliver_circle_ratio must be a circle ratio in [0, 0.5], got " +
                           std::to_string(s.sliver_circle_ratio));
  if (s.triangulation == "ddt" && samples.columns.size() != 1)
    throw Planar_fit_error("triangulation='ddt' adapts the triangles to one value column; "
                           "values have " +
                           std::to_string(samples.columns.size()) + " columns");
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
    for (std::size_t row : s.triangles[t])
      if (row >= samples.points.size())
        throw Planar_fit_error("triangle " + std::to_string(t) + " names point " +
                               std::to_string(row) + ", but there are " +
                               std::to_string(samples.points.size()) + " points");
}

/// Writes estimated gradients by row.
struct Gradient_column_output {
  typedef Planar_triangulation::Vertex_handle key_type;
  typedef Vector_2 value_type;
  typedef Vector_2& reference;
  typedef boost::writable_property_map_tag category;
  std::vector<Vector_2>* column;
  friend void put(const Gradient_column_output& map, key_type v, const Vector_2& g) {
    (*map.column)[v->info()] = g;
  }
};

void delaunay_triangulation(const std::vector<Point_2>& points, Planar_triangulation& tr) {
  std::vector<std::pair<Point_2, std::size_t>> rows;
  rows.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    rows.emplace_back(points[i], i);
  Delaunay dt;
  dt.insert(rows.begin(), rows.end());
  tr.swap(dt); // the Delaunay triangulation becomes the flippable one, without a copy
}

/// The given triangles as a Triangulation_2, which covers the convex hull of its vertices: the
/// triangles must too.
void given_triangulation(const std::vector<Point_2>& points,
                         const std::vector<std::array<std::size_t, 3>>& triangles,
                         Planar_triangulation& tr) {
  std::size_t hull_faces = 0;
  switch (DDT::internal::triangulation_from_triangles(points, triangles, tr, hull_faces)) {
  case DDT::internal::Triangles_as_triangulation::ok:
    return;
  case DDT::internal::Triangles_as_triangulation::crossing_edges:
    throw Planar_fit_error("the given triangles overlap: two of their edges cross");
  case DDT::internal::Triangles_as_triangulation::not_the_hull:
    break;
  }
  throw Planar_fit_error("the " + std::to_string(triangles.size()) +
                         " given triangles are not a triangulation of the convex hull of the "
                         "points (one has " +
                         std::to_string(hull_faces) + " triangles and uses every point)");
}

} // namespace

Planar_fit::Planar_fit(Planar_samples samples, const Fit_settings& settings)
    : samples_(std::move(samples)), settings_(settings) {
  check_settings(settings_, samples_);
  extrapolation_ = parse_choice<DDT::Extrapolation>("extrapolation", settings_.extrapolation);
  build_triangulation();
  estimate_gradients();
  if (settings_.triangulation == "ddt")
    optimize();
  interpolants_.reserve(number_of_columns());
  for (std::size_t j = 0; j < number_of_columns(); ++j)
    interpolants_.emplace_back(tr_, Column_map<double>{&samples_.columns[j]},
                               Column_map<Vector_2>{&gradients_[j]},
                               DDT::parameters::extrapolation(extrapolation_));
}

void Planar_fit::build_triangulation() {
  if (settings_.triangles.empty())
    delaunay_triangulation(samples_.points, tr_);
  else
    given_triangulation(samples_.points, settings_.triangles, tr_);
  if (tr_.dimension() < 2)
    throw Planar_fit_error("all " + std::to_string(number_of_points()) +
                           " points are collinear: there is no triangle to interpolate on");
}

void Planar_fit::estimate_gradients() {
  const Estimator estimator = estimator_of(settings_);
  if (estimator == Estimator::given) {
    gradients_ = samples_.gradients;
    return;
  }
  // allocated once: the swap criterion keeps pointers to these columns across re-estimations
  if (gradients_.empty())
    gradients_.assign(number_of_columns(), std::vector<Vector_2>(number_of_points()));
  status_.assign(number_of_columns(), DDT::Gradient_estimation_status::ok);
  for (std::size_t j = 0; j < number_of_columns(); ++j) {
    const Column_map<double> values{&samples_.columns[j]};
    const Gradient_column_output out{&gradients_[j]};
    DDT::Gradient_estimation_status& status = status_[j];
    switch (estimator) {
    case Estimator::global_curvature:
      status = DDT::estimate_gradients_minimum_curvature<CGAL::Parallel_if_available_tag>(
          tr_, values, out);
      break;
    case Estimator::local:
      status = DDT::estimate_gradients_local_fit<CGAL::Parallel_if_available_tag>(tr_, values, out);
      break;
    case Estimator::global_energy:
      status = DDT::estimate_gradients_global_energy<CGAL::Parallel_if_available_tag>(
          tr_, values, out, DDT::parameters::sliver_circle_ratio(settings_.sliver_circle_ratio));
      break;
    case Estimator::given:
      break;
    }
    status = finite_or_zero(status, gradients_[j]);
  }
}

template <class Criterion> void Planar_fit::run_rounds(Criterion& criterion) {
  std::size_t budget = settings_.max_swaps.value_or(std::numeric_limits<std::size_t>::max());
  auto energy = [&] {
    return Interpolant(tr_, Column_map<double>{&samples_.columns[0]},
                       Column_map<Vector_2>{&gradients_[0]})
        .thin_plate_energy<CGAL::Parallel_if_available_tag>();
  };
  auto pass = [&] {
    Flip_round round;
    round.energy_before = energy();
    round.statistics = DDT::optimize_triangulation_2<CGAL::Parallel_if_available_tag>(
        tr_, criterion,
        DDT::parameters::flip_order(DDT::Flip_order::priority_queue,
                                    CGAL::parameters::number_of_iterations(budget)));
    budget -= std::min(budget, round.statistics.number_of_swaps);
    round.energy_after = round.statistics.number_of_swaps == 0 ? round.energy_before : energy();
    rounds_.push_back(round);
    return round.statistics;
  };
  auto reestimate = [&] {
    estimate_gradients();
    return true;
  };
  DDT::Saved_state kept(tr_, gradients_, status_);
  auto save = [&] { kept.save(); };
  auto restore = [&] { kept.restore(); };
  const std::size_t rounds = settings_.gradient_estimator == "given" ? 1 : settings_.reestimate;
  kept_round_ =
      DDT::optimize_with_reestimation_keeping_best(
          pass, reestimate, [&] { return rounds_.back().energy_after; }, save, restore, rounds)
          .kept_round;
}

void Planar_fit::optimize() {
  const Column_map<double> values{&samples_.columns[0]};
  const Column_map<Vector_2> gradients{&gradients_[0]};
  switch (criterion_kind(settings_.criterion)) {
  case Criterion_kind::energy: {
    DDT::Thin_plate_energy_criterion_2<K, Column_map<double>, Column_map<Vector_2>> criterion(
        values, gradients);
    run_rounds(criterion);
    break;
  }
  case Criterion_kind::delaunay: {
    DDT::Delaunay_criterion_2<K> criterion;
    run_rounds(criterion);
    break;
  }
  case Criterion_kind::dyn_levin_rippa: {
    DDT::Dyn_levin_rippa_criterion_2<K, Column_map<double>> criterion(
        values, dyn_levin_rippa_cost(settings_.criterion), aggregation_of(settings_.aggregation));
    run_rounds(criterion);
    break;
  }
  }
}

namespace {

/// The finite queries and their rows; the others get the fill value.
struct Finite_queries {
  std::vector<Point_2> points;
  std::vector<std::size_t> rows;
};

Finite_queries finite_queries(const double* xy, std::size_t k) {
  Finite_queries q;
  q.points.reserve(k);
  q.rows.reserve(k);
  for (std::size_t i = 0; i < k; ++i)
    if (std::isfinite(xy[2 * i]) && std::isfinite(xy[2 * i + 1])) {
      q.points.emplace_back(xy[2 * i], xy[2 * i + 1]);
      q.rows.push_back(i);
    }
  return q;
}

/// A value that is not finite is an error, never a result (NaN is kept for "outside").
void check_finite_result(double value, const Point_2& q) {
  if (!std::isfinite(value))
    throw Planar_fit_error("the spline at query " + format_point(q) +
                           " is not a finite double (the query is too far from the points to "
                           "extrapolate, or the data overflow double precision there)");
}

} // namespace

void Planar_fit::evaluate(const double* xy, std::size_t k, double fill, double* out) const {
  const std::size_t m = number_of_columns();
  std::fill(out, out + k * m, fill);
  const Finite_queries q = finite_queries(xy, k);
  std::vector<std::optional<double>> values;
  for (std::size_t j = 0; j < m; ++j) {
    values.clear();
    values.reserve(q.points.size());
    interpolants_[j].values<CGAL::Parallel_if_available_tag>(q.points, std::back_inserter(values));
    for (std::size_t i = 0; i < q.rows.size(); ++i)
      if (values[i]) {
        check_finite_result(*values[i], q.points[i]);
        out[q.rows[i] * m + j] = *values[i];
      }
  }
}

void Planar_fit::evaluate_jets(const double* xy, std::size_t k, double fill, double* values,
                               double* gradients, double* hessians) const {
  const std::size_t m = number_of_columns();
  std::fill(values, values + k * m, fill);
  std::fill(gradients, gradients + 2 * k * m, fill);
  std::fill(hessians, hessians + 4 * k * m, fill);
  const Finite_queries q = finite_queries(xy, k);
  std::vector<std::optional<Interpolant::Jet>> jets;
  for (std::size_t j = 0; j < m; ++j) {
    jets.clear();
    jets.reserve(q.points.size());
    interpolants_[j].jets<CGAL::Parallel_if_available_tag>(q.points, std::back_inserter(jets));
    for (std::size_t i = 0; i < q.rows.size(); ++i) {
      if (!jets[i])
        continue;
      const Interpolant::Jet& jet = *jets[i];
      check_finite_result(jet.value + jet.gradient.x() + jet.gradient.y(), q.points[i]);
      const std::size_t at = q.rows[i] * m + j;
      values[at] = jet.value;
      gradients[2 * at] = jet.gradient.x();
      gradients[2 * at + 1] = jet.gradient.y();
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c)
          hessians[4 * at + 2 * r + c] = jet.hessian[r][c];
    }
  }
}

std::vector<std::array<std::size_t, 3>> Planar_fit::triangles() const {
  std::vector<std::array<std::size_t, 3>> result;
  result.reserve(tr_.number_of_faces());
  for (auto f = tr_.finite_faces_begin(); f != tr_.finite_faces_end(); ++f)
    result.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  return result;
}

std::vector<double> Planar_fit::vertex_gradients() const {
  const std::size_t n = number_of_points(), m = number_of_columns();
  std::vector<double> result(2 * n * m);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j) {
      result[2 * (i * m + j)] = gradients_[j][i].x();
      result[2 * (i * m + j) + 1] = gradients_[j][i].y();
    }
  return result;
}

std::vector<double> Planar_fit::energies() const {
  std::vector<double> result;
  for (const Interpolant& interpolant : interpolants_)
    result.push_back(interpolant.thin_plate_energy<CGAL::Parallel_if_available_tag>());
  return result;
}

} // namespace ddt_python
