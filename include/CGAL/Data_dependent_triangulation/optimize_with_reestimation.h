// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_OPTIMIZE_WITH_REESTIMATION_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_OPTIMIZE_WITH_REESTIMATION_H

#include <CGAL/Data_dependent_triangulation/Flip_statistics.h>

#include <cmath>
#include <cstddef>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Data_dependent_triangulation {

/*!
\ingroup PkgDataDependentTriangulationFlipper

The outer loop of data-dependent triangulation with estimated gradients: gradients are fixed
during a flip pass, but an estimate made on the Delaunay triangulation (local fits over
triangulation neighbours, global energy or curvature estimates) changes with the triangulation.
This alternates `optimize()` (a flip pass, e.g. a lambda calling `optimize_triangulation_2()` or
`optimize_triangle_mesh()` with a criterion that reads the gradient storage) and `reestimate()`
(writes new gradients into that storage from the current triangulation), until a pass makes no
swap, `reestimate()` returns `false` (estimation failed: the last gradients are kept), a pass was
stopped early, or `maximum_rounds` passes were made.

Termination: at most `maximum_rounds` passes, each of which terminates. The energy decreases
within each pass for its gradients; across passes the gradients change, so the energy is not
monotone across passes: `optimize_with_reestimation_keeping_best()` returns to the best pass.

\tparam Optimize a callable `Flip_statistics()`
\tparam Reestimate a callable `bool()`
\param optimize one flip pass
\param reestimate re-estimates the gradients on the current triangulation
\param maximum_rounds the largest number of flip passes (at least 1)
\return the statistics of each pass, in order.
*/
template <class Optimize, class Reestimate>
std::vector<Flip_statistics> optimize_with_reestimation(Optimize optimize, Reestimate reestimate,
                                                        std::size_t maximum_rounds) {
  std::vector<Flip_statistics> rounds;
  for (std::size_t round = 0; round < maximum_rounds; ++round) {
    rounds.push_back(optimize());
    const Flip_statistics& last = rounds.back();
    if (last.number_of_swaps == 0 || last.stopped_early || round + 1 == maximum_rounds)
      break;
    if (!reestimate())
      break;
  }
  return rounds;
}

/*!
\ingroup PkgDataDependentTriangulationFlipper

What `optimize_with_reestimation_keeping_best()` did.
*/
struct Reestimation_rounds {
  /// the statistics of each flip pass, in order
  std::vector<Flip_statistics> rounds;
  /// the energy after each pass (of its triangulation with the gradients it was made with)
  std::vector<double> energies;
  /// the index in `rounds` of the pass whose triangulation and gradients are kept: the first one
  /// with the lowest energy
  std::size_t kept_round = 0;
};

/*!
\ingroup PkgDataDependentTriangulationFlipper

Copies of the objects that a pass and a re-estimation change (a triangulation or mesh, its
gradients, a status...), for `optimize_with_reestimation_keeping_best()`: `save()` copies them,
`restore()` swaps the copies in (so a restored triangulation is the copy itself, in its storage
order, and the copies then hold the replaced objects). Each `T` must be default-constructible,
copy-assignable and swappable (CGAL's triangulations and `Surface_mesh` move in O(1)).

    Saved_state<Triangulation, std::vector<Vector_2>> kept(tr, gradients);
    optimize_with_reestimation_keeping_best(pass, reestimate, energy,
                                            [&] { kept.save(); }, [&] { kept.restore(); }, 3);
*/
template <class... T> class Saved_state {
public:
  /// Refers to `objects`, which must outlive this.
  explicit Saved_state(T&... objects) : objects_(objects...) {}
  /// Copies the objects.
  void save() { copies_ = objects_; }
  /// Swaps the last copies with the objects.
  void restore() { swap_all(std::index_sequence_for<T...>()); }

private:
  template <std::size_t... I> void swap_all(std::index_sequence<I...>) {
    using std::swap;
    (swap(std::get<I>(objects_), std::get<I>(copies_)), ...);
  }

  std::tuple<T&...> objects_;
  std::tuple<T...> copies_;
};

/*!
\ingroup PkgDataDependentTriangulationFlipper

`optimize_with_reestimation()` that ends with the best pass instead of the last one. Re-estimated
gradients can raise the energy (a triangulation optimized for one set of gradients is judged with
another), so the last pass can end far above the first; this one keeps the state (triangulation
and gradients) after the pass of lowest energy. With the energy criterion a pass never raises the
energy of its own gradients, so the result is never above the energy of the initial triangulation
with the initial gradients.

`save()` is called after a pass that is the best so far and will be followed by another pass (so
at most once per pass, never when one pass is made); `restore()` is called once at the end if a
later pass was worse. A NaN energy is never better than a number.

\tparam Optimize a callable `Flip_statistics()`
\tparam Reestimate a callable `bool()`
\tparam Energy a callable `double()`: the energy of the current triangulation with the current
        gradients
\tparam Save a callable `void()`: copies the current triangulation and gradients (for example
        `Saved_state::save()`)
\tparam Restore a callable `void()`: makes the last copy current again (`Saved_state::restore()`)
\param optimize one flip pass
\param reestimate re-estimates the gradients on the current triangulation
\param energy the energy after a pass
\param save keeps a copy of the state
\param restore returns to the copy
\param maximum_rounds the largest number of flip passes (at least 1)
*/
template <class Optimize, class Reestimate, class Energy, class Save, class Restore>
Reestimation_rounds
optimize_with_reestimation_keeping_best(Optimize optimize, Reestimate reestimate, Energy energy,
                                        Save save, Restore restore, std::size_t maximum_rounds) {
  Reestimation_rounds r;
  for (std::size_t round = 0; round < maximum_rounds; ++round) {
    r.rounds.push_back(optimize());
    r.energies.push_back(energy());
    const Flip_statistics& last = r.rounds.back();
    const bool final_round =
        last.number_of_swaps == 0 || last.stopped_early || round + 1 == maximum_rounds;
    const double e = r.energies.back(), best = r.energies[r.kept_round];
    if (round == 0 || e < best || (std::isnan(best) && !std::isnan(e))) {
      r.kept_round = round;
      if (!final_round)
        save();
    }
    if (final_round || !reestimate())
      break;
  }
  if (!r.rounds.empty() && r.kept_round + 1 != r.rounds.size())
    restore();
  return r;
}

} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_OPTIMIZE_WITH_REESTIMATION_H
