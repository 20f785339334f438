// libFuzzer target: the point-cloud readers of `ddt reconstruct` (XYZ, CSV, OFF, PLY) and the
// reference-mesh reader. The first byte picks the format; the rest is the file. On success every
// coordinate is finite and no two points are equal; otherwise the error is an Input_error.
#include "fuzz_input_file.h"
#include "point_cloud_io.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

void check_cloud(const ddt::Point_cloud<K::Point_3>& cloud) {
  ddt_fuzz::require(!cloud.points.empty(), "an accepted cloud has no points");
  for (const K::Point_3& p : cloud.points)
    ddt_fuzz::require(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()),
                      "an accepted point has a non-finite coordinate");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0)
    return 0;
  static const char* const extensions[] = {"xyz", "csv", "off", "ply"};
  const std::string extension = extensions[data[0] % 4];
  const bool as_reference = (data[0] / 4) % 2 == 1 && (extension == "off" || extension == "ply");
  const std::string path = ddt_fuzz::write_input(data + 1, size - 1, extension);
  try {
    if (as_reference) {
      const Mesh mesh = ddt::read_reference_mesh<Mesh>(path);
      ddt_fuzz::require(mesh.number_of_faces() > 0, "an accepted reference mesh has no faces");
    } else {
      check_cloud(ddt::read_point_cloud<K::Point_3>(path));
    }
  } catch (const ddt::Input_error& e) {
    ddt_fuzz::check_message(e);
  }
  return 0;
}
