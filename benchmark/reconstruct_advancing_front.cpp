// The baseline of the bridging part of benchmark/reconstruct_study.py: CGAL's advancing-front
// surface reconstruction (Cohen-Steiner and Da, 2004) of the same samples, with CGAL's default
// parameters (radius ratio bound 5, beta 0.52).
//   reconstruct_advancing_front CLOUD.xyz MESH.off
// reads "x y z" lines, writes every sample as a vertex (in input order) and the facets found, and
// prints the wall time of the reconstruction in seconds. Exit status 2 on unreadable input.
#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  if (argc != 3) {
    std::cerr << "usage: " << argv[0] << " CLOUD.xyz MESH.off\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::cerr << "error: cannot read " << argv[1] << "\n";
    return 2;
  }
  std::vector<K::Point_3> points;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    double x, y, z;
    if (!(words >> x >> y >> z) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      std::cerr << "error: " << argv[1] << ": line " << points.size() + 1 << " is not x y z\n";
      return 2;
    }
    points.emplace_back(x, y, z);
  }
  std::vector<std::array<std::size_t, 3>> facets;
  const auto start = std::chrono::steady_clock::now();
  CGAL::advancing_front_surface_reconstruction(points.begin(), points.end(),
                                               std::back_inserter(facets));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ofstream out(argv[2]);
  out << std::setprecision(17) << "OFF\n" << points.size() << " " << facets.size() << " 0\n";
  for (const K::Point_3& p : points)
    out << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (const auto& f : facets)
    out << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  if (!out) {
    std::cerr << "error: cannot write " << argv[2] << "\n";
    return 2;
  }
  std::cout << seconds << "\n";
  return 0;
}
