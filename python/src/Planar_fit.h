// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The C++ side of `ddt.CloughTocher2DInterpolator`: planar samples with one or more value columns,
// a triangulation (Delaunay, or data-dependent from the Delaunay one or from given triangles),
// vertex gradients (given or estimated), and one Clough-Tocher interpolant per column. Nothing here
// knows Python: arrays come in and go out as row-major doubles, bad input throws
// `Planar_fit_error` (ValueError in Python), so that the GIL can be released around all of it.
#ifndef DDT_PYTHON_PLANAR_FIT_H
#define DDT_PYTHON_PLANAR_FIT_H

#include "Planar_samples.h"

#include <CGAL/Data_dependent_triangulation/Clough_tocher_interpolant_2.h>
#include <CGAL/Data_dependent_triangulation/Flip_statistics.h>
#include <CGAL/Data_dependent_triangulation/Gradient_estimation.h>
#include <CGAL/Data_dependent_triangulation/parameters.h>

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ddt_python {

namespace DDT = CGAL::Data_dependent_triangulation;

/// How to build the fit; the names are those of the `ddt` program's options.
struct Fit_settings {
  /// "given" (gradients supplied), "global-curvature", "local" or "global-energy"
  std::string gradient_estimator = "global-curvature";
  /// for "global-energy": `DDT::parameters::sliver_circle_ratio()`
  double sliver_circle_ratio = DDT::default_sliver_circle_ratio;
  /// "delaunay", "ddt" (edge swaps from the Delaunay or the given triangles) or "given"
  std::string triangulation = "delaunay";
  /// for "ddt": "energy", "delaunay", "abn", "jnd", "dlp" or "sco"
  std::string criterion = "energy";
  /// for the Dyn-Levin-Rippa criteria: "l1", "l2" or "minimax"
  std::string aggregation = "l1";
  /// "none" or "linear" (the linear Taylor polynomial at the nearest boundary point)
  std::string extrapolation = "none";
  /// for "ddt": at most this many swaps in all
  std::optional<std::size_t> max_swaps;
  /// for "ddt" with estimated gradients: flip passes, re-estimating the gradients between them
  std::size_t reestimate = 1;
  /// for "given", and for "ddt" to start from them instead of the Delaunay triangles: rows of the
  /// points
  std::vector<std::array<std::size_t, 3>> triangles;
};

/// The statistics of one flip pass (a round of `reestimate`).
struct Flip_round {
  DDT::Flip_statistics statistics;
  double energy_before = 0, energy_after = 0;
};

class Planar_fit {
public:
  typedef Planar_triangulation::Vertex_handle Vertex_handle;

  /// Row map of one value column: the vertex's info is its row.
  template <class T> struct Column_map {
    typedef Vertex_handle key_type;
    typedef T value_type;
    typedef const T& reference;
    typedef boost::readable_property_map_tag category;
    const std::vector<T>* column;
    friend reference get(const Column_map& map, key_type v) { return (*map.column)[v->info()]; }
  };
  typedef DDT::Clough_tocher_interpolant_2<Planar_triangulation, Column_map<double>,
                                           Column_map<Vector_2>>
      Interpolant;

  /// Throws `Planar_fit_error` on bad samples or settings.
  Planar_fit(Planar_samples samples, const Fit_settings& settings);
  Planar_fit(const Planar_fit&) = delete; // the interpolants refer to the triangulation
  Planar_fit& operator=(const Planar_fit&) = delete;

  std::size_t number_of_points() const { return samples_.points.size(); }
  std::size_t number_of_columns() const { return samples_.columns.size(); }

  /// Values at the `k` points `xy` (row-major k x 2) into `out` (k x m); `fill` outside.
  void evaluate(const double* xy, std::size_t k, double fill, double* out) const;
  /// Values (k x m), gradients (k x m x 2) and Hessians (k x m x 2 x 2); `fill` outside.
  void evaluate_jets(const double* xy, std::size_t k, double fill, double* values,
                     double* gradients, double* hessians) const;

  /// The triangles as rows of the points, counter-clockwise.
  std::vector<std::array<std::size_t, 3>> triangles() const;
  /// The vertex gradients (n x m x 2) used by the spline.
  std::vector<double> vertex_gradients() const;
  /// The thin-plate energy of each column's spline.
  std::vector<double> energies() const;
  /// The estimators' status per column; empty for given gradients.
  const std::vector<DDT::Gradient_estimation_status>& gradient_status() const { return status_; }
  /// The flip passes ("ddt" only).
  const std::vector<Flip_round>& flip_rounds() const { return rounds_; }
  /// The index in flip_rounds() of the pass whose triangulation and gradients are kept (the one
  /// of lowest energy).
  std::size_t kept_round() const { return kept_round_; }
  const Fit_settings& settings() const { return settings_; }

private:
  void build_triangulation();
  void estimate_gradients();
  void optimize();
  template <class Criterion> void run_rounds(Criterion& criterion);

  Planar_samples samples_;
  Fit_settings settings_;
  DDT::Extrapolation extrapolation_ = DDT::Extrapolation::none;
  Planar_triangulation tr_;
  std::vector<std::vector<Vector_2>> gradients_; // per column, by row
  std::vector<DDT::Gradient_estimation_status> status_;
  std::vector<Flip_round> rounds_;
  std::size_t kept_round_ = 0;
  std::vector<Interpolant> interpolants_; // per column
};

} // namespace ddt_python

#endif
