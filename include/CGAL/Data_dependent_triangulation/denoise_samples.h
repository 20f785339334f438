// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The noise pre-pass of `reconstruct_surface_from_points()`: an estimate of the samples' noise
// from local jet fits, and CGAL's jet smoothing (Point_set_processing_3) when that noise is
// comparable to the sample spacing.

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_DENOISE_SAMPLES_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_DENOISE_SAMPLES_H

#include <CGAL/Data_dependent_triangulation/Choice_names.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Data_dependent_triangulation {

/// \ingroup PkgDataDependentTriangulationPipeline
/// The noise pre-pass of `reconstruct_surface_from_points()`.
enum class Sample_denoising {
  /// jet smoothing when `estimate_sample_noise()` finds the noise at least
  /// `automatic_denoising_threshold` times the sample spacing, else nothing
  automatic,
  /// always `CGAL::jet_smooth_point_set()`
  jet_smoothing,
  /// never
  none
};

/// \ingroup PkgDataDependentTriangulationPipeline
/// The names of the `Sample_denoising` choices, the default first (see `Choice_name`).
inline const std::array<Choice_name<Sample_denoising>, 3>& choice_names(Sample_denoising) {
  static const std::array<Choice_name<Sample_denoising>, 3> names{
      {{"auto", Sample_denoising::automatic},
       {"jet", Sample_denoising::jet_smoothing},
       {"none", Sample_denoising::none}}};
  return names;
}

/// \ingroup PkgDataDependentTriangulationPipeline
/// `Sample_denoising::automatic` smooths when the estimated noise is at least this fraction of
/// the average spacing. Clean samples of smooth surfaces stay far below it (their jets fit them
/// to the third-order terms); at a tenth of the spacing noise starts to fold the meshless
/// neighbourhoods (the reconstruction study's noisy clouds).
constexpr double automatic_denoising_threshold = 0.1;

/// \ingroup PkgDataDependentTriangulationPipeline
/// What `estimate_sample_noise()` measured.
struct Sample_noise_estimate {
  /// the median distance of the probed samples to the quadratic jets fitted to their
  /// `neighbours` nearest samples (themselves included), over 0.6745: for Gaussian noise about
  /// its standard deviation in the normal direction (a little less: the jet follows part of
  /// it). The median, not the mean: on clean samples of a creased surface only the fits across
  /// the creases are far from their samples
  double noise = 0;
  /// mean distance of the probed samples to their 6 nearest other samples
  double spacing = 0;
  std::size_t probes = 0; ///< the samples probed
  /// `noise / spacing`
  double ratio() const { return spacing > 0 ? noise / spacing : 0; }
};

/// \ingroup PkgDataDependentTriangulationPipeline
/// Estimates the noise of `points` from degree-2 jet fits (`CGAL::Monge_via_jet_fitting`) at
/// at most `probes` of them, every ceil(n / probes)-th in input order, each over its
/// `neighbours` nearest samples; a fit that is not finite (a degenerate neighbourhood) is not
/// counted. Deterministic. Needs at least `neighbours` + 1 >= 7 points; returns zeros otherwise.
template <class Point_3>
Sample_noise_estimate estimate_sample_noise(const std::vector<Point_3>& points,
                                            std::size_t neighbours = 24,
                                            std::size_t probes = 2000) {
  typedef Exact_predicates_inexact_constructions_kernel K;
  typedef Search_traits_3<K> Traits;
  typedef Orthogonal_k_neighbor_search<Traits> Search;
  Sample_noise_estimate estimate;
  const std::size_t n = points.size();
  if (n < 7 || neighbours + 1 > n || neighbours < 6 || probes == 0)
    return estimate;
  std::vector<K::Point_3> p;
  p.reserve(n);
  for (const Point_3& q : points)
    p.emplace_back(to_double(q.x()), to_double(q.y()), to_double(q.z()));
  const typename Search::Tree tree(p.begin(), p.end());
  const std::size_t stride = (n + probes - 1) / probes;
  std::vector<double> distances;
  double spacing = 0;
  for (std::size_t i = 0; i < n; i += stride) {
    std::vector<K::Point_3> local;
    Search search(tree, p[i], unsigned(neighbours + 1));
    for (const auto& hit : search)
      local.push_back(hit.first);
    // The first hit is the probe itself (or a sample at the same place): the jet is fitted
    // at it, and the six after it are its nearest others.
    double six = 0;
    for (std::size_t a = 1; a <= 6; ++a)
      six += std::sqrt(CGAL::squared_distance(p[i], local[a]));
    Monge_via_jet_fitting<K> fitter;
    const auto monge = fitter(local.begin(), local.end(), 2, 2);
    const double distance = std::sqrt(CGAL::squared_distance(p[i], monge.origin()));
    if (!std::isfinite(distance))
      continue;
    distances.push_back(distance);
    spacing += six / 6;
    ++estimate.probes;
  }
  if (distances.empty())
    return estimate;
  std::nth_element(distances.begin(), distances.begin() + distances.size() / 2, distances.end());
  estimate.noise = distances[distances.size() / 2] / 0.6745; // 0.6745: median |x| of N(0, 1)
  estimate.spacing = spacing / double(estimate.probes);
  return estimate;
}

} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_DENOISE_SAMPLES_H
