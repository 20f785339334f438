// Tutorial: Hormann's pipeline from a point cloud of a disk-like surface to a smooth surface.
//
// 1. meshless parameterization of the samples (Floater-Reimers, boundary found automatically);
// 2. Delaunay triangulation of the parameter points, lifted: every sample is a vertex;
// 3. edge swaps lowering the absolute mean curvature of the triangulation, then border chords
//    swapped away (they would be degenerate on the square border);
// 4. CGAL's mean value mesh parameterization of the optimized triangulation (square border);
// 5. a 33 x 33 quad remesh in the parameter domain, lifted to the triangulation;
// 6. a cubic B-spline surface fitted to the samples with thin-plate smoothing.
// Prints what each step measured and writes the sampled B-spline surface. The stages are called
// one by one here, to show each; reconstruct_surface_from_points() (CGAL/
// reconstruct_surface_from_points.h) runs them all in one call, as `ddt reconstruct` does.
//
// Usage: point_cloud_to_smooth_surface [cloud.off|cloud.xyz [output.off]]
//   cloud: default examples/data/nefertiti.off (its 299 vertices; the faces are not used)
//   output.off: default point_cloud_to_smooth_surface.off

#include <CGAL/Data_dependent_triangulation/Discrete_curvature_criterion_3.h>
#include <CGAL/Data_dependent_triangulation/fit_bspline_surface.h>
#include <CGAL/Data_dependent_triangulation/flip_border_chords.h>
#include <CGAL/Data_dependent_triangulation/flip_degenerate_triangles.h>
#include <CGAL/Data_dependent_triangulation/meshless_parameterization.h>
#include <CGAL/Data_dependent_triangulation/optimize_triangle_mesh.h>
#include <CGAL/Data_dependent_triangulation/parameterize_disk_mesh.h>
#include <CGAL/Data_dependent_triangulation/remesh_in_parameter_domain.h>
#include <CGAL/Data_dependent_triangulation/triangulate_parameterized_points.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace DDT = CGAL::Data_dependent_triangulation;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

int main(int argc, char* argv[]) {
  const std::string input =
      argc > 1 ? argv[1] : std::string(DDT_EXAMPLE_DATA_DIR) + "/nefertiti.off";
  const std::string output = argc > 2 ? argv[2] : "point_cloud_to_smooth_surface.off";

  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t>> faces; // read, not used: the samples are the vertices
  if (!CGAL::IO::read_polygon_soup(input, points, faces) || points.empty()) {
    std::cerr << "error: cannot read points from " << input << "\n";
    return EXIT_FAILURE;
  }

  // 1. Meshless parameterization onto the unit square.
  std::vector<K::Point_2> uv;
  const DDT::Meshless_parameterization_result meshless = DDT::meshless_parameterize(
      points, uv,
      DDT::parameters::number_of_neighbours(
          16, DDT::parameters::parameter_domain_border(DDT::Parameter_domain_border::square)));
  if (meshless.status != DDT::Meshless_parameterization_status::success) {
    std::cerr << "error: " << DDT::status_message(meshless.status) << ": " << meshless.message
              << "\n";
    return EXIT_FAILURE;
  }
  std::cout << points.size() << " samples, " << meshless.boundary.size()
            << " on the boundary loop\n";

  // 2. The samples triangulated through their parameter points.
  Mesh mesh;
  const DDT::Parameter_triangulation_result triangulation =
      DDT::triangulate_parameterized_points(points, uv, mesh);
  if (triangulation.status != DDT::Parameter_triangulation_status::success) {
    std::cerr << "error: " << triangulation.message << "\n";
    return EXIT_FAILURE;
  }

  // 3. Edge swaps while the absolute mean curvature drops, after the triangles of collinear
  // samples (which no criterion can judge) are swapped away.
  DDT::flip_degenerate_triangles(mesh);
  DDT::Discrete_curvature_criterion_3<Mesh> criterion(
      mesh, DDT::Discrete_curvature_cost::absolute_mean_curvature);
  const double before = criterion.global_cost();
  const DDT::Flip_statistics swaps =
      DDT::optimize_triangle_mesh(mesh, criterion, DDT::parameters::avoid_border_chords(true));
  std::cout << "triangulation: " << mesh.number_of_faces() << " triangles, "
            << swaps.number_of_swaps << " swaps, mean curvature " << before << " -> "
            << criterion.global_cost() << "\n";
  // An interior edge between two border vertices on one side of the square would be degenerate
  // in the parameter domain: swap such chords away.
  DDT::flip_border_chords(mesh);

  // 4. CGAL's mean value parameterization with a square border.
  auto uv_map = mesh.add_property_map<Mesh::Vertex_index, K::Point_2>("v:uv").first;
  const DDT::Mesh_parameterization_result parameterization = DDT::parameterize_disk_mesh(
      mesh, uv_map, DDT::Mesh_parameterization_method::mean_value,
      DDT::parameters::parameter_domain_border(DDT::Parameter_domain_border::square));
  // Flipped or degenerate uv triangles are reported; the remesh refuses flipped ones.
  if (parameterization.status != DDT::Mesh_parameterization_status::success &&
      parameterization.status != DDT::Mesh_parameterization_status::flipped_triangles) {
    std::cerr << "error: " << parameterization.message << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "mesh parameterization: mean angle distortion "
            << parameterization.distortion.mean_angle_distortion_deg << " degrees, L2 stretch "
            << parameterization.distortion.l2_stretch << "\n";

  // 5. A regular quad remesh, lifted to the optimized triangulation.
  Mesh remesh;
  const auto remeshed =
      DDT::remesh_in_parameter_domain(mesh, uv_map, remesh, DDT::Remesh_pattern::quad_grid, 33);
  if (remeshed.status != DDT::Remesh_status::success) {
    std::cerr << "error: " << remeshed.message << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "remesh: " << remesh.number_of_vertices() << " vertices, "
            << remesh.number_of_faces() << " quads\n";

  // 6. The B-spline fit to the samples at their mesh parameters.
  std::vector<std::pair<double, double>> parameters;
  for (Mesh::Vertex_index v : mesh.vertices()) // vertex i is sample i
    parameters.emplace_back(uv_map[v].x(), uv_map[v].y());
  const DDT::Bspline_fit_result<K> fit =
      DDT::fit_bspline_surface<K>(parameters, points, 12, 12, CGAL::parameters::default_values());
  if (fit.status != DDT::Bspline_fit_status::success) {
    std::cerr << "error: " << fit.message << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "B-spline fit, 12 x 12 control points: rms residual " << fit.rms_residual << ", max "
            << fit.max_residual << ", thin-plate energy "
            << fit.surface.simplified_thin_plate_energy() << "\n";

  Mesh surface;
  fit.surface.sample(surface, 65, 65);
  if (!CGAL::IO::write_polygon_mesh(output, surface, CGAL::parameters::stream_precision(17))) {
    std::cerr << "error: cannot write " << output << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << output << "\n";
  return EXIT_SUCCESS;
}
