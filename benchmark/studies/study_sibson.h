// CGAL's Sibson C1 natural-neighbour interpolant as the studies use it (a peer of ours, run in
// the same program): values by row, gradients exact or from CGAL's sibson_gradient_fitting_nn_2.
#ifndef DDT_STUDY_SIBSON_H
#define DDT_STUDY_SIBSON_H

#include "study_common.h"

#include <CGAL/Interpolation_gradient_fitting_traits_2.h>
#include <CGAL/interpolation_functions.h>
#include <CGAL/natural_neighbor_coordinates_2.h>
#include <CGAL/sibson_gradient_fitting.h>

#include <iterator>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace ddt_study {

/// sibson_gradient_fitting_nn_2 gives hull vertices no gradient (their natural-neighbour region
/// is unbounded), so a query with such a neighbour has no C1 value: it gets Sibson's C0 value
/// (CGAL::linear_interpolation) instead, counted by `fallbacks()`.
class Sibson_interpolant {
public:
  typedef with_epick::Delaunay Delaunay;
  typedef with_epick::Point Point;
  typedef with_epick::Vector Vector;

  /// Reads the values `f` (by row); the gradients come from `use_exact_gradients()` or
  /// `fit_gradients()`.
  Sibson_interpolant(const Delaunay& dt, const std::vector<double>& f)
      : dt_(dt), value_access_(values_), gradient_access_(gradients_) {
    for (auto v : dt.finite_vertex_handles())
      values_.emplace(v->point(), f[v->info()]);
  }
  void use_exact_gradients(const std::vector<double>& fx, const std::vector<double>& fy) {
    gradients_.clear();
    for (auto v : dt_.finite_vertex_handles())
      gradients_.emplace(v->point(), Vector(fx[v->info()], fy[v->info()]));
  }
  void fit_gradients() {
    gradients_.clear();
    CGAL::sibson_gradient_fitting_nn_2(dt_, std::inserter(gradients_, gradients_.begin()),
                                       value_access_, Traits());
  }

  /// The value at `q` (NaN outside the convex hull); `hint` starts the point location.
  double value(const Point& q, typename Delaunay::Face_handle& hint) {
    coordinates_.clear();
    hint = dt_.locate(q, hint);
    const auto nn =
        CGAL::natural_neighbor_coordinates_2(dt_, q, std::back_inserter(coordinates_), hint);
    if (!nn.third)
      return std::numeric_limits<double>::quiet_NaN();
    const std::pair<double, bool> c1 =
        CGAL::sibson_c1_interpolation(coordinates_.begin(), coordinates_.end(), nn.second, q,
                                      value_access_, gradient_access_, Traits());
    if (c1.second)
      return c1.first;
    ++fallbacks_;
    return CGAL::linear_interpolation(coordinates_.begin(), coordinates_.end(), nn.second,
                                      value_access_);
  }
  /// Queries so far that got Sibson's C0 value.
  std::size_t fallbacks() const { return fallbacks_; }

private:
  typedef CGAL::Interpolation_gradient_fitting_traits_2<Epick> Traits;
  typedef std::map<Point, double, Epick::Less_xy_2> Value_map;
  typedef std::map<Point, Vector, Epick::Less_xy_2> Gradient_map;

  const Delaunay& dt_;
  Value_map values_;
  Gradient_map gradients_;
  CGAL::Data_access<Value_map> value_access_;
  CGAL::Data_access<Gradient_map> gradient_access_;
  std::vector<std::pair<Point, double>> coordinates_;
  std::size_t fallbacks_ = 0;
};

} // namespace ddt_study

#endif // DDT_STUDY_SIBSON_H
