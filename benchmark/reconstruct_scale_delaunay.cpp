// The baseline of benchmark/reconstruct_scale.py: CGAL's Delaunay_triangulation_2 range
// construction (spatially sorted insertion) of N uniform random points of the unit square.
// Prints the best-of-one wall time in seconds; the script takes medians over runs.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <random>
#include <vector>

int main(int argc, char** argv) {
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  const std::size_t n = argc > 1 ? std::size_t(std::strtoull(argv[1], nullptr, 10)) : 1000000;
  std::mt19937_64 engine(12);
  std::uniform_real_distribution<double> uniform(0., 1.);
  std::vector<K::Point_2> points;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    points.emplace_back(uniform(engine), uniform(engine));
  const auto start = std::chrono::steady_clock::now();
  CGAL::Delaunay_triangulation_2<K> dt(points.begin(), points.end());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (dt.number_of_vertices() != n)
    return 1;
  std::cout << seconds << "\n";
  return 0;
}
