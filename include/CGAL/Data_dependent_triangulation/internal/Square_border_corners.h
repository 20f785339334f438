// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The four corners of a square border chosen so that no border chord lies on one side: a
// fixed-border parameterization with positive weights is one-to-one onto a convex polygon when no
// interior edge joins two border vertices of one straight side (M. S. Floater, "One-to-one
// piecewise linear mappings over triangulations", Math. Comp. 72, 2003). CGAL's square border
// puts its corners at quarters of the arc length; an ear of the triangulation (a border vertex
// with a single triangle, whose third edge is then a chord) then lands on a side as a triangle of
// zero area unless its tip is a corner.
#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_SQUARE_BORDER_CORNERS_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_SQUARE_BORDER_CORNERS_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Data_dependent_triangulation {
namespace internal {

/// A chord between the border positions `first` < `second` (indices along the border loop).
typedef std::pair<std::size_t, std::size_t> Border_chord;

/// Whether the sorted corner positions `corners` put the two ends of `chord` on different sides:
/// each of the two open arcs between the ends holds a corner (a corner at an end belongs to both
/// sides it closes).
inline bool corners_separate(const std::array<std::size_t, 4>& corners, const Border_chord& chord) {
  std::size_t inside = 0, outside = 0; // corners strictly inside each of the two arcs
  for (std::size_t c : corners) {
    inside += (chord.first < c && c < chord.second) ? 1 : 0;
    outside += (c < chord.first || chord.second < c) ? 1 : 0;
  }
  return inside > 0 && outside > 0;
}

inline bool corners_separate_all(const std::array<std::size_t, 4>& corners,
                                 const std::vector<Border_chord>& chords) {
  return std::all_of(chords.begin(), chords.end(),
                     [&](const Border_chord& c) { return corners_separate(corners, c); });
}

/// Arc-length distance along a closed loop of length `total` between the positions at arc
/// lengths `s` and `t`.
inline double loop_distance(double s, double t, double total) {
  const double d = std::abs(s - t);
  return (std::min)(d, total - d);
}

/// Corners that separate every chord, as close as possible to `defaults` (the sum over the
/// corners of the arc-length distance to the default they replace, over the four cyclic
/// matchings of the two sorted sets); ties go to the lexicographically smallest set, so the
/// choice is deterministic. `arc[k]` is the arc length from position 0 to position `k`, `arc[n]`
/// the loop's length, for a loop of `n` positions; `defaults` are sorted. The candidates are the
/// defaults and, for each arc between the ends of a chord, its first and last inner position
/// (a default outside the arc that moves into it stops there: the tip of an ear is the only inner
/// position of its arc). All sets of four candidates are tried, so the search is limited to
/// `max_candidates`; none is returned when no set of candidates separates every chord (for
/// example when an arc has no inner position) or when there are too many candidates.
inline std::optional<std::array<std::size_t, 4>> square_corners_separating_chords(
    const std::vector<double>& arc, const std::vector<Border_chord>& chords,
    const std::array<std::size_t, 4>& defaults, std::size_t max_candidates = 48) {
  const std::size_t n = arc.size() - 1;
  if (n < 4)
    return std::nullopt;
  std::vector<std::size_t> candidates(defaults.begin(), defaults.end());
  for (const Border_chord& c : chords) {
    if (c.first + 1 < c.second) { // inner positions of (first, second)
      candidates.push_back(c.first + 1);
      candidates.push_back(c.second - 1);
    }
    if (c.second + 1 < c.first + n) { // inner positions of (second, first + n), cyclic
      candidates.push_back((c.second + 1) % n);
      candidates.push_back((c.first + n - 1) % n);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  const std::size_t m = candidates.size();
  if (m < 4 || m > max_candidates)
    return std::nullopt;

  const double total = arc[n];
  auto cost = [&](const std::array<std::size_t, 4>& corners) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t shift = 0; shift < 4; ++shift) {
      double sum = 0;
      for (std::size_t k = 0; k < 4; ++k)
        sum += loop_distance(arc[corners[(k + shift) % 4]], arc[defaults[k]], total);
      best = (std::min)(best, sum);
    }
    return best;
  };
  std::optional<std::array<std::size_t, 4>> best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b)
      for (std::size_t c = b + 1; c < m; ++c)
        for (std::size_t d = c + 1; d < m; ++d) {
          const std::array<std::size_t, 4> corners{
              {candidates[a], candidates[b], candidates[c], candidates[d]}};
          if (!corners_separate_all(corners, chords))
            continue;
          const double x = cost(corners);
          if (x < best_cost) { // strict: the first (smallest) set wins ties
            best_cost = x;
            best = corners;
          }
        }
  return best;
}

} // namespace internal
} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_SQUARE_BORDER_CORNERS_H
