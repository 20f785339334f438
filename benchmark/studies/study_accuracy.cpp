// `ddt_study accuracy`: every configuration of the Renka-Brown harness on one data set (nodes with
// values and exact gradients of one test function), evaluated at the driver's query points.
// The driver computes the errors, the same way for ours and for the peers.
//
// Configurations (the row names):
//   "PL Delaunay", "PL DDT <cost>-<aggregation>"   piecewise linear on Delaunay and on each
//       Dyn-Levin-Rippa data-dependent triangulation (from Delaunay, values only);
//   "CT DDT-<cost>-<aggregation> <g>"               the Clough-Tocher spline on each
//       Dyn-Levin-Rippa DDT, g = exact, local, global-curvature (estimated on that DDT), no energy
//       swaps: does a DDT built for the linear interpolant make the cubic more accurate? (One DDT
//       per criterion serves its PL and CT rows; its swaps count in the PL row's seconds.)
//   "CT Delaunay <g>", "CT DDT-energy <g>"          the Clough-Tocher spline on Delaunay and on the
//       thin-plate energy DDT (from Delaunay), g = exact, local, global-energy, global-curvature;
//       estimated gradients are re-estimated on the optimized triangulation and the flips repeated,
//       at most 3 flip passes;
//   "Sibson CGAL <g>"                               CGAL's Sibson C1 natural-neighbour interpolant,
//       g = exact or sibson-gradient-fitting (CGAL's sibson_gradient_fitting_nn_2; where a natural
//       neighbour on the hull has no fitted gradient, Sibson's C0 value, counted in the status).
// No extrapolation: a query outside the convex hull gets 'nan' (the driver moves grid points
// outside the hull to the hull, for every method alike).
#include "study_common.h"
#include "study_sibson.h"

#include <CGAL/Data_dependent_triangulation/Clough_tocher_interpolant_2.h>
#include <CGAL/Data_dependent_triangulation/Dyn_levin_rippa_criterion_2.h>
#include <CGAL/Data_dependent_triangulation/Thin_plate_energy_criterion_2.h>
#include <CGAL/Data_dependent_triangulation/optimize_with_reestimation.h>
#include <CGAL/Data_dependent_triangulation/estimate_vertex_gradients.h>
#include <CGAL/Data_dependent_triangulation/optimize_triangulation_2.h>

#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>

