// `ddt optimize`: the data-dependent triangulation of the sites (Sharma and Sha's Algorithm 1, or
// another swap criterion), then the output stage of `ddt fit` on it. Planar data are optimized as
// a CGAL::Triangulation_2 (copied from the Delaunay triangulation, or rebuilt from --triangles),
// data on a surface as the Surface_mesh of --triangles.
#include "optimize.h"

#include "errors.h"
#include "fit_pipeline.h"
#include "progress.h"
#include "threads.h"

#include <CGAL/Constrained_triangulation_2.h>
#include <CGAL/Data_dependent_triangulation/Delaunay_criterion_2.h>
#include <CGAL/Data_dependent_triangulation/Discrete_curvature_criterion_3.h>
#include <CGAL/Data_dependent_triangulation/Dyn_levin_rippa_criterion_2.h>
#include <CGAL/Data_dependent_triangulation/Thin_plate_energy_criterion_2.h>
#include <CGAL/Data_dependent_triangulation/Thin_plate_energy_criterion_3.h>
#include <CGAL/Data_dependent_triangulation/internal/Filtered_thin_plate_energy.h>
#include <CGAL/Data_dependent_triangulation/internal/Triangulation_from_triangles.h>
#include <CGAL/Data_dependent_triangulation/optimize_with_reestimation.h>
#include <CGAL/Data_dependent_triangulation/optimize_triangle_mesh.h>
#include <CGAL/Data_dependent_triangulation/optimize_triangulation_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace ddt {

namespace {

/// The given planar triangles as a Triangulation_2, which covers the convex hull of its vertices:
/// the triangles must too.
void given_planar_triangulation(const Sites& sites, const Triangle_list& list,
                                Planar_triangulation& tr) {
  std::vector<Point_2> points;
  points.reserve(sites.points.size());
  for (const Point_3& p : sites.points)
    points.emplace_back(p.x(), p.y());
  std::size_t hull_faces = 0;
  // crossing edges were refused when the triangles were read (no overlap, no fold)
  if (DDT::internal::triangulation_from_triangles(points, list.triangles, tr, hull_faces) !=
      DDT::internal::Triangles_as_triangulation::ok)
    throw Input_error(list.path, 0,
                      "the " + std::to_string(list.triangles.size()) +
                          " triangles do not cover the convex hull of the sites (a "
                          "triangulation of the hull has " +
                          std::to_string(hull_faces) +
                          "): planar data are optimized as a triangulation of the convex hull; "
                          "to optimize over another domain, give the sites as data on a surface "
                          "(columns x,y,z,f,... with z = 0)");
}

DDT::Dyn_levin_rippa_cost dyn_levin_rippa_cost(Criterion criterion) {
  switch (criterion) {
  case Criterion::angle_between_normals:
    return DDT::Dyn_levin_rippa_cost::angle_between_normals;
  case Criterion::jump_in_normal_derivatives:
    return DDT::Dyn_levin_rippa_cost::jump_in_normal_derivatives;
  case Criterion::deviation_from_linear_polynomials:
    return DDT::Dyn_levin_rippa_cost::deviation_from_linear_polynomials;
  case Criterion::smoothness_of_contours:
    return DDT::Dyn_levin_rippa_cost::smoothness_of_contours;
  case Criterion::energy:
  case Criterion::delaunay:
  case Criterion::mean_curvature:
  case Criterion::gaussian_curvature:
    break;
  }
  CGAL_assertion(false); // callers pass a Dyn-Levin-Rippa criterion
  return DDT::Dyn_levin_rippa_cost::smoothness_of_contours;
}

/// The curvature criterion on the current mesh (it reads the mesh's state at each evaluation).
DDT::Discrete_curvature_criterion_3<Mesh> curvature_criterion(const Mesh& mesh,
                                                              Criterion criterion) {
  return DDT::Discrete_curvature_criterion_3<Mesh>(
      mesh, criterion == Criterion::mean_curvature
                ? DDT::Discrete_curvature_cost::absolute_mean_curvature
                : DDT::Discrete_curvature_cost::absolute_gaussian_curvature);
}

/// The named parameters of one flip pass with at most `swaps` swaps.
auto flip_parameters(const Optimization_options& p, std::size_t swaps) {
  return DDT::parameters::flip_order(p.order, CGAL::parameters::number_of_iterations(swaps));
}

/// The outer loop and its record: one flip pass per round, re-estimating the gradients between
/// rounds that swapped, and returning at the end to the round of lowest energy. `pass(limit)` runs
/// one pass of at most `limit` swaps; `energy()` is the thin-plate energy of the current
/// triangulation with the current gradients; `reestimate()` estimates the gradients on the current
/// triangulation; `save()` copies the triangulation and gradients, `restore()` returns to the copy.
class Rounds {
public:
  /// `label` names the gradients, `estimated` tells whether they depend on the triangulation.
  Rounds(const Optimization_options& p, const std::string& label, bool estimated, Timings& timings)
      : p_(p), label_(label), estimated_(estimated), timings_(timings) {}

