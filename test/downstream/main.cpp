// Consumer smoke test: the Clough-Tocher element reproduces quadratics exactly,
// so interpolating f = x^2 on one triangle must give f(centroid) = 1/9.
#include <CGAL/Clough_tocher_spline_traits_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <iomanip>
#include <iostream>

int main() {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Traits = CGAL::Data_dependent_triangulation::Clough_tocher_spline_traits_2<K>;
  Traits traits;
  K::Point_2 p0(0, 0), p1(1, 0), p2(0, 1);
  // f = x^2, gradient (2x, 0)
  auto c = traits.construct_bezier_coefficients_object()(
      p0, p1, p2, 0.0, 1.0, 0.0, K::Vector_2(0, 0), K::Vector_2(2, 0), K::Vector_2(0, 0));
  double v =
      CGAL::to_double(traits.compute_value_object()(p0, p1, p2, c, K::Point_2(1.0 / 3, 1.0 / 3)));
  const double expected = 1.0 / 9.0;
  std::cout << std::setprecision(17);
  std::cerr << std::setprecision(17);
  if (!(std::abs(v - expected) <= 1e-12)) { // also rejects NaN
    std::cerr << "value at centroid " << v << ", expected " << expected << '\n';
    return 1;
  }
  std::cout << "ok: value at centroid " << v << '\n';
  return 0;
}