namespace ddt_study {
namespace {

namespace DDT = CGAL::Data_dependent_triangulation;
using namespace with_epick;

const double nan = std::numeric_limits<double>::quiet_NaN();

/// One configuration's result.
struct Row {
  Row(std::string name, std::string interpolant, std::string triangulation, std::string criterion,
      std::string aggregation, std::string gradients)
      : name(std::move(name)), interpolant(std::move(interpolant)),
        triangulation(std::move(triangulation)), criterion(std::move(criterion)),
        aggregation(std::move(aggregation)), gradients(std::move(gradients)) {}
  std::string name, interpolant, triangulation, criterion, aggregation, gradients;
  double energy = nan;
  std::size_t swaps = 0, rounds = 0, kept_round = 0; // kept_round: counted from 1, 0 if none
  double seconds = 0;
  std::string status = "ok";
  std::vector<double> values;
  std::vector<std::array<double, 4>> faces; // i, j, k, energy (CT rows)
};

/// A Dyn-Levin-Rippa DDT of the values, from Delaunay, and its number of swaps.
struct Dyn_levin_rippa_ddt {
  Triangulation triangulation;
  std::size_t swaps = 0;
};

/// The data every configuration reads.
struct Problem {
  Samples samples;
  std::vector<Point> queries;
  Delaunay delaunay;
  /// The Dyn-Levin-Rippa DDTs built so far, by cost and aggregation.
  mutable std::map<std::pair<DDT::Dyn_levin_rippa_cost, DDT::Aggregation>, Dyn_levin_rippa_ddt>
      dyn_levin_rippa_ddts;
};

/// The piecewise linear interpolant at the queries.
std::vector<double> linear_values(const Triangulation& tr, const Problem& p) {
  std::vector<double> s;
  Face_handle hint;
  for (const Point& q : p.queries)
    s.push_back(linear_value(tr, p.samples.f, q, hint));
  return s;
}

/// The gradients named `mode` on `tr`; returns the estimator's status, as a sentence.
std::string gradients_on(const Triangulation& tr, const Problem& p, const std::string& mode,
                         std::vector<Vector>& g) {
  if (mode == "exact") {
    g = Types::exact_gradients(p.samples);
    return "ok";
  }
  g.assign(p.samples.points.size(), Vector(0, 0));
  const auto values = Types::value_map(p.samples.f);
  const Gradient_output out{&g};
  DDT::Gradient_estimation_status status = DDT::Gradient_estimation_status::ok;
  if (mode == "local")
    status = DDT::estimate_gradients_local_fit(tr, values, out);
  else if (mode == "global-energy")
    status = DDT::estimate_gradients_global_energy(tr, values, out);
  else
    status = DDT::estimate_gradients_minimum_curvature(tr, values, out);
  return DDT::status_message(status);
}

/// The Dyn-Levin-Rippa DDT of the values for `cost` and `aggregation`, built at the first call.
const Dyn_levin_rippa_ddt& dyn_levin_rippa_ddt(const Problem& p, DDT::Dyn_levin_rippa_cost cost,
                                               DDT::Aggregation aggregation) {
  const auto [found, inserted] = p.dyn_levin_rippa_ddts.try_emplace({cost, aggregation});
  Dyn_levin_rippa_ddt& d = found->second;
  if (inserted) {
    Triangulation tr(p.delaunay);
    const auto values = Types::value_map(p.samples.f);
    DDT::Dyn_levin_rippa_criterion_2<Epick, decltype(values)> criterion(values, cost, aggregation);
    d.swaps = DDT::optimize_triangulation_2(tr, criterion).number_of_swaps;
    d.triangulation.swap(tr);
  }
  return d;
}

void run_linear(const Problem& p, Row& row, const DDT::Dyn_levin_rippa_cost* cost,
                DDT::Aggregation aggregation) {
  if (!cost) {
    row.values = linear_values(p.delaunay, p);
    return;
  }
  const Dyn_levin_rippa_ddt& d = dyn_levin_rippa_ddt(p, *cost, aggregation);
  row.swaps = d.swaps;
  row.rounds = row.kept_round = 1;
  row.values = linear_values(d.triangulation, p);
}

/// The Clough-Tocher spline with `gradients` on Delaunay, on its energy DDT (`optimize`), or on
/// the Dyn-Levin-Rippa DDT of the values (`cost`, then no energy swaps).
void run_clough_tocher(const Problem& p, Row& row, const std::string& gradients, bool optimize,
                       const DDT::Dyn_levin_rippa_cost* cost = nullptr,
                       DDT::Aggregation aggregation = DDT::Aggregation::l1) {
  Triangulation tr(p.delaunay);
  if (cost) {
    const Dyn_levin_rippa_ddt& d = dyn_levin_rippa_ddt(p, *cost, aggregation);
    tr = d.triangulation;
    row.swaps = d.swaps;
    row.rounds = row.kept_round = 1;
  }
  std::vector<Vector> g;
  row.status = gradients_on(tr, p, gradients, g);
  const auto values = Types::value_map(p.samples.f);
  const auto gradient_map = Types::gradient_map(g);
  if (optimize) {
    DDT::Thin_plate_energy_criterion_2<Epick, decltype(values), decltype(gradient_map)> criterion(
        values, gradient_map);
    DDT::Saved_state kept(tr, g, row.status);
    const DDT::Reestimation_rounds r = DDT::optimize_with_reestimation_keeping_best(
        [&]() { return DDT::optimize_triangulation_2(tr, criterion); },
        [&]() {
          row.status = gradients_on(tr, p, gradients, g);
          return true;
        },
        [&]() {
          return DDT::Clough_tocher_interpolant_2<Triangulation, decltype(values),
                                                  decltype(gradient_map)>(tr, values, gradient_map)
              .thin_plate_energy();
        },
        [&]() { kept.save(); }, [&]() { kept.restore(); }, gradients == "exact" ? 1 : 3);
    for (const DDT::Flip_statistics& s : r.rounds)
      row.swaps += s.number_of_swaps;
    row.rounds = r.rounds.size();
    row.kept_round = r.kept_round + 1;
  }
  const DDT::Clough_tocher_interpolant_2<Triangulation, decltype(values), decltype(gradient_map)>
      spline(tr, values, gradient_map);
  row.energy = spline.thin_plate_energy();
  Face_handle hint;
  for (const Point& q : p.queries) {
    const std::optional<double> s = spline.value(q, hint);
    row.values.push_back(s ? *s : nan);
  }
  DDT::Clough_tocher_spline_traits_2<Epick> traits;
  for (Face_handle f : tr.finite_face_handles())
    row.faces.push_back(
        {{double(f->vertex(0)->info()), double(f->vertex(1)->info()),
          double(f->vertex(2)->info()),
          traits.compute_thin_plate_energy_object()(f->vertex(0)->point(), f->vertex(1)->point(),
                                                    f->vertex(2)->point(),
                                                    spline.coefficients(f))}});
}

void run_sibson(const Problem& p, Row& row, bool fitted_gradients) {
  Sibson_interpolant sibson(p.delaunay, p.samples.f);
  if (fitted_gradients)
    sibson.fit_gradients();
  else
    sibson.use_exact_gradients(p.samples.fx, p.samples.fy);
  Delaunay::Face_handle hint;
  for (const Point& q : p.queries)
    row.values.push_back(sibson.value(q, hint));
  if (sibson.fallbacks())
    row.status = std::to_string(sibson.fallbacks()) + " queries with Sibson's C0 value (a " +
                 "natural neighbour on the hull has no fitted gradient)";
}

/// Every configuration, in table order, with what it runs.
std::vector<std::pair<Row, std::function<void(const Problem&, Row&)>>> configurations() {
  std::vector<std::pair<Row, std::function<void(const Problem&, Row&)>>> c;
  auto add = [&](Row row, std::function<void(const Problem&, Row&)> run) {
    c.emplace_back(std::move(row), std::move(run));
  };
  add(Row{"PL Delaunay", "piecewise linear", "Delaunay", "-", "-", "-"},
      [](const Problem& p, Row& r) { run_linear(p, r, nullptr, DDT::Aggregation::l1); });
  const std::pair<const char*, DDT::Dyn_levin_rippa_cost> costs[] = {
      {"abn", DDT::Dyn_levin_rippa_cost::angle_between_normals},
      {"jnd", DDT::Dyn_levin_rippa_cost::jump_in_normal_derivatives},
      {"dlp", DDT::Dyn_levin_rippa_cost::deviation_from_linear_polynomials},
      {"sco", DDT::Dyn_levin_rippa_cost::smoothness_of_contours}};
  const std::pair<const char*, DDT::Aggregation> aggregations[] = {
      {"l1", DDT::Aggregation::l1},
      {"l2", DDT::Aggregation::l2},
      {"minimax", DDT::Aggregation::minimax}};
  for (const auto& [cost_name, cost] : costs)
    for (const auto& [aggregation_name, aggregation] : aggregations)
      add(Row{std::string("PL DDT ") + cost_name + "-" + aggregation_name, "piecewise linear",
           "DDT (Dyn-Levin-Rippa)", cost_name, aggregation_name, "-"},
          [cost = cost, aggregation = aggregation](const Problem& p, Row& r) {
            run_linear(p, r, &cost, aggregation);
          });
  for (const auto& [cost_name, cost] : costs)
    for (const auto& [aggregation_name, aggregation] : aggregations)
      for (const char* g : {"exact", "local", "global-curvature"})
        add(Row{std::string("CT DDT-") + cost_name + "-" + aggregation_name + " " + g,
                "Clough-Tocher", "DDT (Dyn-Levin-Rippa)", cost_name, aggregation_name, g},
            [cost = cost, aggregation = aggregation, g = std::string(g)](const Problem& p, Row& r) {
              run_clough_tocher(p, r, g, false, &cost, aggregation);
            });
  for (const bool optimize : {false, true})
    for (const char* g : {"exact", "local", "global-energy", "global-curvature"})
      add(Row{std::string(optimize ? "CT DDT-energy " : "CT Delaunay ") + g, "Clough-Tocher",
           optimize ? "DDT (thin-plate energy)" : "Delaunay", optimize ? "energy" : "-", "-", g},
          [g = std::string(g), optimize](const Problem& p, Row& r) {
            run_clough_tocher(p, r, g, optimize);
          });
  for (const bool fitted : {false, true})
    add(Row{std::string("Sibson CGAL ") + (fitted ? "sibson-gradient-fitting" : "exact"),
         "Sibson C1 (CGAL)", "Delaunay", "-", "-",
         fitted ? "sibson-gradient-fitting" : "exact"},
        [fitted](const Problem& p, Row& r) { run_sibson(p, r, fitted); });
  return c;
}

std::string slug(const std::string& name) {
  std::string s = name;
  for (char& c : s)
    if (c == ' ')
      c = '_';
  return s;
}

void write_rows(const std::string& path, const std::vector<Row>& rows) {
  std::ofstream out(path);
  if (!out)
    throw Input_error("cannot write " + path);
  out << "row,interpolant,triangulation,criterion,aggregation,gradients,energy,swaps,rounds,"
         "kept_round,seconds,status\n";
  for (const Row& r : rows)
    out << r.name << ',' << r.interpolant << ',' << r.triangulation << ',' << r.criterion << ','
        << r.aggregation << ',' << r.gradients << ',' << ddt::format_double(r.energy) << ','
        << r.swaps << ',' << r.rounds << ',' << r.kept_round << ',' << ddt::format_double(r.seconds)
        << ",\"" << r.status << "\"\n";
  if (!out)
    throw Input_error("cannot write " + path + ": write failed");
}

void write_values(const std::string& path, const std::vector<Row>& rows, std::size_t queries) {
  std::vector<std::string> columns{"query"};
  for (const Row& r : rows)
    columns.push_back(r.name);
  ddt::Csv_writer out(path, columns);
  std::vector<double> line(columns.size());
  for (std::size_t q = 0; q < queries; ++q) {
    line[0] = double(q);
    for (std::size_t i = 0; i < rows.size(); ++i)
      line[i + 1] = rows[i].values[q];
    out.write_row(line);
  }
  out.close();
}

void write_faces(const std::string& prefix, const Row& row) {
  ddt::Csv_writer out(prefix + slug(row.name) + ".csv", {"i", "j", "k", "energy"});
  for (const std::array<double, 4>& f : row.faces)
    out.write_row({f.begin(), f.end()});
  out.close();
}

} // namespace

int run_accuracy(const std::vector<std::string>& args) {
  const Options o(args,
                  {"--nodes", "--queries", "--rows-out", "--values-out", "--faces-out", "--only"});
  Problem p;
  p.samples = read_samples(o.get("--nodes"), {"x", "y", "f", "fx", "fy"});
  for (const auto& q : read_samples(o.get("--queries"), {"x", "y"}).points)
    p.queries.emplace_back(q[0], q[1]);
  Types::delaunay(p.samples, p.delaunay);
  if (p.delaunay.number_of_vertices() != p.samples.points.size())
    throw Input_error(o.get("--nodes") + ": duplicate sites (the harness needs distinct nodes)");
  if (p.delaunay.dimension() < 2)
    throw Input_error(o.get("--nodes") + ": all nodes are collinear");

  std::vector<Row> rows;
  for (auto& [row, run] : configurations()) {
    if (o.has("--only") && row.name != o.get("--only"))
      continue;
    const Stopwatch watch;
    run(p, row);
    row.seconds = watch.seconds();
    rows.push_back(std::move(row));
  }
  if (rows.empty())
    throw Input_error("--only " + o.get("--only") + ": no such configuration");
  write_rows(o.get("--rows-out"), rows);
  write_values(o.get("--values-out"), rows, p.queries.size());
  if (o.has("--faces-out"))
    for (const Row& r : rows)
      if (!r.faces.empty())
        write_faces(o.get("--faces-out"), r);
  return 0;
}

} // namespace ddt_study
