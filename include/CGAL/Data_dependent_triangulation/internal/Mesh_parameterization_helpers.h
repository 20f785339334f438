// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Helpers of parameterize_disk_mesh() and remesh_in_parameter_domain(): topology counts of a face
// graph, the choice of the first border corner, uv orientation and the distortion measures.

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_MESH_PARAMETERIZATION_HELPERS_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_MESH_PARAMETERIZATION_HELPERS_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Data_dependent_triangulation {

namespace internal {

// Counts that decide whether a face graph is a topological disk.
struct Disk_topology {
  std::size_t vertices = 0, edges = 0, faces = 0, non_triangle_faces = 0;
  std::size_t components = 0, border_cycles = 0;
  long euler_characteristic() const { return long(vertices) - long(edges) + long(faces); }
  bool is_disk() const {
    return faces != 0 && non_triangle_faces == 0 && components == 1 && border_cycles == 1 &&
           euler_characteristic() == 1;
  }
  std::string description() const {
    return std::to_string(components) + " connected component(s), " +
           std::to_string(border_cycles) + " border cycle(s), Euler characteristic " +
           std::to_string(euler_characteristic()) + " (V = " + std::to_string(vertices) +
           ", E = " + std::to_string(edges) + ", F = " + std::to_string(faces) +
           "); a disk has 1, 1 and 1";
  }
};

// The counts of `mesh`: components are CGAL's face components (faces joined along edges) plus
// the isolated vertices, border cycles CGAL's boundary cycles.
template <class FaceGraph> Disk_topology compute_disk_topology(const FaceGraph& mesh) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef boost::graph_traits<FaceGraph> Graph_traits;
  Disk_topology t;
  for (auto v : vertices(mesh)) {
    ++t.vertices;
    if (halfedge(v, mesh) == Graph_traits::null_halfedge()) // isolated
      ++t.components;
  }
  t.edges = std::size_t(std::distance(edges(mesh).begin(), edges(mesh).end()));
  for (auto f : faces(mesh)) {
    ++t.faces;
    if (CGAL::halfedges_around_face(halfedge(f, mesh), mesh).size() != 3)
      ++t.non_triangle_faces;
  }
  auto component =
      get(CGAL::dynamic_face_property_t<typename Graph_traits::faces_size_type>(), mesh);
  t.components += PMP::connected_components(mesh, component);
  std::vector<typename Graph_traits::halfedge_descriptor> cycles;
  PMP::extract_boundary_cycles(mesh, std::back_inserter(cycles));
  t.border_cycles = cycles.size();
  return t;
}

template <class P> double signed_area_2(const P& a, const P& b, const P& c) {
  const double ax = CGAL::to_double(a.x()), ay = CGAL::to_double(a.y());
  return 0.5 * ((CGAL::to_double(b.x()) - ax) * (CGAL::to_double(c.y()) - ay) -
                (CGAL::to_double(b.y()) - ay) * (CGAL::to_double(c.x()) - ax));
}

// Exact orientation of three uv points rounded to double.
template <class P> CGAL::Orientation uv_orientation(const P& a, const P& b, const P& c) {
  typedef CGAL::Epick::Point_2 Q;
  return CGAL::orientation(Q(CGAL::to_double(a.x()), CGAL::to_double(a.y())),
                           Q(CGAL::to_double(b.x()), CGAL::to_double(b.y())),
                           Q(CGAL::to_double(c.x()), CGAL::to_double(c.y())));
}

// The pipeline's 3D geometry after the mesh parameterization, in double whatever the input kernel.
typedef CGAL::Epick::Point_3 Point3d;
typedef CGAL::Epick::Vector_3 Vector3d;
inline double length3(const Vector3d& a) { return std::sqrt(a.squared_length()); }
// Angle between two vectors, atan2 form (accurate near 0 and pi, where CGAL::approximate_angle's
// arc cosine is not).
inline double angle3(const Vector3d& a, const Vector3d& b) {
  return std::atan2(length3(CGAL::cross_product(a, b)), a * b);
}
template <class P3> Point3d to_point3(const P3& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}
template <class P2> Point3d to_point3_2d(const P2& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), 0.0};
}

// The border halfedge whose source has the smallest sum of incident face angles; ties keep the
// first in halfedges(mesh) order.
template <class TriangleMesh, class VertexPointMap>
typename boost::graph_traits<TriangleMesh>::halfedge_descriptor
sharpest_border_halfedge(const TriangleMesh& mesh, VertexPointMap vpm) {
  typename boost::graph_traits<TriangleMesh>::halfedge_descriptor best =
      boost::graph_traits<TriangleMesh>::null_halfedge();
  double best_sum = std::numeric_limits<double>::infinity();
  for (auto h : halfedges(mesh)) {
    if (!is_border(h, mesh))
      continue;
    const auto v = source(h, mesh);
    double sum = 0;
    for (auto g : CGAL::halfedges_around_target(v, mesh)) {
      if (is_border(g, mesh))
        continue;
      // g ends at v inside its face: angle between (prev source - v) and (next target - v)
      const Point3d p = to_point3(get(vpm, v));
      const Point3d a = to_point3(get(vpm, source(g, mesh)));
      const Point3d b = to_point3(get(vpm, target(next(g, mesh), mesh)));
      sum += angle3(a - p, b - p);
    }
    if (sum < best_sum) {
      best_sum = sum;
      best = h;
    }
  }
  return best;
}

} // namespace internal
} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_MESH_PARAMETERIZATION_HELPERS_H
