// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The one filtered-decision pattern of the package (CGAL::Filtered_predicate's, as a function): an
// approximate stage in interval arithmetic, and an exact stage when the approximate one cannot
// decide. The swap-energy predicates, the mesh flipper's validity tests, the Dyn-Levin-Rippa
// criteria and the discrete curvature criterion all decide through it, so "filter failure" means
// one thing everywhere: a call whose approximate stage could not decide.

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_FILTERED_DECISION_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_FILTERED_DECISION_H

#include <CGAL/FPU.h>
#include <CGAL/Uncertain.h>

#include <cstddef>

namespace CGAL {
namespace Data_dependent_triangulation {
namespace internal {

/// Returns `approximate()`'s answer if it is certain, otherwise `exact()`'s, and then adds one to
/// `*filter_failures` (if not null).
///
/// `approximate()` runs under `Protect_FPU_rounding<true>` (rounding towards +infinity, as
/// `Interval_nt_advanced` needs; a stage that needs round-to-nearest for a part, such as libm's arc
/// tangents, protects that part itself). It returns an `Uncertain<R>` or an `R`; an
/// `Uncertain_conversion_exception` (an uncertain comparison or sign inside the stage, a division
/// by an interval containing zero) counts as "not decided". `exact()` returns an `R`, and runs in
/// the caller's rounding mode: where no exact stage exists (the transcendental curvature costs) it
/// is the documented fallback answer.
///
/// The exact types of the stages: rationals of `Exact_rational` (through the kernels of
/// `Swap_energy_stages`, Compare_swap_energy_impl.h) for the energy predicates and the validity
/// tests, the input kernel's own exact values for a lazy kernel; Boost's GMP rationals without
/// expression templates (`Dlr_rational`) for the Dyn-Levin-Rippa costs, whose signs of sums of
/// square roots and MPFR angle enclosures work on GMP's values directly.
template <class Approximate, class Exact>
auto filtered_decision(const Approximate& approximate, const Exact& exact,
                       std::size_t* filter_failures = nullptr) -> decltype(exact()) {
  {
    Protect_FPU_rounding<true> protection;
    try {
      const auto result = approximate();
      if (is_certain(result))
        return get_certain(result);
    } catch (Uncertain_conversion_exception&) {
    }
  }
  if (filter_failures)
    ++*filter_failures;
  return exact();
}

} // namespace internal
} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_FILTERED_DECISION_H