  template <class Pass, class Energy, class Reestimate, class Save, class Restore>
  void run(Pass pass, Energy energy, Reestimate reestimate, Save save, Restore restore) {
    std::size_t budget = p_.max_swaps ? *p_.max_swaps : std::numeric_limits<std::size_t>::max();
    auto one_round = [&]() {
      Json_object round;
      const Energy_value before = timed_energy(energy);
      Timed_stage flips("edge swaps, round " + std::to_string(rounds_.size() + 1),
                        timings_.optimization);
      const DDT::Flip_statistics s = pass(budget);
      flips.done(std::to_string(s.number_of_swaps) + " swaps");
      budget -= std::min(budget, s.number_of_swaps);
      // No swap: the same triangulation with the same gradients, so the same energy (the sum is
      // deterministic) without a second pass.
      const std::optional<Energy_value> updated =
          s.number_of_swaps == 0 ? before : updated_energy(before, s);
      const Energy_value after = updated ? *updated : timed_energy(energy);
      if (rounds_.empty())
        energy_before_ = before.reported;
      last_energy_after_ = after.reported;
      round.add("swaps", s.number_of_swaps)
          .add("passes", s.number_of_passes)
          .add("evaluations", s.number_of_evaluations)
          .add("filter_failures", s.number_of_filter_failures)
          .add("invalid_candidates", s.number_of_invalid_candidates)
          .add("stopped_early", s.stopped_early)
          .add("energy_before", before.reported)
          .add("energy_after", after.reported)
          .add("energy_after_from_decreases", s.number_of_swaps > 0 && updated.has_value());
      rounds_.push_back(round);
      return s;
    };
    auto next_gradients = [&]() {
      reestimate();
      return true;
    };
    auto energy_after_last_pass = [&]() { return last_energy_after_; };
    const DDT::Reestimation_rounds r = DDT::optimize_with_reestimation_keeping_best(
        one_round, next_gradients, energy_after_last_pass, save, restore, p_.rounds);
    statistics_ = r.rounds;
    kept_round_ = r.kept_round;
    energy_after_ = r.energies[r.kept_round];
  }

  /// The report members (after "energy" and "min_angle_deg").
  Optimization_report report(const std::string& initial, double min_angle_before,
                             double min_angle_after) const {
    DDT::Flip_statistics total;
    for (const DDT::Flip_statistics& s : statistics_)
      total += s;
    Optimization_report r;
    r.present = true;
    if (!rounds_.empty())
      r.energy_after = energy_after_;
    r.min_angle_after = min_angle_after;
    Json_object& m = r.members;
    m.add("initial_triangulation", initial).add("criterion", DDT::choice_name(p_.criterion));
    if (is_dyn_levin_rippa(p_.criterion))
      m.add("aggregation", DDT::choice_name(p_.aggregation));
    m.add("flip_order", DDT::choice_name(p_.order));
    if (p_.max_swaps)
      m.add("max_swaps", *p_.max_swaps);
    else
      m.add_null("max_swaps");
    if (p_.maximum_normal_angle)
      m.add("maximum_normal_angle_deg", *p_.maximum_normal_angle);
    m.add("energy_before", energy_before_)
        .add("energy_after", energy_after_)
        .add("energy_gradients", gradients_sentence())
        .add("swaps", total.number_of_swaps)
        .add("passes", total.number_of_passes)
        .add("evaluations", total.number_of_evaluations)
        .add("filter_failures", total.number_of_filter_failures)
        .add("invalid_candidates", total.number_of_invalid_candidates)
        .add("stopped_early", total.stopped_early)
        .add("min_angle_deg_before", min_angle_before)
        .add("min_angle_deg_after", min_angle_after)
        .add("reestimate", p_.rounds)
        .add("kept_round", kept_round_ + 1)
        .add("rounds", rounds_);
    return r;
  }

private:
  template <class Energy> Energy_value timed_energy(Energy& energy) {
    Timed_stage stage("thin-plate energy", timings_.energy);
    const Energy_value e = energy();
    stage.done();
    return e;
  }

  /// The energy after a pass of the energy criterion without a new pass: the enclosure before
  /// minus the certified enclosure of the swaps' total decrease, if it is as tight as a full
  /// pass's (DDT::internal::thin_plate_energy_relative_tolerance); the midpoint is reported.
  std::optional<Energy_value> updated_energy(const Energy_value& before,
                                             const DDT::Flip_statistics& s) const {
    if (p_.criterion != Criterion::energy)
      return std::nullopt; // the pass certified another cost
    Energy_value after = before;
    if (!s.certified_cost_after(before.lower, before.upper, after.lower, after.upper) ||
        !(after.lower > 0) ||
        !(after.upper - after.lower <=
          DDT::internal::thin_plate_energy_relative_tolerance * after.lower))
      return std::nullopt;
    const CGAL::Interval_nt_advanced e(after.lower, after.upper);
    after.reported = std::ldexp(DDT::internal::energy_midpoint(e), after.to_input_exponent);
    if (!std::isfinite(after.reported))
      return std::nullopt; // the full pass reports the overflow
    return after;
  }

  /// Which gradients energy_before and energy_after use.
  std::string gradients_sentence() const {
    if (!estimated_)
      return "both with the given gradients";
    std::string s =
        kept_round_ == 0
            ? "both with the gradients (" + label_ + ") estimated on the initial triangulation"
            : "energy_before with the gradients (" + label_ +
                  ") estimated on the initial triangulation, energy_after with those re-estimated "
                  "on the triangulation after round " +
                  std::to_string(kept_round_);
    if (rounds_.size() > 1)
      s += " (the result is round " + std::to_string(kept_round_ + 1) + " of " +
           std::to_string(rounds_.size()) +
           ", the one of lowest energy; each entry of rounds gives the energies before and after "
           "its flip pass, with that round's gradients)";
    return s;
  }

  const Optimization_options& p_;
  std::string label_;
  bool estimated_;
  Timings& timings_;
  std::vector<Json_object> rounds_;
  std::vector<DDT::Flip_statistics> statistics_;
  double energy_before_ = 0, energy_after_ = 0, last_energy_after_ = 0;
  std::size_t kept_round_ = 0; // index in rounds_
};

void optimize_planar(const Fit_options& o, const Sites& sites) {
  const Optimization_options& p = o.optimization;
  Timings timings;
  Timed_stage triangulation("initial triangulation", timings.triangulation);
  Planar_triangulation tr;
  std::string initial;
  if (o.triangles.empty()) {
    Delaunay dt;
    build_delaunay(sites, dt);
    tr.swap(dt); // moves the Delaunay triangulation into the flippable one, without a copy
    initial = "delaunay";
  } else {
    Mesh mesh;
    const Triangle_list list = read_checked_triangles(o, sites, mesh);
    given_planar_triangulation(sites, list, tr);
    initial = "given";
  }
  triangulation.done(initial + ", " + std::to_string(tr.number_of_faces()) + " triangles");
  const double min_angle_before = min_angle_degrees(sites, tr);

  std::vector<Vector_2> gradients;
  std::optional<DDT::Gradient_estimation_status> status;
  auto estimate = [&]() {
    if (o.gradients == Gradient_mode::given) {
      gradients.clear();
      for (const Vector_3& g : sites.gradients)
        gradients.emplace_back(g.x(), g.y());
      return;
    }
    Timed_stage stage("gradients (" + std::string(DDT::choice_name(o.gradients)) + ")",
                      timings.gradients);
    status = estimate_planar_gradients(o, tr, sites, gradients);
    release_freed_memory();
    stage.done();
  };
  estimate();

  Rounds rounds(p, DDT::choice_name(o.gradients), o.gradients != Gradient_mode::given, timings);
  auto energy = [&]() { return planar_energy_value(tr, sites, gradients); };
  DDT::Saved_state kept(tr, gradients, status);
  auto save = [&]() { kept.save(); };
  auto restore = [&]() { kept.restore(); };
  auto run = [&](auto& criterion) {
    rounds.run(
        [&](std::size_t limit) {
          return DDT::optimize_triangulation_2<CGAL::Parallel_if_available_tag>(
              tr, criterion, flip_parameters(p, limit));
        },
        energy, estimate, save, restore);
  };
  const Planar_row_map<double> values{&sites.values};
  const Planar_row_map<Vector_2> gradient_map{&gradients};
  switch (p.criterion) {
  case Criterion::energy: {
    DDT::Thin_plate_energy_criterion_2<K, Planar_row_map<double>, Planar_row_map<Vector_2>>
        criterion(values, gradient_map);
    run(criterion);
    break;
  }
  case Criterion::delaunay: {
    DDT::Delaunay_criterion_2<K> criterion;
    run(criterion);
    break;
  }
  case Criterion::angle_between_normals:
  case Criterion::jump_in_normal_derivatives:
  case Criterion::deviation_from_linear_polynomials:
  case Criterion::smoothness_of_contours: {
    DDT::Dyn_levin_rippa_criterion_2<K, Planar_row_map<double>> criterion(
        values, dyn_levin_rippa_cost(p.criterion), p.aggregation);
    run(criterion);
    break;
  }
  case Criterion::mean_curvature:
  case Criterion::gaussian_curvature:
    CGAL_assertion(false); // rejected by read_sites()
    break;
  }
  const Optimization_report report =
      rounds.report(initial, min_angle_before, min_angle_degrees(sites, tr));
  fit_planar(o, sites, tr, "ddt", gradients, status, timings, report);
}

void optimize_mesh(const Fit_options& o, const Sites& sites) {
  const Optimization_options& p = o.optimization;
  Timings timings;
  Stopwatch watch;
  Mesh mesh;
  read_checked_triangles(o, sites, mesh);
  timings.triangulation = watch.seconds();
  const double min_angle_before = min_angle_degrees(sites, triangles_of(mesh));
  const double angle = p.maximum_normal_angle ? *p.maximum_normal_angle : 180.;

  // Runs the rounds with the chosen mesh criterion; the energy criterion reads `values` and
  // `gradients` (row-indexed maps: scalar or per-coordinate data); `state` is what `estimate`
  // writes, saved and restored with the mesh.
  auto run = [&](Rounds& rounds, auto values, auto gradients, auto energy, auto estimate,
                 auto&... state) {
    DDT::Saved_state kept(mesh, state...);
    auto save = [&]() { kept.save(); };
    auto restore = [&]() { kept.restore(); };
    auto run_with = [&](auto& criterion) {
      rounds.run(
          [&](std::size_t limit) {
            return DDT::optimize_triangle_mesh(
                mesh, criterion,
                DDT::parameters::maximum_normal_angle(angle, flip_parameters(p, limit)));
          },
          energy, estimate, save, restore);
    };
    switch (p.criterion) {
    case Criterion::energy: {
      DDT::Thin_plate_energy_criterion_3<K, decltype(values), decltype(gradients)> criterion(
          values, gradients);
      run_with(criterion);
      break;
    }
    case Criterion::mean_curvature:
    case Criterion::gaussian_curvature: {
      auto criterion = curvature_criterion(mesh, p.criterion);
      run_with(criterion);
      break;
    }
    case Criterion::delaunay:
    case Criterion::angle_between_normals:
    case Criterion::jump_in_normal_derivatives:
    case Criterion::deviation_from_linear_polynomials:
    case Criterion::smoothness_of_contours:
      CGAL_assertion(false); // planar criteria: rejected by read_sites()
      break;
    }
  };
  if (sites.mode == Mode::parametric) {
    std::vector<std::array<Vector_3, 3>> projectors;
    auto estimate = [&]() {
      const Stopwatch w;
      vertex_normal_projectors(mesh, projectors);
      timings.gradients += w.seconds();
    };
    estimate();
    Rounds rounds(p, "vertex-normal projectors", true, timings);
    const std::vector<std::array<double, 3>> coordinates = coordinates_of(sites.points);
    auto energy = [&]() { return Energy_value{parametric_mesh_energy(mesh, projectors)}; };
    run(rounds, Mesh_row_map<std::array<double, 3>>{&coordinates},
        Mesh_row_map<std::array<Vector_3, 3>>{&projectors}, energy, estimate, projectors);
    const Optimization_report report =
        rounds.report("given", min_angle_before, min_angle_degrees(sites, triangles_of(mesh)));
    fit_parametric_mesh(o, sites, mesh, "ddt", projectors, timings, report);
    return;
  }

  std::vector<Vector_3> gradients = sites.gradients;
  std::optional<DDT::Gradient_estimation_status> status;
  std::vector<Vector_2> planar;
  auto estimate = [&]() {
    const Stopwatch w;
    if (o.gradients == Gradient_mode::local) {
      // the local fits use nearest neighbours, not the triangles: the Delaunay triangulation of
      // the sites serves (their x, y), as in ddt fit
      Delaunay dt;
      build_delaunay(sites, dt);
      status = estimate_planar_gradients(o, dt, sites, planar);
      for (std::size_t i = 0; i < planar.size(); ++i)
        gradients[i] = Vector_3(planar[i].x(), planar[i].y(), 0);
    } else if (o.gradients == Gradient_mode::tangent_plane) {
      status = tangent_plane_gradients(mesh, sites, gradients);
    }
    timings.gradients += w.seconds();
  };
  estimate();
  Rounds rounds(p, DDT::choice_name(o.gradients), o.gradients != Gradient_mode::given, timings);
  auto energy = [&]() { return Energy_value{scalar_mesh_energy(mesh, sites, gradients)}; };
  run(rounds, Mesh_row_map<double>{&sites.values}, Mesh_row_map<Vector_3>{&gradients}, energy,
      estimate, gradients, status);
  const Optimization_report report =
      rounds.report("given", min_angle_before, min_angle_degrees(sites, triangles_of(mesh)));
  fit_scalar_mesh(o, sites, mesh, "ddt", gradients, status, timings, report);
}

} // namespace

void optimize_and_fit(const Fit_options& o, const Sites& sites) {
  if (sites.mode == Mode::planar)
    optimize_planar(o, sites);
  else
    optimize_mesh(o, sites);
}

} // namespace ddt
